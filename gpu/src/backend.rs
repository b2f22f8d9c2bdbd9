//! The device backend: the stages strung into sph-core's [`Compute`] seam. The particles live
//! on the device between steps as three-word records (see [`crate::RECORD_LEN`]); a step reads
//! back a handful of numbers (the kept count after a sort, the time-step extremes of each
//! force evaluation, the guard's word), never a particle array. The host's particle arrays are
//! brought up to date only where an observer reads them ([`Compute::read_back`],
//! [`Compute::view`]) or a step failed.

use crate::bodies::Bodies;
use crate::damp::{Damp, MAX_ZONES};
use crate::device::Device;
use crate::integrate::Integrate;
use crate::interact::{Interact, DERIV_WORDS};
use crate::kernel::{encoder, submit};
use crate::mdbc::{Mdbc, MdbcBuffers};
use crate::open::{NewPoints, Open, OpenBuffers, OpenContext, MAX_ZONES as OPEN_ZONES};
use crate::pack::Pack;
use crate::reduce::Reduce;
use crate::sort::Sort;
use crate::{buffer, GpuError, RECORD_LEN};
use sph_core::guard::Instability;
use sph_core::{
    BodyLoads, Compute, Forces, Grid, Model, OpenBoundaries, Particles, RigidLayout, RigidPose,
    Stage, State, WallTreatment,
};

/// Bytes of one packed neighbour record (sph-core's `Packed`).
const PACKED_BYTES: usize = 44;

pub struct Gpu {
    dev: Device,
    grid: Grid,
    sort: Sort,
    pack: Pack,
    interact: Interact,
    integrate: Integrate,
    reduce: Reduce,
    damp: Damp,
    mdbc: Mdbc,
    /// Each wall particle's mirror vector, by id (mDBC).
    ghost: wgpu::Buffer,
    /// The wall velocity the fluid's viscous term sees (mDBC walls that mirror the fluid's),
    /// by slot; one word where walls show their own.
    visc: wgpu::Buffer,
    mirrored: bool,
    /// Particles on the device, and how many its buffers hold.
    n: u32,
    capacity: usize,
    /// The records, and the records at the start of the step (the sort's scratch before it).
    rec: wgpu::Buffer,
    rec0: wgpu::Buffer,
    packed: wgpu::Buffer,
    deriv: wgpu::Buffer,
    /// True once the host's particles are on the device (false after [`Compute::reset`]).
    uploaded: bool,
    /// True while the order matches the positions (no move since the last sort).
    sorted: bool,
    /// The rigid bodies' kernels and tables (made at the first placement: a scene with none
    /// has none).
    bodies: Option<Bodies>,
    /// True while the bodies' slots know where their particles are (since the last sort or
    /// upload).
    located: bool,
    /// The open boundaries' update (made at the first: a scene with none has none).
    open: Option<Open>,
}

/// The first feature of the scene (its `model` and open boundaries) the device backend does
/// not run yet, or None.
pub fn unsupported(model: &Model, open: Option<&OpenBoundaries>) -> Option<String> {
    if let Some(ob) = open {
        if ob.zones.len() > OPEN_ZONES {
            return Some(format!(
                "more than {OPEN_ZONES} open boundaries (the scene has {})",
                ob.zones.len()
            ));
        }
    }
    if model.wall_law.is_some() {
        return Some("the wall law (physics.mdbc_slip = \"wall_law\")".into());
    }
    if model.damping.len() > MAX_ZONES {
        return Some(format!(
            "more than {MAX_ZONES} damping zones (the scene has {})",
            model.damping.len()
        ));
    }
    None
}

