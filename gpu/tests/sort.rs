//! The device's binning and sort against the CPU backend's stable counting sort (sph-core's
//! Grid::sort), on a 2-D dam break, a 3-D dam break with an obstacle, and a 3-D tank periodic
//! in y, each with its particles shuffled, some moved out of the domain and, across a periodic
//! side, some moved one period over.
//!
//! Reference: the CPU sort. The cell ranges, the permutation, the reordered arrays and the
//! fluid counts must be identical (positions within 2e-12 m: the device's fixed-point unit,
//! 2⁻⁴⁰ m, and the host's f64 rounding): the device
//! bins f32 positions relative to the origin, the CPU f64 ones, and a particle within 1e-4 of a
//! cell's width from a face could fall on the other side; the test counts such particles and
//! moves them off the faces first, so any difference is the sort's.

mod common;

use common::{device, scene};
use gpu::{buffer, sort::Sort, Device};
use sph_core::Grid;

fn compare(dev: &Device, name: &str, dp: f64) {
    let built = scene(name, dp, |_| {});
    let model = &built.model;
    let mut p = built.state.particles.clone();
    // A deterministic shuffle (the sort must not depend on the order it is given), and a few
    // particles sent out of the domain (dropped by both).
    let n = p.len();
    let mut order: Vec<usize> = (0..n).collect();
    let mut s = 0x9e37_79b9_u64;
    for i in (1..n).rev() {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        order.swap(i, (s >> 33) as usize % (i + 1));
    }
    let mut q = p.clone();
    for (k, &i) in order.iter().enumerate() {
        q.pos[k] = p.pos[i];
        q.vel[k] = p.vel[i];
        q.rho[k] = p.rho[i];
        q.kind[k] = p.kind[i];
        q.id[k] = p.id[i];
    }
    p = q;
    for k in (0..n).step_by(997) {
        p.pos[k][2] = model.domain.max[2] + 1.0;
    }
    let mut grid = Grid::new(model);
    // Across a periodic side, some particles one period over (both sorts wrap them back).
    let mut wrapped = 0;
    for axis in 0..2 {
        if grid.periodic[axis] {
            for k in (0..n).step_by(101) {
                p.pos[k][axis] += grid.extent[axis];
                wrapped += 1;
            }
        }
    }
    let mut nudged = 0;
    for x in p.pos.iter_mut() {
        for (k, c) in x.iter_mut().enumerate() {
            let v = (*c - grid.origin[k]) * grid.inv_cell[k];
            if grid.inv_cell[k] > 0.0 && (v - v.round()).abs() < 1e-4 {
                *c += 2e-4 / grid.inv_cell[k];
                nudged += 1;
            }
        }
    }
    let rec = buffer::upload(dev, "records", &gpu::records(&p));
    let mut sort = Sort::new(dev, &grid);
    let kept_gpu = sort.run(dev, n as u32, &rec).unwrap();
    let start: Vec<u32> = buffer::read_back(dev, &sort.start, grid.n_cells() + 1).unwrap();
    let ids_before = p.id.clone();
    let dropped = grid.sort(&mut p);
    let kept = n - dropped;
    assert_eq!(kept_gpu as usize, kept, "{name}: kept");
    let perm: Vec<u32> = buffer::read_back(dev, &sort.perm, kept).unwrap();
    assert_eq!(start, grid.start, "{name}: cell ranges");
    let gpu_ids: Vec<u32> = perm.iter().map(|&i| ids_before[i as usize]).collect();
    assert_eq!(gpu_ids, p.id, "{name}: permutation");

    // The records in cell order and the fluid counts, against the CPU's sorted particles.
    let out = buffer::storage::<[u32; 4]>(dev, "sorted", kept * gpu::RECORD_LEN);
    let mut enc = dev
        .device
        .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: None });
    sort.reorder(dev, &mut enc, kept as u32, &rec, &out);
    dev.queue.submit([enc.finish()]);
    let got: Vec<[u32; 4]> = buffer::read_back(dev, &out, kept * gpu::RECORD_LEN).unwrap();
    let cell_of: Vec<u32> = buffer::read_back(dev, &sort.cell_of, kept).unwrap();
    assert_eq!(cell_of, grid.cell_of, "{name}: cells in slot order");
    let fluid_before: Vec<u32> =
        buffer::read_back(dev, &sort.fluid_before(dev, kept as u32, &out), kept + 1).unwrap();
    let mut q = sph_core::Particles::default();
    gpu::from_records(&got, &mut q);
    // The device holds positions in units of 2⁻⁴⁰ m (a wrap across a periodic side is exact
    // there), the host in f64: within one unit and the f64 rounding of the host's wrap.
    let tol = 2e-12;
    let mut worst = 0.0f64;
    for k in 0..kept {
        for a in 0..3 {
            let d = (q.pos[k][a] - p.pos[k][a]).abs();
            worst = worst.max(d);
            assert!(
                d <= tol,
                "{name}: slot {k} coordinate {a}: {} vs {}",
                q.pos[k][a],
                p.pos[k][a]
            );
        }
        assert_eq!(
            q.rho[k].to_bits(),
            p.rho[k].to_bits(),
            "{name}: slot {k} density"
        );
        assert_eq!(q.vel[k], p.vel[k], "{name}: slot {k} velocity");
        assert_eq!(q.kind[k], p.kind[k], "{name}: slot {k} kind");
        assert_eq!(q.id[k], p.id[k], "{name}: slot {k} id");
    }
    assert_eq!(
        fluid_before, grid.fluid_before,
        "{name}: fluid before each index"
    );
    println!(
        "{name}: {n} particles, {} cells, {dropped} dropped, {wrapped} wrapped, {nudged} coordinates moved off a face, reordered positions within {worst:.1e} m",
        grid.n_cells()
    );
}

#[test]
fn the_device_sorts_as_the_cpu_does() {
    let Some(dev) = device() else { return };
    compare(&dev, "dambreak-2d", 0.02);
    compare(&dev, "bench-3d", 0.02);
    compare(&dev, "open-still-3d", 0.05);
}
