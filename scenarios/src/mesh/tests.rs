use super::make::{cuboid, cylinder, sphere, write_obj, write_stl};
use super::*;
use crate::geometry::{generate, WallParticle};
use crate::validate::parse;
use std::path::PathBuf;

/// A fresh folder for one test's files.
fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("spindrift-mesh-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn stl(d: &std::path::Path, name: &str, t: &Triangles) -> String {
    let p = d.join(name);
    write_stl(t, &p, false).unwrap();
    p.to_string_lossy().into_owned()
}

fn tank_scene(dim: u32, shape: &str, body: bool) -> String {
    let y = if dim == 2 { 0.0 } else { 0.6 };
    let shape = if body {
        format!(
            r#""bodies":[{{"name":"b","shape":{shape},"mass":{{"density":500}},"joint":"fixed"}}]"#
        )
    } else {
        format!(r#""walls":[{{"tank":{{"min":[0,0,0],"max":[1,{y},1],"layers":3}}}},{shape}]"#)
    };
    let walls = if body {
        format!(r#","walls":[{{"tank":{{"min":[0,0,0],"max":[1,{y},1],"layers":3}}}}]"#)
    } else {
        String::new()
    };
    format!(
        r#"{{"format":1,"name":"t","dim":{dim},"dp":0.02,"end_time":1,
        "fluid":[{{"box":{{"min":[0,0,0],"max":[1,{y},0.6]}}}}],{shape}{walls}}}"#
    )
}

/// Sorted by position, so that two generators' particles compare one by one.
/// (STL holds f32 coordinates: positions from a file agree to about 1e-8 m.)
fn sorted(mut v: Vec<WallParticle>) -> Vec<WallParticle> {
    v.sort_by_key(|p| p.pos.map(|c| (c * 1e6).round() as i64));
    v
}

