//! A body with all six degrees of freedom.

use crate::body::BodyId;
use crate::error::MbdError;
use crate::math::DVec3;
use crate::{Assembly, Element, Support};

/// Leaves a body free (a floating body), optionally moving at the start. A body that no element
/// holds is free and at rest too; this element says so explicitly, and claims the body so that
/// nothing else can also hold it.
pub struct Free {
    name: String,
    body: BodyId,
    velocity: DVec3,
    angvel: DVec3,
}

impl Free {
    pub fn new(name: impl Into<String>, body: BodyId) -> Self {
        Free {
            name: name.into(),
            body,
            velocity: DVec3::ZERO,
            angvel: DVec3::ZERO,
        }
    }

    /// Initial velocity of the body frame's origin, and angular velocity (world frame).
    pub fn with_velocity(mut self, velocity: DVec3, angvel: DVec3) -> Self {
        self.velocity = velocity;
        self.angvel = angvel;
        self
    }
}

impl Element for Free {
    fn name(&self) -> &str {
        &self.name
    }

    fn install(&mut self, asm: &mut Assembly<'_>) -> Result<(), MbdError> {
        super::check_finite_vec(&self.name, "velocity", self.velocity)?;
        super::check_finite_vec(&self.name, "angular velocity", self.angvel)?;
        asm.hold(self.body, Support::Free)?;
        let origin = asm.reference_pose(self.body)?.translation;
        asm.set_initial_velocity(self.body, origin, self.velocity, self.angvel)
    }
}
