//! The equation of state and the packed neighbour records, on the device.

use crate::device::Device;
use crate::kernel::Kernel;
use sph_core::{Eos, Model};

const SOURCE: &str = concat!(include_str!("fx.wgsl"), include_str!("pack.wgsl"));

pub struct Pack {
    kernel: Kernel,
}

impl Pack {
    pub fn new(dev: &Device) -> Self {
        Pack {
            kernel: Kernel::new(dev, "pack", SOURCE, "main", 64),
        }
    }

    /// Records the 11-word neighbour record of each of the `n` particles of `rec` (the device
    /// records) into `packed`: position relative to the domain's origin, density, velocity,
    /// P/ρ, 1/ρ, volume, kind.
    pub fn record(
        &self,
        dev: &Device,
        enc: &mut wgpu::CommandEncoder,
        model: &Model,
        n: u32,
        rec: &wgpu::Buffer,
        packed: &wgpu::Buffer,
    ) {
        let (tait, gamma) = match model.eos {
            Eos::Linear { .. } => (0, 1.0),
            Eos::Tait { gamma, .. } => (1, gamma),
        };
        let c0 = model.eos.c0();
        let f = |v: f64| (v as f32).to_bits();
        let (o_h, o_l) = crate::fixed3(model.domain.min);
        let mut words = vec![
            tait,
            (tait == 1 && gamma == 7.0) as u32,
            f(model.eos.b()),
            f(model.eos.rho0()),
            f(gamma),
            f(c0 * c0),
            f(model.mass),
            0,
            0,
            0,
        ];
        words.extend(o_h.iter().map(|&x| x as u32));
        words.push(0);
        words.extend(o_l);
        words.push(0);
        self.kernel.record(dev, enc, n, &words, &[rec, packed]);
    }
}
