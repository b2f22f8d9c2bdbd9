//! Second-order interaction of two linear wave components (sum and difference frequency),
//! for unidirectional waves in finite depth.
//!
//! Linear field (per component, a its amplitude):
//! η₁ = a cos ψ, φ₁ = (g a/ω) cosh(k(z+h))/cosh(kh) sin ψ, ψ = kx − ωt + θ.
//! The second-order field of a sum of components is a double sum over *ordered* pairs
//! (each unordered pair m ≠ n appears twice, the diagonal once):
//!
//! η₂ = Σ_m Σ_n a_m a_n [e⁺_mn cos(ψ_m + ψ_n) + e⁻_mn cos(ψ_m − ψ_n)],
//! φ₂ = Σ_m Σ_n a_m a_n [b⁺_mn C(κ⁺) sin(ψ_m + ψ_n) + b⁻_mn C(κ⁻) sin(ψ_m − ψ_n)],
//!
//! with κ± = k_m ± k_n, ω± = ω_m ± ω_n and C(κ) = cosh(κ(z+h))/cosh(κh).
//!
//! Derivation (written out here because the literature's typesetting of these kernels is
//! error-prone): φ₂ solves Laplace with ∂φ₂/∂z = 0 on the bed and the combined free-surface
//! condition expanded about z = 0,
//! φ₂,tt + g φ₂,z = −∂t|∇φ₁|² − η₁ ∂z(φ₁,tt + g φ₁,z),
//! and η₂ = −(1/g)[φ₂,t + ½|∇φ₁|² + η₁ φ₁,tz] at z = 0. With u_i = g k_i/ω_i,
//! w_i = ω_i (surface velocity amplitudes per unit a) and q_i = g²(k_i² − ω_i⁴/g²)/ω_i
//! (the surface value of ∂z(φ_tt + gφ_z) per unit a), projecting the forcing on
//! sin(ψ_m ± ψ_n) gives
//!
//! f⁺ = −½(u_m u_n − w_m w_n) ω⁺ − ¼(q_m + q_n),
//! f⁻ = −½(u_m u_n + w_m w_n) ω⁻ + ¼(q_n − q_m),
//! b± = f± / (g κ± tanh(κ± h) − ω±²),
//! e± = −(1/g) [ −ω± b± + ¼(u_m u_n ∓ w_m w_n) − ¼(ω_m² + ω_n²) ].
//!
//! This is Sharma & Dean (1981) (also Dalzell 1999, Forristall 2000) for a single
//! direction. Checks in the tests: the diagonal sum term reduces to Stokes second order
//! (Dean & Dalrymple 1991); the diagonal limit of the difference term is the
//! Longuet-Higgins & Stewart (1964) set-down and return current; the fields satisfy the
//! second-order boundary conditions to finite-difference accuracy.
//!
//! Shallow water: both denominators vanish as kh → 0 (the bound waves approach resonance
//! with free long waves), the usual limit of second-order Stokes-type theory; keep the
//! Ursell number of the steepest component small.

/// The four transfer coefficients of the ordered pair (m, n), per unit a_m a_n.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transfer {
    /// e⁺: elevation coefficient of cos(ψ_m + ψ_n) (1/m).
    pub eta_sum: f64,
    /// e⁻: elevation coefficient of cos(ψ_m − ψ_n) (1/m).
    pub eta_diff: f64,
    /// b⁺: potential coefficient of C(κ⁺) sin(ψ_m + ψ_n) (1/s).
    pub phi_sum: f64,
    /// b⁻: potential coefficient of C(κ⁻) sin(ψ_m − ψ_n) (1/s).
    pub phi_diff: f64,
}

/// Limit of the difference-frequency terms of a component with itself, per unit a²,
/// as the partner's frequency tends to its own (see [`self_difference`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SelfDifference {
    /// Mean level: coefficient of a² in η₂ (the set-down, ≤ 0) (1/m).
    pub mean_level: f64,
    /// Depth-uniform horizontal current: coefficient of a² in u₂ (1/(m s)).
    pub current: f64,
}

