// The cell of each slot: cell_of[k] = cell[perm[k]], the grid's cell_of in slot order.

@group(0) @binding(0) var<uniform> prm: Params;
@group(0) @binding(1) var<storage, read> perm: array<u32>;
@group(0) @binding(2) var<storage, read> cell: array<u32>;
@group(0) @binding(3) var<storage, read_write> cell_of: array<u32>;

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let k = gid.x + gid.y * prm.row;
    if k >= prm.n {
        return;
    }
    cell_of[k] = cell[perm[k]];
}
