// Binning: wraps periodic coordinates, gives each particle its cell (0xffffffff outside the
// domain) and counts the particles of each cell. The cell rule is sph-core's Grid::sort, on the
// f32 positions relative to the origin.

struct Params {
    n: u32,
    row: u32,
    ncell: u32,
    pad0: u32,
    nx: u32,
    ny: u32,
    nz: u32,
    pad1: u32,
    inv_cell: vec4<f32>,
    extent: vec4<f32>,
    periodic: vec4<u32>,
}

@group(0) @binding(0) var<uniform> prm: Params;
@group(0) @binding(1) var<storage, read_write> xr: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read_write> cell: array<u32>;
@group(0) @binding(3) var<storage, read_write> count: array<atomic<u32>>;

const OUT: u32 = 0xffffffffu;

fn wrap(v: f32, ext: f32) -> f32 {
    if v < 0.0 {
        return v + ext;
    }
    if v >= ext {
        return v - ext;
    }
    return v;
}

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let i = gid.x + gid.y * prm.row;
    if i >= prm.n {
        return;
    }
    var p = xr[i];
    if prm.periodic.x == 1u {
        p.x = wrap(p.x, prm.extent.x);
    }
    if prm.periodic.y == 1u {
        p.y = wrap(p.y, prm.extent.y);
    }
    xr[i] = p;
    let n = vec3<f32>(f32(prm.nx), f32(prm.ny), f32(prm.nz));
    var v = p.xyz * prm.inv_cell.xyz;
    // After a wrap, rounding can land exactly on the far edge.
    if prm.periodic.x == 1u && v.x >= n.x && v.x < n.x + 1e-6 {
        v.x = n.x - 0.5;
    }
    if prm.periodic.y == 1u && v.y >= n.y && v.y < n.y + 1e-6 {
        v.y = n.y - 0.5;
    }
    // NaN fails every comparison and is outside.
    let inside = all(v >= vec3<f32>(0.0)) && all(v < n);
    if !inside {
        cell[i] = OUT;
        return;
    }
    let c = vec3<u32>(v);
    let k = c.x + prm.nx * (c.y + prm.ny * c.z);
    cell[i] = k;
    atomicAdd(&count[k], 1u);
}
