//! Analytic reference loads on a vertical, bottom-mounted, surface-piercing circular
//! cylinder: Morison (any [`WaveModel`], integrated numerically up to the instantaneous
//! surface) and MacCamy–Fuchs linear diffraction (regular or linear spectral waves).
//!
//! These are references for the SPH forces, not models of breaking-wave impact: Morison
//! with C_m ≈ 2 and MacCamy–Fuchs agree within a few per cent for ka ≲ 0.25 (the paper's
//! ka ≈ 0.17–0.23); neither includes slamming or the nonlinear (FNV, Rainey) terms that
//! explain part of a steep group's excess force.

use crate::bessel::{j1_prime, y1_prime};
use crate::error::{finite, positive, WaveError};
use crate::model::WaveModel;
use crate::quadrature::GaussLegendre;
use crate::regular::RegularWave;
use crate::spectral::SpectralWave;
use crate::{Order, GRAVITY};
use std::f64::consts::PI;

/// A vertical circular cylinder standing on the bed and piercing the surface, axis at
/// (x, y).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cylinder {
    /// Axis x (m).
    pub x: f64,
    /// Axis y (m).
    pub y: f64,
    /// Diameter D (m).
    pub diameter: f64,
}

impl Cylinder {
    /// The paper's cylinder: D = 0.165 m, front line at x = 0, so the axis is at x = D/2.
    pub const PAPER: Cylinder = Cylinder {
        x: 0.0825,
        y: 0.0,
        diameter: 0.165,
    };

    /// Radius a = D/2 (m).
    pub fn radius(&self) -> f64 {
        0.5 * self.diameter
    }
}

/// Upper limit of the Morison depth integral.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SurfaceLimit {
    /// The instantaneous surface η(t) at the axis (what a wetted cylinder feels).
    #[default]
    Instantaneous,
    /// The still-water level z = 0 (consistent with linear theory).
    StillWaterLevel,
}

/// Morison load: inertia and drag parts, total force and moment.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MorisonLoad {
    /// Horizontal force [F_x, F_y] (N).
    pub force: [f64; 2],
    /// Inertia part of the force (N).
    pub inertia: [f64; 2],
    /// Drag part of the force (N).
    pub drag: [f64; 2],
    /// Moment [M_x, M_y] (N m) about the point of the axis at the reference height.
    pub moment: [f64; 2],
}

/// Morison's equation integrated over the wetted length,
/// dF = ρ C_m (πD²/4) ∂u/∂t dz + ½ ρ C_d D |u| u dz, with u the horizontal velocity
/// (vector) and ∂u/∂t the local acceleration of the undisturbed wave at the axis
/// (Morison et al. 1950). Gauss–Legendre in z from the bed to the chosen surface.
#[derive(Debug, Clone, PartialEq)]
pub struct Morison {
    density: f64,
    cm: f64,
    cd: f64,
    surface: SurfaceLimit,
    bottom: Option<f64>,
    moment_z: Option<f64>,
    quad: GaussLegendre,
}

impl Morison {
    /// Water density ρ (kg/m³), inertia coefficient C_m and drag coefficient C_d (both
    /// ≥ 0). Defaults: instantaneous surface, moments about the bed, 32 Gauss points
    /// (exponential convergence: 1e-10 relative for kh ≲ 10).
    pub fn new(density: f64, cm: f64, cd: f64) -> Result<Self, WaveError> {
        positive("density", density)?;
        if !(cm >= 0.0 && cm.is_finite()) {
            return Err(WaveError::new("cm", cm, "finite and >= 0"));
        }
        if !(cd >= 0.0 && cd.is_finite()) {
            return Err(WaveError::new("cd", cd, "finite and >= 0"));
        }
        Ok(Self {
            density,
            cm,
            cd,
            surface: SurfaceLimit::default(),
            bottom: None,
            moment_z: None,
            quad: GaussLegendre::new(32),
        })
    }

    /// Upper limit of the integral.
    pub fn with_surface(mut self, surface: SurfaceLimit) -> Self {
        self.surface = surface;
        self
    }

    /// Lower limit z (m) of the integral (default: the bed), e.g. z = 0 for the load above
    /// the still-water level; below the bed it is the bed.
    pub fn with_bottom(mut self, z: f64) -> Result<Self, WaveError> {
        self.bottom = Some(finite("bottom", z)?);
        Ok(self)
    }

    /// Number of Gauss points over the wetted length.
    pub fn with_points(mut self, n: usize) -> Self {
        self.quad = GaussLegendre::new(n);
        self
    }

