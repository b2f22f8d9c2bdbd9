//! A body that moves as a given function of time (a wavemaker paddle, a forced oscillation).

use crate::body::BodyId;
use crate::error::MbdError;
use crate::math::{rotation_about, rotation_vector, DVec3, Pose};
use crate::state::JointState;
use crate::{AfterStep, Assembly, BeforeStep, Element, GraphView, Support};
use std::f64::consts::TAU;

/// Spatial velocity of a rigid motion: the world point x moves at linear + angular × (x − centre).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Twist {
    pub linear: DVec3,
    pub angular: DVec3,
    pub centre: DVec3,
}

impl Twist {
    pub fn velocity_at(&self, x: DVec3) -> DVec3 {
        self.linear + self.angular.cross(x - self.centre)
    }
}

/// A prescribed rigid motion: the body frame is at `displacement(t) * reference` at time t.
pub trait Motion: Send + Sync {
    /// World-frame rigid displacement from the reference configuration at time `t`.
    fn displacement(&self, t: f64) -> Pose;
    /// Its time derivative, as a twist.
    fn twist(&self, t: f64) -> Twist;
}

/// s(t) = A sin(2π f t + φ): a translation along a direction (a piston), or a rotation about an
/// axis through a point (a flap).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sinusoid {
    mode: Mode,
    amplitude: f64,
    frequency: f64,
    phase: f64,
    /// Length of the start-up ramp (s); zero: none.
    ramp: f64,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Mode {
    Translation { direction: DVec3 },
    Rotation { point: DVec3, axis: DVec3 },
}

impl Sinusoid {
    /// Translation by s(t) (m) along the unit vector `direction`.
    pub fn translation(direction: DVec3, amplitude: f64, frequency: f64, phase: f64) -> Self {
        Sinusoid {
            mode: Mode::Translation {
                direction: direction.normalize(),
            },
            amplitude,
            frequency,
            phase,
            ramp: 0.0,
        }
    }

    /// Rotation by s(t) (rad) about the line through `point` along `axis`.
    pub fn rotation(point: DVec3, axis: DVec3, amplitude: f64, frequency: f64, phase: f64) -> Self {
        Sinusoid {
            mode: Mode::Rotation {
                point,
                axis: axis.normalize(),
            },
            amplitude,
            frequency,
            phase,
            ramp: 0.0,
        }
    }

    /// Grows the amplitude from zero over `ramp` seconds as ½(1 − cos(π t/ramp)), so that a
    /// wavemaker starts from rest without the velocity jump (and the transient) of a bare sine.
    pub fn with_ramp(mut self, ramp: f64) -> Self {
        self.ramp = ramp.max(0.0);
        self
    }

    /// The ramp factor and its rate at t.
    fn envelope(&self, t: f64) -> (f64, f64) {
        if self.ramp <= 0.0 || t >= self.ramp {
            return (1.0, 0.0);
        }
        let t = t.max(0.0);
        let a = std::f64::consts::PI * t / self.ramp;
        (
            0.5 * (1.0 - a.cos()),
            0.5 * std::f64::consts::PI / self.ramp * a.sin(),
        )
    }

    fn value(&self, t: f64) -> f64 {
        let (r, _) = self.envelope(t);
        r * self.amplitude * (TAU * self.frequency * t + self.phase).sin()
    }

    fn rate(&self, t: f64) -> f64 {
        let (r, dr) = self.envelope(t);
        let arg = TAU * self.frequency * t + self.phase;
        self.amplitude * (dr * arg.sin() + r * TAU * self.frequency * arg.cos())
    }
}

impl Motion for Sinusoid {
    fn displacement(&self, t: f64) -> Pose {
        match self.mode {
            Mode::Translation { direction } => Pose::from_translation(direction * self.value(t)),
            Mode::Rotation { point, axis } => rotation_about(point, axis, self.value(t)),
        }
    }

    fn twist(&self, t: f64) -> Twist {
        match self.mode {
            Mode::Translation { direction } => Twist {
                linear: direction * self.rate(t),
                angular: DVec3::ZERO,
                centre: DVec3::ZERO,
            },
            Mode::Rotation { point, axis } => Twist {
                linear: DVec3::ZERO,
                angular: axis * self.rate(t),
                centre: point,
            },
        }
    }
}

