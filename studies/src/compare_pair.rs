//! `spindrift compare waves RUN --against REF`: one regular wave in two flumes (3-D against
//! 2-D, one spacing or one knob against another), gauge by gauge over the same window. The
//! theory comparison says how far each run is from the target; this one says how far the two
//! runs are from each other, which is what a like-for-like check (docs/waves.md, test d) needs:
//! heights taken over different windows would differ by the waves one window has and the other
//! lacks.

use crate::compare::gauge_series;
use crate::compare_waves::{elevation_gauges, zeroed};
use crate::plot::{self, Series};
use crate::wave_analysis::{harmonic, zero_crossing};
use scenarios::inflow::target_model;
use scenarios::scene::Scene;
use scenarios::scene_open::WaveSpec;
use serde::Serialize;
use std::path::Path;
use waves::dispersion;

/// One gauge of RUN against the same gauge of REF over their common window.
#[derive(Clone, Debug, Default, Serialize)]
pub struct PairResult {
    pub gauge: String,
    pub x: f64,
    pub t0: f64,
    pub t1: f64,
    pub waves_run: usize,
    pub waves_reference: usize,
    /// Zero-up-crossing heights (m) and RUN's against REF's (H_run / H_ref − 1).
    pub height_run: f64,
    pub height_reference: f64,
    pub height_difference: f64,
    /// Twice the first harmonic at the imposed period (m), and the same ratio.
    pub harmonic_run: f64,
    pub harmonic_reference: f64,
    pub harmonic_difference: f64,
    pub period_run: f64,
    pub period_reference: f64,
    /// RMS of η_run − η_ref over the window (REF interpolated at RUN's sample times), m.
    pub rms_difference: f64,
}

/// The statistics of two zeroed records over [t0, t1]; None when either has no whole wave.
pub fn pair_stats(
    gauge: &str,
    x: f64,
    run: &[(f64, f64)],
    reference: &[(f64, f64)],
    t0: f64,
    t1: f64,
    omega: f64,
) -> Option<PairResult> {
    let a = zero_crossing(run, t0, t1)?;
    let b = zero_crossing(reference, t0, t1)?;
    let amp = |s: &[(f64, f64)]| harmonic(s, t0, t1, omega).map(|z| 2.0 * z.0.hypot(z.1));
    let (ha, hb) = (amp(run)?, amp(reference)?);
    let diffs: Vec<f64> = run
        .iter()
        .filter(|p| p.0 >= t0 && p.0 <= t1)
        .filter_map(|p| interpolate(reference, p.0).map(|r| p.1 - r))
        .collect();
    if diffs.is_empty() {
        return None;
    }
    let rms = (diffs.iter().map(|d| d * d).sum::<f64>() / diffs.len() as f64).sqrt();
    Some(PairResult {
        gauge: gauge.to_string(),
        x,
        t0,
        t1,
        waves_run: a.waves,
        waves_reference: b.waves,
        height_run: a.height,
        height_reference: b.height,
        height_difference: a.height / b.height - 1.0,
        harmonic_run: ha,
        harmonic_reference: hb,
        harmonic_difference: ha / hb - 1.0,
        period_run: a.period,
        period_reference: b.period,
        rms_difference: rms,
    })
}

/// Linear interpolation of a time series sorted in t; None outside its span.
fn interpolate(s: &[(f64, f64)], t: f64) -> Option<f64> {
    let i = s.partition_point(|p| p.0 < t);
    if i == 0 {
        return (s.first()?.0 == t).then(|| s[0].1);
    }
    let (p, q) = (s[i - 1], *s.get(i)?);
    let w = if q.0 > p.0 {
        (t - p.0) / (q.0 - p.0)
    } else {
        0.0
    };
    Some(p.1 + w * (q.1 - p.1))
}

fn load(dir: &Path) -> Result<Scene, String> {
    scenarios::validate::load(&dir.join("scene.json"))
        .map_err(|e| format!("{}: {e}", dir.display()))
}

