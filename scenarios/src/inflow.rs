//! Scene inlets and outlets → sph-core open-boundary zones, with the `waves` models adapted
//! to sph-core's `Inflow` (sph-core knows no wave theory).

use crate::scene::Scene;
use crate::scene_open::{BufferDensity, Inlet, OutletLevel, OutletVelocity, WaveOrder, WaveSpec};
use crate::validate::SceneError;
use sph_core::open::{
    ramp_factor, DensityRule, InflowMode, InflowModes, LevelControl, LevelRule, ModeStretching,
    Still, VelocityRule, Zone,
};
use sph_core::{Inflow, Model};
use std::sync::Arc;
use waves::{FocusedGroup, Order, PaperCase, RegularWave, Stretching, TimeSeriesWave, WaveModel};

/// A wave model in scene coordinates: z shifted by the still-water level, a start-up ramp,
/// and an optional uniform current (the return flow that cancels a regular wave's drift).
pub struct WaveInflow {
    pub wave: Box<dyn WaveModel>,
    pub swl: f64,
    pub ramp: f64,
    pub current: f64,
}

impl Inflow for WaveInflow {
    fn elevation(&self, t: f64, x: f64, y: f64) -> f64 {
        self.swl + ramp_factor(self.ramp, t) * self.wave.elevation(x, y, t)
    }

    fn velocity(&self, t: f64, x: f64, y: f64, z: f64) -> [f64; 3] {
        let f = ramp_factor(self.ramp, t);
        let v = self.wave.velocity(x, y, z - self.swl, t);
        [f * (v[0] + self.current), f * v[1], f * v[2]]
    }

    fn uniform_along(&self, axis: usize) -> bool {
        axis == 1 && !self.wave.varies_along_y()
    }

    fn modes(&self) -> Option<InflowModes> {
        let m = self.wave.modes()?;
        Some(InflowModes {
            swl: self.swl,
            depth: m.depth,
            dir: m.dir,
            xi_ref: m.xi_ref,
            reference_time: m.reference_time,
            stretching: match m.stretching {
                Stretching::None => ModeStretching::None,
                Stretching::Vertical => ModeStretching::Vertical,
                Stretching::Extrapolation => ModeStretching::Extrapolation,
                Stretching::Wheeler => ModeStretching::Wheeler,
            },
            modes: m
                .modes
                .iter()
                .filter(|q| q.velocity != 0.0)
                .map(|q| InflowMode {
                    kappa: q.kappa,
                    omega: q.omega,
                    phase: q.phase,
                    velocity: q.velocity,
                    second: q.second,
                })
                .collect(),
            ramp: self.ramp,
            current: self.current,
        })
    }
}

/// A steady current of `speed` (m/s along +x) under a level surface, uniform over the depth
/// and ramped from rest: the inflow of `inlet.current` over still water.
pub struct SteadyCurrent {
    pub level: f64,
    pub speed: f64,
    pub ramp: f64,
}

impl Inflow for SteadyCurrent {
    fn elevation(&self, _t: f64, _x: f64, _y: f64) -> f64 {
        self.level
    }

    fn velocity(&self, t: f64, _x: f64, _y: f64, _z: f64) -> [f64; 3] {
        [ramp_factor(self.ramp, t) * self.speed, 0.0, 0.0]
    }

    fn uniform_along(&self, _axis: usize) -> bool {
        true
    }
}

fn order(o: WaveOrder) -> Order {
    match o {
        WaveOrder::Linear => Order::Linear,
        WaveOrder::Second => Order::Second,
    }
}

fn bad(field: &str, value: impl std::fmt::Display, allowed: impl Into<String>) -> SceneError {
    SceneError::Range {
        field: field.into(),
        value: value.to_string(),
        allowed: allowed.into(),
    }
}

/// The wave model that drives an inlet (gravity from the scene, so the SPH and the theory
/// agree), with any focusing correction applied.
pub fn wave_model(inlet: &Inlet, g: f64) -> Result<Option<Box<dyn WaveModel>>, SceneError> {
    model_of(inlet, g, true)
}

/// The wave the inlet aims at: as `wave_model`, without a focusing correction. Comparisons
/// with theory use this one.
pub fn target_model(inlet: &Inlet, g: f64) -> Result<Option<Box<dyn WaveModel>>, SceneError> {
    model_of(inlet, g, false)
}

