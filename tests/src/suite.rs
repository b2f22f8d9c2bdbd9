//! The validation suite: runs cases at a tier, keeps each finished case's report as JSON (so
//! an interrupted suite resumes and the suite can run in parts), and writes the Markdown and
//! JSON report and the generated blocks of the docs from what was measured.

use crate::cases::{self, Case};
use crate::report::{CaseReport, Check, Tier};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The suite's folder when none is given: `runs/validation` at the top of the repository.
pub fn default_out() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../runs/validation")
}

/// Keeps a finished case's report where `stored` finds it.
pub fn store(out: &Path, r: &CaseReport) -> Result<(), String> {
    let json = serde_json::to_string_pretty(r).map_err(|e| e.to_string())?;
    write_atomic(&result_path(out, r.tier, &r.case), &json)
}

/// Where one case's report is kept.
pub fn result_path(out: &Path, tier: Tier, case: &str) -> PathBuf {
    out.join(tier.name())
        .join("cases")
        .join(format!("{case}.json"))
}

/// The stored report of a case at a tier, if it finished before.
pub fn stored(out: &Path, tier: Tier, case: &str) -> Option<CaseReport> {
    let text = std::fs::read_to_string(result_path(out, tier, case)).ok()?;
    serde_json::from_str(&text).ok()
}

