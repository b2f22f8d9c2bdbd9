//! Geometry → particles on the dp lattice: fluid boxes, tank walls of n layers, solid box
//! obstacles, and cylinders with the radial (ring) layout the paper uses. Each wall particle
//! gets its mDBC mirror vector (ghost − particle) from the geometry: the closest point of the
//! wetted surface, which makes corners mirror through the corner point.

use crate::mesh;
use crate::scene::{FluidBlock, Scene, Wall};
use crate::validate::SceneError;

/// A wall particle and its mirror vector x_ghost − x (zero: no ghost, keeps ρ0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WallParticle {
    pub pos: [f64; 3],
    pub ghost: [f32; 3],
}

#[derive(Clone, Debug, Default)]
pub struct Generated {
    pub walls: Vec<WallParticle>,
    pub fluid: Vec<[f64; 3]>,
    /// The top of the block each fluid particle came from (for hydrostatic initial density).
    pub fluid_top: Vec<f64>,
    /// The boundary particles of each body, in the scene's order.
    pub bodies: Vec<Vec<WallParticle>>,
    /// The range of `walls` each of the scene's walls made, in the scene's order.
    pub wall_spans: Vec<std::ops::Range<usize>>,
}

/// Lattice coordinates min + (i + ½) dp, i in 0..n with n = round((max − min)/dp).
fn count(min: f64, max: f64, dp: f64) -> i64 {
    ((max - min) / dp).round().max(0.0) as i64
}

pub(crate) fn at(min: f64, i: i64, dp: f64) -> f64 {
    min + (i as f64 + 0.5) * dp
}

fn to_f32(v: [f64; 3]) -> [f32; 3] {
    [v[0] as f32, v[1] as f32, v[2] as f32]
}

/// The axes a scene uses: x and z in 2-D.
fn axes(dim: u32) -> &'static [usize] {
    if dim == 2 {
        &[0, 2]
    } else {
        &[0, 1, 2]
    }
}

/// The particles of a scene at `dp`. Fails only where a mesh file cannot be read or placed
/// (validation reads each one first, so a validated scene fails only if its file changed).
pub fn generate(scene: &Scene, dp: f64) -> Result<Generated, SceneError> {
    let meshes = Meshes::of(scene)?;
    let mut g = Generated::default();
    for (i, w) in scene.walls.iter().enumerate() {
        let start = g.walls.len();
        shape(&mut g, scene, dp, w, meshes.wall(i));
        g.wall_spans.push(start..g.walls.len());
    }
    for (i, b) in scene.bodies.iter().enumerate() {
        let mut one = Generated::default();
        shape(&mut one, scene, dp, &b.shape, meshes.body(i));
        g.bodies.push(one.walls);
    }
    for bi in 0..scene.fluid.len() {
        fluid_block(&mut g, scene, dp, bi, &meshes);
    }
    Ok(g)
}

/// The scene's mesh shapes placed once, walls then bodies, None for the other shapes, and the
/// fluid blocks' meshes.
struct Meshes {
    placed: Vec<Option<mesh::Placed>>,
    n_walls: usize,
    fluid: Vec<Option<mesh::Placed>>,
}

impl Meshes {
    fn of(scene: &Scene) -> Result<Meshes, SceneError> {
        let place = |m: &crate::scene::MeshShape, field: String| {
            mesh::Placed::of(m, scene.dim).map_err(|e| SceneError::Range {
                field,
                value: format!("{:?}", m.path),
                allowed: format!("a mesh file this program reads: {e}"),
            })
        };
        let mut placed = vec![];
        for (i, w) in scene.walls.iter().enumerate() {
            placed.push(match w {
                Wall::Mesh(m) => Some(place(m, format!("walls[{i}].mesh.path"))?),
                _ => None,
            });
        }
        for (i, b) in scene.bodies.iter().enumerate() {
            placed.push(match &b.shape {
                Wall::Mesh(m) => Some(place(m, format!("bodies[{i}].shape.mesh.path"))?),
                _ => None,
            });
        }
        let mut fluid = vec![];
        for (i, b) in scene.fluid.iter().enumerate() {
            fluid.push(match b {
                FluidBlock::Mesh(m) => Some(place(m, format!("fluid[{i}].mesh.path"))?),
                FluidBlock::Box { .. } => None,
            });
        }
        Ok(Meshes {
            placed,
            n_walls: scene.walls.len(),
            fluid,
        })
    }

