// Reorders one particle array by the sort's permutation: slot k takes particle perm[k].

@group(0) @binding(0) var<uniform> prm: Params;
@group(0) @binding(1) var<storage, read> perm: array<u32>;
@group(0) @binding(2) var<storage, read> src: array<vec4<f32>>;
@group(0) @binding(3) var<storage, read_write> dst: array<vec4<f32>>;

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let k = gid.x + gid.y * prm.row;
    if k >= prm.n {
        return;
    }
    dst[k] = src[perm[k]];
}
