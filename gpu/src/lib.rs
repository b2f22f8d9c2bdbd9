//! # gpu
//!
//! Spindrift's device backend on wgpu: the stages of the SPH step as compute shaders (one `.rs`
//! and `.wgsl` pair per stage), run on whatever adapter wgpu finds (Vulkan first, then GL; a
//! CPU emulation such as Mesa's lavapipe in CI, where it is tested for correctness, not speed).
//!
//! What exists: opening a device ([`Device`]), moving arrays ([`buffer`]), and the first
//! stages, each checked against the CPU backend's result: binning, sorting and reordering by
//! cell with the fluid counts ([`sort`], on [`scan`]), and the equation of state with the
//! packed neighbour records ([`pack`]). The rest of the step follows the same pattern.
//!
//! Positions on the device are f32 relative to the domain origin, as the CPU backend's pair
//! loop already reads them (0.5 µm in a 6 m flume); the integration's f64 positions stay with
//! the host copy until the device keeps its own in two f32 words.

mod backend;
pub mod bodies;
pub mod buffer;
pub mod damp;
mod device;
mod fx_check;
mod inflow;
pub mod integrate;
pub mod interact;
mod kernel;
pub mod mdbc;
pub mod open;
pub mod pack;
pub mod reduce;
pub mod scan;
mod search;
pub mod sort;

pub use backend::{unsupported, Gpu};
pub use device::Device;

/// What can go wrong on the device side.
#[derive(Debug, thiserror::Error)]
pub enum GpuError {
    #[error(
        "no compute adapter{}: found {}; install a Vulkan or GL driver (on Debian/Ubuntu, \
         `apt-get install mesa-vulkan-drivers` for the CPU one), or name one with SPINDRIFT_ADAPTER",
        .wanted.as_ref().map(|w| format!(" named like `{w}`")).unwrap_or_default(),
        if .listed.is_empty() { "none".to_string() } else { .listed.join("; ") }
    )]
    NoAdapter {
        wanted: Option<String>,
        listed: Vec<String>,
    },
    #[error("the device failed: {0}")]
    Device(String),
    #[error("the GPU backend cannot run this scene yet: {0}; run it with --backend cpu")]
    Unsupported(String),
}

/// `[u32; 4]` words per particle record on the device: (x high words, ρ), (v, kind), (x low
/// words, id). Positions are absolute, in fixed point (see `fx.wgsl`).
pub const RECORD_LEN: usize = 3;

/// Units of the device's fixed-point positions per metre (2⁴⁰).
pub const FIXED_PER_M: f64 = 1_099_511_627_776.0;

/// A coordinate in fixed point: the high (signed) and low words of round(v · 2⁴⁰).
pub fn fixed(v: f64) -> (i32, u32) {
    let x = (v * FIXED_PER_M).round() as i64;
    ((x >> 32) as i32, x as u32)
}

/// [`fixed`] of each coordinate.
pub fn fixed3(v: [f64; 3]) -> ([i32; 3], [u32; 3]) {
    let s = v.map(fixed);
    (s.map(|x| x.0), s.map(|x| x.1))
}

/// The coordinate of a fixed-point pair (exact: every such value is an f64).
pub fn unfixed(h: u32, l: u32) -> f64 {
    ((h as i32 as i64) << 32 | l as i64) as f64 / FIXED_PER_M
}

/// The device records of the particles ([`RECORD_LEN`] words each).
pub fn records(p: &sph_core::Particles) -> Vec<[u32; 4]> {
    let mut out = Vec::with_capacity(p.len() * RECORD_LEN);
    for i in 0..p.len() {
        let (h, l) = fixed3(p.pos[i]);
        let v = p.vel[i].map(f32::to_bits);
        out.push([h[0] as u32, h[1] as u32, h[2] as u32, p.rho[i].to_bits()]);
        out.push([v[0], v[1], v[2], p.kind[i] as u32]);
        out.push([l[0], l[1], l[2], p.id[i]]);
    }
    out
}

/// The particles of device records, replacing `p`'s.
pub fn from_records(rec: &[[u32; 4]], p: &mut sph_core::Particles) {
    use sph_core::Kind;
    p.truncate(0);
    for r in rec.chunks_exact(RECORD_LEN) {
        let pos = [0, 1, 2].map(|k| unfixed(r[0][k], r[2][k]));
        let kind = match r[1][3] {
            0 => Kind::Fluid,
            1 => Kind::Wall,
            2 => Kind::Body,
            _ => Kind::Buffer,
        };
        let v = [0, 1, 2].map(|k| f32::from_bits(r[1][k]));
        p.push(pos, v, f32::from_bits(r[0][3]), kind, r[2][3]);
    }
}
