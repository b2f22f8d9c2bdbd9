//! The particle interactions: continuity with density diffusion and momentum with artificial
//! and laminar viscosity (PHYSICS.md, "Continuity" and "Momentum"). Each particle gathers over
//! its neighbours (no atomics, no scatter), so the loop is deterministic for any thread count
//! and maps one-to-one onto a GPU kernel.

use crate::columns::{Columns, BODY, FLUID};
use crate::eos::Eos;
use crate::grid::{Grid, Ranges};
use crate::isa::Isa;
use crate::model::{Diffusion, Model, WallTreatment};
use crate::particles::Particles;

use rayon::prelude::*;

/// Time derivatives of one particle.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Deriv {
    pub ace: [f32; 3],
    pub drho: f32,
    /// max_b h |v_ab·r_ab| / (r² + η²), for the viscous time-step limit.
    pub visc: f32,
    /// Pairs closer than 2h that this particle evaluated.
    pub pairs: u32,
    /// Body particles: Σ_b a_ab·(v_a − v_b) over the fluid neighbours b, the power per unit
    /// mass that their pair forces create (> 0) or dissipate (< 0) between the two sides: the
    /// body gains m a_ab·v_a, the fluid m a_ab·(−v_b). 0 for every other particle.
    pub exchange: f32,
}

/// Candidates filtered per pass of the pair loop.
const HITS: usize = 64;

/// Constants of the pair loop in the precision it runs in (the device backend's kernels take
/// the same values).
#[derive(Clone, Copy)]
pub struct PairConsts {
    pub h: f32,
    pub grad: f32,
    pub inv_h: f32,
    pub support2: f32,
    pub eta2: f32,
    pub mass: f32,
    pub visc_alpha_c: f32,
    pub four_nu: f32,
    /// −2 δ h c0, or 0 when diffusion is off.
    pub diff: f32,
    pub fourtakas: bool,
    /// Hydrostatic correction: linear coefficient ρ0 g / c0² (linear EOS) or the series terms
    /// of ρ0[(1 + x)^(1/γ) − 1] with x = ρ0 g Δz / B (Tait).
    pub hyd_lin: f32,
    pub hyd_x: f32,
    pub hyd_inv_gamma: f32,
    pub hyd_c2: f32,
    pub hyd_c3: f32,
    pub gravity: [f32; 3],
    pub dbc: bool,
}

impl PairConsts {
    pub fn new(m: &Model) -> Self {
        let (delta, fourtakas) = match m.diffusion {
            Diffusion::None => (0.0, false),
            Diffusion::MolteniColagrossi { delta } => (delta, false),
            Diffusion::Fourtakas { delta } => (delta, true),
        };
        let rho0 = m.rho0();
        let g = m.g_abs();
        let (hyd_lin, hyd_x, gam) = match m.eos {
            Eos::Linear { c0, .. } => (rho0 * g / (c0 * c0), 0.0, 1.0),
            Eos::Tait { gamma, .. } => (0.0, rho0 * g / m.eos.b(), gamma),
        };
        let ig = 1.0 / gam;
        Self {
            h: m.h as f32,
            grad: m.kernel.grad_factor as f32,
            inv_h: (1.0 / m.h) as f32,
            support2: m.kernel.support2 as f32,
            eta2: m.eta2() as f32,
            mass: m.mass as f32,
            visc_alpha_c: (m.alpha * m.c0()) as f32,
            four_nu: (4.0 * m.nu) as f32,
            diff: (-2.0 * delta * m.h * m.c0()) as f32,
            fourtakas,
            hyd_lin: hyd_lin as f32,
            hyd_x: hyd_x as f32,
            hyd_inv_gamma: ig as f32,
            // Series of (1+x)^(1/γ) − 1 = x/γ + c2 x² + c3 x³; x < 0.05 for any sane scene, so
            // the truncation error is below 1e-6 of the term and a per-pair powf is avoided.
            hyd_c2: (ig * (ig - 1.0) / 2.0) as f32,
            hyd_c3: (ig * (ig - 1.0) * (ig - 2.0) / 6.0) as f32,
            gravity: [
                m.gravity[0] as f32,
                m.gravity[1] as f32,
                m.gravity[2] as f32,
            ],
            dbc: m.walls == WallTreatment::Dbc,
        }
    }

