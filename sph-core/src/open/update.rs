//! The buffer update: advance each row's phase, turn the points pushed past the plane into
//! fluid, remove the fluid that crossed into a zone, and put down the buffer particles of the
//! new time with their imposed velocity and their density.

use super::density::{extrapolated, hydrostatic};
use super::reads::ZoneReads;
use super::{DensityRule, LevelRule, OpenBoundaries, OpenState, VelocityRule, Zone};
use crate::columns::Columns;
use crate::corrected::lanes::NodeConsts;
use crate::grid::{Grid, Ranges};
use crate::model::Model;
use crate::particles::{Kind, Particles};
use crate::state::State;
use rayon::prelude::*;

/// A particle the buffer update puts down: a buffer point or fluid newly born at a plane.
#[derive(Clone, Debug, PartialEq)]
pub struct BufferPoint {
    pub zone: usize,
    pub x: [f64; 3],
    /// Where the density is interpolated (the mirror of x across the plane; x itself for
    /// fluid born on the fluid side).
    pub mirror: [f64; 3],
    pub v: [f32; 3],
    /// The buffer's free surface above the point.
    pub level: f64,
    /// Buffer id, or None for new fluid.
    pub id: Option<u32>,
}

/// When the zone's imposed flow is the same at every lateral position (a long-crested wave
/// across a periodic width), the number of rows at the first lateral position: their points
/// stand for every other position's, which differ only in the lateral coordinate. That
/// needs the rows laid out lateral-major, the same heights and phases at each position
/// (they are, having moved with the same velocity), and nothing sampled from the fluid per
/// row (an imposed velocity and level). The wave model's cost then falls by the number of
/// lateral positions: in the paper flume at dp = 0.0556 m it was 12% of the step.
pub(super) fn laterally_shared(
    zone: &Zone,
    model: &Model,
    rows: &[[f64; 2]],
    phase: &[f64],
) -> Option<usize> {
    if model.dim.n() != 3
        || zone.velocity != VelocityRule::Imposed
        || zone.level != LevelRule::Imposed
        || !zone.inflow.uniform_along(zone.lateral_axis())
    {
        return None;
    }
    let first = rows.first()?[0];
    let nz = rows.iter().take_while(|r| r[0] == first).count();
    let same = |ri: usize| rows[ri][1] == rows[ri % nz][1] && phase[ri] == phase[ri % nz];
    (rows.len() > nz && rows.len().is_multiple_of(nz) && (nz..rows.len()).all(same)).then_some(nz)
}

/// `grid` is the grid of the step just taken (None at the start of a run: no fluid sampling,
/// hydrostatic density, no conversions).
pub(super) fn regenerate(
    ob: &OpenBoundaries,
    model: &Model,
    state: &mut State,
    near: Option<(&Grid, &Columns)>,
    dt: f64,
) {
    let grid = near.map(|(g, _)| g);
    let reads = super::reads::from_grid(ob, model, grid, &state.particles, state.time);
    let points = plan(ob, model, state, &reads, dt, &[]);
    let rho = densities(ob, model, near, &points);
    let removed = remove_crossed(ob, model, &mut state.particles);
    book_removed(&mut state.open, &removed);
    let ids = assign_ids(&mut state.open, &points);
    for ((q, r), (kind, id)) in points.iter().zip(rho).zip(ids) {
        state.particles.push(q.x, q.v, r, kind, id);
    }
}

/// Every zone's points at the new time from what was read of the fluid (`reads`, per zone),
/// advancing the rows' phases and the level controls' filtered deficits.
pub(super) fn plan(
    ob: &OpenBoundaries,
    model: &Model,
    state: &mut State,
    reads: &[ZoneReads],
    dt: f64,
    deferred: &[bool],
) -> Vec<BufferPoint> {
    let open = &mut state.open;
    // Checkpoints written before the per-zone books have none.
    open.per_zone.resize(ob.zones.len(), [0; 2]);
    open.deficit.resize(ob.zones.len(), 0.0);
    let b = open.balance;
    let deficit_now = b.initial as f64 - b.expected(state.removed_out_of_domain) as f64;
    let mut points: Vec<BufferPoint> = vec![];
    for (zi, zone) in ob.zones.iter().enumerate() {
        let extra = zone.level_control.map_or(0.0, |c| {
            let d = &mut open.deficit[zi];
            *d += (deficit_now - *d) * (dt / c.filter).min(1.0);
            zone.sign * c.current(*d, model.dp.powi(model.dim.n() as i32))
        });
        let rows = Rows {
            zi,
            zone,
            model,
            reads: &reads[zi],
            t: state.time,
            dt,
            extra,
            base: open.buffer_base + ob.id_offset[zi],
            deferred: deferred.get(zi).copied().unwrap_or(false)
                && zone.velocity == VelocityRule::Imposed,
        };
        points.extend(rows.points(&ob.rows[zi], &mut open.phase[zi]));
    }
    points
}

