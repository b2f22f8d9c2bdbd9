//! Shapes from triangle meshes: reading the file ([`read`]), checking it ([`check`]), placing
//! it in the scene and answering the two questions particle generation asks of any shape: the
//! closest point of its surface, and which side of it a point lies on ([`Placed`]).
//!
//! A file is read once per run however many shapes and resolutions use it (a cache keyed by
//! the path, its size and its modification time).

mod check;
pub mod convex;
mod fill;
mod grid;
pub mod make;
mod mass;
mod read;

pub use check::{check, units_check};
pub use fill::{inside, particles};
pub use mass::mass_props;

use crate::scene::MeshShape;
use parry3d_f64::math::Vector;
use parry3d_f64::query::PointQueryWithLocation;
use parry3d_f64::shape::{TriMesh, TriMeshFlags, TrianglePointLocation};
use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, OnceLock};

#[derive(Debug, thiserror::Error)]
pub enum MeshError {
    #[error("cannot read it: {0}")]
    Io(std::io::Error),
    #[error("{0}")]
    Format(String),
}

/// Triangles as the file gives them (file units), counter-clockwise seen from the wetted side.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Triangles {
    pub vertices: Vec<[f64; 3]>,
    pub faces: Vec<[u32; 3]>,
}

impl Triangles {
    /// The same triangles with vertices that coincide exactly stored once.
    pub fn merged(self) -> Triangles {
        let mut index: HashMap<[u64; 3], u32> = HashMap::new();
        let mut vertices = vec![];
        let remap: Vec<u32> = self
            .vertices
            .iter()
            .map(|v| {
                *index
                    .entry(v.map(|c| (c + 0.0).to_bits()))
                    .or_insert_with(|| {
                        vertices.push(*v);
                        vertices.len() as u32 - 1
                    })
            })
            .collect();
        let faces = self
            .faces
            .iter()
            .map(|f| f.map(|i| remap[i as usize]))
            .collect();
        Triangles { vertices, faces }
    }
}

type Cache = Mutex<HashMap<(PathBuf, u64, Option<std::time::SystemTime>), Arc<Triangles>>>;

/// The triangles of a file, read once.
pub fn load(path: &Path) -> Result<Arc<Triangles>, MeshError> {
    static CACHE: OnceLock<Cache> = OnceLock::new();
    let meta = std::fs::metadata(path).map_err(MeshError::Io)?;
    let key = (path.to_path_buf(), meta.len(), meta.modified().ok());
    let cache = CACHE.get_or_init(Default::default);
    if let Some(t) = cache.lock().unwrap().get(&key) {
        return Ok(t.clone());
    }
    let t = Arc::new(read::read(path)?.merged());
    cache.lock().unwrap().insert(key, t.clone());
    Ok(t)
}

/// A mesh placed in the scene (metres), with the queries on its surface.
pub struct Placed {
    pub vertices: Vec<Vector>,
    pub faces: Vec<[u32; 3]>,
    pub min: [f64; 3],
    pub max: [f64; 3],
    /// Which surface mirrors and sides are taken from (in 2-D, the sides along y only).
    surface: TriMesh,
    /// The edges (vertex pairs, lower first) and vertices of `surface` on its rim: a sheet's
    /// edge, beyond which a point is neither in front of it nor behind it.
    rim_edges: HashSet<(u32, u32)>,
    rim_vertices: HashSet<u32>,
    pub solid: bool,
}

impl Placed {
    /// Reads (or takes from the cache) and places the shape's mesh. In 2-D the mesh is a prism
    /// across y; its end caps are left out of the queries, so that the plane y = 0 sees the
    /// outline.
    pub fn of(shape: &MeshShape, dim: u32) -> Result<Placed, MeshError> {
        let t = load(Path::new(&shape.path))?;
        let r = rotation(shape.rotate);
        let t0 = Vector::from_array(shape.translate);
        let vertices: Vec<Vector> = t
            .vertices
            .iter()
            .map(|v| r * (Vector::from_array(*v) * shape.scale) + t0)
            .collect();
        let (mut min, mut max) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
        for v in &vertices {
            for k in 0..3 {
                min[k] = min[k].min(v[k]);
                max[k] = max[k].max(v[k]);
            }
        }
        let faces = t.faces.clone();
        let query_faces: Vec<[u32; 3]> = if dim == 2 {
            faces
                .iter()
                .copied()
                .filter(|f| side_face(&vertices, *f))
                .collect()
        } else {
            faces.clone()
        };
        if query_faces.is_empty() {
            return Err(MeshError::Format(
                "no side faces across y: a 2-D scene takes a prism across y".into(),
            ));
        }
        let surface = TriMesh::with_flags(
            vertices.clone(),
            query_faces,
            TriMeshFlags::ORIENTED | TriMeshFlags::MERGE_DUPLICATE_VERTICES,
        )
        .map_err(|e| MeshError::Format(format!("not a usable triangle mesh: {e:?}")))?;
        let (rim_edges, rim_vertices) = rim(surface.indices());
        Ok(Placed {
            vertices,
            faces,
            min,
            max,
            surface,
            rim_edges,
            rim_vertices,
            solid: shape.solid,
        })
    }

