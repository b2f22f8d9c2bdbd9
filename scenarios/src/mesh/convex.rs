//! Convex pieces of a body's mesh for contact. rapier's contact solver touches convex shapes
//! (or triangles, which only fixed obstacles may be), so a body touches through its convex
//! hull where the hull is close to the mesh, and through a decomposition into convex parts
//! (V-HACD: Mamou & Ghorbel 2009, "A simple and efficient approach for 3D mesh approximate
//! convex decomposition", through parry) where the hull would fill a hollow or a gap: a U
//! whose legs straddle a post would otherwise rest on the post.

use super::check::signed_volume;
use crate::scene::ContactPieces;
use parry3d_f64::math::Vector;
use parry3d_f64::transformation::vhacd::{VHACDParameters, VHACD};

/// Under `auto`, a hull holding this much more volume than the mesh is replaced by a
/// decomposition: 2% is a lattice-scale bulge on a body ten particles across, below what the
/// particles resolve, while any real hollow or notch exceeds it.
pub const HULL_EXCESS_LIMIT: f64 = 0.02;

/// Voxels along the mesh's longest side for V-HACD: parry's default. Each part's hull is
/// built from the mesh's own triangles clipped to the part, so the pieces keep the surface's
/// vertices; the voxels only decide where the cuts go.
const RESOLUTION: u32 = 64;

/// The convex pieces a body touches with, and what they were chosen from.
#[derive(Clone, Debug)]
pub struct ConvexPieces {
    /// Each piece as its points (their hull is the piece).
    pub hulls: Vec<Vec<Vector>>,
    /// The mesh's convex hull's volume over the mesh's, less one.
    pub hull_excess: f64,
    /// The pieces' volumes summed, over the mesh's (1 for the hull of a convex mesh).
    pub volume_ratio: f64,
}

impl ConvexPieces {
    pub fn decomposed(&self) -> bool {
        self.hulls.len() > 1
    }

    /// How `spindrift check` describes them.
    pub fn describe(&self) -> String {
        if self.decomposed() {
            format!(
                "{} convex pieces (V-HACD; the hull would hold {:.1}% more than the mesh, the pieces {:+.1}%)",
                self.hulls.len(),
                100.0 * self.hull_excess,
                100.0 * (self.volume_ratio - 1.0)
            )
        } else {
            format!(
                "its convex hull ({:.1}% more volume than the mesh)",
                100.0 * self.hull_excess
            )
        }
    }
}

/// The pieces of a closed, outward-wound mesh (or of a sheet, which only has a hull).
pub fn pieces(
    vertices: &[Vector],
    faces: &[[u32; 3]],
    closed: bool,
    mode: ContactPieces,
) -> ConvexPieces {
    let volume = if closed {
        signed_volume(vertices, faces)
    } else {
        0.0
    };
    let whole_hull = hull_volume(vertices);
    let hull_excess = if volume > 0.0 {
        whole_hull / volume - 1.0
    } else {
        0.0
    };
    let decompose = closed
        && match mode {
            ContactPieces::Hull => false,
            ContactPieces::Decompose => true,
            ContactPieces::Auto => hull_excess > HULL_EXCESS_LIMIT,
        };
    let hull = || ConvexPieces {
        hulls: vec![vertices.to_vec()],
        hull_excess,
        volume_ratio: 1.0 + hull_excess,
    };
    if !decompose {
        return hull();
    }
    let params = VHACDParameters {
        resolution: RESOLUTION,
        ..VHACDParameters::default()
    };
    let parts = VHACD::decompose(&params, vertices, faces, true);
    let hulls: Vec<Vec<Vector>> = parts
        .compute_exact_convex_hulls(vertices, faces)
        .into_iter()
        .map(|(points, _)| points)
        .filter(|p| p.len() >= 4 && hull_volume(p) > 0.0)
        .collect();
    if hulls.is_empty() {
        return hull();
    }
    let total: f64 = hulls.iter().map(|p| hull_volume(p)).sum();
    ConvexPieces {
        hulls,
        hull_excess,
        volume_ratio: total / volume,
    }
}

/// The volume of the points' convex hull (0 when they are flat).
fn hull_volume(points: &[Vector]) -> f64 {
    if points.len() < 4 {
        return 0.0;
    }
    match parry3d_f64::transformation::try_convex_hull(points) {
        Ok((v, f)) => signed_volume(&v, &f).abs(),
        Err(_) => 0.0,
    }
}
