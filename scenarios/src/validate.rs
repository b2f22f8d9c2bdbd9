//! Parsing and range checks: every refusal names the field, the value and what is allowed.

use crate::scene::{Gauge, Scene, Wall, FORMAT};
use thiserror::Error;

#[derive(Debug, Error)]
pub enum SceneError {
    #[error("cannot read scene file {path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    #[error("scene: at `{path}`: {message}")]
    Parse { path: String, message: String },
    #[error("scene: field `{field}` = {value}: allowed {allowed}")]
    Range {
        field: String,
        value: String,
        allowed: String,
    },
}

/// Parses JSON text into a scene and checks every value; mesh paths are taken as they are
/// (from the working directory when relative).
pub fn parse(text: &str) -> Result<Scene, SceneError> {
    let scene = parse_unchecked(text)?;
    validate(&scene)?;
    Ok(scene)
}

fn parse_unchecked(text: &str) -> Result<Scene, SceneError> {
    let de = &mut serde_json::Deserializer::from_str(text);
    let scene: Scene = serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner();
        SceneError::Parse {
            path: if path.is_empty() { ".".into() } else { path },
            message: format!("{inner}"),
        }
    })?;
    Ok(scene)
}

/// Reads a scene file; a relative mesh path in it is taken from the file's folder.
pub fn load(path: &std::path::Path) -> Result<Scene, SceneError> {
    let text = std::fs::read_to_string(path).map_err(|source| SceneError::Io {
        path: path.display().to_string(),
        source,
    })?;
    let mut scene = parse_unchecked(&text)?;
    let base = path.parent().unwrap_or(std::path::Path::new(""));
    let shapes = scene
        .walls
        .iter_mut()
        .chain(scene.bodies.iter_mut().map(|b| &mut b.shape));
    for w in shapes {
        if let Wall::Mesh(m) = w {
            crate::mesh::resolve(m, base);
        }
    }
    for b in scene.fluid.iter_mut() {
        if let crate::scene::FluidBlock::Mesh(m) = b {
            crate::mesh::resolve(m, base);
        }
    }
    validate(&scene)?;
    Ok(scene)
}

pub(crate) fn range(
    field: impl Into<String>,
    value: f64,
    ok: bool,
    allowed: &str,
) -> Result<(), SceneError> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(SceneError::Range {
            field: field.into(),
            value: format!("{value}"),
            allowed: allowed.into(),
        })
    }
}

pub(crate) fn finite3(field: &str, v: [f64; 3]) -> Result<(), SceneError> {
    for (k, x) in v.iter().enumerate() {
        range(format!("{field}[{k}]"), *x, true, "a finite number (m)")?;
    }
    Ok(())
}

fn ordered(field: &str, min: [f64; 3], max: [f64; 3], dim: u32) -> Result<(), SceneError> {
    finite3(&format!("{field}.min"), min)?;
    finite3(&format!("{field}.max"), max)?;
    for k in 0..3 {
        if dim == 2 && k == 1 {
            continue;
        }
        range(
            format!("{field}.max[{k}]"),
            max[k],
            max[k] > min[k],
            &format!("greater than {field}.min[{k}] = {}", min[k]),
        )?;
    }
    Ok(())
}

pub fn validate(s: &Scene) -> Result<(), SceneError> {
    if s.format != FORMAT {
        return Err(SceneError::Range {
            field: "format".into(),
            value: s.format.to_string(),
            allowed: format!("{FORMAT} (the only format this program reads)"),
        });
    }
    if s.dim != 2 && s.dim != 3 {
        return Err(SceneError::Range {
            field: "dim".into(),
            value: s.dim.to_string(),
            allowed: "2 or 3".into(),
        });
    }
    range("dp", s.dp, s.dp > 1e-5 && s.dp <= 10.0, "1e-5 < dp ≤ 10 m")?;
    range(
        "end_time",
        s.end_time,
        s.end_time > 0.0 && s.end_time <= 1e6,
        "0 < end_time ≤ 1e6 s",
    )?;
    physics(&s.physics)?;
    fluid_and_walls(s)?;
    crate::validate_bodies::bodies(s)?;
    domain_and_damping(s)?;
    gauges(s)?;
    output(&s.output)?;
    crate::validate_open::validate(s)
}

