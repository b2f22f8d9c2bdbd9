//! Settings of a graph that are not bodies or elements.

use crate::math::DVec3;

/// Settings of a graph that are not bodies or elements.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GraphConfig {
    /// Acceleration of gravity (m/s²); default (0, 0, −9.81), z up.
    pub gravity: DVec3,
    /// Equal substeps a step is taken in, default 4 (see [`BodyGraph::step`](crate::BodyGraph::step)). A hinge spring
    /// held by rapier's motor is implicit per substep and damped numerically at a ratio of
    /// about ω·dt/(2·substeps); explicit element laws are stable for ω·dt/substeps < 2.
    pub substeps: usize,
    /// Bodies move in the x–z plane only (a 2-D scene): rapier locks their y translation and
    /// their rotations about x and z, so no round-off in its solver can start an out-of-plane
    /// motion that the fluid, whose particles all lie in the plane, cannot resist. Default off.
    pub planar: bool,
}

impl Default for GraphConfig {
    fn default() -> Self {
        GraphConfig {
            gravity: DVec3::new(0.0, 0.0, -9.81),
            substeps: 4,
            planar: false,
        }
    }
}
