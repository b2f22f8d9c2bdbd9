//! Scene → `Model` and initial `State`.

use crate::geometry::{self, Generated};
use crate::scene::{DiffusionKind, EosKind, Gauge, Scene, Slip, WallKind};
use crate::validate::SceneError;
use sph_core::model::GuardLimits;
use sph_core::{
    Aabb, Diffusion, Dim, Eos, Kind, Model, Particles, State, Transducer, WallSlip, WallTreatment,
    Wendland,
};

/// A scene resolved at one particle spacing.
pub struct Built {
    pub scene: Scene,
    pub model: Model,
    pub state: State,
    pub n_fluid: usize,
    pub n_wall: usize,
    /// The wall particles each of the scene's walls made, in the scene's order.
    pub wall_counts: Vec<usize>,
    /// The particles of each body (ids after the walls'), in the scene's order.
    pub bodies: Vec<Vec<coupling::BodyParticle>>,
    /// The inlet and outlet, when the scene has any (already initialised in `state`).
    pub open: Option<sph_core::OpenBoundaries>,
    /// The custom joint types the scene's bodies may name (none unless the program adds them).
    pub joints: crate::joints::JointTypes,
}

impl Built {
    /// The height used for the speed of sound and the hydrostatic gauges.
    pub fn fluid_height(g: &Generated, dp: f64) -> f64 {
        let lo = g.fluid.iter().map(|x| x[2]).fold(f64::INFINITY, f64::min);
        let hi = g
            .fluid
            .iter()
            .map(|x| x[2])
            .fold(f64::NEG_INFINITY, f64::max);
        hi - lo + dp
    }
}

/// Resolves the scene at `dp` (the scene's own when None); refuses, before building, a
/// scene whose run would not fit in the memory available.
pub fn build(scene: &Scene, dp: Option<f64>) -> Result<Built, SceneError> {
    build_within(scene, dp, None)
}

/// [`build`] with a memory limit in bytes (None: the memory available).
pub fn build_within(
    scene: &Scene,
    dp: Option<f64>,
    max_memory: Option<f64>,
) -> Result<Built, SceneError> {
    let mut scene = scene.clone();
    if let Some(dp) = dp {
        scene.dp = dp;
        crate::validate::validate(&scene)?;
    }
    crate::estimate::Estimate::of(&scene).admit(max_memory)?;
    let dp = scene.dp;
    let g = geometry::generate(&scene, dp)?;
    if g.fluid.is_empty() {
        return Err(SceneError::Range {
            field: "fluid".into(),
            value: format!("{} blocks", scene.fluid.len()),
            allowed: "blocks that hold at least one particle at this dp".into(),
        });
    }
    let model = model(&scene, &g);
    check_periodic(&model)?;
    if scene.physics.walls == WallKind::Mdbc {
        crate::wall_support::check(&scene, &g, dp, model.h)?;
    }
    let (p, bodies) = particles(&scene, &g, &model)?;
    transducers_on_walls(&scene, &p)?;
    let mut state = State {
        time: 0.0,
        step: 0,
        dt_next: model.dt_initial(),
        particles: p,
        removed_out_of_domain: 0,
        first_removal_time: None,
        open: Default::default(),
    };
    let open = open_boundaries(&scene, &model, &mut state)?;
    Ok(Built {
        open,
        n_fluid: g.fluid.len(),
        n_wall: g.walls.len(),
        wall_counts: g.wall_spans.iter().map(|r| r.len()).collect(),
        bodies,
        scene,
        model,
        state,
        joints: Default::default(),
    })
}

