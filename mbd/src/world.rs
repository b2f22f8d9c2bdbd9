//! The part of rapier's data that changes as a graph runs, kept apart from its workspace.
//!
//! Everything here is `Clone` and serialisable in rapier, so a snapshot is a copy of this struct;
//! the pipeline and CCD solver hold only scratch buffers and stay with the graph.

use rapier3d_f64::prelude::*;
use serde::{Deserialize, Serialize};

#[derive(Clone, Default, Serialize, Deserialize)]
pub(crate) struct World {
    pub bodies: RigidBodySet,
    pub colliders: ColliderSet,
    pub impulse_joints: ImpulseJointSet,
    pub multibody_joints: MultibodyJointSet,
    pub islands: IslandManager,
    pub broad_phase: DefaultBroadPhase,
    pub narrow_phase: NarrowPhase,
    pub soft_bodies: SoftBodySet,
}
