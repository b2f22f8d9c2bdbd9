//! Helpers of the body tests: reading a body's records and measuring what they show.

use coupling::BodyRecord;
use scenarios::runner::RunResult;

pub fn records<'a>(r: &'a RunResult, name: &str) -> &'a [BodyRecord] {
    &r.bodies
        .iter()
        .find(|b| b.0 == name)
        .unwrap_or_else(|| panic!("body {name}"))
        .1
}

/// Mean of `f` over the records with t0 ≤ t ≤ t1.
pub fn mean(rec: &[BodyRecord], t0: f64, t1: f64, f: impl Fn(&BodyRecord) -> f64) -> f64 {
    let v: Vec<f64> = rec
        .iter()
        .filter(|r| r.time >= t0 && r.time <= t1)
        .map(f)
        .collect();
    assert!(!v.is_empty(), "no records in [{t0}, {t1}]");
    v.iter().sum::<f64>() / v.len() as f64
}

/// Times where `v(t) − level` crosses zero upward, linearly interpolated, for t ≥ t0.
pub fn up_crossings(samples: &[(f64, f64)], level: f64, t0: f64) -> Vec<f64> {
    samples
        .windows(2)
        .filter(|w| w[0].0 >= t0 && w[0].1 < level && w[1].1 >= level)
        .map(|w| {
            let (a, b) = (w[0].1 - level, w[1].1 - level);
            w[0].0 + (w[1].0 - w[0].0) * (-a) / (b - a)
        })
        .collect()
}

/// The mean period between the first and last up-crossing (None with fewer than two).
pub fn period(crossings: &[f64]) -> Option<f64> {
    (crossings.len() >= 2)
        .then(|| (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64)
}

/// One case of the body stability sweep: what was run and how it ended.
#[derive(Debug)]
pub struct BodyCase {
    pub reached: f64,
    pub failure: Option<sph_core::Instability>,
    pub energy_gain_max: f64,
    /// Largest |hinge angle| (rad) or centre-of-mass excursion (m) seen.
    pub excursion: f64,
    pub state_finite: bool,
}

/// The 2-D box of `floating-box-2d` (0.2 m square) at `density`, floating free from its
/// equilibrium draft, run at dp = 0.02 m until `until`.
pub fn floating_case(density: f64, until: f64, tag: &str) -> BodyCase {
    use scenarios::scene::{BodyMass, Wall};
    let mut s = crate::builtin("floating-box-2d");
    let b = &mut s.bodies[0];
    b.mass = BodyMass::Density(density);
    let draft = density * 0.2 / 1000.0;
    if let Wall::Box { min, max, .. } = &mut b.shape {
        min[2] = 0.4 - draft;
        max[2] = min[2] + 0.2;
    }
    case(&s, until, tag, false)
}

/// A 0.1 m square 2-D box at `density`, fully submerged and hinged 0.1 m above its centre on a
/// spring tuned to `freq` Hz in air, released at 0.02 rad, run at dp = 0.02 m until `until`.
pub fn hinged_case(density: f64, freq: f64, until: f64, tag: &str) -> BodyCase {
    use scenarios::scene::{BodyMass, Joint, Wall};
    let mut s = crate::builtin("floating-box-2d");
    let b = &mut s.bodies[0];
    b.mass = BodyMass::Density(density);
    b.shape = Wall::Box {
        min: [0.44, 0.0, 0.14],
        max: [0.56, 0.0, 0.26],
        layers: Some(3),
        dry_faces: vec![],
    };
    b.joint = Joint::Hinge {
        point: [0.5, 0.0, 0.3],
        axis: [0.0, 1.0, 0.0],
        stiffness: None,
        frequency: Some(freq),
        damping: 0.0,
        initial_angle: 0.02,
    };
    case(&s, until, tag, true)
}

fn case(s: &scenarios::scene::Scene, until: f64, tag: &str, hinged: bool) -> BodyCase {
    let r = crate::run_scene(s, Some(0.02), Some(until), tag);
    let rec = records(&r, "box");
    let start = rec[0].com;
    let excursion = rec
        .iter()
        .map(|x| {
            if hinged {
                x.angle.abs()
            } else {
                (x.com - start).length()
            }
        })
        .fold(0.0, f64::max);
    let p = &r.state.particles;
    BodyCase {
        reached: r.state.time,
        energy_gain_max: r.summary.bodies[0].energy_gain_max,
        excursion,
        state_finite: p.pos.iter().all(|x| x.iter().all(|v| v.is_finite()))
            && p.vel.iter().all(|x| x.iter().all(|v| v.is_finite())),
        failure: r.instability,
    }
}