    /// Height z_ref (m) of the moment reference point on the axis (default: the bed);
    /// e.g. the paper's hinge at z = +0.345 m.
    pub fn with_moment_reference(mut self, z: f64) -> Result<Self, WaveError> {
        self.moment_z = Some(finite("moment_reference", z)?);
        Ok(self)
    }

    /// Load at time t.
    pub fn load<W: WaveModel + ?Sized>(
        &self,
        wave: &W,
        cylinder: &Cylinder,
        t: f64,
    ) -> MorisonLoad {
        let h = wave.depth();
        let top = match self.surface {
            SurfaceLimit::Instantaneous => wave.elevation(cylinder.x, cylinder.y, t),
            SurfaceLimit::StillWaterLevel => 0.0,
        };
        let mut out = MorisonLoad::default();
        let bottom = self.bottom.map_or(-h, |z| z.max(-h));
        if top <= bottom {
            return out;
        }
        let zr = self.moment_z.unwrap_or(-h);
        let d = cylinder.diameter;
        let ci = self.density * self.cm * PI * d * d / 4.0;
        let cdr = 0.5 * self.density * self.cd * d;
        for (z, w) in self.quad.points(bottom, top) {
            let a = if ci != 0.0 {
                wave.acceleration(cylinder.x, cylinder.y, z, t)
            } else {
                [0.0; 3]
            };
            let v = if cdr != 0.0 {
                wave.velocity(cylinder.x, cylinder.y, z, t)
            } else {
                [0.0; 3]
            };
            let speed = v[0].hypot(v[1]);
            for c in 0..2 {
                let fi = w * ci * a[c];
                let fd = w * cdr * speed * v[c];
                out.inertia[c] += fi;
                out.drag[c] += fd;
            }
            let arm = z - zr;
            let (fx, fy) = (
                w * (ci * a[0] + cdr * speed * v[0]),
                w * (ci * a[1] + cdr * speed * v[1]),
            );
            // M = r × F with r = (0, 0, arm): M_x = −arm F_y, M_y = arm F_x.
            out.moment[0] -= arm * fy;
            out.moment[1] += arm * fx;
        }
        out.force = [out.inertia[0] + out.drag[0], out.inertia[1] + out.drag[1]];
        out
    }
}

/// MacCamy & Fuchs (1954) linear diffraction force on the cylinder.
///
/// For an incident component η = A cos ψ with ψ the phase at the axis:
/// F(t) = F₀ cos(ψ − δ), F₀ = (4ρgA/k²) tanh(kh) / |H₁′(ka)|, |H₁′|² = J₁′² + Y₁′²,
/// δ = atan2(Y₁′(ka), J₁′(ka)); the force points along the heading. Since ψ falls with
/// time, the force peaks δ/ω *before* the crest passes the axis (δ → π/2 for small ka: the
/// inertia regime). Moment about the bed: (4ρgA/k³)(kh sinh kh − cosh kh + 1)/(cosh kh |H₁′|),
/// with the same phase (the pressure distribution is in phase over depth).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MacCamyFuchs {
    density: f64,
    gravity: f64,
}

/// MacCamy–Fuchs response to one component of unit amplitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DiffractionTransfer {
    /// Force per unit wave amplitude (N/m).
    pub force: f64,
    /// Moment about the bed per unit wave amplitude (N).
    pub moment: f64,
    /// Phase δ (rad): F(t) = A·force·cos(ψ − δ).
    pub phase: f64,
}

impl MacCamyFuchs {
    /// Water density ρ (kg/m³); gravity g = [`GRAVITY`].
    pub fn new(density: f64) -> Result<Self, WaveError> {
        Ok(Self {
            density: positive("density", density)?,
            gravity: GRAVITY,
        })
    }

    /// Same, with another gravity (m/s²); use the wave model's.
    pub fn with_gravity(mut self, g: f64) -> Result<Self, WaveError> {
        self.gravity = positive("gravity", g)?;
        Ok(self)
    }

    /// Response to a unit-amplitude component of wavenumber k in depth h on a cylinder of
    /// radius a.
    pub fn transfer(&self, k: f64, depth: f64, radius: f64) -> DiffractionTransfer {
        let ka = k * radius;
        let (jp, yp) = (j1_prime(ka), y1_prime(ka));
        let hp = jp.hypot(yp);
        let kh = k * depth;
        let base = 4.0 * self.density * self.gravity / (k * k * hp);
        // kh sinh kh − cosh kh + 1 over cosh kh, written with tanh and sech so deep water
        // does not overflow.
        let sech = if kh > 700.0 { 0.0 } else { 1.0 / kh.cosh() };
        let arm = kh * kh.tanh() - 1.0 + sech;
        DiffractionTransfer {
            force: base * kh.tanh(),
            moment: base / k * arm,
            phase: yp.atan2(jp),
        }
    }

