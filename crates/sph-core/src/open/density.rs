//! Buffer density: extrapolated from the fluid across the plane with the first-order
//! corrected interpolation mDBC uses (so a buffer carries the fluid's pressure gradient into
//! its layers), or hydrostatic under the buffer's level.

use crate::corrected::DensityMoments;
use crate::grid::Grid;
use crate::model::Model;
use crate::particles::{Kind, Particles};

/// ρ at `xb` from the fluid around `xg` (its mirror across the plane): ρ_g + ∇ρ_g·(x_b − x_g)
/// when the moment system is well conditioned, the Shepard average otherwise, and None
/// when no fluid is in reach.
pub fn extrapolated(
    model: &Model,
    grid: &Grid,
    p: &Particles,
    xg: [f64; 3],
    xb: [f64; 3],
) -> Option<f64> {
    let k = &model.kernel;
    let cell = grid.cell_of_point(xg);
    if !grid.fluid_near(cell) {
        return None;
    }
    let mut m = DensityMoments::new(model.dim.n() == 3);
    grid.for_each_range(cell, |range, s| {
        for j in range {
            if p.kind[j] != Kind::Fluid {
                continue;
            }
            let xj = p.pos[j];
            let r = [
                xj[0] + s[0] - xg[0],
                xj[1] + s[1] - xg[1],
                xj[2] + s[2] - xg[2],
            ];
            let r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
            if r2 >= k.support2 {
                continue;
            }
            let rd = r2.sqrt();
            let rho = p.rho[j] as f64;
            m.add(model.mass / rho, rho, k.w(rd), k.f(rd), r);
        }
    });
    m.density_at([xb[0] - xg[0], xb[1] - xg[1], xb[2] - xg[2]])
}

/// ρ under a free surface at `level` (never below ρ0: a buffer above the fluid's level would
/// otherwise pull on it).
pub fn hydrostatic(model: &Model, level: f64, z: f64) -> f64 {
    model
        .eos
        .density(model.rho0() * model.g_abs() * (level - z).max(0.0))
}
