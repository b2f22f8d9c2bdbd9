//! The mooring line against the mass–spring oscillator.

use super::measure::zero_crossing_frequency;
use crate::frequency::spring_mass_frequency;
use crate::math::DVec3;
use crate::{BodyGraph, BodySpec, Free, GraphConfig, Inertia, MassProps, Mooring};

fn block(m: f64) -> MassProps {
    MassProps::new(m, DVec3::ZERO, Inertia::diagonal(DVec3::splat(0.1 * m)))
}

/// Reference: f = √(k/m)/2π for a mass on a linear spring, and under gravity the static stretch
/// m g/k. The line runs through the centre of mass, so nothing turns. The line force is explicit
/// (held over each step), a symplectic-Euler-like scheme with a phase error near (ω·dt)²/24 ≈ 4e-7
/// at dt = T/2000. Tolerance 0.1%, well above that and well below any modelling slip.
#[test]
fn horizontal_line_without_gravity() {
    let (m, k) = (10.0, 1000.0);
    let config = GraphConfig {
        gravity: DVec3::ZERO,
        ..GraphConfig::default()
    };
    let mut b = BodyGraph::builder(config);
    let body = b.add_body(BodySpec::new("buoy", block(m))).unwrap();
    b.add(Free::new("free", body)).unwrap();
    // Rest length 0.99 m with the anchor 1 m away: it starts stretched by 1 cm.
    b.add(Mooring::new("line", body, DVec3::ZERO, DVec3::new(-1.0, 0.0, 0.0), k).rest_length(0.99))
        .unwrap();
    let mut g = b.build();
    let expected = spring_mass_frequency(k, m);
    let dt = 1.0 / (2000.0 * expected);
    let (mut t, mut x) = (vec![], vec![]);
    for _ in 0..40_000 {
        g.step(dt).unwrap();
        t.push(g.time());
        x.push(g.body_state(body).position.x + 0.01); // about the equilibrium at x = −0.01 m
    }
    let f = zero_crossing_frequency(&t, &x);
    let err = f / expected - 1.0;
    println!(
        "mooring, horizontal: f = {f:.6} Hz vs √(k/m)/2π = {expected:.6} Hz, error {err:+.2e}"
    );
    assert!(err.abs() < 1e-3);
    let drift = g.body_state(body).position.y.abs() + g.body_state(body).angvel.length();
    assert!(
        drift < 1e-12,
        "the line through the centre of mass must not turn or sway the body"
    );
}

/// A body hanging on a vertical line, slack-capable, released from the unstretched length: it
/// falls and oscillates about the static stretch m g/k at √(k/m)/2π without the line going slack
/// (amplitude m g/k, so the stretch touches zero only at the top). Tolerance 0.1% on both.
#[test]
fn vertical_line_under_gravity() {
    let (m, k, g0) = (5.0, 2000.0, 9.81);
    let mut b = BodyGraph::builder(GraphConfig::default());
    let body = b.add_body(BodySpec::new("weight", block(m))).unwrap();
    let anchor = DVec3::new(0.0, 0.0, 2.0);
    b.add(
        Mooring::new("line", body, DVec3::ZERO, anchor, k)
            .rest_length(2.0)
            .slack(true),
    )
    .unwrap();
    let mut g = b.build();
    let expected = spring_mass_frequency(k, m);
    let stretch = m * g0 / k;
    let dt = 1.0 / (2000.0 * expected);
    let (mut t, mut z) = (vec![], vec![]);
    for _ in 0..40_000 {
        g.step(dt).unwrap();
        t.push(g.time());
        z.push(g.body_state(body).position.z + stretch);
    }
    let f = zero_crossing_frequency(&t, &z);
    let mean = z.iter().sum::<f64>() / z.len() as f64 - stretch;
    let err = f / expected - 1.0;
    println!("mooring, vertical: f = {f:.6} Hz vs {expected:.6} Hz, error {err:+.2e}; mean z {mean:.6e} vs −m g/k = {:.6e}", -stretch);
    assert!(err.abs() < 1e-3);
    assert!((mean / -stretch - 1.0).abs() < 1e-3);
}
