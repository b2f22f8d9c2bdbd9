//! The cylinder study's table, one row per run, written as CSV (every column, machine
//! precision) and as Markdown (a reader's subset, rounded), both from one list of columns so
//! the two cannot drift apart.

use super::cylinder::CaseResult;
use std::fmt::Write as _;

enum Cell {
    Text(String),
    /// A number, or blank where the run has none (a fixed cylinder's hinge angle).
    Num(Option<f64>),
}

struct Column {
    csv: &'static str,
    /// Header in the Markdown table; empty: CSV only.
    md: &'static str,
    /// Decimals in the CSV (None: as it comes) and in the Markdown.
    csv_digits: Option<usize>,
    md_digits: usize,
    get: fn(&CaseResult) -> Cell,
}

fn umax(p: &[(f64, f64)]) -> f64 {
    p.iter().map(|q| q.0).fold(f64::NAN, f64::max)
}

const fn col(
    csv: &'static str,
    md: &'static str,
    csv_digits: Option<usize>,
    md_digits: usize,
    get: fn(&CaseResult) -> Cell,
) -> Column {
    Column {
        csv,
        md,
        csv_digits,
        md_digits,
        get,
    }
}

/// The 3–12 Hz band's highest line other than its peak: how far the peak stands above the
/// band's noise.
fn next_line(r: &CaseResult) -> Option<(f64, f64)> {
    let (lo, hi) = super::cylinder::RESPONSE_BAND;
    r.spectrum
        .as_ref()
        .and_then(|s| s.next_peak(lo, hi, r.response_peak?.0))
}

fn num(v: f64) -> Cell {
    Cell::Num(Some(v))
}

const COLUMNS: &[Column] = &[
    col("case", "case", None, 0, |r| {
        Cell::Text(r.flume.case.name().into())
    }),
    col("model", "model", None, 0, |r| {
        Cell::Text(r.flume.model.name().into())
    }),
    col("amplitude_m", "A (m)", None, 3, |r| {
        num(r.flume.case.amplitude())
    }),
    col("dp_m", "dp (m)", None, 4, |r| num(r.summary.dp)),
    col("inlet_x_m", "", None, 0, |r| num(r.flume.inlet_x)),
    col("coefsound", "", None, 0, |r| Cell::Num(r.flume.coefsound)),
    col("particles", "", None, 0, |r| {
        num(r.summary.particles_final as f64)
    }),
    col("steps", "", None, 0, |r| num(r.summary.run_steps() as f64)),
    col("wall_s", "runtime (s)", Some(1), 0, |r| {
        num(r.summary.run_wall_time_s())
    }),
    col("last_segment_from_s", "", Some(3), 0, |r| {
        num(r.summary.start_time)
    }),
    col("crest_m", "crest (m)", Some(4), 3, |r| num(r.crest.0)),
    col("crest_theory_m", "2nd-order crest (m)", Some(4), 3, |r| {
        num(r.reference.crest)
    }),
    col("crest_t_s", "", Some(3), 0, |r| num(r.crest.1)),
    col("fx_peak_n", "peak Fx, 25 ms mean (N)", Some(2), 1, |r| {
        num(r.fx_peak.0)
    }),
    col("fx_peak_t_s", "t of peak (s)", Some(3), 2, |r| {
        num(r.fx_peak.1)
    }),
    col("secondary_n", "secondary cycle (N)", Some(2), 1, |r| {
        num(r.cycle.secondary)
    }),
    col("secondary_t_s", "", Some(3), 0, |r| {
        num(r.cycle.secondary_t)
    }),
    col(
        "rising_wiggle_n",
        "rising-limb wiggle (N)",
        Some(2),
        1,
        |r| num(r.cycle.rising_wiggle),
    ),
    col("fx_peak_raw_n", "raw peak (N)", Some(2), 1, |r| {
        num(r.fx_peak_raw.0)
    }),
    col("mf_linear_n", "MF linear (N)", Some(2), 1, |r| {
        num(r.reference.mf_linear)
    }),
    col("mf_second_n", "MF C_M, 2nd order (N)", Some(2), 1, |r| {
        num(r.reference.mf_second)
    }),
    col("with_drag_n", "", Some(2), 0, |r| {
        num(r.reference.with_drag)
    }),
    col("fx_over_mf_second", "SPH / MF 2nd", Some(3), 2, |r| {
        num(r.fx_peak.0 / r.reference.mf_second)
    }),
    col("mf_sph_eta_n", "MF of SPH η (N)", Some(2), 1, |r| {
        num(r.mf_of_eta.0)
    }),
    col(
        "mf_theory_eta_n",
        "MF of 2nd-order η (N)",
        Some(2),
        1,
        |r| num(r.mf_of_eta.1),
    ),
    col("front_gain", "SPH / MF of SPH η, front", Some(3), 2, |r| {
        num(r.front_gain)
    }),
    col("above_swl_n", "Fx above SWL, SPH (N)", Some(2), 1, |r| {
        Cell::Num(r.waterline.as_ref().map(|w| w.above_peak.0))
    }),
    col("above_swl_at_peak_n", "", Some(2), 0, |r| {
        Cell::Num(r.waterline.as_ref().map(|w| w.above_at_fx_peak))
    }),
    col(
        "above_swl_theory_n",
        "above SWL, MF C_M 2nd order (N)",
        Some(2),
        1,
        |r| Cell::Num(r.waterline.as_ref().map(|w| w.theory_peak.0)),
    ),
    col("u_max_m_s", "u max at crest, SPH (m/s)", Some(3), 2, |r| {
        num(umax(&r.profile))
    }),
    col(
        "u_max_theory_m_s",
        "u max, 2nd order (m/s)",
        Some(3),
        2,
        |r| num(umax(&r.reference.profile)),
    ),
    col("angle_max_deg", "max angle (°)", Some(3), 3, |r| {
        Cell::Num(r.angle_max.map(f64::to_degrees))
    }),
    col("reaction_max_n", "max reaction (N)", Some(1), 0, |r| {
        Cell::Num(r.reaction_max)
    }),
    col(
        "response_peak_hz",
        "Fx peak 3–12 Hz (Hz)",
        Some(3),
        2,
        |r| Cell::Num(r.response_peak.map(|p| p.0)),
    ),
    col("response_peak_n", "its amplitude (N)", Some(3), 2, |r| {
        Cell::Num(r.response_peak.map(|p| p.1))
    }),
    col("response_next_hz", "", Some(3), 0, |r| {
        Cell::Num(next_line(r).map(|p| p.0))
    }),
    col("response_next_n", "band's next line (N)", Some(3), 2, |r| {
        Cell::Num(next_line(r).map(|p| p.1))
    }),
    col("wave_peak_n", "", Some(3), 0, |r| {
        let (lo, hi) = super::cylinder::WAVE_BAND;
        Cell::Num(
            r.spectrum
                .as_ref()
                .and_then(|s| s.peak(lo, hi))
                .map(|p| p.1),
        )
    }),
    col("error", "", None, 0, |r| {
        Cell::Text(r.summary.error.clone().unwrap_or_default())
    }),
];

