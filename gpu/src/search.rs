//! The grid words the neighbour search (search.wgsl, prepended to the kernels that gather over
//! neighbours) reads from its kernel's parameters.

use sph_core::Grid;

/// nx, ny, nz, periodic x, periodic y, extent x, extent y: the first words after n and the row
/// of every kernel that prepends search.wgsl.
pub fn words(grid: &Grid) -> Vec<u32> {
    vec![
        grid.n[0] as u32,
        grid.n[1] as u32,
        grid.n[2] as u32,
        grid.periodic[0] as u32,
        grid.periodic[1] as u32,
        (grid.extent[0] as f32).to_bits(),
        (grid.extent[1] as f32).to_bits(),
    ]
}
