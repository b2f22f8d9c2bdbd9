//! A unidirectional sum of linear wave components, with optional second-order
//! (Sharma & Dean 1981) sum- and difference-frequency corrections.
//!
//! The focused groups ([`crate::focused`]) are built on this, and any other deterministic
//! irregular sea (measured amplitudes and phases, a JONSWAP realisation) can be too.
//!
//! Linear part, ψ_i = k_i(ξ − ξ_ref) − ω_i(t − t_ref) + φ_i with ξ = x cos β + y sin β:
//! η₁ = Σ a_i cos ψ_i, u₁ = Σ (g a_i k_i/ω_i) cosh(k_i(z+h))/cosh(k_i h) cos ψ_i,
//! w₁ = Σ (g a_i k_i/ω_i) sinh(k_i(z+h))/cosh(k_i h) sin ψ_i.
//! Second-order part: the double sums of [`crate::second_order`].
//!
//! # Cost
//! Construction precomputes, for every pair m ≥ n, the elevation and velocity
//! coefficients (8 f64 per pair: N = 128 gives 8 256 pairs, 0.5 MiB). A call then costs
//! - linear: N `sin_cos` + 2N `exp` (≈ 3–5 µs for N = 128);
//! - second-order elevation: the linear cost + 2 multiply-adds per pair;
//! - second-order velocity: the linear cost + about 20 multiply-adds per pair, no
//!   transcendental function per pair (the depth profiles of the pair modes are
//!   products of per-component exponentials); acceleration doubles the pair work;
//! - with [`Stretching::Wheeler`] the elevation is computed first, adding its cost.
//!
//! Measured by the `pair_timings` test (release build, one core of the shared
//! development machine), per call for the paper's T14BR2 group:
//!
//! | N | pairs | linear u | 2nd-order η | 2nd-order u | 2nd-order ∂u/∂t |
//! |---|---|---|---|---|---|
//! | 32 | 528 | 0.9 µs | 0.8 µs | 3.9 µs | 5.7 µs |
//! | 64 | 2 080 | 1.8 µs | 2.6 µs | 12 µs | 15 µs |
//! | 128 | 8 256 | 3.2 µs | 8.5 µs | 44 µs | 50 µs |
//! | 256 | 32 896 | 6.4 µs | 31 µs | 180 µs | 194 µs |
//!
//! For an SPH inlet with thousands of buffer particles per step, either keep N small
//! (the second-order focus crest is already converged to 1e-7 m at N = 32, see
//! `focused`; N bounds the repeat period), evaluate in parallel (the model is `Sync`),
//! or sample the model once into a [`crate::timeseries::TimeSeriesWave`] at the inlet
//! sections, which is how the paper drives its inlet, and costs O(1) per call.
//!
//! # Mean terms
//! The difference-frequency term of a component with itself is 0/0. For a component that
//! stands for a band of a continuous spectrum the right value is the kernel's limit
//! ([`DiagonalDifference::BandLimit`], the Longuet-Higgins & Stewart set-down and return
//! current); for a truly periodic wave it is zero ([`DiagonalDifference::Zero`], which
//! makes one component reproduce textbook Stokes second order).
//!
//! Deep water: the per-component exponentials overflow once k_max(z + 2h) > 600; such
//! points fall back to per-pair exponentials (correct, about 10× slower).

use crate::dispersion;
use crate::error::{finite, positive, WaveError};
use crate::model::WaveModel;
use crate::profile::{cosh_ratio, sinh_ratio};
use crate::second_order::{self_difference, transfer};
use crate::stretching::{Mapped, Stretching};
use crate::{Order, GRAVITY};

/// One linear wave component: η_i = a cos(k(ξ − ξ_ref) − ω(t − t_ref) + φ).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Component {
    /// Amplitude a (m). May be negative (equivalent to φ + π).
    pub amplitude: f64,
    /// Angular frequency ω (rad/s), > 0.
    pub omega: f64,
    /// Phase φ (rad) at the reference point and time.
    pub phase: f64,
}

/// What a component's difference-frequency interaction with itself contributes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DiagonalDifference {
    /// The limit of the kernel (set-down and return current of a band). The right choice
    /// for components discretising a spectrum.
    #[default]
    BandLimit,
    /// Nothing (zero mean level, no mean current): textbook Stokes for a periodic wave.
    Zero,
}

/// Options of a [`SpectralWave`]; `Default` gives second order, Extrapolation stretching,
/// g = [`GRAVITY`], heading 0, reference point and time 0, band-limit diagonal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpectralOptions {
    /// Linear or second order.
    pub order: Order,
    /// Kinematics above the still-water level.
    pub stretching: Stretching,
    /// Gravitational acceleration (m/s²).
    pub gravity: f64,
    /// Direction of propagation β (rad) from +x towards +y.
    pub heading: f64,
    /// Point (x, y) where the component phases are φ_i at t = t_ref.
    pub reference_point: [f64; 2],
    /// Time t_ref (s) at which the component phases are φ_i.
    pub reference_time: f64,
    /// Self-interaction difference terms.
    pub diagonal: DiagonalDifference,
}

