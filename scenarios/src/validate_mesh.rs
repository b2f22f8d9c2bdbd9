//! Checks of a mesh shape's fields and of the mesh itself (`crate::mesh::check`): every refusal
//! names the field, the file and what is wrong with it.

use crate::scene::{FluidBlock, MeshShape, Scene, Wall};
use crate::validate::{finite3, range, SceneError};

pub(crate) fn mesh(prefix: &str, m: &MeshShape, s: &Scene) -> Result<(), SceneError> {
    range(
        format!("{prefix}.scale"),
        m.scale,
        m.scale > 0.0,
        "a positive factor (0.001 for a file in millimetres)",
    )?;
    finite3(&format!("{prefix}.rotate"), m.rotate)?;
    finite3(&format!("{prefix}.translate"), m.translate)?;
    if let Some(l) = m.layers {
        range(
            format!("{prefix}.layers"),
            l as f64,
            (1..=20).contains(&l),
            "1 ≤ layers ≤ 20",
        )?;
    } else if !m.solid {
        return Err(SceneError::Range {
            field: format!("{prefix}.layers"),
            value: "absent".into(),
            allowed: "1 to 20 for a sheet (\"solid\": false): the wall's thickness behind its wetted side, in particle layers".into(),
        });
    }
    let refuse = |why: String| SceneError::Range {
        field: format!("{prefix}.path"),
        value: format!("{:?}", m.path),
        allowed: format!("a valid mesh: {why}"),
    };
    let placed = crate::mesh::Placed::of(m, s.dim).map_err(|e| refuse(e.to_string()))?;
    let grid = m.path.to_ascii_lowercase().ends_with(".csv");
    crate::mesh::check(&placed, s.dim, grid).map_err(refuse)?;
    crate::mesh::units_check(&placed, scene_size(s), s.dp, m.scale).map_err(refuse)
}

/// A fluid region from a mesh: a closed solid, without layers.
pub(crate) fn fluid_region(prefix: &str, m: &MeshShape, s: &Scene) -> Result<(), SceneError> {
    if !m.solid || m.layers.is_some() {
        return Err(SceneError::Range {
            field: format!("{prefix}.{}", if m.solid { "layers" } else { "solid" }),
            value: if m.solid { format!("{:?}", m.layers) } else { "false".into() },
            allowed: "a fluid region is the whole inside of a closed mesh: \"solid\": true and no \"layers\"".into(),
        });
    }
    mesh(prefix, m, s)
}

/// The largest extent of the scene's fluid blocks and box-shaped walls (m).
fn scene_size(s: &Scene) -> f64 {
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    let boxes = s.fluid.iter().filter_map(|b| match b {
        FluidBlock::Box { min, max } => Some((min, max)),
        FluidBlock::Mesh(_) => None,
    });
    let walls = s.walls.iter().filter_map(|w| match w {
        Wall::Tank { min, max, .. } | Wall::Box { min, max, .. } => Some((min, max)),
        _ => None,
    });
    for (a, b) in boxes.chain(walls) {
        for k in 0..3 {
            lo[k] = lo[k].min(a[k]);
            hi[k] = hi[k].max(b[k]);
        }
    }
    (0..3).map(|k| hi[k] - lo[k]).fold(0.0, f64::max)
}
