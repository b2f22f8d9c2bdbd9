//! The secondary load cycle: a rebound of the horizontal force after its main peak, while the
//! force is still positive (Grue et al. 1993; Li et al. 2022 find it once kA exceeds
//! 0.3 tanh(kh); Yang et al. 2024, Section 4, Fig. 8). A smoothed record that only falls from
//! the peak to its down-crossing has none.

/// The rebound after the peak and, as its noise floor, the same measure on the rising limb.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoadCycle {
    /// Largest rise above the running minimum between the peak and the first down-crossing
    /// (N), and the time it tops out (s).
    pub secondary: f64,
    pub secondary_t: f64,
    /// Largest fall below the running maximum between the last up-crossing and the peak (N):
    /// how far the record wiggles where a wave load only rises, so a rebound below it is noise.
    pub rising_wiggle: f64,
}

/// Measures `s` (a smoothed force record) around its main peak at `peak_t`, at most `reach`
/// seconds either side.
pub fn load_cycle(s: &[(f64, f64)], peak_t: f64, reach: f64) -> LoadCycle {
    let none = LoadCycle {
        secondary: 0.0,
        secondary_t: peak_t,
        rising_wiggle: 0.0,
    };
    let Some(ip) = s.iter().position(|p| p.0 >= peak_t) else {
        return none;
    };
    let inside = |p: &(f64, f64)| p.1 > 0.0 && (p.0 - peak_t).abs() <= reach;
    let mut out = none;
    let mut low = s[ip].1;
    for p in s[ip..].iter().take_while(|p| inside(p)) {
        low = low.min(p.1);
        if p.1 - low > out.secondary {
            out.secondary = p.1 - low;
            out.secondary_t = p.0;
        }
    }
    let start = s[..=ip]
        .iter()
        .rposition(|p| !inside(p))
        .map_or(0, |i| i + 1);
    let mut high = f64::NEG_INFINITY;
    for p in &s[start..=ip] {
        high = high.max(p.1);
        out.rising_wiggle = out.rising_wiggle.max(high - p.1);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    fn record(extra: impl Fn(f64) -> f64) -> Vec<(f64, f64)> {
        (0..=700)
            .map(|i| {
                let t = -1.4 + i as f64 * 0.004;
                (t, 50.0 * (TAU * t / 1.4).cos() + extra(t))
            })
            .collect()
    }

    #[test]
    fn a_plain_wave_load_has_no_secondary_cycle() {
        let c = load_cycle(&record(|_| 0.0), 0.0, 0.7);
        assert!(c.secondary < 1e-9 && c.rising_wiggle < 1e-9, "{c:?}");
    }

    /// A 10 N bump 0.2 s after the peak, where the load falls at 175 N/s, rebounds by a few
    /// newtons; the same bump before the peak shows on the rising limb only, by the same
    /// amount (the measure is symmetric in time).
    #[test]
    fn a_rebound_after_the_peak_is_found_and_a_dip_before_it_is_noise() {
        let bump = |t: f64, at: f64, a: f64| a * (-((t - at) / 0.03).powi(2)).exp();
        let c = load_cycle(&record(|t| bump(t, 0.2, 10.0)), 0.0, 0.7);
        assert!(c.secondary > 2.0 && c.secondary < 10.0, "{c:?}");
        assert!((c.secondary_t - 0.2).abs() < 0.05, "{c:?}");
        assert!(c.rising_wiggle < 1e-9, "{c:?}");
        let d = load_cycle(&record(|t| bump(t, -0.2, 10.0)), 0.0, 0.7);
        assert!(d.secondary < 1e-9, "{d:?}");
        assert!((d.rising_wiggle - c.secondary).abs() < 1e-6, "{d:?} {c:?}");
    }
}
