//! The damping zones on the device.

use crate::device::Device;
use crate::kernel::Kernel;
use sph_core::damping::DampingZone;

const SOURCE: &str = concat!(include_str!("fx.wgsl"), include_str!("damp.wgsl"));

/// Zones one dispatch takes (the uniform's array).
pub const MAX_ZONES: usize = 8;

pub struct Damp {
    kernel: Kernel,
}

impl Damp {
    pub fn new(dev: &Device) -> Self {
        Damp {
            kernel: Kernel::new(dev, "damp", SOURCE, "main", 64),
        }
    }

    /// Records the zones' damping of the fluid velocities in the `n` records of `rec`.
    pub fn record(
        &self,
        dev: &Device,
        enc: &mut wgpu::CommandEncoder,
        zones: &[DampingZone],
        dt: f64,
        n: u32,
        rec: &wgpu::Buffer,
    ) {
        if zones.is_empty() {
            return;
        }
        assert!(
            zones.len() <= MAX_ZONES,
            "refused when the backend was made"
        );
        let f = |v: f64| (v as f32).to_bits();
        let mut words = vec![zones.len() as u32, f(dt)];
        for z in zones {
            words.extend([
                f(z.x0),
                f(z.x1),
                f(z.beta),
                f(z.vertical_only as u32 as f64),
            ]);
        }
        words.resize(2 + 4 * MAX_ZONES, 0);
        self.kernel.record(dev, enc, n, &words, &[rec]);
    }
}
