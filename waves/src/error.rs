//! The error of a wave model's constructor.

use std::fmt;

/// A wave model refused its parameters. The message names the parameter, its value and
/// what would have been accepted, so a scene-file error can be traced without a debugger.
#[derive(Debug, Clone, PartialEq)]
pub struct WaveError {
    /// Parameter name as the constructor calls it.
    pub name: &'static str,
    /// The value that was given.
    pub value: f64,
    /// What the parameter must satisfy, in words ("> 0", "strictly increasing").
    pub expected: &'static str,
}

impl WaveError {
    pub(crate) fn new(name: &'static str, value: f64, expected: &'static str) -> Self {
        Self {
            name,
            value,
            expected,
        }
    }
}

impl fmt::Display for WaveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "invalid wave parameter `{}` = {}: must be {}",
            self.name, self.value, self.expected
        )
    }
}

impl std::error::Error for WaveError {}

/// Accepts finite values strictly above zero.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, WaveError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(WaveError::new(name, value, "finite and > 0"))
    }
}

/// Accepts finite values.
pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64, WaveError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(WaveError::new(name, value, "finite"))
    }
}
