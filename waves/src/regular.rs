//! Regular (monochromatic) waves: linear Airy theory and Stokes second order.
//!
//! With ψ = k(x cos β + y sin β) − ωt + φ and a = H/2 (H the first-order height, which is
//! also the crest-to-trough height at second order):
//!
//! - η = a cos ψ + B₂ cos 2ψ, B₂ = (k a²/4) cosh(kh)(2 + cosh 2kh)/sinh³(kh);
//! - u = aω cosh(k(z+h))/sinh(kh) cos ψ + (3/4) a² ω k cosh(2k(z+h))/sinh⁴(kh) cos 2ψ;
//! - w = aω sinh(k(z+h))/sinh(kh) sin ψ + (3/4) a² ω k sinh(2k(z+h))/sinh⁴(kh) sin 2ψ.
//!
//! Source: Dean & Dalrymple (1991), *Water Wave Mechanics for Engineers and Scientists*,
//! §11.2 (written there with H²/16 and 3H²/16). This is Stokes' first definition of the
//! celerity (zero mean Eulerian velocity) with zero mean surface level; no return current
//! and no set-down are included. The dispersion relation is the linear one (the frequency
//! correction appears only at third order).
//!
//! Validity: second order needs the Ursell number H L²/h³ well below ~26 and
//! B₂/a < 1/4 (beyond that the second harmonic puts a bump in the trough);
//! [`RegularWave::ursell_number`] and [`RegularWave::second_harmonic_ratio`] report both.

use crate::dispersion;
use crate::error::{finite, positive, WaveError};
use crate::model::WaveModel;
use crate::profile::{cosh_ratio, sinh_ratio};
use crate::stretching::{Mapped, Stretching};
use crate::{Order, GRAVITY};

/// A regular wave train, linear or Stokes second order. See the module documentation for
/// the formulas. Cost per call: a handful of exponentials and one `sin_cos`.
#[derive(Debug, Clone, PartialEq)]
pub struct RegularWave {
    height: f64,
    period: f64,
    depth: f64,
    g: f64,
    order: Order,
    stretching: Stretching,
    phase: f64,
    heading: f64,
    dir: [f64; 2],
    k: f64,
    omega: f64,
    // Velocity amplitude of the first harmonic per unit cosh(k(z+h))/cosh(kh): g a k/ω.
    u1: f64,
    // Second-harmonic elevation amplitude B₂ and velocity amplitude per unit
    // cosh(2k(z+h))/cosh(2kh); both zero for linear order.
    b2: f64,
    u2: f64,
}

impl RegularWave {
    /// A linear regular wave of height `height` (m, crest to trough) and period `period`
    /// (s) in water of depth `depth` (m), travelling towards +x, crest at x = 0 at t = 0,
    /// g = [`GRAVITY`], [`Stretching::Extrapolation`].
    pub fn new(height: f64, period: f64, depth: f64) -> Result<Self, WaveError> {
        let mut w = Self {
            height: positive("height", height)?,
            period: positive("period", period)?,
            depth: positive("depth", depth)?,
            g: GRAVITY,
            order: Order::Linear,
            stretching: Stretching::default(),
            phase: 0.0,
            heading: 0.0,
            dir: [1.0, 0.0],
            k: 0.0,
            omega: 0.0,
            u1: 0.0,
            b2: 0.0,
            u2: 0.0,
        };
        w.update();
        Ok(w)
    }

    /// Same wave at second (or linear) order.
    pub fn with_order(mut self, order: Order) -> Self {
        self.order = order;
        self.update();
        self
    }

    /// Same wave with another rule above the still-water level.
    pub fn with_stretching(mut self, stretching: Stretching) -> Self {
        self.stretching = stretching;
        self
    }

    /// Phase φ (rad) added to ψ; φ = π puts a trough at x = 0, t = 0.
    pub fn with_phase(mut self, phase: f64) -> Result<Self, WaveError> {
        self.phase = finite("phase", phase)?;
        Ok(self)
    }

    /// Direction of propagation β (rad) from +x towards +y.
    pub fn with_heading(mut self, heading: f64) -> Result<Self, WaveError> {
        self.heading = finite("heading", heading)?;
        self.dir = [heading.cos(), heading.sin()];
        Ok(self)
    }

