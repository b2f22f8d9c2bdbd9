//! Still water in a 3-D flume periodic across its width, with a zero-velocity inlet at one end
//! and an outlet at the other (mDBC bed), stays still and keeps its mass.
//!
//! References and bounds:
//! - mass balance: the particle count obeys initial + created − removed exactly (bookkeeping),
//!   and the net change of fluid mass stays within 0.1% (the bound: a still tank must
//!   neither gain nor lose water through its open ends);
//! - stillness: the largest fluid speed stays below 2% of √(g h) and the surface at the middle
//!   stays within dp/4 of its first reading. The bound is what a coarse lattice's own
//!   free-surface settling costs in its first second (measured 1.3% of √(g h) in the top
//!   row, across the whole length and in 2-D too, not at the buffers); a buffer with a wrong
//!   density or velocity drives jets of several per cent at the planes.
//!
//! dp = 0.05 m, 0.4 m of water, coefh 1.0. Fast tier 0.3 s at CFL 0.4 (about 9 acoustic crossings of
//! the depth and 5 of the length, long enough for a bad buffer density to show); full tier
//! 3 s, the scene's own end time.

use super::{completed, Case};
use crate::{builtin, run_scene, series, Bound, CaseReport, Check, Tier};

pub const CASE: Case = Case {
    name: "open-still",
    title: "Still water with open ends and periodic sides, 3-D",
    reference: "mass conservation; still water",
    page: "waves.md",
    fast: "dp 0.05 m, CFL 0.4, 0.3 s; books exact, mass 0.1%, speed 2% √(gh), surface dp/4",
    full: "dp 0.05 m, 3 s; the same bounds",
    run,
};

fn run(tier: Tier) -> CaseReport {
    let until = tier.pick(0.3, 3.0);
    let mut c = Check::new(
        CASE.name,
        tier,
        format!("open-still-3d, dp 0.05 m, coefh 1.0, {until} s"),
    );
    let mut s = builtin("open-still-3d");
    s.physics.coefh = 1.0;
    super::fast_cfl(tier, &mut s);
    let r = run_scene(&s, Some(0.05), Some(until), "open-still");
    if !completed(&mut c, &r) {
        return c.finish();
    }
    super::books(&mut c, &r, Some(0.1));
    let vmax = sph_core::guard::max_speed(&r.state.particles);
    c.figure(
        "largest fluid speed / √(g h)",
        100.0 * vmax / (9.81f64 * 0.4).sqrt(),
        "%",
        Bound::AtMost(2.0),
    );
    let eta = series(&r, "eta_x05");
    let (first, last) = (eta[0].1[0], eta.last().expect("samples").1[0]);
    c.figure(
        "surface at x = 0.5 m, last less first reading",
        (last - first) / 0.05,
        "dp",
        Bound::Abs(0.25),
    );
    c.finish()
}
