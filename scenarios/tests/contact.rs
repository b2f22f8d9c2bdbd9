//! Bodies that touch walls and each other, in water, from scene files.
//!
//! References: statics and Coulomb's law. A box denser than water sinks and must come to rest
//! on the bed with its bottom face on the bed's surface (the particles of both one dp apart):
//! its centre at the bed plus half its height, within dp/4 (a quarter of the particle
//! spacing: rapier lets contacts overlap by about a millimetre, dp is 20 mm here). Without
//! `contact` the same box sinks through the bed, since the fluid's particles are all that hold
//! a body and none get under it. Two boxes dropped one above the other come to rest stacked,
//! neither passing into the other by more than dp/4. A floating box pushed at 1 m/s toward the
//! tank's wall from 3 cm away stops at it: its face never passes the wall's by more than dp/4
//! (without contact it goes through; from 10 cm away the water alone stops it short).

use scenarios::runner::{run, RunOptions, RunResult};
use scenarios::scene::Scene;

const DP: f64 = 0.02;

fn tank_with(bodies: serde_json::Value) -> Scene {
    let text = serde_json::json!({
        "format": 1, "name": "contact", "dim": 2, "dp": DP, "end_time": 1.0,
        "physics": { "eos": "tait", "coefsound": 20, "coefh": 1.5, "cfl": 0.2, "alpha": 0.1,
                     "diffusion": "fourtakas", "delta": 0.1, "walls": "mdbc" },
        "fluid": [{ "box": { "min": [0, 0, 0], "max": [0.6, 0, 0.3] } }],
        "walls": [{ "tank": { "min": [0, 0, 0], "max": [0.6, 0, 0.5], "layers": 4 } }],
        "bodies": bodies,
        "output": { "gauge_interval": 0.01 }
    });
    scenarios::validate::parse(&text.to_string()).expect("a valid scene")
}

fn dense_box(name: &str, x: f64, z: f64, contact: bool) -> serde_json::Value {
    let mut b = serde_json::json!({
        "name": name,
        "shape": { "box": { "min": [x - 0.05, 0, z - 0.05], "max": [x + 0.05, 0, z + 0.05] } },
        "mass": { "density": 2500 },
        "joint": { "free": {} }
    });
    if contact {
        b["contact"] = serde_json::json!({ "friction": 0.3 });
    }
    b
}

fn run_scene(s: &Scene, until: f64, tag: &str) -> RunResult {
    let out = std::env::temp_dir().join(format!("spindrift-contact-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let built = scenarios::build::build(s, None).expect("builds");
    let opts = RunOptions {
        out: out.clone(),
        until: Some(until),
        vtk: false,
    };
    let r = run(built, None, &opts).expect("runs");
    let _ = std::fs::remove_dir_all(&out);
    r
}

fn final_z(r: &RunResult, name: &str) -> f64 {
    let rec = &r.bodies.iter().find(|b| b.0 == name).expect("body").1;
    rec.last().expect("records").com.z
}

#[test]
fn a_dense_box_rests_on_the_bed_and_without_contact_sinks_through() {
    let s = tank_with(serde_json::json!([dense_box("box", 0.3, 0.12, true)]));
    let r = run_scene(&s, 0.8, "rest");
    assert!(r.instability.is_none(), "{:?}", r.instability);
    let z = final_z(&r, "box");
    println!("with contact: centre at z = {z:.5} m (the bed + 0.05 m)");
    assert!(
        (z - 0.05).abs() < DP / 4.0,
        "centre at z = {z}, the bed + 0.05 m"
    );

    let s = tank_with(serde_json::json!([dense_box("box", 0.3, 0.12, false)]));
    let r = run_scene(&s, 0.8, "sink");
    let z = final_z(&r, "box");
    println!("without contact: centre at z = {z:.5} m");
    assert!(z < 0.05 - DP, "without contact the box stays up at z = {z}");
}

#[test]
fn two_boxes_come_to_rest_stacked() {
    let s = tank_with(serde_json::json!([
        dense_box("lower", 0.3, 0.08, true),
        dense_box("upper", 0.3, 0.22, true),
    ]));
    let r = run_scene(&s, 1.0, "stack");
    assert!(r.instability.is_none(), "{:?}", r.instability);
    let (lo, up) = (final_z(&r, "lower"), final_z(&r, "upper"));
    println!("stacked: centres at z = {lo:.5} and {up:.5} m (0.05 and 0.15)");
    assert!((lo - 0.05).abs() < DP / 4.0, "lower centre at z = {lo}");
    assert!(
        (up - 0.15).abs() < DP / 4.0,
        "upper centre at z = {up}, on the lower"
    );
}

#[test]
fn a_bad_friction_is_refused_naming_the_field() {
    let mut b = dense_box("box", 0.3, 0.12, true);
    b["contact"]["friction"] = serde_json::json!(-1.0);
    let text = serde_json::json!({
        "format": 1, "name": "bad", "dim": 2, "dp": DP, "end_time": 1.0,
        "fluid": [{ "box": { "min": [0, 0, 0], "max": [0.6, 0, 0.3] } }],
        "walls": [{ "tank": { "min": [0, 0, 0], "max": [0.6, 0, 0.5] } }],
        "bodies": [b]
    });
    let e = scenarios::validate::parse(&text.to_string())
        .expect_err("refused")
        .to_string();
    assert!(
        e.contains("bodies[0].contact.friction") && e.contains("-1"),
        "{e}"
    );
}

/// The largest x the right face of a 0.1 m box reached (centre + 0.05 m).
fn furthest_face(r: &RunResult, name: &str) -> f64 {
    let rec = &r.bodies.iter().find(|b| b.0 == name).expect("body").1;
    rec.iter().map(|x| x.com.x + 0.05).fold(f64::MIN, f64::max)
}

#[test]
fn a_floating_box_pushed_to_the_wall_stops_there() {
    let floating = |contact: bool| {
        let mut b = serde_json::json!({
            "name": "box",
            "shape": { "box": { "min": [0.47, 0, 0.26], "max": [0.57, 0, 0.36] } },
            "mass": { "density": 400 },
            "joint": { "free": { "velocity": [1.0, 0, 0] } }
        });
        if contact {
            b["contact"] = serde_json::json!({ "friction": 0.0 });
        }
        tank_with(serde_json::json!([b]))
    };
    let r = run_scene(&floating(true), 0.6, "push");
    assert!(r.instability.is_none(), "{:?}", r.instability);
    // A 2-D body stays in the plane exactly: rapier's round-off must not start an out-of-plane
    // drift, which the fluid (all of it in the plane) would amplify step by step.
    let rec = &r.bodies.iter().find(|b| b.0 == "box").expect("body").1;
    let off = rec.iter().map(|x| x.com.y.abs()).fold(0.0, f64::max);
    assert_eq!(off, 0.0, "the 2-D box left the plane by {off} m");
    let face = furthest_face(&r, "box");
    println!("with contact: the face reached x = {face:.5} m (the wall at 0.6 m)");
    assert!(
        face < 0.6 + DP / 4.0,
        "the face reached x = {face}, past the wall at 0.6"
    );
    let r = run_scene(&floating(false), 0.6, "push-through");
    let face = furthest_face(&r, "box");
    println!("without contact: the face reached x = {face:.5} m");
    assert!(
        face > 0.6 + DP / 4.0,
        "without contact the box stopped at x = {face}"
    );
}