fn physics(p: &crate::scene::Physics) -> Result<(), SceneError> {
    range(
        "physics.rho0",
        p.rho0,
        p.rho0 > 0.0 && p.rho0 <= 2e4,
        "0 < rho0 ≤ 20000 kg/m³",
    )?;
    finite3("physics.gravity", p.gravity)?;
    range(
        "physics.gamma",
        p.gamma,
        p.gamma >= 1.0 && p.gamma <= 10.0,
        "1 ≤ gamma ≤ 10",
    )?;
    if let Some(c0) = p.c0 {
        range(
            "physics.c0",
            c0,
            c0 > 0.0 && c0 <= 1e4,
            "0 < c0 ≤ 10000 m/s",
        )?;
    }
    range(
        "physics.coefsound",
        p.coefsound,
        p.coefsound > 0.0 && p.coefsound <= 1000.0,
        "0 < coefsound ≤ 1000",
    )?;
    if let Some(h) = p.h_ref {
        range("physics.h_ref", h, h > 0.0, "a positive depth (m)")?;
    }
    range(
        "physics.coefh",
        p.coefh,
        p.coefh >= 0.5 && p.coefh <= 4.0,
        "0.5 ≤ coefh ≤ 4",
    )?;
    if let Some(r) = p.h_over_dp {
        range(
            "physics.h_over_dp",
            r,
            (0.5..=8.0).contains(&r),
            "0.5 ≤ h_over_dp ≤ 8",
        )?;
    }
    range(
        "physics.cfl",
        p.cfl,
        p.cfl > 0.0 && p.cfl <= 1.5,
        "0 < cfl ≤ 1.5",
    )?;
    range(
        "physics.alpha",
        p.alpha,
        (0.0..=10.0).contains(&p.alpha),
        "0 ≤ alpha ≤ 10",
    )?;
    range(
        "physics.nu",
        p.nu,
        (0.0..=10.0).contains(&p.nu),
        "0 ≤ nu ≤ 10 m²/s",
    )?;
    range(
        "physics.wall_nu",
        p.wall_nu,
        p.wall_nu > 0.0 && p.wall_nu <= 1e-2,
        "0 < wall_nu ≤ 0.01 m²/s (water: 1.0e-6)",
    )?;
    range(
        "physics.wall_roughness",
        p.wall_roughness,
        (0.0..=0.1).contains(&p.wall_roughness),
        "0 ≤ wall_roughness ≤ 0.1 m (0: a smooth wall)",
    )?;
    if p.mdbc_slip == crate::scene::Slip::WallLaw && p.walls != crate::scene::WallKind::Mdbc {
        return Err(SceneError::Range {
            field: "physics.mdbc_slip".into(),
            value: "\"wall_law\"".into(),
            allowed: "\"wall_law\" only with walls \"mdbc\" (the law finds the wall's surface from the ghosts)".into(),
        });
    }
    range(
        "physics.delta",
        p.delta,
        (0.0..=1.0).contains(&p.delta),
        "0 ≤ delta ≤ 1",
    )?;
    range(
        "physics.rho_min_ratio",
        p.rho_min_ratio,
        p.rho_min_ratio > 0.0 && p.rho_min_ratio < 1.0,
        "0 < rho_min_ratio < 1",
    )?;
    range(
        "physics.rho_max_ratio",
        p.rho_max_ratio,
        p.rho_max_ratio > 1.0 && p.rho_max_ratio <= 10.0,
        "1 < rho_max_ratio ≤ 10",
    )?;
    range(
        "physics.dt_min_ratio",
        p.dt_min_ratio,
        (0.0..1.0).contains(&p.dt_min_ratio),
        "0 ≤ dt_min_ratio < 1",
    )?;
    Ok(())
}

