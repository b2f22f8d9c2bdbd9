//! Open boundaries (PHYSICS.md "Open boundaries"; Tafuni et al. 2018, Verbrugge et al. 2019):
//! inlet and outlet planes with buffer layers that impose velocity, level and density on the
//! fluid next to them, turn buffer into fluid and fluid into buffer as the flow crosses the
//! plane, and count every particle created or removed.
//!
//! The buffer of a zone is a lattice of rows (one per lateral and vertical lattice position)
//! that slides along the normal: a row's only state is its phase s ∈ [0, dp), advanced each
//! step by the normal velocity at the plane; its points lie at s − (k + 1) dp, k < layers, from
//! the plane. A point pushed past the plane becomes fluid, which is the new buffer particle
//! "one buffer width upstream" appearing at the far end; a point pushed out of the far end is
//! dropped while fluid that crossed the plane outwards is removed. Because the lattice is
//! regenerated each step, buffer particles carry no state of their own: a checkpoint needs
//! only the phases (`OpenState`). A scene without zones never calls into this module.

mod balance;
mod density;
mod modes;
mod radiating;
mod reads;
mod update;
mod zone;

pub use balance::{MassBalance, OpenState};
pub use modes::{InflowMode, InflowModes, ModeStretching};
pub use reads::{PointSums, Requests, ZoneReads};
pub use update::BufferPoint;
pub use zone::{DensityRule, LevelControl, LevelRule, VelocityRule, Zone};

use crate::columns::Columns;
use crate::grid::Grid;
use crate::model::Model;
use crate::particles::Kind;
use crate::state::State;

/// The imposed flow of a zone, in the model's coordinates (absolute z, not relative to a
/// still-water level): the scenarios crate adapts its wave models to it.
pub trait Inflow: Send + Sync {
    /// Height z (m) of the imposed free surface above (x, y) at time t.
    fn elevation(&self, t: f64, x: f64, y: f64) -> f64;
    /// Imposed velocity (m/s) at (x, y, z) and time t.
    fn velocity(&self, t: f64, x: f64, y: f64, z: f64) -> [f64; 3];
    /// True when elevation and velocity are the same, bit for bit, at every value of
    /// coordinate `axis` (0 = x, 1 = y): the buffer update then evaluates the rows of one
    /// lateral position and copies them to the others (a 3-D flume's periodic width holds
    /// many). False unless an implementation knows.
    fn uniform_along(&self, _axis: usize) -> bool {
        false
    }
    /// The velocity as a sum of modes, for a backend that evaluates it itself; None (the
    /// default) where the inflow is not one.
    fn modes(&self) -> Option<InflowModes> {
        None
    }
}

/// ½(1 − cos πt/T_ramp) for t < T_ramp: no jump at the start, which would send a shock
/// (and a spurious long wave) down the flume.
pub fn ramp_factor(ramp: f64, t: f64) -> f64 {
    if ramp <= 0.0 || t >= ramp {
        1.0
    } else if t <= 0.0 {
        0.0
    } else {
        0.5 * (1.0 - (std::f64::consts::PI * t / ramp).cos())
    }
}

/// Still water: a level and zero velocity (a closed flume end that lets mass through).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Still {
    pub level: f64,
}

impl Inflow for Still {
    fn elevation(&self, _t: f64, _x: f64, _y: f64) -> f64 {
        self.level
    }
    fn velocity(&self, _t: f64, _x: f64, _y: f64, _z: f64) -> [f64; 3] {
        [0.0; 3]
    }
    fn uniform_along(&self, _axis: usize) -> bool {
        true
    }
}

/// The zones of a run with their precomputed lattice rows.
#[derive(Debug)]
pub struct OpenBoundaries {
    pub zones: Vec<Zone>,
    /// Per zone: (lateral coordinate, z) of each row.
    rows: Vec<Vec<[f64; 2]>>,
    /// Per zone: the first buffer id offset (from `OpenState::buffer_base`).
    id_offset: Vec<u32>,
}

impl OpenBoundaries {
    /// Checks the zones against the model: each buffer must lie inside the domain (or the
    /// domain would drop it), on an axis the model has.
    pub fn new(model: &Model, zones: Vec<Zone>) -> Result<Self, String> {
        let dim3 = model.dim.n() == 3;
        let mut rows = vec![];
        let mut id_offset = vec![];
        let mut next = 0u32;
        for (i, z) in zones.iter().enumerate() {
            z.check(model)
                .map_err(|e| format!("open boundary {i}: {e}"))?;
            let r = z.rows(dim3, model.dp);
            id_offset.push(next);
            next += r.len() as u32 * z.layers;
            rows.push(r);
        }
        Ok(Self {
            zones,
            rows,
            id_offset,
        })
    }

    pub fn is_empty(&self) -> bool {
        self.zones.is_empty()
    }

