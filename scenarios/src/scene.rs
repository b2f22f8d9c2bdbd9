//! The scene file (JSON, SI units), format version 1. `docs/scene-format.md` documents every
//! field; unknown keys are refused with their path.

pub use crate::joints::Joint;
use serde::{Deserialize, Serialize};

pub const FORMAT: u32 = 1;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    pub format: u32,
    pub name: String,
    /// 2 (x–z plane) or 3.
    pub dim: u32,
    /// Initial particle spacing (m).
    pub dp: f64,
    /// Simulated time at which the run ends (s).
    pub end_time: f64,
    #[serde(default)]
    pub domain: Option<Domain>,
    #[serde(default)]
    pub physics: Physics,
    pub fluid: Vec<FluidBlock>,
    #[serde(default)]
    pub walls: Vec<Wall>,
    #[serde(default)]
    pub damping: Vec<Damping>,
    /// Rigid bodies coupled to the fluid (none: no coupling cost).
    #[serde(default)]
    pub bodies: Vec<Body>,
    #[serde(default)]
    pub coupling: Coupling,
    /// Open boundaries (`scene_open`): a wave-making inlet and an outlet.
    #[serde(default)]
    pub inlet: Option<crate::scene_open::Inlet>,
    #[serde(default)]
    pub outlet: Option<crate::scene_open::Outlet>,
    #[serde(default)]
    pub gauges: Vec<Gauge>,
    #[serde(default)]
    pub output: Output,
}

impl Scene {
    /// Which of x and y wrap around (no walls and no domain edge across them).
    pub fn periodic(&self) -> [bool; 2] {
        self.domain
            .as_ref()
            .map_or([false; 2], |d| [d.periodic_x, d.periodic_y])
    }
}

