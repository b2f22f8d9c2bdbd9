//! `spindrift study resolution SCENE --dp a,b,c`: one scene at several particle spacings, what
//! each costs (runtime, particles, steps) and what it buys (peak body force, gauge maxima,
//! each against the finest run): the trade a user makes with the resolution knob.

use crate::plot;
use scenarios::build::build;
use scenarios::runner::{run_shown, RunOptions, RunResult};
use scenarios::scene::Scene;
use std::fmt::Write as _;
use std::path::Path;

/// One run of the study.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    pub dp: f64,
    pub particles: usize,
    pub steps: u64,
    pub wall_s: f64,
    pub particle_steps_per_s: f64,
    /// (name, value): `BODY.fx_max` and `BODY.fz_mean_late` (mean over the second half; N,
    /// N/m in 2-D), and `GAUGE.max` (the gauge's unit).
    pub metrics: Vec<(String, f64)>,
    /// The run's error, if it went unstable (its metrics are then partial).
    pub error: Option<String>,
}

fn metrics(r: &RunResult) -> Vec<(String, f64)> {
    let mut m = vec![];
    for (name, rec) in &r.bodies {
        let fx = rec
            .iter()
            .map(|x| x.fluid.force.x)
            .fold(f64::NEG_INFINITY, f64::max);
        m.push((format!("{name}.fx_max"), fx));
        // A settled load (buoyancy, a weight on a spring) reads best as a late mean.
        let late: Vec<f64> = rec[rec.len() / 2..]
            .iter()
            .map(|x| x.fluid.force.z)
            .collect();
        let fz = late.iter().sum::<f64>() / late.len().max(1) as f64;
        m.push((format!("{name}.fz_mean_late"), fz));
    }
    for (name, s) in &r.gauges {
        let v = s
            .iter()
            .filter_map(|p| p.1.first().copied())
            .filter(|v| v.is_finite())
            .fold(f64::NEG_INFINITY, f64::max);
        m.push((format!("{name}.max"), v));
    }
    m
}

/// Runs `scene` at each dp (to `until` when given) under `out/dp_<dp>/`, and writes
/// `resolution.csv`, `resolution.md` and `resolution.png` into `out`.
pub fn study(
    scene: &Scene,
    dps: &[f64],
    until: Option<f64>,
    out: &Path,
) -> Result<Vec<Row>, String> {
    if dps.is_empty() {
        return Err("--dp: give at least one particle spacing".into());
    }
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut rows = vec![];
    for &dp in dps {
        let b = build(scene, Some(dp)).map_err(|e| e.to_string())?;
        let particles = b.state.particles.len();
        eprintln!(
            "study: {} at dp = {dp} m ({particles} particles)",
            scene.name
        );
        let opts = RunOptions {
            out: out.join(format!("dp_{dp}")),
            until,
            vtk: false,
        };
        let r = run_shown(b, None, &opts, true).map_err(|e| e.to_string())?;
        rows.push(Row {
            dp,
            particles,
            steps: r.summary.steps,
            wall_s: r.summary.wall_time_s,
            particle_steps_per_s: r.summary.particle_steps_per_s,
            metrics: metrics(&r),
            error: r.summary.error.clone(),
        });
    }
    write(&rows, scene, out)?;
    Ok(rows)
}

/// Relative change of each metric against the finest run (smallest dp), in per cent.
pub fn changes(rows: &[Row]) -> Vec<Vec<f64>> {
    let finest = rows
        .iter()
        .min_by(|a, b| a.dp.total_cmp(&b.dp))
        .expect("at least one row");
    rows.iter()
        .map(|r| {
            r.metrics
                .iter()
                .zip(&finest.metrics)
                .map(|(m, f)| 100.0 * (m.1 - f.1) / f.1.abs().max(1e-300))
                .collect()
        })
        .collect()
}

fn write(rows: &[Row], scene: &Scene, out: &Path) -> Result<(), String> {
    let ch = changes(rows);
    let names: Vec<&str> = rows[0].metrics.iter().map(|m| m.0.as_str()).collect();
    let mut csv = String::from("dp_m,particles,steps,wall_s,particle_steps_per_s");
    for n in &names {
        let _ = write!(csv, ",{n},{n}_change_pct");
    }
    csv.push('\n');
    let mut md = format!(
        "# Resolution study: {}\n\nChanges are against the finest run (dp = {} m).\n\n| dp (m) | particles | steps | runtime (s) | particle-steps/s |",
        scene.name,
        rows.iter().map(|r| r.dp).fold(f64::INFINITY, f64::min)
    );
    for n in &names {
        let _ = write!(md, " {n} | change |");
    }
    md += &format!("\n|{}\n", "---|".repeat(5 + 2 * names.len()));
    for (r, c) in rows.iter().zip(&ch) {
        let _ = write!(
            csv,
            "{},{},{},{:.3},{:.4e}",
            r.dp, r.particles, r.steps, r.wall_s, r.particle_steps_per_s
        );
        let _ = write!(
            md,
            "| {} | {} | {} | {:.1} | {:.3e} |",
            r.dp, r.particles, r.steps, r.wall_s, r.particle_steps_per_s
        );
        for (m, d) in r.metrics.iter().zip(c) {
            let _ = write!(csv, ",{:.6e},{:.3}", m.1, d);
            let _ = write!(md, " {:.4} | {:+.2}% |", m.1, d);
        }
        csv.push('\n');
        if let Some(e) = &r.error {
            let _ = write!(md, " stopped: {e}");
        }
        md.push('\n');
    }
    let io = |p: &Path, s: &str| std::fs::write(p, s).map_err(|e| format!("{}: {e}", p.display()));
    io(&out.join("resolution.csv"), &csv)?;
    io(&out.join("resolution.md"), &md)?;
    let pts: Vec<Vec<(f64, f64)>> = (0..names.len())
        .map(|k| {
            rows.iter()
                .zip(&ch)
                .map(|(r, c)| (r.wall_s, c[k].abs()))
                .collect()
        })
        .collect();
    let series: Vec<plot::Series> = names
        .iter()
        .zip(&pts)
        .map(|(n, p)| plot::Series::dots(n, p))
        .collect();
    plot::lines(
        &out.join("resolution.png"),
        &format!("{}: accuracy against cost", scene.name),
        "runtime (s)",
        "|change against the finest run| (%)",
        &series,
    )
}
