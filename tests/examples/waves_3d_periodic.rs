//! Validation d (heavy, not in CI): the regular wave of validation a (h = 1 m, T = 1.2 s,
//! H = 0.12 m) in a 3-D flume 0.5 m wide, periodic across its width, against the same flume in
//! 2-D at the same dp. Reference: the 2-D run (a long-crested wave in a periodic flume is
//! two-dimensional, so any difference is the 3-D implementation's: periodic neighbours, the
//! buffer lattice across the width, mDBC in 3-D). Tolerance: wave height at x = L within 3% of
//! the 2-D height. dp = 0.05 m: 10 layers across the 0.5 m period (a spacing must divide the period, and
//! 4h ≤ 0.5 m allows up to 0.0556 m); the 3-D run holds about 30,000 particles for 12 s of
//! simulated time (hours on two cores).
//!
//! The scenes' h = coefh √d dp is 1.70 dp in 2-D and 2.08 dp in 3-D at the same coefh, and the
//! wave's loss depends on h/dp (docs/waves.md, "The knobs"), so the 2-D flume also runs with
//! coefh scaled by √(3/2): the same h as the 3-D run. And the same α is not the same
//! viscosity: in the continuum limit Monaghan's artificial viscosity is a kinematic viscosity
//! ν = α h c0 / (2(d + 2)) (Monaghan 2005, Rep. Prog. Phys. 68, 1703), α h c0 / 8 in 2-D and
//! α h c0 / 10 in 3-D, so a 2-D flume with the same h and 4/5 of α has the 3-D run's ν. That
//! run, the same continuum problem as the 3-D one, is the like-for-like reference and the one
//! the tolerance is checked against; the other two are reported.
//!
//! cargo run --release -p spindrift-tests --example waves_3d_periodic [DP] [2d | write DIR]
//! (`2d`: the three 2-D runs only, minutes. `write DIR`: write the four scenes at DP to DIR,
//! with checkpoints every 0.5 s, and run nothing, so that a long 3-D run can go through
//! `spindrift run DIR/waves-3d.json --out RUN` and continue with `spindrift run --resume RUN`;
//! `spindrift compare waves RUN3D --against RUN2D` then compares them gauge by gauge over the
//! same window.)

use scenarios::compare_pair::{against, markdown};
use scenarios::compare_waves::analyse;
use scenarios::scene::{Domain, FluidBlock, Wall};
use spindrift_tests::*;

/// Elevation gauges between the inlet and L (m); L itself is the scene's `eta_1L`.
const NEAR_GAUGES: [f64; 3] = [0.25, 0.5, 1.0];

fn flume(dim: u32, height: f64, dp: f64) -> scenarios::scene::Scene {
    let mut s = builtin("waves-regular-2d");
    let width = 0.5;
    // On the dp lattice: the fluid must reach the outlet plane exactly.
    let end = (5.05 / dp).round() * dp;
    s.dim = dim;
    // 12 s leaves 5 whole waves at L after the front; at 9 s there were 2, and the first of
    // them, the front's tail, is where 3-D and 2-D differ most (docs/waves.md, d).
    s.end_time = 12.0;
    let inlet = s.inlet.as_mut().unwrap();
    inlet.ramp = 1.2;
    if let scenarios::scene_open::WaveSpec::Regular { height: h, .. } = &mut inlet.wave {
        *h = height;
    }
    s.outlet.as_mut().unwrap().x = end;
    let FluidBlock::Box { max, .. } = &mut s.fluid[0];
    max[0] = end;
    max[1] = width;
    // The bed must hold the lowest particles' whole support (2h), or water leaks through it:
    // the first 3-D run here, on the 2-D scene's 0.15 m bed (2h = 0.23 m in 3-D at dp =
    // 0.0556 m), lost 24% of its water through the bed in 9 s. All three runs get the bed
    // of the 3-D h, the largest.
    let h = s.physics.coefh * 3f64.sqrt() * dp;
    let thickness = ((2.0 * h / dp) - 1e-9).ceil() * dp;
    let Wall::Box { min, max, .. } = &mut s.walls[0] else {
        unreachable!("the flume's bed is a box")
    };
    max[1] = width;
    min[2] = min[2].min(-thickness);
    let low = min[2];
    if let Some(d) = s.domain.as_mut() {
        d.min[2] = d.min[2].min(low - 2.0 * dp);
    }
    s.damping[0].x0 = 2.8;
    s.damping[0].x1 = end;
    // Gauges before L show where along the way 2-D and 3-D part: a gap that is there at
    // 0.25 m was made by the inlet, one that grows with x is lost in propagation.
    s.gauges.retain(|g| g.name() == "eta_1L");
    for x in NEAR_GAUGES {
        s.gauges.push(scenarios::scene::Gauge::Elevation {
            name: format!("eta_{:03.0}", 100.0 * x),
            x,
            y: 0.0,
            z_min: 0.6,
            z_max: 1.4,
        });
    }
    if dim == 3 {
        let d = s.domain.get_or_insert(Domain {
            min: [0.0; 3],
            max: [0.0; 3],
            periodic_x: false,
            periodic_y: true,
        });
        d.max[1] = width;
        d.periodic_y = true;
        if let Some(Wall::Box { dry_faces, .. }) = s.walls.first_mut() {
            dry_faces.extend(["-y".to_string(), "+y".to_string()]);
        }
        for g in &mut s.gauges {
            if let scenarios::scene::Gauge::Elevation { y, .. } = g {
                *y = 0.5 * width;
            }
        }
        // A wave in a periodic flume should be the same across its width; more gauges at L
        // show how far the particle surface lets one point stand for the width.
        let at_l = s
            .gauges
            .iter()
            .find_map(|g| match g {
                scenarios::scene::Gauge::Elevation { name, x, .. } if name == "eta_1L" => Some(*x),
                _ => None,
            })
            .expect("the scene's gauge at L");
        for f in [0.0, 0.25, 0.75] {
            s.gauges.push(scenarios::scene::Gauge::Elevation {
                name: format!("eta_1L_y{:03.0}", 1000.0 * f * width),
                x: at_l,
                y: f * width,
                z_min: 0.6,
                z_max: 1.4,
            });
        }
    }
    s
}

