//! The symplectic predictor and corrector on the device.

use crate::device::Device;
use crate::kernel::Kernel;
use sph_core::{Model, WallTreatment};

const SOURCE: &str = concat!(include_str!("fx.wgsl"), include_str!("integrate.wgsl"));

pub struct Integrate {
    predict: Kernel,
    correct: Kernel,
}

impl Integrate {
    pub fn new(dev: &Device) -> Self {
        Integrate {
            predict: Kernel::new(dev, "predict", SOURCE, "predict", 64),
            correct: Kernel::new(dev, "correct", SOURCE, "correct", 64),
        }
    }

    fn words(model: &Model, dt: f64) -> [u32; 4] {
        [
            ((0.5 * dt) as f32).to_bits(),
            (dt as f32).to_bits(),
            (model.rho0() as f32).to_bits(),
            (model.walls == WallTreatment::Dbc) as u32,
        ]
    }

    /// Records the predictor over the `n` records of `rec` with the derivatives `deriv`.
    pub fn predict(
        &self,
        dev: &Device,
        enc: &mut wgpu::CommandEncoder,
        model: &Model,
        dt: f64,
        n: u32,
        [rec, deriv]: [&wgpu::Buffer; 2],
    ) {
        let words = Self::words(model, dt);
        self.predict.record(dev, enc, n, &words, &[rec, deriv]);
    }

    /// Records the corrector from the start-of-step records `rec0`.
    pub fn correct(
        &self,
        dev: &Device,
        enc: &mut wgpu::CommandEncoder,
        model: &Model,
        dt: f64,
        n: u32,
        [rec, deriv, rec0]: [&wgpu::Buffer; 3],
    ) {
        let words = Self::words(model, dt);
        self.correct
            .record(dev, enc, n, &words, &[rec, deriv, rec0]);
    }
}
