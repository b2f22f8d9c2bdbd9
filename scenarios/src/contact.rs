//! Contact shapes from the scene: each body with `contact` gets its shape as a collider, and
//! every wall becomes a fixed obstacle, once any body has contact. A scene without contact
//! builds no colliders and pays nothing.
//!
//! A shape's surface is where the fluid meets it: a box's or cylinder's own faces, a tank's
//! inner faces. Particles sit dp/2 inside each side, so two surfaces in contact leave their
//! particles one dp apart, as the fluid's are.

use crate::bodies::v3;
use crate::scene::{ContactPieces, Scene, Wall};
use mbd::math::{DVec3, Pose};
use mbd::{BodyId, ContactMaterial, ContactShape, ContactSpec, GraphBuilder, MbdError};

/// Half the width a 2-D shape is given across y: any positive value, the same for all, so 2-D
/// shapes meet face to face.
const HALF_WIDTH_2D: f64 = 0.5;

/// Adds the colliders of the scene's bodies (`ids` in the scene's order) and, if any body has
/// contact, the walls as obstacles.
pub(crate) fn add(scene: &Scene, g: &mut GraphBuilder, ids: &[BodyId]) -> Result<(), MbdError> {
    if scene.bodies.iter().all(|b| b.contact.is_none()) {
        return Ok(());
    }
    for (b, &id) in scene.bodies.iter().zip(ids) {
        let Some(c) = b.contact else { continue };
        let material = ContactMaterial {
            friction: c.friction,
            restitution: c.restitution,
        };
        for (shape, pose) in pieces(&b.shape, scene, Some(c.pieces)) {
            g.add_collider(
                id,
                ContactSpec {
                    shape,
                    pose,
                    material,
                },
            )?;
        }
    }
    for w in &scene.walls {
        for (shape, pose) in pieces(w, scene, None) {
            g.add_obstacle(ContactSpec {
                shape,
                pose,
                material: ContactMaterial::YIELDING,
            })?;
        }
    }
    Ok(())
}

/// A cuboid spanning [lo, hi] (y across the 2-D width when `dim` is 2).
fn cuboid(lo: [f64; 3], hi: [f64; 3], dim: u32) -> (ContactShape, Pose) {
    let (mut lo, mut hi) = (lo, hi);
    if dim == 2 {
        (lo[1], hi[1]) = (-HALF_WIDTH_2D, HALF_WIDTH_2D);
    }
    let half = (v3(hi) - v3(lo)) * 0.5;
    let centre = (v3(hi) + v3(lo)) * 0.5;
    (
        ContactShape::Cuboid { half },
        Pose::from_translation(centre),
    )
}

/// The contact shapes of a wall or body shape: a box or cylinder as one solid (its surface
/// where the fluid meets it), a tank as the slabs outside its inner faces, a mesh as its
/// triangles (a wall) or, for a body (`body` gives how), convex pieces of it.
fn pieces(w: &Wall, scene: &Scene, body: Option<ContactPieces>) -> Vec<(ContactShape, Pose)> {
    let dim = scene.dim;
    match *w {
        Wall::Mesh(ref m) => {
            if let Some(mode) = body {
                let hull = |points| (ContactShape::ConvexHull { points }, Pose::IDENTITY);
                let convex = mesh_body_pieces(m, scene, mode);
                return convex.map_or(vec![], |c| c.hulls.into_iter().map(hull).collect());
            }
            let Ok(p) = crate::mesh::Placed::of(m, dim) else {
                return vec![];
            };
            let shape = ContactShape::TriMesh {
                vertices: contact_vertices(&p, dim),
                faces: p.faces,
            };
            vec![(shape, Pose::IDENTITY)]
        }
        Wall::Box { min, max, .. } => vec![cuboid(min, max, dim)],
        Wall::Cylinder {
            center,
            radius,
            z_min,
            z_max,
            ..
        } => {
            let (half_height, pose) = if dim == 2 {
                // A disc in the x–z plane: a cylinder across y (its axis, z, turned onto y).
                let c = DVec3::new(center[0], 0.0, center[2]);
                let turn = mbd::math::DQuat::from_rotation_x(-std::f64::consts::FRAC_PI_2);
                (HALF_WIDTH_2D, Pose::from_parts(c, turn))
            } else {
                let c = DVec3::new(center[0], center[1], 0.5 * (z_min + z_max));
                (0.5 * (z_max - z_min), Pose::from_translation(c))
            };
            let shape = ContactShape::Cylinder {
                radius,
                half_height,
            };
            vec![(shape, pose)]
        }
        Wall::Tank {
            min, max, open_top, ..
        } => tank(min, max, open_top, scene),
    }
}

/// The convex pieces a mesh body with contact touches with (the colliders, and what
/// `spindrift check` lists).
pub(crate) fn mesh_body_pieces(
    m: &crate::scene::MeshShape,
    scene: &Scene,
    mode: ContactPieces,
) -> Option<crate::mesh::convex::ConvexPieces> {
    let p = crate::mesh::Placed::of(m, scene.dim).ok()?;
    let vertices = contact_vertices(&p, scene.dim);
    Some(crate::mesh::convex::pieces(
        &vertices, &p.faces, p.solid, mode,
    ))
}

/// A placed mesh's vertices for contact: a 2-D prism spans the same width across y as the
/// other 2-D shapes.
fn contact_vertices(p: &crate::mesh::Placed, dim: u32) -> Vec<DVec3> {
    let (y0, y1) = (p.min[1], p.max[1]);
    p.vertices
        .iter()
        .map(|v| {
            if dim == 2 {
                let y = HALF_WIDTH_2D * (2.0 * (v.y - y0) / (y1 - y0) - 1.0);
                DVec3::new(v.x, y, v.z)
            } else {
                *v
            }
        })
        .collect()
}

/// A tank's bed, sides (none across a periodic axis) and lid (unless open) as slabs outside
/// its inner box [min, max], each as thick as the tank is large so nothing tunnels through.
fn tank(min: [f64; 3], max: [f64; 3], open_top: bool, scene: &Scene) -> Vec<(ContactShape, Pose)> {
    let dim = scene.dim;
    let t = (0..3)
        .map(|k| max[k] - min[k])
        .fold(0.0, f64::max)
        .max(1e-3);
    let periodic = scene.periodic();
    let (lo, hi) = (
        [min[0] - t, min[1] - t, min[2] - t],
        [max[0] + t, max[1] + t, max[2] + t],
    );
    let mut out = vec![cuboid(lo, [hi[0], hi[1], min[2]], dim)];
    if !open_top {
        out.push(cuboid([lo[0], lo[1], max[2]], hi, dim));
    }
    if !periodic[0] {
        out.push(cuboid(lo, [min[0], hi[1], hi[2]], dim));
        out.push(cuboid([max[0], lo[1], lo[2]], hi, dim));
    }
    if dim == 3 && !periodic[1] {
        out.push(cuboid(lo, [hi[0], min[1], hi[2]], dim));
        out.push(cuboid([lo[0], max[1], lo[2]], hi, dim));
    }
    out
}
