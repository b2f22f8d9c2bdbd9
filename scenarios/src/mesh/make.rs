//! Simple closed meshes and the writers for them, outward-wound: what the tests check the mesh
//! path against (a box, a cylinder and a sphere have exact answers) and what the examples'
//! mesh files were written with.

use super::Triangles;
use std::f64::consts::PI;
use std::io::Write;

/// A box's faces as its corners (bit 0: x, 1: y, 2: z at max), counter-clockwise seen from
/// outside, with the axis and side each faces.
const QUADS: [([usize; 4], usize, i32); 6] = [
    ([0, 2, 3, 1], 2, -1),
    ([4, 5, 7, 6], 2, 1),
    ([0, 1, 5, 4], 1, -1),
    ([2, 6, 7, 3], 1, 1),
    ([0, 4, 6, 2], 0, -1),
    ([1, 3, 7, 5], 0, 1),
];

/// The corner `i` (bits as in [`QUADS`]) of the box [min, max].
fn corner(min: [f64; 3], max: [f64; 3], i: usize) -> [f64; 3] {
    std::array::from_fn(|k| if i & (1 << k) == 0 { min[k] } else { max[k] })
}

/// The box [min, max], two triangles a face.
pub fn cuboid(min: [f64; 3], max: [f64; 3]) -> Triangles {
    let mut t = Triangles {
        vertices: (0..8).map(|i| corner(min, max, i)).collect(),
        faces: vec![],
    };
    for (q, _, _) in QUADS {
        t.faces.push([q[0], q[1], q[2]].map(|i| i as u32));
        t.faces.push([q[0], q[2], q[3]].map(|i| i as u32));
    }
    t
}

/// The solid made of cubes of side `size` at the integer cells `cells` from `origin`: the
/// faces between a filled and an empty cell, so any blocky shape (an L, a U, a stair) is one
/// closed surface. Cells that touch only along an edge make that edge non-manifold.
pub fn cells(origin: [f64; 3], size: f64, cells: &[[i32; 3]]) -> Triangles {
    let filled: std::collections::HashSet<[i32; 3]> = cells.iter().copied().collect();
    let mut t = Triangles::default();
    for c in cells {
        // Each corner from its integer index, so neighbours' shared corners are equal bits.
        let min: [f64; 3] = std::array::from_fn(|k| origin[k] + c[k] as f64 * size);
        let max: [f64; 3] = std::array::from_fn(|k| origin[k] + (c[k] + 1) as f64 * size);
        for (q, axis, side) in QUADS {
            let mut n = *c;
            n[axis] += side;
            if filled.contains(&n) {
                continue;
            }
            let base = t.vertices.len() as u32;
            t.vertices.extend(q.map(|i| corner(min, max, i)));
            t.faces.push([base, base + 1, base + 2]);
            t.faces.push([base, base + 2, base + 3]);
        }
    }
    t.merged()
}

/// A solid of revolution about the z axis through (cx, cy): `profile` lists (radius, z) from
/// the bottom to the top, each radius > 0; `n` segments round; flat caps at both ends.
pub fn revolved(centre: [f64; 2], profile: &[(f64, f64)], n: u32) -> Triangles {
    let mut t = Triangles::default();
    let ring = |t: &mut Triangles, r: f64, z: f64| {
        for i in 0..n {
            let a = 2.0 * PI * i as f64 / n as f64;
            t.vertices
                .push([centre[0] + r * a.cos(), centre[1] + r * a.sin(), z]);
        }
    };
    for &(r, z) in profile {
        ring(&mut t, r, z);
    }
    let bottom = t.vertices.len() as u32;
    t.vertices.push([centre[0], centre[1], profile[0].1]);
    t.vertices
        .push([centre[0], centre[1], profile[profile.len() - 1].1]);
    let top = bottom + 1;
    let at = |k: usize, i: u32| k as u32 * n + i % n;
    for k in 0..profile.len() - 1 {
        for i in 0..n {
            let (a, b, c, d) = (at(k, i), at(k, i + 1), at(k + 1, i + 1), at(k + 1, i));
            t.faces.push([a, b, c]);
            t.faces.push([a, c, d]);
        }
    }
    let last = profile.len() - 1;
    for i in 0..n {
        t.faces.push([bottom, at(0, i + 1), at(0, i)]);
        t.faces.push([top, at(last, i), at(last, i + 1)]);
    }
    t
}

