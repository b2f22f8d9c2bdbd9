//! Range checks of the `inlet` and `outlet` sections and of velocity-profile gauges.

use crate::scene::{Gauge, Scene};
use crate::scene_open::{Inlet, OutletLevel, OutletVelocity, WaveSpec};
use crate::validate::{range, SceneError};

/// The checks shared by inlets and outlets: position, layers and vertical range.
fn plane(
    f: &str,
    s: &Scene,
    x: f64,
    layers: u32,
    bed: f64,
    swl: f64,
    z_max: f64,
) -> Result<(), SceneError> {
    range(format!("{f}.x"), x, true, "a finite position (m)")?;
    range(
        format!("{f}.layers"),
        layers as f64,
        (1..=64).contains(&layers),
        "1 to 64 layers (8 is the paper's; at least 2h/dp gives the fluid full support)",
    )?;
    // The buffer's rows span bed..z_max: a bed under the fluid, or a top far above the
    // water, makes rows nothing fills (and, far enough, more rows than memory holds).
    let floor = s
        .fluid
        .iter()
        .filter_map(|b| b.bounds(s.dim).map(|(min, _)| min[2]))
        .fold(f64::INFINITY, f64::min);
    range(
        format!("{f}.bed"),
        bed,
        bed >= floor - s.dp,
        &format!(
            "a height at or above the fluid's bottom − dp = {} m",
            floor - s.dp
        ),
    )?;
    range(
        format!("{f}.still_water_level"),
        swl,
        swl > bed + s.dp,
        &format!("above bed + dp = {} m", bed + s.dp),
    )?;
    let top = swl + 2.0 * (swl - bed);
    range(
        format!("{f}.z_max"),
        z_max,
        z_max >= swl && z_max <= top,
        &format!("from still_water_level = {swl} m to still_water_level + 2 × depth = {top} m"),
    )
}

/// `inlet.current`: subcritical and slow enough for weak compressibility, over still water,
/// and with an outlet that lets it leave (a still outlet would dam it up).
fn current(s: &Scene, i: &Inlet) -> Result<(), SceneError> {
    let u = i.current;
    let g = s.physics.g_abs();
    let depth = i.still_water_level - i.bed;
    let shallow = (g * depth).sqrt();
    // The fluid's height, the default reference for c0, is the inlet's depth in a flume.
    let c0 = s.physics.sound_speed(depth);
    let most = shallow.min(0.1 * c0);
    range(
        "inlet.current",
        u,
        (0.0..most).contains(&u),
        &format!(
            "0 ≤ current < {most:.3} m/s: below √(g d) = {shallow:.3} m/s (a supercritical flow \
             cannot be held by the outlet downstream) and c0/10 = {:.3} m/s (weak \
             compressibility)",
            0.1 * c0
        ),
    )?;
    if u == 0.0 {
        return Ok(());
    }
    if !matches!(i.wave, WaveSpec::Still) {
        return Err(SceneError::Range {
            field: "inlet.current".into(),
            value: u.to_string(),
            allowed: "0 unless inlet.wave is `still`: waves riding on a current need the \
                      Doppler-shifted dispersion, which the wave models do not have"
                .into(),
        });
    }
    match &s.outlet {
        Some(o) if o.velocity != OutletVelocity::Still => Ok(()),
        Some(o) => Err(SceneError::Range {
            field: "outlet.velocity".into(),
            value: format!("{:?}", o.velocity).to_lowercase(),
            allowed: format!(
                "radiating or zero_gradient while inlet.current = {u} m/s: a still outlet dams \
                 the current up"
            ),
        }),
        None => Err(SceneError::Range {
            field: "outlet".into(),
            value: "none".into(),
            allowed: format!(
                "an outlet with velocity radiating or zero_gradient to let inlet.current = \
                 {u} m/s leave"
            ),
        }),
    }
}

pub fn validate(s: &Scene) -> Result<(), SceneError> {
    if let Some(i) = &s.inlet {
        inlet(s, i)?;
    }
    if let Some(o) = &s.outlet {
        plane(
            "outlet",
            s,
            o.x,
            o.layers,
            o.bed,
            o.still_water_level,
            o.z_max,
        )?;
        if o.velocity == OutletVelocity::Radiating && o.level != OutletLevel::Free {
            return Err(SceneError::Range {
                field: "outlet.level".into(),
                value: format!("{:?}", o.level).to_lowercase(),
                allowed: "free with velocity radiating: the condition reads the fluid's own \
                          surface at the plane"
                    .into(),
            });
        }
        if let Some(i) = &s.inlet {
            range(
                "outlet.x",
                o.x,
                o.x > i.x,
                &format!("downstream of inlet.x = {} m", i.x),
            )?;
        }
    }
    gauges(s)
}