    /// ρ^H_b − ρ^H_a for Δz = z_a − z_b.
    #[inline(always)]
    fn hydrostatic(&self, rho0: f32, dz: f32) -> f32 {
        if self.hyd_x == 0.0 {
            self.hyd_lin * dz
        } else {
            let x = self.hyd_x * dz;
            rho0 * x * (self.hyd_inv_gamma + x * (self.hyd_c2 + x * self.hyd_c3))
        }
    }
}

/// What the device backend's pair kernel reads of a neighbour, packed into one 44-byte record so
/// a neighbour costs one cache line at most: the same fields as the CPU's [`Columns`] (position
/// relative to the domain origin in f32, velocity, density, P/ρ, 1/ρ, volume m/ρ and whether it
/// is fluid), one record per particle. The device backend packs its own; this is its
/// reference.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct Packed {
    pub x: [f32; 3],
    pub rho: f32,
    pub v: [f32; 3],
    pub p_r: f32,
    pub inv_rho: f32,
    pub vol: f32,
    /// The particle's [`Kind`](crate::Kind) as a number (0 fluid; buffers pack as fluid).
    pub kind: u32,
}

/// Fills `out` from the particles and their pressures: the CPU's [`Columns`], record by record.
pub fn pack(model: &Model, p: &Particles, press: &[f32], out: &mut Vec<Packed>) {
    let mut c = Columns::default();
    c.fill(model, p, press, &[]);
    out.clear();
    out.extend((0..c.len()).map(|i| Packed {
        x: c.pos(i),
        rho: c.rho[i],
        v: c.vel(i),
        p_r: c.p_r[i],
        inv_rho: c.inv_rho[i],
        vol: c.vol[i],
        kind: c.kind[i] as u32,
    }));
}

/// Computes the derivatives of every particle into `out` (resized to the particle count)
/// from the neighbour data (with the wall velocity the viscous term sees, no-slip mDBC, where
/// the columns hold one).
///
/// A body particle gets the acceleration its fluid neighbours exert on it (pressure and
/// viscosity, no gravity): m·a summed over a body is the fluid force on it. Each pair term is
/// the negative of the fluid particle's, so the force balances the fluid's momentum change.
pub fn interact(model: &Model, grid: &Grid, cols: &Columns, out: &mut Vec<Deriv>) {
    interact_with(model, grid, cols, out, Loop::Lanes(Isa::detect()));
}

/// [`interact`] with the fluid's pairs one at a time in neighbour order: the reference the
/// lanes ([`crate::lanes`]) are checked against, within f32 round-off.
pub fn interact_reference(model: &Model, grid: &Grid, cols: &Columns, out: &mut Vec<Deriv>) {
    interact_with(model, grid, cols, out, Loop::OneAtATime);
}

/// [`interact`] on build `isa` (one of [`Isa::available`]) whatever the CPU's widest: every
/// build gives the same bits.
pub fn interact_on(model: &Model, grid: &Grid, cols: &Columns, out: &mut Vec<Deriv>, isa: Isa) {
    interact_with(model, grid, cols, out, Loop::Lanes(isa));
}

#[derive(Clone, Copy, PartialEq)]
enum Loop {
    Lanes(Isa),
    OneAtATime,
}

fn interact_with(model: &Model, grid: &Grid, cols: &Columns, out: &mut Vec<Deriv>, how: Loop) {
    let c = PairConsts::new(model);
    let rho0 = model.rho0() as f32;
    out.resize(cols.len(), Deriv::default());
    // Particles of one cell share its neighbour ranges: each job keeps the last cell's list.
    out.par_iter_mut()
        .enumerate()
        .with_min_len(256)
        .for_each_init(
            || (u32::MAX, Box::<Ranges>::default()),
            |(last, ranges), (a, d)| {
                let cell = grid.cell_of[a];
                if cell != *last {
                    grid.fill_ranges(grid.coords(cell), ranges);
                    *last = cell;
                }
                let near_fluid = || {
                    ranges
                        .as_slice()
                        .iter()
                        .any(|r| grid.has_fluid(r.0 as usize, r.1 as usize))
                };
                *d = match (cols.kind[a], how) {
                    (FLUID, Loop::Lanes(isa)) => {
                        crate::lanes::fluid_sum(isa, &c, rho0, cols, ranges, a)
                    }
                    (FLUID, _) => pair_sum::<false>(&c, rho0, cols, ranges, a),
                    (BODY, _) if near_fluid() => pair_sum::<true>(&c, rho0, cols, ranges, a),
                    (BODY, _) => Deriv::default(),
                    (_, Loop::Lanes(isa)) if c.dbc && near_fluid() => {
                        crate::lanes::dbc_wall_sum(isa, &c, cols, ranges, a)
                    }
                    _ if c.dbc && near_fluid() => dbc_wall(&c, cols, ranges, a),
                    _ => Deriv::default(),
                };
            },
        );
}

