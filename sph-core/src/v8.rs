//! The pair loop's lanes, in three builds behind one trait ([`Lane`]): [`V8`], a loop over eight
//! lanes per operation (any CPU: the compiler makes of it what vectors the target has); on
//! x86-64 `avx::A8`, one AVX instruction per operation; and `crate::v16::A16`, sixteen lanes
//! in one AVX-512 register. Every operation is one IEEE operation per lane, with nothing fused
//! or reassociated, and every build adds its terms into eight running sums ([`Lane::Sum`]) in
//! the same order (sixteen lanes as their low eight, then their high eight), so all three give
//! the same bits.

use std::ops::{Add, BitAnd, Div, Mul, Sub};

/// Lanes of f32 and the operations the pair loop uses.
pub trait Lane:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self>
{
    type Mask: Copy + BitAnd<Output = Self::Mask>;
    /// The eight running sums these lanes are added into.
    type Sum: Lane8;
    /// The number of lanes.
    const WIDTH: usize;
    fn splat(x: f32) -> Self;
    /// The [`Lane::WIDTH`] entries of `v` from `j`.
    fn load(v: &[f32], j: usize) -> Self;
    /// Each lane's index, 0, 1, 2, …
    fn iota() -> Self;
    fn sqrt(self) -> Self;
    fn abs(self) -> Self;
    /// `self` where it is the larger, else `o` (as x86's max: no NaN reaches the lanes).
    fn max(self, o: Self) -> Self;
    fn lt(self, o: Self) -> Self::Mask;
    fn gt(self, o: Self) -> Self::Mask;
    /// `a` where the mask is set, else `b`.
    fn select(m: Self::Mask, a: Self, b: Self) -> Self;
    fn any(m: Self::Mask) -> bool;
    /// `sum` with the lanes added, eight at a time in lane order.
    fn add_to(self, sum: Self::Sum) -> Self::Sum;
    /// The larger of `sum` and the lanes, lane by lane modulo eight.
    fn max_into(self, sum: Self::Sum) -> Self::Sum;
}

/// Eight lanes, which hold the running sums of every build.
pub trait Lane8: Lane<Sum = Self> {
    fn from_array(a: [f32; LANES]) -> Self;
    fn to_array(self) -> [f32; LANES];

    /// The lanes added in a fixed tree.
    #[inline(always)]
    fn sum(self) -> f32 {
        let v = self.to_array();
        ((v[0] + v[1]) + (v[2] + v[3])) + ((v[4] + v[5]) + (v[6] + v[7]))
    }

    /// The largest lane (at least 0).
    #[inline(always)]
    fn max_lane(self) -> f32 {
        self.to_array().iter().fold(0.0f32, |m, &v| m.max(v))
    }
}

/// Lane l's index, as eight lanes.
const IOTA: [f32; LANES] = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0];

pub const LANES: usize = 8;

#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C, align(32))]
pub struct V8(pub [f32; LANES]);

/// A lane mask: all bits set where true.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C, align(32))]
pub struct M8([u32; LANES]);

#[inline(always)]
fn map(f: impl Fn(usize) -> f32) -> V8 {
    let mut r = [0.0; LANES];
    for (l, v) in r.iter_mut().enumerate() {
        *v = f(l);
    }
    V8(r)
}

#[inline(always)]
fn mask(f: impl Fn(usize) -> bool) -> M8 {
    let mut r = [0u32; LANES];
    for (l, v) in r.iter_mut().enumerate() {
        *v = if f(l) { u32::MAX } else { 0 };
    }
    M8(r)
}

impl Lane for V8 {
    type Mask = M8;
    type Sum = V8;
    const WIDTH: usize = LANES;

    #[inline(always)]
    fn splat(x: f32) -> Self {
        V8([x; LANES])
    }

    #[inline(always)]
    fn load(v: &[f32], j: usize) -> Self {
        V8(v[j..j + LANES].try_into().unwrap())
    }

