//! Cell-linked neighbour search: particles are reordered by cell, so the neighbours of a
//! particle lie in a few contiguous index ranges ("cell rows"). Cells are at least h wide and
//! the search reaches two cells each way: the candidates then fill 5×5 cells of h (2-D) instead
//! of 3×3 cells of 2h, 25h² against 36h² (3-D: 125h³ against 216h³), so fewer candidates are
//! rejected by the distance test, which callgrind showed to be a third of the pair loop. There are no
//! neighbour lists and no O(N²) search. Periodic axes wrap positions and yield shifted ranges,
//! so the interaction loops never need to know about periodicity.

use crate::model::Model;
use crate::particles::Particles;
use rayon::prelude::*;
use std::ops::Range;

const OUT: u32 = u32::MAX;

/// Cells searched on each side of a particle's own cell.
pub const REACH: i32 = 2;

/// At most this many index ranges per cell: (2·REACH + 1)² rows, each split in up to three
/// where a periodic x axis is narrower than the search window and both sides cut it.
pub const MAX_RANGES: usize = 3 * ((2 * REACH + 1) * (2 * REACH + 1)) as usize;

#[derive(Clone, Debug, Default)]
pub struct Grid {
    pub origin: [f64; 3],
    pub cell: [f64; 3],
    pub inv_cell: [f64; 3],
    pub n: [i32; 3],
    pub periodic: [bool; 2],
    pub extent: [f64; 3],
    /// Cell index of each (sorted) particle.
    pub cell_of: Vec<u32>,
    /// `start[c]..start[c+1]` are the particles of cell c.
    pub start: Vec<u32>,
    /// Number of fluid particles before each index (length n + 1), so that the fluid in any
    /// index range is one subtraction: dry walls skip their neighbour loops.
    pub fluid_before: Vec<u32>,
    perm: Vec<u32>,
    tmp_f64x3: Vec<[f64; 3]>,
    tmp_f32x3: Vec<[f32; 3]>,
    tmp_f32: Vec<f32>,
    tmp_u32: Vec<u32>,
    tmp_kind: Vec<crate::particles::Kind>,
}

impl Grid {
    pub fn new(model: &Model) -> Self {
        let d = &model.domain;
        let mut g = Grid {
            origin: d.min,
            periodic: model.periodic,
            ..Default::default()
        };
        // Cell width: half the kernel support, searched REACH cells each way.
        let support = 2.0 * model.h / REACH as f64;
        for k in 0..3 {
            let ext = d.max[k] - d.min[k];
            g.extent[k] = ext;
            let flat = k == 1 && model.dim.n() == 2;
            let (n, cell) = if flat {
                (1, f64::INFINITY)
            } else if k < 2 && model.periodic[k] {
                // A periodic axis needs an exact number of cells so that the wrapped neighbours
                // of the last cell are exactly the first cell.
                let n = (ext / support).floor().max(1.0);
                (n as i32, ext / n)
            } else {
                let n = (ext / support).ceil().max(1.0);
                (n as i32, support)
            };
            g.n[k] = n;
            g.cell[k] = cell;
            g.inv_cell[k] = if flat { 0.0 } else { 1.0 / cell };
        }
        let ncell = g.n.iter().map(|&v| v as usize).product::<usize>();
        g.start = vec![0; ncell + 1];
        g
    }

    pub fn n_cells(&self) -> usize {
        self.start.len() - 1
    }

    #[inline]
    pub fn index(&self, c: [i32; 3]) -> usize {
        (c[0] + self.n[0] * (c[1] + self.n[1] * c[2])) as usize
    }

    #[inline]
    pub fn coords(&self, idx: u32) -> [i32; 3] {
        let i = idx as i32;
        let nx = self.n[0];
        let nxy = nx * self.n[1];
        [i % nx, (i / nx) % self.n[1], i / nxy]
    }

    /// The cell of a point, clamped into the grid (points outside still find the boundary
    /// cells, and the distance test discards what is out of reach).
    #[inline]
    pub fn cell_of_point(&self, p: [f64; 3]) -> [i32; 3] {
        let mut c = [0; 3];
        for k in 0..3 {
            let v = ((p[k] - self.origin[k]) * self.inv_cell[k]).floor();
            c[k] = (v.max(0.0) as i32).min(self.n[k] - 1);
        }
        c
    }