/// The model of a scene at its dp: smoothing length, speed of sound, the equation of state,
/// the wall treatment, the domain and the guard's limits.
fn model(scene: &Scene, g: &Generated) -> Model {
    let dp = scene.dp;
    let dim = if scene.dim == 2 { Dim::Two } else { Dim::Three };
    let ph = &scene.physics;
    let h = ph.smoothing_length(scene.dim, dp);
    let c0 = ph.sound_speed(Built::fluid_height(g, dp));
    let eos = match ph.eos {
        EosKind::Linear => Eos::Linear { rho0: ph.rho0, c0 },
        EosKind::Tait => Eos::Tait {
            rho0: ph.rho0,
            c0,
            gamma: ph.gamma,
        },
    };
    let diffusion = match ph.diffusion {
        DiffusionKind::None => Diffusion::None,
        _ if ph.delta == 0.0 => Diffusion::None,
        DiffusionKind::Molteni => Diffusion::MolteniColagrossi { delta: ph.delta },
        DiffusionKind::Fourtakas => Diffusion::Fourtakas { delta: ph.delta },
    };
    let walls = match ph.walls {
        WallKind::Dbc => WallTreatment::Dbc,
        WallKind::Mdbc => WallTreatment::Mdbc {
            slip: match ph.mdbc_slip {
                Slip::NoSlip => WallSlip::NoSlip,
                Slip::FreeSlip | Slip::WallLaw => WallSlip::FreeSlip,
                Slip::WallVelocity => WallSlip::WallVelocity,
            },
            corrector: ph.mdbc_corrector,
        },
    };
    let domain = match &scene.domain {
        Some(d) => Aabb {
            min: d.min,
            max: d.max,
        },
        None => crate::inflow::grow_domain(scene, default_domain(g, h, dim), dp, h),
    };
    let periodic = scene.periodic();
    let mut model = Model {
        dim,
        dp,
        h,
        kernel: Wendland::new(h, dim.n()),
        eos,
        mass: ph.rho0 * dp.powi(dim.n() as i32),
        gravity: ph.gravity,
        alpha: ph.alpha,
        nu: ph.nu,
        diffusion,
        walls,
        cfl: ph.cfl,
        domain,
        periodic,
        guard: GuardLimits {
            rho_min: ph.rho_min_ratio * ph.rho0,
            rho_max: ph.rho_max_ratio * ph.rho0,
            dt_min: 0.0,
        },
        damping: scene
            .damping
            .iter()
            .map(|z| sph_core::DampingZone {
                x0: z.x0,
                x1: z.x1,
                beta: z.beta,
                vertical_only: z.vertical_only,
            })
            .collect(),
        wall_law: (ph.walls == WallKind::Mdbc && ph.mdbc_slip == Slip::WallLaw).then_some(
            sph_core::WallLaw {
                roughness: ph.wall_roughness,
                nu: ph.wall_nu,
            },
        ),
        ghost: g
            .walls
            .iter()
            .chain(g.bodies.iter().flatten())
            .map(|w| w.ghost)
            .collect(),
    };
    model.guard.dt_min = ph.dt_min_ratio * model.dt_initial();
    model
}

/// A periodic axis must close the particle lattice across its seam and hold two kernel
/// supports.
fn check_periodic(model: &Model) -> Result<(), SceneError> {
    let (domain, periodic, dp, h) = (model.domain, model.periodic, model.dp, model.h);
    for k in 0..2 {
        if periodic[k] {
            let ext = domain.max[k] - domain.min[k];
            // The particle lattice must close across the seam: a length that is not a whole
            // number of spacings leaves a wider gap there, and a coarse bed leaks through it.
            let layers = ext / dp;
            if (layers - layers.round()).abs() > 1e-4 * layers.max(1.0) {
                let n = layers.floor().max(1.0);
                return Err(SceneError::Range {
                    field: "dp".into(),
                    value: format!("{dp}"),
                    allowed: format!(
                        "a spacing that divides the periodic length {ext} m along {} into whole layers, e.g. {:.6} ({} layers) or {:.6} ({})",
                        ["x", "y"][k],
                        ext / (n + 1.0),
                        n + 1.0,
                        ext / n,
                        n
                    ),
                });
            }
            // Two kernel supports: then at most one periodic image of a neighbour lies
            // within reach, which the neighbour search relies on.
            if ext < 2.0 * 2.0 * h {
                return Err(SceneError::Range {
                    field: format!("domain.max[{k}]"),
                    value: format!("{}", domain.max[k]),
                    allowed: format!("a periodic length of at least 4h = {:.4} m", 4.0 * h),
                });
            }
        }
    }
    Ok(())
}

