//! First-order corrected SPH interpolation of density (Liu and Liu 2006, as mDBC uses it,
//! English et al. 2022): a (d+1)×(d+1) moment system for ρ and ∇ρ at a node, from the fluid
//! around it, so that a linear density field is reproduced exactly even where the kernel
//! support is cut by a wall or an open boundary. mDBC's wall ghosts and the open-boundary
//! buffers both extrapolate with it, their sums taken eight neighbours at a time ([`lanes`]);
//! the f64 gather here, one neighbour at a time, is the lanes' reference and what the gauges
//! and transducers read with.

use crate::grid::{Grid, Ranges};
use crate::kernel::Wendland;
use crate::particles::{Kind, Particles};

pub(crate) mod lanes;

/// Below this |det| the corrected system is treated as singular (partial kernel support near a
/// free surface or a corner) and the Shepard average is used. The matrix is dimensionless
/// (see `solve`), so the bound does not depend on dp.
const DET_LIMIT: f64 = 1e-3;

/// The moments Σ V W, Σ V r W, Σ V ∇W, Σ V ∇W ⊗ r and the right-hand sides Σ V ρ W,
/// Σ V ρ ∇W (ρ measured from an offset), gathered over the fluid neighbours of one node.
pub(crate) struct DensityMoments {
    a: [[f64; 4]; 4],
    b: [f64; 4],
    /// The density the right-hand sides are measured from: they hold Σ V (ρ − offset) W and
    /// Σ V (ρ − offset) ∇W, so that f32 sums keep the small variations of ρ (the solution
    /// for a constant field is exactly that constant, so the offset adds back to ρ).
    offset: f64,
    /// Components used: (x, z) in 2-D, (x, y, z) in 3-D.
    comps: &'static [usize],
}

impl DensityMoments {
    fn new(dim3: bool) -> Self {
        Self {
            a: [[0.0; 4]; 4],
            b: [0.0; 4],
            offset: 0.0,
            comps: comps(dim3),
        }
    }

    /// The moments from their sums (`a`, `b` over the components of [`comps`]), the
    /// right-hand sides measured from `offset`.
    pub(crate) fn from_sums(dim3: bool, a: [[f64; 4]; 4], b: [f64; 4], offset: f64) -> Self {
        Self {
            a,
            b,
            offset,
            comps: comps(dim3),
        }
    }

    /// Adds one neighbour of volume `vol` and density `rho` at `r` = x_j − x_node, with the
    /// kernel's W and F (∇W = F r) there.
    #[inline]
    fn add(&mut self, vol: f64, rho: f64, w: f64, f: f64, r: [f64; 3]) {
        // A fixed-length component list lets the compiler unroll the moment loops, which
        // run for every wall ghost and buffer particle's neighbour.
        match self.comps.len() {
            3 => self.add_in([0, 1, 2], vol, rho, w, f, r),
            _ => self.add_in([0, 2], vol, rho, w, f, r),
        }
    }

    #[inline(always)]
    fn add_in<const D: usize>(
        &mut self,
        comps: [usize; D],
        vol: f64,
        rho: f64,
        w: f64,
        f: f64,
        r: [f64; 3],
    ) {
        let (a, b) = (&mut self.a, &mut self.b);
        a[0][0] += vol * w;
        b[0] += vol * rho * w;
        for (ci, &c) in comps.iter().enumerate() {
            let grad = f * r[c];
            a[0][ci + 1] += vol * r[c] * w;
            a[ci + 1][0] += vol * grad;
            b[ci + 1] += vol * rho * grad;
            for (ck, &cc) in comps.iter().enumerate() {
                a[ci + 1][ck + 1] += vol * grad * r[cc];
            }
        }
    }

    /// Gathers the fluid within the kernel support of `xg` in f64; `each(j, V_j, W)` sees
    /// every neighbour too (mDBC averages the fluid velocity with the same weights).
    pub(crate) fn gather(
        dim3: bool,
        k: &Wendland,
        mass: f64,
        grid: &Grid,
        p: &Particles,
        xg: [f64; 3],
        mut each: impl FnMut(usize, f64, f64),
    ) -> Self {
        let mut m = Self::new(dim3);
        for_fluid_near(k, mass, grid, p, xg, |j, vol, w, f, r| {
            m.add(vol, p.rho[j] as f64, w, f, r);
            each(j, vol, w);
        });
        m
    }

    /// Σ V W: the Shepard normaliser (zero when no fluid was in reach).
    pub(crate) fn weight(&self) -> f64 {
        self.a[0][0]
    }

