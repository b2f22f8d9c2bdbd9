//! A turbulent wall law: the shear a wall exerts on the fluid next to it from the log law of
//! the wall, with water's viscosity and the wall's roughness, in place of the artificial
//! viscosity's numerical shear (the walls' viscous term then sees a free-slip velocity).
//!
//! For a fluid particle a distance y from the wall's surface (y < dp: the first layer) moving
//! at u_t along it relative to the wall, the friction velocity u* solves
//! u_t / u* = (1/κ) ln(E y u* / ν) on a smooth wall (κ = 0.41, E = 9.8) and
//! u_t / u* = (1/κ) ln(30 y / k_s) on a rough one (the larger u* of the two where k_s > 0, so
//! that a small roughness is hydraulically smooth; the log at least 1 where y is within the
//! roughness), and u_t / u* = y u* / ν in the viscous sublayer (y u*/ν < 11.6): the wall
//! functions of Launder & Spalding (1974) and Nikuradse's rough-wall law (Schlichting,
//! Boundary-Layer Theory, ch. 17 and 21). The wall's shear stress ρ u*² acts on the first
//! layer's mass per unit area, ρ dp: an acceleration u*²/dp against u_t.

use crate::grid::Grid;
use crate::interact::Deriv;
use crate::model::{Model, WallLaw};
use crate::particles::{Kind, Particles};
use rayon::prelude::*;

const KAPPA: f64 = 0.41;
const E_SMOOTH: f64 = 9.8;
/// y+ where the viscous sublayer's and the log law's profiles meet.
const Y_PLUS_SUBLAYER: f64 = 11.6;

/// u* for a tangential speed `u` at height `y` above a wall of roughness `ks` (m, 0: smooth)
/// in a fluid of kinematic viscosity `nu`.
pub fn friction_velocity(u: f64, y: f64, ks: f64, nu: f64) -> f64 {
    if u <= 0.0 || y <= 0.0 {
        return 0.0;
    }
    let laminar = (nu * u / y).sqrt();
    if y * laminar / nu < Y_PLUS_SUBLAYER {
        return laminar;
    }
    // Smooth: the fixed point of u* = κ u / ln(E y u*/ν), which converges fast from the
    // laminar value (the log's slope is small).
    let mut s = laminar;
    for _ in 0..50 {
        let next = KAPPA * u / (E_SMOOTH * y * s / nu).ln();
        let done = (next - s).abs() <= 1e-12 * next;
        s = next;
        if done {
            break;
        }
    }
    if ks > 0.0 {
        s = s.max(KAPPA * u / (30.0 * y / ks).ln().max(1.0));
    }
    s
}

/// Adds the wall law's shear to the fluid particles' accelerations in `deriv`. `ghost`:
/// the mirror vectors by particle id (the wall's surface lies half-way to the ghost).
///
/// Cell by cell: the wall particles near a cell are gathered once for all its fluid, and a
/// cell with none near it (most of the fluid) costs one look at its neighbour rows.
pub fn apply(
    model: &Model,
    law: WallLaw,
    grid: &Grid,
    ghost: &[[f32; 3]],
    p: &Particles,
    deriv: &mut [Deriv],
) {
    let dp = model.dp;
    // A particle of the first layer (y < dp) over a wall's lattice has a wall particle
    // within √(1.5² + 0.5²) dp = 1.58 dp (the outer layer lies dp/2 inside the surface).
    let reach2 = (2.0 * dp) * (2.0 * dp);
    // Per cell, the shear of its first-layer fluid; `walls` is each task's scratch for the
    // cell's wall candidates (index, the image's shift), so that only cells with fluid in
    // their first layer allocate.
    let shear: Vec<(usize, [f32; 3])> = (0..grid.n_cells())
        .into_par_iter()
        .with_min_len(64)
        .map_init(Vec::new, |walls: &mut Vec<(usize, [f64; 3])>, c| {
            let (a0, a1) = (grid.start[c] as usize, grid.start[c + 1] as usize);
            let mut out = vec![];
            if !grid.has_fluid(a0, a1) {
                return out;
            }
            walls.clear();
            grid.for_each_range(grid.coords(c as u32), |range, s| {
                if grid.all_fluid(range.start, range.end) {
                    return;
                }
                walls.extend(
                    range
                        .filter(|&b| p.kind[b].is_boundary() && ghost[p.id[b] as usize] != [0.0; 3])
                        .map(|b| (b, s)),
                );
            });
            if walls.is_empty() {
                return out;
            }
            for a in (a0..a1).filter(|&a| p.kind[a] == Kind::Fluid) {
                if let Some(acc) = on_particle(p, a, walls, ghost, reach2, dp, law) {
                    out.push((a, acc));
                }
            }
            out
        })
        .flatten_iter()
        .collect();
    for (a, acc) in shear {
        for c in 0..3 {
            deriv[a].ace[c] += acc[c];
        }
    }
}

