//! The energy watch never stops a run because the water moves on its own.
//!
//! Two 2-D scenes:
//! - a light block (0.2 m square, 10 kg/m³) hinged at its centre on a 3.7 Hz spring,
//!   swinging in the air 0.4 m above the 1 × 2 m column of `dambreak-2d` while the column
//!   collapses below it. It
//!   touches no water, so its swing is the analytic one, f = √(k/I)/2π with k = (2πf)²I, and the
//!   run must reach its end. The water's own energy rises here by more than the previous watch
//!   (fluid plus bodies against the bodies' initial energy plus Σ m|g|dp) allowed: that watch
//!   stopped this run;
//! - a vertical flap (6 cm thick, 2,000 kg/m³) hinged at its foot at x = 0.40 m on a 4 Hz spring in the tank
//!   of `dambreak-column-2d`, struck by the surge: it must run to its end with the energy made
//!   at its interface well inside the watch's limit.
//!
//! The whole-system energy rise is reported beside the previous watch's limit for both.
//!
//! Both bodies are thicker than the kernel's reach 2h, so the watch judges them (checked: a
//! thinner body is not judged, with a warning in the summary). A 4 cm flap at dp 0.0146 m
//! (2.7 dp, under 2h) booked a quarter of its limit with no instability: the water on both
//! faces loads the same particles.

use super::Case;
use crate::bodies::{period, records, up_crossings};
use crate::{Bound, CaseReport, Check, Tier};
use scenarios::build::build;
use scenarios::observe::{Observer, Progressed};
use scenarios::runner::run_observed;
use scenarios::scene::{Body, BodyMass, Joint, Scene, Wall};
use scenarios::simulation::Simulation;

pub const CASE: Case = Case {
    name: "watch-moving-water",
    title: "Energy watch with water moving on its own",
    reference: "a spring-hinged block's analytic frequency √(k/I)/2π; the watch's contract",
    page: "bodies.md",
    fast: "block in air: dp 0.04 m, 0.6 s, 3.7 Hz ± 0.5%; flap struck by the surge: dp 0.01 m, 0.4 s, runs",
    full: "block: dp 0.02 m, 2 s; flap: dp 0.0073 m (the dam-break case's), 1.5 s; the same bounds",
    run,
};

const BLOCK_HZ: f64 = 3.7;

/// The whole-system energy the previous watch judged: its largest rise over the start, and
/// that watch's limit (the bodies' kinetic and spring energy plus Σ m|g|dp, taken at the
/// first step).
#[derive(Default)]
struct SystemEnergy {
    start: Option<f64>,
    rise: f64,
    limit: f64,
    /// The watch's own limit for the (one) body.
    tolerance: f64,
    steps: u64,
}

impl Observer for SystemEnergy {
    fn stepped(&mut self, sim: &Simulation, _: &Progressed) {
        self.steps += 1;
        if !self.steps.is_multiple_of(10) {
            return;
        }
        let Some(c) = sim.bodies() else { return };
        let g = c.graph();
        let m = sim.model();
        let b = g.energy();
        let e = coupling::fluid_energy(m, &sim.state().particles) + b.total();
        if self.start.is_none() {
            let lift: f64 = g.body_ids().map(|k| g.mass(k).mass).sum::<f64>() * m.g_abs() * m.dp;
            self.limit = b.kinetic + b.elastic + lift;
            self.tolerance = c.watch().tolerances[0];
        }
        let e0 = *self.start.get_or_insert(e);
        self.rise = self.rise.max(e - e0);
    }
}

fn hinged(name: &str, shape: Wall, point: [f64; 3], hz: f64, density: f64, angle: f64) -> Body {
    let mut b: Body = serde_json::from_value(serde_json::json!({
        "name": name,
        "shape": { "box": { "min": [0, 0, 0], "max": [0.1, 0, 0.1] } },
        "mass": { "density": density },
        "joint": { "free": {} }
    }))
    .expect("a body spec");
    b.shape = shape;
    b.mass = BodyMass::Density(density);
    b.joint = Joint::Hinge {
        point,
        axis: [0.0, 1.0, 0.0],
        stiffness: None,
        frequency: Some(hz),
        damping: 0.0,
        initial_angle: angle,
    };
    b
}

