//! Open boundaries on the device against the same runs on the CPU backend, from scene files
//! through the run loop (gauges, checkpoints, summary), as a user runs them.
//!
//! References and bounds (issue: the GPU backend gives the CPU's answers):
//! - a regular wave (waves-regular-2d: depth 1 m, T = 1.2 s, here H = 0.12 m, dp = 0.1 m,
//!   c0 = 5 √(gh), CFL 0.4, the flume 5 m long and damped from 2.8 m, 4 buffer layers with extrapolated
//!   densities, to 5.4 s): its height one wavelength from the inlet (x = 2.25 m) over the
//!   last whole period within 2% of the CPU's. The host lays down the same buffer points for
//!   both backends (phases, the wave model's velocity and level); the device takes their
//!   densities by the same corrected interpolation in f32 and removes and appends by
//!   compaction in the CPU's order, so the two runs part only by rounding. The figure is the
//!   backends' agreement; the wave against theory is the CPU's validation (docs/waves.md);
//! - the books closed exactly on the device (present = initial + created − removed − out of
//!   the domain, the count read back each step), with fluid created and removed
//!   through the inlet (the wave's flux goes both ways there), each plane's counts within 2%
//!   (or 2 particles) of the CPU's;
//! - a run with open boundaries resumed on the device identical, bit for bit, to the
//!   device's uninterrupted run: the row phases and books are host state in the checkpoint,
//!   the buffer particles are in it, and everything the device does is deterministic.
//! - a current through outlets that read the fluid (current-2d at dp 0.1 m, c0 5 √(gh), CFL
//!   0.4, the current ramped in 0.25 s, to 1 s): a radiating outlet with a free level, and a
//!   zero-gradient one. The device samples the fluid at the points the CPU reads (the
//!   velocity 2h inside the plane row by row, each free-level gauge's heights, the radiating
//!   strip's Σ sin²) and the host lays the buffer down from the sums as the CPU does: the
//!   velocity at mid-depth 2 m in within 1% of the CPU's, η at 3 m within 1 mm, the books
//!   closed exactly and each plane's counts within 2% (or 2 particles).

mod common;

use scenarios::build::build;
use scenarios::runner::{run, RunOptions, RunResult};
use scenarios::scene::{BackendKind, FluidBlock, Scene};
use scenarios::scene_open::{OutletLevel, OutletVelocity, WaveSpec};

const PERIOD: f64 = 1.2;

fn wave(backend: BackendKind) -> Scene {
    let mut s =
        scenarios::validate::parse(scenarios::builtin::get("waves-regular-2d").unwrap()).unwrap();
    s.physics.backend = backend;
    s.physics.cfl = 0.4;
    // c0 = 5 √(gh), as the full tier's fine wave flume (the scene's 10 halves dt again).
    s.physics.coefsound = 5.0;
    let inlet = s.inlet.as_mut().unwrap();
    inlet.ramp = PERIOD;
    // 4 layers of 0.1 m cover 2h (0.34 m) and stay over the scene's bed.
    inlet.layers = 4;
    if let WaveSpec::Regular { height, .. } = &mut inlet.wave {
        *height = 0.12;
    }
    // Shortened to 5 m, on the 0.1 m lattice, damped from 2.8 m.
    let end = 5.0;
    let outlet = s.outlet.as_mut().unwrap();
    outlet.x = end;
    outlet.layers = 4;
    let FluidBlock::Box { max, .. } = &mut s.fluid[0] else {
        unreachable!("the flume's fluid is a box")
    };
    max[0] = end;
    s.damping[0].x0 = 2.8;
    s.damping[0].x1 = end;
    s
}

/// Crest to trough of gauge `name` over [from, to].
fn height(r: &RunResult, name: &str, from: f64, to: f64) -> f64 {
    let g = &r.gauges.iter().find(|g| g.0 == name).unwrap().1;
    let eta: Vec<f64> = g
        .iter()
        .filter(|(t, _)| *t >= from && *t <= to)
        .map(|(_, v)| v[0])
        .collect();
    let hi = eta.iter().copied().fold(f64::MIN, f64::max);
    let lo = eta.iter().copied().fold(f64::MAX, f64::min);
    hi - lo
}

