//! Linear dispersion relation ω² = g k tanh(kh), and the speeds derived from it.
//!
//! The solver works on the dimensionless form y tanh y = x with y = kh and x = ω²h/g,
//! starts from Guo's (2002) explicit approximation (max error 0.75 % over all kh) and
//! polishes with Newton's method inside a guaranteed bracket, so it reaches machine
//! precision in two or three steps for every depth, from kh = 1e-6 to deep water.
//!
//! Reference: Guo, J. (2002) "Simple and explicit solution of wave dispersion equation",
//! Coastal Engineering 45, 71–74.

/// Wavenumber k (rad/m) of a linear wave of angular frequency `omega` (rad/s) in water of
/// depth `depth` (m) under gravity `g`. `depth = f64::INFINITY` gives deep water, k = ω²/g.
///
/// Returns NaN for a negative or non-finite ω, a non-positive depth or a non-positive g;
/// ω = 0 gives k = 0.
pub fn wavenumber(omega: f64, depth: f64, g: f64) -> f64 {
    if !(omega >= 0.0 && omega.is_finite() && depth > 0.0 && g > 0.0 && g.is_finite()) {
        return f64::NAN;
    }
    if omega == 0.0 {
        return 0.0;
    }
    if depth.is_infinite() {
        return omega * omega / g;
    }
    solve_kh(omega * omega * depth / g) / depth
}

/// Wavenumber of a linear wave of period `period` (s).
pub fn wavenumber_from_period(period: f64, depth: f64, g: f64) -> f64 {
    wavenumber(std::f64::consts::TAU / period, depth, g)
}

/// Wavelength L = 2π/k (m) of a linear wave of period `period` (s).
pub fn wavelength(period: f64, depth: f64, g: f64) -> f64 {
    std::f64::consts::TAU / wavenumber_from_period(period, depth, g)
}

/// Angular frequency ω = sqrt(g k tanh kh) (rad/s) of wavenumber `k`.
pub fn angular_frequency(k: f64, depth: f64, g: f64) -> f64 {
    (g * k * (k * depth).tanh()).sqrt()
}

/// Phase speed c = ω/k (m/s). Tends to sqrt(gh) as k → 0.
pub fn phase_speed(k: f64, depth: f64, g: f64) -> f64 {
    if k == 0.0 {
        return (g * depth).sqrt();
    }
    angular_frequency(k, depth, g) / k
}

/// Group speed c_g = dω/dk = (c/2)(1 + 2kh/sinh 2kh) (m/s).
pub fn group_speed(k: f64, depth: f64, g: f64) -> f64 {
    if k == 0.0 {
        return (g * depth).sqrt();
    }
    let two_kh = 2.0 * k * depth;
    // 2kh/sinh(2kh) underflows cleanly to 0 in deep water (sinh → ∞), so no branch needed.
    let ratio = if two_kh < 1e-8 {
        1.0
    } else {
        two_kh / two_kh.sinh()
    };
    0.5 * phase_speed(k, depth, g) * (1.0 + ratio)
}