impl Default for SpectralOptions {
    fn default() -> Self {
        Self {
            order: Order::Second,
            stretching: Stretching::default(),
            gravity: GRAVITY,
            heading: 0.0,
            reference_point: [0.0, 0.0],
            reference_time: 0.0,
            diagonal: DiagonalDifference::default(),
        }
    }
}

/// Precomputed pair coefficients, triangular row-major (row m holds n = 0..=m), each
/// including the multiplicity of the ordered double sum (2 off the diagonal) and the
/// amplitudes a_m a_n.
#[derive(Debug, Clone, PartialEq)]
struct Pairs {
    // η₂ = Σ_m [c_m Σ_n plus·c_n − s_m Σ_n minus·s_n], plus = e⁺ + e⁻, minus = e⁺ − e⁻.
    eta_plus: Vec<f64>,
    eta_minus: Vec<f64>,
    // b± κ± / (1 + e^{−2|κ±|h}): the velocity coefficients, normalised for the
    // exponential form of the depth profiles.
    vel_sum: Vec<f64>,
    vel_diff: Vec<f64>,
    omega_sum: Vec<f64>,
    omega_diff: Vec<f64>,
    kappa_sum: Vec<f64>,
    kappa_diff: Vec<f64>,
}

/// Sum of linear components with optional second-order corrections. See the module
/// documentation for formulas, cost and conventions.
#[derive(Debug, Clone, PartialEq)]
pub struct SpectralWave {
    depth: f64,
    opts: SpectralOptions,
    dir: [f64; 2],
    xi_ref: f64,
    components: Vec<Component>,
    k: Vec<f64>,
    // g a k/ω and g a k/ω/(1 + e^{−2kh}), tanh kh, e^{−2kh}.
    u_amp: Vec<f64>,
    u_amp_exp: Vec<f64>,
    tanh_kh: Vec<f64>,
    k_max: f64,
    pairs: Option<Pairs>,
}

/// Per-call component values (phases and, for second order, the exponential factors).
struct Scratch {
    c: Vec<f64>,
    s: Vec<f64>,
}

impl SpectralWave {
    /// Builds the model. Components are sorted by frequency; frequencies must be distinct,
    /// positive and finite; amplitudes and phases finite; `depth` > 0.
    pub fn new(
        components: &[Component],
        depth: f64,
        opts: SpectralOptions,
    ) -> Result<Self, WaveError> {
        let depth = positive("depth", depth)?;
        let g = positive("gravity", opts.gravity)?;
        finite("heading", opts.heading)?;
        finite("reference_time", opts.reference_time)?;
        finite("reference_point.x", opts.reference_point[0])?;
        finite("reference_point.y", opts.reference_point[1])?;
        if components.is_empty() {
            return Err(WaveError::new("components.len", 0.0, "at least 1"));
        }
        let mut comps = components.to_vec();
        for c in &comps {
            positive("component.omega", c.omega)?;
            finite("component.amplitude", c.amplitude)?;
            finite("component.phase", c.phase)?;
        }
        comps.sort_by(|a, b| a.omega.total_cmp(&b.omega));
        for w in comps.windows(2) {
            if w[1].omega == w[0].omega {
                return Err(WaveError::new(
                    "component.omega",
                    w[1].omega,
                    "distinct from every other component's",
                ));
            }
        }
        let dir = [opts.heading.cos(), opts.heading.sin()];
        let k: Vec<f64> = comps
            .iter()
            .map(|c| dispersion::wavenumber(c.omega, depth, g))
            .collect();
        let u_amp: Vec<f64> = comps
            .iter()
            .zip(&k)
            .map(|(c, &k)| g * c.amplitude * k / c.omega)
            .collect();
        let u_amp_exp = u_amp
            .iter()
            .zip(&k)
            .map(|(u, &k)| u / (1.0 + (-2.0 * k * depth).exp()))
            .collect();
        let tanh_kh = k.iter().map(|&k| (k * depth).tanh()).collect();
        let k_max = k.iter().cloned().fold(0.0, f64::max);
        let mut wave = Self {
            depth,
            opts,
            dir,
            xi_ref: opts.reference_point[0] * dir[0] + opts.reference_point[1] * dir[1],
            components: comps,
            k,
            u_amp,
            u_amp_exp,
            tanh_kh,
            k_max,
            pairs: None,
        };
        if opts.order == Order::Second {
            wave.pairs = Some(wave.build_pairs());
        }
        Ok(wave)
    }