fn model_of(
    inlet: &Inlet,
    g: f64,
    corrected: bool,
) -> Result<Option<Box<dyn WaveModel>>, SceneError> {
    let depth = inlet.still_water_level - inlet.bed;
    let err = |f: &str, e: &dyn std::fmt::Display| bad(f, e, "values the wave model accepts");
    Ok(Some(match &inlet.wave {
        WaveSpec::Still => return Ok(None),
        WaveSpec::Regular {
            height,
            period,
            order: o,
            phase,
        } => Box::new(
            RegularWave::new(*height, *period, depth)
                .and_then(|w| w.with_gravity(g))
                .and_then(|w| w.with_phase(*phase))
                .map_err(|e| err("inlet.wave.regular", &e))?
                .with_order(order(*o)),
        ),
        WaveSpec::Focused { .. } => {
            Box::new(focused_group(inlet, g, corrected)?.expect("the wave is a focused group"))
        }
        WaveSpec::TimeSeries { path } => Box::new(
            TimeSeriesWave::from_path(path, depth)
                .map_err(|e| err("inlet.wave.time_series.path", &e))?,
        ),
    }))
}

/// The focused group of an inlet (None when its wave is another kind), with or without its
/// focusing correction.
pub fn focused_group(
    inlet: &Inlet,
    g: f64,
    corrected: bool,
) -> Result<Option<FocusedGroup>, SceneError> {
    let depth = inlet.still_water_level - inlet.bed;
    let err = |f: &str, e: &dyn std::fmt::Display| bad(f, e, "values the wave model accepts");
    let WaveSpec::Focused {
        case,
        amplitude,
        peak_period,
        order: o,
        components,
        focus_x,
        focus_t,
        correction,
    } = &inlet.wave
    else {
        return Ok(None);
    };
    let b = match (case, amplitude, peak_period) {
        (Some(c), None, None) => {
            let pc = PaperCase::from_name(c).ok_or_else(|| {
                bad(
                    "inlet.wave.focused.case",
                    c,
                    "T12NB3, T12BR1, T12BR2, T14NB3, T14BR1 or T14BR2",
                )
            })?;
            if (depth - PaperCase::DEPTH).abs() > 1e-9 {
                return Err(bad(
                    "inlet.still_water_level",
                    inlet.still_water_level,
                    format!(
                        "bed + {} m: the paper cases are for 1 m depth",
                        PaperCase::DEPTH
                    ),
                ));
            }
            pc.group()
        }
        (None, Some(a), Some(tp)) => FocusedGroup::builder(*a, *tp, depth),
        _ => {
            return Err(bad(
                "inlet.wave.focused",
                "case/amplitude/peak_period",
                "either `case` alone or both `amplitude` and `peak_period`",
            ))
        }
    };
    Ok(Some(
        b.components(*components)
            .order(order(*o))
            .gravity(g)
            .focus(*focus_x, *focus_t)
            .correction(if corrected {
                correction.clone()
            } else {
                vec![]
            })
            .build()
            .map_err(|e| err("inlet.wave.focused", &e))?,
    ))
}

/// The mean volume flux per unit width a periodic wave pushes through an inlet at x (the
/// Stokes drift a closed flume returns), as the buffer pushes it: the rows of the dp lattice
/// that lie under the surface, each carrying u dp. The continuous integral would leave the
/// difference the lattice makes at the surface (a sizeable part of a small drift) to raise or
/// lower the flume.
pub fn mean_flux(w: &dyn WaveModel, x: f64, period: f64, dp: f64) -> f64 {
    let nt = 400;
    let h = w.depth();
    let rows = ((h + 2.0 * h) / dp).ceil() as usize;
    let mut q = 0.0;
    for i in 0..nt {
        let t = (i as f64 + 0.5) * period / nt as f64;
        let eta = w.elevation(x, 0.0, t);
        for j in 0..rows {
            let z = -h + (j as f64 + 0.5) * dp;
            if z >= eta {
                break;
            }
            q += w.velocity(x, 0.0, z, t)[0] * dp;
        }
    }
    q / nt as f64
}

fn density(d: BufferDensity) -> DensityRule {
    match d {
        BufferDensity::Extrapolated => DensityRule::Extrapolated,
        BufferDensity::Hydrostatic => DensityRule::Hydrostatic,
    }
}

/// The names of the zones `zones` makes, in its order.
pub fn plane_names(scene: &Scene) -> Vec<&'static str> {
    let inlet = scene.inlet.as_ref().map(|_| "inlet");
    let outlet = scene.outlet.as_ref().map(|_| "outlet");
    inlet.into_iter().chain(outlet).collect()
}