    /// Force amplitude F₀ (N) for wave amplitude A (m).
    pub fn force_amplitude(&self, amplitude: f64, k: f64, depth: f64, radius: f64) -> f64 {
        amplitude * self.transfer(k, depth, radius).force
    }

    /// Force [F_x, F_y] (N) and moment about the bed [M_x, M_y] (N m) of a linear regular
    /// wave at time t. A second-order wave is refused (`None`): MacCamy–Fuchs is linear.
    pub fn regular(
        &self,
        wave: &RegularWave,
        cylinder: &Cylinder,
        t: f64,
    ) -> Option<([f64; 2], [f64; 2])> {
        if wave.order() != Order::Linear {
            return None;
        }
        let tr = self.transfer(wave.wavenumber(), wave.depth(), cylinder.radius());
        let a = 0.5 * wave.height();
        let psi = wave.phase_at(cylinder.x, cylinder.y, t);
        let f = a * tr.force * (psi - tr.phase).cos();
        let m = a * tr.moment * (psi - tr.phase).cos();
        let (c, s) = (wave.heading().cos(), wave.heading().sin());
        Some(([f * c, f * s], [-m * s, m * c]))
    }

    /// Force and moment about the bed of the *linear part* of a spectral wave (superposition
    /// of the components' MacCamy–Fuchs forces; second-order terms are ignored).
    pub fn spectral(
        &self,
        wave: &SpectralWave,
        cylinder: &Cylinder,
        t: f64,
    ) -> ([f64; 2], [f64; 2]) {
        let mut f = 0.0;
        let mut m = 0.0;
        for (i, (comp, &k)) in wave.components().iter().zip(wave.wavenumbers()).enumerate() {
            let tr = self.transfer(k, wave.depth(), cylinder.radius());
            let psi = wave.phase_of(i, cylinder.x, cylinder.y, t);
            f += comp.amplitude * tr.force * (psi - tr.phase).cos();
            m += comp.amplitude * tr.moment * (psi - tr.phase).cos();
        }
        let heading = wave.options().heading;
        let (c, s) = (heading.cos(), heading.sin());
        ([f * c, f * s], [-m * s, m * c])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::focused::FocusedGroup;
    use crate::paper_cases::PaperCase;

    const RHO: f64 = 1000.0;

    /// A linear wave with ka = target on a cylinder of radius 0.0825 m, h = 1 m.
    fn wave_for_ka(ka: f64, height: f64) -> (RegularWave, Cylinder) {
        let radius = 0.0825;
        let k = ka / radius;
        let h = 1.0;
        let omega = crate::dispersion::angular_frequency(k, h, GRAVITY);
        let w = RegularWave::new(height, std::f64::consts::TAU / omega, h).unwrap();
        (
            w,
            Cylinder {
                x: 0.0,
                y: 0.0,
                diameter: 2.0 * radius,
            },
        )
    }

    #[test]
    fn morison_matches_closed_form_integrals() {
        // Reference: linear Airy kinematics integrated analytically to the SWL:
        // ∫∂u/∂t dz peaks at a ω²/k, so F_I = ρ C_m π R² g a tanh kh; the drag integral at a
        // crest is (aω/sinh kh)² (sinh 2kh/(4k) + h/2). Gauss–Legendre (32 points) on smooth
        // hyperbolic profiles is exact to rounding: 1e-10 relative.
        let w = RegularWave::new(0.1, 1.4, 1.0).unwrap();
        let cyl = Cylinder {
            x: 0.0,
            y: 0.0,
            diameter: 0.165,
        };
        let (a, k, om, h) = (0.05, w.wavenumber(), w.angular_frequency(), 1.0);
        let r = 0.0825;
        let m = Morison::new(RHO, 2.0, 0.0)
            .unwrap()
            .with_surface(SurfaceLimit::StillWaterLevel);
        // ψ = −ωt = π/2 at t = −T/4 is where ∂u/∂t = u₁ω sin ψ peaks
        let f = m.load(&w, &cyl, -0.25 * 1.4).force[0];
        let fi = RHO * 2.0 * PI * r * r * GRAVITY * a * (k * h).tanh();
        assert!((f - fi).abs() < 1e-10 * fi, "{f} {fi}");
        let md = Morison::new(RHO, 0.0, 1.0)
            .unwrap()
            .with_surface(SurfaceLimit::StillWaterLevel);
        let fd = md.load(&w, &cyl, 0.0).force[0];
        let expect = 0.5
            * RHO
            * 0.165
            * (a * om / (k * h).sinh()).powi(2)
            * ((2.0 * k * h).sinh() / (4.0 * k) + h / 2.0);
        assert!((fd - expect).abs() < 1e-10 * expect, "{fd} {expect}");
    }

    #[test]
    fn maccamy_fuchs_tends_to_morison_cm_2() {
        // Reference: the long-wave limit of MacCamy–Fuchs is Morison inertia with C_m = 2
        // (J₁′ → ½, Y₁′ → 2/(π(ka)²)); VALIDATION.md expects agreement "within a few per cent"
        // at the paper's ka ≈ 0.17–0.23. Morison here is integrated numerically to the SWL on
        // a small linear wave, independently of the Bessel code. At ka = 0.2 the ratio is
        // (2/(π·0.04))/|H₁′(0.2)| = 1.0238 (from the tabulated Y₀, Y₁, J₀, J₁ at 0.2);
        // at ka = 0.02 it must be within 0.1 % of 1 (the correction is (ka)²/2·|ln(ka/2) + O(1)|).
        for (ka, tol) in [(0.02, 1e-3), (0.2, 0.03)] {
            let (w, cyl) = wave_for_ka(ka, 0.01);
            let mf = MacCamyFuchs::new(RHO).unwrap();
            let k = w.wavenumber();
            let f_mf = mf.force_amplitude(0.005, k, 1.0, cyl.radius());
            let morison = Morison::new(RHO, 2.0, 0.0)
                .unwrap()
                .with_surface(SurfaceLimit::StillWaterLevel);
            let f_m = morison.load(&w, &cyl, -0.25 * w.period()).force[0];
            let ratio = f_mf / f_m;
            println!("ka = {ka}: MacCamy-Fuchs / Morison(Cm=2) = {ratio:.5}");
            assert!((ratio - 1.0).abs() < tol, "ka={ka}: ratio {ratio}");
            if ka == 0.2 {
                assert!((ratio - 1.0238).abs() < 2e-4, "{ratio}");
            }
        }
    }

    #[test]
    fn maccamy_fuchs_phase_and_time_series() {
        // Reference: for small ka the MacCamy–Fuchs force is the C_m = 2 inertia force, in
        // phase with ∂u/∂t (δ → π/2), so the whole time series must match Morison's;
        // ka = 0.05 puts the gap at ~0.2 % of the amplitude.
        let (w, cyl) = wave_for_ka(0.05, 0.01);
        let mf = MacCamyFuchs::new(RHO).unwrap();
        let tr = mf.transfer(w.wavenumber(), 1.0, cyl.radius());
        assert!((tr.phase - PI / 2.0).abs() < 0.01, "{}", tr.phase);
        let morison = Morison::new(RHO, 2.0, 0.0)
            .unwrap()
            .with_surface(SurfaceLimit::StillWaterLevel);
        let amp = mf.force_amplitude(0.005, w.wavenumber(), 1.0, cyl.radius());
        for i in 0..8 {
            let t = i as f64 * w.period() / 8.0;
            let (f, _) = mf.regular(&w, &cyl, t).unwrap();
            let fm = morison.load(&w, &cyl, t).force[0];
            assert!((f[0] - fm).abs() < 5e-3 * amp, "t={t}: {} {fm}", f[0]);
        }
        assert!(mf
            .regular(&w.clone().with_order(Order::Second), &cyl, 0.0)
            .is_none());
    }

    #[test]
    fn maccamy_fuchs_moment_is_depth_integral() {
        // Reference: the MacCamy–Fuchs force per unit length is distributed like
        // cosh(k(z+h)); integrate (z+h)·dF/dz with Gauss–Legendre and compare to the closed
        // form. 1e-12 relative.
        let mf = MacCamyFuchs::new(RHO).unwrap();
        let (k, h, r) = (2.8, 1.0, 0.0825);
        let tr = mf.transfer(k, h, r);
        let q = GaussLegendre::new(32);
        let per_len = |z: f64| tr.force * k * (k * (z + h)).cosh() / (k * h).sinh();
        let f = q.integrate(-h, 0.0, per_len);
        let m = q.integrate(-h, 0.0, |z| (z + h) * per_len(z));
        assert!((f - tr.force).abs() < 1e-12 * tr.force);
        assert!(
            (m - tr.moment).abs() < 1e-12 * tr.moment,
            "{m} {}",
            tr.moment
        );
    }

    #[test]
    fn morison_above_the_still_water_level() {
        // Reference: linear Airy kinematics continued above the still-water level by the
        // crate's default, Taylor extrapolation (∂u/∂t(z) = aω² sin ψ (cosh kh + kz sinh kh)
        // / sinh kh), integrate in closed form: ∫₀^η ∂u/∂t dz = aω² sin ψ (η coth kh + kη²/2).
        // And the part above z = 0 plus the part below it is the whole.
        let w = RegularWave::new(0.1, 1.4, 1.0).unwrap();
        let cyl = Cylinder {
            x: 0.0,
            y: 0.0,
            diameter: 0.165,
        };
        let (a, k, om, h, r) = (0.05, w.wavenumber(), w.angular_frequency(), 1.0, 0.0825);
        let whole = Morison::new(RHO, 2.0, 0.0).unwrap();
        let above = whole.clone().with_bottom(0.0).unwrap();
        let below = whole.clone().with_surface(SurfaceLimit::StillWaterLevel);
        // ψ = −ωt = π/4: the surface is up and the fluid accelerates.
        let t = -0.125 * 1.4;
        let eta = w.elevation(0.0, 0.0, t);
        let psi = -om * t;
        let per_area = a * om * om * psi.sin() * (eta / (k * h).tanh() + 0.5 * k * eta * eta);
        let want = RHO * 2.0 * PI * r * r * per_area;
        let f = above.load(&w, &cyl, t).force[0];
        assert!(eta > 0.0 && (f - want).abs() < 1e-9 * want, "{f} {want}");
        let sum = f + below.load(&w, &cyl, t).force[0];
        let all = whole.load(&w, &cyl, t).force[0];
        // The whole integral spans the continuation's change of form at z = 0 (continuous in
        // value and slope, not in curvature), where Gauss–Legendre is good to about 1e-6.
        assert!((sum - all).abs() < 2e-6 * all.abs(), "{sum} {all}");
        // Under a trough nothing stands above the still-water level.
        assert_eq!(above.load(&w, &cyl, 0.5 * 1.4).force[0], 0.0);
    }

    #[test]
    fn morison_moment_about_a_hinge() {
        // Reference: statics. Moving the reference point up by d changes M_y by −d F_x.
        let g = PaperCase::T14NB3.group().components(32).build().unwrap();
        let base = Morison::new(RHO, 2.0, 1.0).unwrap();
        let hinge = base.clone().with_moment_reference(0.345).unwrap();
        let cyl = Cylinder::PAPER;
        let (a, b) = (base.load(&g, &cyl, -0.1), hinge.load(&g, &cyl, -0.1));
        assert!(
            (b.moment[1] - (a.moment[1] - 1.345 * a.force[0])).abs() < 1e-9 * a.moment[1].abs()
        );
    }

    #[test]
    fn paper_group_reference_forces() {
        // Not a pass/fail reference: prints the linear MacCamy–Fuchs and the Morison
        // (C_m = 2, C_d = 1, to the instantaneous surface, second-order kinematics) peak
        // forces of the paper's six groups on its cylinder, for the validation report; the
        // checks are only the ordering the physics demands (force grows with A, and the
        // second-order Morison force with drag and wetted length exceeds linear diffraction).
        let mf = MacCamyFuchs::new(RHO).unwrap();
        let morison = Morison::new(RHO, 2.0, 1.0).unwrap();
        let mut last = [0.0; 2];
        for c in PaperCase::ALL {
            let lin = c
                .group()
                .components(64)
                .order(Order::Linear)
                .build()
                .unwrap();
            let sec = c.group().components(64).build().unwrap();
            let (mut f_mf, mut f_mo) = (0.0f64, 0.0f64);
            let mut t = -1.0;
            while t < 1.0 {
                f_mf = f_mf.max(mf.spectral(lin.spectral(), &Cylinder::PAPER, t).0[0]);
                f_mo = f_mo.max(
                    morison
                        .load(&sec as &FocusedGroup, &Cylinder::PAPER, t)
                        .force[0],
                );
                t += 0.01;
            }
            println!(
                "{c}: peak F_x MacCamy-Fuchs (linear) {f_mf:.1} N, Morison (2nd order) {f_mo:.1} N"
            );
            // Table 1 lists each period's cases by increasing A, from 0 force upwards.
            let i = usize::from(c.peak_period() > 1.3);
            assert!(f_mf > last[i] && f_mo > f_mf);
            last[i] = f_mf;
        }
    }
}