    /// Total buffer lattice points (active or not).
    pub fn lattice_points(&self) -> u32 {
        self.rows
            .iter()
            .zip(&self.zones)
            .map(|(r, z)| r.len() as u32 * z.layers)
            .sum()
    }

    /// Sets up a fresh run: row phases on the fluid lattice (first point dp/2 outside the
    /// plane), ids above every existing one, and the initial buffer particles with
    /// hydrostatic density (no sorted grid exists yet). Fluid already inside a zone is removed
    /// before counting, so the balance starts clean.
    pub fn init(&self, model: &Model, state: &mut State) {
        let dp = model.dp;
        let max_id = state
            .particles
            .id
            .iter()
            .copied()
            .max()
            .map_or(0, |m| m + 1);
        let o = &mut state.open;
        o.phase = self.rows.iter().map(|r| vec![0.5 * dp; r.len()]).collect();
        o.buffer_base = max_id;
        o.next_id = max_id + self.lattice_points();
        update::remove_crossed(self, model, &mut state.particles);
        state.open.balance = MassBalance {
            initial: state.particles.count(Kind::Fluid) as u64,
            created: 0,
            removed: 0,
        };
        state.open.per_zone = vec![[0; 2]; self.zones.len()];
        state.open.deficit = vec![0.0; self.zones.len()];
        update::regenerate(self, model, state, None, 0.0);
    }

    /// The fluid a device backend samples for the update after a step (see
    /// [`OpenBoundaries::reads_from`]): nothing when every zone imposes its velocity and level.
    pub fn requests(&self, model: &Model) -> Requests {
        reads::requests(self, model)
    }

    /// The reads of the fluid from a device's sums at the points of
    /// [`OpenBoundaries::requests`] (in its order) and, per strip, Σ sin²(π d / w) over its
    /// fluid (None where none lay in it), at the new time t.
    pub fn reads_from(
        &self,
        model: &Model,
        t: f64,
        sums: &[PointSums],
        strips: &[Option<f64>],
    ) -> Vec<ZoneReads> {
        reads::from_samples(self, model, t, sums, strips)
    }

    /// The width (m) of a radiating outlet's strip, inside its plane.
    pub fn strip_width(model: &Model) -> f64 {
        radiating::strip_width(model)
    }

    /// Every zone's points after a step of length dt from what was read of the fluid
    /// ([`OpenBoundaries::reads_from`]), advancing the rows, for a backend that takes their
    /// densities, removes the crossed fluid and puts them down itself; give each its kind
    /// and id with [`OpenBoundaries::assign_ids`].
    ///
    /// `deferred[z]`: zone z imposes its inflow's velocity and the backend evaluates it at
    /// the points itself (from [`Inflow::modes`]); its points then carry only the level
    /// control's extra normal velocity, the rows still advance with the inflow's own.
    pub fn points(
        &self,
        model: &Model,
        state: &mut State,
        reads: &[ZoneReads],
        dt: f64,
        deferred: &[bool],
    ) -> Vec<BufferPoint> {
        update::plan(self, model, state, reads, dt, deferred)
    }

    /// A point's density where no fluid is in reach (hydrostatic under its level), and
    /// whether its zone takes it from the fluid instead (extrapolated across the plane, never
    /// below ρ0).
    pub fn point_density(&self, model: &Model, q: &BufferPoint) -> (f32, bool) {
        let hyd = density::hydrostatic(model, q.level, q.x[2]) as f32;
        (hyd, self.zones[q.zone].density == DensityRule::Extrapolated)
    }

    /// Each point's kind and id (fresh ids for the fluid born at a plane, booked as
    /// created).
    pub fn assign_ids(&self, open: &mut OpenState, points: &[BufferPoint]) -> Vec<(Kind, u32)> {
        update::assign_ids(open, points)
    }

    /// Books the fluid removed through each zone's plane (per zone, in the zones' order).
    pub fn book_removed(&self, open: &mut OpenState, removed: &[u64]) {
        update::book_removed(open, removed)
    }

    /// The buffer update after a step of length dt: advance the rows, convert, remove, and
    /// regenerate the buffer particles at the new time. The grid must still be the one of
    /// the step (same particle order), as `step` leaves it; `cols` holds the particles' motion
    /// at the end of the step, and their sources where a zone extrapolates.
    pub fn after_step(
        &self,
        model: &Model,
        state: &mut State,
        grid: &Grid,
        cols: &Columns,
        dt: f64,
    ) {
        update::regenerate(self, model, state, Some((grid, cols)), dt);
    }

    /// Whether a zone extrapolates its buffer's density from the fluid (the update then
    /// needs the particles' columns with their sources, [`Columns::fill_sources`]).
    pub fn extrapolates(&self) -> bool {
        self.zones
            .iter()
            .any(|z| z.density == DensityRule::Extrapolated)
    }
}

#[cfg(test)]
pub(crate) mod tests;
