//! Scene gauges → samples and CSV columns.

use crate::scene::Gauge;
use sph_core::gauges::sample_point;
use sph_core::{ElevationGauge, Grid, Kind, Model, Particles};

/// The CSV header (with units) of a gauge's file.
pub fn header(g: &Gauge) -> &'static str {
    match g {
        Gauge::Pressure { .. } => "time_s,pressure_pa",
        Gauge::Velocity { .. } => "time_s,u_m_s,v_m_s,w_m_s",
        Gauge::Elevation { .. } => "time_s,elevation_m",
        Gauge::Front { .. } => "time_s,front_x_m",
        Gauge::Volume { .. } => "time_s,mean_depth_m",
        Gauge::Profile { .. } => crate::profiles::HEADER,
    }
}

/// One sample of a gauge (the columns after time); profiles are sampled by `profiles`.
pub fn sample(g: &Gauge, model: &Model, grid: &Grid, p: &Particles) -> Vec<f64> {
    match g {
        Gauge::Pressure { at, .. } => vec![sample_point(model, grid, p, *at).pressure],
        Gauge::Velocity { at, .. } => sample_point(model, grid, p, *at).velocity.to_vec(),
        Gauge::Elevation {
            x, y, z_min, z_max, ..
        } => {
            let e = ElevationGauge {
                x: *x,
                y: *y,
                z_min: *z_min,
                z_max: *z_max,
                dz: 0.25 * model.dp,
            };
            vec![e.sample(model, grid, p)]
        }
        Gauge::Front { z_max, .. } => {
            let x = (0..p.len())
                .filter(|&i| p.kind[i] == Kind::Fluid && p.pos[i][2] <= *z_max)
                .map(|i| p.pos[i][0])
                .fold(f64::NEG_INFINITY, f64::max);
            vec![x + 0.5 * model.dp]
        }
        Gauge::Volume { x_min, x_max, .. } => {
            let volume: f64 = (0..p.len())
                .filter(|&i| {
                    p.kind[i] == Kind::Fluid && p.pos[i][0] >= *x_min && p.pos[i][0] < *x_max
                })
                .map(|i| model.mass / p.rho[i] as f64)
                .sum();
            let width = if model.dim.n() == 3 {
                model.domain.max[1] - model.domain.min[1]
            } else {
                1.0
            };
            vec![volume / ((x_max - x_min) * width)]
        }
        Gauge::Profile { .. } => vec![],
    }
}