/// The wall law's acceleration of fluid particle `a` from its nearest wall particle among
/// `walls` (within `reach2`), or None where it is not in the first layer or does not slide.
fn on_particle(
    p: &Particles,
    a: usize,
    walls: &[(usize, [f64; 3])],
    ghost: &[[f32; 3]],
    reach2: f64,
    dp: f64,
    law: WallLaw,
) -> Option<[f32; 3]> {
    let xa = p.pos[a];
    let dist2 = |&(b, s): &(usize, [f64; 3])| -> f64 {
        (0..3).map(|c| (xa[c] - p.pos[b][c] - s[c]).powi(2)).sum()
    };
    let (_, &(b, s)) = walls
        .iter()
        .map(|w| (dist2(w), w))
        .filter(|(r2, _)| *r2 <= reach2)
        .min_by(|u, v| u.0.total_cmp(&v.0))?;
    let g = ghost[p.id[b] as usize].map(|c| c as f64);
    let len = (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt();
    let n = g.map(|c| c / len);
    let y: f64 = (0..3)
        .map(|c| (xa[c] - p.pos[b][c] - s[c] - 0.5 * g[c]) * n[c])
        .sum();
    if y <= 0.0 || y >= dp {
        return None;
    }
    let rel = [0, 1, 2].map(|c| (p.vel[a][c] - p.vel[b][c]) as f64);
    let un: f64 = (0..3).map(|c| rel[c] * n[c]).sum();
    let ut = [0, 1, 2].map(|c| rel[c] - un * n[c]);
    let u = (ut[0] * ut[0] + ut[1] * ut[1] + ut[2] * ut[2]).sqrt();
    if u <= 0.0 {
        return None;
    }
    let us = friction_velocity(u, y, law.roughness, law.nu);
    let acc = us * us / dp;
    Some(ut.map(|c| (-acc * c / u) as f32))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::particles::Particles;

    const NU: f64 = 1.0e-6;

    /// Reference: the laws themselves, each inverted: a speed made from a chosen u* at a
    /// chosen height gives that u* back, to round-off (1e-9 relative), in the log region of
    /// a smooth wall (y+ = 100), in the viscous sublayer (y+ = 2) and on a rough wall
    /// (30 y/k_s = 150, where the rough law's u* exceeds the smooth law's).
    #[test]
    fn the_friction_velocity_inverts_each_law() {
        let (us, y): (f64, f64) = (0.05, 2e-3);
        let u = us / KAPPA * (E_SMOOTH * y * us / NU).ln();
        assert!((friction_velocity(u, y, 0.0, NU) - us).abs() < 1e-9 * us);
        let (us, y) = (0.002, 1e-3);
        let u = us * (y * us / NU);
        assert!((friction_velocity(u, y, 0.0, NU) - us).abs() < 1e-9 * us);
        let (us, y, ks): (f64, f64, f64) = (0.1, 5e-3, 1e-3);
        let u = us / KAPPA * (30.0 * y / ks).ln();
        assert!((friction_velocity(u, y, ks, NU) - us).abs() < 1e-9 * us);
        // A roughness far below the sublayer's thickness leaves the wall smooth.
        let u = 1.0;
        let smooth = friction_velocity(u, y, 0.0, NU);
        assert_eq!(friction_velocity(u, y, 1e-9, NU), smooth);
        assert_eq!(friction_velocity(0.0, y, 0.0, NU), 0.0);
    }

    /// Reference: momentum per unit area. Water sliding at 1 m/s over a bed (two layers of
    /// wall particles, their ghosts mirrored across z = 0): the first fluid layer, at
    /// y = dp/2, takes the wall's shear stress ρ u*² on its mass per unit area ρ dp, an
    /// acceleration u*²/dp against the flow, with u* the smooth law's at y; the layers above
    /// take nothing from the wall.
    #[test]
    fn the_first_layer_takes_the_walls_shear() {
        let mut m = crate::open::tests::model();
        m.domain.min[2] = -0.1;
        let dp = m.dp;
        let mut p = Particles::default();
        let mut id = 0;
        let columns = 60;
        for layer in 0..2 {
            let z = -(layer as f64 + 0.5) * dp;
            for i in 0..columns {
                p.push(
                    [-0.4 + i as f64 * dp, 0.0, z],
                    [0.0; 3],
                    1000.0,
                    Kind::Wall,
                    id,
                );
                m.ghost.push([0.0, 0.0, -2.0 * z as f32]);
                id += 1;
            }
        }
        for layer in 0..3 {
            let z = (layer as f64 + 0.5) * dp;
            for i in 0..columns {
                p.push(
                    [-0.4 + i as f64 * dp, 0.0, z],
                    [1.0, 0.0, 0.0],
                    1000.0,
                    Kind::Fluid,
                    id,
                );
                m.ghost.push([0.0; 3]);
                id += 1;
            }
        }
        let mut grid = Grid::new(&m);
        assert_eq!(grid.sort(&mut p), 0, "every particle inside the domain");
        let mut d = vec![Deriv::default(); p.len()];
        let law = WallLaw {
            roughness: 0.0,
            nu: NU,
        };
        apply(&m, law, &grid, &m.ghost, &p, &mut d);
        let us = friction_velocity(1.0, 0.5 * dp, 0.0, NU);
        let want = -us * us / dp;
        for i in 0..p.len() {
            let first = p.kind[i] == Kind::Fluid && p.pos[i][2] < dp;
            let expect = if first { want } else { 0.0 };
            assert!(
                (d[i].ace[0] as f64 - expect).abs() <= 1e-6 * want.abs(),
                "particle at {:?}: {:?} against {expect}",
                p.pos[i],
                d[i].ace
            );
            assert_eq!([d[i].ace[1], d[i].ace[2]], [0.0, 0.0]);
        }
        // 1 m/s at 1 cm above a smooth bed: u* ≈ 0.04 m/s, τ ≈ 1.8 Pa.
        assert!((0.03..0.06).contains(&us), "{us}");
    }
}
