// The neighbour search around a cell (sph-core's Grid::for_each_range), for the kernels that
// gather over neighbours: the rows of cells within REACH of the cell, each a contiguous slot
// range, in the CPU's order (for each z, each y, the wrapped left piece, the wrapped right
// piece, then the row itself), a wrapped piece with the shift its periodic images take. A
// periodic axis narrower than the window visits a cell twice, each time with its own shift,
// as on the CPU. Kernels that prepend this file begin their Params with n, row, nx, ny, nz,
// periodic_x, periodic_y, extent_x, extent_y (search.rs's words) and bind `start`.

const REACH: i32 = 2;
// (2 REACH + 1)² rows of three pieces.
const SEARCH_ROWS: u32 = 75u;

struct Row {
    lo: u32,
    hi: u32,
    shift: vec3<f32>,
}

fn cell_index(x: i32, y: i32, z: i32) -> u32 {
    return u32(x + i32(prm.nx) * (y + i32(prm.ny) * z));
}

// Row k of the search around cell c (lo == hi: nothing to visit).
fn search_row(c: vec3<i32>, k: u32) -> Row {
    let empty = Row(0u, 0u, vec3<f32>(0.0));
    let nx = i32(prm.nx);
    let ny = i32(prm.ny);
    let nz = i32(prm.nz);
    let piece = k % 3u;
    let dy = i32((k / 3u) % 5u) - REACH;
    let z = c.z + i32(k / 15u) - REACH;
    if z < 0 || z >= nz || (ny == 1 && dy != 0) {
        return empty;
    }
    var y = c.y + dy;
    var shift = vec3<f32>(0.0);
    if y < 0 || y >= ny {
        if prm.periodic_y == 0u {
            return empty;
        }
        if y < 0 {
            y += ny;
            shift.y = -prm.extent_y;
        } else {
            y -= ny;
            shift.y = prm.extent_y;
        }
    }
    let x0 = c.x - REACH;
    let x1 = c.x + REACH;
    var a = max(x0, 0);
    var b = min(x1, nx - 1);
    if piece == 0u {
        if prm.periodic_x == 0u || x0 >= 0 {
            return empty;
        }
        a = x0 + nx;
        b = nx - 1;
        shift.x = -prm.extent_x;
    } else if piece == 1u {
        if prm.periodic_x == 0u || x1 < nx {
            return empty;
        }
        a = 0;
        b = x1 - nx;
        shift.x = prm.extent_x;
    }
    return Row(start[cell_index(a, y, z)], start[cell_index(b, y, z) + 1u], shift);
}