/// One zone's rows at time t after a step of dt: what each row's points need.
struct Rows<'a> {
    zi: usize,
    zone: &'a Zone,
    model: &'a Model,
    reads: &'a ZoneReads,
    t: f64,
    dt: f64,
    /// The level control's extra normal velocity (m/s).
    extra: f64,
    /// The id of the zone's first buffer point.
    base: u32,
    /// The points' imposed velocity is left to the backend (all but `extra`).
    deferred: bool,
}

impl Rows<'_> {
    /// Every row's points in row order, advancing each row's phase.
    fn points(&self, rows: &[[f64; 2]], phase: &mut [f64]) -> Vec<BufferPoint> {
        let levels = &self.reads.level;
        let shared = laterally_shared(self.zone, self.model, rows, phase);
        let n_eval = shared.unwrap_or(rows.len());
        let mut row_points: Vec<Vec<BufferPoint>> = phase[..n_eval]
            .par_iter_mut()
            .zip(rows[..n_eval].par_iter().zip(levels[..n_eval].par_iter()))
            .enumerate()
            // A row of a second-order group costs tens of µs (each of its points sums the
            // pair terms), so rows are shared out two at a time: the 56 rows of the paper's
            // flume at dp 0.025 m keep a GPU machine's 16 cores busy, not 4 of them.
            .with_min_len(2)
            .map(|(ri, (s, (&row, &col_level)))| self.row(ri, s, row, col_level))
            .collect();
        if let Some(nz) = shared {
            self.copy_shared(rows, phase, nz, &mut row_points);
        }
        row_points.into_iter().flatten().collect()
    }

    /// The rows past the first lateral position, copied from it (see [`laterally_shared`]).
    fn copy_shared(
        &self,
        rows: &[[f64; 2]],
        phase: &mut [f64],
        nz: usize,
        row_points: &mut Vec<Vec<BufferPoint>>,
    ) {
        let lat = self.zone.lateral_axis();
        for ri in nz..rows.len() {
            let src = ri % nz;
            phase[ri] = phase[src];
            let shift = (ri - src) as u32 * self.zone.layers;
            let copies = row_points[src]
                .iter()
                .map(|q| {
                    let mut c = q.clone();
                    c.x[lat] = rows[ri][0];
                    c.mirror[lat] = rows[ri][0];
                    c.id = q.id.map(|id| id + shift);
                    c
                })
                .collect();
            row_points.push(copies);
        }
    }

    /// The velocity the zone's rule gives everywhere in row `ri`, if it is one for the row.
    fn sampled_velocity(&self, ri: usize) -> Option<[f64; 3]> {
        let zone = self.zone;
        match zone.velocity {
            VelocityRule::ZeroGradient => Some(self.reads.velocity[ri]),
            VelocityRule::Radiating { .. } => {
                let mut v = [0.0; 3];
                v[zone.axis] = -zone.sign * self.reads.outflow;
                Some(v)
            }
            VelocityRule::Imposed => None,
        }
    }

    /// One row's points; `ri` its index, `s` its phase (advanced by the step).
    fn row(&self, ri: usize, s: &mut f64, row: [f64; 2], col_level: f64) -> Vec<BufferPoint> {
        let (zone, model, t, dt) = (self.zone, self.model, self.t, self.dt);
        let mut out = vec![];
        let sampled = self.sampled_velocity(ri);
        let velocity = |x: [f64; 3], at: f64| {
            sampled.unwrap_or_else(|| {
                let mut v = zone.inflow.velocity(at, x[0], x[1], x[2]);
                v[zone.axis] += self.extra;
                v
            })
        };
        let level = |x: [f64; 3]| match zone.level {
            LevelRule::Imposed => zone.inflow.elevation(t, x[0], x[1]),
            LevelRule::Free => col_level,
        };
        let mut born = [0.0f64; 4];
        let mut n_born = 0;
        if dt > 0.0 {
            // The row moves with the normal velocity at the plane, mid-step.
            let un = velocity(zone.point(row, 0.0), t - 0.5 * dt)[zone.axis] * zone.sign;
            *s += un * dt;
            while *s >= model.dp {
                *s -= model.dp;
                if n_born < born.len() {
                    born[n_born] = *s;
                    n_born += 1;
                }
            }
            while *s < 0.0 {
                *s += model.dp;
            }
        }
        let put = |out: &mut Vec<BufferPoint>, d: f64, id: Option<u32>| {
            let x = zone.point(row, d);
            let lv = level(x);
            // A buffer point exists only under the imposed surface.
            if x[2] >= lv {
                return;
            }
            let v = if self.deferred {
                let mut v = [0.0; 3];
                v[zone.axis] = self.extra;
                v
            } else {
                velocity(x, t)
            };
            out.push(BufferPoint {
                zone: self.zi,
                x,
                mirror: zone.point(row, d.abs()),
                v: [v[0] as f32, v[1] as f32, v[2] as f32],
                level: lv,
                id,
            });
        };
        for k in 0..zone.layers {
            let d = *s - (k + 1) as f64 * model.dp;
            put(&mut out, d, Some(self.base + ri as u32 * zone.layers + k));
        }
        for &d in &born[..n_born] {
            put(&mut out, d, None);
        }
        out
    }
}

