//! Exact mass properties of a rigid body.

use crate::math::{DMat3, DQuat, DVec3};
use rapier3d_f64::math::MatExt;
use rapier3d_f64::prelude::MassProperties;

/// Rotational inertia about the centre of mass, in the body frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Inertia {
    /// The full symmetric 3×3 tensor (kg·m²), body axes.
    Tensor(DMat3),
    /// Principal moments (kg·m²) about the axes of `frame`, a rotation from principal axes to the
    /// body frame.
    Principal { moments: DVec3, frame: DQuat },
}

impl Inertia {
    /// Principal moments about the body axes.
    pub fn diagonal(moments: DVec3) -> Self {
        Inertia::Principal {
            moments,
            frame: DQuat::IDENTITY,
        }
    }

    /// The tensor in body axes.
    pub fn tensor(&self) -> DMat3 {
        match *self {
            Inertia::Tensor(t) => t,
            Inertia::Principal { moments, frame } => {
                let r = DMat3::from_quat(frame);
                r * DMat3::from_diagonal(moments) * r.transpose()
            }
        }
    }
}

/// Mass (kg), centre of mass (body frame, m) and inertia about the centre of mass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassProps {
    pub mass: f64,
    pub com: DVec3,
    pub inertia: Inertia,
}

impl MassProps {
    pub fn new(mass: f64, com: DVec3, inertia: Inertia) -> Self {
        MassProps { mass, com, inertia }
    }

    /// Moment of inertia about the line through `point` (body frame) along `axis` (body frame):
    /// the parallel-axis theorem, I = aᵀ I_c a + m |r⊥|².
    pub fn inertia_about(&self, point: DVec3, axis: DVec3) -> f64 {
        let a = axis.normalize();
        let r = self.com - point;
        let r_perp = r - a * r.dot(a);
        a.dot(self.inertia.tensor() * a) + self.mass * r_perp.length_squared()
    }

    /// Checks what rapier would otherwise accept silently: rapier reads a zero principal moment
    /// as an infinite one (a locked rotation) and clamps negative eigenvalues to zero, so a
    /// mistyped tensor would give a body that cannot turn instead of an error.
    pub fn validate(&self) -> Result<(), String> {
        if !(self.mass.is_finite() && self.mass > 0.0) {
            return Err(format!("mass {} kg must be positive and finite", self.mass));
        }
        if !self.com.is_finite() {
            return Err(format!("centre of mass {:?} is not finite", self.com));
        }
        let t = self.inertia.tensor();
        let cols = [t.x_axis, t.y_axis, t.z_axis];
        let scale = cols
            .iter()
            .map(|c| c.abs().max_element())
            .fold(0.0, f64::max);
        if !scale.is_finite() || scale <= 0.0 {
            return Err("inertia tensor is zero or not finite".into());
        }
        let asym = (t - t.transpose()).to_cols_array().map(f64::abs);
        if asym.iter().any(|&e| e > 1e-12 * scale) {
            return Err("inertia tensor is not symmetric".into());
        }
        let eig = t.symmetric_eigen().eigenvalues;
        let m = [eig.x, eig.y, eig.z];
        if m.iter().any(|&e| e <= 1e-12 * scale) {
            return Err(format!(
                "principal moments {m:?} kg m^2 must all be positive (rapier reads 0 as infinite)"
            ));
        }
        // A real mass distribution has each principal moment at most the sum of the other two.
        let sum: f64 = m.iter().sum();
        if m.iter().any(|&e| e > sum - e + 1e-9 * scale) {
            return Err(format!(
                "principal moments {m:?} kg m^2 violate the triangle inequality"
            ));
        }
        Ok(())
    }

    pub(crate) fn to_rapier(self) -> MassProperties {
        match self.inertia {
            Inertia::Tensor(t) => MassProperties::with_inertia_matrix(self.com, self.mass, t),
            Inertia::Principal { moments, frame } => {
                MassProperties::with_principal_inertia_frame(self.com, self.mass, moments, frame)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rod_like() -> MassProps {
        MassProps::new(
            2.0,
            DVec3::new(0.0, 0.0, -0.5),
            Inertia::diagonal(DVec3::new(1.0, 1.0, 0.1)),
        )
    }

    #[test]
    fn parallel_axis_theorem() {
        // Reference: I = I_c + m d², d = 0.5 m from the axis through the origin along y.
        let p = rod_like();
        let i = p.inertia_about(DVec3::ZERO, DVec3::Y);
        assert!((i - (1.0 + 2.0 * 0.25)).abs() < 1e-15);
        // Along the rod (z) the offset is parallel to the axis and adds nothing.
        assert!((p.inertia_about(DVec3::ZERO, DVec3::Z) - 0.1).abs() < 1e-15);
    }

    #[test]
    fn tensor_and_principal_agree_and_survive_rapier() {
        let frame = DQuat::from_euler(rapier3d_f64::glamx::EulerRot::XYZ, 0.3, -0.4, 1.1);
        let moments = DVec3::new(2.0, 3.0, 4.0);
        let p = Inertia::Principal { moments, frame };
        let t = p.tensor();
        let a = MassProps::new(5.0, DVec3::X, Inertia::Tensor(t));
        a.validate().unwrap();
        // Rapier diagonalises the tensor itself; the rebuilt tensor must be the one given.
        let back = a.to_rapier().reconstruct_inertia_matrix();
        let err = (back - t)
            .to_cols_array()
            .iter()
            .map(|e| e.abs())
            .fold(0.0, f64::max);
        assert!(err < 1e-12, "tensor round trip error {err}");
    }

    #[test]
    fn rejects_what_rapier_would_misread() {
        let mut p = rod_like();
        p.inertia = Inertia::diagonal(DVec3::new(1.0, 1.0, 0.0));
        assert!(p.validate().unwrap_err().contains("positive"));
        p.inertia = Inertia::diagonal(DVec3::new(1.0, 1.0, 3.0));
        assert!(p.validate().unwrap_err().contains("triangle"));
        p.inertia = Inertia::Tensor(DMat3::from_cols_array(&[
            1.0, 0.2, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0,
        ]));
        assert!(p.validate().unwrap_err().contains("symmetric"));
        p = rod_like();
        p.mass = 0.0;
        assert!(p.validate().is_err());
    }
}
