//! The fluid load on a body, against Archimedes: a block held still under water feels its
//! displaced weight upward and nothing sideways. Also: a coupled run resumes bit for bit.
//!
//! Reference: Archimedes' principle, F_z = ρ0 g V (V the block's volume, the region its
//! particles fill). Tolerance 2% of ρ0 g V on the mean over the settled window: the
//! hydrostatic pressure a wall particle extrapolates is first-order accurate at a corner, and
//! four corners in 2-D (eight in 3-D) are a few particles of the block's surface; measured
//! errors are printed.

use scenarios::build::build;
use scenarios::checkpoint;
use scenarios::runner::{run, RunOptions};
use spindrift_tests::bodies::{mean, records};
use spindrift_tests::*;

fn archimedes(scene: &str, volume: f64, t0: f64) {
    let s = builtin(scene);
    let r = run_scene(&s, None, None, scene);
    assert!(r.instability.is_none(), "{:?}", r.instability);
    let rec = records(&r, "block");
    let t1 = s.end_time;
    let fz = mean(rec, t0, t1, |r| r.fluid.force.z);
    let fx = mean(rec, t0, t1, |r| r.fluid.force.x.abs());
    let fy = mean(rec, t0, t1, |r| r.fluid.force.y.abs());
    let want = 1000.0 * 9.81 * volume;
    let err = (fz - want) / want;
    println!(
        "{scene}: Fz = {fz:.3}, ρ0gV = {want:.3} ({:+.2}%), |Fx| {fx:.3}, |Fy| {fy:.3}",
        100.0 * err
    );
    assert!(err.abs() < 0.02, "buoyancy off by {:.2}%", 100.0 * err);
    assert!(
        fx < 0.01 * want && fy < 0.01 * want,
        "sideways load {fx} {fy}"
    );
}

#[test]
fn submerged_block_feels_its_displaced_weight_2d() {
    archimedes("archimedes-2d", 0.2 * 0.12, 0.3);
}

#[test]
fn submerged_block_feels_its_displaced_weight_3d() {
    archimedes("archimedes-3d", 0.16 * 0.16 * 0.16, 0.3);
}

#[test]
fn coupled_run_resumes_bit_for_bit() {
    let scene = builtin("floating-box-2d");
    let dp = Some(0.02);
    let opts = |tag: &str, until: f64| RunOptions {
        out: scratch_dir(tag),
        until: Some(until),
        vtk: false,
        progress: false,
    };
    let full = run(build(&scene, dp).unwrap(), None, &opts("bodies-full", 0.06)).unwrap();
    let first = opts("bodies-half", 0.03);
    let dir = first.out.clone();
    let half = run(build(&scene, dp).unwrap(), None, &first).unwrap();
    let bytes = std::fs::read(checkpoint::latest(&first.out).unwrap()).unwrap();
    let saved = checkpoint::decode(&bytes).unwrap();
    assert!(
        saved.bodies.is_some(),
        "the checkpoint holds the body graph"
    );
    assert_eq!(saved.state, half.state);
    let rest = run(
        build(&scene, dp).unwrap(),
        Some(saved),
        &RunOptions {
            until: Some(0.06),
            ..first
        },
    )
    .unwrap();
    assert!(rest.state == full.state, "resumed fluid state differs");
    let a = records(&full, "box").last().unwrap();
    let b = records(&rest, "box").last().unwrap();
    assert_eq!(a, b, "resumed body record differs");
    // The CSV continues where the checkpoint was taken, once per gauge time.
    let csv = std::fs::read_to_string(dir.join("bodies/box.csv")).unwrap();
    let times: Vec<f64> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect();
    assert!(
        times.windows(2).all(|w| w[1] > w[0]),
        "times increase: {times:?}"
    );
}