/// Writes through a temporary file, so a killed suite never leaves half a report.
fn write_atomic(path: &Path, text: &str) -> Result<(), String> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    let tmp = path.with_extension("tmp");
    std::fs::write(&tmp, text).map_err(|e| format!("{}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, path).map_err(|e| format!("{}: {e}", path.display()))
}

/// Runs one case, turning a panic inside it into a failed report.
pub fn run_case(case: &Case, tier: Tier) -> CaseReport {
    let t = Instant::now();
    match std::panic::catch_unwind(|| (case.run)(tier)) {
        Ok(r) => r,
        Err(p) => {
            let msg = p
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_else(|| "the case panicked".into());
            let mut c = Check::new(case.name, tier, tier.pick(case.fast, case.full));
            c.error(format!("panicked: {msg}"));
            let mut r = c.finish();
            r.runtime_s = t.elapsed().as_secs_f64();
            r
        }
    }
}

/// Runs `selected` at `tier`, skipping those already finished unless `rerun`; stores each
/// report as it finishes. Returns the reports of this call's cases (run or stored).
pub fn run(
    out: &Path,
    tier: Tier,
    selected: &[Case],
    rerun: bool,
) -> Result<Vec<CaseReport>, String> {
    let mut done = vec![];
    for (k, case) in selected.iter().enumerate() {
        let head = format!("[{}/{}] {}", k + 1, selected.len(), case.name);
        if !rerun {
            if let Some(r) = stored(out, tier, case.name) {
                println!(
                    "{head}: finished {} ({}), not rerun",
                    r.finished,
                    r.verdict()
                );
                done.push(r);
                continue;
            }
        }
        println!(
            "{head} ({} tier): {}",
            tier.name(),
            if tier == Tier::Fast {
                case.fast
            } else {
                case.full
            }
        );
        let r = run_case(case, tier);
        print!("{}", r.markdown());
        println!("{head}: {} in {:.0} s", r.verdict(), r.runtime_s);
        store(out, &r)?;
        done.push(r);
    }
    Ok(done)
}

fn date(r: &CaseReport) -> &str {
    r.finished.get(..10).unwrap_or(&r.finished)
}

fn cell(r: Option<&CaseReport>) -> String {
    match r {
        None => "not run".into(),
        Some(r) => {
            let judged = r
                .figures
                .iter()
                .filter(|f| f.bound != crate::Bound::Report)
                .count();
            let passed = r
                .figures
                .iter()
                .filter(|f| f.bound != crate::Bound::Report && f.pass)
                .count();
            format!(
                "{} ({passed}/{judged} figures, {:.0} s, {})",
                r.verdict(),
                r.runtime_s,
                date(r)
            )
        }
    }
}

/// The table of every case: each tier's setting and bound, and its last measured outcome.
pub fn summary_table(out: &Path) -> String {
    let mut s = String::from(
        "| case | reference | fast tier (`cargo test`) | last fast run | full tier (`validate`) | last full run |\n|---|---|---|---|---|---|\n",
    );
    for c in cases::all() {
        let (fast, full) = (
            stored(out, Tier::Fast, c.name),
            stored(out, Tier::Full, c.name),
        );
        s += &format!(
            "| `{}` | {} | {} | {} | {} | {} |\n",
            c.name,
            c.reference,
            c.fast,
            cell(fast.as_ref()),
            c.full,
            cell(full.as_ref())
        );
    }
    s
}

/// One case's figures from its latest full-tier run, or its fast-tier run when no full one
/// has finished, with the tier, setting and date.
pub fn case_block(out: &Path, name: &str) -> String {
    let r = stored(out, Tier::Full, name).or_else(|| stored(out, Tier::Fast, name));
    match r {
        None => format!("Case `{name}` has not been run.\n"),
        Some(r) => format!(
            "Case `{name}`, {} tier ({}), {}, {:.0} s, {}:\n\n{}",
            r.tier.name(),
            r.setting,
            date(&r),
            r.runtime_s,
            r.verdict(),
            r.markdown()
        ),
    }
}

/// Writes `report.md` and `report.json` in `out` from every stored report of both tiers.
pub fn write_report(out: &Path) -> Result<(), String> {
    let mut md = format!(
        "# Spindrift validation report\n\nGenerated {} from the stored case reports in `{}`.\n\n{}\n",
        humantime::format_rfc3339_seconds(std::time::SystemTime::now()),
        out.display(),
        summary_table(out)
    );
    let mut all = vec![];
    for c in cases::all() {
        for tier in [Tier::Full, Tier::Fast] {
            if let Some(r) = stored(out, tier, c.name) {
                md += &format!(
                    "\n## {} ({} tier)\n\n{}. Reference: {}. Setting: {}. Finished {}, {:.0} s, {}.\n\n{}",
                    c.name,
                    tier.name(),
                    c.title,
                    c.reference,
                    r.setting,
                    r.finished,
                    r.runtime_s,
                    r.verdict(),
                    r.markdown()
                );
                all.push(r);
            }
        }
    }
    write_atomic(&out.join("report.md"), &md)?;
    write_atomic(
        &out.join("report.json"),
        &serde_json::to_string_pretty(&all).map_err(|e| e.to_string())?,
    )
}

/// Replaces the generated blocks of the docs pages in `docs` with the stored figures: between
/// `<!-- validate:summary -->` and `<!-- /validate -->` the table of every case, between
/// `<!-- validate:case NAME -->` and `<!-- /validate -->` that case's figures. Returns the
/// pages changed.
pub fn update_docs(docs: &Path, out: &Path) -> Result<Vec<PathBuf>, String> {
    let mut changed = vec![];
    let entries = std::fs::read_dir(docs).map_err(|e| format!("{}: {e}", docs.display()))?;
    for e in entries.flatten() {
        let path = e.path();
        if path.extension().is_none_or(|x| x != "md") {
            continue;
        }
        let text =
            std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let new = fill_blocks(&text, out);
        if new != text {
            write_atomic(&path, &new)?;
            changed.push(path);
        }
    }
    Ok(changed)
}

const OPEN: &str = "<!-- validate:";
const CLOSE: &str = "<!-- /validate -->";

fn fill_blocks(text: &str, out: &Path) -> String {
    let mut s = String::new();
    let mut rest = text;
    while let Some(i) = rest.find(OPEN) {
        let Some(end_tag) = rest[i..].find("-->").map(|k| i + k + 3) else {
            break;
        };
        let Some(close) = rest[end_tag..].find(CLOSE).map(|k| end_tag + k) else {
            break;
        };
        let what = rest[i + OPEN.len()..end_tag - 3].trim();
        let body = if what == "summary" {
            summary_table(out)
        } else if let Some(name) = what.strip_prefix("case ") {
            case_block(out, name.trim())
        } else {
            rest[end_tag..close].trim_matches('\n').to_string() + "\n"
        };
        s += &rest[..end_tag];
        s += "\n";
        s += &body;
        s += CLOSE;
        rest = &rest[close + CLOSE.len()..];
    }
    s + rest
}
