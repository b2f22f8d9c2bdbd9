//! Gauss–Legendre quadrature, for the depth integrals of the Morison load.
//!
//! Nodes are the roots of P_n, found by Newton's method from the asymptotic estimate
//! x_i ≈ cos(π(i + ¾)/(n + ½)) (Abramowitz & Stegun 1964, 22.16 and 25.4.29); weights
//! w_i = 2/((1 − x_i²) P_n′(x_i)²). An n-point rule is exact for polynomials of degree
//! 2n − 1, and converges exponentially for the analytic depth profiles of wave kinematics.

use std::f64::consts::PI;

/// An n-point Gauss–Legendre rule on [−1, 1].
#[derive(Debug, Clone, PartialEq)]
pub struct GaussLegendre {
    nodes: Vec<f64>,
    weights: Vec<f64>,
}

impl GaussLegendre {
    /// The n-point rule (n ≥ 1).
    pub fn new(n: usize) -> Self {
        let n = n.max(1);
        let mut nodes = vec![0.0; n];
        let mut weights = vec![0.0; n];
        let nf = n as f64;
        for i in 0..n.div_ceil(2) {
            let mut x = (PI * (i as f64 + 0.75) / (nf + 0.5)).cos();
            let mut dp = 0.0;
            for _ in 0..100 {
                let (p, d) = legendre(n, x);
                dp = d;
                let dx = p / d;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            let (_, d) = legendre(n, x);
            if d != 0.0 {
                dp = d;
            }
            let w = 2.0 / ((1.0 - x * x) * dp * dp);
            nodes[i] = x;
            nodes[n - 1 - i] = -x;
            weights[i] = w;
            weights[n - 1 - i] = w;
        }
        Self { nodes, weights }
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Always false (a rule has at least one point).
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// Nodes and weights mapped onto [a, b].
    pub fn points(&self, a: f64, b: f64) -> impl Iterator<Item = (f64, f64)> + '_ {
        let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
        self.nodes
            .iter()
            .zip(&self.weights)
            .map(move |(x, w)| (mid + half * x, half * w))
    }

    /// ∫_a^b f.
    pub fn integrate(&self, a: f64, b: f64, mut f: impl FnMut(f64) -> f64) -> f64 {
        self.points(a, b).map(|(x, w)| w * f(x)).sum()
    }
}

/// (P_n(x), P_n′(x)) by the three-term recurrence.
fn legendre(n: usize, x: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, x);
    for k in 2..=n {
        let kf = k as f64;
        let p2 = ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf;
        p0 = p1;
        p1 = p2;
    }
    if n == 0 {
        return (1.0, 0.0);
    }
    (p1, n as f64 * (x * p1 - p0) / (x * x - 1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_for_polynomials_up_to_degree_2n_minus_1() {
        // Reference: the defining property of Gauss–Legendre; ∫_{-1}^{1} x^p = 2/(p+1) for
        // even p. Rounding only: 1e-14.
        for n in [1, 2, 5, 16, 32] {
            let q = GaussLegendre::new(n);
            for p in 0..(2 * n) {
                let exact = if p % 2 == 0 {
                    2.0 / (p as f64 + 1.0)
                } else {
                    0.0
                };
                let got = q.integrate(-1.0, 1.0, |x| x.powi(p as i32));
                assert!((got - exact).abs() < 1e-14, "n={n} p={p}: {got}");
            }
        }
    }

    #[test]
    fn integrates_wave_profile() {
        // Reference: ∫_{-h}^{0} cosh(k(z+h)) dz = sinh(kh)/k. 24 points converge to
        // rounding for kh up to ~10.
        let q = GaussLegendre::new(24);
        let (k, h) = (6.0f64, 1.0f64);
        let got = q.integrate(-h, 0.0, |z| (k * (z + h)).cosh());
        let exact = (k * h).sinh() / k;
        assert!((got - exact).abs() < 1e-12 * exact);
    }
}