/// Transfer coefficients of the ordered pair (m, n) with ω_m ≠ ω_n, or the sum terms of
/// m = n (the difference terms of m = n are 0/0: their limit is [`self_difference`];
/// here they are returned as 0).
pub fn transfer(omega_m: f64, k_m: f64, omega_n: f64, k_n: f64, depth: f64, g: f64) -> Transfer {
    let (um, un) = (g * k_m / omega_m, g * k_n / omega_n);
    let (wm, wn) = (omega_m, omega_n);
    let q = |om: f64, k: f64| g * g * (k * k - om.powi(4) / (g * g)) / om;
    let (qm, qn) = (q(omega_m, k_m), q(omega_n, k_n));
    let mean_sq = 0.25 * (omega_m * omega_m + omega_n * omega_n);

    let om_s = omega_m + omega_n;
    let ka_s = k_m + k_n;
    let f_s = -0.5 * (um * un - wm * wn) * om_s - 0.25 * (qm + qn);
    let b_s = f_s / (g * ka_s * (ka_s * depth).tanh() - om_s * om_s);
    let e_s = -(-om_s * b_s + 0.25 * (um * un - wm * wn) - mean_sq) / g;

    let om_d = omega_m - omega_n;
    let (b_d, e_d) = if om_d == 0.0 {
        (0.0, 0.0)
    } else {
        let ka_d = k_m - k_n;
        let f_d = -0.5 * (um * un + wm * wn) * om_d + 0.25 * (qn - qm);
        // κ tanh(κh) is even in κ, so the sign of k_m − k_n does not matter here.
        let b_d = f_d / (g * ka_d * (ka_d * depth).tanh() - om_d * om_d);
        let e_d = -(-om_d * b_d + 0.25 * (um * un + wm * wn) - mean_sq) / g;
        (b_d, e_d)
    };
    Transfer {
        eta_sum: e_s,
        eta_diff: e_d,
        phi_sum: b_s,
        phi_diff: b_d,
    }
}

