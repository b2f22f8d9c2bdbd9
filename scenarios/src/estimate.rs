//! What a scene will cost, from its geometry alone: particle counts per fluid block, wall and
//! body (the same lattice rules as `geometry`, counted instead of built), the cell grid and the
//! memory of a run. Answers at once for any scene, so a scene that cannot fit is refused before
//! anything is allocated.

use crate::scene::{Scene, Slip, Wall, WallKind};
use crate::scene_open::BufferDensity;
use crate::validate::SceneError;

/// One item of a scene and the particles it makes.
#[derive(Clone, Debug, PartialEq)]
pub struct Part {
    /// Its field in the scene (`fluid[0]`, `walls[1]`, `bodies[0].shape`).
    pub field: String,
    pub particles: u128,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Estimate {
    pub parts: Vec<Part>,
    pub particles: u128,
    /// Cells of the neighbour grid over the domain.
    pub cells: f64,
    /// Bytes of a run: the particles with the backend's buffers, and the grid.
    pub bytes: f64,
}

impl Estimate {
    pub fn of(scene: &Scene) -> Self {
        let dp = scene.dp;
        let mut parts = vec![];
        for (i, b) in scene.fluid.iter().enumerate() {
            // An upper bound: fluid inside an obstacle is not placed (a mesh region is counted
            // by its bounding box).
            let n = b
                .bounds(scene.dim)
                .map_or(0, |(min, max)| product(&lattice(scene.dim, dp, min, max)));
            parts.push(part(format!("fluid[{i}]"), n));
        }
        for (i, w) in scene.walls.iter().enumerate() {
            parts.push(part(format!("walls[{i}]"), shape(scene, w)));
        }
        for (i, b) in scene.bodies.iter().enumerate() {
            parts.push(part(format!("bodies[{i}].shape"), shape(scene, &b.shape)));
        }
        if let Some(z) = &scene.inlet {
            let n = buffer(scene, z.layers, z.bed, z.z_max, z.y);
            parts.push(part("inlet".into(), n));
        }
        if let Some(z) = &scene.outlet {
            let n = buffer(scene, z.layers, z.bed, z.z_max, z.y);
            parts.push(part("outlet".into(), n));
        }
        let particles = parts
            .iter()
            .fold(0u128, |s, p| s.saturating_add(p.particles));
        let cells = grid_cells(scene);
        let boundary = parts
            .iter()
            .filter(|p| p.field.starts_with("walls") || p.field.starts_with("bodies"))
            .fold(0u128, |s, p| s.saturating_add(p.particles));
        let (per, per_boundary) = held_per_particle(scene);
        Estimate {
            parts,
            particles,
            cells,
            bytes: particles as f64 * per + boundary as f64 * per_boundary + cells * 4.0,
        }
    }

    /// The item with the most particles.
    pub fn largest(&self) -> Option<&Part> {
        self.parts.iter().max_by_key(|p| p.particles)
    }

    /// Refuses the scene when its run needs more than `limit` bytes (the memory available when
    /// None), naming the largest item.
    pub fn admit(&self, limit: Option<f64>) -> Result<(), SceneError> {
        let (limit, what) = match limit {
            Some(l) => (l, "the --max-memory limit".to_string()),
            None => match available_memory() {
                Some(a) => (a, "available on this machine".to_string()),
                None => return Ok(()),
            },
        };
        if self.bytes <= limit {
            return Ok(());
        }
        let (field, n) = self
            .largest()
            .map_or(("fluid".to_string(), 0), |p| (p.field.clone(), p.particles));
        Err(SceneError::Range {
            field,
            value: format!("{n:.3e} particles", n = n as f64),
            allowed: format!(
                "a scene that fits in memory: this one needs {} for {:.3e} particles and \
                 {:.3e} grid cells, {} {what}; a larger dp needs fewer",
                bytes(self.bytes),
                self.particles as f64,
                self.cells,
                bytes(limit),
            ),
        })
    }
}

fn part(field: String, particles: u128) -> Part {
    Part { field, particles }
}

/// Human-readable bytes.
pub fn bytes(b: f64) -> String {
    const UNITS: [&str; 7] = ["B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"];
    let mut v = b;
    let mut u = 0;
    while v >= 1024.0 && u + 1 < UNITS.len() {
        v /= 1024.0;
        u += 1;
    }
    format!("{v:.1} {}", UNITS[u])
}

/// The memory the kernel says is available to a new process (`MemAvailable`), in bytes.
pub fn available_memory() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kib: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib * 1024.0)
}

