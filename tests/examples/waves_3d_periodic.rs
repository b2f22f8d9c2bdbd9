//! Writes the four flumes of the `waves-3d-periodic` case (2-D, 2-D at the 3-D run's h, 2-D
//! at its h and ν, 3-D) at spacing DP as scene files, with checkpoints every 0.5 s, so that a
//! long 3-D run can go through `spindrift run DIR/waves-3d.json --out RUN`, continue with
//! `spindrift run --resume RUN`, and be compared with `spindrift compare waves RUN3D --against
//! RUN2D`. The case itself runs with `validate --only waves-3d-periodic`.
//!
//! cargo run --release -p spindrift-tests --example waves_3d_periodic -- DP DIR [UNTIL]

use spindrift_tests::cases::waves_3d_periodic::{variant, FULL, VARIANTS};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (Some(dp), Some(dir)) = (args.first(), args.get(1)) else {
        eprintln!("usage: waves_3d_periodic DP DIR [UNTIL]");
        std::process::exit(2);
    };
    let dp: f64 = dp.parse().unwrap_or_else(|_| {
        eprintln!("DP: {dp:?} is not a number");
        std::process::exit(2)
    });
    let until: f64 = args
        .get(2)
        .map_or(12.0, |u| u.parse().expect("UNTIL is a number"));
    let dir = std::path::PathBuf::from(dir);
    std::fs::create_dir_all(&dir).expect("DIR can be made");
    for k in 0..VARIANTS.len() {
        let mut scene = variant(k, dp, until, FULL);
        scene.dp = dp;
        scene.output.checkpoint_interval = 0.5;
        let path = dir.join(format!("{}.json", scene.name));
        std::fs::write(
            &path,
            serde_json::to_string_pretty(&scene).expect("scenes serialise"),
        )
        .expect("the scene is written");
        println!("wrote {}", path.display());
    }
}
