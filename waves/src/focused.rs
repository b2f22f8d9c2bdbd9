//! Focused wave groups with the paper's normalised Gaussian amplitude spectrum.
//!
//! Yang et al. (2024) Eq. 11–12: η(x_f, t) = A ∫ S(ω) cos(ωt + Φ) dω with
//! S(ω) = exp(−(ω/ω_p − 1)²/(2σ²)) / (ω_p σ √(2π)) on 0 < ω < 2ω_p, σ = 0.2898,
//! Φ = 0 for a crest-focused group.
//!
//! Discretisation: N equal bins on (0, 2ω_p), one component at each bin centre
//! ω_i = (i + ½)Δω, Δω = 2ω_p/N, amplitude a_i ∝ S(ω_i)Δω rescaled so that Σ a_i = A
//! exactly (the continuous ∫S over the band is 0.999 44, so this changes A by 0.06 %).
//! Every component has phase Φ at (x_f, y_f, t_f), so the linear surface at the focus is
//! A cos Φ and, at x_f, symmetric in time about t_f.
//!
//! The discrete group repeats with period 2π/Δω = N T_p/2 (64 T_p for the default
//! N = 128): keep the simulated window well inside it. The second-order crest at the focus
//! converges like the midpoint rule (to 1e-7 m by N = 32 for the paper's cases), so N is
//! set by the repeat period and by the cost of the O(N²) second-order sums, not by
//! accuracy; see [`crate::spectral`] for the cost.

use crate::error::{finite, positive, WaveError};
use crate::model::WaveModel;
use crate::spectral::{Component, DiagonalDifference, SpectralOptions, SpectralWave};
use crate::stretching::Stretching;
use crate::{Order, GRAVITY};
use std::f64::consts::TAU;

/// Spectral bandwidth σ of the paper's Gaussian spectrum (Yang et al. 2024, Eq. 12).
pub const PAPER_SIGMA: f64 = 0.2898;

/// Default number of components.
pub const DEFAULT_COMPONENTS: usize = 128;

/// The paper's normalised Gaussian amplitude spectrum S(ω) (s/rad), zero outside
/// 0 < ω < 2ω_p (Yang et al. 2024, Eq. 12).
pub fn gaussian_spectrum(omega: f64, omega_p: f64, sigma: f64) -> f64 {
    if !(omega > 0.0 && omega < 2.0 * omega_p) {
        return 0.0;
    }
    let r = omega / omega_p - 1.0;
    (-r * r / (2.0 * sigma * sigma)).exp() / (omega_p * sigma * TAU.sqrt())
}

/// Builder of a [`FocusedGroup`]; start from [`FocusedGroup::builder`].
#[derive(Debug, Clone, PartialEq)]
pub struct FocusedGroupBuilder {
    amplitude: f64,
    peak_period: f64,
    depth: f64,
    sigma: f64,
    components: usize,
    focus: [f64; 3],
    focus_phase: f64,
    opts: SpectralOptions,
    correction: Vec<[f64; 3]>,
}

impl FocusedGroupBuilder {
    /// An input correction (iterative focusing): nodes (ω, gain, phase shift) sorted by ω;
    /// each component's amplitude is multiplied by the gain and its phase shifted, both
    /// interpolated linearly in ω and held at the end nodes' values outside them. The group
    /// then no longer focuses in linear theory: it is the input that makes a real (SPH or
    /// laboratory) flume focus. Empty: none.
    pub fn correction(mut self, nodes: Vec<[f64; 3]>) -> Self {
        self.correction = nodes;
        self
    }
    /// Spectral bandwidth σ (default [`PAPER_SIGMA`]).
    pub fn sigma(mut self, sigma: f64) -> Self {
        self.sigma = sigma;
        self
    }
    /// Number of components N (default [`DEFAULT_COMPONENTS`]).
    pub fn components(mut self, n: usize) -> Self {
        self.components = n;
        self
    }
    /// Focus position x_f (m) and time t_f (s) (default 0, 0).
    pub fn focus(mut self, x: f64, t: f64) -> Self {
        self.focus[0] = x;
        self.focus[2] = t;
        self
    }
    /// Focus y_f (m), relevant only with a heading (default 0).
    pub fn focus_y(mut self, y: f64) -> Self {
        self.focus[1] = y;
        self
    }
    /// Phase Φ of every component at the focus (0: crest-focused, π: trough-focused).
    pub fn focus_phase(mut self, phase: f64) -> Self {
        self.focus_phase = phase;
        self
    }
    /// Linear or second order (default second).
    pub fn order(mut self, order: Order) -> Self {
        self.opts.order = order;
        self
    }
    /// Kinematics above the still-water level (default Extrapolation).
    pub fn stretching(mut self, stretching: Stretching) -> Self {
        self.opts.stretching = stretching;
        self
    }
    /// Gravity (m/s², default [`GRAVITY`]).
    pub fn gravity(mut self, g: f64) -> Self {
        self.opts.gravity = g;
        self
    }
    /// Direction of propagation β (rad).
    pub fn heading(mut self, heading: f64) -> Self {
        self.opts.heading = heading;
        self
    }
    /// Self-interaction difference terms (default band limit).
    pub fn diagonal(mut self, diagonal: DiagonalDifference) -> Self {
        self.opts.diagonal = diagonal;
        self
    }

