//! Stability of the explicit fluid–body coupling at the extremes (the table in docs/bodies.md
//! comes from `cargo run --release -p spindrift-tests --example body_stability`).
//!
//! Measured there at dp = 0.02 m: a floating 0.2 m box is stable from 10 kg/m³ up (its mass
//! 2.5% of its heave added mass, ρ0πB²/8) and goes unstable at 5 kg/m³ and below: with the
//! watch off, a 5 kg/m³ box is thrown out of the water at 1.9 m/s and a 1 kg/m³ box leaves at
//! 220 m/s. A submerged hinged box from 100 to 8,000 kg/m³ on springs up to 50 Hz is stable.
//! This test runs both sides of the boundary: the unstable case must stop within the first
//! 0.05 s with a body error that names the body and the energy, keeping a finite last good
//! state; the stable extremes must run to the end with their energy gain below the limit.

use spindrift_tests::bodies::{floating_case, hinged_case};

#[test]
fn too_light_a_body_is_caught_not_written() {
    let c = floating_case(3.0, 0.2, "stab-light");
    let e = c
        .failure
        .expect("a 3 kg/m³ box is beyond the explicit coupling");
    let msg = e.to_string();
    println!("{msg}");
    assert_eq!(e.kind, sph_core::InstabilityKind::Body);
    assert!(e.time < 0.05, "caught late: {}", e.time);
    assert!(
        msg.contains("'box'") && msg.contains("energy") && msg.contains("too light"),
        "{msg}"
    );
    assert!(c.state_finite, "the kept state must be the last good one");
}

#[test]
fn extremes_inside_the_range_run_through() {
    for (what, c) in [
        ("floating 100 kg/m³", floating_case(100.0, 0.3, "stab-100")),
        (
            "hinged 8000 kg/m³, 50 Hz",
            hinged_case(8000.0, 50.0, 0.3, "stab-8000-50"),
        ),
        (
            "hinged 100 kg/m³, 50 Hz",
            hinged_case(100.0, 50.0, 0.3, "stab-100-50"),
        ),
    ] {
        println!("{what}: {c:?}");
        assert!(c.failure.is_none(), "{what}: {:?}", c.failure);
        assert!(c.reached >= 0.3 - 1e-9 && c.state_finite, "{what}");
        assert!(c.excursion < 0.05, "{what}: moved {}", c.excursion);
    }
}
