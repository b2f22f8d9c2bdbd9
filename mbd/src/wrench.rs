//! External force and torque on a body.

use crate::math::DVec3;
use serde::{Deserialize, Serialize};

/// A force (N) and a torque (N·m) about the body's centre of mass, both in the world frame.
///
/// The centre of mass is the reference point because a force through it turns nothing, so the
/// caller's force and torque act independently; use [`Wrench::about_point`] when a torque is
/// summed about another point.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Wrench {
    pub force: DVec3,
    pub torque: DVec3,
}

impl Wrench {
    pub const ZERO: Wrench = Wrench {
        force: DVec3::ZERO,
        torque: DVec3::ZERO,
    };

    pub fn new(force: DVec3, torque: DVec3) -> Self {
        Wrench { force, torque }
    }

    /// A force through `point` on a body whose centre of mass is `com`.
    pub fn force_at(force: DVec3, point: DVec3, com: DVec3) -> Self {
        Wrench {
            force,
            torque: (point - com).cross(force),
        }
    }

    /// A force and a torque summed about `point`, moved to the centre of mass `com`:
    /// τ_c = τ_p + (p − c) × F.
    pub fn about_point(force: DVec3, torque_about_point: DVec3, point: DVec3, com: DVec3) -> Self {
        Wrench {
            force,
            torque: torque_about_point + (point - com).cross(force),
        }
    }

    /// The torque of this wrench about `point`, given the centre of mass `com` it is held about.
    pub fn torque_about(&self, point: DVec3, com: DVec3) -> DVec3 {
        self.torque + (com - point).cross(self.force)
    }

    pub fn is_finite(&self) -> bool {
        self.force.is_finite() && self.torque.is_finite()
    }
}

impl std::ops::Add for Wrench {
    type Output = Wrench;
    fn add(self, o: Wrench) -> Wrench {
        Wrench::new(self.force + o.force, self.torque + o.torque)
    }
}

impl std::ops::AddAssign for Wrench {
    fn add_assign(&mut self, o: Wrench) {
        *self = *self + o;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn moving_the_reference_point_round_trips() {
        // Reference: the torque of a force F at x about c is (x − c) × F, whatever point the
        // torque was first summed about.
        let c = DVec3::new(0.0, 0.0, -0.4);
        let x = DVec3::new(0.1, 0.0, -0.9);
        let f = DVec3::new(3.0, -1.0, 2.0);
        let direct = Wrench::force_at(f, x, c);
        let p = DVec3::new(0.0, 0.0, 0.345);
        let via_p = Wrench::about_point(f, (x - p).cross(f), p, c);
        assert!((direct.torque - via_p.torque).length() < 1e-14);
        assert!((direct.torque_about(p, c) - (x - p).cross(f)).length() < 1e-14);
    }
}
