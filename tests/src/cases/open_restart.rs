//! Checkpoint and restart with open boundaries: the buffer phases, ids and the mass balance
//! live in `State` and the checkpoint, so a run to 2T and a run to T resumed to 2T end in the
//! same state bit for bit (reference: the continuous run), with the same balance. Both tiers
//! restart at 2 s of a 4 s run (by 2 s the planes have neither created nor removed a particle).

use super::Case;
use crate::{builtin, Bound, CaseReport, Check, Tier};
use scenarios::build::build;
use scenarios::checkpoint;
use scenarios::runner::{run, RunOptions};

pub const CASE: Case = Case {
    name: "open-restart",
    title: "Open-boundary run resumes bit for bit",
    reference: "the continuous run",
    page: "waves.md",
    fast: "focused flume dp 0.1 m, CFL 0.4, 2 + 2 s; identical state and books",
    full: "focused flume dp 0.1 m, CFL 0.2, 2 + 2 s; the same",
    run: run_case,
};

fn run_case(tier: Tier) -> CaseReport {
    let t = 2.0;
    let mut c = Check::new(
        CASE.name,
        tier,
        format!(
            "waves-focused-2d, dp 0.1 m, to {} s with a restart at {t} s",
            2.0 * t
        ),
    );
    let mut scene = builtin("waves-focused-2d");
    super::fast_cfl(tier, &mut scene);
    let dp = Some(0.1);
    let opts = crate::scratch_options;
    let full = run(
        build(&scene, dp).unwrap(),
        None,
        &opts("open-full", 2.0 * t),
    )
    .unwrap();
    let first = opts("open-half", t);
    run(build(&scene, dp).unwrap(), None, &first).unwrap();
    let bytes = std::fs::read(checkpoint::latest(&first.out).expect("a checkpoint")).unwrap();
    let resumed_from = checkpoint::decode(&bytes).unwrap();
    c.holds(
        "the checkpoint holds the buffers' phases",
        !resumed_from.state.open.phase.is_empty(),
    );
    let rest = run(
        build(&scene, dp).unwrap(),
        Some(resumed_from),
        &RunOptions {
            until: Some(2.0 * t),
            ..first
        },
    )
    .unwrap();
    c.holds("state bit for bit", rest.state == full.state);
    c.holds(
        "mass books identical",
        rest.summary.open_boundaries == full.summary.open_boundaries,
    );
    let b = full.summary.open_boundaries.expect("books");
    c.figure(
        "particles the planes created and removed (the group moves water)",
        (b.created + b.removed) as f64,
        "",
        Bound::AtLeast(1.0),
    );
    c.finish()
}