    #[inline(always)]
    fn iota() -> Self {
        V8(IOTA)
    }

    #[inline(always)]
    fn sqrt(self) -> Self {
        map(|l| self.0[l].sqrt())
    }

    #[inline(always)]
    fn abs(self) -> Self {
        map(|l| self.0[l].abs())
    }

    #[inline(always)]
    fn max(self, o: Self) -> Self {
        map(|l| {
            if self.0[l] > o.0[l] {
                self.0[l]
            } else {
                o.0[l]
            }
        })
    }

    #[inline(always)]
    fn lt(self, o: Self) -> M8 {
        mask(|l| self.0[l] < o.0[l])
    }

    #[inline(always)]
    fn gt(self, o: Self) -> M8 {
        mask(|l| self.0[l] > o.0[l])
    }

    #[inline(always)]
    fn select(m: M8, a: V8, b: V8) -> V8 {
        map(|l| f32::from_bits((a.0[l].to_bits() & m.0[l]) | (b.0[l].to_bits() & !m.0[l])))
    }

    #[inline(always)]
    fn any(m: M8) -> bool {
        m.0.iter().fold(0, |a, &m| a | m) != 0
    }

    #[inline(always)]
    fn add_to(self, sum: V8) -> V8 {
        sum + self
    }

    #[inline(always)]
    fn max_into(self, sum: V8) -> V8 {
        sum.max(self)
    }
}

impl Lane8 for V8 {
    #[inline(always)]
    fn from_array(a: [f32; LANES]) -> Self {
        V8(a)
    }

    #[inline(always)]
    fn to_array(self) -> [f32; LANES] {
        self.0
    }
}

impl BitAnd for M8 {
    type Output = M8;
    #[inline(always)]
    fn bitand(self, o: M8) -> M8 {
        let mut r = [0u32; LANES];
        for l in 0..LANES {
            r[l] = self.0[l] & o.0[l];
        }
        M8(r)
    }
}

macro_rules! binary {
    ($tr:ident, $f:ident, $op:tt) => {
        impl $tr for V8 {
            type Output = V8;
            #[inline(always)]
            fn $f(self, o: V8) -> V8 {
                map(|l| self.0[l] $op o.0[l])
            }
        }
    };
}
binary!(Add, add, +);
binary!(Sub, sub, -);
binary!(Mul, mul, *);
binary!(Div, div, /);

/// The AVX build: one instruction per operation.
///
/// Sound only on a CPU with AVX; the pair loop makes these values only inside its AVX2 build,
/// which runs where the CPU said it has AVX2.
#[cfg(target_arch = "x86_64")]
pub(crate) mod avx {
    use super::{Lane, Lane8, IOTA, LANES};
    use std::arch::x86_64::*;
    use std::ops::{Add, BitAnd, Div, Mul, Sub};

    #[derive(Clone, Copy)]
    pub struct A8(pub(crate) __m256);

    #[derive(Clone, Copy)]
    pub struct AM(__m256);

    macro_rules! binary {
        ($tr:ident, $f:ident, $op:ident) => {
            impl $tr for A8 {
                type Output = A8;
                #[inline(always)]
                fn $f(self, o: A8) -> A8 {
                    // SAFETY: see the module's doc.
                    A8(unsafe { $op(self.0, o.0) })
                }
            }
        };
    }
    binary!(Add, add, _mm256_add_ps);
    binary!(Sub, sub, _mm256_sub_ps);
    binary!(Mul, mul, _mm256_mul_ps);
    binary!(Div, div, _mm256_div_ps);

    impl BitAnd for AM {
        type Output = AM;
        #[inline(always)]
        fn bitand(self, o: AM) -> AM {
            // SAFETY: see the module's doc.
            AM(unsafe { _mm256_and_ps(self.0, o.0) })
        }
    }

