//! Contact: bodies that touch each other or a fixed obstacle (a wall) push apart instead of
//! passing through, with Coulomb friction and a coefficient of restitution, through rapier's
//! colliders and contact solver.
//!
//! A collider adds no mass (density 0): a body's mass properties stay the ones it was given.
//! Obstacles hang on the graph's fixed ground body. Friction and restitution of a touching pair
//! are the larger of the two colliders' values, so an obstacle given zeros takes the body's.

use crate::body::BodyId;
use crate::builder::GraphBuilder;
use crate::error::MbdError;
use crate::math::{DQuat, DVec3, Pose};
use rapier3d_f64::prelude::*;

/// A contact shape, centred on its pose's origin.
#[derive(Debug, Clone, PartialEq)]
pub enum ContactShape {
    /// A box of these half extents along the pose's axes (m).
    Cuboid {
        half: DVec3,
    },
    /// A cylinder along the pose's z axis.
    Cylinder {
        radius: f64,
        half_height: f64,
    },
    Ball {
        radius: f64,
    },
    /// A triangle surface (counter-clockwise seen from outside), for a fixed obstacle: rapier
    /// finds contacts of convex shapes against each triangle.
    TriMesh {
        vertices: Vec<DVec3>,
        faces: Vec<[u32; 3]>,
    },
    /// The convex hull of these points, for a body of any shape: a concave body touches
    /// through its hull.
    ConvexHull {
        points: Vec<DVec3>,
    },
}

/// How a surface slides and bounces.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactMaterial {
    /// Coulomb friction coefficient (≥ 0).
    pub friction: f64,
    /// Ratio of separation to approach speed in a normal impact, in [0, 1].
    pub restitution: f64,
}

impl ContactMaterial {
    /// What an obstacle is given so that the body touching it decides (the larger value wins).
    pub const YIELDING: ContactMaterial = ContactMaterial {
        friction: 0.0,
        restitution: 0.0,
    };

    fn validate(&self) -> Result<(), String> {
        if !(self.friction.is_finite() && self.friction >= 0.0) {
            return Err(format!("friction {} must be finite and ≥ 0", self.friction));
        }
        if !(0.0..=1.0).contains(&self.restitution) {
            return Err(format!(
                "restitution {} must be in [0, 1]",
                self.restitution
            ));
        }
        Ok(())
    }
}

/// A shape placed in a frame: the body frame for a body's collider, the world for an obstacle.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactSpec {
    pub shape: ContactShape,
    pub pose: Pose,
    pub material: ContactMaterial,
}

impl ContactSpec {
    fn collider(&self) -> Result<Collider, String> {
        self.material.validate()?;
        let positive = |what: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(format!("{what} {v} must be finite and > 0"))
            }
        };
        let (builder, turn) = match &self.shape {
            ContactShape::Cuboid { half } => {
                for v in half.to_array() {
                    positive("half extent", v)?;
                }
                (
                    ColliderBuilder::cuboid(half.x, half.y, half.z),
                    DQuat::IDENTITY,
                )
            }
            ContactShape::Cylinder {
                radius,
                half_height,
            } => {
                positive("radius", *radius)?;
                positive("half height", *half_height)?;
                // rapier's cylinder runs along its y axis; ours along z.
                let turn = DQuat::from_rotation_x(std::f64::consts::FRAC_PI_2);
                (ColliderBuilder::cylinder(*half_height, *radius), turn)
            }
            ContactShape::Ball { radius } => {
                positive("radius", *radius)?;
                (ColliderBuilder::ball(*radius), DQuat::IDENTITY)
            }
            ContactShape::TriMesh { vertices, faces } => {
                let b = ColliderBuilder::trimesh(vertices.clone(), faces.clone())
                    .map_err(|e| format!("triangle mesh refused: {e:?}"))?;
                (b, DQuat::IDENTITY)
            }
            ContactShape::ConvexHull { points } => {
                let b = ColliderBuilder::convex_hull(points)
                    .ok_or("the points have no convex hull (fewer than four, or flat)")?;
                (b, DQuat::IDENTITY)
            }
        };
        if !self.pose.is_finite() {
            return Err("pose is not finite".into());
        }
        let pose = Pose::from_parts(self.pose.translation, self.pose.rotation * turn);
        Ok(builder
            .position(pose)
            .density(0.0)
            .friction(self.material.friction)
            .friction_combine_rule(CoefficientCombineRule::Max)
            .restitution(self.material.restitution)
            .restitution_combine_rule(CoefficientCombineRule::Max)
            .build())
    }
}

