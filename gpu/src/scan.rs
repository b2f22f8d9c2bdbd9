//! Exclusive prefix sums on the device, any length: block scans of 256, their totals scanned
//! the same way, level by level, then added back down.

use crate::buffer;
use crate::device::Device;
use crate::kernel::Kernel;

const BLOCK: u32 = 256;

pub struct Scan {
    block: Kernel,
    add: Kernel,
    /// The block totals of each level, kept between scans (they grow, never shrink), so a
    /// scan allocates nothing once the largest has run.
    sums: std::sync::Mutex<Vec<wgpu::Buffer>>,
}

impl Scan {
    pub fn new(dev: &Device) -> Self {
        let src = concat!(include_str!("count.wgsl"), include_str!("scan.wgsl"));
        Scan {
            block: Kernel::new(dev, "scan blocks", src, "block", BLOCK),
            add: Kernel::new(dev, "scan add", src, "add", BLOCK),
            sums: std::sync::Mutex::new(vec![]),
        }
    }

    /// Replaces the first `n` words of `values` by their exclusive prefix sum.
    pub fn record(
        &self,
        dev: &Device,
        enc: &mut wgpu::CommandEncoder,
        values: &wgpu::Buffer,
        n: u32,
    ) {
        self.level(dev, enc, values, n, 0);
    }

    fn level(
        &self,
        dev: &Device,
        enc: &mut wgpu::CommandEncoder,
        values: &wgpu::Buffer,
        n: u32,
        depth: usize,
    ) {
        let blocks = n.div_ceil(BLOCK);
        let sums = {
            let mut kept = self.sums.lock().unwrap_or_else(|e| e.into_inner());
            let bytes = (blocks as u64 * 4).max(4);
            if kept.len() <= depth {
                kept.push(buffer::storage::<u32>(dev, "scan sums", blocks as usize));
            } else if kept[depth].size() < bytes {
                kept[depth] = buffer::storage::<u32>(dev, "scan sums", blocks as usize);
            }
            kept[depth].clone()
        };
        self.block.record(dev, enc, n, &[], &[values, &sums]);
        if blocks > 1 {
            self.level(dev, enc, &sums, blocks, depth + 1);
            self.add.record(dev, enc, n, &[], &[values, &sums]);
        }
    }
}