fn inlet(s: &Scene, i: &Inlet) -> Result<(), SceneError> {
    plane(
        "inlet",
        s,
        i.x,
        i.layers,
        i.bed,
        i.still_water_level,
        i.z_max,
    )?;
    range(
        "inlet.ramp",
        i.ramp,
        i.ramp >= 0.0 && i.ramp <= s.end_time,
        "0 ≤ ramp ≤ end_time (s)",
    )?;
    current(s, i)?;
    if let Some(c) = &i.level_control {
        for (f, v) in [("tau", c.tau), ("filter", c.filter)] {
            range(
                format!("inlet.level_control.{f}"),
                v,
                v > 0.0 && v <= s.end_time,
                "0 < value ≤ end_time (s)",
            )?;
        }
    }
    let room = i.z_max - i.still_water_level;
    match &i.wave {
        WaveSpec::Still | WaveSpec::TimeSeries { .. } => {}
        WaveSpec::Regular { height, period, .. } => {
            range(
                "inlet.wave.regular.height",
                *height,
                *height > 0.0 && 0.5 * height <= room,
                &format!(
                    "0 < height ≤ 2 (z_max − still_water_level) = {} m",
                    2.0 * room
                ),
            )?;
            range(
                "inlet.wave.regular.period",
                *period,
                *period > 0.0 && *period <= 100.0,
                "0 < period ≤ 100 s",
            )?;
        }
        WaveSpec::Focused {
            amplitude,
            peak_period,
            components,
            ..
        } => {
            if let Some(a) = amplitude {
                range(
                    "inlet.wave.focused.amplitude",
                    *a,
                    *a > 0.0 && *a <= room,
                    &format!("0 < amplitude ≤ z_max − still_water_level = {room} m"),
                )?;
            }
            if let Some(t) = peak_period {
                range(
                    "inlet.wave.focused.peak_period",
                    *t,
                    *t > 0.0 && *t <= 100.0,
                    "0 < peak_period ≤ 100 s",
                )?;
            }
            range(
                "inlet.wave.focused.components",
                *components as f64,
                (4..=1024).contains(components),
                "4 to 1024 components",
            )?;
        }
    }
    Ok(())
}

