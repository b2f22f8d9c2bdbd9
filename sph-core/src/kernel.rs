//! Quintic Wendland kernel with support 2h (Wendland 1995; as used by DualSPHysics).

use serde::{Deserialize, Serialize};

/// Kernel constants for one smoothing length and dimension.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Wendland {
    pub h: f64,
    /// Normalisation α_d: 7/(4πh²) in 2-D, 21/(16πh³) in 3-D.
    pub alpha: f64,
    /// −5 α_d / h²: the factor of ∇W = F(q) r.
    pub grad_factor: f64,
    /// (2h)², the squared support radius.
    pub support2: f64,
}

impl Wendland {
    pub fn new(h: f64, dim: usize) -> Self {
        let alpha = match dim {
            2 => 7.0 / (4.0 * std::f64::consts::PI * h * h),
            3 => 21.0 / (16.0 * std::f64::consts::PI * h * h * h),
            _ => panic!("kernel dimension must be 2 or 3, got {dim}"),
        };
        Self {
            h,
            alpha,
            grad_factor: -5.0 * alpha / (h * h),
            support2: 4.0 * h * h,
        }
    }

    /// W(r) for a distance r.
    #[inline]
    pub fn w(&self, r: f64) -> f64 {
        let q = r / self.h;
        if q >= 2.0 {
            return 0.0;
        }
        self.w_and_f(q).0
    }

    /// F(q) such that ∇_a W = F r_ab (F ≤ 0).
    #[inline]
    pub fn f(&self, r: f64) -> f64 {
        let q = r / self.h;
        if q >= 2.0 {
            return 0.0;
        }
        self.w_and_f(q).1
    }

    /// (W, F) together at q = r/h inside the support (q < 2); `w` and `f` take their parts.
    #[inline]
    pub fn w_and_f(&self, q: f64) -> (f64, f64) {
        let t = 1.0 - 0.5 * q;
        let t2 = t * t;
        (
            self.alpha * t2 * t2 * (2.0 * q + 1.0),
            self.grad_factor * t * t * t,
        )
    }

    /// Single-precision pair: (W, F) at r, for the hot loops.
    #[inline(always)]
    pub fn w_f32(alpha: f32, q: f32) -> f32 {
        let t = 1.0 - 0.5 * q;
        let t2 = t * t;
        alpha * t2 * t2 * (2.0 * q + 1.0)
    }

    #[inline(always)]
    pub fn f_f32(grad_factor: f32, q: f32) -> f32 {
        let t = 1.0 - 0.5 * q;
        grad_factor * t * t * t
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ∫W dV = 1 by quadrature on a fine lattice (reference: the kernel's definition).
    /// The lattice sum with spacing h/40 converges far below the 1e-4 tolerance.
    #[test]
    fn normalised_in_2d_and_3d() {
        for dim in [2usize, 3] {
            let h = 0.7;
            let k = Wendland::new(h, dim);
            let n = 40;
            let s = h / n as f64;
            let m = (2 * n) as i64;
            let mut sum = 0.0;
            for i in -m..=m {
                for j in -m..=m {
                    if dim == 2 {
                        let r = ((i * i + j * j) as f64).sqrt() * s;
                        sum += k.w(r) * s * s;
                    } else {
                        for l in -m..=m {
                            let r = ((i * i + j * j + l * l) as f64).sqrt() * s;
                            sum += k.w(r) * s * s * s;
                        }
                    }
                }
            }
            assert!((sum - 1.0).abs() < 1e-4, "dim {dim}: ∫W = {sum}");
        }
    }

    /// F r matches the central finite difference of W (reference: calculus), relative 1e-6.
    #[test]
    fn gradient_matches_finite_difference() {
        for dim in [2usize, 3] {
            let k = Wendland::new(0.013, dim);
            for i in 1..40 {
                let r = i as f64 * 0.05 * k.h;
                let e = 1e-7 * k.h;
                let dw = (k.w(r + e) - k.w(r - e)) / (2.0 * e);
                let analytic = k.f(r) * r;
                assert!(
                    (dw - analytic).abs() <= 1e-6 * analytic.abs().max(1e-12 * k.alpha),
                    "dim {dim} r/h={}: fd {dw} analytic {analytic}",
                    r / k.h
                );
            }
            assert_eq!(k.w(2.0 * k.h), 0.0);
            assert_eq!(k.f(2.0 * k.h), 0.0);
        }
    }

    #[test]
    fn f32_paths_agree_with_f64() {
        let k = Wendland::new(0.026, 3);
        for i in 0..20 {
            let q = i as f64 * 0.1;
            let w = Wendland::w_f32(k.alpha as f32, q as f32) as f64;
            let f = Wendland::f_f32(k.grad_factor as f32, q as f32) as f64;
            assert!((w - k.w(q * k.h)).abs() <= 1e-6 * k.alpha);
            assert!((f - k.f(q * k.h)).abs() <= 1e-6 * k.grad_factor.abs());
        }
    }
}
