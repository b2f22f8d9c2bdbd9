//! The CPU backend: the step's stages over the host particle arrays, in parallel with rayon.
//! Every reduction gathers per particle or sums in a fixed order, so the same state gives the
//! same bits for any thread count.

mod bodies;
mod integrate;

use crate::bodies::Stage;
use crate::columns::{self, Columns};
use crate::compute::{Compute, Forces};
use crate::grid::Grid;
use crate::interact::{interact, Deriv};
use crate::mdbc;
use crate::model::{Model, WallTreatment};
use crate::open::OpenBoundaries;
use crate::particles::{Kind, Particles};
use crate::rigid::{BodyLoads, RigidLayout, RigidPose};
use crate::state::State;
use rayon::prelude::*;

/// Bytes per particle of the state and the CPU backend's buffers (the grid's cell table
/// aside: 4 bytes per cell).
pub const BYTES_PER_PARTICLE: usize = 24 + 12 + 4 + 1 + 4 // state arrays
    + 24 + 12 + 4 // start-of-step copies
    + std::mem::size_of::<Deriv>() + 4 // derivatives, pressure
    + columns::BYTES_PER_PARTICLE // neighbour data, field by field
    + 4 + 4; // cell index, permutation

/// Every buffer a step needs, kept between steps so the loop never allocates.
#[derive(Clone, Debug, Default)]
pub struct Cpu {
    grid: Grid,
    pos_pre: Vec<[f64; 3]>,
    vel_pre: Vec<[f32; 3]>,
    rho_pre: Vec<f32>,
    deriv: Vec<Deriv>,
    press: Vec<f32>,
    cols: Columns,
    walls: Vec<u32>,
    /// Indices of the body particles (a subset of `walls`), in the current order.
    body_idx: Vec<u32>,
    loads: BodyLoads,
    /// mDBC mirror vectors by particle id with the bodies' turned; empty until the bodies are
    /// first placed (the model's then).
    ghost: Vec<[f32; 3]>,
    wall_buf: Vec<[f32; 4]>,
    /// No-slip mDBC: the wall velocity the viscous term sees (English et al. 2022 apply the
    /// mirrored velocity to viscosity only; continuity keeps the wall's own velocity).
    visc_vel: Vec<[f32; 3]>,
    /// True while the particle order matches the positions (no move since the last sort).
    sorted: bool,
}

impl Cpu {
    pub fn new(model: &Model) -> Self {
        Self {
            grid: Grid::new(model),
            ..Default::default()
        }
    }

    /// The cell grid of the last sort (matches the particle order while `sorted`).
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// The mDBC wall refresh, after [`Columns::fill_motion`].
    fn refresh_walls(&mut self, model: &Model, stage: Stage, p: &mut Particles) {
        if let WallTreatment::Mdbc { slip, corrector } = model.walls {
            if stage == Stage::Corrector && !corrector {
                return;
            }
            self.cols.fill_sources(model, p);
            mdbc::refresh_walls(
                model,
                ghosts(&self.ghost, model),
                &self.grid,
                &self.cols,
                p,
                &self.walls,
                &mut self.wall_buf,
                &mut self.visc_vel,
                slip,
                mdbc::Sums::Lanes(crate::isa::Isa::detect()),
            );
        }
    }
}

/// The mirror vectors by particle id: `turned` (the model's with moving bodies' turned) once
/// bodies have been placed, else the model's.
fn ghosts<'a>(turned: &'a [[f32; 3]], model: &'a Model) -> &'a [[f32; 3]] {
    match turned.is_empty() {
        true => &model.ghost,
        false => turned,
    }
}

impl Compute for Cpu {
    fn describe(&self) -> String {
        format!(
            "cpu (rayon, {} threads; pair loop {})",
            rayon::current_num_threads(),
            crate::lanes::isa()
        )
    }

    fn sort(&mut self, _model: &Model, state: &mut State) -> usize {
        if self.sorted {
            return 0;
        }
        let dropped = self.grid.sort(&mut state.particles);
        if dropped > 0 {
            state.removed_out_of_domain += dropped as u64;
            state.first_removal_time.get_or_insert(state.time);
        }
        self.walls.clear();
        let p = &state.particles;
        self.walls
            .extend((0..p.len() as u32).filter(|&i| p.kind[i as usize].is_boundary()));
        self.body_idx.clear();
        self.body_idx.extend(
            self.walls
                .iter()
                .copied()
                .filter(|&i| p.kind[i as usize] == Kind::Body),
        );
        self.sorted = true;
        dropped
    }

    fn begin_step(&mut self, p: &Particles) {
        self.pos_pre.clone_from(&p.pos);
        self.vel_pre.clone_from(&p.vel);
        self.rho_pre.clone_from(&p.rho);
        self.sorted = false;
    }

    fn forces(&mut self, model: &Model, stage: Stage, p: &mut Particles) -> Forces {
        self.cols.fill_motion(model, p);
        self.refresh_walls(model, stage, p);
        equation_of_state(model, p, &mut self.press);
        self.cols.fill_state(model, p, &self.press, &self.visc_vel);
        interact(model, &self.grid, &self.cols, &mut self.deriv);
        if let Some(law) = model.wall_law {
            let ghost = ghosts(&self.ghost, model);
            crate::wall_law::apply(model, law, &self.grid, ghost, p, &mut self.deriv);
        }
        let (dt, pairs) = dt_estimate(model, p, &self.deriv);
        Forces { dt, pairs }
    }

