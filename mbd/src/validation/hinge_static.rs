//! Static deflection of the hinge spring under a constant load.

use super::fixture::{HingeCase, HINGE_AXIS, HINGE_POINT};
use crate::composite::{composite, paper_cylinder_parts};
use crate::frequency::stiffness_for_frequency;
use crate::math::DVec3;
use crate::{SpringModel, Wrench};

fn settle(
    model: SpringModel,
    load: impl Fn(&mut crate::BodyGraph, crate::BodyId),
) -> (f64, crate::JointState, f64) {
    let c = composite(&paper_cylinder_parts());
    let k = stiffness_for_frequency(6.466, c.inertia_about_axis);
    let mut case = HingeCase::paper(k);
    // Damping ratio 0.7: the oscillation dies within a second.
    case.damping = 2.0 * 0.7 * (k * c.inertia_about_axis).sqrt();
    case.initial_angle = 0.0;
    case.model = model;
    let (mut g, body, hinge) = case.build();
    for _ in 0..15_000 {
        load(&mut g, body);
        g.step(1e-4).unwrap();
    }
    (k, g.joint_state(hinge).unwrap(), c.lever_arm)
}

/// Reference: a linear torsional spring deflects θ = T/k under a constant torque T, and the joint
/// then holds the body against it: its torque about the axis is −T. Tolerance 0.5% (the issue's);
/// after 1.5 s at damping ratio 0.7 the transient is below 1e-15 of the deflection, so what is
/// left is the spring itself. Both spring models.
#[test]
fn constant_torque_deflects_by_t_over_k() {
    let torque = 100.0;
    for model in [SpringModel::Motor, SpringModel::Explicit] {
        let (k, j, _) = settle(model, |g, b| {
            g.set_wrench(b, Wrench::new(DVec3::ZERO, HINGE_AXIS * torque))
        });
        let expected = torque / k;
        let err = j.angle / expected - 1.0;
        let t_err = -j.reaction_torque.dot(HINGE_AXIS) / torque - 1.0;
        println!("{model:?}: θ = {:.6e} rad vs T/k = {expected:.6e}, error {err:+.2e}; joint torque error {t_err:+.2e}", j.angle);
        assert!(err.abs() < 5e-3, "{model:?}: {}", j.angle);
        assert!(
            t_err.abs() < 5e-3,
            "{model:?}: joint torque {:?}",
            j.reaction_torque
        );
    }
}

/// A horizontal force at the cylinder's foot (z = −0.8 m, 1.145 m below the axis), handed in as a
/// force at a point: θ = −F·1.145/k, and the hinge pushes back with −F. Same tolerance.
#[test]
fn force_at_the_foot_deflects_and_is_reacted() {
    let force = DVec3::new(100.0, 0.0, 0.0);
    let foot = DVec3::new(0.0, 0.0, -0.8);
    let (k, j, _) = settle(SpringModel::Motor, |g, b| {
        let com = g.body_state(b).com;
        g.set_wrench(b, Wrench::force_at(force, foot, com));
    });
    let arm = HINGE_POINT.z - foot.z;
    let expected = -force.x * arm / k;
    let err = j.angle / expected - 1.0;
    let f_err = (j.reaction_force + force).length() / force.length();
    let drift = (j.anchor - HINGE_POINT).length();
    println!("foot force: θ = {:.6e} vs {expected:.6e}, error {err:+.2e}; reaction {:?}; pivot moved {drift:.1e} m", j.angle, j.reaction_force);
    assert!(err.abs() < 5e-3);
    assert!(f_err < 5e-3);
    // The pivot is a hard constraint: under 100 N it must not give measurably.
    assert!(drift < 1e-9, "pivot moved {drift} m");
}
