// Reorders the particle records by the sort's permutation: slot k takes particle perm[k]'s
// `stride` words; `cells` puts the cells in slot order the same way.

struct Params {
    n: u32,
    row: u32,
    stride: u32,
    pad0: u32,
}

@group(0) @binding(0) var<uniform> prm: Params;
@group(0) @binding(1) var<storage, read> perm: array<u32>;
// Words moved as integers: a record holds integer and float words alike.
@group(0) @binding(2) var<storage, read> src: array<vec4<u32>>;
@group(0) @binding(3) var<storage, read_write> dst: array<vec4<u32>>;

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let k = gid.x + gid.y * prm.row;
    if k >= prm.n {
        return;
    }
    let s = prm.stride;
    let src_at = perm[k] * s;
    for (var j = 0u; j < s; j++) {
        dst[k * s + j] = src[src_at + j];
    }
}
