//! `spindrift study focus SCENE`: iterative focusing of a focused-group inlet, so that the
//! group the SPH flume carries focuses at (x_f, t_f) with the target's crest.
//!
//! The paper drove its inlet from a fully nonlinear model focused iteratively (Yang et al.
//! 2024, Section 3.2); a flume that dissipates and disperses its components otherwise misses
//! the focus. The correction is linear and spectral, as laboratory wavemakers are focused
//! (e.g. Chaplin 1996; Fernández et al. 2014): η at the gauge nearest x_f is compared with
//! the target (the uncorrected second-order group, `inflow::target_model`) through their
//! Fourier transforms in one Hann window about t_f. At each component's frequency inside the
//! band that holds the target's energy, the ratio H = SPH / target divides that component's
//! input amplitude by |H| and shifts its phase by −arg H. Outside the band the end values
//! hold (a component with no energy cannot be measured).

use crate::compare::gauge_series;
use crate::compare_waves::{analyse, FocusResult};
use scenarios::build::build;
use scenarios::inflow::{focused_group, target_model};
use scenarios::runner::{run_shown, RunOptions};
use scenarios::scene::{Gauge, Scene};
use scenarios::scene_open::WaveSpec;
use scenarios::summary::Summary;
use std::fmt::Write as _;
use std::path::Path;

/// Components whose target transform is below this fraction of the largest are not
/// corrected: their measured ratio is noise.
const BAND: f64 = 0.05;
/// Limits of the cumulative gain: beyond them the flume is not the problem the correction
/// can solve (a component that has vanished, or a gauge that misreads).
const GAIN_LIMITS: [f64; 2] = [0.5, 2.0];

/// One run of the iteration.
#[derive(Clone, Debug)]
pub struct Iteration {
    pub index: usize,
    pub focus: FocusResult,
    /// Range of the gains and phase shifts (rad) this run's input carried.
    pub gain: [f64; 2],
    pub phase: [f64; 2],
    pub wall_s: f64,
}

/// The focus window: t_f ± `window` seconds. The run goes to its end.
pub struct Options {
    pub dp: Option<f64>,
    pub iterations: usize,
    pub window: f64,
    /// Fraction of the measured correction applied each iteration (0 < relax ≤ 1): 1 takes
    /// the whole ratio, which overshoots where the flume's response to a component depends
    /// on the others (steep groups); less converges slower but steadier.
    pub relax: f64,
}

