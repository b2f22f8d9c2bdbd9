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
    modes: InflowModes,
    /// ξ at the zone's plane (the middle of its lateral range), where the phases are taken.
    xi0: f64,
    /// Indices of the first-order modes, then of the second-order ones.
    order: Vec<usize>,
    n_first: usize,
    /// Per mode in `order`: U / (1 + e^{−2κh}) and tanh κh.
    amp: Vec<[f32; 2]>,
}

pub struct Inflow {
    kernel: Kernel,
    zones: Vec<Option<ZoneModes>>,
    modes: wgpu::Buffer,
    at: wgpu::Buffer,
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
                let modes = z.inflow.modes()?;
                let (first, second): (Vec<usize>, Vec<usize>) =
                    (0..modes.modes.len()).partition(|&j| !modes.modes[j].second);
                let n_first = first.len();
                let order: Vec<usize> = first.into_iter().chain(second).collect();
                let h = modes.depth;
                let amp = order
                    .iter()
                    .map(|&j| {
                        let m = &modes.modes[j];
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
                    xi0,
                    order,
                    n_first,
                    amp,
                })
            })
            .collect();
        if zones.iter().all(Option::is_none) {
            return None;
        }
        let total: usize = zones.iter().flatten().map(|z| z.order.len()).sum();
        Some(Inflow {
            kernel: Kernel::new(dev, "inflow", SOURCE, "main", 64),
            zones,
            modes: buffer::storage::<[f32; 4]>(dev, "inflow modes", total),
            at: buffer::storage::<[f32; 4]>(dev, "inflow points", 1),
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
        let mut table: Vec<[f32; 4]> = vec![];
        for z in &self.zones {
            let Some(z) = z else {
                words.extend([0u32; 12]);
                continue;
            };
            let m = &z.modes;
            let phases: Vec<f64> = m.phases_at(z.xi0, t).collect();
            let first = table.len() as u32;
            table.extend(
                z.order
                    .iter()
                    .zip(&z.amp)
                    .map(|(&j, a)| [m.modes[j].kappa as f32, phases[j] as f32, a[0], a[1]]),
            );
            let f = ramp_factor(m.ramp, t);
            words.extend([
                first,
                z.n_first as u32,
                (z.order.len() - z.n_first) as u32,
                rule(m.stretching),
            ]);
            words.extend(
                [f, f * m.current, m.depth, 0.0, m.dir[0], m.dir[1], 0.0, 0.0]
                    .map(|v| (v as f32).to_bits()),
            );
        }
        words.resize(2 + 12 * MAX_ZONES, 0);
        let at: Vec<[u32; 4]> = points
            .iter()
            .map(|q| match self.zones.get(q.zone).and_then(Option::as_ref) {
                None => [0; 4],
                Some(z) => {
                    let m = &z.modes;
                    let xi = q.x[0] * m.dir[0] + q.x[1] * m.dir[1] - z.xi0;
                    // Wheeler reads the model's own η: the level is the ramped one.
                    let f = ramp_factor(m.ramp, t);
                    let eta = if f > 0.0 { (q.level - m.swl) / f } else { 0.0 };
                    let bits = |v: f64| (v as f32).to_bits();
                    [bits(xi), bits(q.x[2] - m.swl), bits(eta), q.zone as u32 + 1]
                }
            })
            .collect();
        if (self.at.size() as usize) < at.len() * 16 {
            self.at = buffer::storage::<[f32; 4]>(dev, "inflow points", at.len() + at.len() / 8);
        }
        dev.queue
            .write_buffer(&self.modes, 0, bytemuck::cast_slice(&table));
        dev.queue
            .write_buffer(&self.at, 0, bytemuck::cast_slice(&at));
        let bufs = [&self.modes, &self.at, rec];
        self.kernel
            .record(dev, enc, points.len() as u32, &words, &bufs);
    }

    /// Bytes its buffers hold.
    pub fn bytes(&self) -> u64 {
        self.modes.size() + self.at.size()
    }
}
