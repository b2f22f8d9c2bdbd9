//! The symplectic predictor and corrector over the particle arrays (PHYSICS.md, "Time
//! stepping"; DualSPHysics's `ComputeSymplecticPre` and `ComputeSymplecticCorr`).

use crate::interact::Deriv;
use crate::model::{Model, WallTreatment};
use crate::particles::{Kind, Particles};
use rayon::prelude::*;

/// The particles at the start of the step.
pub(super) struct Start<'a> {
    pub pos: &'a [[f64; 3]],
    pub vel: &'a [[f32; 3]],
    pub rho: &'a [f32],
}

/// The components a particle moves along: x and z in 2-D, whose y stays where it is (exactly
/// in the plane: an out-of-plane component, however small, would grow, as the pressure of a
/// plane of particles pushes a neighbour that left it further out).
fn axes(model: &Model) -> &'static [usize] {
    if model.dim.n() == 3 {
        &[0, 1, 2]
    } else {
        &[0, 2]
    }
}

/// Fluid to n + ½ with the forces at n; DBC walls integrate their density, never below ρ0.
pub(super) fn predict(model: &Model, dt: f64, deriv: &[Deriv], p: &mut Particles) {
    let axes = axes(model);
    let rho0 = model.rho0() as f32;
    let dbc = model.walls == WallTreatment::Dbc;
    let half = (0.5 * dt) as f32;
    let half64 = 0.5 * dt;
    p.pos
        .par_iter_mut()
        .zip(p.vel.par_iter_mut())
        .zip(p.rho.par_iter_mut())
        .zip(deriv.par_iter().zip(p.kind.par_iter()))
        .with_min_len(2048)
        .for_each(|(((x, v), r), (d, &k))| match k {
            Kind::Fluid => {
                for &c in axes {
                    x[c] += half64 * v[c] as f64;
                    v[c] += half * d.ace[c];
                }
                *r += half * d.drho;
            }
            Kind::Wall | Kind::Body if dbc => *r = (*r + half * d.drho).max(rho0),
            Kind::Wall | Kind::Body | Kind::Buffer => {}
        });
}

/// Fluid from the state at n to n + 1 with the forces at n + ½; density by the symplectic
/// ratio (2 − ε)/(2 + ε), ε = −(dρ/dt / ρ) dt.
pub(super) fn correct(model: &Model, dt: f64, deriv: &[Deriv], start: Start, p: &mut Particles) {
    let axes = axes(model);
    let rho0 = model.rho0() as f32;
    let dbc = model.walls == WallTreatment::Dbc;
    let half64 = 0.5 * dt;
    let dtf = dt as f32;
    p.pos
        .par_iter_mut()
        .zip(p.vel.par_iter_mut())
        .zip(p.rho.par_iter_mut())
        .zip(deriv.par_iter().zip(p.kind.par_iter()))
        .zip(
            start
                .pos
                .par_iter()
                .zip(start.vel.par_iter().zip(start.rho.par_iter())),
        )
        .with_min_len(2048)
        .for_each(|((((x, v), r), (d, &k)), (x0, (v0, &r0)))| {
            // In f64: |ε| is often below f32's resolution near 2 in a still tank.
            let eps = -(d.drho as f64 / *r as f64) * dt;
            let rho_new = (r0 as f64 * (2.0 - eps) / (2.0 + eps)) as f32;
            match k {
                Kind::Fluid => {
                    for &c in axes {
                        let vn = v0[c] + dtf * d.ace[c];
                        x[c] = x0[c] + half64 * (v0[c] as f64 + vn as f64);
                        v[c] = vn;
                    }
                    *r = rho_new;
                }
                Kind::Wall | Kind::Body if dbc => *r = rho_new.max(rho0),
                Kind::Wall | Kind::Body | Kind::Buffer => {}
            }
        });
}
