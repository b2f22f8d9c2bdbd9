//! mDBC (English et al. 2022): each wall particle takes its density from a ghost node mirrored
//! into the fluid, by a first-order corrected SPH interpolation over fluid neighbours
//! (a (d+1)×(d+1) moment system for ρ and ∇ρ), falling back to Shepard when the system is
//! ill-conditioned, then extrapolates back: ρ_b = ρ_g + ∇ρ_g·(x_b − x_g).

use crate::columns::Columns;
use crate::corrected::lanes::{node_sums, NodeConsts};
use crate::corrected::DensityMoments;
use crate::grid::{Grid, Ranges};
use crate::isa::Isa;
use crate::model::{Model, WallSlip};
use crate::particles::Particles;
use rayon::prelude::*;

/// How the ghosts' sums are taken.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sums {
    /// A group of candidates at a time from the columns, on a build of the lanes (runs use
    /// [`Isa::detect`]'s; every build gives the same bits).
    Lanes(Isa),
    /// One neighbour at a time in f64 from the particles: the reference.
    Reference,
}

/// Updates density (and, unless `slip` is the wall's own velocity, the velocity seen by the
/// fluid's viscous term, `visc_vel`) of every wall particle.
/// `walls` holds the indices of the wall particles, `buf` is scratch of the same length, and
/// `ghost` the mirror vectors by particle id (the model's, or with moving bodies' turned);
/// `cols` holds the particles' motion and the corrected interpolation's sources
/// ([`Columns::fill_motion`], [`Columns::fill_sources`]) unless `sums` is the reference.
#[allow(clippy::too_many_arguments)]
pub fn refresh_walls(
    model: &Model,
    ghost: &[[f32; 3]],
    grid: &Grid,
    cols: &Columns,
    p: &mut Particles,
    walls: &[u32],
    buf: &mut Vec<[f32; 4]>,
    visc_vel: &mut Vec<[f32; 3]>,
    slip: WallSlip,
    sums: Sums,
) {
    let lanes = match sums {
        Sums::Lanes(isa) => Some(NodeConsts::new(model, isa)),
        Sums::Reference => None,
    };
    let mirrored = slip.mirrors();
    let rho0 = model.rho0() as f32;
    let dim3 = model.dim.n() == 3;
    let k = &model.kernel;
    let mass = model.mass;
    buf.resize(walls.len(), [0.0; 4]);
    {
        let p: &Particles = p;
        buf.par_iter_mut()
            .zip(walls.par_iter())
            .with_min_len(128)
            .for_each_init(Ranges::default, |ranges, (out, &w)| {
                let w = w as usize;
                let g = ghost[p.id[w] as usize];
                let vw = p.vel[w];
                if g == [0.0; 3] {
                    *out = [rho0, vw[0], vw[1], vw[2]];
                    return;
                }
                let xw = p.pos[w];
                let xg = [
                    xw[0] + g[0] as f64,
                    xw[1] + g[1] as f64,
                    xw[2] + g[2] as f64,
                ];
                let (m, vsum) = match &lanes {
                    Some(nc) => {
                        let n = node_sums(nc, grid, cols, ranges, xg, mirrored);
                        (n.moments, n.vel)
                    }
                    None => {
                        let mut vsum = [0.0f64; 3];
                        let m = DensityMoments::gather(dim3, k, mass, grid, p, xg, |j, vol, w| {
                            let vj = p.vel[j];
                            for c in 0..3 {
                                vsum[c] += vol * w * vj[c] as f64;
                            }
                        });
                        (m, vsum)
                    }
                };
                // ρ_b = ρ_g + ∇ρ_g·(x_b − x_g), with x_b − x_g = −g.
                let Some(rho_g) = m.density_at([-g[0] as f64, -g[1] as f64, -g[2] as f64]) else {
                    *out = [rho0, vw[0], vw[1], vw[2]];
                    return;
                };
                // Never below ρ0: a wall must not pull fluid (as DBC).
                let rho_w = (rho_g as f32).max(rho0);
                let s = 1.0 / m.weight();
                let mean = vsum.map(|c| c * s);
                let vg = match slip {
                    WallSlip::NoSlip => mean.map(|c| -c),
                    WallSlip::FreeSlip => {
                        let len = (0..3).map(|c| (g[c] as f64).powi(2)).sum::<f64>().sqrt();
                        let n = [0, 1, 2].map(|c| g[c] as f64 / len);
                        let un: f64 = (0..3).map(|c| (mean[c] - vw[c] as f64) * n[c]).sum();
                        [0, 1, 2].map(|c| mean[c] - 2.0 * un * n[c])
                    }
                    WallSlip::WallVelocity => [0.0; 3],
                };
                *out = [rho_w, vg[0] as f32, vg[1] as f32, vg[2] as f32];
            });
    }
    if mirrored {
        visc_vel.resize(p.len(), [0.0; 3]);
    }
    for (&w, v) in walls.iter().zip(buf.iter()) {
        let w = w as usize;
        p.rho[w] = v[0];
        if mirrored {
            visc_vel[w] = [v[1], v[2], v[3]];
        }
    }
}