/// Compares every elevation gauge the two runs share (same name, same x) and writes
/// `compare/against.json`, `compare/against.md` and `compare/NAME_against.png` into RUN.
pub fn against(run: &Path, reference: &Path) -> Result<Vec<PairResult>, String> {
    let (sa, sb) = (load(run)?, load(reference)?);
    let (ia, ib) = match (&sa.inlet, &sb.inlet) {
        (Some(a), Some(b)) => (a, b),
        _ => return Err("compare waves --against: both runs need an inlet".into()),
    };
    if ia.wave != ib.wave || ia.x != ib.x || ia.ramp != ib.ramp {
        return Err(format!(
            "compare waves --against: inlet.wave, inlet.x and inlet.ramp must be the same in both runs \
             (one wave in two flumes); got {:?} at x = {}, ramp {} against {:?} at x = {}, ramp {}",
            ia.wave, ia.x, ia.ramp, ib.wave, ib.x, ib.ramp
        ));
    }
    let WaveSpec::Regular { period, .. } = ia.wave else {
        return Err("compare waves --against: needs a regular inlet wave".into());
    };
    let g = sa.physics.g_abs();
    let wave = target_model(ia, g)
        .map_err(|e| e.to_string())?
        .ok_or("compare waves --against: the inlet makes no wave (still)")?;
    let k = dispersion::wavenumber_from_period(period, wave.depth(), g);
    let cg = dispersion::group_speed(k, wave.depth(), g);
    let omega = std::f64::consts::TAU / period;
    // Every shared gauge is checked and read before anything is written: a refusal leaves
    // no plots and no folder.
    let ref_gauges = elevation_gauges(&sb);
    let mut shared = vec![];
    for (name, x) in elevation_gauges(&sa) {
        let Some((_, xb)) = ref_gauges.iter().find(|(n, _)| *n == name) else {
            continue;
        };
        if (xb - x).abs() > 1e-9 {
            return Err(format!(
                "compare waves --against: gauge `{name}` is at x = {x} m in the run and {xb} m in the reference"
            ));
        }
        let series = |dir: &Path| gauge_series(dir, &name, 1).map(|s| zeroed(s).0);
        let (a, b) = (series(run)?, series(reference)?);
        shared.push((name, x, a, b));
    }
    // The same start as `compare waves` (ramp, front at the group speed, one period).
    let start = |x: f64| ia.ramp + (x - ia.x) / cg + period;
    let end = |s: &[(f64, f64)]| s.last().map_or(0.0, |p| p.0);
    let compared: Vec<_> = shared
        .iter()
        .filter_map(|(name, x, a, b)| {
            let t1 = end(a).min(end(b));
            pair_stats(name, *x, a, b, start(*x), t1, omega).map(|r| (r, a, b))
        })
        .collect();
    if compared.is_empty() {
        return Err(
            "compare waves --against: no elevation gauge shared by name and x has whole waves in both runs"
                .into(),
        );
    }
    let out = run.join("compare");
    std::fs::create_dir_all(&out).map_err(|e| e.to_string())?;
    let (la, lb) = (
        format!("{} (run)", sa.name),
        format!("{} (reference)", sb.name),
    );
    let mut results = vec![];
    for (r, a, b) in compared {
        let (name, x) = (&r.gauge, r.x);
        let theory: Vec<(f64, f64)> = a
            .iter()
            .filter(|p| p.0 >= start(x))
            .map(|p| (p.0, wave.elevation(x, 0.0, p.0)))
            .collect();
        plot::lines(
            &out.join(format!("{name}_against.png")),
            &format!("surface elevation at {name}, x = {x} m"),
            "time (s)",
            "elevation (m)",
            &[
                Series::line("theory (no ramp)", &theory),
                Series::line(&lb, b),
                Series::line(&la, a),
            ],
        )?;
        results.push(r);
    }
    let md = markdown(&sa.name, &sb.name, &results);
    std::fs::write(
        out.join("against.json"),
        serde_json::to_string_pretty(&results).expect("pair results serialise"),
    )
    .map_err(|e| e.to_string())?;
    std::fs::write(out.join("against.md"), &md).map_err(|e| e.to_string())?;
    Ok(results)
}

