//! The cylinder study's table (CSV, Markdown) and the plots of the paper's figures: Fx(t) per
//! case (Fig. 6, 12, 15), Fx spectra (Fig. 14), peak force against focus amplitude (Fig. 7,
//! 16), and η at the focal gauge against the second-order group.

use super::cylinder::{smooth, CaseResult, SMOOTHING};
use super::flume::CylinderModel;
use crate::plot::{lines, Series};
use std::fmt::Write as _;
use std::path::Path;

const HEADER: &str = "case,model,amplitude_m,dp_m,inlet_x_m,coefsound,particles,steps,wall_s,crest_m,crest_theory_m,crest_t_s,fx_peak_n,fx_peak_t_s,fx_peak_raw_n,mf_linear_n,mf_second_n,with_drag_n,fx_over_mf_second,u_max_m_s,u_max_theory_m_s,angle_max_deg,reaction_max_n,response_peak_hz,error";

fn opt(v: Option<f64>, digits: usize) -> String {
    v.map_or(String::new(), |v| format!("{v:.digits$}"))
}

fn umax(p: &[(f64, f64)]) -> f64 {
    p.iter().map(|q| q.0).fold(f64::NAN, f64::max)
}

/// One CSV row per run.
pub fn csv(rows: &[CaseResult]) -> String {
    let mut s = format!("{HEADER}\n");
    for r in rows {
        let f = &r.flume;
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{:.1},{:.4},{:.4},{:.3},{:.2},{:.3},{:.2},{:.2},{:.2},{:.2},{:.3},{:.3},{:.3},{},{},{},{}",
            f.case.name(),
            f.model.name(),
            f.case.amplitude(),
            r.summary.dp,
            f.inlet_x,
            f.coefsound.map_or(String::new(), |c| c.to_string()),
            r.summary.particles_final,
            r.summary.steps,
            r.summary.wall_time_s,
            r.crest.0,
            r.reference.crest,
            r.crest.1,
            r.fx_peak.0,
            r.fx_peak.1,
            r.fx_peak_raw.0,
            r.reference.mf_linear,
            r.reference.mf_second,
            r.reference.with_drag,
            r.fx_peak.0 / r.reference.mf_second,
            umax(&r.profile),
            umax(&r.reference.profile),
            opt(r.angle_max.map(f64::to_degrees), 3),
            opt(r.reaction_max, 1),
            opt(r.response_peak.map(|p| p.0), 3),
            r.summary.error.clone().unwrap_or_default().replace(',', ";"),
        );
    }
    s
}

/// The Markdown table.
pub fn markdown(rows: &[CaseResult]) -> String {
    let mut s = String::from(
        "| case | model | A (m) | dp (m) | runtime (s) | crest (m) | 2nd-order crest (m) | peak Fx, 25 ms mean (N) | t of peak (s) | raw peak (N) | MF linear (N) | MF C_M, 2nd order (N) | SPH / MF 2nd | u max at crest, SPH / 2nd order (m/s) | max angle (°) | max reaction (N) | Fx peak 3–12 Hz (Hz) |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        let f = &r.flume;
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {:.0} | {:.3} | {:.3} | {:.1} | {:.2} | {:.1} | {:.1} | {:.1} | {:.2} | {:.2} / {:.2} | {} | {} | {} |{}",
            f.case.name(),
            f.model.name(),
            f.case.amplitude(),
            r.summary.dp,
            r.summary.wall_time_s,
            r.crest.0,
            r.reference.crest,
            r.fx_peak.0,
            r.fx_peak.1,
            r.fx_peak_raw.0,
            r.reference.mf_linear,
            r.reference.mf_second,
            r.fx_peak.0 / r.reference.mf_second,
            umax(&r.profile),
            umax(&r.reference.profile),
            opt(r.angle_max.map(f64::to_degrees), 3),
            opt(r.reaction_max, 0),
            opt(r.response_peak.map(|p| p.0), 2),
            r.summary
                .error
                .as_ref()
                .map_or(String::new(), |e| format!(" unstable: {e}")),
        );
    }
    s
}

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
        let labels: Vec<String> = of_case
            .iter()
            .map(|r| format!("SPH, {} (25 ms mean)", r.flume.model.name()))
            .collect();
        let smoothed: Vec<Vec<(f64, f64)>> =
            of_case.iter().map(|r| smooth(&r.fx, SMOOTHING)).collect();
        let mut fx: Vec<Series> = smoothed
            .iter()
            .zip(&labels)
            .map(|(p, l)| Series {
                label: l,
                points: p,
                dots: false,
            })
            .collect();
        fx.push(Series {
            label: "MacCamy–Fuchs C_M, 2nd-order kinematics",
            points: &of_case[0].reference.series,
            dots: false,
        });
        let name = case.name().to_lowercase();
        lines(
            &out.join(format!("fx_{name}.png")),
            &format!("{case}: horizontal force on the cylinder"),
            "t from linear focus (s)",
            "Fx (N)",
            &fx,
        )?;
        lines(
            &out.join(format!("profile_{name}.png")),
            &format!("{case}: u along x = 0 at the crest (z from still water)"),
            "u (m/s)",
            "z (m)",
            &[
                Series {
                    label: "SPH",
                    points: &of_case[0].profile,
                    dots: true,
                },
                Series {
                    label: "second-order group",
                    points: &of_case[0].reference.profile,
                    dots: false,
                },
            ],
        )?;
        lines(
            &out.join(format!("eta_{name}.png")),
            &format!("{case}: elevation at the focal gauge"),
            "t from linear focus (s)",
            "η (m)",
            &[
                Series {
                    label: "SPH",
                    points: &of_case[0].eta,
                    dots: false,
                },
                Series {
                    label: "second-order group",
                    points: &of_case[0].reference.eta,
                    dots: false,
                },
            ],
        )?;
    }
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
            Some((
                format!("{} {}", r.flume.case.name(), r.flume.model.name()),
                pts,
            ))
        })
        .collect();
    let series: Vec<Series> = spectra
        .iter()
        .map(|(l, p)| Series {
            label: l,
            points: p,
            dots: false,
        })
        .collect();
    lines(
        &out.join("spectra.png"),
        "Amplitude spectrum of Fx (Hann window, from 3 s before the focus)",
        "f (Hz)",
        "|Fx| (N)",
        &series,
    )?;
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
            Series {
                label: "SPH fixed",
                points: &fixed,
                dots: true,
            },
            Series {
                label: "SPH hinged",
                points: &hinged,
                dots: true,
            },
            Series {
                label: "MacCamy–Fuchs C_M, 2nd order",
                points: &theory,
                dots: true,
            },
        ],
    )
}
