//! The fluid particles' pair sums eight (or sixteen) candidates at a time, the hot loop of
//! every run.
//!
//! A cell range of candidates is a run of consecutive particles in the grid's order, and the
//! neighbour data are held field by field ([`Columns`]), so eight candidates are read with one
//! vector load per field. Their offsets and distances are computed lane by lane; a group with no
//! candidate within 2h is passed over, and in the others the pair terms of every lane are
//! evaluated with the lanes beyond 2h (or past the range's end) masked to add exactly zero. Lane
//! l sums the candidates l, l + 8, … of each range, and the lanes are added in a fixed order at
//! the end. There is no filter and no copy into a block: a quarter of the candidates of a
//! particle's 5 × 5 × 5 cells lie within 2h in 3-D, half in 2-D, and loading and evaluating a
//! lane cost less than picking the neighbours out did (3.6× in 3-D, measured).
//!
//! The lanes are [`crate::v8`]'s and [`crate::v16`]'s, in the build chosen at run time
//! ([`Isa`]): sixteen lanes in AVX-512 registers where the CPU has AVX-512, eight in AVX
//! registers where it has AVX2, an eight-element loop per operation on any other CPU (the
//! compiler vectorises what it can; written as plain loops throughout, the AVX2 build came out
//! scalar or in 4-wide pieces). Nothing is fused or reassociated, and sixteen lanes are added
//! into the same eight sums, low half then high half, so every build gives the same bits
//! (scenarios/tests/pair_lanes.rs checks it), and any thread count does too; against the
//! one-pair-at-a-time loop ([`crate::interact::interact_reference`]) the sums differ by their
//! order only, f32 round-off.

use crate::columns::Columns;
use crate::grid::Ranges;
use crate::interact::{Deriv, PairConsts};

use crate::isa::Isa;
use crate::v8::{Lane, Lane8, V8};

/// The instruction set the lane loops run on, for the bench's report.
pub fn isa() -> &'static str {
    Isa::detect().name()
}

/// A fluid particle's pair sums (see [`crate::interact::interact`]) on build `isa`.
#[inline(always)]
pub fn fluid_sum(
    isa: Isa,
    c: &PairConsts,
    rho0: f32,
    cols: &Columns,
    ranges: &Ranges,
    a: usize,
) -> Deriv {
    let args = (c, rho0, cols, ranges, a);
    match (c.diff != 0.0, c.fourtakas, c.four_nu != 0.0) {
        (false, _, false) => build::<false, false, false>(isa, args),
        (false, _, true) => build::<false, false, true>(isa, args),
        (true, false, false) => build::<true, false, false>(isa, args),
        (true, false, true) => build::<true, false, true>(isa, args),
        (true, true, false) => build::<true, true, false>(isa, args),
        (true, true, true) => build::<true, true, true>(isa, args),
    }
}

type Args<'a> = (&'a PairConsts, f32, &'a Columns, &'a Ranges, usize);

/// [`sum`] on build `isa`, with or without no-slip wall velocities.
#[inline(always)]
fn build<const DIFFUSE: bool, const FOURTAKAS: bool, const LAMINAR: bool>(
    isa: Isa,
    args: Args,
) -> Deriv {
    let wall = args.2.has_wall_velocity();
    macro_rules! run {
        ($f:ident) => {
            if wall {
                $f::<DIFFUSE, FOURTAKAS, LAMINAR, true>(args)
            } else {
                $f::<DIFFUSE, FOURTAKAS, LAMINAR, false>(args)
            }
        };
    }
    match isa {
        // SAFETY: `isa` comes from `Isa`, which asked the CPU.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx512 => unsafe { run!(sum_avx512) },
        #[cfg(target_arch = "x86_64")]
        Isa::Avx2 => unsafe { run!(sum_avx2) },
        _ => run!(sum_any),
    }
}

/// [`sum`] built for AVX-512 (16 lanes in one register).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
#[inline(never)]
unsafe fn sum_avx512<
    const DIFFUSE: bool,
    const FOURTAKAS: bool,
    const LAMINAR: bool,
    const WALL: bool,
>(
    args: Args,
) -> Deriv {
    sum::<crate::v16::A16, DIFFUSE, FOURTAKAS, LAMINAR, WALL>(args)
}

