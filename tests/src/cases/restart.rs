//! Checkpoint and restart: a run to 2T and a run to T resumed to 2T end in the same state,
//! bit for bit. The interactions gather per particle in a fixed neighbour order and every
//! reduction (max, sums of integers) is order-independent, so this holds for any thread count.
//! Reference: the continuous run. The same in both tiers (seconds).

use super::Case;
use crate::{builtin, series, Bound, CaseReport, Check, Tier};
use scenarios::build::build;
use scenarios::checkpoint;
use scenarios::runner::{run, RunOptions};

pub const CASE: Case = Case {
    name: "restart",
    title: "Checkpoint and restart, bit for bit",
    reference: "the continuous run",
    page: "validation.md",
    fast: "dam break L/dp 15, 0.05 + 0.05 s; identical state, steps, gauge samples",
    full: "the same",
    run: run_case,
};

fn run_case(tier: Tier) -> CaseReport {
    let mut c = Check::new(
        CASE.name,
        tier,
        "dambreak-column-2d, L/dp 15, to 0.1 s with a restart at 0.05 s",
    );
    let scene = builtin("dambreak-column-2d");
    let dp = Some(0.146 / 15.0);
    let opts = crate::scratch_options;
    let full = run(build(&scene, dp).unwrap(), None, &opts("restart-full", 0.1)).unwrap();
    let first = opts("restart-half", 0.05);
    let half = run(build(&scene, dp).unwrap(), None, &first).unwrap();
    c.holds(
        "the first segment stops in [0.05, 0.1) s",
        half.state.time >= 0.05 && half.state.time < 0.1,
    );
    let bytes =
        std::fs::read(checkpoint::latest(&first.out).expect("a checkpoint at the end")).unwrap();
    let resumed_from = checkpoint::decode(&bytes).unwrap();
    c.holds(
        "the checkpoint holds exactly the final state",
        resumed_from.state == half.state,
    );
    let rest = run(
        build(&scene, dp).unwrap(),
        Some(resumed_from),
        &RunOptions {
            until: Some(0.1),
            ..first
        },
    )
    .unwrap();
    c.figure(
        "steps of the resumed run less the continuous one",
        rest.state.step as f64 - full.state.step as f64,
        "",
        Bound::Exact(0.0),
    );
    // The resumed summary counts the whole run: its steps from t = 0, and the first
    // segment's wall time up to its checkpoint (recorded to the millisecond; the segment's
    // own summary also counts the file writing after it) on top of its own.
    let s = &rest.summary;
    c.holds(
        "the resumed summary counts the whole run's steps",
        s.steps_total == full.summary.steps && s.steps + half.summary.steps == full.summary.steps,
    );
    let both = half.summary.wall_time_s + s.wall_time_s;
    c.holds(
        "the resumed summary's total wall time is both segments'",
        s.wall_time_total_s <= both + 2e-3
            && s.wall_time_total_s > s.wall_time_s + 0.5 * half.summary.wall_time_s
            && s.run_wall_time_s() == s.wall_time_total_s,
    );
    c.holds(
        "time bit for bit",
        rest.state.time.to_bits() == full.state.time.to_bits(),
    );
    c.holds("state bit for bit", rest.state == full.state);
    let f = series(&full, "front");
    let tail: Vec<_> = f
        .iter()
        .filter(|p| p.0 > half.state.time)
        .cloned()
        .collect();
    c.holds(
        "gauge samples after the restart identical",
        series(&rest, "front") == &tail,
    );
    c.finish()
}
