//! Inertia about a hinge axis from parts: the paper's Eq. 16.
//!
//! Yang et al. (2024) size the hinged cylinder's spring from
//! I = M_dry (H_dry² + L_dry²/12) + M_added (H_added² + L_added²/12): each part is a slender rod
//! of length L whose centre lies H from the axis of rotation, so it contributes its own inertia
//! m L²/12 about its centre (transverse axis) plus m H² by the parallel-axis theorem. The parts are
//! the dry cylinder (11.5 kg, 1.3 m long, centre 0.495 m below the axis) and the water it displaces
//! (17.106 kg over the 0.8 m submerged depth, centre 0.745 m below the axis). The rod term leaves
//! out the radius (m r²/4, under 5% of the L²/12 term for D = 0.165 m), as the paper does.

/// One part of a body seen from a hinge axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Part {
    /// Mass (kg).
    pub mass: f64,
    /// Signed distance (m) from the axis to the part's centre of mass, along one line
    /// perpendicular to the axis (for a hanging cylinder: positive below the axis).
    pub lever_arm: f64,
    /// The part's own inertia about its centre of mass, about an axis parallel to the hinge (kg·m²).
    pub own_inertia: f64,
}

impl Part {
    /// A point mass.
    pub fn point(mass: f64, lever_arm: f64) -> Self {
        Part {
            mass,
            lever_arm,
            own_inertia: 0.0,
        }
    }

    /// A slender rod of `length` along the lever line, centred `lever_arm` from the axis:
    /// own inertia m L²/12, as in Eq. 16.
    pub fn rod(mass: f64, length: f64, lever_arm: f64) -> Self {
        Part {
            mass,
            lever_arm,
            own_inertia: mass * length * length / 12.0,
        }
    }
}

/// The parts taken together.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Composite {
    /// Total mass (kg).
    pub mass: f64,
    /// Signed distance from the axis to the combined centre of mass (m), same line as the parts.
    pub lever_arm: f64,
    /// Inertia about the hinge axis (kg·m²): Σ (own_i + m_i d_i²).
    pub inertia_about_axis: f64,
}

impl Composite {
    /// Inertia about the parallel axis through the combined centre of mass (kg·m²).
    pub fn inertia_about_com(&self) -> f64 {
        self.inertia_about_axis - self.mass * self.lever_arm * self.lever_arm
    }
}

/// Combines parts that lie on one line perpendicular to the axis (Eq. 16 when the parts are rods).
pub fn composite(parts: &[Part]) -> Composite {
    let mass: f64 = parts.iter().map(|p| p.mass).sum();
    let moment: f64 = parts.iter().map(|p| p.mass * p.lever_arm).sum();
    let inertia_about_axis = parts
        .iter()
        .map(|p| p.own_inertia + p.mass * p.lever_arm * p.lever_arm)
        .sum();
    Composite {
        mass,
        lever_arm: if mass > 0.0 { moment / mass } else { 0.0 },
        inertia_about_axis,
    }
}

/// The paper's two parts (Section 5): the dry cylinder and the water it displaces.
pub fn paper_cylinder_parts() -> [Part; 2] {
    [Part::rod(11.5, 1.3, 0.495), Part::rod(17.106, 0.8, 0.745)]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frequency::stiffness_for_frequency;

    #[test]
    fn paper_eq16_inertia_and_stiffness() {
        // Reference: Yang et al. (2024), Section 5 and Eq. 16: I = 14.844 kg m², and with
        // f_n = 6.466 Hz, k = 24,501 N m/rad. The paper prints 3 decimals and 5 digits, so the
        // tolerance is half a unit of the last printed digit.
        let c = composite(&paper_cylinder_parts());
        assert!(
            (c.inertia_about_axis - 14.844).abs() < 0.0005,
            "I = {}",
            c.inertia_about_axis
        );
        let k = stiffness_for_frequency(6.466, c.inertia_about_axis);
        assert!((k - 24_501.0).abs() < 0.5, "k = {k}");
    }

    #[test]
    fn paper_lengths_are_consistent_with_the_geometry() {
        // PHYSICS.md: cylinder z = +0.50 .. −0.80 m, axis at z = +0.345 m, still water z = 0.
        let axis = 0.345;
        let dry_centre = (0.50 + -0.80) / 2.0;
        let wet_centre = (0.0 + -0.80) / 2.0;
        assert!(((axis - dry_centre) - 0.495_f64).abs() < 1e-12);
        assert!(((axis - wet_centre) - 0.745_f64).abs() < 1e-12);
        assert!(((0.50_f64 - -0.80) - 1.3).abs() < 1e-12);
    }

    #[test]
    fn composite_centre_and_parallel_axis() {
        let c = composite(&[Part::point(1.0, 1.0), Part::point(3.0, -1.0)]);
        assert_eq!(c.mass, 4.0);
        assert!((c.lever_arm - -0.5).abs() < 1e-15);
        assert!((c.inertia_about_axis - 4.0).abs() < 1e-15);
        assert!((c.inertia_about_com() - 3.0).abs() < 1e-15);
    }
}
