//! `spindrift compare waves RUN_DIR`: a finished wave run against the theory its inlet was
//! driven by (docs/waves.md). Regular waves: zero-up-crossing height and period at each
//! elevation gauge, the mean-level drift, and the two-gauge reflection; focused groups: the
//! crest at the gauge nearest the focus and the velocity profile at the time of the highest
//! elevation. Writes compare/waves.json, compare/waves.md and PNG plots.

use crate::compare::gauge_series;
use crate::plot::{self, Series};
use crate::wave_analysis::{harmonic, reflection_two_gauge, zero_crossing};
use scenarios::inflow::target_model;
use scenarios::scene::{Gauge, Scene};
use scenarios::scene_open::{Inlet, WaveSpec};
use serde::Serialize;
use std::path::Path;
use waves::{dispersion, WaveModel};

/// A volume gauge's mean depth over whole waves against its reading at t = 0.
#[derive(Clone, Debug, Default, Serialize)]
pub struct LevelResult {
    pub gauge: String,
    pub x_min: f64,
    pub x_max: f64,
    /// Analysis window (s): from the front's passage over the strip, whole periods.
    pub t0: f64,
    pub t1: f64,
    /// Mean depth over the window minus the depth at t = 0 (m).
    pub drift: f64,
    /// The mean over each whole period of the window, against the depth at t = 0 (m).
    pub period_means: Vec<f64>,
}

impl LevelResult {
    /// The drift across the window: the mean of its later half of periods minus that of its
    /// earlier half (m; zero with fewer than two periods).
    pub fn half_change(&self) -> f64 {
        let n = self.period_means.len() / 2;
        if n == 0 {
            return 0.0;
        }
        let m = |s: &[f64]| s.iter().sum::<f64>() / s.len() as f64;
        m(&self.period_means[self.period_means.len() - n..]) - m(&self.period_means[..n])
    }
}

#[derive(Clone, Debug, Default, Serialize)]
pub struct GaugeResult {
    pub gauge: String,
    pub x: f64,
    /// Analysis window (s).
    pub t0: f64,
    pub t1: f64,
    pub waves: usize,
    pub height: f64,
    pub height_target: f64,
    pub height_error: f64,
    pub period: f64,
    pub period_error: f64,
    /// Twice the amplitude of the first harmonic at the imposed period, over the window's
    /// whole periods. For a second-order Stokes wave crest-to-trough is exactly this, and
    /// unlike the zero-crossing height it is not moved by noise that adds crossings.
    pub height_harmonic: f64,
    pub height_harmonic_error: f64,
    /// Mean level over the window minus the gauge's still-water reading at t = 0 (m).
    pub mean_drift: f64,
}

#[derive(Clone, Debug, Default, Serialize)]
pub struct FocusResult {
    pub gauge: String,
    pub x: f64,
    pub crest_sph: f64,
    pub crest_theory: f64,
    pub crest_error: f64,
    pub time_sph: f64,
    pub time_theory: f64,
    pub time_error: f64,
}

#[derive(Clone, Debug, Default, Serialize)]
pub struct ProfileResult {
    pub gauge: String,
    pub time: f64,
    /// max |u_SPH − u_theory| over the water column / max |u_theory|.
    pub max_error: f64,
    /// RMS of the same difference / max |u_theory|.
    pub rms_error: f64,
    pub points: usize,
}

#[derive(Clone, Debug, Default, Serialize)]
pub struct WaveReport {
    pub scene: String,
    pub dp: f64,
    pub regular: Vec<GaugeResult>,
    /// Regular waves: the volume gauges' mean level.
    pub levels: Vec<LevelResult>,
    /// K_r from the gauge pair nearest L/4 apart upstream of any damping zone.
    pub reflection: Option<(String, String, f64)>,
    pub focus: Option<FocusResult>,
    /// Focused groups: the highest crest at every elevation gauge against the theory's at
    /// the same x, upstream to downstream, to show where along the flume the SPH group
    /// departs from the theory (generation, propagation or focusing).
    pub track: Vec<FocusResult>,
    pub profiles: Vec<ProfileResult>,
}

pub(crate) fn elevation_gauges(s: &Scene) -> Vec<(String, f64)> {
    s.gauges
        .iter()
        .filter_map(|g| match g {
            Gauge::Elevation { name, x, .. } => Some((name.clone(), *x)),
            _ => None,
        })
        .collect()
}