impl Gpu {
    /// The device backend for `model` on `dev`, or a refusal naming the first feature of the
    /// scene (its `model` and `open` boundaries) the device does not run yet.
    pub fn new(
        dev: Device,
        model: &Model,
        open: Option<&OpenBoundaries>,
    ) -> Result<Self, GpuError> {
        if let Some(feature) = unsupported(model, open) {
            return Err(GpuError::Unsupported(feature));
        }
        let grid = Grid::new(model);
        let sort = Sort::new(&dev, &grid);
        let tiny = |label| buffer::storage::<u32>(&dev, label, 1);
        let ghost: Vec<[f32; 4]> = model
            .ghost
            .iter()
            .map(|g| [g[0], g[1], g[2], 0.0])
            .collect();
        Ok(Gpu {
            mdbc: Mdbc::new(&dev),
            ghost: buffer::upload(&dev, "ghost", &ghost),
            visc: buffer::storage::<[f32; 4]>(&dev, "wall viscous velocity", 1),
            mirrored: model.walls.mirrors(),
            pack: Pack::new(&dev),
            interact: Interact::new(&dev),
            integrate: Integrate::new(&dev),
            reduce: Reduce::new(&dev),
            damp: Damp::new(&dev),
            rec: tiny("records"),
            rec0: tiny("records at n"),
            packed: tiny("packed"),
            deriv: tiny("deriv"),
            grid,
            sort,
            n: 0,
            capacity: 0,
            uploaded: false,
            sorted: false,
            bodies: None,
            located: false,
            open: None,
            dev,
        })
    }

    /// Buffers for at least `n` particles, the records on the device kept.
    fn reserve(&mut self, n: usize) {
        if n <= self.capacity {
            return;
        }
        // Room to grow: open boundaries add and remove particles every step.
        let n = n + n / 8;
        let dev = &self.dev;
        // Both record buffers the same size: they swap after each sort.
        let rec = buffer::storage::<[u32; 4]>(dev, "records", n * RECORD_LEN);
        if self.n > 0 {
            let mut enc = encoder(dev, "grow");
            enc.copy_buffer_to_buffer(&self.rec, 0, &rec, 0, self.bytes() as u64);
            submit(dev, enc);
        }
        self.rec = rec;
        self.rec0 = buffer::storage::<[u32; 4]>(dev, "records at n", n * RECORD_LEN);
        self.packed = buffer::storage::<u8>(dev, "packed", n * PACKED_BYTES);
        self.deriv = buffer::storage::<f32>(dev, "deriv", n * DERIV_WORDS);
        if self.mirrored {
            self.visc = buffer::storage::<[f32; 4]>(dev, "wall viscous velocity", n);
        }
        self.capacity = n;
    }

    fn upload(&mut self, p: &Particles) {
        self.reserve(p.len());
        if !p.is_empty() {
            let rec = crate::records(p);
            self.dev
                .queue
                .write_buffer(&self.rec, 0, bytemuck::cast_slice(&rec));
        }
        self.n = p.len() as u32;
        self.uploaded = true;
        self.sorted = false;
        self.located = false;
    }

    /// The device's tables of `layout`, with each slot's particle found.
    fn locate_bodies(&mut self, model: &Model, layout: &RigidLayout, p: &Particles) {
        if !self.uploaded {
            self.upload(p);
        }
        let dev = &self.dev;
        let bodies = self.bodies.get_or_insert_with(|| Bodies::new(dev));
        if bodies.load(dev, layout) {
            self.located = false;
        }
        if !self.located {
            let mut enc = encoder(dev, "locate bodies");
            bodies.record_locate(dev, &mut enc, model, self.n, &self.rec);
            submit(dev, enc);
            self.located = true;
        }
    }

    /// What the open boundaries' update works with.
    fn open_parts<'a>(
        &'a self,
        model: &'a Model,
        open: &'a OpenBoundaries,
    ) -> (OpenContext<'a>, OpenBuffers<'a>) {
        let cx = OpenContext {
            dev: &self.dev,
            model,
            grid: &self.grid,
            pack: &self.pack,
            open,
        };
        let bufs = OpenBuffers {
            rec: &self.rec,
            out: &self.rec0,
            packed: &self.packed,
            start: &self.sort.start,
            keep: &self.sort.cell,
        };
        (cx, bufs)
    }

    /// The host's particles from the device (in the device's order).
    fn download(&self, p: &mut Particles) {
        let rec: Vec<[u32; 4]> =
            buffer::read_back(&self.dev, &self.rec, self.n as usize * RECORD_LEN)
                .unwrap_or_else(|e| fail(e));
        crate::from_records(&rec, p);
    }

    fn bytes(&self) -> usize {
        self.n as usize * RECORD_LEN * 16
    }
}

/// A device that stops answering mid-run cannot be recovered from; its message names it.
fn fail(e: GpuError) -> ! {
    panic!("{e}")
}

impl Compute for Gpu {
    fn describe(&self) -> String {
        format!("gpu (wgpu: {})", self.dev.describe())
    }

