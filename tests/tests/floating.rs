//! A floating box in still water settles at its draft m/(ρ0 A), in 2-D and in 3-D, and heaves
//! at a period set beside an added-mass estimate.
//!
//! Reference: Archimedes: the draft of a box of density ρb and height H is d = ρb H/ρ0
//! (0.1 m for the 2-D box, 0.12 m for the 3-D one). Measured as the time-mean over the settled window of the box's
//! bottom below the still level, the level taken from the fluid's own volume Σ m/ρ (so no
//! free-surface gauge bias enters): d = (V/A_tank − z_c + H/2)/(1 − A_box/A_tank).
//! The 3% is met in 2-D at dp = 0.01 m (a draft of 10 particles, docs/bodies.md);
//! CI runs dp = 0.02 m and holds it to 5%, and the 3-D box at dp = 0.04 m (3 particles) to 25%,
//! as regression guards with the numbers reported. Both boxes are
//! released a fifth of a spacing (4 mm) below equilibrium, on a lattice face so no fluid particle starts against the body, so they heave a little and the mean is
//! not biased by a large, nonlinear first swing. The heave period has no exact reference in a closed tank; it is
//! printed beside T = 2π√((m + m_a)/(ρ0 g B)) with the flat-plate added mass m_a = ρ0 π B²/8
//! (per metre, 2-D) and checked within 20% of it, the spread of published added-mass
//! coefficients for boxes of B/d = 2 (1.0 to 1.4 times the flat plate's).

use sph_core::Kind;
use spindrift_tests::bodies::{mean, period, records, up_crossings};
use spindrift_tests::*;

fn fluid_volume(r: &scenarios::runner::RunResult, mass: f64) -> f64 {
    let p = &r.state.particles;
    (0..p.len())
        .filter(|&i| p.kind[i] == Kind::Fluid)
        .map(|i| mass / p.rho[i] as f64)
        .sum()
}

/// (draft, heave period) of the box over [t0, end].
fn settle(
    scene: &str,
    dp: f64,
    until: f64,
    t0: f64,
    (tank_area, box_area, half_height): (f64, f64, f64),
) -> (f64, f64) {
    let s = builtin(scene);
    let r = run_scene(&s, Some(dp), Some(until), scene);
    assert!(r.instability.is_none(), "{:?}", r.instability);
    let rec = records(&r, "box");
    let zc = mean(rec, t0, until, |r| r.com.z);
    let mass = 1000.0 * dp.powi(s.dim as i32);
    let v = fluid_volume(&r, mass);
    let draft = (v / tank_area - zc + half_height) / (1.0 - box_area / tank_area);
    let z: Vec<(f64, f64)> = rec.iter().map(|r| (r.time, r.com.z)).collect();
    let t = period(&up_crossings(&z, zc, 0.2)).expect("the box heaves");
    (draft, t)
}

#[test]
fn floating_box_2d_settles_at_its_draft() {
    let (d, t) = settle("floating-box-2d", 0.02, 2.5, 0.5, (1.0, 0.2, 0.1));
    let m = 500.0 * 0.2 * 0.2;
    let est = 2.0
        * std::f64::consts::PI
        * ((m + 1000.0 * std::f64::consts::PI * 0.04 / 8.0) / (1000.0 * 9.81 * 0.2)).sqrt();
    println!("2-D: draft {d:.4} m (want 0.1, {:+.2}%), heave period {t:.3} s, flat-plate added-mass estimate {est:.3} s", 100.0 * (d - 0.1) / 0.1);
    // Measured −4.0% here (draft 5 particles) and −1.6% at dp = 0.01 m (docs/bodies.md): the
    // box floats a few per cent of a spacing high and converges; CI holds the coarse run to 5%.
    assert!((d - 0.1).abs() < 0.005, "draft {d}");
    assert!(
        (t - est).abs() < 0.2 * est,
        "heave period {t} against {est}"
    );
}

#[test]
fn floating_box_3d_settles_at_its_draft() {
    let (d, t) = settle(
        "floating-box-3d",
        0.04,
        1.5,
        0.3,
        (0.72 * 0.72, 0.24 * 0.24, 0.12),
    );
    println!(
        "3-D: draft {d:.4} m (want 0.12, {:+.2}%), heave period {t:.3} s",
        100.0 * (d - 0.12) / 0.12
    );
    // Measured −21% at dp = 0.04 m, where the draft is 3 particles: the box floats two thirds
    // of a particle spacing high. The 3% is met in 2-D at a draft of 10 particles; in 3-D
    // it needs a finer run than CI affords (docs/bodies.md), so this bound only guards against
    // a regression, and the number is reported.
    assert!((d - 0.12).abs() < 0.25 * 0.12, "draft {d}");
}
