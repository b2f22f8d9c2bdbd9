//! Refuses mDBC walls too thin for the kernel. A fluid particle next to a wall must find
//! wall particles across the part of its support that lies behind the wall; where the wall is
//! thinner, it sees a void there and water leaks through (docs/scene-format.md "How thick a
//! wall must be" has the measurements that set the bound).
//!
//! The bound is a number of layers: the fewest of a flat wall on the lattice whose missing
//! share of the kernel sum stays within `MAX_DEFICIT`. Each wetted face is then measured on
//! the particles, along its inward normal, so that walls resting on one another add up, and a
//! solid whose far side is wetted too (a coarse cylinder) is not taken for a thin wall.

use crate::geometry::{Generated, WallParticle};
use crate::scene::{Scene, Wall};
use crate::validate::SceneError;
use sph_core::Wendland;
use std::collections::HashMap;

/// The largest share of its kernel sum a fluid particle next to a flat wall may miss behind
/// it. Still water 1 m deep drained through beds that missed 0.18% and 0.53% (3-D) and 0.82%
/// (2-D), and held on beds that missed 0.02% (2-D) and 0.000% (3-D).
pub const MAX_DEFICIT: f64 = 0.001;

/// How far from a probe point a wall particle may lie and still fill it, in dp, when it lies
/// no nearer the face than half a spacing above the probe: that takes in the innermost ring
/// of a cylinder whose rings stop about a spacing short of its axis, and leaves out the last
/// layer of a wall, one spacing in front of a probe in the void behind it.
const FILL_TOLERANCE: f64 = 1.1;

/// The share of its kernel sum a fluid particle dp/2 from a flat wall of `layers` on the
/// lattice misses: the lattice sites beyond the wall's last layer.
pub fn lattice_deficit(h: f64, dim: usize, dp: f64, layers: usize) -> f64 {
    let kernel = Wendland::new(h, dim);
    let reach = (2.0 * h / dp).ceil() as i64;
    let lateral = if dim == 2 { 0..=0 } else { -reach..=reach };
    let (mut full, mut beyond) = (0.0, 0.0);
    for a in -reach..=reach {
        for b in lateral.clone() {
            for c in -reach..=reach {
                let w = kernel.w(dp * ((a * a + b * b + c * c) as f64).sqrt());
                full += w;
                if -c > layers as i64 {
                    beyond += w;
                }
            }
        }
    }
    beyond / full
}

/// The fewest layers of a flat wall that keep the deficit within `MAX_DEFICIT`.
pub fn layers_needed(h: f64, dim: usize, dp: f64) -> usize {
    (1..)
        .find(|&l| lattice_deficit(h, dim, dp, l) <= MAX_DEFICIT)
        .unwrap()
}

/// Boundary (or fluid) particles with their mirror vectors, bucketed in cells of 2 dp, so
/// that the 3 × 3 × 3 cells about a point hold everything within the tolerances below.
struct Lattice {
    dp: f64,
    cells: HashMap<[i64; 3], Vec<Point>>,
}

/// A position and its mirror vector (zero for fluid).
type Point = ([f64; 3], [f32; 3]);

impl Lattice {
    fn new(particles: &[WallParticle], dp: f64, periodic: &[(usize, f64, f64)]) -> Self {
        Self::of(particles.iter().map(|p| (p.pos, p.ghost)), dp, periodic)
    }

    fn of(points: impl Iterator<Item = Point>, dp: f64, periodic: &[(usize, f64, f64)]) -> Self {
        let mut l = Lattice {
            dp,
            cells: HashMap::new(),
        };
        for (pos, ghost) in points {
            l.insert(pos, ghost);
            // Images across a periodic seam, so that a probe near it finds the far side.
            for &(k, lo, hi) in periodic {
                let mut image = pos;
                if pos[k] - lo < 2.0 * dp {
                    image[k] += hi - lo;
                } else if hi - pos[k] < 2.0 * dp {
                    image[k] -= hi - lo;
                } else {
                    continue;
                }
                l.insert(image, ghost);
            }
        }
        l
    }

    fn key(&self, x: [f64; 3]) -> [i64; 3] {
        x.map(|v| (v / (2.0 * self.dp)).floor() as i64)
    }

