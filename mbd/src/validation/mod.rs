//! Validation of the graph against analytic references (hinge, spring, prescribed motion) and of
//! the coupling contract (snapshot, reaction). Run with `--nocapture` to see the measured numbers.

mod fixture;
mod measure;

mod fixed_reaction;
mod hinge_drift;
mod hinge_frequency;
mod hinge_gravity;
mod hinge_reaction;
mod hinge_static;
mod hinge_sweep;
mod initial_velocity;
mod mooring_frequency;
mod plugin_rules;
mod prescribed_motion;
mod snapshot_replay;
