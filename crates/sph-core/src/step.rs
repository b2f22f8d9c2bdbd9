//! One symplectic predictor–corrector step with a variable time step, as DualSPHysics's
//! `ComputeStep_Sym`: the step uses the dt estimated by the previous step; each half evaluates
//! the interactions once.

use crate::bodies::{BodyFailure, BodyMotion, Stage};
use crate::grid::Grid;
use crate::guard::{self, Instability, InstabilityKind};
use crate::interact::{interact, pack, Deriv, Packed};
use crate::mdbc;
use crate::model::{Model, WallTreatment};
use crate::particles::{Kind, Particles};
use crate::state::State;
use rayon::prelude::*;

/// Every buffer a step needs, kept between steps so the loop never allocates.
#[derive(Clone, Debug, Default)]
pub struct Scratch {
    pub grid: Grid,
    pos_pre: Vec<[f64; 3]>,
    vel_pre: Vec<[f32; 3]>,
    rho_pre: Vec<f32>,
    pub deriv: Vec<Deriv>,
    pub press: Vec<f32>,
    packed: Vec<Packed>,
    walls: Vec<u32>,
    /// Indices of the body particles (a subset of `walls`), in the current order.
    bodies: Vec<u32>,
    wall_buf: Vec<[f32; 4]>,
    /// No-slip mDBC: the wall velocity the viscous term sees (English et al. 2022 apply the
    /// mirrored velocity to viscosity only; continuity keeps the wall's own velocity).
    visc_vel: Vec<[f32; 3]>,
    /// True while the particle order matches the positions (no move since the last sort).
    sorted: bool,
}

/// What one step did.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepReport {
    pub dt: f64,
    /// Pairs closer than 2h evaluated, each direction and each of the two force evaluations.
    pub pairs: u64,
    /// Particles removed at the start of the step for having left the domain.
    pub removed: usize,
}

impl Scratch {
    pub fn new(model: &Model) -> Self {
        Self {
            grid: Grid::new(model),
            ..Default::default()
        }
    }

    /// Sorts the particles by cell if they moved since the last sort; gauges call this before
    /// sampling so they see a current grid. Returns the particles dropped out of the domain.
    pub fn ensure_sorted(&mut self, state: &mut State) -> usize {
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
        self.bodies.clear();
        self.bodies.extend(
            self.walls
                .iter()
                .copied()
                .filter(|&i| p.kind[i as usize] == Kind::Body),
        );
        self.sorted = true;
        dropped
    }

    /// Approximate bytes held per particle by the state and this scratch.
    pub fn bytes_per_particle(&self, n: usize) -> f64 {
        let per = 24 + 12 + 4 + 1 + 4 // state arrays
            + 24 + 12 + 4 // predictor copies
            + std::mem::size_of::<Deriv>() + 4 // derivatives, pressure
            + std::mem::size_of::<Packed>() // packed neighbour data
            + 4 + 4; // cell index, permutation
        let fixed = self.grid.start.len() * 4;
        per as f64 + fixed as f64 / n.max(1) as f64
    }
}

