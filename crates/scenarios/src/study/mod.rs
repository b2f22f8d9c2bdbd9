//! Studies: several runs of a scene and what they say together (resolution against cost;
//! force spectra).

pub mod resolution;
pub mod spectrum;