    /// Discretises the spectrum and precomputes the second-order pairs (O(N²) once).
    pub fn build(self) -> Result<FocusedGroup, WaveError> {
        let a = positive("amplitude", self.amplitude)?;
        let tp = positive("peak_period", self.peak_period)?;
        let sigma = positive("sigma", self.sigma)?;
        finite("focus_phase", self.focus_phase)?;
        for (name, v) in [
            ("x_focus", self.focus[0]),
            ("y_focus", self.focus[1]),
            ("t_focus", self.focus[2]),
        ] {
            finite(name, v)?;
        }
        if self.components == 0 {
            return Err(WaveError::new("components", 0.0, "at least 1"));
        }
        let n = self.components;
        let wp = TAU / tp;
        let dw = 2.0 * wp / n as f64;
        let weights: Vec<f64> = (0..n)
            .map(|i| gaussian_spectrum((i as f64 + 0.5) * dw, wp, sigma) * dw)
            .collect();
        let total: f64 = weights.iter().sum();
        if total.is_nan() || total <= 0.0 {
            return Err(WaveError::new(
                "sigma",
                sigma,
                "wide enough for a non-empty spectrum",
            ));
        }
        check_correction(&self.correction)?;
        let comps: Vec<Component> = weights
            .iter()
            .enumerate()
            .map(|(i, w)| {
                let omega = (i as f64 + 0.5) * dw;
                let (gain, shift) = interpolate_correction(&self.correction, omega);
                Component {
                    amplitude: a * w / total * gain,
                    omega,
                    phase: self.focus_phase + shift,
                }
            })
            .collect();
        let opts = SpectralOptions {
            reference_point: [self.focus[0], self.focus[1]],
            reference_time: self.focus[2],
            ..self.opts
        };
        let wave = SpectralWave::new(&comps, self.depth, opts)?;
        Ok(FocusedGroup {
            wave,
            amplitude: a,
            peak_period: tp,
            sigma,
            focus: self.focus,
            focus_phase: self.focus_phase,
            delta_omega: dw,
        })
    }
}

fn check_correction(nodes: &[[f64; 3]]) -> Result<(), WaveError> {
    for (i, n) in nodes.iter().enumerate() {
        positive("correction.omega", n[0])?;
        positive("correction.gain", n[1])?;
        finite("correction.phase", n[2])?;
        if i > 0 && n[0] <= nodes[i - 1][0] {
            return Err(WaveError::new(
                "correction.omega",
                n[0],
                "increasing from node to node",
            ));
        }
    }
    Ok(())
}

/// (gain, phase shift) at ω: linear between nodes, the end values outside, (1, 0) without.
pub fn interpolate_correction(nodes: &[[f64; 3]], omega: f64) -> (f64, f64) {
    let (Some(first), Some(last)) = (nodes.first(), nodes.last()) else {
        return (1.0, 0.0);
    };
    if omega <= first[0] {
        return (first[1], first[2]);
    }
    if omega >= last[0] {
        return (last[1], last[2]);
    }
    let j = nodes.partition_point(|n| n[0] <= omega);
    let (a, b) = (nodes[j - 1], nodes[j]);
    let f = (omega - a[0]) / (b[0] - a[0]);
    (a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2]))
}

/// A focused wave group (linear or second order). Implements [`WaveModel`].
#[derive(Debug, Clone, PartialEq)]
pub struct FocusedGroup {
    wave: SpectralWave,
    amplitude: f64,
    peak_period: f64,
    sigma: f64,
    focus: [f64; 3],
    focus_phase: f64,
    delta_omega: f64,
}

