//! `spindrift study cylinder`: the paper's cases (Table 1) on the fixed and the hinged cylinder,
//! each run analysed from its files: peak Fx, crest, Fx spectrum, hinge angle and reaction,
//! against the analytic references. A run whose directory already holds a finished run of
//! the same scene is read, not rerun; an interrupted one resumes from its last checkpoint.

use super::flume::{CylinderModel, Flume};
use super::load_cycle::{load_cycle, LoadCycle};
use super::measured_load::{force_from_elevation, gain, peak_near};
use super::reference::{reference, Reference};
use super::spectrum::{amplitude_spectrum, Spectrum};
use super::waterline::Waterline;
use crate::body_bands::BandLoads;
use scenarios::build::build;
use scenarios::runner::{run_shown, RunOptions};
use scenarios::summary::Summary;
use std::path::{Path, PathBuf};
use waves::PaperCase;

/// Hinged-cylinder response is read in this band (Hz): above the wave band (< 2 ω_p) and
/// below the paper cylinder's dry frequency on its spring, 11.84 Hz, which bounds the in-water
/// one. Scene c0 must keep the water's acoustic modes out of it: in this 1 m deep flume the
/// lowest shows in the fixed cylinder's Fx at about c0 / 3.3 m (6.5, 9.0 and 19.7 Hz at
/// coefsound 7, 10 and 20, measured), so coefsound ≥ 14.
pub const RESPONSE_BAND: (f64, f64) = (3.0, 12.0);

/// The band of the focused groups' own load (their spectra peak at 0.7–0.8 Hz): the scale a
/// hinge-band line is read against.
pub const WAVE_BAND: (f64, f64) = (0.2, 2.0);

/// Taper (s) at each end of the focal gauge's record before it drives MacCamy–Fuchs: a fifth
/// of the peak period, so the crest, half a second or more from either end, is untouched.
const ETA_TAPER: f64 = 0.25;

/// Width of the centred moving average the peak force is read from (s). The weakly
/// compressible fluid rings acoustically on a coarse body (spikes one sample wide); 25 ms
/// removes them and passes a 7 Hz hinge response at 95% and the wave load unchanged.
pub const SMOOTHING: f64 = 0.025;

/// One analysed run.
#[derive(Clone, Debug)]
pub struct CaseResult {
    pub flume: Flume,
    pub dir: PathBuf,
    pub summary: Summary,
    /// Positive peak of Fx smoothed over [`SMOOTHING`] (N) and its time from the focus (s),
    /// searched within a quarter peak period of the crest at the focal gauge: the wave load,
    /// not an acoustic spike elsewhere in the record.
    pub fx_peak: (f64, f64),
    /// The smoothed record's rebound after the peak (the secondary load cycle) and its noise.
    pub cycle: LoadCycle,
    /// The raw record's highest value anywhere.
    pub fx_peak_raw: (f64, f64),
    /// Highest elevation at the focal gauge (m above still water) and its time (s).
    pub crest: (f64, f64),
    /// Largest |hinge angle| (rad) and |hinge reaction| (N), hinged model only.
    pub angle_max: Option<f64>,
    pub reaction_max: Option<f64>,
    /// Fx(t), t from the focus.
    pub fx: Vec<(f64, f64)>,
    pub eta: Vec<(f64, f64)>,
    /// u(z) along x = 0 at the time of the crest, (u m/s, z m from still water); the
    /// second-order group's is `reference.profile`.
    pub profile: Vec<(f64, f64)>,
    pub spectrum: Option<Spectrum>,
    /// Highest Fx spectrum peak in [`RESPONSE_BAND`]: (Hz, N).
    pub response_peak: Option<(f64, f64)>,
    /// Peak of the linear MacCamy–Fuchs force driven by the focal gauge's record (N), from
    /// the SPH's record and from the second-order group's over the same window
    /// ([`force_from_elevation`]): the first over the second is the SPH wave's share of the
    /// force ratio, the SPH peak over the first the cylinder's.
    pub mf_of_eta: (f64, f64),
    /// That estimate's record from the SPH's η, (t, Fx).
    pub mf_of_eta_series: Vec<(f64, f64)>,
    /// The smoothed SPH Fx over that estimate, least squares over the group's front (from the
    /// end of the record's start taper to half a peak period before the crest), where the
    /// waves are small: a gain off 1 there is the cylinder's, not the crest's nonlinearity.
    pub front_gain: f64,
    /// The load above and below the still-water level, from the cylinder's load bands (None
    /// for a run made without them).
    pub waterline: Option<Waterline>,
    pub reference: Reference,
}

