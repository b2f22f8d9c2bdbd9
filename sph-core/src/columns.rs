//! What the pair loop reads of each particle, one array per field (structure of arrays), in the
//! grid's sorted order. A cell range of candidates is then a run of consecutive entries in every
//! array, so the lanes of [`crate::lanes`] load eight candidates per field with one vector load,
//! with no gather and no copy into a block.
//!
//! Positions are relative to the domain's origin in f32: the integration keeps f64, and relative
//! to the origin f32 resolves 0.5 µm in a 6 m flume, 4e-5 of the paper's dp. With P/ρ and 1/ρ
//! kept, the pressure term (P_a + P_b)/(ρ_a ρ_b) needs no division per pair.

use crate::model::Model;
use crate::particles::{Kind, Particles};
use rayon::prelude::*;

/// Entries past the last particle in every array, so that a full lane load (up to sixteen
/// lanes) that starts at any particle stays in bounds (the loop masks the lanes past a range's
/// end).
pub const PAD: usize = 16;

/// The neighbour data of every particle, field by field, each array [`PAD`] longer than the
/// particle count.
#[derive(Clone, Debug, Default)]
pub struct Columns {
    pub x: Vec<f32>,
    pub y: Vec<f32>,
    pub z: Vec<f32>,
    pub vx: Vec<f32>,
    pub vy: Vec<f32>,
    pub vz: Vec<f32>,
    /// The velocity a fluid neighbour's viscous term sees (no-slip mDBC: a wall's mirrored
    /// velocity, the particle's own for fluid); empty when every particle shows its own.
    pub wx: Vec<f32>,
    pub wy: Vec<f32>,
    pub wz: Vec<f32>,
    pub rho: Vec<f32>,
    /// P/ρ.
    pub p_r: Vec<f32>,
    pub inv_rho: Vec<f32>,
    /// Volume m/ρ.
    pub vol: Vec<f32>,
    /// 1 for fluid (open-boundary buffers included: they are fluid to their neighbours), 0 for
    /// walls and bodies.
    pub fluid: Vec<f32>,
    /// The particle's [`Kind`] as a number, buffers as fluid.
    pub kind: Vec<u8>,
    /// What the corrected interpolation (mDBC ghosts, buffer densities) sums over: the volume
    /// m/ρ of the fluid proper and V(ρ − ρ0), both 0 for walls, bodies and buffers. Filled by
    /// [`Columns::fill_sources`] only, for scenes that interpolate; empty otherwise.
    pub src_vol: Vec<f32>,
    pub src_vol_drho: Vec<f32>,
    len: usize,
}

/// Bytes per particle of the columns without a wall velocity.
pub const BYTES_PER_PARTICLE: usize = 11 * 4 + 1;

pub(crate) const FLUID: u8 = Kind::Fluid as u8;
pub(crate) const BODY: u8 = Kind::Body as u8;

impl Columns {
    /// Fills the columns from the particles, their pressures and (no-slip mDBC) the wall
    /// velocity the viscous term sees, indexed like the particles, or empty.
    pub fn fill(&mut self, model: &Model, p: &Particles, press: &[f32], wall_visc: &[[f32; 3]]) {
        self.fill_motion(model, p);
        self.fill_state(model, p, press, wall_visc);
    }

    /// The positions, velocities and kinds: what does not change between the wall refresh and
    /// the pair loop.
    pub fn fill_motion(&mut self, model: &Model, p: &Particles) {
        let n = p.len();
        self.len = n;
        let o = model.domain.min;
        fill_with(&mut self.x, n, 0.0, &|i| (p.pos[i][0] - o[0]) as f32);
        fill_with(&mut self.y, n, 0.0, &|i| (p.pos[i][1] - o[1]) as f32);
        fill_with(&mut self.z, n, 0.0, &|i| (p.pos[i][2] - o[2]) as f32);
        // Open-boundary buffers are fluid to their neighbours (diffusion, viscosity).
        self.kind.resize(n, 0);
        self.kind
            .par_iter_mut()
            .zip(&p.kind)
            .with_min_len(4096)
            .for_each(|(k, &kind)| {
                *k = match kind {
                    Kind::Buffer => FLUID,
                    k => k as u8,
                }
            });
        fill_with(&mut self.vx, n, 0.0, &|i| p.vel[i][0]);
        fill_with(&mut self.vy, n, 0.0, &|i| p.vel[i][1]);
        fill_with(&mut self.vz, n, 0.0, &|i| p.vel[i][2]);
    }

