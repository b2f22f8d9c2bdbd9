//! The paper's hinged cylinder in still water: released from a small deflection, it swings at
//! its natural frequency in water, far below its frequency in air because the water it moves
//! adds inertia.
//!
//! References: the paper measured 6.466 Hz in water (Yang et al. 2024, Section 5), and its
//! Eq. 16 sets the inertia as the dry cylinder plus the displaced water, which is the strip
//! theory added inertia of a circular cylinder (C_a = 1): I_a = ρ0 π r² ∫ (z_h − z)² dz over
//! the wetted length. The estimate f = √(k_eff/(I_dry + I_a))/2π, with k_eff = k + m g d − ρ0 g V
//! d_b (the pendulum and buoyancy terms), is printed beside the measurement. Tolerance 15% of
//! 6.466 Hz at this coarse resolution (the cylinder is 4 particles across; a coarse cylinder
//! carries a thinner layer of moving water), and the frequency must fall below 0.75 of the dry
//! one (11.8 Hz), so the test fails if the fluid adds no inertia.

use spindrift_tests::bodies::{period, records, up_crossings};
use spindrift_tests::*;

#[test]
fn hinged_cylinder_swings_at_its_in_water_frequency() {
    let s = builtin("hinged-cylinder-still-3d");
    let r = run_scene(&s, Some(1.0 / 24.0), Some(0.36), "hinged-still");
    assert!(r.instability.is_none(), "{:?}", r.instability);
    let rec = records(&r, "cylinder");
    let a: Vec<(f64, f64)> = rec.iter().map(|r| (r.time, r.angle)).collect();
    let f = 1.0 / period(&up_crossings(&a, 0.0, 0.0)).expect("it swings");
    let (rho, g, rad) = (1000.0, 9.81, 0.0825);
    let (k, m, d) = (24_501.0, 11.5, 0.495);
    let i_dry = 1.6196 + m * d * d;
    let zh: f64 = 0.345;
    let i_a = rho * std::f64::consts::PI * rad * rad * ((zh + 0.8).powi(3) - zh.powi(3)) / 3.0;
    let vol = std::f64::consts::PI * rad * rad * 0.8;
    let k_eff = k + m * g * d - rho * g * vol * 0.745;
    let two_pi = 2.0 * std::f64::consts::PI;
    let f_dry = (k_eff + rho * g * vol * 0.745).sqrt() / i_dry.sqrt() / two_pi;
    let f_est = (k_eff / (i_dry + i_a)).sqrt() / two_pi;
    println!(
        "in water {f:.3} Hz; paper's measurement 6.466 Hz; added-mass estimate {f_est:.3} Hz \
         (I_dry {i_dry:.3}, I_a {i_a:.3} kg m²); in air {f_dry:.3} Hz"
    );
    // The spectrum the study reports (Hann window, rustfft) finds the same frequency.
    let sp = scenarios::study::spectrum::amplitude_spectrum(&a, 1e-3).expect("a record");
    let (fs, _) = sp.peak(2.0, 20.0).expect("a peak");
    println!(
        "spectrum peak {fs:.3} Hz (record resolution {:.2} Hz)",
        sp.resolution
    );
    assert!(
        (fs - f).abs() < 0.5 * sp.resolution,
        "spectrum {fs} against crossings {f}"
    );
    assert!((f - 6.466).abs() < 0.15 * 6.466, "in-water frequency {f}");
    assert!(
        f < 0.75 * f_dry,
        "no added inertia: {f} against {f_dry} in air"
    );
}