fn main() {
    let dp: f64 = std::env::args()
        .nth(1)
        .map_or(0.05, |a| a.parse().expect("DP is a number"));
    let only_2d = std::env::args().nth(2).as_deref() == Some("2d");
    let write_to = (std::env::args().nth(2).as_deref() == Some("write"))
        .then(|| std::path::PathBuf::from(std::env::args().nth(3).expect("write DIR")));
    let mut dirs = vec![];
    // (dimension, name suffix, whether the 2-D run takes the 3-D run's h, and its ν)
    for (dim, suffix, same_h, same_nu) in [
        (2, "", false, false),
        (2, "-same-h", true, false),
        (2, "-same-h-nu", true, true),
        (3, "", false, false),
    ] {
        if dim == 3 && only_2d {
            return;
        }
        let t = std::time::Instant::now();
        let tag = format!("waves-{dim}d{suffix}");
        let mut scene = flume(dim, 0.12, dp);
        if same_h {
            scene.physics.coefh *= 1.5f64.sqrt();
        }
        if same_nu {
            // ν = α h c0 / (2(d + 2)): (2 + 2)/(3 + 2) of α at the same h and c0.
            scene.physics.alpha *= 4.0 / 5.0;
        }
        if let Some(dir) = &write_to {
            scene.dp = dp;
            scene.name = tag.clone();
            scene.output.checkpoint_interval = 0.5;
            std::fs::create_dir_all(dir).expect("DIR");
            let path = dir.join(format!("{tag}.json"));
            let text = serde_json::to_string_pretty(&scene).expect("scenes serialise");
            std::fs::write(&path, text).expect("the scene is written");
            println!("wrote {}", path.display());
            continue;
        }
        let (r, dir) = run_scene_dir(&scene, Some(dp), None, &tag);
        assert!(r.instability.is_none(), "{:?}", r.instability);
        let rep = analyse(&dir).expect("analysis");
        println!("{tag}: {:.0} s wall", t.elapsed().as_secs_f64());
        for g in &rep.regular {
            println!(
                "  {} (x = {:.2} m): H = {:.4} m (first harmonic {:.4}) over {} waves, T = {:.4} s",
                g.gauge, g.x, g.height, g.height_harmonic, g.waves, g.period
            );
        }
        dirs.push((tag, dir));
    }
    if write_to.is_some() {
        return;
    }
    // Over the same window in both runs: heights over different windows would differ by the
    // waves one has and the other lacks.
    let run = &dirs[3];
    let mut at_l = vec![];
    for reference in &dirs[..3] {
        let rs = against(&run.1, &reference.1).expect("pair analysis");
        print!("{}", markdown(&run.0, &reference.0, &rs));
        let r = rs
            .iter()
            .find(|r| r.gauge == "eta_1L")
            .expect("the gauge at L");
        println!(
            "3-D against {} at L: {:+.2}% (first harmonic {:+.2}%)",
            reference.0,
            100.0 * r.height_difference,
            100.0 * r.harmonic_difference
        );
        at_l.push(r.height_difference);
    }
    let like = at_l[2];
    println!(
        "3-D against 2-D at the same h and ν: {:+.2}% (tolerance 3%)",
        100.0 * like
    );
    std::process::exit(if like.abs() <= 0.03 { 0 } else { 1 });
}
