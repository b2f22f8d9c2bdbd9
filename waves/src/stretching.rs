//! How a model continues its kinematics above the still-water level.
//!
//! Linear and second-order theories are solved on z ≤ 0; under a crest the water reaches
//! z = η > 0 and some rule has to say what the velocity is there. The usual engineering
//! choices are offered; none is "right", they bracket the truth (Wheeler is known to
//! under-predict crest kinematics of steep groups, exponential continuation to
//! over-predict them, see e.g. Stansberg et al. 2006, Forristall 2000).

/// Rule for kinematics above the still-water level (z > 0). Below z = 0 every rule except
/// [`Wheeler`](Stretching::Wheeler) evaluates the theory as it stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Stretching {
    /// No stretching: the hyperbolic profiles are evaluated at z as they stand
    /// (exponential continuation of each mode). Over-predicts high-frequency content in crests.
    None,
    /// Vertical stretching: the value at z = 0 is held constant for 0 < z ≤ η.
    Vertical,
    /// Linear (Taylor) extrapolation: the linear part is continued as
    /// u(0) + z ∂u/∂z(0), the second-order part is held at its z = 0 value. This is the
    /// continuation consistent with the perturbation expansion to second order, hence the
    /// default.
    #[default]
    Extrapolation,
    /// Wheeler (1970) stretching: the profile is evaluated at
    /// z' = h (z − η)/(h + η), which maps the water column −h ≤ z ≤ η onto −h ≤ z' ≤ 0.
    /// Applied at every z (also below the SWL), as Wheeler defined it.
    Wheeler,
}

impl Stretching {
    /// The elevation at which the profile is evaluated, for a model whose instantaneous
    /// surface is `eta` (ignored except for Wheeler), and whether z lies above the SWL in a
    /// rule that needs special treatment there (Vertical and Extrapolation).
    #[inline]
    pub(crate) fn map(self, z: f64, eta: f64, depth: f64) -> Mapped {
        let z = z.max(-depth);
        match self {
            Stretching::None => Mapped::Exact(z),
            Stretching::Wheeler => Mapped::Exact(depth * (z - eta) / (depth + eta)),
            Stretching::Vertical if z > 0.0 => Mapped::HoldAtSwl,
            Stretching::Extrapolation if z > 0.0 => Mapped::ExtrapolateFromSwl(z),
            _ => Mapped::Exact(z),
        }
    }
}

/// Where a profile has to be evaluated after stretching.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Mapped {
    /// Evaluate the hyperbolic profile at this elevation.
    Exact(f64),
    /// Use the value at z = 0.
    HoldAtSwl,
    /// Linear part: value at 0 plus this height times the slope at 0; second order: value at 0.
    ExtrapolateFromSwl(f64),
}

impl Stretching {
    /// Whether [`map`](Stretching::map) needs the surface elevation.
    #[inline]
    pub(crate) fn needs_eta(self) -> bool {
        self == Stretching::Wheeler
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wheeler_maps_column_onto_still_water_column() {
        // Reference: Wheeler (1970) definition z' = h(z − η)/(h + η): z = η → 0, z = −h → −h.
        let (h, eta) = (1.0, 0.15);
        assert_eq!(Stretching::Wheeler.map(eta, eta, h), Mapped::Exact(0.0));
        assert_eq!(Stretching::Wheeler.map(-h, eta, h), Mapped::Exact(-h));
        assert_eq!(Stretching::Vertical.map(0.1, eta, h), Mapped::HoldAtSwl);
        assert_eq!(Stretching::Vertical.map(-0.1, eta, h), Mapped::Exact(-0.1));
        assert_eq!(
            Stretching::Extrapolation.map(0.1, eta, h),
            Mapped::ExtrapolateFromSwl(0.1)
        );
        assert_eq!(Stretching::None.map(-2.0, eta, h), Mapped::Exact(-1.0));
    }
}