    /// Wraps periodic coordinates, bins every particle, reorders all particle arrays by cell
    /// and drops particles outside the domain. Returns how many were dropped.
    pub fn sort(&mut self, p: &mut Particles) -> usize {
        let n = p.len();
        let (origin, inv, nn, per, ext) = (
            self.origin,
            self.inv_cell,
            self.n,
            self.periodic,
            self.extent,
        );
        self.cell_of.resize(n, 0);
        p.pos
            .par_iter_mut()
            .zip(self.cell_of.par_iter_mut())
            .with_min_len(1024)
            .for_each(|(x, c)| {
                for k in 0..2 {
                    if per[k] {
                        let lo = origin[k];
                        if x[k] < lo {
                            x[k] += ext[k];
                        } else if x[k] >= lo + ext[k] {
                            x[k] -= ext[k];
                        }
                    }
                }
                let mut idx = [0i32; 3];
                let mut inside = true;
                for k in 0..3 {
                    let mut v = (x[k] - origin[k]) * inv[k];
                    // After a wrap, rounding can land exactly on the far edge.
                    if k < 2 && per[k] && v >= nn[k] as f64 && v < nn[k] as f64 + 1e-6 {
                        v = nn[k] as f64 - 0.5;
                    }
                    // NaN fails both comparisons and is treated as outside.
                    if !(v >= 0.0 && v < nn[k] as f64) {
                        inside = false;
                    }
                    idx[k] = if inside { v as i32 } else { 0 };
                }
                *c = if inside {
                    (idx[0] + nn[0] * (idx[1] + nn[1] * idx[2])) as u32
                } else {
                    OUT
                };
            });
        // Counting sort: stable, O(N + cells).
        let ncell = self.n_cells();
        self.start.iter_mut().for_each(|s| *s = 0);
        let mut dropped = 0;
        for &c in &self.cell_of {
            if c == OUT {
                dropped += 1;
            } else {
                self.start[c as usize + 1] += 1;
            }
        }
        for c in 0..ncell {
            self.start[c + 1] += self.start[c];
        }
        let kept = n - dropped;
        self.perm.resize(kept, 0);
        {
            // `start` doubles as the running insertion cursor, then is restored.
            let mut cursor = std::mem::take(&mut self.tmp_u32);
            cursor.clear();
            cursor.extend_from_slice(&self.start[..ncell]);
            for (i, &c) in self.cell_of.iter().enumerate() {
                if c != OUT {
                    let slot = &mut cursor[c as usize];
                    self.perm[*slot as usize] = i as u32;
                    *slot += 1;
                }
            }
            self.tmp_u32 = cursor;
        }
        permute(&mut p.pos, &self.perm, &mut self.tmp_f64x3);
        permute(&mut p.vel, &self.perm, &mut self.tmp_f32x3);
        permute(&mut p.rho, &self.perm, &mut self.tmp_f32);
        permute(&mut p.kind, &self.perm, &mut self.tmp_kind);
        permute(&mut p.id, &self.perm, &mut self.tmp_u32);
        self.fluid_before.clear();
        self.fluid_before.push(0);
        let mut nf = 0u32;
        for k in &p.kind {
            nf += (*k == crate::particles::Kind::Fluid) as u32;
            self.fluid_before.push(nf);
        }
        // cell_of in sorted order, from the cell ranges.
        self.cell_of.truncate(kept);
        for c in 0..ncell {
            let (a, b) = (self.start[c] as usize, self.start[c + 1] as usize);
            self.cell_of[a..b].iter_mut().for_each(|v| *v = c as u32);
        }
        dropped
    }

    /// The neighbour ranges of cell `c` as a small array, so hot loops can keep their
    /// accumulators in registers instead of a closure's captures, and particles of one cell
    /// can share one list.
    #[inline]
    pub fn fill_ranges(&self, c: [i32; 3], r: &mut Ranges) {
        r.n = 0;
        self.for_each_range(c, |range, s| {
            if range.end > range.start {
                r.items[r.n] = (range.start as u32, range.end as u32, s);
                r.n += 1;
            }
        });
    }

