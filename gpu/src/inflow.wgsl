// The inlet's wave model at the open boundaries' new points: each point's imposed velocity
// summed over its zone's modes (sph-core's InflowModes, from the wave model's `modes`), in
// f32, added to what the host put in the point's record (the level control's extra normal
// velocity). Per mode: u = U C(κ, z') cos ψ, w = U S(κ, z') sin ψ with C, S the cosh and sinh
// ratios written with exponentials of non-positive arguments only, so that no deep-water
// mode overflows; ψ = Θ + κ Δξ, with Θ, the phase at the zone's plane, reduced to [0, 2π) by
// the host in f64 and Δξ a short distance from the plane, so f32 loses no phase over a long
// run.

struct Zone {
    // First mode, first-order modes, second-order modes after them, stretching rule (0 none,
    // 1 vertical, 2 extrapolation, 3 Wheeler).
    a: vec4<u32>,
    // The ramp's factor f, f times the current, the depth h, pad.
    b: vec4<f32>,
    // The heading (cos β, sin β), pad.
    c: vec4<f32>,
}

struct Params {
    n: u32,
    row: u32,
    pad0: u32,
    pad1: u32,
    zone: array<Zone, 4>,
}

@group(0) @binding(0) var<uniform> prm: Params;
// Per mode: κ, Θ, U / (1 + e^{−2κh}), tanh κh.
@group(0) @binding(1) var<storage, read> modes: array<vec4<f32>>;
// Per point: Δξ, z − swl, η − swl (the model's own η, for Wheeler), its zone + 1 as bits
// (0: the host gave its velocity).
@group(0) @binding(2) var<storage, read> at: array<vec4<u32>>;
// The points' records: (x high words, ρ), (v, kind), (x low words, id).
@group(0) @binding(3) var<storage, read_write> rec: array<vec4<u32>>;

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let i = gid.x + gid.y * prm.row;
    if i >= prm.n {
        return;
    }
    let zi = at[i].w;
    if zi == 0u {
        return;
    }
    let p = bitcast<vec3<f32>>(at[i].xyz);
    let z = prm.zone[zi - 1u];
    let h = z.b.z;
    let zr = max(p.y, -h);
    let rule = z.a.w;
    // Above the still-water level Vertical holds every mode at z = 0, Extrapolation the
    // second-order ones; Wheeler maps the column onto −h ≤ z' ≤ 0.
    var ze = zr;
    if rule == 3u {
        ze = h * (zr - p.z) / (h + p.z);
    }
    let above = zr > 0.0 && (rule == 1u || rule == 2u);
    let first_end = z.a.x + z.a.y;
    let end = first_end + z.a.z;
    var u = 0.0;
    var w = 0.0;
    for (var j = z.a.x; j < end; j++) {
        let m = modes[j];
        let k = m.x;
        let psi = m.y + k * p.x;
        var cu: f32;
        var sw: f32;
        if above {
            // The values at z = 0: U and U tanh κh (U = Un (1 + e^{−2κh}) = 2 Un / (1 + t)).
            let big_u = 2.0 * m.z / (1.0 + m.w);
            cu = big_u;
            sw = big_u * m.w;
            if rule == 2u && j < first_end {
                cu += big_u * zr * k * m.w;
                sw += big_u * zr * k;
            }
        } else {
            let e1 = exp(k * ze);
            let e2 = exp(-2.0 * k * (ze + h));
            cu = m.z * e1 * (1.0 + e2);
            sw = m.z * e1 * (1.0 - e2);
        }
        u += cu * cos(psi);
        w += sw * sin(psi);
    }
    let f = z.b.x;
    let add = vec3<f32>(f * u * z.c.x + z.b.y, f * u * z.c.y, f * w);
    let r = rec[3u * i + 1u];
    let v = bitcast<vec3<f32>>(r.xyz) + add;
    rec[3u * i + 1u] = vec4<u32>(bitcast<vec3<u32>>(v), r.w);
}