fn block_scene() -> Scene {
    let mut s = crate::builtin("dambreak-2d");
    // 0.2 m square, 0.4 m above the 2 m column's top: dry while the column falls away; wider
    // than the kernel's reach (2h = 0.17 m at dp 0.04 m), so the watch judges it.
    let shape = Wall::Box {
        min: [0.1, 0.0, 2.4],
        max: [0.3, 0.0, 2.6],
        layers: None,
        dry_faces: vec![],
    };
    s.bodies = vec![hinged(
        "block",
        shape,
        [0.2, 0.0, 2.5],
        BLOCK_HZ,
        10.0,
        0.05,
    )];
    s
}

fn flap_scene() -> Scene {
    let mut s = crate::builtin("dambreak-column-2d");
    // 6 cm thick (2h is 4.2 cm at dp 0.01 m), 16 cm tall, 2 cm above the bed, in the surge's
    // path.
    let shape = Wall::Box {
        min: [0.37, 0.0, 0.02],
        max: [0.43, 0.0, 0.18],
        layers: None,
        dry_faces: vec![],
    };
    s.bodies = vec![hinged("flap", shape, [0.40, 0.0, 0.03], 4.0, 2000.0, 0.0)];
    s
}

struct Outcome {
    result: scenarios::runner::RunResult,
    system_rise: f64,
    old_limit: f64,
    tolerance: f64,
}

fn run_one(scene: &Scene, dp: f64, until: f64, tag: &str) -> Outcome {
    let built = build(scene, Some(dp)).expect("scene builds");
    let mut energy = SystemEnergy::default();
    let opts = crate::scratch_options(tag, until);
    let result = run_observed(built, None, &opts, &mut [&mut energy]).expect("run I/O");
    Outcome {
        result,
        system_rise: energy.rise,
        old_limit: energy.limit,
        tolerance: energy.tolerance,
    }
}

fn runs_to_end(c: &mut Check, label: &str, o: &Outcome, until: f64) {
    if let Some(e) = &o.result.instability {
        c.error(format!("{label}: stopped: {e}"));
        return;
    }
    let p = &o.result.state.particles;
    let finite = p.pos.iter().all(|x| x.iter().all(|v| v.is_finite()));
    c.holds(
        format!("{label}: runs to {until} s with a finite state"),
        o.result.state.time >= until - 1e-9 && finite,
    );
    let b = &o.result.summary.bodies[0];
    c.holds(
        format!("{label}: judged by the watch (thicker than 2h)"),
        !o.result
            .summary
            .warnings
            .iter()
            .any(|w| w.contains("does not judge")),
    );
    c.figure(
        format!("{label}: energy made at the interface, share of the watch's limit"),
        b.energy_gain_max / o.tolerance,
        "",
        Bound::AtMost(0.25),
    );
    c.figure(
        format!(
            "{label}: whole-system energy rise over the previous watch's limit ({:.3e} J/m)",
            o.old_limit
        ),
        o.system_rise / o.old_limit,
        "",
        Bound::Report,
    );
}

fn run(tier: Tier) -> CaseReport {
    let mut c = Check::new(
        CASE.name,
        tier,
        "2-D dam breaks with a hinged body in the air and in the surge's path".to_string(),
    );
    let until = tier.pick(0.6, 2.0);
    let block = run_one(&block_scene(), tier.pick(0.04, 0.02), until, "watch-block");
    runs_to_end(&mut c, "block in air", &block, until);
    if block.result.instability.is_none() {
        let rec = records(&block.result, "block");
        let angle: Vec<(f64, f64)> = rec.iter().map(|r| (r.time, r.angle)).collect();
        let f = period(&up_crossings(&angle, 0.0, 0.0)).map_or(0.0, |t| 1.0 / t);
        c.figure(
            "block in air: swing frequency against √(k/I)/2π",
            f / BLOCK_HZ - 1.0,
            "",
            Bound::Abs(0.005),
        );
    }
    let until = tier.pick(0.4, 1.5);
    let flap = run_one(&flap_scene(), tier.pick(0.01, 0.0073), until, "watch-flap");
    runs_to_end(&mut c, "flap struck by the surge", &flap, until);
    if flap.result.instability.is_none() {
        let rec = records(&flap.result, "flap");
        let peak = rec.iter().map(|r| r.angle.abs()).fold(0.0, f64::max);
        c.figure(
            "flap struck by the surge: largest angle (rad)",
            peak,
            "rad",
            Bound::AtLeast(1e-3),
        );
    }
    c.finish()
}
