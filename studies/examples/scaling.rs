//! Time per particle-step from about 1e4 to 1e6 particles, 2-D and 3-D: the bench cases
//! re-resolved at finer dp. Writes `scaling.csv` and `scaling.png` into the given folder.
//!
//! cargo run --release -p studies --example scaling -- docs/figures

use scenarios::simulation::Simulation;
use std::io::Write;
use std::time::Instant;
use studies::plot::{lines, Series};

fn main() {
    let out = std::path::PathBuf::from(std::env::args().nth(1).unwrap_or_else(|| ".".into()));
    std::fs::create_dir_all(&out).unwrap();
    let mut csv = std::fs::File::create(out.join("scaling.csv")).unwrap();
    writeln!(
        csv,
        "case,dp_m,particles,steps,wall_s,ns_per_particle_step,particle_steps_per_s"
    )
    .unwrap();
    let mut curves: Vec<(String, Vec<(f64, f64)>)> = vec![];
    for (case, dps) in [
        ("bench-2d", vec![0.014, 0.007, 0.0035, 0.002, 0.0014]),
        ("bench-3d", vec![0.025, 0.016, 0.01, 0.0065, 0.0048]),
    ] {
        let scene = scenarios::validate::parse(scenarios::builtin::get(case).unwrap()).unwrap();
        let mut pts = vec![];
        for dp in dps {
            let mut b = scenarios::build::build(&scene, Some(dp)).unwrap();
            let n = b.state.particles.len();
            let mut sim = Simulation::of(&mut b).unwrap();
            // Enough steps for about 2e7 particle-steps, at least 5.
            let steps = ((2e7 / n as f64) as u64).clamp(5, 400);
            for _ in 0..3 {
                sim.step().unwrap();
            }
            let t0 = Instant::now();
            for _ in 0..steps {
                sim.step().unwrap();
            }
            let wall = t0.elapsed().as_secs_f64();
            let ns = wall * 1e9 / (steps as f64 * n as f64);
            println!("{case} dp {dp}: {n} particles, {steps} steps, {wall:.2} s, {ns:.0} ns per particle-step");
            writeln!(
                csv,
                "{case},{dp},{n},{steps},{wall:.4},{ns:.1},{:.4e}",
                1e9 / ns
            )
            .unwrap();
            pts.push(((n as f64).log10(), ns));
        }
        curves.push((case.to_string(), pts));
    }
    let series: Vec<Series> = curves.iter().map(|(l, p)| Series::line(l, p)).collect();
    lines(
        &out.join("scaling.png"),
        "Time per particle-step against problem size",
        "log10(particles)",
        "ns per particle-step",
        &series,
    )
    .unwrap();
}
