//! The `inlet` and `outlet` sections of a scene: x-normal open boundaries (PHYSICS.md "Open
//! boundaries"), the inlet driven by a wave model of the `waves` crate.

use serde::{Deserialize, Serialize};

fn eight() -> u32 {
    8
}
fn yes() -> bool {
    true
}
fn is_zero(v: &f64) -> bool {
    *v == 0.0
}
fn components() -> usize {
    128
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BufferDensity {
    /// Corrected interpolation from the fluid across the plane (as mDBC).
    #[default]
    Extrapolated,
    Hydrostatic,
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WaveOrder {
    #[default]
    Linear,
    Second,
}

/// The wave an inlet makes. Coordinates of the wave are the scene's x and y; its z is
/// measured from the inlet's still-water level.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "snake_case")]
pub enum WaveSpec {
    /// Zero velocity at the still-water level.
    Still,
    /// A regular wave of height H (m, crest to trough) and period T (s), crest at x = 0 at
    /// t = 0 plus `phase` (rad).
    Regular {
        height: f64,
        period: f64,
        #[serde(default)]
        order: WaveOrder,
        #[serde(default)]
        phase: f64,
    },
    /// A focused group (Gaussian amplitude spectrum, the paper's Eq. 11–12): a paper `case`
    /// ("T12NB3", …) or `amplitude` A (m) and `peak_period` Tp (s); linear focus at
    /// (`focus_x`, `focus_t`).
    Focused {
        #[serde(default)]
        case: Option<String>,
        #[serde(default)]
        amplitude: Option<f64>,
        #[serde(default)]
        peak_period: Option<f64>,
        #[serde(default = "second")]
        order: WaveOrder,
        #[serde(default = "components")]
        components: usize,
        #[serde(default)]
        focus_x: f64,
        #[serde(default)]
        focus_t: f64,
        /// Iterative-focusing input correction, nodes [ω (rad/s), gain, phase shift (rad)]
        /// (`spindrift study focus` writes it); the comparison with theory always uses the
        /// uncorrected group, the target.
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        correction: Vec<[f64; 3]>,
    },
    /// The paper's time-series input (the `waves` crate's CSV v1), path relative to the
    /// working directory.
    TimeSeries { path: String },
}

impl WaveSpec {
    /// A focused group's input correction (empty for any other wave, or none).
    pub fn correction(&self) -> &[[f64; 3]] {
        match self {
            WaveSpec::Focused { correction, .. } => correction,
            _ => &[],
        }
    }

    /// Removes and returns the correction, leaving the wave uncorrected.
    pub fn take_correction(&mut self) -> Vec<[f64; 3]> {
        match self {
            WaveSpec::Focused { correction, .. } => std::mem::take(correction),
            _ => vec![],
        }
    }
}

fn second() -> WaveOrder {
    WaveOrder::Second
}

/// An inlet at x with the fluid on its +x side; buffer layers lie at x − layers·dp … x.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Inlet {
    pub x: f64,
    #[serde(default = "eight")]
    pub layers: u32,
    /// Height of the bed (m): the lowest buffer row lies dp/2 above it.
    pub bed: f64,
    pub still_water_level: f64,
    /// Highest level the surface may reach at the inlet (top of the buffer lattice).
    pub z_max: f64,
    /// Lateral range [y_min, y_max] in 3-D (default: the domain's).
    #[serde(default)]
    pub y: Option<[f64; 2]>,
    #[serde(default)]
    pub density: BufferDensity,
    pub wave: WaveSpec,
    /// Seconds over which η and u rise from 0 (half a cosine); 0 = none.
    #[serde(default)]
    pub ramp: f64,
    /// A steady current (m/s along +x, uniform over the depth) through the inlet, ramped
    /// like a wave; only over still water (`wave: still`): waves riding on a current need the
    /// Doppler-shifted dispersion, which the wave models do not have. The outlet must let it
    /// leave (`velocity: radiating` or `zero_gradient`).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub current: f64,
    /// Regular waves: cancel the mean mass flux of the wave (its Stokes drift through the
    /// plane) with a uniform return current, as a closed flume does, so the mean level
    /// does not rise.
    #[serde(default = "yes")]
    pub return_current: bool,
    /// Returns the water the flume loses through its planes with a slow uniform current at
    /// the inlet (sph-core `LevelControl`); absent: none.
    #[serde(default)]
    pub level_control: Option<LevelControlSpec>,
}

/// `inlet.level_control`: the relaxation time of the flume's water volume and the low-pass
/// that keeps the waves' own flux through the plane out of the correction.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LevelControlSpec {
    /// Seconds over which a deficit of water is returned.
    pub tau: f64,
    /// Seconds of the deficit's low-pass (one wave period or more).
    pub filter: f64,
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OutletVelocity {
    /// The fluid's velocity 2h inside the plane: lets a current leave as it comes, but also
    /// lets the water drain (measured: a regular-wave flume lost 7% of its water in 15 s, the
    /// crests spilling over a still-level buffer), so it is not the default.
    ZeroGradient,
    /// u = U + √(g/d) (η − still_water_level), uniform over the depth, with η the fluid's
    /// mean surface next to the plane (needs `level: free`) and U the inlet's current carried
    /// to this depth and ramped with it: the linear long-wave radiation condition, which
    /// passes a long wave out (a surge, a current's start-up) instead of reflecting it back
    /// up the flume.
    Radiating,
    /// Zero: behind a damping zone the outlet only trims the level to the still-water level.
    #[default]
    Still,
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OutletLevel {
    /// The still-water level.
    #[default]
    Still,
    /// The fluid's own surface 2h inside the plane.
    Free,
}

/// An outlet at x with the fluid on its −x side; buffer layers lie at x … x + layers·dp.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Outlet {
    pub x: f64,
    #[serde(default = "eight")]
    pub layers: u32,
    pub bed: f64,
    pub still_water_level: f64,
    pub z_max: f64,
    #[serde(default)]
    pub y: Option<[f64; 2]>,
    #[serde(default)]
    pub density: BufferDensity,
    #[serde(default)]
    pub velocity: OutletVelocity,
    #[serde(default)]
    pub level: OutletLevel,
}