/// The wall, body and fluid particles (ids in that order), and each body's particles with
/// their reference positions.
#[allow(clippy::type_complexity)]
fn particles(
    scene: &Scene,
    g: &Generated,
    model: &Model,
) -> Result<(Particles, Vec<Vec<coupling::BodyParticle>>), SceneError> {
    let (ph, dp, eos, gabs) = (&scene.physics, scene.dp, model.eos, scene.physics.g_abs());
    let mut p = Particles::default();
    for (i, w) in g.walls.iter().enumerate() {
        p.push(w.pos, [0.0; 3], ph.rho0 as f32, Kind::Wall, i as u32);
    }
    let mut bodies = vec![];
    let mut next_id = g.walls.len() as u32;
    for (b, parts) in g.bodies.iter().enumerate() {
        if parts.is_empty() {
            return Err(SceneError::Range {
                field: format!("bodies[{b}].shape"),
                value: "no particles".into(),
                allowed: format!("a shape that holds at least one particle at dp = {dp}"),
            });
        }
        let mut list = vec![];
        for w in parts {
            p.push(w.pos, [0.0; 3], ph.rho0 as f32, Kind::Body, next_id);
            list.push(coupling::BodyParticle {
                id: next_id,
                reference: w.pos,
                ghost: w.ghost,
            });
            next_id += 1;
        }
        bodies.push(list);
    }
    for (i, (x, top)) in g.fluid.iter().zip(&g.fluid_top).enumerate() {
        let rho = if ph.hydrostatic_init {
            eos.density(ph.rho0 * gabs * (top - x[2]).max(0.0))
        } else {
            ph.rho0
        };
        p.push(*x, [0.0; 3], rho as f32, Kind::Fluid, next_id + i as u32);
    }
    Ok((p, bodies))
}

/// Each wall-pressure gauge sits on a wetted surface: a wall or body particle lies within dp
/// of the point dp/2 behind it (where the surface's first layer is).
fn transducers_on_walls(scene: &Scene, p: &Particles) -> Result<(), SceneError> {
    let dp = scene.dp;
    for (i, g) in scene.gauges.iter().enumerate() {
        let Gauge::WallPressure { at, normal, .. } = g else {
            continue;
        };
        let n = Transducer::new(*at, *normal, 0.0, scene.dim == 3, dp).normal;
        let behind: [f64; 3] = [0, 1, 2].map(|c| at[c] - 0.5 * dp * n[c]);
        let nearest = (0..p.len())
            .filter(|&j| matches!(p.kind[j], Kind::Wall | Kind::Body))
            .map(|j| {
                (0..3)
                    .map(|c| (p.pos[j][c] - behind[c]).powi(2))
                    .sum::<f64>()
            })
            .fold(f64::INFINITY, f64::min)
            .sqrt();
        if nearest > dp {
            return Err(SceneError::Range {
                field: format!("gauges[{i}].wall_pressure.at"),
                value: format!("{at:?} (the nearest wall particle {nearest:.4} m from dp/2 behind it)"),
                allowed: format!(
                    "a point on a wall's wetted surface with `normal` into the fluid: a wall particle within dp = {dp} m of the point dp/2 behind it"
                ),
            });
        }
    }
    Ok(())
}

/// The inlet and outlet zones of the scene, initialised in `state`; None without any.
fn open_boundaries(
    scene: &Scene,
    model: &Model,
    state: &mut State,
) -> Result<Option<sph_core::OpenBoundaries>, SceneError> {
    let dp = scene.dp;
    let zones = crate::inflow::zones(scene, model)?;
    crate::inflow::check_lattice(&zones, &state.particles, dp)?;
    let open = if zones.is_empty() {
        None
    } else {
        let ob = sph_core::OpenBoundaries::new(model, zones).map_err(|e| SceneError::Range {
            field: "inlet/outlet".into(),
            value: e,
            allowed: "zones inside the domain (give a larger `domain`)".into(),
        })?;
        ob.init(model, state);
        Some(ob)
    };
    Ok(open)
}

