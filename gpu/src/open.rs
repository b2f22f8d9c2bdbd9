//! The open boundaries' buffer update on the device. The host lays out the new points of each
//! zone as the CPU does (row phases, the level per point, the ids, and the velocity unless
//! the device sums the zone's wave model itself, `crate::inflow`), a few thousand small
//! records a step; the device does what needs the fluid: each point's
//! density from the fluid across the plane, the removal of every buffer particle and of the
//! fluid that crossed a plane (counted per zone), and the compaction that puts the kept
//! particles and then the points in the CPU's order. The host reads back the kept count and
//! the counts removed, so the mass books stay exact.

use crate::buffer;
use crate::device::Device;
use crate::kernel::{encoder, submit, Kernel};
use crate::pack::Pack;
use crate::scan::Scan;
use crate::{GpuError, FIXED_PER_M, RECORD_LEN};
use sph_core::{BufferPoint, Grid, Kind, Model, OpenBoundaries, PointSums, ZoneReads};

/// Zones the device's update holds (an inlet and an outlet need two).
pub const MAX_ZONES: usize = 4;

const DENSITY: &str = concat!(
    include_str!("search.wgsl"),
    include_str!("corrected.wgsl"),
    include_str!("open/density.wgsl")
);
const SAMPLE: &str = concat!(
    include_str!("search.wgsl"),
    include_str!("corrected.wgsl"),
    include_str!("open/sample.wgsl")
);
const MARK: &str = include_str!("open/mark.wgsl");
const STRIP: &str = include_str!("open/strip.wgsl");
const COMPACT: &str = include_str!("open/compact.wgsl");

pub struct Open {
    /// What the zones' rules read of the fluid: points sampled, then radiating strips.
    fluid: Option<Reads>,
    /// The inflows the device evaluates at the new points.
    inflow: Option<crate::inflow::Inflow>,
    density: Kernel,
    mark: Kernel,
    compact: Kernel,
    append: Kernel,
    scan: Scan,
    /// `mark`'s words: the zones' planes and lateral ranges.
    zones: Vec<u32>,
    n_zones: usize,
    /// The kept count, then the fluid removed per zone.
    counts: wgpu::Buffer,
    points: wgpu::Buffer,
    aux: wgpu::Buffer,
    reads: buffer::Words,
}

/// The buffers one update reads and writes.
pub struct OpenBuffers<'a> {
    /// The particle records (after the step; read).
    pub rec: &'a wgpu::Buffer,
    /// Written: the kept particles, then the new points (at least as large as both).
    pub out: &'a wgpu::Buffer,
    /// Scratch for the packed neighbour records of `rec`.
    pub packed: &'a wgpu::Buffer,
    /// The cell ranges of the step's sort.
    pub start: &'a wgpu::Buffer,
    /// Scratch of at least n + 1 words (the sort's, free between a step and the next sort):
    /// per particle kept (1) or not, then each kept particle's slot.
    pub keep: &'a wgpu::Buffer,
}

/// What an update works with besides its buffers.
pub struct OpenContext<'a> {
    pub dev: &'a Device,
    pub model: &'a Model,
    pub grid: &'a Grid,
    pub pack: &'a Pack,
    pub open: &'a OpenBoundaries,
}

/// The zones' new points of time t (from `OpenBoundaries::points`), with their kinds and
/// ids.
pub struct NewPoints<'a> {
    pub t: f64,
    pub points: &'a [BufferPoint],
    pub ids: &'a [(Kind, u32)],
}

/// What an update left: the particles kept (the new points follow them) and the fluid
/// removed through each zone's plane.
pub struct Update {
    pub kept: u32,
    pub removed: Vec<u64>,
}

/// round(v · 2⁴⁰) rounded up (`up`) or down, as (high, low) words.
fn fixed_rounded(v: f64, up: bool) -> (i32, u32) {
    let s = v * FIXED_PER_M;
    let x = if up { s.ceil() } else { s.floor() } as i64;
    ((x >> 32) as i32, x as u32)
}

