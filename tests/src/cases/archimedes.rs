//! The fluid load on a body, against Archimedes: a block held still under water feels its
//! displaced weight upward and nothing sideways.
//!
//! Reference: Archimedes' principle, F_z = ρ0 g V (V the block's volume, the region its
//! particles fill). Bound 2% of ρ0 g V on the mean over the settled window (from 0.3 s): the
//! hydrostatic pressure a wall particle extrapolates is first-order accurate at a corner, and
//! four corners in 2-D (eight in 3-D) are a few particles of the block's surface; sideways
//! load below 1% of it. The bound holds at the scenes' own spacing (dp 0.02 m in 2-D, 0.04 m
//! in 3-D), which both tiers run; the fast tier runs CFL 0.4 and stops the 3-D
//! block at 0.5 s.

use super::{completed, pct, Case};
use crate::bodies::{mean, records};
use crate::{builtin, run_scene, Bound, CaseReport, Check, Tier};

pub const CASE_2D: Case = Case {
    name: "archimedes-2d",
    title: "Submerged block feels its displaced weight, 2-D",
    reference: "Archimedes, ρ0 g V",
    page: "bodies.md",
    fast: "dp 0.02 m, CFL 0.4, 1 s; Fz within 2%, sideways < 1%",
    full: "dp 0.02 m, CFL 0.2, 1 s; the same bounds",
    run: |tier| archimedes(tier, "archimedes-2d", 0.2 * 0.12, 1.0),
};

pub const CASE_3D: Case = Case {
    name: "archimedes-3d",
    title: "Submerged block feels its displaced weight, 3-D",
    reference: "Archimedes, ρ0 g V",
    page: "bodies.md",
    fast: "dp 0.04 m, CFL 0.4, 0.5 s; Fz within 2%, sideways < 1%",
    full: "dp 0.04 m, CFL 0.2, 0.8 s; the same bounds",
    run: |tier| {
        archimedes(
            tier,
            "archimedes-3d",
            0.16 * 0.16 * 0.16,
            tier.pick(0.5, 0.8),
        )
    },
};

fn archimedes(tier: Tier, scene: &str, volume: f64, until: f64) -> CaseReport {
    let mut c = Check::new(
        scene,
        tier,
        format!("{scene}, scene dp, {until} s, mean from 0.3 s"),
    );
    let mut s = builtin(scene);
    super::fast_cfl(tier, &mut s);
    let r = run_scene(&s, None, Some(until), scene);
    if !completed(&mut c, &r) {
        return c.finish();
    }
    let rec = records(&r, "block");
    let t0 = 0.3;
    let fz = mean(rec, t0, until, |r| r.fluid.force.z);
    let fx = mean(rec, t0, until, |r| r.fluid.force.x.abs());
    let fy = mean(rec, t0, until, |r| r.fluid.force.y.abs());
    let want = 1000.0 * 9.81 * volume;
    c.figure("Fz against ρ0 g V", pct(fz, want), "%", Bound::Abs(2.0));
    c.figure(
        "mean |Fx| / ρ0 g V",
        100.0 * fx / want,
        "%",
        Bound::AtMost(1.0),
    );
    c.figure(
        "mean |Fy| / ρ0 g V",
        100.0 * fy / want,
        "%",
        Bound::AtMost(1.0),
    );
    c.finish()
}
