//! A graph's data apart from its elements, so elements can be handed a context on it while the
//! graph iterates over them.

use crate::config::GraphConfig;
use crate::element::{ElementId, Support};
use crate::mass::MassProps;
use crate::math::{DQuat, DVec3, Pose};
use crate::view::GraphView;
use crate::world::World;
use crate::wrench::Wrench;
use rapier3d_f64::prelude::*;
use serde::{Deserialize, Serialize};

/// A body's motion at the start of a substep and the load it then received (caller's plus
/// elements'), kept so that reactions can be read by momentum balance.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SubstepStart {
    pub linvel: DVec3,
    pub angvel: DVec3,
    pub rotation: DQuat,
    pub load: Wrench,
}

impl SubstepStart {
    pub(crate) fn of(rb: &RigidBody, load: Wrench) -> Self {
        SubstepStart {
            linvel: rb.linvel(),
            angvel: rb.angvel(),
            rotation: *rb.rotation(),
            load,
        }
    }
}

pub(crate) struct BodyEntry {
    pub name: String,
    pub handle: RigidBodyHandle,
    pub mass: MassProps,
    pub reference: Pose,
    pub support: Option<(Support, ElementId)>,
}

/// Everything of a graph but its elements.
pub(crate) struct Core {
    pub config: GraphConfig,
    pub params: IntegrationParameters,
    pub pipeline: PhysicsPipeline,
    pub ccd: CCDSolver,
    pub world: World,
    pub time: f64,
    pub steps: u64,
    /// Length of the last substep (s).
    pub last_h: f64,
    pub bodies: Vec<BodyEntry>,
    pub ground: Option<RigidBodyHandle>,
    pub element_names: Vec<String>,
    pub frequencies: Vec<(ElementId, f64)>,
    /// The caller's wrenches for the coming step.
    pub pending: Vec<Wrench>,
    /// What acted over the last step (caller's plus elements').
    pub applied: Vec<Wrench>,
    /// One substep's total load (caller's plus elements').
    pub scratch: Vec<Wrench>,
    /// The substeps' loads summed, for `applied`.
    pub sum: Vec<Wrench>,
    /// Each body at the start of the last substep, for reactions by momentum balance.
    pub last: Vec<SubstepStart>,
    pub kinematic: Vec<Option<(DVec3, DVec3)>>,
}

impl Core {
    pub fn new(config: GraphConfig) -> Self {
        let params = IntegrationParameters {
            // The graph substeps itself (see `Core::substep`).
            num_solver_iterations: 1,
            // One Gauss–Seidel sweep leaves a hinge under both a spring torque and a pivot force
            // short of convergence: its static deflection came out 3e-5 off T/k. Eight sweeps
            // reach round-off; a step with one or two bodies costs microseconds either way.
            num_internal_pgs_iterations: 8,
            ..IntegrationParameters::default()
        };
        Core {
            config,
            params,
            pipeline: PhysicsPipeline::new(),
            ccd: CCDSolver::new(),
            world: World::default(),
            time: 0.0,
            steps: 0,
            last_h: 0.0,
            bodies: Vec::new(),
            ground: None,
            element_names: Vec::new(),
            frequencies: Vec::new(),
            pending: Vec::new(),
            applied: Vec::new(),
            scratch: Vec::new(),
            sum: Vec::new(),
            last: Vec::new(),
            kinematic: Vec::new(),
        }
    }

    pub fn ground(&mut self) -> RigidBodyHandle {
        *self.ground.get_or_insert_with(|| {
            self.world
                .bodies
                .insert(RigidBodyBuilder::fixed().can_sleep(false))
        })
    }

    pub fn view(&self) -> GraphView<'_> {
        GraphView {
            bodies: &self.bodies,
            world: &self.world,
            applied: &self.applied,
            last: &self.last,
            gravity: self.config.gravity,
            time: self.time,
            substep_dt: self.last_h,
        }
    }
}