impl Open {
    /// The update's kernels for the zones of `open` (at most [`MAX_ZONES`]: the backend
    /// refuses more).
    pub fn new(dev: &Device, model: &Model, open: &OpenBoundaries) -> Self {
        let mut zones = vec![open.zones.len() as u32, (model.dim.n() == 3) as u32];
        for z in open.zones.iter().take(MAX_ZONES) {
            // A point x is on the fluid side when sign (x − at) ≥ 0: x ≥ at rounds up to
            // the first fixed-point value at or past the plane, x ≤ at down; the lateral
            // range's ends likewise, so that each test is the CPU's f64 comparison.
            let ge = z.sign > 0.0;
            let plane = fixed_rounded(z.at, ge);
            let lo = fixed_rounded(z.lateral[0], true);
            let hi = fixed_rounded(z.lateral[1], false);
            zones.extend([z.axis as u32, ge as u32, z.lateral_axis() as u32, 0]);
            zones.extend([plane.0 as u32, lo.0 as u32, hi.0 as u32, 0]);
            zones.extend([plane.1, lo.1, hi.1, 0]);
        }
        zones.resize(2 + 12 * MAX_ZONES, 0);
        let requests = open.requests(model);
        let fluid = (!requests.points.is_empty() || !requests.strips.is_empty())
            .then(|| Reads::new(dev, model, open, requests));
        Open {
            fluid,
            inflow: crate::inflow::Inflow::new(dev, open),
            density: Kernel::new(dev, "open density", DENSITY, "main", 64),
            mark: Kernel::new(dev, "open mark", MARK, "main", 64),
            compact: Kernel::new(dev, "open compact", COMPACT, "main", 64),
            append: Kernel::new(dev, "open append", COMPACT, "append", 64),
            scan: Scan::new(dev),
            zones,
            n_zones: open.zones.len(),
            counts: buffer::storage::<u32>(dev, "open counts", 1 + MAX_ZONES),
            points: buffer::storage::<u32>(dev, "open points", 1),
            aux: buffer::storage::<u32>(dev, "open point mirrors", 1),
            reads: buffer::Words::sized(dev, 1 + MAX_ZONES),
        }
    }

    /// Per zone: whether the device gives its new points' velocities (pass to
    /// `OpenBoundaries::points`).
    pub fn deferred(&self) -> Vec<bool> {
        self.inflow
            .as_ref()
            .map_or_else(|| vec![false; self.n_zones], |f| f.deferred(self.n_zones))
    }

    /// What the zones' rules read of the fluid where the step left it (`b.rec`, sorted as
    /// `b.start` says, `n` particles), at the new time t: sampled on the device, the sums
    /// read back (a few words per row or gauge height), the reads assembled as the CPU's.
    /// Packs `b.packed` first when there is anything to read (then true).
    pub fn reads(
        &mut self,
        cx: &OpenContext,
        n: u32,
        t: f64,
        b: &OpenBuffers,
    ) -> Result<(Vec<ZoneReads>, bool), GpuError> {
        let Some(r) = self.fluid.as_mut() else {
            return Ok((cx.open.reads_from(cx.model, t, &[], &[]), false));
        };
        let mut enc = encoder(cx.dev, "open reads");
        cx.pack
            .record(cx.dev, &mut enc, cx.model, n, b.rec, b.packed);
        let (sums, strips) = r.run(cx.dev, cx.model, cx.grid, n, enc, b)?;
        Ok((cx.open.reads_from(cx.model, t, &sums, &strips), true))
    }

