//! The body stability table of docs/bodies.md: a floating 2-D box from 1 to 900 kg/m³ and a
//! submerged hinged box from 100 to 8,000 kg/m³ on springs from 5 to 50 Hz, each run 0.6 s at
//! dp = 0.02 m; where the explicit coupling fails and how the run stops.
//!
//! cargo run --release -p spindrift-tests --example body_stability

use spindrift_tests::bodies::{floating_case, hinged_case, BodyCase};

fn cell(c: &BodyCase) -> String {
    match &c.failure {
        None => format!(
            "ok (gain {:.2e} J/m, max {:.3})",
            c.energy_gain_max, c.excursion
        ),
        Some(e) => format!("stopped at {:.4} s: {:?}", e.time, e.kind),
    }
}

fn main() {
    println!("| floating box density (kg/m³) | outcome at 0.6 s |\n|---|---|");
    for d in [1.0, 3.0, 5.0, 10.0, 30.0, 100.0, 300.0, 900.0] {
        let c = floating_case(d, 0.6, &format!("sweep-float-{d}"));
        println!("| {d} | {} |", cell(&c));
    }
    println!("\n| hinged box density (kg/m³) | spring (Hz) | outcome at 0.6 s |\n|---|---|---|");
    for d in [100.0, 1000.0, 8000.0] {
        for f in [5.0, 20.0, 50.0] {
            let c = hinged_case(d, f, 0.6, &format!("sweep-hinge-{d}-{f}"));
            println!("| {d} | {f} | {} |", cell(&c));
        }
    }
}
