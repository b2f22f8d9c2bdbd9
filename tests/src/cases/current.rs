//! A steady current through the open flume: `current-2d`, a 0.5 m deep flume 4 m long with
//! an inlet imposing U = 0.2 m/s over still water and a radiating outlet (docs/waves.md
//! "A steady current").
//!
//! References and tolerances:
//! - continuity: in steady flow the discharge is the same at every section, so the flux
//!   ∫ u dz at mid-flume, averaged over t = 5–10 s, must be the inlet's U d. Within 5%: the
//!   profile is sampled every dp/2 and cut at the volume level, and at 10 particles over the
//!   depth the bed's no-slip boundary layer is resolved by three or four of them (measured:
//!   −1.6%). This one does not tell the outlets apart: averaged over the sloshing a
//!   zero-gradient outlet leaves (below), the discharge is −2.8%;
//! - radiation: starting the current sends a surge of height U d / √(g d) = 4.5 cm down the
//!   flume (long-wave continuity). An outlet that reflects it keeps it sloshing between the
//!   planes (measured with a zero-gradient outlet: 7 cm from trough to crest, period
//!   4 L / √(g d) = 7 s, still sloshing at 10 s: its mean depth, averaged over each 0.5 s
//!   of t = 5–10 s, ranged over 26 mm). That range must stay below a tenth of the surge,
//!   4.5 mm, the bound on a wave flume's reflection (measured: 1.3 mm);
//! - the level holds: the mean depth over t = 5–10 s within 1% of the initial one (measured
//!   +0.15%; −5.7% with the zero-gradient outlet), and the net change of water over the run
//!   within 2% (measured +0.4%, most of it the surge's passage); the mass balance closes
//!   exactly.
//!
//! Fast tier: dp = 0.05 m at CFL 0.4; full tier: the scene's own dp = 0.025 m; both the scene's 10 s.

use super::{completed, pct, Case};
use crate::{builtin, run_scene_dir, series, Bound, CaseReport, Check, Tier};

pub const CASE: Case = Case {
    name: "current",
    title: "Steady current through the radiating outlet",
    reference: "continuity (discharge U d); long-wave radiation of the starting surge",
    page: "waves.md",
    fast: "dp 0.05 m, CFL 0.4, 10 s; discharge 5%, mean depth 1%, level range < surge/10, water 2%",
    full: "dp 0.025 m, 10 s; the same bounds",
    run,
};

const U: f64 = 0.2;
const DEPTH: f64 = 0.5;

/// ∫ u dz from the bed to `eta` over one profile's samples (z ascending), by trapezoids, the
/// last sample's u carried to the surface.
fn flux(samples: &[(f64, f64)], eta: f64) -> f64 {
    let below: Vec<_> = samples.iter().filter(|s| s.0 <= eta).collect();
    let mut q = 0.0;
    for w in below.windows(2) {
        q += 0.5 * (w[0].1 + w[1].1) * (w[1].0 - w[0].0);
    }
    let last = below.last().expect("samples under the surface");
    q + last.1 * (eta - last.0)
}

fn run(tier: Tier) -> CaseReport {
    let dp = tier.pick(0.05, 0.025);
    let mut c = Check::new(CASE.name, tier, format!("current-2d, dp {dp} m, 10 s"));
    let mut s = builtin("current-2d");
    super::fast_cfl(tier, &mut s);
    let (r, dir) = run_scene_dir(&s, Some(dp), None, "current");
    if !completed(&mut c, &r) {
        return c.finish();
    }
    super::books(&mut c, &r, Some(2.0));

    let depth = series(&r, "depth_0_4");
    let d0 = depth[0].1[0];
    let late: Vec<f64> = depth
        .iter()
        .filter(|(t, _)| *t >= 5.0)
        .map(|(_, v)| v[0])
        .collect();
    let mean = late.iter().sum::<f64>() / late.len() as f64;
    // Means over 0.5 s: the sloshing's 7 s period passes, the one-particle jolts of the
    // strip's count as particles cross the planes (±4 mm single samples) do not.
    let halves: Vec<f64> = (0..10)
        .map(|k| {
            let (a, b) = (5.0 + 0.5 * k as f64, 5.5 + 0.5 * k as f64);
            let w: Vec<f64> = depth
                .iter()
                .filter(|(t, _)| (a..b).contains(t))
                .map(|(_, v)| v[0])
                .collect();
            w.iter().sum::<f64>() / w.len() as f64
        })
        .collect();
    let range = halves.iter().cloned().fold(f64::MIN, f64::max)
        - halves.iter().cloned().fold(f64::MAX, f64::min);
    let surge = U * DEPTH / (9.81 * DEPTH).sqrt();
    c.figure(
        "mean depth over 5–10 s against the initial one",
        pct(mean, d0),
        "%",
        Bound::Abs(1.0),
    );
    c.figure(
        format!(
            "range of the depth's 0.5 s means over 5–10 s, of the surge ({:.1} mm)",
            1e3 * surge
        ),
        range / surge,
        "",
        Bound::AtMost(0.1),
    );

    let text = std::fs::read_to_string(dir.join("gauges/u_2_profile.csv")).expect("profile");
    let mut profiles: Vec<(f64, Vec<(f64, f64)>)> = vec![];
    for line in text.lines().skip(1) {
        let v: Vec<f64> = line
            .split(',')
            .map(|x| x.parse().expect("number"))
            .collect();
        match profiles.last_mut() {
            Some((t, p)) if *t == v[0] => p.push((v[1], v[2])),
            _ => profiles.push((v[0], vec![(v[1], v[2])])),
        }
    }
    c.figure(
        "velocity profiles at t = 5, 5.5, …, 10 s",
        profiles.len() as f64,
        "",
        Bound::Exact(11.0),
    );
    let eta_at = |t: f64| {
        depth
            .iter()
            .min_by(|a, b| (a.0 - t).abs().total_cmp(&(b.0 - t).abs()))
            .expect("depth samples")
            .1[0]
    };
    let q: Vec<f64> = profiles.iter().map(|(t, p)| flux(p, eta_at(*t))).collect();
    let q_mean = q.iter().sum::<f64>() / q.len() as f64;
    c.figure(
        "discharge at x = 2 m against U d",
        pct(q_mean, U * DEPTH),
        "%",
        Bound::Abs(5.0),
    );
    c.finish()
}
