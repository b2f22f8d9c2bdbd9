//! The step's reductions on the device: the time step the forces allow (largest acceleration,
//! speed and viscous term, pairs evaluated) and the guard's search for the first unstable fluid
//! particle. Each leaves a few words in `stats`, the only numbers a step reads back.

use crate::buffer;
use crate::device::Device;
use crate::kernel::Kernel;
use crate::GpuError;
use sph_core::Model;

/// Words of `stats`: see reduce.wgsl.
const STATS: usize = 8;

pub struct Reduce {
    forces: Kernel,
    guard: Kernel,
    stats: wgpu::Buffer,
    words: buffer::Words,
}

/// What the forces' reduction found, in the precision the CPU's reduction keeps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extremes {
    pub ace2_max: f32,
    pub vel2_max: f32,
    pub visc_max: f32,
    pub pairs: u64,
}

impl Extremes {
    /// dt = CFL · min(√(h/|a|max), h/(max(c0, 10 |v|max) + max μ)), as sph-core's dt_estimate.
    pub fn dt(&self, model: &Model) -> f64 {
        let h = model.h;
        let dt_f = if self.ace2_max > 0.0 {
            (h / (self.ace2_max as f64).sqrt()).sqrt()
        } else {
            f64::INFINITY
        };
        let cs = model.c0().max(10.0 * (self.vel2_max as f64).sqrt());
        let dt_cv = h / (cs + self.visc_max as f64);
        model.cfl * dt_f.min(dt_cv)
    }
}

impl Reduce {
    pub fn new(dev: &Device) -> Self {
        Reduce {
            forces: Kernel::new(dev, "dt reduce", include_str!("reduce.wgsl"), "main", 64),
            guard: Kernel::new(dev, "guard", include_str!("guard.wgsl"), "main", 64),
            stats: buffer::storage::<u32>(dev, "stats", STATS),
            words: buffer::Words::new(dev),
        }
    }

    /// Records the forces' reduction over the `n` particles (clearing the words first).
    pub fn record_forces(
        &self,
        dev: &Device,
        enc: &mut wgpu::CommandEncoder,
        n: u32,
        deriv: &wgpu::Buffer,
        rec: &wgpu::Buffer,
    ) {
        enc.clear_buffer(&self.stats, 0, None);
        self.forces
            .record(dev, enc, n, &[0, 0], &[deriv, rec, &self.stats]);
    }

    /// The result of the last [`Reduce::record_forces`] (waits for the device).
    pub fn extremes(&self, dev: &Device) -> Result<Extremes, GpuError> {
        let w = self.words.read(dev, &self.stats, 0, 5)?;
        Ok(Extremes {
            ace2_max: f32::from_bits(w[0]),
            vel2_max: f32::from_bits(w[1]),
            visc_max: f32::from_bits(w[2]),
            pairs: w[3] as u64 | (w[4] as u64) << 32,
        })
    }

    /// Records the guard's search over the `n` particles of `rec` for the first fluid particle
    /// that is not finite or outside the density band.
    pub fn record_guard(
        &self,
        dev: &Device,
        enc: &mut wgpu::CommandEncoder,
        model: &Model,
        n: u32,
        rec: &wgpu::Buffer,
    ) {
        let g = model.guard;
        let words = [(g.rho_min as f32).to_bits(), (g.rho_max as f32).to_bits()];
        enc.clear_buffer(&self.stats, 20, Some(4));
        self.guard.record(dev, enc, n, &words, &[rec, &self.stats]);
    }

    /// The guard's answer after [`Reduce::record_guard`] was submitted: the first unstable
    /// particle's index among `n`.
    pub fn unstable(&self, dev: &Device, n: u32) -> Result<Option<u32>, GpuError> {
        let w = self.words.read(dev, &self.stats, 5, 1)?;
        Ok((w[0] != 0).then(|| n - w[0]))
    }
}
