//! The fixed-point arithmetic of fx.wgsl on the device, against the same sums in f64.

#[cfg(test)]
mod tests {
    use crate::buffer;
    use crate::kernel::{encoder, submit, Kernel};

    /// Each item: a position (two words), a step in metres; out: the position plus the step,
    /// and the position rounded once to f32.
    const SRC: &str = r#"
struct Params { n: u32, row: u32, pad0: u32, pad1: u32 }
@group(0) @binding(0) var<uniform> prm: Params;
@group(0) @binding(1) var<storage, read_write> io: array<vec4<u32>>;
@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let i = gid.x;
    if i >= prm.n { return; }
    let x = fx_of(io[3u * i], io[3u * i + 1u]);
    let d = bitcast<vec3<f32>>(io[3u * i + 2u].xyz);
    let y = fx_add(x, d);
    io[3u * i] = vec4<u32>(bitcast<vec3<u32>>(y.h), 0u);
    io[3u * i + 1u] = vec4<u32>(y.l, 0u);
    io[3u * i + 2u] = vec4<u32>(bitcast<vec3<u32>>(fx_f32v(x)), 0u);
}
"#;

    /// Sums of a position and a step are exact to the truncation of the step below 2⁻⁴⁰ m, in
    /// either direction and across zero; the conversion to f32 is the f64 value rounded once.
    #[test]
    fn fixed_point_sums_are_exact_and_round_once() {
        let Ok(dev) = crate::Device::open(None) else {
            return;
        };
        let src: &'static str = Box::leak(format!("{}{}", include_str!("fx.wgsl"), SRC).into());
        let k = Kernel::new(&dev, "fx", src, "main", 64);
        let mut s = 0x1234_5678_9abc_def0u64;
        let mut rnd = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let n = 3000;
        let mut cases = vec![];
        for j in 0..n {
            let scale = [1e-6, 1e-3, 1.0, 8.0, 1000.0][j % 5];
            let x = [rnd() * scale, rnd() * 16.0, -rnd().abs() * 1e-9];
            let d = [rnd() as f32 * 1e-4, rnd() as f32 * 3.0, 1e-12f32];
            cases.push((x, d));
        }
        let mut data = vec![];
        for (x, d) in &cases {
            let (h, l) = crate::fixed3(*x);
            data.push([h[0] as u32, h[1] as u32, h[2] as u32, 0]);
            data.push([l[0], l[1], l[2], 0]);
            let d = d.map(f32::to_bits);
            data.push([d[0], d[1], d[2], 0]);
        }
        let io = buffer::upload(&dev, "io", &data);
        let mut enc = encoder(&dev, "fx");
        k.record(&dev, &mut enc, n as u32, &[0, 0], &[&io]);
        submit(&dev, enc);
        let out: Vec<[u32; 4]> = buffer::read_back(&dev, &io, 3 * n).unwrap();
        let unit = 1.0 / crate::FIXED_PER_M;
        for (j, (x, d)) in cases.iter().enumerate() {
            for a in 0..3 {
                let xf = crate::unfixed(crate::fixed(x[a]).0 as u32, crate::fixed(x[a]).1);
                let want = xf + d[a] as f64;
                let got = crate::unfixed(out[3 * j][a], out[3 * j + 1][a]);
                assert!(
                    (got - want).abs() <= unit,
                    "case {j} axis {a}: {got} vs {want}"
                );
                let r = f32::from_bits(out[3 * j + 2][a]);
                assert_eq!(r, xf as f32, "case {j} axis {a}: rounding of {xf}");
            }
        }
    }
}