/// Lattice points per axis of a box, as `geometry` lays them (one across y in 2-D).
fn lattice(dim: u32, dp: f64, min: [f64; 3], max: [f64; 3]) -> [u128; 3] {
    let mut n = [1u128; 3];
    for k in 0..3 {
        if !(dim == 2 && k == 1) {
            n[k] = count(min[k], max[k], dp);
        }
    }
    n
}

/// round((max − min)/dp), saturating (f64 → u128 casts saturate).
fn count(min: f64, max: f64, dp: f64) -> u128 {
    ((max - min) / dp).round().max(0.0) as u128
}

fn product(n: &[u128]) -> u128 {
    n.iter().fold(1u128, |p, &v| p.saturating_mul(v))
}

/// The particles of one wall or body shape.
fn shape(scene: &Scene, w: &Wall) -> u128 {
    let dp = scene.dp;
    match w {
        Wall::Tank {
            min,
            max,
            layers,
            open_top,
        } => {
            let per = scene.periodic();
            tank(scene.dim, dp, *min, *max, *layers as u128, *open_top, per)
        }
        Wall::Box {
            min,
            max,
            layers,
            dry_faces,
        } => solid_box(scene.dim, dp, *min, *max, *layers, dry_faces),
        Wall::Cylinder {
            radius,
            z_min,
            z_max,
            layers,
            closed_bottom,
            ..
        } => cylinder(
            scene.dim,
            dp,
            *radius,
            (*z_min, *z_max),
            *layers,
            *closed_bottom,
        ),
        Wall::Mesh(m) => mesh(scene, m),
    }
}

/// A mesh's particles from its volume and surface (a solid's whole inside, or `layers` of its
/// surface): an estimate within a layer, as a curved face cuts the lattice.
fn mesh(scene: &Scene, m: &crate::scene::MeshShape) -> u128 {
    let Ok(placed) = crate::mesh::Placed::of(m, scene.dim) else {
        return 0;
    };
    let d = scene.dim as i32;
    let (volume, area) = placed.measure(scene.dim);
    let filled = volume / scene.dp.powi(d);
    let shell = |l: u32| area * l as f64 * scene.dp / scene.dp.powi(d);
    let n = match (m.solid, m.layers) {
        (true, None) => filled,
        (true, Some(l)) => filled.min(shell(l)),
        (false, l) => shell(l.unwrap_or(1)),
    };
    n.ceil().max(0.0) as u128
}

/// The shell of `layers` around the wetted box (none across a periodic axis or the open top).
fn tank(
    dim: u32,
    dp: f64,
    min: [f64; 3],
    max: [f64; 3],
    layers: u128,
    open_top: bool,
    per: [bool; 2],
) -> u128 {
    let n = [
        count(min[0], max[0], dp),
        count(min[1], max[1], dp),
        count(min[2], max[2], dp),
    ];
    let grow = |k: usize| {
        if k < 2 && per[k] {
            n[k]
        } else {
            n[k].saturating_add(2 * layers)
        }
    };
    let outer = [
        grow(0),
        if dim == 2 { 1 } else { grow(1) },
        n[2].saturating_add(if open_top { layers } else { 2 * layers }),
    ];
    let inner = [n[0], if dim == 2 { 1 } else { n[1] }, n[2]];
    product(&outer).saturating_sub(product(&inner))
}

