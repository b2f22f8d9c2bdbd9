//! Range checks of the `bodies` and `coupling` blocks.

use crate::scene::{Body, BodyMass, ContactPieces, Joint, Scene, Wall};
use crate::validate::{finite3, range, wall, SceneError};

/// At most this many bands: each is a column of the body's band file.
const MAX_BANDS: usize = 10_000;

fn load_bands(at: &str, e: &[f64]) -> Result<(), SceneError> {
    let field = format!("{at}.load_bands");
    let bad = |value: String, allowed: &str| SceneError::Range {
        field: field.clone(),
        value,
        allowed: allowed.into(),
    };
    if e.len() == 1 || e.len() > MAX_BANDS + 1 {
        return Err(bad(
            format!("{} edges", e.len()),
            "none, or 2 to 10001 edges (one more than the bands)",
        ));
    }
    for (j, w) in e.windows(2).enumerate() {
        if !(w[0].is_finite() && w[1].is_finite() && w[0] < w[1]) {
            return Err(SceneError::Range {
                field: format!("{field}[{}]", j + 1),
                value: format!("{} after {}", w[1], w[0]),
                allowed: "finite edges in strictly increasing order (m)".into(),
            });
        }
    }
    Ok(())
}

pub(crate) fn bodies(s: &Scene) -> Result<(), SceneError> {
    let mut names = std::collections::HashSet::new();
    for (i, b) in s.bodies.iter().enumerate() {
        let at = format!("bodies[{i}]");
        let ok_name = !b.name.is_empty()
            && b.name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
        if !ok_name || !names.insert(b.name.clone()) {
            return Err(SceneError::Range {
                field: format!("{at}.name"),
                value: format!("{:?}", b.name),
                allowed: "letters, digits, '_' and '-', not used by another body (it names a file)"
                    .into(),
            });
        }
        if matches!(b.shape, Wall::Tank { .. }) {
            return Err(SceneError::Range {
                field: format!("{at}.shape"),
                value: "tank".into(),
                allowed: "a box, a cylinder or a mesh".into(),
            });
        }
        if let (Wall::Mesh(m), BodyMass::Density(_)) = (&b.shape, &b.mass) {
            if !m.solid {
                return Err(SceneError::Range {
                    field: format!("{at}.shape.mesh.solid"),
                    value: "false".into(),
                    allowed: "true for a body whose mass comes from a density: its mass properties need a closed mesh (a hollow hull: \"solid\": true with \"layers\"); or give the mass explicitly".into(),
                });
            }
        }
        wall(&format!("{at}.shape"), &b.shape, s)?;
        mass(&at, &b.mass)?;
        b.joint.validate(&at)?;
        load_bands(&at, &b.load_bands)?;
        moorings(&at, b)?;
        if let Some(c) = &b.contact {
            range(
                format!("{at}.contact.friction"),
                c.friction,
                (0.0..=10.0).contains(&c.friction),
                "0 to 10 (a Coulomb coefficient)",
            )?;
            range(
                format!("{at}.contact.restitution"),
                c.restitution,
                (0.0..=1.0).contains(&c.restitution),
                "0 (no bounce) to 1 (elastic)",
            )?;
            contact_pieces(&at, b, c.pieces)?;
        }
    }
    coupling(&s.coupling)
}

/// `pieces` other than `auto` is a choice only a closed mesh has.
fn contact_pieces(at: &str, b: &Body, pieces: ContactPieces) -> Result<(), SceneError> {
    let closed_mesh = matches!(&b.shape, Wall::Mesh(m) if m.solid);
    if pieces == ContactPieces::Auto || closed_mesh {
        return Ok(());
    }
    Err(SceneError::Range {
        field: format!("{at}.contact.pieces"),
        value: format!("{pieces:?}").to_lowercase(),
        allowed: "\"auto\" for a box, a cylinder or a mesh sheet (they touch with their own shape or hull); \"hull\" or \"decompose\" only for a solid mesh".into(),
    })
}

