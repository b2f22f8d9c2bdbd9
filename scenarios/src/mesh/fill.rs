//! Particles from a placed mesh, on the dp lattice that starts at the mesh's lower corner (as a
//! box's starts at its `min`, so that a box-shaped mesh gives the box's particles): the points
//! behind the wetted surface and within `layers` spacings of it (all of a solid's inside when
//! no `layers`), each with its mDBC mirror vector through the closest point of the surface,
//! which makes edges and corners mirror through the edge or corner point.

use super::Placed;
use crate::geometry::{at, WallParticle};
use rayon::prelude::*;

/// The particles of a mesh shape, in lattice order (z, then y, then x).
pub fn particles(m: &Placed, dim: u32, dp: f64, layers: Option<u32>) -> Vec<WallParticle> {
    // A sheet's particles lie behind its surface, beyond its bounding box where it is flat.
    let grow = if m.solid {
        0
    } else {
        layers.unwrap_or(0) as i64
    };
    let reach = layers.map_or(f64::INFINITY, |l| l as f64 * dp);
    let range = |k: usize| {
        let n = ((m.max[k] - m.min[k]) / dp).round() as i64;
        -grow..n + 1 + grow
    };
    let ys: Vec<f64> = if dim == 2 {
        vec![0.0]
    } else {
        range(1).map(|j| at(m.min[1], j, dp)).collect()
    };
    let levels: Vec<i64> = range(2).collect();
    let per_level: Vec<Vec<WallParticle>> = levels
        .par_iter()
        .map(|&k| {
            let z = at(m.min[2], k, dp);
            let mut out = vec![];
            for &y in &ys {
                for i in range(0) {
                    let x = [at(m.min[0], i, dp), y, z];
                    let (p, behind) = m.project(x);
                    let d = [p[0] - x[0], p[1] - x[1], p[2] - x[2]];
                    let dist = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
                    if !behind || dist > reach {
                        continue;
                    }
                    let mut ghost = [
                        (2.0 * d[0]) as f32,
                        (2.0 * d[1]) as f32,
                        (2.0 * d[2]) as f32,
                    ];
                    if dim == 2 {
                        ghost[1] = 0.0;
                    }
                    out.push(WallParticle { pos: x, ghost });
                }
            }
            out
        })
        .collect();
    per_level.into_iter().flatten().collect()
}

/// True where `x` lies inside a solid mesh or behind a sheet (no fluid is placed there).
pub fn inside(m: &Placed, x: [f64; 3], dim: u32) -> bool {
    if m.solid {
        let axes: &[usize] = if dim == 2 { &[0, 2] } else { &[0, 1, 2] };
        if axes.iter().any(|&k| x[k] <= m.min[k] || x[k] >= m.max[k]) {
            return false;
        }
    }
    m.project(x).1
}