fn default_domain(g: &Generated, h: f64, dim: Dim) -> Aabb {
    let mut min = [f64::INFINITY; 3];
    let mut max = [f64::NEG_INFINITY; 3];
    let boundary = g.walls.iter().chain(g.bodies.iter().flatten());
    for x in g.fluid.iter().chain(boundary.map(|w| &w.pos)) {
        for k in 0..3 {
            min[k] = min[k].min(x[k]);
            max[k] = max[k].max(x[k]);
        }
    }
    let height = max[2] - min[2];
    for k in 0..3 {
        min[k] -= 2.0 * h;
        max[k] += 2.0 * h;
    }
    max[2] += height;
    if dim == Dim::Two {
        min[1] = 0.0;
        max[1] = 0.0;
    }
    Aabb { min, max }
}

#[cfg(test)]
mod tests {
    use sph_core::{step, Compute, Cpu};

    /// A wall-pressure gauge must sit on a wall: the impact scene's P1 builds, and the same
    /// gauge moved 0.3 m into the water is refused naming its field.
    #[test]
    fn a_transducer_off_every_wall_is_refused() {
        let mut scene = crate::builtin::resolve("dambreak-impact-2d").unwrap();
        super::build(&scene, Some(0.02)).unwrap();
        for g in scene.gauges.iter_mut() {
            if let crate::scene::Gauge::WallPressure { name, at, .. } = g {
                if name == "P1" {
                    at[0] -= 0.3;
                }
            }
        }
        let e = super::build(&scene, Some(0.02))
            .err()
            .expect("refused")
            .to_string();
        assert!(
            e.contains("wall_pressure.at") && e.contains("wetted surface"),
            "{e}"
        );
    }

    /// With `mdbc_corrector` off the corrector reuses the predictor's wall values, so one step
    /// leaves the walls exactly as a refresh of the state at its start sets them; with it on
    /// they hold the half step's values, which differ once the water moves.
    #[test]
    fn mdbc_corrector_decides_which_wall_values_a_step_leaves() {
        let mut scene = crate::builtin::resolve("dambreak-2d").unwrap();
        for corrector in [false, true] {
            scene.physics.mdbc_corrector = corrector;
            let b = super::build(&scene, Some(0.04)).unwrap();
            let (model, mut state) = (b.model, b.state);
            let mut s = Cpu::new(&model);
            // Ten steps first, so the column is falling and the walls feel it.
            for _ in 0..10 {
                step(&model, &mut state, &mut s, None).unwrap();
            }
            s.sort(&model, &mut state);
            let walls: Vec<u32> = (0..state.particles.len() as u32)
                .filter(|&i| state.particles.kind[i as usize].is_boundary())
                .collect();
            let mut at_start = state.particles.clone();
            let mut cols = sph_core::columns::Columns::default();
            cols.fill_motion(&model, &at_start);
            cols.fill_sources(&model, &at_start);
            sph_core::mdbc::refresh_walls(
                &model,
                &model.ghost,
                s.grid(),
                &cols,
                &mut at_start,
                &walls,
                &mut vec![],
                &mut vec![],
                sph_core::WallSlip::NoSlip,
                sph_core::mdbc::Sums::Lanes(sph_core::Isa::detect()),
            );
            step(&model, &mut state, &mut s, None).unwrap();
            let changed = walls
                .iter()
                .filter(|&&w| state.particles.rho[w as usize] != at_start.rho[w as usize])
                .count();
            if corrector {
                assert!(changed >= 10, "{changed} of {}", walls.len());
            } else {
                assert_eq!(changed, 0, "of {} walls", walls.len());
            }
        }
    }
}