    /// The volume it encloses and its surface area; in 2-D, per metre of the prism's width
    /// (the outline's area and perimeter). What the memory estimate counts particles from.
    pub fn measure(&self, dim: u32) -> (f64, f64) {
        let v = &self.vertices;
        let sides = self.faces.iter().filter(|f| dim == 3 || side_face(v, **f));
        let area: f64 = sides
            .map(|f| {
                let [a, b, c] = f.map(|j| v[j as usize]);
                0.5 * (b - a).cross(c - a).length()
            })
            .sum();
        let volume = check::signed_volume(v, &self.faces).abs();
        if dim == 2 {
            let w = (self.max[1] - self.min[1]).max(f64::MIN_POSITIVE);
            (volume / w, area / w)
        } else {
            (volume, area)
        }
    }

    /// The closest point of the wetted surface to `x`, and whether `x` lies behind it (inside
    /// a solid, or on the dry side of a sheet; a point whose closest point is on a sheet's rim
    /// lies beside the sheet, not behind it).
    pub fn project(&self, x: [f64; 3]) -> ([f64; 3], bool) {
        let (p, (tri, at)) = self
            .surface
            .project_local_point_and_get_location(Vector::from_array(x), false);
        let behind = p.is_inside && (self.solid || !self.on_rim(tri, at));
        (p.point.to_array(), behind)
    }

    fn on_rim(&self, tri: u32, at: TrianglePointLocation) -> bool {
        let [a, b, c] = self.surface.indices()[tri as usize];
        let edge = |u: u32, v: u32| self.rim_edges.contains(&(u.min(v), u.max(v)));
        match at {
            TrianglePointLocation::OnEdge(0, _) => edge(a, b),
            TrianglePointLocation::OnEdge(1, _) => edge(b, c),
            TrianglePointLocation::OnEdge(_, _) => edge(a, c),
            TrianglePointLocation::OnVertex(i) => {
                self.rim_vertices.contains(&[a, b, c][i as usize])
            }
            _ => false,
        }
    }
}

/// The edges that only one triangle has, and their vertices.
fn rim(faces: &[[u32; 3]]) -> (HashSet<(u32, u32)>, HashSet<u32>) {
    let mut count: HashMap<(u32, u32), u32> = HashMap::new();
    for f in faces {
        for k in 0..3 {
            let (u, v) = (f[k], f[(k + 1) % 3]);
            *count.entry((u.min(v), u.max(v))).or_default() += 1;
        }
    }
    let edges: HashSet<(u32, u32)> = count
        .into_iter()
        .filter(|(_, n)| *n == 1)
        .map(|(e, _)| e)
        .collect();
    let vertices = edges.iter().flat_map(|&(u, v)| [u, v]).collect();
    (edges, vertices)
}

/// Rotation by `deg` degrees about x, then y, then z (fixed axes).
fn rotation(deg: [f64; 3]) -> parry3d_f64::math::Mat3 {
    use parry3d_f64::math::Mat3;
    let [a, b, c] = deg.map(f64::to_radians);
    Mat3::from_rotation_z(c) * Mat3::from_rotation_y(b) * Mat3::from_rotation_x(a)
}

/// Whether a face of a 2-D prism is one of its sides (across y), not an end cap.
pub(crate) fn side_face(v: &[Vector], f: [u32; 3]) -> bool {
    normal(v, f).y.abs() < 0.5
}

/// The unit normal of a face (right-handed winding); zero for a degenerate face.
fn normal(v: &[Vector], f: [u32; 3]) -> Vector {
    let [a, b, c] = f.map(|i| v[i as usize]);
    (b - a).cross(c - a).normalize_or_zero()
}

/// The mesh path of a shape taken from the scene file's folder when relative.
pub fn resolve(shape: &mut MeshShape, base: &Path) {
    let p = Path::new(&shape.path);
    if p.is_relative() {
        shape.path = base.join(p).to_string_lossy().into_owned();
    }
}

#[cfg(test)]
mod tests;
