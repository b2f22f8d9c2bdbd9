//! Scene joints: how a body is held, and the one place each joint becomes an `mbd` element.
//!
//! A built-in joint is one variant of [`Joint`] with its range checks in [`Joint::validate`]
//! and its element in [`Joint::element`]. A program adds its own without touching this crate:
//! it implements [`JointType`] (usually a few lines around its `mbd::Element`), registers it in
//! the build's [`JointTypes`], and scenes name it as `{"custom": {"type": NAME, "params": {...}}}`.

use crate::bodies::v3;
use crate::validate::{finite3, range, SceneError};
use mbd::math::DVec3;
use mbd::{BodyId, Element, Fixed, Free, Hinge, MassProps, Prescribed, Sinusoid, SpringModel};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::sync::Arc;

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "snake_case")]
pub enum Joint {
    /// Held still; the fluid load on it is still measured (a fixed cylinder).
    #[default]
    Fixed,
    /// Free in all six degrees of freedom (a floating body).
    Free {
        #[serde(default)]
        velocity: [f64; 3],
    },
    /// A revolute joint to the ground through `point` along `axis`, with a torsional spring:
    /// `stiffness` (N·m/rad) or `frequency` (Hz, k = (2πf)² I about the axis, the paper's rule);
    /// `damping` (N·m·s/rad); the body starts turned by `initial_angle` (rad).
    Hinge {
        point: [f64; 3],
        axis: [f64; 3],
        #[serde(default)]
        stiffness: Option<f64>,
        #[serde(default)]
        frequency: Option<f64>,
        #[serde(default)]
        damping: f64,
        #[serde(default)]
        initial_angle: f64,
    },
    /// Moves as prescribed: a sinusoidal translation (a piston wavemaker) with a start-up ramp.
    Prescribed {
        direction: [f64; 3],
        /// Stroke amplitude (m): the paddle moves ± this.
        amplitude: f64,
        period: f64,
        #[serde(default)]
        phase: f64,
        /// Seconds over which the amplitude grows from zero.
        #[serde(default)]
        ramp: f64,
    },
    /// A joint type the program registered ([`JointTypes::register`]), by its name, with
    /// parameters the type reads itself.
    Custom {
        r#type: String,
        #[serde(default)]
        params: serde_json::Value,
    },
}

/// What a joint's element is made for.
pub struct JointSite<'a> {
    /// The element's name (`<body>.joint`).
    pub name: String,
    pub body: BodyId,
    /// The body's mass properties (a spring tuned to a frequency needs its inertia).
    pub mass: &'a MassProps,
    /// Where the joint sits in the scene, for errors (`bodies[0].joint`).
    pub field: String,
}

/// A joint type a program adds: its parameters (the scene's `params`) to an element.
pub trait JointType: Send + Sync {
    /// The element for `site`, or an error naming the parameter, its value and what is allowed.
    fn element(
        &self,
        params: &serde_json::Value,
        site: &JointSite,
    ) -> Result<Box<dyn Element>, SceneError>;
}

/// The custom joint types a build knows, by name.
#[derive(Clone, Default)]
pub struct JointTypes(BTreeMap<String, Arc<dyn JointType>>);

impl JointTypes {
    pub fn register(&mut self, name: impl Into<String>, t: impl JointType + 'static) {
        self.0.insert(name.into(), Arc::new(t));
    }

    fn get(&self, name: &str, field: &str) -> Result<&dyn JointType, SceneError> {
        self.0.get(name).map(|t| t.as_ref()).ok_or_else(|| {
            let known: Vec<&str> = self.0.keys().map(|k| k.as_str()).collect();
            SceneError::Range {
                field: format!("{field}.custom.type"),
                value: name.to_string(),
                allowed: if known.is_empty() {
                    "a joint type the program registered (this one registers none)".into()
                } else {
                    format!("a registered joint type: {}", known.join(", "))
                },
            }
        })
    }
}

impl std::fmt::Debug for JointTypes {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list().entries(self.0.keys()).finish()
    }
}

fn unit_axis(field: &str, v: [f64; 3]) -> Result<(), SceneError> {
    finite3(field, v)?;
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    range(
        field,
        n,
        n > 1e-9,
        "a non-zero direction vector (it is normalised)",
    )
}

