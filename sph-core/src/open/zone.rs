//! One open-boundary zone: its plane, its buffer lattice and its rules.

use super::Inflow;
use crate::model::Model;
use std::sync::Arc;

/// What velocity the buffer takes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum VelocityRule {
    /// The inflow's velocity at each buffer point.
    Imposed,
    /// The fluid's velocity 2h inside the plane, row by row (an outlet that lets the flow
    /// leave as it comes).
    ZeroGradient,
    /// A uniform outward velocity `mean + gain (η − level)`, with η the fluid's mean surface
    /// just inside the plane (from its mass, `radiating::surface`): the linear long-wave
    /// radiation condition, for which a wave leaving the plane carries u' = √(g/d) η' (gain = √(g/d)),
    /// so the plane passes it out instead of reflecting it as a fixed velocity or a fixed
    /// level would. `mean` is the steady outflow (a current's speed), grown over `ramp`
    /// seconds as the inflow that feeds it is.
    Radiating {
        mean: f64,
        ramp: f64,
        gain: f64,
        level: f64,
    },
}

/// Where the buffer's free surface is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LevelRule {
    /// The inflow's elevation at each buffer point.
    Imposed,
    /// The fluid's own surface 2h inside the plane (elevation gauge), column by column.
    Free,
}

/// How the buffer gets its density.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DensityRule {
    /// From the fluid, by the first-order corrected interpolation at the point mirrored
    /// across the plane (as mDBC), extrapolated back.
    Extrapolated,
    /// ρ(p = ρ0 g (η − z)) under the buffer's level.
    Hydrostatic,
}

/// A uniform normal current added to an imposed inflow that returns the water the run has
/// lost through its planes (or takes back what it gained): u_c = D V_p / (A τ), with D the
/// fluid deficit in particles (initial − expected, every plane and the domain's edges
/// counted) low-passed over `filter` seconds, V_p = dp^dim one particle's volume and A the
/// zone's wetted cross-section. It relaxes the water volume toward the initial one with time
/// constant τ, as a wavemaker's drift correction does. The low-pass keeps the wave's own
/// oscillating flux through the plane (about H L / 4π each way per period) out of the current;
/// a filter of one wave period passes a fifth of it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LevelControl {
    pub tau: f64,
    pub filter: f64,
    /// Wetted area of the plane (m², or m in 2-D): depth × width.
    pub cross_section: f64,
}

impl LevelControl {
    /// The normal current (m/s, into the fluid) for a filtered deficit of `deficit` particles.
    pub fn current(&self, deficit: f64, particle_volume: f64) -> f64 {
        deficit * particle_volume / (self.cross_section * self.tau)
    }
}

/// A plane normal to x or y with the fluid on the side the normal points to.
#[derive(Clone)]
pub struct Zone {
    /// 0: the plane is x = `at`; 1: y = `at` (3-D only).
    pub axis: usize,
    /// +1: the fluid lies at larger coordinates (an inlet at the upstream end); −1: smaller.
    pub sign: f64,
    pub at: f64,
    /// Buffer layers of dp (8 in the paper; at least 2h/dp so the fluid has full support).
    pub layers: u32,
    /// Range of the other horizontal axis the zone covers (3-D; ignored in 2-D).
    pub lateral: [f64; 2],
    /// Vertical range of the lattice (bed to the highest level the surface may reach).
    pub z: [f64; 2],
    pub velocity: VelocityRule,
    pub level: LevelRule,
    pub density: DensityRule,
    pub inflow: Arc<dyn Inflow>,
    /// Only with an imposed velocity; None: the inflow as it is.
    pub level_control: Option<LevelControl>,
}

impl std::fmt::Debug for Zone {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Zone")
            .field("axis", &self.axis)
            .field("sign", &self.sign)
            .field("at", &self.at)
            .field("layers", &self.layers)
            .field("lateral", &self.lateral)
            .field("z", &self.z)
            .field("velocity", &self.velocity)
            .field("level", &self.level)
            .field("density", &self.density)
            .field("level_control", &self.level_control)
            .finish_non_exhaustive()
    }
}