    fn fluid(&self, i: usize) -> Option<&mesh::Placed> {
        self.fluid[i].as_ref()
    }

    fn wall(&self, i: usize) -> Option<&mesh::Placed> {
        self.placed[i].as_ref()
    }

    fn body(&self, i: usize) -> Option<&mesh::Placed> {
        self.placed[self.n_walls + i].as_ref()
    }
}

/// The lattice points of fluid block `bi` (inside its mesh, for a mesh block) outside every
/// obstacle and every earlier block: where blocks overlap, the earlier one fills the overlap
/// and each point is placed once.
fn fluid_block(g: &mut Generated, scene: &Scene, dp: f64, bi: usize, meshes: &Meshes) {
    let b = &scene.fluid[bi];
    let region = meshes.fluid(bi);
    let (min, max) = match (b, region) {
        (FluidBlock::Box { min, max }, _) => (*min, *max),
        (FluidBlock::Mesh(_), Some(m)) => (m.min, m.max),
        (FluidBlock::Mesh(_), None) => unreachable!("every mesh block is placed"),
    };
    let n: Vec<i64> = (0..3)
        .map(|k| {
            if scene.dim == 2 && k == 1 {
                1
            } else {
                count(min[k], max[k], dp)
            }
        })
        .collect();
    let mut placed = vec![];
    for k in 0..n[2] {
        for j in 0..n[1] {
            for i in 0..n[0] {
                let y = if scene.dim == 2 {
                    0.0
                } else {
                    at(min[1], j, dp)
                };
                let x = [at(min[0], i, dp), y, at(min[2], k, dp)];
                let outside_region = region.is_some_and(|m| !mesh::inside(m, x, scene.dim));
                if !outside_region
                    && !inside_solid(scene, x, meshes)
                    && !filled(scene, dp, bi, meshes, x)
                {
                    placed.push(x);
                }
            }
        }
    }
    // Hydrostatic initial density counts depth from the top of the block's highest row.
    let top = match region {
        Some(_) => {
            placed
                .iter()
                .map(|x| x[2])
                .fold(f64::NEG_INFINITY, f64::max)
                + 0.5 * dp
        }
        None => min[2] + n[2] as f64 * dp,
    };
    g.fluid_top.extend(std::iter::repeat_n(top, placed.len()));
    g.fluid.extend(placed);
}

/// Whether an earlier block (before `bi`) holds the point: a box the region its lattice fills,
/// [min, min + n dp) on each axis; a mesh its inside.
fn filled(scene: &Scene, dp: f64, bi: usize, meshes: &Meshes, x: [f64; 3]) -> bool {
    scene.fluid[..bi].iter().enumerate().any(|(e, b)| match b {
        FluidBlock::Box { min, max } => axes(scene.dim).iter().all(|&k| {
            let end = min[k] + count(min[k], max[k], dp) as f64 * dp;
            x[k] >= min[k] && x[k] < end
        }),
        FluidBlock::Mesh(_) => meshes
            .fluid(e)
            .is_some_and(|m| mesh::inside(m, x, scene.dim)),
    })
}

/// Adds the particles of one wall or body shape to `g.walls`.
fn shape(g: &mut Generated, scene: &Scene, dp: f64, w: &Wall, placed: Option<&mesh::Placed>) {
    match w {
        Wall::Mesh(m) => {
            let placed = placed.expect("every mesh shape is placed");
            g.walls
                .extend(mesh::particles(placed, scene.dim, dp, m.layers));
        }
        Wall::Tank {
            min,
            max,
            layers,
            open_top,
        } => {
            // No walls across a periodic axis: the fluid wraps there instead.
            let per = scene.periodic();
            tank(g, scene.dim, dp, *min, *max, *layers as i64, *open_top, per)
        }
        Wall::Box {
            min,
            max,
            layers,
            dry_faces,
        } => solid_box(g, scene.dim, dp, *min, *max, *layers, dry_faces),
        Wall::Cylinder {
            center,
            radius,
            z_min,
            z_max,
            layers,
            closed_bottom,
        } => cylinder(
            g,
            scene.dim,
            dp,
            *center,
            *radius,
            (*z_min, *z_max),
            *layers,
            *closed_bottom,
        ),
    }
}

