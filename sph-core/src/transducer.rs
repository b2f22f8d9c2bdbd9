//! A pressure transducer on a wall or a body: the pressure on the wetted surface itself,
//! averaged over the sensor's face, as a flush-mounted gauge reads it.
//!
//! Each point of the face reads the fluid by the first-order corrected interpolation that
//! mDBC uses for its ghosts (`corrected`), centred on the surface point: the wall cuts the
//! kernel's support in half there, and the corrected system reproduces a linear density
//! field exactly across the cut, where a Shepard average over the fluid leans toward the
//! fluid a smoothing length away (lower in a hydrostatic column, and it misses the
//! steepest part of an impact). The wall particles' own values are not used: under mDBC
//! they are this same extrapolation taken further, behind the surface, and under DBC they
//! carry the density that keeps the fluid a gap away, not the pressure on the face. Reading
//! the fluid also works for both wall treatments and for bodies.

use crate::corrected::density_near;
use crate::grid::Grid;
use crate::model::Model;
use crate::particles::Particles;
use crate::rigid::cross;

/// A flush-mounted pressure sensor: the centre of its face on the wetted surface, the
/// surface's normal into the fluid and the face's diameter (0: a point).
#[derive(Clone, Debug, PartialEq)]
pub struct Transducer {
    pub centre: [f64; 3],
    /// Unit normal into the fluid.
    pub normal: [f64; 3],
    pub diameter: f64,
    /// The points the face is averaged over, with their weights (summing to 1).
    points: Vec<([f64; 3], f64)>,
}

/// One reading: the mean over the face and the value at its centre (Pa).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reading {
    pub face: f64,
    pub centre: f64,
}

impl Transducer {
    /// `normal` need not be unit length but must not be zero. In 2-D (the x–z plane) the face
    /// is a segment of the wall's trace; in 3-D a disc in the wall's tangent plane. The
    /// points sample it at about dp/2, finer than the kernel's smoothing length over which the
    /// interpolated pressure varies.
    pub fn new(centre: [f64; 3], normal: [f64; 3], diameter: f64, dim3: bool, dp: f64) -> Self {
        let len = normal.iter().map(|c| c * c).sum::<f64>().sqrt();
        let n = normal.map(|c| c / len);
        let points = if diameter <= 0.0 {
            vec![(centre, 1.0)]
        } else if dim3 {
            disc(centre, n, diameter, dp)
        } else {
            segment(centre, n, diameter, dp)
        };
        Self {
            centre,
            normal: n,
            diameter,
            points,
        }
    }

    pub fn points(&self) -> &[([f64; 3], f64)] {
        &self.points
    }

    /// The pressure over the face now; a point with no fluid in reach reads 0 (the gauge
    /// pressure of a dry face). `grid` must match the particles' positions.
    pub fn read(&self, model: &Model, grid: &Grid, p: &Particles) -> Reading {
        let at = |x: [f64; 3]| {
            density_near(model.dim.n() == 3, &model.kernel, model.mass, grid, p, x)
                .map_or(0.0, |rho| model.eos.pressure(rho))
        };
        let face = self.points.iter().map(|&(x, w)| w * at(x)).sum::<f64>();
        // A point sensor's face is its centre: one interpolation, not two.
        let centre = match self.points.as_slice() {
            [(x, _)] if *x == self.centre => face,
            _ => at(self.centre),
        };
        Reading { face, centre }
    }
}

/// Midpoints of equal parts of the face's trace in the x–z plane.
fn segment(c: [f64; 3], n: [f64; 3], d: f64, dp: f64) -> Vec<([f64; 3], f64)> {
    let t = [n[2], 0.0, -n[0]];
    let k = (d / (0.5 * dp)).ceil().max(1.0) as usize;
    (0..k)
        .map(|i| {
            let s = d * ((i as f64 + 0.5) / k as f64 - 0.5);
            ([c[0] + s * t[0], c[1], c[2] + s * t[2]], 1.0 / k as f64)
        })
        .collect()
}

/// Rings of equal area, each point weighted by its share of its ring: ring j's points at
/// radius R√((j + ½)/M), about dp/2 apart, so that the weights integrate r² (and any field
/// linear in the plane) over the disc exactly.
fn disc(c: [f64; 3], n: [f64; 3], d: f64, dp: f64) -> Vec<([f64; 3], f64)> {
    // Any vector not along n, then two tangents by cross products.
    let a = if n[0].abs() < 0.9 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let t1 = unit(cross(n, a));
    let t2 = cross(n, t1);
    let r = 0.5 * d;
    let rings = (r / (0.5 * dp)).ceil().max(2.0) as usize;
    let mut out = vec![];
    for j in 0..rings {
        let rho = r * ((j as f64 + 0.5) / rings as f64).sqrt();
        let k = (std::f64::consts::TAU * rho / (0.5 * dp)).ceil().max(3.0) as usize;
        let w = 1.0 / (rings * k) as f64;
        for i in 0..k {
            let phi = std::f64::consts::TAU * (i as f64 + 0.5 * (j % 2) as f64) / k as f64;
            let (u, v) = (rho * phi.cos(), rho * phi.sin());
            out.push(([0, 1, 2].map(|m| c[m] + u * t1[m] + v * t2[m]), w));
        }
    }
    out
}

fn unit(a: [f64; 3]) -> [f64; 3] {
    let l = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    a.map(|c| c / l)
}

#[cfg(test)]
mod tests;
