//! The contexts of an element's per-substep hooks.

use crate::body::BodyId;
use crate::math::DVec3;
use crate::view::GraphView;
use crate::wrench::Wrench;

/// The context of [`Element::before_step`](crate::Element::before_step), called at the start of
/// every substep: reads the state there (it dereferences to a [`GraphView`]), and adds loads and
/// kinematic velocities for the substep.
pub struct BeforeStep<'a> {
    pub(crate) view: GraphView<'a>,
    pub(crate) dt: f64,
    pub(crate) loads: &'a mut [Wrench],
    pub(crate) kinematic: &'a mut [Option<(DVec3, DVec3)>],
}

impl<'a> std::ops::Deref for BeforeStep<'a> {
    type Target = GraphView<'a>;
    fn deref(&self) -> &GraphView<'a> {
        &self.view
    }
}

impl BeforeStep<'_> {
    /// Length of the coming substep (s).
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// Adds a wrench (torque about the centre of mass) over the coming substep.
    pub fn add_wrench(&mut self, id: BodyId, w: Wrench) {
        self.loads[id.0] += w;
    }

    /// Adds a force through a world point over the coming substep.
    pub fn add_force_at(&mut self, id: BodyId, force: DVec3, point: DVec3) {
        let com = self.view.rigid_body(id).center_of_mass();
        self.add_wrench(id, Wrench::force_at(force, point, com));
    }

    /// Velocity of a kinematic body's centre of mass and its angular velocity over the coming
    /// substep; ignored for other bodies.
    pub fn set_kinematic_velocity(&mut self, id: BodyId, com_velocity: DVec3, angvel: DVec3) {
        self.kinematic[id.0] = Some((com_velocity, angvel));
    }
}

/// The context of [`Element::after_step`](crate::Element::after_step).
pub struct AfterStep<'a> {
    pub(crate) view: GraphView<'a>,
    pub(crate) kinematic: &'a mut [Option<(DVec3, DVec3)>],
}

impl<'a> std::ops::Deref for AfterStep<'a> {
    type Target = GraphView<'a>;
    fn deref(&self) -> &GraphView<'a> {
        &self.view
    }
}

impl AfterStep<'_> {
    /// Sets the velocity a kinematic body reports at the new time; ignored for other bodies.
    pub fn set_kinematic_velocity(&mut self, id: BodyId, com_velocity: DVec3, angvel: DVec3) {
        self.kinematic[id.0] = Some((com_velocity, angvel));
    }
}
