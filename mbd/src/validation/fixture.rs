//! The bodies the validation tests share.

use crate::composite::{composite, paper_cylinder_parts};
use crate::math::DVec3;
use crate::{
    BodyGraph, BodyId, BodySpec, ElementId, GraphConfig, Hinge, Inertia, MassProps, SpringModel,
};

/// Hinge point and axis of the paper's cylinder (PHYSICS.md: axis at z = +0.345 m, waves along
/// x, so the cylinder swings about y).
pub const HINGE_POINT: DVec3 = DVec3::new(0.0, 0.0, 0.345);
pub const HINGE_AXIS: DVec3 = DVec3::Y;

/// A rigid body with the paper's Eq. 16 parts: mass 28.606 kg (dry plus displaced water), centre
/// of mass `lever_arm` below the hinge point (negative: above), inertia about the hinge axis
/// exactly `inertia_about_axis`. The axial moment is that of a solid cylinder of D = 0.165 m.
pub fn paper_body(lever_arm: f64, inertia_about_axis: f64) -> (MassProps, f64) {
    let c = composite(&paper_cylinder_parts());
    let m = c.mass;
    let transverse = inertia_about_axis - m * lever_arm * lever_arm;
    let axial = 0.5 * m * 0.0825 * 0.0825;
    let com = HINGE_POINT - DVec3::Z * lever_arm;
    let props = MassProps::new(
        m,
        com,
        Inertia::diagonal(DVec3::new(transverse, transverse, axial)),
    );
    (props, m)
}

pub struct HingeCase {
    pub gravity: f64,
    pub lever_arm: f64,
    pub inertia: f64,
    pub stiffness: f64,
    pub damping: f64,
    pub model: SpringModel,
    pub substeps: usize,
    pub initial_angle: f64,
}

impl HingeCase {
    /// The paper's hinged cylinder in air without gravity: the centre of mass is off the axis
    /// (0.6445 m below), so a spring that scaled by an inertia would show here.
    pub fn paper(stiffness: f64) -> Self {
        let c = composite(&paper_cylinder_parts());
        HingeCase {
            gravity: 0.0,
            lever_arm: c.lever_arm,
            inertia: c.inertia_about_axis,
            stiffness,
            damping: 0.0,
            model: SpringModel::Motor,
            substeps: 4,
            initial_angle: 1e-3,
        }
    }

    pub fn build(&self) -> (BodyGraph, BodyId, ElementId) {
        let config = GraphConfig {
            gravity: DVec3::new(0.0, 0.0, -self.gravity),
            substeps: self.substeps,
            ..GraphConfig::default()
        };
        let mut b = BodyGraph::builder(config);
        let (props, _) = paper_body(self.lever_arm, self.inertia);
        let body = b.add_body(BodySpec::new("cylinder", props)).unwrap();
        let hinge = b
            .add(
                Hinge::new("hinge", body, HINGE_POINT, HINGE_AXIS)
                    .spring(self.stiffness, self.damping)
                    .model(self.model)
                    .initial(self.initial_angle, 0.0),
            )
            .unwrap();
        (b.build(), body, hinge)
    }
}

/// Steps a graph for `steps` steps of `dt` with no external load and records the hinge angle.
pub fn record_angle(
    g: &mut BodyGraph,
    hinge: ElementId,
    dt: f64,
    steps: usize,
) -> (Vec<f64>, Vec<f64>) {
    let mut t = Vec::with_capacity(steps + 1);
    let mut a = Vec::with_capacity(steps + 1);
    t.push(g.time());
    a.push(g.joint_state(hinge).unwrap().angle);
    for _ in 0..steps {
        g.step(dt).unwrap();
        t.push(g.time());
        a.push(g.joint_state(hinge).unwrap().angle);
    }
    (t, a)
}
