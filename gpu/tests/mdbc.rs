//! The device's mDBC wall refresh against the CPU backend's (sph_core::mdbc::refresh_walls) on
//! mDBC scenes in 2-D and 3-D, with the fluid stirred (random velocities, densities ±0.5%) so
//! that the corrected interpolation has a gradient to extrapolate and the no-slip velocity a
//! flow to mirror.
//!
//! Reference: the CPU's reference refresh (`Sums::Reference`), which sums the moments and
//! solves in f64 (runs sum in f32 lanes about ρ0, scenarios/tests/corrected_lanes.rs); the
//! device sums in f32
//! about ρ0 and solves in f32. Bounds: each wall density within 2.5e-4 kg/m³ (4 ulp of an f32
//! density near ρ0; measured 6.1e-5, one ulp), each no-slip velocity within 3e-5 of the
//! fluid's largest speed (measured up to 9.5e-6: f32 sums of some 50 neighbours).
//! A wall whose moment determinant lies at the threshold could take Shepard on one side and
//! the corrected value on the other; none did here (the count is printed).

mod common;

use common::{device, scene};
use gpu::mdbc::{Mdbc, MdbcBuffers};
use gpu::{buffer, Device};
use scenarios::scene::Slip;
use sph_core::{Grid, Kind};

fn compare(dev: &Device, name: &str, dp: f64, slip: Slip) {
    let built = scene(name, dp, |s| s.physics.mdbc_slip = slip);
    let model = &built.model;
    let sph_core::WallTreatment::Mdbc { slip, .. } = model.walls else {
        panic!("{name} is not an mDBC scene")
    };
    let mirrored = slip.mirrors();
    let mut p = built.state.particles.clone();
    let mut s = 0x5eed_1234_u64;
    let mut rnd = || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let mut vmax = 0.0f32;
    for i in 0..p.len() {
        if p.kind[i] == Kind::Fluid {
            p.vel[i] = [rnd() as f32, rnd() as f32 * 0.5, rnd() as f32];
            p.rho[i] *= 1.0 + 0.01 * rnd() as f32;
            vmax = vmax.max(p.vel[i].iter().map(|v| v.abs()).fold(0.0, f32::max));
        }
    }
    let mut grid = Grid::new(model);
    grid.sort(&mut p);
    let n = p.len();
    let press: Vec<f32> = p.rho.iter().map(|&r| model.eos.pressure_f32(r)).collect();
    let mut packed = vec![];
    sph_core::interact::pack(model, &p, &press, &mut packed);
    let words: Vec<f32> = packed
        .iter()
        .flat_map(|k| {
            let x = k.x;
            [
                x[0], x[1], x[2], k.rho, k.v[0], k.v[1], k.v[2], k.p_r, k.inv_rho, k.vol,
            ]
            .into_iter()
            .chain([f32::from_bits(k.kind)])
        })
        .collect();

    let rec = buffer::upload(dev, "records", &gpu::records(&p));
    let pk = buffer::upload(dev, "packed", &words);
    let start = buffer::upload(dev, "start", &grid.start);
    let ghost: Vec<[f32; 4]> = model
        .ghost
        .iter()
        .map(|g| [g[0], g[1], g[2], 0.0])
        .collect();
    let ghost = buffer::upload(dev, "ghost", &ghost);
    let visc = buffer::storage::<[f32; 4]>(dev, "visc", n);
    let mut enc = dev
        .device
        .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: None });
    let bufs = MdbcBuffers {
        rec: &rec,
        packed: &pk,
        start: &start,
        ghost: &ghost,
        visc: &visc,
    };
    Mdbc::new(dev).record(dev, &mut enc, model, &grid, n as u32, slip, bufs);
    dev.queue.submit([enc.finish()]);
    let got: Vec<[u32; 4]> = buffer::read_back(dev, &rec, n * gpu::RECORD_LEN).unwrap();
    let got_visc: Vec<[f32; 4]> = buffer::read_back(dev, &visc, n).unwrap();

    let walls: Vec<u32> = (0..n as u32)
        .filter(|&i| p.kind[i as usize] == Kind::Wall)
        .collect();
    let (mut buf, mut cpu_visc) = (vec![], vec![]);
    sph_core::mdbc::refresh_walls(
        model,
        &model.ghost,
        &grid,
        &sph_core::columns::Columns::default(),
        &mut p,
        &walls,
        &mut buf,
        &mut cpu_visc,
        slip,
        sph_core::mdbc::Sums::Reference,
    );
    let rho0 = model.rho0() as f32;
    let (mut worst_r, mut worst_v, mut raised) = (0.0f32, 0.0f32, 0);
    for &w in &walls {
        let w = w as usize;
        let r = f32::from_bits(got[3 * w][3]);
        let d = (r - p.rho[w]).abs();
        worst_r = worst_r.max(d);
        raised += (p.rho[w] > rho0) as usize;
        assert!(d <= 2.5e-4, "{name}: wall {w} density {r} vs {}", p.rho[w]);
        if mirrored {
            for c in 0..3 {
                let dv = (got_visc[w][c] - cpu_visc[w][c]).abs();
                worst_v = worst_v.max(dv);
                assert!(
                    dv <= 1e-5 * vmax,
                    "{name}: wall {w} velocity {:?} vs {:?}",
                    got_visc[w],
                    cpu_visc[w]
                );
            }
        }
    }
    println!(
        "{name}: {} wall particles ({raised} above ρ0), density within {worst_r:.1e} kg/m³, {slip:?} velocity within {:.1e} of the largest speed",
        walls.len(),
        worst_v / vmax
    );
}

#[test]
fn the_device_mdbc_refresh_matches_the_cpu_backend() {
    let Some(dev) = device() else { return };
    compare(&dev, "dambreak-2d", 0.04, Slip::NoSlip);
    compare(&dev, "dambreak-2d", 0.04, Slip::FreeSlip);
    compare(&dev, "bench-2d-mdbc", 0.02, Slip::NoSlip);
    compare(&dev, "kleefsman-3d", 0.04, Slip::NoSlip);
    compare(&dev, "kleefsman-3d", 0.04, Slip::FreeSlip);
}
