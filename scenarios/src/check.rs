//! `spindrift check`: what a scene will cost, without running it.

use crate::build::Built;

/// Throughput used for the runtime estimate: the 2-D and 3-D `spindrift bench` medians per
/// thread on the development machine (docs/performance.md); an estimate, not a promise.
const PARTICLE_STEPS_PER_S_PER_THREAD_2D: f64 = 4.0e5;
const PARTICLE_STEPS_PER_S_PER_THREAD_3D: f64 = 8.0e4;

pub fn report(b: &Built, threads: usize) -> String {
    let m = &b.model;
    let n = b.state.particles.len();
    let dt = m.dt_initial();
    let steps = (b.scene.end_time / dt).ceil();
    let per_thread = if m.dim.n() == 2 {
        PARTICLE_STEPS_PER_S_PER_THREAD_2D
    } else {
        PARTICLE_STEPS_PER_S_PER_THREAD_3D
    };
    let secs = steps * n as f64 / (per_thread * threads.max(1) as f64);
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
    s
}