/// [`sum`] built for AVX2 (8 lanes in one register).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline(never)]
unsafe fn sum_avx2<
    const DIFFUSE: bool,
    const FOURTAKAS: bool,
    const LAMINAR: bool,
    const WALL: bool,
>(
    args: Args,
) -> Deriv {
    sum::<crate::v8::avx::A8, DIFFUSE, FOURTAKAS, LAMINAR, WALL>(args)
}

/// [`sum`] for the baseline instruction set.
#[inline(never)]
fn sum_any<const DIFFUSE: bool, const FOURTAKAS: bool, const LAMINAR: bool, const WALL: bool>(
    args: Args,
) -> Deriv {
    sum::<V8, DIFFUSE, FOURTAKAS, LAMINAR, WALL>(args)
}

/// Per-lane running sums.
struct Acc<T> {
    ax: T,
    ay: T,
    az: T,
    drho_v: T,
    drho_d: T,
    visc: T,
    /// Pairs counted in f32 (exact below 2^24 per lane).
    pairs: T,
}

/// What particle a brings to each of its pairs.
struct Own {
    v: [f32; 3],
    rho: f32,
    p_r: f32,
    inv_rho: f32,
}

/// The pair sums of particle a for the scene's terms (density diffusion or none, Fourtakas's
/// hydrostatic correction, the laminar term, no-slip wall velocities: constants, so that no lane
/// loop holds a branch).
#[inline(always)]
fn sum<
    T: Lane,
    const DIFFUSE: bool,
    const FOURTAKAS: bool,
    const LAMINAR: bool,
    const WALL: bool,
>(
    (c, rho0, cols, ranges, a): Args,
) -> Deriv {
    let own = Own {
        v: cols.vel(a),
        rho: cols.rho[a],
        p_r: cols.p_r[a],
        inv_rho: cols.inv_rho[a],
    };
    let z = T::Sum::splat(0.0);
    let mut acc = Acc {
        ax: z,
        ay: z,
        az: z,
        drho_v: z,
        drho_d: z,
        visc: z,
        pairs: z,
    };
    for_each_group(c.support2, cols, cols.pos(a), ranges, |g: Group<T>| {
        pair_terms::<T, DIFFUSE, FOURTAKAS, LAMINAR, WALL>(c, rho0, &own, cols, g, &mut acc)
    });
    let g = c.gravity;
    Deriv {
        ace: [
            acc.ax.sum() + g[0],
            acc.ay.sum() + g[1],
            acc.az.sum() + g[2],
        ],
        drho: own.rho * acc.drho_v.sum() + c.diff * acc.drho_d.sum(),
        visc: acc.visc.max_lane(),
        pairs: acc.pairs.to_array().iter().map(|&n| n as u32).sum(),
        exchange: 0.0,
    }
}

/// [`Lane::WIDTH`] consecutive candidates of one range: their first index, offsets
/// r = x_a − x_b (the range's periodic shift applied), r², and the mask of those before the
/// range's end and closer than 2h.
pub(crate) struct Group<T: Lane> {
    pub j: usize,
    pub rx: T,
    pub ry: T,
    pub rz: T,
    pub r2: T,
    pub hit: T::Mask,
}

/// Calls `f` for each group of [`Lane::WIDTH`] candidates of `ranges` that holds one within the support
/// (squared: `support2`) of `xa`, a position relative to the domain's origin (a group with none
/// is passed over), in index order.
#[inline(always)]
pub(crate) fn for_each_group<T: Lane>(
    support2: f32,
    cols: &Columns,
    xa: [f32; 3],
    ranges: &Ranges,
    mut f: impl FnMut(Group<T>),
) {
    let s = T::splat;
    for &(start, end, shift) in ranges.as_slice() {
        let o = [0, 1, 2].map(|k| xa[k] - shift[k] as f32);
        let end = end as usize;
        let mut j = start as usize;
        while j < end {
            let rx = s(o[0]) - T::load(&cols.x, j);
            let ry = s(o[1]) - T::load(&cols.y, j);
            let rz = s(o[2]) - T::load(&cols.z, j);
            let r2 = rx * rx + ry * ry + rz * rz;
            let left = s((end - j).min(T::WIDTH) as f32);
            let hit = r2.lt(s(support2)) & T::iota().lt(left);
            if T::any(hit) {
                f(Group {
                    j,
                    rx,
                    ry,
                    rz,
                    r2,
                    hit,
                });
            }
            j += T::WIDTH;
        }
    }
}