impl FocusedGroup {
    /// Starts a builder for a group of linear focus amplitude `amplitude` (m) and peak
    /// period `peak_period` (s) in water of depth `depth` (m). Defaults: σ = 0.2898,
    /// N = 128, focus at x = 0, t = 0, crest-focused, second order, Extrapolation
    /// stretching, g = 9.81 m/s², heading 0, band-limit diagonal.
    pub fn builder(amplitude: f64, peak_period: f64, depth: f64) -> FocusedGroupBuilder {
        FocusedGroupBuilder {
            amplitude,
            peak_period,
            depth,
            sigma: PAPER_SIGMA,
            components: DEFAULT_COMPONENTS,
            focus: [0.0; 3],
            focus_phase: 0.0,
            opts: SpectralOptions {
                gravity: GRAVITY,
                ..SpectralOptions::default()
            },
            correction: vec![],
        }
    }

    /// The underlying component sum (components, wavenumbers, η₁/η₂ split).
    pub fn spectral(&self) -> &SpectralWave {
        &self.wave
    }
    /// Linear focus amplitude A (m).
    pub fn amplitude(&self) -> f64 {
        self.amplitude
    }
    /// Peak period T_p (s).
    pub fn peak_period(&self) -> f64 {
        self.peak_period
    }
    /// Peak angular frequency ω_p = 2π/T_p (rad/s).
    pub fn peak_omega(&self) -> f64 {
        TAU / self.peak_period
    }
    /// Spectral bandwidth σ.
    pub fn sigma(&self) -> f64 {
        self.sigma
    }
    /// Focus (x_f, y_f, t_f).
    pub fn focus(&self) -> [f64; 3] {
        self.focus
    }
    /// Phase Φ at the focus.
    pub fn focus_phase(&self) -> f64 {
        self.focus_phase
    }
    /// Period 2π/Δω after which the discrete group repeats (s).
    pub fn repeat_period(&self) -> f64 {
        TAU / self.delta_omega
    }
    /// Surface elevation at the focus point and time, η(x_f, y_f, t_f) (m): A for a linear
    /// crest-focused group, A plus the second-order crest correction otherwise.
    pub fn focus_elevation(&self) -> f64 {
        self.wave
            .elevation(self.focus[0], self.focus[1], self.focus[2])
    }
}