    fn sort(&mut self, _model: &Model, state: &mut State) -> usize {
        if !self.uploaded {
            self.upload(&state.particles);
        }
        if self.sorted {
            return 0;
        }
        let kept = self
            .sort
            .run(&self.dev, self.n, &self.rec)
            .unwrap_or_else(|e| fail(e));
        let mut enc = encoder(&self.dev, "reorder");
        self.sort
            .reorder(&self.dev, &mut enc, kept, &self.rec, &self.rec0);
        submit(&self.dev, enc);
        std::mem::swap(&mut self.rec, &mut self.rec0);
        self.located = false;
        let dropped = (self.n - kept) as usize;
        if dropped > 0 {
            state.removed_out_of_domain += dropped as u64;
            state.first_removal_time.get_or_insert(state.time);
        }
        self.n = kept;
        self.sorted = true;
        dropped
    }

    fn begin_step(&mut self, _p: &Particles) {
        let mut enc = encoder(&self.dev, "begin step");
        enc.copy_buffer_to_buffer(&self.rec, 0, &self.rec0, 0, self.bytes() as u64);
        submit(&self.dev, enc);
        self.sorted = false;
    }

    fn forces(&mut self, model: &Model, stage: Stage, _p: &mut Particles) -> Forces {
        let dev = &self.dev;
        let mut enc = encoder(dev, "forces");
        self.pack
            .record(dev, &mut enc, model, self.n, &self.rec, &self.packed);
        let wall_visc = model.walls.mirrors();
        if let WallTreatment::Mdbc { slip, corrector } = model.walls {
            if stage == Stage::Predictor || corrector {
                // The walls' densities from the fluid's records, then the walls' records
                // again with them.
                let bufs = MdbcBuffers {
                    rec: &self.rec,
                    packed: &self.packed,
                    start: &self.sort.start,
                    ghost: &self.ghost,
                    visc: &self.visc,
                };
                let n = self.n;
                self.mdbc
                    .record(dev, &mut enc, model, &self.grid, n, slip, bufs);
                self.pack
                    .record(dev, &mut enc, model, n, &self.rec, &self.packed);
            }
        }
        self.interact.record(
            dev,
            &mut enc,
            model,
            &self.grid,
            self.n,
            &self.packed,
            &self.sort.start,
            &self.sort.cell_of,
            &self.deriv,
            (&self.visc, wall_visc),
        );
        self.reduce
            .record_forces(dev, &mut enc, self.n, &self.deriv, &self.rec);
        submit(dev, enc);
        let e = self.reduce.extremes(dev).unwrap_or_else(|e| fail(e));
        Forces {
            dt: e.dt(model),
            pairs: e.pairs,
        }
    }

    fn predict(&mut self, model: &Model, dt: f64, _p: &mut Particles) {
        let mut enc = encoder(&self.dev, "predict");
        let bufs = [&self.rec, &self.deriv];
        self.integrate
            .predict(&self.dev, &mut enc, model, dt, self.n, bufs);
        submit(&self.dev, enc);
    }

    fn correct(&mut self, model: &Model, dt: f64, _p: &mut Particles) {
        let mut enc = encoder(&self.dev, "correct");
        let bufs = [&self.rec, &self.deriv, &self.rec0];
        self.integrate
            .correct(&self.dev, &mut enc, model, dt, self.n, bufs);
        submit(&self.dev, enc);
    }

    fn body_loads(
        &mut self,
        model: &Model,
        layout: &RigidLayout,
        poses: &[RigidPose],
        p: &Particles,
    ) -> &BodyLoads {
        self.locate_bodies(model, layout, p);
        let bodies = self.bodies.as_mut().expect("made by locate_bodies");
        bodies
            .loads(&self.dev, model, poses, &self.deriv)
            .unwrap_or_else(|e| fail(e))
    }

    fn place_bodies(
        &mut self,
        model: &Model,
        layout: &RigidLayout,
        poses: &[RigidPose],
        p: &mut Particles,
    ) {
        self.locate_bodies(model, layout, p);
        let bodies = self.bodies.as_ref().expect("made by locate_bodies");
        bodies.place(&self.dev, model, poses, [&self.rec, &self.ghost]);
    }

