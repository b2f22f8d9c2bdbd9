//! The cylinder study's outputs: the table (`cylinder_table`) and the plots of the paper's
//! figures: Fx(t) per case (Fig. 6, 12, 15), Fx spectra (Fig. 14), peak force against focus
//! amplitude (Fig. 7, 16), and η at the focal gauge against the second-order group.

use super::cylinder::{smooth, CaseResult, SMOOTHING};
use super::cylinder_table::{csv, markdown};
use super::flume::CylinderModel;
use crate::plot::{lines, Series};
use std::path::Path;
use waves::PaperCase;

/// Writes `cylinder.csv`, `cylinder.md` and the PNGs into `out`.
pub fn write(rows: &[CaseResult], out: &Path) -> Result<(), String> {
    let io = |p: &Path, e: std::io::Error| format!("{}: {e}", p.display());
    for (name, text) in [("cylinder.csv", csv(rows)), ("cylinder.md", markdown(rows))] {
        let p = out.join(name);
        std::fs::write(&p, text).map_err(|e| io(&p, e))?;
    }
    let mut cases: Vec<_> = rows.iter().map(|r| r.flume.case).collect();
    cases.dedup();
    for case in cases {
        let of_case: Vec<&CaseResult> = rows.iter().filter(|r| r.flume.case == case).collect();
        case_plots(&of_case, case, out)?;
    }
    peak_plot(rows, out)
}

/// One case's plots: Fx, Fx above and below the still-water level, the crest profile, η and
/// the Fx spectra. `of_case` holds the case's runs; the references are its first's.
fn case_plots(of_case: &[&CaseResult], case: PaperCase, out: &Path) -> Result<(), String> {
    let name = case.name().to_lowercase();
    fx_plot(of_case, case, &out.join(format!("fx_{name}.png")))?;
    let first = of_case[0];
    if let Some(w) = &first.waterline {
        lines(
            &out.join(format!("fx_above_swl_{name}.png")),
            &format!(
                "{case}, {}: Fx above and below the still-water level",
                first.flume.model.name()
            ),
            "t from linear focus (s)",
            "Fx (N)",
            &[
                Series::line("SPH above (25 ms mean)", &w.above),
                Series::line("SPH below", &w.below),
                Series::line(
                    "MacCamy–Fuchs C_M, 2nd order, above",
                    &first.reference.above_swl,
                ),
                Series::line("the same, whole", &first.reference.series),
            ],
        )?;
    }
    lines(
        &out.join(format!("profile_{name}.png")),
        &format!("{case}: u along x = 0 at the crest (z from still water)"),
        "u (m/s)",
        "z (m)",
        &[
            Series::dots("SPH", &first.profile),
            Series::line("second-order group", &first.reference.profile),
        ],
    )?;
    lines(
        &out.join(format!("eta_{name}.png")),
        &format!("{case}: elevation at the focal gauge"),
        "t from linear focus (s)",
        "η (m)",
        &[
            Series::line("SPH", &first.eta),
            Series::line("second-order group", &first.reference.eta),
        ],
    )?;
    spectra(
        of_case,
        &out.join(format!("spectrum_{name}.png")),
        case.name(),
    )
}

/// Smoothed Fx of each of the case's runs against MacCamy–Fuchs (Fig. 6, 12, 15).
fn fx_plot(of_case: &[&CaseResult], case: PaperCase, path: &Path) -> Result<(), String> {
    let labels: Vec<String> = of_case
        .iter()
        .map(|r| format!("SPH, {} (25 ms mean)", r.flume.model.name()))
        .collect();
    let smoothed: Vec<Vec<(f64, f64)>> = of_case.iter().map(|r| smooth(&r.fx, SMOOTHING)).collect();
    let mut fx: Vec<Series> = smoothed
        .iter()
        .zip(&labels)
        .map(|(p, l)| Series::line(l, p))
        .collect();
    fx.push(Series::line(
        "MacCamy–Fuchs C_M, 2nd-order kinematics",
        &of_case[0].reference.series,
    ));
    fx.push(Series::line(
        "MacCamy–Fuchs of the SPH's η (linear)",
        &of_case[0].mf_of_eta_series,
    ));
    lines(
        path,
        &format!("{case}: horizontal force on the cylinder"),
        "t from linear focus (s)",
        "Fx (N)",
        &fx,
    )
}

/// Peak Fx against focus amplitude, per model and from MacCamy–Fuchs (Fig. 7, 16).
fn peak_plot(rows: &[CaseResult], out: &Path) -> Result<(), String> {
    let peaks = |m: CylinderModel| -> Vec<(f64, f64)> {
        rows.iter()
            .filter(|r| r.flume.model == m)
            .map(|r| (r.flume.case.amplitude(), r.fx_peak.0))
            .collect()
    };
    let (fixed, hinged) = (peaks(CylinderModel::Fixed), peaks(CylinderModel::Hinged));
    let mut theory: Vec<(f64, f64)> = rows
        .iter()
        .map(|r| (r.flume.case.amplitude(), r.reference.mf_second))
        .collect();
    theory.sort_by(|a, b| a.0.total_cmp(&b.0));
    theory.dedup_by(|a, b| a.0 == b.0);
    lines(
        &out.join("peak_vs_amplitude.png"),
        "Peak Fx against focus amplitude",
        "A (m)",
        "peak Fx (N)",
        &[
            Series::dots("SPH fixed", &fixed),
            Series::dots("SPH hinged", &hinged),
            Series::dots("MacCamy–Fuchs C_M, 2nd order", &theory),
        ],
    )
}

/// Fx amplitude spectra of one case's runs, up to 20 Hz (the paper's Fig. 14).
fn spectra(rows: &[&CaseResult], path: &Path, case: &str) -> Result<(), String> {
    let spectra: Vec<(String, Vec<(f64, f64)>)> = rows
        .iter()
        .filter_map(|r| {
            let s = r.spectrum.as_ref()?;
            let pts = s
                .freq
                .iter()
                .zip(&s.amp)
                .filter(|(f, _)| **f <= 20.0)
                .map(|(f, a)| (*f, *a))
                .collect();
            Some((format!("SPH, {}", r.flume.model.name()), pts))
        })
        .collect();
    let series: Vec<Series> = spectra.iter().map(|(l, p)| Series::line(l, p)).collect();
    lines(
        path,
        &format!("{case}: amplitude spectrum of Fx (Hann window, from 3 s before the focus)"),
        "f (Hz)",
        "|Fx| (N)",
        &series,
    )
}
