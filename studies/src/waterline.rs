//! The load on the cylinder above the still-water level, from its load bands: where a steep
//! crest's run-up loads the cylinder beyond quasi-static theory (the free-surface terms of
//! FNV theory, Faltinsen, Newman and Vinje 1995), read against the part of the second-order
//! Morison estimate that stands above the still-water level.

use super::cylinder::{smooth, SMOOTHING};
use crate::body_bands::BandLoads;

/// The SPH's Fx above and below the still-water level, smoothed as the total is.
#[derive(Clone, Debug, PartialEq)]
pub struct Waterline {
    /// (t from the focus, Fx) on the bands above the still-water level (N).
    pub above: Vec<(f64, f64)>,
    /// The same below it.
    pub below: Vec<(f64, f64)>,
    /// The highest value above within `window` of the crest (N, t).
    pub above_peak: (f64, f64),
    /// Above, at the time of the total's peak (N).
    pub above_at_fx_peak: f64,
    /// The second-order estimate's part above the still-water level: its highest value over
    /// the record (N, t).
    pub theory_peak: (f64, f64),
}

impl Waterline {
    /// From a body's `bands`: `swl` is the still-water level's z, `lead` the focus time,
    /// `near` the crest's time and the half-width of the window for the peak, `theory` the
    /// estimate's part above the still-water level.
    pub fn new(
        bands: &BandLoads,
        swl: f64,
        lead: f64,
        near: (f64, f64),
        fx_peak_t: f64,
        theory: &[(f64, f64)],
    ) -> Self {
        let part = |lo: f64, hi: f64| {
            let s: Vec<(f64, f64)> = bands
                .between(lo, hi, 0)
                .into_iter()
                .map(|(t, f)| (t - lead, f))
                .collect();
            smooth(&s, SMOOTHING)
        };
        let (above, below) = (part(swl, f64::INFINITY), part(f64::NEG_INFINITY, swl));
        let peak_window: Vec<(f64, f64)> = above
            .iter()
            .copied()
            .filter(|p| (p.0 - near.0).abs() <= near.1)
            .collect();
        let above_at_fx_peak = crate::compare::interp(&above, fx_peak_t).unwrap_or(f64::NAN);
        Waterline {
            above_peak: highest(&peak_window),
            above_at_fx_peak,
            theory_peak: highest(theory),
            above,
            below,
        }
    }
}

/// (value, t) of the highest point of a record.
fn highest(s: &[(f64, f64)]) -> (f64, f64) {
    s.iter().fold((f64::NEG_INFINITY, f64::NAN), |a, p| {
        if p.1 > a.0 {
            (p.1, p.0)
        } else {
            a
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use mbd::math::DVec3;

    /// Bands split at the still-water level: the part above peaks where its record does, and
    /// the two parts add up to the whole.
    #[test]
    fn bands_split_at_the_still_water_level() {
        let dir = std::env::temp_dir().join(format!("spindrift-waterline-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("bodies")).unwrap();
        let edges = [0.5, 1.0, 1.5];
        let mut text = coupling::bands_header(&edges) + "\n";
        for i in 0..=400 {
            let t = 2.0 + 0.005 * i as f64;
            let bump = (-((t - 3.0) / 0.1).powi(2)).exp();
            let f = [
                DVec3::new(30.0, 0.0, 0.0),
                DVec3::new(10.0 * bump, 0.0, 0.0),
            ];
            text += &(coupling::bands_row(t, &f) + "\n");
        }
        std::fs::write(dir.join("bodies/cyl_bands.csv"), text).unwrap();
        let theory = [(-0.5, 1.0), (0.0, 4.0), (0.5, 2.0)];
        let b = BandLoads::read(&dir, "cyl").unwrap();
        let w = Waterline::new(&b, 1.0, 3.0, (0.0, 0.35), 0.01, &theory);
        assert!((w.above_peak.0 - 10.0).abs() < 0.2, "{:?}", w.above_peak);
        assert!(w.above_peak.1.abs() < 0.01, "{:?}", w.above_peak);
        assert!((w.above_at_fx_peak - 10.0).abs() < 0.2);
        assert_eq!(w.theory_peak, (4.0, 0.0));
        assert!(w.below.iter().all(|p| (p.1 - 30.0).abs() < 1e-9));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
