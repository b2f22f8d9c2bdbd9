//! The fluid load on each body from the accelerations of its particles.

use crate::attach::Table;
use mbd::math::DVec3;
use mbd::Wrench;
use sph_core::BodyParticles;

/// Where [`sum`] writes: one wrench per body, one force per band of each body.
pub(crate) struct Sums<'a> {
    pub wrenches: &'a mut [Wrench],
    pub bands: &'a mut [Vec<DVec3>],
    /// Power made at each body's interface with the fluid (W; W/m in 2-D).
    pub made: &'a mut [f64],
}

/// F = Σ m a_i and T = Σ (x_i − c) × m a_i per body, c the body's centre of mass now; F over
/// the particles of each load band of a body that has bands; and the power made at each
/// body's interface, Σ m e_i with e_i the particles' [`BodyParticles::exchange`].
///
/// Summed in particle order, one thread: the same state gives the same bits for any thread
/// count (a restart is exact), and a body's few thousand particles cost microseconds.
pub(crate) fn sum(table: &Table, mass: f64, parts: &BodyParticles, coms: &[DVec3], out: Sums) {
    let Sums {
        wrenches: out,
        bands,
        made,
    } = out;
    out.fill(Wrench::ZERO);
    made.fill(0.0);
    for b in bands.iter_mut() {
        b.fill(DVec3::ZERO);
    }
    for i in 0..parts.len() {
        let Some(slot) = table.get(parts.id[i]) else {
            continue;
        };
        let a = parts.ace[i];
        let f = DVec3::new(a[0] as f64, a[1] as f64, a[2] as f64) * mass;
        let x = parts.pos[i];
        let r = DVec3::new(x[0], x[1], x[2]) - coms[slot.body as usize];
        let w = &mut out[slot.body as usize];
        w.force += f;
        w.torque += r.cross(f);
        made[slot.body as usize] += parts.exchange[i] as f64 * mass;
        if let Some(k) = slot.band {
            bands[slot.body as usize][k as usize] += f;
        }
    }
}