/// Runs the scene `iterations + 1` times under `out/iter_<k>/`, correcting its input after
/// each run, and writes `focus.md` and `scene_focused.json` (the scene of the best run).
pub fn study(scene: &Scene, o: &Options, out: &Path) -> Result<Vec<Iteration>, String> {
    let (focus_x, focus_t) = match scene.inlet.as_ref().map(|i| &i.wave) {
        Some(WaveSpec::Focused {
            focus_x, focus_t, ..
        }) => (*focus_x, *focus_t),
        _ => return Err("study focus: the scene's inlet must make a focused group".into()),
    };
    if !(o.relax > 0.0 && o.relax <= 1.0) {
        return Err(format!(
            "--relax: {} is not allowed; allowed: 0 < relax ≤ 1",
            o.relax
        ));
    }
    if !(o.window > 0.0 && o.window.is_finite()) {
        return Err(format!("--window: {} s (allowed: > 0)", o.window));
    }
    let t0 = focus_t - o.window;
    if t0 < scene.inlet.as_ref().map_or(0.0, |i| i.ramp) {
        return Err(format!(
            "--window: {} s reaches back to t = {t0} s, before the inlet ramp ends (allowed: at most {} s)",
            o.window,
            focus_t - scene.inlet.as_ref().map_or(0.0, |i| i.ramp)
        ));
    }
    let gauge = nearest_gauge(scene, focus_x)
        .ok_or("study focus: the scene needs an elevation gauge near the focus")?;
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut current = scene.clone();
    let mut done: Vec<(Iteration, Scene)> = vec![];
    for k in 0..=o.iterations {
        let dir = out.join(format!("iter_{k}"));
        let summary = match finished_run(&current, o.dp, focus_t + o.window, &dir) {
            Some(s) => {
                eprintln!("study focus: iteration {k} read from {}", dir.display());
                s
            }
            None => {
                let b = build(&current, o.dp).map_err(|e| e.to_string())?;
                eprintln!("study focus: iteration {k} -> {}", dir.display());
                let opts = RunOptions {
                    out: dir.clone(),
                    until: Some(focus_t + o.window),
                    vtk: false,
                };
                run_shown(b, None, &opts, true)
                    .map_err(|e| e.to_string())?
                    .summary
            }
        };
        if let Some(e) = &summary.error {
            return Err(format!("iteration {k} went unstable: {e}"));
        }
        let rep = analyse(&dir)?;
        let focus = rep
            .focus
            .ok_or("study focus: no focus gauge in the report")?;
        let nodes = correction_of(&current).to_vec();
        let span = |i: usize, d: f64| {
            nodes
                .iter()
                .fold([d, d], |m, n| [m[0].min(n[i]), m[1].max(n[i])])
        };
        let it = Iteration {
            index: k,
            focus,
            gain: span(1, 1.0),
            phase: span(2, 0.0),
            wall_s: summary.wall_time_s,
        };
        eprintln!(
            "study focus: iteration {k}: crest {:+.1}%, time {:+.3} s",
            100.0 * it.focus.crest_error,
            it.focus.time_error
        );
        let next = corrected(&current, &dir, &gauge, [t0, focus_t + o.window], o.relax)?;
        done.push((it, current));
        current = next;
    }
    let best = done
        .iter()
        .min_by(|a, b| {
            a.0.focus
                .crest_error
                .abs()
                .total_cmp(&b.0.focus.crest_error.abs())
        })
        .expect("at least one run");
    // The correction holds only at the dp it was measured at, so the scene carries that dp.
    let mut best_scene = best.1.clone();
    best_scene.dp = o.dp.unwrap_or(scene.dp);
    let json = serde_json::to_string_pretty(&best_scene).expect("a scene serialises");
    std::fs::write(out.join("scene_focused.json"), json).map_err(|e| e.to_string())?;
    let best = best.0.index;
    let its: Vec<Iteration> = done.into_iter().map(|d| d.0).collect();
    std::fs::write(out.join("focus.md"), markdown(scene, &its, best)).map_err(|e| e.to_string())?;
    Ok(its)
}

fn nearest_gauge(scene: &Scene, x_f: f64) -> Option<String> {
    scene
        .gauges
        .iter()
        .filter_map(|g| match g {
            Gauge::Elevation { name, x, .. } => Some((name.clone(), (x - x_f).abs())),
            _ => None,
        })
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|g| g.0)
}

/// The summary of a finished run of `scene` (at `dp`, to `until` or beyond) in `dir`, so that
/// an interrupted or extended study (another --relax or more iterations) reruns only what
/// changed.
fn finished_run(scene: &Scene, dp: Option<f64>, until: f64, dir: &Path) -> Option<Summary> {
    let mut resolved = scene.clone();
    if let Some(dp) = dp {
        resolved.dp = dp;
    }
    if !super::cylinder::run_state(&resolved, dir).1 {
        return None;
    }
    let s = super::cylinder::read_summary(dir).ok()?;
    // A run stopped early by an instability also leaves a summary; so does a run of a
    // narrower window.
    (s.error.is_none() && s.end_time >= until - 1e-9).then_some(s)
}

fn correction_of(scene: &Scene) -> &[[f64; 3]] {
    scene.inlet.as_ref().map_or(&[], |i| i.wave.correction())
}

