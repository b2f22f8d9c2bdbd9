//! The example scenes that take their shapes from mesh files (scenes/*.json with files in
//! scenes/meshes/): each file is what `scenarios::mesh::make` writes for it (rewrite them with
//! `SPINDRIFT_WRITE_MESHES=1 cargo test --release -p spindrift-tests --test example_meshes`),
//! and each scene loads from its file, builds, and `spindrift check` lists its meshes.

use scenarios::mesh::make::{revolved, write_stl};
use scenarios::mesh::Triangles;
use std::path::{Path, PathBuf};

fn scenes() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenes")
}

/// A monopile of the paper's diameter (0.165 m) standing on a cone 0.2 m high that widens to
/// 0.32 m at the bed (a scour protection's outline), up to 1.5 m.
fn monopile() -> Triangles {
    revolved(
        [0.0825, 0.25],
        &[(0.16, 0.0), (0.0825, 0.2), (0.0825, 1.5)],
        64,
    )
}

/// A spar buoy: a cylinder 0.16 m across, 0.3 m tall, with a cone below it to a 0.04 m tip.
fn buoy() -> Triangles {
    revolved(
        [0.36, 0.36],
        &[(0.02, 0.14), (0.08, 0.22), (0.08, 0.52)],
        48,
    )
}

#[test]
fn example_mesh_files_are_what_make_writes() {
    let write = std::env::var("SPINDRIFT_WRITE_MESHES").is_ok();
    let tmp = std::env::temp_dir().join(format!("spindrift-example-meshes-{}", std::process::id()));
    std::fs::create_dir_all(&tmp).unwrap();
    for (name, mesh) in [("monopile-cone.stl", monopile()), ("buoy-spar.stl", buoy())] {
        let committed = scenes().join("meshes").join(name);
        if write {
            write_stl(&mesh, &committed, false).unwrap();
        }
        let fresh = tmp.join(name);
        write_stl(&mesh, &fresh, false).unwrap();
        assert_eq!(
            std::fs::read(&fresh).unwrap(),
            std::fs::read(&committed).unwrap_or_default(),
            "{name} differs from what make writes"
        );
    }
}

#[test]
fn example_mesh_scenes_build_and_check_lists_their_meshes() {
    for (scene, dp, meshes) in [
        ("beach-2d.json", 0.02, 1),
        ("monopile-cone-3d.json", 0.05, 1),
        ("buoy-moored-3d.json", 0.04, 1),
    ] {
        let s = scenarios::validate::load(&scenes().join(scene))
            .unwrap_or_else(|e| panic!("{scene}: {e}"));
        let b = scenarios::build::build(&s, Some(dp)).unwrap_or_else(|e| panic!("{scene}: {e}"));
        let report = scenarios::check::report(&b, 2);
        let lines: Vec<&str> = report.lines().filter(|l| l.starts_with("mesh ")).collect();
        assert_eq!(lines.len(), meshes, "{scene}: {report}");
        for l in lines {
            assert!(l.contains("triangles") && l.contains("particles"), "{l}");
        }
        assert!(report.contains("wall_layers_needed"), "{report}");
    }
}