/// The quintic Wendland's q = r/h and t = 1 − q/2 at r², lane by lane: W = α t⁴ (2q + 1)
/// and F = −5α/h² t³ (∇W = F r) are made of them.
#[inline(always)]
pub(crate) fn kernel_qt<T: Lane>(inv_h: f32, r2: T) -> (T, T) {
    let s = T::splat;
    let q = r2.sqrt() * s(inv_h);
    (q, s(1.0) - s(0.5) * q)
}

/// The quintic Wendland's F (∇W = F r) at r², 0 where the mask is clear.
#[inline(always)]
fn kernel_f<T: Lane>(c: &PairConsts, r2: T, hit: T::Mask) -> T {
    let s = T::splat;
    let (_, t) = kernel_qt(c.inv_h, r2);
    T::select(hit, s(c.grad) * t * t * t, s(0.0))
}

/// The pair terms of one group of candidates into the lanes.
#[inline(always)]
fn pair_terms<
    T: Lane,
    const DIFFUSE: bool,
    const FOURTAKAS: bool,
    const LAMINAR: bool,
    const WALL: bool,
>(
    c: &PairConsts,
    rho0: f32,
    a: &Own,
    cols: &Columns,
    Group {
        j,
        rx,
        ry,
        rz,
        r2,
        hit,
    }: Group<T>,
    acc: &mut Acc<T::Sum>,
) {
    let s = T::splat;
    let load = |v: &[f32]| T::load(v, j);
    let zero = s(0.0);
    // The particle itself (r = 0) adds nothing to any sum; it is not a pair.
    acc.pairs = T::select(hit & r2.gt(zero), s(1.0), zero).add_to(acc.pairs);
    let (vxb, vyb, vzb) = (load(&cols.vx), load(&cols.vy), load(&cols.vz));
    // A masked lane's F is 0, and so is every term below that it multiplies.
    let f = kernel_f(c, r2, hit);
    let (vx, vy, vz) = (s(a.v[0]) - vxb, s(a.v[1]) - vyb, s(a.v[2]) - vzb);
    let vr = vx * rx + vy * ry + vz * rz;
    let volb = load(&cols.vol);
    // Continuity: ρ_a Σ V_b v_ab·∇W, with ∇W = F r.
    acc.drho_v = (volb * vr * f).add_to(acc.drho_v);
    let inv_r2e = s(1.0) / (r2 + s(c.eta2));
    let rhob = load(&cols.rho);
    if DIFFUSE {
        let mut drho = rhob - s(a.rho);
        if FOURTAKAS {
            drho = drho - hydrostatic(c, rho0, rz);
        }
        let d = volb * drho * f * r2 * inv_r2e;
        let fluid = load(&cols.fluid).gt(zero);
        acc.drho_d = T::select(fluid, d, zero).add_to(acc.drho_d);
    }
    // Momentum: pressure plus Monaghan's artificial viscosity on approach, with the velocity
    // the viscous term sees.
    let (ux, uy, uz) = if WALL {
        let (wx, wy, wz) = (load(&cols.wx), load(&cols.wy), load(&cols.wz));
        (s(a.v[0]) - wx, s(a.v[1]) - wy, s(a.v[2]) - wz)
    } else {
        (vx, vy, vz)
    };
    let ur = ux * rx + uy * ry + uz * rz;
    let mu = T::select(hit, s(c.h) * ur * inv_r2e, zero);
    let pi_v = s(-c.visc_alpha_c) * mu * s(2.0) / (s(a.rho) + rhob);
    let pi = T::select(ur.lt(zero), pi_v, zero);
    acc.visc = mu.abs().max_into(acc.visc);
    // (P_a + P_b)/(ρ_a ρ_b), the DualSPHysics form of PHYSICS.md.
    let prs = s(a.p_r) * load(&cols.inv_rho) + load(&cols.p_r) * s(a.inv_rho);
    let scal = s(-c.mass) * (prs + pi) * f;
    acc.ax = (scal * rx).add_to(acc.ax);
    acc.ay = (scal * ry).add_to(acc.ay);
    acc.az = (scal * rz).add_to(acc.az);
    if LAMINAR {
        // Lo and Shao (2002) laminar term.
        let lam = s(c.mass * c.four_nu) * f * r2 * inv_r2e / (s(a.rho) + rhob);
        acc.ax = (lam * ux).add_to(acc.ax);
        acc.ay = (lam * uy).add_to(acc.ay);
        acc.az = (lam * uz).add_to(acc.az);
    }
}