/// The scene with its correction updated from the run in `dir`.
fn corrected(
    scene: &Scene,
    dir: &Path,
    gauge: &str,
    window: [f64; 2],
    relax: f64,
) -> Result<Scene, String> {
    let inlet = scene.inlet.as_ref().expect("checked");
    let g = scene.physics.g_abs();
    let target = target_model(inlet, g)
        .map_err(|e| e.to_string())?
        .expect("a focused group");
    let x = scene
        .gauges
        .iter()
        .find_map(|gg| match gg {
            Gauge::Elevation { name, x, .. } if name == gauge => Some(*x),
            _ => None,
        })
        .expect("the gauge exists");
    let raw = gauge_series(dir, gauge, 1)?;
    let z0 = raw.first().map_or(0.0, |p| p.1);
    let sim: Vec<(f64, f64)> = raw.iter().map(|p| (p.0, p.1 - z0)).collect();
    let tgt: Vec<(f64, f64)> = sim
        .iter()
        .map(|p| (p.0, target.elevation(x, 0.0, p.0)))
        .collect();
    let omegas = component_omegas(scene)?;
    let old = correction_of(scene);
    let nodes = update(old, &omegas, &sim, &tgt, window, relax);
    let mut next = scene.clone();
    if let Some(WaveSpec::Focused { correction, .. }) = next.inlet.as_mut().map(|i| &mut i.wave) {
        *correction = nodes;
    }
    Ok(next)
}

/// The component frequencies of the scene's group.
fn component_omegas(scene: &Scene) -> Result<Vec<f64>, String> {
    let inlet = scene.inlet.as_ref().expect("checked");
    let group = focused_group(inlet, scene.physics.g_abs(), false)
        .map_err(|e| e.to_string())?
        .expect("checked: a focused group");
    Ok(group
        .spectral()
        .components()
        .iter()
        .map(|c| c.omega)
        .collect())
}

/// New correction nodes at the in-band component frequencies: the old correction there,
/// divided by the measured transfer H = SPH / target raised to `relax`.
pub fn update(
    old: &[[f64; 3]],
    omegas: &[f64],
    sim: &[(f64, f64)],
    target: &[(f64, f64)],
    window: [f64; 2],
    relax: f64,
) -> Vec<[f64; 3]> {
    let s: Vec<[f64; 2]> = omegas.iter().map(|&w| transform(sim, w, window)).collect();
    let t: Vec<[f64; 2]> = omegas
        .iter()
        .map(|&w| transform(target, w, window))
        .collect();
    let mag = |c: [f64; 2]| c[0].hypot(c[1]);
    let peak = t.iter().map(|&c| mag(c)).fold(0.0, f64::max);
    let mut nodes = vec![];
    for (i, &w) in omegas.iter().enumerate() {
        if mag(t[i]) < BAND * peak || mag(s[i]) == 0.0 {
            continue;
        }
        // H = S / T as a complex ratio.
        let d = mag(t[i]).powi(2);
        let h = [
            (s[i][0] * t[i][0] + s[i][1] * t[i][1]) / d,
            (s[i][1] * t[i][0] - s[i][0] * t[i][1]) / d,
        ];
        let (g0, p0) = waves::focused::interpolate_correction(old, w);
        let gain = (g0 / mag(h).powf(relax)).clamp(GAIN_LIMITS[0], GAIN_LIMITS[1]);
        nodes.push([w, gain, p0 - relax * h[1].atan2(h[0])]);
    }
    nodes
}

/// ∫ η(t) w(t) e^{iωt} dt over the window (Hann), as (re, im). A component a cos(−ωt + ψ)
/// gives (a T_w / 4) e^{iψ} (the Hann window's mean is ½), so the ratio of two transforms
/// at ω is the ratio of their components there, up to the leakage of neighbouring
/// components through the window (the unit test measures it).
fn transform(series: &[(f64, f64)], omega: f64, window: [f64; 2]) -> [f64; 2] {
    let len = window[1] - window[0];
    let mut c = [0.0; 2];
    for p in series.windows(2) {
        let (t, v) = p[1];
        if t < window[0] || t > window[1] {
            continue;
        }
        let dt = t - p[0].0;
        let w = 0.5 - 0.5 * (std::f64::consts::TAU * (t - window[0]) / len).cos();
        c[0] += v * w * (omega * t).cos() * dt;
        c[1] += v * w * (omega * t).sin() * dt;
    }
    c
}

