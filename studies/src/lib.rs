//! # studies
//!
//! What finished runs say: comparisons with published data and with wave theory (`compare*`,
//! `wave_analysis`), body load bands and force plots, amplitude spectra, and the studies that
//! run a scene several times and read the runs together (the paper's cylinder cases, the
//! focusing of a wave group, resolution against cost). It reads the outputs of `scenarios`
//! runs and never steps the solver itself.

// Index loops over vector components read like the equations they implement.
#![allow(clippy::needless_range_loop)]

pub mod body_bands;
pub mod body_plot;
pub mod compare;
pub mod compare_pair;
pub mod compare_waves;
pub mod plot;
pub mod wave_analysis;

// The studies: several runs and what they say together.
pub mod cylinder;
pub mod cylinder_focus;
pub mod cylinder_report;
pub mod cylinder_table;
pub mod flume;
pub mod focus;
pub mod load_cycle;
pub mod measured_load;
pub mod reference;
pub mod resolution;
pub mod spectrum;
pub mod waterline;
