//! The device's exclusive prefix sum against a sequential one, at lengths that take one, two
//! and three levels of 256-wide blocks (1, 255, 256, 257, 70,000 and 300,000 words).

mod common;

use common::device;
use gpu::{buffer, scan::Scan};

#[test]
fn the_prefix_sum_matches_a_sequential_one_at_every_level() {
    let Some(dev) = device() else { return };
    let scan = Scan::new(&dev);
    let mut s = 12345u32;
    for n in [1usize, 255, 256, 257, 70_000, 300_000] {
        let values: Vec<u32> = (0..n)
            .map(|_| {
                s = s.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
                s >> 28
            })
            .collect();
        let buf = buffer::upload(&dev, "values", &values);
        let mut enc = dev
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: None });
        scan.record(&dev, &mut enc, &buf, n as u32);
        dev.queue.submit([enc.finish()]);
        let got: Vec<u32> = buffer::read_back(&dev, &buf, n).unwrap();
        let mut sum = 0u32;
        let want: Vec<u32> = values
            .iter()
            .map(|&v| {
                let e = sum;
                sum += v;
                e
            })
            .collect();
        assert_eq!(got, want, "n = {n}");
    }
}
