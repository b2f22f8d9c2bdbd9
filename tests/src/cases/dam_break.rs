//! The 2-D dam break (column L wide, 2L high, L = 0.146 m, tank 4L) against the surge fronts
//! measured by Koshizuka & Oka (1996) and Martin & Moyce (1952), up to T = t√(2g/L) = 3.
//!
//! Bound: mean and max relative front error ≤ 10% at each resolution. The digitised curves
//! carry a few per cent of error, and the experiments start slower than any inviscid model
//! because the gate (or diaphragm) takes time to clear and the bed is rough; SPH fronts are
//! known to run ahead by several per cent. Halving dp moves the front toward the inviscid
//! limit (artificial viscosity ∝ h): the error may grow, by no more than 5 points per halving,
//! which bounds the resolution dependence.
//!
//! Fast tier: L/dp 15 and 30 at CFL 0.4; full: L/dp 20, 40 and 80.

use super::Case;
use crate::{
    builtin, front_error, run_scene, series, Bound, CaseReport, Check, Tier, KOSHIZUKA,
    MARTIN_MOYCE,
};

pub const CASE: Case = Case {
    name: "dam-break",
    title: "Dam-break surge front",
    reference: "Koshizuka & Oka (1996), Martin & Moyce (1952)",
    page: "validation.md",
    fast: "L/dp 15 and 30, CFL 0.4, T ≤ 3; mean and max ≤ 10%, growth ≤ 5 points per halving",
    full: "L/dp 20, 40 and 80; the same bounds",
    run,
};

fn run(tier: Tier) -> CaseReport {
    let ratios: &[f64] = tier.pick(&[15.0, 30.0], &[20.0, 40.0, 80.0]);
    let mut c = Check::new(
        CASE.name,
        tier,
        format!("dambreak-column-2d, L/dp {ratios:?}, T ≤ 3"),
    );
    let mut scene = builtin("dambreak-column-2d");
    super::fast_cfl(tier, &mut scene);
    let l = 0.146;
    let mut means: Vec<f64> = vec![];
    for (k, &ratio) in ratios.iter().enumerate() {
        let r = run_scene(&scene, Some(l / ratio), None, &format!("dambreak-{k}"));
        if !super::completed(&mut c, &r) {
            return c.finish();
        }
        let front = series(&r, "front");
        let (km, kx, ks) = front_error(front, l, 9.81, KOSHIZUKA, 3.0);
        let (mm, mx, ms) = front_error(front, l, 9.81, MARTIN_MOYCE, 3.0);
        for (who, mean, max, signed) in [
            ("Koshizuka & Oka", km, kx, ks),
            ("Martin & Moyce", mm, mx, ms),
        ] {
            c.figure(
                format!("L/dp {ratio}: {who}, mean |error|"),
                100.0 * mean,
                "%",
                Bound::AtMost(10.0),
            );
            c.figure(
                format!("L/dp {ratio}: {who}, max |error|"),
                100.0 * max,
                "%",
                Bound::AtMost(10.0),
            );
            c.note(
                format!("L/dp {ratio}: {who}, mean signed error"),
                100.0 * signed,
                "%",
            );
        }
        let mean = (km + mm) / 2.0;
        if let Some(prev) = means.last() {
            c.figure(
                format!(
                    "growth of the mean error from L/dp {} to {ratio}",
                    ratio / 2.0
                ),
                100.0 * (mean - prev),
                "points",
                Bound::AtMost(5.0),
            );
        }
        means.push(mean);
    }
    c.finish()
}