/// True where a point lies inside an obstacle (box, cylinder, or behind a mesh's surface); fluid
/// is not placed there.
fn inside_solid(scene: &Scene, x: [f64; 3], meshes: &Meshes) -> bool {
    let shapes = scene
        .walls
        .iter()
        .chain(scene.bodies.iter().map(|b| &b.shape));
    shapes.zip(&meshes.placed).any(|(w, placed)| match w {
        Wall::Tank { .. } => false,
        Wall::Mesh(_) => placed
            .as_ref()
            .is_some_and(|m| mesh::inside(m, x, scene.dim)),
        Wall::Box { min, max, .. } => axes(scene.dim)
            .iter()
            .all(|&k| x[k] > min[k] && x[k] < max[k]),
        Wall::Cylinder {
            center,
            radius,
            z_min,
            z_max,
            ..
        } => {
            if scene.dim == 2 {
                (x[0] - center[0]).hypot(x[2] - center[2]) < *radius
            } else {
                (x[0] - center[0]).hypot(x[1] - center[1]) < *radius
                    && x[2] > *z_min
                    && x[2] < *z_max
            }
        }
    })
}

#[allow(clippy::too_many_arguments)]
fn tank(
    g: &mut Generated,
    dim: u32,
    dp: f64,
    min: [f64; 3],
    max: [f64; 3],
    layers: i64,
    open_top: bool,
    per: [bool; 2],
) {
    let n: Vec<i64> = (0..3).map(|k| count(min[k], max[k], dp)).collect();
    // The wetted box, snapped to the lattice so the surface lies dp/2 beyond the first layer.
    let smax: Vec<f64> = (0..3).map(|k| min[k] + n[k] as f64 * dp).collect();
    let span = |k: usize| {
        if k < 2 && per[k] {
            0..n[k]
        } else {
            -layers..n[k] + layers
        }
    };
    let (jr, yfix) = if dim == 2 {
        (0..1, true)
    } else {
        (span(1), false)
    };
    let ztop = if open_top { n[2] } else { n[2] + layers };
    for k in -layers..ztop {
        for j in jr.clone() {
            for i in span(0) {
                let inside = (0..n[0]).contains(&i)
                    && (0..n[2]).contains(&k)
                    && (yfix || (0..n[1]).contains(&j));
                if inside {
                    continue;
                }
                let y = if yfix { 0.0 } else { at(min[1], j, dp) };
                let x = [at(min[0], i, dp), y, at(min[2], k, dp)];
                let mut ghost = [0.0; 3];
                for c in axes(dim) {
                    let hi = if *c == 2 && open_top {
                        f64::INFINITY
                    } else {
                        smax[*c]
                    };
                    ghost[*c] = 2.0 * (x[*c].clamp(min[*c], hi) - x[*c]);
                }
                g.walls.push(WallParticle {
                    pos: x,
                    ghost: to_f32(ghost),
                });
            }
        }
    }
}

