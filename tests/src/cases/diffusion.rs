//! The density diffusion of Fourtakas et al. (2019) vanishes on an exactly hydrostatic density
//! field, while Molteni–Colagrossi's does not: in the interior a linear profile has no
//! Laplacian, but where the kernel is truncated (free surface, walls) MC diffuses the
//! hydrostatic gradient itself, which is why the paper uses Fourtakas (PHYSICS.md).
//! Reference: the definition of both terms; the fluid is at rest, so the continuity part is
//! zero and only D_a remains. One evaluation of the interactions: the same in both tiers.

use super::Case;
use crate::{builtin, Bound, CaseReport, Check, Tier};
use scenarios::build::build;
use sph_core::{Compute, Cpu, Kind};

pub const CASE: Case = Case {
    name: "diffusion",
    title: "Density diffusion on a hydrostatic field",
    reference: "definition of the Molteni–Colagrossi and Fourtakas terms (PHYSICS.md)",
    page: "validation.md",
    fast: "still tank dp 0.02 m, one evaluation; Fourtakas ≤ 1e-3 (linear), 3e-2 (Tait) of MC",
    full: "the same",
    run,
};

fn max_interior_drho(eos: &str, diffusion: &str) -> f64 {
    let mut scene = builtin("still-tank-2d");
    scene.physics.eos = serde_json::from_str(&format!("\"{eos}\"")).unwrap();
    scene.physics.diffusion = serde_json::from_str(&format!("\"{diffusion}\"")).unwrap();
    let mut b = build(&scene, None).unwrap();
    let mut s = Cpu::new(&b.model);
    s.sort(&b.model, &mut b.state);
    let p = &b.state.particles;
    let press: Vec<f32> = p.rho.iter().map(|&r| b.model.eos.pressure_f32(r)).collect();
    let mut d = vec![];
    let mut cols = sph_core::columns::Columns::default();
    cols.fill(&b.model, p, &press, &[]);
    sph_core::interact::interact(&b.model, s.grid(), &cols, &mut d);
    (0..p.len())
        .filter(|&i| p.kind[i] == Kind::Fluid)
        .map(|i| d[i].drho.abs() as f64)
        .fold(0.0, f64::max)
}

fn run(tier: Tier) -> CaseReport {
    let mut c = Check::new(CASE.name, tier, "still-tank-2d, dp 0.02 m, fluid at rest");
    for eos in ["linear", "tait"] {
        let mc = max_interior_drho(eos, "molteni");
        let ft = max_interior_drho(eos, "fourtakas");
        // MC must diffuse the hydrostatic gradient where the kernel is truncated.
        c.figure(
            format!("{eos}: max |dρ/dt|, Molteni–Colagrossi"),
            mc,
            "kg m⁻³ s⁻¹",
            Bound::AtLeast(1.0),
        );
        // Linear EOS: the hydrostatic difference is exact, what remains is f32 round-off of
        // ρ ≈ 1000 (5e-4 of MC measured). Tait: the term uses ρ0[(1 + ρ0 g Δz/B)^(1/γ) − 1]
        // for a pair, which differs from the exact Tait hydrostatic difference by a relative
        // (1 − 1/γ)·ρ0 g H/B ≈ 1.5% at this depth and c0; the bound allows twice that.
        let bound = if eos == "linear" { 1e-3 } else { 3e-2 };
        c.figure(
            format!("{eos}: Fourtakas / Molteni–Colagrossi"),
            ft / mc,
            "",
            Bound::AtMost(bound),
        );
    }
    c.finish()
}
