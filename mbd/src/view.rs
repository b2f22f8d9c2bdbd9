//! Read access to a running graph, for callers and elements.

use crate::body::BodyId;
use crate::data::{BodyEntry, SubstepStart};
use crate::energy::Energy;
use crate::mass::MassProps;
use crate::math::{DMat3, DVec3};
use crate::state::BodyState;
use crate::world::World;
use crate::wrench::Wrench;
use rapier3d_f64::prelude::*;

/// Read access to a running graph.
#[derive(Clone, Copy)]
pub struct GraphView<'a> {
    pub(crate) bodies: &'a [BodyEntry],
    pub(crate) world: &'a World,
    pub(crate) applied: &'a [Wrench],
    pub(crate) last: &'a [SubstepStart],
    pub(crate) gravity: DVec3,
    pub(crate) time: f64,
    pub(crate) substep_dt: f64,
}

impl<'a> GraphView<'a> {
    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn gravity(&self) -> DVec3 {
        self.gravity
    }

    /// # Panics
    /// If `id` is not from this graph.
    pub fn rigid_body(&self, id: BodyId) -> &'a RigidBody {
        &self.world.bodies[self.bodies[id.0].handle]
    }

    /// # Panics
    /// If `id` is not from this graph.
    pub fn state(&self, id: BodyId) -> BodyState {
        body_state(self.rigid_body(id))
    }

    /// # Panics
    /// If `id` is not from this graph.
    pub fn mass(&self, id: BodyId) -> &'a MassProps {
        &self.bodies[id.0].mass
    }

    /// The external wrench (caller's plus elements') that acted over the last step, averaged over
    /// its substeps.
    pub fn applied(&self, id: BodyId) -> Wrench {
        self.applied[id.0]
    }

    /// The wrench (torque about the centre of mass) that the body's joints and supports exerted
    /// on it over the last substep, by momentum balance: what changed its momentum beyond the
    /// applied load and gravity. A fixed body gets −(load + m g); a prescribed one, what drives it.
    ///
    /// Why not rapier's joint impulses: rapier orthogonalises a joint's constraint rows against
    /// each other before solving, so the impulse stored per row is not the force along that
    /// row's axis; read as one, a swinging hinge's reaction came out 0.7% low. The balance is
    /// exact for a body with one joint; with several it is their sum.
    pub fn constraint_wrench(&self, id: BodyId) -> Wrench {
        let h = self.substep_dt;
        let start = self.last[id.0];
        let props = self.mass(id);
        let weight = self.gravity * props.mass;
        if h <= 0.0 {
            return Wrench::new(-(start.load.force + weight), -start.load.torque);
        }
        let rb = self.rigid_body(id);
        let force = props.mass * (rb.linvel() - start.linvel) / h - start.load.force - weight;
        // Rapier applies a substep's torques through the world inertia at its start, with the
        // gyroscopic term ω × Iω.
        let r = crate::math::DMat3::from_quat(start.rotation);
        let inertia = r * props.inertia.tensor() * r.transpose();
        let w0 = start.angvel;
        let torque =
            inertia * ((rb.angvel() - w0) / h) + w0.cross(inertia * w0) - start.load.torque;
        Wrench::new(force, torque)
    }

    /// The body at the start of the last substep.
    pub fn substep_start(&self, id: BodyId) -> SubstepStart {
        self.last[id.0]
    }

    pub fn rigid_body_by_handle(&self, handle: RigidBodyHandle) -> Option<&'a RigidBody> {
        self.world.bodies.get(handle)
    }

    /// A rapier joint, for what the graph does not report. Its `impulses` are per orthogonalised
    /// constraint row (see [`GraphView::constraint_wrench`]), not forces along the joint axes.
    pub fn impulse_joint(&self, handle: ImpulseJointHandle) -> Option<&'a ImpulseJoint> {
        self.world.impulse_joints.get(handle)
    }

    /// Length of the last substep (s), one rapier step.
    pub fn substep_dt(&self) -> f64 {
        self.substep_dt
    }

    /// Kinetic and gravitational energy of the dynamic bodies (elastic energy is the elements').
    pub(crate) fn body_energy(&self) -> Energy {
        let mut e = Energy::default();
        for b in self.bodies {
            let rb = &self.world.bodies[b.handle];
            if rb.is_dynamic() {
                e.kinetic += kinetic_energy(rb, &b.mass);
                e.gravity -= rb.mass() * self.gravity.dot(rb.center_of_mass());
            }
        }
        e
    }
}

/// ½ m v² + ½ ω·(R I Rᵀ ω) from the body's own mass properties. Rapier's `kinetic_energy`
/// inverts its effective inverse inertia, which a locked rotation (a planar body) makes
/// singular, and would give NaN.
fn kinetic_energy(rb: &RigidBody, m: &MassProps) -> f64 {
    let r = DMat3::from_quat(*rb.rotation());
    let w = rb.angvel();
    let iw = r * (m.inertia.tensor() * (r.transpose() * w));
    0.5 * m.mass * rb.linvel().length_squared() + 0.5 * w.dot(iw)
}

pub(crate) fn body_state(rb: &RigidBody) -> BodyState {
    BodyState {
        position: rb.translation(),
        rotation: *rb.rotation(),
        com: rb.center_of_mass(),
        linvel: rb.linvel(),
        angvel: rb.angvel(),
    }
}