/// The zones of a scene (empty without inlet and outlet).
pub fn zones(scene: &Scene, model: &Model) -> Result<Vec<Zone>, SceneError> {
    let lateral = |y: Option<[f64; 2]>| y.unwrap_or([model.domain.min[1], model.domain.max[1]]);
    let mut out = vec![];
    if let Some(i) = &scene.inlet {
        let inflow: Arc<dyn Inflow> = match wave_model(i, model.g_abs())? {
            None if i.current != 0.0 => Arc::new(SteadyCurrent {
                level: i.still_water_level,
                speed: i.current,
                ramp: i.ramp,
            }),
            None => Arc::new(Still {
                level: i.still_water_level,
            }),
            Some(w) => {
                let current = match (&i.wave, i.return_current) {
                    (WaveSpec::Regular { period, .. }, true) => {
                        -mean_flux(&*w, i.x, *period, model.dp) / w.depth()
                    }
                    _ => 0.0,
                };
                Arc::new(WaveInflow {
                    wave: w,
                    swl: i.still_water_level,
                    ramp: i.ramp,
                    current,
                })
            }
        };
        let mut z = Zone::x_plane(i.x, 1.0, [i.bed, i.z_max], inflow);
        z.layers = i.layers;
        z.lateral = lateral(i.y);
        z.density = density(i.density);
        z.level_control = i.level_control.map(|c| {
            let width = if model.dim.n() == 3 {
                z.lateral[1] - z.lateral[0]
            } else {
                1.0
            };
            LevelControl {
                tau: c.tau,
                filter: c.filter,
                cross_section: (i.still_water_level - i.bed) * width,
            }
        });
        out.push(z);
    }
    if let Some(o) = &scene.outlet {
        let mut z = Zone::x_plane(
            o.x,
            -1.0,
            [o.bed, o.z_max],
            Arc::new(Still {
                level: o.still_water_level,
            }),
        );
        z.layers = o.layers;
        z.lateral = lateral(o.y);
        z.density = density(o.density);
        z.velocity = match o.velocity {
            OutletVelocity::ZeroGradient => VelocityRule::ZeroGradient,
            OutletVelocity::Radiating => {
                let depth = o.still_water_level - o.bed;
                // The inlet's flux U d_in leaves through this plane's depth, ramped with it.
                let (mean, ramp) = scene.inlet.as_ref().map_or((0.0, 0.0), |i| {
                    (i.current * (i.still_water_level - i.bed) / depth, i.ramp)
                });
                VelocityRule::Radiating {
                    mean,
                    ramp,
                    gain: (model.g_abs() / depth).sqrt(),
                    level: o.still_water_level,
                }
            }
            OutletVelocity::Still => VelocityRule::Imposed,
        };
        z.level = match o.level {
            OutletLevel::Still => LevelRule::Imposed,
            OutletLevel::Free => LevelRule::Free,
        };
        out.push(z);
    }
    Ok(out)
}

/// The default domain grown to hold the inlet and outlet buffers (and 2h beyond them), so
/// the grid never drops a buffer particle as "out of the domain".
pub fn grow_domain(scene: &Scene, mut d: sph_core::Aabb, dp: f64, h: f64) -> sph_core::Aabb {
    let planes = scene
        .inlet
        .iter()
        .map(|i| (i.x - i.layers as f64 * dp, i.z_max))
        .chain(
            scene
                .outlet
                .iter()
                .map(|o| (o.x + o.layers as f64 * dp, o.z_max)),
        );
    for (x, z) in planes {
        d.min[0] = d.min[0].min(x - 2.0 * h);
        d.max[0] = d.max[0].max(x + 2.0 * h);
        d.max[2] = d.max[2].max(z + 2.0 * h);
    }
    d
}

/// The fluid must reach each plane on the buffer's lattice (its nearest particles dp/2
/// inside): a gap between fluid and buffer lets the fluid slump into it and, with a
/// zero-gradient outlet, drain away (measured: 6% of the water in 9 s for a plane 1/4 dp off).
pub fn check_lattice(zones: &[Zone], p: &sph_core::Particles, dp: f64) -> Result<(), SceneError> {
    for (zi, z) in zones.iter().enumerate() {
        let nearest = (0..p.len())
            .filter(|&i| p.kind[i] == sph_core::Kind::Fluid)
            .map(|i| z.depth_in(&p.pos[i]))
            .filter(|d| *d >= 0.0)
            .fold(f64::INFINITY, f64::min);
        if nearest.is_finite() && (nearest - 0.5 * dp).abs() > 0.1 * dp {
            let which = if z.sign > 0.0 { "inlet.x" } else { "outlet.x" };
            return Err(bad(
                which,
                z.at,
                format!(
                    "a plane on the fluid's lattice: its nearest fluid particles lie {nearest:.4} m inside, \
                     not dp/2 = {:.4} m (zone {zi}); move the plane or the fluid block's edge \
                     by a multiple of dp",
                    0.5 * dp
                ),
            ));
        }
    }
    Ok(())
}
