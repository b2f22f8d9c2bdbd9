//! The equation of state and the packed neighbour records, on the device.

use crate::device::Device;
use crate::kernel::{encoder, submit, Kernel};
use sph_core::{Eos, Model};

pub struct Pack {
    kernel: Kernel,
}

impl Pack {
    pub fn new(dev: &Device) -> Self {
        Pack {
            kernel: Kernel::new(dev, "pack", include_str!("pack.wgsl"), "main", 64),
        }
    }

    /// Writes the 11-word record of each of the `n` particles of `xr` (position relative to
    /// the origin, density) and `vk` (velocity, kind) into `packed`.
    pub fn run(
        &self,
        dev: &Device,
        model: &Model,
        n: u32,
        xr: &wgpu::Buffer,
        vk: &wgpu::Buffer,
        packed: &wgpu::Buffer,
    ) {
        let (tait, gamma) = match model.eos {
            Eos::Linear { .. } => (0, 1.0),
            Eos::Tait { gamma, .. } => (1, gamma),
        };
        let c0 = model.eos.c0();
        let f = |v: f64| (v as f32).to_bits();
        let words = [
            tait,
            (tait == 1 && gamma == 7.0) as u32,
            f(model.eos.b()),
            f(model.eos.rho0()),
            f(gamma),
            f(c0 * c0),
            f(model.mass),
        ];
        let mut enc = encoder(dev, "pack");
        self.kernel
            .record(dev, &mut enc, n, &words, &[xr, vk, packed]);
        submit(dev, enc);
    }
}
