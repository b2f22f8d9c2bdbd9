//! mDBC (English et al. 2022): each wall particle takes its density from a ghost node mirrored
//! into the fluid, by a first-order corrected SPH interpolation over fluid neighbours
//! (a (d+1)×(d+1) moment system for ρ and ∇ρ), falling back to Shepard when the system is
//! ill-conditioned, then extrapolates back: ρ_b = ρ_g + ∇ρ_g·(x_b − x_g).

use crate::grid::Grid;
use crate::model::Model;
use crate::particles::{Kind, Particles};
use rayon::prelude::*;

/// Below this |det| the corrected system is treated as singular (partial kernel support near a
/// free surface or a corner) and the Shepard average is used. The matrix is dimensionless
/// (see `solve`), so the bound does not depend on dp.
const DET_LIMIT: f64 = 1e-3;

/// Updates density (and, with no-slip, the velocity seen by the fluid) of every wall particle.
/// `walls` holds the indices of the wall particles, `buf` is scratch of the same length, and
/// `ghost` the mirror vectors by particle id (the model's, or with moving bodies' turned).
#[allow(clippy::too_many_arguments)]
pub fn refresh_walls(
    model: &Model,
    ghost: &[[f32; 3]],
    grid: &Grid,
    p: &mut Particles,
    walls: &[u32],
    buf: &mut Vec<[f32; 4]>,
    visc_vel: &mut Vec<[f32; 3]>,
    no_slip: bool,
) {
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
            .for_each(|(out, &w)| {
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
                let cell = grid.cell_of_point(xg);
                if !grid.fluid_near(cell) {
                    *out = [rho0, vw[0], vw[1], vw[2]];
                    return;
                }
                // Moments: m[0][*] from W, m[1..][*] from ∇W (gradient with respect to x_j).
                let mut a = [[0.0f64; 4]; 4];
                let mut b = [0.0f64; 4];
                let mut vsum = [0.0f64; 3];
                let mut any = false;
                grid.for_each_range(cell, |range, s| {
                    for j in range {
                        if p.kind[j] != Kind::Fluid {
                            continue;
                        }
                        let xj = p.pos[j];
                        let r = [
                            xj[0] + s[0] - xg[0],
                            xj[1] + s[1] - xg[1],
                            xj[2] + s[2] - xg[2],
                        ];
                        let r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
                        if r2 >= k.support2 {
                            continue;
                        }
                        any = true;
                        let rd = r2.sqrt();
                        let wv = k.w(rd);
                        let f = k.f(rd);
                        let vol = mass / p.rho[j] as f64;
                        let rho = p.rho[j] as f64;
                        // Components used: (x, z) in 2-D, (x, y, z) in 3-D.
                        let comps: &[usize] = if dim3 { &[0, 1, 2] } else { &[0, 2] };
                        a[0][0] += vol * wv;
                        b[0] += vol * rho * wv;
                        for (ci, &c) in comps.iter().enumerate() {
                            let grad = f * r[c];
                            a[0][ci + 1] += vol * r[c] * wv;
                            a[ci + 1][0] += vol * grad;
                            b[ci + 1] += vol * rho * grad;
                            for (ck, &cc) in comps.iter().enumerate() {
                                a[ci + 1][ck + 1] += vol * grad * r[cc];
                            }
                        }
                        let vj = p.vel[j];
                        for c in 0..3 {
                            vsum[c] += vol * wv * vj[c] as f64;
                        }
                    }
                });
                if !any || a[0][0] <= 0.0 {
                    *out = [rho0, vw[0], vw[1], vw[2]];
                    return;
                }
                let n = if dim3 { 4 } else { 3 };
                let rho_g = match solve(&a, &b, n) {
                    Some(sol) => {
                        // ρ_b = ρ_g + ∇ρ_g·(x_b − x_g), with x_b − x_g = −g.
                        let gc: [f64; 3] = if dim3 {
                            [g[0] as f64, g[1] as f64, g[2] as f64]
                        } else {
                            [g[0] as f64, g[2] as f64, 0.0]
                        };
                        sol[0] - (1..n).map(|i| sol[i] * gc[i - 1]).sum::<f64>()
                    }
                    None => b[0] / a[0][0], // Shepard: Σ V ρ W / Σ V W
                };
                // Never below ρ0: a wall must not pull fluid (as DBC).
                let rho_w = (rho_g as f32).max(rho0);
                let vg = if no_slip {
                    let s = 1.0 / a[0][0];
                    [
                        -(vsum[0] * s) as f32,
                        -(vsum[1] * s) as f32,
                        -(vsum[2] * s) as f32,
                    ]
                } else {
                    [0.0; 3]
                };
                *out = [rho_w, vg[0], vg[1], vg[2]];
            });
    }
    if no_slip {
        visc_vel.resize(p.len(), [0.0; 3]);
    }
    for (&w, v) in walls.iter().zip(buf.iter()) {
        let w = w as usize;
        p.rho[w] = v[0];
        if no_slip {
            visc_vel[w] = [v[1], v[2], v[3]];
        }
    }
}

/// Solves the leading n×n system by Gaussian elimination with partial pivoting on a copy;
/// None when its determinant is below DET_LIMIT.
pub(crate) fn solve(a: &[[f64; 4]; 4], b: &[f64; 4], n: usize) -> Option<[f64; 4]> {
    let mut m = *a;
    let mut v = *b;
    let mut det = 1.0;
    for col in 0..n {
        let piv = (col..n).max_by(|&i, &j| m[i][col].abs().total_cmp(&m[j][col].abs()))?;
        if m[piv][col] == 0.0 {
            return None;
        }
        if piv != col {
            m.swap(piv, col);
            v.swap(piv, col);
            det = -det;
        }
        det *= m[col][col];
        for row in col + 1..n {
            let f = m[row][col] / m[col][col];
            for k in col..n {
                m[row][k] -= f * m[col][k];
            }
            v[row] -= f * v[col];
        }
    }
    // The W row has units of 1 and length; the ∇W rows of 1/length and 1: the determinant is
    // dimensionless and about ±1 for full support.
    if det.abs() < DET_LIMIT {
        return None;
    }
    let mut x = [0.0; 4];
    for row in (0..n).rev() {
        let mut s = v[row];
        for k in row + 1..n {
            s -= m[row][k] * x[k];
        }
        x[row] = s / m[row][row];
    }
    Some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solver_solves_and_rejects_singular() {
        let a = [
            [2.0, 1.0, 0.0, 0.0],
            [1.0, 3.0, 1.0, 0.0],
            [0.0, 1.0, 4.0, 0.0],
            [0.0; 4],
        ];
        let b = [3.0, 5.0, 5.0, 0.0];
        let x = solve(&a, &b, 3).unwrap();
        for (xi, e) in x.iter().zip([1.0, 1.0, 1.0]) {
            assert!((xi - e).abs() < 1e-12);
        }
        let s = [
            [1.0, 2.0, 0.0, 0.0],
            [2.0, 4.0, 0.0, 0.0],
            [0.0; 4],
            [0.0; 4],
        ];
        let bs = [1.0, 2.0, 0.0, 0.0];
        assert!(solve(&s, &bs, 2).is_none());
    }
}