    /// Gravitational acceleration (m/s²); the wavenumber is recomputed.
    pub fn with_gravity(mut self, g: f64) -> Result<Self, WaveError> {
        self.g = positive("gravity", g)?;
        self.update();
        Ok(self)
    }

    fn update(&mut self) {
        let a = 0.5 * self.height;
        let h = self.depth;
        self.omega = std::f64::consts::TAU / self.period;
        self.k = dispersion::wavenumber(self.omega, h, self.g);
        self.u1 = self.g * a * self.k / self.omega;
        let (b2, u2) = match self.order {
            Order::Linear => (0.0, 0.0),
            Order::Second => {
                // t = e^{−2kh} rewrites cosh(kh)(2 + cosh 2kh)/sinh³kh as
                // 2(1+t)(1+4t+t²)/(1−t)³ and cosh(2kh)/sinh⁴kh as 8t(1+t²)/(1−t)⁴,
                // which stay finite in deep water where the hyperbolic forms overflow.
                let t = (-2.0 * self.k * h).exp();
                let one_minus_t = -(-2.0 * self.k * h).exp_m1();
                let asym = 2.0 * (1.0 + t) * (1.0 + 4.0 * t + t * t) / one_minus_t.powi(3);
                let c2_over_s4 = 8.0 * t * (1.0 + t * t) / one_minus_t.powi(4);
                (
                    0.25 * self.k * a * a * asym,
                    0.75 * a * a * self.omega * self.k * c2_over_s4,
                )
            }
        };
        self.b2 = b2;
        self.u2 = u2;
    }

    /// Wave height H (m).
    pub fn height(&self) -> f64 {
        self.height
    }
    /// Period T (s).
    pub fn period(&self) -> f64 {
        self.period
    }
    /// Wavenumber k (rad/m).
    pub fn wavenumber(&self) -> f64 {
        self.k
    }
    /// Angular frequency ω (rad/s).
    pub fn angular_frequency(&self) -> f64 {
        self.omega
    }
    /// Wavelength L (m).
    pub fn wavelength(&self) -> f64 {
        std::f64::consts::TAU / self.k
    }
    /// Order of the theory.
    pub fn order(&self) -> Order {
        self.order
    }
    /// Phase φ (rad).
    pub fn phase(&self) -> f64 {
        self.phase
    }
    /// Heading β (rad).
    pub fn heading(&self) -> f64 {
        self.heading
    }
    /// Gravity used (m/s²).
    pub fn gravity(&self) -> f64 {
        self.g
    }
    /// Amplitude B₂ (m) of the second harmonic of η (0 at linear order).
    pub fn second_harmonic_amplitude(&self) -> f64 {
        self.b2
    }
    /// B₂/a: above 1/4 Stokes second order shows a secondary crest in the trough.
    pub fn second_harmonic_ratio(&self) -> f64 {
        self.b2 / (0.5 * self.height)
    }
    /// Ursell number H L²/h³ (second order is meaningful well below ~26).
    pub fn ursell_number(&self) -> f64 {
        let l = self.wavelength();
        self.height * l * l / self.depth.powi(3)
    }

    /// Phase ψ at (x, y, t).
    #[inline]
    pub fn phase_at(&self, x: f64, y: f64, t: f64) -> f64 {
        self.k * (x * self.dir[0] + y * self.dir[1]) - self.omega * t + self.phase
    }

    /// Profiles (C₁, S₁, C₂, S₂): the cosh- and sinh-ratio depth factors of the first and
    /// second harmonic after stretching.
    fn profiles(&self, z: f64, eta: f64) -> [f64; 4] {
        let (k, h) = (self.k, self.depth);
        let t1 = (k * h).tanh();
        let t2 = (2.0 * k * h).tanh();
        match self.stretching.map(z, eta, h) {
            Mapped::Exact(ze) => [
                cosh_ratio(k, ze, h),
                sinh_ratio(k, ze, h),
                cosh_ratio(2.0 * k, ze, h),
                sinh_ratio(2.0 * k, ze, h),
            ],
            Mapped::HoldAtSwl => [1.0, t1, 1.0, t2],
            // d/dz of cosh(k(z+h))/cosh(kh) at 0 is k tanh kh, of sinh(..)/cosh(kh) is k.
            Mapped::ExtrapolateFromSwl(dz) => [1.0 + dz * k * t1, t1 + dz * k, 1.0, t2],
        }
    }

