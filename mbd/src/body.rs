//! A body's definition and its identifier in a graph.

use crate::mass::MassProps;
use crate::math::Pose;

/// Index of a body in its [`BodyGraph`](crate::BodyGraph), in the order bodies were added.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct BodyId(pub(crate) usize);

impl BodyId {
    pub fn index(self) -> usize {
        self.0
    }
}

/// A rigid body before it joins a graph.
///
/// The body frame is the frame its mass properties and any attached geometry (for example the
/// boundary particles of `coupling`) are written in. `pose` places that frame in the world at the
/// reference configuration: the configuration in which joints read zero (a hinge's angle, a
/// spring's rest). Elements may start the body elsewhere (a hinge's initial deflection).
#[derive(Debug, Clone, PartialEq)]
pub struct BodySpec {
    pub name: String,
    pub mass: MassProps,
    pub pose: Pose,
}

impl BodySpec {
    /// A body whose frame coincides with the world frame at the reference configuration, so that
    /// world coordinates at t = 0 are body coordinates.
    pub fn new(name: impl Into<String>, mass: MassProps) -> Self {
        BodySpec {
            name: name.into(),
            mass,
            pose: Pose::IDENTITY,
        }
    }

    /// Places the body frame at `pose` in the reference configuration.
    pub fn with_pose(mut self, pose: Pose) -> Self {
        self.pose = pose;
        self
    }
}
