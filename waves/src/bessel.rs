//! Bessel functions J₀, J₁, Y₀, Y₁ of real positive argument, and J₁′, Y₁′, for the
//! MacCamy–Fuchs diffraction force.
//!
//! Method (Abramowitz & Stegun 1964, chapter 9):
//! - x ≤ 12: the ascending series 9.1.10 (J_n) and 9.1.11/9.1.13 (Y_n). The largest term
//!   is about e^x/(2πx)·… ≲ 4e3 at x = 12, so cancellation costs ≲ 4 digits there and
//!   none below x ≈ 3;
//! - x > 12: Hankel's asymptotic expansions 9.2.5–9.2.10, summed until the terms stop
//!   decreasing; the smallest term is ~e^{−2x}, below 1e-10 at x = 12 and falling fast.
//!
//! Measured against mpmath (tests below): absolute error < 1e-14 for x ≤ 5,
//! < 2e-12 for 5 < x ≤ 12, < 1e-10 just above the switch, < 1e-14 for x ≥ 25.
//! MacCamy–Fuchs needs ka ≲ 3 for any realistic cylinder, where it is at full precision.

use std::f64::consts::{FRAC_2_PI, FRAC_PI_4, PI};

const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;
const SWITCH: f64 = 12.0;

/// J₀(x), x ≥ 0.
pub fn j0(x: f64) -> f64 {
    if x > SWITCH {
        asymptotic(0.0, x).0
    } else {
        series_j(0, x)
    }
}

/// J₁(x), x ≥ 0.
pub fn j1(x: f64) -> f64 {
    if x > SWITCH {
        asymptotic(1.0, x).0
    } else {
        series_j(1, x)
    }
}

/// Y₀(x), x > 0.
pub fn y0(x: f64) -> f64 {
    if x > SWITCH {
        return asymptotic(0.0, x).1;
    }
    // A&S 9.1.13: Y₀ = (2/π)(ln(x/2) + γ) J₀ + (2/π) Σ_{k≥1} (−1)^{k+1} H_k (x²/4)^k/(k!)²
    let q = 0.25 * x * x;
    let mut term = 1.0;
    let mut harmonic = 0.0;
    let mut sum = 0.0;
    for k in 1..200 {
        let kf = k as f64;
        term *= -q / (kf * kf);
        harmonic += 1.0 / kf;
        let add = -term * harmonic;
        sum += add;
        if add.abs() < 1e-17 * sum.abs() && k > 2 {
            break;
        }
    }
    FRAC_2_PI * (((0.5 * x).ln() + EULER_GAMMA) * series_j(0, x) + sum)
}

/// Y₁(x), x > 0.
pub fn y1(x: f64) -> f64 {
    if x > SWITCH {
        return asymptotic(1.0, x).1;
    }
    // A&S 9.1.11 with n = 1:
    // Y₁ = −2/(πx) + (2/π) ln(x/2) J₁ − (x/(2π)) Σ_{k≥0} (ψ(k+1) + ψ(k+2)) (−x²/4)^k/(k!(k+1)!)
    // with ψ(k+1) = −γ + H_k.
    let q = 0.25 * x * x;
    let mut term = 1.0; // (−q)^k/(k!(k+1)!)
    let mut h_k = 0.0; // H_k
    let mut sum = 0.0;
    for k in 0..200 {
        let kf = k as f64;
        if k > 0 {
            term *= -q / (kf * (kf + 1.0));
            h_k += 1.0 / kf;
        }
        let h_k1 = h_k + 1.0 / (kf + 1.0);
        let add = term * (h_k + h_k1 - 2.0 * EULER_GAMMA);
        sum += add;
        if add.abs() < 1e-17 * sum.abs() && k > 2 {
            break;
        }
    }
    -2.0 / (PI * x) + FRAC_2_PI * (0.5 * x).ln() * series_j(1, x) - x / (2.0 * PI) * sum
}

