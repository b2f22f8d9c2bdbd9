//! Advice on a valid scene whose settings are known to cost accuracy in what it measures.
//! `spindrift check` prints it, and a run keeps it among summary.json's warnings; neither
//! refuses the scene, as the user may want the setting on purpose (to compare, say).

use crate::scene::{Gauge, Scene, Slip, Wall, WallKind};
use crate::scene_open::WaveSpec;

/// One line per setting the scene would be better without.
pub fn advice(scene: &Scene) -> Vec<String> {
    let mut out = vec![];
    let ph = &scene.physics;
    let transducers = scene
        .gauges
        .iter()
        .any(|g| matches!(g, Gauge::WallPressure { .. }));
    if transducers && ph.walls == WallKind::Mdbc {
        // Measured on dambreak-lobovsky-2d against Lobovský et al. (2014) and on
        // dambreak-impact-2d against De Courcy et al. (2024) (docs/validation.md): the
        // measurements lie between the two walls, so neither is advised over the other.
        out.push(format!(
            "physics.mdbc_slip is {}: wall pressures near the bed after an impact depend on \
             the wall's slip, and no setting reads them all within 10% of measurements: on \
             the dambreak-lobovsky-2d scene (H/dp 75) the quasi-steady load at 3 / 30 / 80 mm \
             reads {NO_SLIP} with \"no_slip\", {WALL_LAW} with \"wall_law\" and {FREE_SLIP} \
             with \"free_slip\" against Lobovsky et al. (2014); run \"no_slip\" and \
             \"free_slip\" to bracket the load (docs/validation.md, Impact pressure on a wall)",
            slip_name(ph.mdbc_slip)
        ));
    }
    let sheet = scene
        .walls
        .iter()
        .any(|w| matches!(w, Wall::Mesh(m) if !m.solid));
    let waves = scene
        .inlet
        .as_ref()
        .is_some_and(|i| !matches!(i.wave, WaveSpec::Still));
    let sheared = matches!(ph.mdbc_slip, Slip::NoSlip | Slip::WallVelocity);
    if sheet && waves && ph.walls == WallKind::Mdbc && sheared {
        // Measured on scenes/beach-2d.json against linear shoaling (docs/meshes.md).
        out.push(format!(
            "physics.mdbc_slip is {}: waves made at the inlet run over a bed sheet, and the \
             artificial viscosity's shear at a no-slip bed damps them as they shoal (11-27% \
             below linear shoaling on a 1:20 beach at dp 0.01 m, 4-10% with \"free_slip\"); \
             for waves over a bed use \"free_slip\" (docs/meshes.md, A wave shoaling on a \
             1:20 beach)",
            slip_name(ph.mdbc_slip)
        ));
    }
    out
}

/// The quasi-steady load at 3 / 30 / 80 mm against the measurements, by wall slip
/// (`dam-break-lobovsky`, full tier, H/dp 75).
const NO_SLIP: &str = "-2 / -25 / -15%";
const FREE_SLIP: &str = "+56 / +38 / -32%";
const WALL_LAW: &str = "+35 / +25 / -24%";

/// The setting as a scene file spells it, quoted.
fn slip_name(s: Slip) -> String {
    serde_json::to_string(&s).expect("a unit variant serialises")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn transducers_on_mdbc_walls_are_told_the_slip_brackets_the_load() {
        let mut scene = crate::builtin::resolve("dambreak-impact-2d").unwrap();
        for slip in [
            Slip::FreeSlip,
            Slip::NoSlip,
            Slip::WallVelocity,
            Slip::WallLaw,
        ] {
            scene.physics.mdbc_slip = slip;
            let a = advice(&scene);
            assert_eq!(a.len(), 1);
            assert!(a[0].contains("physics.mdbc_slip") && a[0].contains(&slip_name(slip)));
        }
        // DBC walls have no slip setting; a scene without transducers measures no wall load.
        scene.physics.walls = WallKind::Dbc;
        assert!(advice(&scene).is_empty());
        let still = crate::builtin::resolve("still-tank-2d").unwrap();
        assert!(advice(&still).is_empty());
    }

    #[test]
    fn waves_over_a_no_slip_bed_sheet_are_advised_free_slip() {
        let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenes/beach-2d.json");
        let mut scene = crate::validate::load(&file).unwrap();
        assert!(advice(&scene).is_empty(), "{:?}", advice(&scene));
        scene.physics.mdbc_slip = Slip::NoSlip;
        let a = advice(&scene);
        assert!(a.len() == 1 && a[0].contains("shoal"), "{a:?}");
        // Flat-bed flumes (box beds) were validated on no-slip: no advice.
        let flume = crate::builtin::resolve("waves-regular-2d").unwrap();
        assert!(advice(&flume).is_empty());
    }
}