    /// ρ at x_node + `d`: ρ + ∇ρ·d from the corrected system when it is well conditioned, the
    /// Shepard average Σ V ρ W / Σ V W otherwise; None when no fluid was in reach.
    pub(crate) fn density_at(&self, d: [f64; 3]) -> Option<f64> {
        if self.a[0][0] <= 0.0 {
            return None;
        }
        let n = self.comps.len() + 1;
        Some(
            self.offset
                + match solve(&self.a, &self.b, n) {
                    Some(sol) => {
                        sol[0]
                            + self
                                .comps
                                .iter()
                                .enumerate()
                                .map(|(ci, &c)| sol[ci + 1] * d[c])
                                .sum::<f64>()
                    }
                    None => self.b[0] / self.a[0][0],
                },
        )
    }
}

/// The fluid density at `x` by the first-order corrected interpolation (the Shepard average
/// where the system is singular); None when no fluid is in reach.
pub(crate) fn density_near(
    dim3: bool,
    k: &Wendland,
    mass: f64,
    grid: &Grid,
    p: &Particles,
    x: [f64; 3],
) -> Option<f64> {
    DensityMoments::gather(dim3, k, mass, grid, p, x, |_, _, _| {}).density_at([0.0; 3])
}

/// The fluid velocity at `xg` by the same first-order corrected interpolation, each
/// component a field over the same moments, so that a velocity varying linearly is read
/// exactly where the support is cut (under a free surface, above a bed); the Shepard average
/// where the system is singular; None when no fluid is in reach. Gauges use it: a Shepard
/// average under a crest leans toward the slower water below.
pub(crate) fn velocity_at(
    dim3: bool,
    k: &Wendland,
    mass: f64,
    grid: &Grid,
    p: &Particles,
    xg: [f64; 3],
) -> Option<[f64; 3]> {
    let mut m = [0; 3].map(|_| DensityMoments::new(dim3));
    for_fluid_near(k, mass, grid, p, xg, |j, vol, w, f, r| {
        for (c, mc) in m.iter_mut().enumerate() {
            mc.add(vol, p.vel[j][c] as f64, w, f, r);
        }
    });
    let [u, v, w] = m.map(|mc| mc.density_at([0.0; 3]));
    Some([u?, v?, w?])
}

/// Calls `each(j, V_j, W, F, r)` for every fluid particle j within the kernel support of
/// `xg` (r = x_j − xg, periodic images included; ∇W = F r), in index order, in f64: the
/// reference the lanes ([`lanes`]) are checked against, and what gauges read with.
fn for_fluid_near(
    k: &Wendland,
    mass: f64,
    grid: &Grid,
    p: &Particles,
    xg: [f64; 3],
    mut each: impl FnMut(usize, f64, f64, f64, [f64; 3]),
) {
    let mut ranges = Ranges::default();
    grid.fill_fluid_ranges_near(xg, k.support2, &mut ranges);
    for &(start, end, s) in ranges.as_slice() {
        for j in start as usize..end as usize {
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
            let (w, f) = k.w_and_f(r2.sqrt() / k.h);
            each(j, mass / p.rho[j] as f64, w, f, r);
        }
    }
}

/// The components a node's moments use: (x, z) in 2-D, (x, y, z) in 3-D.
fn comps(dim3: bool) -> &'static [usize] {
    if dim3 {
        &[0, 1, 2]
    } else {
        &[0, 2]
    }
}

/// Solves the leading n×n system by Gaussian elimination with partial pivoting on a copy;
/// None when its determinant is below DET_LIMIT.
fn solve(a: &[[f64; 4]; 4], b: &[f64; 4], n: usize) -> Option<[f64; 4]> {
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

    /// A linear field sampled on a half-plane of neighbours (the cut support next to a wall)
    /// is extrapolated exactly across the cut; Shepard would not.
    #[test]
    fn linear_density_is_extrapolated_exactly_across_a_cut_support() {
        let dp = 0.01;
        let k = Wendland::new(1.5 * dp, 2);
        let field = |x: f64, z: f64| 1000.0 + 30.0 * x - 50.0 * z;
        let mut m = DensityMoments::new(false);
        for i in -6..=6 {
            for j in 0..=6 {
                let r = [i as f64 * dp, 0.0, j as f64 * dp];
                let rd = (r[0] * r[0] + r[2] * r[2]).sqrt();
                if rd * rd >= k.support2 {
                    continue;
                }
                let vol = dp * dp;
                m.add(vol, field(r[0], r[2]), k.w(rd), k.f(rd), r);
            }
        }
        let d = [0.0, 0.0, -2.0 * dp];
        let rho = m.density_at(d).unwrap();
        assert!((rho - field(d[0], d[2])).abs() < 1e-9, "{rho}");
        let shepard = m.b[0] / m.weight();
        assert!((shepard - field(d[0], d[2])).abs() > 0.5, "{shepard}");
        assert!(DensityMoments::new(true).density_at([0.0; 3]).is_none());
    }
}
