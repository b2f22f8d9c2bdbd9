//! Starting a body in motion: the centre-of-mass velocity must agree with the turning.

use super::fixture::{paper_body, HINGE_AXIS, HINGE_POINT};
use crate::math::DVec3;
use crate::{BodyGraph, BodySpec, Free, GraphConfig, Hinge, Inertia, MassProps};

/// Reference: a hinged body with no spring and no gravity, started turning at ω, keeps turning at
/// ω (θ = ω t) with the pivot still. Had only the angular velocity been set, the centre of mass
/// (0.64 m off the axis) would start at rest, and the hinge would have to jerk it into line:
/// the rate would drop by the ratio of inertias about the pivot and about the centre of mass
/// (measured: to 63%, before the graph folded rapier's mass properties in at once). Tolerance
/// 1e-4 relative: rapier's velocity-level pivot with the centre of mass off the axis loses a
/// little of the rotation each substep to the centripetal correction, first order in the step
/// (measured 2.5e-5 after 1 s at dt = 1e-3 s, 2.5e-6 at 1e-4 s).
#[test]
fn hinged_body_started_turning_keeps_its_rate_and_pivot() {
    let mut b = BodyGraph::builder(GraphConfig {
        gravity: DVec3::ZERO,
        ..GraphConfig::default()
    });
    let (props, _) = paper_body(0.6445, 14.844);
    let body = b.add_body(BodySpec::new("cylinder", props)).unwrap();
    let rate = 0.5;
    let hinge = b
        .add(Hinge::new("hinge", body, HINGE_POINT, HINGE_AXIS).initial(0.0, rate))
        .unwrap();
    let mut g = b.build();
    let start = g.joint_state(hinge).unwrap();
    assert!((start.angle_rate - rate).abs() < 1e-15);
    for _ in 0..1000 {
        g.step(1e-3).unwrap();
    }
    let j = g.joint_state(hinge).unwrap();
    println!(
        "started turning: rate {:.12} rad/s (set {rate}), angle {:.12} (ω t = {:.12}), pivot moved {:.1e} m",
        j.angle_rate,
        j.angle,
        rate * g.time(),
        (j.anchor - HINGE_POINT).length()
    );
    assert!((j.angle_rate / rate - 1.0).abs() < 1e-4);
    assert!((j.angle / (rate * g.time()) - 1.0).abs() < 1e-4);
    assert!((j.anchor - HINGE_POINT).length() < 1e-8);
}

/// Reference: the definition of [`Free::with_velocity`]: the body frame's origin starts at the
/// given velocity even though the centre of mass is elsewhere, v_c = v_o + ω × (c − o).
#[test]
fn free_body_origin_starts_at_the_given_velocity() {
    let props = MassProps::new(
        2.0,
        DVec3::new(0.4, 0.0, 0.0),
        Inertia::diagonal(DVec3::splat(0.3)),
    );
    let mut b = BodyGraph::builder(GraphConfig::default());
    let body = b.add_body(BodySpec::new("float", props)).unwrap();
    let (v, w) = (DVec3::new(0.0, 1.0, 0.0), DVec3::new(0.0, 0.0, 2.0));
    b.add(Free::new("free", body).with_velocity(v, w)).unwrap();
    let g = b.build();
    let s = g.body_state(body);
    assert!((s.velocity_at(s.position) - v).length() < 1e-15);
    assert!((s.linvel - (v + w.cross(DVec3::new(0.4, 0.0, 0.0)))).length() < 1e-15);
}
