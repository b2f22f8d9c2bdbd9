//! `bodies/NAME_fx.png` (and `NAME_angle.png` for a hinged body) at the end of a `spindrift run` with
//! bodies: the horizontal wave load is what a user of a wave flume looks at first.

use crate::plot::{lines, Series};
use coupling::BodyRecord;
use std::path::Path;

/// Writes the plots; a failure (no font, say) is returned for the run's warnings, not raised.
pub fn write(out: &Path, name: &str, rec: &[BodyRecord]) -> Result<(), String> {
    if rec.is_empty() {
        return Ok(());
    }
    let dir = out.join("bodies");
    let fx: Vec<(f64, f64)> = rec.iter().map(|r| (r.time, r.fluid.force.x)).collect();
    lines(
        &dir.join(format!("{name}_fx.png")),
        &format!("{name}: horizontal fluid force"),
        "t (s)",
        "Fx (N; N/m in 2-D)",
        &[Series::line("Fx", &fx)],
    )?;
    if rec.iter().any(|r| r.angle != 0.0) {
        let a: Vec<(f64, f64)> = rec.iter().map(|r| (r.time, r.angle.to_degrees())).collect();
        lines(
            &dir.join(format!("{name}_angle.png")),
            &format!("{name}: hinge angle"),
            "t (s)",
            "angle (°)",
            &[Series::line("angle", &a)],
        )?;
    }
    Ok(())
}

/// The force plots as a run observer: drawn at the end of the run from its body records.
#[derive(Default)]
pub struct ForcePlots;

impl scenarios::observe::Observer for ForcePlots {
    fn ended(&mut self, end: &scenarios::observe::Ended) -> Vec<String> {
        end.records
            .bodies
            .iter()
            .filter_map(|(name, rec)| write(end.out, name, rec).err())
            .map(|e| format!("no force plot: {e}"))
            .collect()
    }
}
