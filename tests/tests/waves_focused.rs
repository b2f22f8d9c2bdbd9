//! Validations b and e (reduced for CI): the paper's focused group T12NB3 (A = 0.098 m,
//! Tp = 1.2 s, h = 1 m, σ = 0.2898) made at an inlet 3 m upstream of the linear focus, in the
//! paper's flume (damping over the last 3 m), each run to 2.5 s after the focus.
//!
//! Reference: second-order (Sharma and Dean) theory of the group at x = 0, from the `waves`
//! crate; the velocity profile is compared at each record's own crest time.
//!
//! e. Driven by the theory as it is, the SPH group does not focus: at dp = 0.05 m its crest is
//! 29% low (measured), and halving dp from 0.1 m moves it only a little toward the theory
//! (docs/waves.md: the flume damps and slows the short components). Asserted: the finer run
//! is closer.
//!
//! b. The paper drove its inlet from a model focused iteratively; `study focus` does the
//! same for the SPH flume (spectral gain and phase per component, docs/waves.md). Two
//! corrections at dp = 0.05 m, and the tolerances on the best run: crest within 5%
//! and crest time within 0.05 s of the target (measured −3.1% and −0.04 s), and the u profile
//! at the crest within 10% of the theory's u_max at every point and in RMS (measured 5.6%
//! and 3.2%, the largest difference next to the bed; the profile gauge's corrected
//! interpolation reads the top point under the crest, where a Shepard average read 12% low).
//! The target is the uncorrected group, so the correction cannot tune the reference.

use scenarios::compare_waves::analyse;
use scenarios::study::focus::{study, Options};
use spindrift_tests::*;

#[test]
fn focused_group_convergence_and_iterative_focusing() {
    let scene = builtin("waves-focused-2d");
    let t = std::time::Instant::now();
    let (r, dir) = run_scene_dir(&scene, Some(0.1), Some(8.5), "focused-dp010");
    assert!(r.instability.is_none(), "{:?}", r.instability);
    assert_eq!(r.summary.open_boundaries.unwrap().closure_error, 0.0);
    let coarse = analyse(&dir).expect("analysis").focus.expect("focus gauge");
    println!(
        "dp = 0.1: crest {:+.1}%, time {:+.3} s, {:.0} s wall",
        100.0 * coarse.crest_error,
        coarse.time_error,
        t.elapsed().as_secs_f64()
    );

    let out = scratch_dir("focused-focus");
    let o = Options {
        dp: Some(0.05),
        iterations: 2,
        window: 2.5,
        relax: 1.0,
    };
    let its = study(&scene, &o, &out).expect("the focus study runs");
    print!(
        "{}",
        std::fs::read_to_string(out.join("focus.md")).unwrap_or_default()
    );
    let first = &its[0].focus;
    assert!(
        first.crest_error.abs() < coarse.crest_error.abs(),
        "dp 0.05 {first:?} against dp 0.1 {coarse:?}"
    );
    let best = its
        .iter()
        .min_by(|a, b| {
            a.focus
                .crest_error
                .abs()
                .total_cmp(&b.focus.crest_error.abs())
        })
        .unwrap();
    assert!(best.index > 0, "the correction did not help: {its:?}");
    assert!(best.focus.crest_error.abs() < 0.05, "{:?}", best.focus);
    assert!(best.focus.time_error.abs() <= 0.05, "{:?}", best.focus);
    let rep = analyse(&out.join(format!("iter_{}", best.index))).expect("analysis");
    let p = rep.profiles.first().expect("a profile at the crest");
    println!(
        "best iteration {}: profile max {:.1}%, RMS {:.1}%",
        best.index,
        100.0 * p.max_error,
        100.0 * p.rms_error
    );
    assert!(p.rms_error < 0.10, "{p:?}");
    assert!(p.max_error < 0.10, "{p:?}");
}
