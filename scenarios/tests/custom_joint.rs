//! A body type added from outside: an `mbd::Element` written here (a vertical spring that
//! holds a body free to heave), registered as a custom joint type, named by a scene and run.
//!
//! Reference: the undamped mass–spring oscillator. A body of mass m on a spring of stiffness k,
//! released at rest with the spring unstretched, swings about the static deflection mg/k with
//! period 2π√(m/k). The body hangs in air above still water (more than 2h clear of it at its
//! lowest), so no fluid load enters. Tolerances: period within 1% (records every 2 ms over two
//! periods, crossings interpolated linearly) and the mean deflection within 2% (the
//! half-step body update of the coupling adds a phase error of order (ω dt)², about 1e-4 here).

use mbd::math::DVec3;
use mbd::{Assembly, BeforeStep, BodyId, Element, GraphView, MbdError, Support, Wrench};
use scenarios::joints::{JointSite, JointType};
use scenarios::runner::{run, RunOptions};
use scenarios::validate::SceneError;

/// A linear spring (and dashpot) along z between the body's centre of mass and where it
/// started.
struct HeaveSpring {
    name: String,
    body: BodyId,
    stiffness: f64,
    damping: f64,
    rest_z: f64,
}

impl HeaveSpring {
    fn force(&self, view: &GraphView) -> DVec3 {
        let s = view.state(self.body);
        DVec3::Z * (-self.stiffness * (s.com.z - self.rest_z) - self.damping * s.linvel.z)
    }
}

impl Element for HeaveSpring {
    fn name(&self) -> &str {
        &self.name
    }

    fn install(&mut self, asm: &mut Assembly<'_>) -> Result<(), MbdError> {
        asm.hold(self.body, Support::Free)?;
        let m = asm.mass(self.body)?;
        self.rest_z = (asm.reference_pose(self.body)? * m.com).z;
        let f = mbd::frequency::spring_mass_frequency(self.stiffness, m.mass);
        asm.declare_frequency(f);
        Ok(())
    }

    fn before_step(&self, ctx: &mut BeforeStep<'_>) {
        let force = self.force(ctx);
        ctx.add_wrench(
            self.body,
            Wrench {
                force,
                torque: DVec3::ZERO,
            },
        );
    }

    fn elastic_energy(&self, view: &GraphView<'_>) -> f64 {
        let dz = view.state(self.body).com.z - self.rest_z;
        0.5 * self.stiffness * dz * dz
    }
}

struct HeaveSpringType;

impl JointType for HeaveSpringType {
    fn element(
        &self,
        params: &serde_json::Value,
        site: &JointSite,
    ) -> Result<Box<dyn Element>, SceneError> {
        let get = |key: &str, default: Option<f64>| {
            let v = params.get(key).and_then(|v| v.as_f64()).or(default);
            v.filter(|v| *v >= 0.0 && v.is_finite())
                .ok_or_else(|| SceneError::Range {
                    field: format!("{}.custom.params.{key}", site.field),
                    value: format!("{:?}", params.get(key)),
                    allowed: "a finite number ≥ 0".into(),
                })
        };
        Ok(Box::new(HeaveSpring {
            name: site.name.clone(),
            body: site.body,
            stiffness: get("stiffness", None)?,
            damping: get("damping", Some(0.0))?,
            rest_z: 0.0,
        }))
    }
}

/// The floating-box tank at dp 0.02 m with a 0.1 m box of 500 kg/m³ (5 kg per metre) held in
/// air by the custom joint.
fn scene(stiffness: f64, joint_type: &str) -> scenarios::scene::Scene {
    let mut s = scenarios::builtin::resolve("floating-box-2d").unwrap();
    s.dp = 0.02;
    s.output.gauge_interval = 0.002;
    s.output.vtk_interval = 0.0;
    let b = &mut s.bodies[0];
    b.shape = serde_json::from_str(
        r#"{"box": {"min": [0.45, 0, 0.6], "max": [0.55, 0, 0.7], "layers": 2}}"#,
    )
    .unwrap();
    b.joint = serde_json::from_value(serde_json::json!({
        "custom": {"type": joint_type, "params": {"stiffness": stiffness}}
    }))
    .unwrap();
    s
}

fn tmp(tag: &str) -> std::path::PathBuf {
    std::env::temp_dir().join(format!(
        "spindrift-custom-joint-{}-{tag}",
        std::process::id()
    ))
}

#[test]
fn a_custom_joint_type_runs_from_a_scene_as_its_element_says() {
    let (m, g, a) = (5.0, 9.81, 0.02);
    let k = m * g / a;
    let s = scene(k, "heave_spring");
    scenarios::validate::validate(&s).expect("the scene validates");
    let mut built = scenarios::build::build(&s, None).unwrap();
    built.joints.register("heave_spring", HeaveSpringType);
    let out = tmp("run");
    let opts = RunOptions {
        out: out.clone(),
        until: Some(0.62),
        vtk: false,
    };
    let r = run(built, None, &opts).unwrap();
    assert!(r.instability.is_none(), "{:?}", r.instability);
    let rec = &r.bodies[0].1;
    let z0 = rec[0].com.z;
    let z: Vec<(f64, f64)> = rec.iter().map(|r| (r.time, r.com.z - (z0 - a))).collect();
    let ups: Vec<f64> = z
        .windows(2)
        .filter(|w| w[0].1 < 0.0 && w[1].1 >= 0.0)
        .map(|w| w[0].0 + (w[1].0 - w[0].0) * (-w[0].1) / (w[1].1 - w[0].1))
        .collect();
    assert!(ups.len() >= 2, "upward crossings {ups:?}");
    let period = (ups[ups.len() - 1] - ups[0]) / (ups.len() - 1) as f64;
    let expected = 2.0 * std::f64::consts::PI * (m / k).sqrt();
    let err = period / expected - 1.0;
    println!(
        "period {period:.5} s against {expected:.5} s ({:+.3}%)",
        100.0 * err
    );
    assert!(err.abs() < 0.01, "period {period} against {expected}");
    let lowest = rec.iter().map(|r| r.com.z).fold(f64::INFINITY, f64::min);
    let mean_deflection = 0.5 * (z0 - lowest);
    let err_a = mean_deflection / a - 1.0;
    println!(
        "static deflection {mean_deflection:.5} m against {a} m ({:+.3}%)",
        100.0 * err_a
    );
    assert!(err_a.abs() < 0.02, "deflection {mean_deflection}");
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn an_unregistered_joint_type_is_refused_naming_the_field() {
    let s = scene(100.0, "no_such_joint");
    let built = scenarios::build::build(&s, None).unwrap();
    let opts = RunOptions {
        out: tmp("refused"),
        until: Some(0.01),
        vtk: false,
    };
    let e = run(built, None, &opts).err().expect("refused").to_string();
    assert!(e.contains("bodies[0].joint.custom.type"), "{e}");
    assert!(e.contains("no_such_joint"), "{e}");
}
