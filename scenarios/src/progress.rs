//! Progress: a bar with simulated time, steps, particles and ETA on a terminal; a plain line
//! every 10 s otherwise (logs, CI).

use crate::observe::{Ended, Observer, Progressed};
use crate::simulation::Simulation;
use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::time::Instant;

pub struct Progress {
    bar: Option<ProgressBar>,
    last_line: Instant,
}

impl Default for Progress {
    fn default() -> Self {
        Self::new()
    }
}

impl Progress {
    pub fn new() -> Self {
        let tty = std::io::stderr().is_terminal();
        let bar = tty.then(|| {
            let b = ProgressBar::new(1000);
            b.set_style(
                ProgressStyle::with_template("{bar:30} {msg} ETA {eta}").expect("valid template"),
            );
            b
        });
        Progress {
            bar,
            last_line: Instant::now(),
        }
    }
}

impl Observer for Progress {
    fn stepped(&mut self, sim: &Simulation, p: &Progressed) {
        let s = sim.state();
        let (t, step, n, end) = (s.time, s.step, s.particles.len(), p.end);
        let frac = ((t - p.start) / (end - p.start)).clamp(0.0, 1.0);
        let rate = p.particle_steps as f64 / p.wall_s.max(1e-9);
        if let Some(b) = &self.bar {
            b.set_position((frac * 1000.0) as u64);
            b.set_message(format!(
                "t = {t:.4}/{end:.3} s, step {step}, {n} particles, {rate:.3e} particle-steps/s"
            ));
        } else if self.last_line.elapsed().as_secs_f64() >= 10.0 {
            self.last_line = Instant::now();
            let eta = if frac > 0.0 {
                p.wall_s * (1.0 - frac) / frac
            } else {
                f64::NAN
            };
            eprintln!(
                "t = {t:.4}/{end:.3} s, step {step}, {n} particles, {rate:.3e} particle-steps/s, \
                 ETA {eta:.0} s"
            );
        }
    }

    fn ended(&mut self, _end: &Ended) -> Vec<String> {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
        vec![]
    }
}