    fn predict(&mut self, model: &Model, dt: f64, p: &mut Particles) {
        integrate::predict(model, dt, &self.deriv, p);
    }

    fn correct(&mut self, model: &Model, dt: f64, p: &mut Particles) {
        let start = integrate::Start {
            pos: &self.pos_pre,
            vel: &self.vel_pre,
            rho: &self.rho_pre,
        };
        integrate::correct(model, dt, &self.deriv, start, p);
    }

    fn body_loads(
        &mut self,
        model: &Model,
        layout: &RigidLayout,
        poses: &[RigidPose],
        p: &Particles,
    ) -> &BodyLoads {
        let d = (&self.body_idx[..], &self.deriv[..]);
        bodies::sum(model, layout, poses, p, d, &mut self.loads);
        &self.loads
    }

    fn place_bodies(
        &mut self,
        model: &Model,
        layout: &RigidLayout,
        poses: &[RigidPose],
        p: &mut Particles,
    ) {
        if !self.sorted && self.body_idx.is_empty() {
            // Before the first sort (placing the bodies at the start of a run).
            self.body_idx
                .extend((0..p.len() as u32).filter(|&i| p.kind[i as usize] == Kind::Body));
        }
        bodies::place(model, layout, poses, p, &self.body_idx, &mut self.ghost);
    }

    fn damp(&mut self, model: &Model, dt: f64, p: &mut Particles) {
        crate::damping::apply(&model.damping, dt, p);
    }

    fn restore(&mut self, p: &mut Particles) {
        p.pos.clone_from(&self.pos_pre);
        p.vel.clone_from(&self.vel_pre);
        p.rho.clone_from(&self.rho_pre);
        self.sorted = true;
    }

    fn fastest(&mut self, p: &mut Particles) -> usize {
        crate::guard::fastest(self.deriv.iter().map(|d| d.ace), &p.kind)
    }

    fn guard(
        &mut self,
        model: &Model,
        p: &mut Particles,
        time: f64,
        step: u64,
    ) -> Result<(), crate::guard::Instability> {
        crate::guard::check(model, p, time, step)
    }

    fn open_update(&mut self, open: &OpenBoundaries, model: &Model, state: &mut State, dt: f64) {
        if open.extrapolates() {
            // The step moved the particles since the columns were filled.
            self.cols.fill_motion(model, &state.particles);
            self.cols.fill_sources(model, &state.particles);
        }
        open.after_step(model, state, &self.grid, &self.cols, dt);
    }

    fn read_back(&mut self, _state: &mut State) {}

    fn view(&mut self, model: &Model, state: &mut State) -> &Grid {
        self.sort(model, state);
        &self.grid
    }

    fn reset(&mut self, model: &Model) {
        *self = Cpu::new(model);
    }

    fn bytes_per_particle(&self, n: usize) -> f64 {
        // What only some scenes hold, as it is held: the corrected interpolation's two source
        // columns, no-slip walls' mirrored velocities (by particle and as columns), mDBC's
        // scratch per wall particle and the walls' index lists; and the grid's cell table.
        let held = 4 * (self.cols.src_vol.len() + self.cols.src_vol_drho.len())
            + 4 * 3 * self.cols.wx.len()
            + 12 * self.visc_vel.len()
            + 16 * self.wall_buf.len()
            + 4 * (self.walls.len() + self.body_idx.len())
            + 4 * self.grid.start.len();
        BYTES_PER_PARTICLE as f64 + held as f64 / n.max(1) as f64
    }
}

/// Pressure of every particle.
fn equation_of_state(model: &Model, p: &Particles, press: &mut Vec<f32>) {
    let eos = model.eos;
    press.resize(p.len(), 0.0);
    press
        .par_iter_mut()
        .zip(p.rho.par_iter())
        .with_min_len(4096)
        .for_each(|(pr, &r)| *pr = eos.pressure_f32(r));
}

/// dt = CFL · min(√(h/|a|max), h/(max(c0, 10 |v|max) + max μ)) over fluid particles
/// (PHYSICS.md; the 10 |v|max floor is DualSPHysics's `DtVariable`, which keeps dt honest
/// when the flow outruns a low speed of sound).
fn dt_estimate(model: &Model, p: &Particles, d: &[Deriv]) -> (f64, u64) {
    let (amax2, v2max, visc, pairs) = d
        .par_iter()
        .zip(p.kind.par_iter().zip(p.vel.par_iter()))
        .with_min_len(4096)
        .map(|(d, (&k, v))| {
            if k == Kind::Fluid {
                let a2 = d.ace[0] * d.ace[0] + d.ace[1] * d.ace[1] + d.ace[2] * d.ace[2];
                let v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
                (a2, v2, d.visc, d.pairs as u64)
            } else {
                (0.0, 0.0, d.visc, d.pairs as u64)
            }
        })
        .reduce(
            || (0.0f32, 0.0f32, 0.0f32, 0u64),
            |a, b| (a.0.max(b.0), a.1.max(b.1), a.2.max(b.2), a.3 + b.3),
        );
    let h = model.h;
    let dt_f = if amax2 > 0.0 {
        (h / (amax2 as f64).sqrt()).sqrt()
    } else {
        f64::INFINITY
    };
    let cs = model.c0().max(10.0 * (v2max as f64).sqrt());
    let dt_cv = h / (cs + visc as f64);
    (model.cfl * dt_f.min(dt_cv), pairs)
}
