//! A body hinged to the ground with a torsional spring and damper.

use crate::body::BodyId;
use crate::error::MbdError;
use crate::math::{rotation_about, DQuat, DVec3, Pose};
use crate::state::{BodyState, JointState};
use crate::wrench::Wrench;
use crate::{Assembly, BeforeStep, Element, GraphView, Support};
use rapier3d_f64::prelude::*;

/// How the torsional spring and damper are applied.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SpringModel {
    /// Rapier's joint motor, `MotorModel::ForceBased` with `motor_position(0, k, c)`: a true
    /// spring in N·m/rad, solved implicitly in every substep. Unconditionally stable, but implicit
    /// Euler damps it numerically, as a damping ratio ζ ≈ ω·h/2 (h the substep): at 6.466 Hz with
    /// dt = 1e-4 s and 4 substeps, ζ = 5e-4 and the amplitude falls 27% in 100 periods. Rapier's
    /// default `AccelerationBased` model rescales k by an effective inertia: the paper's hinge ran
    /// at 11.1 Hz instead of 6.466 with its centre of mass off the axis, and at 24.9 Hz with it on
    /// the axis. It is never used.
    #[default]
    Motor,
    /// A torque −(kθ + cθ̇) about the axis from the state at the start of each substep, held over
    /// it: symplectic Euler, which keeps the energy of an undamped spring (no numerical damping)
    /// but is stable only for ω·h < 2 (h the substep).
    Explicit,
}

/// A revolute joint between the ground and a body: rotation about one world axis through a world
/// point, with a torsional spring `k` (N·m/rad) and damper `c` (N·m·s/rad) about the reference
/// configuration (angle zero where the body sits at its reference pose).
pub struct Hinge {
    name: String,
    body: BodyId,
    point: DVec3,
    axis: DVec3,
    stiffness: f64,
    damping: f64,
    model: SpringModel,
    initial_angle: f64,
    initial_rate: f64,
    frames: Option<Frames>,
}

/// What install learns and every later call needs.
struct Frames {
    /// Joint frame on the ground, world coordinates: x along the axis.
    world: Pose,
    /// The same frame in body coordinates at the reference pose.
    local: Pose,
}

impl Hinge {
    /// A hinge about `axis` through `point` (world, at the reference configuration), no spring.
    pub fn new(name: impl Into<String>, body: BodyId, point: DVec3, axis: DVec3) -> Self {
        Hinge {
            name: name.into(),
            body,
            point,
            axis,
            stiffness: 0.0,
            damping: 0.0,
            model: SpringModel::Motor,
            initial_angle: 0.0,
            initial_rate: 0.0,
            frames: None,
        }
    }

    /// Torsional stiffness k (N·m/rad) and damping c (N·m·s/rad).
    pub fn spring(mut self, stiffness: f64, damping: f64) -> Self {
        self.stiffness = stiffness;
        self.damping = damping;
        self
    }

    pub fn model(mut self, model: SpringModel) -> Self {
        self.model = model;
        self
    }

    /// Starts the body turned by `angle` (rad, right-handed about the axis) and turning at `rate`
    /// (rad/s), its centre of mass moving consistently with the hinge.
    pub fn initial(mut self, angle: f64, rate: f64) -> Self {
        self.initial_angle = angle;
        self.initial_rate = rate;
        self
    }

    fn axis_world(f: &Frames) -> DVec3 {
        f.world.rotation * DVec3::X
    }

    /// Angle (rad, in (−π, π]) and rate of the body about the axis.
    fn angle_and_rate(f: &Frames, s: &BodyState) -> (f64, f64) {
        let rel: DQuat = f.world.rotation.inverse() * (s.rotation * f.local.rotation);
        let rel = if rel.w < 0.0 { -rel } else { rel };
        let angle = 2.0 * rel.x.atan2(rel.w);
        (angle, s.angvel.dot(Self::axis_world(f)))
    }

    fn spring_torque(&self, angle: f64, rate: f64) -> f64 {
        -(self.stiffness * angle + self.damping * rate)
    }
}

impl Element for Hinge {
    fn name(&self) -> &str {
        &self.name
    }

