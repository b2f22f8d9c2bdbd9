//! Shapes from triangle meshes load and swing as the built-in shapes do: what makes a mesh
//! body trustworthy is that a shape with a known answer, given as a mesh, gives that answer.
//!
//! References:
//! - Archimedes, F_z = ρ0 g A per metre: a fixed disc of radius 0.1 m (a 64-sided prism from a
//!   mesh file) under water in the Archimedes tank (archimedes-2d); A is the polygon's area.
//!   Sideways load below 1%.
//! - The built-in shapes, run beside it: the same disc from the built-in cylinder's rings
//!   (a different particle layout: the mesh's particles sit on the Cartesian lattice), and,
//!   in the full tier, the paper's hinged cylinder in still water (hinged-cylinder-still-3d)
//!   with its cylinder from a 96-sided mesh against the built-in rings, in-water frequency.
//!
//! Bounds. Full tier, D/dp 20 (dp 0.01 m): Fz within 2% of ρ0 g A (measured +0.73%) and within
//! 0.5% of the built-in disc's (measured +0.08%; the bound); hinged cylinder at D/dp 4
//! (dp D/4) within 1% of the built-in's frequency (measured 7.133 against 7.121 Hz, +0.17%).
//! Fast tier, D/dp 10 (dp 0.02 m, CFL 0.4): 3% and 1.5%, set after measurement (+1.99% and
//! +0.90%): a curved face cuts the lattice, and at 5 particles per radius the layouts differ
//! by a part of a particle row. Measured convergence of Fz against ρ0 g A, mesh / built-in:
//! D/dp 6 +13.3% / +6.0%, 10 +2.0% / +0.9%, 12 −0.8% / −0.4%, 20 +0.7% / +0.5%. The hinged
//! cylinder at D/dp 3.3 (dp 0.05 m) differs by −12.6% (6.53 against 7.48 Hz): below D/dp 4 a
//! lattice cylinder is not the ring cylinder, so the fast tier leaves it out.

use super::{completed, pct, Case};
use crate::bodies::{mean, period, records, up_crossings};
use crate::{builtin, run_scene, scratch_dir, Bound, CaseReport, Check, Tier};
use scenarios::mesh::make::{cylinder, write_stl};
use scenarios::scene::{MeshShape, Scene, Wall};
use std::f64::consts::PI;

pub const CASE: Case = Case {
    name: "mesh-shapes",
    title: "Mesh bodies: Archimedes and the built-in shapes' answers",
    reference: "Archimedes, ρ0 g A; the built-in cylinder's load and hinged frequency",
    page: "meshes.md",
    fast: "2-D disc prism (64 sides, D/dp 10), dp 0.02 m, CFL 0.4, 1 s: Fz within 3% of ρ0 g A, sideways < 1%, within 1.5% of the built-in disc",
    full: "the disc at D/dp 20 (dp 0.01 m): 2%, 1%, 0.5%; the hinged cylinder from a 96-sided mesh at dp D/4, 0.36 s: frequency within 1% of the built-in cylinder's",
    run,
};

const SIDES_2D: u32 = 64;
const SIDES_3D: u32 = 96;

fn run(tier: Tier) -> CaseReport {
    let mut c = Check::new(
        CASE.name,
        tier,
        tier.pick(
            "archimedes-2d with a disc (r 0.1 m) at dp 0.02 m, 1 s",
            "archimedes-2d with a disc (r 0.1 m) at dp 0.01 m, 1 s; hinged-cylinder-still-3d at dp 0.0417 m, 0.36 s",
        ),
    );
    let files = scratch_dir("mesh-shapes-files");
    std::fs::create_dir_all(&files).expect("scratch folder");
    disc(tier, &mut c, &files);
    if tier == Tier::Full {
        hinged(&mut c, &files);
    }
    c.finish()
}

/// The mesh shape of a file, placed as it is.
fn mesh(path: &std::path::Path, layers: Option<u32>) -> Wall {
    Wall::Mesh(MeshShape {
        path: path.to_string_lossy().into_owned(),
        scale: 1.0,
        rotate: [0.0; 3],
        translate: [0.0; 3],
        solid: true,
        layers,
    })
}

