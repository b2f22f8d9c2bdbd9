//! A velocity profile along a vertical line: the Shepard-normalised fluid velocity at evenly
//! spaced heights, with the kernel sum Σ V W that says whether a point is in the water.

use crate::gauges::{sample_point, ElevationGauge};
use crate::grid::Grid;
use crate::model::Model;
use crate::particles::Particles;

#[derive(Clone, Debug, Default, PartialEq)]
pub struct ProfilePoint {
    pub z: f64,
    pub velocity: [f64; 3],
    pub shepard: f64,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VelocityProfile {
    pub x: f64,
    pub y: f64,
    pub z_min: f64,
    pub z_max: f64,
    pub dz: f64,
}

impl VelocityProfile {
    /// Points from z_min up to z_max; points where Σ V W is below the elevation gauge's
    /// threshold (out of the water or at its edge) are left out, since a Shepard average of
    /// a few surface particles is not the velocity of the water column.
    pub fn sample(&self, model: &Model, grid: &Grid, p: &Particles) -> Vec<ProfilePoint> {
        let lim = ElevationGauge::threshold(model);
        let n = ((self.z_max - self.z_min) / self.dz).floor().max(0.0) as usize;
        (0..=n)
            .filter_map(|i| {
                let z = self.z_min + i as f64 * self.dz;
                let s = sample_point(model, grid, p, [self.x, self.y, z]);
                (s.shepard >= lim).then_some(ProfilePoint {
                    z,
                    velocity: s.velocity,
                    shepard: s.shepard,
                })
            })
            .collect()
    }
}