/// J₁′(x) = J₀(x) − J₁(x)/x (A&S 9.1.27).
pub fn j1_prime(x: f64) -> f64 {
    j0(x) - j1(x) / x
}

/// Y₁′(x) = Y₀(x) − Y₁(x)/x (A&S 9.1.27).
pub fn y1_prime(x: f64) -> f64 {
    y0(x) - y1(x) / x
}

/// Ascending series A&S 9.1.10: J_n = (x/2)^n Σ (−x²/4)^k/(k!(n+k)!).
fn series_j(n: u32, x: f64) -> f64 {
    let q = 0.25 * x * x;
    let mut term = 1.0;
    for i in 1..=n {
        term *= 0.5 * x / i as f64;
    }
    let mut sum = term;
    for k in 1..200 {
        let kf = k as f64;
        term *= -q / (kf * (kf + n as f64));
        sum += term;
        if term.abs() < 1e-17 * sum.abs() {
            break;
        }
    }
    sum
}

/// Hankel's expansion (A&S 9.2.5, 9.2.9, 9.2.10) for (J_ν, Y_ν), large x.
fn asymptotic(nu: f64, x: f64) -> (f64, f64) {
    let mu = 4.0 * nu * nu;
    let mut p = 1.0;
    let mut q = 0.0;
    let mut term: f64 = 1.0;
    let mut last = f64::INFINITY;
    for k in 1..100 {
        let kf = k as f64;
        let odd = 2.0 * kf - 1.0;
        term *= (mu - odd * odd) / (kf * 8.0 * x);
        if term.abs() >= last || term == 0.0 {
            break; // the series is asymptotic: stop at its smallest term
        }
        last = term.abs();
        // k = 1, 2, 3, 4, … contribute +Q, −P, −Q, +P, …
        match k % 4 {
            1 => q += term,
            2 => p -= term,
            3 => q -= term,
            _ => p += term,
        }
        if term.abs() < 1e-17 {
            break;
        }
    }
    let chi = x - (0.5 * nu + 0.25) * PI;
    let (s, c) = chi.sin_cos();
    let amp = (FRAC_2_PI / x).sqrt();
    let _ = FRAC_PI_4;
    (amp * (p * c - q * s), amp * (p * s + q * c))
}

#[cfg(test)]
mod tests {
    use super::*;

    // Reference values: A&S Table 9.1 (10 digits at x = 1, 2, 5, 10) extended to 17 digits
    // with mpmath 1.3 (25-digit arithmetic) at the other points.
    // (x, J0, J1, Y0, Y1); digits kept as printed by mpmath, beyond f64 on purpose.
    #[allow(clippy::excessive_precision)]
    const TABLE: [(f64, f64, f64, f64, f64); 12] = [
        (
            0.1,
            0.997_501_562_066_040_03,
            0.049_937_526_036_242,
            -1.534_238_651_350_366_8,
            -6.458_951_094_702_026_6,
        ),
        (
            0.2,
            0.990_024_972_239_576_39,
            0.099_500_832_639_236_001,
            -1.081_105_322_372_115_1,
            -3.323_824_988_111_847,
        ),
        (
            1.0,
            0.765_197_686_557_966_55,
            0.440_050_585_744_933_52,
            0.088_256_964_215_676_958,
            -0.781_212_821_300_288_72,
        ),
        (
            2.0,
            0.223_890_779_141_235_67,
            0.576_724_807_756_873_39,
            0.510_375_672_649_745_12,
            -0.107_032_431_540_937_55,
        ),
        (
            5.0,
            -0.177_596_771_314_338_3,
            -0.327_579_137_591_465_22,
            -0.308_517_625_249_033_78,
            0.147_863_143_391_226_84,
        ),
        (
            8.0,
            0.171_650_807_137_553_91,
            0.234_636_346_853_914_62,
            0.223_521_489_387_566_22,
            -0.158_060_461_731_247_49,
        ),
        (
            10.0,
            -0.245_935_764_451_348_34,
            0.043_472_746_168_861_437,
            0.055_671_167_283_599_391,
            0.249_015_424_206_953_88,
        ),
        (
            12.0,
            0.047_689_310_796_833_537,
            -0.223_447_104_490_627_61,
            -0.225_237_312_634_361_43,
            -0.057_099_218_260_896_521,
        ),
        (
            15.0,
            -0.014_224_472_826_780_773,
            0.205_104_038_613_522_76,
            0.205_464_296_038_918_26,
            0.021_073_628_036_873_512,
        ),
        (
            25.0,
            0.096_266_783_275_958_116,
            -0.125_350_249_580_289_9,
            -0.127_249_432_268_006_14,
            -0.098_829_964_783_237_41,
        ),
        (
            50.0,
            0.055_812_327_669_251_815,
            -0.097_511_828_125_175_138,
            -0.098_064_995_470_077_079,
            -0.056_795_668_562_014_768,
        ),
        (
            100.0,
            0.019_985_850_304_223_122,
            -0.077_145_352_014_112_158,
            -0.077_244_313_365_083_152,
            -0.020_372_312_002_759_793,
        ),
    ];

