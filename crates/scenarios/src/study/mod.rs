//! Studies: several runs of a scene and what they say together (resolution against cost;
//! the paper's cylinder cases; force spectra).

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
