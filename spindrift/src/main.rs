//! The `spindrift` program: parse the command line and hand each verb to its function.

mod args;
mod verbs;

use args::{Cli, Cmd, StudyCmd};
use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    let cmd = Cli::parse().cmd.unwrap_or(Cmd::Run(Default::default()));
    // The lane loops' build, from the CPU and SPINDRIFT_SIMD: a bad value is refused before
    // anything runs.
    if let Err(e) = sph_core::Isa::from_env() {
        eprintln!("error: {e}");
        return ExitCode::from(2);
    }
    match cmd {
        Cmd::Run(a) => verbs::run(a),
        Cmd::Check(a) => verbs::check(a),
        Cmd::Bench(a) => verbs::bench(a),
        Cmd::Compare(a) => verbs::compare(a),
        Cmd::Study { what } => match what {
            StudyCmd::Cylinder(a) => verbs::study_cylinder(a),
            StudyCmd::Focus(a) => verbs::study_focus(a),
            StudyCmd::Resolution(a) => verbs::study_resolution(a),
        },
        Cmd::Scenes => verbs::scenes(),
    }
}
