//! Validations b and e (reduced for CI): the paper's focused group T12NB3 (A = 0.098 m,
//! Tp = 1.2 s, h = 1 m, σ = 0.2898) made at an inlet 3 m upstream of the linear focus, in the
//! paper's flume (damping over the last 3 m).
//!
//! Reference: second-order (Sharma and Dean) theory of the same group at x = 0, from the
//! `waves` crate, which drives the inlet; the velocity profile is compared at each record's
//! own crest time. The tolerances (crest within 5%, crest time within 0.05 s, u profile
//! within 10%) need the paper's resolution (A/dp ≈ 8 at dp = 0.0125 m); CI runs dp = 0.1 and
//! 0.05 m (A/dp = 1 and 2) in a flume shortened behind the focus (about 100 s on two cores),
//! so here it checks what those resolutions can honestly show: halving dp moves the crest
//! toward the theory (validation e; measured −42% at dp = 0.1 m, −29% at 0.05 m), and the
//! highest crest comes within 0.15 s of the theory's (measured +0.05 s and −0.11 s: the SPH
//! group focuses early, see docs/waves.md, so the 0.05 s is for the fine run). The measured errors are printed and reported in
//! docs/waves.md, with the dp = 0.025 m run of `waves-focused-2d`.

use scenarios::compare_waves::analyse;
use spindrift_tests::*;

#[test]
fn focused_group_crest_timing_and_convergence() {
    // The paper's flume shortened behind the focus (damping from x = 0 over 1.5 m instead of
    // 3 m) to keep CI near a minute and a half; the focus gauge sees no difference before the
    // crest, the damping zone's reflection cannot be back by t = 6.3 s.
    let mut scene = builtin("waves-focused-2d");
    scene.outlet.as_mut().unwrap().x = 1.5;
    let scenarios::scene::FluidBlock::Box { max, .. } = &mut scene.fluid[0];
    max[0] = 1.5;
    scene.damping[0].x1 = 1.5;
    let mut crest = vec![];
    for (dp, tag) in [(0.1, "focused-dp010"), (0.05, "focused-dp005")] {
        let t = std::time::Instant::now();
        let (r, dir) = run_scene_dir(&scene, Some(dp), Some(6.3), tag);
        assert!(r.instability.is_none(), "{:?}", r.instability);
        let rep = analyse(&dir).expect("analysis");
        println!("dp = {dp}: wall time {:.1} s", t.elapsed().as_secs_f64());
        print!("{}", scenarios::compare_waves::markdown(&rep));
        let f = rep.focus.expect("focus gauge");
        assert!(f.time_error.abs() <= 0.15, "{f:?}");
        crest.push(f.crest_error);
        assert_eq!(r.summary.open_boundaries.unwrap().closure_error, 0.0);
    }
    println!(
        "crest error: dp 0.1 {:+.3}, dp 0.05 {:+.3}",
        crest[0], crest[1]
    );
    assert!(crest[1].abs() < crest[0].abs(), "{crest:?}");
}