impl WaveModel for FocusedGroup {
    fn depth(&self) -> f64 {
        self.wave.depth()
    }
    fn elevation(&self, x: f64, y: f64, t: f64) -> f64 {
        self.wave.elevation(x, y, t)
    }
    fn velocity(&self, x: f64, y: f64, z: f64, t: f64) -> [f64; 3] {
        self.wave.velocity(x, y, z, t)
    }
    fn acceleration(&self, x: f64, y: f64, z: f64, t: f64) -> [f64; 3] {
        self.wave.acceleration(x, y, z, t)
    }
    fn varies_along_y(&self) -> bool {
        self.wave.varies_along_y()
    }
    fn modes(&self) -> Option<crate::modes::Modes> {
        self.wave.modes()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn group(a: f64, tp: f64, order: Order, n: usize) -> FocusedGroup {
        FocusedGroup::builder(a, tp, 1.0)
            .order(order)
            .components(n)
            .build()
            .unwrap()
    }

    #[test]
    fn spectrum_is_normalised() {
        // Reference: Eq. 12 integrates to erf(1/(σ√2)) over (0, 2ω_p) (the Gaussian
        // truncated at ±1/σ = ±3.45σ); erf(2.439 96) = 0.999 440 773 (mpmath). Simpson with
        // 20 000 panels: error ~1e-15, so 1e-9 is loose only for the quoted digits.
        let wp = 5.236;
        let n = 20_000;
        let h = 2.0 * wp / n as f64;
        let mut s = 0.0;
        for i in 0..=n {
            let w = if i == 0 || i == n {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            };
            // S is defined on the open interval; take its limits at the two ends
            let om = (i as f64 * h).clamp(1e-12, 2.0 * wp - 1e-12);
            s += w * gaussian_spectrum(om, wp, PAPER_SIGMA);
        }
        s *= h / 3.0;
        assert!((s - 0.999_440_773).abs() < 1e-9, "{s}");
    }

    #[test]
    fn linear_crest_is_a_at_focus_and_symmetric_in_time() {
        // Reference: the definition (Eq. 11 with Φ = 0) and the normalisation Σa_i = A:
        // η₁(x_f, t_f) = A to rounding; η₁(x_f, t_f ± τ) equal because every component is
        // even in t − t_f there. The focus is also the maximum of η₁ over time.
        let g = FocusedGroup::builder(0.098, 1.2, 1.0)
            .order(Order::Linear)
            .focus(0.5, 3.0)
            .build()
            .unwrap();
        assert!((g.elevation(0.5, 0.0, 3.0) - 0.098).abs() < 1e-15);
        for tau in [0.1, 0.37, 1.0, 2.5, 7.0] {
            let (a, b) = (
                g.elevation(0.5, 0.0, 3.0 + tau),
                g.elevation(0.5, 0.0, 3.0 - tau),
            );
            assert!((a - b).abs() < 1e-15, "{a} {b}");
            assert!(a < 0.098);
        }
    }

    #[test]
    fn second_order_crests_of_the_paper_groups() {
        // Reference: VALIDATION.md: the second-order crest at x = 0, t = 0 is "about 0.1084 m"
        // (Tp 1.2 s, A 0.098 m) and "about 0.1611 m" (Tp 1.4 s, A 0.144 m), h = 1 m, computed
        // by hand from Sharma & Dean. Our converged values (N-independent to 1e-7 m, see the
        // next test) are 0.10830 m and 0.16088 m, 0.09 % and 0.14 % below. The difference
        // is the hand calculation's treatment of the diagonal (self) difference terms:
        // dropping them (DiagonalDifference::Zero) makes the discrete sum converge only
        // like 1/N, and at N = 64 it gives 0.10841 m and 0.16115 m, the quoted numbers.
        // The tolerance is the brief's 1 %; the printed values are in the report.
        let a = group(0.098, 1.2, Order::Second, 128).focus_elevation();
        let b = group(0.144, 1.4, Order::Second, 128).focus_elevation();
        println!("second-order crest T12 A=0.098: {a:.6} m; T14 A=0.144: {b:.6} m");
        assert!((a - 0.1084).abs() / 0.1084 < 0.01);
        assert!((b - 0.1611).abs() / 0.1611 < 0.01);
        // our own converged values, for regression (1e-6 m)
        assert!((a - 0.108_304).abs() < 1e-6, "{a}");
        assert!((b - 0.160_875).abs() < 1e-6, "{b}");
        let zero = |a0: f64, tp: f64| {
            FocusedGroup::builder(a0, tp, 1.0)
                .components(64)
                .diagonal(DiagonalDifference::Zero)
                .build()
                .unwrap()
                .focus_elevation()
        };
        let (az, bz) = (zero(0.098, 1.2), zero(0.144, 1.4));
        println!("with diagonal terms dropped, N = 64: {az:.6} m, {bz:.6} m");
        assert!((az - 0.1084).abs() < 5e-5 && (bz - 0.1611).abs() < 1e-4);
    }

    #[test]
    fn second_order_crest_converges_with_components() {
        // Reference: self-convergence. With the band-limit diagonal the double sum is a
        // midpoint rule on a smooth integrand: N = 32 and N = 256 agree to < 1e-7 m.
        let c32 = group(0.144, 1.4, Order::Second, 32).focus_elevation();
        let c256 = group(0.144, 1.4, Order::Second, 256).focus_elevation();
        println!("T14 A=0.144 crest: N=32 {c32:.9}, N=256 {c256:.9}");
        assert!((c32 - c256).abs() < 1e-7);
    }

    #[test]
    fn linear_group_is_the_eq_11_integral() {
        // Reference: Eq. 11 itself, η(x_f, t) = A ∫₀^{2ω_p} S cos(ωt) dω / ∫ S dω (normalised
        // like the discrete amplitudes), by Simpson with 200 000 panels (error < 1e-12 A for
        // |t| ≤ 12 s). The discrete sum differs by aliasing from t ± T_rep: the truncated
        // spectrum's edge makes the group's tail decay only like A S(2ω_p)/t, which at
        // N = 512 (T_rep = 358 s) bounds the gap by A·8e-4/346 ≈ 2.3e-6 A.
        let (a, tp) = (0.144, 1.4);
        let g = group(a, tp, Order::Linear, 512);
        let wp = TAU / tp;
        let simpson = |f: &dyn Fn(f64) -> f64| {
            let n = 200_000;
            let h = 2.0 * wp / n as f64;
            // S is defined on the open interval; take its limits at the two ends
            let mut s = f(1e-12) + f(2.0 * wp - 1e-12);
            for i in 1..n {
                s += if i % 2 == 1 { 4.0 } else { 2.0 } * f(i as f64 * h);
            }
            s * h / 3.0
        };
        let norm = simpson(&|w| gaussian_spectrum(w, wp, PAPER_SIGMA));
        for t in [0.3, 1.0, 2.5, 6.0, 12.0, -12.0] {
            let cont =
                a * simpson(&|w| gaussian_spectrum(w, wp, PAPER_SIGMA) * (w * t).cos()) / norm;
            let disc = g.elevation(0.0, 0.0, t);
            assert!((cont - disc).abs() < 3e-6 * a, "t={t}: {disc} vs {cont}");
        }
    }

    #[test]
    fn second_order_terms_are_local_to_the_group() {
        // Reference: second-order terms are products of linear ones, so where the linear
        // group has passed (12 s after focus, |η₁| ≲ 1e-4 A from the spectrum-edge tail)
        // η₂ and the second-order velocity must be small against their value at focus,
        // including the band-limit mean terms, which the near-diagonal terms must cancel.
        let lin = group(0.144, 1.4, Order::Linear, 128);
        let g = group(0.144, 1.4, Order::Second, 128);
        let (_, e2_focus) = g.spectral().elevation_parts(0.0, 0.0, 0.0);
        let u2_focus = g.velocity(0.0, 0.0, -0.2, 0.0)[0] - lin.velocity(0.0, 0.0, -0.2, 0.0)[0];
        for t in [-12.0, 12.0] {
            let (e1, e2) = g.spectral().elevation_parts(0.0, 0.0, t);
            let u2 = g.velocity(0.0, 0.0, -0.2, t)[0] - lin.velocity(0.0, 0.0, -0.2, t)[0];
            println!(
                "t={t}: η₁ {e1:e}, η₂ {e2:e} (focus {e2_focus:e}), u₂ {u2:e} (focus {u2_focus:e})"
            );
            assert!(e1.abs() < 1e-4 * 0.144);
            assert!(e2.abs() < 1e-3 * e2_focus.abs());
            assert!(u2.abs() < 1e-3 * u2_focus.abs());
        }
    }

    #[test]
    fn set_down_under_the_focused_group() {
        // Reference: Longuet-Higgins & Stewart (1964): under a group in finite depth the
        // difference terms lower the mean level; at the focus the difference-frequency part
        // of η₂ must be negative while the sum part raises the crest. Check the split via a
        // linear + sum-only reconstruction: η₂(focus) < Σ sum terms.
        let g = group(0.144, 1.4, Order::Second, 64);
        let (_, e2) = g.spectral().elevation_parts(0.0, 0.0, 0.0);
        // the sum part alone from the transfer functions
        let comps = g.spectral().components();
        let k = g.spectral().wavenumbers();
        let mut sum_part = 0.0;
        for m in 0..comps.len() {
            for n in 0..comps.len() {
                let t = crate::second_order::transfer(
                    comps[m].omega,
                    k[m],
                    comps[n].omega,
                    k[n],
                    1.0,
                    9.81,
                );
                sum_part += comps[m].amplitude * comps[n].amplitude * t.eta_sum;
            }
        }
        assert!(e2 < sum_part && e2 > 0.0, "η₂ {e2}, sum part {sum_part}");
    }

    #[test]
    fn acceleration_is_the_time_derivative_of_velocity() {
        // Reference: ∂u/∂t by central difference of the model's own velocity (step 1e-5 s:
        // truncation (ω⁺Δt)²/6 ≈ 1e-8 relative, round-off 1e-16/1e-5 ≈ 1e-11 m/s²), for
        // every stretching rule, below and above the SWL (Wheeler uses the difference itself).
        for s in [
            Stretching::None,
            Stretching::Vertical,
            Stretching::Extrapolation,
            Stretching::Wheeler,
        ] {
            let g = FocusedGroup::builder(0.144, 1.4, 1.0)
                .components(48)
                .stretching(s)
                .build()
                .unwrap();
            for &(x, z, t) in &[
                (0.0, -0.5, -0.2),
                (-3.0, -0.9, -4.0),
                (0.0, 0.1, 0.05),
                (0.3, -0.05, 0.4),
            ] {
                let a = g.acceleration(x, 0.0, z, t);
                let d = 1e-5;
                let (p, m) = (g.velocity(x, 0.0, z, t + d), g.velocity(x, 0.0, z, t - d));
                for c in [0, 2] {
                    let fd = (p[c] - m[c]) / (2.0 * d);
                    assert!(
                        (a[c] - fd).abs() < 1e-6 * (1.0 + fd.abs()),
                        "{s:?} {c}: {} {fd}",
                        a[c]
                    );
                }
            }
        }
    }

    #[test]
    fn crest_kinematics_by_stretching_rule() {
        // Reference: the ordering every text on crest kinematics reports (e.g. Forristall
        // 2000, Stansberg et al. 2006): at the crest of a focused group exponential
        // continuation (None) gives the highest horizontal velocity, Extrapolation less,
        // Vertical less again; Wheeler equals Vertical at z = η by definition (both take the
        // profile at z' = 0) and is the lowest below the crest. Printed for the report.
        let make = |s| {
            FocusedGroup::builder(0.144, 1.4, 1.0)
                .components(64)
                .stretching(s)
                .build()
                .unwrap()
        };
        let eta = make(Stretching::None).focus_elevation();
        let u: Vec<f64> = [
            Stretching::Wheeler,
            Stretching::Vertical,
            Stretching::Extrapolation,
            Stretching::None,
        ]
        .into_iter()
        .map(|s| make(s).velocity(0.0, 0.0, eta, 0.0)[0])
        .collect();
        println!("T14BR2 2nd order, u at the crest z = η = {eta:.4} m: Wheeler {:.3}, Vertical {:.3}, Extrapolation {:.3}, None {:.3} m/s", u[0], u[1], u[2], u[3]);
        assert!((u[0] - u[1]).abs() < 1e-12 && u[1] < u[2] && u[2] < u[3]);
        let below = |s| make(s).velocity(0.0, 0.0, -0.3, 0.0)[0];
        assert!(below(Stretching::Wheeler) < below(Stretching::Extrapolation));
    }

    #[test]
    fn repeat_period_and_builder_errors() {
        let g = group(0.1, 1.2, Order::Linear, 128);
        assert!((g.repeat_period() - 64.0 * 1.2).abs() < 1e-12);
        assert!(FocusedGroup::builder(-0.1, 1.2, 1.0).build().is_err());
        assert!(FocusedGroup::builder(0.1, 1.2, 1.0)
            .components(0)
            .build()
            .is_err());
    }

    /// Reference: the definition of the correction. A uniform gain g and a phase shift
    /// ψ(ω) = ω τ move the linear crest at x_f to t_f + τ with height g A (each component
    /// a cos(−ω(t − t_f) + ω τ) = a cos(−ω(t − t_f − τ))).
    #[test]
    fn correction_scales_and_delays_the_linear_group() {
        let tau = 0.2;
        let nodes: Vec<[f64; 3]> = (1..=20)
            .map(|i| {
                let w = 0.6 * i as f64;
                [w, 1.1, w * tau]
            })
            .collect();
        let g = FocusedGroup::builder(0.1, 1.2, 1.0)
            .order(Order::Linear)
            .components(64)
            .correction(nodes)
            .build()
            .unwrap();
        // Components below the first node (0.6 rad/s) or above the last (12) take the end
        // values: 1.1 and ω τ only where the interpolation reaches, so compare at the band.
        let crest = g.elevation(0.0, 0.0, tau);
        assert!((crest - 0.11).abs() < 2e-4, "{crest}");
        assert!(g.elevation(0.0, 0.0, 0.0) < 0.9 * crest);
        for bad in [
            vec![[1.0, 1.0, 0.0], [1.0, 1.0, 0.0]],
            vec![[1.0, 0.0, 0.0]],
            vec![[1.0, 1.0, f64::NAN]],
        ] {
            assert!(FocusedGroup::builder(0.1, 1.2, 1.0)
                .correction(bad)
                .build()
                .is_err());
        }
    }

    #[test]
    fn correction_interpolates_linearly_and_holds_its_ends() {
        let n = [[1.0, 1.0, 0.0], [2.0, 2.0, 1.0]];
        assert_eq!(interpolate_correction(&n, 1.5), (1.5, 0.5));
        assert_eq!(interpolate_correction(&n, 0.5), (1.0, 0.0));
        assert_eq!(interpolate_correction(&n, 3.0), (2.0, 1.0));
        assert_eq!(interpolate_correction(&[], 3.0), (1.0, 0.0));
    }
}
