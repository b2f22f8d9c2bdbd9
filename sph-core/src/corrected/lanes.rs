//! The corrected interpolation's moment sums at a node (an mDBC ghost, a buffer point's
//! mirror), eight candidates at a time (sixteen on the AVX-512 build, the same bits) from the
//! [`Columns`], as the pair loop reads them ([`crate::lanes`]): the node's search trimmed to its point and to rows that hold fluid, every
//! lane of a group evaluated, those beyond 2h or past a range's end masked to add zero, and
//! walls, bodies and buffers adding zero through their source volume of 0.
//!
//! The lanes sum in f32 and the eight lanes are added in f64. The densities enter as ρ − ρ0,
//! so the f32 sums resolve the density's variation (a few percent of ρ0) and not ρ0 itself:
//! against the f64 reference ([`super::DensityMoments::gather`]) a wall's density differs by
//! f32 round-off of that variation (scenarios/tests/corrected_lanes.rs bounds it). The system
//! is then solved in f64 as before. In 3-D the lanes replaced an f64 loop that was half of
//! the paper flume's time.

use super::DensityMoments;
use crate::columns::Columns;
use crate::grid::{Grid, Ranges};
use crate::isa::Isa;
use crate::lanes::{for_each_group, kernel_qt, Group};
use crate::model::Model;
use crate::v8::{Lane, Lane8, V8};

/// What the lanes need of the model.
#[derive(Clone, Copy, Debug)]
pub(crate) struct NodeConsts {
    dim3: bool,
    alpha: f32,
    grad: f32,
    inv_h: f32,
    support2: f32,
    /// The support in f64, for the trimmed search.
    support2_f64: f64,
    rho0: f64,
    origin: [f64; 3],
    isa: Isa,
}

impl NodeConsts {
    /// The constants of `model`, the sums on build `isa`.
    pub(crate) fn new(model: &Model, isa: Isa) -> Self {
        let k = &model.kernel;
        Self {
            dim3: model.dim.n() == 3,
            alpha: k.alpha as f32,
            grad: k.grad_factor as f32,
            inv_h: (1.0 / k.h) as f32,
            support2: k.support2 as f32,
            support2_f64: k.support2,
            rho0: model.rho0(),
            origin: model.domain.min,
            isa,
        }
    }
}

/// A node's moments and, where asked, Σ V W v over the same fluid (mDBC's mean velocity).
pub(crate) struct NodeSums {
    pub moments: DensityMoments,
    pub vel: [f64; 3],
}

/// The sums at `xg` over the fluid of `cols` (filled with [`Columns::fill_motion`] and
/// [`Columns::fill_sources`] for the order of `grid`), `ranges` scratch.
pub(crate) fn node_sums(
    c: &NodeConsts,
    grid: &Grid,
    cols: &Columns,
    ranges: &mut Ranges,
    xg: [f64; 3],
    velocity: bool,
) -> NodeSums {
    grid.fill_fluid_ranges_near(xg, c.support2_f64, ranges);
    if ranges.n == 0 {
        // No fluid in reach (a dry wall): the moments are zero, and the density is the
        // caller's to choose.
        return NodeSums {
            moments: DensityMoments::from_sums(c.dim3, [[0.0; 4]; 4], [0.0; 4], c.rho0),
            vel: [0.0; 3],
        };
    }
    let args = (c, cols, &*ranges, xg);
    match (c.dim3, velocity) {
        (true, true) => build::<true, true>(args),
        (true, false) => build::<true, false>(args),
        (false, true) => build::<false, true>(args),
        (false, false) => build::<false, false>(args),
    }
}

type Args<'a> = (&'a NodeConsts, &'a Columns, &'a Ranges, [f64; 3]);

