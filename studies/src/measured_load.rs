//! MacCamy–Fuchs driven by a measured elevation record: the linear diffraction force on the
//! cylinder if each Fourier component of η(t), recorded at a gauge dx upstream of the
//! cylinder's axis, were a free linear wave (MacCamy and Fuchs 1954, component by component).
//!
//! Why: the SPH force is read against estimates built on the theory's wave, so their ratio
//! mixes two errors, the SPH wave's and the SPH cylinder's. Driving the same transfer with the
//! SPH's own gauge record and with the theory's record, over the same window, splits them: the
//! ratio of the two estimates is the wave's share, and the SPH force over the estimate from its
//! own wave is what the cylinder adds (resolution, run-up, nonlinear loads the linear transfer
//! lacks). Bound harmonics are taken as free waves, which is the method's known limit.

use rustfft::num_complex::Complex;
use rustfft::FftPlanner;
use waves::loads::MacCamyFuchs;

use super::spectrum::resample;

/// The force record (t, Fx) for the elevation record `eta` (t, η above still water), sampled
/// at `dt` (s), in water of `depth` (m) on a cylinder of `radius` (m) whose axis is `dx` (m)
/// downstream of the gauge. The record's ends are tapered over `taper` seconds (cosine) so
/// that its truncation does not ring through the transfer; forces within `taper` of an end are
/// not meaningful. `None` for a record too short to transform.
pub fn force_from_elevation(
    eta: &[(f64, f64)],
    dt: f64,
    depth: f64,
    radius: f64,
    dx: f64,
    taper: f64,
) -> Option<Vec<(f64, f64)>> {
    let v = resample(eta, dt)?;
    let n = v.len();
    if n < 8 {
        return None;
    }
    let t0 = eta[0].0;
    let nt = ((taper / dt).round() as usize).min(n / 2);
    let weight = |i: usize| {
        let edge = i.min(n - 1 - i);
        if edge >= nt {
            1.0
        } else {
            0.5 - 0.5 * (std::f64::consts::PI * edge as f64 / nt as f64).cos()
        }
    };
    // Zero-padding to four times the record keeps the circular transform's wrap-around away.
    let m = 4 * n.next_power_of_two();
    let mut buf: Vec<Complex<f64>> = (0..m)
        .map(|i| Complex::new(if i < n { v[i] * weight(i) } else { 0.0 }, 0.0))
        .collect();
    let mut planner = FftPlanner::new();
    planner.plan_fft_forward(m).process(&mut buf);
    let mf = MacCamyFuchs::new(super::reference::RHO).expect("positive density");
    buf[0] = Complex::new(0.0, 0.0);
    buf[m / 2] = Complex::new(0.0, 0.0);
    for j in 1..m / 2 {
        // rustfft's forward transform puts a component Re[C e^{iωt}] in bin j; a wave
        // a cos(k x − ωt) has C = a e^{−ikx}, and its force a·F·cos(k x_c − ωt − δ).
        let omega = std::f64::consts::TAU * j as f64 / (m as f64 * dt);
        let k = waves::dispersion::wavenumber(omega, depth, waves::GRAVITY);
        let tr = mf.transfer(k, depth, radius);
        let h = Complex::from_polar(tr.force, tr.phase - k * dx);
        buf[j] *= h;
        buf[m - j] *= h.conj();
    }
    planner.plan_fft_inverse(m).process(&mut buf);
    Some(
        (0..n)
            .map(|i| (t0 + i as f64 * dt, buf[i].re / m as f64))
            .collect(),
    )
}

/// The highest force of `record` within `half_width` of time `t`, or NaN when none lies there.
pub fn peak_near(record: &[(f64, f64)], t: f64, half_width: f64) -> f64 {
    record
        .iter()
        .filter(|p| (p.0 - t).abs() <= half_width)
        .map(|p| p.1)
        .fold(f64::NAN, f64::max)
}