/// Whether `dir` holds this scene (so a checkpoint there may be resumed), and whether that
/// run finished.
pub(crate) fn run_state(scene: &scenarios::scene::Scene, dir: &Path) -> (bool, bool) {
    // Load bands only add an output file: a run made without them is the same run.
    let plain = |s: &scenarios::scene::Scene| {
        let mut s = s.clone();
        for b in &mut s.bodies {
            b.load_bands.clear();
        }
        s
    };
    let same_scene = scenarios::validate::load(&dir.join("scene.json"))
        .map(|s| plain(&s) == plain(scene))
        .unwrap_or(false);
    (same_scene, same_scene && dir.join("summary.json").is_file())
}

/// Whether `out` already holds a finished run of this flume.
pub fn has_finished(flume: &Flume, out: &Path) -> Result<bool, String> {
    let scene = flume.scene().map_err(|e| e.to_string())?;
    Ok(run_state(&scene, &out.join(flume.run_name())).1)
}

/// Runs (or reads) one flume under `out/<case>-<model>/`.
pub fn run_case(flume: &Flume, out: &Path, progress: bool) -> Result<CaseResult, String> {
    let scene = flume.scene().map_err(|e| e.to_string())?;
    let dir = out.join(flume.run_name());
    let (same_scene, finished) = run_state(&scene, &dir);
    if !finished {
        let built = build(&scene, None).map_err(|e| e.to_string())?;
        let resume = if same_scene {
            scenarios::checkpoint::newest_good(&dir).ok().map(|g| g.1)
        } else {
            None
        };
        eprintln!(
            "study: {} (dp = {} m, {} particles{})",
            scene.name,
            built.model.dp,
            built.state.particles.len(),
            if resume.is_some() { ", resumed" } else { "" }
        );
        let opts = RunOptions {
            out: dir.clone(),
            until: None,
            vtk: false,
        };
        run_shown(built, resume, &opts, progress).map_err(|e| e.to_string())?;
    } else {
        eprintln!("study: {} already ran in {}", scene.name, dir.display());
    }
    analyse(flume, &dir)
}

