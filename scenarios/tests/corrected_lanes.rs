//! The mDBC wall refresh with its corrected-interpolation sums in eight f32 lanes (what runs
//! use: `sph_core::mdbc::Sums::Lanes`; open-boundary buffers extrapolate their density through
//! the same sums) against the reference that sums one neighbour at a time in f64
//! (`Sums::Reference`), on mDBC scenes in 2-D and 3-D: a dam break, the 2-D wave flume (open
//! boundaries), the Kleefsman box and the paper's cylinder flume. The fluid is stirred (random
//! velocities, densities ±0.5%) so that the interpolation has a gradient to extrapolate and the
//! mirrored velocities a flow to mirror; each slip rule is run.
//!
//! Every build of the lanes the CPU can run (baseline, AVX2, AVX-512) gives the same bits. Against the reference, the lanes sum V, V(ρ − ρ0) and the moments in f32 (the
//! eight lanes then added in f64), and read positions in f32 relative to the domain's origin as
//! the pair loop does. Bounds: each wall density within 2.5e-4 kg/m³ (4 ulp of an f32 density
//! near ρ0; the stirring moves the fluid's densities by ±5 kg/m³, so the bound is 5e-5 of
//! that variation) and each mirrored velocity within 3e-5 of the fluid's largest speed (f32
//! sums of 30–300 neighbours).

use sph_core::columns::Columns;
use sph_core::mdbc::{refresh_walls, Sums};
use sph_core::{Isa, Kind, WallSlip};

mod stirred;
use stirred::{stirred, Stirred};

fn compare(name: &str, dp: f64) {
    let (Stirred { model, p, grid }, _) = stirred(name, dp, 0x2545_f491);
    let model = &model;
    let walls: Vec<u32> = (0..p.len() as u32)
        .filter(|&i| p.kind[i as usize].is_boundary())
        .collect();
    let vmax = p
        .vel
        .iter()
        .zip(&p.kind)
        .filter(|(_, &k)| k == Kind::Fluid)
        .map(|(v, _)| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt())
        .fold(0.0f32, f32::max);
    let mut cols = Columns::default();
    cols.fill_motion(model, &p);
    cols.fill_sources(model, &p);
    for slip in [WallSlip::NoSlip, WallSlip::FreeSlip, WallSlip::WallVelocity] {
        let run = |sums: Sums| {
            let mut q = p.clone();
            let (mut buf, mut visc) = (vec![], vec![]);
            refresh_walls(
                model,
                &model.ghost,
                &grid,
                &cols,
                &mut q,
                &walls,
                &mut buf,
                &mut visc,
                slip,
                sums,
            );
            (q.rho, visc)
        };
        let (rho_l, visc_l) = run(Sums::Lanes(Isa::detect()));
        for isa in Isa::available() {
            let (rho_b, visc_b) = run(Sums::Lanes(isa));
            assert!(
                rho_l == rho_b && visc_l == visc_b,
                "{name} {slip:?}: the {isa:?} build gives other bits"
            );
        }
        let (rho_r, visc_r) = run(Sums::Reference);
        let (mut worst_r, mut worst_v, mut raised) = (0.0f32, 0.0f32, 0);
        for &w in &walls {
            let w = w as usize;
            let d = (rho_l[w] - rho_r[w]).abs();
            worst_r = worst_r.max(d);
            raised += (rho_r[w] > model.rho0() as f32) as usize;
            assert!(
                d <= 2.5e-4,
                "{name} {slip:?}: wall {w} density {} against {}",
                rho_l[w],
                rho_r[w]
            );
            if slip.mirrors() {
                for k in 0..3 {
                    let dv = (visc_l[w][k] - visc_r[w][k]).abs();
                    worst_v = worst_v.max(dv / vmax);
                    assert!(
                        dv <= 3e-5 * vmax,
                        "{name} {slip:?}: wall {w} velocity {:?} against {:?}",
                        visc_l[w],
                        visc_r[w]
                    );
                }
            }
        }
        println!(
            "{name} {slip:?}: {} walls ({raised} above ρ0), densities within {worst_r:.1e} \
             kg/m³, velocities within {worst_v:.1e} of the largest speed",
            walls.len()
        );
        assert!(raised > 0, "{name}: no wall took a density from the fluid");
    }
}

#[test]
fn the_lanes_match_the_f64_reference() {
    compare("dambreak-2d", 0.02);
    compare("waves-regular-2d", 0.05);
    compare("kleefsman-3d", 0.05);
    compare("cylinder-t14br2-quick-3d", 0.05);
}