/// Least-squares gain g of `force` ≈ g · `estimate` over t ∈ [t0, t1] (a line through the
/// origin, `force` interpolated at the estimate's times): how many times the estimate the
/// record is, over a stretch where both are defined. NaN where they share no such stretch.
pub fn gain(force: &[(f64, f64)], estimate: &[(f64, f64)], t0: f64, t1: f64) -> f64 {
    let (fe, ee) = estimate
        .iter()
        .filter(|p| p.0 >= t0 && p.0 <= t1)
        .filter_map(|p| Some((crate::compare::interp(force, p.0)? * p.1, p.1 * p.1)))
        .fold((0.0, 0.0), |a, b| (a.0 + b.0, a.1 + b.1));
    if ee > 0.0 {
        fe / ee
    } else {
        f64::NAN
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use waves::loads::Cylinder;
    use waves::{RegularWave, WaveModel};

    /// Reference: MacCamy–Fuchs for a regular linear wave (`MacCamyFuchs::regular`, itself
    /// checked against the closed form in the waves crate). Two waves of different periods are
    /// superposed, so that each component must get its own wavenumber and phase lag; 1% of the
    /// force amplitude away from the tapered ends, where only the taper's leakage remains.
    #[test]
    fn a_measured_pair_of_linear_waves_gives_their_maccamy_fuchs_force() {
        let mf = MacCamyFuchs::new(1000.0).unwrap();
        let cyl = Cylinder::PAPER;
        let waves = [
            RegularWave::new(0.08, 1.2, 1.0).unwrap(),
            RegularWave::new(0.04, 0.7, 1.0).unwrap(),
        ];
        let dt = 0.005;
        let eta: Vec<(f64, f64)> = (0..4800)
            .map(|i| {
                let t = i as f64 * dt;
                (t, waves.iter().map(|w| w.elevation(0.0, 0.0, t)).sum())
            })
            .collect();
        let f = force_from_elevation(&eta, dt, 1.0, cyl.radius(), cyl.x, 1.0).unwrap();
        let exact = |t: f64| -> f64 {
            waves
                .iter()
                .map(|w| mf.regular(w, &cyl, t).unwrap().0[0])
                .sum()
        };
        let amplitude = eta.iter().map(|p| exact(p.0).abs()).fold(0.0f64, f64::max);
        let worst = f
            .iter()
            .filter(|p| p.0 > 4.0 && p.0 < 20.0)
            .map(|p| (p.1 - exact(p.0)).abs())
            .fold(0.0f64, f64::max);
        assert!(worst < 0.01 * amplitude, "{worst} of {amplitude}");
        // The gauge's position matters: the same record read at the axis moves the force.
        let at_axis = force_from_elevation(&eta, dt, 1.0, cyl.radius(), 0.0, 1.0).unwrap();
        let shift = f
            .iter()
            .zip(&at_axis)
            .filter(|(p, _)| p.0 > 4.0 && p.0 < 20.0)
            .map(|(p, q)| (p.1 - q.1).abs())
            .fold(0.0f64, f64::max);
        assert!(shift > 0.1 * amplitude, "{shift}");
        assert!(peak_near(&f, 10.0, 0.6) <= amplitude * 1.01);
        assert!(peak_near(&f, 100.0, 0.6).is_nan());
    }

    #[test]
    fn gain_reads_a_scaled_copy_and_ignores_what_lies_outside_its_window() {
        let est: Vec<(f64, f64)> = (0..200)
            .map(|i| (i as f64 * 0.01, (i as f64 * 0.1).sin()))
            .collect();
        // Sampled elsewhere in time: 1.3 times the estimate before t = 1.5, 5 times after.
        let force: Vec<(f64, f64)> = (0..300)
            .map(|i| {
                let t = i as f64 * 0.007;
                let g = if t < 1.5 { 1.3 } else { 5.0 };
                (t, g * (10.0 * t).sin())
            })
            .collect();
        assert!((gain(&force, &est, 0.0, 1.4) - 1.3).abs() < 1e-3);
        assert!(gain(&force, &est, 0.0, 1.9) > 1.5);
        assert!(gain(&force, &est, 5.0, 6.0).is_nan());
    }
}