/// A solid box, or its shell of `layers` behind its wetted faces.
fn solid_box(
    dim: u32,
    dp: f64,
    min: [f64; 3],
    max: [f64; 3],
    layers: Option<u32>,
    dry: &[String],
) -> u128 {
    let n = lattice(dim, dp, min, max);
    let full = product(&n);
    let Some(l) = layers.map(|l| l as u128) else {
        return full;
    };
    let axes: &[usize] = if dim == 2 { &[0, 2] } else { &[0, 1, 2] };
    let names = ["x", "y", "z"];
    let wet = |tag: &str, c: usize| !dry.iter().any(|f| *f == format!("{tag}{}", names[c]));
    if !axes.iter().any(|&c| wet("-", c) || wet("+", c)) {
        return full;
    }
    // A point is left out when it lies more than `layers` spacings from every wetted face.
    let mut hollow = 1u128;
    for &c in axes {
        let lo = if wet("-", c) { l } else { 0 };
        let hi = if wet("+", c) { l } else { 0 };
        hollow = hollow.saturating_mul(n[c].saturating_sub(lo + hi));
    }
    full.saturating_sub(hollow)
}

/// Rings at R − (k + ½) dp of round(2πr/dp) particles (and a centre point), on each level.
fn cylinder(
    dim: u32,
    dp: f64,
    radius: f64,
    (z_min, z_max): (f64, f64),
    layers: Option<u32>,
    closed_bottom: bool,
) -> u128 {
    let rings = |n: Option<u32>| -> u128 {
        // Rings k = 0, 1, … while R − (k + ½) dp ≥ dp/4.
        let all = (radius / dp - 0.75).floor() + 1.0;
        let k_end = n.map_or(all, |l| all.min(l as f64)).max(0.0);
        if k_end > 1e6 {
            // Too many rings to count one by one (a radius far beyond the domain): the
            // arithmetic series Σ 2π(R/dp − k − ½), within half a particle per ring.
            let sum = 2.0 * std::f64::consts::PI * k_end * (radius / dp - 0.5 * k_end);
            return sum as u128;
        }
        let mut total = 0u128;
        let mut k = 0u64;
        loop {
            let r = radius - (k as f64 + 0.5) * dp;
            if n.is_some_and(|l| k >= l as u64) || r < 0.25 * dp {
                break;
            }
            total += ((2.0 * std::f64::consts::PI * r / dp).round() as u128).max(1);
            k += 1;
        }
        let centre = n.is_none() && radius - k as f64 * dp > 0.0;
        total + centre as u128
    };
    if dim == 2 {
        return rings(layers);
    }
    let levels = count(z_min, z_max, dp);
    let shell = rings(layers);
    let caps = if closed_bottom {
        levels.min(layers.map_or(u128::MAX, |l| l as u128))
    } else {
        0
    };
    let full = if caps > 0 { rings(None) } else { 0 };
    caps.saturating_mul(full)
        .saturating_add((levels - caps).saturating_mul(shell))
}

/// The most particles an open boundary's buffer holds: `layers` on every row of its lattice,
/// from the bed to `z_max` and across its lateral range (the domain's when not given).
fn buffer(scene: &Scene, layers: u32, bed: f64, z_max: f64, y: Option<[f64; 2]>) -> u128 {
    let dp = scene.dp;
    let rows_z = count(bed, z_max, dp);
    let rows_y = if scene.dim == 3 {
        let [lo, hi] = y.unwrap_or_else(|| {
            let (min, max) = domain(scene);
            [min[1], max[1]]
        });
        count(lo, hi, dp).max(1)
    } else {
        1
    };
    product(&[rows_z, rows_y, layers as u128])
}

/// The scene's domain, or the bounding box of its shapes grown by 2h as the build grows it.
fn domain(scene: &Scene) -> ([f64; 3], [f64; 3]) {
    let h = scene.physics.smoothing_length(scene.dim, scene.dp);
    match &scene.domain {
        Some(d) => (d.min, d.max),
        None => bounds(scene, 2.0 * h),
    }
}

/// Bytes the CPU backend holds per particle, and per wall or body particle on top
/// (`sph_core::Cpu::bytes_per_particle` once a run has filled its buffers): the corrected
/// interpolation's two source columns where mDBC or an extrapolating buffer interpolates,
/// no-slip or free-slip walls' mirrored velocities (per particle and as columns), and per
/// boundary particle its index and mDBC's scratch.
fn held_per_particle(scene: &Scene) -> (f64, f64) {
    let mdbc = scene.physics.walls == WallKind::Mdbc;
    let extrapolates = scene
        .inlet
        .as_ref()
        .is_some_and(|z| z.density == BufferDensity::Extrapolated)
        || scene
            .outlet
            .as_ref()
            .is_some_and(|z| z.density == BufferDensity::Extrapolated);
    let mut per = sph_core::cpu::BYTES_PER_PARTICLE;
    if mdbc || extrapolates {
        per += 8;
    }
    if mdbc && scene.physics.mdbc_slip != Slip::WallVelocity {
        per += 24;
    }
    let per_boundary = if mdbc { 4 + 16 } else { 4 };
    (per as f64, per_boundary as f64)
}