/// Limit of the difference-frequency interaction of a component (ω, k) with a partner
/// whose frequency tends to ω.
///
/// A discrete component of a continuous spectrum stands for a band; its interaction with
/// itself is the band-averaged kernel, i.e. this limit. Using it makes discretised group
/// results converge like the midpoint rule (O(N⁻²)) instead of O(N⁻¹). It equals the
/// set-down η̄ = −g a² (2c_g/c − ½)/(2(gh − c_g²)) of Longuet-Higgins & Stewart (1964) and
/// the return current ū = (c_g η̄ − g a²/(2c))/h that keeps the bound long wave
/// mass-conserving.
///
/// Derivation: with Δω → 0, Δk = Δω/c_g, f⁻ → a²Δω[−½(u² + w²) − ¼ q′(ω)],
/// the denominator → Δω²(gh/c_g² − 1), so ω⁻b⁻ → M = [−½(u²+w²) − ¼q′]/(gh/c_g² − 1),
/// b⁻κ⁻ → M/c_g, and e⁻ → −(1/g)[−M + ¼(u² + w²) − ½ω²].
pub fn self_difference(omega: f64, k: f64, depth: f64, g: f64) -> SelfDifference {
    let cg = crate::dispersion::group_speed(k, depth, g);
    let u = g * k / omega;
    let w = omega;
    // q(ω) = g²k²/ω − ω³ along the dispersion curve, dk/dω = 1/c_g.
    let dq = g * g * (2.0 * k / (cg * omega) - k * k / (omega * omega)) - 3.0 * omega * omega;
    let resonance = g * depth / (cg * cg) - 1.0;
    let m = (-0.5 * (u * u + w * w) - 0.25 * dq) / resonance;
    SelfDifference {
        mean_level: -(-m + 0.25 * (u * u + w * w) - 0.5 * omega * omega) / g,
        current: m / cg,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dispersion::{group_speed, wavenumber};

    const G: f64 = 9.81;

    #[test]
    fn diagonal_sum_term_is_stokes_second_order() {
        // Reference: Stokes second order (Dean & Dalrymple 1991 §11.2): with η₁ = a cos ψ the
        // second harmonic is (k a²/4) cosh kh (2 + cosh 2kh)/sinh³kh cos 2ψ and the potential
        // (3/8) a² ω cosh(2k(z+h))/sinh⁴kh sin 2ψ. The m = n term appears once in the double
        // sum. Tolerance 1e-12 relative for e⁺; b⁺ is, in deeper water, a small difference of
        // O(ω³) terms (it vanishes like e^{−2kh}), so its tolerance is 1e-12 of ω instead.
        let h = 1.0;
        for omega in [2.0, 4.5, 8.0] {
            let k = wavenumber(omega, h, G);
            let tr = transfer(omega, k, omega, k, h, G);
            let kh = k * h;
            let e = k / 4.0 * kh.cosh() * (2.0 + (2.0 * kh).cosh()) / kh.sinh().powi(3);
            let b = 3.0 / 8.0 * omega * (2.0 * kh).cosh() / kh.sinh().powi(4);
            assert!((tr.eta_sum - e).abs() < 1e-12 * e, "{} {e}", tr.eta_sum);
            assert!((tr.phi_sum - b).abs() < 1e-12 * omega, "{} {b}", tr.phi_sum);
        }
    }

    #[test]
    fn self_difference_is_longuet_higgins_stewart_set_down() {
        // Reference: Longuet-Higgins & Stewart (1964), set-down under a group
        // η̄ = −g a²(2c_g/c − ½)/(2(gh − c_g²)), with the return current
        // ū = (c_g η̄ − g a²/(2c))/h from mass conservation of the bound long wave.
        // Tolerance 1e-12: closed forms.
        let h = 1.0;
        for omega in [2.0, 3.0, 5.0, 7.0] {
            let k = wavenumber(omega, h, G);
            let c = omega / k;
            let cg = group_speed(k, h, G);
            let sd = self_difference(omega, k, h, G);
            let set_down = -G * (2.0 * cg / c - 0.5) / (2.0 * (G * h - cg * cg));
            let current = (cg * set_down - G / (2.0 * c)) / h;
            assert!((sd.mean_level - set_down).abs() < 1e-12 * set_down.abs());
            assert!((sd.current - current).abs() < 1e-12 * current.abs());
        }
    }

    #[test]
    fn self_difference_is_the_limit_of_the_kernel() {
        // Reference: continuity of the difference kernel at ω_m = ω_n, approached with
        // δω = 1e-5 ω: the kernel is smooth, so the gap is O(δω) ≈ 1e-5 relative.
        let (h, omega) = (1.0, 4.0);
        let k = wavenumber(omega, h, G);
        let sd = self_difference(omega, k, h, G);
        let o2 = omega * (1.0 + 1e-5);
        let k2 = wavenumber(o2, h, G);
        let tr = transfer(o2, k2, omega, k, h, G);
        assert!((tr.eta_diff - sd.mean_level).abs() < 1e-4 * sd.mean_level.abs());
        let u = tr.phi_diff * (k2 - k);
        assert!((u - sd.current).abs() < 1e-4 * sd.current.abs());
    }

    #[test]
    fn kernels_are_symmetric() {
        // Reference: the double sum is symmetric in (m, n): e± symmetric, b⁺ symmetric,
        // b⁻ antisymmetric (it multiplies sin(ψ_m − ψ_n)).
        let h = 0.7;
        let (o1, o2) = (3.1, 5.3);
        let (k1, k2) = (wavenumber(o1, h, G), wavenumber(o2, h, G));
        let a = transfer(o1, k1, o2, k2, h, G);
        let b = transfer(o2, k2, o1, k1, h, G);
        assert!((a.eta_sum - b.eta_sum).abs() < 1e-14 * a.eta_sum.abs());
        assert!((a.eta_diff - b.eta_diff).abs() < 1e-13 * a.eta_diff.abs());
        assert!((a.phi_sum - b.phi_sum).abs() < 1e-14 * a.phi_sum.abs());
        assert!((a.phi_diff + b.phi_diff).abs() < 1e-13 * a.phi_diff.abs());
    }

    #[test]
    fn deep_water_kernels_are_known_closed_forms() {
        // Reference: deep-water second order (Longuet-Higgins 1963): per ordered pair
        // e⁺ = (k_m + k_n)/4 and e⁻ = −|k_m − k_n|/4, with no sum-frequency potential
        // (so m = n gives Stokes' ½ k a²). Depth 1e3 m makes e^{−2kh} ≈ 1e-800, so the
        // finite-depth kernels must equal these to rounding (1e-12).
        let h = 1e3;
        let (o1, o2) = (3.0, 4.0);
        let (k1, k2) = (o1 * o1 / G, o2 * o2 / G);
        for (a, b) in [((o1, k1), (o2, k2)), ((o2, k2), (o1, k1))] {
            let t = transfer(a.0, a.1, b.0, b.1, h, G);
            assert!(t.phi_sum.abs() < 1e-12);
            assert!((t.eta_sum - (k1 + k2) / 4.0).abs() < 1e-12);
            assert!(
                (t.eta_diff + (k2 - k1) / 4.0).abs() < 1e-12,
                "{}",
                t.eta_diff
            );
        }
        let s = transfer(o1, k1, o1, k1, h, G);
        assert!((s.eta_sum - 0.5 * k1).abs() < 1e-12);
    }
}