fn fluid_and_walls(s: &Scene) -> Result<(), SceneError> {
    if s.fluid.is_empty() {
        return Err(SceneError::Range {
            field: "fluid".into(),
            value: "[]".into(),
            allowed: "at least one fluid block".into(),
        });
    }
    for (i, b) in s.fluid.iter().enumerate() {
        match b {
            crate::scene::FluidBlock::Box { min, max } => {
                ordered(&format!("fluid[{i}].box"), *min, *max, s.dim)?
            }
            crate::scene::FluidBlock::Mesh(m) => {
                crate::validate_mesh::fluid_region(&format!("fluid[{i}].mesh"), m, s)?
            }
        }
    }
    for (i, w) in s.walls.iter().enumerate() {
        wall(&format!("walls[{i}]"), w, s)?;
    }
    Ok(())
}

fn domain_and_damping(s: &Scene) -> Result<(), SceneError> {
    if let Some(d) = &s.domain {
        ordered("domain", d.min, d.max, s.dim)?;
        if s.dim == 2 && d.periodic_y {
            return Err(SceneError::Range {
                field: "domain.periodic_y".into(),
                value: "true".into(),
                allowed: "false in a 2-D scene (y is not an axis there)".into(),
            });
        }
    }
    for (i, z) in s.damping.iter().enumerate() {
        range(
            format!("damping[{i}].x0"),
            z.x0,
            true,
            "a finite position (m)",
        )?;
        range(
            format!("damping[{i}].x1"),
            z.x1,
            z.x1 != z.x0,
            &format!("a finite position other than x0 = {}", z.x0),
        )?;
        range(
            format!("damping[{i}].beta"),
            z.beta,
            (0.0..=1e4).contains(&z.beta),
            "0 ≤ beta ≤ 10000 1/s",
        )?;
    }
    Ok(())
}

/// Names that can name files, each used once; the ranges of elevation and volume gauges.
fn gauges(s: &Scene) -> Result<(), SceneError> {
    let mut names = std::collections::HashSet::new();
    for (i, g) in s.gauges.iter().enumerate() {
        let n = g.name();
        if n.is_empty()
            || !n
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
        {
            return Err(SceneError::Range {
                field: format!("gauges[{i}].name"),
                value: format!("{n:?}"),
                allowed: "letters, digits, '_' and '-' (it names a file)".into(),
            });
        }
        if !names.insert(n.to_string()) {
            return Err(SceneError::Range {
                field: format!("gauges[{i}].name"),
                value: format!("{n:?}"),
                allowed: "a name not used by another gauge".into(),
            });
        }
        if let Gauge::Elevation { z_min, z_max, .. } = g {
            range(
                format!("gauges[{i}].elevation.z_max"),
                *z_max,
                z_max > z_min,
                &format!("greater than z_min = {z_min}"),
            )?;
        }
        if let Gauge::WallPressure {
            at,
            normal,
            diameter,
            lowpass_hz,
            ..
        } = g
        {
            transducer(i, *at, *normal, *diameter, *lowpass_hz, s)?;
        }
        if let Gauge::Volume { x_min, x_max, .. } = g {
            range(
                format!("gauges[{i}].volume.x_max"),
                *x_max,
                x_max > x_min,
                &format!("greater than x_min = {x_min}"),
            )?;
        }
    }
    Ok(())
}

