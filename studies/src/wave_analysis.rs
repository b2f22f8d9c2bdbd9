//! Wave records → numbers: zero-up-crossing height and period, the complex amplitude of one
//! frequency, and the two-gauge reflection analysis of Goda and Suzuki (1976).

/// A record (t, η) restricted to [t0, t1].
fn window(s: &[(f64, f64)], t0: f64, t1: f64) -> Vec<(f64, f64)> {
    s.iter()
        .copied()
        .filter(|p| p.0 >= t0 && p.0 <= t1)
        .collect()
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WaveStats {
    /// Mean crest-to-trough height of the complete zero-up-crossing waves (m).
    pub height: f64,
    /// Mean period between up-crossings (s), from the first to the last crossing.
    pub period: f64,
    /// Mean level over the complete waves, first to last up-crossing (m): a window cut
    /// mid-wave would bias it by up to H/(2π n) for n waves.
    pub mean: f64,
    pub waves: usize,
}

/// Zero-up-crossing analysis about the window's mean; crossings are interpolated linearly.
/// None with fewer than one complete wave.
pub fn zero_crossing(s: &[(f64, f64)], t0: f64, t1: f64) -> Option<WaveStats> {
    let w = window(s, t0, t1);
    if w.len() < 3 {
        return None;
    }
    let mean = w.iter().map(|p| p.1).sum::<f64>() / w.len() as f64;
    let mut ups = vec![];
    for i in 1..w.len() {
        let (a, b) = (w[i - 1].1 - mean, w[i].1 - mean);
        if a < 0.0 && b >= 0.0 {
            ups.push((i, w[i - 1].0 + (w[i].0 - w[i - 1].0) * (-a) / (b - a)));
        }
    }
    if ups.len() < 2 {
        return None;
    }
    let mut hs = vec![];
    for p in ups.windows(2) {
        let seg = &w[p[0].0..p[1].0];
        let hi = seg.iter().map(|q| q.1).fold(f64::NEG_INFINITY, f64::max);
        let lo = seg.iter().map(|q| q.1).fold(f64::INFINITY, f64::min);
        hs.push(hi - lo);
    }
    let n = hs.len();
    let whole = &w[ups[0].0..ups[n].0];
    Some(WaveStats {
        height: hs.iter().sum::<f64>() / n as f64,
        period: (ups[n].1 - ups[0].1) / n as f64,
        mean: whole.iter().map(|p| p.1).sum::<f64>() / whole.len() as f64,
        waves: n,
    })
}

/// The complex amplitude Z (re, im) of frequency ω over a whole number of periods from t0
/// (as many as fit before t1), so that η ≈ Re(Z e^{iωt}) + mean; trapezoidal sums of the
/// record's own samples.
pub fn harmonic(s: &[(f64, f64)], t0: f64, t1: f64, omega: f64) -> Option<(f64, f64)> {
    let period = std::f64::consts::TAU / omega;
    let n = ((t1 - t0) / period).floor();
    if n < 1.0 {
        return None;
    }
    let w = window(s, t0, t0 + n * period);
    if w.len() < 8 {
        return None;
    }
    let mean = w.iter().map(|p| p.1).sum::<f64>() / w.len() as f64;
    let (mut a, mut b, mut span) = (0.0, 0.0, 0.0);
    for q in w.windows(2) {
        let dt = q[1].0 - q[0].0;
        let f = |p: (f64, f64)| {
            (
                (p.1 - mean) * (omega * p.0).cos(),
                (p.1 - mean) * (omega * p.0).sin(),
            )
        };
        let (c0, s0) = f(q[0]);
        let (c1, s1) = f(q[1]);
        a += 0.5 * (c0 + c1) * dt;
        b += 0.5 * (s0 + s1) * dt;
        span += dt;
    }
    // η = A cos ωt + B sin ωt, A = 2⟨η cos⟩, B = 2⟨η sin⟩; Re(Z e^{iωt}) with Z = A − iB.
    Some((2.0 * a / span, -2.0 * b / span))
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reflection {
    pub incident: f64,
    pub reflected: f64,
    /// K_r = reflected / incident amplitude.
    pub coefficient: f64,
}

/// Goda and Suzuki (1976): gauges at x1 and x1 + dx see Z1 = a_I + a_R and
/// Z2 = a_I e^{−ik dx} + a_R e^{ik dx}; solved for the incident and reflected amplitudes.
/// Singular when k dx is a multiple of π (dx = L/4 is best).
pub fn reflection_two_gauge(
    g1: &[(f64, f64)],
    g2: &[(f64, f64)],
    dx: f64,
    k: f64,
    omega: f64,
    t0: f64,
    t1: f64,
) -> Option<Reflection> {
    let z1 = harmonic(g1, t0, t1, omega)?;
    let z2 = harmonic(g2, t0, t1, omega)?;
    let s = (k * dx).sin();
    if s.abs() < 0.1 {
        return None;
    }
    let mul = |a: (f64, f64), b: (f64, f64)| (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0);
    let e_p = ((k * dx).cos(), (k * dx).sin());
    let e_m = (e_p.0, -e_p.1);
    // a_I = (Z1 e^{ikΔ} − Z2) / (2i sin kΔ), a_R = (Z2 − Z1 e^{−ikΔ}) / (2i sin kΔ).
    let ai = {
        let t = mul(z1, e_p);
        (t.0 - z2.0, t.1 - z2.1)
    };
    let ar = {
        let t = mul(z1, e_m);
        (z2.0 - t.0, z2.1 - t.1)
    };
    let m = |c: (f64, f64)| (c.0 * c.0 + c.1 * c.1).sqrt() / (2.0 * s.abs());
    let (i, r) = (m(ai), m(ar));
    Some(Reflection {
        incident: i,
        reflected: r,
        coefficient: r / i,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference: a synthetic record with known incident and reflected waves (the method's
    /// own model); the analysis must return them to 1e-3.
    #[test]
    fn recovers_a_synthetic_reflection_and_height() {
        let (a_i, a_r, k, w) = (0.025, 0.005, 2.79, 5.236);
        let rec = |x: f64| -> Vec<(f64, f64)> {
            (0..3000)
                .map(|i| {
                    let t = i as f64 * 0.01;
                    (
                        t,
                        a_i * (k * x - w * t).cos() + a_r * (k * x + w * t + 0.7).cos(),
                    )
                })
                .collect()
        };
        let r = reflection_two_gauge(&rec(1.0), &rec(1.5625), 0.5625, k, w, 2.0, 28.0).unwrap();
        assert!((r.incident - a_i).abs() < 1e-4, "{r:?}");
        assert!((r.coefficient - 0.2).abs() < 1e-3, "{r:?}");
        let s = zero_crossing(&rec(0.0), 0.0, 30.0).unwrap();
        assert!((s.period - std::f64::consts::TAU / w).abs() < 1e-3, "{s:?}");
        assert!(s.height <= 2.0 * (a_i + a_r) + 1e-9 && s.height >= 2.0 * (a_i - a_r));
        assert!(s.mean.abs() < 2e-4, "{s:?}");
    }

    /// Reference: a second-order Stokes record, whose crest-to-trough height is exactly twice
    /// its first harmonic, with a ripple at 9.5ω of 0.3 of the amplitude. The ripple adds
    /// zero crossings (twice the waves), which take 30% off the zero-crossing height; the
    /// first harmonic at ω all but ignores it and keeps the height to 1e-3 relative.
    #[test]
    fn first_harmonic_keeps_the_height_under_ripple() {
        let (a, a2, w) = (0.025, 0.004, 5.236);
        let rec: Vec<(f64, f64)> = (0..3600)
            .map(|i| {
                let t = i as f64 * 0.005;
                let th = w * t;
                (
                    t,
                    a * th.cos() + a2 * (2.0 * th).cos() + 0.3 * a * (9.5 * th).cos(),
                )
            })
            .collect();
        let z = harmonic(&rec, 0.0, 18.0, w).unwrap();
        let h1 = 2.0 * z.0.hypot(z.1);
        assert!((h1 / (2.0 * a) - 1.0).abs() < 1e-3, "{h1}");
        let zc = zero_crossing(&rec, 0.0, 18.0).unwrap();
        let periods = 18.0 * w / std::f64::consts::TAU;
        assert!(
            (zc.waves as f64) > 1.5 * periods,
            "the ripple should add crossings: {zc:?}"
        );
        assert!(zc.height < 0.8 * 2.0 * a, "{zc:?}");
    }
}
