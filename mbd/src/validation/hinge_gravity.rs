//! A hinged body whose centre of mass is off the axis, under gravity: spring plus pendulum.

use super::fixture::{record_angle, HingeCase};
use super::measure::zero_crossing_frequency;
use crate::composite::{composite, paper_cylinder_parts};
use crate::frequency::hinge_frequency;

/// Reference: small oscillations of a compound pendulum on a torsional spring,
/// f = (1/2π)√((k + m g d)/I), d the centre of mass below the axis (VALIDATION.md, "Hinge").
/// The springs are chosen weak (k = 200 and 500 N m/rad) so the gravity term is about half of
/// the total and a missing or doubled pendulum term would be a 20–40% error. Amplitude 1e-3 rad:
/// sin θ ≈ θ shifts the frequency by under 1e-7. Tolerance 0.5% (the issue's); dt = T/2000.
#[test]
fn centre_of_mass_below_and_above_the_axis() {
    let c = composite(&paper_cylinder_parts());
    let i = c.inertia_about_axis;
    // (stiffness, lever arm below the axis): hanging, and standing up on its spring.
    for &(k, d) in &[(200.0, c.lever_arm), (500.0, -c.lever_arm)] {
        let expected = hinge_frequency(k, c.mass, 9.81, d, i).unwrap();
        let mut case = HingeCase::paper(k);
        case.gravity = 9.81;
        case.lever_arm = d;
        let (mut g, _, hinge) = case.build();
        let declared = g.natural_frequencies()[0].1;
        assert!(
            (declared / expected - 1.0).abs() < 1e-12,
            "declared {declared} vs {expected}"
        );
        let dt = 1.0 / (2000.0 * expected);
        let (t, a) = record_angle(&mut g, hinge, dt, 20 * 2000);
        let f = zero_crossing_frequency(&t, &a);
        let err = f / expected - 1.0;
        let spring_only = (k / i).sqrt() / std::f64::consts::TAU;
        println!(
            "gravity, k = {k}, d = {d:+.4} m: predicted {expected:.6} Hz (spring alone {spring_only:.4}), \
             measured {f:.6} Hz, error {err:+.2e}"
        );
        assert!(err.abs() < 5e-3, "k = {k}, d = {d}: {f} vs {expected}");
    }
}
