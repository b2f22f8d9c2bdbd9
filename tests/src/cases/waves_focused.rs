//! The paper's focused group T12NB3 (A = 0.098 m, Tp = 1.2 s, h = 1 m, σ = 0.2898) made at an
//! inlet 3 m upstream of the linear focus, in the paper's flume (damping over the last 3 m),
//! each run to 2.5 s after the focus.
//!
//! Reference: second-order (Sharma and Dean) theory of the group at x = 0, from the `waves`
//! crate; the velocity profile is compared at each record's own crest time.
//!
//! Driven by the theory as it is, the SPH group does not focus: it is damped and slowed
//! (docs/waves.md), less so as dp falls. The paper drove its inlet from a model focused
//! iteratively; `study focus` does the same for the SPH flume (spectral gain and phase per
//! component). The target is the uncorrected group, so the correction cannot tune the
//! reference.
//!
//! Full tier: the group at dp 0.1 m, then `study focus` at dp 0.05 m with two corrections.
//! Bounds: the dp 0.05 m group closer to the theory than the dp 0.1 m one (convergence), a
//! correction helps, and the tolerances on the best run: crest within 5% and crest
//! time within 0.05 s of the target (measured −3.1% and −0.04 s), and the u profile at the
//! crest within 10% of the theory's u_max at every point and in RMS (measured 5.6% and 3.2%).
//! Fast tier: `study focus` at dp 0.1 m and CFL 0.4 with one correction: it must take at least a third
//! off the crest's error (measured −46.6% to −26.6%), leave the crest within 35% and the time
//! within 0.1 s (bounds set after measurement; at two particles per crest height one
//! correction does not reach the target); the profile is reported.

use super::{completed, Case};
use crate::{builtin, run_scene_dir, scratch_dir, Bound, CaseReport, Check, Tier};
use studies::compare_waves::analyse;
use studies::focus::{study, Options};

pub const CASE: Case = Case {
    name: "waves-focused",
    title: "Focused group T12NB3 and iterative focusing",
    reference: "second-order (Sharma–Dean) theory of the group at the focus",
    page: "waves.md",
    fast: "study focus at dp 0.1 m, CFL 0.4, one correction; a third off the crest error, crest within 35%, time 0.1 s (set after measurement)",
    full: "dp 0.1 m, then study focus at dp 0.05 m, two corrections; finer closer, crest 5%, time 0.05 s, profile 10%",
    run,
};

fn run(tier: Tier) -> CaseReport {
    let mut c = Check::new(
        CASE.name,
        tier,
        tier.pick(
            "waves-focused-2d, study focus at dp 0.1 m, 1 correction",
            "waves-focused-2d at dp 0.1 m, study focus at dp 0.05 m, 2 corrections",
        ),
    );
    let mut scene = builtin("waves-focused-2d");
    super::fast_cfl(tier, &mut scene);
    let coarse = if tier == Tier::Full {
        let (r, dir) = run_scene_dir(&scene, Some(0.1), Some(8.5), "focused-dp010");
        if !completed(&mut c, &r) {
            return c.finish();
        }
        let f = analyse(&dir).ok().and_then(|a| a.focus);
        let Some(f) = f else {
            c.error("dp 0.1 m: no focus gauge analysed");
            return c.finish();
        };
        c.note(
            "dp 0.1 m, uncorrected: crest error",
            100.0 * f.crest_error,
            "%",
        );
        Some(f)
    } else {
        None
    };
    let out = scratch_dir("focused-focus");
    let dp = tier.pick(0.1, 0.05);
    let o = Options {
        dp: Some(dp),
        iterations: tier.pick(1, 2),
        window: 2.5,
        relax: 1.0,
    };
    let its = match study(&scene, &o, &out) {
        Ok(its) => its,
        Err(e) => {
            c.error(format!("study focus: {e}"));
            return c.finish();
        }
    };
    for it in &its {
        c.note(
            format!("dp {dp} m, iteration {}: crest error", it.index),
            100.0 * it.focus.crest_error,
            "%",
        );
        c.note(
            format!("dp {dp} m, iteration {}: crest time error", it.index),
            it.focus.time_error,
            "s",
        );
    }
    let first = &its[0].focus;
    if let Some(coarse) = coarse {
        c.figure(
            "uncorrected |crest error|: dp 0.05 m less dp 0.1 m",
            100.0 * (first.crest_error.abs() - coarse.crest_error.abs()),
            "points",
            Bound::AtMost(0.0),
        );
    }
    let best = its
        .iter()
        .min_by(|a, b| {
            a.focus
                .crest_error
                .abs()
                .total_cmp(&b.focus.crest_error.abs())
        })
        .expect("at least one iteration");
    c.figure(
        "iteration with the best crest (0 = uncorrected)",
        best.index as f64,
        "",
        Bound::AtLeast(1.0),
    );
    if tier == Tier::Fast {
        c.figure(
            "best iteration's |crest error| / the uncorrected one's",
            best.focus.crest_error.abs() / first.crest_error.abs(),
            "",
            Bound::AtMost(2.0 / 3.0),
        );
    }
    c.figure(
        "best iteration: crest error",
        100.0 * best.focus.crest_error,
        "%",
        Bound::Abs(tier.pick(35.0, 5.0)),
    );
    c.figure(
        "best iteration: crest time error",
        best.focus.time_error,
        "s",
        Bound::Abs(tier.pick(0.1, 0.05)),
    );
    match analyse(&out.join(format!("iter_{}", best.index)))
        .ok()
        .and_then(|r| r.profiles.into_iter().next())
    {
        Some(p) => {
            let bound = tier.pick(Bound::Report, Bound::AtMost(10.0));
            c.figure(
                "best iteration: u profile at the crest, largest error / u_max",
                100.0 * p.max_error,
                "%",
                bound,
            );
            c.figure(
                "best iteration: u profile at the crest, RMS error / u_max",
                100.0 * p.rms_error,
                "%",
                bound,
            );
        }
        None => c.error("no velocity profile at the crest"),
    }
    c.finish()
}