    fn insert(&mut self, x: [f64; 3], ghost: [f32; 3]) {
        let k = self.key(x);
        self.cells.entry(k).or_default().push((x, ghost));
    }

    /// The particles within 2 dp of `x`, and some further: each with its offset from `x`.
    fn around(&self, x: [f64; 3]) -> impl Iterator<Item = Point> + '_ {
        let c = self.key(x);
        (-1..=1)
            .flat_map(move |dx| {
                (-1..=1)
                    .flat_map(move |dy| (-1..=1).map(move |dz| [c[0] + dx, c[1] + dy, c[2] + dz]))
            })
            .filter_map(|k| self.cells.get(&k))
            .flatten()
            .map(move |(p, g)| (std::array::from_fn(|a| p[a] - x[a]), *g))
    }

    /// The position and ghost vector of a wall particle that fills the probe point `x` on a
    /// walk along `inward` (see `FILL_TOLERANCE`), if any.
    fn fills(&self, x: [f64; 3], inward: [f64; 3]) -> Option<Point> {
        let tol2 = (FILL_TOLERANCE * self.dp).powi(2);
        self.around(x)
            .find(|(d, _)| dot(*d, inward) > -0.5 * self.dp && dot(*d, *d) < tol2)
            .map(|(d, g)| (std::array::from_fn(|a| x[a] + d[a]), g))
    }

    /// The offset from `x` of the particle nearest it within `tolerance` dp, if any.
    fn nearest(&self, x: [f64; 3], tolerance: f64) -> Option<[f64; 3]> {
        self.around(x)
            .map(|(d, _)| d)
            .filter(|d| dot(*d, *d) < (tolerance * self.dp).powi(2))
            .min_by(|a, b| dot(*a, *a).total_cmp(&dot(*b, *b)))
    }
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    (0..3).map(|k| a[k] * b[k]).sum()
}

/// The thinnest point of one group of boundary particles.
struct Thinnest {
    index: usize,
    /// Wall layers found behind the face.
    layers: usize,
    /// How far the wall reaches behind the fluid particle next to the face, in dp: the layers
    /// when that particle sits dp/2 off the face as the lattice puts it, less when closer.
    reach: f64,
}

/// Measures the wall behind each particle of the wetted face (mirror vector of one dp) along
/// the inward normal, up to one layer past `needed`. A run of layers that reaches a particle
/// whose ghost points out through a far face with water at it is a solid in the water: not a
/// thin wall.
fn thinnest(
    particles: &[WallParticle],
    range: std::ops::Range<usize>,
    lattice: &Lattice,
    fluid: &Lattice,
    needed: usize,
) -> Option<Thinnest> {
    let dp = lattice.dp;
    let mut worst: Option<Thinnest> = None;
    for i in range {
        let p = &particles[i];
        let g = p.ghost.map(f64::from);
        let len = g.iter().map(|v| v * v).sum::<f64>().sqrt();
        // The layer next to a flat or curved face (corners mirror through a point, further).
        if !(0.9 * dp..1.1 * dp).contains(&len) {
            continue;
        }
        // A face another wall covers (a box resting on one below) is not wetted.
        let front: [f64; 3] = std::array::from_fn(|a| p.pos[a] + g[a]);
        if lattice.nearest(front, 0.5).is_some() {
            continue;
        }
        // Only faces the water touches at the start; a face dry then is part of a wall whose
        // wetted faces are measured (a tank's floor under the water column, say).
        let Some(next) = fluid.nearest(front, 0.75) else {
            continue;
        };
        let inward = g.map(|v| -v / len);
        let probe = |k: usize| -> [f64; 3] {
            std::array::from_fn(|a| p.pos[a] + inward[a] * k as f64 * dp)
        };
        let mut layers = 1;
        let mut solid = false;
        while layers <= needed {
            // A hole of one spacing (the axis of a cylinder whose rings stop short of it) is
            // not a void: the particle beyond it stands in.
            let found = lattice
                .fills(probe(layers), inward)
                .or_else(|| lattice.fills(probe(layers + 1), inward));
            let Some((at, gh)) = found else { break };
            if dot(gh.map(f64::from), inward) > 0.0 {
                // Water beyond the far face too: a solid in the water, not a wall with a void
                // behind it. A far face with no water at it counts as wall like any other (a
                // plate dry on one side, a bed whose bottom was not listed as dry).
                let beyond: [f64; 3] = std::array::from_fn(|a| at[a] + f64::from(gh[a]));
                if fluid.nearest(beyond, 0.75).is_some() {
                    solid = true;
                    break;
                }
            }
            layers += 1;
        }
        // A box whose extent is not whole spacings puts its face off the fluid's lattice, and
        // the fluid particle next to it closer than dp/2: the wall reaches less far behind it.
        let gap = 0.5 * len - dot(next, inward);
        let reach = layers as f64 - 0.5 + gap / dp;
        if !solid && reach < needed as f64 - 1e-6 && worst.as_ref().is_none_or(|w| reach < w.reach)
        {
            worst = Some(Thinnest {
                index: i,
                layers,
                reach,
            });
        }
    }
    worst
}