fn markdown(scene: &Scene, its: &[Iteration], best: usize) -> String {
    let mut md = format!(
        "Iterative focusing of `{}`: each run's crest at the focus gauge against the target \
         (second-order theory of the uncorrected group), and the correction its input carried.\n\n\
         | iteration | crest SPH (m) | crest target (m) | crest error | time error (s) | gain range | phase range (rad) | wall (s) |\n\
         |---|---|---|---|---|---|---|---|\n",
        scene.name
    );
    for it in its {
        let _ = writeln!(
            md,
            "| {} | {:.4} | {:.4} | {:+.1}% | {:+.3} | {:.2}–{:.2} | {:+.2}–{:+.2} | {:.0} |",
            it.index,
            it.focus.crest_sph,
            it.focus.crest_theory,
            100.0 * it.focus.crest_error,
            it.focus.time_error,
            it.gain[0],
            it.gain[1],
            it.phase[0],
            it.phase[1],
            it.wall_s
        );
    }
    let _ = writeln!(
        md,
        "\n`scene_focused.json` is the scene of iteration {best} (the smallest crest error)."
    );
    md
}

#[cfg(test)]
mod tests {
    use super::*;
    use waves::WaveModel;

    /// Reference: the transfer of a known linear filter. A record that is the target scaled
    /// by 0.8 and delayed by 0.05 s gives H = 0.8 e^{iω·0.05} at every frequency in the band,
    /// so the update must return gain 1/0.8 and phase shift ω·0.05 (up to the window's
    /// leakage, small for a record that covers the group).
    #[test]
    fn update_inverts_a_known_gain_and_delay() {
        let group = waves::FocusedGroup::builder(0.1, 1.2, 1.0)
            .order(waves::Order::Linear)
            .components(64)
            .focus(0.0, 6.0)
            .build()
            .unwrap();
        let ts: Vec<f64> = (0..1200).map(|i| i as f64 * 0.01).collect();
        let target: Vec<(f64, f64)> = ts
            .iter()
            .map(|&t| (t, group.elevation(0.0, 0.0, t)))
            .collect();
        let sim: Vec<(f64, f64)> = ts
            .iter()
            .map(|&t| (t, 0.8 * group.elevation(0.0, 0.0, t - 0.05)))
            .collect();
        let omegas: Vec<f64> = (0..64)
            .map(|i| (i as f64 + 0.5) * 2.0 * std::f64::consts::TAU / 1.2 / 64.0)
            .collect();
        let nodes = update(&[], &omegas, &sim, &target, [2.0, 10.0], 1.0);
        assert!(nodes.len() > 10, "{}", nodes.len());
        // The record lags: its input must lead, φ ← φ − ω τ. The window weighs the delayed
        // group a little less on its late side, so one update recovers 0.044 of the 0.05 s
        // (phase error up to 0.022 rad at the band's edges, measured); the next run measures
        // the rest, which is why the study iterates.
        for n in &nodes {
            assert!((n[1] - 1.25).abs() < 0.02, "{n:?}");
            assert!((n[2] + n[0] * 0.05).abs() < 0.03, "{n:?}");
        }
        // Applying it makes the target again: the second update is the identity.
        let again = update(&nodes, &omegas, &target, &target, [2.0, 10.0], 1.0);
        for (a, b) in again.iter().zip(&nodes) {
            assert!((a[1] - b[1]).abs() < 1e-9 && (a[2] - b[2]).abs() < 1e-9);
        }
        // A relaxed step takes that fraction of the log-gain and of the phase.
        let half = update(&[], &omegas, &sim, &target, [2.0, 10.0], 0.5);
        for (h, n) in half.iter().zip(&nodes) {
            assert!((h[1] - n[1].sqrt()).abs() < 1e-9, "{h:?} {n:?}");
            assert!((h[2] - 0.5 * n[2]).abs() < 1e-9, "{h:?} {n:?}");
        }
    }

    #[test]
    fn gains_are_clamped() {
        let s: Vec<(f64, f64)> = (0..800)
            .map(|i| {
                let t = i as f64 * 0.01;
                (t, 0.01 * (5.0 * t).cos())
            })
            .collect();
        let t: Vec<(f64, f64)> = s.iter().map(|p| (p.0, 100.0 * p.1)).collect();
        let nodes = update(&[], &[5.0], &s, &t, [0.0, 8.0], 1.0);
        assert_eq!(nodes[0][1], GAIN_LIMITS[1]);
    }
}
