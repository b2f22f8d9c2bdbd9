//! Snapshot and restore: the predictor–corrector contract and checkpoints.

use super::fixture::{paper_body, HINGE_AXIS, HINGE_POINT};
use crate::math::DVec3;
use crate::{
    BodyGraph, BodySpec, Free, GraphConfig, Hinge, Inertia, MassProps, Mooring, Prescribed,
    Sinusoid, Snapshot, Wrench,
};

/// Every kind of element at once, so that every kind of state is in the snapshot.
fn graph() -> BodyGraph {
    let mut b = BodyGraph::builder(GraphConfig::default());
    let (props, _) = paper_body(0.6445, 14.844);
    let cyl = b.add_body(BodySpec::new("cylinder", props)).unwrap();
    b.add(
        Hinge::new("hinge", cyl, HINGE_POINT, HINGE_AXIS)
            .spring(24_501.0, 5.0)
            .initial(0.01, 0.3),
    )
    .unwrap();
    let box_props = MassProps::new(
        3.0,
        DVec3::new(0.1, 0.0, 0.0),
        Inertia::diagonal(DVec3::new(0.2, 0.3, 0.25)),
    );
    let float = b.add_body(BodySpec::new("float", box_props)).unwrap();
    b.add(
        Free::new("free", float)
            .with_velocity(DVec3::new(0.1, 0.0, 0.2), DVec3::new(0.5, -0.2, 1.0)),
    )
    .unwrap();
    b.add(
        Mooring::new(
            "line",
            float,
            DVec3::new(0.3, 0.0, 0.0),
            DVec3::new(2.0, 0.0, -1.0),
            800.0,
        )
        .damping(3.0)
        .rest_length(1.5),
    )
    .unwrap();
    let paddle = b.add_body(BodySpec::new("paddle", box_props)).unwrap();
    b.add(Prescribed::new(
        "drive",
        paddle,
        Sinusoid::translation(DVec3::X, 0.05, 0.8, 0.0),
    ))
    .unwrap();
    b.build()
}

/// The load "the fluid" hands in: varies with time and with the body's own state, as SPH's does.
fn load(g: &BodyGraph, n: usize, half: bool) -> [Wrench; 2] {
    let s = g.body_state(crate::BodyId(0));
    let f = (n as f64 * 0.37).sin() * 40.0 + if half { 3.0 } else { 0.0 };
    [
        Wrench::new(
            DVec3::new(f, 0.0, -2.0 * s.linvel.x),
            DVec3::new(0.0, f * 0.3, 0.0),
        ),
        Wrench::new(
            DVec3::new(0.0, f * 0.1, 1.0),
            DVec3::new(0.01 * f, 0.0, 0.0),
        ),
    ]
}

fn apply(g: &mut BodyGraph, w: [Wrench; 2]) {
    g.set_wrench(crate::BodyId(0), w[0]);
    g.set_wrench(crate::BodyId(1), w[1]);
}

/// Every number a caller reads, as bits.
fn fingerprint(g: &BodyGraph) -> Vec<u64> {
    let mut out = vec![g.time().to_bits()];
    for id in g.body_ids() {
        let s = g.body_state(id);
        for v in [
            s.position,
            s.com,
            s.linvel,
            s.angvel,
            DVec3::new(s.rotation.x, s.rotation.y, s.rotation.z),
        ] {
            out.extend(v.to_array().map(f64::to_bits));
        }
        out.push(s.rotation.w.to_bits());
    }
    for e in g.element_ids() {
        if let Some(j) = g.joint_state(e) {
            for v in [j.reaction_force, j.reaction_torque, j.anchor] {
                out.extend(v.to_array().map(f64::to_bits));
            }
            out.push(j.angle.to_bits());
        }
    }
    out
}

/// Reference: the same run stepped straight through. The predictor–corrector path takes a
/// snapshot, steps dt/2 under other loads, restores, and steps dt under the loads of the straight
/// run; the result must be identical to the last bit, every step, or the SPH corrector would start
/// from a state the predictor had touched.
#[test]
fn predictor_corrector_replays_bit_for_bit() {
    let dt = 2e-4;
    let mut straight = graph();
    let mut pc = graph();
    for n in 0..300 {
        let w = load(&straight, n, false);
        apply(&mut straight, w);
        straight.step(dt).unwrap();

        let start = pc.snapshot();
        let w_pred = load(&pc, n, true);
        apply(&mut pc, w_pred);
        pc.step(dt / 2.0).unwrap();
        pc.restore(&start).unwrap();
        let w = load(&pc, n, false);
        apply(&mut pc, w);
        pc.step(dt).unwrap();
        assert_eq!(
            fingerprint(&straight),
            fingerprint(&pc),
            "diverged at step {n}"
        );
    }
}

/// Reference: the straight run again. A checkpoint written as JSON halfway, read back into a graph
/// rebuilt from scratch, must continue to the same bits (serde_json writes f64 exactly).
#[test]
fn checkpoint_through_json_continues_bit_for_bit() {
    let dt = 2e-4;
    let mut straight = graph();
    let mut json = String::new();
    for n in 0..200 {
        if n == 100 {
            json = serde_json::to_string(&straight.snapshot()).unwrap();
        }
        let w = load(&straight, n, false);
        apply(&mut straight, w);
        straight.step(dt).unwrap();
    }
    let mut resumed = graph();
    let snap: Snapshot = serde_json::from_str(&json).unwrap();
    assert_eq!(snap.steps(), 100);
    resumed.restore(&snap).unwrap();
    for n in 100..200 {
        let w = load(&resumed, n, false);
        apply(&mut resumed, w);
        resumed.step(dt).unwrap();
    }
    println!("checkpoint: {} bytes of JSON for 3 bodies", json.len());
    assert_eq!(fingerprint(&straight), fingerprint(&resumed));
}