/// A wall-pressure gauge's numbers: a direction for the normal, a face no larger than a
/// metre, a cut-off below the gauge interval's Nyquist frequency.
fn transducer(
    i: usize,
    at: [f64; 3],
    normal: [f64; 3],
    diameter: f64,
    lowpass_hz: Option<f64>,
    s: &Scene,
) -> Result<(), SceneError> {
    let field = |f: &str| format!("gauges[{i}].wall_pressure.{f}");
    finite3(&field("at"), at)?;
    finite3(&field("normal"), normal)?;
    let len = normal.iter().map(|c| c * c).sum::<f64>().sqrt();
    if len == 0.0 || (s.dim == 2 && normal[1] != 0.0) {
        return Err(SceneError::Range {
            field: field("normal"),
            value: format!("{normal:?}"),
            allowed: "a non-zero direction into the fluid (in 2-D, in the x–z plane: y = 0)".into(),
        });
    }
    range(
        field("diameter"),
        diameter,
        (0.0..=1.0).contains(&diameter),
        "0 ≤ diameter ≤ 1 m (0: the centre only)",
    )?;
    if let Some(f) = lowpass_hz {
        let nyquist = 0.5 / s.output.gauge_interval;
        range(
            field("lowpass_hz"),
            f,
            f > 0.0 && f < nyquist,
            &format!(
                "0 < lowpass_hz < {nyquist} Hz (half the rate of output.gauge_interval = {} s)",
                s.output.gauge_interval
            ),
        )?;
    }
    Ok(())
}

fn output(o: &crate::scene::Output) -> Result<(), SceneError> {
    range(
        "output.vtk_interval",
        o.vtk_interval,
        o.vtk_interval >= 0.0,
        "≥ 0 s (0 = no VTK output)",
    )?;
    range(
        "output.gauge_interval",
        o.gauge_interval,
        o.gauge_interval > 0.0,
        "> 0 s",
    )?;
    range(
        "output.checkpoint_interval",
        o.checkpoint_interval,
        o.checkpoint_interval >= 0.0,
        "≥ 0 s (0 = only at the end)",
    )
}

