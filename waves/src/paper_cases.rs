//! The six wave groups of Yang et al. (2024), Table 1 (experiments of Esandi et al. 2020).

use crate::focused::{FocusedGroup, FocusedGroupBuilder};

/// One test case of the paper's Table 1. All are in 1 m of water, focused at x = 0
/// (the cylinder's front line), t = 0.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PaperCase {
    /// A = 0.098 m, Tp = 1.2 s, non-breaking.
    T12NB3,
    /// A = 0.1015 m, Tp = 1.2 s, breaking.
    T12BR1,
    /// A = 0.105 m, Tp = 1.2 s, breaking.
    T12BR2,
    /// A = 0.135 m, Tp = 1.4 s, non-breaking.
    T14NB3,
    /// A = 0.1395 m, Tp = 1.4 s, breaking.
    T14BR1,
    /// A = 0.144 m, Tp = 1.4 s, breaking.
    T14BR2,
}

impl PaperCase {
    /// All six cases in the order of Table 1.
    pub const ALL: [PaperCase; 6] = [
        PaperCase::T12NB3,
        PaperCase::T12BR1,
        PaperCase::T12BR2,
        PaperCase::T14NB3,
        PaperCase::T14BR1,
        PaperCase::T14BR2,
    ];

    /// Water depth of the flume (m).
    pub const DEPTH: f64 = 1.0;

    /// The case's name as printed in the paper ("T12NB3").
    pub fn name(self) -> &'static str {
        match self {
            PaperCase::T12NB3 => "T12NB3",
            PaperCase::T12BR1 => "T12BR1",
            PaperCase::T12BR2 => "T12BR2",
            PaperCase::T14NB3 => "T14NB3",
            PaperCase::T14BR1 => "T14BR1",
            PaperCase::T14BR2 => "T14BR2",
        }
    }

    /// Case from its name (case-insensitive).
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL
            .into_iter()
            .find(|c| c.name().eq_ignore_ascii_case(name))
    }

    /// Linear target focus amplitude A_f (m).
    pub fn amplitude(self) -> f64 {
        match self {
            PaperCase::T12NB3 => 0.098,
            PaperCase::T12BR1 => 0.1015,
            PaperCase::T12BR2 => 0.105,
            PaperCase::T14NB3 => 0.135,
            PaperCase::T14BR1 => 0.1395,
            PaperCase::T14BR2 => 0.144,
        }
    }

    /// Peak period T_p (s).
    pub fn peak_period(self) -> f64 {
        match self {
            PaperCase::T12NB3 | PaperCase::T12BR1 | PaperCase::T12BR2 => 1.2,
            _ => 1.4,
        }
    }

    /// Peak wavelength L_p as printed in Table 1 (m).
    pub fn table_peak_wavelength(self) -> f64 {
        if self.peak_period() == 1.2 {
            2.23
        } else {
            2.97
        }
    }

    /// Steepness k_p A_f as printed in Table 1.
    pub fn table_steepness(self) -> f64 {
        match self {
            PaperCase::T12NB3 => 0.275,
            PaperCase::T12BR1 => 0.285,
            PaperCase::T12BR2 => 0.295,
            PaperCase::T14NB3 => 0.285,
            PaperCase::T14BR1 => 0.294,
            PaperCase::T14BR2 => 0.304,
        }
    }

    /// Whether the group breaks in the experiments.
    pub fn breaking(self) -> bool {
        !matches!(self, PaperCase::T12NB3 | PaperCase::T14NB3)
    }

    /// A builder for this case's group (σ = 0.2898, h = 1 m, focus x = 0, t = 0); adjust
    /// order, N or stretching on it, then `build()`.
    pub fn group(self) -> FocusedGroupBuilder {
        FocusedGroup::builder(self.amplitude(), self.peak_period(), Self::DEPTH)
    }
}

impl std::fmt::Display for PaperCase {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dispersion::wavelength;
    use crate::WaveModel;

    #[test]
    fn table_1_is_consistent_with_linear_dispersion() {
        // Reference: Yang et al. (2024) Table 1, L_p to 0.01 m and k_p A to 0.001.
        // L_p agrees within its rounding (±0.005 m). The printed k_p A are our values
        // truncated (not rounded) to three decimals, e.g. T12NB3 0.27585 → 0.275, T14BR1
        // 0.29490 → 0.294, so the check is 0 ≤ ours − printed < 0.001.
        for c in PaperCase::ALL {
            let lp = wavelength(c.peak_period(), PaperCase::DEPTH, 9.81);
            assert!((lp - c.table_peak_wavelength()).abs() < 0.005, "{c}: {lp}");
            let kpa = std::f64::consts::TAU / lp * c.amplitude();
            let gap = kpa - c.table_steepness();
            assert!((0.0..0.001).contains(&gap), "{c}: {kpa}");
        }
    }

    #[test]
    fn names_round_trip_and_groups_build() {
        for c in PaperCase::ALL {
            assert_eq!(PaperCase::from_name(&c.name().to_lowercase()), Some(c));
            let g = c.group().components(32).build().unwrap();
            assert!(g.elevation(0.0, 0.0, 0.0) > c.amplitude());
        }
        assert_eq!(PaperCase::from_name("T99"), None);
        assert_eq!(PaperCase::ALL.iter().filter(|c| c.breaking()).count(), 4);
    }
}
