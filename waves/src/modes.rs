//! A long-crested wave field written out as a flat sum of modes, for a consumer that
//! evaluates the kinematics itself (the GPU backend's inlet, in f32, at thousands of points
//! a step).
//!
//! Every model here is such a sum. A regular wave has its first harmonic (and at second
//! order its second); a spectral sum has its N components and, at second order, one mode per
//! pair m ≥ n and sign (κ = k_m ± k_n, ω = ω_m ± ω_n, φ = φ_m ± φ_n, the Sharma & Dean
//! coefficients of [`crate::second_order`] folded in). Each mode j contributes
//!
//! u_j = U_j C(κ_j, z') cos ψ_j,  w_j = U_j S(κ_j, z') sin ψ_j,  η_j = E_j cos ψ_j,
//!
//! with ψ_j = κ_j(ξ − ξ_ref) − ω_j(t − t_ref) + φ_j, ξ = x cos β + y sin β, C = cosh(κ(z+h))/
//! cosh(κh), S = sinh(κ(z+h))/cosh(κh), and z' the model's stretching of z (the first-order
//! modes extrapolated linearly above the still-water level under
//! [`Stretching::Extrapolation`], the second-order ones held at z = 0, as the models do).
//! [`Modes::velocity`] is that sum in f64; the tests hold it to each model's own velocity.

use crate::profile::{cosh_ratio, sinh_ratio};
use crate::stretching::{Mapped, Stretching};

/// One mode of a [`Modes`] sum.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mode {
    /// Wavenumber κ (rad/m) along the heading, ≥ 0 (0: a uniform current).
    pub kappa: f64,
    /// Angular frequency ω (rad/s), ≥ 0 (a difference mode pairs the faster component
    /// with the slower).
    pub omega: f64,
    /// Phase φ (rad) at ξ_ref and t_ref.
    pub phase: f64,
    /// Horizontal velocity amplitude U (m/s) per unit C(κ, z).
    pub velocity: f64,
    /// Elevation amplitude E (m).
    pub elevation: f64,
    /// A second-order mode (held at z = 0 above the still-water level by the Vertical and
    /// Extrapolation rules).
    pub second: bool,
}

/// A wave field as a sum of long-crested modes; see the module documentation.
#[derive(Debug, Clone, PartialEq)]
pub struct Modes {
    /// Water depth h (m).
    pub depth: f64,
    /// Heading (cos β, sin β).
    pub dir: [f64; 2],
    /// ξ_ref = x_ref cos β + y_ref sin β (m).
    pub xi_ref: f64,
    /// t_ref (s).
    pub reference_time: f64,
    /// The rule above the still-water level.
    pub stretching: Stretching,
    pub modes: Vec<Mode>,
}

impl Modes {
    /// ψ of mode `m` at (x, y, t).
    pub fn phase(&self, m: &Mode, x: f64, y: f64, t: f64) -> f64 {
        let xi = x * self.dir[0] + y * self.dir[1] - self.xi_ref;
        m.kappa * xi - m.omega * (t - self.reference_time) + m.phase
    }

    /// η at (x, y, t): the sum of the modes' E cos ψ.
    pub fn elevation(&self, x: f64, y: f64, t: f64) -> f64 {
        self.modes
            .iter()
            .map(|m| m.elevation * self.phase(m, x, y, t).cos())
            .sum()
    }

    /// The velocity [u, v, w] at (x, y, z, t); `eta` is the surface elevation there (read
    /// only by Wheeler's stretching).
    pub fn velocity(&self, x: f64, y: f64, z: f64, t: f64, eta: f64) -> [f64; 3] {
        let h = self.depth;
        let mapped = self.stretching.map(z, eta, h);
        let (mut u, mut w) = (0.0, 0.0);
        for m in &self.modes {
            let k = m.kappa;
            let (c, s) = match mapped {
                Mapped::Exact(ze) => (cosh_ratio(k, ze, h), sinh_ratio(k, ze, h)),
                Mapped::ExtrapolateFromSwl(dz) if !m.second => {
                    let t = (k * h).tanh();
                    (1.0 + dz * k * t, t + dz * k)
                }
                _ => (1.0, (k * h).tanh()),
            };
            let (sp, cp) = self.phase(m, x, y, t).sin_cos();
            u += m.velocity * c * cp;
            w += m.velocity * s * sp;
        }
        [u * self.dir[0], u * self.dir[1], w]
    }
}