impl Joint {
    pub fn validate(&self, at: &str) -> Result<(), SceneError> {
        match self {
            Joint::Fixed => Ok(()),
            Joint::Free { velocity } => finite3(&format!("{at}.joint.free.velocity"), *velocity),
            Joint::Hinge {
                point,
                axis,
                stiffness,
                frequency,
                damping,
                initial_angle,
            } => {
                let f = format!("{at}.joint.hinge");
                finite3(&format!("{f}.point"), *point)?;
                unit_axis(&format!("{f}.axis"), *axis)?;
                match (stiffness, frequency) {
                    (Some(_), Some(_)) => {
                        return Err(SceneError::Range {
                            field: format!("{f}.frequency"),
                            value: "given with stiffness".into(),
                            allowed: "either stiffness (N·m/rad) or frequency (Hz), not both"
                                .into(),
                        })
                    }
                    (Some(k), None) => range(
                        format!("{f}.stiffness"),
                        *k,
                        *k >= 0.0 && k.is_finite(),
                        "≥ 0 N·m/rad",
                    )?,
                    (None, Some(hz)) => range(
                        format!("{f}.frequency"),
                        *hz,
                        *hz > 0.0 && *hz <= 1000.0,
                        "0 < frequency ≤ 1000 Hz",
                    )?,
                    (None, None) => {}
                }
                range(
                    format!("{f}.damping"),
                    *damping,
                    *damping >= 0.0,
                    "≥ 0 N·m·s/rad",
                )?;
                range(
                    format!("{f}.initial_angle"),
                    *initial_angle,
                    initial_angle.abs() < 1.5,
                    "|initial_angle| < 1.5 rad",
                )
            }
            Joint::Prescribed {
                direction,
                amplitude,
                period,
                phase,
                ramp,
            } => {
                let f = format!("{at}.joint.prescribed");
                unit_axis(&format!("{f}.direction"), *direction)?;
                range(
                    format!("{f}.amplitude"),
                    *amplitude,
                    amplitude.is_finite() && *amplitude >= 0.0,
                    "≥ 0 m",
                )?;
                range(
                    format!("{f}.period"),
                    *period,
                    *period > 0.0 && period.is_finite(),
                    "> 0 s",
                )?;
                range(
                    format!("{f}.phase"),
                    *phase,
                    phase.is_finite(),
                    "a finite angle (rad)",
                )?;
                range(format!("{f}.ramp"), *ramp, *ramp >= 0.0, "≥ 0 s")
            }
            Joint::Custom { r#type, .. } if r#type.is_empty() => Err(SceneError::Range {
                field: format!("{at}.joint.custom.type"),
                value: "\"\"".into(),
                allowed: "the name of a registered joint type".into(),
            }),
            // Its parameters are the type's to check, when the body graph is built.
            Joint::Custom { .. } => Ok(()),
        }
    }

    /// The element that holds the body as this joint says.
    pub fn element(
        &self,
        site: &JointSite,
        custom: &JointTypes,
    ) -> Result<Box<dyn Element>, SceneError> {
        let (name, id) = (site.name.clone(), site.body);
        Ok(match self {
            Joint::Fixed => Box::new(Fixed::new(name, id)),
            Joint::Free { velocity } => {
                Box::new(Free::new(name, id).with_velocity(v3(*velocity), DVec3::ZERO))
            }
            Joint::Hinge {
                point,
                axis,
                stiffness,
                frequency,
                damping,
                initial_angle,
            } => {
                let axis = v3(*axis).normalize();
                let k = match (stiffness, frequency) {
                    (Some(k), _) => *k,
                    (None, Some(f)) => mbd::frequency::stiffness_for_frequency(
                        *f,
                        site.mass.inertia_about(v3(*point), axis),
                    ),
                    (None, None) => 0.0,
                };
                // The explicit spring keeps an undamped hinge's energy (the motor spring of
                // rapier damps it numerically); the coupling's dt limit keeps it stable.
                Box::new(
                    Hinge::new(name, id, v3(*point), axis)
                        .spring(k, *damping)
                        .model(SpringModel::Explicit)
                        .initial(*initial_angle, 0.0),
                )
            }
            Joint::Prescribed {
                direction,
                amplitude,
                period,
                phase,
                ramp,
            } => {
                let motion =
                    Sinusoid::translation(v3(*direction), *amplitude, 1.0 / period, *phase)
                        .with_ramp(*ramp);
                Box::new(Prescribed::new(name, id, motion))
            }
            Joint::Custom { r#type, params } => {
                custom.get(r#type, &site.field)?.element(params, site)?
            }
        })
    }
}
