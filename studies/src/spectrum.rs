//! Amplitude spectra of sampled records (a force Fx(t), a hinge angle), by rustfft.
//!
//! The record is resampled to a uniform step by linear interpolation, its mean removed, a Hann
//! window applied, and the one-sided amplitude scaled by the window's coherent gain, so that a
//! sinusoid of amplitude A shows a peak of height A. The frequency resolution is 1/duration,
//! refined by zero-padding to four times the next power of two (the peak is interpolated, the
//! resolution of two nearby tones is still 1/duration).

use rustfft::num_complex::Complex;
use rustfft::FftPlanner;

#[derive(Clone, Debug, PartialEq)]
pub struct Spectrum {
    /// Bin spacing after zero-padding (Hz).
    pub df: f64,
    /// Frequency resolution of the record itself, 1/duration (Hz).
    pub resolution: f64,
    pub freq: Vec<f64>,
    pub amp: Vec<f64>,
}

/// The spectrum of `samples` (time, value), resampled at `dt`.
pub fn amplitude_spectrum(samples: &[(f64, f64)], dt: f64) -> Option<Spectrum> {
    let v = resample(samples, dt)?;
    let n = v.len();
    if n < 8 {
        return None;
    }
    let mean = v.iter().sum::<f64>() / n as f64;
    let hann =
        |i: usize| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / (n - 1) as f64).cos();
    let gain: f64 = (0..n).map(hann).sum::<f64>() / n as f64;
    let m = 4 * n.next_power_of_two();
    let mut buf: Vec<Complex<f64>> = (0..m)
        .map(|i| Complex::new(if i < n { (v[i] - mean) * hann(i) } else { 0.0 }, 0.0))
        .collect();
    FftPlanner::new().plan_fft_forward(m).process(&mut buf);
    let df = 1.0 / (m as f64 * dt);
    let half = m / 2;
    let scale = 2.0 / (n as f64 * gain);
    Some(Spectrum {
        df,
        resolution: 1.0 / (n as f64 * dt),
        freq: (0..=half).map(|k| k as f64 * df).collect(),
        amp: buf[..=half].iter().map(|c| c.norm() * scale).collect(),
    })
}

/// `samples` (time, value), sorted in time, linearly interpolated at t0 + i dt from the first
/// sample's time t0 to the last's; `None` for an empty record or a step that is not positive.
pub fn resample(samples: &[(f64, f64)], dt: f64) -> Option<Vec<f64>> {
    let (t0, t1) = (samples.first()?.0, samples.last()?.0);
    if dt.is_nan() || dt <= 0.0 {
        return None;
    }
    let n = ((t1 - t0) / dt).floor() as usize + 1;
    let mut v = Vec::with_capacity(n);
    let mut j = 0;
    for i in 0..n {
        let t = t0 + i as f64 * dt;
        while j + 2 < samples.len() && samples[j + 1].0 < t {
            j += 1;
        }
        let (a, b) = (samples[j], samples[(j + 1).min(samples.len() - 1)]);
        let w = if b.0 > a.0 {
            (t - a.0) / (b.0 - a.0)
        } else {
            0.0
        };
        v.push(a.1 + w.clamp(0.0, 1.0) * (b.1 - a.1));
    }
    Some(v)
}

impl Spectrum {
    /// The highest peak with f_lo ≤ f ≤ f_hi: (frequency, amplitude), the frequency refined by
    /// a parabola through the three bins around it.
    pub fn peak(&self, f_lo: f64, f_hi: f64) -> Option<(f64, f64)> {
        let k = (1..self.amp.len() - 1)
            .filter(|&k| self.freq[k] >= f_lo && self.freq[k] <= f_hi)
            .max_by(|&a, &b| self.amp[a].total_cmp(&self.amp[b]))?;
        Some(self.refined(k))
    }

    /// The highest local maximum with f_lo ≤ f ≤ f_hi at least one record resolution from
    /// `away` (another line's frequency): the line a weak peak has to stand above to be told
    /// from the band's noise. None when the band holds no other local maximum.
    pub fn next_peak(&self, f_lo: f64, f_hi: f64, away: f64) -> Option<(f64, f64)> {
        let a = &self.amp;
        let k = (1..a.len() - 1)
            .filter(|&k| self.freq[k] >= f_lo && self.freq[k] <= f_hi)
            .filter(|&k| a[k] >= a[k - 1] && a[k] > a[k + 1])
            .filter(|&k| (self.freq[k] - away).abs() >= self.resolution)
            .max_by(|&x, &y| a[x].total_cmp(&a[y]))?;
        Some(self.refined(k))
    }

    fn refined(&self, k: usize) -> (f64, f64) {
        let (a, b, c) = (self.amp[k - 1], self.amp[k], self.amp[k + 1]);
        let den = a - 2.0 * b + c;
        let shift = if den != 0.0 { 0.5 * (a - c) / den } else { 0.0 };
        (self.freq[k] + shift * self.df, b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sinusoid_peaks_at_its_frequency_and_amplitude() {
        // The paper's hinge frequency on top of a slow wave load.
        let s: Vec<(f64, f64)> = (0..4000)
            .map(|i| {
                let t = i as f64 * 1e-3;
                let w = 2.0 * std::f64::consts::PI;
                (
                    t,
                    2.0 * (w * 6.466 * t).sin() + 10.0 * (w * 0.7 * t).sin() + 3.0,
                )
            })
            .collect();
        let sp = amplitude_spectrum(&s, 2e-3).unwrap();
        let (f, a) = sp.peak(3.0, 20.0).unwrap();
        assert!((f - 6.466).abs() < 0.1 * sp.resolution, "{f}");
        assert!((a - 2.0).abs() < 0.03 * 2.0, "{a}");
        // The band's next line is the tone's first Hann sidelobe (−31 dB, 2.7% of it).
        let (_, next) = sp.next_peak(3.0, 20.0, f).unwrap();
        assert!(next < 0.03 * a, "{next}");
        let (f, a) = sp.peak(0.3, 2.0).unwrap();
        assert!(
            (f - 0.7).abs() < 0.2 * sp.resolution && (a - 10.0).abs() < 0.5,
            "{f} {a}"
        );
    }

    #[test]
    fn next_peak_finds_a_weaker_line_in_the_band() {
        let w = 2.0 * std::f64::consts::PI;
        let s: Vec<(f64, f64)> = (0..4000)
            .map(|i| {
                let t = i as f64 * 1e-3;
                let tones = 2.0 * (w * 6.5 * t).sin() + 0.7 * (w * 9.0 * t).sin();
                (t, tones + 10.0 * (w * 0.7 * t).sin())
            })
            .collect();
        let sp = amplitude_spectrum(&s, 2e-3).unwrap();
        let (f1, _) = sp.peak(3.0, 12.0).unwrap();
        let (f2, a2) = sp.next_peak(3.0, 12.0, f1).unwrap();
        assert!((f2 - 9.0).abs() < 0.1 * sp.resolution, "{f2}");
        assert!((a2 - 0.7).abs() < 0.05 * 0.7, "{a2}");
        // Nothing else stands in a band that holds only the weaker line's flank.
        assert!(
            sp.next_peak(8.5, 9.5, f2).is_none_or(|p| p.1 < 0.05),
            "{sp:?}"
        );
    }
}