impl GraphBuilder {
    /// Gives `body` a contact shape, in its body frame.
    pub fn add_collider(&mut self, body: BodyId, spec: ContactSpec) -> Result<(), MbdError> {
        let entry = self
            .core
            .bodies
            .get(body.0)
            .ok_or(MbdError::UnknownBody(body.0))?;
        let (name, handle) = (entry.name.clone(), entry.handle);
        let c = spec
            .collider()
            .map_err(|what| MbdError::InvalidBody { name, what })?;
        let w = &mut self.core.world;
        w.colliders.insert_with_parent(c, handle, &mut w.bodies);
        Ok(())
    }

    /// A fixed obstacle that bodies with colliders touch: `spec.pose` is in the world.
    pub fn add_obstacle(&mut self, spec: ContactSpec) -> Result<(), MbdError> {
        let c = spec.collider().map_err(|what| MbdError::InvalidBody {
            name: "obstacle".into(),
            what,
        })?;
        let ground = self.core.ground();
        let w = &mut self.core.world;
        w.colliders.insert_with_parent(c, ground, &mut w.bodies);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{BodyGraph, Free, GraphConfig, Inertia, MassProps, Wrench};

    const STEEL: ContactMaterial = ContactMaterial {
        friction: 0.0,
        restitution: 0.0,
    };

    fn cube(m: f64, h: f64, at: DVec3) -> MassProps {
        let i = m * (2.0 * h) * (2.0 * h) / 6.0;
        MassProps::new(m, at, Inertia::diagonal(DVec3::splat(i)))
    }

    fn floor() -> ContactSpec {
        ContactSpec {
            shape: ContactShape::Cuboid {
                half: DVec3::new(5.0, 5.0, 0.5),
            },
            pose: Pose::from_translation(DVec3::new(0.0, 0.0, -0.5)),
            material: ContactMaterial::YIELDING,
        }
    }

    /// A 0.2 m cube of `m` kg with its centre at `at`, free, touching with `material`, under
    /// `gravity`.
    fn graph_with_cube(
        at: DVec3,
        velocity: DVec3,
        m: f64,
        material: ContactMaterial,
        obstacles: &[ContactSpec],
        gravity: DVec3,
    ) -> BodyGraph {
        let mut b = BodyGraph::builder(GraphConfig {
            gravity,
            ..GraphConfig::default()
        });
        let id = b
            .add_body(crate::BodySpec::new("cube", cube(m, 0.1, at)))
            .unwrap();
        b.add(Free::new("cube.free", id).with_velocity(velocity, DVec3::ZERO))
            .unwrap();
        b.add_collider(
            id,
            ContactSpec {
                shape: ContactShape::Cuboid {
                    half: DVec3::splat(0.1),
                },
                pose: Pose::from_translation(at),
                material,
            },
        )
        .unwrap();
        for o in obstacles {
            b.add_obstacle(o.clone()).unwrap();
        }
        b.build()
    }

    const G: DVec3 = DVec3::new(0.0, 0.0, -9.81);

    fn id(g: &BodyGraph) -> BodyId {
        g.body_id("cube").unwrap()
    }

    #[test]
    fn colliders_add_no_mass() {
        let g = graph_with_cube(DVec3::new(0.0, 0.0, 1.0), DVec3::ZERO, 3.0, STEEL, &[], G);
        assert_eq!(g.mass(id(&g)).mass, 3.0);
        let mut g = g;
        g.step(1e-3).unwrap();
        // Free fall: the collider changed neither the mass nor the motion (v = g t).
        let v = g.body_state(id(&g)).linvel.z;
        assert!((v + 9.81e-3).abs() < 1e-9, "v = {v}");
    }

    /// Dropped from 5 cm, a cube comes to rest on the floor: its centre at its half height.
    #[test]
    fn a_cube_rests_on_the_floor() {
        let mut g = graph_with_cube(
            DVec3::new(0.0, 0.0, 0.15),
            DVec3::ZERO,
            10.0,
            STEEL,
            &[floor()],
            G,
        );
        for _ in 0..2000 {
            g.step(1e-3).unwrap();
        }
        let s = g.body_state(id(&g));
        println!(
            "resting cube: centre at z = {:.6} m (0.1 on the floor)",
            s.com.z
        );
        assert!((s.com.z - 0.1).abs() < 2e-3, "centre at z = {}", s.com.z);
        assert!(s.linvel.length() < 1e-3, "still moving: {:?}", s.linvel);
    }

    /// The same drop onto a floor given as two triangles (an obstacle from a mesh) and, the
    /// other way round, a cube given as the hull of its corners onto the box floor: each rests
    /// with its centre at its half height.
    #[test]
    fn mesh_floors_and_hull_bodies_hold_a_cube() {
        let c = |x: f64, y: f64| DVec3::new(x, y, 0.0);
        let sheet = ContactSpec {
            shape: ContactShape::TriMesh {
                vertices: vec![c(-5.0, -5.0), c(5.0, -5.0), c(5.0, 5.0), c(-5.0, 5.0)],
                faces: vec![[0, 1, 2], [0, 2, 3]],
            },
            pose: Pose::IDENTITY,
            material: ContactMaterial::YIELDING,
        };
        let mut g = graph_with_cube(
            DVec3::new(0.0, 0.0, 0.15),
            DVec3::ZERO,
            10.0,
            STEEL,
            &[sheet],
            G,
        );
        for _ in 0..2000 {
            g.step(1e-3).unwrap();
        }
        let z = g.body_state(id(&g)).com.z;
        assert!(
            (z - 0.1).abs() < 2e-3,
            "on the mesh floor: centre at z = {z}"
        );

        let mut b = BodyGraph::builder(GraphConfig {
            gravity: G,
            ..GraphConfig::default()
        });
        let at = DVec3::new(0.0, 0.0, 0.15);
        let body = b
            .add_body(crate::BodySpec::new("cube", cube(10.0, 0.1, at)))
            .unwrap();
        b.add(Free::new("cube.free", body)).unwrap();
        let corners = (0..8)
            .map(|i| {
                let s = |bit: usize| if i & bit == 0 { -0.1 } else { 0.1 };
                at + DVec3::new(s(1), s(2), s(4))
            })
            .collect();
        let hull = ContactSpec {
            shape: ContactShape::ConvexHull { points: corners },
            pose: Pose::IDENTITY,
            material: STEEL,
        };
        b.add_collider(body, hull).unwrap();
        b.add_obstacle(floor()).unwrap();
        let mut g = b.build();
        for _ in 0..2000 {
            g.step(1e-3).unwrap();
        }
        let z = g.body_state(body).com.z;
        assert!((z - 0.1).abs() < 2e-3, "a hull body: centre at z = {z}");
    }

    /// Pushed along x at 1 m/s² towards a wall 0.5 m away, the cube stops at the wall and stays.
    #[test]
    fn a_cube_pushed_to_a_wall_stops_there() {
        let wall = ContactSpec {
            shape: ContactShape::Cuboid {
                half: DVec3::new(0.5, 5.0, 5.0),
            },
            pose: Pose::from_translation(DVec3::new(1.1, 0.0, 0.0)),
            material: ContactMaterial::YIELDING,
        };
        let mut g = graph_with_cube(DVec3::ZERO, DVec3::ZERO, 2.0, STEEL, &[wall], DVec3::ZERO);
        let c = id(&g);
        for _ in 0..3000 {
            g.set_wrench(c, Wrench::new(DVec3::new(2.0, 0.0, 0.0), DVec3::ZERO));
            g.step(1e-3).unwrap();
        }
        let s = g.body_state(c);
        // The wall's face is at x = 0.6; the cube's half width 0.1.
        println!(
            "pushed cube: centre at x = {:.6} m (0.5 against the wall)",
            s.com.x
        );
        assert!((s.com.x - 0.5).abs() < 2e-3, "centre at x = {}", s.com.x);
        assert!(s.linvel.x.abs() < 1e-3, "still moving: {}", s.linvel.x);
    }

    /// Sliding at 1 m/s on a floor with μ = 0.3, the cube decelerates at μg (Coulomb) and
    /// stops after v²/(2μg) = 0.170 m.
    #[test]
    fn friction_stops_a_sliding_cube_where_coulomb_says() {
        let mu = 0.3;
        let mat = ContactMaterial {
            friction: mu,
            restitution: 0.0,
        };
        let v0 = DVec3::new(1.0, 0.0, 0.0);
        let mut g = graph_with_cube(DVec3::new(0.0, 0.0, 0.1), v0, 5.0, mat, &[floor()], G);
        let c = id(&g);
        let x0 = g.body_state(c).com.x;
        for _ in 0..1000 {
            g.step(1e-3).unwrap();
        }
        let s = g.body_state(c);
        let expected = 1.0 / (2.0 * mu * 9.81);
        let slid = s.com.x - x0;
        println!("sliding cube: {slid:.5} m, Coulomb {expected:.5} m");
        assert!(
            (slid / expected - 1.0).abs() < 0.01,
            "slid {slid} m, Coulomb {expected} m"
        );
        assert!(s.linvel.x.abs() < 1e-3);
    }

    /// Two balls meet head on at 1 m/s each with e = 0.5: momentum is kept, they separate at
    /// half the approach speed (Newton's law of restitution) and never overlap by more than a
    /// millimetre.
    #[test]
    fn two_bodies_collide_without_passing_through() {
        let e = 0.5;
        let mat = ContactMaterial {
            friction: 0.0,
            restitution: e,
        };
        let mut b = BodyGraph::builder(GraphConfig {
            gravity: DVec3::ZERO,
            ..GraphConfig::default()
        });
        let r = 0.1;
        let mut ids = vec![];
        for (name, x, m) in [("a", -0.3, 1.0), ("b", 0.3, 3.0)] {
            let at = DVec3::new(x, 0.0, 0.0);
            let i = 0.4 * m * r * r;
            let mass = MassProps::new(m, at, Inertia::diagonal(DVec3::splat(i)));
            let id = b.add_body(crate::BodySpec::new(name, mass)).unwrap();
            let v = DVec3::new(-x.signum(), 0.0, 0.0);
            b.add(Free::new(format!("{name}.free"), id).with_velocity(v, DVec3::ZERO))
                .unwrap();
            let shape = ContactShape::Ball { radius: r };
            let pose = Pose::from_translation(at);
            b.add_collider(
                id,
                ContactSpec {
                    shape,
                    pose,
                    material: mat,
                },
            )
            .unwrap();
            ids.push((id, m));
        }
        let mut g = b.build();
        let p0: f64 = ids.iter().map(|&(i, m)| m * g.body_state(i).linvel.x).sum();
        let mut closest = f64::MAX;
        for _ in 0..400 {
            g.step(1e-3).unwrap();
            let gap = g.body_state(ids[1].0).com.x - g.body_state(ids[0].0).com.x - 2.0 * r;
            closest = closest.min(gap);
        }
        let (va, vb) = (
            g.body_state(ids[0].0).linvel.x,
            g.body_state(ids[1].0).linvel.x,
        );
        let p1 = 1.0 * va + 3.0 * vb;
        println!(
            "collision: separation {:.4} of approach speed (e = {e}), momentum {p0} → {p1:.3e}, closest gap {closest:.2e} m",
            (vb - va) / 2.0
        );
        assert!((p1 - p0).abs() < 1e-6, "momentum {p0} → {p1}");
        assert!(
            ((vb - va) / 2.0 - e).abs() < 0.05,
            "separation {} m/s",
            vb - va
        );
        assert!(closest > -1e-3, "overlap {closest} m");
    }

    #[test]
    fn bad_materials_and_shapes_are_refused_naming_the_value() {
        let mut b = BodyGraph::builder(GraphConfig::default());
        let at = DVec3::ZERO;
        let id = b
            .add_body(crate::BodySpec::new("c", cube(1.0, 0.1, at)))
            .unwrap();
        let bad = ContactSpec {
            shape: ContactShape::Ball { radius: 0.1 },
            pose: Pose::IDENTITY,
            material: ContactMaterial {
                friction: 0.2,
                restitution: 1.5,
            },
        };
        let e = b.add_collider(id, bad.clone()).unwrap_err().to_string();
        assert!(e.contains("restitution 1.5"), "{e}");
        let flat = ContactSpec {
            shape: ContactShape::Ball { radius: 0.0 },
            material: STEEL,
            ..bad
        };
        let e = b.add_obstacle(flat).unwrap_err().to_string();
        assert!(e.contains("radius 0"), "{e}");
    }
}
