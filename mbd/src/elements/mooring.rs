//! A linear spring–damper line from a body point to a ground point: a simple mooring.
//!
//! It is built only on the public plug-in API (a force each step through `before_step`), as a
//! proof that a body type can be added in its own file.

use crate::body::BodyId;
use crate::error::MbdError;
use crate::math::DVec3;
use crate::state::{BodyState, JointState};
use crate::{Assembly, BeforeStep, Element, GraphView};

/// Tension T = k (L − L0) + c dL/dt along the line from the anchor to the fairlead (the body
/// point), pulling the fairlead toward the anchor. With L0 = 0 it is the vector spring
/// F = −k (x − a) − c v, defined also at zero length. A `slack` line carries no compression.
///
/// The force is taken from the state at the start of each substep and held over it (explicit,
/// symplectic Euler): stable for ω·h < 2, ω = √(k/m), h the substep.
pub struct Mooring {
    name: String,
    body: BodyId,
    fairlead: DVec3,
    anchor: DVec3,
    stiffness: f64,
    damping: f64,
    rest_length: f64,
    slack: bool,
    local_fairlead: DVec3,
}

impl Mooring {
    /// A line of stiffness `k` (N/m) from `fairlead` (world point on the body, at the reference
    /// configuration) to the fixed `anchor` (world), zero rest length, no damping.
    pub fn new(
        name: impl Into<String>,
        body: BodyId,
        fairlead: DVec3,
        anchor: DVec3,
        k: f64,
    ) -> Self {
        Mooring {
            name: name.into(),
            body,
            fairlead,
            anchor,
            stiffness: k,
            damping: 0.0,
            rest_length: 0.0,
            slack: false,
            local_fairlead: DVec3::ZERO,
        }
    }

    /// Damping c (N·s/m) on the rate of stretch.
    pub fn damping(mut self, c: f64) -> Self {
        self.damping = c;
        self
    }

    pub fn rest_length(mut self, length: f64) -> Self {
        self.rest_length = length;
        self
    }

    /// A line that goes slack instead of pushing.
    pub fn slack(mut self, slack: bool) -> Self {
        self.slack = slack;
        self
    }

    /// Force on the body, the fairlead in the world, and the stretch.
    fn line(&self, s: &BodyState) -> (DVec3, DVec3, f64) {
        let x = s.to_world(self.local_fairlead);
        let v = s.velocity_at(x);
        let r = x - self.anchor;
        if self.rest_length == 0.0 {
            let force = -self.stiffness * r - self.damping * v;
            return (force, x, r.length());
        }
        let length = r.length();
        let Some(e) = r.try_normalize() else {
            // Zero length with a positive rest length: no direction to push along.
            return (DVec3::ZERO, x, 0.0);
        };
        let stretch = length - self.rest_length;
        let mut tension = self.stiffness * stretch + self.damping * v.dot(e);
        if self.slack && (stretch <= 0.0 || tension < 0.0) {
            tension = 0.0;
        }
        (-tension * e, x, stretch)
    }
}

impl Element for Mooring {
    fn name(&self) -> &str {
        &self.name
    }

    fn install(&mut self, asm: &mut Assembly<'_>) -> Result<(), MbdError> {
        let name = self.name.clone();
        super::check_finite_vec(&name, "fairlead", self.fairlead)?;
        super::check_finite_vec(&name, "anchor", self.anchor)?;
        super::check_non_negative(&name, "stiffness", self.stiffness)?;
        super::check_non_negative(&name, "damping", self.damping)?;
        super::check_non_negative(&name, "rest length", self.rest_length)?;
        self.local_fairlead = asm.reference_pose(self.body)?.inverse() * self.fairlead;
        let m = asm.mass(self.body)?.mass;
        if self.stiffness > 0.0 {
            asm.declare_frequency(crate::frequency::spring_mass_frequency(self.stiffness, m));
        }
        Ok(())
    }

    fn before_step(&self, ctx: &mut BeforeStep<'_>) {
        let (force, at, _) = self.line(&ctx.state(self.body));
        ctx.add_force_at(self.body, force, at);
    }

    /// The line force at the current state, acting at the fairlead.
    fn joint_state(&self, view: &GraphView<'_>) -> Option<JointState> {
        let (force, at, _) = self.line(&view.state(self.body));
        Some(JointState {
            anchor: at,
            reaction_force: force,
            ..JointState::default()
        })
    }

    fn elastic_energy(&self, view: &GraphView<'_>) -> f64 {
        let (_, _, stretch) = self.line(&view.state(self.body));
        if self.slack && stretch < 0.0 {
            0.0
        } else {
            0.5 * self.stiffness * stretch * stretch
        }
    }
}