    fn build_pairs(&self) -> Pairs {
        let n = self.components.len();
        let (h, g) = (self.depth, self.opts.gravity);
        let len = n * (n + 1) / 2;
        let mut p = Pairs {
            eta_plus: Vec::with_capacity(len),
            eta_minus: Vec::with_capacity(len),
            vel_sum: Vec::with_capacity(len),
            vel_diff: Vec::with_capacity(len),
            omega_sum: Vec::with_capacity(len),
            omega_diff: Vec::with_capacity(len),
            kappa_sum: Vec::with_capacity(len),
            kappa_diff: Vec::with_capacity(len),
        };
        for m in 0..n {
            let (cm, km) = (self.components[m], self.k[m]);
            for j in 0..=m {
                let (cn, kn) = (self.components[j], self.k[j]);
                let aa = cm.amplitude * cn.amplitude;
                let tr = transfer(cm.omega, km, cn.omega, kn, h, g);
                let (ks, kd) = (km + kn, km - kn);
                let norm = |kappa: f64| 1.0 / (1.0 + (-2.0 * kappa * h).exp());
                let (e_s, v_s) = if m == j {
                    (aa * tr.eta_sum, aa * tr.phi_sum * ks * norm(ks))
                } else {
                    (2.0 * aa * tr.eta_sum, 2.0 * aa * tr.phi_sum * ks * norm(ks))
                };
                let (e_d, v_d) = if m == j {
                    match self.opts.diagonal {
                        DiagonalDifference::Zero => (0.0, 0.0),
                        DiagonalDifference::BandLimit => {
                            let sd = self_difference(cm.omega, km, h, g);
                            // κ = 0: the fast loop sees profile factors 1 + 1 = 2 and the
                            // normalisation 1/(1 + 1); this coefficient absorbs both.
                            (aa * sd.mean_level, 0.5 * aa * sd.current)
                        }
                    }
                } else {
                    (
                        2.0 * aa * tr.eta_diff,
                        2.0 * aa * tr.phi_diff * kd * norm(kd),
                    )
                };
                p.eta_plus.push(e_s + e_d);
                p.eta_minus.push(e_s - e_d);
                p.vel_sum.push(v_s);
                p.vel_diff.push(v_d);
                p.omega_sum.push(cm.omega + cn.omega);
                p.omega_diff.push(cm.omega - cn.omega);
                p.kappa_sum.push(ks);
                p.kappa_diff.push(kd);
            }
        }
        p
    }

    /// The components, sorted by frequency.
    pub fn components(&self) -> &[Component] {
        &self.components
    }
    /// Wavenumbers k_i (rad/m), in the order of [`components`](Self::components).
    pub fn wavenumbers(&self) -> &[f64] {
        &self.k
    }
    /// The options the model was built with.
    pub fn options(&self) -> &SpectralOptions {
        &self.opts
    }
    /// Number of precomputed second-order pairs (0 at linear order).
    pub fn pair_count(&self) -> usize {
        self.pairs.as_ref().map_or(0, |p| p.eta_plus.len())
    }

    /// Phase ψ_i of component `i` at (x, y, t).
    #[inline]
    pub fn phase_of(&self, i: usize, x: f64, y: f64, t: f64) -> f64 {
        let xi = x * self.dir[0] + y * self.dir[1] - self.xi_ref;
        let tau = t - self.opts.reference_time;
        self.k[i] * xi - self.components[i].omega * tau + self.components[i].phase
    }

    fn scratch(&self, x: f64, y: f64, t: f64) -> Scratch {
        let n = self.components.len();
        let mut c = Vec::with_capacity(n);
        let mut s = Vec::with_capacity(n);
        for i in 0..n {
            let (si, ci) = self.phase_of(i, x, y, t).sin_cos();
            c.push(ci);
            s.push(si);
        }
        Scratch { c, s }
    }

    /// Linear and second-order parts of η at (x, y, t), (η₁, η₂).
    pub fn elevation_parts(&self, x: f64, y: f64, t: f64) -> (f64, f64) {
        let sc = self.scratch(x, y, t);
        self.eta_parts(&sc)
    }

    fn eta_parts(&self, sc: &Scratch) -> (f64, f64) {
        let lin: f64 = self
            .components
            .iter()
            .zip(&sc.c)
            .map(|(comp, c)| comp.amplitude * c)
            .sum();
        let Some(p) = &self.pairs else {
            return (lin, 0.0);
        };
        let mut second = 0.0;
        for m in 0..self.components.len() {
            let row = m * (m + 1) / 2;
            let plus = &p.eta_plus[row..=row + m];
            let minus = &p.eta_minus[row..=row + m];
            let (c, s) = (&sc.c[..=m], &sc.s[..=m]);
            let mut acc_c = 0.0;
            let mut acc_s = 0.0;
            for j in 0..=m {
                acc_c += plus[j] * c[j];
                acc_s += minus[j] * s[j];
            }
            second += sc.c[m] * acc_c - sc.s[m] * acc_s;
        }
        (lin, second)
    }

