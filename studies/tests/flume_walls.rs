//! The study's flumes pass the scene checks of `scenarios` (the wall-thickness rule above all).

use scenarios::build::build;
use studies::flume::{CylinderModel, Flume};
use waves::PaperCase;

/// The paper's cylinder at three particles across is thinner than the support, with water
/// on every side: not a thin wall. The study's flumes, both models, must build.
#[test]
fn the_paper_flumes_build_at_the_coarse_spacings() {
    for dp in [0.5 / 9.0, 0.5 / 12.0] {
        for model in [CylinderModel::Fixed, CylinderModel::Hinged] {
            let f = Flume {
                inlet_x: -1.0,
                outlet_x: 1.0,
                dp: Some(dp),
                ..Flume::paper(PaperCase::T14BR1, model)
            };
            let scene = f.scene().expect("the flume's scene");
            build(&scene, None).unwrap_or_else(|e| panic!("dp {dp}, {model:?}: {e}"));
        }
    }
}
