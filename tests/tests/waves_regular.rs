//! Validation a (reduced for CI): 2-D regular waves, h = 1 m, T = 1.2 s, made at the inlet and
//! absorbed by a damping zone one wavelength long in front of the outlet.
//!
//! Reference: the target wave (second-order Stokes, H and T as imposed at the inlet).
//! CI is reduced honestly, and says so: dp = 0.05 m (H/dp = 1 for H = 0.05 m, 2.4 for
//! H = 0.12 m), a flume whose damping zone starts at x = 2.8 m and reaches the outlet one
//! wavelength later, a one-period ramp and 9 s of simulated time, so the analysis window holds
//! 4 waves next to the inlet and 2 at x = L, and the wave reflected by the damping zone has
//! not come back to the gauges yet (no reflection figure in CI).
//! Tolerances here: period within 1% next to the inlet (the inlet imposes it; over 4 waves the
//! zero-crossing estimate is good to a few 0.1%); the mean level over whole waves within
//! `drift` of still water at every gauge: 1 mm (the bound) for H = 0.05 m, 3 mm for
//! H = 0.12 m, whose two waves at x = L still include the set-down of the wave front (the
//! mass the front's Stokes drift has carried ahead, a drift flux 6 times the small wave's;
//! measured −2.6 mm) — the steady-state 1 mm bound is checked by the full run; and the
//! height at x = L within 15%, far looser than the 5%, because at one or two
//! particles per wave height SPH dissipates the wave (measured at this dp: −5% at x = 0.25 m and −9.5% at x = L for
//! H = 0.05 m, −6% and −11% for H = 0.12 m; docs/waves.md). The tolerances (5% at L
//! and 2L, reflection below 10%, 10 periods) belong to the full-resolution scene
//! `waves-regular-2d` (dp = 0.025 m, 17 s), run by `spindrift run waves-regular-2d` and
//! `spindrift compare waves DIR`, whose numbers docs/waves.md reports.

use scenarios::compare_waves::analyse;
use spindrift_tests::*;

fn reduced(height: f64, level_control: bool) -> scenarios::scene::Scene {
    let mut s = builtin("waves-regular-2d");
    // On the dp = 0.05 m lattice: the fluid must reach the outlet plane exactly.
    let end = 5.05;
    s.end_time = 9.0;
    let inlet = s.inlet.as_mut().unwrap();
    inlet.ramp = 1.2;
    if let scenarios::scene_open::WaveSpec::Regular { height: h, .. } = &mut inlet.wave {
        *h = height;
    }
    s.outlet.as_mut().unwrap().x = end;
    let scenarios::scene::FluidBlock::Box { max, .. } = &mut s.fluid[0];
    max[0] = end;
    s.damping[0].x0 = 2.8;
    s.damping[0].x1 = end;
    s.gauges
        .retain(|g| g.name() != "eta_2L" && g.name() != "eta_damp");
    // The water's own mean level over one wavelength next to the inlet, from its volume.
    s.gauges.push(scenarios::scene::Gauge::Volume {
        name: "level_0_L".into(),
        x_min: 0.25,
        x_max: 2.5,
    });
    if level_control {
        inlet_mut(&mut s).level_control = Some(scenarios::scene_open::LevelControlSpec {
            tau: 1.0,
            filter: 1.2,
        });
    }
    // The near gauge 2h clear of the buffer at this dp: the gauge sums fluid only, and a
    // kernel reaching into the buffer reads the buffer's state, not the surface.
    for g in &mut s.gauges {
        if let scenarios::scene::Gauge::Elevation { name, x, .. } = g {
            if name == "eta_x0" {
                *x = 0.25;
            }
        }
    }
    s
}

fn inlet_mut(s: &mut scenarios::scene::Scene) -> &mut scenarios::scene_open::Inlet {
    s.inlet.as_mut().expect("the flume has an inlet")
}

fn check(height: f64, tol: f64, drift: f64, tag: &str) {
    let t = std::time::Instant::now();
    let (r, dir) = run_scene_dir(&reduced(height, false), Some(0.05), None, tag);
    assert!(r.instability.is_none(), "{:?}", r.instability);
    let rep = analyse(&dir).expect("analysis");
    print!("{}", scenarios::compare_waves::markdown(&rep));
    println!("wall time {:.1} s", t.elapsed().as_secs_f64());
    let find = |name: &str| {
        rep.regular
            .iter()
            .find(|g| g.gauge == name)
            .unwrap_or_else(|| panic!("{name} analysed"))
    };
    let near = find("eta_x0");
    assert!(near.waves >= 3, "{near:?}");
    assert!(near.period_error.abs() < 0.01, "{near:?}");
    let at_l = find("eta_1L");
    assert!(at_l.waves >= 2, "{at_l:?}");
    assert!(at_l.height_error.abs() < tol, "{at_l:?}");
    for g in &rep.regular {
        assert!(g.mean_drift.abs() < drift, "{g:?}");
    }
    let b = r.summary.open_boundaries.expect("balance");
    assert_eq!(b.closure_error, 0.0, "{b:?}");
}

