//! The regular wave of the 2-D flume (h = 1 m, T = 1.2 s, H = 0.12 m) in a 3-D flume 0.5 m
//! wide, periodic across its width, against the same flume in 2-D. Reference: the 2-D run (a
//! long-crested wave in a periodic flume is two-dimensional, so any difference is the 3-D
//! implementation's: periodic neighbours, the buffer lattice across the width, mDBC in 3-D).
//! The spacing must divide the 0.5 m period and 4h ≤ 0.5 m.
//!
//! The scenes' h = coefh √d dp is 1.70 dp in 2-D and 2.08 dp in 3-D at the same coefh, and the
//! wave's loss depends on h/dp (docs/waves.md), so the 2-D flume also runs with coefh scaled
//! by √(3/2): the same h as the 3-D run. And the same α is not the same viscosity: in the
//! continuum limit Monaghan's artificial viscosity is a kinematic viscosity ν = α h c0 /
//! (2(d + 2)) (Monaghan 2005, Rep. Prog. Phys. 68, 1703), α h c0 / 8 in 2-D and α h c0 / 10 in
//! 3-D, so a 2-D flume with the same h and 4/5 of α has the 3-D run's ν. That run, the same
//! continuum problem as the 3-D one, is the like-for-like reference the bound is checked
//! against; the other two are reported. Heights are compared gauge by gauge over the same
//! window in both runs.
//!
//! Full tier: dp = 0.0556 m (9 layers across the period; the 3-D run about 2 hours on two
//! cores), 12 s, all four flumes; bound 3% at x = L (measured −0.9%; the reference's own
//! scatter between realisations is ±1.2–1.3%). Fast tier: dp = 0.1 m in a flume 1 m wide (4h =
//! 0.83 m there) and damped from 0.75 m, CFL 0.4, 5 s (6 s gave the same +0.02%), the 3-D flume
//! and its like-for-like 2-D reference only; bound 3% at x = 0.5 m (`FAST` says why not
//! further).

use super::{completed, Case};
use crate::{builtin, run_scene_dir, Bound, CaseReport, Check, Tier};
use scenarios::scene::{Domain, FluidBlock, Wall};
use studies::compare_pair::{against, markdown};
use studies::compare_waves::analyse;

/// Elevation gauges between the inlet and L (m); L itself is the scene's `eta_1L`.
const NEAR_GAUGES: [f64; 3] = [0.25, 0.5, 1.0];

/// The flume's size: its periodic width, where its damping zone starts, and its outlet.
#[derive(Clone, Copy)]
pub struct Size {
    pub width: f64,
    pub damping_x0: f64,
    pub outlet_x: f64,
}

/// The flume of the full tier: 0.5 m wide, damped from 2.8 m to the outlet at 5.05 m.
pub const FULL: Size = Size {
    width: 0.5,
    damping_x0: 2.8,
    outlet_x: 5.05,
};

/// The fast tier's at dp 0.1 m, where 4h = 0.83 m: 1 m wide, damped from 0.75 m to 1.3 m;
/// the comparison is made at x = 0.5 m. The shorter damping zone reflects more, alike in both
/// flumes, so the comparison stays like for like. (In a flume damped from 2 m the 3-D wave
/// was +1.0% at 0.5 m and −9.1% at 1 m against the 2-D one: at 1.2 particles per wave height
/// the two part with distance, which the full tier's resolution does not.)
pub const FAST: Size = Size {
    width: 1.0,
    damping_x0: 0.75,
    outlet_x: 1.3,
};

/// The flume in `dim` dimensions at spacing `dp`, run to `until`.
pub fn flume(dim: u32, height: f64, dp: f64, until: f64, size: Size) -> scenarios::scene::Scene {
    let mut s = builtin("waves-regular-2d");
    let width = size.width;
    // On the dp lattice: the fluid must reach the outlet plane exactly.
    let end = (size.outlet_x / dp).round() * dp;
    s.dim = dim;
    // 12 s leaves 5 whole waves at L after the front; at 9 s there are 2, and the first of
    // them, the front's tail, is where 3-D and 2-D differ most (docs/waves.md, d).
    s.end_time = until;
    let inlet = s.inlet.as_mut().unwrap();
    inlet.ramp = 1.2;
    if let scenarios::scene_open::WaveSpec::Regular { height: h, .. } = &mut inlet.wave {
        *h = height;
    }
    s.outlet.as_mut().unwrap().x = end;
    let FluidBlock::Box { max, .. } = &mut s.fluid[0] else {
        unreachable!("the flume's fluid is a box")
    };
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
    // The inlet's buffer layers (and the bed under them) reach further upstream at a coarse dp.
    let reach = s.inlet.as_ref().map_or(0.0, |i| i.layers as f64 * dp);
    min[0] = min[0].min(-reach - dp);
    let low = min[2];
    if let Some(d) = s.domain.as_mut() {
        d.min[2] = d.min[2].min(low - 2.0 * dp);
        d.min[0] = d.min[0].min(-reach - 2.0 * dp);
    }
    s.damping[0].x0 = size.damping_x0;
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
    // A short flume ends before L: its gauges there would stand in no water.
    s.gauges.retain(|g| match g {
        scenarios::scene::Gauge::Elevation { x, .. } => *x < end,
        _ => true,
    });
    s
}

