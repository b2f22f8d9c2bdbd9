//! Checkpoint and restart with open boundaries: the buffer phases, ids and the mass balance
//! live in `State` and the checkpoint, so a run to 2T and a run to T resumed to 2T end in the
//! same state bit for bit (reference: the continuous run), with the same balance.

use scenarios::build::build;
use scenarios::checkpoint;
use scenarios::runner::{run, RunOptions};
use spindrift_tests::*;

#[test]
fn open_boundary_run_resumes_bit_for_bit() {
    let scene = builtin("waves-focused-2d");
    let dp = Some(0.1);
    let opts = |tag: &str, until: f64| RunOptions {
        out: scratch_dir(tag),
        until: Some(until),
        vtk: false,
        progress: false,
    };
    let full = run(build(&scene, dp).unwrap(), None, &opts("open-full", 4.0)).unwrap();
    let first = opts("open-half", 2.0);
    run(build(&scene, dp).unwrap(), None, &first).unwrap();
    let bytes = std::fs::read(checkpoint::latest(&first.out).expect("a checkpoint")).unwrap();
    let resumed_from = checkpoint::decode(&bytes).unwrap();
    assert!(!resumed_from.state.open.phase.is_empty());
    let rest = run(
        build(&scene, dp).unwrap(),
        Some(resumed_from),
        &RunOptions {
            until: Some(4.0),
            ..first
        },
    )
    .unwrap();
    assert!(rest.state == full.state, "resumed state differs");
    assert_eq!(rest.summary.open_boundaries, full.summary.open_boundaries);
    let b = full.summary.open_boundaries.unwrap();
    println!("{b:?}");
    assert!(
        b.created > 0 || b.removed > 0,
        "the group moves water through the planes"
    );
}