pub fn markdown(run: &str, reference: &str, rs: &[PairResult]) -> String {
    let mut md = format!(
        "`{run}` against `{reference}`, gauge by gauge over the same window.\n\n\
         | gauge | x (m) | window (s) | waves | H run (m) | H ref (m) | ΔH | first harmonic run / ref (m) | Δ first h. | T run / ref (s) | RMS η difference (mm) |\n\
         |---|---|---|---|---|---|---|---|---|---|---|\n"
    );
    for r in rs {
        md += &format!(
            "| {} | {:.3} | {:.1}–{:.1} | {}/{} | {:.4} | {:.4} | {:+.1}% | {:.4} / {:.4} | {:+.1}% | {:.4} / {:.4} | {:.2} |\n",
            r.gauge,
            r.x,
            r.t0,
            r.t1,
            r.waves_run,
            r.waves_reference,
            r.height_run,
            r.height_reference,
            100.0 * r.height_difference,
            r.harmonic_run,
            r.harmonic_reference,
            100.0 * r.harmonic_difference,
            r.period_run,
            r.period_reference,
            1000.0 * r.rms_difference
        );
    }
    md
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sine(h: f64, phase: f64, omega: f64) -> Vec<(f64, f64)> {
        (0..=2400)
            .map(|i| {
                let t = i as f64 * 0.005;
                (t, 0.5 * h * (omega * t + phase).sin())
            })
            .collect()
    }

    #[test]
    fn two_sines_differ_by_their_heights_and_their_rms() {
        let omega = std::f64::consts::TAU / 1.2;
        // A reference sampled on a coarser, offset grid: the run's times fall between its samples.
        let reference: Vec<(f64, f64)> = (0..=1199)
            .map(|i| {
                let t = 0.003 + i as f64 * 0.01;
                (t, 0.05 * (omega * t).sin())
            })
            .collect();
        let run = sine(0.103, 0.0, omega);
        let r = pair_stats("g", 1.0, &run, &reference, 1.0, 11.0, omega).unwrap();
        assert!((r.height_difference - 0.03).abs() < 2e-3, "{r:?}");
        assert!((r.harmonic_difference - 0.03).abs() < 1e-3, "{r:?}");
        // In phase: the difference is a sine of amplitude 1.5 mm, RMS 1.5/√2 mm.
        let expect = 0.0015 / 2f64.sqrt();
        assert!((r.rms_difference - expect).abs() < 0.02 * expect, "{r:?}");
        assert!((r.period_run - r.period_reference).abs() < 2e-3, "{r:?}");
        // Out of phase by a quarter period: the same heights, an RMS near the amplitude.
        let late = sine(0.1, -std::f64::consts::FRAC_PI_2, omega);
        let q = pair_stats("g", 1.0, &late, &reference, 1.0, 11.0, omega).unwrap();
        assert!(q.harmonic_difference.abs() < 1e-3, "{q:?}");
        assert!((q.rms_difference - 0.05).abs() < 1e-3, "{q:?}");
    }

    #[test]
    fn no_whole_wave_gives_no_result() {
        let omega = std::f64::consts::TAU / 1.2;
        let a = sine(0.1, 0.0, omega);
        assert!(pair_stats("g", 1.0, &a, &a, 11.5, 12.0, omega).is_none());
    }

    #[test]
    fn interpolation_stays_inside_the_record() {
        let s = [(0.0, 0.0), (1.0, 2.0)];
        assert_eq!(interpolate(&s, 0.25), Some(0.5));
        assert_eq!(interpolate(&s, 0.0), Some(0.0));
        assert_eq!(interpolate(&s, 1.0), Some(2.0));
        assert_eq!(interpolate(&s, 1.5), None);
        assert_eq!(interpolate(&s, -0.1), None);
    }
}