/// The `summary.json` of a run directory.
pub(crate) fn read_summary(dir: &Path) -> Result<Summary, String> {
    let path = dir.join("summary.json");
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// Reads a finished run directory.
pub fn analyse(flume: &Flume, dir: &Path) -> Result<CaseResult, String> {
    let summary = read_summary(dir)?;
    let body = read_csv(&dir.join("bodies/cylinder.csv"))?;
    let eta_rows = read_csv(&dir.join("gauges/eta_focus.csv"))?;
    let t = |row: &Vec<f64>| row[0] - flume.lead;
    // Gauges read z above the bed; the study's η and profile heights are about the SWL.
    let swl = flume.still_water_level();
    // bodies CSV columns: time 0, angle 8, fx 15, reaction force 21–23.
    let fx: Vec<(f64, f64)> = body.iter().map(|r| (t(r), r[15])).collect();
    let eta: Vec<(f64, f64)> = eta_rows
        .iter()
        .filter(|r| r[1].is_finite())
        .map(|r| (t(r), r[1] - swl))
        .collect();
    let crest = highest(&eta);
    let (t_last, profile) = crest_profile(dir, swl);
    let quarter = 0.25 * flume.case.peak_period();
    let smoothed = smooth(&fx, SMOOTHING);
    let fx_peak = peak_within(&smoothed, crest.1, quarter);
    let cycle = load_cycle(&smoothed, fx_peak.1, 2.0 * quarter);
    let (angle_max, reaction_max) = hinge_maxima(&body, flume.model == CylinderModel::Hinged);
    let (spectrum, response_peak) = response_spectrum(&fx);
    let (t0, t1) = (
        fx.first().map_or(-1.0, |p| p.0.max(-3.0)),
        fx.last().map_or(1.0, |p| p.0),
    );
    let reference = reference(
        flume.case,
        t0,
        t1,
        t_last.is_finite().then_some(t_last - flume.lead),
    );
    let sph_eta: Vec<(f64, f64)> = eta
        .iter()
        .copied()
        .filter(|p| p.0 >= t0 && p.0 <= t1)
        .collect();
    let (from_sph, mf_of_eta_series) = maccamy_fuchs_of(&sph_eta, swl, quarter);
    let mf_of_eta = (from_sph, maccamy_fuchs_of(&reference.eta, swl, quarter).0);
    let front_gain = gain(
        &smoothed,
        &mf_of_eta_series,
        t0 + ETA_TAPER,
        crest.1 - 2.0 * quarter,
    );
    let waterline = BandLoads::read(dir, "cylinder").ok().map(|b| {
        Waterline::new(
            &b,
            swl,
            flume.lead,
            (crest.1, quarter),
            fx_peak.1,
            &reference.above_swl,
        )
    });
    Ok(CaseResult {
        flume: flume.clone(),
        dir: dir.to_path_buf(),
        summary,
        fx_peak,
        cycle,
        fx_peak_raw: highest(&fx),
        crest,
        angle_max,
        reaction_max,
        fx,
        eta,
        profile,
        spectrum,
        response_peak,
        mf_of_eta,
        mf_of_eta_series,
        front_gain,
        waterline,
        reference,
    })
}

/// The highest value of a (t, value) record and its time, as (value, t); (−∞, NaN) when empty.
fn highest(s: &[(f64, f64)]) -> (f64, f64) {
    s.iter()
        .copied()
        .fold((f64::NEG_INFINITY, f64::NAN), |a, b| {
            if b.1 > a.0 {
                (b.1, b.0)
            } else {
                a
            }
        })
}

/// The highest value within `half_width` of `t` (the wave load at the crest, not an acoustic
/// spike elsewhere), as (value, t).
fn peak_within(s: &[(f64, f64)], t: f64, half_width: f64) -> (f64, f64) {
    let near: Vec<(f64, f64)> = s
        .iter()
        .copied()
        .filter(|p| (p.0 - t).abs() <= half_width)
        .collect();
    highest(&near)
}

/// The focal profile gauge's at-maximum capture: its time (NaN without one) and u(z), z
/// from the still-water level.
fn crest_profile(dir: &Path, swl: f64) -> (f64, Vec<(f64, f64)>) {
    // The at-maximum capture is the file's last block; earlier blocks are fixed-time ones.
    let prof_rows = read_csv(&dir.join("gauges/u_focus_profile.csv")).unwrap_or_default();
    let t_last = prof_rows.last().map_or(f64::NAN, |r| r[0]);
    let profile = prof_rows
        .iter()
        .filter(|r| r[0] == t_last && r[2].is_finite())
        .map(|r| (r[2], r[1] - swl))
        .collect();
    (t_last, profile)
}

/// Largest |hinge angle| and |hinge reaction| of the bodies record, hinged model only.
fn hinge_maxima(body: &[Vec<f64>], hinged: bool) -> (Option<f64>, Option<f64>) {
    // The first record precedes any fluid load (the joint then holds the dry weight alone).
    let fold = |f: &dyn Fn(&Vec<f64>) -> f64| body.iter().skip(1).map(f).fold(0.0f64, f64::max);
    let angle_max = hinged.then(|| fold(&|r| r[8].abs()));
    let reaction_max =
        hinged.then(|| fold(&|r| (r[21] * r[21] + r[22] * r[22] + r[23] * r[23]).sqrt()));
    (angle_max, reaction_max)
}

/// The Fx spectrum over the group's passage and its highest peak in [`RESPONSE_BAND`].
fn response_spectrum(fx: &[(f64, f64)]) -> (Option<Spectrum>, Option<(f64, f64)>) {
    // The spectrum covers the group's passage: from 3 s before the focus to the end.
    let window: Vec<(f64, f64)> = fx.iter().copied().filter(|p| p.0 >= -3.0).collect();
    let dt = window
        .windows(2)
        .map(|w| w[1].0 - w[0].0)
        .fold(f64::INFINITY, f64::min);
    let spectrum = amplitude_spectrum(&window, dt);
    let response_peak = spectrum
        .as_ref()
        .and_then(|s| s.peak(RESPONSE_BAND.0, RESPONSE_BAND.1));
    (spectrum, response_peak)
}

/// The linear MacCamy–Fuchs force driven by an elevation record at the focal gauge: its peak
/// within `quarter` of the record's crest, and the force record.
fn maccamy_fuchs_of(record: &[(f64, f64)], swl: f64, quarter: f64) -> (f64, Vec<(f64, f64)>) {
    // The focal gauge stands at x = 0 (the flume's `eta_focus`), the cylinder's axis at R.
    let (_, t_crest) = highest(record);
    let cyl = waves::Cylinder::PAPER;
    let f = force_from_elevation(record, 0.005, swl, cyl.radius(), cyl.x, ETA_TAPER)
        .unwrap_or_default();
    (peak_near(&f, t_crest, quarter), f)
}

/// Centred moving average over `width` seconds of a record sampled at increasing times.
pub fn smooth(s: &[(f64, f64)], width: f64) -> Vec<(f64, f64)> {
    let (mut lo, mut hi, mut sum) = (0usize, 0usize, 0.0);
    s.iter()
        .map(|&(t, _)| {
            while hi < s.len() && s[hi].0 <= t + 0.5 * width {
                sum += s[hi].1;
                hi += 1;
            }
            while s[lo].0 < t - 0.5 * width {
                sum -= s[lo].1;
                lo += 1;
            }
            (t, sum / (hi - lo) as f64)
        })
        .collect()
}

fn read_csv(path: &Path) -> Result<Vec<Vec<f64>>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    text.lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            l.split(',')
                .map(|v| v.trim().parse::<f64>().or(Ok(f64::NAN)))
                .collect::<Result<Vec<f64>, String>>()
        })
        .filter(|r| r.as_ref().map_or(true, |r| r[0].is_finite()))
        .collect()
}