    /// The densities, pressures and (no-slip mDBC) the wall velocity the viscous term sees,
    /// after [`Columns::fill_motion`] of the same particles.
    pub fn fill_state(
        &mut self,
        model: &Model,
        p: &Particles,
        press: &[f32],
        wall_visc: &[[f32; 3]],
    ) {
        let n = p.len();
        assert_eq!(n, self.len, "fill_motion first, for the same particles");
        let mass = model.mass as f32;
        let kind = &self.kind;
        if wall_visc.is_empty() {
            self.wx.clear();
            self.wy.clear();
            self.wz.clear();
        } else {
            let w = |k: usize| {
                move |i: usize| {
                    if kind[i] == FLUID {
                        p.vel[i][k]
                    } else {
                        wall_visc[i][k]
                    }
                }
            };
            fill_with(&mut self.wx, n, 0.0, &w(0));
            fill_with(&mut self.wy, n, 0.0, &w(1));
            fill_with(&mut self.wz, n, 0.0, &w(2));
        }
        fill_with(&mut self.rho, n, 1.0, &|i| p.rho[i]);
        fill_with(&mut self.p_r, n, 0.0, &|i| press[i] / p.rho[i]);
        fill_with(&mut self.inv_rho, n, 0.0, &|i| 1.0 / p.rho[i]);
        fill_with(&mut self.vol, n, 0.0, &|i| mass / p.rho[i]);
        fill_with(&mut self.fluid, n, 0.0, &|i| {
            (kind[i] == FLUID) as u32 as f32
        });
    }

    /// The corrected interpolation's sources ([`Columns::src_vol`], [`Columns::src_vol_drho`]),
    /// after [`Columns::fill_motion`] of the same particles: the fluid's densities do not
    /// change in the wall refresh that reads them.
    pub fn fill_sources(&mut self, model: &Model, p: &Particles) {
        let n = p.len();
        assert_eq!(n, self.len, "fill_motion first, for the same particles");
        let (mass, rho0) = (model.mass, model.rho0());
        let vol = |i: usize| match p.kind[i] {
            Kind::Fluid => mass / p.rho[i] as f64,
            _ => 0.0,
        };
        fill_with(&mut self.src_vol, n, 0.0, &|i| vol(i) as f32);
        fill_with(&mut self.src_vol_drho, n, 0.0, &|i| {
            (vol(i) * (p.rho[i] as f64 - rho0)) as f32
        });
    }

    /// The particle count (the arrays are [`PAD`] longer).
    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Position of particle `i` relative to the domain's origin.
    #[inline(always)]
    pub fn pos(&self, i: usize) -> [f32; 3] {
        [self.x[i], self.y[i], self.z[i]]
    }

    #[inline(always)]
    pub fn vel(&self, i: usize) -> [f32; 3] {
        [self.vx[i], self.vy[i], self.vz[i]]
    }

    /// The velocity particle `i`'s fluid neighbours' viscous terms see.
    #[inline(always)]
    pub fn visc_vel(&self, i: usize) -> [f32; 3] {
        if self.wx.is_empty() {
            self.vel(i)
        } else {
            [self.wx[i], self.wy[i], self.wz[i]]
        }
    }

    /// Whether no-slip wall velocities are held.
    pub fn has_wall_velocity(&self) -> bool {
        !self.wx.is_empty()
    }
}

/// `out[i] = f(i)` for the `n` particles, then the padding.
fn fill_with<F: Fn(usize) -> f32 + Sync + ?Sized>(out: &mut Vec<f32>, n: usize, pad: f32, f: &F) {
    resize(out, n, pad);
    out[..n]
        .par_iter_mut()
        .enumerate()
        .with_min_len(4096)
        .for_each(|(i, v)| *v = f(i));
}

/// `n` entries plus [`PAD`] of `pad` (a neutral value: padding lanes are masked, but stay finite).
fn resize(v: &mut Vec<f32>, n: usize, pad: f32) {
    v.resize(n + PAD, pad);
    v[n..].fill(pad);
}
