//! The plug-in trait for body types, and the contexts an element works through.
//!
//! An element is anything that holds, joins, drives or loads bodies: a hinge, a fixed support, a
//! prescribed motion, a mooring line. It acts at three moments, each with its own context:
//! - once, when added to a graph ([`Element::install`] with an [`Assembly`]): create joints,
//!   change how a body is held, set the initial pose and velocity;
//! - before every substep ([`Element::before_step`] with a [`BeforeStep`]): add forces, drive
//!   kinematic bodies;
//! - after every substep ([`Element::after_step`] with an [`AfterStep`]).
//!
//! A new type is one file implementing this trait; neither the graph nor its callers change.
//! Per-step hooks take `&self`: an element keeps no state that changes while running, so that a
//! [`Snapshot`](crate::Snapshot) of the rapier state is the whole state and restoring it replays a
//! step exactly.

use crate::assembly::Assembly;
use crate::context::{AfterStep, BeforeStep};
use crate::error::MbdError;
use crate::state::JointState;
use crate::view::GraphView;

/// Index of an element in its graph, in the order elements were added.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ElementId(pub(crate) usize);

impl ElementId {
    pub fn index(self) -> usize {
        self.0
    }
}

/// How a body is held. At most one element may decide it for a body, so that, say, a body
/// cannot be both fixed and hinged.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Support {
    /// Does not move (rapier fixed body).
    Fixed,
    /// Dynamic, constrained by joints to the ground or other bodies.
    Jointed,
    /// Moves as prescribed (rapier kinematic, velocity-based).
    Kinematic,
    /// Dynamic and unconstrained.
    Free,
}

/// A body type or any other piece of a body graph.
pub trait Element: Send + Sync {
    /// Unique among the graph's elements; results are reported under it.
    fn name(&self) -> &str;

    /// Adds what this element needs to the graph under construction.
    fn install(&mut self, asm: &mut Assembly<'_>) -> Result<(), MbdError>;

    /// Adds forces or drives kinematic bodies for the coming substep, from the state at its start.
    fn before_step(&self, _ctx: &mut BeforeStep<'_>) {}

    /// Runs after each substep (time is already the new time).
    fn after_step(&self, _ctx: &mut AfterStep<'_>) {}

    /// What this element does to its body, if it holds one.
    fn joint_state(&self, _view: &GraphView<'_>) -> Option<JointState> {
        None
    }

    /// Energy stored in this element's springs (J).
    fn elastic_energy(&self, _view: &GraphView<'_>) -> f64 {
        0.0
    }
}
