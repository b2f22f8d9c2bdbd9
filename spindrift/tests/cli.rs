//! The `spindrift` program end to end: bad input is refused with the field, the value and the
//! allowed range, exits non-zero and writes nothing; `check` reports without running; a tiny
//! run writes every promised output; an unstable run stops with when, where and why.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn exe() -> Command {
    Command::new(env!("CARGO_BIN_EXE_spindrift"))
}

/// `spindrift run SCENE --out OUT`.
fn run_scene(scene: &Path, out: &Path) -> Output {
    exe()
        .args([
            "run",
            scene.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
        .output()
        .unwrap()
}

fn tmp(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("spindrift-cli-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

const TINY: &str = r#"{"format":1,"name":"tiny","dim":2,"dp":0.02,"end_time":0.05,
  "fluid":[{"box":{"min":[0,0,0],"max":[0.2,0,0.2]}}],
  "walls":[{"tank":{"min":[0,0,0],"max":[0.6,0,0.4],"layers":5}}],
  "gauges":[{"pressure":{"name":"p","at":[0.1,0,0.02]}},{"elevation":{"name":"eta","x":0.1,"z_min":0,"z_max":0.4}}],
  "output":{"vtk_interval":0.025,"gauge_interval":0.01}}"#;

#[test]
fn bad_scene_is_refused_and_writes_nothing() {
    let d = tmp("bad");
    for (text, expect) in [
        (
            TINY.replace("\"dp\":0.02", "\"dp\":-1"),
            "`dp` = -1: allowed",
        ),
        (
            TINY.replace("\"end_time\":0.05", "\"end_time\":0.05,\"physcs\":{}"),
            "physcs",
        ),
        (
            TINY.replace("\"layers\":5", "\"layers\":5,\"colour\":1"),
            "walls[0].tank",
        ),
    ] {
        let scene = d.join("scene.json");
        std::fs::write(&scene, text).unwrap();
        let out = d.join("run");
        let o = run_scene(&scene, &out);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success());
        assert!(err.contains(expect), "stderr: {err}");
        assert!(!out.exists(), "a refused scene must write nothing");
    }
}

#[test]
fn check_reports_without_running() {
    let d = tmp("check");
    let scene = d.join("scene.json");
    std::fs::write(&scene, TINY).unwrap();
    let o = exe()
        .args(["check", scene.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(o.status.success());
    let s = String::from_utf8_lossy(&o.stdout);
    for key in [
        "particles_fluid: 100",
        "h: ",
        "first_dt: ",
        "memory_estimate: ",
        "runtime_estimate: ",
    ] {
        assert!(s.contains(key), "missing {key} in {s}");
    }
}

#[test]
fn run_writes_all_outputs_and_resume_continues() {
    let d = tmp("run");
    let scene = d.join("scene.json");
    std::fs::write(&scene, TINY).unwrap();
    let out = d.join("run");
    let o = exe()
        .args([
            "run",
            scene.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--until",
            "0.03",
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in [
        "summary.json",
        "scene.json",
        "gauges/p.csv",
        "gauges/eta.csv",
        "vtk/particles.pvd",
        "vtk/particles_00000.vtp",
        "vtk/particles_00001.vtp",
    ] {
        assert!(out.join(f).exists(), "missing {f}");
    }
    assert!(std::fs::read_to_string(out.join("gauges/p.csv"))
        .unwrap()
        .starts_with("time_s,pressure_pa"));
    let vtp = std::fs::read(out.join("vtk/particles_00000.vtp")).unwrap();
    assert!(vtp.starts_with(b"<?xml") && vtp.windows(8).any(|w| w == b"PolyData"));
    let o = exe()
        .args(["run", "--resume", out.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert!(summary["end_time"].as_f64().unwrap() >= 0.05);
    assert!(summary["start_time"].as_f64().unwrap() >= 0.03);
    let rows = std::fs::read_to_string(out.join("gauges/p.csv")).unwrap();
    let times: Vec<f64> = rows
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect();
    assert!(
        times.windows(2).all(|w| w[1] > w[0]),
        "gauge rows repeat after resume: {times:?}"
    );
}

#[test]
fn unstable_run_stops_with_when_where_and_why() {
    let d = tmp("unstable");
    let scene = d.join("scene.json");
    // A speed of sound far below the flow speed (1 m/s against √(2 g 0.2) ≈ 2 m/s) compresses
    // the column beyond the density band.
    std::fs::write(
        &scene,
        TINY.replace(
            "\"end_time\":0.05",
            "\"end_time\":0.5,\"physics\":{\"c0\":1.0}",
        ),
    )
    .unwrap();
    let out = d.join("run");
    let o = run_scene(&scene, &out);
    assert_eq!(o.status.code(), Some(3));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("unstable at t =") && err.contains("particle") && err.contains("likely cause"),
        "{err}"
    );
    let summary = std::fs::read_to_string(out.join("summary.json")).unwrap();
    assert!(summary.contains("\"error\": \"unstable"));
    assert!(
        std::fs::read_dir(out.join("checkpoints")).unwrap().count() >= 1,
        "last good state kept"
    );
}

#[test]
fn resolution_study_writes_its_table_and_plot() {
    let out = tmp("study-resolution");
    let o = exe()
        .args([
            "study",
            "resolution",
            "archimedes-2d",
            // The body's faces lie on the fluid's lattice at these spacings; at 0.04 m they do
            // not, and the scene is refused (docs/scene-format.md "How thick a wall must be").
            "--dp",
            "0.02,0.01",
            "--until",
            "0.08",
        ])
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(out.join("resolution.csv")).unwrap();
    let rows: Vec<&str> = csv.lines().collect();
    assert_eq!(rows.len(), 3, "{csv}");
    assert!(
        rows[0].contains("block.fz_mean_late_change_pct"),
        "{}",
        rows[0]
    );
    // The finest run is the reference: its changes are zero.
    assert!(
        rows[2].starts_with("0.01,") && rows[2].ends_with(",0.000"),
        "{}",
        rows[2]
    );
    assert!(out.join("resolution.png").exists() && out.join("resolution.md").exists());
    let bad = exe()
        .args(["study", "resolution", "archimedes-2d", "--dp", "0.02,-1"])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(2));
    let err = String::from_utf8_lossy(&bad.stderr);
    assert!(
        err.contains("--dp") && err.contains("-1 is not a positive spacing"),
        "{err}"
    );
}

/// A 1.0001 m cube of water at dp = 1.0001e-5 m: 1e15 particles, some 1.5e17 bytes.
const HUGE: &str = r#"{"format": 1, "name": "huge", "dim": 3, "dp": 1.0001e-5, "end_time": 1,
  "fluid": [{"box": {"min": [0, 0, 0], "max": [1.0001, 1.0001, 1.0001]}}],
  "walls": [{"tank": {"min": [0, 0, 0], "max": [1.0001, 1.0001, 2.0002], "layers": 5}}]}"#;

/// `check` answers within a second from the geometry and refuses what cannot fit, naming the
/// largest block; `run` refuses it before allocating and writes nothing; `--max-memory`
/// refuses a small scene the same way.
#[test]
fn a_scene_that_cannot_fit_is_counted_at_once_and_refused() {
    let d = tmp("huge");
    let scene = d.join("huge.json");
    std::fs::write(&scene, HUGE).unwrap();
    let t0 = std::time::Instant::now();
    let o = exe().arg("check").arg(&scene).output().unwrap();
    let took = t0.elapsed().as_secs_f64();
    let (out, err) = (
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr),
    );
    assert_eq!(o.status.code(), Some(2), "{out}{err}");
    assert!(took < 1.0, "check took {took} s");
    assert!(
        out.contains("estimate_fluid[0]: 1.0000e15 particles"),
        "{out}"
    );
    assert!(
        err.contains("fluid[0]") && err.contains("fits in memory"),
        "{err}"
    );
    let run_dir = d.join("run");
    let o = run_scene(&scene, &run_dir);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("fluid[0]"));
    assert!(!run_dir.exists(), "nothing written");
    let small = exe()
        .args(["check", "dambreak-2d", "--max-memory", "64K"])
        .output()
        .unwrap();
    assert_eq!(small.status.code(), Some(2));
    let err = String::from_utf8_lossy(&small.stderr);
    assert!(err.contains("--max-memory limit"), "{err}");
}