/// Moves a body as `motion` prescribes (a rapier kinematic, velocity-based body).
///
/// Each substep the body is given the constant velocity that carries it from where it is to exactly
/// where the motion puts it at the end of the step (the secant), so position errors never
/// accumulate; after the step it reports the motion's own velocity at the new time, which is what
/// boundary particles should carry. Loads do not move it; its joint state is the wrench the drive
/// exerts to hold the motion against them and gravity (a wavemaker's actuator force).
pub struct Prescribed {
    name: String,
    body: BodyId,
    motion: Box<dyn Motion>,
    reference: Pose,
    local_com: DVec3,
}

impl Prescribed {
    pub fn new(name: impl Into<String>, body: BodyId, motion: impl Motion + 'static) -> Self {
        Prescribed {
            name: name.into(),
            body,
            motion: Box::new(motion),
            reference: Pose::IDENTITY,
            local_com: DVec3::ZERO,
        }
    }

    fn pose_at(&self, t: f64) -> Pose {
        self.motion.displacement(t) * self.reference
    }

    fn com_velocity(&self, t: f64) -> (DVec3, DVec3) {
        let twist = self.motion.twist(t);
        let com = self.pose_at(t) * self.local_com;
        (twist.velocity_at(com), twist.angular)
    }
}

impl Element for Prescribed {
    fn name(&self) -> &str {
        &self.name
    }

    fn install(&mut self, asm: &mut Assembly<'_>) -> Result<(), MbdError> {
        self.reference = asm.reference_pose(self.body)?;
        self.local_com = asm.mass(self.body)?.com;
        let start = self.pose_at(0.0);
        let twist = self.motion.twist(0.0);
        if !(start.is_finite() && twist.linear.is_finite() && twist.angular.is_finite()) {
            return Err(asm.error("motion is not finite at t = 0"));
        }
        asm.hold(self.body, Support::Kinematic)?;
        asm.set_initial_pose(self.body, start)?;
        let (v, w) = self.com_velocity(0.0);
        let com = start * self.local_com;
        asm.set_initial_velocity(self.body, com, v, w)
    }

    fn before_step(&self, ctx: &mut BeforeStep<'_>) {
        let dt = ctx.dt();
        let now = *ctx.rigid_body(self.body).position();
        let target = self.pose_at(ctx.time() + dt);
        // Rapier turns a kinematic body about its centre of mass by ω·dt and moves that centre by
        // v·dt, so the secant is taken for the centre of mass.
        let angvel = rotation_vector(target.rotation * now.rotation.inverse()) / dt;
        let linvel = (target * self.local_com - now * self.local_com) / dt;
        ctx.set_kinematic_velocity(self.body, linvel, angvel);
    }

    fn after_step(&self, ctx: &mut AfterStep<'_>) {
        let (v, w) = self.com_velocity(ctx.time());
        ctx.set_kinematic_velocity(self.body, v, w);
    }

    fn joint_state(&self, view: &GraphView<'_>) -> Option<JointState> {
        let s = view.state(self.body);
        let c = view.constraint_wrench(self.body);
        Some(JointState {
            anchor: s.position,
            reaction_force: c.force,
            reaction_torque: c.torque_about(s.position, s.com),
            ..JointState::default()
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ramped_rate_is_the_derivative_and_starts_from_rest() {
        let s = Sinusoid::translation(DVec3::X, 0.05, 0.8, 0.3).with_ramp(2.5);
        assert_eq!(s.value(0.0), 0.0);
        assert!(s.rate(0.0).abs() < 1e-12);
        for t in [0.1, 1.3, 2.49, 2.51, 4.0] {
            let d = 1e-6;
            let fd = (s.value(t + d) - s.value(t - d)) / (2.0 * d);
            assert!((fd - s.rate(t)).abs() < 1e-7, "t = {t}");
        }
        let bare = Sinusoid::translation(DVec3::X, 0.05, 0.8, 0.3);
        assert!((s.value(3.0) - bare.value(3.0)).abs() < 1e-15);
    }
}