    /// Velocity and (if `ACC`) local acceleration: [u, w, ∂u/∂t, ∂w/∂t] along the heading.
    fn kinematics<const ACC: bool>(&self, x: f64, y: f64, z: f64, t: f64) -> [f64; 4] {
        let sc = self.scratch(x, y, t);
        let h = self.depth;
        let eta = if self.opts.stretching.needs_eta() {
            let (a, b) = self.eta_parts(&sc);
            a + b
        } else {
            0.0
        };
        let mapped = self.opts.stretching.map(z, eta, h);
        let mut out = [0.0; 4];
        // Linear part.
        for i in 0..self.components.len() {
            let k = self.k[i];
            let (cp, sp) = match mapped {
                Mapped::Exact(ze) => {
                    let em1 = (-2.0 * k * (ze + h)).exp_m1();
                    let ez = (k * ze).exp() * self.u_amp_exp[i];
                    (ez * (2.0 + em1), -ez * em1)
                }
                Mapped::HoldAtSwl => (self.u_amp[i], self.u_amp[i] * self.tanh_kh[i]),
                // slopes at z = 0: k tanh kh for the cosh profile, k for the sinh profile
                Mapped::ExtrapolateFromSwl(dz) => (
                    self.u_amp[i] * (1.0 + dz * k * self.tanh_kh[i]),
                    self.u_amp[i] * (self.tanh_kh[i] + dz * k),
                ),
            };
            out[0] += cp * sc.c[i];
            out[1] += sp * sc.s[i];
            if ACC {
                let om = self.components[i].omega;
                out[2] += cp * om * sc.s[i];
                out[3] -= sp * om * sc.c[i];
            }
        }
        if let Some(p) = &self.pairs {
            // Second order is evaluated at the mapped elevation, or held at z = 0 for both
            // Vertical and Extrapolation (consistent to second order).
            let ze = match mapped {
                Mapped::Exact(ze) => ze,
                _ => 0.0,
            };
            let add = if self.k_max * (ze + 2.0 * h) <= 600.0 {
                self.second_fast::<ACC>(p, &sc, ze)
            } else {
                self.second_slow::<ACC>(p, &sc, ze)
            };
            for (o, a) in out.iter_mut().zip(add) {
                *o += a;
            }
        }
        out
    }

    fn second_fast<const ACC: bool>(&self, p: &Pairs, sc: &Scratch, z: f64) -> [f64; 4] {
        let n = self.components.len();
        let h = self.depth;
        // Z = e^{kz}e^{iψ}, Zp = e^{−2k(z+h)} Z, W = e^{−kz}e^{iψ}, Wp = e^{kz+2kh}e^{iψ}:
        // the pair profiles e^{κz}(1 ± e^{−2κ(z+h)}) for κ = k_m ± k_n are sums of
        // products of these, so no exponential is needed per pair.
        let mut buf = vec![0.0; 8 * n];
        let (zr, rest) = buf.split_at_mut(n);
        let (zi, rest) = rest.split_at_mut(n);
        let (pr, rest) = rest.split_at_mut(n);
        let (pi, rest) = rest.split_at_mut(n);
        let (wr, rest) = rest.split_at_mut(n);
        let (wi, rest) = rest.split_at_mut(n);
        let (qr, qi) = rest.split_at_mut(n);
        for i in 0..n {
            let k = self.k[i];
            let ez = (k * z).exp();
            let e = (-2.0 * k * (z + h)).exp();
            let emz = (-k * z).exp();
            let big = (k * (z + 2.0 * h)).exp();
            let (c, s) = (sc.c[i], sc.s[i]);
            zr[i] = ez * c;
            zi[i] = ez * s;
            pr[i] = ez * e * c;
            pi[i] = ez * e * s;
            wr[i] = emz * c;
            wi[i] = emz * s;
            qr[i] = big * c;
            qi[i] = big * s;
        }
        let (mut u, mut w, mut du, mut dw) = (0.0, 0.0, 0.0, 0.0);
        for m in 0..n {
            let row = m * (m + 1) / 2;
            let len = m + 1;
            let vs = &p.vel_sum[row..row + len];
            let vd = &p.vel_diff[row..row + len];
            let os = &p.omega_sum[row..row + len];
            let od = &p.omega_diff[row..row + len];
            let (zr, zi, pr, pi) = (&zr[..len], &zi[..len], &pr[..len], &pi[..len]);
            let (wr, wi, qr, qi) = (&wr[..len], &wi[..len], &qr[..len], &qi[..len]);
            let (a, b, c, d) = (zr[m], zi[m], pr[m], pi[m]);
            for j in 0..len {
                // sum: P1 = Z_m Z_n, P2 = Zp_m Zp_n
                let p1r = a * zr[j] - b * zi[j];
                let p1i = a * zi[j] + b * zr[j];
                let p2r = c * pr[j] - d * pi[j];
                let p2i = c * pi[j] + d * pr[j];
                // difference: D1 = Z_m conj(W_n), D2 = Zp_m conj(Wp_n)
                let d1r = a * wr[j] + b * wi[j];
                let d1i = b * wr[j] - a * wi[j];
                let d2r = c * qr[j] + d * qi[j];
                let d2i = d * qr[j] - c * qi[j];
                u += vs[j] * (p1r + p2r) + vd[j] * (d1r + d2r);
                w += vs[j] * (p1i - p2i) + vd[j] * (d1i - d2i);
                if ACC {
                    du += vs[j] * os[j] * (p1i + p2i) + vd[j] * od[j] * (d1i + d2i);
                    dw -= vs[j] * os[j] * (p1r - p2r) + vd[j] * od[j] * (d1r - d2r);
                }
            }
        }
        [u, w, du, dw]
    }