/// Each point's density: hydrostatic under its level, or extrapolated from the fluid where
/// the zone says so.
fn densities(
    ob: &OpenBoundaries,
    model: &Model,
    near: Option<(&Grid, &Columns)>,
    points: &[BufferPoint],
) -> Vec<f32> {
    let rho0 = model.rho0();
    let nc = NodeConsts::new(model, crate::isa::Isa::detect());
    points
        .par_iter()
        .with_min_len(64)
        .map_init(Ranges::default, |ranges, q| {
            let zone = &ob.zones[q.zone];
            let hyd = hydrostatic(model, q.level, q.x[2]);
            let r = match (zone.density, near) {
                (DensityRule::Extrapolated, Some((g, cols))) => {
                    extrapolated(&nc, g, cols, ranges, q.mirror, q.x).map_or(hyd, |r| r.max(rho0))
                }
                _ => hyd,
            };
            r as f32
        })
        .collect()
}

/// Books the fluid removed through each zone's plane.
pub(super) fn book_removed(open: &mut OpenState, removed: &[u64]) {
    for (book, n) in open.per_zone.iter_mut().zip(removed) {
        book[1] += n;
        open.balance.removed += n;
    }
}

/// Each point's kind and id: a buffer point its lattice id, new fluid the next fresh one
/// (booked as created at its zone).
pub(super) fn assign_ids(open: &mut OpenState, points: &[BufferPoint]) -> Vec<(Kind, u32)> {
    points
        .iter()
        .map(|q| match q.id {
            Some(id) => (Kind::Buffer, id),
            None => {
                let id = open.next_id;
                open.next_id += 1;
                open.balance.created += 1;
                open.per_zone[q.zone][0] += 1;
                (Kind::Fluid, id)
            }
        })
        .collect()
}

/// Drops every buffer particle and the fluid that lies across a plane; returns how many fluid
/// particles went, per zone (the first zone whose plane a particle crossed).
pub(super) fn remove_crossed(ob: &OpenBoundaries, model: &Model, p: &mut Particles) -> Vec<u64> {
    let dim3 = model.dim.n() == 3;
    let mut j = 0;
    let mut removed = vec![0; ob.zones.len()];
    for i in 0..p.len() {
        let keep = match p.kind[i] {
            Kind::Buffer => false,
            Kind::Fluid => {
                let out = ob.zones.iter().position(|z| z.outside(&p.pos[i], dim3));
                if let Some(z) = out {
                    removed[z] += 1;
                }
                out.is_none()
            }
            _ => true,
        };
        if keep {
            p.pos[j] = p.pos[i];
            p.vel[j] = p.vel[i];
            p.rho[j] = p.rho[i];
            p.kind[j] = p.kind[i];
            p.id[j] = p.id[i];
            j += 1;
        }
    }
    p.truncate(j);
    removed
}
