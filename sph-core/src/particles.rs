//! Particle storage as a struct of arrays.

use serde::{Deserialize, Serialize};

/// What a particle is; stored as one byte per particle.
#[repr(u8)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Kind {
    Fluid = 0,
    /// A fixed wall particle (DBC or mDBC).
    Wall = 1,
    /// A boundary particle of a rigid body: a wall for the fluid, moved by the caller (the
    /// `coupling` crate) and given the acceleration its fluid neighbours exert on it.
    Body = 2,
    /// An open-boundary buffer particle: a neighbour of the fluid whose velocity and density
    /// are imposed each step, never integrated (`open`).
    Buffer = 3,
}

impl Kind {
    /// Walls and bodies: the particles mDBC gives a density.
    pub fn is_boundary(self) -> bool {
        matches!(self, Kind::Wall | Kind::Body)
    }
}

/// Positions are f64 so that long runs in large domains keep sub-micrometre resolution
/// (DualSPHysics keeps double positions on the CPU for the same reason); everything else is f32,
/// which the still-water drift test shows is enough.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Particles {
    pub pos: Vec<[f64; 3]>,
    pub vel: Vec<[f32; 3]>,
    pub rho: Vec<f32>,
    pub kind: Vec<Kind>,
    /// Stable identity across reorders; wall ids come first (0..n_wall).
    pub id: Vec<u32>,
}

impl Particles {
    pub fn len(&self) -> usize {
        self.pos.len()
    }

    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }

    pub fn push(&mut self, pos: [f64; 3], vel: [f32; 3], rho: f32, kind: Kind, id: u32) {
        self.pos.push(pos);
        self.vel.push(vel);
        self.rho.push(rho);
        self.kind.push(kind);
        self.id.push(id);
    }

    pub fn count(&self, kind: Kind) -> usize {
        self.kind.iter().filter(|&&k| k == kind).count()
    }

    pub fn truncate(&mut self, n: usize) {
        self.pos.truncate(n);
        self.vel.truncate(n);
        self.rho.truncate(n);
        self.kind.truncate(n);
        self.id.truncate(n);
    }
}
