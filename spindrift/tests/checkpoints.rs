//! Checkpoints under faults, through the program as a user runs it: a run killed with SIGKILL
//! at random moments and resumed each time ends with records identical to an uninterrupted
//! run; a damaged newest checkpoint is refused and the older one used, with a warning.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn exe() -> Command {
    Command::new(env!("CARGO_BIN_EXE_spindrift"))
}

fn tmp(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("spindrift-ckpt-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A floating box in a small 2-D tank: fluid, walls and a body, a checkpoint every 0.02 s;
/// about 3 s on one thread.
const SCENE: &str = r#"{"format":1,"name":"kill","dim":2,"dp":0.02,"end_time":0.6,
  "fluid":[{"box":{"min":[0,0,0],"max":[0.6,0,0.2]}}],
  "walls":[{"tank":{"min":[0,0,0],"max":[0.6,0,0.5],"layers":5}}],
  "bodies":[{"name":"box","shape":{"box":{"min":[0.24,0,0.14],"max":[0.36,0,0.26],"layers":4}},
             "mass":{"density":500},"joint":{"free":{}}}],
  "gauges":[{"pressure":{"name":"p","at":[0.1,0,0.02]}},
            {"elevation":{"name":"eta","x":0.1,"z_min":0,"z_max":0.4}}],
  "output":{"vtk_interval":0,"gauge_interval":0.005,"checkpoint_interval":0.02}}"#;

fn run(args: &[&str], out: &Path) -> Command {
    let mut c = exe();
    c.args(args)
        .arg(out)
        .args(["--threads", "1", "--no-vtk"])
        .stdout(Stdio::null())
        .stderr(Stdio::null());
    c
}

/// The records a run leaves, by file name.
fn records(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut files = vec![];
    for sub in ["gauges", "bodies"] {
        let mut names: Vec<PathBuf> = std::fs::read_dir(dir.join(sub))
            .unwrap()
            .flatten()
            .map(|e| e.path())
            .filter(|p| p.extension().is_some_and(|x| x == "csv"))
            .collect();
        names.sort();
        for p in names {
            let name = format!("{sub}/{}", p.file_name().unwrap().to_string_lossy());
            files.push((name, std::fs::read(&p).unwrap()));
        }
    }
    files
}

#[test]
fn a_run_killed_at_random_moments_resumes_to_the_same_records() {
    let d = tmp("kill");
    let scene = d.join("scene.json");
    std::fs::write(&scene, SCENE).unwrap();
    let whole = d.join("whole");
    let s = scene.to_str().unwrap();
    let t0 = Instant::now();
    let status = run(&["run", s, "--out"], &whole).status().unwrap();
    assert!(status.success());
    // Kills between 5% and 20% of a whole run apart: five of them land before it can end.
    let whole_s = t0.elapsed().as_secs_f64();
    let killed = d.join("killed");
    // Delays from a fixed linear congruential sequence: random moments, the same each run.
    let mut seed: u64 = 0x5eed;
    let mut kills = 0;
    let start = Instant::now();
    loop {
        assert!(
            start.elapsed() < Duration::from_secs(300),
            "no end after {kills} kills"
        );
        let has_checkpoint = std::fs::read_dir(killed.join("checkpoints"))
            .is_ok_and(|mut d| d.any(|e| e.is_ok_and(|e| e.file_name() != "partial.tmp")));
        let mut cmd = if has_checkpoint {
            run(&["run", "--resume"], &killed)
        } else {
            run(&["run", s, "--out"], &killed)
        };
        let mut child = cmd.spawn().unwrap();
        if kills < 5 {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let u = (seed >> 33) as f64 / (1u64 << 31) as f64;
            let delay = whole_s * (0.05 + 0.15 * u);
            std::thread::sleep(Duration::from_secs_f64(delay));
            if child.try_wait().unwrap().is_none() {
                child.kill().unwrap(); // SIGKILL
                child.wait().unwrap();
                kills += 1;
                continue;
            }
        }
        let status = child.wait().unwrap();
        assert!(status.success(), "the last segment failed: {status}");
        break;
    }
    println!("killed {kills} times");
    assert!(kills >= 4, "only {kills} kills landed");
    let (a, b) = (records(&whole), records(&killed));
    assert_eq!(a.len(), b.len());
    for ((na, ra), (nb, rb)) in a.iter().zip(&b) {
        assert_eq!(na, nb);
        assert!(ra == rb, "{na} differs after the kills");
    }
}

#[test]
fn a_damaged_newest_checkpoint_falls_back_to_the_older_one() {
    let d = tmp("damaged");
    let scene = d.join("scene.json");
    std::fs::write(
        &scene,
        SCENE.replace("\"end_time\":0.6", "\"end_time\":0.1"),
    )
    .unwrap();
    let out = d.join("run");
    let s = scene.to_str().unwrap();
    let o = run(&["run", s, "--until", "0.06", "--out"], &out)
        .status()
        .unwrap();
    assert!(o.success());
    let mut cks: Vec<PathBuf> = std::fs::read_dir(out.join("checkpoints"))
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .collect();
    cks.sort();
    assert_eq!(cks.len(), 2, "{cks:?}");
    let newest = cks[1].clone();
    let mut bytes = std::fs::read(&newest).unwrap();
    let mid = bytes.len() / 2;
    bytes[mid] ^= 0x01;
    std::fs::write(&newest, &bytes).unwrap();
    let o = exe()
        .args(["run", "--resume"])
        .arg(&out)
        .args(["--threads", "1", "--no-vtk"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(
        err.contains("checksum") && err.contains("resumed from the older"),
        "{err}"
    );
    let summary = std::fs::read_to_string(out.join("summary.json")).unwrap();
    assert!(summary.contains("resumed from the older"), "{summary}");
    // With every checkpoint damaged the resume stops and names each.
    for ck in std::fs::read_dir(out.join("checkpoints"))
        .unwrap()
        .flatten()
    {
        let mut b = std::fs::read(ck.path()).unwrap();
        b[20] ^= 0x80;
        std::fs::write(ck.path(), &b).unwrap();
    }
    let o = exe().args(["run", "--resume"]).arg(&out).output().unwrap();
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("no good checkpoint"), "{err}");
}

/// Mounts a tmpfs of `size` at `at`; false where this user may not mount (not root).
fn mount_tmpfs(at: &Path, size: &str) -> bool {
    Command::new("mount")
        .args(["-t", "tmpfs", "-o", &format!("size={size}"), "tmpfs"])
        .arg(at)
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

/// A run whose output directory fills (a 128 KiB tmpfs: two checkpoints fit, a third does not)
/// stops with an error naming the file, keeps its last good checkpoint, and once the disk is
/// made larger resumes to records identical to a run that never ran out of space.
#[test]
fn a_full_disk_stops_the_run_which_resumes_once_space_is_freed() {
    let d = tmp("full");
    let scene = d.join("scene.json");
    std::fs::write(&scene, SCENE).unwrap();
    let s = scene.to_str().unwrap();
    let disk = d.join("disk");
    std::fs::create_dir_all(&disk).unwrap();
    if !mount_tmpfs(&disk, "128k") {
        println!("skipped: mounting a tmpfs needs root on this machine");
        return;
    }
    let unmount = || {
        let _ = Command::new("umount").arg(&disk).status();
    };
    let out = disk.join("run");
    let o = exe()
        .args(["run", s, "--threads", "1", "--no-vtk", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr).to_string();
    let kept = std::fs::read_dir(out.join("checkpoints")).map_or(0, |d| {
        d.flatten()
            .filter(|e| e.file_name().to_string_lossy().starts_with("ckpt_"))
            .count()
    });
    let remounted = Command::new("mount")
        .args(["-o", "remount,size=8m"])
        .arg(&disk)
        .status()
        .is_ok_and(|s| s.success());
    let resumed = exe()
        .args(["run", "--resume"])
        .arg(&out)
        .args(["--threads", "1", "--no-vtk"])
        .output()
        .unwrap();
    let records_after = records(&out);
    unmount();
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("No space left on device"), "{err}");
    assert!(
        err.contains(disk.to_str().unwrap()),
        "the file is named: {err}"
    );
    assert!(kept >= 1, "a good checkpoint is kept");
    assert!(remounted);
    let rerr = String::from_utf8_lossy(&resumed.stderr);
    assert!(resumed.status.success(), "{rerr}");
    assert!(
        !rerr.contains("damaged"),
        "the kept checkpoint is whole: {rerr}"
    );
    let whole = d.join("whole");
    let o = run(&["run", s, "--out"], &whole).status().unwrap();
    assert!(o.success());
    let expected = records(&whole);
    assert_eq!(expected.len(), records_after.len());
    for ((na, ra), (nb, rb)) in expected.iter().zip(&records_after) {
        assert_eq!(na, nb);
        assert!(ra == rb, "{na} differs after the full disk");
    }
}