#[test]
fn regular_wave_h005_height_period_and_level() {
    check(0.05, 0.15, 1e-3, "regular-h005");
}

#[test]
fn regular_wave_h012_height_period_and_level() {
    check(0.12, 0.15, 3e-3, "regular-h012");
}

/// The mean-level bound, 1 mm over 10 periods, checked with an instrument that can
/// resolve it: the water's volume over the first wavelength (the surface gauges read 5–9 mm
/// high once the surface particles are disordered, docs/waves.md), in the steep wave's flume
/// run to 17.2 s with the inlet's level control (τ = 1 s, filter 1.2 s) returning the water
/// the inlet plane lets out. Reference: mass conservation, still water's depth. Over the 10
/// whole periods from 5.0 s: the mean level within 1 mm of the still level (measured −0.45
/// mm; −8.3 mm without the control over 8 periods), and the later five periods' mean within 1
/// mm of the earlier five's (measured +0.58 mm; −2.6 mm without). One particle in the strip
/// is 1.1 mm of level at this dp, so single periods scatter by ±2 mm; the bounds are on
/// means of five and ten. Also asserted: the flume keeps its water within 0.5% (measured
/// +0.40%; −1.0% without the control in 9 s).
#[test]
fn level_control_keeps_the_mean_level() {
    let mut scene = reduced(0.12, true);
    scene.end_time = 17.2;
    scene.gauges.push(scenarios::scene::Gauge::Balance {
        name: "books".into(),
    });
    let (r, dir) = run_scene_dir(&scene, Some(0.05), None, "regular-level");
    assert!(r.instability.is_none(), "{:?}", r.instability);
    let rep = analyse(&dir).expect("analysis");
    print!("{}", scenarios::compare_waves::markdown(&rep));
    let b = r.summary.open_boundaries.as_ref().expect("balance");
    println!("balance {b:?}");
    assert_eq!(b.closure_error, 0.0, "{b:?}");
    assert!(b.net_change.abs() < 0.005, "{b:?}");
    let l = rep.levels.first().expect("the volume gauge");
    assert_eq!(l.period_means.len(), 10, "{l:?}");
    assert!(l.drift.abs() < 1e-3, "{l:?}");
    assert!(l.half_change().abs() < 1e-3, "{l:?}");
    books_close_and_the_control_reads_them(series(&r, "books"), 1.2);
}

/// The balance gauge over the run: at every sample the fluid present is the fluid at the
/// start plus what the planes created, less what they removed and what left the domain
/// (exact: whole particles). The control's deficit is the low-pass (time constant `filter`)
/// of the water missing, which this replays from the gauge's own samples; the replay steps
/// 0.02 s where the control steps dt, so the two agree to a fraction of the deficit's
/// swing, not exactly (bound: 10% of its range; measured 0.13 of −0.6..5.7 particles, 2%;
/// a gauge reading another zone's or a stale deficit would miss by its whole swing). The current
/// has the deficit's sign: water missing is pushed in.
fn books_close_and_the_control_reads_them(books: &scenarios::runner::Series, filter: f64) {
    let fluid0 = books[0].1[0];
    let (mut replay, mut worst, mut lo, mut hi) = (0.0, 0.0f64, f64::MAX, f64::MIN);
    for w in books.windows(2) {
        let (t, row) = (&w[1].0, &w[1].1);
        let (fluid, created, removed, out) = (row[0], row[1], row[2], row[3]);
        assert_eq!(fluid, fluid0 + created - removed - out, "t = {t}: {row:?}");
        let (deficit, current) = (row[4], row[5]);
        replay += (fluid0 - fluid - replay) * ((t - w[0].0) / filter).min(1.0);
        worst = worst.max((deficit - replay).abs());
        (lo, hi) = (lo.min(deficit), hi.max(deficit));
        assert!(current * deficit >= 0.0, "t = {t}: {row:?}");
    }
    println!("balance gauge: deficit {lo:.1}..{hi:.1} particles, replay within {worst:.2}");
    assert!(hi > lo, "the control's deficit never moved");
    assert!(
        worst < 0.1 * (hi - lo),
        "replay off by {worst} of {lo}..{hi}"
    );
}
