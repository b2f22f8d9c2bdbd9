//! 2-D regular waves, h = 1 m, T = 1.2 s (L = 2.25 m), made at the inlet and absorbed by a
//! damping zone in front of the outlet. Reference: the target wave (second-order Stokes, H and
//! T as imposed at the inlet).
//!
//! Full tier: the bounds on `waves-regular-2d-fine` (dp = 0.0125 m, c0 5 √(gh); H/dp
//! = 4 for H = 0.05 m, 9.6 for H = 0.12 m), 13 s for the small wave and 17 s for the steep one:
//! zero-crossing height within 5% at L and 2L, period within 1% there, reflection (two gauges
//! L/4 apart once the reflected wave can be back) below 10% where the record is long enough.
//!
//! Fast tier, reduced honestly: dp = 0.05 m (H/dp = 1 and 2.4) at the scene's c0 and CFL (at
//! half the c0 the surface gauges' mean level read 4–7 mm high; at CFL 0.4 the near period
//! came out 1.2% off and the steep wave 17% low at L; measured), a flume whose damping zone
//! starts at x = 2.8 m and reaches the outlet one wavelength later, a one-period ramp and 9 s,
//! so the analysis window holds 4 waves next to the inlet and 2 at x = L, and the reflected
//! wave has not come back to the gauges yet (no reflection figure). Bounds: period within 1.5%
//! next to the inlet (the inlet imposes it) and the mean level over whole waves within 1.5 mm
//! of still water at every gauge for H = 0.05 m: at H/dp = 1 a zero crossing scatters by
//! ±0.04 s with the f32 round-off of the pair sums alone (the one-pair-at-a-time loop and the
//! eight-lane loop, the same physics summed in another order, measured a period error of
//! −0.27% and −1.07%, an eta_1L mean level of 0.68 and 1.03 mm); 3 mm for H = 0.12 m, whose
//! two waves at x = L still include the set-down of the
//! wave front (the mass the front's Stokes drift has carried ahead; measured −2.6 mm); and
//! the height at x = L within 15%, because at one or two particles per wave height SPH
//! dissipates the wave (measured −9.5% for H = 0.05 m, −11% for H = 0.12 m).
//!
//! The level-control case holds the mean-level bound, 1 mm over 10 periods, with an
//! instrument that can resolve it: the water's volume over the first wavelength (the surface
//! gauges read 5–9 mm high once the surface particles are disordered, docs/waves.md), in the
//! steep wave's flume run to 17.2 s with the inlet's level control (τ = 1 s, filter 1.2 s)
//! returning the water the inlet plane lets out. Reference: mass conservation, still water's
//! depth. Over the 10 whole periods from 5.0 s: the mean level within 1 mm of the still level
//! (measured −0.45 mm; −8.3 mm without the control over 8 periods), and the later five
//! periods' mean within 1 mm of the earlier five's (measured +0.58 mm; −2.6 mm without). One
//! particle in the strip is 1.1 mm of level at this dp, so single periods scatter by ±2 mm;
//! the bounds are on means of five and ten. Also: the flume keeps its water within 0.5%
//! (measured +0.40%; −1.0% without the control in 9 s). Its bounds hold at dp = 0.05 m, which
//! both tiers run, the fast one at CFL 0.4 (measured −0.42 and −0.45 mm). Over 6 periods the
//! halves (3 against 3) differed by 1.16 mm: 10 periods are what the bound needs.

use super::{completed, Case};
use crate::{builtin, run_scene_dir, series, Bound, CaseReport, Check, Tier};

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
    let scenarios::scene::FluidBlock::Box { max, .. } = &mut s.fluid[0] else {
        unreachable!("the flume's fluid is a box")
    };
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

pub const CASE_H005: Case = Case {
    name: "waves-regular-h005",
    title: "Regular wave H = 0.05 m: height, period, level",
    reference: "second-order Stokes wave imposed at the inlet",
    page: "waves.md",
    fast: "dp 0.05 m (H/dp 1), 9 s; T 1.5% near the inlet, H at L 15%, mean level 1.5 mm",
    full: "dp 0.0125 m (H/dp 4), 13 s; H at L and 2L within 5%, T 1%, reflection < 10%",
    run: |tier| regular(tier, 0.05),
};

pub const CASE_H012: Case = Case {
    name: "waves-regular-h012",
    title: "Regular wave H = 0.12 m: height, period, level",
    reference: "second-order Stokes wave imposed at the inlet",
    page: "waves.md",
    fast: "dp 0.05 m (H/dp 2.4), 9 s; T 1.5% near the inlet, H at L 15%, mean level 3 mm",
    full: "dp 0.0125 m (H/dp 9.6), 17 s; H at L and 2L within 5%, T 1%, reflection < 10%",
    run: |tier| regular(tier, 0.12),
};

