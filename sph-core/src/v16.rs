//! Sixteen f32 lanes in one AVX-512 register, for the pair loop's AVX-512 build.
//!
//! Sixteen candidates are evaluated at once and added into the same eight running sums as the
//! eight-lane builds: the low eight lanes, then the high eight, which is the order in which the
//! eight-lane builds add two consecutive groups. So this build gives their bits, and a CPU with
//! AVX-512 computes what one without it does. A group of sixteen whose one half holds no
//! candidate within 2h adds that half's masked zeros where an eight-lane build passes it over;
//! adding zero leaves a sum as it is.
//!
//! Sound only on a CPU with AVX-512F; the loops make these values only inside their AVX-512
//! build, which runs where the CPU said it has it.

use crate::v8::avx::A8;
use crate::v8::Lane;
use std::arch::x86_64::*;
use std::ops::{Add, BitAnd, Div, Mul, Sub};

#[derive(Clone, Copy)]
pub struct A16(__m512);

/// A mask of sixteen lanes, one bit each.
#[derive(Clone, Copy)]
pub struct K16(__mmask16);

const IOTA16: [f32; 16] = [
    0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0,
];

macro_rules! binary {
    ($tr:ident, $f:ident, $op:ident) => {
        impl $tr for A16 {
            type Output = A16;
            #[inline(always)]
            fn $f(self, o: A16) -> A16 {
                // SAFETY: see the module's doc.
                A16(unsafe { $op(self.0, o.0) })
            }
        }
    };
}
binary!(Add, add, _mm512_add_ps);
binary!(Sub, sub, _mm512_sub_ps);
binary!(Mul, mul, _mm512_mul_ps);
binary!(Div, div, _mm512_div_ps);

impl BitAnd for K16 {
    type Output = K16;
    #[inline(always)]
    fn bitand(self, o: K16) -> K16 {
        K16(self.0 & o.0)
    }
}

impl A16 {
    /// The low and the high eight lanes.
    #[inline(always)]
    fn halves(self) -> (A8, A8) {
        // SAFETY: see the module's doc.
        unsafe {
            let lo = _mm512_castps512_ps256(self.0);
            let hi = _mm256_castpd_ps(_mm512_extractf64x4_pd::<1>(_mm512_castps_pd(self.0)));
            (A8(lo), A8(hi))
        }
    }
}

// SAFETY (every block below): see the module's doc.
impl Lane for A16 {
    type Mask = K16;
    type Sum = A8;
    const WIDTH: usize = 16;

    #[inline(always)]
    fn splat(x: f32) -> Self {
        A16(unsafe { _mm512_set1_ps(x) })
    }

    #[inline(always)]
    fn load(v: &[f32], j: usize) -> Self {
        let s = &v[j..j + 16];
        A16(unsafe { _mm512_loadu_ps(s.as_ptr()) })
    }

    #[inline(always)]
    fn iota() -> Self {
        A16(unsafe { _mm512_loadu_ps(IOTA16.as_ptr()) })
    }

    #[inline(always)]
    fn sqrt(self) -> Self {
        A16(unsafe { _mm512_sqrt_ps(self.0) })
    }

    #[inline(always)]
    fn abs(self) -> Self {
        A16(unsafe { _mm512_abs_ps(self.0) })
    }

    #[inline(always)]
    fn max(self, o: Self) -> Self {
        // As maxps: the second operand unless the first is greater.
        A16(unsafe { _mm512_max_ps(self.0, o.0) })
    }

    #[inline(always)]
    fn lt(self, o: Self) -> K16 {
        K16(unsafe { _mm512_cmp_ps_mask::<_CMP_LT_OQ>(self.0, o.0) })
    }

    #[inline(always)]
    fn gt(self, o: Self) -> K16 {
        K16(unsafe { _mm512_cmp_ps_mask::<_CMP_GT_OQ>(self.0, o.0) })
    }

    #[inline(always)]
    fn select(m: K16, a: A16, b: A16) -> A16 {
        // The blend takes its second operand where the mask is set.
        A16(unsafe { _mm512_mask_blend_ps(m.0, b.0, a.0) })
    }

    #[inline(always)]
    fn any(m: K16) -> bool {
        m.0 != 0
    }

    #[inline(always)]
    fn add_to(self, sum: A8) -> A8 {
        let (lo, hi) = self.halves();
        (sum + lo) + hi
    }

    #[inline(always)]
    fn max_into(self, sum: A8) -> A8 {
        let (lo, hi) = self.halves();
        sum.max(lo).max(hi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::v8::Lane8;

    /// Each operation acts lane by lane, and the sums take the low eight lanes, then the high.
    #[test]
    fn acts_lane_by_lane_and_adds_low_then_high() {
        if !std::arch::is_x86_feature_detected!("avx512f") {
            println!("no AVX-512 on this CPU: nothing to check");
            return;
        }
        // SAFETY: the CPU has AVX-512F.
        unsafe { check() }
    }

    #[target_feature(enable = "avx512f")]
    unsafe fn check() {
        let v: Vec<f32> = (0..20).map(|i| i as f32).collect();
        let a = A16::load(&v, 2);
        let b = A16::splat(9.5);
        let lanes = |x: A16| {
            let (lo, hi) = x.halves();
            let mut out = lo.to_array().to_vec();
            out.extend(hi.to_array());
            out
        };
        assert_eq!(lanes(a)[15], 17.0);
        assert_eq!(lanes(A16::iota())[11], 11.0);
        assert_eq!(lanes((a - b).abs())[0], 7.5);
        assert_eq!(lanes(A16::splat(16.0).sqrt())[9], 4.0);
        assert_eq!(lanes(A16::splat(1.0) / (a + A16::splat(1.0)))[0], 1.0 / 3.0);
        let m = a.lt(b);
        assert!(A16::any(m) && !A16::any(a.gt(A16::splat(17.0))));
        let s = lanes(A16::select(m & a.gt(A16::splat(4.0)), a, A16::splat(-1.0)));
        assert_eq!(&s[..9], &[-1.0, -1.0, -1.0, 5.0, 6.0, 7.0, 8.0, 9.0, -1.0]);
        let sum = a.add_to(A8::from_array([0.5; 8]));
        assert_eq!(sum.to_array()[0], (0.5 + 2.0) + 10.0);
        assert_eq!(a.max_into(A8::from_array([12.0; 8])).to_array()[1], 12.0);
        assert_eq!(a.max_into(A8::from_array([12.0; 8])).to_array()[7], 17.0);
    }
}