/// Cells of the neighbour grid (cell width 2h/REACH) over the scene's domain.
fn grid_cells(scene: &Scene) -> f64 {
    let dim = scene.dim as usize;
    let h = scene.physics.smoothing_length(scene.dim, scene.dp);
    let (min, max) = domain(scene);
    let cell = 2.0 * h / sph_core::grid::REACH as f64;
    (0..3)
        .filter(|&k| !(dim == 2 && k == 1))
        .map(|k| ((max[k] - min[k]) / cell).ceil().max(1.0))
        .product()
}

/// The box around every shape and block, grown by `margin` (and above by its height, as the
/// build leaves room for splashes).
fn bounds(scene: &Scene, margin: f64) -> ([f64; 3], [f64; 3]) {
    let (mut min, mut max) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    let mut add = |a: [f64; 3], b: [f64; 3]| {
        for k in 0..3 {
            min[k] = min[k].min(a[k]);
            max[k] = max[k].max(b[k]);
        }
    };
    let dp = scene.dp;
    for (min, max) in scene.fluid.iter().filter_map(|b| b.bounds(scene.dim)) {
        add(min, max);
    }
    let shapes = scene
        .walls
        .iter()
        .chain(scene.bodies.iter().map(|b| &b.shape));
    for w in shapes {
        match w {
            Wall::Tank {
                min, max, layers, ..
            } => {
                let l = *layers as f64 * dp;
                add(min.map(|v| v - l), max.map(|v| v + l));
            }
            Wall::Box { min, max, .. } => add(*min, *max),
            Wall::Cylinder {
                center,
                radius,
                z_min,
                z_max,
                ..
            } => add(
                [center[0] - radius, center[1] - radius, *z_min],
                [center[0] + radius, center[1] + radius, *z_max],
            ),
            Wall::Mesh(m) => {
                if let Ok(p) = crate::mesh::Placed::of(m, scene.dim) {
                    let l = m.layers.unwrap_or(0) as f64 * dp;
                    add(p.min.map(|v| v - l), p.max.map(|v| v + l));
                }
            }
        }
    }
    let height = max[2] - min[2];
    for k in 0..3 {
        min[k] -= margin;
        max[k] += margin;
    }
    max[2] += height;
    (min, max)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The estimate counts what the build makes: every wall and body exactly (the same lattice
    /// rules), every fluid block at least (fluid inside an obstacle is not placed), for every
    /// built-in scene.
    #[test]
    fn the_estimate_counts_the_built_in_scenes() {
        for (name, _) in crate::builtin::SCENES {
            let scene = crate::builtin::resolve(name).unwrap();
            let g = crate::geometry::generate(&scene, scene.dp).unwrap();
            let e = Estimate::of(&scene);
            let nf = scene.fluid.len();
            let nw = scene.walls.len();
            let fluid: u128 = e.parts[..nf].iter().map(|p| p.particles).sum();
            assert!(fluid >= g.fluid.len() as u128, "{name}: fluid {fluid}");
            for (k, span) in g.wall_spans.iter().enumerate() {
                assert_eq!(
                    e.parts[nf + k].particles,
                    span.len() as u128,
                    "{name} walls[{k}]"
                );
            }
            for (k, b) in g.bodies.iter().enumerate() {
                let p = &e.parts[nf + nw + k];
                assert_eq!(p.particles, b.len() as u128, "{name} {}", p.field);
            }
        }
    }

    /// An open boundary's buffer is counted as its full lattice: at least what the build
    /// places (rows up to the still water), at most three times it (z_max is at most two
    /// depths above the still water).
    #[test]
    fn the_estimate_counts_open_boundary_buffers() {
        let mut seen = 0;
        for (name, _) in crate::builtin::SCENES {
            let scene = crate::builtin::resolve(name).unwrap();
            if scene.inlet.is_none() && scene.outlet.is_none() {
                continue;
            }
            let e = Estimate::of(&scene);
            if e.particles > 300_000 {
                continue; // the paper's flumes at their own dp: too large to build here
            }
            seen += 1;
            let counted: u128 = e
                .parts
                .iter()
                .filter(|p| p.field == "inlet" || p.field == "outlet")
                .map(|p| p.particles)
                .sum();
            let built = crate::build::build(&scene, None).unwrap();
            let placed = built
                .state
                .particles
                .kind
                .iter()
                .filter(|k| **k == sph_core::Kind::Buffer)
                .count() as u128;
            assert!(
                counted >= placed && counted <= 3 * placed,
                "{name}: counted {counted}, placed {placed}"
            );
        }
        assert!(seen > 0, "no built-in scene has an open boundary");
    }

    /// A cube of water of side `a` in a tank twice as high.
    fn cube(a: f64, dp: f64) -> Scene {
        let text = format!(
            r#"{{"format": 1, "name": "cube", "dim": 3, "dp": {dp}, "end_time": 1,
                "fluid": [{{"box": {{"min": [0, 0, 0], "max": [{a}, {a}, {a}]}}}}],
                "walls": [{{"tank": {{"min": [0, 0, 0], "max": [{a}, {a}, {h}], "layers": 5}}}}]}}"#,
            h = 2.0 * a
        );
        crate::validate::parse(&text).unwrap()
    }

    /// A 1.0001 m cube at dp = 1.0001e-5 m holds 1e15 particles: counted at once, and refused
    /// before anything is built, naming the block.
    #[test]
    fn a_scene_of_1e15_particles_is_counted_and_refused_at_once() {
        let scene = cube(1.0001, 1.0001e-5);
        let t0 = std::time::Instant::now();
        let e = Estimate::of(&scene);
        assert_eq!(e.parts[0].particles, 1_000_000_000_000_000);
        let err = crate::build::build_within(&scene, None, Some(24e9))
            .err()
            .expect("refused")
            .to_string();
        assert!(t0.elapsed().as_secs_f64() < 1.0, "{:?}", t0.elapsed());
        assert!(err.contains("`fluid[0]` = 1.000e15 particles"), "{err}");
    }

    /// A closed cylinder far larger than any domain (radius 1e300 m, a mistyped number) is
    /// counted at once from the rings' series instead of ring by ring, and refused.
    #[test]
    fn a_cylinder_of_radius_1e300_is_counted_at_once() {
        let t0 = std::time::Instant::now();
        let n = cylinder(3, 0.025, 1e300, (0.2, 1.5), Some(3), true);
        assert_eq!(n, u128::MAX);
        let series = cylinder(2, 0.025, 1e9, (0.0, 0.0), None, false) as f64;
        let area = std::f64::consts::PI * (1e9f64 / 0.025).powi(2);
        assert!((series / area - 1.0).abs() < 1e-6, "{series} vs {area}");
        assert!(t0.elapsed().as_secs_f64() < 0.1, "{:?}", t0.elapsed());
    }

    /// The estimate's memory is the run's: the particles times the bytes each holds, and the
    /// grid's cells, within 10% of what a built run holds once a step has filled its buffers,
    /// with DBC walls and with no-slip mDBC walls (which hold 20% more).
    #[test]
    fn the_memory_estimate_matches_a_built_scene() {
        use crate::scene::{Slip, WallKind};
        for walls in [WallKind::Dbc, WallKind::Mdbc] {
            let mut scene = cube(1.0, 0.05);
            scene.physics.walls = walls;
            scene.physics.mdbc_slip = Slip::NoSlip;
            let e = Estimate::of(&scene);
            let b = crate::build::build(&scene, None).unwrap();
            let (model, mut state) = (b.model, b.state);
            let mut cpu = sph_core::Cpu::new(&model);
            sph_core::step(&model, &mut state, &mut cpu, None).unwrap();
            let n = state.particles.len();
            let built = sph_core::Compute::bytes_per_particle(&cpu, n) * n as f64;
            assert!(
                (e.bytes / built - 1.0).abs() < 0.1,
                "{walls:?}: {} vs {built}",
                e.bytes
            );
        }
    }
}