impl Zone {
    /// An x-normal zone with the paper's defaults: 8 layers, imposed velocity and level,
    /// extrapolated density.
    pub fn x_plane(at: f64, sign: f64, z: [f64; 2], inflow: Arc<dyn Inflow>) -> Self {
        Self {
            axis: 0,
            sign,
            at,
            layers: 8,
            lateral: [0.0, 0.0],
            z,
            velocity: VelocityRule::Imposed,
            level: LevelRule::Imposed,
            density: DensityRule::Extrapolated,
            inflow,
            level_control: None,
        }
    }

    pub fn lateral_axis(&self) -> usize {
        1 - self.axis
    }

    /// Signed distance from the plane, positive on the fluid side.
    #[inline]
    pub fn depth_in(&self, x: &[f64; 3]) -> f64 {
        self.sign * (x[self.axis] - self.at)
    }

    /// The point of a row at signed distance d from the plane.
    #[inline]
    pub fn point(&self, row: [f64; 2], d: f64) -> [f64; 3] {
        let mut x = [0.0; 3];
        x[self.axis] = self.at + self.sign * d;
        x[self.lateral_axis()] = row[0];
        x[2] = row[1];
        x
    }

    /// Whether x lies across the plane from the fluid within the zone's lateral range.
    #[inline]
    pub fn outside(&self, x: &[f64; 3], dim3: bool) -> bool {
        if self.depth_in(x) >= 0.0 {
            return false;
        }
        let l = x[self.lateral_axis()];
        !dim3 || (l >= self.lateral[0] && l <= self.lateral[1])
    }

    /// (lateral, z) of each row on the dp lattice (min + (i + ½) dp, as the fluid blocks).
    pub fn rows(&self, dim3: bool, dp: f64) -> Vec<[f64; 2]> {
        let n = |a: f64, b: f64| ((b - a) / dp).round().max(0.0) as i64;
        let lat: Vec<f64> = if dim3 {
            (0..n(self.lateral[0], self.lateral[1]).max(1))
                .map(|i| self.lateral[0] + (i as f64 + 0.5) * dp)
                .collect()
        } else {
            vec![0.0]
        };
        let mut rows = vec![];
        for &l in &lat {
            for j in 0..n(self.z[0], self.z[1]) {
                rows.push([l, self.z[0] + (j as f64 + 0.5) * dp]);
            }
        }
        rows
    }

    pub(super) fn check(&self, model: &Model) -> Result<(), String> {
        let dim3 = model.dim.n() == 3;
        if self.axis > 1 || (!dim3 && self.axis != 0) {
            return Err(format!(
                "axis {} (allowed: 0 = x, or 1 = y in 3-D)",
                self.axis
            ));
        }
        if self.sign != 1.0 && self.sign != -1.0 {
            return Err(format!("normal sign {} (allowed: +1 or −1)", self.sign));
        }
        if let Some(c) = &self.level_control {
            if self.velocity != VelocityRule::Imposed {
                return Err("a level control on a zone whose velocity is not imposed".into());
            }
            for (name, v) in [
                ("tau", c.tau),
                ("filter", c.filter),
                ("cross_section", c.cross_section),
            ] {
                if !(v > 0.0 && v.is_finite()) {
                    return Err(format!("level control {name} = {v} (allowed: > 0)"));
                }
            }
        }
        if self.layers == 0 {
            return Err("0 layers (allowed: at least 1; 8 is the paper's)".into());
        }
        if self.z[1] - self.z[0] < model.dp {
            return Err(format!(
                "vertical range {:?} (allowed: at least one dp = {} high)",
                self.z, model.dp
            ));
        }
        let far = self.at - self.sign * self.layers as f64 * model.dp;
        let d = &model.domain;
        let (lo, hi) = (d.min[self.axis], d.max[self.axis]);
        if far < lo || far > hi || self.at < lo || self.at > hi {
            return Err(format!(
                "buffer from {} to {} on axis {} leaves the domain [{lo}, {hi}]",
                self.at, far, self.axis
            ));
        }
        if self.z[0] < d.min[2] || self.z[1] > d.max[2] {
            return Err(format!(
                "vertical range {:?} leaves the domain [{}, {}]",
                self.z, d.min[2], d.max[2]
            ));
        }
        Ok(())
    }
}
