//! Load bands on a plate holding back still water, against hydrostatics: a band [a, b] of a
//! vertical wall feels ρ0 g ∫ (H − z) dz over its wetted part.
//!
//! An SPH body's load is spread over its particles within the kernel's reach (2h) of the
//! water; smoothing a linear distribution with a symmetric kernel leaves it linear, so the
//! bands away from the bed hold their share closely: bound 1% on the bands from z = 0.1 to
//! 0.3 m (measured within 0.2%). The band the surface cuts (0.3–0.4 m) takes 3%: its reference
//! load (H − 0.3)²/2 moves 5% per dp/4 of surface height, the settled surface's uncertainty
//! (measured +0.2%). The bottom band shares the water in the corner with the bed, which is not
//! part of the body (measured −4.8%, bound 6%), and so does the whole (−2.1%, bound 3%). The
//! bands add up to the body's force (round-off). dp 0.01 m, 0.6 s; the fast tier at CFL 0.4.

use super::{completed, pct, Case};
use crate::bodies::records;
use crate::{run_scene_dir, Bound, CaseReport, Check, Tier};

pub const CASE: Case = Case {
    name: "plate-bands",
    title: "Load bands on a plate against hydrostatics, 2-D",
    reference: "hydrostatics, ρ0 g ∫ (H − z) dz per band",
    page: "bodies.md",
    fast: "dp 0.01 m, CFL 0.4, 0.6 s; bands 1% (surface band 3%, bed band 6%), whole 3%",
    full: "dp 0.01 m, CFL 0.2, 0.6 s; the same bounds",
    run,
};

const SCENE: &str = r#"{
  "format": 1, "name": "plate-bands-2d", "dim": 2, "dp": 0.01, "end_time": 0.6,
  "physics": { "eos": "tait", "coefsound": 20, "coefh": 1.5, "cfl": 0.2, "alpha": 0.02,
               "diffusion": "fourtakas", "delta": 0.1, "walls": "mdbc" },
  "fluid": [{ "box": { "min": [0, 0, 0], "max": [0.5, 0, 0.4] } }],
  "walls": [{ "tank": { "min": [0, 0, 0], "max": [0.6, 0, 0.6], "layers": 5 } }],
  "bodies": [{
    "name": "plate",
    "shape": { "box": { "min": [0.5, 0, 0], "max": [0.54, 0, 0.5], "layers": 4 } },
    "mass": { "density": 2000 },
    "joint": "fixed",
    "load_bands": [0, 0.1, 0.2, 0.3, 0.4, 0.5]
  }],
  "output": { "vtk_interval": 0, "gauge_interval": 0.01 }
}"#;

fn run(tier: Tier) -> CaseReport {
    let mut c = Check::new(
        CASE.name,
        tier,
        "plate holding back 0.4 m of water, dp 0.01 m, 0.6 s, means from 0.3 s",
    );
    let mut s = scenarios::validate::parse(SCENE).expect("valid scene");
    super::fast_cfl(tier, &mut s);
    let (r, dir) = run_scene_dir(&s, None, None, "plate-bands-2d");
    if !completed(&mut c, &r) {
        return c.finish();
    }
    let b = studies::body_bands::BandLoads::read(&dir, "plate").expect("band record");
    let mean_fx = |k: usize| {
        let v: Vec<f64> = b
            .rows
            .iter()
            .filter(|row| row.0 >= 0.3)
            .map(|row| row.1[k][0])
            .collect();
        v.iter().sum::<f64>() / v.len() as f64
    };
    let (rho_g, depth) = (1000.0 * 9.81, 0.4);
    let wetted = |lo: f64, hi: f64| {
        let hi = hi.min(depth);
        rho_g * ((depth - lo).powi(2) - (depth - hi).max(0.0).powi(2)) / 2.0
    };
    let mut total = 0.0;
    for (k, tol) in [6.0, 1.0, 1.0, 3.0].into_iter().enumerate() {
        let (lo, hi) = (b.edges[k], b.edges[k + 1]);
        let sph = mean_fx(k);
        total += sph;
        c.figure(
            format!("band {lo:.1}–{hi:.1} m against hydrostatics"),
            pct(sph, wetted(lo, hi)),
            "%",
            Bound::Abs(tol),
        );
    }
    total += mean_fx(4);
    let whole = rho_g * depth * depth / 2.0;
    c.figure(
        "all bands against ρ0 g H²/2",
        pct(total, whole),
        "%",
        Bound::Abs(3.0),
    );
    let fx = records(&r, "plate").last().expect("records").fluid.force.x;
    let last: f64 = b.rows.last().expect("rows").1.iter().map(|f| f[0]).sum();
    c.figure(
        "bands' sum against the body's force, last row",
        ((last - fx) / fx).abs(),
        "",
        Bound::AtMost(1e-6),
    );
    c.finish()
}
