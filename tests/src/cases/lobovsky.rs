//! A 2-D dam break striking a wall, against the pressures Lobovský et al. (2014, J. Fluids
//! Struct. 48, 407–434) measured near the bed: a column 0.6 m wide and H = 0.3 m high at one
//! end of a 1.61 m tank (Buchner's tank of `dam-break-impact` at half size), sensors on the
//! far wall 3, 30 and 80 mm above the bed (`data/reference/dambreak_lobovsky_2014_p*.csv`).
//! The scene sets nothing but its geometry and gauges: the project's defaults (mDBC walls,
//! `no_slip`), as a user's scene would run.
//!
//! Figures, in T = t√(g/H) and P = p/(ρgH), each from the wall-pressure transducer at the
//! sensor's height, low-passed at 100 Hz (zero phase; the experiment was sampled at 20 kHz,
//! but the kHz ringing of weakly compressible SPH is not in it):
//! - the arrival at 3 mm, the raw record's first pass of 0.1 (the experiment: T = 2.43);
//! - the quasi-steady load, the mean P over 3.2 ≤ T ≤ 5.2 (3 mm: 0.624; 30 mm: 0.595;
//!   80 mm: 0.531), after the first impact and before the reflected wave's plunge (T ≈ 5.9);
//! - the first-impact impulse, ∫P dT from 0.1 before each record's arrival to 0.6 after it
//!   (0.90, 0.76, 0.25).
//!
//! How honest the reference is: the records are one digitisation of the paper's figures (a
//! few per cent); the experiment's own scatter over its 100 repetitions is wide (at the
//! lowest sensors the 2.5th–97.5th percentile band of the quasi-steady mean is 0.49–0.71, a
//! median 0.60), so a figure within 5% of the record is within a fraction of that band.
//!
//! What is bounded as physics (met at every resolution measured): the 3 mm sensor's
//! quasi-steady load within 5% (the target a design load asks for; measured within 2.7%)
//! and its arrival within 0.2 (8%). The rest are regression
//! guards set about 15 points either side of what was measured (`bounds`): at 30 mm the
//! default wall reads the load 25–34% low from H/dp 75, at 80 mm 15% low at H/dp 75 and the
//! measured load at 150, and the 80 mm impulse is lost in the ringing;
//! with `free_slip` (reported in the full tier) the 3 mm load reads +56% at H/dp 75, the converged
//! 2-D solution's (De Courcy et al. 2024), so the experiment sits between the two walls
//! (docs/validation.md). With `wall_law` (a smooth wall's log law for the wall's shear; fast
//! tier H/dp 37.5, full tier 75) the arrival is the measured one (bounded ±0.2 as the
//! default's) and the loads lie between the other two walls' (reported).

use super::impact::{impact, normalised, reference, Impact};
use super::{completed, pct, Case};
use crate::{builtin, run_scene, Bound, CaseReport, Check, Tier};
use scenarios::runner::RunResult;
use scenarios::scene::Slip;

pub const CASE: Case = Case {
    name: "dam-break-lobovsky",
    title: "2-D dam break on a wall: pressures near the bed",
    reference: "Lobovský et al. (2014), measured wall pressure at 3, 30 and 80 mm",
    page: "validation.md",
    fast: FAST,
    full: FULL,
    run,
};

const FAST: &str = "H/dp 37.5, CFL 0.4, to T = 5.25; 3 mm: arrival ±0.2, quasi-steady (T 3.2–5.2) within 5%; 30 and 80 mm and the impulses guarded; wall_law its arrival ±0.2";
const FULL: &str = "H/dp 37.5, 75 and 150, to T = 5.25; 3 mm: arrival ±0.2, quasi-steady within 5%; the rest guarded; free_slip at H/dp 75 reported, wall_law at H/dp 75 its arrival ±0.2";

const H: f64 = 0.3;
const G: f64 = 9.81;
const QUASI: (f64, f64) = (3.2, 5.2);

/// The scene's gauge, the reference file, the height (mm).
const SENSORS: [(&str, &str, u32); 3] = [
    ("S1", "dambreak_lobovsky_2014_p1.csv", 3),
    ("S3", "dambreak_lobovsky_2014_p3.csv", 30),
    ("S4", "dambreak_lobovsky_2014_p4.csv", 80),
];

/// One run's figures at each sensor against the measured ones `e`, bounded by `bounds`
/// (None: reported).
fn figures(
    c: &mut Check,
    label: &str,
    r: &RunResult,
    e: &[Impact; 3],
    bounds: Option<[[Bound; 3]; 3]>,
) {
    for (k, ((gauge, _, mm), e)) in SENSORS.into_iter().zip(e).enumerate() {
        // The arrival from the raw record at the sensor's centre: the low-pass would smear
        // the first load into the ringing after it.
        let raw = normalised(r, H, gauge, 1, None);
        let Some(arrival) = impact(&raw, None, QUASI).map(|f| f.arrival) else {
            c.error(format!("{label}: {mm} mm never passed 0.1 ρgH"));
            continue;
        };
        let s = impact(
            &normalised(r, H, gauge, 0, Some(100.0)),
            Some(arrival),
            QUASI,
        )
        .expect("the record has its arrival");
        let [a, q, i] = bounds.map_or([Bound::Report; 3], |b| b[k]);
        c.figure(
            format!("{label}: {mm} mm, arrival after the experiment's (T = t√(g/H))"),
            arrival - e.arrival,
            "",
            a,
        );
        c.figure(
            format!(
                "{label}: {mm} mm, quasi-steady (T {}–{}) against the experiment's",
                QUASI.0, QUASI.1
            ),
            pct(s.quasi_steady, e.quasi_steady),
            "%",
            q,
        );
        c.figure(
            format!("{label}: {mm} mm, first-impact impulse against the experiment's"),
            pct(s.impulse, e.impulse),
            "%",
            i,
        );
    }
    c.note(format!("{label}: wall time"), r.summary.wall_time_s, "s");
}