/// Runs every case × model on flumes made from `base` (its case and model are replaced), and
/// writes the table and plots into `out`. With `report_only`, runs nothing: the table holds
/// the runs that have finished (to redo the analysis, or to look while a study is running).
pub fn study(
    base: &Flume,
    cases: &[PaperCase],
    models: &[CylinderModel],
    out: &Path,
    report_only: bool,
    focus: usize,
    focus_relax: f64,
) -> Result<Vec<CaseResult>, String> {
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    if focus > 0 && !(focus_relax > 0.0 && focus_relax <= 1.0) {
        return Err(format!(
            "--focus-relax: {focus_relax} is not allowed; allowed: 0 < step ≤ 1"
        ));
    }
    if focus > 0 && base.timeseries.is_some() {
        return Err(
            "--focus: not with --timeseries (focusing corrects the group's components)".into(),
        );
    }
    // Every scene is checked before the first run starts, so a bad knob costs nothing.
    let mut flumes: Vec<Flume> = cases
        .iter()
        .flat_map(|&case| {
            models.iter().map(move |&model| Flume {
                case,
                model,
                ..base.clone()
            })
        })
        .collect();
    for f in &flumes {
        f.scene().map_err(|e| e.to_string())?;
    }
    if focus > 0 {
        for f in &mut flumes {
            f.correction = if report_only {
                super::cylinder_focus::earlier_for(f, focus_relax, out).ok_or_else(|| {
                    format!(
                        "--report-only --focus: no focusing of {} in {}",
                        f.case.name(),
                        super::cylinder_focus::dir(f, focus_relax, out).display()
                    )
                })?
            } else {
                super::cylinder_focus::correction(f, focus, focus_relax, out)?
            };
        }
    }
    let mut rows = vec![];
    for f in &flumes {
        if report_only && !has_finished(f, out)? {
            eprintln!(
                "study: no finished run of {} in {}",
                f.run_name(),
                out.display()
            );
            continue;
        }
        rows.push(run_case(f, out, true)?);
        // The table grows as runs finish, so an interrupted study still reports.
        super::cylinder_report::write(&rows, out)?;
    }
    if rows.is_empty() {
        return Err(format!(
            "--report-only: {} holds no finished run of these knobs (same dp, inlet, outlet, lead, after, coefsound, alpha and time series)",
            out.display()
        ));
    }
    Ok(rows)
}