fn solid_box(
    g: &mut Generated,
    dim: u32,
    dp: f64,
    min: [f64; 3],
    max: [f64; 3],
    layers: Option<u32>,
    dry: &[String],
) {
    let n: Vec<i64> = (0..3)
        .map(|k| {
            if dim == 2 && k == 1 {
                1
            } else {
                count(min[k], max[k], dp)
            }
        })
        .collect();
    let smax: Vec<f64> = (0..3).map(|k| min[k] + n[k] as f64 * dp).collect();
    let names = ["x", "y", "z"];
    for k in 0..n[2] {
        for j in 0..n[1] {
            for i in 0..n[0] {
                let y = if dim == 2 { 0.0 } else { at(min[1], j, dp) };
                let x = [at(min[0], i, dp), y, at(min[2], k, dp)];
                // Nearest wetted face: (distance, axis, outward sign).
                let mut best: Option<(f64, usize, f64)> = None;
                for &c in axes(dim) {
                    for (sign, d, tag) in [(-1.0, x[c] - min[c], "-"), (1.0, smax[c] - x[c], "+")] {
                        if dry.iter().any(|f| *f == format!("{tag}{}", names[c])) {
                            continue;
                        }
                        if best.is_none_or(|b| d < b.0) {
                            best = Some((d, c, sign));
                        }
                    }
                }
                if let (Some(l), Some(b)) = (layers, best) {
                    if b.0 > l as f64 * dp {
                        continue;
                    }
                }
                let mut ghost = [0.0; 3];
                if let Some((d, c, sign)) = best {
                    ghost[c] = 2.0 * d * sign;
                }
                g.walls.push(WallParticle {
                    pos: x,
                    ghost: to_f32(ghost),
                });
            }
        }
    }
}

