//! A velocity profile along a vertical line: the fluid velocity at evenly spaced heights by a
//! first-order corrected interpolation (`corrected::velocity_at`), with the kernel sum Σ V W
//! that says whether a point is in the water.
//!
//! Corrected, not Shepard-normalised: under a crest the kernel support is cut by the surface,
//! and a Shepard average there is weighted toward the slower water below. In the 2-D focused
//! group (dp = 0.05 m) it read the top point 12% of u_max below the theory while the rest of
//! the profile agreed within 4% RMS (docs/waves.md).

use crate::corrected::velocity_at;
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
                let x = [self.x, self.y, z];
                let s = sample_point(model, grid, p, x);
                (s.shepard >= lim).then(|| ProfilePoint {
                    z,
                    velocity: velocity_at(
                        model.dim.n() == 3,
                        &model.kernel,
                        model.mass,
                        grid,
                        p,
                        x,
                    )
                    .unwrap_or(s.velocity),
                    shepard: s.shepard,
                })
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::particles::Kind;

    /// A velocity varying linearly with depth is read exactly up to the top point under the
    /// surface, where the support is cut (reference: the field itself); the Shepard average
    /// there is biased toward the slower water below.
    #[test]
    fn linear_velocity_is_read_exactly_under_the_surface() {
        let m = crate::open::tests::model();
        let (dp, top) = (m.dp, 0.3);
        let u = |x: f64, z: f64| [0.1 + 2.0 * z, 0.0, -0.5 * x];
        let mut p = Particles::default();
        let mut id = 0;
        for i in 0..30 {
            for k in 0..15 {
                let (x, z) = ((i as f64 + 0.5) * dp, (k as f64 + 0.5) * dp);
                let v = u(x, z).map(|c| c as f32);
                p.push([x, 0.0, z], v, 1000.0, Kind::Fluid, id);
                id += 1;
            }
        }
        let mut g = Grid::new(&m);
        g.sort(&mut p);
        let line = VelocityProfile {
            x: 0.3,
            y: 0.0,
            z_min: 0.05,
            z_max: top,
            dz: 0.01,
        };
        let pts = line.sample(&m, &g, &p);
        let last = pts.last().expect("points in the water");
        assert!(last.z > top - m.h, "{}", last.z);
        for q in &pts {
            let e = u(0.3, q.z);
            assert!((q.velocity[0] - e[0]).abs() < 1e-5, "{q:?} against {e:?}");
            assert!((q.velocity[2] - e[2]).abs() < 1e-5, "{q:?} against {e:?}");
        }
        let shepard = sample_point(&m, &g, &p, [0.3, 0.0, last.z]).velocity[0];
        assert!(u(0.3, last.z)[0] - shepard > 0.005, "{shepard}");
    }
}