    fn install(&mut self, asm: &mut Assembly<'_>) -> Result<(), MbdError> {
        let name = self.name.clone();
        super::check_finite_vec(&name, "hinge point", self.point)?;
        let axis = super::unit(&name, "hinge axis", self.axis)?;
        super::check_non_negative(&name, "stiffness", self.stiffness)?;
        super::check_non_negative(&name, "damping", self.damping)?;
        if !(self.initial_angle.is_finite() && self.initial_rate.is_finite()) {
            return Err(asm.error("initial angle and rate must be finite"));
        }
        let reference = asm.reference_pose(self.body)?;
        let mass = asm.mass(self.body)?;
        asm.hold(self.body, Support::Jointed)?;

        let world = Pose::from_parts(self.point, DQuat::from_rotation_arc(DVec3::X, axis));
        let local = reference.inverse() * world;
        let mut joint = GenericJointBuilder::new(JointAxesMask::LOCKED_REVOLUTE_AXES)
            .local_frame1(world)
            .local_frame2(local);
        if self.model == SpringModel::Motor && (self.stiffness > 0.0 || self.damping > 0.0) {
            joint = joint
                .motor_model(JointAxis::AngX, MotorModel::ForceBased)
                .motor_position(JointAxis::AngX, 0.0, self.stiffness, self.damping);
        }
        let ground = asm.ground();
        let body = asm.handle(self.body)?;
        asm.insert_joint(ground, body, joint.build());

        if self.initial_angle != 0.0 {
            let start = rotation_about(self.point, axis, self.initial_angle) * reference;
            asm.set_initial_pose(self.body, start)?;
        }
        if self.initial_rate != 0.0 {
            asm.set_initial_velocity(self.body, self.point, DVec3::ZERO, axis * self.initial_rate)?;
        }

        // Small-angle frequency at the reference configuration: gravity adds m g·r⊥ to k
        // (the pendulum term; r⊥ the centre of mass's offset from the axis).
        let point_local = reference.inverse() * self.point;
        let axis_local = reference.rotation.inverse() * axis;
        let inertia = mass.inertia_about(point_local, axis_local);
        let r = reference * mass.com - self.point;
        let r_perp = r - axis * r.dot(axis);
        let k_eff = self.stiffness + mass.mass * asm.gravity().dot(r_perp);
        if k_eff > 0.0 {
            asm.declare_frequency((k_eff / inertia).sqrt() / (2.0 * std::f64::consts::PI));
        }

        self.frames = Some(Frames { world, local });
        Ok(())
    }

    fn before_step(&self, ctx: &mut BeforeStep<'_>) {
        let Some(f) = &self.frames else { return };
        if self.model == SpringModel::Explicit {
            let (angle, rate) = Self::angle_and_rate(f, &ctx.state(self.body));
            let torque = Self::axis_world(f) * self.spring_torque(angle, rate);
            ctx.add_wrench(self.body, Wrench::new(DVec3::ZERO, torque));
        }
    }

    /// The reaction over the last substep, by momentum balance
    /// ([`GraphView::constraint_wrench`]), torque about the pivot. It includes the spring's
    /// torque: rapier's motor is part of the joint, and the explicit spring's torque (an applied
    /// load to rapier) is added back from the state it was computed from.
    fn joint_state(&self, view: &GraphView<'_>) -> Option<JointState> {
        let f = self.frames.as_ref()?;
        let s = view.state(self.body);
        let (angle, angle_rate) = Self::angle_and_rate(f, &s);
        let axis = Self::axis_world(f);
        let anchor = s.to_world(f.local.translation);
        let c = view.constraint_wrench(self.body);
        let mut reaction_torque = c.torque_about(anchor, s.com);
        if self.model == SpringModel::Explicit {
            let start = view.substep_start(self.body);
            let start = BodyState {
                rotation: start.rotation,
                angvel: start.angvel,
                ..s
            };
            let (a0, r0) = Self::angle_and_rate(f, &start);
            reaction_torque += axis * self.spring_torque(a0, r0);
        }
        Some(JointState {
            anchor,
            axis,
            angle,
            angle_rate,
            reaction_force: c.force,
            reaction_torque,
        })
    }

    fn elastic_energy(&self, view: &GraphView<'_>) -> f64 {
        let Some(f) = &self.frames else { return 0.0 };
        let (angle, _) = Self::angle_and_rate(f, &view.state(self.body));
        0.5 * self.stiffness * angle * angle
    }
}