/// A vertical cylinder of `radius` from z0 to z1, `n` segments.
pub fn cylinder(centre: [f64; 2], radius: f64, z0: f64, z1: f64, n: u32) -> Triangles {
    revolved(centre, &[(radius, z0), (radius, z1)], n)
}

/// A sphere: an icosahedron whose faces are split `levels` times and pushed onto the sphere.
pub fn sphere(centre: [f64; 3], radius: f64, levels: u32) -> Triangles {
    let g = (1.0 + 5f64.sqrt()) / 2.0;
    let mut v: Vec<[f64; 3]> = vec![
        [-1.0, g, 0.0],
        [1.0, g, 0.0],
        [-1.0, -g, 0.0],
        [1.0, -g, 0.0],
        [0.0, -1.0, g],
        [0.0, 1.0, g],
        [0.0, -1.0, -g],
        [0.0, 1.0, -g],
        [g, 0.0, -1.0],
        [g, 0.0, 1.0],
        [-g, 0.0, -1.0],
        [-g, 0.0, 1.0],
    ];
    let mut f: Vec<[u32; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    let unit = |p: [f64; 3]| {
        let l = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
        p.map(|c| c / l)
    };
    for p in v.iter_mut() {
        *p = unit(*p);
    }
    for _ in 0..levels {
        let mut mid = std::collections::HashMap::new();
        let mut split = |a: u32, b: u32, v: &mut Vec<[f64; 3]>| -> u32 {
            *mid.entry((a.min(b), a.max(b))).or_insert_with(|| {
                let (p, q) = (v[a as usize], v[b as usize]);
                v.push(unit([p[0] + q[0], p[1] + q[1], p[2] + q[2]]));
                v.len() as u32 - 1
            })
        };
        let mut next = vec![];
        for [a, b, c] in f {
            let (ab, bc, ca) = (
                split(a, b, &mut v),
                split(b, c, &mut v),
                split(c, a, &mut v),
            );
            next.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        f = next;
    }
    Triangles {
        vertices: v
            .iter()
            .map(|p| [0, 1, 2].map(|k| centre[k] + radius * p[k]))
            .collect(),
        faces: f,
    }
}

/// Writes binary STL (`ascii` false) or ASCII STL.
pub fn write_stl(t: &Triangles, path: &std::path::Path, ascii: bool) -> std::io::Result<()> {
    let mut out = std::io::BufWriter::new(std::fs::File::create(path)?);
    let corners = |f: &[u32; 3]| f.map(|i| t.vertices[i as usize].map(|c| c as f32));
    let normal = |p: [[f32; 3]; 3]| {
        let (u, v) = (
            [0, 1, 2].map(|k| p[1][k] - p[0][k]),
            [0, 1, 2].map(|k| p[2][k] - p[0][k]),
        );
        let n = [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ];
        let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2])
            .sqrt()
            .max(f32::MIN_POSITIVE);
        n.map(|c| c / l)
    };
    if ascii {
        writeln!(out, "solid spindrift")?;
        for f in &t.faces {
            let p = corners(f);
            let n = normal(p);
            writeln!(
                out,
                "facet normal {:e} {:e} {:e}\n outer loop",
                n[0], n[1], n[2]
            )?;
            for q in p {
                writeln!(out, "  vertex {:e} {:e} {:e}", q[0], q[1], q[2])?;
            }
            writeln!(out, " endloop\nendfacet")?;
        }
        writeln!(out, "endsolid spindrift")?;
    } else {
        out.write_all(&[0u8; 80])?;
        out.write_all(&(t.faces.len() as u32).to_le_bytes())?;
        for f in &t.faces {
            let p = corners(f);
            for c in std::iter::once(normal(p)).chain(p) {
                for x in c {
                    out.write_all(&x.to_le_bytes())?;
                }
            }
            out.write_all(&[0, 0])?;
        }
    }
    out.flush()
}

/// Writes a Wavefront OBJ file.
pub fn write_obj(t: &Triangles, path: &std::path::Path) -> std::io::Result<()> {
    let mut out = std::io::BufWriter::new(std::fs::File::create(path)?);
    for v in &t.vertices {
        // Shortest round-trip decimal: the file holds the f64 coordinates exactly.
        writeln!(out, "v {:?} {:?} {:?}", v[0], v[1], v[2])?;
    }
    for f in &t.faces {
        writeln!(out, "f {} {} {}", f[0] + 1, f[1] + 1, f[2] + 1)?;
    }
    out.flush()
}
