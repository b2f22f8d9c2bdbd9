//! Velocity-profile gauges: profiles along a vertical line at chosen times, or at the time an
//! elevation gauge peaks (the crest of a focused group), written once at the end of a run.

use crate::scene::Gauge;
use sph_core::profile::{ProfilePoint, VelocityProfile};
use sph_core::{Grid, Model, Particles};
use std::io::Write;
use std::path::Path;

pub const HEADER: &str = "time_s,z_m,u_m_s,v_m_s,w_m_s,shepard";

/// One profile gauge's captures: (time, why, points).
#[derive(Clone, Debug, Default)]
pub struct Recorder {
    pub name: String,
    line: Option<VelocityProfile>,
    times: Vec<f64>,
    next: usize,
    /// Index of the elevation gauge among the scene's gauges and its highest sample so far.
    at_max_of: Option<usize>,
    best: f64,
    pub at_times: Vec<(f64, Vec<ProfilePoint>)>,
    pub at_max: Option<(f64, f64, Vec<ProfilePoint>)>,
}

impl Recorder {
    /// One recorder per profile gauge of the scene, in order.
    pub fn for_scene(gauges: &[Gauge], dp: f64) -> Vec<Recorder> {
        gauges
            .iter()
            .filter_map(|g| match g {
                Gauge::Profile {
                    name,
                    x,
                    y,
                    z_min,
                    z_max,
                    dz,
                    times,
                    at_max_of,
                } => Some(Recorder {
                    name: name.clone(),
                    line: Some(VelocityProfile {
                        x: *x,
                        y: *y,
                        z_min: *z_min,
                        z_max: *z_max,
                        dz: dz.unwrap_or(0.5 * dp),
                    }),
                    times: times.clone(),
                    at_max_of: at_max_of
                        .as_ref()
                        .and_then(|n| gauges.iter().position(|e| e.name() == n)),
                    best: f64::NEG_INFINITY,
                    ..Default::default()
                }),
                _ => None,
            })
            .collect()
    }

    /// Called at each gauge sample with the rows of all gauges (scene order).
    pub fn sample(
        &mut self,
        time: f64,
        rows: &[Vec<f64>],
        model: &Model,
        grid: &Grid,
        p: &Particles,
    ) {
        let Some(line) = self.line else { return };
        while self.next < self.times.len() && time >= self.times[self.next] - 1e-9 {
            self.at_times.push((time, line.sample(model, grid, p)));
            self.next += 1;
        }
        if let Some(eta) = self.at_max_of.and_then(|i| rows[i].first().copied()) {
            if eta > self.best {
                self.best = eta;
                self.at_max = Some((time, eta, line.sample(model, grid, p)));
            }
        }
    }

    /// gauges/NAME_profile.csv: every capture, the at-maximum one last (its elevation in a
    /// comment line).
    pub fn write(&self, dir: &Path) -> std::io::Result<()> {
        let path = dir
            .join("gauges")
            .join(format!("{}_profile.csv", self.name));
        let mut f = std::io::BufWriter::new(std::fs::File::create(path)?);
        writeln!(f, "{HEADER}")?;
        let row = |f: &mut dyn Write, t: f64, q: &ProfilePoint| {
            let v = q.velocity;
            writeln!(
                f,
                "{t:.6},{:.6},{:.6e},{:.6e},{:.6e},{:.4}",
                q.z, v[0], v[1], v[2], q.shepard
            )
        };
        for (t, pts) in &self.at_times {
            for q in pts {
                row(&mut f, *t, q)?;
            }
        }
        if let Some((t, eta, pts)) = &self.at_max {
            writeln!(
                f,
                "# at the maximum elevation {eta:.6} m of the gauge, t = {t:.6} s"
            )?;
            for q in pts {
                row(&mut f, *t, q)?;
            }
        }
        f.flush()
    }
}