    /// The ranges of [`Grid::for_each_range_near`] that hold a fluid particle, as a small array
    /// (a ghost node's or a buffer point's sources: rows of walls or buffers only hold none).
    #[inline]
    pub fn fill_fluid_ranges_near(&self, x: [f64; 3], reach2: f64, r: &mut Ranges) {
        r.n = 0;
        self.for_each_range_near(x, reach2, |range, s| {
            if self.has_fluid(range.start, range.end) {
                r.items[r.n] = (range.start as u32, range.end as u32, s);
                r.n += 1;
            }
        });
    }

    /// True when every particle of the index range [start, end) is fluid.
    #[inline]
    pub fn all_fluid(&self, start: usize, end: usize) -> bool {
        (self.fluid_before[end] - self.fluid_before[start]) as usize == end - start
    }

    /// True when the index range [start, end) holds a fluid particle.
    #[inline]
    pub fn has_fluid(&self, start: usize, end: usize) -> bool {
        self.fluid_before[end] > self.fluid_before[start]
    }

    /// Calls `f(range, shift)` for each contiguous run of candidate neighbours of cell `c`:
    /// a neighbour b in `range` is seen at `x_b + shift` (shift is non-zero across a periodic
    /// side).
    #[inline]
    pub fn for_each_range(&self, c: [i32; 3], f: impl FnMut(Range<usize>, [f64; 3])) {
        self.visit(c, None, f)
    }

    /// The candidates of the point `x` within `reach` (squared: `reach2`, at most the
    /// kernel support's): `for_each_range` of its cell without the rows and row ends whose
    /// cells lie wholly farther than `reach` from `x`, the rest in the same order. A ghost
    /// node or a gauge has no cell-mates to share one list with, so its search is trimmed to
    /// the point: in 3-D about two fifths of the candidates drop out.
    #[inline]
    pub fn for_each_range_near(
        &self,
        x: [f64; 3],
        reach2: f64,
        f: impl FnMut(Range<usize>, [f64; 3]),
    ) {
        self.visit(self.cell_of_point(x), Some((x, reach2)), f)
    }

    /// The squared distance along axis k from `x` to the slab of cell i (i unwrapped, so a
    /// periodic image is measured where it is seen).
    #[inline(always)]
    fn gap2(&self, k: usize, i: i32, x: f64) -> f64 {
        let lo = self.origin[k] + i as f64 * self.cell[k];
        let d = (lo - x).max(x - (lo + self.cell[k])).max(0.0);
        d * d
    }

    #[inline(always)]
    fn visit(
        &self,
        c: [i32; 3],
        near: Option<([f64; 3], f64)>,
        mut f: impl FnMut(Range<usize>, [f64; 3]),
    ) {
        let [nx, ny, nz] = self.n;
        let (z0, z1) = ((c[2] - REACH).max(0), (c[2] + REACH).min(nz - 1));
        let (dy0, dy1) = if ny == 1 { (0, 0) } else { (-REACH, REACH) };
        // A cell is left out only when it is farther than the reach by a margin far above
        // the round-off of binning, so no candidate within reach is lost (one at the reach
        // itself has W = F = 0 and adds nothing).
        let near = near.map(|(x, reach2)| (x, reach2 * (1.0 + 1e-9)));
        for z in z0..=z1 {
            for dy in dy0..=dy1 {
                let (mut x0, mut x1) = (c[0] - REACH, c[0] + REACH);
                if let Some((x, limit)) = near {
                    let gy = if ny == 1 {
                        0.0
                    } else {
                        self.gap2(1, c[1] + dy, x[1])
                    };
                    let row = self.gap2(2, z, x[2]) + gy;
                    while x0 <= x1 && row + self.gap2(0, x0, x[0]) >= limit {
                        x0 += 1;
                    }
                    while x1 >= x0 && row + self.gap2(0, x1, x[0]) >= limit {
                        x1 -= 1;
                    }
                    if x0 > x1 {
                        continue;
                    }
                }
                let mut y = c[1] + dy;
                let mut shift = [0.0f64; 3];
                // A periodic axis narrower than the search window (fewer than 2·REACH + 1
                // cells, at least 4h long) visits a cell twice, each time with its own shift;
                // at most one of the two images lies within the support 2h, so the distance
                // test keeps exactly the true pairs.
                if y < 0 || y >= ny {
                    if !self.periodic[1] {
                        continue;
                    }
                    if y < 0 {
                        y += ny;
                        shift[1] = -self.extent[1];
                    } else {
                        y -= ny;
                        shift[1] = self.extent[1];
                    }
                }
                let row = |x0: i32, x1: i32| {
                    let a = self.start[self.index([x0, y, z])] as usize;
                    let b = self.start[self.index([x1, y, z]) + 1] as usize;
                    a..b
                };
                // Cells x0..=x1 unwrapped; a trimmed row may lie wholly on one side.
                if self.periodic[0] {
                    // The row wraps: up to two contiguous pieces, the wrapped one shifted.
                    let mut left = shift;
                    left[0] = -self.extent[0];
                    let mut right = shift;
                    right[0] = self.extent[0];
                    if x0 < 0 {
                        f(row(x0 + nx, x1.min(-1) + nx), left);
                    }
                    if x1 >= nx {
                        f(row(x0.max(nx) - nx, x1 - nx), right);
                    }
                }
                let (a, b) = (x0.max(0), x1.min(nx - 1));
                if a <= b {
                    f(row(a, b), shift);
                }
            }
        }
    }
}