    fn surface(&self, psi: f64) -> f64 {
        0.5 * self.height * psi.cos() + self.b2 * (2.0 * psi).cos()
    }
}

impl WaveModel for RegularWave {
    fn depth(&self) -> f64 {
        self.depth
    }

    // y enters only as y sin β.
    fn varies_along_y(&self) -> bool {
        self.dir[1] != 0.0
    }

    fn elevation(&self, x: f64, y: f64, t: f64) -> f64 {
        self.surface(self.phase_at(x, y, t))
    }

    fn modes(&self) -> Option<crate::modes::Modes> {
        let first = crate::modes::Mode {
            kappa: self.k,
            omega: self.omega,
            phase: self.phase,
            velocity: self.u1,
            elevation: 0.5 * self.height,
            second: false,
        };
        let second = crate::modes::Mode {
            kappa: 2.0 * self.k,
            omega: 2.0 * self.omega,
            phase: 2.0 * self.phase,
            velocity: self.u2,
            elevation: self.b2,
            second: true,
        };
        Some(crate::modes::Modes {
            depth: self.depth,
            dir: self.dir,
            xi_ref: 0.0,
            reference_time: 0.0,
            stretching: self.stretching,
            modes: if self.order == Order::Second {
                vec![first, second]
            } else {
                vec![first]
            },
        })
    }

    fn velocity(&self, x: f64, y: f64, z: f64, t: f64) -> [f64; 3] {
        let psi = self.phase_at(x, y, t);
        let eta = if self.stretching.needs_eta() {
            self.surface(psi)
        } else {
            0.0
        };
        let [c1, s1, c2, s2] = self.profiles(z, eta);
        let (s, c) = psi.sin_cos();
        let (s2p, c2p) = (2.0 * psi).sin_cos();
        let u = self.u1 * c1 * c + self.u2 * c2 * c2p;
        let w = self.u1 * s1 * s + self.u2 * s2 * s2p;
        [u * self.dir[0], u * self.dir[1], w]
    }

