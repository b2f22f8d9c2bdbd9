// Binning: wraps periodic coordinates, gives each particle its cell (0xffffffff outside the
// domain) and counts the particles of each cell. The cell rule is sph-core's Grid::sort, on the
// position relative to the origin in one f32 word (the pair loop's).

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
    origin_h: vec4<i32>,
    origin_l: vec4<u32>,
    period_h: vec4<i32>,
    period_l: vec4<u32>,
}

@group(0) @binding(0) var<uniform> prm: Params;
// Three words per particle: (x high words, ρ), (v, kind), (x low words, id).
@group(0) @binding(1) var<storage, read_write> rec: array<vec4<u32>>;
@group(0) @binding(2) var<storage, read_write> cell: array<u32>;
@group(0) @binding(3) var<storage, read_write> count: array<atomic<u32>>;

const OUT: u32 = 0xffffffffu;

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let i = gid.x + gid.y * prm.row;
    if i >= prm.n {
        return;
    }
    let a = rec[3u * i];
    let c = rec[3u * i + 2u];
    var x = fx_of(a, c);
    let o = Fx(prm.origin_h.xyz, prm.origin_l.xyz);
    var r = fx_relative(x, o);
    // One period back or forward where a periodic coordinate left its side (exact).
    let per = vec3<bool>(prm.periodic.x == 1u, prm.periodic.y == 1u, false);
    let below = per & (r < vec3<f32>(0.0));
    let above = per & (r >= prm.extent.xyz);
    if any(below | above) {
        let zero = Fx(vec3<i32>(0), vec3<u32>(0u));
        let period = Fx(prm.period_h.xyz, prm.period_l.xyz);
        let back = fx_neg(period);
        let shift = Fx(
            select(select(zero.h, back.h, above), period.h, below),
            select(select(zero.l, back.l, above), period.l, below),
        );
        x = fx_sum(x, shift);
        rec[3u * i] = vec4<u32>(bitcast<vec3<u32>>(x.h), a.w);
        rec[3u * i + 2u] = vec4<u32>(x.l, c.w);
        r = fx_relative(x, o);
    }
    let n = vec3<f32>(f32(prm.nx), f32(prm.ny), f32(prm.nz));
    var v = r * prm.inv_cell.xyz;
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
    let k3 = vec3<u32>(v);
    let k = k3.x + prm.nx * (k3.y + prm.ny * k3.z);
    cell[i] = k;
    atomicAdd(&count[k], 1u);
}
