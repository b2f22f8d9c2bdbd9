//! The body types shipped with the crate, each an [`Element`](crate::Element) in its own file.

mod fixed;
mod free;
mod hinge;
mod mooring;
mod prescribed;

pub use fixed::Fixed;
pub use free::Free;
pub use hinge::{Hinge, SpringModel};
pub use mooring::Mooring;
pub use prescribed::{Motion, Prescribed, Sinusoid, Twist};

use crate::error::MbdError;
use crate::math::DVec3;

/// Checks shared by elements' parameters.
pub(crate) fn check_finite_vec(name: &str, what: &str, v: DVec3) -> Result<(), MbdError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(invalid(name, format!("{what} {v:?} is not finite")))
    }
}

pub(crate) fn check_non_negative(name: &str, what: &str, x: f64) -> Result<(), MbdError> {
    if x.is_finite() && x >= 0.0 {
        Ok(())
    } else {
        Err(invalid(
            name,
            format!("{what} {x} must be finite and not negative"),
        ))
    }
}

pub(crate) fn unit(name: &str, what: &str, v: DVec3) -> Result<DVec3, MbdError> {
    check_finite_vec(name, what, v)?;
    v.try_normalize()
        .ok_or_else(|| invalid(name, format!("{what} must not be zero")))
}

fn invalid(name: &str, what: String) -> MbdError {
    MbdError::InvalidElement {
        name: name.to_owned(),
        what,
    }
}