    fn damp(&mut self, model: &Model, dt: f64, _p: &mut Particles) {
        if model.damping.is_empty() {
            return;
        }
        let mut enc = encoder(&self.dev, "damp");
        self.damp
            .record(&self.dev, &mut enc, &model.damping, dt, self.n, &self.rec);
        submit(&self.dev, enc);
    }

    fn restore(&mut self, _p: &mut Particles) {
        let mut enc = encoder(&self.dev, "restore");
        enc.copy_buffer_to_buffer(&self.rec0, 0, &self.rec, 0, self.bytes() as u64);
        submit(&self.dev, enc);
        self.sorted = true;
    }

    fn fastest(&mut self, p: &mut Particles) -> usize {
        self.download(p);
        let n = self.n as usize;
        let d: Vec<f32> =
            buffer::read_back(&self.dev, &self.deriv, n * DERIV_WORDS).unwrap_or_else(|e| fail(e));
        let ace = d.chunks_exact(DERIV_WORDS).map(|d| [d[0], d[1], d[2]]);
        sph_core::guard::fastest(ace, &p.kind)
    }

    fn guard(
        &mut self,
        model: &Model,
        p: &mut Particles,
        time: f64,
        step: u64,
    ) -> Result<(), Instability> {
        let mut enc = encoder(&self.dev, "guard");
        self.reduce
            .record_guard(&self.dev, &mut enc, model, self.n, &self.rec);
        submit(&self.dev, enc);
        let bad = self
            .reduce
            .unstable(&self.dev, self.n)
            .unwrap_or_else(|e| fail(e));
        if bad.is_none() {
            return Ok(());
        }
        // The host's guard finds the same particle and words the message.
        self.download(p);
        sph_core::guard::check(model, p, time, step)
    }

    fn open_update(&mut self, open: &OpenBoundaries, model: &Model, state: &mut State, dt: f64) {
        if open.is_empty() {
            return;
        }
        if !self.uploaded {
            self.upload(&state.particles);
        }
        self.sort.reserve(&self.dev, self.n as usize);
        // Out of `self` while it runs, so the context can borrow the rest.
        let mut ob = self
            .open
            .take()
            .unwrap_or_else(|| Open::new(&self.dev, model, open));
        let n = self.n;
        let (cx, bufs) = self.open_parts(model, open);
        let (reads, packed) = ob
            .reads(&cx, n, state.time, &bufs)
            .unwrap_or_else(|e| fail(e));
        let points = open.points(model, state, &reads, dt, &ob.deferred());
        let ids = open.assign_ids(&mut state.open, &points);
        // Growing the buffers drops the packed records the reads left.
        let grows = n as usize + points.len() > self.capacity;
        self.reserve(n as usize + points.len());
        let (cx, bufs) = self.open_parts(model, open);
        let new = NewPoints {
            t: state.time,
            points: &points,
            ids: &ids,
        };
        let u = ob
            .run(&cx, n, new, packed && !grows, bufs)
            .unwrap_or_else(|e| fail(e));
        self.open = Some(ob);
        open.book_removed(&mut state.open, &u.removed);
        std::mem::swap(&mut self.rec, &mut self.rec0);
        self.n = u.kept + points.len() as u32;
        self.sorted = false;
        self.located = false;
    }

    fn read_back(&mut self, state: &mut State) {
        if self.uploaded {
            self.download(&mut state.particles);
        }
    }

    fn view(&mut self, model: &Model, state: &mut State) -> &Grid {
        self.sort(model, state);
        self.download(&mut state.particles);
        // The host's grid over the device's order (the same cells, so the order stays).
        self.grid.sort(&mut state.particles);
        &self.grid
    }

    fn reset(&mut self, _model: &Model) {
        self.uploaded = false;
        self.sorted = false;
    }

    fn bytes_per_particle(&self, n: usize) -> f64 {
        // Records now and at n, the packed records, the derivatives, the sort's three words,
        // and with mirroring mDBC walls the wall velocities.
        let visc = if self.mirrored { 16 } else { 0 };
        let per = 2 * RECORD_LEN * 16 + PACKED_BYTES + DERIV_WORDS * 4 + 3 * 4 + visc;
        let cells = (self.grid.n_cells() + 1) * 2 * 4;
        let open = self.open.as_ref().map_or(0, |o| o.bytes());
        per as f64 + (cells as u64 + open) as f64 / n.max(1) as f64
    }
}