    fn acceleration(&self, x: f64, y: f64, z: f64, t: f64) -> [f64; 3] {
        if self.stretching.needs_eta() {
            // Wheeler's z' moves with η(t); a central difference keeps ∂z'/∂t consistent.
            const DT: f64 = 1e-4;
            let a = self.velocity(x, y, z, t + DT);
            let b = self.velocity(x, y, z, t - DT);
            return [
                (a[0] - b[0]) / (2.0 * DT),
                (a[1] - b[1]) / (2.0 * DT),
                (a[2] - b[2]) / (2.0 * DT),
            ];
        }
        let psi = self.phase_at(x, y, t);
        let [c1, s1, c2, s2] = self.profiles(z, 0.0);
        let (s, c) = psi.sin_cos();
        let (s2p, c2p) = (2.0 * psi).sin_cos();
        let w1 = self.omega;
        let w2 = 2.0 * self.omega;
        // ∂ψ/∂t = −ω: ∂t cos ψ = ω sin ψ, ∂t sin ψ = −ω cos ψ.
        let du = self.u1 * c1 * w1 * s + self.u2 * c2 * w2 * s2p;
        let dw = -self.u1 * s1 * w1 * c - self.u2 * s2 * w2 * c2p;
        [du * self.dir[0], du * self.dir[1], dw]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const G: f64 = 9.81;

    fn fd_dt(w: &RegularWave, x: f64, z: f64, t: f64) -> [f64; 3] {
        let dt = 1e-5;
        let a = w.velocity(x, 0.0, z, t + dt);
        let b = w.velocity(x, 0.0, z, t - dt);
        [(a[0] - b[0]) / (2.0 * dt), 0.0, (a[2] - b[2]) / (2.0 * dt)]
    }

    #[test]
    fn stokes_crest_trough_asymmetry_is_textbook() {
        // Reference: Dean & Dalrymple (1991) §11.2: η_crest + η_trough (trough negative)
        // = 2B₂ = H²k/8 · cosh(kh)(2 + cosh 2kh)/sinh³(kh), written here with the plain
        // hyperbolic functions (independent of the e^{−2kh} form in the code).
        // Tolerance 1e-12 relative: both are closed forms, only rounding differs.
        for &(hgt, period, depth) in &[(0.1, 1.2, 1.0), (0.05, 2.5, 0.5), (1.0, 8.0, 20.0)] {
            let w = RegularWave::new(hgt, period, depth)
                .unwrap()
                .with_order(Order::Second);
            let k = w.wavenumber();
            let kh = k * depth;
            let expect =
                hgt * hgt * k / 8.0 * kh.cosh() * (2.0 + (2.0 * kh).cosh()) / kh.sinh().powi(3);
            let crest = w.elevation(0.0, 0.0, 0.0);
            let trough = w.elevation(0.0, 0.0, 0.5 * period);
            assert!(
                ((crest + trough) - expect).abs() <= 1e-12 * expect,
                "{crest} {trough} {expect}"
            );
            // crest-to-trough height is H exactly at second order
            assert!(((crest - trough) - hgt).abs() < 1e-14);
        }
    }

    #[test]
    fn deep_water_stokes_second_harmonic_is_half_k_a_squared() {
        // Reference: deep-water Stokes expansion η = a cos ψ + ½ k a² cos 2ψ, with no
        // second-order potential (Lamb 1932 §250). kh = 2π·10 makes the finite-depth
        // corrections ~e^{−2kh} ≈ 1e-55: exact equality to rounding is expected.
        let w = RegularWave::new(0.2, 1.5, 35.0)
            .unwrap()
            .with_order(Order::Second);
        let (a, k) = (0.1, w.wavenumber());
        assert!((w.second_harmonic_amplitude() - 0.5 * k * a * a).abs() < 1e-15);
        let lin = RegularWave::new(0.2, 1.5, 35.0).unwrap();
        let v2 = w.velocity(0.3, 0.0, -0.4, 0.2);
        let v1 = lin.velocity(0.3, 0.0, -0.4, 0.2);
        assert!((v2[0] - v1[0]).abs() < 1e-15 && (v2[2] - v1[2]).abs() < 1e-15);
    }

    #[test]
    fn second_order_velocity_is_textbook() {
        // Reference: Dean & Dalrymple (1991) §11.2, u₂ = (3/16) H² ω k cosh(2k(z+h))/sinh⁴kh
        // cos 2ψ, evaluated with plain hyperbolic functions. Tolerance 1e-12 relative.
        let (hgt, period, depth) = (0.12, 1.4, 1.0);
        let w = RegularWave::new(hgt, period, depth)
            .unwrap()
            .with_order(Order::Second);
        let lin = RegularWave::new(hgt, period, depth).unwrap();
        let (k, om) = (w.wavenumber(), w.angular_frequency());
        let (x, z, t) = (0.37, -0.42, 0.11);
        let psi = w.phase_at(x, 0.0, t);
        let kh = k * depth;
        let u2 = 3.0 / 16.0 * hgt * hgt * om * k * (2.0 * k * (z + depth)).cosh()
            / kh.sinh().powi(4)
            * (2.0 * psi).cos();
        let w2 = 3.0 / 16.0 * hgt * hgt * om * k * (2.0 * k * (z + depth)).sinh()
            / kh.sinh().powi(4)
            * (2.0 * psi).sin();
        let u1 = 0.5 * hgt * om * (k * (z + depth)).cosh() / kh.sinh() * psi.cos();
        let v = w.velocity(x, 0.0, z, t);
        let vl = lin.velocity(x, 0.0, z, t);
        assert!((vl[0] - u1).abs() < 1e-12 * u1.abs());
        assert!((v[0] - vl[0] - u2).abs() < 1e-12 * u2.abs().max(1e-3));
        assert!((v[2] - vl[2] - w2).abs() < 1e-12 * w2.abs().max(1e-3));
    }

    #[test]
    fn linear_kinematic_surface_condition() {
        // Reference: linearised kinematic condition w(z=0) = ∂η/∂t (Airy theory).
        // ∂η/∂t by central difference, step 1e-5 s: error ~(ω dt)² ~ 1e-9 relative.
        let w = RegularWave::new(0.1, 1.3, 0.8).unwrap();
        for t in [0.0, 0.2, 0.7] {
            let dt = 1e-5;
            let deta = (w.elevation(0.2, 0.0, t + dt) - w.elevation(0.2, 0.0, t - dt)) / (2.0 * dt);
            let wz = w.velocity(0.2, 0.0, 0.0, t)[2];
            assert!((wz - deta).abs() < 1e-8, "{wz} {deta}");
        }
    }

    #[test]
    fn velocity_field_is_divergence_free() {
        // Reference: incompressibility ∂u/∂x + ∂w/∂z = 0, which any potential-flow wave obeys.
        // Central differences with step 1e-5 m; error ~1e-9 against velocity gradients ~1.
        let w = RegularWave::new(0.15, 1.2, 1.0)
            .unwrap()
            .with_order(Order::Second);
        let d = 1e-5;
        for &(x, z, t) in &[(0.1, -0.3, 0.2), (1.0, -0.9, 0.5), (-0.4, -0.05, 1.1)] {
            let dudx =
                (w.velocity(x + d, 0.0, z, t)[0] - w.velocity(x - d, 0.0, z, t)[0]) / (2.0 * d);
            let dwdz =
                (w.velocity(x, 0.0, z + d, t)[2] - w.velocity(x, 0.0, z - d, t)[2]) / (2.0 * d);
            assert!((dudx + dwdz).abs() < 1e-7, "{dudx} {dwdz}");
        }
    }

    #[test]
    fn analytic_acceleration_matches_finite_difference() {
        // Reference: ∂u/∂t by central difference (step 1e-5 s, error ~1e-9 m/s²).
        let w = RegularWave::new(0.15, 1.2, 1.0)
            .unwrap()
            .with_order(Order::Second);
        for &(x, z, t) in &[(0.1, -0.3, 0.2), (0.5, 0.05, 0.9)] {
            let a = w.acceleration(x, 0.0, z, t);
            let f = fd_dt(&w, x, z, t);
            assert!(
                (a[0] - f[0]).abs() < 1e-6 && (a[2] - f[2]).abs() < 1e-6,
                "{a:?} {f:?}"
            );
        }
    }

    #[test]
    fn stretching_rules_agree_at_swl_and_differ_above() {
        // Reference: each rule's definition (module `stretching`): at z = 0 all but Wheeler
        // equal the unstretched value; Wheeler at z = η equals the unstretched value at 0.
        let base = RegularWave::new(0.2, 1.4, 1.0)
            .unwrap()
            .with_order(Order::Second);
        let at =
            |s: Stretching, z: f64| base.clone().with_stretching(s).velocity(0.0, 0.0, z, 0.0)[0];
        let eta = base.elevation(0.0, 0.0, 0.0);
        let u0 = at(Stretching::None, 0.0);
        for s in [Stretching::Vertical, Stretching::Extrapolation] {
            assert!((at(s, 0.0) - u0).abs() < 1e-14);
        }
        assert!((at(Stretching::Wheeler, eta) - u0).abs() < 1e-14);
        assert!((at(Stretching::Vertical, eta) - u0).abs() < 1e-14);
        // under a crest: Wheeler < vertical < extrapolation < exponential continuation
        let (wh, ve, ex, no) = (
            at(Stretching::Wheeler, eta),
            at(Stretching::Vertical, 0.5 * eta),
            at(Stretching::Extrapolation, eta),
            at(Stretching::None, eta),
        );
        assert!(ex > ve && no > ex && ve >= wh, "{wh} {ve} {ex} {no}");
    }

    #[test]
    fn heading_rotates_the_field() {
        // Reference: rotational invariance; a wave heading 90° is the same wave along y.
        let a = RegularWave::new(0.1, 1.2, 1.0).unwrap();
        let b = a.clone().with_heading(std::f64::consts::FRAC_PI_2).unwrap();
        let va = a.velocity(0.3, 0.0, -0.2, 0.1);
        let vb = b.velocity(0.0, 0.3, -0.2, 0.1);
        assert!(
            (va[0] - vb[1]).abs() < 1e-12 && vb[0].abs() < 1e-12 && (va[2] - vb[2]).abs() < 1e-12
        );
    }

    #[test]
    fn rejects_bad_parameters() {
        assert!(RegularWave::new(-0.1, 1.0, 1.0).is_err());
        assert!(RegularWave::new(0.1, 0.0, 1.0).is_err());
        let e = RegularWave::new(0.1, 1.0, f64::NAN).unwrap_err();
        assert!(e.to_string().contains("depth"));
        let _ = G;
    }
}
