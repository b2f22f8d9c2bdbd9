//! The hinge's reaction force, from rapier's joint impulses.

use super::fixture::HingeCase;
use crate::composite::{composite, paper_cylinder_parts};
use crate::frequency::stiffness_for_frequency;
use crate::math::DVec3;

/// Reference: a body hanging still on its hinge is held up by exactly its weight, m g, with no
/// torque. Tolerance 1e-9 relative: nothing moves, so only round-off separates the two.
#[test]
fn hanging_body_is_held_by_its_weight() {
    let c = composite(&paper_cylinder_parts());
    let mut case = HingeCase::paper(stiffness_for_frequency(6.466, c.inertia_about_axis));
    case.gravity = 9.81;
    case.initial_angle = 0.0;
    let (mut g, _, hinge) = case.build();
    for _ in 0..100 {
        g.step(1e-4).unwrap();
    }
    let j = g.joint_state(hinge).unwrap();
    let weight = c.mass * 9.81;
    let err = (j.reaction_force - DVec3::Z * weight).length() / weight;
    println!(
        "hanging: reaction {:?} N vs m g = {weight:.6} N, error {err:.1e}; torque {:?}",
        j.reaction_force, j.reaction_torque
    );
    assert!(err < 1e-9, "{:?}", j.reaction_force);
    assert!(j.reaction_torque.length() < 1e-9 * weight);
}

/// Reference: the rigid-body kinematics of the swinging body. With angular acceleration
/// α = (−kθ + ((c − p) × m g)·a)/I about the axis a, the hinge must supply
/// R = m (α a × r + ω a × (ω a × r)) − m g, r = c − p, and its torque about the pivot along the
/// axis is the spring's, −kθ. The graph reports the average over the last substep (h = 25 µs)
/// and the formula is evaluated at its end, so they differ by at most about h/2 times the rate of
/// change: 0.3 N against a 610 N peak. Tolerance 0.1% of the peak.
#[test]
fn swinging_reaction_matches_rigid_body_kinematics() {
    let c = composite(&paper_cylinder_parts());
    let k = stiffness_for_frequency(6.466, c.inertia_about_axis);
    let mut case = HingeCase::paper(k);
    case.gravity = 9.81;
    case.initial_angle = 0.02;
    let (mut g, body, hinge) = case.build();
    let gravity = DVec3::new(0.0, 0.0, -9.81);
    let weight = c.mass * gravity;
    let (mut worst_f, mut worst_t, mut peak, mut peak_t): (f64, f64, f64, f64) =
        (0.0, 0.0, 0.0, 0.0);
    for _ in 0..3_000 {
        g.step(1e-4).unwrap();
        let s = g.body_state(body);
        let j = g.joint_state(hinge).unwrap();
        let a = j.axis;
        let r = s.com - j.anchor;
        let alpha = (-k * j.angle + r.cross(weight).dot(a)) / c.inertia_about_axis;
        let w = a * j.angle_rate;
        let expected = c.mass * ((a * alpha).cross(r) + w.cross(w.cross(r))) - weight;
        worst_f = worst_f.max((j.reaction_force - expected).length());
        peak = peak.max((expected + weight).length());
        worst_t = worst_t.max((j.reaction_torque - a * (-k * j.angle)).length());
        peak_t = peak_t.max(k * j.angle.abs());
    }
    println!(
        "swinging: worst reaction error {worst_f:.3e} N of a {peak:.1} N peak ({:.1e}); \
         worst torque error {worst_t:.3e} N m of {peak_t:.1} N m ({:.1e})",
        worst_f / peak,
        worst_t / peak_t
    );
    assert!(worst_f < 1e-3 * peak);
    assert!(worst_t < 1e-3 * peak_t);
}
