//! Buffer density: extrapolated from the fluid across the plane with the first-order
//! corrected interpolation mDBC uses (so a buffer carries the fluid's pressure gradient into
//! its layers), or hydrostatic under the buffer's level.

use crate::columns::Columns;
use crate::corrected::lanes::{node_sums, NodeConsts};
use crate::grid::{Grid, Ranges};
use crate::model::Model;

/// ρ at `xb` from the fluid around `xg` (its mirror across the plane): ρ_g + ∇ρ_g·(x_b − x_g)
/// when the moment system is well conditioned, the Shepard average otherwise, and None
/// when no fluid is in reach. `cols` holds the particles' motion and sources in the order of
/// `grid`; `ranges` is scratch.
pub fn extrapolated(
    c: &NodeConsts,
    grid: &Grid,
    cols: &Columns,
    ranges: &mut Ranges,
    xg: [f64; 3],
    xb: [f64; 3],
) -> Option<f64> {
    let m = node_sums(c, grid, cols, ranges, xg, false).moments;
    m.density_at([xb[0] - xg[0], xb[1] - xg[1], xb[2] - xg[2]])
}

/// ρ under a free surface at `level` (never below ρ0: a buffer above the fluid's level would
/// otherwise pull on it).
pub fn hydrostatic(model: &Model, level: f64, z: f64) -> f64 {
    model
        .eos
        .density(model.rho0() * model.g_abs() * (level - z).max(0.0))
}