/// Zeroes a gauge on its still-water reading: the gauge's threshold puts a resting surface
/// a fraction of dp off the lattice top, the same at every time.
pub(crate) fn zeroed(sim: Vec<(f64, f64)>) -> (Vec<(f64, f64)>, f64) {
    let z0 = sim.first().map_or(0.0, |p| p.1);
    (sim.into_iter().map(|p| (p.0, p.1 - z0)).collect(), z0)
}

/// What every part of the analysis reads: the run, its scene, the inlet and its theory.
struct WaveRun<'a> {
    dir: &'a Path,
    scene: &'a Scene,
    inlet: &'a Inlet,
    wave: &'a dyn WaveModel,
    /// Where the plots go.
    out: &'a Path,
}

/// A regular wave's gauge record, zeroed, with the start of its analysis window.
struct Record {
    name: String,
    x: f64,
    sim: Vec<(f64, f64)>,
    t0: f64,
}

/// The regular wave's dispersion at the inlet's depth.
struct Regular {
    height: f64,
    period: f64,
    k: f64,
    cg: f64,
    omega: f64,
}

pub fn analyse(run: &Path) -> Result<WaveReport, String> {
    let scene = scenarios::validate::load(&run.join("scene.json")).map_err(|e| e.to_string())?;
    let inlet = scene
        .inlet
        .as_ref()
        .ok_or("compare waves: the scene has no inlet")?;
    let g = scene.physics.g_abs();
    let wave = target_model(inlet, g)
        .map_err(|e| e.to_string())?
        .ok_or("compare waves: the inlet makes no wave (still)")?;
    let depth = wave.depth();
    let out = run.join("compare");
    std::fs::create_dir_all(&out).map_err(|e| e.to_string())?;
    let mut rep = WaveReport {
        scene: scene.name.clone(),
        dp: scene.dp,
        ..Default::default()
    };
    let ctx = WaveRun {
        dir: run,
        scene: &scene,
        inlet,
        wave: &*wave,
        out: &out,
    };
    match &inlet.wave {
        WaveSpec::Regular { height, period, .. } => {
            let k = dispersion::wavenumber_from_period(*period, depth, g);
            let reg = Regular {
                height: *height,
                period: *period,
                k,
                cg: dispersion::group_speed(k, depth, g),
                omega: std::f64::consts::TAU / period,
            };
            analyse_regular(&ctx, &reg, &mut rep)?;
        }
        WaveSpec::Focused { focus_x, .. } => analyse_focused(&ctx, *focus_x, &mut rep)?,
        _ => return Err("compare waves: needs a regular or focused inlet wave".into()),
    }
    std::fs::write(
        out.join("waves.json"),
        serde_json::to_string_pretty(&rep).expect("report serialises"),
    )
    .map_err(|e| e.to_string())?;
    std::fs::write(out.join("waves.md"), markdown(&rep)).map_err(|e| e.to_string())?;
    Ok(rep)
}

/// Regular waves: the volume gauges' level, each elevation gauge's height and period, and
/// the reflection from the gauge pair nearest a quarter wavelength apart.
fn analyse_regular(run: &WaveRun, reg: &Regular, rep: &mut WaveReport) -> Result<(), String> {
    let damp_start = run
        .scene
        .damping
        .iter()
        .map(|d| d.x0.min(d.x1))
        .fold(f64::INFINITY, f64::min);
    rep.levels = level_results(run, reg)?;
    let mut records = vec![];
    for (name, x) in &elevation_gauges(run.scene) {
        let (result, record) = regular_gauge(run, reg, name, *x)?;
        rep.regular.extend(result);
        records.push(record);
    }
    rep.reflection = reflection(run.inlet, reg, &records, damp_start);
    Ok(())
}