/// Particles leaving the domain are removed and counted. Default: the particles' bounding box
/// grown by 2h, and upward by its own height (room for splashes).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Domain {
    pub min: [f64; 3],
    pub max: [f64; 3],
    #[serde(default)]
    pub periodic_x: bool,
    #[serde(default)]
    pub periodic_y: bool,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EosKind {
    Linear,
    Tait,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DiffusionKind {
    None,
    Molteni,
    Fourtakas,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WallKind {
    Dbc,
    Mdbc,
}

/// Which backend computes the step.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BackendKind {
    /// The CPU backend (rayon): runs every scene.
    #[default]
    Cpu,
    /// The device backend (wgpu); a scene it cannot run yet is refused, naming the feature.
    Gpu,
    /// The device where a GPU adapter is present and the scene is one it runs, else the CPU;
    /// the summary says which and why.
    Auto,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Slip {
    /// The fluid's viscous term sees −v_ghost at the wall (the Shepard mean of the fluid's
    /// velocity at the ghost, mirrored): 2 v_wall − v_ghost for a fixed wall. A moving body
    /// does not add its own 2 v_wall yet (docs/bodies.md, Limits).
    NoSlip,
    /// The fluid's tangential velocity at the ghost kept and its normal velocity relative to
    /// the wall mirrored: no shear from the wall (`sph_core::WallSlip::FreeSlip`).
    FreeSlip,
    /// Wall velocity seen by the fluid is the wall's own (zero for fixed walls).
    WallVelocity,
    /// Free slip for the viscous term, and the wall's shear from the log law of the wall
    /// with `wall_roughness` and `wall_nu` (`sph_core::wall_law`).
    WallLaw,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Physics {
    pub rho0: f64,
    pub gravity: [f64; 3],
    pub eos: EosKind,
    pub gamma: f64,
    /// Speed of sound (m/s); when absent, c0 = coefsound · √(g · h_ref).
    pub c0: Option<f64>,
    pub coefsound: f64,
    /// Reference depth for c0 (m); default: the height of the fluid.
    pub h_ref: Option<f64>,
    /// h = coefh · √d · dp, unless `h_over_dp` is given.
    pub coefh: f64,
    pub h_over_dp: Option<f64>,
    pub cfl: f64,
    /// Monaghan's artificial viscosity α.
    pub alpha: f64,
    /// Kinematic viscosity for the laminar term (m²/s); 0 = off.
    pub nu: f64,
    pub diffusion: DiffusionKind,
    pub delta: f64,
    pub walls: WallKind,
    pub mdbc_slip: Slip,
    /// The walls' equivalent sand roughness k_s (m) for `mdbc_slip` = `wall_law`; 0: smooth.
    pub wall_roughness: f64,
    /// The fluid's molecular kinematic viscosity (m²/s) for `mdbc_slip` = `wall_law`.
    pub wall_nu: f64,
    /// Refresh mDBC walls before the corrector too (else it reuses the predictor's).
    pub mdbc_corrector: bool,
    /// Initial fluid density from hydrostatics (surface at each block's top).
    pub hydrostatic_init: bool,
    /// The density band of the instability guard, as fractions of ρ0.
    pub rho_min_ratio: f64,
    pub rho_max_ratio: f64,
    /// The run stops if dt falls below this fraction of the initial dt.
    pub dt_min_ratio: f64,
    /// cpu (default), gpu or auto; `--backend` on the command line overrides it.
    pub backend: BackendKind,
}

impl Physics {
    /// |g| (m/s²), what the wave models take.
    pub fn g_abs(&self) -> f64 {
        self.gravity.iter().map(|v| v * v).sum::<f64>().sqrt()
    }

    /// c0 (m/s): the given one, else coefsound √(g h_ref), with `fluid_height` standing in
    /// for an absent h_ref.
    /// h: `h_over_dp` dp, or coefh √dim dp (DualSPHysics's rule).
    pub fn smoothing_length(&self, dim: u32, dp: f64) -> f64 {
        self.h_over_dp
            .map_or(self.coefh * (dim as f64).sqrt() * dp, |r| r * dp)
    }

    pub fn sound_speed(&self, fluid_height: f64) -> f64 {
        self.c0.unwrap_or_else(|| {
            self.coefsound * (self.g_abs() * self.h_ref.unwrap_or(fluid_height)).sqrt()
        })
    }
}

impl Default for Physics {
    fn default() -> Self {
        Self {
            rho0: 1000.0,
            gravity: [0.0, 0.0, -9.81],
            eos: EosKind::Tait,
            gamma: 7.0,
            c0: None,
            coefsound: 20.0,
            h_ref: None,
            coefh: 1.5,
            h_over_dp: None,
            cfl: 0.2,
            alpha: 0.01,
            nu: 0.0,
            diffusion: DiffusionKind::Fourtakas,
            delta: 0.1,
            walls: WallKind::Mdbc,
            mdbc_slip: Slip::NoSlip,
            wall_roughness: 0.0,
            wall_nu: 1.0e-6,
            mdbc_corrector: true,
            hydrostatic_init: true,
            rho_min_ratio: 0.7,
            rho_max_ratio: 1.3,
            dt_min_ratio: 0.01,
            backend: BackendKind::Cpu,
        }
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "snake_case")]
pub enum FluidBlock {
    /// A box of fluid on the dp lattice starting at `min`.
    Box { min: [f64; 3], max: [f64; 3] },
    /// The inside of a closed mesh (`solid`, no `layers`), on the lattice from the placed
    /// mesh's lower corner (`crate::mesh`).
    Mesh(MeshShape),
}

impl FluidBlock {
    /// The box the block's lattice starts from and spans (a mesh's as placed; None when its
    /// file cannot be read, which validation reports).
    pub fn bounds(&self, dim: u32) -> Option<([f64; 3], [f64; 3])> {
        match self {
            FluidBlock::Box { min, max } => Some((*min, *max)),
            FluidBlock::Mesh(m) => crate::mesh::Placed::of(m, dim).ok().map(|p| (p.min, p.max)),
        }
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "snake_case")]
pub enum Wall {
    /// Walls of `layers` layers around the inside box [min, max] (fluid side); no lid when
    /// `open_top`.
    Tank {
        min: [f64; 3],
        max: [f64; 3],
        #[serde(default = "one")]
        layers: u32,
        #[serde(default = "yes")]
        open_top: bool,
    },
    /// A solid box obstacle [min, max]; `layers` from each wetted face (all inside when absent);
    /// faces in `dry_faces` ("-x", "+x", "-y", "+y", "-z", "+z") touch another wall and get no
    /// ghost nodes.
    Box {
        min: [f64; 3],
        max: [f64; 3],
        #[serde(default)]
        layers: Option<u32>,
        #[serde(default)]
        dry_faces: Vec<String>,
    },
    /// A vertical cylinder (3-D: axis along z from `z_min` to `z_max` through (x, y) of
    /// `center`; 2-D: a disc in the x–z plane centred at (x, z) of `center`), radial layout.
    Cylinder {
        center: [f64; 3],
        radius: f64,
        #[serde(default)]
        z_min: f64,
        #[serde(default)]
        z_max: f64,
        /// Rings from the surface inward; all the way to the axis when absent (solid).
        #[serde(default)]
        layers: Option<u32>,
        /// 3-D: close the bottom end (a cylinder standing clear of the bed, as the paper's,
        /// whose foot is 0.2 m above it): `layers` solid levels at z_min, and particles near
        /// the bottom mirror through it.
        #[serde(default)]
        closed_bottom: bool,
    },
    /// A triangle mesh from an STL (binary or ASCII) or OBJ file (`crate::mesh`).
    Mesh(MeshShape),
}

/// A shape from a triangle-mesh file, placed by `scale`, then `rotate`, then `translate`. Each
/// triangle's winding (counter-clockwise seen from outside) points its normal into the fluid.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshShape {
    /// The file: `.stl` or `.obj`; a relative path is taken from the scene file's folder.
    pub path: String,
    /// A factor on every coordinate (0.001 for a file in millimetres).
    #[serde(default = "unit")]
    pub scale: f64,
    /// Degrees about x, then y, then z (fixed axes), about the file's origin.
    #[serde(default)]
    pub rotate: [f64; 3],
    /// Metres added after scaling and turning.
    #[serde(default)]
    pub translate: [f64; 3],
    /// true: a closed solid, filled (or `layers` deep from its surface); false: a sheet of
    /// `layers` behind the wetted side of an open or closed surface (a bed, a hull's skin).
    #[serde(default = "yes")]
    pub solid: bool,
    /// Layers from the wetted surface inward; a solid is filled when absent; a sheet needs it.
    #[serde(default)]
    pub layers: Option<u32>,
}

fn unit() -> f64 {
    1.0
}

fn one() -> u32 {
    1
}
fn yes() -> bool {
    true
}

/// A damping zone along x (the paper's Eq. 13–14): none at x0, full at x1.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Damping {
    pub x0: f64,
    pub x1: f64,
    #[serde(default = "ten")]
    pub beta: f64,
    #[serde(default)]
    pub vertical_only: bool,
}

fn ten() -> f64 {
    10.0
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "snake_case")]
pub enum Gauge {
    /// Pressure at a point (Pa), Shepard-interpolated over the fluid.
    Pressure { name: String, at: [f64; 3] },
    /// A flush-mounted pressure transducer, fixed in space on a wall's wetted surface
    /// (`sph_core::Transducer`): the pressure over its face and at its centre (Pa), and with
    /// `lowpass_hz` a zero-phase low-passed copy written at the end of the run.
    WallPressure {
        name: String,
        /// The centre of the sensor's face, on the wetted surface.
        at: [f64; 3],
        /// The surface's normal, pointing into the fluid.
        normal: [f64; 3],
        /// The face's diameter (m); 0 reads the centre only.
        #[serde(default)]
        diameter: f64,
        /// The cut-off (Hz) of the low-passed copy `gauges/NAME_lowpass.csv`; none without it.
        #[serde(default)]
        lowpass_hz: Option<f64>,
    },
    /// Velocity at a point (m/s).
    Velocity { name: String, at: [f64; 3] },
    /// Free-surface elevation at (x, y), searched between z_min and z_max.
    Elevation {
        name: String,
        x: f64,
        #[serde(default)]
        y: f64,
        z_min: f64,
        z_max: f64,
    },
    /// The mean water depth between x_min and x_max from the fluid's volume, Σ m/ρ over the
    /// fluid in the strip divided by its length (and by the domain's width in 3-D). Unlike an
    /// elevation gauge it does not depend on how the surface particles lie, so it measures
    /// the mean level a surface gauge cannot resolve; over one wavelength a progressive wave
    /// leaves it constant.
    Volume {
        name: String,
        x_min: f64,
        x_max: f64,
    },
    /// The leading edge of the fluid: the largest x of fluid particles below z_max (a surge
    /// front), plus dp/2.
    Front { name: String, z_max: f64 },
    /// The open boundaries' books over time: the fluid particles present, those created and
    /// removed through the planes and those that left the domain, all since the start, and
    /// the inlet's level control: its low-pass-filtered deficit (particles) and the current
    /// it adds at the plane (m/s, positive into the flume; both 0 without a control). It
    /// shows when a flume gains or loses its water and what the control does about it.
    Balance { name: String },
    /// Velocity along the vertical line at (x, y) from z_min to z_max every dz (default dp/2),
    /// at the first sample at or after each of `times` and at the highest sample of the
    /// elevation gauge `at_max_of`; written to gauges/NAME_profile.csv at the end.
    Profile {
        name: String,
        x: f64,
        #[serde(default)]
        y: f64,
        z_min: f64,
        z_max: f64,
        #[serde(default)]
        dz: Option<f64>,
        #[serde(default)]
        times: Vec<f64>,
        #[serde(default)]
        at_max_of: Option<String>,
    },
}

