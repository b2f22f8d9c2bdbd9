//! The immutable description of a run: constants, kernel, wall treatment, domain, limits.

use crate::eos::Eos;
use crate::kernel::Wendland;
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Dim {
    /// x–z plane; y is unused (always 0).
    Two,
    Three,
}

impl Dim {
    pub fn n(self) -> usize {
        match self {
            Dim::Two => 2,
            Dim::Three => 3,
        }
    }
}

/// Axis-aligned box.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Aabb {
    pub min: [f64; 3],
    pub max: [f64; 3],
}

impl Aabb {
    pub fn contains(&self, p: [f64; 3]) -> bool {
        (0..3).all(|k| p[k] >= self.min[k] && p[k] <= self.max[k])
    }
}

/// Density diffusion term D_a of the continuity equation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Diffusion {
    None,
    /// Molteni and Colagrossi (2009): no hydrostatic correction.
    MolteniColagrossi {
        delta: f64,
    },
    /// Fourtakas et al. (2019): the hydrostatic part is removed before diffusing.
    Fourtakas {
        delta: f64,
    },
}

/// How wall particles get their density (and the velocity the fluid sees).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum WallTreatment {
    /// Dynamic boundary condition (Crespo et al. 2007): wall density from continuity,
    /// never below ρ0.
    Dbc,
    /// Modified DBC (English et al. 2022): density extrapolated from a ghost node mirrored
    /// across the wall; `slip` says which wall velocity the fluid's viscous term sees.
    /// `corrector` refreshes the walls again before the symplectic corrector; without it the
    /// corrector uses the predictor's wall values, as DualSPHysics does by default
    /// (`MdbcCorrector` off), which saves one of the step's two ghost interpolations.
    Mdbc { slip: WallSlip, corrector: bool },
}

/// The velocity an mDBC wall particle shows the fluid's viscous term (the artificial
/// viscosity's and the laminar term's), from v̄, the Shepard mean of the fluid's velocity at
/// its ghost node, and n, the unit mirror direction into the fluid.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum WallSlip {
    /// −v̄: the wall's velocity (0 for a fixed wall) is the mean of the fluid's and the
    /// wall's, as a no-slip wall needs (2 v_wall − v̄ for a fixed wall; a moving body's
    /// 2 v_wall is not added yet).
    NoSlip,
    /// v̄ − 2((v̄ − v_wall)·n) n: the fluid's tangential velocity kept, its normal velocity
    /// relative to the wall mirrored. The wall resists compression but exerts no shear, what
    /// a wall needs whose boundary layer is much thinner than dp (a surge at laboratory scale
    /// and above).
    FreeSlip,
    /// The wall particle's own velocity (0 for a fixed wall): half the shear of no-slip.
    WallVelocity,
}

impl WallSlip {
    /// Whether the wall shows a velocity mirrored from the fluid's (kept per wall particle
    /// by the refresh), not its own.
    pub fn mirrors(self) -> bool {
        self != WallSlip::WallVelocity
    }
}

impl WallTreatment {
    /// Whether the walls show the viscous term a velocity mirrored from the fluid's.
    pub fn mirrors(self) -> bool {
        matches!(self, WallTreatment::Mdbc { slip, .. } if slip.mirrors())
    }
}

/// A turbulent wall law at mDBC walls (`crate::wall_law`): the walls' viscous term sees a
/// free-slip velocity and the wall's shear on the fluid comes from the log law of the wall.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct WallLaw {
    /// Equivalent sand roughness k_s (m); 0: a smooth wall.
    pub roughness: f64,
    /// The fluid's molecular kinematic viscosity (m²/s).
    pub nu: f64,
}

/// Limits of the instability guard.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GuardLimits {
    pub rho_min: f64,
    pub rho_max: f64,
    /// The run stops when the next time step falls below this.
    pub dt_min: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Model {
    pub dim: Dim,
    pub dp: f64,
    pub h: f64,
    pub kernel: Wendland,
    pub eos: Eos,
    /// Mass of every particle, ρ0 dp^d.
    pub mass: f64,
    pub gravity: [f64; 3],
    /// Monaghan's α (0 disables artificial viscosity).
    pub alpha: f64,
    /// Kinematic viscosity of the laminar (Lo and Shao 2002) term; 0 disables it.
    pub nu: f64,
    pub diffusion: Diffusion,
    pub walls: WallTreatment,
    pub cfl: f64,
    /// Particles leaving this box are removed and counted.
    pub domain: Aabb,
    /// Periodic lengths along x and y: the domain's extent on that axis when set.
    pub periodic: [bool; 2],
    pub guard: GuardLimits,
    /// Damping zones, applied after each corrector (none: no cost).
    pub damping: Vec<crate::damping::DampingZone>,
    /// Mirror vector x_ghost − x_wall of each wall particle, indexed by particle id
    /// (wall ids are 0..n_wall); zero where no ghost applies (keeps ρ0).
    pub ghost: Vec<[f32; 3]>,
    /// The walls' shear from a wall law (with a free-slip `WallSlip`), or None.
    #[serde(default)]
    pub wall_law: Option<WallLaw>,
}

impl Model {
    pub fn rho0(&self) -> f64 {
        self.eos.rho0()
    }

    pub fn c0(&self) -> f64 {
        self.eos.c0()
    }

    /// η² = 0.01 h², the regulariser of the viscous and diffusive terms.
    pub fn eta2(&self) -> f64 {
        0.01 * self.h * self.h
    }

    /// The first time step: the acoustic limit with fluid at rest (DualSPHysics's DtIni).
    pub fn dt_initial(&self) -> f64 {
        self.cfl * self.h / self.c0()
    }

    pub fn g_abs(&self) -> f64 {
        let g = self.gravity;
        (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt()
    }
}
