//! The fluid's mechanical energy, for the body coupling's energy watch.

use crate::model::Model;
use crate::particles::{Kind, Particles};
use rayon::prelude::*;

/// Σ m (½|v|² − g·x + e(ρ)) over the fluid (J; J/m in 2-D).
///
/// Summed in fixed chunks, then in order: the same state gives the same bits for any thread
/// count.
pub fn fluid_energy(model: &Model, p: &Particles) -> f64 {
    let g = model.gravity;
    let eos = model.eos;
    const CHUNK: usize = 4096;
    let parts: Vec<f64> = p
        .kind
        .par_chunks(CHUNK)
        .enumerate()
        .map(|(c, kinds)| {
            let base = c * CHUNK;
            kinds
                .iter()
                .enumerate()
                .filter(|(_, &k)| k == Kind::Fluid)
                .map(|(j, _)| {
                    let i = base + j;
                    let v = p.vel[i];
                    let x = p.pos[i];
                    let v2 = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) as f64;
                    0.5 * v2 - (g[0] * x[0] + g[1] * x[1] + g[2] * x[2])
                        + eos.elastic_energy(p.rho[i] as f64)
                })
                .sum::<f64>()
        })
        .collect();
    parts.iter().sum::<f64>() * model.mass
}