fn refresh_boundary(
    model: &Model,
    stage: Stage,
    ghost: &[[f32; 3]],
    s: &mut Scratch,
    p: &mut Particles,
) {
    if let WallTreatment::Mdbc { no_slip, corrector } = model.walls {
        if stage == Stage::Corrector && !corrector {
            return;
        }
        mdbc::refresh_walls(
            model,
            ghost,
            &s.grid,
            p,
            &s.walls,
            &mut s.wall_buf,
            &mut s.visc_vel,
            no_slip,
        );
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

/// Advances `state` by one step. On an instability the state is put back to the start of the
/// step (the last good state) and the error says what happened.
pub fn step(model: &Model, state: &mut State, s: &mut Scratch) -> Result<StepReport, Instability> {
    step_with(model, state, s, None)
}

/// [`step`] with rigid bodies: `bodies` takes the fluid loads on the body particles and moves
/// them in the predictor and in the corrector, and may limit dt or refuse the step.
pub fn step_with(
    model: &Model,
    state: &mut State,
    s: &mut Scratch,
    mut bodies: Option<&mut dyn BodyMotion>,
) -> Result<StepReport, Instability> {
    let dt = state.dt_next;
    let t0 = state.time;
    let removed = s.ensure_sorted(state);
    let p = &mut state.particles;
    let n = p.len();
    s.pos_pre.clone_from(&p.pos);
    s.vel_pre.clone_from(&p.vel);
    s.rho_pre.clone_from(&p.rho);
    s.sorted = false;
    let rho0 = model.rho0() as f32;
    let dbc = model.walls == WallTreatment::Dbc;

    // Predictor.
    refresh_boundary(model, Stage::Predictor, ghosts(model, &bodies), s, p);
    equation_of_state(model, p, &mut s.press);
    pack(model, p, &s.press, &mut s.packed);
    interact(model, &s.grid, &s.packed, &s.visc_vel, &mut s.deriv);
    let (dt_p, pairs_p) = dt_estimate(model, p, &s.deriv);
    let half = (0.5 * dt) as f32;
    let half64 = 0.5 * dt;
    p.pos
        .par_iter_mut()
        .zip(p.vel.par_iter_mut())
        .zip(p.rho.par_iter_mut())
        .zip(s.deriv.par_iter().zip(p.kind.par_iter()))
        .with_min_len(2048)
        .for_each(|(((x, v), r), (d, &k))| match k {
            Kind::Fluid => {
                for c in 0..3 {
                    x[c] += half64 * v[c] as f64;
                    v[c] += half * d.ace[c];
                }
                *r += half * d.drho;
            }
            Kind::Wall | Kind::Body if dbc => *r = (*r + half * d.drho).max(rho0),
            Kind::Wall | Kind::Body | Kind::Buffer => {}
        });
    let fail = |e: BodyFailure| body_instability(model, e, t0 + dt, state.step + 1);
    if let Some(b) = bodies.as_deref_mut() {
        if let Err(e) = b.advance(Stage::Predictor, model, t0, dt, p, &s.bodies, &s.deriv) {
            b.rollback();
            restore(s, p);
            return Err(fail(e));
        }
    }

    // Corrector, from the state at n with the derivatives at n + 1/2.
    refresh_boundary(model, Stage::Corrector, ghosts(model, &bodies), s, p);
    equation_of_state(model, p, &mut s.press);
    pack(model, p, &s.press, &mut s.packed);
    interact(model, &s.grid, &s.packed, &s.visc_vel, &mut s.deriv);
    let (dt_c, pairs_c) = dt_estimate(model, p, &s.deriv);
    let dtf = dt as f32;
    p.pos
        .par_iter_mut()
        .zip(p.vel.par_iter_mut())
        .zip(p.rho.par_iter_mut())
        .zip(s.deriv.par_iter().zip(p.kind.par_iter()))
        .zip(
            s.pos_pre
                .par_iter()
                .zip(s.vel_pre.par_iter().zip(s.rho_pre.par_iter())),
        )
        .with_min_len(2048)
        .for_each(|((((x, v), r), (d, &k)), (x0, (v0, &r0)))| {
            // In f64: |ε| is often below f32's resolution near 2 in a still tank.
            let eps = -(d.drho as f64 / *r as f64) * dt;
            let rho_new = (r0 as f64 * (2.0 - eps) / (2.0 + eps)) as f32;
            match k {
                Kind::Fluid => {
                    for c in 0..3 {
                        let vn = v0[c] + dtf * d.ace[c];
                        x[c] = x0[c] + half64 * (v0[c] as f64 + vn as f64);
                        v[c] = vn;
                    }
                    *r = rho_new;
                }
                Kind::Wall | Kind::Body if dbc => *r = rho_new.max(rho0),
                Kind::Wall | Kind::Body | Kind::Buffer => {}
            }
        });
    debug_assert_eq!(p.len(), n);
    let mut dt_bodies = f64::INFINITY;
    if let Some(b) = bodies.as_deref_mut() {
        if let Err(e) = b.advance(Stage::Corrector, model, t0, dt, p, &s.bodies, &s.deriv) {
            b.rollback();
            restore(s, p);
            return Err(fail(e));
        }
        dt_bodies = b.dt_limit();
    }
    crate::damping::apply(&model.damping, dt, p);

    let report = StepReport {
        dt,
        pairs: pairs_p + pairs_c,
        removed,
    };
    let dt_next = dt_p.min(dt_c).min(dt_bodies);
    let time = state.time + dt;
    let failure = guard::check(model, p, time, state.step + 1)
        .err()
        .or_else(|| {
            (dt_next < model.guard.dt_min || !dt_next.is_finite()).then(|| {
                let i = fastest(&s.deriv, &p.kind);
                Instability {
                    kind: InstabilityKind::DtCollapse,
                    time,
                    step: state.step + 1,
                    particle_id: p.id[i],
                    position: p.pos[i],
                    value: dt_next,
                    limit: model.guard.dt_min,
                    vmax: guard::max_speed(p),
                    c0: model.c0(),
                    body: None,
                }
            })
        })
        .or_else(|| {
            let b = bodies.as_deref_mut()?;
            b.finish(model, time, p).err().map(fail)
        });
    if let Some(e) = failure {
        if let Some(b) = bodies {
            b.rollback();
        }
        restore(s, p);
        return Err(e);
    }
    state.time = time;
    state.step += 1;
    state.dt_next = dt_next;
    Ok(report)
}

/// Back to the last good state: the start of this step, still in the same order.
fn restore(s: &mut Scratch, p: &mut Particles) {
    p.pos.clone_from(&s.pos_pre);
    p.vel.clone_from(&s.vel_pre);
    p.rho.clone_from(&s.rho_pre);
    s.sorted = true;
}

fn ghosts<'a>(model: &'a Model, bodies: &'a Option<&mut dyn BodyMotion>) -> &'a [[f32; 3]] {
    match bodies {
        Some(b) => b.ghosts(),
        None => &model.ghost,
    }
}

fn body_instability(model: &Model, e: BodyFailure, time: f64, step: u64) -> Instability {
    Instability {
        kind: InstabilityKind::Body,
        time,
        step,
        particle_id: u32::MAX,
        position: e.position,
        value: e.value,
        limit: e.limit,
        vmax: 0.0,
        c0: model.c0(),
        body: Some(Box::new(e)),
    }
}

/// Index of the fluid particle with the largest acceleration.
fn fastest(d: &[Deriv], kind: &[Kind]) -> usize {
    let mut best = (0usize, -1.0f32);
    for (i, (d, &k)) in d.iter().zip(kind).enumerate() {
        let a2 = d.ace[0] * d.ace[0] + d.ace[1] * d.ace[1] + d.ace[2] * d.ace[2];
        if k == Kind::Fluid && (a2 > best.1 || a2.is_nan()) {
            best = (i, if a2.is_nan() { f32::INFINITY } else { a2 });
        }
    }
    best.0
}
