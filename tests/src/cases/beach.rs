//! A regular wave running up a 1:20 beach whose bed is a height grid (scenes/beach-2d.json,
//! its profile in scenes/meshes/beach-1in20.csv), run from the scene file as a user would.
//!
//! Reference: linear shoaling. Between depth h0 and h the energy flux E c_g is kept, so
//! H/H0 = K_s = √(c_g(h0)/c_g(h)), c_g from the linear dispersion relation; in shallow water
//! this is Green's law, H ∝ h^(−1/4), reported beside it. The wave (H 0.04 m, T 1.2 s, h0
//! 0.3 m, kh0 1.07) stays below breaking (H/h ≤ 0.5) at the gauges, which stand at depths
//! 0.25 to 0.08 m; the slope is gentle enough (1:20, Iribarren number 0.4) for the
//! mild-slope assumption of the reference and for a small reflection (a few per cent, which
//! the last gauges' windows start to include).
//!
//! Measured: the zero-crossing height at each gauge over the whole waves after the ramped
//! front has passed (travel time by ∫dx/c_g, plus the ramp and one period), relative to the
//! height at the first gauge on the flat bed, h = 0.3 m (so the inlet's own loss of height
//! cancels).
//!
//! The bed is free-slip (`mdbc_slip`), as a smooth laboratory bed nearly is: its laminar
//! boundary layer takes a per cent or so of a wave's height over these few metres. With the
//! default `no_slip` the artificial viscosity's shear at the bed damps the wave as it shoals
//! (the same excess shear that reads wall pressures 40% low, docs/validation.md): at dp 0.01 m
//! the heights came out 6, 11, 17, 21, 20 and 27% below K_s at h 0.25 … 0.08 m, no better than
//! at dp 0.02 m (6, 14, 16, 19%); with free slip at dp 0.02 m 3, 5, 5 and 10% below.
//!
//! Full tier, free slip, dp 0.01 m: 4, 6, 9, 8, 6 and 10% below K_s at h 0.25 … 0.08 m (raw
//! bound 12%, set after measurement). Its flat-bed control loses 1.5–4.7% along the way;
//! divided by it, 2.4, 4.2, 7.2, 6.9, 2.0 and 5.6% below K_s against the 5% target, which is
//! the (mesh geometry) and is kept: the full tier reports the case failing at three
//! depths until the rest of the deficit is found. Fast tier (to stay under half a minute):
//! dp 0.025 m, a one-period ramp and 8 s, the raw ratio at the two deeper gauges within 12%,
//! set after measurement (4.1 and 8.3% below, over 2 and 1 waves; at dp 0.02 m and 10 s,
//! 94 s of run, it was 2.9, 5.3 and 5.5% at three gauges).

use super::{completed, pct, Case};
use crate::{run_scene_dir, scratch_dir, series, Bound, CaseReport, Check, Tier};
use scenarios::scene::{Damping, Scene, Wall};
use studies::wave_analysis::zero_crossing;
use waves::dispersion::{group_speed, wavenumber_from_period};

pub const CASE: Case = Case {
    name: "beach-shoaling",
    title: "Regular wave on a 1:20 beach from a height grid: shoaling",
    reference: "Linear shoaling, K_s = √(c_g0/c_g) (Green's law in shallow water)",
    page: "meshes.md",
    fast: "dp 0.025 m (H/dp 1.6), CFL 0.4, one-period ramp, 8 s; H/H(h0) at h 0.25 and 0.20 m within 12% of K_s (set after measurement)",
    full: "dp 0.01 m (H/dp 4), CFL 0.2, 12 s, and the same flume on a flat bed: H/H0 over the flat bed's at h 0.25–0.08 m within 5% of K_s; the raw H/H0 within 12%",
    run,
};

const T: f64 = 1.2;
const G: f64 = 9.81;
const H0: f64 = 0.3;
const TOE: f64 = 1.5;
const SLOPE: f64 = 1.0 / 20.0;

fn depth(x: f64) -> f64 {
    H0 - SLOPE * (x - TOE).max(0.0)
}

fn cg(h: f64) -> f64 {
    group_speed(wavenumber_from_period(T, h, G), h, G)
}

/// Seconds for the wave's energy to travel from the inlet to `x` (∫dx/c_g).
fn travel(x: f64) -> f64 {
    let n = 400;
    (0..n)
        .map(|i| x / n as f64 / cg(depth((i as f64 + 0.5) * x / n as f64)))
        .sum()
}