/// Checks one wall (or body shape) under the field name `prefix`.
pub(crate) fn wall(prefix: &str, w: &Wall, s: &Scene) -> Result<(), SceneError> {
    match w {
        Wall::Mesh(m) => crate::validate_mesh::mesh(&format!("{prefix}.mesh"), m, s)?,
        Wall::Tank {
            min, max, layers, ..
        } => {
            ordered(&format!("{prefix}.tank"), *min, *max, s.dim)?;
            range(
                format!("{prefix}.tank.layers"),
                *layers as f64,
                (1..=20).contains(layers),
                "1 ≤ layers ≤ 20",
            )?;
        }
        Wall::Box {
            min,
            max,
            layers,
            dry_faces,
        } => {
            ordered(&format!("{prefix}.box"), *min, *max, s.dim)?;
            if let Some(l) = layers {
                range(
                    format!("{prefix}.box.layers"),
                    *l as f64,
                    (1..=20).contains(l),
                    "1 ≤ layers ≤ 20",
                )?;
            }
            for (j, f) in dry_faces.iter().enumerate() {
                if !["-x", "+x", "-y", "+y", "-z", "+z"].contains(&f.as_str()) {
                    return Err(SceneError::Range {
                        field: format!("{prefix}.box.dry_faces[{j}]"),
                        value: format!("{f:?}"),
                        allowed: "one of \"-x\", \"+x\", \"-y\", \"+y\", \"-z\", \"+z\"".into(),
                    });
                }
            }
        }
        Wall::Cylinder {
            center,
            radius,
            z_min,
            z_max,
            layers,
            ..
        } => {
            finite3(&format!("{prefix}.cylinder.center"), *center)?;
            range(
                format!("{prefix}.cylinder.radius"),
                *radius,
                *radius >= s.dp,
                &format!("at least dp = {}", s.dp),
            )?;
            if s.dim == 3 {
                range(
                    format!("{prefix}.cylinder.z_max"),
                    *z_max,
                    z_max > z_min,
                    &format!("greater than z_min = {z_min}"),
                )?;
            }
            if let Some(l) = layers {
                range(
                    format!("{prefix}.cylinder.layers"),
                    *l as f64,
                    (1..=20).contains(l),
                    "1 ≤ layers ≤ 20",
                )?;
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const MIN: &str = r#"{"format":1,"name":"t","dim":2,"dp":0.01,"end_time":1,
        "fluid":[{"box":{"min":[0,0,0],"max":[1,0,1]}}]}"#;

    #[test]
    fn minimal_scene_parses() {
        parse(MIN).unwrap();
    }

    #[test]
    fn unknown_key_is_refused_with_its_path() {
        let t = MIN.replace(
            "\"end_time\":1",
            "\"end_time\":1,\"physics\":{\"cfl\":0.2,\"cfll\":1}",
        );
        let e = parse(&t).unwrap_err().to_string();
        assert!(e.contains("physics") && e.contains("cfll"), "{e}");
    }

    #[test]
    fn a_wall_pressure_gauge_is_checked_field_by_field() {
        let with = |g: &str| {
            MIN.replace(
                "\"end_time\":1",
                &format!("\"end_time\":1,\"output\":{{\"gauge_interval\":0.001}},\"gauges\":[{{\"wall_pressure\":{g}}}]"),
            )
        };
        let ok = with(
            r#"{"name":"p","at":[1,0,0.5],"normal":[-1,0,0],"diameter":0.05,"lowpass_hz":100}"#,
        );
        parse(&ok).unwrap();
        for (g, field, allowed) in [
            (
                r#"{"name":"p","at":[1,0,0.5],"normal":[0,0,0]}"#,
                "wall_pressure.normal",
                "non-zero",
            ),
            (
                r#"{"name":"p","at":[1,0,0.5],"normal":[-1,1,0]}"#,
                "wall_pressure.normal",
                "y = 0",
            ),
            (
                r#"{"name":"p","at":[1,0,0.5],"normal":[-1,0,0],"diameter":-0.1}"#,
                "wall_pressure.diameter",
                "0 ≤ diameter",
            ),
            (
                r#"{"name":"p","at":[1,0,0.5],"normal":[-1,0,0],"lowpass_hz":600}"#,
                "wall_pressure.lowpass_hz",
                "500 Hz",
            ),
        ] {
            let e = parse(&with(g)).unwrap_err().to_string();
            assert!(e.contains(field) && e.contains(allowed), "{g}: {e}");
        }
    }

    #[test]
    fn out_of_range_names_field_value_and_range() {
        let t = MIN.replace("\"end_time\":1", "\"end_time\":1,\"physics\":{\"cfl\":3}");
        let e = parse(&t).unwrap_err().to_string();
        assert!(
            e.contains("physics.cfl") && e.contains('3') && e.contains("≤ 1.5"),
            "{e}"
        );
        let t = MIN.replace("\"max\":[1,0,1]", "\"max\":[-1,0,1]");
        let e = parse(&t).unwrap_err().to_string();
        assert!(e.contains("fluid[0].box.max[0]"), "{e}");
    }

    #[test]
    fn the_wall_law_is_checked_field_by_field() {
        let with = |ph: &str| {
            MIN.replace(
                "\"end_time\":1",
                &format!("\"end_time\":1,\"physics\":{{{ph}}}"),
            )
        };
        parse(&with(r#""mdbc_slip":"wall_law","wall_roughness":0.001"#)).unwrap();
        for (ph, field, allowed) in [
            (r#""wall_nu":0"#, "physics.wall_nu", "0 < wall_nu"),
            (
                r#""wall_roughness":-1e-3"#,
                "physics.wall_roughness",
                "0 ≤ wall_roughness",
            ),
            (
                r#""walls":"dbc","mdbc_slip":"wall_law""#,
                "physics.mdbc_slip",
                "only with walls \"mdbc\"",
            ),
        ] {
            let e = parse(&with(ph)).unwrap_err().to_string();
            assert!(e.contains(field) && e.contains(allowed), "{ph}: {e}");
        }
    }
}