    fn second_slow<const ACC: bool>(&self, p: &Pairs, sc: &Scratch, z: f64) -> [f64; 4] {
        let h = self.depth;
        let mut out = [0.0; 4];
        for m in 0..self.components.len() {
            let row = m * (m + 1) / 2;
            for j in 0..=m {
                let idx = row + j;
                let (cm, sm, cn, sn) = (sc.c[m], sc.s[m], sc.c[j], sc.s[j]);
                let terms = [
                    (
                        p.kappa_sum[idx],
                        p.vel_sum[idx],
                        p.omega_sum[idx],
                        cm * cn - sm * sn,
                        sm * cn + cm * sn,
                    ),
                    (
                        p.kappa_diff[idx],
                        p.vel_diff[idx],
                        p.omega_diff[idx],
                        cm * cn + sm * sn,
                        sm * cn - cm * sn,
                    ),
                ];
                for (kappa, v, om, cos, sin) in terms {
                    if v == 0.0 {
                        continue;
                    }
                    let raw = v * (1.0 + (-2.0 * kappa * h).exp());
                    let (cp, sp) = if kappa == 0.0 {
                        // band-limit self term: uniform current, see build_pairs
                        (2.0 * v, 0.0)
                    } else {
                        (raw * cosh_ratio(kappa, z, h), raw * sinh_ratio(kappa, z, h))
                    };
                    out[0] += cp * cos;
                    out[1] += sp * sin;
                    if ACC {
                        out[2] += cp * om * sin;
                        out[3] -= sp * om * cos;
                    }
                }
            }
        }
        out
    }

    /// The field as a flat sum of modes: the components, then per pair m ≥ n its sum mode
    /// and its difference mode (the pair velocity coefficients, normalised for the
    /// exponential profiles, turned back into amplitudes of C(κ, z) by 1 + e^{−2κh}; the
    /// elevation of η₂'s cos(ψ_m ± ψ_n) recovered from e⁺ ± e⁻).
    fn mode_sum(&self) -> crate::modes::Modes {
        use crate::modes::Mode;
        let h = self.depth;
        let mut modes: Vec<Mode> = self
            .components
            .iter()
            .zip(&self.k)
            .zip(&self.u_amp)
            .map(|((c, &k), &u)| Mode {
                kappa: k,
                omega: c.omega,
                phase: c.phase,
                velocity: u,
                elevation: c.amplitude,
                second: false,
            })
            .collect();
        if let Some(p) = &self.pairs {
            let unnorm = |kappa: f64| 1.0 + (-2.0 * kappa * h).exp();
            for m in 0..self.components.len() {
                for j in 0..=m {
                    let i = m * (m + 1) / 2 + j;
                    let (pm, pj) = (self.components[m].phase, self.components[j].phase);
                    let (e_s, e_d) = (
                        0.5 * (p.eta_plus[i] + p.eta_minus[i]),
                        0.5 * (p.eta_plus[i] - p.eta_minus[i]),
                    );
                    modes.push(Mode {
                        kappa: p.kappa_sum[i],
                        omega: p.omega_sum[i],
                        phase: pm + pj,
                        velocity: p.vel_sum[i] * unnorm(p.kappa_sum[i]),
                        elevation: e_s,
                        second: true,
                    });
                    modes.push(Mode {
                        kappa: p.kappa_diff[i],
                        omega: p.omega_diff[i],
                        phase: pm - pj,
                        velocity: p.vel_diff[i] * unnorm(p.kappa_diff[i]),
                        elevation: e_d,
                        second: true,
                    });
                }
            }
        }
        crate::modes::Modes {
            depth: h,
            dir: self.dir,
            xi_ref: self.xi_ref,
            reference_time: self.opts.reference_time,
            stretching: self.opts.stretching,
            modes,
        }
    }

