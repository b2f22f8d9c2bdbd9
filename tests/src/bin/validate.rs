//! The full tier of the validation suite, as one command: every case at the resolution where
//! its bound holds, each printed beside its bound as it finishes, stored so that an
//! interrupted suite resumes, and a report (Markdown and JSON) written from what was measured.
//!
//! cargo run --release -p spindrift-tests --bin validate -- [--list] [--only A,B] [--out DIR]
//!     [--tier full|fast] [--rerun] [--report-only] [--update-docs]

use clap::Parser;
use spindrift_tests::{cases, suite, Tier};
use std::path::PathBuf;

#[derive(Parser)]
#[command(about = "Spindrift's validation suite: every case against its reference, with a report")]
struct Args {
    /// List the cases with each tier's setting and bound, and run nothing.
    #[arg(long)]
    list: bool,
    /// Run only these cases (comma-separated names from --list).
    #[arg(long, value_delimiter = ',')]
    only: Vec<String>,
    /// Folder for the runs, the stored case reports and report.md / report.json (default:
    /// runs/validation at the top of the repository, where `cargo test` keeps the fast tier's).
    #[arg(long)]
    out: Option<PathBuf>,
    /// `full` (where the bounds hold; hours for some cases) or `fast` (what `cargo test` runs).
    #[arg(long, default_value = "full")]
    tier: String,
    /// Run cases again even when a finished report is stored.
    #[arg(long)]
    rerun: bool,
    /// Only rewrite the report from the stored case reports.
    #[arg(long)]
    report_only: bool,
    /// Also regenerate the marked tables in docs/*.md from the stored reports.
    #[arg(long)]
    update_docs: bool,
}

fn main() {
    let a = Args::parse();
    let out = a.out.clone().unwrap_or_else(suite::default_out);
    let all = cases::all();
    if a.list {
        for c in &all {
            println!(
                "{}  ({}, docs/{})\n    {}\n    fast: {}\n    full: {}",
                c.name, c.reference, c.page, c.title, c.fast, c.full
            );
        }
        return;
    }
    let tier = Tier::parse(&a.tier).unwrap_or_else(|e| fail(&e));
    for name in &a.only {
        if cases::find(name).is_none() {
            let names: Vec<&str> = all.iter().map(|c| c.name).collect();
            fail(&format!(
                "--only: no case {name:?}; the cases are {}",
                names.join(", ")
            ));
        }
    }
    let selected: Vec<cases::Case> = all
        .into_iter()
        .filter(|c| a.only.is_empty() || a.only.iter().any(|n| n == c.name))
        .collect();
    spindrift_tests::set_run_root(out.join(tier.name()).join("runs"));
    spindrift_tests::set_progress(true);
    let mut ok = true;
    if !a.report_only {
        match suite::run(&out, tier, &selected, a.rerun) {
            Ok(reports) => {
                let failed: Vec<&str> = reports
                    .iter()
                    .filter(|r| !r.passed())
                    .map(|r| r.case.as_str())
                    .collect();
                println!(
                    "{} of {} cases pass at the {} tier{}",
                    reports.len() - failed.len(),
                    reports.len(),
                    tier.name(),
                    if failed.is_empty() {
                        String::new()
                    } else {
                        format!("; failing: {}", failed.join(", "))
                    }
                );
                ok = failed.is_empty();
            }
            Err(e) => fail(&e),
        }
    }
    if let Err(e) = suite::write_report(&out) {
        fail(&e);
    }
    println!(
        "report: {}, {}",
        out.join("report.md").display(),
        out.join("report.json").display()
    );
    if a.update_docs {
        let docs = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../docs");
        match suite::update_docs(&docs, &out) {
            Ok(changed) => changed
                .iter()
                .for_each(|p| println!("updated {}", p.display())),
            Err(e) => fail(&e),
        }
    }
    std::process::exit(if ok { 0 } else { 1 });
}

fn fail(msg: &str) -> ! {
    eprintln!("validate: {msg}");
    std::process::exit(2)
}
