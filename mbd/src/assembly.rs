//! The context an element installs itself through.

use crate::body::BodyId;
use crate::data::{BodyEntry, Core};
use crate::element::{ElementId, Support};
use crate::error::MbdError;
use crate::mass::MassProps;
use crate::math::{DVec3, Pose};
use rapier3d_f64::prelude::*;

/// The graph under construction, as one element sees it while installing.
pub struct Assembly<'a> {
    pub(crate) core: &'a mut Core,
    pub(crate) element: ElementId,
    pub(crate) name: String,
}

impl Assembly<'_> {
    fn entry(&self, id: BodyId) -> Result<&BodyEntry, MbdError> {
        self.core
            .bodies
            .get(id.0)
            .ok_or(MbdError::UnknownBody(id.0))
    }

    /// An [`MbdError::InvalidElement`] naming this element.
    pub fn error(&self, what: impl Into<String>) -> MbdError {
        MbdError::InvalidElement {
            name: self.name.clone(),
            what: what.into(),
        }
    }

    pub fn body_name(&self, id: BodyId) -> Result<&str, MbdError> {
        Ok(&self.entry(id)?.name)
    }

    pub fn mass(&self, id: BodyId) -> Result<MassProps, MbdError> {
        Ok(self.entry(id)?.mass)
    }

    /// The body frame's pose in the reference configuration.
    pub fn reference_pose(&self, id: BodyId) -> Result<Pose, MbdError> {
        Ok(self.entry(id)?.reference)
    }

    pub fn gravity(&self) -> DVec3 {
        self.core.config.gravity
    }

    /// Claims how `id` is held and makes rapier hold it so.
    pub fn hold(&mut self, id: BodyId, support: Support) -> Result<(), MbdError> {
        let element = self.element;
        let entry = self.entry(id)?;
        if let Some((_, by)) = entry.support {
            return Err(MbdError::SupportConflict {
                body: entry.name.clone(),
                held_by: self.core.element_names[by.0].clone(),
                element: self.name.clone(),
            });
        }
        let handle = entry.handle;
        self.core.bodies[id.0].support = Some((support, element));
        let body_type = match support {
            Support::Fixed => RigidBodyType::Fixed,
            Support::Kinematic => RigidBodyType::KinematicVelocityBased,
            Support::Jointed | Support::Free => RigidBodyType::Dynamic,
        };
        self.core.world.bodies[handle].set_body_type(body_type, true);
        Ok(())
    }

    /// The rapier handle of a body, to join it with [`Assembly::insert_joint`].
    pub fn handle(&self, id: BodyId) -> Result<RigidBodyHandle, MbdError> {
        Ok(self.entry(id)?.handle)
    }

    /// A fixed body at the world origin to join bodies to (made on first use).
    pub fn ground(&mut self) -> RigidBodyHandle {
        self.core.ground()
    }

    /// Adds a rapier joint between two bodies (`first` is usually [`Assembly::ground`]).
    pub fn insert_joint(
        &mut self,
        first: RigidBodyHandle,
        second: RigidBodyHandle,
        joint: impl Into<GenericJoint>,
    ) -> ImpulseJointHandle {
        self.core
            .world
            .impulse_joints
            .insert(first, second, joint, true)
    }

    /// Starts the body frame at `pose` instead of its reference pose.
    pub fn set_initial_pose(&mut self, id: BodyId, pose: Pose) -> Result<(), MbdError> {
        let handle = self.handle(id)?;
        self.core.world.bodies[handle].set_position(pose, true);
        Ok(())
    }

    /// Starts the body moving so that the body point now at world `point` has velocity
    /// `point_velocity` and the body turns at `angvel`. Rapier holds the velocity of the centre
    /// of mass, which for an off-centre point is v_p + ω × (c − p): setting only ω on a hinged
    /// body whose centre of mass is off the axis would start it in violation of the hinge.
    pub fn set_initial_velocity(
        &mut self,
        id: BodyId,
        point: DVec3,
        point_velocity: DVec3,
        angvel: DVec3,
    ) -> Result<(), MbdError> {
        let handle = self.handle(id)?;
        let rb = &mut self.core.world.bodies[handle];
        let com = rb.center_of_mass();
        rb.set_linvel(point_velocity + angvel.cross(com - point), true);
        rb.set_angvel(angvel, true);
        Ok(())
    }

    /// Records a natural frequency (Hz) this element brings, for the caller's step-size limit.
    pub fn declare_frequency(&mut self, f_hz: f64) {
        self.core.frequencies.push((self.element, f_hz));
    }

    /// Direct access for what this context does not cover.
    pub fn rapier_bodies(&mut self) -> &mut RigidBodySet {
        &mut self.core.world.bodies
    }
}