#[cfg(test)]
mod tests {
    use crate::model::WaveModel;
    use crate::spectral::{Component, DiagonalDifference, SpectralOptions, SpectralWave};
    use crate::{Order, RegularWave, Stretching};

    const RULES: [Stretching; 4] = [
        Stretching::None,
        Stretching::Vertical,
        Stretching::Extrapolation,
        Stretching::Wheeler,
    ];

    /// Reference: the model's own closed forms (regular) and pair kernels (spectral), a
    /// separate code path. The sums must agree to round-off: 1e-11 of the field's scale at
    /// points over the depth, above the still-water level and across a wavelength and a
    /// few periods.
    fn agree(model: &dyn WaveModel, scale: f64) {
        let modes = model.modes().expect("the model is a sum of modes");
        let h = model.depth();
        for i in 0..7 {
            for j in 0..6 {
                let (x, y, t) = (
                    0.37 * i as f64 - 0.4,
                    0.11 * i as f64,
                    0.9 * j as f64 + 0.05,
                );
                let eta = model.elevation(x, y, t);
                assert!(
                    (modes.elevation(x, y, t) - eta).abs() < 1e-11 * scale,
                    "η at ({x}, {y}, {t})"
                );
                for z in [-h, -0.6 * h, -0.1 * h, 0.0, 0.5 * eta.abs(), eta] {
                    let a = modes.velocity(x, y, z, t, eta);
                    let b = model.velocity(x, y, z, t);
                    for c in 0..3 {
                        assert!(
                            (a[c] - b[c]).abs() < 1e-11 * scale,
                            "velocity[{c}] at ({x}, {y}, {z}, {t}): {} against {}",
                            a[c],
                            b[c]
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn regular_waves_are_their_modes() {
        for order in [Order::Linear, Order::Second] {
            for rule in RULES {
                let w = RegularWave::new(0.14, 1.3, 0.9)
                    .unwrap()
                    .with_order(order)
                    .with_stretching(rule)
                    .with_phase(0.4)
                    .unwrap()
                    .with_heading(0.3)
                    .unwrap();
                agree(&w, 1.0);
            }
        }
    }

    #[test]
    fn spectral_sums_are_their_modes() {
        let comps = [
            (0.03, 3.9, 0.3),
            (0.05, 5.2, -1.1),
            (0.02, 7.0, 2.0),
            (0.01, 9.5, 0.7),
        ]
        .map(|(amplitude, omega, phase)| Component {
            amplitude,
            omega,
            phase,
        });
        for order in [Order::Linear, Order::Second] {
            for diagonal in [DiagonalDifference::BandLimit, DiagonalDifference::Zero] {
                for stretching in RULES {
                    let opts = SpectralOptions {
                        order,
                        stretching,
                        diagonal,
                        heading: -0.2,
                        reference_point: [0.8, 0.1],
                        reference_time: 1.7,
                        ..Default::default()
                    };
                    agree(&SpectralWave::new(&comps, 1.0, opts).unwrap(), 1.0);
                }
            }
        }
    }

    #[test]
    fn the_paper_group_is_its_modes() {
        let g = crate::PaperCase::T14BR2.group().build().unwrap();
        let modes = g.modes().unwrap();
        let n = g.spectral().components().len();
        // N linear modes and, per pair m ≥ n, a sum mode and (off the diagonal, or with the
        // band-limit current on it) a difference mode.
        assert_eq!(modes.modes.len(), n + n * (n + 1) / 2 + n * (n + 1) / 2);
        agree(&g, 1.0);
    }
}
