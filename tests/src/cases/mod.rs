//! Every validation case, each a function of the tier it runs at. A case measures, compares
//! with a reference nobody here wrote, and records each figure beside its bound (`Check`); the
//! fast-tier tests and the `validate` suite call the same functions.

mod archimedes;
mod beach;
mod body_stability;
mod coupled_restart;
mod current;
mod cylinder_study;
mod dam_break;
mod diffusion;
mod floating;
mod hinged_cylinder;
mod impact;
mod impact_heights;
mod kleefsman;
mod lobovsky;
mod mesh_shapes;
mod open_restart;
mod open_still;
mod piston;
mod plate_bands;
mod restart;
mod soak;
mod stability;
mod still_water;
mod watch_moving_water;
pub mod waves_3d_periodic;
mod waves_focused;
mod waves_regular;

use crate::report::{CaseReport, Check, Tier};
use scenarios::runner::RunResult;

/// One validation case: what it checks, against what, at which resolution in each tier.
pub struct Case {
    pub name: &'static str,
    pub title: &'static str,
    pub reference: &'static str,
    /// The docs page that reports it.
    pub page: &'static str,
    /// Resolution, duration and bound of each tier, in words (the table of docs/validation.md).
    pub fast: &'static str,
    pub full: &'static str,
    pub run: fn(Tier) -> CaseReport,
}

/// Every case, in the order the suite runs them (cheap and basic first).
pub fn all() -> Vec<Case> {
    vec![
        diffusion::CASE,
        still_water::CASE,
        soak::CASE,
        dam_break::CASE,
        restart::CASE,
        stability::CASE,
        kleefsman::CASE,
        impact::CASE,
        lobovsky::CASE,
        archimedes::CASE_2D,
        archimedes::CASE_3D,
        mesh_shapes::CASE,
        plate_bands::CASE,
        coupled_restart::CASE,
        floating::CASE_2D,
        floating::CASE_3D,
        body_stability::CASE,
        watch_moving_water::CASE,
        hinged_cylinder::CASE,
        piston::CASE,
        waves_regular::CASE_H005,
        waves_regular::CASE_H012,
        waves_regular::CASE_LEVEL,
        waves_focused::CASE,
        beach::CASE,
        open_still::CASE,
        open_restart::CASE,
        current::CASE,
        waves_3d_periodic::CASE,
        cylinder_study::CASE,
    ]
}

pub fn find(name: &str) -> Option<Case> {
    all().into_iter().find(|c| c.name == name)
}

/// Runs one case at the fast tier and fails the calling test on any figure out of its bound.
///
/// Each case runs on a pool of its own with one thread, and the test harness runs as many
/// cases side by side as there are cores. A run leaves a core idle for a fifth of its time on
/// two threads (scene building, analyses, plots, the writer: measured 1.53 cores busy over
/// the serial fast tier), which the case beside it fills; results do not depend on the
/// thread count (gather-only interactions, order-independent reductions).
pub fn run_fast(name: &str) {
    let case = find(name).unwrap_or_else(|| panic!("no validation case {name:?}"));
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("a thread pool");
    let t0 = std::time::Instant::now();
    let r = pool.install(|| (case.run)(Tier::Fast));
    print!("{}", r.markdown());
    // Where the fast tier's ten minutes go (one thread per case, two cases at a time).
    println!("case {name}: {:.1} s", t0.elapsed().as_secs_f64());
    // Kept where the suite keeps its reports, so that `validate --report-only` and the docs'
    // table show the last fast run beside the last full one.
    let out = crate::suite::default_out();
    if let Err(e) = crate::suite::store(&out, &r) {
        println!("the case's report was not kept: {e}");
    }
    r.assert_passed();
}

/// Records an unstable run as the case's error; true when the run reached its end.
pub(crate) fn completed(c: &mut Check, r: &RunResult) -> bool {
    match &r.instability {
        None => true,
        Some(e) => {
            c.error(format!("the run went unstable: {e}"));
            false
        }
    }
}

/// The fast tier's time step: CFL 0.4, twice the scenes' 0.2, so half the steps. The
/// symplectic scheme is second order in dt, and the stability case measures what it costs: the
/// dam-break front at T = 2 moves by under 0.1% from CFL 0.1 to 0.4 (0.4–2.3% at 0.8). The
/// physics (c0, viscosity, resolution) stays the scene's. The full tier runs the scenes' CFL.
pub(crate) fn fast_cfl(tier: Tier, scene: &mut scenarios::scene::Scene) {
    if tier == Tier::Fast {
        scene.physics.cfl *= 2.0;
    }
}

/// The open boundaries' mass books: they close exactly, and the flume's water changes by at
/// most `net` per cent over the run (reported only when `None`).
pub(crate) fn books(c: &mut Check, r: &RunResult, net: Option<f64>) {
    let Some(b) = r.summary.open_boundaries.as_ref() else {
        c.error("the run kept no open-boundary books");
        return;
    };
    c.figure(
        "mass books: closure error (particles)",
        b.closure_error,
        "",
        crate::Bound::Exact(0.0),
    );
    let bound = net.map_or(crate::Bound::Report, crate::Bound::Abs);
    c.figure(
        "net change of the flume's water",
        100.0 * b.net_change,
        "%",
        bound,
    );
}

/// `compare waves` on a finished run, or the case's error.
pub(crate) fn analysed(
    c: &mut Check,
    dir: &std::path::Path,
) -> Option<studies::compare_waves::WaveReport> {
    match studies::compare_waves::analyse(dir) {
        Ok(rep) => Some(rep),
        Err(e) => {
            c.error(format!("analysis: {e}"));
            None
        }
    }
}

/// Percent of `a` relative to `b`.
pub(crate) fn pct(a: f64, b: f64) -> f64 {
    100.0 * (a / b - 1.0)
}
