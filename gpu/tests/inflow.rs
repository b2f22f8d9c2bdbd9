//! The inlet's wave model summed on the device against the CPU's f64 model at the same
//! buffer points, through the run loop.
//!
//! Reference: the wave model itself, evaluated by the CPU backend in f64. Case: the paper's
//! steepest group (T14BR2, second order, 64 components: 4,224 modes), focused at the inlet
//! plane at the time compared so that the crest stands in the buffer (points above the
//! still-water level too): in the 2-D focused-wave flume at dp 0.1 m under each of the four
//! stretching rules, and in the paper's 3-D flume at 0.05 m, with a uniform return current.
//! The host lays the same points for both
//! backends (the row phases and levels are its own f64 arithmetic), so every buffer particle
//! is compared by id.
//!
//! Bound: the device's velocity within 2e-5 of the largest buffer speed of the CPU's. The
//! device sums in f32; measured 1.4–3.6e-6, any time after the focus, because the host
//! reduces each mode's phase at the plane to [0, 2π) in f64. Without that reduction the
//! case 900 s after the focus read 2.8e-5 and fails, and so does a device sum that leaves
//! out the second-order modes (9e-2).

mod common;

use scenarios::inflow::WaveInflow;
use scenarios::runner::run;
use scenarios::scene::BackendKind;
use sph_core::Kind;
use std::collections::HashMap;
use std::sync::Arc;
use waves::{PaperCase, Stretching};

const UNTIL: f64 = 0.01;
const FLUME: &str = "waves-focused-2d";

/// The buffer particles' velocities by id at the end of a run on `backend`, the group
/// focused at the inlet at the end, `repeats` repeat periods after its focus time.
fn buffer_velocities(
    scene: &str,
    backend: BackendKind,
    rule: Stretching,
    repeats: f64,
) -> HashMap<u32, [f32; 3]> {
    // The 3-D flume's periodic width must hold 4h.
    let dp = if scene == FLUME { 0.1 } else { 0.05 };
    let mut built = common::scene(scene, dp, |s| {
        s.physics.backend = backend;
        s.inlet.as_mut().unwrap().ramp = 0.0;
        s.bodies.clear();
    });
    let open = built.open.as_mut().unwrap();
    let inlet = open.zones[0].clone();
    let group = |t_focus: f64| {
        PaperCase::T14BR2
            .group()
            .components(64)
            .gravity(built.model.g_abs())
            .focus(inlet.at, t_focus)
            .stretching(rule)
            .build()
            .unwrap()
    };
    let repeat = group(0.0).repeat_period();
    if repeats > 0.0 {
        println!("repeat period {repeat:.2} s");
    }
    let group = group(UNTIL - repeats * repeat);
    open.zones[0].inflow = Arc::new(WaveInflow {
        wave: Box::new(group),
        swl: 1.0,
        ramp: 0.0,
        // A return current, which the device adds to the modes' sum.
        current: -0.05,
    });
    let tag = format!(
        "inflow-{scene}-{rule:?}-{repeats}-{}",
        backend == BackendKind::Gpu
    );
    let r = run(built, None, &common::options(&tag, UNTIL)).unwrap();
    assert!(r.instability.is_none(), "{tag}: {:?}", r.instability);
    let p = &r.state.particles;
    (0..p.len())
        .filter(|&i| p.kind[i] == Kind::Buffer)
        .map(|i| (p.id[i], p.vel[i]))
        .collect()
}

#[test]
fn the_device_sums_the_wave_model_as_the_cpu_evaluates_it() {
    if common::device().is_none() {
        return;
    }
    // The last: the crest the group makes again twenty repeat periods (900 s) after its
    // focus, where the phases ωt run to thousands of radians: with the phases summed in f32
    // on the device instead of reduced by the host, it read 2.8e-5 of the speed off. (The
    // components sit at (i + ½)Δω, so after an odd number of periods the linear part has
    // changed sign.)
    // And the 3-D flume of the paper's study (at dp 0.05 m), periodic across its width,
    // where the host copies the rows of one lateral position to the others.
    for (scene, rule, repeats) in [
        (FLUME, Stretching::None, 0.0),
        (FLUME, Stretching::Vertical, 0.0),
        (FLUME, Stretching::Extrapolation, 0.0),
        (FLUME, Stretching::Wheeler, 0.0),
        (FLUME, Stretching::Extrapolation, 20.0),
        ("cylinder-t14br2-quick-3d", Stretching::Extrapolation, 0.0),
    ] {
        let cpu = buffer_velocities(scene, BackendKind::Cpu, rule, repeats);
        let dev = buffer_velocities(scene, BackendKind::Gpu, rule, repeats);
        assert_eq!(cpu.len(), dev.len(), "{rule:?}: the same buffer points");
        let speed = |v: &[f32; 3]| v.iter().map(|c| c * c).sum::<f32>().sqrt();
        let top = cpu.values().map(speed).fold(0.0, f32::max);
        let mut worst = 0.0f32;
        for (id, vc) in &cpu {
            let vd = dev
                .get(id)
                .unwrap_or_else(|| panic!("{rule:?}: buffer id {id}"));
            let d = [0, 1, 2].map(|c| vd[c] - vc[c]);
            worst = worst.max(speed(&d));
        }
        println!(
            "{scene}, {rule:?}, {repeats} repeat periods after the focus: {} buffer points, largest speed {top:.4} m/s, worst difference {worst:.2e} m/s ({:.1e} of it)",
            cpu.len(),
            worst / top
        );
        assert!(
            top > 0.3,
            "{rule:?}: the crest stands in the buffer ({top} m/s)"
        );
        assert!(worst <= 2e-5 * top, "{rule:?}: {worst} m/s apart");
    }
}
