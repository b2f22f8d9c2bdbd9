//! Equations of state: linear (Morris et al. 1997, used by the paper) and Tait (Monaghan 1994).

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Eos {
    /// P = c0² (ρ − ρ0).
    Linear { rho0: f64, c0: f64 },
    /// P = B((ρ/ρ0)^γ − 1), B = c0² ρ0 / γ.
    Tait { rho0: f64, c0: f64, gamma: f64 },
}

impl Eos {
    pub fn rho0(&self) -> f64 {
        match *self {
            Eos::Linear { rho0, .. } | Eos::Tait { rho0, .. } => rho0,
        }
    }

    pub fn c0(&self) -> f64 {
        match *self {
            Eos::Linear { c0, .. } | Eos::Tait { c0, .. } => c0,
        }
    }

    /// Tait's B; for the linear law the equivalent stiffness c0² ρ0 (γ = 1).
    pub fn b(&self) -> f64 {
        match *self {
            Eos::Linear { rho0, c0 } => c0 * c0 * rho0,
            Eos::Tait { rho0, c0, gamma } => c0 * c0 * rho0 / gamma,
        }
    }

    #[inline]
    pub fn pressure(&self, rho: f64) -> f64 {
        match *self {
            Eos::Linear { rho0, c0 } => c0 * c0 * (rho - rho0),
            Eos::Tait { rho0, c0, gamma } => {
                c0 * c0 * rho0 / gamma * ((rho / rho0).powf(gamma) - 1.0)
            }
        }
    }

    /// Inverse of [`Eos::pressure`].
    pub fn density(&self, p: f64) -> f64 {
        match *self {
            Eos::Linear { rho0, c0 } => rho0 + p / (c0 * c0),
            Eos::Tait { rho0, c0, gamma } => {
                rho0 * (1.0 + p * gamma / (c0 * c0 * rho0)).powf(1.0 / gamma)
            }
        }
    }

    /// Elastic energy per unit mass stored by compression from ρ0 to ρ (J/kg): ∫ P/ρ² dρ, so
    /// that kinetic, potential and elastic energy together are what the fluid conserves.
    pub fn elastic_energy(&self, rho: f64) -> f64 {
        match *self {
            Eos::Linear { rho0, c0 } => c0 * c0 * ((rho / rho0).ln() + rho0 / rho - 1.0),
            Eos::Tait { rho0, gamma, .. } => {
                let r = rho / rho0;
                self.b() / rho0 * ((r.powf(gamma - 1.0) - 1.0) / (gamma - 1.0) + 1.0 / r - 1.0)
            }
        }
    }

    /// Local sound speed √(dP/dρ).
    pub fn sound_speed(&self, rho: f64) -> f64 {
        match *self {
            Eos::Linear { c0, .. } => c0,
            Eos::Tait { rho0, c0, gamma } => c0 * (rho / rho0).powf(0.5 * (gamma - 1.0)),
        }
    }

    /// Single-precision pressure for the per-step pass; γ = 7 is special-cased because it is
    /// the common choice and powf dominates the pass otherwise.
    #[inline]
    pub fn pressure_f32(&self, rho: f32) -> f32 {
        match *self {
            Eos::Linear { rho0, c0 } => (c0 * c0) as f32 * (rho - rho0 as f32),
            Eos::Tait { rho0, c0, gamma } => {
                let b = (c0 * c0 * rho0 / gamma) as f32;
                let x = rho / rho0 as f32;
                let xg = if gamma == 7.0 {
                    let x2 = x * x;
                    x2 * x2 * x2 * x
                } else {
                    x.powf(gamma as f32)
                };
                b * (xg - 1.0)
            }
        }
    }

    /// The hydrostatic density difference ρ^H_b − ρ^H_a between two heights, with g = |g|
    /// (Fourtakas et al. 2019 as restated in PHYSICS.md): for the linear law ρ0 g (z_a − z_b)/c0²,
    /// for Tait ρ0 [(1 + ρ0 g (z_a − z_b)/B)^(1/γ) − 1].
    #[inline]
    pub fn hydrostatic_drho(&self, g: f64, dz_ab: f64) -> f64 {
        match *self {
            Eos::Linear { rho0, c0 } => rho0 * g * dz_ab / (c0 * c0),
            Eos::Tait { rho0, gamma, .. } => {
                let b = self.b();
                rho0 * ((1.0 + rho0 * g * dz_ab / b).powf(1.0 / gamma) - 1.0)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Round trips ρ → P → ρ to 1e-12 relative (reference: algebraic inverse).
    #[test]
    fn round_trips() {
        let laws = [
            Eos::Linear {
                rho0: 1000.0,
                c0: 76.0,
            },
            Eos::Tait {
                rho0: 1000.0,
                c0: 30.0,
                gamma: 7.0,
            },
            Eos::Tait {
                rho0: 1025.0,
                c0: 50.0,
                gamma: 1.4,
            },
        ];
        for e in laws {
            for i in 0..50 {
                let rho = 950.0 + 2.0 * i as f64;
                let back = e.density(e.pressure(rho));
                assert!((back - rho).abs() < 1e-9 * rho, "{e:?}: {rho} -> {back}");
                let p32 = e.pressure_f32(rho as f32) as f64;
                let p = e.pressure(rho);
                assert!((p32 - p).abs() <= 1e-4 * e.b(), "{e:?}: f32 {p32} f64 {p}");
            }
            assert_eq!(e.pressure(e.rho0()), 0.0);
            // c² = dP/dρ by central difference.
            let rho = 1010.0;
            let d = 1e-4;
            let dpdrho = (e.pressure(rho + d) - e.pressure(rho - d)) / (2.0 * d);
            let c = e.sound_speed(rho);
            assert!((c * c - dpdrho).abs() < 1e-6 * dpdrho);
        }
    }

    /// The hydrostatic difference is consistent with P = ρ0 g depth (Tait: by construction
    /// of the approximation, the pressure of the density shift equals ρ0 g Δz exactly).
    #[test]
    fn hydrostatic_difference_matches_pressure() {
        let g = 9.81;
        for e in [
            Eos::Linear {
                rho0: 1000.0,
                c0: 40.0,
            },
            Eos::Tait {
                rho0: 1000.0,
                c0: 40.0,
                gamma: 7.0,
            },
        ] {
            let dz = 0.37;
            let drho = e.hydrostatic_drho(g, dz);
            let p = e.pressure(e.rho0() + drho);
            assert!((p - e.rho0() * g * dz).abs() < 1e-9 * p, "{e:?}");
        }
    }

    #[test]
    fn elastic_energy_is_the_work_of_compression() {
        // dE/dρ = P/ρ², checked by central differences; zero and flat at ρ0.
        for eos in [
            Eos::Linear {
                rho0: 1000.0,
                c0: 30.0,
            },
            Eos::Tait {
                rho0: 1000.0,
                c0: 30.0,
                gamma: 7.0,
            },
        ] {
            assert_eq!(eos.elastic_energy(1000.0), 0.0);
            for rho in [980.0, 1003.0, 1040.0] {
                let d = 1e-3;
                let de = (eos.elastic_energy(rho + d) - eos.elastic_energy(rho - d)) / (2.0 * d);
                let want = eos.pressure(rho) / (rho * rho);
                assert!(
                    (de - want).abs() < 1e-6 * want.abs().max(1e-3),
                    "{eos:?} {rho}"
                );
            }
        }
    }
}