#[test]
fn a_regular_wave_matches_the_cpu_and_the_books_close() {
    if common::device().is_none() {
        return;
    }
    let (dp, until) = (0.1, 4.5 * PERIOD);
    let mut runs = vec![];
    for (backend, tag) in [
        (BackendKind::Cpu, "wave-cpu"),
        (BackendKind::Gpu, "wave-gpu"),
    ] {
        let r = run(
            build(&wave(backend), Some(dp)).unwrap(),
            None,
            &common::options(tag, until),
        )
        .unwrap();
        assert!(r.instability.is_none(), "{tag}: {:?}", r.instability);
        runs.push(r);
    }
    let (cpu, dev) = (&runs[0], &runs[1]);
    assert!(
        dev.summary.backend.starts_with("gpu"),
        "{}",
        dev.summary.backend
    );
    let (hc, hd) = (
        height(cpu, "eta_1L", until - PERIOD, until),
        height(dev, "eta_1L", until - PERIOD, until),
    );
    let e = (hd - hc).abs() / hc;
    println!("H at L over the last period: {hc:.4} m (CPU), {hd:.4} m (device), {e:.2e}");
    assert!(e <= 0.02, "H at L {hd} on the device, {hc} on the CPU");
    let (bc, bd) = (
        cpu.summary.open_boundaries.as_ref().unwrap(),
        dev.summary.open_boundaries.as_ref().unwrap(),
    );
    println!(
        "device books: {} initial + {} created − {} removed − {} out = {} present (closure {:e})",
        bd.initial, bd.created, bd.removed, bd.removed_out_of_domain, bd.present, bd.closure_error
    );
    assert_eq!(bd.closure_error, 0.0, "the device's books close exactly");
    assert_eq!(bc.closure_error, 0.0, "the CPU's books close exactly");
    for (pc, pd) in bc.planes.iter().zip(&bd.planes) {
        println!(
            "{}: created {} / {} , removed {} / {} (CPU / device)",
            pc.plane, pc.created, pd.created, pc.removed, pd.removed
        );
        for (c, d, what) in [
            (pc.created, pd.created, "created"),
            (pc.removed, pd.removed, "removed"),
        ] {
            let tol = (0.02 * c as f64).max(2.0);
            assert!(
                (c as f64 - d as f64).abs() <= tol,
                "{} {what}: {d} on the device, {c} on the CPU",
                pc.plane
            );
        }
    }
    // The wave's flux goes both ways through the inlet plane: fluid born and removed there.
    let inlet = &bd.planes[0];
    assert!(inlet.created > 0 && inlet.removed > 0, "{inlet:?}");
}

#[test]
fn a_restart_with_open_boundaries_on_the_device_is_bit_identical() {
    if common::device().is_none() {
        return;
    }
    let dp = 0.1;
    let mut s = wave(BackendKind::Gpu);
    // A steeper wave (H/L 0.09) started almost at once, so that water crosses the inlet
    // plane before the checkpoint and after it.
    let inlet = s.inlet.as_mut().unwrap();
    inlet.ramp = 0.05;
    if let WaveSpec::Regular { height, .. } = &mut inlet.wave {
        *height = 0.2;
    }
    let full = run(
        build(&s, Some(dp)).unwrap(),
        None,
        &common::options("open-restart-full", 0.7),
    )
    .unwrap();
    let first = common::options("open-restart-half", 0.35);
    let half = run(build(&s, Some(dp)).unwrap(), None, &first).unwrap();
    let latest = scenarios::checkpoint::latest(&first.out).expect("a checkpoint at the end");
    let saved = scenarios::checkpoint::decode(&std::fs::read(latest).unwrap()).unwrap();
    let until = RunOptions {
        until: Some(0.7),
        ..first
    };
    let rest = run(build(&s, Some(dp)).unwrap(), Some(saved), &until).unwrap();
    assert!(
        rest.summary.backend.starts_with("gpu"),
        "{}",
        rest.summary.backend
    );
    assert_eq!(rest.state.step, full.state.step, "steps");
    assert!(rest.state.open == full.state.open, "phases and books");
    assert!(rest.state == full.state, "state bit for bit");
    let b = full.state.open.balance;
    let (before, after) = (half.state.open.balance, b);
    assert!(
        before.created > 0 && after.created + after.removed > before.created + before.removed,
        "conversions before and after the restart: {before:?}, {after:?}"
    );
    println!(
        "resumed at {:.3} s, {} steps, {} particles, {} created, {} removed: identical to the continuous device run",
        half.state.time,
        full.state.step,
        full.state.particles.len(),
        b.created,
        b.removed
    );
}

