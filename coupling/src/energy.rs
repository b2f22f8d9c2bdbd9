//! The energy watch: energy made where the fluid and a body meet, to stop an unstable coupling.
//!
//! An explicit fluid–body coupling is only conditionally stable: a body light against the
//! water it must push (its added mass), or a spring too stiff for dt, gains energy each step
//! from a phase lag of the loads. What it gains is made at the interface: each fluid–body pair
//! force a_ab does work m a_ab·v_a on the body particle and m a_ab·(−v_b) on the fluid
//! particle, and their sum m a_ab·(v_a − v_b) is energy that neither side gave up. Over a stable
//! run it stays within the small elastic energy of the water compressed against the body, and
//! falls by the viscous work at the interface; an unstable coupling makes it grow without
//! bound. Water that moves on its own (a collapsing column, an inflow, sloshing) puts nothing
//! into this sum unless it is at a body, so it never trips the watch, and energy entering
//! through an open boundary needs no book of its own.

use serde::{Deserialize, Serialize};

/// Watches, for each body, the energy made at its interface with the fluid since its lowest
/// point so far.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EnergyWatch {
    /// Steps between checks (the books are kept every step; a check costs nothing).
    pub every: u64,
    /// The run stops when a body's gain exceeds its tolerance (J; J/m in 2-D).
    #[serde(default)]
    pub tolerances: Vec<f64>,
    /// Bodies that cannot go unstable (fixed, prescribed) are not judged.
    #[serde(default)]
    pub watched: Vec<bool>,
    pub enabled: bool,
    /// ∫ m Σ a_ab·(v_a − v_b) dt over each body's particles since the start (J).
    #[serde(default)]
    pub made: Vec<f64>,
    /// The lowest value of `made` so far: viscous work at the interface lowers it, and energy
    /// made after is judged from there.
    #[serde(default)]
    pub lowest: Vec<f64>,
    /// The largest gain seen so far of each body (J), for the summary.
    #[serde(default)]
    pub peaks: Vec<f64>,
    #[serde(default)]
    steps: u64,
}

/// A body whose interface made more energy than its tolerance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Excess {
    pub body: usize,
    pub gain: f64,
    pub tolerance: f64,
}

impl EnergyWatch {
    /// A watch over bodies with these tolerances; `watched[k]` false for bodies not judged.
    pub fn new(every: u64, tolerances: Vec<f64>, watched: Vec<bool>, enabled: bool) -> Self {
        let n = tolerances.len();
        EnergyWatch {
            every: every.max(1),
            tolerances,
            enabled: enabled && watched.iter().any(|&w| w),
            watched,
            made: vec![0.0; n],
            lowest: vec![0.0; n],
            peaks: vec![0.0; n],
            steps: 0,
        }
    }

    /// Takes the books of a saved watch, keeping this scene's tolerances. A watch saved before
    /// the books were kept per body restarts them at zero.
    pub fn resume_from(&mut self, saved: &EnergyWatch) {
        let n = self.tolerances.len();
        if [&saved.made, &saved.lowest, &saved.peaks]
            .iter()
            .all(|v| v.len() == n)
        {
            self.made.clone_from(&saved.made);
            self.lowest.clone_from(&saved.lowest);
            self.peaks.clone_from(&saved.peaks);
            self.steps = saved.steps;
        }
    }

    /// Books one accepted step's energy made at each body's interface (J) and, on the steps
    /// the watch looks at, returns the first body whose gain exceeds its tolerance.
    pub fn book(&mut self, made: &[f64]) -> Option<Excess> {
        self.steps += 1;
        if !self.enabled {
            return None;
        }
        for (k, &e) in made.iter().enumerate().take(self.made.len()) {
            self.made[k] += e;
            self.lowest[k] = self.lowest[k].min(self.made[k]);
        }
        let mut excess = None;
        for k in 0..self.made.len() {
            if !self.watched[k] {
                continue;
            }
            let gain = self.made[k] - self.lowest[k];
            self.peaks[k] = self.peaks[k].max(gain);
            if excess.is_none() && gain > self.tolerances[k] {
                excess = Some(Excess {
                    body: k,
                    gain,
                    tolerance: self.tolerances[k],
                });
            }
        }
        excess.filter(|_| self.steps.is_multiple_of(self.every))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn judges_the_rise_above_the_lowest_point_of_watched_bodies_only() {
        let mut w = EnergyWatch::new(1, vec![1.0, 1.0], vec![true, false], true);
        // Viscous work first lowers the books; the rise after is what counts.
        assert_eq!(w.book(&[-5.0, 100.0]), None);
        assert_eq!(w.book(&[0.9, 0.0]), None);
        let e = w
            .book(&[0.2, 0.0])
            .expect("1.1 J made above the lowest point");
        assert_eq!(e.body, 0);
        assert!((e.gain - 1.1).abs() < 1e-12);
    }

    #[test]
    fn off_when_no_body_can_go_unstable() {
        let mut w = EnergyWatch::new(1, vec![1.0], vec![false], true);
        assert!(!w.enabled);
        assert_eq!(w.book(&[10.0]), None);
    }

    #[test]
    fn an_old_watch_restarts_its_books() {
        let old: EnergyWatch = serde_json::from_str(
            r#"{"every":10,"tolerance":0.1,"enabled":true,"start":3.0,"work_in":0.0,"max_gain":0.0}"#,
        )
        .unwrap();
        let mut fresh = EnergyWatch::new(1, vec![1.0], vec![true], true);
        fresh.resume_from(&old);
        assert_eq!(fresh.made, vec![0.0]);
    }
}