/// A DBC wall particle's density rate by continuity over its fluid neighbours (see
/// [`crate::interact::interact`]), a group of candidates at a time as [`fluid_sum`], on build
/// `isa`.
#[inline(always)]
pub fn dbc_wall_sum(isa: Isa, c: &PairConsts, cols: &Columns, ranges: &Ranges, a: usize) -> Deriv {
    match isa {
        // SAFETY: `isa` comes from `Isa`, which asked the CPU.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx512 => unsafe { dbc_wall_avx512(c, cols, ranges, a) },
        #[cfg(target_arch = "x86_64")]
        Isa::Avx2 => unsafe { dbc_wall_avx2(c, cols, ranges, a) },
        _ => dbc_wall_any(c, cols, ranges, a),
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
#[inline(never)]
unsafe fn dbc_wall_avx512(c: &PairConsts, cols: &Columns, ranges: &Ranges, a: usize) -> Deriv {
    dbc_wall::<crate::v16::A16>(c, cols, ranges, a)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline(never)]
unsafe fn dbc_wall_avx2(c: &PairConsts, cols: &Columns, ranges: &Ranges, a: usize) -> Deriv {
    dbc_wall::<crate::v8::avx::A8>(c, cols, ranges, a)
}

#[inline(never)]
fn dbc_wall_any(c: &PairConsts, cols: &Columns, ranges: &Ranges, a: usize) -> Deriv {
    dbc_wall::<V8>(c, cols, ranges, a)
}

#[inline(always)]
fn dbc_wall<T: Lane>(c: &PairConsts, cols: &Columns, ranges: &Ranges, a: usize) -> Deriv {
    let s = T::splat;
    let va = cols.vel(a);
    let zero = s(0.0);
    let z8 = T::Sum::splat(0.0);
    let (mut drho, mut visc, mut pairs) = (z8, z8, z8);
    for_each_group(c.support2, cols, cols.pos(a), ranges, |g: Group<T>| {
        let load = |v: &[f32]| T::load(v, g.j);
        // Fluid neighbours only, and not one at the wall particle's own place.
        let hit = g.hit & s(1e-18).lt(g.r2) & load(&cols.fluid).gt(zero);
        if !T::any(hit) {
            return;
        }
        pairs = T::select(hit, s(1.0), zero).add_to(pairs);
        let f = kernel_f(c, g.r2, hit);
        let vr = (s(va[0]) - load(&cols.vx)) * g.rx
            + (s(va[1]) - load(&cols.vy)) * g.ry
            + (s(va[2]) - load(&cols.vz)) * g.rz;
        drho = (load(&cols.vol) * vr * f).add_to(drho);
        let mu = T::select(hit, s(c.h) * vr / (g.r2 + s(c.eta2)), zero);
        visc = mu.abs().max_into(visc);
    });
    Deriv {
        ace: [0.0; 3],
        drho: cols.rho[a] * drho.sum(),
        visc: visc.max_lane(),
        pairs: pairs.to_array().iter().map(|&n| n as u32).sum(),
        exchange: 0.0,
    }
}

/// Fourtakas's hydrostatic difference ρ^H_b − ρ^H_a for Δz = z_a − z_b, lane by lane (the
/// scalar form: `PairConsts::hydrostatic`).
#[inline(always)]
fn hydrostatic<T: Lane>(c: &PairConsts, rho0: f32, dz: T) -> T {
    let s = T::splat;
    if c.hyd_x == 0.0 {
        s(c.hyd_lin) * dz
    } else {
        let x = s(c.hyd_x) * dz;
        s(rho0) * x * (s(c.hyd_inv_gamma) + x * (s(c.hyd_c2) + x * s(c.hyd_c3)))
    }
}