    /// Velocity potential φ (m²/s) without stretching, for the boundary-condition tests.
    #[cfg(test)]
    pub(crate) fn potential(&self, x: f64, y: f64, z: f64, t: f64) -> f64 {
        let sc = self.scratch(x, y, t);
        let h = self.depth;
        let g = self.opts.gravity;
        let mut phi = 0.0;
        for i in 0..self.components.len() {
            let c = self.components[i];
            phi += g * c.amplitude / c.omega * cosh_ratio(self.k[i], z, h) * sc.s[i];
        }
        if self.opts.order == Order::Second {
            for m in 0..self.components.len() {
                for j in 0..=m {
                    let (a, b) = (self.components[m], self.components[j]);
                    let tr = transfer(a.omega, self.k[m], b.omega, self.k[j], h, g);
                    let mult = if m == j { 1.0 } else { 2.0 };
                    let aa = mult * a.amplitude * b.amplitude;
                    let (cm, sm, cn, sn) = (sc.c[m], sc.s[m], sc.c[j], sc.s[j]);
                    phi += aa
                        * tr.phi_sum
                        * cosh_ratio(self.k[m] + self.k[j], z, h)
                        * (sm * cn + cm * sn);
                    if m != j {
                        phi += aa
                            * tr.phi_diff
                            * cosh_ratio(self.k[m] - self.k[j], z, h)
                            * (sm * cn - cm * sn);
                    }
                }
            }
        }
        phi
    }
}

impl WaveModel for SpectralWave {
    fn depth(&self) -> f64 {
        self.depth
    }

    fn elevation(&self, x: f64, y: f64, t: f64) -> f64 {
        let (a, b) = self.elevation_parts(x, y, t);
        a + b
    }

    fn velocity(&self, x: f64, y: f64, z: f64, t: f64) -> [f64; 3] {
        let [u, w, _, _] = self.kinematics::<false>(x, y, z, t);
        [u * self.dir[0], u * self.dir[1], w]
    }

    // y enters only as y sin β.
    fn varies_along_y(&self) -> bool {
        self.dir[1] != 0.0
    }

    fn modes(&self) -> Option<crate::modes::Modes> {
        Some(self.mode_sum())
    }

