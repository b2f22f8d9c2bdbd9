//! What a validation case measured, beside the bound each figure is held to: printed as the case
//! runs (so a test log carries the numbers), stored as JSON by the `validate` suite, and turned
//! into the Markdown tables of the docs.

use serde::{Deserialize, Serialize};
use std::fmt;
use std::time::Instant;

/// The two resolutions a case runs at: `Fast` in `cargo test` (minutes for the whole tier),
/// `Full` in the `validate` suite (where the target bound holds; hours for some cases).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Tier {
    Fast,
    Full,
}

impl Tier {
    pub fn name(self) -> &'static str {
        match self {
            Tier::Fast => "fast",
            Tier::Full => "full",
        }
    }

    /// `fast` or `full` to the tier; anything else to a message naming what is allowed.
    pub fn parse(s: &str) -> Result<Tier, String> {
        match s {
            "fast" => Ok(Tier::Fast),
            "full" => Ok(Tier::Full),
            other => Err(format!(
                "--tier {other:?}: allowed are \"fast\" and \"full\""
            )),
        }
    }

    /// One value for the fast tier, another for the full one.
    pub fn pick<T>(self, fast: T, full: T) -> T {
        match self {
            Tier::Fast => fast,
            Tier::Full => full,
        }
    }
}

/// What a figure must satisfy. `Report` figures are printed and stored, not judged.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Bound {
    AtMost(f64),
    AtLeast(f64),
    /// |value| ≤ bound.
    Abs(f64),
    /// lo ≤ value ≤ hi.
    Within(f64, f64),
    /// Exactly this value (counts, bit-for-bit comparisons as 0/1).
    Exact(f64),
    Report,
}

impl Bound {
    pub fn holds(self, v: f64) -> bool {
        match self {
            Bound::AtMost(b) => v <= b,
            Bound::AtLeast(b) => v >= b,
            Bound::Abs(b) => v.abs() <= b,
            Bound::Within(lo, hi) => (lo..=hi).contains(&v),
            Bound::Exact(b) => v == b,
            Bound::Report => true,
        }
    }
}

impl fmt::Display for Bound {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Bound::AtMost(b) => write!(f, "≤ {}", num(*b)),
            Bound::AtLeast(b) => write!(f, "≥ {}", num(*b)),
            Bound::Abs(b) => write!(f, "|·| ≤ {}", num(*b)),
            Bound::Within(lo, hi) => write!(f, "{} to {}", num(*lo), num(*hi)),
            Bound::Exact(b) => write!(f, "= {}", num(*b)),
            Bound::Report => write!(f, "reported"),
        }
    }
}

/// A number as a table shows it: four significant digits, no trailing zeros.
pub fn num(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    if v.abs() >= 1e5 || v.abs() < 1e-3 {
        return format!("{v:.3e}");
    }
    let digits = (3 - v.abs().log10().floor() as i32).max(0) as usize;
    let s = format!("{v:.digits$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Figure {
    pub name: String,
    pub value: f64,
    pub unit: String,
    pub bound: Bound,
    pub pass: bool,
}

/// One run of one case.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct CaseReport {
    pub case: String,
    pub tier: Tier,
    /// The resolution and duration the run used, in words (dp, end time, cases).
    pub setting: String,
    pub figures: Vec<Figure>,
    /// Checks that stopped the case before its figures (a panic, an unstable run).
    pub errors: Vec<String>,
    pub runtime_s: f64,
    /// UTC time the case finished, RFC 3339.
    pub finished: String,
    pub program_version: String,
}

impl CaseReport {
    pub fn passed(&self) -> bool {
        self.errors.is_empty() && self.figures.iter().all(|f| f.pass)
    }

    pub fn verdict(&self) -> &'static str {
        if self.passed() {
            "pass"
        } else {
            "FAIL"
        }
    }

    /// Panics listing every figure out of its bound: what a fast-tier test calls last.
    pub fn assert_passed(&self) {
        let bad: Vec<String> = self
            .figures
            .iter()
            .filter(|f| !f.pass)
            .map(|f| {
                format!(
                    "{}: {} {} (bound {})",
                    f.name,
                    num(f.value),
                    f.unit,
                    f.bound
                )
            })
            .chain(self.errors.iter().cloned())
            .collect();
        assert!(
            bad.is_empty(),
            "{} ({}): {}",
            self.case,
            self.tier.name(),
            bad.join("; ")
        );
    }

    /// The figures as a Markdown table.
    pub fn markdown(&self) -> String {
        let mut s = String::from("| figure | measured | bound | |\n|---|---|---|---|\n");
        // A pipe inside a cell would end it.
        let cell = |t: &str| t.replace('|', "\\|");
        for f in &self.figures {
            s += &format!(
                "| {} | {} {} | {} | {} |\n",
                cell(&f.name),
                num(f.value),
                f.unit,
                cell(&f.bound.to_string()),
                if f.bound == Bound::Report {
                    ""
                } else if f.pass {
                    "pass"
                } else {
                    "FAIL"
                }
            );
        }
        for e in &self.errors {
            s += &format!("| error | {} | | FAIL |\n", e.replace('|', "/"));
        }
        s
    }
}

/// Collects a case's figures as it measures them, printing each one.
pub struct Check {
    report: CaseReport,
    started: Instant,
}

impl Check {
    pub fn new(case: &str, tier: Tier, setting: impl Into<String>) -> Check {
        let setting = setting.into();
        println!("== {case} ({} tier): {setting}", tier.name());
        Check {
            report: CaseReport {
                case: case.into(),
                tier,
                setting,
                figures: vec![],
                errors: vec![],
                runtime_s: 0.0,
                finished: String::new(),
                program_version: env!("CARGO_PKG_VERSION").into(),
            },
            started: Instant::now(),
        }
    }

    /// Records a figure and whether it holds its bound; returns that.
    pub fn figure(
        &mut self,
        name: impl Into<String>,
        value: f64,
        unit: &str,
        bound: Bound,
    ) -> bool {
        let name = name.into();
        let pass = value.is_finite() && bound.holds(value) || bound == Bound::Report;
        let verdict = match (bound, pass) {
            (Bound::Report, _) => "",
            (_, true) => "  ok",
            (_, false) => "  FAIL",
        };
        println!("   {name}: {} {unit} (bound {bound}){verdict}", num(value));
        self.report.figures.push(Figure {
            name,
            value,
            unit: unit.into(),
            bound,
            pass,
        });
        pass
    }

    /// A figure that is printed and stored, not judged.
    pub fn note(&mut self, name: impl Into<String>, value: f64, unit: &str) {
        self.figure(name, value, unit, Bound::Report);
    }

    /// A yes-or-no check, stored as 1 (holds) or 0 against `= 1`.
    pub fn holds(&mut self, name: impl Into<String>, ok: bool) -> bool {
        self.figure(
            name,
            if ok { 1.0 } else { 0.0 },
            "(1 = yes)",
            Bound::Exact(1.0),
        )
    }

    /// A check that stops the case: the run went unstable, a record is missing.
    pub fn error(&mut self, what: impl Into<String>) {
        let what = what.into();
        println!("   error: {what}");
        self.report.errors.push(what);
    }

    pub fn finish(mut self) -> CaseReport {
        self.report.runtime_s = self.started.elapsed().as_secs_f64();
        self.report.finished =
            humantime::format_rfc3339_seconds(std::time::SystemTime::now()).to_string();
        println!(
            "== {}: {} in {:.0} s",
            self.report.case,
            self.report.verdict(),
            self.report.runtime_s
        );
        self.report
    }
}
