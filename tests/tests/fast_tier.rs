//! The fast tier of the validation suite: every case of `spindrift_tests::cases` at its reduced
//! resolution, one test each, printing what it measured beside its bound (run with
//! `-- --show-output`, as `.ci/run` does, to see them for passing tests too). The full tier runs
//! the same cases at full resolution: `cargo run --release -p spindrift-tests --bin validate`.

use spindrift_tests::cases::run_fast;

macro_rules! fast {
    ($($test:ident => $case:literal),* $(,)?) => {
        $(#[test] fn $test() { run_fast($case); })*

        /// Every case of the suite has its test here.
        #[test]
        fn every_case_has_a_fast_test() {
            let tested = [$($case),*];
            for c in spindrift_tests::cases::all() {
                assert!(tested.contains(&c.name), "case {} has no fast-tier test", c.name);
            }
        }
    };
}

fast! {
    diffusion => "diffusion",
    still_water => "still-water",
    soak => "soak",
    dam_break => "dam-break",
    restart => "restart",
    stability => "stability",
    kleefsman => "kleefsman",
    impact => "dam-break-impact",
    impact_lobovsky => "dam-break-lobovsky",
    archimedes_2d => "archimedes-2d",
    archimedes_3d => "archimedes-3d",
    mesh_shapes => "mesh-shapes",
    beach_shoaling => "beach-shoaling",
    plate_bands => "plate-bands",
    coupled_restart => "coupled-restart",
    floating_2d => "floating-2d",
    floating_3d => "floating-3d",
    // The flume cases are the longest: named to start early (the harness runs tests in name
    // order, two at a time), so that short ones fill the end instead of a long one alone.
    flume_3d_against_2d => "waves-3d-periodic",
    flume_regular_h005 => "waves-regular-h005",
    flume_regular_h012 => "waves-regular-h012",
    flume_level_control => "waves-level-control",
    flume_focused => "waves-focused",
    body_stability => "body-stability",
    watch_moving_water => "watch-moving-water",
    hinged_cylinder_still => "hinged-cylinder-still",
    piston => "piston",
    open_still => "open-still",
    open_restart => "open-restart",
    current => "current",
    cylinder_study => "cylinder-study",
}