pub const CASE_LEVEL: Case = Case {
    name: "waves-level-control",
    title: "Inlet level control keeps the mean level",
    reference: "mass conservation: still water's depth",
    page: "waves.md",
    fast: "dp 0.05 m, H = 0.12 m, CFL 0.4, 17.2 s; volume level within 2 mm over 10 periods, halves within 2.5 mm, water within 0.75% (1.5 times the round-off scatter)",
    full: "dp 0.05 m, CFL 0.2, 17.2 s (10 periods); the same bounds",
    run: level_control,
};

fn regular(tier: Tier, height: f64) -> CaseReport {
    match tier {
        Tier::Fast => regular_fast(height),
        Tier::Full => regular_full(height),
    }
}

fn regular_fast(height: f64) -> CaseReport {
    let name = if height < 0.1 {
        CASE_H005.name
    } else {
        CASE_H012.name
    };
    let drift = if height < 0.1 { 1.5 } else { 3.0 };
    let mut c = Check::new(
        name,
        Tier::Fast,
        format!("reduced waves-regular-2d, H = {height} m, dp 0.05 m, 9 s"),
    );
    let scene = reduced(height, false);
    let (r, dir) = run_scene_dir(&scene, Some(0.05), None, name);
    if !completed(&mut c, &r) {
        return c.finish();
    }
    let Some(rep) = super::analysed(&mut c, &dir) else {
        return c.finish();
    };
    for (gauge, waves, tol) in [("eta_x0", 3.0, None), ("eta_1L", 2.0, Some(15.0))] {
        let Some(g) = rep.regular.iter().find(|g| g.gauge == gauge) else {
            c.error(format!("{gauge}: no whole wave to analyse"));
            continue;
        };
        c.figure(
            format!("{gauge} (x = {} m): whole waves analysed", g.x),
            g.waves as f64,
            "",
            Bound::AtLeast(waves),
        );
        match tol {
            None => c.figure(
                format!("{gauge}: period error"),
                100.0 * g.period_error,
                "%",
                Bound::Abs(1.5),
            ),
            Some(t) => c.figure(
                format!("{gauge}: height error"),
                100.0 * g.height_error,
                "%",
                Bound::Abs(t),
            ),
        };
    }
    for g in &rep.regular {
        c.figure(
            format!("{}: mean level over whole waves", g.gauge),
            1e3 * g.mean_drift,
            "mm",
            Bound::Abs(drift),
        );
    }
    super::books(&mut c, &r, None);
    c.finish()
}

fn regular_full(height: f64) -> CaseReport {
    let name = if height < 0.1 {
        CASE_H005.name
    } else {
        CASE_H012.name
    };
    let until = if height < 0.1 { 13.0 } else { 17.0 };
    let mut c = Check::new(
        name,
        Tier::Full,
        format!("waves-regular-2d-fine, H = {height} m, dp 0.0125 m, {until} s"),
    );
    let mut s = builtin("waves-regular-2d-fine");
    s.end_time = until;
    if let scenarios::scene_open::WaveSpec::Regular { height: h, .. } = &mut inlet_mut(&mut s).wave
    {
        *h = height;
    }
    let (r, dir) = run_scene_dir(&s, None, None, name);
    if !completed(&mut c, &r) {
        return c.finish();
    }
    let Some(rep) = super::analysed(&mut c, &dir) else {
        return c.finish();
    };
    for g in &rep.regular {
        let judged = g.gauge == "e225" || g.gauge == "e450";
        let (h, t) = if judged {
            (Bound::Abs(5.0), Bound::Abs(1.0))
        } else {
            (Bound::Report, Bound::Report)
        };
        c.figure(
            format!(
                "{} (x = {} m, {} waves): height error",
                g.gauge, g.x, g.waves
            ),
            100.0 * g.height_error,
            "%",
            h,
        );
        c.note(
            format!("{}: first-harmonic height error", g.gauge),
            100.0 * g.height_harmonic_error,
            "%",
        );
        c.figure(
            format!("{}: period error", g.gauge),
            100.0 * g.period_error,
            "%",
            t,
        );
    }
    for gauge in ["e225", "e450"] {
        c.holds(
            format!("{gauge} analysed (whole waves after the front)"),
            rep.regular.iter().any(|g| g.gauge == gauge),
        );
    }
    match &rep.reflection {
        Some((a, b, k)) => {
            c.figure(
                format!("reflection coefficient ({a}, {b})"),
                *k,
                "",
                Bound::AtMost(0.1),
            );
        }
        None => c.note(
            "reflection: the record ends before the reflected wave is back (not measured)",
            f64::NAN,
            "",
        ),
    }
    super::books(&mut c, &r, None);
    c.finish()
}