/// Neighbour index ranges [start, end) with their periodic shift.
pub struct Ranges {
    pub n: usize,
    pub items: [(u32, u32, [f64; 3]); MAX_RANGES],
}

impl Default for Ranges {
    fn default() -> Self {
        Ranges {
            n: 0,
            items: [(0, 0, [0.0; 3]); MAX_RANGES],
        }
    }
}

impl Ranges {
    pub fn as_slice(&self) -> &[(u32, u32, [f64; 3])] {
        &self.items[..self.n]
    }
}

fn permute<T: Copy + Send + Sync>(v: &mut Vec<T>, perm: &[u32], tmp: &mut Vec<T>) {
    tmp.clear();
    tmp.reserve(perm.len());
    // SAFETY-free parallel gather: collect into the spare capacity via par_extend.
    tmp.par_extend(perm.par_iter().with_min_len(4096).map(|&i| v[i as usize]));
    std::mem::swap(v, tmp);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eos::Eos;
    use crate::kernel::Wendland;
    use crate::model::*;
    use crate::particles::Kind;

    fn model(dim: Dim, periodic: [bool; 2]) -> Model {
        let h = 0.05;
        Model {
            dim,
            dp: 0.02,
            h,
            kernel: Wendland::new(h, dim.n()),
            eos: Eos::Linear {
                rho0: 1000.0,
                c0: 10.0,
            },
            mass: 1.0,
            gravity: [0.0, 0.0, -9.81],
            alpha: 0.0,
            nu: 0.0,
            diffusion: Diffusion::None,
            walls: WallTreatment::Dbc,
            cfl: 0.2,
            domain: Aabb {
                min: [0.0; 3],
                max: [1.0, 0.7, 0.5],
            },
            periodic,
            guard: GuardLimits {
                rho_min: 0.0,
                rho_max: 1e9,
                dt_min: 0.0,
            },
            damping: vec![],
            ghost: vec![],
            wall_law: None,
        }
    }

    /// The cell-range search finds exactly the pairs a brute-force search finds, with and
    /// without periodic sides, including periodic axes only 4.4h and 4.2h long, narrower than
    /// the five-cell search window (reference: the O(N²) definition).
    #[test]
    fn matches_brute_force() {
        let wide = [1.0, 0.7, 0.5];
        let narrow = [0.21, 0.22, 0.5];
        for (periodic, max) in [
            ([false, false], wide),
            ([true, true], wide),
            ([false, true], wide),
            ([true, true], narrow),
            ([false, true], narrow),
        ] {
            let mut m = model(Dim::Three, periodic);
            m.domain.max = max;
            let mut p = Particles::default();
            let mut seed = 12345u64;
            let mut rnd = || {
                seed = seed
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                (seed >> 11) as f64 / (1u64 << 53) as f64
            };
            for i in 0..600 {
                let x = [rnd() * max[0], rnd() * max[1], rnd() * max[2]];
                p.push(x, [0.0; 3], 1000.0, Kind::Fluid, i);
            }
            p.push(
                [0.5 * max[0], 0.1, 2.0],
                [0.0; 3],
                1000.0,
                Kind::Fluid,
                9999,
            );
            let mut g = Grid::new(&m);
            assert_eq!(g.sort(&mut p), 1);
            let r2max = 4.0 * m.h * m.h;
            let ext = g.extent;
            for a in 0..p.len() {
                let mut found = vec![];
                g.for_each_range(g.coords(g.cell_of[a]), |r, s| {
                    for b in r {
                        let d: f64 = (0..3)
                            .map(|k| (p.pos[a][k] - p.pos[b][k] - s[k]).powi(2))
                            .sum();
                        if d < r2max {
                            found.push(p.id[b]);
                        }
                    }
                });
                found.sort();
                let mut brute = vec![];
                for b in 0..p.len() {
                    let mut d2 = 0.0;
                    for k in 0..3 {
                        let mut d = p.pos[a][k] - p.pos[b][k];
                        if k < 2 && periodic[k] {
                            d -= ext[k] * (d / ext[k]).round();
                        }
                        d2 += d * d;
                    }
                    if d2 < r2max {
                        brute.push(p.id[b]);
                    }
                }
                brute.sort();
                assert_eq!(found, brute, "particle {a}, periodic {periodic:?}");
            }
        }
    }

    /// The search trimmed to a point keeps every candidate within the support that the cell's
    /// search finds, in the same order, for points inside the domain, on cell faces and
    /// outside it, across wide and narrow periodic axes, in 2-D and 3-D; and it visits fewer.
    #[test]
    fn the_search_near_a_point_keeps_every_neighbour_in_order() {
        let mut seed = 777u64;
        let mut rnd = move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for (dim, periodic, max) in [
            (Dim::Three, [false, false], [1.0, 0.7, 0.5]),
            (Dim::Three, [true, true], [1.0, 0.7, 0.5]),
            (Dim::Three, [true, true], [0.21, 0.22, 0.5]),
            (Dim::Two, [true, false], [1.0, 0.0, 0.5]),
            (Dim::Two, [false, false], [0.23, 0.0, 0.5]),
        ] {
            let mut m = model(dim, periodic);
            m.domain.max = max;
            let mut p = Particles::default();
            for i in 0..800 {
                let x = [rnd() * max[0], rnd() * max[1], rnd() * max[2]];
                p.push(x, [0.0; 3], 1000.0, Kind::Fluid, i);
            }
            let mut g = Grid::new(&m);
            g.sort(&mut p);
            let r2max = 4.0 * m.h * m.h;
            let (mut all, mut trimmed) = (0usize, 0usize);
            for q in 0..400 {
                // Some points off the domain and some on cell faces.
                let mut x = [0.0; 3];
                for k in 0..3 {
                    x[k] = (rnd() * 1.2 - 0.1) * max[k];
                    if q % 5 == 0 {
                        x[k] = g.origin[k] + (x[k] * g.inv_cell[k]).round() * g.cell[k];
                    }
                }
                let within = |cands: &mut Vec<(usize, [u64; 2])>, r: Range<usize>, s: [f64; 3]| {
                    for b in r {
                        let d: f64 = (0..3).map(|k| (p.pos[b][k] + s[k] - x[k]).powi(2)).sum();
                        if d < r2max {
                            cands.push((b, [s[0].to_bits(), s[1].to_bits()]));
                        }
                    }
                };
                let (mut full, mut near) = (vec![], vec![]);
                g.for_each_range(g.cell_of_point(x), |r, s| {
                    all += r.len();
                    within(&mut full, r, s)
                });
                g.for_each_range_near(x, r2max, |r, s| {
                    trimmed += r.len();
                    within(&mut near, r, s)
                });
                assert_eq!(near, full, "point {x:?}, {dim:?}, periodic {periodic:?}");
            }
            println!("{dim:?}, periodic {periodic:?}: {trimmed} of {all} candidates visited");
            assert!(trimmed < all, "{trimmed} of {all} candidates");
        }
    }
}