/// Last value of component `c` of gauge `name`.
fn last(r: &RunResult, name: &str, c: usize) -> f64 {
    let g = &r.gauges.iter().find(|g| g.0 == name).unwrap().1;
    g.last().unwrap().1[c]
}

#[test]
fn a_current_through_outlets_that_read_the_fluid_matches_the_cpu() {
    if common::device().is_none() {
        return;
    }
    let (dp, until) = (0.1, 1.0);
    for (velocity, level, tag) in [
        (OutletVelocity::Radiating, OutletLevel::Free, "radiating"),
        (
            OutletVelocity::ZeroGradient,
            OutletLevel::Free,
            "zero-gradient",
        ),
    ] {
        let mut got = vec![];
        for backend in [BackendKind::Cpu, BackendKind::Gpu] {
            // The bed two layers deep at this dp.
            let text = scenarios::builtin::get("current-2d")
                .unwrap()
                .replace("[-0.6, 0.0, -0.2]", "[-0.6, 0.0, -0.3]")
                .replace("[-0.5, 0, -0.1]", "[-0.5, 0, -0.2]");
            let mut s = scenarios::validate::parse(&text).unwrap();
            s.physics.backend = backend;
            // Coarse and quick: 4 layers of 0.1 m cover 2h and stay over the bed; the
            // current ramped up in 0.25 s; c0 5 √(gh), CFL 0.4.
            s.physics.coefsound = 5.0;
            s.physics.cfl = 0.4;
            let i = s.inlet.as_mut().unwrap();
            i.layers = 4;
            i.ramp = 0.25;
            let o = s.outlet.as_mut().unwrap();
            o.velocity = velocity;
            o.level = level;
            o.layers = 4;
            let opts = common::options(&format!("current-{tag}-{backend:?}"), until);
            let r = run(build(&s, Some(dp)).unwrap(), None, &opts).unwrap();
            assert!(r.instability.is_none(), "{tag}: {:?}", r.instability);
            got.push(r);
        }
        let (cpu, dev) = (&got[0], &got[1]);
        assert!(
            dev.summary.backend.starts_with("gpu"),
            "{}",
            dev.summary.backend
        );
        let (uc, ud) = (last(cpu, "u_2_mid", 0), last(dev, "u_2_mid", 0));
        let (ec, ed) = (last(cpu, "eta_3", 0), last(dev, "eta_3", 0));
        let (bc, bd) = (
            cpu.summary.open_boundaries.as_ref().unwrap(),
            dev.summary.open_boundaries.as_ref().unwrap(),
        );
        println!(
            "{tag}: u at mid-depth {uc:.5} / {ud:.5} m/s, η at 3 m {ec:.5} / {ed:.5} m, outlet removed {} / {}, closure {:e} (CPU / device)",
            bc.planes[1].removed, bd.planes[1].removed, bd.closure_error
        );
        assert!(
            (ud - uc).abs() <= 0.01 * uc.abs(),
            "{tag}: u {ud} on the device, {uc} on the CPU"
        );
        assert!(
            (ed - ec).abs() <= 1e-3,
            "{tag}: η {ed} on the device, {ec} on the CPU"
        );
        assert_eq!(
            bd.closure_error, 0.0,
            "{tag}: the device's books close exactly"
        );
        for (pc, pd) in bc.planes.iter().zip(&bd.planes) {
            for (c, d) in [(pc.created, pd.created), (pc.removed, pd.removed)] {
                let tol = (0.02 * c as f64).max(2.0);
                assert!(
                    (c as f64 - d as f64).abs() <= tol,
                    "{tag}, {}: {pd:?} on the device, {pc:?} on the CPU",
                    pc.plane
                );
            }
        }
        assert!(bd.planes[0].created > 0, "{tag}: the current enters");
    }
}