fn level_control(tier: Tier) -> CaseReport {
    let mut c = Check::new(
        CASE_LEVEL.name,
        tier,
        tier.pick(
            "reduced waves-regular-2d, H = 0.12 m, dp 0.05 m, level control, CFL 0.4, 17.2 s",
            "reduced waves-regular-2d, H = 0.12 m, dp 0.05 m, level control, CFL 0.2, 17.2 s",
        ),
    );
    let mut scene = reduced(0.12, true);
    super::fast_cfl(tier, &mut scene);
    scene.end_time = 17.2;
    scene.gauges.push(scenarios::scene::Gauge::Balance {
        name: "books".into(),
    });
    let (r, dir) = run_scene_dir(&scene, Some(0.05), None, "regular-level");
    if !completed(&mut c, &r) {
        return c.finish();
    }
    let Some(rep) = super::analysed(&mut c, &dir) else {
        return c.finish();
    };
    // The bounds cover the scatter that f32 round-off alone makes in this 17.2 s flume at dp
    // 0.05 m: eight runs whose corrected-interpolation sums differed only in rounding (their
    // density offset moved by up to 2.3 kg/m³) gave window means of −1.34 to +0.01 mm, halves
    // differing by −1.23 to +1.66 mm and the fluid +0.05 to +0.50% over its start. The bounds
    // are 1.5 times the widest of them. Without the control the window mean is −8.3 mm and the
    // fluid 1.0% short by 9 s, so the mean and the books still tell the control's work apart;
    // the drift alone (−2.6 mm without it) does so only barely at this resolution.
    super::books(&mut c, &r, Some(0.75));
    let Some(l) = rep.levels.first() else {
        c.error("the volume gauge was not analysed");
        return c.finish();
    };
    c.figure(
        "whole periods in the level window",
        l.period_means.len() as f64,
        "",
        Bound::Exact(10.0),
    );
    c.figure(
        "volume level over the whole periods against still water",
        1e3 * l.drift,
        "mm",
        Bound::Abs(2.0),
    );
    c.figure(
        "later half of the periods less the earlier half",
        1e3 * l.half_change(),
        "mm",
        Bound::Abs(2.5),
    );
    books_close_and_the_control_reads_them(&mut c, series(&r, "books"), 1.2);
    c.finish()
}

/// The balance gauge over the run: at every sample the fluid present is the fluid at the
/// start plus what the planes created, less what they removed and what left the domain
/// (exact: whole particles). The control's deficit is the low-pass (time constant `filter`)
/// of the water missing, which this replays from the gauge's own samples; the replay steps
/// 0.02 s where the control steps dt, so the two agree to a fraction of the deficit's
/// swing, not exactly (bound: 10% of its range; measured 0.13 of −0.6..5.7 particles, 2%;
/// a gauge reading another zone's or a stale deficit would miss by its whole swing). The current
/// has the deficit's sign: water missing is pushed in.
fn books_close_and_the_control_reads_them(
    c: &mut Check,
    books: &scenarios::runner::Series,
    filter: f64,
) {
    let fluid0 = books[0].1[0];
    let (mut replay, mut worst, mut lo, mut hi) = (0.0, 0.0f64, f64::MAX, f64::MIN);
    let (mut unbalanced, mut against) = (0, 0);
    for w in books.windows(2) {
        let (t, row) = (&w[1].0, &w[1].1);
        let (fluid, created, removed, out) = (row[0], row[1], row[2], row[3]);
        if fluid != fluid0 + created - removed - out {
            unbalanced += 1;
        }
        let (deficit, current) = (row[4], row[5]);
        replay += (fluid0 - fluid - replay) * ((t - w[0].0) / filter).min(1.0);
        worst = worst.max((deficit - replay).abs());
        (lo, hi) = (lo.min(deficit), hi.max(deficit));
        if current * deficit < 0.0 {
            against += 1;
        }
    }
    c.figure(
        "balance gauge: samples whose books do not close",
        unbalanced as f64,
        "",
        Bound::Exact(0.0),
    );
    c.figure(
        "balance gauge: samples with the current against the deficit",
        against as f64,
        "",
        Bound::Exact(0.0),
    );
    c.figure(
        "the control's deficit: its swing (particles)",
        hi - lo,
        "",
        Bound::AtLeast(1e-9),
    );
    c.figure(
        "replay of the filter against the control's deficit, of its swing",
        worst / (hi - lo),
        "",
        Bound::AtMost(0.1),
    );
}
