//! Mass properties of a uniform solid filling a closed mesh: volume, centre and the full
//! inertia tensor by parry's sum over the tetrahedra the triangles make with a point. In 2-D
//! the mesh is a prism across y and the properties are per metre of its width.

use super::Placed;
use mbd::math::{DMat3, DVec3};
use mbd::{Inertia, MassProps};
use parry3d_f64::mass_properties::MassProperties;

pub fn mass_props(m: &Placed, density: f64, dim: u32) -> MassProps {
    let p = MassProperties::from_trimesh(density, &m.vertices, &m.faces);
    let tensor = p.reconstruct_inertia_matrix();
    if dim == 2 {
        let width = m.max[1] - m.min[1];
        let iy = tensor.y_axis.y / width;
        let com = DVec3::new(p.local_com.x, 0.0, p.local_com.z);
        return MassProps::new(p.mass() / width, com, Inertia::diagonal(DVec3::splat(iy)));
    }
    let t = DMat3::from_cols(tensor.x_axis, tensor.y_axis, tensor.z_axis);
    MassProps::new(p.mass(), p.local_com, Inertia::Tensor(t))
}
