// 1 for each sorted fluid particle, 0 for the others and for the extra last word, so that the
// exclusive prefix sum is the number of fluid particles before each index (sph-core's
// Grid::fluid_before).

@group(0) @binding(0) var<uniform> prm: Params;
// The sorted records, three words per particle (kind in the second's fourth word).
@group(0) @binding(1) var<storage, read> rec: array<vec4<u32>>;
@group(0) @binding(2) var<storage, read_write> flags: array<u32>;

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let k = gid.x + gid.y * prm.row;
    if k >= prm.n {
        return;
    }
    var f = 0u;
    if k + 1u < prm.n && rec[3u * k + 1u].w == 0u {
        f = 1u;
    }
    flags[k] = f;
}