    // SAFETY (every block below): see the module's doc.
    impl Lane for A8 {
        type Mask = AM;
        type Sum = A8;
        const WIDTH: usize = LANES;

        #[inline(always)]
        fn splat(x: f32) -> Self {
            A8(unsafe { _mm256_set1_ps(x) })
        }

        #[inline(always)]
        fn load(v: &[f32], j: usize) -> Self {
            let s = &v[j..j + LANES];
            A8(unsafe { _mm256_loadu_ps(s.as_ptr()) })
        }

        #[inline(always)]
        fn iota() -> Self {
            A8::from_array(IOTA)
        }

        #[inline(always)]
        fn sqrt(self) -> Self {
            A8(unsafe { _mm256_sqrt_ps(self.0) })
        }

        #[inline(always)]
        fn abs(self) -> Self {
            A8(unsafe { _mm256_andnot_ps(_mm256_set1_ps(-0.0), self.0) })
        }

        #[inline(always)]
        fn max(self, o: Self) -> Self {
            // maxps gives its second operand unless the first is greater, as V8's max.
            A8(unsafe { _mm256_max_ps(self.0, o.0) })
        }

        #[inline(always)]
        fn lt(self, o: Self) -> AM {
            AM(unsafe { _mm256_cmp_ps::<_CMP_LT_OQ>(self.0, o.0) })
        }

        #[inline(always)]
        fn gt(self, o: Self) -> AM {
            AM(unsafe { _mm256_cmp_ps::<_CMP_GT_OQ>(self.0, o.0) })
        }

        #[inline(always)]
        fn select(m: AM, a: A8, b: A8) -> A8 {
            A8(unsafe { _mm256_blendv_ps(b.0, a.0, m.0) })
        }

        #[inline(always)]
        fn any(m: AM) -> bool {
            unsafe { _mm256_movemask_ps(m.0) != 0 }
        }

        #[inline(always)]
        fn add_to(self, sum: A8) -> A8 {
            sum + self
        }

        #[inline(always)]
        fn max_into(self, sum: A8) -> A8 {
            sum.max(self)
        }
    }

    impl Lane8 for A8 {
        #[inline(always)]
        fn from_array(a: [f32; LANES]) -> Self {
            A8(unsafe { _mm256_loadu_ps(a.as_ptr()) })
        }

        #[inline(always)]
        fn to_array(self) -> [f32; LANES] {
            let mut a = [0.0; LANES];
            unsafe { _mm256_storeu_ps(a.as_mut_ptr(), self.0) };
            a
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check<T: Lane8>() {
        let a = T::from_array([0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]);
        let b = T::splat(3.5);
        assert_eq!((a + b).to_array()[7], 10.5);
        assert_eq!((a * T::splat(2.0) - b).to_array()[0], -3.5);
        assert_eq!((T::splat(1.0) / (a + T::splat(1.0))).to_array()[1], 0.5);
        let m = a.lt(b);
        assert!(T::any(m));
        assert!(!T::any(a.gt(T::splat(7.0))));
        let s = T::select(m & b.gt(a), a, T::splat(-1.0));
        assert_eq!(s.to_array(), [0.0, 1.0, 2.0, 3.0, -1.0, -1.0, -1.0, -1.0]);
        assert_eq!(a.sum(), 28.0);
        assert_eq!((T::splat(0.0) - a).max(T::splat(-2.5)).max_lane(), 0.0);
        assert_eq!((a - T::splat(4.0)).abs().to_array()[0], 4.0);
        assert_eq!(T::splat(16.0).sqrt().to_array()[3], 4.0);
        let v: Vec<f32> = (0..12).map(|i| i as f32).collect();
        assert_eq!(T::load(&v, 3).to_array()[7], 10.0);
    }

    #[test]
    fn both_builds_act_lane_by_lane_and_masks_select() {
        check::<V8>();
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            check::<avx::A8>();
        }
    }
}
