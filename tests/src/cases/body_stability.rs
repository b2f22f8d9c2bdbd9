//! Stability of the explicit fluid–body coupling at the extremes (the table of docs/bodies.md).
//!
//! Measured at dp = 0.02 m: a floating 0.2 m box is stable from 10 kg/m³ up (its mass 2.5% of
//! its heave added mass, ρ0πB²/8) and goes unstable at 5 kg/m³ and below, where the energy
//! watch must stop it within the first 0.05 s with a body error that names the body and the
//! energy, keeping a finite last good state. A submerged hinged box from 100 to 8,000 kg/m³
//! on springs up to 50 Hz is stable. Fast tier: one case on each side of the boundary and the
//! stable extremes, 0.25 s; full tier: the whole table, 0.6 s each.

use super::Case;
use crate::bodies::{floating_case, hinged_case, BodyCase};
use crate::{Bound, CaseReport, Check, Tier};

pub const CASE: Case = Case {
    name: "body-stability",
    title: "Stability of the explicit coupling",
    reference: "the energy watch's contract; the mass ratio where explicit coupling fails",
    page: "bodies.md",
    fast: "dp 0.02 m; 3 kg/m³ box caught within 0.05 s; 100 kg/m³ floating, 100 and 8,000 kg/m³ hinged at 50 Hz run 0.25 s",
    full: "dp 0.02 m, 0.6 s; floating 1–900 kg/m³ (≤ 5 caught, ≥ 10 run), hinged 100–8,000 kg/m³ at 5–50 Hz (all run)",
    run,
};

fn caught(c: &mut Check, label: &str, case: &BodyCase) {
    match &case.failure {
        None => c.error(format!(
            "{label}: ran through, beyond the explicit coupling's limit"
        )),
        Some(e) => {
            let msg = e.to_string();
            c.holds(
                format!(
                    "{label}: stopped with a body error naming the body, the energy and the cause"
                ),
                e.kind == sph_core::InstabilityKind::Body
                    && msg.contains("'box'")
                    && msg.contains("energy")
                    && msg.contains("too light"),
            );
            c.figure(
                format!("{label}: caught at"),
                e.time,
                "s",
                Bound::AtMost(0.05),
            );
            c.holds(
                format!("{label}: the kept state is the last good one (finite)"),
                case.state_finite,
            );
        }
    }
}

fn runs(c: &mut Check, label: &str, case: &BodyCase, until: f64, excursion: f64) {
    if let Some(e) = &case.failure {
        c.error(format!("{label}: {e}"));
        return;
    }
    c.holds(
        format!("{label}: runs to {until} s with a finite state"),
        case.reached >= until - 1e-9 && case.state_finite,
    );
    c.figure(
        format!("{label}: largest excursion (m or rad)"),
        case.excursion,
        "",
        Bound::AtMost(excursion),
    );
}

fn run(tier: Tier) -> CaseReport {
    let until = tier.pick(0.25, 0.6);
    let mut c = Check::new(
        CASE.name,
        tier,
        format!("2-D boxes at dp 0.02 m, {until} s each"),
    );
    let floating: &[f64] = tier.pick(
        &[3.0, 100.0],
        &[1.0, 3.0, 5.0, 10.0, 30.0, 100.0, 300.0, 900.0],
    );
    for &d in floating {
        let label = format!("floating {d} kg/m³");
        let case = floating_case(d, until, &format!("stab-float-{d}"));
        if d <= 5.0 {
            caught(&mut c, &label, &case);
        } else {
            // Light boxes are thrown about by the pressure noise (3.6 cm at 10 kg/m³).
            runs(
                &mut c,
                &label,
                &case,
                until,
                if d < 100.0 { 0.1 } else { 0.05 },
            );
        }
    }
    let hinged: &[(f64, f64)] = tier.pick(
        &[(8000.0, 50.0), (100.0, 50.0)],
        &[
            (100.0, 5.0),
            (100.0, 20.0),
            (100.0, 50.0),
            (1000.0, 5.0),
            (1000.0, 20.0),
            (1000.0, 50.0),
            (8000.0, 5.0),
            (8000.0, 20.0),
            (8000.0, 50.0),
        ],
    );
    for &(d, f) in hinged {
        let case = hinged_case(d, f, until, &format!("stab-hinge-{d}-{f}"));
        runs(
            &mut c,
            &format!("hinged {d} kg/m³ on a {f} Hz spring"),
            &case,
            until,
            0.05,
        );
    }
    c.finish()
}