/// Solves y tanh y = x for y > 0 (x > 0).
fn solve_kh(x: f64) -> f64 {
    // tanh y == 1 in f64 for y > 19.1, so beyond that y = x exactly.
    if x > 20.0 {
        return x;
    }
    // Bracket: y > x (tanh y < 1) and y > sqrt(x) (tanh y < y); and since
    // tanh y ≥ y/(1+y), y² ≤ x(1+y), i.e. y ≤ (x + sqrt(x² + 4x))/2.
    let mut lo = x.max(x.sqrt());
    let mut hi = 0.5 * (x + (x * x + 4.0 * x).sqrt());
    // Guo (2002): kh ≈ x (1 − exp(−x^{5/4}))^{−2/5}; expm1 keeps the shallow limit exact.
    let mut y = x * (-(-x.powf(1.25)).exp_m1()).powf(-0.4);
    if !(y > lo && y < hi) {
        y = 0.5 * (lo + hi);
    }
    for _ in 0..60 {
        let t = y.tanh();
        let f = y * t - x;
        if f > 0.0 {
            hi = y;
        } else {
            lo = y;
        }
        let df = t + y * (1.0 - t * t);
        let mut next = y - f / df;
        // Newton is safeguarded by bisection so a pathological start can never diverge.
        if !(next > lo && next < hi) {
            next = 0.5 * (lo + hi);
        }
        let converged = (next - y).abs() <= 4.0 * f64::EPSILON * y;
        y = next;
        if converged {
            break;
        }
    }
    y
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{PI, TAU};

    const G: f64 = 9.81;

    #[test]
    fn satisfies_dispersion_to_1e12_over_all_depths() {
        // Reference: the relation itself. For kh from 1e-4 to 1e3 (log-spaced, 2000 values)
        // build ω from k exactly, solve back and check both ω² = g k tanh kh and k itself.
        // 1e-12 relative is ~5000 ulp: the only error sources are tanh and sqrt rounding.
        let h = 1.0;
        let mut worst_residual: f64 = 0.0;
        let mut worst_k: f64 = 0.0;
        for i in 0..=2000 {
            let kh = 10f64.powf(-4.0 + 7.0 * i as f64 / 2000.0);
            let k_true = kh / h;
            let omega = angular_frequency(k_true, h, G);
            let k = wavenumber(omega, h, G);
            let residual = (omega * omega - G * k * (k * h).tanh()).abs() / (omega * omega);
            worst_residual = worst_residual.max(residual);
            worst_k = worst_k.max((k - k_true).abs() / k_true);
        }
        assert!(worst_residual < 1e-12, "residual {worst_residual:e}");
        assert!(worst_k < 1e-12, "k error {worst_k:e}");
    }

    #[test]
    fn deep_water_wavelength_is_g_t2_over_2pi() {
        // Reference: deep-water limit L0 = gT²/2π (any textbook). At h/L0 = 5 (kh ≈ 31),
        // tanh kh = 1 - 2e-27, so the finite-depth answer equals L0 to machine precision.
        let t = 8.0;
        let l0 = G * t * t / TAU;
        let l = wavelength(t, 5.0 * l0, G);
        assert!((l - l0).abs() / l0 < 1e-14, "{l} vs {l0}");
        assert!((wavelength(t, f64::INFINITY, G) - l0).abs() / l0 < 1e-15);
    }

    #[test]
    fn shallow_water_speed_is_sqrt_gh() {
        // Reference: shallow-water limit c = sqrt(gh). At kh = 1e-4 the first correction is
        // c = sqrt(gh)(1 − (kh)²/6), i.e. 1.7e-9 relative, so a 1e-8 tolerance is honest.
        let h = 2.0;
        let k = 1e-4 / h;
        let omega = angular_frequency(k, h, G);
        let c = omega / wavenumber(omega, h, G);
        let c0 = (G * h).sqrt();
        assert!((c - c0).abs() / c0 < 1e-8);
        assert!((group_speed(k, h, G) - c0).abs() / c0 < 1e-8);
    }

    #[test]
    fn intermediate_depth_matches_standard_table() {
        // Reference: the standard linear-wave table of h/L against h/L0 (as printed in the
        // Shore Protection Manual 1984, Table C-1, to 4 decimals). The entries below were
        // regenerated with a 30-digit mpmath root of y tanh y = 2π h/L0 and rounded to 4
        // decimals, the form such tables take; the tolerance is that rounding (±5e-5).
        let table = [
            (0.01, 0.0403),
            (0.02, 0.0576),
            (0.05, 0.0942),
            (0.10, 0.1410),
            (0.20, 0.2251),
            (0.30, 0.3121),
            (0.50, 0.5018),
        ];
        let t = 10.0;
        let l0 = G * t * t / TAU;
        for (h_over_l0, h_over_l) in table {
            let h = h_over_l0 * l0;
            let got = h / wavelength(t, h, G);
            assert!(
                (got - h_over_l).abs() <= 5e-5,
                "h/L0 = {h_over_l0}: h/L = {got}, table {h_over_l}"
            );
        }
    }

    #[test]
    #[allow(clippy::excessive_precision)] // digits as printed by mpmath
    fn intermediate_depth_matches_high_precision_roots() {
        // Reference: roots of y tanh y = x found with mpmath.findroot at 30 digits (an
        // independent arbitrary-precision solver), x = ω²h/g. Tolerance 1e-13 relative:
        // f64 rounding of tanh near the root, amplified by at most 1/(1 + 2y/sinh 2y) < 2.
        let cases = [
            (0.01, 0.100_166_972_559_055_51),
            (0.5, 0.771_702_319_209_104_2),
            (1.0, 1.199_678_640_257_733_8),
            (2.0, 2.065_338_138_974_704_7),
            (5.0, 5.000_453_608_183_909_9),
        ];
        for (x, y_ref) in cases {
            let y = solve_kh(x);
            assert!((y - y_ref).abs() / y_ref < 1e-13, "x={x}: {y} vs {y_ref}");
        }
    }

    #[test]
    fn ten_second_wave_in_ten_metres() {
        // Reference: the textbook case T = 10 s, h = 10 m (L ≈ 92 m in every coastal text);
        // exact value 92.373 872 711 764 m for g = 9.81 from a 30-digit mpmath root.
        // 1e-12 relative: the solver is at machine precision, see the sweep test.
        let l = wavelength(10.0, 10.0, G);
        assert!((l - 92.373_872_711_764_04).abs() / 92.37 < 1e-12, "L = {l}");
    }

    #[test]
    fn paper_peak_wavelengths() {
        // Reference: Yang et al. (2024) Table 1, Lp = 2.23 m (Tp 1.2 s) and 2.97 m (Tp 1.4 s)
        // at h = 1 m, printed to 0.01 m: tolerance ±0.005 m.
        assert!((wavelength(1.2, 1.0, G) - 2.23).abs() < 0.005);
        assert!((wavelength(1.4, 1.0, G) - 2.97).abs() < 0.005);
    }

    #[test]
    fn group_speed_matches_numerical_derivative() {
        // Reference: c_g = dω/dk by central difference (step 1e-6 k: error ~1e-12).
        let h = 1.0;
        for k in [0.1, 1.0, 3.0, 10.0, 100.0] {
            let dk = 1e-6 * k;
            let fd =
                (angular_frequency(k + dk, h, G) - angular_frequency(k - dk, h, G)) / (2.0 * dk);
            assert!((group_speed(k, h, G) - fd).abs() / fd < 1e-8, "k={k}");
        }
        // deep-water limit c_g = c/2 exactly once sinh overflows
        let k = 1000.0;
        assert!((group_speed(k, h, G) - 0.5 * phase_speed(k, h, G)).abs() < 1e-15);
        let _ = PI;
    }

    #[test]
    fn invalid_inputs_give_nan() {
        assert!(wavenumber(-1.0, 1.0, G).is_nan());
        assert!(wavenumber(1.0, 0.0, G).is_nan());
        assert!(wavenumber(f64::NAN, 1.0, G).is_nan());
        assert_eq!(wavenumber(0.0, 1.0, G), 0.0);
    }
}