/// Every volume gauge's mean level over whole periods once the front has passed it.
fn level_results(run: &WaveRun, reg: &Regular) -> Result<Vec<LevelResult>, String> {
    let (inlet, period) = (run.inlet, reg.period);
    let mut levels = vec![];
    for g in &run.scene.gauges {
        if let Gauge::Volume { name, x_min, x_max } = g {
            let (sim, _) = zeroed(gauge_series(run.dir, name, 1)?);
            let t_end = sim.last().map_or(0.0, |p| p.0);
            let t0 = inlet.ramp + (x_max - inlet.x) / reg.cg + period;
            let t1 = t0 + ((t_end - t0) / period).floor() * period;
            let periods = ((t1 - t0) / period).round() as usize;
            let period_means = (0..periods)
                .filter_map(|n| {
                    let a = t0 + n as f64 * period;
                    mean(sim.iter().filter(|p| p.0 >= a && p.0 < a + period))
                })
                .collect();
            if let Some(drift) = mean(sim.iter().filter(|p| p.0 >= t0 && p.0 < t1)) {
                levels.push(LevelResult {
                    gauge: name.clone(),
                    x_min: *x_min,
                    x_max: *x_max,
                    t0,
                    t1,
                    drift,
                    period_means,
                });
            }
        }
    }
    Ok(levels)
}

/// One elevation gauge under a regular wave: its height and period (None without a whole
/// wave in the window), its plot against the theory, and its record for the reflection.
fn regular_gauge(
    run: &WaveRun,
    reg: &Regular,
    name: &str,
    x: f64,
) -> Result<(Option<GaugeResult>, Record), String> {
    let (height, period) = (reg.height, reg.period);
    let (sim, _) = zeroed(gauge_series(run.dir, name, 1)?);
    let t_end = sim.last().map_or(0.0, |p| p.0);
    // After the ramp and the front (which travels at the group speed) have
    // passed, plus one period for the front's own spread.
    let t0 = run.inlet.ramp + (x - run.inlet.x) / reg.cg + period;
    let result = zero_crossing(&sim, t0, t_end).map(|st| {
        let h1 = harmonic(&sim, t0, t_end, reg.omega).map_or(f64::NAN, |z| 2.0 * z.0.hypot(z.1));
        GaugeResult {
            gauge: name.to_string(),
            x,
            t0,
            t1: t_end,
            waves: st.waves,
            height: st.height,
            height_target: height,
            height_error: st.height / height - 1.0,
            period: st.period,
            period_error: st.period / period - 1.0,
            height_harmonic: h1,
            height_harmonic_error: h1 / height - 1.0,
            mean_drift: st.mean,
        }
    });
    let theory: Vec<(f64, f64)> = sim
        .iter()
        .filter(|p| p.0 >= t0)
        .map(|p| (p.0, run.wave.elevation(x, 0.0, p.0)))
        .collect();
    plot_pair(run.out, name, &sim, &theory, "theory (no ramp)")?;
    let record = Record {
        name: name.to_string(),
        x,
        sim,
        t0,
    };
    Ok((result, record))
}

/// K_r from the gauge pair nearest L/4 apart, both upstream of the damping, over the time
/// the wave reflected at the damping can be back at them.
fn reflection(
    inlet: &Inlet,
    reg: &Regular,
    records: &[Record],
    damp_start: f64,
) -> Option<(String, String, f64)> {
    let (i, j) = quarter_wave_pair(records, reg.k, damp_start)?;
    let (a, b) = (&records[i], &records[j]);
    // Only once the wave reflected at the start of the damping can be back at the
    // gauges, and over at least three periods: an earlier window would report the
    // absence of a reflection that has not arrived yet.
    let back = inlet.ramp + (2.0 * damp_start.min(1e9) - a.x - inlet.x) / reg.cg;
    let t0 = a.t0.max(b.t0).max(back);
    let t1 = a.sim.last().map_or(0.0, |p| p.0);
    if t1 - t0 >= 3.0 * reg.period {
        let r = reflection_two_gauge(&a.sim, &b.sim, b.x - a.x, reg.k, reg.omega, t0, t1)?;
        return Some((a.name.clone(), b.name.clone(), r.coefficient));
    }
    None
}

/// The (upstream, downstream) records nearest a quarter wavelength apart, the downstream one
/// at or before `damp_start`.
fn quarter_wave_pair(records: &[Record], k: f64, damp_start: f64) -> Option<(usize, usize)> {
    let quarter = std::f64::consts::FRAC_PI_2 / k;
    let mut best: Option<(f64, usize, usize)> = None;
    for i in 0..records.len() {
        for j in 0..records.len() {
            let dx = records[j].x - records[i].x;
            if dx > 0.0 && records[j].x <= damp_start {
                let miss = (dx - quarter).abs();
                if best.is_none_or(|b| miss < b.0) {
                    best = Some((miss, i, j));
                }
            }
        }
    }
    best.map(|(_, i, j)| (i, j))
}