impl Gauge {
    pub fn name(&self) -> &str {
        match self {
            Gauge::Pressure { name, .. }
            | Gauge::WallPressure { name, .. }
            | Gauge::Velocity { name, .. }
            | Gauge::Elevation { name, .. }
            | Gauge::Front { name, .. }
            | Gauge::Volume { name, .. }
            | Gauge::Balance { name }
            | Gauge::Profile { name, .. } => name,
        }
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Output {
    /// Interval between VTK particle files (s); 0 = none.
    pub vtk_interval: f64,
    /// Interval between gauge samples (s).
    pub gauge_interval: f64,
    /// Interval between checkpoints (s); 0 = only at the end.
    pub checkpoint_interval: f64,
}

impl Default for Output {
    fn default() -> Self {
        Self {
            vtk_interval: 0.1,
            gauge_interval: 0.01,
            checkpoint_interval: 0.0,
        }
    }
}

/// A rigid body: its boundary particles (`shape`, a `box` or `cylinder` as in `walls`), its mass
/// and how it is held. In 2-D, masses and inertias are per metre of width (kg/m, kg·m²/m), as the
/// fluid's, and loads come out per metre.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Body {
    pub name: String,
    pub shape: Wall,
    pub mass: BodyMass,
    #[serde(default)]
    pub joint: Joint,
    /// Linear spring–damper lines from the body to the ground (a simple mooring).
    #[serde(default)]
    pub moorings: Vec<MooringLine>,
    /// Edges (m, strictly increasing) of horizontal bands of the body, in z where the body
    /// starts: the fluid force on each band's particles is written to `bodies/NAME_bands.csv`
    /// (the load on a part of the body: e.g. above and below the still-water level).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub load_bands: Vec<f64>,
    /// Contact with the walls and with the other bodies that have it (rapier's contact solver);
    /// absent: the body passes through walls and bodies, as the fluid never lets it near them
    /// in most scenes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contact: Option<Contact>,
}

/// How a body touches walls and other bodies. A touching pair slides and bounces with the
/// larger of the two values (walls take the body's).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Contact {
    /// Coulomb friction coefficient (≥ 0).
    #[serde(default)]
    pub friction: f64,
    /// Ratio of separation to approach speed in a normal impact, 0 to 1.
    #[serde(default)]
    pub restitution: f64,
    /// For a mesh body: the convex shapes it touches with.
    #[serde(default, skip_serializing_if = "ContactPieces::is_auto")]
    pub pieces: ContactPieces,
}

