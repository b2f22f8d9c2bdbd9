//! The paper's study (Yang et al. 2024, Sections 4–5) end to end at CI scale: the `study
//! cylinder` pipeline on a short, coarse flume, asserting the physics it can show.
//!
//! Set-up (reduced, stated): dp = 0.06 m (the cylinder is 2.75 particles across), inlet 1 m
//! before the cylinder driven by the second-order group (theory inflow), outlet at +1 m with the
//! damping zone from 0, the run starting 3 s before the linear focus (1 s ramp), c0 = 7 √(gh)
//! ≈ 22 m/s (11× the fastest crest velocity).
//!
//! Checks and references:
//! - Non-breaking T14NB3 on the fixed cylinder: the peak Fx lies within a band around the
//!   MacCamy–Fuchs estimate with second-order kinematics (MacCamy and Fuchs 1954: C_M at
//!   k_p a, Sharma–Dean second-order group, to the instantaneous surface). The band is wide
//!   because at this spacing the SPH crest itself is low (measured and printed), and the
//!   estimate has no drag (C_D = 1 adds about 8%).
//! - Breaking T14BR2: its peak exceeds its own estimate by more than the non-breaking peak
//!   exceeds its one: breaking adds a load the quasi-static estimate does not have.
//! - Hinged T14BR2: the Fx spectrum peaks above the wave band within 5% of the in-water
//!   natural frequency the same cylinder shows when released in still water at the same dp
//!   (the bodies issue's measurement, 7.12 Hz at dp = D/4).

use scenarios::study::cylinder::{run_case, CaseResult};
use scenarios::study::flume::{CylinderModel, Flume};
use spindrift_tests::bodies::{period, records, up_crossings};
use spindrift_tests::*;
use waves::PaperCase;

/// Nine layers across the 0.5 m period (the lattice must close across the seam).
const DP: f64 = 0.5 / 9.0;

fn flume(case: PaperCase, model: CylinderModel) -> Flume {
    Flume {
        inlet_x: -1.0,
        outlet_x: 1.0,
        lead: 3.0,
        after: 0.6,
        coefsound: Some(7.0),
        dp: Some(DP),
        ..Flume::paper(case, model)
    }
}

fn run(case: PaperCase, model: CylinderModel) -> CaseResult {
    let out = scratch_dir("cylinder-study");
    let r = run_case(&flume(case, model), &out, false).expect("the study runs");
    assert!(r.summary.error.is_none(), "{:?}", r.summary.error);
    let ob = r.summary.open_boundaries.as_ref().expect("open flume");
    assert_eq!(ob.closure_error, 0.0, "mass balance {ob:?}");
    println!(
        "{} {}: crest {:.3} m (2nd-order theory {:.3}) at t = {:.2} s; peak Fx {:.1} N at t = {:.2} s; \
         MF linear {:.1} N, MF C_M={:.2} 2nd order {:.1} N, with drag {:.1} N; ratio {:.2}; {:.0} s wall",
        case,
        model.name(),
        r.crest.0,
        r.reference.crest,
        r.crest.1,
        r.fx_peak.0,
        r.fx_peak.1,
        r.reference.mf_linear,
        r.reference.cm,
        r.reference.mf_second,
        r.reference.with_drag,
        r.fx_peak.0 / r.reference.mf_second,
        r.summary.wall_time_s
    );
    r
}

/// The in-water natural frequency of the hinged cylinder released in still water at `DP`.
fn still_water_frequency() -> f64 {
    let s = builtin("hinged-cylinder-still-3d");
    let r = run_scene(&s, Some(DP), Some(0.5), "cylinder-study-still");
    assert!(r.instability.is_none(), "{:?}", r.instability);
    let a: Vec<(f64, f64)> = records(&r, "cylinder")
        .iter()
        .map(|r| (r.time, r.angle))
        .collect();
    1.0 / period(&up_crossings(&a, 0.0, 0.0)).expect("it swings")
}

#[test]
fn breaking_and_non_breaking_loads_and_the_hinge_response() {
    let nb = run(PaperCase::T14NB3, CylinderModel::Fixed);
    let ratio_nb = nb.fx_peak.0 / nb.reference.mf_second;
    assert!(
        (0.6..=1.3).contains(&ratio_nb),
        "non-breaking peak {:.1} N against MacCamy–Fuchs 2nd order {:.1} N",
        nb.fx_peak.0,
        nb.reference.mf_second
    );
    // The peak comes with the crest, within a quarter period.
    assert!(
        (nb.fx_peak.1 - nb.crest.1).abs() < 0.35,
        "{:?} {:?}",
        nb.fx_peak,
        nb.crest
    );

    let br = run(PaperCase::T14BR2, CylinderModel::Fixed);
    let ratio_br = br.fx_peak.0 / br.reference.mf_second;
    assert!(
        ratio_br > ratio_nb,
        "breaking ratio {ratio_br:.3} not above non-breaking {ratio_nb:.3}"
    );

    let hinged = run(PaperCase::T14BR2, CylinderModel::Hinged);
    let f_still = still_water_frequency();
    let (f_resp, amp) = hinged.response_peak.expect("a response peak");
    println!(
        "hinged: spectrum peak {f_resp:.3} Hz ({amp:.2} N), still-water release {f_still:.3} Hz, \
         record resolution {:.2} Hz; max angle {:.3}°; peak Fx {:.1} N against fixed {:.1} N",
        hinged.spectrum.as_ref().map_or(f64::NAN, |s| s.resolution),
        hinged.angle_max.unwrap_or(f64::NAN).to_degrees(),
        hinged.fx_peak.0,
        br.fx_peak.0
    );
    assert!(
        (f_resp - f_still).abs() < 0.05 * f_still,
        "hinged response {f_resp:.3} Hz against {f_still:.3} Hz in still water"
    );
}
