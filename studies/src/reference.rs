//! Analytic reference loads for the paper's groups on its cylinder (the `waves` crate), the
//! yardsticks the SPH peak force is read against.
//!
//! - MacCamy–Fuchs (1954), linear: each component's diffraction force, superposed.
//! - MacCamy–Fuchs inertia with second-order kinematics: Morison's inertia term with the
//!   coefficient MacCamy–Fuchs gives at the peak wavenumber, C_M = 4/(π (k_p a)² |H₁′(k_p a)|)
//!   (about 2 for k_p a ≈ 0.2), driven by the second-order (Sharma–Dean) group and integrated
//!   to the instantaneous surface. This is the standard engineering estimate for a slender
//!   cylinder in a steep non-breaking group; it has no drag and no slamming.
//! - The same with drag (C_D = 1), the upper end of what quasi-static loads give.

use waves::loads::{Cylinder, MacCamyFuchs, Morison};
use waves::{FocusedGroup, Order, PaperCase, WaveModel};

/// Water density of the paper's flume (kg/m³), for every analytic load here.
pub(crate) const RHO: f64 = 1000.0;

/// Peak forces (N) over the focus window, and the time series of the second-order estimate.
#[derive(Clone, Debug, PartialEq)]
pub struct Reference {
    pub mf_linear: f64,
    pub mf_second: f64,
    pub with_drag: f64,
    /// The inertia coefficient used (MacCamy–Fuchs at k_p a).
    pub cm: f64,
    /// Second-order crest at the focus (m).
    pub crest: f64,
    /// (t, F) of the second-order estimate, t = 0 at the linear focus.
    pub series: Vec<(f64, f64)>,
    /// (t, η) of the second-order group at the focal gauge.
    pub eta: Vec<(f64, f64)>,
    /// (t, F) of the second-order estimate's part above the still-water level (zero while
    /// the surface at the axis is below it).
    pub above_swl: Vec<(f64, f64)>,
    /// (u, z from still water) along x = 0 at the profile time, if one was asked for.
    pub profile: Vec<(f64, f64)>,
}

/// The equivalent inertia coefficient of MacCamy–Fuchs for wavenumber k, depth h, radius a:
/// its force amplitude over the Froude–Krylov-type Morison amplitude ρπa²gA tanh kh.
pub fn mf_inertia_coefficient(k: f64, depth: f64, radius: f64) -> f64 {
    let mf = MacCamyFuchs::new(RHO).expect("positive density");
    let f = mf.transfer(k, depth, radius).force;
    f / (RHO * std::f64::consts::PI * radius * radius * waves::GRAVITY * (k * depth).tanh())
}

/// References for `case` on the paper's cylinder over t ∈ [t0, t1] (s from the focus), and
/// the velocity profile at `profile_t` when given.
pub fn reference(case: PaperCase, t0: f64, t1: f64, profile_t: Option<f64>) -> Reference {
    let cyl = Cylinder::PAPER;
    let depth = PaperCase::DEPTH;
    let kp = waves::dispersion::wavenumber_from_period(case.peak_period(), depth, waves::GRAVITY);
    let cm = mf_inertia_coefficient(kp, depth, cyl.radius());
    let lin = case
        .group()
        .components(64)
        .order(Order::Linear)
        .build()
        .expect("paper groups build");
    let sec = case
        .group()
        .components(64)
        .build()
        .expect("paper groups build");
    let mf = MacCamyFuchs::new(RHO).expect("positive density");
    let inertia = Morison::new(RHO, cm, 0.0).expect("valid coefficients");
    let drag = Morison::new(RHO, cm, 1.0).expect("valid coefficients");
    let above = inertia.clone().with_bottom(0.0).expect("finite");
    let mut r = Reference {
        mf_linear: f64::NEG_INFINITY,
        mf_second: f64::NEG_INFINITY,
        with_drag: f64::NEG_INFINITY,
        cm,
        crest: f64::NEG_INFINITY,
        series: vec![],
        eta: vec![],
        above_swl: vec![],
        profile: profile_t.map_or(vec![], |t| velocity_profile(&sec, t)),
    };
    let n = ((t1 - t0) / 0.005).ceil().max(1.0) as usize;
    for i in 0..=n {
        let t = t0 + (t1 - t0) * i as f64 / n as f64;
        r.mf_linear = r.mf_linear.max(mf.spectral(lin.spectral(), &cyl, t).0[0]);
        let f2 = inertia.load(&sec, &cyl, t).force[0];
        r.mf_second = r.mf_second.max(f2);
        r.with_drag = r.with_drag.max(drag.load(&sec, &cyl, t).force[0]);
        let eta = sec.elevation(0.0, 0.0, t);
        r.crest = r.crest.max(eta);
        r.series.push((t, f2));
        r.eta.push((t, eta));
        r.above_swl.push((t, above.load(&sec, &cyl, t).force[0]));
    }
    r
}

/// The group's horizontal velocity at x = 0 (the focal gauge line, away from the cylinder) at
/// time t from the focus: (u, z from still water) from the bed to the surface.
fn velocity_profile(group: &FocusedGroup, t: f64) -> Vec<(f64, f64)> {
    let top = group.elevation(0.0, 0.0, t);
    let depth = PaperCase::DEPTH;
    (0..=60)
        .map(|i| {
            let z = -depth + (top + depth) * i as f64 / 60.0;
            (group.velocity(0.0, 0.0, z, t)[0], z)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Small ka: MacCamy–Fuchs reduces to Morison inertia with C_M = 2 (MacCamy and Fuchs
    /// 1954; the long-wave limit of |H₁′(ka)| ≈ 2/(π (ka)²)).
    #[test]
    fn inertia_coefficient_limits() {
        let cm = mf_inertia_coefficient(0.01 / 0.0825, 1.0, 0.0825);
        assert!((cm - 2.0).abs() < 1e-3, "{cm}");
        // Near the paper's k_p a ≈ 0.2 it stays close to 2; by ka = 1 (D/L ≈ 0.3)
        // diffraction has lowered it well below.
        let mid = mf_inertia_coefficient(0.2 / 0.0825, 1.0, 0.0825);
        let big = mf_inertia_coefficient(1.0 / 0.0825, 1.0, 0.0825);
        assert!((mid - 2.0).abs() < 0.1 && big < 1.6, "{mid} {big}");
    }

    /// The second-order estimate exceeds linear diffraction (a higher, sharper crest and the
    /// wetted length above still water), drag adds more, and the crest exceeds A.
    #[test]
    fn ordering_for_the_paper_groups() {
        for c in [PaperCase::T12NB3, PaperCase::T14BR2] {
            let r = reference(c, -1.0, 1.0, Some(0.0));
            assert_eq!(r.profile.len(), 61);
            assert!(
                r.mf_second > r.mf_linear && r.with_drag > r.mf_second,
                "{r:?}"
            );
            assert!(r.crest > c.amplitude(), "{c}: crest {}", r.crest);
        }
    }
}
