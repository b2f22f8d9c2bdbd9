//! Prescribed motion follows its function.

use crate::math::{DQuat, DVec3, Pose};
use crate::{BodyGraph, BodySpec, GraphConfig, Inertia, MassProps, Prescribed, Sinusoid};
use std::f64::consts::TAU;

fn paddle() -> MassProps {
    // Centre of mass away from the body origin, so the secant must handle the offset.
    MassProps::new(
        40.0,
        DVec3::new(0.0, 0.0, 0.5),
        Inertia::diagonal(DVec3::new(4.0, 3.0, 2.0)),
    )
}

/// Reference: the function itself, x(t) = A sin(2π f t + φ). Positions are reached by a secant
/// velocity from the body's actual pose each step, so the error is round-off that does not
/// accumulate: tolerance 1e-12 m over 4,000 steps. The reported velocity is the motion's own,
/// to the same order. The drive's force is m ẍ − m g against nothing else.
#[test]
fn piston_follows_its_sinusoid() {
    let (a, f, phase) = (0.05, 0.8, 0.4);
    let dir = DVec3::new(1.0, 0.0, 0.0);
    let mut b = BodyGraph::builder(GraphConfig::default());
    let start = Pose::from_translation(DVec3::new(-3.0, 0.0, 0.5));
    let body = b
        .add_body(BodySpec::new("piston", paddle()).with_pose(start))
        .unwrap();
    let drive = b
        .add(Prescribed::new(
            "drive",
            body,
            Sinusoid::translation(dir, a, f, phase),
        ))
        .unwrap();
    let mut g = b.build();
    let (mut worst_x, mut worst_v, mut worst_f): (f64, f64, f64) = (0.0, 0.0, 0.0);
    let w = TAU * f;
    for _ in 0..4_000 {
        g.step(1e-3).unwrap();
        let t = g.time();
        let s = g.body_state(body);
        let x = -3.0 + a * (w * t + phase).sin();
        let v = a * w * (w * t + phase).cos();
        // The drive must supply m ẍ along x and carry the weight.
        let drive = g.joint_state(drive).unwrap().reaction_force;
        let expected = DVec3::new(-40.0 * a * w * w * (w * t + phase).sin(), 0.0, 40.0 * 9.81);
        worst_f = worst_f.max((drive - expected).length());
        worst_x = worst_x.max((s.position - DVec3::new(x, 0.0, 0.5)).length());
        worst_v = worst_v.max((s.linvel - DVec3::new(v, 0.0, 0.0)).length());
        assert!(s.angvel.length() < 1e-12 && (s.rotation.w - 1.0).abs() < 1e-12);
    }
    let peak = 40.0 * a * w * w;
    println!(
        "piston: worst position error {worst_x:.2e} m, velocity error {worst_v:.2e} m/s, \
         drive force error {worst_f:.2e} N of {peak:.2} N"
    );
    assert!(worst_x < 1e-12 && worst_v < 1e-12);
    // The drive force is the last substep's average, the formula its end: ω·h/2 ≈ 6e-4 apart.
    assert!(worst_f < 2e-3 * peak);
}

/// A flap rotating about a hinge at the tank bottom: every body point follows the rotation, and
/// the reported velocity is ω × (x − hinge). Same reference and tolerance (1e-12 rad, 1e-11 m/s
/// since velocities here reach 0.5 m/s).
#[test]
fn flap_follows_its_rotation() {
    let (a, f) = (0.1, 0.5);
    let hinge = DVec3::new(0.0, 0.0, -1.0);
    let mut b = BodyGraph::builder(GraphConfig::default());
    let body = b.add_body(BodySpec::new("flap", paddle())).unwrap();
    b.add(Prescribed::new(
        "drive",
        body,
        Sinusoid::rotation(hinge, DVec3::Y, a, f, 0.0),
    ))
    .unwrap();
    let mut g = b.build();
    let tip_local = DVec3::new(0.0, 0.0, 0.3);
    let (mut worst_a, mut worst_v): (f64, f64) = (0.0, 0.0);
    for _ in 0..4_000 {
        g.step(1e-3).unwrap();
        let t = g.time();
        let s = g.body_state(body);
        let angle = a * (TAU * f * t).sin();
        let rate = a * TAU * f * (TAU * f * t).cos();
        let q = DQuat::from_axis_angle(DVec3::Y, angle);
        // Not `angle_between`: its acos loses half the digits near zero.
        worst_a = worst_a.max(2.0 * (s.rotation * q.inverse()).xyz().length());
        let tip = s.to_world(tip_local);
        let expected_tip = hinge + q * (tip_local - hinge);
        worst_a = worst_a.max((tip - expected_tip).length());
        let v_expected = (DVec3::Y * rate).cross(tip - hinge);
        worst_v = worst_v.max((s.velocity_at(tip) - v_expected).length());
    }
    println!("flap: worst rotation/position error {worst_a:.2e}, velocity error {worst_v:.2e} m/s");
    assert!(worst_a < 1e-12 && worst_v < 1e-11);
}
