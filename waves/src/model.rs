//! The one interface every wave model offers to the rest of Spindrift.

use std::sync::Arc;

/// A wave field: free-surface elevation and fluid kinematics at any point and time.
///
/// Object-safe and `Send + Sync` so that a scene can hold a `Box<dyn WaveModel>` and an
/// SPH inlet can query it from many threads. Coordinates follow the crate conventions:
/// z = 0 at the still-water level, bed at z = −[`depth`](WaveModel::depth).
///
/// Kinematics are only physical for −h ≤ z ≤ η(x, y, t). Above the instantaneous surface a
/// model returns its profile continued by its stretching rule (it does not return zero),
/// so the caller decides what "outside the water" means; below the bed z is clamped to −h.
pub trait WaveModel: Send + Sync {
    /// Water depth h (m); the bed is at z = −h.
    fn depth(&self) -> f64;

    /// Free-surface elevation η (m) above the still-water level.
    fn elevation(&self, x: f64, y: f64, t: f64) -> f64;

    /// Fluid velocity [u, v, w] (m/s).
    fn velocity(&self, x: f64, y: f64, z: f64, t: f64) -> [f64; 3];

    /// Local (Eulerian) acceleration ∂u/∂t at a fixed point (m/s²), the term the Morison
    /// inertia force uses.
    ///
    /// The default is a central difference of [`velocity`](WaveModel::velocity) with
    /// Δt = 1e-4 s: truncation error ≈ (ωΔt)²/6 ≈ 1e-7 relative for ω ≈ 5 rad/s, round-off
    /// ≈ 1e-12 m/s². Models with closed forms override it.
    fn acceleration(&self, x: f64, y: f64, z: f64, t: f64) -> [f64; 3] {
        const DT: f64 = 1e-4;
        let a = self.velocity(x, y, z, t + DT);
        let b = self.velocity(x, y, z, t - DT);
        [
            (a[0] - b[0]) / (2.0 * DT),
            (a[1] - b[1]) / (2.0 * DT),
            (a[2] - b[2]) / (2.0 * DT),
        ]
    }

    /// False when the field is the same at every y (a long-crested wave heading along x),
    /// bit for bit: an SPH inlet across a periodic width then evaluates one buffer row per
    /// height and copies it across. The default assumes it may vary.
    fn varies_along_y(&self) -> bool {
        true
    }

    /// The field as a flat sum of long-crested modes ([`crate::modes`]), for a consumer
    /// that evaluates it itself; None for a model that is not one (the default).
    fn modes(&self) -> Option<crate::modes::Modes> {
        None
    }
}

// Forwarding impls so callers can hand over references and shared pointers without
// wrapping them; this keeps `&dyn WaveModel`, `Box<dyn ..>` and `Arc<dyn ..>` interchangeable.
macro_rules! forward_wave_model {
    ($($ptr:ty),*) => {$(
        impl<T: WaveModel + ?Sized> WaveModel for $ptr {
            fn depth(&self) -> f64 {
                (**self).depth()
            }
            fn elevation(&self, x: f64, y: f64, t: f64) -> f64 {
                (**self).elevation(x, y, t)
            }
            fn velocity(&self, x: f64, y: f64, z: f64, t: f64) -> [f64; 3] {
                (**self).velocity(x, y, z, t)
            }
            fn acceleration(&self, x: f64, y: f64, z: f64, t: f64) -> [f64; 3] {
                (**self).acceleration(x, y, z, t)
            }
            fn varies_along_y(&self) -> bool {
                (**self).varies_along_y()
            }
            fn modes(&self) -> Option<crate::modes::Modes> {
                (**self).modes()
            }
        }
    )*};
}

forward_wave_model!(&T, Box<T>, Arc<T>);
