//! Which backend computes a built scene: its `physics.backend` (the command line's `--backend`
//! writes it). `gpu` on a scene the device does not run yet, or on a machine with no adapter,
//! is refused naming the field and why; it never falls back to the CPU. `auto` takes the device
//! only where a hardware GPU is present and the scene is one it runs, and says why otherwise.

use crate::build::Built;
use crate::scene::BackendKind;
use crate::validate::SceneError;
use sph_core::{Compute, Cpu};

/// The backend for `built`, and for `auto`, a note of what was chosen and why.
pub fn compute(built: &Built) -> Result<(Box<dyn Compute>, Option<String>), SceneError> {
    let (model, open) = (&built.model, built.open.as_ref());
    let refuse = |allowed: String| SceneError::Range {
        field: "physics.backend".into(),
        value: "\"gpu\"".into(),
        allowed,
    };
    match built.scene.physics.backend {
        BackendKind::Cpu => Ok((Box::new(Cpu::new(model)), None)),
        BackendKind::Gpu => {
            let dev = gpu::Device::open(None)
                .map_err(|e| refuse(format!("\"cpu\" on this machine: {e}")))?;
            let g = gpu::Gpu::new(dev, model, open).map_err(|e| match e {
                gpu::GpuError::Unsupported(f) => refuse(format!(
                    "\"cpu\" for this scene: the GPU backend does not run {f} yet"
                )),
                e => refuse(format!("\"cpu\" on this machine: {e}")),
            })?;
            Ok((Box::new(g), None))
        }
        BackendKind::Auto => {
            let cpu = |why: String| -> Result<(Box<dyn Compute>, Option<String>), SceneError> {
                Ok((
                    Box::new(Cpu::new(model)),
                    Some(format!("auto chose the CPU: {why}")),
                ))
            };
            if let Some(f) = gpu::unsupported(model, open) {
                return cpu(format!("the GPU backend does not run {f} yet"));
            }
            let dev = match gpu::Device::open(None) {
                Ok(d) => d,
                Err(e) => return cpu(e.to_string()),
            };
            if !dev.is_hardware() {
                return cpu(format!(
                    "the only adapter, {}, emulates a GPU on the CPU (slower than the CPU backend)",
                    dev.describe()
                ));
            }
            let g = gpu::Gpu::new(dev, model, open).map_err(|e| refuse(e.to_string()))?;
            Ok((Box::new(g), Some("auto chose the GPU".into())))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn built(backend: BackendKind, scene: &str, dp: f64) -> Built {
        let mut s = crate::builtin::resolve(scene).unwrap();
        s.physics.backend = backend;
        crate::build::build(&s, Some(dp)).unwrap()
    }

    /// `auto` says what it chose and why: the CPU where there is no hardware GPU (here or in
    /// CI, lavapipe at most) or the scene has a feature the device does not run, else the GPU.
    #[test]
    fn auto_names_its_choice() {
        let (c, note) = compute(&built(BackendKind::Auto, "dambreak-2d", 0.1)).unwrap();
        let note = note.expect("auto leaves a note");
        if note.starts_with("auto chose the CPU") {
            assert!(c.describe().starts_with("cpu"), "{}", c.describe());
        } else {
            assert!(c.describe().starts_with("gpu"), "{note}: {}", c.describe());
        }
        let mut s = crate::builtin::resolve("waves-regular-2d").unwrap();
        s.physics.backend = BackendKind::Auto;
        s.damping = vec![s.damping[0].clone(); 9];
        let (c, note) = compute(&crate::build::build(&s, Some(0.05)).unwrap()).unwrap();
        assert!(c.describe().starts_with("cpu"));
        let note = note.unwrap();
        assert!(
            note.contains("does not run more than 8 damping zones"),
            "{note}"
        );
        // The wall law is CPU-only: `auto` says so, `gpu` refuses naming the setting.
        let mut s = crate::builtin::resolve("dambreak-lobovsky-2d").unwrap();
        s.physics.mdbc_slip = crate::scene::Slip::WallLaw;
        for backend in [BackendKind::Auto, BackendKind::Gpu] {
            s.physics.backend = backend;
            let built = crate::build::build(&s, Some(0.02)).unwrap();
            let said = match compute(&built) {
                Ok((_, note)) => note.unwrap(),
                Err(e) => e.to_string(),
            };
            assert!(
                said.contains("the wall law") || said.contains("on this machine"),
                "{backend:?}: {said}"
            );
        }
    }

    /// `cpu` is the CPU backend, with no note.
    #[test]
    fn cpu_is_the_cpu() {
        let (c, note) = compute(&built(BackendKind::Cpu, "dambreak-2d", 0.1)).unwrap();
        assert!(c.describe().starts_with("cpu") && note.is_none());
    }
}
