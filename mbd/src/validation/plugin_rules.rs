//! The plug-in contract: a body type written outside the crate's elements, and the rules the
//! graph enforces on what elements do.

use crate::math::DVec3;
use crate::{
    Assembly, BeforeStep, BodyGraph, BodyId, BodySpec, Element, Fixed, GraphConfig, Hinge, Inertia,
    MassProps, MbdError, Prescribed, Sinusoid, Wrench,
};

fn props() -> MassProps {
    MassProps::new(2.0, DVec3::ZERO, Inertia::diagonal(DVec3::splat(0.5)))
}

/// A constant thrust, written only against the public API, as a user's new body type would be.
struct Thruster {
    body: BodyId,
    force: DVec3,
}

impl Element for Thruster {
    fn name(&self) -> &str {
        "thruster"
    }
    fn install(&mut self, asm: &mut Assembly<'_>) -> Result<(), MbdError> {
        asm.body_name(self.body).map(|_| ())
    }
    fn before_step(&self, ctx: &mut BeforeStep<'_>) {
        ctx.add_wrench(self.body, Wrench::new(self.force, DVec3::ZERO));
    }
}

/// Reference: x = ½ (F/m) t² for a free body under a constant force, no gravity. Rapier's
/// substepped symplectic Euler gives x = ½ a t² (1 + 1/N) after N substeps in all, so the
/// tolerance is that term (1e-3 after 1,000 steps of 4 substeps, plus round-off).
#[test]
fn a_user_element_loads_its_body() {
    let mut b = BodyGraph::builder(GraphConfig {
        gravity: DVec3::ZERO,
        ..Default::default()
    });
    let body = b.add_body(BodySpec::new("probe", props())).unwrap();
    b.add(Thruster {
        body,
        force: DVec3::new(4.0, 0.0, 0.0),
    })
    .unwrap();
    let mut g = b.build();
    for _ in 0..1000 {
        g.step(1e-3).unwrap();
    }
    let x = g.body_state(body).position.x;
    let expected = 0.5 * 2.0 * 1.0;
    assert!((x / expected - 1.0).abs() < 1.1e-3, "x = {x}");
    assert_eq!(g.applied_wrench(body).force, DVec3::new(4.0, 0.0, 0.0));
}

#[test]
fn a_body_is_held_by_one_element_only() {
    let mut b = BodyGraph::builder(GraphConfig::default());
    let body = b.add_body(BodySpec::new("cylinder", props())).unwrap();
    b.add(Fixed::new("support", body)).unwrap();
    let e = b
        .add(Hinge::new("hinge", body, DVec3::ZERO, DVec3::Y))
        .err()
        .unwrap();
    assert!(matches!(e, MbdError::SupportConflict { .. }), "{e}");
    let e = b
        .add(Prescribed::new(
            "support",
            body,
            Sinusoid::translation(DVec3::X, 1.0, 1.0, 0.0),
        ))
        .err()
        .unwrap();
    assert_eq!(e, MbdError::DuplicateName("support".into()));
    let e = b
        .add_body(BodySpec::new("cylinder", props()))
        .err()
        .unwrap();
    assert_eq!(e, MbdError::DuplicateName("cylinder".into()));
}

#[test]
fn bad_input_is_refused_with_its_name() {
    let mut b = BodyGraph::builder(GraphConfig::default());
    let mut p = props();
    p.inertia = Inertia::diagonal(DVec3::new(1.0, 1.0, 0.0));
    let e = b
        .add_body(BodySpec::new("flat", p))
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("flat") && e.contains("positive"), "{e}");
    let body = b.add_body(BodySpec::new("ok", props())).unwrap();
    let e = b
        .add(Hinge::new("h", body, DVec3::ZERO, DVec3::ZERO))
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("`h`") && e.contains("axis"), "{e}");
    let e = b
        .add(Hinge::new("h", body, DVec3::ZERO, DVec3::Y).spring(-1.0, 0.0))
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("stiffness"), "{e}");
    // A refused element leaves its name free.
    b.add(Hinge::new("h", body, DVec3::ZERO, DVec3::Y)).unwrap();
    let mut g = b.build();
    assert_eq!(g.step(0.0), Err(MbdError::InvalidTimeStep(0.0)));
    g.set_wrench(
        body,
        Wrench::new(DVec3::new(f64::NAN, 0.0, 0.0), DVec3::ZERO),
    );
    assert!(matches!(g.step(1e-3), Err(MbdError::NonFiniteLoad { .. })));
}

#[test]
fn a_snapshot_fits_only_its_own_graph() {
    let mut b = BodyGraph::builder(GraphConfig::default());
    b.add_body(BodySpec::new("a", props())).unwrap();
    let g1 = b.build();
    let mut b = BodyGraph::builder(GraphConfig::default());
    b.add_body(BodySpec::new("b", props())).unwrap();
    let mut g2 = b.build();
    assert_eq!(g2.restore(&g1.snapshot()), Err(MbdError::SnapshotMismatch));
}
