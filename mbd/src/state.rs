//! What a caller reads back after a step.

use crate::math::{DQuat, DVec3, Pose};

/// Pose and velocity of a body, world frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyState {
    /// Where the body frame's origin is (the reference point of the body).
    pub position: DVec3,
    /// Rotation from the body frame to the world.
    pub rotation: DQuat,
    /// The centre of mass.
    pub com: DVec3,
    /// Velocity of the centre of mass.
    pub linvel: DVec3,
    pub angvel: DVec3,
}

impl BodyState {
    pub fn pose(&self) -> Pose {
        Pose::from_parts(self.position, self.rotation)
    }

    /// A body-frame point in the world.
    pub fn to_world(&self, local: DVec3) -> DVec3 {
        self.position + self.rotation * local
    }

    /// Velocity of the body point now at world `point`: v = V + Ω × (x − c).
    pub fn velocity_at(&self, point: DVec3) -> DVec3 {
        self.linvel + self.angvel.cross(point - self.com)
    }
}

/// What a joint (or any element that holds a body) does to its body, world frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct JointState {
    /// The point on the body where the joint acts (a hinge's pivot, a line's fairlead).
    pub anchor: DVec3,
    /// The joint's free axis, for a hinge; zero otherwise.
    pub axis: DVec3,
    /// Rotation about `axis` from the reference configuration (rad); zero without a free axis.
    pub angle: f64,
    /// Rate of `angle` (rad/s).
    pub angle_rate: f64,
    /// Force the joint exerts on the body (N): the support reaction a load cell would read,
    /// with the sign of a load on the body.
    pub reaction_force: DVec3,
    /// Torque the joint exerts on the body about `anchor` (N·m), a hinge's spring included.
    pub reaction_torque: DVec3,
}