/// Focused groups: the crest along the flume, at the gauge nearest the focus, and the
/// velocity profiles at the theory's crest time.
fn analyse_focused(run: &WaveRun, focus_x: f64, rep: &mut WaveReport) -> Result<(), String> {
    let mut by_x = elevation_gauges(run.scene);
    by_x.sort_by(|a, b| a.1.total_cmp(&b.1));
    for (name, x) in &by_x {
        let (sim, _) = zeroed(gauge_series(run.dir, name, 1)?);
        let theory: Vec<(f64, f64)> = sim
            .iter()
            .map(|p| (p.0, run.wave.elevation(*x, 0.0, p.0)))
            .collect();
        rep.track.push(crest_against(name, *x, &sim, &theory));
        plot_pair(run.out, name, &sim, &theory, "second-order theory")?;
    }
    let f = rep
        .track
        .iter()
        .min_by(|a, b| (a.x - focus_x).abs().total_cmp(&(b.x - focus_x).abs()))
        .ok_or("compare waves: no elevation gauge")?
        .clone();
    let tt = f.time_theory;
    rep.focus = Some(f);
    for gauge in &run.scene.gauges {
        if let Gauge::Profile { name, x, y, .. } = gauge {
            if let Some(p) = profile_at_max(
                run.dir,
                name,
                run.wave,
                *x,
                *y,
                run.inlet.still_water_level,
                tt,
                run.out,
            )? {
                rep.profiles.push(p);
            }
        }
    }
    Ok(())
}

/// The highest crest of an SPH record against the theory's at the same gauge.
fn crest_against(name: &str, x: f64, sim: &[(f64, f64)], theory: &[(f64, f64)]) -> FocusResult {
    let peak = |s: &[(f64, f64)]| {
        s.iter().copied().fold(
            (f64::NAN, f64::NEG_INFINITY),
            |m, p| if p.1 > m.1 { p } else { m },
        )
    };
    let (ts, cs) = peak(sim);
    let (tt, ct) = peak(theory);
    FocusResult {
        gauge: name.to_string(),
        x,
        crest_sph: cs,
        crest_theory: ct,
        crest_error: cs / ct - 1.0,
        time_sph: ts,
        time_theory: tt,
        time_error: ts - tt,
    }
}

fn plot_pair(
    out: &Path,
    name: &str,
    sim: &[(f64, f64)],
    theory: &[(f64, f64)],
    what: &str,
) -> Result<(), String> {
    plot::lines(
        &out.join(format!("{name}.png")),
        &format!("surface elevation at {name}"),
        "time (s)",
        "elevation (m)",
        &[
            Series::line(what, theory),
            Series::line("Spindrift SPH", sim),
        ],
    )
}

/// The SPH profile captured at the gauge's highest elevation against the theory profile at
/// the theory's own crest time (each wave at its crest).
#[allow(clippy::too_many_arguments)]
fn profile_at_max(
    run: &Path,
    name: &str,
    wave: &dyn WaveModel,
    x: f64,
    y: f64,
    swl: f64,
    t_theory: f64,
    out: &Path,
) -> Result<Option<ProfileResult>, String> {
    let path = run.join("gauges").join(format!("{name}_profile.csv"));
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let Some(block) = text.split("# at the maximum").nth(1) else {
        return Ok(None);
    };
    let rows: Vec<Vec<f64>> = block
        .lines()
        .skip(1)
        .filter_map(|l| l.split(',').map(|v| v.trim().parse().ok()).collect())
        .collect();
    if rows.is_empty() {
        return Ok(None);
    }
    let eta = wave.elevation(x, y, t_theory);
    let sph: Vec<(f64, f64)> = rows.iter().map(|r| (r[2], r[1] - swl)).collect();
    let theory: Vec<(f64, f64)> = (0..=100)
        .map(|i| {
            let z = -wave.depth() + (eta + wave.depth()) * i as f64 / 100.0;
            (wave.velocity(x, y, z, t_theory)[0], z)
        })
        .collect();
    let umax = theory.iter().map(|p| p.0.abs()).fold(0.0, f64::max);
    let errs: Vec<f64> = sph
        .iter()
        .filter(|p| p.1 <= eta)
        .map(|p| (p.0 - wave.velocity(x, y, p.1, t_theory)[0]).abs() / umax)
        .collect();
    plot::lines(
        &out.join(format!("profile_{name}.png")),
        &format!("u at the crest, x = {x} m"),
        "u (m/s)",
        "z above still water (m)",
        &[
            Series::line("second-order theory", &theory),
            Series::dots("Spindrift SPH", &sph),
        ],
    )?;
    Ok(Some(ProfileResult {
        gauge: name.into(),
        time: rows[0][0],
        max_error: errs.iter().copied().fold(0.0, f64::max),
        rms_error: (errs.iter().map(|e| e * e).sum::<f64>() / errs.len().max(1) as f64).sqrt(),
        points: errs.len(),
    }))
}

