//! Natural frequencies of springs and hinged bodies.

use std::f64::consts::PI;

/// Torsional (N·m/rad) or linear (N/m) stiffness that gives natural frequency `f_hz` with inertia
/// (kg·m²) or mass (kg) `inertia`: k = (2πf)² I.
pub fn stiffness_for_frequency(f_hz: f64, inertia: f64) -> f64 {
    let w = 2.0 * PI * f_hz;
    w * w * inertia
}

/// Frequency (Hz) of a mass `m` on a linear spring `k`: (1/2π) √(k/m).
pub fn spring_mass_frequency(k: f64, m: f64) -> f64 {
    (k / m).sqrt() / (2.0 * PI)
}

/// Small-oscillation frequency (Hz) of a body of mass `m` on a hinge with torsional spring `k`,
/// under gravity `g` (m/s², magnitude), centre of mass `d` (m) below the axis (negative above),
/// inertia `inertia` about the axis: f = (1/2π) √((k + m g d)/I). `None` when k + m g d ≤ 0: the
/// body then falls over instead of oscillating.
pub fn hinge_frequency(k: f64, m: f64, g: f64, d: f64, inertia: f64) -> Option<f64> {
    let k_eff = k + m * g * d;
    (k_eff > 0.0 && inertia > 0.0).then(|| (k_eff / inertia).sqrt() / (2.0 * PI))
}

/// The spring that gives a hinged body frequency `f_hz` under gravity: k = (2πf)² I − m g d.
pub fn stiffness_for_hinge_frequency(f_hz: f64, m: f64, g: f64, d: f64, inertia: f64) -> f64 {
    stiffness_for_frequency(f_hz, inertia) - m * g * d
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_pairs() {
        let k = stiffness_for_frequency(6.466, 14.844);
        let f = hinge_frequency(k, 0.0, 9.81, 0.0, 14.844).unwrap();
        assert!((f - 6.466).abs() < 1e-12);
        let k = stiffness_for_hinge_frequency(2.0, 10.0, 9.81, 0.3, 4.0);
        assert!((hinge_frequency(k, 10.0, 9.81, 0.3, 4.0).unwrap() - 2.0).abs() < 1e-12);
        assert!(
            (spring_mass_frequency(stiffness_for_frequency(3.0, 2.0), 2.0) - 3.0).abs() < 1e-12
        );
    }

    #[test]
    fn pendulum_limit_and_instability() {
        // No spring: a compound pendulum, f = (1/2π)√(m g d / I); a point mass gives √(g/L)/2π.
        let f = hinge_frequency(0.0, 1.0, 9.81, 2.0, 4.0).unwrap();
        assert!((f - (9.81_f64 / 2.0).sqrt() / (2.0 * PI)).abs() < 1e-12);
        // Centre of mass above the axis with too weak a spring: no oscillation.
        assert!(hinge_frequency(1.0, 1.0, 9.81, -1.0, 1.0).is_none());
    }
}
