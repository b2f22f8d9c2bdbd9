//! Damping zones (the paper's Eq. 13–14, after Altomare et al. 2017): inside a zone the fluid
//! velocity is scaled each step by max(0, 1 − dt β f²), f = min(1, (x − x0)/(x1 − x0)), so
//! waves die before an outlet or a wall instead of reflecting. A scene without zones pays
//! nothing.

use crate::particles::{Kind, Particles};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DampingZone {
    /// Where damping starts (f = 0) and where it is full (f = 1), along x; x1 < x0 makes a
    /// zone that faces the other way.
    pub x0: f64,
    pub x1: f64,
    /// Strength β (1/s); the paper uses 10.
    pub beta: f64,
    /// Damp only the vertical velocity (Yang et al. 2023a, for flumes with a current).
    pub vertical_only: bool,
}

impl DampingZone {
    /// The velocity factor at x for a step dt.
    #[inline]
    pub fn factor(&self, x: f64, dt: f64) -> f64 {
        let f = ((x - self.x0) / (self.x1 - self.x0)).min(1.0);
        if f <= 0.0 {
            return 1.0;
        }
        (1.0 - dt * self.beta * f * f).max(0.0)
    }
}

/// Applies every zone to the fluid velocities.
pub fn apply(zones: &[DampingZone], dt: f64, p: &mut Particles) {
    if zones.is_empty() {
        return;
    }
    p.vel
        .par_iter_mut()
        .zip(p.pos.par_iter().zip(p.kind.par_iter()))
        .with_min_len(4096)
        .for_each(|(v, (x, &k))| {
            if k != Kind::Fluid {
                return;
            }
            for z in zones {
                let s = z.factor(x[0], dt) as f32;
                if z.vertical_only {
                    v[2] *= s;
                } else {
                    v.iter_mut().for_each(|c| *c *= s);
                }
            }
        });
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The factor follows Eq. 13–14 exactly (reference: the paper's formula): 1 before x0,
    /// 1 − dt β f² inside, 1 − dt β beyond x1, never negative; only fluid is touched.
    #[test]
    fn follows_the_formula() {
        let z = DampingZone {
            x0: 0.0,
            x1: 3.0,
            beta: 10.0,
            vertical_only: false,
        };
        let dt = 1e-3;
        assert_eq!(z.factor(-1.0, dt), 1.0);
        assert!((z.factor(1.5, dt) - (1.0 - dt * 10.0 * 0.25)).abs() < 1e-15);
        assert!((z.factor(4.0, dt) - (1.0 - dt * 10.0)).abs() < 1e-15);
        assert_eq!(z.factor(4.0, 1.0), 0.0);
        let back = DampingZone {
            x0: 0.0,
            x1: -2.0,
            ..z
        };
        assert!((back.factor(-1.0, dt) - (1.0 - dt * 10.0 * 0.25)).abs() < 1e-15);
        let mut p = Particles::default();
        p.push([1.5, 0.0, 0.0], [1.0, 0.0, 1.0], 1000.0, Kind::Fluid, 0);
        p.push([1.5, 0.0, 0.0], [1.0, 0.0, 1.0], 1000.0, Kind::Wall, 1);
        apply(
            &[DampingZone {
                vertical_only: true,
                ..z
            }],
            dt,
            &mut p,
        );
        let s = (1.0 - dt * 10.0 * 0.25) as f32;
        assert_eq!(p.vel[0], [1.0, 0.0, s]);
        assert_eq!(p.vel[1], [1.0, 0.0, 1.0]);
    }
}
