//! `spindrift check`: what a scene will cost, without running it.

use crate::build::Built;
use crate::estimate::Estimate;
use crate::scene::Scene;

/// Scenes above this many particles (by the estimate) are reported from the estimate alone:
/// building them to count takes longer than a check should (about a second per 2e6).
pub const BUILD_TO_COUNT: u128 = 2_000_000;

/// The report of a scene too large to build for a check: counts and memory from the
/// geometry, h, c0 and the first dt from the physics.
pub fn report_estimate(scene: &Scene, e: &Estimate, threads: usize) -> String {
    let (ph, dp, dim) = (&scene.physics, scene.dp, scene.dim);
    let h = ph.smoothing_length(dim, dp);
    let (lo, hi) = scene
        .fluid
        .iter()
        .filter_map(|b| b.bounds(dim))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |a, (min, max)| {
            (a.0.min(min[2]), a.1.max(max[2]))
        });
    let c0 = ph.sound_speed(hi - lo);
    let dt = ph.cfl * h / c0;
    let steps = (scene.end_time / dt).ceil();
    let secs = runtime_s(steps, e.particles as f64, dim, threads);
    let mut s = String::new();
    s += &format!("scene: {}\n", scene.name);
    s += &format!("dim: {dim}\n");
    s += &format!("dp: {dp} m\n");
    s += &format!("h: {h:.6} m ({:.3} dp)\n", h / dp);
    s += &format!("c0: {c0:.3} m/s\n");
    s += &estimate_lines(e);
    s += &format!("first_dt: {dt:.4e} s\n");
    s += &format!("end_time: {} s\n", scene.end_time);
    s += &format!("steps_estimate: {steps:.0} (at the first dt; impacts shorten dt)\n");
    s += &format!("memory_estimate: {}\n", crate::estimate::bytes(e.bytes));
    s += &format!("runtime_estimate: {secs:.3e} s on {threads} threads\n");
    s += &format!(
        "note: counted from the geometry (above {BUILD_TO_COUNT} particles the scene is not built \
         for a check; fluid inside obstacles is included)\n"
    );
    s
}

/// Each item's particles by the estimate, and the total.
fn estimate_lines(e: &Estimate) -> String {
    let mut s = String::new();
    for p in &e.parts {
        s += &format!(
            "estimate_{}: {:.4e} particles\n",
            p.field, p.particles as f64
        );
    }
    s += &format!("particles_estimate: {:.4e}\n", e.particles as f64);
    s += &format!("grid_cells_estimate: {:.4e}\n", e.cells);
    s
}

/// Throughput used for the runtime estimate: the 2-D and 3-D `spindrift bench` medians per
/// thread on the development machine (docs/performance.md); an estimate, not a promise.
const PARTICLE_STEPS_PER_S_PER_THREAD_2D: f64 = 4.0e5;
const PARTICLE_STEPS_PER_S_PER_THREAD_3D: f64 = 8.0e4;

/// Seconds for `steps` steps of `n` particles at the bench's throughput per thread.
fn runtime_s(steps: f64, n: f64, dim: u32, threads: usize) -> f64 {
    let per_thread = if dim == 2 {
        PARTICLE_STEPS_PER_S_PER_THREAD_2D
    } else {
        PARTICLE_STEPS_PER_S_PER_THREAD_3D
    };
    steps * n / (per_thread * threads.max(1) as f64)
}

pub fn report(b: &Built, threads: usize) -> String {
    let m = &b.model;
    let n = b.state.particles.len();
    let dt = m.dt_initial();
    let steps = (b.scene.end_time / dt).ceil();
    let secs = runtime_s(steps, n as f64, m.dim.n() as u32, threads);
    let bytes = sph_core::Compute::bytes_per_particle(&sph_core::Cpu::new(m), n) * n as f64;
    let mut s = String::new();
    s += &format!("scene: {}\n", b.scene.name);
    s += &format!("dim: {}\n", b.scene.dim);
    s += &format!("dp: {} m\n", m.dp);
    s += &format!("h: {:.6} m ({:.3} dp)\n", m.h, m.h / m.dp);
    s += &format!("c0: {:.3} m/s\n", m.c0());
    s += &format!("particles_fluid: {}\n", b.n_fluid);
    s += &format!("particles_wall: {}\n", b.n_wall);
    for (body, parts) in b.scene.bodies.iter().zip(&b.bodies) {
        s += &format!("particles_body_{}: {}\n", body.name, parts.len());
    }
    s += &meshes(b);
    if matches!(m.walls, sph_core::WallTreatment::Mdbc { .. }) {
        let layers = crate::wall_support::layers_needed(m.h, m.dim.n(), m.dp);
        s += &format!(
            "wall_layers_needed: {layers} ({:.4} m; mDBC walls thinner than this are refused)\n",
            layers as f64 * m.dp
        );
    }
    s += &format!("particles_total: {n}\n");
    s += &format!("first_dt: {dt:.4e} s\n");
    s += &format!("end_time: {} s\n", b.scene.end_time);
    s += &format!("steps_estimate: {steps:.0} (at the first dt; impacts shorten dt)\n");
    s += &format!("memory_estimate: {:.1} MiB\n", bytes / (1024.0 * 1024.0));
    s += &format!("runtime_estimate: {secs:.0} s on {threads} threads\n");
    for a in crate::advice::advice(&b.scene) {
        s += &format!("advice: {a}\n");
    }
    s
}

/// One line per mesh shape: its file, triangles, particles and layers.
fn meshes(b: &Built) -> String {
    let walls = b.scene.walls.iter().enumerate();
    let walls = walls.map(|(i, w)| (format!("walls[{i}]"), w, b.wall_counts[i], None));
    let bodies = b.scene.bodies.iter().zip(&b.bodies);
    let bodies = bodies.map(|(body, p)| {
        let contact = body.contact.map(|c| c.pieces);
        (format!("body {}", body.name), &body.shape, p.len(), contact)
    });
    let mut s = String::new();
    for (what, w, n, contact) in walls.chain(bodies) {
        let crate::scene::Wall::Mesh(m) = w else {
            continue;
        };
        let Ok(p) = crate::mesh::Placed::of(m, b.scene.dim) else {
            continue;
        };
        let kind = if m.solid { "solid" } else { "sheet" };
        let layers = m
            .layers
            .map_or("filled".to_string(), |l| format!("{l} layers"));
        s += &format!(
            "mesh {what}: {} ({} triangles, {:.3}..{:.3} m × {:.3}..{:.3} m × {:.3}..{:.3} m), {kind}, {layers}: {n} particles\n",
            m.path,
            p.faces.len(),
            p.min[0],
            p.max[0],
            p.min[1],
            p.max[1],
            p.min[2],
            p.max[2]
        );
        if let Some(c) =
            contact.and_then(|mode| crate::contact::mesh_body_pieces(m, &b.scene, mode))
        {
            s += &format!("  touches walls and bodies through {}\n", c.describe());
        }
    }
    s
}
