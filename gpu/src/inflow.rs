//! The inlet's wave model on the device. Where a zone imposes its inflow's velocity and
//! level and the inflow is a sum of modes (any of the wave models: regular, focused,
//! spectral, first or second order), the host lays out the zone's new points with their
//! levels as the CPU does but leaves their velocities to the device, which sums the modes
//! at every point (`inflow.wgsl`). For the paper's second-order group of 64 components
//! that is 4,224 modes; the host's share per step is one phase per mode and 16 bytes per
//! point.

use crate::buffer;
use crate::device::Device;
use crate::kernel::Kernel;
use crate::open::MAX_ZONES;
use sph_core::open::{ramp_factor, InflowModes, LevelRule, ModeStretching, VelocityRule};
use sph_core::{BufferPoint, OpenBoundaries};

const SOURCE: &str = include_str!("inflow.wgsl");

/// A zone's modes as the device sums them.
struct ZoneModes {
    /// The first-order modes first, then the second-order ones.
    modes: InflowModes,
    n_first: usize,
    /// ξ at the zone's plane (the middle of its lateral range), where the phases are taken.
    xi0: f64,
    /// Per mode: U / (1 + e^{−2κh}) and tanh κh.
    amp: Vec<[f32; 2]>,
}

pub struct Inflow {
    kernel: Kernel,
    zones: Vec<Option<ZoneModes>>,
    modes: wgpu::Buffer,
    at: wgpu::Buffer,
    /// What a step uploads (kept to reuse their allocations): the modes' table, the points'.
    table: Vec<[f32; 4]>,
    points: Vec<[u32; 4]>,
}

/// The rule's code in `inflow.wgsl`.
fn rule(s: ModeStretching) -> u32 {
    match s {
        ModeStretching::None => 0,
        ModeStretching::Vertical => 1,
        ModeStretching::Extrapolation => 2,
        ModeStretching::Wheeler => 3,
    }
}

impl Inflow {
    /// The device's share of the zones' inflows; None when no zone's velocity can be left to
    /// it (no zone imposes a velocity and level from a sum of modes).
    pub fn new(dev: &Device, open: &OpenBoundaries) -> Option<Self> {
        let zones: Vec<Option<ZoneModes>> = open
            .zones
            .iter()
            .take(MAX_ZONES)
            .map(|z| {
                if z.velocity != VelocityRule::Imposed || z.level != LevelRule::Imposed {
                    return None;
                }
                let mut modes = z.inflow.modes()?;
                // A stable sort: the first-order modes, then the second-order ones.
                modes.modes.sort_by_key(|m| m.second);
                let n_first = modes.modes.iter().filter(|m| !m.second).count();
                let h = modes.depth;
                let amp = modes
                    .modes
                    .iter()
                    .map(|m| {
                        let e = (-2.0 * m.kappa * h).exp();
                        [(m.velocity / (1.0 + e)) as f32, (m.kappa * h).tanh() as f32]
                    })
                    .collect();
                let mut x = [0.0; 3];
                x[z.axis] = z.at;
                x[z.lateral_axis()] = 0.5 * (z.lateral[0] + z.lateral[1]);
                let xi0 = x[0] * modes.dir[0] + x[1] * modes.dir[1];
                Some(ZoneModes {
                    modes,
                    n_first,
                    xi0,
                    amp,
                })
            })
            .collect();
        if zones.iter().all(Option::is_none) {
            return None;
        }
        let total: usize = zones.iter().flatten().map(|z| z.amp.len()).sum();
        Some(Inflow {
            kernel: Kernel::new(dev, "inflow", SOURCE, "main", 64),
            zones,
            modes: buffer::storage::<[f32; 4]>(dev, "inflow modes", total),
            at: buffer::storage::<[f32; 4]>(dev, "inflow points", 1),
            table: Vec::with_capacity(total),
            points: vec![],
        })
    }

    /// Per zone: whether the device gives its points' velocities.
    pub fn deferred(&self, n_zones: usize) -> Vec<bool> {
        (0..n_zones)
            .map(|z| self.zones.get(z).is_some_and(Option::is_some))
            .collect()
    }

    /// Records the sum at time t into `enc` for `points`, whose records lie in `rec` (in
    /// the same order), adding it to the velocities they hold.
    pub fn record(
        &mut self,
        dev: &Device,
        enc: &mut wgpu::CommandEncoder,
        t: f64,
        points: &[BufferPoint],
        rec: &wgpu::Buffer,
    ) {
        if points.is_empty() {
            return;
        }
        // The two pad words after the kernel's n and row, then the zones.
        let mut words = vec![0u32, 0];
        // Per zone: the ramp's factor at t (None: the host gave the velocities).
        let mut ramp = [None; MAX_ZONES];
        self.table.clear();
        for (z, f_z) in self.zones.iter().zip(&mut ramp) {
            let Some(z) = z else {
                words.extend([0u32; 12]);
                continue;
            };
            let m = &z.modes;
            let first = self.table.len() as u32;
            self.table.extend(
                m.modes
                    .iter()
                    .zip(m.phases_at(z.xi0, t))
                    .zip(&z.amp)
                    .map(|((mode, phase), a)| [mode.kappa as f32, phase as f32, a[0], a[1]]),
            );
            let f = ramp_factor(m.ramp, t);
            *f_z = Some(f);
            let n = m.modes.len();
            words.extend([
                first,
                z.n_first as u32,
                (n - z.n_first) as u32,
                rule(m.stretching),
            ]);
            words.extend(
                [f, f * m.current, m.depth, 0.0, m.dir[0], m.dir[1], 0.0, 0.0]
                    .map(|v| (v as f32).to_bits()),
            );
        }
        words.resize(2 + 12 * MAX_ZONES, 0);
        self.points.clear();
        self.points.extend(points.iter().map(|q| {
            let (Some(Some(z)), Some(Some(f))) = (self.zones.get(q.zone), ramp.get(q.zone)) else {
                return [0; 4];
            };
            let m = &z.modes;
            let xi = q.x[0] * m.dir[0] + q.x[1] * m.dir[1] - z.xi0;
            // Wheeler reads the model's own η: the level is the ramped one.
            let eta = if *f > 0.0 { (q.level - m.swl) / f } else { 0.0 };
            let bits = |v: f64| (v as f32).to_bits();
            [bits(xi), bits(q.x[2] - m.swl), bits(eta), q.zone as u32 + 1]
        }));
        let n = self.points.len();
        if (self.at.size() as usize) < n * 16 {
            self.at = buffer::storage::<[f32; 4]>(dev, "inflow points", n + n / 8);
        }
        dev.queue
            .write_buffer(&self.modes, 0, bytemuck::cast_slice(&self.table));
        dev.queue
            .write_buffer(&self.at, 0, bytemuck::cast_slice(&self.points));
        let bufs = [&self.modes, &self.at, rec];
        self.kernel.record(dev, enc, n as u32, &words, &bufs);
    }

    /// Bytes its buffers hold.
    pub fn bytes(&self) -> u64 {
        self.modes.size() + self.at.size()
    }
}