#[inline(always)]
fn shift32(s: [f64; 3]) -> [f32; 3] {
    [s[0] as f32, s[1] as f32, s[2] as f32]
}

/// Puts the indices of candidates `start..stop` closer than 2h to `o` into `hits`; returns how
/// many. Branch-free: a hit-or-miss branch per candidate is unpredictable (a third to a half
/// hit) and its mispredictions cost more than the arithmetic.
#[inline(always)]
fn within_support(
    c: &PairConsts,
    cols: &Columns,
    start: usize,
    stop: usize,
    o: [f32; 3],
    hits: &mut [u32; HITS],
) -> usize {
    let mut n = 0usize;
    for b in start..stop {
        let (rx, ry, rz) = (o[0] - cols.x[b], o[1] - cols.y[b], o[2] - cols.z[b]);
        let r2 = rx * rx + ry * ry + rz * rz;
        hits[n] = b as u32;
        n += (r2 < c.support2) as usize;
    }
    n
}

/// The velocity of a relative to b and its projection on r.
#[inline(always)]
fn relative(va: [f32; 3], vb: [f32; 3], r: [f32; 3]) -> (f32, f32, f32, f32) {
    let (x, y, z) = (va[0] - vb[0], va[1] - vb[1], va[2] - vb[2]);
    (x, y, z, x * r[0] + y * r[1] + z * r[2])
}