    /// Runs the update over the `n` particles of `b.rec` with the new points `new`; the kept
    /// particles and the points are in `b.out` after it. `packed`: `b.packed` already holds
    /// `b.rec`'s records (from [`Open::reads`]).
    pub fn run(
        &mut self,
        cx: &OpenContext,
        n: u32,
        new: NewPoints,
        packed: bool,
        b: OpenBuffers,
    ) -> Result<Update, GpuError> {
        let OpenContext {
            dev,
            model,
            grid,
            pack,
            open,
        } = *cx;
        let NewPoints { t, points, ids } = new;
        let (rec, aux) = point_records(model, open, points, ids);
        let m = points.len() as u32;
        self.reserve(dev, rec.len(), aux.len());
        if !rec.is_empty() {
            dev.queue
                .write_buffer(&self.points, 0, bytemuck::cast_slice(&rec));
            dev.queue
                .write_buffer(&self.aux, 0, bytemuck::cast_slice(&aux));
        }
        let mut enc = encoder(dev, "open update");
        if let Some(f) = self.inflow.as_mut() {
            f.record(dev, &mut enc, t, points, &self.points);
        }
        // The densities read the fluid where the step left it.
        if !packed {
            pack.record(dev, &mut enc, model, n, b.rec, b.packed);
        }
        let words = crate::mdbc::words(model, grid, 0);
        let bufs = [b.rec, b.packed, b.start, &self.aux, &self.points];
        self.density.record(dev, &mut enc, m, &words, &bufs);
        enc.clear_buffer(&self.counts, 0, None);
        let bufs = [b.rec, b.keep, &self.counts];
        self.mark.record(dev, &mut enc, n + 1, &self.zones, &bufs);
        self.scan.record(dev, &mut enc, b.keep, n + 1);
        let total = [n, 0];
        self.compact
            .record(dev, &mut enc, n, &total, &[b.keep, b.rec, b.out]);
        let bufs = [b.keep, &self.points, b.out, &self.counts];
        self.append.record(dev, &mut enc, m, &total, &bufs);
        submit(dev, enc);
        let c = self.reads.read(dev, &self.counts, 0, 1 + self.n_zones)?;
        Ok(Update {
            kept: c[0],
            removed: c[1..].iter().map(|&r| r as u64).collect(),
        })
    }

    /// Bytes the update's own buffers hold (the points' records and mirrors).
    pub fn bytes(&self) -> u64 {
        let inflow = self.inflow.as_ref().map_or(0, |f| f.bytes());
        self.points.size() + self.aux.size() + inflow
    }

    fn reserve(&mut self, dev: &Device, rec: usize, aux: usize) {
        let words = |b: &wgpu::Buffer| b.size() as usize / 4;
        if words(&self.points) < rec * 4 {
            self.points = buffer::storage::<[u32; 4]>(dev, "open points", rec + rec / 8);
        }
        if words(&self.aux) < aux * 4 {
            self.aux = buffer::storage::<[f32; 4]>(dev, "open point mirrors", aux + aux / 8);
        }
    }
}

/// The points' records (the particles' layout, with their hydrostatic densities) and, per
/// point, its mirror relative to the domain's origin with 1 where its zone extrapolates,
/// then its offset from the mirror.
fn point_records(
    model: &Model,
    open: &OpenBoundaries,
    points: &[BufferPoint],
    ids: &[(Kind, u32)],
) -> (Vec<[u32; 4]>, Vec<[f32; 4]>) {
    let o = model.domain.min;
    let mut rec = Vec::with_capacity(points.len() * RECORD_LEN);
    let mut aux = Vec::with_capacity(points.len() * 2);
    for (q, &(kind, id)) in points.iter().zip(ids) {
        let (rho, extrapolate) = open.point_density(model, q);
        let (h, l) = crate::fixed3(q.x);
        let v = q.v.map(f32::to_bits);
        rec.push([h[0] as u32, h[1] as u32, h[2] as u32, rho.to_bits()]);
        rec.push([v[0], v[1], v[2], kind as u32]);
        rec.push([l[0], l[1], l[2], id]);
        let rel = [0, 1, 2].map(|k| (q.mirror[k] - o[k]) as f32);
        let d = [0, 1, 2].map(|k| (q.x[k] - q.mirror[k]) as f32);
        aux.push([rel[0], rel[1], rel[2], extrapolate as u32 as f32]);
        aux.push([d[0], d[1], d[2], 0.0]);
    }
    (rec, aux)
}

