//! Scenes shipped inside the program (the JSON files of `scenes/`), so `spindrift run` and
//! `spindrift bench` work on a fresh machine with no files at hand.

pub const SCENES: &[(&str, &str)] = &[
    ("dambreak-2d", include_str!("../../scenes/dambreak-2d.json")),
    (
        "still-tank-2d",
        include_str!("../../scenes/still-tank-2d.json"),
    ),
    (
        "kleefsman-3d",
        include_str!("../../scenes/kleefsman-3d.json"),
    ),
    (
        "dambreak-column-2d",
        include_str!("../../scenes/dambreak-column-2d.json"),
    ),
    (
        "dambreak-impact-2d",
        include_str!("../../scenes/dambreak-impact-2d.json"),
    ),
    (
        "dambreak-lobovsky-2d",
        include_str!("../../scenes/dambreak-lobovsky-2d.json"),
    ),
    ("bench-2d", include_str!("../../scenes/bench-2d.json")),
    (
        "bench-2d-mdbc",
        include_str!("../../scenes/bench-2d-mdbc.json"),
    ),
    ("bench-3d", include_str!("../../scenes/bench-3d.json")),
    (
        "archimedes-2d",
        include_str!("../../scenes/archimedes-2d.json"),
    ),
    (
        "archimedes-3d",
        include_str!("../../scenes/archimedes-3d.json"),
    ),
    (
        "floating-box-2d",
        include_str!("../../scenes/floating-box-2d.json"),
    ),
    (
        "floating-box-3d",
        include_str!("../../scenes/floating-box-3d.json"),
    ),
    (
        "hinged-cylinder-still-3d",
        include_str!("../../scenes/hinged-cylinder-still-3d.json"),
    ),
    (
        "piston-wavemaker-2d",
        include_str!("../../scenes/piston-wavemaker-2d.json"),
    ),
    (
        "waves-regular-2d",
        include_str!("../../scenes/waves-regular-2d.json"),
    ),
    (
        "waves-regular-2d-fine",
        include_str!("../../scenes/waves-regular-2d-fine.json"),
    ),
    (
        "waves-focused-2d",
        include_str!("../../scenes/waves-focused-2d.json"),
    ),
    ("current-2d", include_str!("../../scenes/current-2d.json")),
    (
        "open-still-3d",
        include_str!("../../scenes/open-still-3d.json"),
    ),
    (
        "cylinder-t14br2-quick-3d",
        include_str!("../../scenes/cylinder-t14br2-quick-3d.json"),
    ),
    (
        "paper-t14br2-fixed-3d",
        include_str!("../../scenes/paper-t14br2-fixed-3d.json"),
    ),
    (
        "paper-t14br2-hinged-3d",
        include_str!("../../scenes/paper-t14br2-hinged-3d.json"),
    ),
];

/// The scene `spindrift run` runs with no argument.
pub const DEFAULT: &str = "cylinder-t14br2-quick-3d";

pub fn get(name: &str) -> Option<&'static str> {
    SCENES.iter().find(|s| s.0 == name).map(|s| s.1)
}

/// The scene re-resolved at `dp` (checked again), or as it is.
pub fn at_dp(
    mut scene: crate::scene::Scene,
    dp: Option<f64>,
) -> Result<crate::scene::Scene, crate::validate::SceneError> {
    if let Some(dp) = dp {
        scene.dp = dp;
        crate::validate::validate(&scene)?;
    }
    Ok(scene)
}

/// A scene argument: a file path, or the name of a built-in scene.
pub fn resolve(arg: &str) -> Result<crate::scene::Scene, crate::validate::SceneError> {
    let path = std::path::Path::new(arg);
    if !path.exists() {
        if let Some(text) = get(arg) {
            return crate::validate::parse(text);
        }
    }
    crate::validate::load(path)
}

#[cfg(test)]
mod tests {
    #[test]
    fn every_builtin_scene_is_valid() {
        for (name, text) in super::SCENES {
            crate::validate::parse(text).unwrap_or_else(|e| panic!("{name}: {e}"));
        }
    }

    #[test]
    fn every_builtin_scene_builds() {
        for (name, _) in super::SCENES {
            let s = super::resolve(name).unwrap_or_else(|e| panic!("{name}: {e}"));
            // The paper cases are resolved coarser: building them at their own dp only
            // generates more particles of the same geometry.
            let dp = name.starts_with("paper-").then_some(0.05);
            let b = crate::build::build(&s, dp).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert!(b.n_fluid > 0, "{name}");
            assert_eq!(b.bodies.len(), s.bodies.len(), "{name}");
        }
    }

    /// A periodic width that is not a whole number of dp is refused with the field, the value
    /// and two spacings that fit (0.5 m at dp 0.06 left a leaking gap at the seam).
    #[test]
    fn periodic_width_must_hold_whole_layers() {
        let s = super::resolve("paper-t14br2-fixed-3d").unwrap();
        let e = crate::build::build(&s, Some(0.06))
            .err()
            .expect("refused")
            .to_string();
        assert!(
            e.contains("`dp` = 0.06") && e.contains("0.055556 (9 layers)") && e.contains("0.0625"),
            "{e}"
        );
        assert!(crate::build::build(&s, Some(0.5 / 9.0)).is_ok());
    }
}