/// A mirror vector matches when it is the same, or, where two faces are equally near (the
/// diagonals of a box), as long and across one of them.
fn same_mirror(a: [f32; 3], b: [f32; 3]) -> bool {
    let len = |g: [f32; 3]| (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt();
    let equal = (0..3).all(|k| (a[k] - b[k]).abs() < 1e-5);
    equal || ((len(a) - len(b)).abs() < 1e-5 && a.iter().filter(|c| c.abs() > 1e-6).count() == 1)
}

/// A box as a mesh gives the built-in box's particles, point for point, and the same mirrors,
/// in 3-D (solid and with layers) and in 2-D (a prism across y); the fluid around it too.
#[test]
fn a_box_mesh_is_the_built_in_box() {
    let d = dir("box");
    for (dim, y0, y1) in [(3, 0.2, 0.4), (2, -0.5, 0.5)] {
        let (lo, hi) = ([0.3, y0, 0.1], [0.5, y1, 0.4]);
        let path = stl(&d, &format!("box{dim}.stl"), &cuboid(lo, hi));
        for layers in ["", r#","layers":3"#] {
            let built_in =
                format!(r#"{{"box":{{"min":[0.3,{y0},0.1],"max":[0.5,{y1},0.4]{layers}}}}}"#);
            let mesh = format!(r#"{{"mesh":{{"path":{path:?}{layers}}}}}"#);
            for body in [false, true] {
                let a = generate(&parse(&tank_scene(dim, &built_in, body)).unwrap(), 0.02).unwrap();
                let b = generate(&parse(&tank_scene(dim, &mesh, body)).unwrap(), 0.02).unwrap();
                let (pa, pb) = if body {
                    (sorted(a.bodies[0].clone()), sorted(b.bodies[0].clone()))
                } else {
                    (sorted(a.walls.clone()), sorted(b.walls.clone()))
                };
                assert!(!pa.is_empty());
                assert_eq!(
                    pa.len(),
                    pb.len(),
                    "dim {dim} layers {layers:?} body {body}"
                );
                for (p, q) in pa.iter().zip(&pb) {
                    assert!(
                        (0..3).all(|k| (p.pos[k] - q.pos[k]).abs() < 1e-6),
                        "dim {dim} layers {layers:?} body {body}: {:?} vs {:?}",
                        p.pos,
                        q.pos
                    );
                    assert!(
                        same_mirror(p.ghost, q.ghost),
                        "{:?}: {:?} vs {:?}",
                        p.pos,
                        p.ghost,
                        q.ghost
                    );
                }
                assert_eq!(a.fluid, b.fluid, "the fluid around the box");
            }
        }
    }
}

/// Binary STL, ASCII STL and OBJ of one mesh give the same particles.
#[test]
fn stl_binary_ascii_and_obj_read_alike() {
    let d = dir("formats");
    // Coordinates an f32 holds exactly, so that every format stores the same numbers.
    let mut t = cylinder([0.5, 0.3], 0.1, 0.0, 0.5, 48);
    for v in t.vertices.iter_mut() {
        *v = v.map(|c| c as f32 as f64);
    }
    let files = [d.join("c.stl"), d.join("c_ascii.stl"), d.join("c.obj")];
    write_stl(&t, &files[0], false).unwrap();
    write_stl(&t, &files[1], true).unwrap();
    write_obj(&t, &files[2]).unwrap();
    let runs: Vec<_> = files
        .iter()
        .map(|f| {
            let shape = format!(
                r#"{{"mesh":{{"path":{:?},"layers":3}}}}"#,
                f.to_string_lossy()
            );
            generate(&parse(&tank_scene(3, &shape, false)).unwrap(), 0.02)
                .unwrap()
                .walls
        })
        .collect();
    assert!(runs[0].len() > 1000);
    for r in &runs[1..] {
        assert!(*r == runs[0], "the particles differ between formats");
    }
}

/// A mesh cylinder on the lattice against the built-in cylinder's rings: about as many
/// particles (within one ring's worth), all within `layers` of the surface, mirrors across it
/// within the facets' error, and no fluid inside.
#[test]
fn a_cylinder_mesh_matches_the_built_in_cylinder() {
    let d = dir("cyl");
    let (r, dp) = (0.0825, 0.02);
    let path = stl(&d, "c.stl", &cylinder([0.5, 0.3], r, 0.0, 0.8, 96));
    let mesh = format!(r#"{{"mesh":{{"path":{path:?},"layers":3}}}}"#);
    let built_in =
        r#"{"cylinder":{"center":[0.5,0.3,0],"radius":0.0825,"z_min":0,"z_max":0.8,"layers":3}}"#;
    let a = generate(&parse(&tank_scene(3, built_in, false)).unwrap(), dp).unwrap();
    let b = generate(&parse(&tank_scene(3, &mesh, false)).unwrap(), dp).unwrap();
    // The mesh is closed at both ends, the built-in cylinder open: compare the levels clear of
    // the ends' layers.
    let tank = a.wall_spans[0].len();
    let band = |w: &&WallParticle| w.pos[2] > 0.1 && w.pos[2] < 0.7;
    let (na, nb) = (
        a.walls[tank..].iter().filter(band).count(),
        b.walls[tank..].iter().filter(band).count(),
    );
    let levels = 30;
    let ring = (2.0 * std::f64::consts::PI * (r - 0.5 * dp) / dp).round() as usize * levels;
    assert!(
        na.abs_diff(nb) <= ring,
        "{na} ring particles, {nb} on the lattice"
    );
    let polygon = r * (std::f64::consts::PI / 96.0).cos();
    for w in b.walls[tank..].iter().filter(band) {
        let rho = (w.pos[0] - 0.5).hypot(w.pos[1] - 0.3);
        assert!(rho < r && r - rho <= 3.0 * dp + 1e-9, "r {rho}");
        let g = [w.pos[0] + w.ghost[0] as f64, w.pos[1] + w.ghost[1] as f64];
        let rg = (g[0] - 0.5).hypot(g[1] - 0.3);
        // Across the side: the ghost as far outside as the particle is inside (facets: the
        // chord's sag, r(1 − cos π/96)).
        if w.ghost[2] == 0.0 {
            assert!((rho + rg - 2.0 * polygon).abs() < 2.0 * (r - polygon) + 1e-6);
        }
    }
    let inside = |x: &[f64; 3]| (x[0] - 0.5).hypot(x[1] - 0.3) < polygon;
    assert!(b.fluid.iter().all(|x| !inside(x)));
    // The fluid it displaces is within a ring's worth of the built-in cylinder's.
    assert!(a.fluid.len().abs_diff(b.fluid.len()) <= ring);
}

/// A sphere's mass properties from its mesh: mass and moment within 0.5% of a solid sphere's
/// (4/3 π r³ ρ, 2/5 m r²), centre at its centre, no products of inertia.
#[test]
fn a_sphere_mesh_has_a_spheres_mass_properties() {
    let d = dir("sphere");
    let (r, rho, c) = (0.1, 800.0, [0.5, 0.3, 0.4]);
    let path = stl(&d, "s.stl", &sphere(c, r, 4));
    let shape = crate::scene::MeshShape {
        path,
        scale: 1.0,
        rotate: [0.0; 3],
        translate: [0.0; 3],
        solid: true,
        layers: None,
    };
    let p = Placed::of(&shape, 3).unwrap();
    check(&p, 3, false).unwrap();
    let m = mass_props(&p, rho, 3);
    let mass = rho * 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
    assert!(
        (m.mass / mass - 1.0).abs() < 0.005,
        "mass {} vs {mass}",
        m.mass
    );
    let t = m.inertia.tensor();
    let i = 0.4 * mass * r * r;
    for (k, axis) in [t.x_axis, t.y_axis, t.z_axis].iter().enumerate() {
        assert!(
            (axis[k] / i - 1.0).abs() < 0.005,
            "I{k}{k} {} vs {i}",
            axis[k]
        );
        for j in 0..3 {
            if j != k {
                assert!(axis[j].abs() < 1e-6 * i);
            }
        }
    }
    // The file holds f32 coordinates.
    assert!((0..3).all(|k| (m.com[k] - c[k]).abs() < 1e-6 * r));
}

/// Turning and moving the file: a box 0.2 × 0.1 × 0.3 turned 90° about z and moved gives the
/// particles of the box 0.1 × 0.2 × 0.3 where it lands; a file in millimetres with scale 0.001.
#[test]
fn scale_rotate_translate_place_the_mesh() {
    let d = dir("place");
    let path = stl(&d, "b.stl", &cuboid([0.0, 0.0, 0.0], [200.0, 100.0, 300.0]));
    let mesh = format!(
        r#"{{"mesh":{{"path":{path:?},"scale":0.001,"rotate":[0,0,90],"translate":[0.5,0.2,0.1]}}}}"#
    );
    let built_in = r#"{"box":{"min":[0.4,0.2,0.1],"max":[0.5,0.4,0.4]}}"#;
    let a = generate(&parse(&tank_scene(3, built_in, false)).unwrap(), 0.02).unwrap();
    let b = generate(&parse(&tank_scene(3, &mesh, false)).unwrap(), 0.02).unwrap();
    let (pa, pb) = (sorted(a.walls), sorted(b.walls));
    assert_eq!(pa.len(), pb.len());
    for (p, q) in pa.iter().zip(&pb) {
        assert!(
            (0..3).all(|k| (p.pos[k] - q.pos[k]).abs() < 1e-6),
            "{:?} {:?}",
            p.pos,
            q.pos
        );
    }
}

/// A sheet: an open, flat bed of two triangles gives `layers` rows below it that mirror up
/// through it, and no fluid below it.
#[test]
fn a_sheet_lays_its_layers_behind_the_wetted_side() {
    let d = dir("sheet");
    let t = Triangles {
        vertices: vec![
            [0.0, -0.5, 0.2],
            [1.0, -0.5, 0.2],
            [1.0, 0.5, 0.2],
            [0.0, 0.5, 0.2],
        ],
        faces: vec![[0, 1, 2], [0, 2, 3]],
    };
    let path = stl(&d, "bed.stl", &t);
    let shape = format!(r#"{{"mesh":{{"path":{path:?},"solid":false,"layers":3}}}}"#);
    let s = parse(&tank_scene(2, &shape, false)).unwrap();
    let g = generate(&s, 0.02).unwrap();
    let bed = &g.walls[g.wall_spans[1].clone()];
    assert!(!bed.is_empty());
    for w in bed {
        let depth = 0.2 - w.pos[2];
        assert!(depth > 0.0 && depth < 3.0 * 0.02, "z {}", w.pos[2]);
        assert!((w.ghost[2] as f64 - 2.0 * depth).abs() < 1e-6 && w.ghost[0] == 0.0);
    }
    assert!(g.fluid.iter().all(|x| x[2] > 0.2));
}

fn refusal(shape: &str) -> String {
    parse(&tank_scene(3, shape, false)).unwrap_err().to_string()
}

/// Bad meshes are refused naming the field, the file and the triangle.
#[test]
fn bad_meshes_are_refused_with_the_triangle() {
    let d = dir("bad");
    let mut open = cuboid([0.3, 0.2, 0.1], [0.5, 0.4, 0.4]);
    open.faces.pop();
    let e = refusal(&format!(
        r#"{{"mesh":{{"path":{:?}}}}}"#,
        stl(&d, "open.stl", &open)
    ));
    assert!(
        e.contains("walls[1].mesh.path") && e.contains("not closed"),
        "{e}"
    );

    let mut flipped = cuboid([0.3, 0.2, 0.1], [0.5, 0.4, 0.4]);
    flipped.faces[3].swap(1, 2);
    let e = refusal(&format!(
        r#"{{"mesh":{{"path":{:?}}}}}"#,
        stl(&d, "flip.stl", &flipped)
    ));
    assert!(e.contains("wound the other way"), "{e}");

    let mut inverted = cuboid([0.3, 0.2, 0.1], [0.5, 0.4, 0.4]);
    for f in inverted.faces.iter_mut() {
        f.swap(1, 2);
    }
    let e = refusal(&format!(
        r#"{{"mesh":{{"path":{:?}}}}}"#,
        stl(&d, "inv.stl", &inverted)
    ));
    assert!(e.contains("point inward"), "{e}");

    let mut degenerate = cuboid([0.3, 0.2, 0.1], [0.5, 0.4, 0.4]);
    degenerate.vertices.push([0.35, 0.2, 0.2]);
    degenerate.vertices.push([0.4, 0.2, 0.2]);
    degenerate.faces.push([8, 9, 8]);
    let p = d.join("deg.obj");
    write_obj(&degenerate, &p).unwrap();
    let e = refusal(&format!(
        r#"{{"mesh":{{"path":{:?}}}}}"#,
        p.to_string_lossy()
    ));
    assert!(e.contains("triangle 12") && e.contains("degenerate"), "{e}");

    let big = stl(
        &d,
        "mm.stl",
        &cuboid([300.0, 200.0, 100.0], [500.0, 400.0, 400.0]),
    );
    let e = refusal(&format!(r#"{{"mesh":{{"path":{big:?}}}}}"#));
    assert!(
        e.contains("units look far off") && e.contains("0.001"),
        "{e}"
    );

    let e = refusal(r#"{"mesh":{"path":"/no/such/file.stl"}}"#);
    assert!(e.contains("cannot read"), "{e}");
    let e = refusal(&format!(
        r#"{{"mesh":{{"path":{:?}}}}}"#,
        d.join("x.ply").to_string_lossy()
    ));
    assert!(e.contains("walls[1].mesh.path"), "{e}");
    let e = refusal(&format!(r#"{{"mesh":{{"path":{big:?},"solid":false}}}}"#));
    assert!(e.contains("walls[1].mesh.layers"), "{e}");
    let e = refusal(&format!(r#"{{"mesh":{{"path":{big:?},"scale":0}}}}"#));
    assert!(e.contains("walls[1].mesh.scale"), "{e}");

    // 2-D: the prism must cross y = 0.
    let off = stl(&d, "off.stl", &cuboid([0.3, 0.1, 0.1], [0.5, 0.4, 0.4]));
    let e = parse(&tank_scene(
        2,
        &format!(r#"{{"mesh":{{"path":{off:?}}}}}"#),
        false,
    ))
    .unwrap_err()
    .to_string();
    assert!(e.contains("prism across y = 0"), "{e}");
}

/// A scene file's relative mesh path is taken from the file's folder.
#[test]
fn a_relative_path_is_taken_from_the_scene_files_folder() {
    let d = dir("relative");
    stl(&d, "b.stl", &cuboid([0.3, 0.2, 0.1], [0.5, 0.4, 0.4]));
    let scene = d.join("scene.json");
    std::fs::write(&scene, tank_scene(3, r#"{"mesh":{"path":"b.stl"}}"#, false)).unwrap();
    let s = crate::validate::load(&scene).unwrap();
    let crate::scene::Wall::Mesh(m) = &s.walls[1] else {
        panic!()
    };
    assert_eq!(Path::new(&m.path), d.join("b.stl"));
}

/// A fluid region from a closed mesh: a sphere of water (r 0.1 m, dp 0.01 m) holds its volume
/// in particles within 2%, every particle inside it, and a box block given first keeps the
/// points they share (each point once).
#[test]
fn a_mesh_fluid_region_fills_its_inside_once() {
    let d = dir("fluid");
    let path = stl(&d, "ball.stl", &sphere([0.5, 0.3, 0.4], 0.1, 4));
    let scene = |blocks: &str| {
        format!(
            r#"{{"format":1,"name":"t","dim":3,"dp":0.01,"end_time":1,"fluid":[{blocks}],
            "walls":[{{"tank":{{"min":[0,0,0],"max":[1,0.6,1],"layers":4}}}}]}}"#
        )
    };
    let ball = format!(r#"{{"mesh":{{"path":{path:?}}}}}"#);
    let g = generate(&parse(&scene(&ball)).unwrap(), 0.01).unwrap();
    let volume = 4.0 / 3.0 * std::f64::consts::PI * 0.1f64.powi(3);
    let n = g.fluid.len() as f64;
    assert!((n * 1e-6 / volume - 1.0).abs() < 0.02, "{n} particles");
    let r =
        |x: &[f64; 3]| ((x[0] - 0.5).powi(2) + (x[1] - 0.3).powi(2) + (x[2] - 0.4).powi(2)).sqrt();
    assert!(g.fluid.iter().all(|x| r(x) < 0.1));
    // Hydrostatic depth from the region's top lattice row.
    let top = g.fluid.iter().map(|x| x[2]).fold(f64::MIN, f64::max) + 0.005;
    assert!(g.fluid_top.iter().all(|t| (t - top).abs() < 1e-12));

    let both = format!(r#"{{"box":{{"min":[0.3,0.1,0.2],"max":[0.5,0.5,0.6]}}}},{ball}"#);
    let g = generate(&parse(&scene(&both)).unwrap(), 0.01).unwrap();
    let mut keys: Vec<[i64; 3]> = g
        .fluid
        .iter()
        .map(|x| x.map(|v| (v * 1e4).round() as i64))
        .collect();
    keys.sort();
    keys.dedup();
    assert_eq!(keys.len(), g.fluid.len(), "two particles at one point");
    let e = parse(&scene(&format!(
        r#"{{"mesh":{{"path":{path:?},"layers":2}}}}"#
    )))
    .unwrap_err()
    .to_string();
    assert!(e.contains("fluid[0].mesh.layers"), "{e}");
}

/// A table-like U upside down (0.3 m wide, legs 0.15 m tall, 0.2 m apart) dropped over a post
/// 0.1 m tall: through its convex hull it lands on the post; through its V-HACD pieces, which
/// `auto` picks because the hull holds twice the table's volume, its legs reach the floor on
/// either side of the post. A box mesh keeps its hull under `auto`.
#[test]
fn a_concave_body_touches_through_its_convex_pieces() {
    use mbd::math::DVec3;
    use mbd::{BodyGraph, BodySpec, Free, GraphConfig};
    let d = dir("table");
    let mut cells = vec![];
    for i in 0..6 {
        for j in 0..6 {
            cells.push([i, j, 3]);
            if i == 0 || i == 5 {
                cells.extend((0..3).map(|k| [i, j, k]));
            }
        }
    }
    let table = stl(
        &d,
        "table.stl",
        &super::make::cells([-0.15, -0.15, 0.15], 0.05, &cells),
    );
    let cube = stl(
        &d,
        "cube.stl",
        &cuboid([-0.1, -0.1, 0.15], [0.1, 0.1, 0.35]),
    );
    let drop = |path: &str, pieces: &str| {
        let scene = parse(&format!(
            r#"{{"format":1,"name":"t","dim":3,"dp":0.02,"end_time":1,
            "fluid":[{{"box":{{"min":[-1,-1,0],"max":[-0.9,-0.9,0.1]}}}}],
            "walls":[{{"tank":{{"min":[-1,-1,0],"max":[1,1,1],"layers":3}}}},
                     {{"box":{{"min":[-0.05,-0.05,0],"max":[0.05,0.05,0.1]}}}}],
            "bodies":[{{"name":"b","shape":{{"mesh":{{"path":"{path}"}}}},"mass":{{"density":500}},
                        "joint":{{"free":{{}}}},"contact":{{"friction":0.5{pieces}}}}}]}}"#
        ))
        .unwrap();
        let m = match &scene.bodies[0].shape {
            crate::scene::Wall::Mesh(m) => m,
            _ => unreachable!(),
        };
        let mode = scene.bodies[0].contact.unwrap().pieces;
        let convex = crate::contact::mesh_body_pieces(m, &scene, mode).unwrap();
        let mut g = BodyGraph::builder(GraphConfig {
            gravity: DVec3::new(0.0, 0.0, -9.81),
            ..GraphConfig::default()
        });
        let mass = crate::bodies::mass_props(&scene.bodies[0], 3);
        let id = g.add_body(BodySpec::new("b", mass)).unwrap();
        g.add(Free::new("b.free", id)).unwrap();
        crate::contact::add(&scene, &mut g, &[id]).unwrap();
        let mut g = g.build();
        let z0 = g.body_state(id).com.z;
        for _ in 0..1500 {
            g.step(1e-3).unwrap();
        }
        let s = g.body_state(id);
        (z0 - s.com.z, s.linvel.length(), convex)
    };
    let (fall, v, hull) = drop(&table, r#","pieces":"hull""#);
    println!(
        "table through its hull: falls {fall:.4} m, {}",
        hull.describe()
    );
    assert!(
        (fall - 0.05).abs() < 3e-3,
        "through its hull it rests on the post: fell {fall}"
    );
    assert!(v < 1e-2, "still moving at {v} m/s");
    assert!(
        (hull.hull_excess - 1.0).abs() < 1e-6,
        "hull excess {}",
        hull.hull_excess
    );
    let (fall, v, pieces) = drop(&table, "");
    println!(
        "table through its pieces: falls {fall:.4} m, {}",
        pieces.describe()
    );
    assert!(pieces.decomposed(), "auto decomposes the table");
    assert!(
        (pieces.volume_ratio - 1.0).abs() < 0.1,
        "pieces hold {}",
        pieces.volume_ratio
    );
    assert!(
        (fall - 0.15).abs() < 3e-3,
        "its legs reach the floor: fell {fall}"
    );
    assert!(v < 1e-2, "still moving at {v} m/s");
    let (_, _, box_pieces) = drop(&cube, "");
    assert!(!box_pieces.decomposed() && box_pieces.hull_excess.abs() < 1e-9);
    let err = parse(
        &tank_scene(
            3,
            r#"{"box":{"min":[0.4,0.2,0.3],"max":[0.6,0.4,0.5]}}"#,
            true,
        )
        .replace(
            r#""joint":"fixed""#,
            r#""joint":"fixed","contact":{"pieces":"decompose"}"#,
        ),
    )
    .unwrap_err()
    .to_string();
    assert!(
        err.contains("bodies[0].contact.pieces") && err.contains("solid mesh"),
        "{err}"
    );
}
