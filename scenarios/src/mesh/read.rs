//! Mesh files → triangles: STL (binary or ASCII, told apart by `stl_io`), OBJ (`tobj`,
//! polygons fanned into triangles) and height grids (CSV, [`super::grid`]). Vertices that coincide exactly are shared, so that the
//! closed-surface check sees each edge once per side.

use super::{MeshError, Triangles};
use std::path::Path;

pub fn read(path: &Path) -> Result<Triangles, MeshError> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let t = match ext.as_deref() {
        Some("stl") => stl(path)?,
        Some("obj") => obj(path)?,
        Some("csv") => {
            let text = std::fs::read_to_string(path).map_err(MeshError::Io)?;
            super::grid::read(&text)?
        }
        _ => {
            return Err(MeshError::Format(
                "the file name must end in .stl or .obj (a mesh) or .csv (a height grid)".into(),
            ))
        }
    };
    if t.faces.is_empty() {
        return Err(MeshError::Format("the file holds no triangles".into()));
    }
    Ok(t)
}

fn stl(path: &Path) -> Result<Triangles, MeshError> {
    let mut f = std::fs::File::open(path).map_err(MeshError::Io)?;
    let m = stl_io::read_stl(&mut f)
        .map_err(|e| MeshError::Format(format!("not a readable STL file: {e}")))?;
    let vertices = m
        .vertices
        .iter()
        .map(|v| [v[0] as f64, v[1] as f64, v[2] as f64])
        .collect();
    let faces = m
        .faces
        .iter()
        .map(|t| t.vertices.map(|i| i as u32))
        .collect();
    Ok(Triangles { vertices, faces })
}

fn obj(path: &Path) -> Result<Triangles, MeshError> {
    let options = tobj::LoadOptions {
        triangulate: true,
        single_index: true,
        ..Default::default()
    };
    // Materials are not read: a missing .mtl file is no error for geometry.
    let file = std::fs::File::open(path).map_err(MeshError::Io)?;
    let mut reader = std::io::BufReader::new(file);
    let (models, _) = tobj::load_obj_buf(&mut reader, &options, |_| {
        Err(tobj::LoadError::GenericFailure)
    })
    .map_err(|e| MeshError::Format(format!("not a readable OBJ file: {e}")))?;
    let mut t = Triangles::default();
    for m in models {
        let base = t.vertices.len() as u32;
        t.vertices
            .extend(m.mesh.positions.chunks_exact(3).map(|p| [p[0], p[1], p[2]]));
        t.faces.extend(
            m.mesh
                .indices
                .chunks_exact(3)
                .map(|f| [base + f[0], base + f[1], base + f[2]]),
        );
    }
    Ok(t.merged())
}
