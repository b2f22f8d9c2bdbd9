//! Soak: a small 3-D tank of still water with mDBC walls, run for a million steps, stays still,
//! hydrostatic, inside its walls and whole.
//!
//! What a long run must not do, and could only show after many steps: f32 round-off piling up
//! in the positions, a slow leak of particles through a wall or a corner, a density drift from
//! the diffusion term, a spurious current that grows, the surface creeping up or down.
//! References and bounds:
//! - stillness: the pressure at mid-depth, averaged over the last tenth of the run, within 1%
//!   of its average over the first tenth (after 0.5 s of settling); its distance from
//!   hydrostatics p = ρ0 g (H − z) is reported, not bounded: the tank is only 5 dp deep, and a
//!   lattice's pressure reads as if the surface stood dp/2 above the top particles' row plus
//!   their half spacing, +21% at mid-depth here (the 2-D still-water case, 20–25 dp deep,
//!   holds 2%);
//! - no particle lost or outside the tank (exact);
//! - the surface, from an elevation gauge at the centre, moves by less than dp/4 between the
//!   first tenth of the run and the last;
//! - the largest fluid speed at the end below 1% of √(gH);
//! - resident memory flat: the process's resident set at the end within 8 MB of what it was a
//!   tenth into the run (the gauge records kept in memory grow by about 2 MB over the full
//!   tier); reported only in the fast tier, whose process runs other cases alongside.
//!
//! Fast tier: 2,000 steps; full tier: 1,000,000 steps (about two hours on two cores).

use super::{completed, pct, Case};
use crate::{series, Bound, CaseReport, Check, Tier};
use scenarios::build::build;
use scenarios::observe::{Observer, Progressed};
use scenarios::scene::Scene;
use scenarios::simulation::Simulation;

pub const CASE: Case = Case {
    name: "soak",
    title: "A million steps of still water in 3-D",
    reference: "still water stays still: its pressure, surface and particles; hydrostatics reported",
    page: "validation.md",
    fast: "0.1 m cube of water at dp 0.02 m, mDBC, 2,000 steps; pressure drift 1%, level dp/4, speed 1% √(gH), none lost",
    full: "the same tank, 1,000,000 steps; the same bounds",
    run,
};

const DP: f64 = 0.02;
const H: f64 = 0.1;
const SIDE: f64 = 0.1;

fn scene() -> Scene {
    let text = serde_json::json!({
        "format": 1, "name": "soak-3d", "dim": 3, "dp": DP, "end_time": 1.0,
        "physics": { "eos": "tait", "coefsound": 20, "coefh": 1.2, "cfl": 0.2, "alpha": 0.1,
                     "diffusion": "fourtakas", "delta": 0.1, "walls": "mdbc" },
        "fluid": [{ "box": { "min": [0, 0, 0], "max": [SIDE, SIDE, H] } }],
        "walls": [{ "tank": { "min": [0, 0, 0], "max": [SIDE, SIDE, H + 2.0 * DP], "layers": 4 } }],
        "gauges": [
            { "pressure": { "name": "p_mid", "at": [0.5 * SIDE, 0.5 * SIDE, 0.5 * H] } },
            { "elevation": { "name": "eta", "x": 0.5 * SIDE, "y": 0.5 * SIDE,
                             "z_min": 0.0, "z_max": H + 2.0 * DP } }
        ],
        "output": { "gauge_interval": 0.01 }
    });
    scenarios::validate::parse(&text.to_string()).expect("the soak scene is valid")
}

/// The process's resident set (MB), from /proc (None elsewhere).
fn resident_mb() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmRSS:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb / 1024.0)
}

/// The resident set a tenth into the run and at its end.
struct Resident {
    at_tenth: u64,
    steps: u64,
    tenth: Option<f64>,
}

impl Observer for Resident {
    fn stepped(&mut self, _: &Simulation, _: &Progressed) {
        self.steps += 1;
        if self.steps == self.at_tenth {
            self.tenth = resident_mb();
        }
    }
}

fn mean_over(s: &scenarios::runner::Series, t0: f64, t1: f64) -> f64 {
    let v: Vec<f64> = s
        .iter()
        .filter(|p| p.0 >= t0 && p.0 <= t1)
        .map(|p| p.1[0])
        .collect();
    v.iter().sum::<f64>() / v.len().max(1) as f64
}

fn run(tier: Tier) -> CaseReport {
    let steps = tier.pick(2_000u64, 1_000_000);
    let s = scene();
    let built = build(&s, None).expect("builds");
    // The time step of a still tank hardly changes: the first one sets the end time, and the
    // step count reached is checked.
    let until = steps as f64 * built.state.dt_next;
    let n_fluid = built.n_fluid;
    let mut c = Check::new(
        CASE.name,
        tier,
        format!(
            "3-D tank {SIDE} m square, {H} m of water, dp {DP} m, {} particles, {steps} steps ({until:.2} s)",
            built.state.particles.len()
        ),
    );
    let opts = crate::scratch_options("soak", until * 1.001);
    let mut resident = Resident {
        at_tenth: steps / 10,
        steps: 0,
        tenth: None,
    };
    let r =
        scenarios::runner::run_observed(built, None, &opts, &mut [&mut resident]).expect("run I/O");
    let grown = resident
        .tenth
        .zip(resident_mb())
        .map_or(f64::NAN, |(a, b)| b - a);
    if !completed(&mut c, &r) {
        return c.finish();
    }
    c.figure(
        "steps taken",
        r.state.step as f64,
        "",
        Bound::AtLeast(steps as f64),
    );
    let p = &r.state.particles;
    let fluid: Vec<usize> = (0..p.len())
        .filter(|&i| p.kind[i] == sph_core::Kind::Fluid)
        .collect();
    c.figure(
        "fluid particles lost",
        (n_fluid - fluid.len()) as f64,
        "",
        Bound::Exact(0.0),
    );
    let outside = fluid
        .iter()
        .filter(|&&i| {
            let x = p.pos[i];
            !(0..3).all(|k| x[k] > 0.0) || x[0] >= SIDE || x[1] >= SIDE
        })
        .count();
    c.figure(
        "fluid particles outside the tank",
        outside as f64,
        "",
        Bound::Exact(0.0),
    );
    let t_end = r.state.time;
    let last = (0.9 * t_end, t_end);
    let first = (0.5, 0.5 + 0.1 * t_end);
    let p_mid = series(&r, "p_mid");
    let (p_first, p_last) = (
        mean_over(p_mid, first.0, first.1),
        mean_over(p_mid, last.0, last.1),
    );
    c.figure(
        "p at mid-depth, last tenth against first tenth",
        pct(p_last, p_first),
        "%",
        Bound::Abs(1.0),
    );
    c.figure(
        "p at mid-depth against ρ0 g (H − z), last tenth",
        pct(p_last, 1000.0 * 9.81 * 0.5 * H),
        "%",
        Bound::Report,
    );
    let eta = series(&r, "eta");
    let drift = mean_over(eta, last.0, last.1) - mean_over(eta, first.0, first.1);
    c.figure(
        "surface level, last tenth minus first tenth",
        drift / DP,
        "dp",
        Bound::Abs(0.25),
    );
    c.figure(
        "resident memory at the end minus a tenth into the run",
        grown,
        "MB",
        tier.pick(Bound::Report, Bound::AtMost(8.0)),
    );
    c.figure(
        "largest fluid speed at the end / √(gH)",
        100.0 * sph_core::guard::max_speed(p) / (9.81 * H).sqrt(),
        "%",
        Bound::AtMost(1.0),
    );
    c.finish()
}
