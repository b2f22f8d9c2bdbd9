//! The device's pair sums against the CPU backend's (sph_core::interact) on the DBC bench
//! scenes, 2-D and 3-D, fluid and wall particles, with the particles stirred (random velocities and densities) so that
//! every term works: pressure, artificial viscosity, diffusion with the hydrostatic
//! correction, gravity.
//!
//! Reference: the CPU's one-pair-at-a-time loop (`interact_reference`, the order the device
//! sums in; the CPU's eight-lane loop is checked against it in scenarios/tests/pair_lanes.rs),
//! given the same sorted particles, cell ranges and packed records. The device sums the same
//! pairs in the same order, but its square root and division
//! may differ from the CPU's in the last bits (Vulkan allows 2.5 ulp for a division) and its
//! compiler may fuse multiply–adds, so each particle's result is bounded against the size of
//! its terms: the pair count must be equal, the acceleration within 1e-5 of Σ|terms| ≈
//! |ace − g| + |g|, dρ/dt within 1e-5 of its own size plus ρ0 · 1e-3 s⁻¹ (2e-4 on GL).
//!
//! GL is looser on dρ/dt: GLSL lets a division go through a reciprocal and lets a·b + c be
//! fused (which of these llvmpipe's GL does is not known here), and the continuity and
//! diffusion terms of a stirred particle cancel to a sum much smaller than they are, so
//! their last bits show. Measured on Mesa's llvmpipe: dρ/dt within 8.3e-5 of its
//! scale in 2-D and 4.9e-6 in 3-D on GL, within 0 (the same bits) on Vulkan; the acceleration
//! within 5.0e-6 on both.

mod common;

use common::{device, scene};
use gpu::interact::{Interact, DERIV_WORDS};
use gpu::{buffer, Device};
use sph_core::{Grid, Kind};

fn compare(dev: &Device, name: &str, dp: f64) {
    let built = scene(name, dp, |_| {});
    let model = &built.model;
    let mut p = built.state.particles.clone();
    let mut s = 0x2545_f491_u64;
    let mut rnd = || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    for i in 0..p.len() {
        if p.kind[i] == Kind::Fluid {
            p.vel[i] = [rnd() as f32, rnd() as f32 * 0.5, rnd() as f32];
            p.rho[i] *= 1.0 + 0.01 * rnd() as f32;
        }
    }
    let mut grid = Grid::new(model);
    grid.sort(&mut p);
    let press: Vec<f32> = p.rho.iter().map(|&r| model.eos.pressure_f32(r)).collect();
    let mut packed = vec![];
    sph_core::interact::pack(model, &p, &press, &mut packed);
    let mut cols = sph_core::columns::Columns::default();
    cols.fill(model, &p, &press, &[]);
    let mut cpu = vec![];
    sph_core::interact::interact_reference(model, &grid, &cols, &mut cpu);

    let words: Vec<f32> = packed
        .iter()
        .flat_map(|k| {
            [
                k.x[0],
                k.x[1],
                k.x[2],
                k.rho,
                k.v[0],
                k.v[1],
                k.v[2],
                k.p_r,
                k.inv_rho,
                k.vol,
                f32::from_bits(k.kind),
            ]
        })
        .collect();
    let n = p.len();
    let pk = buffer::upload(dev, "packed", &words);
    let start = buffer::upload(dev, "start", &grid.start);
    let cell_of = buffer::upload(dev, "cell of", &grid.cell_of);
    let out = buffer::storage::<f32>(dev, "deriv", n * DERIV_WORDS);
    let mut enc = dev
        .device
        .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: None });
    let k = Interact::new(dev);
    let no_visc = buffer::storage::<[f32; 4]>(dev, "visc", 1);
    let visc = (&no_visc, false);
    k.record(
        dev, &mut enc, model, &grid, n as u32, &pk, &start, &cell_of, &out, visc,
    );
    dev.queue.submit([enc.finish()]);
    let got: Vec<f32> = buffer::read_back(dev, &out, n * DERIV_WORDS).unwrap();

    let drho_tol = if dev.info.backend == wgpu::Backend::Gl {
        2e-4
    } else {
        1e-5
    };
    let g = model.g_abs();
    let rho0 = model.rho0();
    let (mut worst_a, mut worst_d, mut fluid, mut walls) = (0.0f64, 0.0f64, 0, 0);
    for (i, c) in cpu.iter().enumerate() {
        let d = &got[DERIV_WORDS * i..DERIV_WORDS * (i + 1)];
        assert_eq!(d[5].to_bits(), c.pairs, "{name}: particle {i} pairs");
        if p.kind[i] != Kind::Fluid {
            // A DBC wall particle: continuity over its fluid neighbours, no acceleration.
            walls += (c.pairs > 0) as usize;
            assert_eq!(&d[..3], &[0.0; 3], "{name}: wall {i} ace");
            let dd = (d[3] as f64 - c.drho as f64).abs();
            let scale = (c.drho as f64).abs() + rho0 * 1e-3;
            worst_d = worst_d.max(dd / scale);
            assert!(
                dd <= drho_tol * scale,
                "{name}: wall {i} drho {} vs {}",
                d[3],
                c.drho
            );
            continue;
        }
        fluid += 1;
        let da = (0..3)
            .map(|k| (d[k] as f64 - c.ace[k] as f64).powi(2))
            .sum::<f64>()
            .sqrt();
        let size = (0..3)
            .map(|k| (c.ace[k] as f64 - model.gravity[k]).powi(2))
            .sum::<f64>()
            .sqrt()
            + g;
        worst_a = worst_a.max(da / size);
        assert!(
            da <= 1e-5 * size,
            "{name}: particle {i} ace {:?} vs {:?}",
            &d[..3],
            c.ace
        );
        let dd = (d[3] as f64 - c.drho as f64).abs();
        let scale = (c.drho as f64).abs() + rho0 * 1e-3;
        worst_d = worst_d.max(dd / scale);
        assert!(
            dd <= drho_tol * scale,
            "{name}: particle {i} drho {} vs {}",
            d[3],
            c.drho
        );
        assert!(
            (d[4] as f64 - c.visc as f64).abs() <= 1e-5 * (c.visc as f64).abs() + 1e-12,
            "{name}: particle {i} visc {} vs {}",
            d[4],
            c.visc
        );
    }
    println!(
        "{name}: {fluid} fluid particles and {walls} wet DBC wall particles, acceleration within {worst_a:.1e}, dρ/dt within {worst_d:.1e} of their scales"
    );
}

#[test]
fn the_device_pair_sums_match_the_cpu_backend() {
    let Some(dev) = device() else { return };
    compare(&dev, "bench-2d", 0.02);
    compare(&dev, "bench-3d", 0.03);
}