    fn acceleration(&self, x: f64, y: f64, z: f64, t: f64) -> [f64; 3] {
        if self.opts.stretching.needs_eta() {
            // Wheeler's mapping moves with η(t): a central difference keeps ∂z'/∂t in.
            const DT: f64 = 1e-4;
            let a = self.velocity(x, y, z, t + DT);
            let b = self.velocity(x, y, z, t - DT);
            return [
                (a[0] - b[0]) / (2.0 * DT),
                (a[1] - b[1]) / (2.0 * DT),
                (a[2] - b[2]) / (2.0 * DT),
            ];
        }
        let [_, _, du, dw] = self.kinematics::<true>(x, y, z, t);
        [du * self.dir[0], du * self.dir[1], dw]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::regular::RegularWave;

    const G: f64 = 9.81;

    fn opts(order: Order) -> SpectralOptions {
        SpectralOptions {
            order,
            stretching: Stretching::None,
            diagonal: DiagonalDifference::Zero,
            ..Default::default()
        }
    }

    fn three_components() -> Vec<Component> {
        vec![
            Component {
                amplitude: 0.03,
                omega: 3.9,
                phase: 0.3,
            },
            Component {
                amplitude: 0.05,
                omega: 5.2,
                phase: -1.1,
            },
            Component {
                amplitude: 0.02,
                omega: 7.0,
                phase: 2.0,
            },
        ]
    }

    #[test]
    fn one_component_is_stokes_second_order() {
        // Reference: the closed-form Stokes second-order wave of `regular` (itself checked
        // against Dean & Dalrymple 1991). Same physics, independent code path: the general
        // pair kernels and the exponential pair profiles. Tolerance 1e-12 relative.
        let (hgt, period, depth) = (0.12, 1.3, 0.9);
        let omega = std::f64::consts::TAU / period;
        let reg = RegularWave::new(hgt, period, depth)
            .unwrap()
            .with_order(Order::Second)
            .with_stretching(Stretching::None);
        let sp = SpectralWave::new(
            &[Component {
                amplitude: 0.5 * hgt,
                omega,
                phase: 0.0,
            }],
            depth,
            opts(Order::Second),
        )
        .unwrap();
        for &(x, z, t) in &[
            (0.0, 0.0, 0.0),
            (0.4, -0.3, 0.2),
            (1.3, -0.85, 0.9),
            (0.2, 0.05, 0.5),
        ] {
            let (a, b) = (reg.elevation(x, 0.0, t), sp.elevation(x, 0.0, t));
            assert!((a - b).abs() < 1e-12 * hgt, "η {a} {b}");
            let (va, vb) = (reg.velocity(x, 0.0, z, t), sp.velocity(x, 0.0, z, t));
            let (aa, ab) = (
                reg.acceleration(x, 0.0, z, t),
                sp.acceleration(x, 0.0, z, t),
            );
            for c in [0, 2] {
                assert!((va[c] - vb[c]).abs() < 1e-12, "v {va:?} {vb:?}");
                assert!((aa[c] - ab[c]).abs() < 1e-11, "a {aa:?} {ab:?}");
            }
        }
    }

    #[test]
    fn second_order_field_satisfies_free_surface_conditions() {
        // Reference: the second-order boundary-value problem itself (the derivation in
        // `second_order`), checked numerically on a three-component wave:
        // (1) combined condition φ₂,tt + gφ₂,z = −∂t|∇φ₁|² − η₁ ∂z(φ₁,tt + gφ₁,z) at z = 0;
        // (2) Bernoulli η₂ = −(1/g)[φ₂,t + ½|∇φ₁|² + η₁ φ₁,tz] + const at z = 0, the constant
        // being the mean level the Zero diagonal choice removes.
        // Derivatives by central differences (steps 1e-4 s, 1e-4 m): truncation ≈ (ω dt)²/6
        // ≈ 1e-7 relative, round-off ≈ 1e-16·φ/dt² ≈ 1e-10; the forcing terms are ~1e-2 m/s²,
        // so 1e-6 absolute is a tight, honest tolerance.
        let depth = 0.8;
        let comps = three_components();
        let lin = SpectralWave::new(&comps, depth, opts(Order::Linear)).unwrap();
        let full = SpectralWave::new(&comps, depth, opts(Order::Second)).unwrap();
        let phi2 =
            |x: f64, z: f64, t: f64| full.potential(x, 0.0, z, t) - lin.potential(x, 0.0, z, t);
        let (dt, dz) = (1e-4, 1e-4);
        let constant: f64 = comps
            .iter()
            .zip(&lin.k)
            .map(|(c, &k)| {
                let u = G * k / c.omega;
                -c.amplitude
                    * c.amplitude
                    * (0.25 * (u * u + c.omega * c.omega) - 0.5 * c.omega * c.omega)
                    / G
            })
            .sum();
        for &(x, t) in &[(0.0, 0.0), (0.37, 0.41), (-1.2, 2.3), (2.0, -0.7)] {
            let v1 = lin.velocity(x, 0.0, 0.0, t);
            let a1 = lin.acceleration(x, 0.0, 0.0, t);
            let eta1 = lin.elevation(x, 0.0, t);
            let w2 = full.velocity(x, 0.0, 0.0, t)[2] - v1[2];
            let phi2_tt =
                (phi2(x, 0.0, t + dt) - 2.0 * phi2(x, 0.0, t) + phi2(x, 0.0, t - dt)) / (dt * dt);
            let dt_q2 = 2.0 * (v1[0] * a1[0] + v1[2] * a1[2]);
            // ∂z(φ₁,tt + gφ₁,z) = ∂t(∂w₁/∂t) + g ∂w₁/∂z: first differences of the linear
            // field's own w and ∂w/∂t (second differences of φ would amplify round-off).
            let dtt_w = (lin.acceleration(x, 0.0, 0.0, t + dt)[2]
                - lin.acceleration(x, 0.0, 0.0, t - dt)[2])
                / (2.0 * dt);
            let dz_w =
                (lin.velocity(x, 0.0, dz, t)[2] - lin.velocity(x, 0.0, -dz, t)[2]) / (2.0 * dz);
            let dz_l = dtt_w + G * dz_w;
            let residual = phi2_tt + G * w2 + dt_q2 + eta1 * dz_l;
            assert!(
                residual.abs() < 1e-6,
                "combined condition residual {residual:e} at x={x} t={t}"
            );

            let phi2_t = (phi2(x, 0.0, t + dt) - phi2(x, 0.0, t - dt)) / (2.0 * dt);
            let bern = -(phi2_t + 0.5 * (v1[0] * v1[0] + v1[2] * v1[2]) + eta1 * a1[2]) / G;
            let (_, eta2) = full.elevation_parts(x, 0.0, t);
            assert!(
                (eta2 - (bern - constant)).abs() < 1e-8,
                "Bernoulli {eta2} {bern} {constant}"
            );
        }
    }

    #[test]
    fn velocity_is_gradient_of_potential() {
        // Reference: u = ∂φ/∂x, w = ∂φ/∂z with φ from the direct per-pair formula (which
        // uses plain cosh ratios), against the fast exponential-product loop. Central
        // differences, step 1e-5 m: error ~1e-9.
        let depth = 0.8;
        let w = SpectralWave::new(&three_components(), depth, opts(Order::Second)).unwrap();
        let d = 1e-5;
        for &(x, z, t) in &[(0.1, -0.3, 0.2), (1.1, -0.79, 1.3), (-0.5, 0.04, -0.4)] {
            let v = w.velocity(x, 0.0, z, t);
            let ux = (w.potential(x + d, 0.0, z, t) - w.potential(x - d, 0.0, z, t)) / (2.0 * d);
            let wz = (w.potential(x, 0.0, z + d, t) - w.potential(x, 0.0, z - d, t)) / (2.0 * d);
            assert!(
                (v[0] - ux).abs() < 1e-8 && (v[2] - wz).abs() < 1e-8,
                "{v:?} {ux} {wz}"
            );
        }
    }

    #[test]
    fn deep_water_slow_path_equals_fast_path() {
        // Reference: the fast path (exponential products) at a depth where it is still safe,
        // against the per-pair fallback used in deep water. Same formulas, different
        // arithmetic: 1e-12 relative.
        let w = SpectralWave::new(&three_components(), 3.0, opts(Order::Second)).unwrap();
        let p = w.pairs.as_ref().unwrap();
        for &(x, z, t) in &[(0.1, -0.3, 0.2), (0.7, -2.9, 1.0), (0.0, 0.05, 0.0)] {
            let sc = w.scratch(x, 0.0, t);
            let a = w.second_fast::<true>(p, &sc, z);
            let b = w.second_slow::<true>(p, &sc, z);
            for c in 0..4 {
                assert!(
                    (a[c] - b[c]).abs() < 1e-12 * a[c].abs().max(1e-6),
                    "{a:?} {b:?}"
                );
            }
        }
        // very deep water: only the slow path can run, and it must stay finite
        let deep = SpectralWave::new(&three_components(), 500.0, opts(Order::Second)).unwrap();
        let v = deep.velocity(0.0, 0.0, -400.0, 0.0);
        assert!(v.iter().all(|c| c.is_finite()));
    }

    #[test]
    fn pair_timings() {
        // Not a reference test: prints the per-call cost quoted in the module doc
        // (release build; one core). Run with --nocapture to see it.
        use std::time::Instant;
        for n in [32usize, 64, 128, 256] {
            let g = crate::focused::FocusedGroup::builder(0.144, 1.4, 1.0)
                .components(n)
                .build()
                .unwrap();
            let lin = crate::focused::FocusedGroup::builder(0.144, 1.4, 1.0)
                .components(n)
                .order(Order::Linear)
                .build()
                .unwrap();
            let reps = (200_000 / (n * n)).max(20);
            let time = |f: &dyn Fn(usize) -> f64| {
                let t0 = Instant::now();
                let mut acc = 0.0;
                for i in 0..reps {
                    acc += f(i);
                }
                assert!(acc.is_finite());
                t0.elapsed().as_secs_f64() / reps as f64 * 1e6
            };
            let z = |i: usize| -0.9 + 0.8 * (i % 97) as f64 / 97.0;
            let t_lin = time(&|i| lin.velocity(-3.0, 0.0, z(i), 0.001 * i as f64)[0]);
            let t_eta = time(&|i| g.elevation(-3.0, 0.0, 0.001 * i as f64));
            let t_vel = time(&|i| g.velocity(-3.0, 0.0, z(i), 0.001 * i as f64)[0]);
            let t_acc = time(&|i| g.acceleration(-3.0, 0.0, z(i), 0.001 * i as f64)[0]);
            println!(
                "N = {n:3} ({:5} pairs): linear velocity {t_lin:6.2} µs, second-order elevation {t_eta:7.2} µs, velocity {t_vel:7.2} µs, acceleration {t_acc:7.2} µs",
                g.spectral().pair_count()
            );
        }
    }

    #[test]
    fn models_are_object_safe_and_thread_safe() {
        // Reference: the trait contract. All models fit in one Vec<Box<dyn WaveModel>>
        // and can be shared across threads.
        fn send_sync<T: Send + Sync + ?Sized>(_: &T) {}
        let models: Vec<Box<dyn WaveModel>> = vec![
            Box::new(RegularWave::new(0.1, 1.2, 1.0).unwrap()),
            Box::new(
                SpectralWave::new(&three_components(), 1.0, SpectralOptions::default()).unwrap(),
            ),
            Box::new(
                crate::focused::FocusedGroup::builder(0.1, 1.2, 1.0)
                    .components(16)
                    .build()
                    .unwrap(),
            ),
        ];
        send_sync(&models);
        let shared = std::sync::Arc::new(models);
        let s2 = shared.clone();
        let h =
            std::thread::spawn(move || s2.iter().map(|m| m.elevation(0.0, 0.0, 0.0)).sum::<f64>());
        let here: f64 = shared.iter().map(|m| m.elevation(0.0, 0.0, 0.0)).sum();
        assert_eq!(h.join().unwrap(), here);
        let r: &dyn WaveModel = &*shared[0];
        assert_eq!(WaveModel::depth(&r), 1.0);
    }

    #[test]
    fn rejects_duplicate_frequencies() {
        let c = Component {
            amplitude: 0.1,
            omega: 2.0,
            phase: 0.0,
        };
        assert!(SpectralWave::new(&[c, c], 1.0, SpectralOptions::default()).is_err());
        assert!(SpectralWave::new(&[], 1.0, SpectralOptions::default()).is_err());
    }
}
