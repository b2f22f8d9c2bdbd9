// Positions in fixed point: a 64-bit integer count of 2⁻⁴⁰ m (9e-13 m, ±8,388 km), held as a
// signed high word and an unsigned low word per coordinate. WGSL has no f64, and one f32 word
// of an absolute position loses the sub-micrometre steps a slow particle takes in a long run.
// Integer sums are exact whatever the shader compiler does (a float two-sum is not: Mesa
// reassociates float arithmetic and folded its error term to zero), and X · 2⁻⁴⁰ is exactly
// an f64, so a checkpoint restores the device's positions bit for bit.

struct Fx {
    h: vec3<i32>,
    l: vec3<u32>,
}

// x + d: |d| (metres) becomes ⌊|d|·2⁸⌋ whole high-word units and the fraction in 2⁻⁴⁰ units
// (both exact in f32: a power-of-two scale, and the fraction of a positive number), truncated
// below 2⁻⁴⁰ m; the sign is applied in integers.
fn fx_add(x: Fx, d: vec3<f32>) -> Fx {
    let s = d * 256.0;
    let a = abs(s);
    let ah = floor(a);
    let m = Fx(vec3<i32>(ah), vec3<u32>((a - ah) * 4294967296.0));
    let n = fx_neg(m);
    let neg = s < vec3<f32>(0.0);
    return fx_sum(x, Fx(select(m.h, n.h, neg), select(m.l, n.l, neg)));
}

// a + b, exact (wrapping).
fn fx_sum(a: Fx, b: Fx) -> Fx {
    let l = a.l + b.l;
    let carry = select(vec3<i32>(0), vec3<i32>(1), l < a.l);
    return Fx(a.h + b.h + carry, l);
}

// −a, exact.
fn fx_neg(a: Fx) -> Fx {
    let l = ~a.l + vec3<u32>(1u);
    let carry = select(vec3<i32>(0), vec3<i32>(1), l == vec3<u32>(0u));
    return Fx(~a.h + carry, l);
}

// One coordinate (h·2³² + l)·2⁻⁴⁰ rounded once to the nearest f32 (ties to even).
fn fx_f32(h: i32, l: u32) -> f32 {
    var hi = bitcast<u32>(h);
    var lo = l;
    let neg = h < 0;
    if neg {
        lo = ~lo + 1u;
        hi = ~hi + select(0u, 1u, lo == 0u);
    }
    if hi == 0u && lo == 0u {
        return 0.0;
    }
    var lz = countLeadingZeros(hi);
    if hi == 0u {
        lz = 32u + countLeadingZeros(lo);
    }
    // The leading 1 to bit 63 (shifts of 32 or more are not defined in WGSL).
    if lz >= 32u {
        hi = lo << (lz - 32u);
        lo = 0u;
    } else if lz > 0u {
        hi = (hi << lz) | (lo >> (32u - lz));
        lo = lo << lz;
    }
    var m = hi >> 8u;
    let half = (hi >> 7u) & 1u;
    let sticky = ((hi & 0x7fu) | lo) != 0u;
    if half == 1u && (sticky || (m & 1u) == 1u) {
        m += 1u;
    }
    // The leading bit's weight: 2^(63 − lz) units of 2⁻⁴⁰.
    var e = 63 - i32(lz) - 40;
    if m == 0x1000000u {
        m = 0x800000u;
        e += 1;
    }
    let bits = (u32(e + 127) << 23u) | (m & 0x7fffffu) | select(0u, 0x80000000u, neg);
    return bitcast<f32>(bits);
}

fn fx_f32v(x: Fx) -> vec3<f32> {
    return vec3<f32>(fx_f32(x.h.x, x.l.x), fx_f32(x.h.y, x.l.y), fx_f32(x.h.z, x.l.z));
}

// x − o in one f32 word, as the CPU's pair loop reads positions: the difference rounded once.
fn fx_relative(x: Fx, o: Fx) -> vec3<f32> {
    return fx_f32v(fx_sum(x, fx_neg(o)));
}

// The position of record i (its first and third words).
fn fx_of(a: vec4<u32>, c: vec4<u32>) -> Fx {
    return Fx(bitcast<vec3<i32>>(a.xyz), c.xyz);
}