fn run(tier: Tier) -> CaseReport {
    let ratios: &[f64] = tier.pick(&[37.5], &[37.5, 75.0, 150.0]);
    let until = (QUASI.1 + 0.05) / (G / H).sqrt();
    let mut c = Check::new(
        CASE.name,
        tier,
        format!("dambreak-lobovsky-2d, H/dp {ratios:?}, {until:.3} s"),
    );
    let e = SENSORS.map(|(_, file, _)| {
        impact(&reference(file), None, QUASI).expect("the measured record rises")
    });
    let mut scene = builtin("dambreak-lobovsky-2d");
    super::fast_cfl(tier, &mut scene);
    for (k, &ratio) in ratios.iter().enumerate() {
        let r = run_scene(
            &scene,
            Some(H / ratio),
            Some(until),
            &format!("lobovsky-{k}"),
        );
        if !completed(&mut c, &r) {
            return c.finish();
        }
        figures(
            &mut c,
            &format!("H/dp {ratio}"),
            &r,
            &e,
            Some(bounds(tier, ratio)),
        );
    }
    // The wall without the artificial viscosity's shear, for the record of where the
    // experiment lies between the two, and the smooth wall's log law in its place.
    let others: &[(Slip, &str, f64)] = tier.pick(
        &[(Slip::WallLaw, "wall_law", 37.5)],
        &[
            (Slip::FreeSlip, "free_slip", 75.0),
            (Slip::WallLaw, "wall_law", 75.0),
        ],
    );
    for &(slip, tag, ratio) in others {
        let mut scene = scene.clone();
        scene.physics.mdbc_slip = slip;
        let r = run_scene(
            &scene,
            Some(H / ratio),
            Some(until),
            &format!("lobovsky-{tag}"),
        );
        if !completed(&mut c, &r) {
            continue;
        }
        // The wall law's shear sets the surge's arrival: bounded as the default's is.
        let arrival = Bound::Within(-0.2, 0.2);
        let b = (slip == Slip::WallLaw).then(|| {
            let mut b = [[Bound::Report; 3]; 3];
            b[0][0] = arrival;
            b
        });
        figures(&mut c, &format!("H/dp {ratio}, {tag}"), &r, &e, b);
    }
    c.finish()
}

/// [arrival, quasi-steady, impulse] bounds for the sensors at 3, 30 and 80 mm at one
/// resolution: the 3 mm load and arrival as physics, the rest as guards set after
/// measurement (module doc). Measured (quasi-steady / impulse at 3, 30, 80 mm; arrival):
/// fast tier (H/dp 37.5, CFL 0.4): +0.3 / −11.6, −4.4 / +7.7, −35.5 / −171%; +0.16.
/// Full tier, CFL 0.2: H/dp 37.5: +2.7 / −11.1, +1.8 / +10.8, −38.9 / −189%; +0.16.
/// H/dp 75: −2.1 / +21.0, −24.7 / −60.7, −14.5 / −113%; +0.10.
/// H/dp 150: −1.0 / +20.2, −33.9 / −37.1, +1.3 / −98%; +0.06.
/// The 80 mm impulse (0.25 measured) is smaller than the ringing's, so its sign is the
/// ringing's; the guard is wide for it.
fn bounds(tier: Tier, ratio: f64) -> [[Bound; 3]; 3] {
    let w = Bound::Within;
    let arrival = w(-0.2, 0.2);
    let load = Bound::Abs(5.0);
    match tier {
        Tier::Fast => [
            [arrival, load, w(-30.0, 5.0)],
            [Bound::Report, w(-20.0, 11.0), w(-8.0, 23.0)],
            [Bound::Report, w(-50.0, -20.0), w(-200.0, -140.0)],
        ],
        Tier::Full if ratio < 50.0 => [
            [arrival, load, w(-30.0, 5.0)],
            [Bound::Report, w(-15.0, 15.0), w(-5.0, 25.0)],
            [Bound::Report, w(-55.0, -25.0), w(-220.0, -160.0)],
        ],
        Tier::Full if ratio < 100.0 => [
            [arrival, load, w(5.0, 40.0)],
            [Bound::Report, w(-40.0, -10.0), w(-80.0, -45.0)],
            [Bound::Report, w(-30.0, 0.0), w(-140.0, -90.0)],
        ],
        Tier::Full => [
            [arrival, load, w(5.0, 35.0)],
            [Bound::Report, w(-50.0, -20.0), w(-55.0, -20.0)],
            [Bound::Report, w(-15.0, 15.0), w(-125.0, -70.0)],
        ],
    }
}
