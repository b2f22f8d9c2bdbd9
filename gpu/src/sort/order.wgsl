// Sorts each cell's slots by particle index (insertion sort: a cell holds tens of particles), so
// the permutation is the stable counting sort's, the CPU backend's, whatever order the atomic
// slots were taken in.

@group(0) @binding(0) var<uniform> prm: Params;
@group(0) @binding(1) var<storage, read> start: array<u32>;
@group(0) @binding(2) var<storage, read_write> perm: array<u32>;

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let c = gid.x + gid.y * prm.row;
    if c >= prm.n {
        return;
    }
    let a = start[c];
    let b = start[c + 1u];
    for (var i = a + 1u; i < b; i++) {
        let key = perm[i];
        var j = i;
        while j > a && perm[j - 1u] > key {
            perm[j] = perm[j - 1u];
            j--;
        }
        perm[j] = key;
    }
}