/// The device's half of the zones' reads of the fluid (sph-core's `open::reads`).
struct Reads {
    sample: Kernel,
    strip: Kernel,
    /// The requested points relative to the origin, and their sums.
    at: wgpu::Buffer,
    sums: wgpu::Buffer,
    n_points: usize,
    /// Per radiating zone: the strip kernel's words, its workgroups' sums and its count.
    strips: Vec<(Vec<u32>, wgpu::Buffer, wgpu::Buffer)>,
    reads: buffer::Words,
}

impl Reads {
    fn new(dev: &Device, model: &Model, open: &OpenBoundaries, req: sph_core::Requests) -> Self {
        let o = model.domain.min;
        let at: Vec<[f32; 4]> = req
            .points
            .iter()
            .map(|p| {
                [
                    (p[0] - o[0]) as f32,
                    (p[1] - o[1]) as f32,
                    (p[2] - o[2]) as f32,
                    0.0,
                ]
            })
            .collect();
        let f = |v: f64| (v as f32).to_bits();
        let strips = req
            .strips
            .iter()
            .map(|&zi| {
                let z = &open.zones[zi];
                let lat = z.lateral_axis();
                let words = vec![
                    z.axis as u32,
                    lat as u32,
                    (model.dim.n() == 3) as u32,
                    f(z.sign),
                    f(z.at - o[z.axis]),
                    f(OpenBoundaries::strip_width(model)),
                    f(z.lateral[0] - o[lat]),
                    f(z.lateral[1] - o[lat]),
                    0,
                    0,
                ];
                let partial = buffer::storage::<f32>(dev, "open strip sums", 1);
                let count = buffer::storage::<u32>(dev, "open strip count", 1);
                (words, partial, count)
            })
            .collect();
        Reads {
            sample: Kernel::new(dev, "open sample", SAMPLE, "main", 64),
            strip: Kernel::new(dev, "open strip", STRIP, "main", STRIP_GROUP),
            sums: buffer::storage::<[f32; 4]>(dev, "open sample sums", at.len()),
            at: buffer::upload(dev, "open sample points", &at),
            n_points: at.len(),
            strips,
            reads: buffer::Words::new(dev),
        }
    }

    /// Records the sampling into `enc` (after the pack), submits it and reads the sums back.
    fn run(
        &mut self,
        dev: &Device,
        model: &Model,
        grid: &Grid,
        n: u32,
        mut enc: wgpu::CommandEncoder,
        b: &OpenBuffers,
    ) -> Result<(Vec<PointSums>, Vec<Option<f64>>), GpuError> {
        if self.n_points > 0 {
            let words = crate::mdbc::words(model, grid, 0);
            let bufs = [b.rec, b.packed, b.start, &self.at, &self.sums];
            let np = self.n_points as u32;
            self.sample.record(dev, &mut enc, np, &words, &bufs);
        }
        // As the kernel dispatches: at most 65,535 workgroups a row.
        let groups = n.div_ceil(STRIP_GROUP).max(1);
        let slots = (groups.min(65_535) * groups.div_ceil(65_535)) as usize;
        for (words, partial, count) in &mut self.strips {
            if (partial.size() as usize) < slots * 4 {
                *partial = buffer::storage::<f32>(dev, "open strip sums", slots);
            }
            enc.clear_buffer(count, 0, None);
            self.strip
                .record(dev, &mut enc, n, words, &[b.rec, b.packed, partial, count]);
        }
        submit(dev, enc);
        let raw: Vec<[f32; 4]> = buffer::read_back(dev, &self.sums, self.n_points)?;
        let sums = raw
            .iter()
            .map(|s| PointSums {
                weight: s[0] as f64,
                velocity: [s[1] as f64, s[2] as f64, s[3] as f64],
            })
            .collect();
        let mut strips = vec![];
        for (_, partial, count) in &self.strips {
            let any = self.reads.read(dev, count, 0, 1)?[0] > 0;
            let part: Vec<f32> = buffer::read_back(dev, partial, groups as usize)?;
            let w: f64 = part.iter().map(|&v| v as f64).sum();
            strips.push(any.then_some(w));
        }
        Ok((sums, strips))
    }
}

/// Threads per workgroup of the strip sums.
const STRIP_GROUP: u32 = 256;
