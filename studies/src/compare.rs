//! Comparison of finished runs with published data: reading gauge CSVs and reference tables,
//! error measures, and the Kleefsman et al. (2005) SPHERIC Test 2 report.

use crate::plot::{self, Series};
use serde::Serialize;
use std::path::{Path, PathBuf};

/// Numeric rows of a CSV/TSV, skipping comments (#) and non-numeric header lines.
pub fn read_table(path: &Path) -> Result<Vec<Vec<f64>>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(text
        .lines()
        .filter(|l| !l.trim_start().starts_with('#'))
        .filter_map(|l| {
            let row: Result<Vec<f64>, _> = l
                .split([',', '\t'])
                .map(|v| v.trim().parse::<f64>())
                .collect();
            row.ok().filter(|r| !r.is_empty())
        })
        .collect())
}

/// Linear interpolation in a table sorted by x; None outside it.
pub fn interp(xy: &[(f64, f64)], x: f64) -> Option<f64> {
    if xy.is_empty() || x < xy[0].0 || x > xy[xy.len() - 1].0 {
        return None;
    }
    let i = xy.partition_point(|p| p.0 < x);
    if i == 0 {
        return Some(xy[0].1);
    }
    let (a, b) = (xy[i - 1], xy[i]);
    Some(if b.0 > a.0 {
        a.1 + (b.1 - a.1) * (x - a.0) / (b.0 - a.0)
    } else {
        b.1
    })
}

#[derive(Clone, Debug, Serialize)]
pub struct SignalError {
    pub gauge: String,
    /// Root-mean-square difference over the common window, in the gauge's unit.
    pub rmse: f64,
    /// rmse divided by the reference's peak magnitude.
    pub nrmse: f64,
    pub peak_sim: f64,
    pub peak_ref: f64,
    pub peak_time_sim: f64,
    pub peak_time_ref: f64,
    pub window: (f64, f64),
}

/// Errors of a simulated signal against a reference over [t0, t1].
pub fn signal_error(
    gauge: &str,
    sim: &[(f64, f64)],
    reference: &[(f64, f64)],
    t0: f64,
    t1: f64,
) -> SignalError {
    let mut se = 0.0;
    let mut n = 0usize;
    for &(t, v) in sim.iter().filter(|p| p.0 >= t0 && p.0 <= t1) {
        if let Some(r) = interp(reference, t) {
            se += (v - r).powi(2);
            n += 1;
        }
    }
    let peak =
        |s: &[(f64, f64)]| {
            s.iter().filter(|p| p.0 >= t0 && p.0 <= t1).fold(
                (f64::NAN, f64::NEG_INFINITY),
                |b, p| if p.1 > b.1 { (p.0, p.1) } else { b },
            )
        };
    let (ts, ps) = peak(sim);
    let (tr, pr) = peak(reference);
    let rmse = (se / n.max(1) as f64).sqrt();
    SignalError {
        gauge: gauge.into(),
        rmse,
        nrmse: rmse / pr.abs().max(1e-30),
        peak_sim: ps,
        peak_ref: pr,
        peak_time_sim: ts,
        peak_time_ref: tr,
        window: (t0, t1),
    }
}

/// A gauge CSV of a run as (time, first value column).
pub fn gauge_series(run: &Path, name: &str, column: usize) -> Result<Vec<(f64, f64)>, String> {
    let rows = read_table(&run.join("gauges").join(format!("{name}.csv")))?;
    Ok(rows
        .into_iter()
        .filter(|r| r.len() > column)
        .map(|r| (r[0], r[column]))
        .collect())
}

/// Compares a finished Kleefsman run (gauges P1–P4, H1–H4) with the MARIN data; writes
/// `compare/kleefsman.json`, `compare/kleefsman.md` and two PNG plots into the run directory.
pub fn kleefsman(run: &Path, reference_dir: &Path) -> Result<Vec<SignalError>, String> {
    let pres = read_table(&reference_dir.join("kleefsman2005_pressure.tsv"))?;
    let lev = read_table(&reference_dir.join("kleefsman2005_water_level.tsv"))?;
    let out = run.join("compare");
    std::fs::create_dir_all(&out).map_err(|e| e.to_string())?;
    let mut errors = vec![];
    // (gauge, simulated, measured)
    type Curves = (String, Vec<(f64, f64)>, Vec<(f64, f64)>);
    let mut plots: Vec<Curves> = vec![];
    for (names, table, col0) in [
        (["P1", "P2", "P3", "P4"], &pres, 1usize),
        (["H1", "H2", "H3", "H4"], &lev, 1usize),
    ] {
        for (k, name) in names.iter().enumerate() {
            let sim = gauge_series(run, name, 1)?;
            let reference: Vec<(f64, f64)> = table
                .iter()
                .filter(|r| r.len() > col0 + k)
                .map(|r| (r[0], r[col0 + k]))
                .collect();
            let t1 = sim.last().map_or(0.0, |p| p.0);
            errors.push(signal_error(name, &sim, &reference, 0.0, t1));
            plots.push((
                name.to_string(),
                sim,
                reference.into_iter().filter(|p| p.0 <= t1).collect(),
            ));
        }
    }
    std::fs::write(
        out.join("kleefsman.json"),
        serde_json::to_string_pretty(&errors).unwrap(),
    )
    .map_err(|e| e.to_string())?;
    let mut md = String::from("| gauge | RMSE | RMSE / ref. peak | peak SPH | peak exp. | t peak SPH (s) | t peak exp. (s) |\n|---|---|---|---|---|---|---|\n");
    for e in &errors {
        md += &format!(
            "| {} | {:.4} | {:.3} | {:.4} | {:.4} | {:.3} | {:.3} |\n",
            e.gauge, e.rmse, e.nrmse, e.peak_sim, e.peak_ref, e.peak_time_sim, e.peak_time_ref
        );
    }
    std::fs::write(out.join("kleefsman.md"), &md).map_err(|e| e.to_string())?;
    for (group, unit, file) in [
        ("P", "pressure (Pa)", "kleefsman_pressure.png"),
        ("H", "water level (m)", "kleefsman_levels.png"),
    ] {
        for (name, sim, reference) in plots.iter().filter(|p| p.0.starts_with(group)) {
            let sl = format!("{name} Spindrift");
            let rl = format!("{name} experiment (Kleefsman et al. 2005)");
            let path: PathBuf = out.join(file.replace(".png", &format!("_{name}.png")));
            plot::lines(
                &path,
                &format!("SPHERIC Test 2, {name}"),
                "time (s)",
                unit,
                &[Series::line(&rl, reference), Series::line(&sl, sim)],
            )?;
        }
    }
    Ok(errors)
}
