//! `spindrift bench`: the standard throughput cases of the performance issue (the cases
//! DualSPHysics was measured on), timed over a fixed number of steps after a warm-up.

use crate::build::build;
use crate::simulation::Simulation;
use std::time::Instant;

pub struct BenchResult {
    pub case: String,
    pub particles: usize,
    pub steps: u64,
    pub wall_s: f64,
    pub particle_steps_per_s: f64,
    pub interactions_per_s: f64,
    pub bytes_per_particle: f64,
    pub backend: String,
}

impl BenchResult {
    /// `key: value` lines, as the foundation issue asks.
    pub fn print(&self) {
        println!("case: {}", self.case);
        println!("backend: {}", self.backend);
        println!("threads: {}", rayon::current_num_threads());
        println!("particles: {}", self.particles);
        println!("steps: {}", self.steps);
        println!("wall_s: {:.4}", self.wall_s);
        println!("particle_steps_per_s: {:.4e}", self.particle_steps_per_s);
        println!("interactions_per_s: {:.4e}", self.interactions_per_s);
        println!("bytes_per_particle: {:.1}", self.bytes_per_particle);
    }
}

/// `steps` steps of the built-in `case` after `warmup`, on `backend`, at the case's spacing or
/// re-resolved at `dp`.
pub fn bench(
    case: &str,
    warmup: u64,
    steps: u64,
    backend: crate::scene::BackendKind,
    dp: Option<f64>,
) -> Result<BenchResult, String> {
    let text = crate::builtin::get(case).ok_or_else(|| format!("no built-in bench case {case}"))?;
    let mut scene = crate::validate::parse(text).map_err(|e| e.to_string())?;
    scene.physics.backend = backend;
    let mut b = build(&scene, dp).map_err(|e| e.to_string())?;
    let mut sim = Simulation::of(&mut b).map_err(|e| e.to_string())?;
    for _ in 0..warmup {
        sim.step().map_err(|e| e.to_string())?;
    }
    let t0 = Instant::now();
    let (mut ps, mut pairs) = (0u128, 0u128);
    for _ in 0..steps {
        let n = sim.state().particles.len();
        let r = sim.step().map_err(|e| e.to_string())?;
        ps += n as u128;
        pairs += r.pairs as u128;
    }
    let wall = t0.elapsed().as_secs_f64();
    Ok(BenchResult {
        case: case.to_string(),
        particles: sim.state().particles.len(),
        steps,
        wall_s: wall,
        particle_steps_per_s: ps as f64 / wall,
        interactions_per_s: pairs as f64 / wall,
        bytes_per_particle: sim.bytes_per_particle(),
        backend: sim.backend(),
    })
}
