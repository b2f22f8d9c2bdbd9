//! What a mesh must be before particles are placed from it, each refusal naming the triangle:
//! no degenerate triangles; a consistent winding (each edge run once each way by the two
//! triangles that share it); for a solid, closed and wound outward; of a size that fits the
//! scene (a file in millimetres read as metres is 1000× too large).

use super::Placed;
use parry3d_f64::math::Vector;
use std::collections::HashMap;

fn at(v: Vector) -> String {
    format!("({:.4}, {:.4}, {:.4})", v.x, v.y, v.z)
}

/// Checks the placed mesh of a shape (`solid` as the shape says); the message names the
/// triangle (its index in the file, from 0) and where it lies.
pub fn check(m: &Placed, dim: u32, grid: bool) -> Result<(), String> {
    if grid && m.solid {
        return Err(
            "a height grid is a sheet, not a closed solid: give it \"solid\": false and \"layers\""
                .into(),
        );
    }
    let v = &m.vertices;
    let size = (0..3).map(|k| m.max[k] - m.min[k]).fold(0.0, f64::max);
    for (i, f) in m.faces.iter().enumerate() {
        let [a, b, c] = f.map(|j| v[j as usize]);
        let area = 0.5 * (b - a).cross(c - a).length();
        if f[0] == f[1] || f[1] == f[2] || f[0] == f[2] || area <= 1e-12 * size * size {
            return Err(format!(
                "triangle {i} at {} is degenerate (zero area): remove it or repair the mesh",
                at(a)
            ));
        }
    }
    // Directed edges: a consistently wound surface runs each shared edge once each way.
    let mut edges: HashMap<(u32, u32), usize> = HashMap::new();
    for (i, f) in m.faces.iter().enumerate() {
        for k in 0..3 {
            let e = (f[k], f[(k + 1) % 3]);
            if let Some(j) = edges.insert(e, i) {
                return Err(format!(
                    "triangles {j} and {i} run the edge from {} to {} the same way: one of them is wound the other way round (a flipped normal), or more than two triangles share the edge",
                    at(v[e.0 as usize]),
                    at(v[e.1 as usize])
                ));
            }
        }
    }
    if m.solid {
        if let Some((&(a, b), &i)) = edges
            .iter()
            .filter(|(&(a, b), _)| !edges.contains_key(&(b, a)))
            .min_by_key(|(_, &i)| i)
        {
            return Err(format!(
                "not closed: triangle {i}'s edge from {} to {} has no neighbour; a solid needs a closed surface (or set \"solid\": false for a sheet with \"layers\")",
                at(v[a as usize]),
                at(v[b as usize])
            ));
        }
        let volume = signed_volume(v, &m.faces);
        if volume <= 0.0 {
            return Err(format!(
                "its normals point inward (signed volume {volume:.4e} m³): the triangles must wind counter-clockwise seen from outside; reverse the winding"
            ));
        }
    }
    if dim == 2 && !(m.min[1] < 0.0 && m.max[1] > 0.0) {
        return Err(format!(
            "spans y from {:.4} to {:.4} m: a 2-D scene cuts the mesh at y = 0, so it must be a prism across y = 0",
            m.min[1], m.max[1]
        ));
    }
    Ok(())
}

/// Refuses a mesh whose size cannot be meant for the scene: larger than 20 times the scene's
/// extent (`scene_size`, m) or smaller than two particle spacings.
pub fn units_check(m: &Placed, scene_size: f64, dp: f64, scale: f64) -> Result<(), String> {
    let size = (0..3).map(|k| m.max[k] - m.min[k]).fold(0.0, f64::max);
    if size > 20.0 * scene_size {
        return Err(format!(
            "the mesh is {size:.4} m across (scale {scale}) in a scene {scene_size:.4} m across: its units look far off (a file in millimetres needs \"scale\": 0.001)"
        ));
    }
    if size < 2.0 * dp {
        return Err(format!(
            "the mesh is {size:.3e} m across (scale {scale}), under two particle spacings (dp = {dp} m): its units look far off (a file in metres read with \"scale\": 0.001?)"
        ));
    }
    Ok(())
}

/// The volume the surface encloses (positive when wound outward).
pub(crate) fn signed_volume(v: &[Vector], faces: &[[u32; 3]]) -> f64 {
    faces
        .iter()
        .map(|f| {
            let [a, b, c] = f.map(|j| v[j as usize]);
            a.dot(b.cross(c)) / 6.0
        })
        .sum()
}
