//! Scene bodies → an `mbd` body graph and the `coupling` that joins it to the fluid.

use crate::build::Built;
use crate::joints::JointSite;
use crate::scene::{Body, BodyMass, Wall};
use crate::validate::SceneError;
use coupling::{Attachment, Coupler, CouplingConfig};
use mbd::math::DVec3;
use mbd::{BodyGraph, BodySpec, GraphConfig, Inertia, MassProps, Mooring};
use std::f64::consts::PI;

pub(crate) fn v3(a: [f64; 3]) -> DVec3 {
    DVec3::new(a[0], a[1], a[2])
}

/// Mass, centre and inertia of a uniform solid filling the shape (per metre of width in 2-D,
/// where only the moment about y matters and the others are set equal to it).
pub fn solid_mass(shape: &Wall, density: f64, dim: u32) -> MassProps {
    let (m, com, i) = match *shape {
        Wall::Box { min, max, .. } => {
            let w = [max[0] - min[0], max[1] - min[1], max[2] - min[2]];
            let c = [
                0.5 * (min[0] + max[0]),
                0.5 * (min[1] + max[1]),
                0.5 * (min[2] + max[2]),
            ];
            if dim == 2 {
                let m = density * w[0] * w[2];
                let iy = m * (w[0] * w[0] + w[2] * w[2]) / 12.0;
                (m, [c[0], 0.0, c[2]], [iy; 3])
            } else {
                let m = density * w[0] * w[1] * w[2];
                let sq = |a: f64, b: f64| m * (a * a + b * b) / 12.0;
                (m, c, [sq(w[1], w[2]), sq(w[0], w[2]), sq(w[0], w[1])])
            }
        }
        Wall::Cylinder {
            center,
            radius: r,
            z_min,
            z_max,
            ..
        } => {
            if dim == 2 {
                let m = density * PI * r * r;
                (m, [center[0], 0.0, center[2]], [0.5 * m * r * r; 3])
            } else {
                let l = z_max - z_min;
                let m = density * PI * r * r * l;
                let ix = m * (3.0 * r * r + l * l) / 12.0;
                (
                    m,
                    [center[0], center[1], 0.5 * (z_min + z_max)],
                    [ix, ix, 0.5 * m * r * r],
                )
            }
        }
        Wall::Mesh(ref m) => {
            let placed = crate::mesh::Placed::of(m, dim).expect("validation read the mesh");
            return crate::mesh::mass_props(&placed, density, dim);
        }
        Wall::Tank { .. } => unreachable!("validation refuses a tank as a body shape"),
    };
    MassProps::new(m, v3(com), Inertia::diagonal(v3(i)))
}

pub fn mass_props(b: &Body, dim: u32) -> MassProps {
    match &b.mass {
        BodyMass::Density(d) => solid_mass(&b.shape, *d, dim),
        BodyMass::Explicit { mass, com, inertia } => {
            MassProps::new(*mass, v3(*com), Inertia::diagonal(v3(*inertia)))
        }
    }
}

/// The body graph of the scene, or None for a scene without bodies.
pub fn coupler(built: &Built) -> Result<Option<Coupler>, SceneError> {
    let scene = &built.scene;
    if scene.bodies.is_empty() {
        return Ok(None);
    }
    let err = |i: usize, e: mbd::MbdError| SceneError::Range {
        field: format!("bodies[{i}]"),
        value: scene.bodies[i].name.clone(),
        allowed: format!("a body the multibody solver accepts: {e}"),
    };
    let config = GraphConfig {
        gravity: v3(built.model.gravity),
        substeps: scene.coupling.substeps as usize,
        planar: scene.dim == 2,
    };
    let mut g = BodyGraph::builder(config);
    let mut attachments = vec![];
    let mut ids = vec![];
    for (i, b) in scene.bodies.iter().enumerate() {
        let mass = mass_props(b, scene.dim);
        let id = g
            .add_body(BodySpec::new(b.name.clone(), mass))
            .map_err(|e| err(i, e))?;
        ids.push(id);
        let site = JointSite {
            name: format!("{}.joint", b.name),
            body: id,
            mass: &mass,
            field: format!("bodies[{i}].joint"),
        };
        let element = b.joint.element(&site, &built.joints)?;
        g.add_boxed(element).map_err(|e| err(i, e))?;
        for (j, m) in b.moorings.iter().enumerate() {
            let line = Mooring::new(
                format!("{}.mooring{j}", b.name),
                id,
                v3(m.fairlead),
                v3(m.anchor),
                m.stiffness,
            )
            .damping(m.damping)
            .rest_length(m.rest_length);
            g.add(line).map_err(|e| err(i, e))?;
        }
        attachments.push(Attachment {
            body: id,
            particles: built.bodies[i].clone(),
            bands: b.load_bands.clone(),
        });
    }
    crate::contact::add(scene, &mut g, &ids).map_err(|e| SceneError::Range {
        field: "bodies".into(),
        value: e.to_string(),
        allowed: "contact shapes the multibody solver accepts".into(),
    })?;
    let c = &scene.coupling;
    let config = CouplingConfig {
        period_fraction: c.period_fraction,
        energy_every: c.energy_every,
        energy_tolerance: c.energy_tolerance,
        energy_watch: c.energy_watch,
    };
    Coupler::new(g.build(), attachments, &built.model, config)
        .map(Some)
        .map_err(|e| SceneError::Range {
            field: "bodies".into(),
            value: e.to_string(),
            allowed: "bodies the coupling accepts".into(),
        })
}
