//! Opening a compute device: which adapter, and what it is called in summaries.

use crate::GpuError;

/// A wgpu device and its queue, with the adapter it came from.
pub struct Device {
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    pub info: wgpu::AdapterInfo,
}

/// Adapters ranked for SPH: a discrete GPU first, a CPU emulation (lavapipe, llvmpipe) last.
fn rank(t: wgpu::DeviceType) -> u32 {
    match t {
        wgpu::DeviceType::DiscreteGpu => 0,
        wgpu::DeviceType::IntegratedGpu => 1,
        wgpu::DeviceType::VirtualGpu => 2,
        wgpu::DeviceType::Other => 3,
        wgpu::DeviceType::Cpu => 4,
    }
}

impl Device {
    /// Opens the best adapter, or the first whose name contains `name` (case-insensitive;
    /// from `SPINDRIFT_ADAPTER` when `name` is None). Vulkan is tried before GL.
    pub fn open(name: Option<&str>) -> Result<Device, GpuError> {
        let wanted = name
            .map(str::to_owned)
            .or_else(|| std::env::var("SPINDRIFT_ADAPTER").ok())
            .map(|s| s.to_lowercase());
        let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
            backends: wgpu::Backends::VULKAN | wgpu::Backends::GL,
            ..wgpu::InstanceDescriptor::new_without_display_handle()
        });
        let mut adapters = pollster::block_on(instance.enumerate_adapters(wgpu::Backends::all()));
        let listed: Vec<String> = adapters.iter().map(|a| describe(&a.get_info())).collect();
        adapters.retain(|a| {
            let i = a.get_info();
            let named = wanted
                .as_deref()
                .is_none_or(|w| i.name.to_lowercase().contains(w));
            let computes = a
                .get_downlevel_capabilities()
                .flags
                .contains(wgpu::DownlevelFlags::COMPUTE_SHADERS);
            named && computes
        });
        adapters.sort_by_key(|a| {
            let i = a.get_info();
            (rank(i.device_type), i.backend != wgpu::Backend::Vulkan)
        });
        let adapter = adapters
            .into_iter()
            .next()
            .ok_or_else(|| GpuError::NoAdapter {
                wanted: wanted.clone(),
                listed,
            })?;
        let info = adapter.get_info();
        // What GLES 3.1 guarantees, with buffers as large as the adapter allows (a million
        // particles' arrays pass the default 128 MiB binding).
        let mut limits = wgpu::Limits::downlevel_defaults();
        let has = adapter.limits();
        limits.max_storage_buffer_binding_size = has.max_storage_buffer_binding_size;
        limits.max_buffer_size = has.max_buffer_size;
        // The pair sums and mDBC's refresh bind five storage buffers (GLES guarantees four).
        limits.max_storage_buffers_per_shader_stage = has.max_storage_buffers_per_shader_stage;
        if has.max_storage_buffers_per_shader_stage < 5 {
            return Err(GpuError::Device(format!(
                "{}: {} storage buffers per shader stage; the backend needs 5",
                describe(&info),
                has.max_storage_buffers_per_shader_stage
            )));
        }
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("spindrift"),
            required_limits: limits,
            ..Default::default()
        }))
        .map_err(|e| GpuError::Device(format!("{}: {e}", describe(&info))))?;
        Ok(Device {
            device,
            queue,
            info,
        })
    }

    /// False for a CPU emulation of a GPU (lavapipe, llvmpipe, SwiftShader).
    pub fn is_hardware(&self) -> bool {
        self.info.device_type != wgpu::DeviceType::Cpu
    }

    /// The adapter in words: name, driver and API, as summaries report it.
    pub fn describe(&self) -> String {
        describe(&self.info)
    }
}

fn describe(i: &wgpu::AdapterInfo) -> String {
    let driver = if i.driver_info.is_empty() {
        i.driver.clone()
    } else {
        format!("{} {}", i.driver, i.driver_info)
    };
    format!("{} ({}, {:?})", i.name, driver.trim(), i.backend)
}
