//! Building a graph: bodies first, then the elements that hold and load them.

use crate::assembly::Assembly;
use crate::body::{BodyId, BodySpec};
use crate::config::GraphConfig;
use crate::data::{BodyEntry, Core, SubstepStart};
use crate::element::{Element, ElementId};
use crate::error::MbdError;
use crate::graph::BodyGraph;
use crate::wrench::Wrench;
use rapier3d_f64::prelude::*;

/// Builds a [`BodyGraph`]: add bodies, then the elements that hold and load them.
pub struct GraphBuilder {
    pub(crate) core: Core,
    elements: Vec<Box<dyn Element>>,
}

impl GraphBuilder {
    pub fn new(config: GraphConfig) -> Self {
        GraphBuilder {
            core: Core::new(config),
            elements: Vec::new(),
        }
    }

    /// Adds a body, dynamic and at rest at its reference pose until an element says otherwise.
    pub fn add_body(&mut self, spec: BodySpec) -> Result<BodyId, MbdError> {
        let invalid = |what: String| MbdError::InvalidBody {
            name: spec.name.clone(),
            what,
        };
        if self.core.bodies.iter().any(|b| b.name == spec.name) {
            return Err(MbdError::DuplicateName(spec.name));
        }
        spec.mass.validate().map_err(invalid)?;
        if !(spec.pose.is_finite() && spec.pose.rotation.is_normalized()) {
            return Err(invalid(
                "pose is not finite or its rotation is not unit".into(),
            ));
        }
        let planar = if self.core.config.planar {
            LockedAxes::TRANSLATION_LOCKED_Y
                | LockedAxes::ROTATION_LOCKED_X
                | LockedAxes::ROTATION_LOCKED_Z
        } else {
            LockedAxes::empty()
        };
        let rb = RigidBodyBuilder::dynamic()
            .pose(spec.pose)
            .locked_axes(planar)
            .additional_mass_properties(spec.mass.to_rapier())
            // A coupled body must answer every load: a sleeping one ignores small ones.
            .can_sleep(false)
            // Rapier otherwise clamps each substep's rotation to keep its CCD reliable; there
            // are no contacts here, and a silent clamp would falsify a fast rotation.
            .allow_fast_rotation(true);
        let handle = self.core.world.bodies.insert(rb);
        // Rapier folds additional mass properties into a body only at its first step; until then
        // it reports the centre of mass at the body origin, and an initial velocity or a state
        // read at t = 0 would be wrong. Fold them now.
        let w = &mut self.core.world;
        w.bodies[handle].recompute_mass_properties_from_colliders(&w.colliders);
        self.core.bodies.push(BodyEntry {
            name: spec.name,
            handle,
            mass: spec.mass,
            reference: spec.pose,
            support: None,
        });
        let core = &mut self.core;
        for v in [
            &mut core.pending,
            &mut core.applied,
            &mut core.scratch,
            &mut core.sum,
        ] {
            v.push(Wrench::ZERO);
        }
        core.kinematic.push(None);
        let rb = &core.world.bodies[handle];
        core.last.push(SubstepStart::of(rb, Wrench::ZERO));
        Ok(BodyId(self.core.bodies.len() - 1))
    }

    /// Installs an element; its errors name it.
    pub fn add(&mut self, element: impl Element + 'static) -> Result<ElementId, MbdError> {
        self.add_boxed(Box::new(element))
    }

    /// [`GraphBuilder::add`] for an element already boxed (one chosen at run time).
    pub fn add_boxed(&mut self, mut element: Box<dyn Element>) -> Result<ElementId, MbdError> {
        let name = element.name().to_owned();
        if self.core.element_names.contains(&name) {
            return Err(MbdError::DuplicateName(name));
        }
        let id = ElementId(self.elements.len());
        self.core.element_names.push(name.clone());
        let mut asm = Assembly {
            core: &mut self.core,
            element: id,
            name,
        };
        if let Err(e) = element.install(&mut asm) {
            self.core.element_names.pop();
            self.core.frequencies.retain(|(by, _)| *by != id);
            return Err(e);
        }
        self.elements.push(element);
        Ok(id)
    }

    pub fn body_id(&self, name: &str) -> Option<BodyId> {
        self.core
            .bodies
            .iter()
            .position(|b| b.name == name)
            .map(BodyId)
    }

    pub fn build(self) -> BodyGraph {
        let layout = layout_hash(&self.core);
        BodyGraph {
            core: self.core,
            elements: self.elements,
            layout,
        }
    }
}

/// A fingerprint of what the graph is made of, so a snapshot is not restored into another graph.
/// FNV-1a: stable across runs and builds, unlike the standard library's hasher.
fn layout_hash(core: &Core) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |bytes: &[u8]| {
        for &b in bytes {
            h ^= b as u64;
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
        h ^= 0xff;
        h = h.wrapping_mul(0x0100_0000_01b3);
    };
    for b in &core.bodies {
        eat(b.name.as_bytes());
    }
    eat(b"|");
    for n in &core.element_names {
        eat(n.as_bytes());
    }
    // Contact shapes live in the snapshot's world: a graph with none hashes as before they
    // existed, so older snapshots still restore.
    let colliders = core.world.colliders.len();
    if colliders > 0 {
        eat(b"|colliders");
        eat(&colliders.to_le_bytes());
    }
    h
}
