// The damping zones (sph-core's damping): inside a zone the fluid velocity is scaled by
// max(0, 1 − dt β f²), f = min(1, (x − x0)/(x1 − x0)), all of it or only its vertical part.

struct Zone {
    // x0, x1, β, 1 when only the vertical velocity is damped.
    z: vec4<f32>,
}

struct Params {
    n: u32,
    row: u32,
    zones: u32,
    dt: f32,
    zone: array<Zone, 8>,
}

@group(0) @binding(0) var<uniform> prm: Params;
@group(0) @binding(1) var<storage, read_write> rec: array<vec4<u32>>;

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let i = gid.x + gid.y * prm.row;
    if i >= prm.n {
        return;
    }
    let b = rec[3u * i + 1u];
    if b.w != 0u {
        return;
    }
    let x = fx_f32(bitcast<i32>(rec[3u * i].x), rec[3u * i + 2u].x);
    var v = bitcast<vec3<f32>>(b.xyz);
    for (var k = 0u; k < prm.zones; k++) {
        let z = prm.zone[k].z;
        let f = min((x - z.x) / (z.y - z.x), 1.0);
        if f <= 0.0 {
            continue;
        }
        let s = max(1.0 - prm.dt * z.z * f * f, 0.0);
        if z.w == 1.0 {
            v.z *= s;
        } else {
            v *= s;
        }
    }
    rec[3u * i + 1u] = vec4<u32>(bitcast<vec3<u32>>(v), b.w);
}
