// The equation of state and the neighbour record of every particle (sph-core's `pack`): position
// relative to the domain origin, density, velocity, P/rho, 1/rho, volume m/rho and kind, in the
// CPU backend's 44-byte layout so both backends' records compare word for word.

struct Params {
    n: u32,
    row: u32,
    // 1: Tait, 0: linear.
    tait: u32,
    // 1: gamma = 7, evaluated by multiplications as the CPU does.
    gamma7: u32,
    b: f32,
    rho0: f32,
    gamma: f32,
    c2: f32,
    mass: f32,
    pad0: u32,
    pad1: u32,
    pad2: u32,
    origin_h: vec4<i32>,
    origin_l: vec4<u32>,
}

@group(0) @binding(0) var<uniform> prm: Params;
// Three words per particle: (x high words, ρ), (v, kind), (x low words, id).
@group(0) @binding(1) var<storage, read> rec: array<vec4<u32>>;
@group(0) @binding(2) var<storage, read_write> packed: array<f32>;

const BUFFER: u32 = 3u;

fn pressure(rho: f32) -> f32 {
    if prm.tait == 0u {
        return prm.c2 * (rho - prm.rho0);
    }
    let x = rho / prm.rho0;
    var xg: f32;
    if prm.gamma7 == 1u {
        let x2 = x * x;
        xg = x2 * x2 * x2 * x;
    } else {
        xg = pow(x, prm.gamma);
    }
    return prm.b * (xg - 1.0);
}

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let i = gid.x + gid.y * prm.row;
    if i >= prm.n {
        return;
    }
    let a = rec[3u * i];
    let b = rec[3u * i + 1u];
    let x = fx_relative(fx_of(a, rec[3u * i + 2u]), Fx(prm.origin_h.xyz, prm.origin_l.xyz));
    let v = bitcast<vec3<f32>>(b.xyz);
    let rho = bitcast<f32>(a.w);
    let p = pressure(rho);
    var kind = b.w;
    // Open-boundary buffers are fluid to their neighbours.
    if kind == BUFFER {
        kind = 0u;
    }
    let o = 11u * i;
    packed[o] = x.x;
    packed[o + 1u] = x.y;
    packed[o + 2u] = x.z;
    packed[o + 3u] = rho;
    packed[o + 4u] = v.x;
    packed[o + 5u] = v.y;
    packed[o + 6u] = v.z;
    packed[o + 7u] = p / rho;
    packed[o + 8u] = 1.0 / rho;
    packed[o + 9u] = prm.mass / rho;
    packed[o + 10u] = bitcast<f32>(kind);
}