fn field(prefix: &str, w: &Wall) -> String {
    match w {
        Wall::Tank { .. } => format!("{prefix}.tank.layers"),
        Wall::Box {
            layers: Some(_), ..
        } => format!("{prefix}.box.layers"),
        Wall::Box { .. } => format!("{prefix}.box (its min and max)"),
        Wall::Cylinder {
            layers: Some(_), ..
        } => format!("{prefix}.cylinder.layers"),
        Wall::Cylinder { .. } => format!("{prefix}.cylinder.radius"),
        Wall::Mesh(m) if m.layers.is_some() => format!("{prefix}.mesh.layers"),
        Wall::Mesh(_) => format!("{prefix}.mesh (its size)"),
    }
}

fn refusal(
    field: String,
    p: &WallParticle,
    t: &Thinnest,
    needed: usize,
    dp: f64,
    h: f64,
) -> SceneError {
    let [x, y, z] = p.pos;
    SceneError::Range {
        field,
        value: format!(
            "{} layer(s) of wall behind the wetted face at ({x:.3}, {y:.3}, {z:.3}), reaching {:.2} dp behind the fluid particle next to it",
            t.layers, t.reach
        ),
        allowed: format!(
            "at least {needed} layers ({:.4} m) under mDBC at dp = {dp}, h = {h:.4} m, with the face on the fluid's lattice: with less, a fluid particle next to the wall misses over {:.1}% of its kernel sum behind it, and water leaks through",
            needed as f64 * dp,
            100.0 * MAX_DEFICIT
        ),
    }
}

/// Checks the fixed walls (which add up where they touch) and each body with the walls it may
/// stand on.
pub fn check(scene: &Scene, g: &Generated, dp: f64, h: f64) -> Result<(), SceneError> {
    let needed = layers_needed(h, scene.dim as usize, dp);
    let periodic: Vec<(usize, f64, f64)> = scene.domain.as_ref().map_or(vec![], |d| {
        [(0, d.periodic_x), (1, d.periodic_y)]
            .into_iter()
            .filter(|(_, on)| *on)
            .map(|(k, _)| (k, d.min[k], d.max[k]))
            .collect()
    });
    let walls = Lattice::new(&g.walls, dp, &periodic);
    let fluid = Lattice::of(g.fluid.iter().map(|x| (*x, [0.0; 3])), dp, &periodic);
    for (i, span) in g.wall_spans.iter().enumerate() {
        if let Some(t) = thinnest(&g.walls, span.clone(), &walls, &fluid, needed) {
            let f = field(&format!("walls[{i}]"), &scene.walls[i]);
            return Err(refusal(f, &g.walls[t.index], &t, needed, dp, h));
        }
    }
    for (b, parts) in g.bodies.iter().enumerate() {
        // A body standing on a wall (a pile on the bed) has the wall behind its foot.
        let own = Lattice::of(
            parts.iter().chain(&g.walls).map(|p| (p.pos, p.ghost)),
            dp,
            &periodic,
        );
        if let Some(t) = thinnest(parts, 0..parts.len(), &own, &fluid, needed) {
            let f = field(&format!("bodies[{b}].shape"), &scene.bodies[b].shape);
            return Err(refusal(f, &parts[t.index], &t, needed, dp, h));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests;
