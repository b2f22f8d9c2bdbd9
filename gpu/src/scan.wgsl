// Exclusive prefix sum, one level: each workgroup scans 256 values in workgroup memory, writes
// them back exclusive and leaves its total in `sums`; `add` then adds each block's scanned
// total to its values.

@group(0) @binding(0) var<uniform> prm: Params;
@group(0) @binding(1) var<storage, read_write> values: array<u32>;
@group(0) @binding(2) var<storage, read_write> sums: array<u32>;

const BLOCK: u32 = 256u;
var<workgroup> tile: array<u32, 256>;

@compute @workgroup_size(256)
fn block(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let b = wid.x + wid.y * (prm.row / BLOCK);
    let i = b * BLOCK + lid.x;
    var v = 0u;
    if i < prm.n {
        v = values[i];
    }
    tile[lid.x] = v;
    workgroupBarrier();
    // Hillis–Steele inclusive scan.
    for (var d = 1u; d < BLOCK; d = d * 2u) {
        var t = 0u;
        if lid.x >= d {
            t = tile[lid.x - d];
        }
        workgroupBarrier();
        tile[lid.x] = tile[lid.x] + t;
        workgroupBarrier();
    }
    if i < prm.n {
        values[i] = tile[lid.x] - v;
    }
    if lid.x == BLOCK - 1u {
        sums[b] = tile[lid.x];
    }
}

@compute @workgroup_size(256)
fn add(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let b = wid.x + wid.y * (prm.row / BLOCK);
    let i = b * BLOCK + lid.x;
    if i < prm.n {
        values[i] = values[i] + sums[b];
    }
}