fn format(cell: Cell, digits: Option<usize>) -> String {
    match (cell, digits) {
        (Cell::Text(t), _) => t,
        (Cell::Num(None), _) => String::new(),
        (Cell::Num(Some(v)), None) => v.to_string(),
        (Cell::Num(Some(v)), Some(d)) => format!("{v:.d$}"),
    }
}

/// One CSV row per run.
pub fn csv(rows: &[CaseResult]) -> String {
    let header: Vec<&str> = COLUMNS.iter().map(|c| c.csv).collect();
    let mut s = format!("{}\n", header.join(","));
    for r in rows {
        let cells: Vec<String> = COLUMNS
            .iter()
            .map(|c| format((c.get)(r), c.csv_digits).replace(',', ";"))
            .collect();
        let _ = writeln!(s, "{}", cells.join(","));
    }
    s
}

/// The Markdown table; an unstable run says so after its row.
pub fn markdown(rows: &[CaseResult]) -> String {
    let shown: Vec<&Column> = COLUMNS.iter().filter(|c| !c.md.is_empty()).collect();
    let header: Vec<&str> = shown.iter().map(|c| c.md).collect();
    let mut s = format!(
        "| {} |\n|{}\n",
        header.join(" | "),
        "---|".repeat(shown.len())
    );
    for r in rows {
        let cells: Vec<String> = shown
            .iter()
            .map(|c| format((c.get)(r), Some(c.md_digits)))
            .collect();
        let unstable = r
            .summary
            .error
            .as_ref()
            .map_or(String::new(), |e| format!(" unstable: {e}"));
        let _ = writeln!(s, "| {} |{unstable}", cells.join(" | "));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::flume::{CylinderModel, Flume};
    use crate::reference::Reference;
    use waves::PaperCase;

    fn row(model: CylinderModel, angle: Option<f64>, error: Option<&str>) -> CaseResult {
        CaseResult {
            flume: Flume::paper(PaperCase::T14NB3, model),
            dir: "x".into(),
            summary: scenarios::summary::Summary {
                dp: 0.05,
                error: error.map(String::from),
                ..Default::default()
            },
            fx_peak: (60.0, -0.1),
            cycle: crate::load_cycle::LoadCycle {
                secondary: 3.0,
                secondary_t: 0.1,
                rising_wiggle: 1.0,
            },
            fx_peak_raw: (78.0, 0.2),
            crest: (0.16, -0.03),
            angle_max: angle,
            reaction_max: angle.map(|_| 113.0),
            fx: vec![],
            eta: vec![],
            profile: vec![(0.9, 0.1)],
            spectrum: None,
            response_peak: None,
            mf_of_eta: (45.0, 47.0),
            mf_of_eta_series: vec![],
            front_gain: 1.1,
            waterline: None,
            reference: Reference {
                mf_linear: 48.0,
                mf_second: 50.0,
                with_drag: 52.0,
                cm: 2.0,
                crest: 0.15,
                series: vec![],
                eta: vec![],
                above_swl: vec![],
                profile: vec![(0.8, 0.1)],
            },
        }
    }

    #[test]
    fn csv_and_markdown_rows_have_their_headers_width() {
        let rows = [
            row(CylinderModel::Fixed, None, None),
            row(CylinderModel::Hinged, Some(0.0015), Some("NaN, at t = 1")),
        ];
        let c = csv(&rows);
        let lines: Vec<&str> = c.lines().collect();
        let width = lines[0].split(',').count();
        assert_eq!(width, COLUMNS.len());
        for l in &lines[1..] {
            assert_eq!(l.split(',').count(), width, "{l}");
        }
        assert!(
            lines[1].contains(",1.200,"),
            "SPH/estimate 60/50: {}",
            lines[1]
        );
        assert!(lines[2].contains("0.086"), "angle in degrees: {}", lines[2]);
        let m = markdown(&rows);
        let cells = |l: &str| l.matches('|').count();
        let md: Vec<&str> = m.lines().collect();
        assert_eq!(cells(md[0]), cells(md[1]));
        assert_eq!(cells(md[0]), cells(md[2]));
        assert!(md[3].ends_with("unstable: NaN, at t = 1"), "{}", md[3]);
    }
}
