//! A coupled fluid–body run resumes bit for bit: the checkpoint holds the body graph (rapier's
//! state) beside the particles. Reference: the continuous run. The same in both tiers.

use super::Case;
use crate::bodies::records;
use crate::{builtin, CaseReport, Check, Tier};
use scenarios::build::build;
use scenarios::checkpoint;
use scenarios::runner::{run, RunOptions};

pub const CASE: Case = Case {
    name: "coupled-restart",
    title: "Coupled run resumes bit for bit",
    reference: "the continuous run",
    page: "bodies.md",
    fast: "floating box 2-D dp 0.02 m, 0.03 + 0.03 s; identical state and body record",
    full: "the same",
    run: run_case,
};

fn run_case(tier: Tier) -> CaseReport {
    let mut c = Check::new(
        CASE.name,
        tier,
        "floating-box-2d, dp 0.02 m, to 0.06 s with a restart at 0.03 s",
    );
    let scene = builtin("floating-box-2d");
    let dp = Some(0.02);
    let opts = crate::scratch_options;
    let full = run(build(&scene, dp).unwrap(), None, &opts("bodies-full", 0.06)).unwrap();
    let first = opts("bodies-half", 0.03);
    let dir = first.out.clone();
    let half = run(build(&scene, dp).unwrap(), None, &first).unwrap();
    let bytes = std::fs::read(checkpoint::latest(&first.out).unwrap()).unwrap();
    let saved = checkpoint::decode(&bytes).unwrap();
    c.holds(
        "the checkpoint holds the body graph",
        saved.bodies.is_some(),
    );
    c.holds(
        "the checkpoint holds exactly the final state",
        saved.state == half.state,
    );
    let rest = run(
        build(&scene, dp).unwrap(),
        Some(saved),
        &RunOptions {
            until: Some(0.06),
            ..first
        },
    )
    .unwrap();
    c.holds("fluid state bit for bit", rest.state == full.state);
    let a = records(&full, "box").last().unwrap();
    let b = records(&rest, "box").last().unwrap();
    c.holds("body record bit for bit", a == b);
    // The CSV continues where the checkpoint was taken, once per gauge time.
    let csv = std::fs::read_to_string(dir.join("bodies/box.csv")).unwrap();
    let times: Vec<f64> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect();
    c.holds(
        "the body CSV's times increase across the restart",
        times.windows(2).all(|w| w[1] > w[0]),
    );
    c.finish()
}
