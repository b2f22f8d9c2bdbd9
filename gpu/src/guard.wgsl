// The instability guard's search (sph-core's guard::check): the lowest-index fluid particle
// whose position, velocity or density is not finite or whose density is outside the band,
// kept as n − index with an atomic maximum (0: none), so the host reads one word a step.
// Finiteness is tested on the bits: a shader compiler may assume no NaN or infinity.

struct Params {
    n: u32,
    row: u32,
    rho_min: f32,
    rho_max: f32,
}

@group(0) @binding(0) var<uniform> prm: Params;
@group(0) @binding(1) var<storage, read> rec: array<vec4<u32>>;
@group(0) @binding(2) var<storage, read_write> stats: array<atomic<u32>>;

fn finite(bits: u32) -> bool {
    return (bits & 0x7f800000u) != 0x7f800000u;
}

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
    // Fixed-point positions are always finite; a NaN step leaves them wrapped, not NaN, but
    // it leaves the velocity NaN, which is caught here.
    let rho_bits = rec[3u * i].w;
    let rho = bitcast<f32>(rho_bits);
    let ok = finite(rho_bits) && finite(b.x) && finite(b.y) && finite(b.z)
        && rho >= prm.rho_min && rho <= prm.rho_max;
    if !ok {
        atomicMax(&stats[5], prm.n - i);
    }
}
