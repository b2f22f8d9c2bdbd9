//! Exclusive prefix sums on the device, any length: block scans of 256, their totals scanned
//! the same way, level by level, then added back down.

use crate::buffer;
use crate::device::Device;
use crate::kernel::Kernel;

const BLOCK: u32 = 256;

pub struct Scan {
    block: Kernel,
    add: Kernel,
}

impl Scan {
    pub fn new(dev: &Device) -> Self {
        let src = concat!(include_str!("count.wgsl"), include_str!("scan.wgsl"));
        Scan {
            block: Kernel::new(dev, "scan blocks", src, "block", BLOCK),
            add: Kernel::new(dev, "scan add", src, "add", BLOCK),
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
        let blocks = n.div_ceil(BLOCK);
        let sums = buffer::storage::<u32>(dev, "scan sums", blocks as usize);
        self.block.record(dev, enc, n, &[], &[values, &sums]);
        if blocks > 1 {
            self.record(dev, enc, &sums, blocks);
            self.add.record(dev, enc, n, &[], &[values, &sums]);
        }
    }
}
