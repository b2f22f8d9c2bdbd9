//! Energy behaviour of the undamped hinge over 100 periods: how rapier's integration treats a
//! spring that should keep its amplitude forever.

use super::fixture::{record_angle, HingeCase};
use super::measure::half_period_peaks;
use crate::composite::{composite, paper_cylinder_parts};
use crate::frequency::stiffness_for_frequency;
use crate::SpringModel;
use std::f64::consts::TAU;

/// Amplitude and energy at the end over those at the start.
fn decay(model: SpringModel, substeps: usize, dt: f64) -> (f64, f64) {
    let c = composite(&paper_cylinder_parts());
    let k = stiffness_for_frequency(6.466, c.inertia_about_axis);
    let mut case = HingeCase::paper(k);
    case.model = model;
    case.substeps = substeps;
    let (mut g, _, hinge) = case.build();
    let e0 = g.energy().total();
    let (_, a) = record_angle(&mut g, hinge, dt, (100.0 / 6.466 / dt) as usize);
    let p = half_period_peaks(&a);
    (p[p.len() - 2] / p[1], g.energy().total() / e0)
}

/// Reference: the undamped spring keeps its amplitude exactly. The motor spring is implicit Euler
/// per substep h = dt/substeps, which decays the amplitude as exp(−ω² h t / 2); over 100 periods at
/// 6.466 Hz, dt = 1e-4 s, 4 substeps that is about 27%. The test pins the measured decay to that
/// prediction (within 5% of its exponent), so a change in rapier's spring shows. The explicit
/// torque model is symplectic Euler per substep, with no secular drift: its amplitude must hold
/// within 0.1% (its bounded wobble is of order ω·h, 1e-3 at dt = 1e-3 s).
#[test]
fn amplitude_drift_over_100_periods() {
    let w = TAU * 6.466;
    let t = 100.0 / 6.466;
    for &(substeps, dt) in &[(4, 1e-4), (1, 1e-4), (16, 1e-4), (4, 2.5e-5)] {
        let (r, e) = decay(SpringModel::Motor, substeps, dt);
        let h = dt / substeps as f64;
        let predicted = (-w * w * h * t / 2.0).exp();
        println!(
            "motor spring, dt = {dt:.1e} s, {substeps} substeps: amplitude after 100 periods {:.4} of start \
             (implicit-Euler prediction {predicted:.4}; damping ratio ω·h/2 = {:.1e}); energy {e:.4}",
            r,
            w * h / 2.0
        );
        assert!(
            (r.ln() / predicted.ln() - 1.0).abs() < 0.05,
            "ratio {r} vs {predicted}"
        );
    }
    for &dt in &[1e-4, 1e-3] {
        let (r, e) = decay(SpringModel::Explicit, 4, dt);
        println!("explicit spring, dt = {dt:.0e} s, 4 substeps: amplitude after 100 periods {r:.6} of start, energy {e:.6}");
        assert!((r - 1.0).abs() < 1e-3, "explicit drift {r}");
        assert!((e - 1.0).abs() < 2e-3, "explicit energy {e}");
    }
}
