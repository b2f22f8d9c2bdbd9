//! One compute kernel: a WGSL entry point, its pipeline, and how it is dispatched over n items.
//!
//! Every kernel's uniform parameters begin with two words, the item count n and the row width
//! (threads per row of the 2-D dispatch: at most 65,535 workgroups along x, the rest along y);
//! the caller gives the words after them.

use crate::device::Device;
use std::collections::HashMap;
use std::sync::Mutex;
use wgpu::util::DeviceExt;

/// Bind groups kept per kernel before the cache is emptied (a step's dispatches number a few
/// dozen; the words of a dispatch that depends on dt change every step).
const CACHED: usize = 256;

type Key = (Vec<u32>, Vec<wgpu::Buffer>);

pub struct Kernel {
    pipeline: wgpu::ComputePipeline,
    /// Threads per workgroup, as the entry point declares.
    group: u32,
    label: &'static str,
    /// Bind groups (each with its parameter buffer) by the words and buffers they were made
    /// for: a step repeats its dispatches with the same arguments, so after the first step
    /// most dispatches allocate nothing.
    cache: Mutex<HashMap<Key, wgpu::BindGroup>>,
}

impl Kernel {
    pub fn new(dev: &Device, label: &'static str, source: &str, entry: &str, group: u32) -> Self {
        let module = dev
            .device
            .create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some(label),
                source: wgpu::ShaderSource::Wgsl(source.into()),
            });
        let pipeline = dev
            .device
            .create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                label: Some(label),
                layout: None,
                module: &module,
                entry_point: Some(entry),
                compilation_options: Default::default(),
                cache: None,
            });
        Kernel {
            pipeline,
            group,
            label,
            cache: Mutex::new(HashMap::new()),
        }
    }

    /// Records the kernel over `n` items into `enc`: binding 0 the parameters (n, row, then
    /// `words`), bindings 1.. the `buffers` in order.
    pub fn record(
        &self,
        dev: &Device,
        enc: &mut wgpu::CommandEncoder,
        n: u32,
        words: &[u32],
        buffers: &[&wgpu::Buffer],
    ) {
        let total = n.div_ceil(self.group).max(1);
        let gx = total.min(65_535);
        let gy = total.div_ceil(gx);
        let mut prm = vec![n, gx * self.group];
        prm.extend_from_slice(words);
        prm.resize(prm.len().next_multiple_of(4), 0);
        let key = (prm, buffers.iter().map(|&b| b.clone()).collect::<Vec<_>>());
        let mut cache = self.cache.lock().unwrap_or_else(|e| e.into_inner());
        if cache.len() >= CACHED && !cache.contains_key(&key) {
            cache.clear();
        }
        let bind = cache
            .entry(key)
            .or_insert_with_key(|(prm, _)| self.bind_group(dev, prm, buffers));
        let mut pass = enc.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some(self.label),
            timestamp_writes: None,
        });
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &*bind, &[]);
        pass.dispatch_workgroups(gx, gy, 1);
    }

    /// A bind group of a new parameter buffer holding `prm` and the `buffers`.
    fn bind_group(&self, dev: &Device, prm: &[u32], buffers: &[&wgpu::Buffer]) -> wgpu::BindGroup {
        let uniform = dev
            .device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(self.label),
                contents: bytemuck::cast_slice(prm),
                usage: wgpu::BufferUsages::UNIFORM,
            });
        let mut entries = vec![wgpu::BindGroupEntry {
            binding: 0,
            resource: uniform.as_entire_binding(),
        }];
        entries.extend(
            buffers
                .iter()
                .enumerate()
                .map(|(k, b)| wgpu::BindGroupEntry {
                    binding: k as u32 + 1,
                    resource: b.as_entire_binding(),
                }),
        );
        dev.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some(self.label),
            layout: &self.pipeline.get_bind_group_layout(0),
            entries: &entries,
        })
    }
}

/// A command encoder, submitted by [`submit`].
pub fn encoder(dev: &Device, label: &str) -> wgpu::CommandEncoder {
    dev.device
        .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some(label) })
}

pub fn submit(dev: &Device, enc: wgpu::CommandEncoder) {
    dev.queue.submit([enc.finish()]);
}
