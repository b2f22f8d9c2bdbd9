//! Validation c: still water in a 3-D flume periodic across its width, with a zero-velocity
//! inlet at one end and an outlet at the other (mDBC bed), stays still and keeps its mass.
//!
//! References and tolerances:
//! - mass balance: the particle count obeys initial + created − removed exactly (bookkeeping),
//!   and the net change of fluid mass stays within 0.1% (the bound: a still tank must
//!   neither gain nor lose water through its open ends);
//! - stillness: the largest fluid speed stays below 2% of √(g h) and the surface at the middle
//!   stays within dp/4 of its first reading. The bound is what a coarse lattice's own
//!   free-surface settling costs in its first second (measured 1.3% of √(g h) in the top
//!   row, across the whole length and in 2-D too, not at the buffers); a buffer with a wrong
//!   density or velocity drives jets of several per cent at the planes.
//!
//! Reduced for CI: dp = 0.05 m, 0.4 m of water, 1 s (about 30 acoustic crossings of the
//! depth and 10 of the length, long enough for a bad buffer density to show).

use spindrift_tests::*;

#[test]
fn still_open_flume_stays_still_and_keeps_its_mass() {
    let t = std::time::Instant::now();
    let mut s = builtin("open-still-3d");
    s.physics.coefh = 1.0;
    let r = run_scene(&s, Some(0.05), Some(1.0), "open-still");
    assert!(r.instability.is_none(), "{:?}", r.instability);
    let b = r.summary.open_boundaries.clone().expect("balance");
    println!("{b:?}; wall time {:.1} s", t.elapsed().as_secs_f64());
    assert_eq!(b.closure_error, 0.0);
    assert!(b.net_change.abs() <= 1e-3, "{b:?}");
    let vmax = sph_core::guard::max_speed(&r.state.particles);
    println!("max fluid speed {vmax:.2e} m/s");
    assert!(vmax < 0.02 * (9.81f64 * 0.4).sqrt(), "{vmax}");
    let eta = series(&r, "eta_x05");
    let (first, last) = (eta[0].1[0], eta.last().unwrap().1[0]);
    println!("surface at x = 0.5 m: {first:.4} → {last:.4} m");
    assert!((last - first).abs() < 0.25 * 0.05, "{first} {last}");
}
