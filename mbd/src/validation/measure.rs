//! Reading a frequency and an amplitude off a sampled signal.

/// Frequency (Hz) from the zero crossings of `x` (sampled at `t`), each located by linear
/// interpolation; uses whole half-periods between the first and last crossing.
pub fn zero_crossing_frequency(t: &[f64], x: &[f64]) -> f64 {
    let c = crossings(t, x);
    assert!(c.len() >= 3, "too few zero crossings: {}", c.len());
    (c.len() - 1) as f64 / (2.0 * (c[c.len() - 1] - c[0]))
}

pub fn crossings(t: &[f64], x: &[f64]) -> Vec<f64> {
    let mut c = Vec::new();
    for i in 1..x.len() {
        let (a, b) = (x[i - 1], x[i]);
        if (a < 0.0 && b >= 0.0) || (a > 0.0 && b <= 0.0) {
            c.push(t[i - 1] + (t[i] - t[i - 1]) * a / (a - b));
        }
    }
    c
}

/// Largest |x| between consecutive zero crossings: one value per half period.
pub fn half_period_peaks(x: &[f64]) -> Vec<f64> {
    let mut peaks = Vec::new();
    let mut peak: f64 = 0.0;
    for i in 1..x.len() {
        peak = peak.max(x[i].abs());
        if (x[i - 1] < 0.0 && x[i] >= 0.0) || (x[i - 1] > 0.0 && x[i] <= 0.0) {
            peaks.push(peak);
            peak = 0.0;
        }
    }
    peaks
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recovers_a_sampled_sine() {
        let f = 3.7;
        let t: Vec<f64> = (0..20_000).map(|i| i as f64 * 1e-4).collect();
        let x: Vec<f64> = t
            .iter()
            .map(|t| (std::f64::consts::TAU * f * t + 0.3).sin())
            .collect();
        let m = zero_crossing_frequency(&t, &x);
        assert!((m / f - 1.0).abs() < 1e-6, "{m}");
    }
}
