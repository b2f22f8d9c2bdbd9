//! A body fixed to the ground.

use crate::body::BodyId;
use crate::error::MbdError;
use crate::math::DVec3;
use crate::state::JointState;
use crate::{Assembly, Element, GraphView, Support};

/// Holds a body still (a rapier fixed body: exactly no motion, no constraint drift).
///
/// Its reaction is the balance of what acts on the body: the support pushes back on the load of
/// the last substep and on gravity, R = −(F + m g), reported about `anchor`. This is the force a
/// load cell under a fixed cylinder reads, and it comes out exactly, with no joint in the solver.
pub struct Fixed {
    name: String,
    body: BodyId,
    anchor: Option<DVec3>,
}

impl Fixed {
    pub fn new(name: impl Into<String>, body: BodyId) -> Self {
        Fixed {
            name: name.into(),
            body,
            anchor: None,
        }
    }

    /// Reports the reaction torque about this world point (default: the body frame origin).
    pub fn anchored_at(mut self, anchor: DVec3) -> Self {
        self.anchor = Some(anchor);
        self
    }
}

impl Element for Fixed {
    fn name(&self) -> &str {
        &self.name
    }

    fn install(&mut self, asm: &mut Assembly<'_>) -> Result<(), MbdError> {
        if let Some(a) = self.anchor {
            super::check_finite_vec(&self.name, "anchor", a)?;
        } else {
            self.anchor = Some(asm.reference_pose(self.body)?.translation);
        }
        asm.hold(self.body, Support::Fixed)
    }

    fn joint_state(&self, view: &GraphView<'_>) -> Option<JointState> {
        let anchor = self.anchor?;
        let c = view.constraint_wrench(self.body);
        Some(JointState {
            anchor,
            reaction_force: c.force,
            reaction_torque: c.torque_about(anchor, view.state(self.body).com),
            ..JointState::default()
        })
    }
}
