//! The vector types of the public API.
//!
//! These are rapier's own (glam, through glamx), re-exported so that a caller builds poses and
//! vectors of exactly the type the solver holds, without naming a glam version of its own.

pub use rapier3d_f64::glamx::{DMat3, DPose3 as Pose, DQuat, DVec3};

/// The rigid displacement that rotates by `angle` (rad) about the line through `point` along the
/// unit vector `axis`.
pub fn rotation_about(point: DVec3, axis: DVec3, angle: f64) -> Pose {
    let rotation = DQuat::from_axis_angle(axis, angle);
    Pose::from_parts(point - rotation * point, rotation)
}

/// The rotation vector (axis × angle, angle in (−π, π]) of a unit quaternion.
pub(crate) fn rotation_vector(q: DQuat) -> DVec3 {
    // The shorter way round: q and −q are the same rotation.
    let q = if q.w < 0.0 { -q } else { q };
    let s = q.xyz().length();
    if s < 1e-300 {
        return DVec3::ZERO;
    }
    let angle = 2.0 * s.atan2(q.w);
    q.xyz() * (angle / s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotation_about_keeps_the_axis_point_fixed() {
        let p = DVec3::new(0.3, -1.0, 2.0);
        let d = rotation_about(p, DVec3::Y, 0.7);
        assert!((d * p - p).length() < 1e-15);
        let x = p + DVec3::Z;
        let expected = p + DQuat::from_rotation_y(0.7) * DVec3::Z;
        assert!((d * x - expected).length() < 1e-15);
    }

    #[test]
    fn rotation_vector_inverts_from_scaled_axis() {
        for v in [
            DVec3::new(0.1, -0.2, 0.3),
            DVec3::new(0.0, 3.0, 0.0),
            DVec3::new(1e-9, 0.0, 0.0),
            DVec3::ZERO,
        ] {
            let back = rotation_vector(DQuat::from_scaled_axis(v));
            assert!((back - v).length() < 1e-12, "{v:?} -> {back:?}");
        }
    }
}
