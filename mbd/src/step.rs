//! Advancing a graph by one step.

use crate::context::{AfterStep, BeforeStep};
use crate::data::{Core, SubstepStart};
use crate::element::Element;
use crate::error::MbdError;
use crate::graph::BodyGraph;
use crate::view::GraphView;
use crate::wrench::Wrench;

impl BodyGraph {
    /// Advances every body by `dt` under the wrenches set since the last step, the elements'
    /// loads and gravity; then clears the wrenches.
    ///
    /// The step is taken as [`GraphConfig::substeps`](crate::GraphConfig::substeps) equal rapier steps. The caller's wrenches
    /// are held over all of them, so each acts for exactly `dt`; the elements' laws are evaluated
    /// again at the start of each substep.
    pub fn step(&mut self, dt: f64) -> Result<(), MbdError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(MbdError::InvalidTimeStep(dt));
        }
        let core = &mut self.core;
        if let Some(i) = core.pending.iter().position(|w| !w.is_finite()) {
            return Err(MbdError::NonFiniteLoad {
                body: core.bodies[i].name.clone(),
            });
        }
        let n = core.config.substeps.max(1);
        let h = dt / n as f64;
        let t0 = core.time;
        core.sum.fill(Wrench::ZERO);
        for i in 0..n {
            let end = if i + 1 == n {
                t0 + dt
            } else {
                t0 + (i + 1) as f64 * h
            };
            core.substep(&self.elements, t0 + i as f64 * h, end)?;
        }
        let inv_n = 1.0 / n as f64;
        for (a, s) in core.applied.iter_mut().zip(&core.sum) {
            *a = Wrench::new(s.force * inv_n, s.torque * inv_n);
        }
        core.pending.fill(Wrench::ZERO);
        core.steps += 1;
        Ok(())
    }
}

impl Core {
    /// One rapier step from `start` to `end`.
    ///
    /// Why the graph substeps itself instead of leaving it to rapier's `num_solver_iterations`:
    /// rapier holds a body's force constant over its internal substeps, and a force that depends
    /// on the state (a spring) held that way over n substeps is not symplectic: an undamped
    /// spring gains amplitude at a rate of ω²·dt·(n − 1)/(4n) per unit time (measured: +60% over
    /// 100 periods of the paper's hinge). Re-evaluating the elements' laws every substep makes
    /// them symplectic Euler at the substep.
    fn substep(
        &mut self,
        elements: &[Box<dyn Element>],
        start: f64,
        end: f64,
    ) -> Result<(), MbdError> {
        let h = end - start;
        self.scratch.copy_from_slice(&self.pending);
        self.kinematic.fill(None);
        self.run_before_step(elements, start, h);
        if let Some(i) = self.scratch.iter().position(|w| !w.is_finite()) {
            return Err(MbdError::NonFiniteLoad {
                body: self.bodies[i].name.clone(),
            });
        }
        self.apply_loads();
        self.step_world(h);
        self.time = end;
        self.last_h = h;
        self.check_quarantine(end)?;
        self.kinematic.fill(None);
        self.run_after_step(elements, end, h);
        self.apply_after_step_velocities();
        Ok(())
    }

    /// The elements' laws at the substep's start: their loads into `scratch`, kinematic
    /// velocities into `kinematic`.
    #[inline]
    fn run_before_step(&mut self, elements: &[Box<dyn Element>], start: f64, h: f64) {
        let view = GraphView {
            bodies: &self.bodies,
            world: &self.world,
            applied: &self.applied,
            last: &self.last,
            gravity: self.config.gravity,
            time: start,
            substep_dt: self.last_h,
        };
        let mut ctx = BeforeStep {
            view,
            dt: h,
            loads: &mut self.scratch,
            kinematic: &mut self.kinematic,
        };
        for e in elements {
            e.before_step(&mut ctx);
        }
    }

    /// Hands the substep's loads (dynamic bodies) or velocities (kinematic ones) to rapier,
    /// recording each body's start and adding its load to the step's sum.
    #[inline]
    fn apply_loads(&mut self) {
        for (i, b) in self.bodies.iter().enumerate() {
            let rb = &mut self.world.bodies[b.handle];
            self.last[i] = SubstepStart::of(rb, self.scratch[i]);
            // Rapier's user forces persist until reset: reset every substep so each load acts
            // over exactly the time it was given for.
            rb.reset_forces(false);
            rb.reset_torques(false);
            if rb.is_dynamic() {
                rb.add_force(self.scratch[i].force, true);
                rb.add_torque(self.scratch[i].torque, true);
            } else if let (true, Some((v, w))) = (rb.is_kinematic(), self.kinematic[i]) {
                rb.set_linvel(v, true);
                rb.set_angvel(w, true);
            }
            self.sum[i] += self.scratch[i];
        }
    }

    /// One rapier pipeline step of `h`, one solver iteration (the graph substeps itself).
    #[inline]
    fn step_world(&mut self, h: f64) {
        self.params.dt = h;
        self.params.num_solver_iterations = 1;
        let w = &mut self.world;
        self.pipeline.step(
            self.config.gravity,
            &self.params,
            &mut w.islands,
            &mut w.broad_phase,
            &mut w.narrow_phase,
            &mut w.bodies,
            &mut w.colliders,
            &mut w.impulse_joints,
            &mut w.multibody_joints,
            &mut w.soft_bodies,
            &mut self.ccd,
            &(),
            &(),
        );
    }

    /// Fails with the bodies rapier quarantined (non-finite state) during the step to `end`.
    #[inline]
    fn check_quarantine(&self, end: f64) -> Result<(), MbdError> {
        let quarantined = self.pipeline.quarantine().bodies();
        if !quarantined.is_empty() {
            let bodies = self
                .bodies
                .iter()
                .filter(|b| quarantined.contains(&b.handle))
                .map(|b| b.name.clone())
                .collect();
            return Err(MbdError::Diverged { time: end, bodies });
        }
        Ok(())
    }

    /// The elements' updates after the substep ending at `end`; kinematic velocities they set
    /// go into `kinematic`.
    #[inline]
    fn run_after_step(&mut self, elements: &[Box<dyn Element>], end: f64, h: f64) {
        let view = GraphView {
            bodies: &self.bodies,
            world: &self.world,
            applied: &self.applied,
            last: &self.last,
            gravity: self.config.gravity,
            time: end,
            substep_dt: h,
        };
        let mut ctx = AfterStep {
            view,
            kinematic: &mut self.kinematic,
        };
        for e in elements {
            e.after_step(&mut ctx);
        }
    }

    /// Sets on kinematic bodies the velocities the elements gave after the substep.
    #[inline]
    fn apply_after_step_velocities(&mut self) {
        for (i, b) in self.bodies.iter().enumerate() {
            if let Some((v, w)) = self.kinematic[i] {
                let rb = &mut self.world.bodies[b.handle];
                if rb.is_kinematic() {
                    rb.set_linvel(v, true);
                    rb.set_angvel(w, true);
                }
            }
        }
    }
}
