//! A piston wavemaker (a prescribed body) in a 2-D tank makes regular waves of the height linear
//! wavemaker theory gives.
//!
//! Reference: Biésel's transfer function for a piston, H/S = 2(cosh 2kh − 1)/(sinh 2kh + 2kh)
//! (Dean and Dalrymple, Water Wave Mechanics, §6.2), S the full stroke. Here h = 0.3 m,
//! T = 0.8 s (kh = 1.96), S = 0.024 m: H = 0.040 m. Measured as the mean crest-to-trough height
//! of the zero-up-crossing waves at x = 0.5 m (half a wavelength out, where the first evanescent
//! mode has decayed to 1%) after the ramp and before anything returns from the damping zone.
//! Tolerance 10% (the issue's). At dp = 0.02 m the wave is 2 particles high and loses about 8%
//! of its height per half metre to numerical viscosity (measured: −7% at 0.5 m, −15% at 1.0 m,
//! −21% at 1.5 m, which extrapolates back to the Biésel height at the paddle), so the far
//! gauges are printed, not asserted; the loss is a resolution effect of the fluid, not of the
//! wavemaker.

use spindrift_tests::bodies::up_crossings;
use spindrift_tests::*;

fn height(s: &[(f64, Vec<f64>)], t0: f64, t1: f64) -> (f64, f64) {
    let e: Vec<(f64, f64)> = s
        .iter()
        .filter(|p| p.0 >= t0 && p.0 <= t1)
        .map(|p| (p.0, p.1[0]))
        .collect();
    let still = e.iter().map(|p| p.1).sum::<f64>() / e.len() as f64;
    let up = up_crossings(&e, still, t0);
    let mut hs = vec![];
    for w in up.windows(2) {
        let seg = e.iter().filter(|p| p.0 >= w[0] && p.0 < w[1]);
        let (lo, hi) = seg.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p.1), hi.max(p.1))
        });
        hs.push(hi - lo);
    }
    let t = (up[up.len() - 1] - up[0]) / (up.len() - 1) as f64;
    (hs.iter().sum::<f64>() / hs.len() as f64, t)
}

#[test]
fn piston_makes_the_biesel_wave_height() {
    let s = builtin("piston-wavemaker-2d");
    let r = run_scene(&s, Some(0.02), Some(6.5), "piston");
    assert!(r.instability.is_none(), "{:?}", r.instability);
    let (h, period, stroke) = (0.3, 0.8, 0.024);
    let k = waves::dispersion::wavenumber_from_period(period, h, 9.81);
    let kh2 = 2.0 * k * h;
    let target = stroke * 2.0 * (kh2.cosh() - 1.0) / (kh2.sinh() + kh2);
    for (g, t0) in [("eta_x050", 3.0), ("eta_x100", 3.5), ("eta_x150", 4.2)] {
        let (hm, tm) = height(series(&r, g), t0, 6.5);
        println!(
            "{g}: H = {hm:.4} m against Biésel {target:.4} m ({:+.1}%), period {tm:.3} s",
            100.0 * (hm - target) / target
        );
        assert!((tm - period).abs() < 0.01 * period, "{g}: T = {tm}");
        if g == "eta_x050" {
            assert!((hm - target).abs() < 0.1 * target, "{g}: H = {hm}");
        }
    }
}