/// The convex shapes a mesh body touches with (rapier's solver touches convex shapes).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ContactPieces {
    /// Its convex hull where that holds at most 2% more volume than the mesh, else `decompose`.
    #[default]
    Auto,
    /// Its convex hull: a hollow or notch touches as if filled.
    Hull,
    /// Convex parts by V-HACD, each a collider of the body.
    Decompose,
}

impl ContactPieces {
    fn is_auto(&self) -> bool {
        *self == ContactPieces::Auto
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "snake_case")]
pub enum BodyMass {
    /// A uniform solid of this density (kg/m³) filling the shape: mass, centre and inertia
    /// follow from the shape.
    Density(f64),
    /// Given: mass (kg), centre of mass (m) and principal moments of inertia about it along x, y,
    /// z (kg·m²).
    Explicit {
        mass: f64,
        com: [f64; 3],
        inertia: [f64; 3],
    },
}

/// A line of stiffness `stiffness` (N/m) and damping (N·s/m) from `fairlead` (on the body, at
/// its starting position) to the fixed `anchor`, with `rest_length` (m).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MooringLine {
    pub fairlead: [f64; 3],
    pub anchor: [f64; 3],
    pub stiffness: f64,
    #[serde(default)]
    pub damping: f64,
    #[serde(default)]
    pub rest_length: f64,
}

/// Settings of the fluid–body coupling.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Coupling {
    /// dt is at most this fraction of the shortest natural period of the body graph.
    pub period_fraction: f64,
    /// Substeps of the body solver per fluid step (half-step).
    pub substeps: u32,
    /// Stop the run when a free or jointed body's interface with the fluid makes energy (the
    /// loads' work on the body above what the fluid gave up), the sign of an unstable coupling.
    pub energy_watch: bool,
    /// Steps between energy checks.
    pub energy_every: u64,
    /// The energy made at one body's interface that stops the run (J; J/m in 2-D); default: the
    /// bodies' initial kinetic and spring energy plus that body's m|g|dp and ½ρ0|g|A dp² (A its
    /// plan area).
    pub energy_tolerance: Option<f64>,
}

impl Default for Coupling {
    fn default() -> Self {
        Coupling {
            period_fraction: 0.02,
            substeps: 4,
            energy_watch: true,
            energy_every: 10,
            energy_tolerance: None,
        }
    }
}