/// The open-boundary gauges: a balance needs a zone; a profile needs a range and a time.
fn gauges(s: &Scene) -> Result<(), SceneError> {
    for (gi, g) in s.gauges.iter().enumerate() {
        if matches!(g, Gauge::Balance { .. }) && s.inlet.is_none() && s.outlet.is_none() {
            return Err(SceneError::Range {
                field: format!("gauges[{gi}].balance"),
                value: "a scene with no inlet and no outlet".into(),
                allowed: "only in a scene with an `inlet` or an `outlet`".into(),
            });
        }
        if let Gauge::Profile {
            z_min,
            z_max,
            dz,
            times,
            at_max_of,
            ..
        } = g
        {
            range(
                format!("gauges[{gi}].profile.z_max"),
                *z_max,
                z_max > z_min,
                &format!("above z_min = {z_min} m"),
            )?;
            if let Some(d) = dz {
                range(
                    format!("gauges[{gi}].profile.dz"),
                    *d,
                    *d > 0.0 && *d <= z_max - z_min,
                    "0 < dz ≤ z_max − z_min (m)",
                )?;
            }
            for (k, t) in times.iter().enumerate() {
                range(
                    format!("gauges[{gi}].profile.times[{k}]"),
                    *t,
                    *t >= 0.0 && *t <= s.end_time,
                    "0 ≤ t ≤ end_time (s)",
                )?;
            }
            if let Some(name) = at_max_of {
                let ok = s
                    .gauges
                    .iter()
                    .any(|e| matches!(e, Gauge::Elevation { name: n, .. } if n == name));
                if !ok {
                    return Err(SceneError::Range {
                        field: format!("gauges[{gi}].profile.at_max_of"),
                        value: format!("\"{name}\""),
                        allowed: "the name of an elevation gauge of this scene".into(),
                    });
                }
            }
            if times.is_empty() && at_max_of.is_none() {
                return Err(SceneError::Range {
                    field: format!("gauges[{gi}].profile"),
                    value: "no times and no at_max_of".into(),
                    allowed: "`times`, `at_max_of` or both".into(),
                });
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use crate::validate::{parse, SceneError};

    fn scene(inlet: &str) -> String {
        format!(
            r#"{{"format": 1, "name": "t", "dim": 2, "dp": 0.05, "end_time": 1,
               "fluid": [{{"box": {{"min": [0, 0, 0], "max": [2, 0, 1]}}}}],
               "inlet": {inlet}}}"#
        )
    }

    /// A current is refused where it cannot be modelled or could not leave, naming the field.
    #[test]
    fn current_errors_name_the_field() {
        let fluid = r#"{"format": 1, "name": "t", "dim": 2, "dp": 0.05, "end_time": 1,
               "physics": {"coefsound": 10},
               "fluid": [{"box": {"min": [0, 0, 0], "max": [2, 0, 0.5]}}],"#;
        let inlet = |current: &str, wave: &str| {
            format!(
                r#""inlet": {{"x": 0, "bed": 0, "still_water_level": 0.5, "z_max": 0.7,
                   "current": {current}, "wave": {wave}}}"#
            )
        };
        let outlet = |velocity: &str, level: &str| {
            format!(
                r#", "outlet": {{"x": 2, "bed": 0, "still_water_level": 0.5, "z_max": 0.7,
                   "velocity": "{velocity}", "level": "{level}"}}"#
            )
        };
        let still = "\"still\"";
        let ok = format!(
            "{fluid}{}{}}}",
            inlet("0.2", still),
            outlet("radiating", "free")
        );
        parse(&ok).expect("a current over still water with a radiating outlet");
        let wave = r#"{"regular": {"height": 0.05, "period": 1.2}}"#;
        for (bad, field) in [
            (
                format!(
                    "{fluid}{}{}}}",
                    inlet("0.2", wave),
                    outlet("radiating", "free")
                ),
                "inlet.current",
            ),
            // √(g d) = 2.21 m/s at this depth.
            (
                format!(
                    "{fluid}{}{}}}",
                    inlet("2.5", still),
                    outlet("radiating", "free")
                ),
                "inlet.current",
            ),
            (
                format!(
                    "{fluid}{}{}}}",
                    inlet("-0.1", still),
                    outlet("radiating", "free")
                ),
                "inlet.current",
            ),
            (
                format!(
                    "{fluid}{}{}}}",
                    inlet("0.2", still),
                    outlet("still", "free")
                ),
                "outlet.velocity",
            ),
            (format!("{fluid}{}}}", inlet("0.2", still)), "outlet"),
            (
                format!(
                    "{fluid}{}{}}}",
                    inlet("0.2", still),
                    outlet("radiating", "still")
                ),
                "outlet.level",
            ),
        ] {
            match parse(&bad) {
                Err(SceneError::Range { field: f, .. }) => assert_eq!(f, field, "{bad}"),
                other => panic!("{bad}: {other:?}"),
            }
        }
    }

    /// Bad inlet values are refused with the field, the value and the allowed range.
    #[test]
    fn inlet_errors_name_field_value_and_range() {
        let ok = r#"{"x": 0, "bed": 0, "still_water_level": 1, "z_max": 1.2,
                     "wave": {"regular": {"height": 0.05, "period": 1.2}}}"#;
        parse(&scene(ok)).expect("valid inlet");
        for (bad, field) in [
            (ok.replace("0.05", "0.5"), "inlet.wave.regular.height"),
            (ok.replace("1.2}", "-1}"), "inlet.wave.regular.period"),
            (
                ok.replace("\"z_max\": 1.2", "\"z_max\": 0.9"),
                "inlet.z_max",
            ),
            (
                ok.replace("\"x\": 0,", "\"x\": 0, \"layers\": 0,"),
                "inlet.layers",
            ),
            (
                ok.replace(
                    "\"x\": 0,",
                    "\"x\": 0, \"level_control\": {\"tau\": 0, \"filter\": 0.5},",
                ),
                "inlet.level_control.tau",
            ),
            (
                ok.replace(
                    "\"x\": 0,",
                    "\"x\": 0, \"level_control\": {\"tau\": 0.5, \"filter\": 2},",
                ),
                "inlet.level_control.filter",
            ),
        ] {
            match parse(&scene(&bad)) {
                Err(SceneError::Range { field: f, .. }) => assert_eq!(f, field, "{bad}"),
                other => panic!("{bad}: {other:?}"),
            }
        }
        let unknown = ok.replace("\"period\"", "\"periode\"");
        assert!(matches!(
            parse(&scene(&unknown)),
            Err(SceneError::Parse { .. })
        ));
        let focus = r#"{"x": 0, "bed": 0, "still_water_level": 1, "z_max": 1.3,
                        "wave": {"focused": {"case": "T12NB3", "amplitude": 0.1}}}"#;
        let s = parse(&scene(focus)).expect("parses; the model check is at build");
        let e = crate::inflow::wave_model(s.inlet.as_ref().unwrap(), 9.81).err();
        assert!(format!("{e:?}").contains("either `case` alone"), "{e:?}");
    }

    /// A balance gauge has nothing to count without an open boundary, and says so.
    #[test]
    fn a_balance_gauge_needs_an_open_boundary() {
        let closed = r#"{"format": 1, "name": "t", "dim": 2, "dp": 0.05, "end_time": 1,
               "fluid": [{"box": {"min": [0, 0, 0], "max": [2, 0, 1]}}],
               "gauges": [{"balance": {"name": "books"}}]}"#;
        match parse(closed) {
            Err(SceneError::Range { field, value, .. }) => {
                assert_eq!(field, "gauges[0].balance");
                assert!(value.contains("no inlet"), "{value}");
            }
            other => panic!("{other:?}"),
        }
        let inlet = r#"{"x": 0, "bed": 0, "still_water_level": 1, "z_max": 1.2,
                     "wave": {"regular": {"height": 0.05, "period": 1.2}}},
                     "gauges": [{"balance": {"name": "books"}}]"#;
        parse(&scene(inlet)).expect("a balance gauge beside an inlet");
    }
}
