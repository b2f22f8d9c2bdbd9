//! The hinge spring over the range of structures the coupling may meet, 0.5 to 50 Hz.

use super::fixture::{record_angle, HingeCase};
use super::measure::zero_crossing_frequency;
use crate::composite::{composite, paper_cylinder_parts};
use crate::frequency::stiffness_for_frequency;

/// Reference: f = √(k/I)/2π with k = (2πf)² I (no gravity; the centre of mass 0.64 m off the
/// axis). Tolerance 0.5% (the issue's). dt = T/2000 for each frequency, 20 periods: the phase
/// error of the implicit spring then stays near 1e-6, so a miss means a wrong spring, not a
/// coarse step. A second pass at the fixed SPH-sized dt = 1e-4 s shows where a fixed step
/// starts to cost accuracy (ω·dt = 0.03 at 50 Hz).
#[test]
fn hinge_frequency_sweep_0_5_to_50_hz() {
    let c = composite(&paper_cylinder_parts());
    for &target in &[0.5, 1.0, 2.0, 5.0, 6.466, 10.0, 20.0, 50.0] {
        let k = stiffness_for_frequency(target, c.inertia_about_axis);
        let dt = 1.0 / (2000.0 * target);
        let (mut g, _, hinge) = HingeCase::paper(k).build();
        let (t, a) = record_angle(&mut g, hinge, dt, 20 * 2000);
        let f = zero_crossing_frequency(&t, &a);
        let err = f / target - 1.0;
        println!("sweep {target:>6} Hz, dt = T/2000 = {dt:.2e} s: f = {f:.6} Hz, error {err:+.2e}");
        assert!(err.abs() < 5e-3, "{target} Hz: measured {f}");
    }
    for &target in &[5.0, 20.0, 50.0] {
        let k = stiffness_for_frequency(target, c.inertia_about_axis);
        let dt = 1e-4;
        let (mut g, _, hinge) = HingeCase::paper(k).build();
        let (t, a) = record_angle(&mut g, hinge, dt, (20.0 / target / dt) as usize);
        let f = zero_crossing_frequency(&t, &a);
        let err = f / target - 1.0;
        println!("sweep {target:>6} Hz, dt = 1e-4 s: f = {f:.6} Hz, error {err:+.2e}");
        assert!(err.abs() < 5e-3, "{target} Hz at dt = 1e-4: measured {f}");
    }
}
