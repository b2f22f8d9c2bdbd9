//! Mechanical energy of a graph, to watch a run for energy that grows without input.

/// Energies (J) of the dynamic bodies and the elements' springs.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Energy {
    /// ½ m v² + ½ ωᵀ I ω over dynamic bodies.
    pub kinetic: f64,
    /// −m g·c over dynamic bodies (zero at the world origin).
    pub gravity: f64,
    /// Springs held by elements (hinge springs, mooring lines).
    pub elastic: f64,
}

impl Energy {
    pub fn total(&self) -> f64 {
        self.kinetic + self.gravity + self.elastic
    }
}
