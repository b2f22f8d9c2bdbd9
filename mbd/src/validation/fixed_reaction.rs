//! A fixed body: does not move, and reports the support reaction.

use crate::math::DVec3;
use crate::{BodyGraph, BodySpec, Fixed, GraphConfig, Inertia, MassProps, Wrench};

/// Reference: statics. A fixed body under a load F at a point and gravity is held by
/// R = −(F + m g), with torque about the anchor −((x − a) × F + (c − a) × m g). Tolerance: round-off
/// (1e-12 relative), since the reaction is the balance itself, not a solver output; the body must
/// not move at all.
#[test]
fn fixed_body_stays_put_and_balances_the_load() {
    let m = 11.5;
    let com = DVec3::new(0.0, 0.0, -0.15);
    let props = MassProps::new(m, com, Inertia::diagonal(DVec3::new(1.6, 1.6, 0.04)));
    let mut b = BodyGraph::builder(GraphConfig::default());
    let body = b.add_body(BodySpec::new("cylinder", props)).unwrap();
    let anchor = DVec3::new(0.0, 0.0, 0.345);
    let fixed = b
        .add(Fixed::new("support", body).anchored_at(anchor))
        .unwrap();
    let mut g = b.build();
    let force = DVec3::new(250.0, -10.0, 30.0);
    let at = DVec3::new(0.08, 0.0, -0.3);
    for _ in 0..50 {
        let c = g.body_state(body).com;
        g.set_wrench(body, Wrench::force_at(force, at, c));
        g.step(1e-4).unwrap();
    }
    let s = g.body_state(body);
    assert_eq!(s.com, com);
    assert_eq!(s.linvel, DVec3::ZERO);
    let j = g.joint_state(fixed).unwrap();
    let weight = DVec3::new(0.0, 0.0, -9.81 * m);
    let r = -(force + weight);
    let t = -((at - anchor).cross(force) + (com - anchor).cross(weight));
    assert!((j.reaction_force - r).length() < 1e-12 * r.length());
    assert!((j.reaction_torque - t).length() < 1e-12 * t.length());
}