#[allow(clippy::too_many_arguments)]
fn cylinder(
    g: &mut Generated,
    dim: u32,
    dp: f64,
    c: [f64; 3],
    radius: f64,
    (z_min, z_max): (f64, f64),
    layers: Option<u32>,
    closed_bottom: bool,
) {
    // Rings at R − (k + ½) dp, each with round(2πr/dp) particles, alternate rings turned by
    // half a spacing so layers interlock; a centre particle where the rings reach the axis.
    let rings_to = |n: Option<u32>| {
        let mut rings = vec![];
        let mut k = 0;
        loop {
            let r = radius - (k as f64 + 0.5) * dp;
            if n.is_some_and(|l| k >= l as i64) || r < 0.25 * dp {
                break;
            }
            rings.push(r);
            k += 1;
        }
        let centre = n.is_none() && radius - k as f64 * dp > 0.0;
        (rings, centre)
    };
    let shell = rings_to(layers);
    let full = rings_to(None);
    let closed = closed_bottom && dim == 3;
    let cap_levels = layers.map_or(i64::MAX, |l| l as i64);
    let levels: Vec<f64> = if dim == 2 {
        vec![0.0]
    } else {
        (0..count(z_min, z_max, dp))
            .map(|j| at(z_min, j, dp))
            .collect()
    };
    for (j, &z) in levels.iter().enumerate() {
        // The bottom cap is solid for `layers` levels; above it, the shell.
        let (rings, centre) = if closed && (j as i64) < cap_levels {
            &full
        } else {
            &shell
        };
        // The mirror goes through the nearer wetted surface: the side, or the closed bottom.
        let ghost_of = |r: f64, dir: (f64, f64)| -> [f64; 3] {
            let side = radius - r;
            let bottom = z - z_min;
            if closed && bottom < side {
                [0.0, 0.0, -2.0 * bottom]
            } else if dim == 2 {
                [2.0 * side * dir.0, 0.0, 2.0 * side * dir.1]
            } else {
                [2.0 * side * dir.0, 2.0 * side * dir.1, 0.0]
            }
        };
        for (k, &r) in rings.iter().enumerate() {
            let m = ((2.0 * std::f64::consts::PI * r / dp).round() as i64).max(1);
            for i in 0..m {
                let th = 2.0 * std::f64::consts::PI * (i as f64 + 0.5 * (k % 2) as f64) / m as f64;
                let (s, co) = th.sin_cos();
                let pos = if dim == 2 {
                    [c[0] + r * co, 0.0, c[2] + r * s]
                } else {
                    [c[0] + r * co, c[1] + r * s, z]
                };
                g.walls.push(WallParticle {
                    pos,
                    ghost: to_f32(ghost_of(r, (co, s))),
                });
            }
        }
        if *centre {
            let pos = if dim == 2 {
                [c[0], 0.0, c[2]]
            } else {
                [c[0], c[1], z]
            };
            // On the axis no side normal exists: mirror through the bottom when closed.
            let ghost = if closed {
                [0.0, 0.0, -2.0 * (z - z_min)]
            } else {
                [0.0; 3]
            };
            g.walls.push(WallParticle {
                pos,
                ghost: to_f32(ghost),
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene(json: &str) -> Scene {
        crate::validate::parse(json).unwrap()
    }

    /// The 2-D benchmark tank of the performance issue: 1 m × 2 m of water at dp = 0.01 gives
    /// 20,000 fluid particles, as DualSPHysics's case.
    #[test]
    fn dam_break_counts() {
        let s = scene(
            r#"{"format":1,"name":"t","dim":2,"dp":0.01,"end_time":1,
          "fluid":[{"box":{"min":[0,0,0],"max":[1,0,2]}}],
          "walls":[{"tank":{"min":[0,0,0],"max":[4,0,3],"layers":1}}]}"#,
        );
        let g = generate(&s, 0.01).unwrap();
        assert_eq!(g.fluid.len(), 20_000);
        assert_eq!(g.walls.len(), 402 + 2 * 300);
        // A corner particle mirrors through the corner point.
        let c = g
            .walls
            .iter()
            .find(|w| w.pos[0] < 0.0 && w.pos[2] < 0.0)
            .unwrap();
        assert!((c.ghost[0] - 0.01).abs() < 1e-6 && (c.ghost[2] - 0.01).abs() < 1e-6);
    }

    /// Overlapping blocks place each lattice point once: a 0.5 × 0.5 m block and a second that
    /// overlaps it by 0.4 m along x at dp = 0.02 m make 25 × 25 + 5 × 25 points in 2-D,
    /// and in 3-D the union of two boxes on one lattice; no two particles share a point.
    #[test]
    fn overlapping_fluid_blocks_fill_each_point_once() {
        let two = |dim: u32, y: &str| {
            scene(&format!(
                r#"{{"format":1,"name":"t","dim":{dim},"dp":0.02,"end_time":1,
              "fluid":[{{"box":{{"min":[0,0,0],"max":[0.5,{y},0.5]}}}},
                       {{"box":{{"min":[0.1,0,0],"max":[0.6,{y},0.5]}}}}],
              "walls":[{{"tank":{{"min":[0,0,0],"max":[1,{y},1],"layers":4}}}}]}}"#
            ))
        };
        let g = generate(&two(2, "0"), 0.02).unwrap();
        assert_eq!(g.fluid.len(), 25 * 25 + 5 * 25);
        let g = generate(&two(3, "0.2"), 0.02).unwrap();
        assert_eq!(g.fluid.len(), 30 * 10 * 25);
        let mut keys: Vec<[i64; 3]> = g
            .fluid
            .iter()
            .map(|x| x.map(|v| (v / 0.01).round() as i64))
            .collect();
        keys.sort();
        keys.dedup();
        assert_eq!(keys.len(), g.fluid.len(), "two particles at one point");
    }

    /// No fluid inside any solid shape, wall or body: a box and a cylinder of each kind sit in
    /// the water and no fluid particle lies inside them.
    #[test]
    fn no_fluid_inside_walls_or_bodies_of_any_shape() {
        let s = scene(
            r#"{"format":1,"name":"t","dim":3,"dp":0.02,"end_time":1,
          "fluid":[{"box":{"min":[0,0,0],"max":[1,0.4,0.4]}}],
          "walls":[{"tank":{"min":[0,0,0],"max":[1,0.4,0.8],"layers":4}},
                   {"box":{"min":[0.1,0.1,0],"max":[0.2,0.2,0.3]}},
                   {"cylinder":{"center":[0.35,0.2,0],"radius":0.06,"z_min":0,"z_max":0.3}}],
          "bodies":[{"name":"b","shape":{"box":{"min":[0.5,0.1,0.1],"max":[0.6,0.2,0.2],"layers":2}},
                     "mass":{"density":800},"joint":"fixed"},
                    {"name":"c","shape":{"cylinder":{"center":[0.8,0.2,0],"radius":0.05,"z_min":0.05,"z_max":0.35,"layers":2}},
                     "mass":{"density":800},"joint":"fixed"}]}"#,
        );
        let g = generate(&s, 0.02).unwrap();
        let inside = |x: &[f64; 3]| {
            let in_box = |lo: [f64; 3], hi: [f64; 3]| (0..3).all(|k| x[k] > lo[k] && x[k] < hi[k]);
            let in_cyl = |c: [f64; 2], r: f64, z0: f64, z1: f64| {
                (x[0] - c[0]).hypot(x[1] - c[1]) < r && x[2] > z0 && x[2] < z1
            };
            in_box([0.1, 0.1, 0.0], [0.2, 0.2, 0.3])
                || in_cyl([0.35, 0.2], 0.06, 0.0, 0.3)
                || in_box([0.5, 0.1, 0.1], [0.6, 0.2, 0.2])
                || in_cyl([0.8, 0.2], 0.05, 0.05, 0.35)
        };
        assert!(!g.fluid.is_empty());
        assert!(g.fluid.iter().all(|x| !inside(x)));
        // Each shape displaced the water it holds: fewer than the full block.
        assert!(g.fluid.len() < 50 * 20 * 20);
    }

    #[test]
    fn cylinder_rings_and_fluid_exclusion() {
        let s = scene(
            r#"{"format":1,"name":"t","dim":3,"dp":0.02,"end_time":1,
          "fluid":[{"box":{"min":[-0.5,-0.5,0],"max":[0.5,0.5,0.2]}}],
          "walls":[{"cylinder":{"center":[0,0,0],"radius":0.0825,"z_min":0,"z_max":0.2,"layers":3}}]}"#,
        );
        let g = generate(&s, 0.02).unwrap();
        // Ring radii 0.0725, 0.0525, 0.0325 m: 23 + 16 + 10 particles per level, 10 levels.
        assert_eq!(g.walls.len(), (23 + 16 + 10) * 10);
        for w in &g.walls {
            let r = w.pos[0].hypot(w.pos[1]);
            let rg = (w.pos[0] + w.ghost[0] as f64).hypot(w.pos[1] + w.ghost[1] as f64);
            assert!(
                (r + rg - 2.0 * 0.0825).abs() < 1e-6,
                "ghost mirrors across the surface"
            );
        }
        assert!(g.fluid.iter().all(|x| x[0].hypot(x[1]) >= 0.0825));
    }

    /// A closed bottom: the first `layers` levels are solid, and particles nearer the bottom
    /// than the side mirror down through z_min (the paper's cylinder stands clear of the bed).
    #[test]
    fn closed_bottom_cylinder_mirrors_through_its_foot() {
        let s = scene(
            r#"{"format":1,"name":"t","dim":3,"dp":0.02,"end_time":1,
          "fluid":[{"box":{"min":[-0.5,-0.5,0],"max":[0.5,0.5,0.4]}}],
          "walls":[{"cylinder":{"center":[0,0,0],"radius":0.0825,"z_min":0.2,"z_max":0.4,"layers":2,"closed_bottom":true}}]}"#,
        );
        let g = generate(&s, 0.02).unwrap();
        // Levels 0–1: rings 23 + 16 + 10 + 4 and a centre particle; levels 2–9: 23 + 16.
        assert_eq!(g.walls.len(), 2 * (23 + 16 + 10 + 4 + 1) + 8 * (23 + 16));
        for w in &g.walls {
            let r = w.pos[0].hypot(w.pos[1]);
            let (side, bottom) = (0.0825 - r, w.pos[2] - 0.2);
            if bottom < side {
                assert!(
                    w.ghost[0] == 0.0
                        && w.ghost[1] == 0.0
                        && (w.ghost[2] as f64 + 2.0 * bottom).abs() < 1e-6
                );
            } else {
                let rg = (w.pos[0] + w.ghost[0] as f64).hypot(w.pos[1] + w.ghost[1] as f64);
                assert!((r + rg - 2.0 * 0.0825).abs() < 1e-6);
            }
        }
        // No fluid inside the cylinder; fluid below its foot stays.
        assert!(g
            .fluid
            .iter()
            .all(|x| x[0].hypot(x[1]) >= 0.0825 || x[2] < 0.2));
        assert!(g
            .fluid
            .iter()
            .any(|x| x[0].hypot(x[1]) < 0.0825 && x[2] < 0.2));
    }
}
