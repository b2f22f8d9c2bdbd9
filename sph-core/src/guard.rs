//! The instability guard: a run that goes non-finite, leaves the density band, or whose time
//! step collapses stops with a message that says when, where and the likely cause.

use crate::model::Model;
use crate::particles::{Kind, Particles};
use rayon::prelude::*;
use std::fmt;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InstabilityKind {
    NonFinite,
    DensityHigh,
    DensityLow,
    DtCollapse,
    /// A rigid body failed (see [`Instability::body`]).
    Body,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Instability {
    pub kind: InstabilityKind,
    /// Simulated time at the end of the failed step, and its number.
    pub time: f64,
    pub step: u64,
    pub particle_id: u32,
    pub position: [f64; 3],
    /// The offending value (density, or the time step).
    pub value: f64,
    pub limit: f64,
    /// Largest fluid speed at the failure (m/s) and the speed of sound, for the diagnosis.
    pub vmax: f64,
    pub c0: f64,
    /// What the bodies reported, for [`InstabilityKind::Body`].
    pub body: Option<Box<crate::bodies::BodyFailure>>,
}

impl Instability {
    pub fn likely_cause(&self) -> &str {
        if let Some(b) = &self.body {
            return &b.cause;
        }
        if self.vmax * 10.0 > self.c0 && self.kind != InstabilityKind::NonFinite {
            return "the flow (up to {vmax} m/s) is faster than a tenth of the speed of sound \
                    (c0 = {c0} m/s): weak compressibility no longer holds; raise c0 or coefsound";
        }
        match self.kind {
            InstabilityKind::NonFinite => {
                "a value became NaN or infinite: usually a time step too large for the flow \
                 (lower cfl), or particles that penetrated a wall and met at zero distance"
            }
            InstabilityKind::DensityHigh => {
                "over-compression: the flow is faster than the speed of sound allows (raise c0 or \
                 coefsound), the time step is too large (lower cfl), or fluid is leaking into a wall"
            }
            InstabilityKind::DensityLow => {
                "strong tension: a fragmented free surface or a wall pulling fluid; artificial \
                 viscosity (alpha) or density diffusion (delta) may be off or too small"
            }
            InstabilityKind::DtCollapse => {
                "a huge acceleration: two particles nearly coincide or a particle crossed a wall; \
                 check the geometry near the position given and the wall layers (at least 2h thick)"
            }
            InstabilityKind::Body => "a rigid body failed",
        }
    }
}

impl fmt::Display for Instability {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let what = match self.kind {
            InstabilityKind::NonFinite => "non-finite position, velocity or density".to_string(),
            InstabilityKind::DensityHigh => {
                format!(
                    "density {:.2} kg/m³ above the limit {:.2}",
                    self.value, self.limit
                )
            }
            InstabilityKind::DensityLow => {
                format!(
                    "density {:.2} kg/m³ below the limit {:.2}",
                    self.value, self.limit
                )
            }
            InstabilityKind::DtCollapse => {
                format!(
                    "time step {:.3e} s below the limit {:.3e} s",
                    self.value, self.limit
                )
            }
            InstabilityKind::Body => match &self.body {
                Some(b) => format!("body '{}': {}", b.body, b.what),
                None => "a rigid body failed".to_string(),
            },
        };
        let [x, y, z] = self.position;
        let cause = self
            .likely_cause()
            .replace("{vmax}", &format!("{:.3}", self.vmax))
            .replace("{c0}", &format!("{:.3}", self.c0));
        let at = match self.body {
            Some(_) => "its centre of mass".to_string(),
            None => format!("particle {}", self.particle_id),
        };
        write!(
            f,
            "unstable at t = {:.6} s (step {}): {what} at {at} (x = {x:.4}, y = {y:.4}, z = {z:.4} m); likely cause: {cause}",
            self.time, self.step
        )
    }
}

impl std::error::Error for Instability {}

/// Finds the first fluid particle (lowest index) that is non-finite or outside the density band.
pub fn check(model: &Model, p: &Particles, time: f64, step: u64) -> Result<(), Instability> {
    let (lo, hi) = (model.guard.rho_min as f32, model.guard.rho_max as f32);
    let bad = (0..p.len())
        .into_par_iter()
        .with_min_len(2048)
        .find_first(|&i| {
            if p.kind[i] != Kind::Fluid {
                return false;
            }
            let r = p.rho[i];
            let v = p.vel[i];
            let x = p.pos[i];
            let ok = r >= lo
                && r <= hi
                && v.iter().all(|c| c.is_finite())
                && x.iter().all(|c| c.is_finite());
            !ok
        });
    let Some(i) = bad else { return Ok(()) };
    let r = p.rho[i];
    let finite = r.is_finite()
        && p.vel[i].iter().all(|v| v.is_finite())
        && p.pos[i].iter().all(|v| v.is_finite());
    let (kind, limit) = if !finite {
        (InstabilityKind::NonFinite, f64::NAN)
    } else if r > hi {
        (InstabilityKind::DensityHigh, hi as f64)
    } else {
        (InstabilityKind::DensityLow, lo as f64)
    };
    Err(Instability {
        kind,
        time,
        step,
        particle_id: p.id[i],
        position: p.pos[i],
        value: r as f64,
        limit,
        vmax: max_speed(p),
        c0: model.c0(),
        body: None,
    })
}

/// Index of the fluid particle with the largest acceleration (a NaN counts as the largest).
pub fn fastest(ace: impl Iterator<Item = [f32; 3]>, kind: &[Kind]) -> usize {
    let mut best = (0usize, -1.0f32);
    for (i, (a, &k)) in ace.zip(kind).enumerate() {
        let a2 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
        if k == Kind::Fluid && (a2 > best.1 || a2.is_nan()) {
            best = (i, if a2.is_nan() { f32::INFINITY } else { a2 });
        }
    }
    best.0
}

/// Largest fluid speed (m/s).
pub fn max_speed(p: &Particles) -> f64 {
    (0..p.len())
        .into_par_iter()
        .filter(|&i| p.kind[i] == Kind::Fluid)
        .map(|i| {
            let v = p.vel[i];
            ((v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) as f64).sqrt()
        })
        .filter(|v| v.is_finite())
        .reduce(|| 0.0, f64::max)
}
