//! A 2-D still-water tank with mDBC walls (1 m × 0.5 m of water) stays hydrostatic and level.
//!
//! References and bounds:
//! - hydrostatics p = ρ0 g (H − z): time-averaged probe pressures over the last second within
//!   2% (Shepard interpolation over a settled lattice is accurate to well under 1%, the margin
//!   covers the weak acoustic oscillation that SPH keeps);
//! - no fluid particle crosses a wall (exact: any crossing is a failure);
//! - the free surface stays level: the two elevation gauges agree within dp/4 and the surface
//!   stays within dp/2 of H (a lattice particle is dp wide);
//! - drift: the mean surface level moves by less than 1 mm between the second second and the
//!   last one, and the largest fluid speed stays below 1% of √(gH) (what the f32 fields must
//!   not spoil).
//!
//! Fast tier: dp 0.025 m (H/dp 20) at CFL 0.4 for 3 s; full: dp 0.02 m (H/dp 25) for 5 s. The spacing must
//! divide the depth: at dp 0.04 m, which does not, the surface stood 0.9 dp above H and the
//! probes read 3–15% high (measured).

use super::{completed, pct, Case};
use crate::{builtin, run_scene, series, Bound, CaseReport, Check, Tier};

pub const CASE: Case = Case {
    name: "still-water",
    title: "Still water with mDBC stays hydrostatic",
    reference: "hydrostatics p = ρ0 g (H − z); a still surface",
    page: "validation.md",
    fast: "dp 0.025 m (H/dp 20), CFL 0.4, 3 s; pressure 2%, drift 1 mm, speed 1% √(gH)",
    full: "dp 0.02 m (H/dp 25), 5 s; the same bounds",
    run,
};

fn run(tier: Tier) -> CaseReport {
    let (dp, until) = tier.pick((0.025, 3.0), (0.02, 5.0));
    let mut c = Check::new(
        CASE.name,
        tier,
        format!("still-tank-2d, dp {dp} m, {until} s"),
    );
    let mut scene = builtin("still-tank-2d");
    super::fast_cfl(tier, &mut scene);
    let r = run_scene(&scene, Some(dp), Some(until), "still-water");
    if !completed(&mut c, &r) {
        return c.finish();
    }
    let (rho0, g, h) = (1000.0, 9.81, 0.5);
    for (name, z) in [
        ("p_z005", 0.05),
        ("p_z015", 0.15),
        ("p_z025", 0.25),
        ("p_z035", 0.35),
    ] {
        let s = series(&r, name);
        let last: Vec<f64> = s
            .iter()
            .filter(|p| p.0 >= until - 1.0)
            .map(|p| p.1[0])
            .collect();
        let mean = last.iter().sum::<f64>() / last.len() as f64;
        let exact = rho0 * g * (h - z);
        c.figure(
            format!("p at z = {z} m against ρ0 g (H − z)"),
            pct(mean, exact),
            "%",
            Bound::Abs(2.0),
        );
    }
    let p = &r.state.particles;
    let crossed = (0..p.len())
        .filter(|&i| p.kind[i] == sph_core::Kind::Fluid)
        .filter(|&i| {
            let x = p.pos[i];
            !(x[0] > 0.0 && x[0] < 1.0 && x[2] > 0.0)
        })
        .count();
    c.figure(
        "fluid particles through a wall",
        crossed as f64,
        "",
        Bound::Exact(0.0),
    );
    let a = series(&r, "eta_x02");
    let b = series(&r, "eta_x08");
    let level = |s: &scenarios::runner::Series, t0: f64, t1: f64| {
        let v: Vec<f64> = s
            .iter()
            .filter(|p| p.0 >= t0 && p.0 <= t1)
            .map(|p| p.1[0])
            .collect();
        v.iter().sum::<f64>() / v.len() as f64
    };
    let (mut tilt, mut off) = (0.0f64, 0.0f64);
    for (pa, pb) in a.iter().zip(b.iter()).filter(|p| p.0 .0 >= 0.5) {
        tilt = tilt.max((pa.1[0] - pb.1[0]).abs());
        off = off.max((pa.1[0] - h).abs());
    }
    c.figure(
        "largest tilt of the surface (two gauges), after 0.5 s",
        tilt / dp,
        "dp",
        Bound::AtMost(0.25),
    );
    c.figure(
        "largest distance of the surface from H",
        off / dp,
        "dp",
        Bound::AtMost(0.5),
    );
    let drift = level(a, until - 1.0, until) - level(a, 1.0, 2.0);
    c.figure(
        "mean surface level, last second minus 1–2 s",
        1e3 * drift,
        "mm",
        Bound::Abs(1.0),
    );
    let vmax = sph_core::guard::max_speed(p);
    c.figure(
        "largest fluid speed at the end / √(gH)",
        100.0 * vmax / (g * h).sqrt(),
        "%",
        Bound::AtMost(1.0),
    );
    c.finish()
}
