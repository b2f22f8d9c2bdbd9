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

pub mod buffer;
mod device;
pub mod interact;
mod kernel;
pub mod pack;
pub mod scan;
pub mod sort;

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
}

/// The particles as the device holds them: (x, y, z relative to `origin`, ρ) and (v, kind).
pub fn device_arrays(p: &sph_core::Particles, origin: [f64; 3]) -> (Vec<[f32; 4]>, Vec<[f32; 4]>) {
    let xr = p
        .pos
        .iter()
        .zip(&p.rho)
        .map(|(x, &r)| {
            [
                (x[0] - origin[0]) as f32,
                (x[1] - origin[1]) as f32,
                (x[2] - origin[2]) as f32,
                r,
            ]
        })
        .collect();
    let vk = p
        .vel
        .iter()
        .zip(&p.kind)
        .map(|(v, &k)| [v[0], v[1], v[2], f32::from_bits(k as u32)])
        .collect();
    (xr, vk)
}