fn disc(tier: Tier, c: &mut Check, files: &std::path::Path) {
    let (r, centre) = (0.1, [0.3, 0.2]);
    let dp = tier.pick(0.02, 0.01);
    // A disc in the x–z plane: a cylinder along z, turned onto y, spanning y = ±0.5.
    let prism = cylinder([0.0, 0.0], r, -0.5, 0.5, SIDES_2D);
    let path = files.join("disc.stl");
    write_stl(&prism, &path, false).expect("mesh file");
    let Wall::Mesh(mut m) = mesh(&path, None) else {
        unreachable!()
    };
    m.rotate = [90.0, 0.0, 0.0];
    m.translate = [centre[0], 0.0, centre[1]];
    let with = |shape: Wall| -> Scene {
        let mut s = builtin("archimedes-2d");
        super::fast_cfl(tier, &mut s);
        s.bodies[0].shape = shape;
        s
    };
    let built_in = Wall::Cylinder {
        center: [centre[0], 0.0, centre[1]],
        radius: r,
        z_min: 0.0,
        z_max: 0.0,
        layers: None,
        closed_bottom: false,
    };
    let until = 1.0;
    let runs = [
        run_scene(&with(Wall::Mesh(m)), Some(dp), Some(until), "mesh-disc"),
        run_scene(&with(built_in), Some(dp), Some(until), "mesh-disc-built-in"),
    ];
    if !runs.iter().all(|r| completed(c, r)) {
        return;
    }
    let fz: Vec<f64> = runs
        .iter()
        .map(|r| mean(records(r, "block"), 0.3, until, |b| b.fluid.force.z))
        .collect();
    let fx = mean(records(&runs[0], "block"), 0.3, until, |b| {
        b.fluid.force.x.abs()
    });
    let n = SIDES_2D as f64;
    let area = 0.5 * n * r * r * (2.0 * PI / n).sin();
    let want = 1000.0 * 9.81 * area;
    c.figure(
        "disc mesh: Fz against ρ0 g A",
        pct(fz[0], want),
        "%",
        Bound::Abs(tier.pick(3.0, 2.0)),
    );
    c.figure(
        "disc mesh: mean |Fx| / ρ0 g A",
        100.0 * fx / want,
        "%",
        Bound::AtMost(1.0),
    );
    c.figure(
        "disc mesh: Fz against the built-in disc's",
        pct(fz[0], fz[1]),
        "%",
        Bound::Abs(tier.pick(1.5, 0.5)),
    );
    c.note(
        "built-in disc: Fz against ρ0 g π r²",
        pct(fz[1], 1000.0 * 9.81 * PI * r * r),
        "%",
    );
}

fn hinged(c: &mut Check, files: &std::path::Path) {
    let s = builtin("hinged-cylinder-still-3d");
    let Wall::Cylinder {
        center,
        radius,
        z_min,
        z_max,
        ..
    } = s.bodies[0].shape
    else {
        unreachable!("the scene's body is a cylinder")
    };
    let path = files.join("cylinder.stl");
    let t = cylinder([center[0], center[1]], radius, z_min, z_max, SIDES_3D);
    write_stl(&t, &path, false).expect("mesh file");
    let mut m = s.clone();
    m.bodies[0].shape = mesh(&path, Some(3));
    let (dp, until) = (1.0 / 24.0, 0.36);
    let mut f = vec![];
    for (scene, tag) in [(&m, "mesh-hinged"), (&s, "mesh-hinged-built-in")] {
        let r = run_scene(scene, Some(dp), Some(until), tag);
        if !completed(c, &r) {
            return;
        }
        let a: Vec<(f64, f64)> = records(&r, "cylinder")
            .iter()
            .map(|r| (r.time, r.angle))
            .collect();
        let Some(t) = period(&up_crossings(&a, 0.0, 0.0)) else {
            c.error(format!("{tag}: the cylinder does not swing"));
            return;
        };
        f.push(1.0 / t);
    }
    c.figure(
        format!(
            "hinged cylinder from a mesh: {:.3} Hz against the built-in's {:.3} Hz",
            f[0], f[1]
        ),
        pct(f[0], f[1]),
        "%",
        Bound::Abs(1.0),
    );
}
