//! Depth profiles of linear potential-flow modes, written so that they neither overflow in
//! deep water nor lose digits in shallow water.
//!
//! cosh(κ(z+h))/cosh(κh) = e^{κz}(1 + e^{−2κ(z+h)})/(1 + e^{−2κh}) and
//! sinh(κ(z+h))/cosh(κh) = e^{κz}(1 − e^{−2κ(z+h)})/(1 + e^{−2κh}), exact for κ ≥ 0 and
//! z ≥ −h; the naive quotient overflows once κh > 710.

/// cosh(κ(z+h))/cosh(κh) for κ ≥ 0, z ≥ −h.
#[inline]
pub(crate) fn cosh_ratio(kappa: f64, z: f64, h: f64) -> f64 {
    let e = (-2.0 * kappa * (z + h)).exp();
    (kappa * z).exp() * (1.0 + e) / (1.0 + (-2.0 * kappa * h).exp())
}

/// sinh(κ(z+h))/cosh(κh) for κ ≥ 0, z ≥ −h.
#[inline]
pub(crate) fn sinh_ratio(kappa: f64, z: f64, h: f64) -> f64 {
    // −expm1 keeps full precision when κ(z+h) is tiny (near the bed, long waves).
    let one_minus_e = -(-2.0 * kappa * (z + h)).exp_m1();
    (kappa * z).exp() * one_minus_e / (1.0 + (-2.0 * kappa * h).exp())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ratios_equal_naive_form_where_it_is_safe() {
        // Reference: the textbook quotient of cosh/sinh, accurate where nothing overflows.
        for &(k, z, h) in &[
            (0.5f64, -0.3f64, 1.0f64),
            (3.0, 0.1, 1.0),
            (1e-6, -0.5, 1.0),
            (2.0, -1.0, 1.0),
        ] {
            let c = (k * (z + h)).cosh() / (k * h).cosh();
            let s = (k * (z + h)).sinh() / (k * h).cosh();
            assert!((cosh_ratio(k, z, h) - c).abs() <= 1e-14 * c.abs().max(1e-300));
            assert!((sinh_ratio(k, z, h) - s).abs() <= 1e-14 * s.abs().max(1e-20));
        }
        // Deep water: plain exponential, no overflow.
        assert!((cosh_ratio(10.0, -0.2, 1e3) - (-2.0f64).exp()).abs() < 1e-15);
        assert!((sinh_ratio(10.0, -0.2, 1e3) - (-2.0f64).exp()).abs() < 1e-15);
    }
}
