//! Checkpoint and restart: a run to 2T and a run to T resumed to 2T end in the same state,
//! bit for bit. The interactions gather per particle in a fixed neighbour order and every
//! reduction (max, sums of integers) is order-independent, so this holds for any thread count.

use scenarios::build::build;
use scenarios::checkpoint;
use scenarios::runner::{run, RunOptions};
use spindrift_tests::*;

#[test]
fn resumed_run_matches_continuous_run_bit_for_bit() {
    let scene = builtin("dambreak-column-2d");
    let dp = Some(0.146 / 15.0);
    let opts = |tag: &str, until: f64| RunOptions {
        out: scratch_dir(tag),
        until: Some(until),
        vtk: false,
        progress: false,
    };
    let full = run(build(&scene, dp).unwrap(), None, &opts("restart-full", 0.1)).unwrap();
    let first = opts("restart-half", 0.05);
    let half = run(build(&scene, dp).unwrap(), None, &first).unwrap();
    assert!(half.state.time >= 0.05 && half.state.time < 0.1);
    let bytes =
        std::fs::read(checkpoint::latest(&first.out).expect("a checkpoint at the end")).unwrap();
    let resumed_from = checkpoint::decode(&bytes).unwrap();
    assert_eq!(
        resumed_from.state, half.state,
        "the checkpoint holds exactly the final state"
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
    assert_eq!(rest.state.step, full.state.step);
    // The resumed summary counts the whole run: its steps from t = 0, and the first
    // segment's wall time up to its checkpoint (recorded to the millisecond; the segment's
    // own summary also counts the file writing after it) on top of its own.
    let s = &rest.summary;
    assert_eq!(s.steps_total, full.summary.steps);
    assert_eq!(s.steps + half.summary.steps, full.summary.steps);
    let both = half.summary.wall_time_s + s.wall_time_s;
    assert!(
        s.wall_time_total_s <= both + 2e-3
            && s.wall_time_total_s > s.wall_time_s + 0.5 * half.summary.wall_time_s,
        "{} against {} + {}",
        s.wall_time_total_s,
        half.summary.wall_time_s,
        s.wall_time_s
    );
    assert_eq!(s.run_wall_time_s(), s.wall_time_total_s);
    assert_eq!(rest.state.time.to_bits(), full.state.time.to_bits());
    assert!(
        rest.state == full.state,
        "resumed state differs from the continuous run"
    );
    let f = series(&full, "front");
    let tail: Vec<_> = f
        .iter()
        .filter(|p| p.0 > half.state.time)
        .cloned()
        .collect();
    assert_eq!(
        series(&rest, "front"),
        &tail,
        "gauge samples after the restart differ"
    );
}
