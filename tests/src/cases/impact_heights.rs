//! The impact case's wall pressure at four heights against a published converged solution:
//! De Courcy et al. (2024, Comput. Methods Appl. Mech. Engrg. 420, 116700), δ-SPH with
//! particle shifting at H/dp 400, on the same geometry (Buchner's tank, H = 0.6 m), at 6, 30,
//! 60 and 160 mm above the bed (Lobovský et al. 2014's sensor heights, scaled by two).
//!
//! Why a computed reference beside the experiment: at 0.16 m, Buchner's P1, this solution,
//! TrixiParticles.jl's WCSPH at H/dp 400 and this program at H/dp 60 agree within 4% on the
//! quasi-steady load (0.29 ρgH), while the experiment's record reads 0.54; the record matches
//! what all of them find some 45 mm lower. So the experiment checks the arrival, and the
//! load's distribution over the wall is checked here, against a solution that resolves it.
//!
//! Figures, each record low-passed at 100 Hz: the quasi-steady mean over the tier's window
//! and the first-impact impulse ∫P dT over T 2.3–3.0, the surge's arrival (T ≈ 2.4) to the
//! decay of its first load, the same window in both records (the 160 mm sensor's impulse is
//! reported only: it is 0.03 there, so a percentage means nothing). The digitised curves
//! carry a few per cent of error; the reference is itself an SPH solution, converged to its
//! authors' resolution, not a measurement.

use super::pct;
use crate::{Bound, Check};

/// The scene's gauge, the reference file, the height (mm).
const SENSORS: [(&str, &str, u32); 4] = [
    ("z006", "dambreak_decourcy_2024_p1.csv", 6),
    ("z030", "dambreak_decourcy_2024_p2.csv", 30),
    ("z060", "dambreak_decourcy_2024_p3.csv", 60),
    ("P1", "dambreak_decourcy_2024_p4.csv", 160),
];

/// The first impact's window (T).
const FIRST_IMPACT: (f64, f64) = (2.3, 3.0);

/// Adds the four sensors' figures of one run to `c`, each named after `label`, bounded by
/// `bounds` (quasi-steady, impulse) or reported when None. `record` reads a gauge's face
/// column as (T, P), low-passed; `integral` is ∫P dT over a window.
pub fn check(
    c: &mut Check,
    label: &str,
    bounds: Option<(Bound, Bound)>,
    quasi: (f64, f64),
    record: impl Fn(&str) -> Vec<(f64, f64)>,
    integral: fn(&[(f64, f64)], f64, f64) -> f64,
) {
    let (quasi_bound, impulse_bound) = bounds.unwrap_or((Bound::Report, Bound::Report));
    let mean = |s: &[(f64, f64)]| integral(s, quasi.0, quasi.1) / (quasi.1 - quasi.0);
    for (gauge, file, mm) in SENSORS {
        let reference = super::impact::reference(file);
        let sim = record(gauge);
        c.figure(
            format!(
                "{label}: {mm} mm, quasi-steady (T {}–{}) against De Courcy et al.",
                quasi.0, quasi.1
            ),
            pct(mean(&sim), mean(&reference)),
            "%",
            quasi_bound,
        );
        let (a, b) = FIRST_IMPACT;
        c.figure(
            format!("{label}: {mm} mm, first-impact impulse (T {a}–{b}) against De Courcy et al."),
            pct(integral(&sim, a, b), integral(&reference, a, b)),
            "%",
            if mm > 100 {
                Bound::Report
            } else {
                impulse_bound
            },
        );
    }
}

/// Quasi-steady and impulse bounds (per cent) at one resolution: from H/dp 60 on, the
/// targets for impact loads (5% and 15%) with a point of digitisation error on the first. At
/// H/dp 30 (3,196 particles, the 6 mm sensor a third of dp above the bed) the error is the
/// resolution's: the bounds there are set after measurement, some 5–10 points beyond it.
/// Measured (6 / 30 / 60 / 160 mm): the fast tier (H/dp 30, CFL 0.4, T 3.2–4.2):
/// quasi-steady +15, +13, −2, −5%, impulse +3, +30, +3%; the full tier (CFL 0.2, T 3.2–5.2):
/// H/dp 30 +8, +4, −5, −3%, impulse +7, +25, +4%; H/dp 60 −2, −3, −2, −1%, impulse +11, +3,
/// −12%; H/dp 120 −2, −1, 0, +1%, impulse +6, −4, −4%.
pub fn bounds(ratio: f64) -> (Bound, Bound) {
    if ratio < 45.0 {
        (Bound::Abs(20.0), Bound::Abs(40.0))
    } else {
        (Bound::Abs(6.0), Bound::Abs(15.0))
    }
}
