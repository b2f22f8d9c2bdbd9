//! Buffer density: extrapolated from the fluid across the plane with the first-order
//! corrected interpolation mDBC uses (so a buffer carries the fluid's pressure gradient into
//! its layers), or hydrostatic under the buffer's level.

use crate::corrected::DensityMoments;
use crate::grid::Grid;
use crate::model::Model;
use crate::particles::Particles;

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
    let cell = grid.cell_of_point(xg);
    if !grid.fluid_near(cell) {
        return None;
    }
    let m = DensityMoments::gather(
        model.dim.n() == 3,
        &model.kernel,
        model.mass,
        grid,
        p,
        xg,
        |_, _, _| {},
    );
    m.density_at([xb[0] - xg[0], xb[1] - xg[1], xb[2] - xg[2]])
}

/// ρ under a free surface at `level` (never below ρ0: a buffer above the fluid's level would
/// otherwise pull on it).
pub fn hydrostatic(model: &Model, level: f64, z: f64) -> f64 {
    model
        .eos
        .density(model.rho0() * model.g_abs() * (level - z).max(0.0))
}