/// Case names from the command line ("all" or a comma list), in Table 1 order.
pub fn parse_cases(list: &[String]) -> Result<Vec<PaperCase>, String> {
    if list.is_empty() || list.iter().any(|c| c.eq_ignore_ascii_case("all")) {
        return Ok(PaperCase::ALL.to_vec());
    }
    list.iter()
        .map(|c| {
            PaperCase::from_name(c).ok_or_else(|| {
                format!(
                    "--cases: `{c}` is not a case of Table 1; allowed: all, {}",
                    PaperCase::ALL.map(|c| c.name()).join(", ")
                )
            })
        })
        .collect()
}

/// "fixed", "hinged" or "both".
pub fn parse_models(m: &str) -> Result<Vec<CylinderModel>, String> {
    match m {
        "fixed" => Ok(vec![CylinderModel::Fixed]),
        "hinged" => Ok(vec![CylinderModel::Hinged]),
        "both" => Ok(vec![CylinderModel::Fixed, CylinderModel::Hinged]),
        _ => Err(format!("--model: `{m}`; allowed: fixed, hinged, both")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A one-sample spike is spread over the window; a slow sinusoid passes unchanged.
    #[test]
    fn smoothing_removes_spikes_and_keeps_the_wave() {
        let s: Vec<(f64, f64)> = (0..1000)
            .map(|i| {
                let t = i as f64 * 0.005;
                let spike = if i == 500 { 50.0 } else { 0.0 };
                (t, (std::f64::consts::TAU * 0.7 * t).sin() + spike)
            })
            .collect();
        let f = smooth(&s, SMOOTHING);
        // Five samples span 25 ms at 5 ms: the spike is spread to a fifth.
        let wave = s[500].1 - 50.0;
        assert!((f[500].1 - wave - 10.0).abs() < 0.1, "{}", f[500].1);
        let err = f[20..480]
            .iter()
            .zip(&s[20..480])
            .map(|(a, b)| (a.1 - b.1).abs())
            .fold(0.0, f64::max);
        assert!(err < 2e-3, "{err}");
    }

    #[test]
    fn case_and_model_lists() {
        assert_eq!(parse_cases(&[]).unwrap().len(), 6);
        assert_eq!(
            parse_cases(&["t14br2".into()]).unwrap(),
            vec![PaperCase::T14BR2]
        );
        let e = parse_cases(&["T15".into()]).unwrap_err();
        assert!(e.contains("T15") && e.contains("T12NB3"), "{e}");
        assert_eq!(parse_models("both").unwrap().len(), 2);
        assert!(parse_models("free").unwrap_err().contains("free"));
    }
}