#[inline(always)]
fn build<const D3: bool, const VEL: bool>(args: Args) -> NodeSums {
    match args.0.isa {
        // SAFETY: `isa` comes from `Isa`, which asked the CPU.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx512 => unsafe { sums_avx512::<D3, VEL>(args) },
        #[cfg(target_arch = "x86_64")]
        Isa::Avx2 => unsafe { sums_avx2::<D3, VEL>(args) },
        _ => sums_any::<D3, VEL>(args),
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
#[inline(never)]
unsafe fn sums_avx512<const D3: bool, const VEL: bool>(args: Args) -> NodeSums {
    sums::<crate::v16::A16, D3, VEL>(args)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline(never)]
unsafe fn sums_avx2<const D3: bool, const VEL: bool>(args: Args) -> NodeSums {
    sums::<crate::v8::avx::A8, D3, VEL>(args)
}

#[inline(never)]
fn sums_any<const D3: bool, const VEL: bool>(args: Args) -> NodeSums {
    sums::<V8, D3, VEL>(args)
}

/// Per-lane running sums, with r = x_node − x_j as the lanes have it (the odd moments change
/// sign when they are handed over).
struct Acc<T> {
    /// Σ V W.
    w: T,
    /// Σ V W r.
    wr: [T; 3],
    /// Σ V F r (= Σ V ∇W).
    fr: [T; 3],
    /// Σ V F r_c r_k, c ≤ k: xx, xy, xz, yy, yz, zz.
    frr: [T; 6],
    /// Σ V (ρ − ρ0) W and Σ V (ρ − ρ0) F r.
    dw: T,
    dfr: [T; 3],
    /// Σ V W v.
    wv: [T; 3],
}

#[inline(always)]
fn sums<T: Lane, const D3: bool, const VEL: bool>((c, cols, ranges, xg): Args) -> NodeSums {
    let s = T::splat;
    let z = s(0.0);
    let z8 = T::Sum::splat(0.0);
    let mut acc: Acc<T::Sum> = Acc {
        w: z8,
        wr: [z8; 3],
        fr: [z8; 3],
        frr: [z8; 6],
        dw: z8,
        dfr: [z8; 3],
        wv: [z8; 3],
    };
    let xa = [0, 1, 2].map(|k| (xg[k] - c.origin[k]) as f32);
    for_each_group(c.support2, cols, xa, ranges, |g: Group<T>| {
        let load = |v: &[f32]| T::load(v, g.j);
        let (q, t) = kernel_qt(c.inv_h, g.r2);
        let t2 = t * t;
        let w = T::select(g.hit, s(c.alpha) * t2 * t2 * (s(2.0) * q + s(1.0)), z);
        let f = T::select(g.hit, s(c.grad) * t2 * t, z);
        let vol = load(&cols.src_vol);
        let vd = load(&cols.src_vol_drho);
        let (vw, vf) = (vol * w, vol * f);
        let (dw, df) = (vd * w, vd * f);
        let r = [g.rx, g.ry, g.rz];
        acc.w = vw.add_to(acc.w);
        acc.dw = dw.add_to(acc.dw);
        for k in [0, 1, 2] {
            if k == 1 && !D3 {
                continue;
            }
            acc.wr[k] = (vw * r[k]).add_to(acc.wr[k]);
            let vfr = vf * r[k];
            acc.fr[k] = vfr.add_to(acc.fr[k]);
            acc.dfr[k] = (df * r[k]).add_to(acc.dfr[k]);
            for l in k..3 {
                if l == 1 && !D3 {
                    continue;
                }
                let i = PAIR[k][l];
                acc.frr[i] = (vfr * r[l]).add_to(acc.frr[i]);
            }
        }
        if VEL {
            acc.wv[0] = (vw * load(&cols.vx)).add_to(acc.wv[0]);
            acc.wv[1] = (vw * load(&cols.vy)).add_to(acc.wv[1]);
            acc.wv[2] = (vw * load(&cols.vz)).add_to(acc.wv[2]);
        }
    });
    hand_over::<T::Sum, D3>(c, &acc)
}

/// The index in `frr` of component pair (c, k), c ≤ k.
const PAIR: [[usize; 3]; 3] = [[0, 1, 2], [1, 3, 4], [2, 4, 5]];

/// The lanes added in f64 into the moment system of [`DensityMoments`] (r = x_j − x_node).
/// Inlined into each build, so that its lane stores are that build's instructions (out of
/// line, the AVX2 store was a call of its own: 1.3% of the paper flume's samples).
#[inline(always)]
fn hand_over<T: Lane8, const D3: bool>(c: &NodeConsts, acc: &Acc<T>) -> NodeSums {
    let total = |v: T| v.to_array().iter().map(|&x| x as f64).sum::<f64>();
    let comps: &[usize] = if D3 { &[0, 1, 2] } else { &[0, 2] };
    let mut a = [[0.0; 4]; 4];
    let mut b = [0.0; 4];
    a[0][0] = total(acc.w);
    b[0] = total(acc.dw);
    for (ci, &k) in comps.iter().enumerate() {
        a[0][ci + 1] = -total(acc.wr[k]);
        a[ci + 1][0] = -total(acc.fr[k]);
        b[ci + 1] = -total(acc.dfr[k]);
        for (cl, &l) in comps.iter().enumerate() {
            a[ci + 1][cl + 1] = total(acc.frr[PAIR[k][l]]);
        }
    }
    NodeSums {
        moments: DensityMoments::from_sums(D3, a, b, c.rho0),
        vel: acc.wv.map(total),
    }
}