pub fn markdown(r: &WaveReport) -> String {
    let mut md = format!("Scene `{}`, dp = {} m.\n\n", r.scene, r.dp);
    if !r.regular.is_empty() {
        md += "| gauge | x (m) | window (s) | waves | H (m) | H error | H, first harmonic | T (s) | T error | mean drift (mm) |\n|---|---|---|---|---|---|---|---|---|---|\n";
        for g in &r.regular {
            md += &format!(
                "| {} | {:.3} | {:.1}–{:.1} | {} | {:.4} | {:+.1}% | {:+.1}% | {:.4} | {:+.2}% | {:+.2} |\n",
                g.gauge,
                g.x,
                g.t0,
                g.t1,
                g.waves,
                g.height,
                100.0 * g.height_error,
                100.0 * g.height_harmonic_error,
                g.period,
                100.0 * g.period_error,
                1000.0 * g.mean_drift
            );
        }
    }
    for l in &r.levels {
        md += &format!(
            "\nMean level from the water volume over x = {:.2}–{:.2} m ({}), {:.1}–{:.1} s: {:+.2} mm; over its {} periods the later half against the earlier {:+.2} mm (period means {} mm)\n",
            l.x_min,
            l.x_max,
            l.gauge,
            l.t0,
            l.t1,
            1000.0 * l.drift,
            l.period_means.len(),
            1000.0 * l.half_change(),
            l.period_means
                .iter()
                .map(|m| format!("{:+.1}", 1000.0 * m))
                .collect::<Vec<_>>()
                .join(" ")
        );
    }
    if let Some((a, b, k)) = &r.reflection {
        md += &format!(
            "\nReflection (Goda and Suzuki, gauges {a} and {b}): K_r = {:.3}\n",
            k
        );
    }
    if let Some(f) = &r.focus {
        md += &format!(
            "\nFocus gauge {} (x = {} m): crest {:.4} m SPH against {:.4} m theory ({:+.1}%), at t = {:.3} s against {:.3} s ({:+.3} s)\n",
            f.gauge, f.x, f.crest_sph, f.crest_theory, 100.0 * f.crest_error, f.time_sph, f.time_theory, f.time_error
        );
    }
    if r.track.len() > 1 {
        md += "\n| gauge | x (m) | crest SPH (m) | crest theory (m) | error | t SPH (s) | t theory (s) |\n|---|---|---|---|---|---|---|\n";
        for f in &r.track {
            md += &format!(
                "| {} | {:.2} | {:.4} | {:.4} | {:+.1}% | {:.3} | {:.3} |\n",
                f.gauge,
                f.x,
                f.crest_sph,
                f.crest_theory,
                100.0 * f.crest_error,
                f.time_sph,
                f.time_theory
            );
        }
    }
    for p in &r.profiles {
        md += &format!(
            "\nProfile {} at t = {:.3} s: max |Δu| / u_max = {:.1}%, RMS {:.1}% over {} points\n",
            p.gauge,
            p.time,
            100.0 * p.max_error,
            100.0 * p.rms_error,
            p.points
        );
    }
    md
}

/// Mean of the values of (t, value) points; None when there are none.
fn mean<'a>(points: impl Iterator<Item = &'a (f64, f64)>) -> Option<f64> {
    let (n, sum) = points.fold((0usize, 0.0), |(n, s), p| (n + 1, s + p.1));
    (n > 0).then(|| sum / n as f64)
}
