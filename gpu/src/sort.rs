//! Binning and sorting by cell on the device, the CPU backend's stable counting sort: each
//! particle's cell, the particles per cell, their prefix sum (the cell ranges), the slots, and
//! each cell's slots put in particle order. The result is the permutation and the ranges;
//! the particle arrays are reordered by it in the next stage.

use crate::buffer;
use crate::device::Device;
use crate::kernel::{encoder, submit, Kernel};
use crate::scan::Scan;
use sph_core::Grid;

const SCATTER: &str = concat!(
    include_str!("count.wgsl"),
    include_str!("sort/scatter.wgsl")
);
const ORDER: &str = concat!(include_str!("count.wgsl"), include_str!("sort/order.wgsl"));
const GATHER: &str = concat!(include_str!("count.wgsl"), include_str!("sort/gather.wgsl"));
const FLUID: &str = concat!(include_str!("count.wgsl"), include_str!("sort/fluid.wgsl"));

pub struct Sort {
    bin: Kernel,
    scan: Scan,
    scatter: Kernel,
    order: Kernel,
    gather: Kernel,
    fluid: Kernel,
}

/// What a sort leaves on the device.
pub struct Sorted {
    /// Cell of each particle in its unsorted order (u32::MAX outside the domain).
    pub cell: wgpu::Buffer,
    /// `start[c]..start[c + 1]` are the slots of cell c; `start[ncell]` the particles kept.
    pub start: wgpu::Buffer,
    /// The particle (unsorted index) in each slot.
    pub perm: wgpu::Buffer,
}

/// The particle arrays in cell order, and the fluid particles before each index.
pub struct Reordered {
    pub xr: wgpu::Buffer,
    pub vk: wgpu::Buffer,
    /// Length kept + 1: `fluid_before[j] − fluid_before[i]` fluid particles in i..j.
    pub fluid_before: wgpu::Buffer,
}

impl Sort {
    pub fn new(dev: &Device) -> Self {
        Sort {
            bin: Kernel::new(dev, "bin", include_str!("sort/bin.wgsl"), "main", 64),
            scan: Scan::new(dev),
            scatter: Kernel::new(dev, "scatter", SCATTER, "main", 64),
            order: Kernel::new(dev, "order", ORDER, "main", 64),
            gather: Kernel::new(dev, "gather", GATHER, "main", 64),
            fluid: Kernel::new(dev, "fluid", FLUID, "main", 64),
        }
    }

    /// Sorts the `n` particles of `xr` (positions relative to the grid's origin, wrapped here
    /// across periodic sides) into `grid`'s cells.
    pub fn run(&self, dev: &Device, grid: &Grid, n: u32, xr: &wgpu::Buffer) -> Sorted {
        let ncell = grid.n_cells() as u32;
        let cell = buffer::storage::<u32>(dev, "cell", n as usize);
        let start = buffer::upload(dev, "start", &vec![0u32; ncell as usize + 1]);
        let cursor = buffer::storage::<u32>(dev, "cursor", ncell as usize + 1);
        let perm = buffer::storage::<u32>(dev, "perm", n as usize);
        let f = |v: f64| (v as f32).to_bits();
        let mut words = vec![ncell, 0];
        words.extend(grid.n.iter().map(|&v| v as u32));
        words.push(0);
        words.extend(grid.inv_cell.iter().map(|&v| f(v)));
        words.push(0);
        words.extend(grid.extent.iter().map(|&v| f(v)));
        words.push(0);
        words.extend(grid.periodic.iter().map(|&p| p as u32));
        words.extend([0, 0]);
        let mut enc = encoder(dev, "sort");
        self.bin
            .record(dev, &mut enc, n, &words, &[xr, &cell, &start]);
        self.scan.record(dev, &mut enc, &start, ncell + 1);
        enc.copy_buffer_to_buffer(&start, 0, &cursor, 0, (ncell as u64 + 1) * 4);
        self.scatter
            .record(dev, &mut enc, n, &[], &[&cell, &cursor, &perm]);
        self.order
            .record(dev, &mut enc, ncell, &[], &[&start, &perm]);
        submit(dev, enc);
        Sorted { cell, start, perm }
    }

    /// Reorders `xr` and `vk` by `sorted`'s permutation (the `kept` particles inside the
    /// domain) and counts the fluid before each index.
    pub fn reorder(
        &self,
        dev: &Device,
        sorted: &Sorted,
        kept: u32,
        xr: &wgpu::Buffer,
        vk: &wgpu::Buffer,
    ) -> Reordered {
        let out_xr = buffer::storage::<[f32; 4]>(dev, "xr sorted", kept as usize);
        let out_vk = buffer::storage::<[f32; 4]>(dev, "vk sorted", kept as usize);
        let fluid_before = buffer::storage::<u32>(dev, "fluid before", kept as usize + 1);
        let mut enc = encoder(dev, "reorder");
        let perm = &sorted.perm;
        self.gather
            .record(dev, &mut enc, kept, &[], &[perm, xr, &out_xr]);
        self.gather
            .record(dev, &mut enc, kept, &[], &[perm, vk, &out_vk]);
        self.fluid
            .record(dev, &mut enc, kept + 1, &[], &[&out_vk, &fluid_before]);
        self.scan.record(dev, &mut enc, &fluid_before, kept + 1);
        submit(dev, enc);
        Reordered {
            xr: out_xr,
            vk: out_vk,
            fluid_before,
        }
    }
}
