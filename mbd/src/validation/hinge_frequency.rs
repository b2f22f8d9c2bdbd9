//! Test (a) of issue 4: the paper's hinged cylinder in air runs at 6.466 Hz.

use super::fixture::{record_angle, HingeCase};
use super::measure::zero_crossing_frequency;
use crate::composite::{composite, paper_cylinder_parts};
use crate::frequency::{hinge_frequency, stiffness_for_frequency};

/// Reference: Yang et al. (2024), Eq. 15–16: k = (2π f_n)² I with I = 14.844 kg m² and
/// f_n = 6.466 Hz; without gravity the body must oscillate at exactly f_n.
/// Tolerance 0.1% (the issue's): the measurement itself resolves 1e-6 over 100 periods, and the
/// integrator's phase error at dt = 1e-4 s (ω·h ≈ 1e-3 per substep) is of order 1e-6, so 0.1%
/// would catch a wrong spring model (rapier's AccelerationBased one is off by far more with the
/// centre of mass 0.64 m below the axis) without being tight against round-off.
#[test]
fn paper_hinge_in_air_runs_at_6_466_hz() {
    let c = composite(&paper_cylinder_parts());
    let k = stiffness_for_frequency(6.466, c.inertia_about_axis);
    let (mut g, _, hinge) = HingeCase::paper(k).build();
    let declared = g.natural_frequencies()[0].1;
    assert!((declared - 6.466).abs() < 1e-9, "declared {declared}");

    let dt = 1e-4; // an SPH-sized step: 1,547 steps per period
    let steps = (100.0 / 6.466 / dt) as usize;
    let clock = std::time::Instant::now();
    let (t, a) = record_angle(&mut g, hinge, dt, steps);
    let per_step = clock.elapsed().as_secs_f64() / steps as f64;
    let f = zero_crossing_frequency(&t, &a);
    let err = f / 6.466 - 1.0;
    println!(
        "paper hinge, no gravity, dt = {dt} s, 4 substeps: f = {f:.6} Hz, error {err:.2e} \
         ({:.1} µs per step)",
        per_step * 1e6
    );
    assert!(err.abs() < 1e-3, "f = {f} Hz");
}

/// The same under gravity with the centre of mass on the axis: gravity has no lever, so the
/// frequency is again √(k/I)/2π. Same reference and tolerance.
#[test]
fn paper_hinge_with_gravity_and_centre_of_mass_on_the_axis() {
    let c = composite(&paper_cylinder_parts());
    let k = stiffness_for_frequency(6.466, c.inertia_about_axis);
    let mut case = HingeCase::paper(k);
    case.gravity = 9.81;
    case.lever_arm = 0.0;
    let (mut g, _, hinge) = case.build();
    let expected = hinge_frequency(k, c.mass, 9.81, 0.0, c.inertia_about_axis).unwrap();
    let dt = 1e-4;
    let (t, a) = record_angle(&mut g, hinge, dt, (100.0 / expected / dt) as usize);
    let f = zero_crossing_frequency(&t, &a);
    let err = f / expected - 1.0;
    println!("paper hinge, gravity, centre of mass on the axis: f = {f:.6} Hz, error {err:.2e}");
    assert!(err.abs() < 1e-3, "f = {f} Hz");
}