/// The pair sums of particle `a`: a fluid particle over all its neighbours, or (`BODY`) a body
/// particle over its fluid neighbours only, with no diffusion and no gravity, seeing itself
/// with the velocity the fluid's viscous term sees.
#[inline(always)]
fn pair_sum<const BODY: bool>(
    c: &PairConsts,
    rho0: f32,
    cols: &Columns,
    ranges: &Ranges,
    a: usize,
) -> Deriv {
    let (xa, va, rhoa) = (cols.pos(a), cols.vel(a), cols.rho[a]);
    let (p_ra, inv_rhoa) = (cols.p_r[a], cols.inv_rho[a]);
    let va_visc = if BODY { cols.visc_vel(a) } else { va };
    let mut acc = [0.0f32; 3];
    let mut drho_v = 0.0f32;
    let mut drho_d = 0.0f32;
    let mut visc = 0.0f32;
    let mut pairs = 0u32;
    let mut exchange = 0.0f32;
    for &(start, end, s) in ranges.as_slice() {
        let s = shift32(s);
        let (ox, oy, oz) = (xa[0] - s[0], xa[1] - s[1], xa[2] - s[2]);
        // Two passes per chunk: a branch-free filter that keeps the candidates closer than
        // 2h, then the pair terms over those only.
        let mut chunk = start as usize;
        let end = end as usize;
        while chunk < end {
            let stop = end.min(chunk + HITS);
            let mut hits = [0u32; HITS];
            let n = within_support(c, cols, chunk, stop, [ox, oy, oz], &mut hits);
            chunk = stop;
            for &b in &hits[..n] {
                let b = b as usize;
                let fluid_b = cols.kind[b] == FLUID;
                if BODY && !fluid_b {
                    continue;
                }
                let xb = cols.pos(b);
                let (rx, ry, rz) = (ox - xb[0], oy - xb[1], oz - xb[2]);
                let r2 = rx * rx + ry * ry + rz * rz;
                // The particle itself (r = 0) adds nothing to any sum; it is not a pair.
                pairs += (r2 > 0.0) as u32;
                let q = r2.sqrt() * c.inv_h;
                let f = crate::kernel::Wendland::f_f32(c.grad, q);
                let vb = cols.vel(b);
                let rhob = cols.rho[b];
                let (vx, vy, vz) = (va[0] - vb[0], va[1] - vb[1], va[2] - vb[2]);
                let slip = [vx, vy, vz];
                let vr = vx * rx + vy * ry + vz * rz;
                // v_ab·r with the body's own velocity, before the viscous term swaps in the
                // velocity it sees.
                let slip_r = vr;
                // Continuity: ρ_a Σ V_b v_ab·∇W, with ∇W = F r.
                drho_v += cols.vol[b] * vr * f;
                let inv_r2e = 1.0 / (r2 + c.eta2);
                if !BODY && c.diff != 0.0 && fluid_b {
                    let mut drho = rhob - rhoa;
                    if c.fourtakas {
                        drho -= c.hydrostatic(rho0, rz);
                    }
                    drho_d += cols.vol[b] * drho * f * r2 * inv_r2e;
                }
                // Momentum: pressure plus Monaghan's artificial viscosity on approach.
                let (vx, vy, vz, vr) = if BODY {
                    relative(va_visc, vb, [rx, ry, rz])
                } else if fluid_b || !cols.has_wall_velocity() {
                    (vx, vy, vz, vr)
                } else {
                    relative(va, cols.visc_vel(b), [rx, ry, rz])
                };
                let mu = c.h * vr * inv_r2e;
                let pi = if vr < 0.0 {
                    -c.visc_alpha_c * mu * 2.0 / (rhoa + rhob)
                } else {
                    0.0
                };
                visc = visc.max(mu.abs());
                // (P_a + P_b)/(ρ_a ρ_b), the DualSPHysics form of PHYSICS.md.
                let prs = p_ra * cols.inv_rho[b] + cols.p_r[b] * inv_rhoa;
                let scal = -c.mass * (prs + pi) * f;
                acc[0] += scal * rx;
                acc[1] += scal * ry;
                acc[2] += scal * rz;
                let mut lam = 0.0;
                if c.four_nu != 0.0 {
                    // Lo and Shao (2002) laminar term.
                    lam = c.mass * c.four_nu * f * r2 * inv_r2e / (rhoa + rhob);
                    acc[0] += lam * vx;
                    acc[1] += lam * vy;
                    acc[2] += lam * vz;
                }
                if BODY {
                    let across = vx * slip[0] + vy * slip[1] + vz * slip[2];
                    exchange += scal * slip_r + lam * across;
                }
            }
        }
    }
    let g = if BODY { [0.0; 3] } else { c.gravity };
    Deriv {
        ace: [acc[0] + g[0], acc[1] + g[1], acc[2] + g[2]],
        drho: rhoa * drho_v + c.diff * drho_d,
        visc,
        pairs,
        exchange,
    }
}

/// DBC: a wall particle's density follows continuity over its fluid neighbours.
#[inline(always)]
fn dbc_wall(c: &PairConsts, cols: &Columns, ranges: &Ranges, a: usize) -> Deriv {
    let (xa, va) = (cols.pos(a), cols.vel(a));
    let mut drho = 0.0f32;
    let mut visc = 0.0f32;
    let mut pairs = 0u32;
    for &(start, end, s) in ranges.as_slice() {
        let s = shift32(s);
        let (ox, oy, oz) = (xa[0] - s[0], xa[1] - s[1], xa[2] - s[2]);
        for b in start as usize..end as usize {
            if cols.kind[b] != FLUID {
                continue;
            }
            let xb = cols.pos(b);
            let (rx, ry, rz) = (ox - xb[0], oy - xb[1], oz - xb[2]);
            let r2 = rx * rx + ry * ry + rz * rz;
            if r2 >= c.support2 || r2 < 1e-18 {
                continue;
            }
            pairs += 1;
            let q = r2.sqrt() * c.inv_h;
            let f = crate::kernel::Wendland::f_f32(c.grad, q);
            let vb = cols.vel(b);
            let vr = (va[0] - vb[0]) * rx + (va[1] - vb[1]) * ry + (va[2] - vb[2]) * rz;
            drho += cols.vol[b] * vr * f;
            visc = visc.max((c.h * vr / (r2 + c.eta2)).abs());
        }
    }
    Deriv {
        ace: [0.0; 3],
        drho: cols.rho[a] * drho,
        visc,
        pairs,
        exchange: 0.0,
    }
}
