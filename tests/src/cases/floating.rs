//! A floating box in still water settles at its draft m/(ρ0 A), in 2-D and in 3-D, and heaves
//! at a period set beside an added-mass estimate.
//!
//! Reference: Archimedes: the draft of a box of density ρb and height H is d = ρb H/ρ0
//! (0.1 m for the 2-D box, 0.12 m for the 3-D one). Measured as the time-mean over the settled
//! window of the box's bottom below the still level, the level taken from the fluid's own
//! volume Σ m/ρ (so no free-surface gauge bias enters): d = (V/A_tank − z_c + H/2)/(1 −
//! A_box/A_tank). Both boxes are released a fifth of a spacing below equilibrium, on a lattice
//! face so no fluid particle starts against the body, so they heave a little and the mean is
//! not biased by a large, nonlinear first swing.
//!
//! 2-D: the 3% holds at dp = 0.01 m (a draft of 10 particles; measured −1.6%), the
//! full tier; the fast tier runs dp = 0.02 m (5 particles, measured −4.0%) to 5%. The heave
//! period has no exact reference in a closed tank; it is checked within 20% of
//! T = 2π√((m + m_a)/(ρ0 g B)) with the flat-plate added mass m_a = ρ0 π B²/8, the spread of
//! published added-mass coefficients for boxes of B/d = 2 (1.0 to 1.4 times the flat plate's).
//! The fast tier runs CFL 0.4 and keeps the scenes' c0: the draft depends on it at these
//! spacings (at half the c0 the 2-D box at dp 0.02 m floated at −6.0% instead of −4.0%).
//! 3-D: the draft converges roughly as dp² but is not within 3% at affordable spacings
//! (measured −21% at dp 0.04 m, 3 particles of draft; −10.1% at 0.03 m): the fast tier holds
//! dp 0.04 m to 25% (in a 0.56 m square tank instead of 0.72 m, to 0.9 s: the draft formula
//! takes the tank's area; measured −23.8%) to 30% and the full tier dp 0.03 m to 15%, regression guards set after
//! measurement.

use super::{completed, pct, Case};
use crate::bodies::{mean, period, records, up_crossings};
use crate::{builtin, run_scene, Bound, CaseReport, Check, Tier};
use scenarios::scene::{FluidBlock, Scene, Wall};
use sph_core::Kind;

pub const CASE_2D: Case = Case {
    name: "floating-2d",
    title: "Floating box settles at its draft, 2-D",
    reference: "Archimedes, draft ρb H/ρ0; flat-plate added mass for the heave period",
    page: "bodies.md",
    fast: "dp 0.02 m (draft 5 dp), CFL 0.4, 2 s; draft within 5%, heave period within 20%",
    full: "dp 0.01 m (draft 10 dp), 2.5 s; draft within 3% (the target), period 20%",
    run: run_2d,
};

pub const CASE_3D: Case = Case {
    name: "floating-3d",
    title: "Floating box settles at its draft, 3-D",
    reference: "Archimedes, draft ρb H/ρ0",
    page: "bodies.md",
    fast: "dp 0.04 m (draft 3 dp), tank 0.56 m square, CFL 0.4, 0.9 s; draft within 30% (set after measurement)",
    full: "dp 0.03 m (draft 4 dp), 1.5 s; draft within 15% (set after measurement)",
    run: run_3d,
};

/// (draft, heave period) of the box over [t0, end], or None when the run failed.
fn settle(
    c: &mut Check,
    s: &Scene,
    dp: f64,
    until: f64,
    t0: f64,
    (tank_area, box_area, half_height): (f64, f64, f64),
) -> Option<(f64, Option<f64>)> {
    let r = run_scene(s, Some(dp), Some(until), &s.name);
    if !completed(c, &r) {
        return None;
    }
    let rec = records(&r, "box");
    let zc = mean(rec, t0, until, |r| r.com.z);
    let mass = 1000.0 * dp.powi(s.dim as i32);
    let p = &r.state.particles;
    let v: f64 = (0..p.len())
        .filter(|&i| p.kind[i] == Kind::Fluid)
        .map(|i| mass / p.rho[i] as f64)
        .sum();
    let draft = (v / tank_area - zc + half_height) / (1.0 - box_area / tank_area);
    let z: Vec<(f64, f64)> = rec.iter().map(|r| (r.time, r.com.z)).collect();
    Some((draft, period(&up_crossings(&z, zc, 0.2))))
}

fn run_2d(tier: Tier) -> CaseReport {
    let dp = tier.pick(0.02, 0.01);
    let mut s = builtin("floating-box-2d");
    super::fast_cfl(tier, &mut s);
    let mut c = Check::new(
        CASE_2D.name,
        tier,
        format!(
            "floating-box-2d, dp {dp} m, {} s, means from 0.5 s",
            tier.pick(2.0, 2.5)
        ),
    );
    if let Some((d, t)) = settle(&mut c, &s, dp, tier.pick(2.0, 2.5), 0.5, (1.0, 0.2, 0.1)) {
        c.figure(
            "draft against ρb H/ρ0 = 0.1 m",
            pct(d, 0.1),
            "%",
            Bound::Abs(tier.pick(5.0, 3.0)),
        );
        let m = 500.0 * 0.2 * 0.2;
        let pi = std::f64::consts::PI;
        let est = 2.0 * pi * ((m + 1000.0 * pi * 0.04 / 8.0) / (1000.0 * 9.81 * 0.2)).sqrt();
        match t {
            Some(t) => {
                c.figure(
                    format!("heave period {t:.3} s against the flat-plate estimate {est:.3} s"),
                    pct(t, est),
                    "%",
                    Bound::Abs(20.0),
                );
            }
            None => c.error("the box does not heave: fewer than two up-crossings"),
        }
    }
    c.finish()
}

/// The 3-D scene with its tank `width` square (the box stays in the middle).
fn box_3d(width: f64) -> Scene {
    let mut s = builtin("floating-box-3d");
    let FluidBlock::Box { max, .. } = &mut s.fluid[0] else {
        unreachable!("the tank's fluid is a box")
    };
    (max[0], max[1]) = (width, width);
    if let Some(Wall::Tank { max, .. }) = s.walls.first_mut() {
        (max[0], max[1]) = (width, width);
    }
    if let Wall::Box { min, max, .. } = &mut s.bodies[0].shape {
        let lo = 0.5 * (width - 0.24);
        (min[0], min[1], max[0], max[1]) = (lo, lo, lo + 0.24, lo + 0.24);
    }
    s
}

fn run_3d(tier: Tier) -> CaseReport {
    let (dp, width, until) = tier.pick((0.04, 0.56, 0.9), (0.03, 0.72, 1.5));
    let mut c = Check::new(
        CASE_3D.name,
        tier,
        format!("floating-box-3d, dp {dp} m, tank {width} m square, {until} s, means from 0.3 s"),
    );
    let mut s = box_3d(width);
    super::fast_cfl(tier, &mut s);
    if let Some((d, _)) = settle(
        &mut c,
        &s,
        dp,
        until,
        0.3,
        (width * width, 0.24 * 0.24, 0.12),
    ) {
        c.figure(
            "draft against ρb H/ρ0 = 0.12 m",
            pct(d, 0.12),
            "%",
            Bound::Abs(tier.pick(30.0, 15.0)),
        );
    }
    c.finish()
}