pub const CASE: Case = Case {
    name: "waves-3d-periodic",
    title: "3-D periodic flume against 2-D",
    reference: "the same wave in the 2-D flume at the same h and ν",
    page: "waves.md",
    fast:
        "dp 0.1 m, 1 m wide (10 layers), damped from 0.75 m, CFL 0.4, 5 s; H at 0.5 m within 3% of the like-for-like 2-D run (set after measurement)",
    full:
        "dp 0.0556 m (9 layers), 12 s, four flumes; H at L within 3% of the like-for-like 2-D run",
    run,
};

/// (name suffix, whether the 2-D run takes the 3-D run's h, and its ν)
pub const VARIANTS: [(u32, &str, bool, bool); 4] = [
    (2, "", false, false),
    (2, "-same-h", true, false),
    (2, "-same-h-nu", true, true),
    (3, "", false, false),
];

/// One of the four flumes (`VARIANTS`) at spacing `dp`, run to `until`, named for what it is.
pub fn variant(k: usize, dp: f64, until: f64, size: Size) -> scenarios::scene::Scene {
    let (dim, suffix, same_h, same_nu) = VARIANTS[k];
    let mut scene = flume(dim, 0.12, dp, until, size);
    scene.name = format!("waves-{dim}d{suffix}");
    if same_h {
        scene.physics.coefh *= 1.5f64.sqrt();
    }
    if same_nu {
        // ν = α h c0 / (2(d + 2)): (2 + 2)/(3 + 2) of α at the same h and c0.
        scene.physics.alpha *= 4.0 / 5.0;
    }
    scene
}

fn run(tier: Tier) -> CaseReport {
    let (dp, until, size, gauge) = tier.pick(
        (0.1, 5.0, FAST, "eta_050"),
        (0.5 / 9.0, 12.0, FULL, "eta_1L"),
    );
    let which: &[usize] = tier.pick(&[2, 3], &[0, 1, 2, 3]);
    let mut c = Check::new(
        CASE.name,
        tier,
        format!(
            "3-D flume {} m wide, damped from {} m, and 2-D references, dp {dp:.4} m, {until} s, compared at {gauge}",
            size.width, size.damping_x0
        ),
    );
    let mut dirs = vec![];
    for &k in which {
        let mut scene = variant(k, dp, until, size);
        super::fast_cfl(tier, &mut scene);
        let (r, dir) = run_scene_dir(&scene, Some(dp), None, &scene.name);
        if !completed(&mut c, &r) {
            return c.finish();
        }
        c.note(
            format!("{}: net change of water", scene.name),
            100.0 * r.summary.open_boundaries.map_or(f64::NAN, |b| b.net_change),
            "%",
        );
        dirs.push((scene.name.clone(), dir));
    }
    let (name3, dir3) = dirs.last().expect("the 3-D run").clone();
    for (name, dir) in &dirs[..dirs.len() - 1] {
        let rs = match against(&dir3, dir) {
            Ok(rs) => rs,
            Err(e) => {
                c.error(format!("{name3} against {name}: {e}"));
                continue;
            }
        };
        print!("{}", markdown(&name3, name, &rs));
        let Some(r) = rs.iter().find(|r| r.gauge == gauge) else {
            c.error(format!(
                "{name3} against {name}: no common waves at {gauge}"
            ));
            continue;
        };
        let bound = if name.ends_with("-same-h-nu") {
            Bound::Abs(3.0)
        } else {
            Bound::Report
        };
        c.figure(
            format!("H at {gauge}, 3-D against {name}"),
            100.0 * r.height_difference,
            "%",
            bound,
        );
        c.note(
            format!("first harmonic at {gauge}, 3-D against {name}"),
            100.0 * r.harmonic_difference,
            "%",
        );
    }
    if let Ok(rep) = analyse(&dir3) {
        for g in &rep.regular {
            c.note(
                format!(
                    "{name3} {} (x = {:.2} m): H over {} waves",
                    g.gauge, g.x, g.waves
                ),
                g.height,
                "m",
            );
        }
    }
    c.finish()
}
