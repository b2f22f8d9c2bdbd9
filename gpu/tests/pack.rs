//! The device's equation of state and neighbour records against the CPU backend's, on a 2-D
//! dam break (Tait, γ = 7) and a 2-D still tank with a linear EOS.
//!
//! Reference: the CPU backend (sph_core::interact::pack). Positions (the device's two-word
//! positions less the origin, rounded once), densities, velocities and kinds must match bit
//! for bit; P/ρ, 1/ρ and m/ρ within 3 ulp
//! (Vulkan allows 2.5 ulp for a division; the pressure's multiplications are exact).
//!
//! Runs on any adapter wgpu finds. Without one it is skipped with a message, unless
//! SPINDRIFT_REQUIRE_GPU=1 (as `.ci/run` sets, after installing Mesa's lavapipe).

mod common;

use common::{device, scene};
use gpu::{buffer, pack::Pack, Device};
use sph_core::interact::Packed;

fn ulps(a: f32, b: f32) -> u32 {
    (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs() as u32
}

fn compare(dev: &Device, name: &str, dp: f64, edit: impl Fn(&mut scenarios::scene::Scene)) {
    let built = scene(name, dp, edit);
    let (model, p) = (&built.model, &built.state.particles);
    let press: Vec<f32> = p.rho.iter().map(|&r| model.eos.pressure_f32(r)).collect();
    let mut cpu = vec![];
    sph_core::interact::pack(model, p, &press, &mut cpu);

    let rec = buffer::upload(dev, "records", &gpu::records(p));
    let out = buffer::storage::<Packed>(dev, "packed", p.len());
    let mut enc = dev
        .device
        .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: None });
    Pack::new(dev).record(dev, &mut enc, model, p.len() as u32, &rec, &out);
    dev.queue.submit([enc.finish()]);
    let words: Vec<u32> = buffer::read_back(dev, &out, 11 * p.len()).unwrap();
    let mut worst = 0;
    for (i, c) in cpu.iter().enumerate() {
        let g = &words[11 * i..11 * i + 11];
        let f = |k: usize| f32::from_bits(g[k]);
        let exact = [
            (c.x[0], f(0)),
            (c.x[1], f(1)),
            (c.x[2], f(2)),
            (c.rho, f(3)),
            (c.v[0], f(4)),
            (c.v[1], f(5)),
            (c.v[2], f(6)),
        ];
        for (k, (a, b)) in exact.iter().enumerate() {
            assert_eq!(a.to_bits(), b.to_bits(), "{name} particle {i} word {k}");
        }
        assert_eq!(c.kind, g[10], "{name} particle {i} kind");
        for (k, (a, b)) in [(c.p_r, f(7)), (c.inv_rho, f(8)), (c.vol, f(9))]
            .iter()
            .enumerate()
        {
            let d = ulps(*a, *b);
            worst = worst.max(d);
            assert!(
                d <= 3,
                "{name} particle {i} word {}: {a} vs {b} ({d} ulp)",
                7 + k
            );
        }
    }
    println!("{name}: {} particles, worst {worst} ulp", p.len());
}

#[test]
fn pack_matches_the_cpu_backend() {
    let Some(dev) = device() else { return };
    compare(&dev, "dambreak-2d", 0.02, |_| {});
    compare(&dev, "still-tank-2d", 0.02, |s| {
        s.physics.eos = scenarios::scene::EosKind::Linear;
    });
}
