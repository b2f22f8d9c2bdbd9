use super::*;
use crate::build::build;

/// h = coefh · √d · dp, as the scenes set it.
fn h(coefh: f64, dim: usize, dp: f64) -> f64 {
    coefh * (dim as f64).sqrt() * dp
}

/// 1 m of still water on a periodic bed of `layers` (docs/scene-format.md's experiment).
fn bed(dim: u32, coefh: f64, layers: &[u32]) -> String {
    let w = if coefh > 1.2 { 0.6 } else { 0.5 };
    let y = if dim == 3 { w } else { 0.0 };
    let mut z = 0.0;
    let walls: Vec<String> = layers
        .iter()
        .map(|&n| {
            let top = z;
            z -= n as f64 * 0.05;
            format!(
                r#"{{"box":{{"min":[0,0,{z}],"max":[{w},{y},{top}],"dry_faces":["-z","-x","+x","-y","+y"]}}}}"#
            )
        })
        .collect();
    format!(
        r#"{{"format":1,"name":"bed","dim":{dim},"dp":0.05,"end_time":1.0,
        "domain":{{"min":[0,0,-0.6],"max":[{w},{y},1.6],"periodic_x":true,"periodic_y":{}}},
        "physics":{{"coefsound":10,"coefh":{coefh},"walls":"mdbc"}},
        "fluid":[{{"box":{{"min":[0,0,0],"max":[{w},{y},1.0]}}}}],
        "walls":[{}]}}"#,
        dim == 3,
        walls.join(",")
    )
}

fn built(json: &str) -> Result<(), SceneError> {
    build(&crate::validate::parse(json)?, None).map(|_| ())
}

#[test]
fn deficit_falls_with_layers_and_vanishes_past_the_support() {
    for dim in [2, 3] {
        let hh = h(1.2, dim, 0.05);
        let d: Vec<f64> = (1..=5).map(|l| lattice_deficit(hh, dim, 0.05, l)).collect();
        assert!(d.windows(2).all(|p| p[1] <= p[0]), "{d:?}");
        // Five layers reach past 2h = 3.4 dp (2-D) and 4.2 dp (3-D): nothing is missing.
        assert!(d[4].abs() < 1e-12, "{d:?}");
        assert!(d[0] > 0.03, "{d:?}");
    }
}

/// The measured leaks (docs/scene-format.md): still water 1 m deep on a periodic bed at
/// dp = 0.05 m drained through 2 layers in 3-D at coefh 1.2, 3 layers in 3-D at coefh 1.5,
/// 1 layer in 2-D at coefh 1.2 and 2 layers in 2-D at coefh 1.5; it held on 3 layers (3-D,
/// 6 s) and 2 layers (2-D, 6 s) at coefh 1.2. The bound must refuse every bed that leaked
/// and pass every one that held.
#[test]
fn the_bound_refuses_the_beds_that_leaked_and_passes_those_that_held() {
    for (dim, coefh, layers, leaked) in [
        (3, 1.2, 2, true),
        (3, 1.2, 3, false),
        (2, 1.2, 1, true),
        (2, 1.2, 2, false),
        (2, 1.5, 2, true),
        (3, 1.5, 3, true),
    ] {
        let r = built(&bed(dim, coefh, &[layers]));
        assert_eq!(
            r.is_err(),
            leaked,
            "dim {dim}, coefh {coefh}, {layers} layers: {r:?}"
        );
    }
    assert_eq!(layers_needed(h(1.2, 3, 0.05), 3, 0.05), 3);
    assert_eq!(layers_needed(h(1.2, 2, 0.05), 2, 0.05), 2);
}

#[test]
fn the_refusal_names_the_wall_its_layers_and_what_is_needed() {
    let e = built(&bed(3, 1.2, &[2])).unwrap_err().to_string();
    assert!(e.contains("walls[0].box"), "{e}");
    assert!(e.contains("2 layer(s)"), "{e}");
    assert!(e.contains("reaching 2.00 dp"), "{e}");
    assert!(e.contains("at least 3 layers"), "{e}");
}

/// A bed 2.7 spacings thick rounds to 3 layers, but from its own lower face: its wetted face
/// then lies 0.3 dp above the fluid's first row's proper place, and the wall reaches 2.7 dp
/// behind that row, as the 3-D wave flume's leaking 0.15 m bed at dp = 0.0556 m did.
#[test]
fn a_bed_off_the_fluid_lattice_counts_what_it_reaches() {
    let json =
        bed(3, 1.2, &[3]).replace("\"min\":[0,0,-0.15000000000000002]", "\"min\":[0,0,-0.135]");
    assert!(json.contains("-0.135"), "{json}");
    let e = built(&json).unwrap_err().to_string();
    assert!(
        e.contains("3 layer(s)") && e.contains("reaching 2.70 dp"),
        "{e}"
    );
}

/// A bed whose bottom is not listed as dry mirrors its lowest layer down through it; that
/// face has no water at it, so the walk through the bed ends at a wall's back, not a solid.
#[test]
fn a_thin_bed_with_a_wetted_bottom_is_still_thin() {
    let json = bed(3, 1.2, &[2]).replace("\"dry_faces\":[\"-z\",", "\"dry_faces\":[");
    assert!(!json.contains("\"-z\""), "{json}");
    assert!(built(&json).is_err());
}

/// The plate of tests/body_loads.rs: 4 layers with water on one side only. Its far layers
/// mirror out through the dry face, and still count as wall.
#[test]
fn a_plate_dry_on_one_side_counts_all_its_layers() {
    let plate = r#"{"format":1,"name":"plate","dim":2,"dp":0.01,"end_time":0.1,
        "physics":{"coefh":1.5,"walls":"mdbc"},
        "fluid":[{"box":{"min":[0,0,0],"max":[0.5,0,0.4]}}],
        "walls":[{"tank":{"min":[0,0,0],"max":[0.6,0,0.6],"layers":5}}],
        "bodies":[{"name":"plate","mass":{"density":2000},"joint":"fixed",
          "shape":{"box":{"min":[0.5,0,0],"max":[0.54,0,0.5],"layers":4}}}]}"#;
    built(plate).expect("4 layers, 3 needed");
}

#[test]
fn walls_that_rest_on_one_another_add_up() {
    built(&bed(3, 1.2, &[1, 2])).expect("1 + 2 layers make a 3-layer bed");
    assert!(built(&bed(3, 1.2, &[1, 1])).is_err());
}

#[test]
fn a_hollow_body_needs_a_thick_enough_shell() {
    let scene = |layers: u32| {
        format!(
            r#"{{"format":1,"name":"shell","dim":2,"dp":0.02,"end_time":0.1,
            "physics":{{"coefh":1.2,"walls":"mdbc"}},
            "fluid":[{{"box":{{"min":[0,0,0],"max":[1.0,0,0.6]}}}}],
            "walls":[{{"tank":{{"min":[0,0,0],"max":[1.0,0,0.8],"layers":4}}}}],
            "bodies":[{{"name":"box","mass":{{"density":500}},
              "shape":{{"box":{{"min":[0.3,0,0.2],"max":[0.7,0,0.4],"layers":{layers}}}}}}}]}}"#
        )
    };
    let e = built(&scene(1)).unwrap_err().to_string();
    assert!(e.contains("bodies[0].shape.box.layers"), "{e}");
    built(&scene(2)).expect("two layers are the 2-D bound at coefh 1.2");
}
