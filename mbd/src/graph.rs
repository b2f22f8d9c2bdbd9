//! The body graph: bodies and elements, and what a caller reads and sets on them.

use crate::body::BodyId;
use crate::builder::GraphBuilder;
use crate::config::GraphConfig;
use crate::data::Core;
use crate::element::{Element, ElementId, Support};
use crate::energy::Energy;
use crate::mass::MassProps;
use crate::math::DVec3;
use crate::state::{BodyState, JointState};
use crate::view::{body_state, GraphView};
use crate::wrench::Wrench;

/// Bodies and the elements that hold, drive and load them, advanced by rapier.
///
/// Per step: [`set_wrench`](BodyGraph::set_wrench) for each loaded body,
/// [`step`](BodyGraph::step), then read [`body_state`](BodyGraph::body_state) and
/// [`joint_state`](BodyGraph::joint_state) (the crate documentation has a whole coupled step).
/// Wrenches act over exactly the next step and are then cleared: a body not given one for a
/// step feels none (rapier's own forces persist until reset; the graph resets them every step).
/// For a predictor–corrector, take a [`Snapshot`](crate::Snapshot) at the start, step by dt/2
/// with the first loads, [`restore`](BodyGraph::restore), and step by dt with the second.
pub struct BodyGraph {
    pub(crate) core: Core,
    pub(crate) elements: Vec<Box<dyn Element>>,
    pub(crate) layout: u64,
}

impl BodyGraph {
    pub fn builder(config: GraphConfig) -> GraphBuilder {
        GraphBuilder::new(config)
    }

    pub fn time(&self) -> f64 {
        self.core.time
    }

    pub fn steps(&self) -> u64 {
        self.core.steps
    }

    pub fn config(&self) -> &GraphConfig {
        &self.core.config
    }

    pub fn set_gravity(&mut self, gravity: DVec3) {
        self.core.config.gravity = gravity;
    }

    pub fn body_count(&self) -> usize {
        self.core.bodies.len()
    }

    pub fn body_ids(&self) -> impl Iterator<Item = BodyId> {
        (0..self.core.bodies.len()).map(BodyId)
    }

    pub fn body_id(&self, name: &str) -> Option<BodyId> {
        self.core
            .bodies
            .iter()
            .position(|b| b.name == name)
            .map(BodyId)
    }

    /// # Panics
    /// If `id` is not from this graph (as for every method taking a [`BodyId`]).
    pub fn body_name(&self, id: BodyId) -> &str {
        &self.core.bodies[id.0].name
    }

    pub fn mass(&self, id: BodyId) -> &MassProps {
        &self.core.bodies[id.0].mass
    }

    /// How the body is held, if an element holds it (else it is free).
    pub fn support(&self, id: BodyId) -> Option<(Support, ElementId)> {
        self.core.bodies[id.0].support
    }

    pub fn element_ids(&self) -> impl Iterator<Item = ElementId> {
        (0..self.elements.len()).map(ElementId)
    }

    pub fn element_id(&self, name: &str) -> Option<ElementId> {
        self.core
            .element_names
            .iter()
            .position(|n| n == name)
            .map(ElementId)
    }

    pub fn element_name(&self, id: ElementId) -> &str {
        &self.core.element_names[id.0]
    }

    /// Sets the body's external load for the next step: a force and a torque about its centre of
    /// mass (world frame). Replaces any earlier call for the same step.
    pub fn set_wrench(&mut self, id: BodyId, w: Wrench) {
        self.core.pending[id.0] = w;
    }

    /// Adds to the body's external load for the next step.
    pub fn add_wrench(&mut self, id: BodyId, w: Wrench) {
        self.core.pending[id.0] += w;
    }

    /// Sets the load from a force and a torque summed about a world `point` (for example the
    /// hinge, or a point the fluid solver sums about), moved to the current centre of mass.
    pub fn set_wrench_about(&mut self, id: BodyId, force: DVec3, torque: DVec3, point: DVec3) {
        let com = self.body_state(id).com;
        self.set_wrench(id, Wrench::about_point(force, torque, point, com));
    }

    /// The external wrench that acted over the last step: the caller's plus the elements', averaged
    /// over the substeps, each torque about the centre of mass at the start of its substep.
    pub fn applied_wrench(&self, id: BodyId) -> Wrench {
        self.core.applied[id.0]
    }

    pub fn body_state(&self, id: BodyId) -> BodyState {
        body_state(&self.core.world.bodies[self.core.bodies[id.0].handle])
    }

    /// What the element does to the body it holds (angle, reaction); `None` for an element that
    /// holds no body.
    pub fn joint_state(&self, id: ElementId) -> Option<JointState> {
        self.elements[id.0].joint_state(&self.core.view())
    }

    pub fn view(&self) -> GraphView<'_> {
        self.core.view()
    }

    pub fn energy(&self) -> Energy {
        let view = self.core.view();
        let mut e = view.body_energy();
        e.elastic = self
            .elements
            .iter()
            .map(|el| el.elastic_energy(&view))
            .sum();
        e
    }

    /// Natural frequencies (Hz) the elements declared, highest first, for a step-size limit.
    pub fn natural_frequencies(&self) -> Vec<(ElementId, f64)> {
        let mut f = self.core.frequencies.clone();
        f.sort_by(|a, b| b.1.total_cmp(&a.1));
        f
    }
}