fn mass(at: &str, m: &BodyMass) -> Result<(), SceneError> {
    match m {
        BodyMass::Density(d) => range(
            format!("{at}.mass.density"),
            *d,
            (1.0..=1e5).contains(d),
            "1 to 100000 kg/m³",
        )?,
        BodyMass::Explicit { mass, com, inertia } => {
            range(
                format!("{at}.mass.explicit.mass"),
                *mass,
                *mass > 0.0 && mass.is_finite(),
                "> 0 kg",
            )?;
            finite3(&format!("{at}.mass.explicit.com"), *com)?;
            for (k, v) in inertia.iter().enumerate() {
                range(
                    format!("{at}.mass.explicit.inertia[{k}]"),
                    *v,
                    *v > 0.0 && v.is_finite(),
                    "> 0 kg·m² (principal moments about the centre of mass)",
                )?;
            }
        }
    }
    Ok(())
}

/// Mooring lines, only on a free body.
fn moorings(at: &str, b: &crate::scene::Body) -> Result<(), SceneError> {
    for (j, m) in b.moorings.iter().enumerate() {
        let f = format!("{at}.moorings[{j}]");
        finite3(&format!("{f}.fairlead"), m.fairlead)?;
        finite3(&format!("{f}.anchor"), m.anchor)?;
        range(
            format!("{f}.stiffness"),
            m.stiffness,
            m.stiffness > 0.0 && m.stiffness.is_finite(),
            "> 0 N/m",
        )?;
        range(
            format!("{f}.damping"),
            m.damping,
            m.damping >= 0.0,
            "≥ 0 N·s/m",
        )?;
        range(
            format!("{f}.rest_length"),
            m.rest_length,
            m.rest_length >= 0.0,
            "≥ 0 m",
        )?;
        if !matches!(b.joint, Joint::Free { .. }) {
            return Err(SceneError::Range {
                field: format!("{at}.moorings"),
                value: format!("{} lines", b.moorings.len()),
                allowed: "moorings only on a body whose joint is \"free\"".into(),
            });
        }
    }
    Ok(())
}

fn coupling(c: &crate::scene::Coupling) -> Result<(), SceneError> {
    range(
        "coupling.period_fraction",
        c.period_fraction,
        c.period_fraction > 0.0 && c.period_fraction <= 0.5,
        "0 < period_fraction ≤ 0.5 (dt at most half the shortest natural period)",
    )?;
    range(
        "coupling.substeps",
        c.substeps as f64,
        (1..=64).contains(&c.substeps),
        "1 ≤ substeps ≤ 64",
    )?;
    range(
        "coupling.energy_every",
        c.energy_every as f64,
        c.energy_every >= 1,
        "≥ 1 step",
    )?;
    if let Some(t) = c.energy_tolerance {
        range("coupling.energy_tolerance", t, t > 0.0, "> 0 J")?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use crate::validate::{validate, SceneError};

    fn with_bands(edges: Vec<f64>) -> Result<(), SceneError> {
        let mut s = crate::builtin::resolve("floating-box-2d").unwrap();
        s.bodies[0].load_bands = edges;
        validate(&s)
    }

    fn field_of(r: Result<(), SceneError>) -> String {
        match r {
            Err(SceneError::Range { field, .. }) => field,
            other => panic!("expected a range error, got {other:?}"),
        }
    }

    #[test]
    fn load_bands_must_be_increasing_finite_edges() {
        assert!(with_bands(vec![]).is_ok());
        assert!(with_bands(vec![0.3, 0.4, 0.5]).is_ok());
        assert_eq!(field_of(with_bands(vec![0.3])), "bodies[0].load_bands");
        assert_eq!(
            field_of(with_bands(vec![0.3, 0.5, 0.4])),
            "bodies[0].load_bands[2]"
        );
        assert_eq!(
            field_of(with_bands(vec![0.3, f64::NAN])),
            "bodies[0].load_bands[1]"
        );
    }
}
