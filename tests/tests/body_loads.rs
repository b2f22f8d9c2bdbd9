//! The fluid load on a body, against Archimedes: a block held still under water feels its
//! displaced weight upward and nothing sideways. Also: a coupled run resumes bit for bit.
//!
//! Reference: Archimedes' principle, F_z = ρ0 g V (V the block's volume, the region its
//! particles fill). Tolerance 2% of ρ0 g V on the mean over the settled window: the
//! hydrostatic pressure a wall particle extrapolates is first-order accurate at a corner, and
//! four corners in 2-D (eight in 3-D) are a few particles of the block's surface; measured
//! errors are printed.
//!
//! Load bands on a plate holding back still water, against hydrostatics: a band [a, b] of a
//! vertical wall feels ρ0 g ∫ (H − z) dz. An SPH body's load is spread over its particles
//! within the kernel's reach (2h) of the water; smoothing a linear distribution with a
//! symmetric kernel leaves it linear, so the bands away from the bed hold their share closely:
//! tolerance 1% on the bands from z = 0.1 to 0.3 m (measured within 0.2%). The band the
//! surface cuts (0.3–0.4 m) takes 3%: its reference load (H − 0.3)²/2 moves 5% per dp/4 of
//! surface height, the settled surface's uncertainty (measured +0.2%). The bottom band shares
//! the water in the corner with the bed, which is not part of the body (measured −4.8%,
//! tolerance 6%), and so does the whole (−2.1%, tolerance 3%).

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

/// A fixed plate holding back still water (depth H, water on one side), in five bands
/// 0.1 m tall: band [a, b] feels ρ0 g ∫ (H − z) dz over its wetted part.
#[test]
fn plate_bands_feel_the_hydrostatic_distribution_2d() {
    let s = scenarios::validate::parse(
        r#"{
      "format": 1, "name": "plate-bands-2d", "dim": 2, "dp": 0.01, "end_time": 0.6,
      "physics": { "eos": "tait", "coefsound": 20, "coefh": 1.5, "cfl": 0.2, "alpha": 0.02,
                   "diffusion": "fourtakas", "delta": 0.1, "walls": "mdbc" },
      "fluid": [{ "box": { "min": [0, 0, 0], "max": [0.5, 0, 0.4] } }],
      "walls": [{ "tank": { "min": [0, 0, 0], "max": [0.6, 0, 0.6], "layers": 5 } }],
      "bodies": [{
        "name": "plate",
        "shape": { "box": { "min": [0.5, 0, 0], "max": [0.54, 0, 0.5], "layers": 4 } },
        "mass": { "density": 2000 },
        "joint": "fixed",
        "load_bands": [0, 0.1, 0.2, 0.3, 0.4, 0.5]
      }],
      "output": { "vtk_interval": 0, "gauge_interval": 0.01 }
    }"#,
    )
    .expect("valid scene");
    let (r, dir) = run_scene_dir(&s, None, None, "plate-bands-2d");
    assert!(r.instability.is_none(), "{:?}", r.instability);
    let b = scenarios::body_bands::BandLoads::read(&dir, "plate").unwrap();
    let mean_fx = |k: usize| {
        let v: Vec<f64> = b
            .rows
            .iter()
            .filter(|row| row.0 >= 0.3)
            .map(|row| row.1[k][0])
            .collect();
        v.iter().sum::<f64>() / v.len() as f64
    };
    let (rho_g, depth) = (1000.0 * 9.81, 0.4);
    let wetted = |lo: f64, hi: f64| {
        let hi = hi.min(depth);
        rho_g * ((depth - lo).powi(2) - (depth - hi).max(0.0).powi(2)) / 2.0
    };
    let mut total = 0.0;
    let mut errs: Vec<f64> = vec![];
    for k in 0..5 {
        let (lo, hi) = (b.edges[k], b.edges[k + 1]);
        let (sph, want) = (mean_fx(k), wetted(lo, hi));
        total += sph;
        println!("band {lo:.1}–{hi:.1} m: Fx {sph:8.2} N/m, hydrostatic {want:8.2}");
        errs.push(sph / want - 1.0);
    }
    let whole = rho_g * depth * depth / 2.0;
    println!(
        "all bands {total:.2} N/m against ρ g H²/2 = {whole:.2} ({:+.2}%)",
        100.0 * (total / whole - 1.0)
    );
    for (k, tol) in [0.06, 0.01, 0.01, 0.03].into_iter().enumerate() {
        assert!(errs[k].abs() < tol, "band {k}: {:+.2}%", 100.0 * errs[k]);
    }
    assert!((total / whole - 1.0).abs() < 0.03);
    // The bands add up to the body's force.
    let fx = records(&r, "plate").last().unwrap().fluid.force.x;
    let last: f64 = b.rows.last().unwrap().1.iter().map(|f| f[0]).sum();
    assert!((last - fx).abs() < 1e-6 * fx.abs(), "{last} against {fx}");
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