    #[test]
    fn matches_tabulated_values() {
        // Tolerance by range, from the error analysis in the module doc: cancellation in
        // the series grows like e^x/x, the asymptotic remainder falls like e^{−2x}.
        for (x, j0r, j1r, y0r, y1r) in TABLE {
            let tol = if x <= 5.0 {
                1e-14
            } else if x <= 12.0 {
                2e-12
            } else if x < 25.0 {
                1e-10
            } else {
                1e-14
            };
            for (got, want, name) in [
                (j0(x), j0r, "J0"),
                (j1(x), j1r, "J1"),
                (y0(x), y0r, "Y0"),
                (y1(x), y1r, "Y1"),
            ] {
                assert!(
                    (got - want).abs() < tol,
                    "{name}({x}) = {got}, table {want}"
                );
            }
        }
    }

    #[test]
    fn a_and_s_ten_digit_values() {
        // Reference: A&S Table 9.1 as quoted in the brief, J1(1) = 0.4400505857,
        // Y1(1) = −0.7812128213, given to 10 decimals: ±5e-11.
        assert!((j1(1.0) - 0.440_050_585_7).abs() < 5e-11);
        assert!((y1(1.0) + 0.781_212_821_3).abs() < 5e-11);
    }

    #[test]
    fn wronskian_holds_everywhere() {
        // Reference: A&S 9.1.16, J₁(x)Y₀(x) − J₀(x)Y₁(x) = 2/(πx), an identity independent
        // of any table. Swept over 0.05..60 including the series/asymptotic switch.
        let mut x = 0.05;
        while x < 60.0 {
            let w = j1(x) * y0(x) - j0(x) * y1(x);
            let expect = 2.0 / (PI * x);
            let tol = if (9.0..20.0).contains(&x) {
                1e-10
            } else {
                1e-13
            };
            assert!(
                (w - expect).abs() < tol * expect.max(1.0),
                "x={x}: {w} vs {expect}"
            );
            x *= 1.07;
        }
    }

    #[test]
    fn derivatives_match_finite_differences() {
        // Reference: central differences of J₁, Y₁ with step d = 1e-5. Truncation is
        // d² f‴/6: ≲ 1e-10 for J₁, but Y₁ ~ −2/(πx) has f‴ ~ 12/(πx⁴) ≈ 4600 at x = 0.17,
        // so its check is relative (1e-7 of Y₁′ ≈ 2/(πx²)).
        for x in [0.17, 0.23, 1.0, 3.0, 7.5] {
            let d = 1e-5;
            let fj = (j1(x + d) - j1(x - d)) / (2.0 * d);
            let fy = (y1(x + d) - y1(x - d)) / (2.0 * d);
            assert!((j1_prime(x) - fj).abs() < 1e-9);
            assert!((y1_prime(x) - fy).abs() < 1e-7 * fy.abs().max(1.0));
        }
    }
}
