//! The pair loop in lanes (sph_core::lanes, what every run uses) against the one-pair-at-a-
//! time reference loop (`sph_core::interact::interact_reference`) on a dam break (2-D, mDBC),
//! the wave flume (2-D, open-boundary buffers, mDBC), the 3-D bench (DBC) and the Kleefsman
//! box (3-D, mDBC), the fluid stirred (random velocities, densities ±0.5%) so that every term
//! works, with and without a no-slip wall velocity.
//!
//! Every build of the loop the CPU can run gives the same bits: the baseline (SSE2, what a CPU
//! without AVX2 runs), AVX2 and AVX-512 (sixteen lanes added into the same eight sums). Both
//! loops evaluate each pair with the same f32 operations; the lanes add them in
//! another order (eight running sums, then a fixed tree). Bounds: the pair counts and the
//! viscous dt term (a maximum, exact in any order) identical; the acceleration within 1e-5 of
//! its terms' size |a − g| + |g|, dρ/dt within 1e-5 of its RMS over the fluid, a DBC wall's
//! within 1e-5 of its RMS over the walls (f32 round-off of sums of 30–300 terms in another
//! order; a particle's own dρ/dt can be a near-cancellation of terms 10⁴ times larger, so its
//! own size is no scale for the round-off).

use sph_core::columns::Columns;
use sph_core::interact::{interact, interact_on, interact_reference};
use sph_core::Isa;
use sph_core::Kind;

mod stirred;
use stirred::{stirred, Stirred};

fn compare(name: &str, dp: f64) {
    let (Stirred { model, p, grid }, mut rng) = stirred(name, dp, 0x9e37_79b9);
    let model = &model;
    let mut rnd = || rng.next();
    let press: Vec<f32> = p.rho.iter().map(|&r| model.eos.pressure_f32(r)).collect();
    let no_slip: Vec<[f32; 3]> = (0..p.len())
        .map(|_| [rnd() as f32, rnd() as f32, rnd() as f32])
        .collect();
    let g = model.g_abs();
    for (walls, visc) in [("walls' own velocity", &[][..]), ("no-slip", &no_slip[..])] {
        let mut cols = Columns::default();
        cols.fill(model, &p, &press, visc);
        let (mut lanes, mut reference) = (vec![], vec![]);
        interact(model, &grid, &cols, &mut lanes);
        for isa in Isa::available() {
            let mut other = vec![];
            interact_on(model, &grid, &cols, &mut other, isa);
            assert!(lanes == other, "{name}: the {isa:?} build gives other bits");
        }
        interact_reference(model, &grid, &cols, &mut reference);
        let fluid_of = |i: usize| matches!(p.kind[i], Kind::Fluid | Kind::Buffer);
        let sq: Vec<f64> = (0..p.len())
            .filter(|&i| fluid_of(i))
            .map(|i| (reference[i].drho as f64).powi(2))
            .collect();
        let rms = (sq.iter().sum::<f64>() / sq.len() as f64).sqrt();
        let wall_sq: Vec<f64> = (0..p.len())
            .filter(|&i| !fluid_of(i))
            .map(|i| (reference[i].drho as f64).powi(2))
            .collect();
        let wall_rms = (wall_sq.iter().sum::<f64>() / wall_sq.len().max(1) as f64).sqrt();
        let (mut worst_a, mut worst_d, mut worst_w, mut fluid) = (0.0f64, 0.0f64, 0.0f64, 0);
        for (i, (l, r)) in lanes.iter().zip(&reference).enumerate() {
            assert_eq!(l.pairs, r.pairs, "{name}: particle {i} pairs");
            assert_eq!(
                l.visc.to_bits(),
                r.visc.to_bits(),
                "{name}: particle {i} visc"
            );
            if !fluid_of(i) {
                // DBC walls sum their fluid neighbours in lanes too; mDBC walls and bodies
                // take the reference's loop.
                assert_eq!(l.ace, r.ace, "{name}: boundary particle {i}");
                assert_eq!(l.exchange, r.exchange, "{name}: boundary particle {i}");
                if l.drho != r.drho {
                    let dd = (l.drho as f64 - r.drho as f64).abs();
                    worst_w = worst_w.max(dd / wall_rms);
                }
                continue;
            }
            fluid += 1;
            let da = (0..3)
                .map(|k| (l.ace[k] as f64 - r.ace[k] as f64).powi(2))
                .sum::<f64>()
                .sqrt();
            let size = (0..3)
                .map(|k| (r.ace[k] as f64 - model.gravity[k]).powi(2))
                .sum::<f64>()
                .sqrt()
                + g;
            worst_a = worst_a.max(da / size);
            let dd = (l.drho as f64 - r.drho as f64).abs();
            worst_d = worst_d.max(dd / rms);
        }
        println!(
            "{name} ({walls}): {fluid} fluid particles, acceleration within {worst_a:.1e}, \
             dρ/dt within {worst_d:.1e} of their scales, walls' dρ/dt within {worst_w:.1e}; \
             builds {:?} identical",
            Isa::available()
        );
        assert!(worst_a <= 1e-5, "{name}: acceleration {worst_a:.2e}");
        assert!(worst_d <= 1e-5, "{name}: dρ/dt {worst_d:.2e}");
        assert!(worst_w <= 1e-5, "{name}: walls' dρ/dt {worst_w:.2e}");
    }
}

#[test]
fn the_lanes_match_the_one_pair_loop() {
    compare("dambreak-2d", 0.02);
    compare("waves-regular-2d", 0.05);
    compare("bench-3d", 0.03);
    compare("kleefsman-3d", 0.05);
    compare("floating-box-2d", 0.02);
    compare("floating-box-3d", 0.04);
}