fn run(tier: Tier) -> CaseReport {
    let (dp, until) = tier.pick((0.025, 8.0), (0.01, 12.0));
    let mut c = Check::new(
        CASE.name,
        tier,
        format!("scenes/beach-2d.json, dp {dp} m, {until} s"),
    );
    let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenes/beach-2d.json");
    let mut s = scenarios::validate::load(&file).expect("the beach scene loads");
    super::fast_cfl(tier, &mut s);
    if tier == Tier::Fast {
        // A one-period ramp, so that whole waves reach the first gauges before 8 s.
        if let Some(i) = s.inlet.as_mut() {
            i.ramp = T;
        }
    }
    let (r, _) = run_scene_dir(&s, Some(dp), Some(until), "beach");
    if !completed(&mut c, &r) {
        return c.finish();
    }
    let ramp = s.inlet.as_ref().map_or(0.0, |i| i.ramp);
    // The flat-bed control (full tier): the same flume and wave without the beach, so that
    // the height SPH's own dissipation takes along the way can be told from the shoaling.
    let flat = if tier == Tier::Full {
        let f = flat_flume(&s);
        let (rf, _) = run_scene_dir(&f, Some(dp), Some(until), "beach-flat");
        if !completed(&mut c, &rf) {
            return c.finish();
        }
        Some(rf)
    } else {
        None
    };
    let height_in = |r: &scenarios::runner::RunResult, name: &str, x: f64| {
        let t0 = travel(x) + ramp + T;
        let eta: Vec<(f64, f64)> = series(r, name).iter().map(|(t, v)| (*t, v[0])).collect();
        zero_crossing(&eta, t0, until).map(|w| (w.height, w.waves))
    };
    let flat_ref = flat
        .as_ref()
        .and_then(|f| height_in(f, "h300", 1.0))
        .map(|w| w.0);
    let height = |name: &str, x: f64| height_in(&r, name, x);
    let Some((h_ref, _)) = height("h300", 1.0) else {
        c.error("no whole wave at the first gauge (h = 0.3 m)");
        return c.finish();
    };
    c.note(
        "height at h = 0.3 m against the inlet's 0.04 m",
        pct(h_ref, 0.04),
        "%",
    );
    let gauges = [
        ("h250", 2.5),
        ("h200", 3.5),
        ("h150", 4.5),
        ("h120", 5.1),
        ("h100", 5.5),
        ("h080", 5.9),
    ];
    let last = tier.pick(2, 6);
    let bound = tier.pick(12.0, 12.0);
    for &(name, x) in &gauges[..last] {
        let h = depth(x);
        let ks = (cg(H0) / cg(h)).sqrt();
        let green = (H0 / h).powf(0.25);
        let Some((hx, waves)) = height(name, x) else {
            c.error(format!(
                "no whole wave at {name} (x = {x} m) before {until} s"
            ));
            continue;
        };
        let ratio = hx / h_ref;
        c.figure(
            format!("h = {h:.2} m: H/H0 {ratio:.3} against K_s {ks:.3} ({waves} waves)"),
            pct(ratio, ks),
            "%",
            Bound::Abs(bound),
        );
        c.note(
            format!("h = {h:.2} m: against Green's law {green:.3}"),
            pct(ratio, green),
            "%",
        );
        // On the flat bed the wave travels the same way with the shoaling taken out.
        if let (Some(f), Some(f0)) = (&flat, flat_ref) {
            if let Some((hf, _)) = height_in(f, name, x) {
                let kept = hf / f0;
                c.note(
                    format!("x = {x} m: flat-bed control H/H0 {kept:.3}"),
                    pct(kept, 1.0),
                    "%",
                );
                c.figure(
                    format!(
                        "h = {h:.2} m: H/H0 over the flat bed's, {:.3}, against K_s",
                        ratio / kept
                    ),
                    pct(ratio / kept, ks),
                    "%",
                    Bound::Abs(5.0),
                );
            }
        }
    }
    c.finish()
}

/// The beach scene with its bed flat (the profile file replaced by a flat one next to the
/// runs) and a damping zone and a wall where the beach would have met the water.
fn flat_flume(beach: &Scene) -> Scene {
    let mut s = beach.clone();
    let dir = scratch_dir("beach-flat-bed");
    std::fs::create_dir_all(&dir).expect("scratch folder");
    let profile = dir.join("flat.csv");
    std::fs::write(&profile, "x, z\n-0.6, 0\n9.5, 0\n").expect("profile");
    if let Wall::Mesh(m) = &mut s.walls[0] {
        m.path = profile.to_string_lossy().into_owned();
    }
    s.walls.push(Wall::Box {
        min: [7.5, 0.0, 0.0],
        max: [7.6, 0.0, 0.6],
        layers: None,
        dry_faces: vec!["-z".into(), "+x".into()],
    });
    s.damping.push(Damping {
        x0: 6.3,
        x1: 7.5,
        beta: 10.0,
        vertical_only: false,
    });
    s
}
