//! `spindrift compare kleefsman` on a run whose gauges are the experiment itself (resampled at
//! 5 ms, as a run writes them): the errors must vanish to within the resampling, and the
//! report and plots must be written.

use std::io::Write;
use std::path::PathBuf;

#[test]
fn kleefsman_comparison_of_the_experiment_with_itself() {
    let reference = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../data/reference");
    let run = std::env::temp_dir().join(format!("spindrift-compare-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&run);
    std::fs::create_dir_all(run.join("gauges")).unwrap();
    for (file, names) in [
        ("kleefsman2005_pressure.tsv", ["P1", "P2", "P3", "P4"]),
        ("kleefsman2005_water_level.tsv", ["H1", "H2", "H3", "H4"]),
    ] {
        let rows = studies::compare::read_table(&reference.join(file)).unwrap();
        for (k, name) in names.iter().enumerate() {
            let series: Vec<(f64, f64)> = rows.iter().map(|r| (r[0], r[k + 1])).collect();
            let mut f =
                std::fs::File::create(run.join("gauges").join(format!("{name}.csv"))).unwrap();
            writeln!(f, "time_s,value").unwrap();
            let mut t = 0.005;
            while t <= 2.0 {
                writeln!(f, "{t},{}", studies::compare::interp(&series, t).unwrap()).unwrap();
                t += 0.005;
            }
        }
    }
    let errors = studies::compare::kleefsman(&run, &reference).unwrap();
    assert_eq!(errors.len(), 8);
    for e in &errors {
        // Linear interpolation of a 1 kHz record onto 5 ms samples reproduces it exactly at
        // the samples; only the peak search can differ by the sampling.
        assert!(e.nrmse < 1e-9, "{}: {}", e.gauge, e.nrmse);
        assert!(
            (e.peak_sim - e.peak_ref).abs() <= 0.1 * e.peak_ref.abs(),
            "{}: peak {} vs {}",
            e.gauge,
            e.peak_sim,
            e.peak_ref
        );
    }
    for f in [
        "kleefsman.json",
        "kleefsman.md",
        "kleefsman_pressure_P1.png",
        "kleefsman_levels_H4.png",
    ] {
        assert!(run.join("compare").join(f).exists(), "missing {f}");
    }
}
