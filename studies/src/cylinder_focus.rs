//! Iterative focusing for the cylinder study (`study cylinder --focus N`): each case's group
//! is corrected in its own flume, at the study's dp and inlet, before the models run.
//!
//! A correction belongs to one flume: the components lose amplitude and phase on the SPH path
//! from the inlet to the focus, and that loss depends on dp, h and the path's length. So it
//! is made here from the study's own knobs and never carried from another flume. It is made
//! on the fixed-cylinder flume: the focal gauge stands away from the cylinder (the paper's
//! probe 40 cm from the wall), and a 0.165 m cylinder scatters little of a 2–3 m wave.

use super::flume::{CylinderModel, Flume};
use super::focus;
use scenarios::scene::Scene;
use scenarios::validate;
use std::path::{Path, PathBuf};

/// Half-width of the focusing window: the focus study's default, shortened to what the run
/// holds after the ramp.
const WINDOW: f64 = 2.5;

/// Where the focusing runs of `flume`'s case go (one folder per relaxation, so a study with
/// another step never takes the other's correction).
pub fn dir(flume: &Flume, relax: f64, out: &Path) -> PathBuf {
    let step = if relax == 1.0 {
        String::new()
    } else {
        format!("-r{relax}")
    };
    out.join(format!("focus-{}{step}", flume.case.name().to_lowercase()))
}

/// The correction for `flume`'s case: read from an earlier focusing of the same flume under
/// `out`, or made now with `iterations` corrections (each one 3-D run) of step `relax`.
pub fn correction(
    flume: &Flume,
    iterations: usize,
    relax: f64,
    out: &Path,
) -> Result<Vec<[f64; 3]>, String> {
    let plain = plain(flume);
    let scene = plain.scene().map_err(|e| e.to_string())?;
    let dir = dir(flume, relax, out);
    let written = dir.join("scene_focused.json");
    if let Some(c) = earlier(&scene, &written) {
        eprintln!(
            "study: {} focused earlier, {}",
            flume.case.name(),
            written.display()
        );
        return Ok(c);
    }
    let ramp = scene.inlet.as_ref().map_or(0.0, |i| i.ramp);
    let window = WINDOW.min(plain.lead - ramp);
    if window < 1.0 {
        return Err(format!(
            "--focus: lead {} s leaves a focusing window of {window:.2} s after the {ramp} s ramp; allowed: a lead of at least {} s",
            plain.lead,
            ramp + 1.0
        ));
    }
    let o = focus::Options {
        dp: None,
        iterations,
        window,
        relax,
    };
    focus::study(&scene, &o, &dir)?;
    earlier(&scene, &written).ok_or_else(|| format!("{}: no correction written", written.display()))
}

/// The correction an earlier focusing of `flume`'s case under `out` made, if there is one.
pub fn earlier_for(flume: &Flume, relax: f64, out: &Path) -> Option<Vec<[f64; 3]>> {
    let scene = plain(flume).scene().ok()?;
    earlier(&scene, &dir(flume, relax, out).join("scene_focused.json"))
}

/// The flume the focusing runs in: the fixed cylinder, the plain group.
fn plain(flume: &Flume) -> Flume {
    Flume {
        model: CylinderModel::Fixed,
        correction: vec![],
        ..flume.clone()
    }
}

/// The correction in `path` if it was made for `scene` (the same scene in every field but
/// the correction).
fn earlier(scene: &Scene, path: &Path) -> Option<Vec<[f64; 3]>> {
    let mut s = validate::parse(&std::fs::read_to_string(path).ok()?).ok()?;
    let c = take_correction(&mut s);
    let mut plain = scene.clone();
    take_correction(&mut plain);
    (s == plain).then_some(c)
}

fn take_correction(s: &mut Scene) -> Vec<[f64; 3]> {
    s.inlet
        .as_mut()
        .map_or(vec![], |i| i.wave.take_correction())
}

#[cfg(test)]
mod tests {
    use super::*;
    use scenarios::scene_open::WaveSpec;
    use waves::PaperCase;

    /// A focusing is reused only for the flume it was made in: same knobs, any model.
    #[test]
    fn an_earlier_focusing_is_reused_only_for_its_own_flume() {
        let dir =
            std::env::temp_dir().join(format!("spindrift-focus-reuse-{}", std::process::id()));
        let f = Flume {
            inlet_x: -1.0,
            outlet_x: 1.0,
            lead: 3.0,
            after: 0.6,
            dp: Some(0.0555556),
            ..Flume::paper(PaperCase::T12NB3, CylinderModel::Hinged)
        };
        assert_eq!(earlier_for(&f, 1.0, &dir), None);
        let mut made = plain(&f).scene().unwrap();
        let nodes = vec![[4.0, 1.3, 0.2]];
        if let Some(WaveSpec::Focused { correction, .. }) = made.inlet.as_mut().map(|i| &mut i.wave)
        {
            *correction = nodes.clone();
        }
        let d = super::dir(&f, 1.0, &dir);
        std::fs::create_dir_all(&d).unwrap();
        std::fs::write(
            d.join("scene_focused.json"),
            serde_json::to_string(&made).unwrap(),
        )
        .unwrap();
        assert_eq!(earlier_for(&f, 1.0, &dir), Some(nodes.clone()));
        // Another step size keeps its own folder.
        assert_eq!(earlier_for(&f, 0.5, &dir), None);
        // Another dp, another path: the correction does not hold there.
        for other in [
            Flume {
                dp: Some(0.05),
                ..f.clone()
            },
            Flume {
                inlet_x: -1.5,
                ..f.clone()
            },
        ] {
            assert_eq!(earlier_for(&other, 1.0, &dir), None);
        }
        std::fs::remove_dir_all(&dir).ok();
    }
}
