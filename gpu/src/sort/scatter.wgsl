// Each particle takes a slot in its cell's range; the order within a cell is fixed after.

@group(0) @binding(0) var<uniform> prm: Params;
@group(0) @binding(1) var<storage, read> cell: array<u32>;
@group(0) @binding(2) var<storage, read_write> cursor: array<atomic<u32>>;
@group(0) @binding(3) var<storage, read_write> perm: array<u32>;

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let i = gid.x + gid.y * prm.row;
    if i >= prm.n {
        return;
    }
    let c = cell[i];
    if c == 0xffffffffu {
        return;
    }
    let slot = atomicAdd(&cursor[c], 1u);
    perm[slot] = i;
}
