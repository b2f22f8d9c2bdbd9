use super::*;
use crate::eos::Eos;
use crate::kernel::Wendland;
use crate::model::*;
use std::sync::Arc;

struct Uniform {
    u: f64,
    level: f64,
}

impl Inflow for Uniform {
    fn elevation(&self, _t: f64, _x: f64, _y: f64) -> f64 {
        self.level
    }
    fn velocity(&self, _t: f64, _x: f64, _y: f64, _z: f64) -> [f64; 3] {
        [self.u, 0.0, 0.0]
    }
}

pub(crate) fn model() -> Model {
    let (dp, h) = (0.02, 0.03);
    Model {
        dim: Dim::Two,
        dp,
        h,
        kernel: Wendland::new(h, 2),
        eos: Eos::Tait {
            rho0: 1000.0,
            c0: 20.0,
            gamma: 7.0,
        },
        mass: 1000.0 * dp * dp,
        gravity: [0.0, 0.0, -9.81],
        alpha: 0.0,
        nu: 0.0,
        diffusion: Diffusion::None,
        walls: WallTreatment::Dbc,
        cfl: 0.2,
        domain: Aabb {
            min: [-0.5, 0.0, 0.0],
            max: [1.0, 0.0, 0.5],
        },
        periodic: [false, false],
        guard: GuardLimits {
            rho_min: 0.0,
            rho_max: 1e9,
            dt_min: 0.0,
        },
        damping: vec![],
        ghost: vec![],
        wall_law: None,
    }
}

/// Stand-in for a step: the fluid moves with a stream of speed `u`, then the buffers update.
fn advect_and_regenerate(ob: &OpenBoundaries, m: &Model, st: &mut State, u: f64, dt: f64) {
    let p = &mut st.particles;
    for i in 0..p.len() {
        if p.kind[i] == Kind::Fluid {
            p.pos[i][0] += u * dt;
        }
    }
    st.time += dt;
    update::regenerate(ob, m, st, None, dt);
}

fn inlet(u: f64, level: f64) -> Zone {
    let mut z = Zone::x_plane(0.0, 1.0, [0.0, 0.2], Arc::new(Uniform { u, level }));
    z.layers = 4;
    z
}

/// Reference: mass conservation of a uniform stream. With u = 0.1 m/s for 1 s each of the 10
/// rows pushes u t / dp = 5 particles through the plane, on the dp lattice, and the balance
/// closes exactly; the buffer stays 4 layers deep.
#[test]
fn uniform_inflow_creates_one_particle_per_dp_per_row() {
    let m = model();
    let ob = OpenBoundaries::new(&m, vec![inlet(0.1, 1.0)]).unwrap();
    let mut st = State::default();
    ob.init(&m, &mut st);
    assert_eq!(st.particles.count(Kind::Buffer), 40);
    let dt = 1e-3;
    for _ in 0..1000 {
        advect_and_regenerate(&ob, &m, &mut st, 0.1, dt);
    }
    let b = st.open.balance;
    assert!((b.created as i64 - 50).abs() <= 10, "{b:?}");
    assert_eq!(
        b.closure_error(st.particles.count(Kind::Fluid) as u64, 0),
        0.0
    );
    assert_eq!(st.particles.count(Kind::Buffer), 40);
    // Spacing along a row stays dp.
    let mut xs: Vec<f64> = (0..st.particles.len())
        .filter(|&i| {
            st.particles.kind[i] == Kind::Fluid && (st.particles.pos[i][2] - 0.01).abs() < 1e-9
        })
        .map(|i| st.particles.pos[i][0])
        .collect();
    xs.sort_by(f64::total_cmp);
    for w in xs.windows(2) {
        assert!((w[1] - w[0] - 0.02).abs() < 1e-9, "{xs:?}");
    }
}

/// Reference: the definition of the buffer (it exists only under the imposed surface): with
/// the level at z = 0.1 only the 5 rows below it are active.
#[test]
fn buffer_exists_only_under_the_level() {
    let m = model();
    let ob = OpenBoundaries::new(&m, vec![inlet(0.0, 0.1)]).unwrap();
    let mut st = State::default();
    ob.init(&m, &mut st);
    assert_eq!(st.particles.count(Kind::Buffer), 20);
    let p = &st.particles;
    for i in 0..p.len() {
        assert!(p.pos[i][2] < 0.1 && p.pos[i][0] < 0.0);
        // Hydrostatic at the start: ρ(ρ0 g (η − z)).
        let want = m.eos.density(1000.0 * 9.81 * (0.1 - p.pos[i][2]));
        assert!((p.rho[i] as f64 - want).abs() < 1e-3);
    }
}

/// An outflowing stream: fluid that crosses the plane is removed and counted.
#[test]
fn outflow_removes_and_counts() {
    let m = model();
    let ob = OpenBoundaries::new(&m, vec![inlet(-0.1, 1.0)]).unwrap();
    let mut st = State::default();
    for i in 0..10 {
        st.particles.push(
            [0.01 + 0.02 * i as f64, 0.0, 0.01],
            [0.0; 3],
            1000.0,
            Kind::Fluid,
            i,
        );
    }
    ob.init(&m, &mut st);
    assert_eq!(st.open.balance.initial, 10);
    for _ in 0..150 {
        let p = &mut st.particles;
        for i in 0..p.len() {
            if p.kind[i] == Kind::Fluid {
                p.pos[i][0] -= 0.1 * 1e-3;
            }
        }
        st.time += 1e-3;
        update::regenerate(&ob, &m, &mut st, None, 1e-3);
    }
    let left = st.particles.count(Kind::Fluid) as u64;
    assert_eq!(left, 9);
    let b = st.open.balance;
    assert_eq!((b.created, b.removed), (0, 1));
    assert_eq!(b.closure_error(left, 0), 0.0);
}

#[test]
fn zones_outside_the_domain_are_refused() {
    let m = model();
    let mut z = inlet(0.0, 1.0);
    z.layers = 40;
    let e = OpenBoundaries::new(&m, vec![z]).unwrap_err();
    assert!(e.contains("leaves the domain"), "{e}");
    let mut z = inlet(0.0, 1.0);
    z.sign = 0.5;
    assert!(OpenBoundaries::new(&m, vec![z]).is_err());
}

/// Reference: volume conservation of the correction. 30 particles lost elsewhere (counted
/// as out of the domain) are a deficit of 30 dp² of water; a still inlet with a level control
/// returns exactly them, ten rows at a time, and then stops. Its current D dp²/(A τ) moves the
/// rows by dp per ∫D dt = 10 τ (A = 10 dp). The rows start half a dp from the plane, so the
/// batches come at t = 5τ/30, then τ/6 + 10τ/20 and τ/6 + τ/2 + 10τ/10: all 30 by 2τ.
#[test]
fn level_control_returns_what_was_lost_and_stops() {
    let m = model();
    let mut z = inlet(0.0, 1.0);
    let tau = 0.2;
    z.level_control = Some(LevelControl {
        tau,
        filter: 1e-3,
        cross_section: 0.2,
    });
    let ob = OpenBoundaries::new(&m, vec![z]).unwrap();
    let mut st = State::default();
    ob.init(&m, &mut st);
    st.removed_out_of_domain = 30;
    let dt = 1e-4;
    let mut created_at = vec![];
    while st.time < 3.0 * tau {
        st.time += dt;
        let before = st.open.balance.created;
        update::regenerate(&ob, &m, &mut st, None, dt);
        if st.open.balance.created > before {
            created_at.push((st.time, st.open.balance.created - before));
        }
    }
    let b = st.open.balance;
    assert_eq!(b.created, 30, "{created_at:?}");
    assert_eq!(st.open.per_zone, vec![[30, 0]]);
    let want = [tau / 6.0, tau * 2.0 / 3.0, tau * 5.0 / 3.0];
    assert_eq!(created_at.len(), 3, "{created_at:?}");
    for ((t, n), w) in created_at.iter().zip(want) {
        assert_eq!(*n, 10);
        assert!(
            (t - w).abs() < 0.02 * tau,
            "{created_at:?} against {want:?}"
        );
    }
    assert!(st.open.deficit[0].abs() < 1e-6, "{:?}", st.open.deficit);
}

#[test]
fn level_control_needs_an_imposed_velocity_and_positive_times() {
    let m = model();
    let c = LevelControl {
        tau: 1.0,
        filter: 1.0,
        cross_section: 0.2,
    };
    let mut z = inlet(0.0, 1.0);
    z.velocity = VelocityRule::ZeroGradient;
    z.level_control = Some(c);
    let e = OpenBoundaries::new(&m, vec![z]).unwrap_err();
    assert!(e.contains("not imposed"), "{e}");
    let mut z = inlet(0.0, 1.0);
    z.level_control = Some(LevelControl { tau: 0.0, ..c });
    let e = OpenBoundaries::new(&m, vec![z]).unwrap_err();
    assert!(e.contains("tau = 0"), "{e}");
}

/// A sheared, pulsing stream under a moving level, the same at every y, which may or may not
/// say so.
struct Sheared {
    says_uniform: bool,
}

impl Inflow for Sheared {
    fn elevation(&self, t: f64, x: f64, _y: f64) -> f64 {
        0.15 + 0.02 * (3.0 * t - 2.0 * x).sin()
    }
    fn velocity(&self, t: f64, x: f64, _y: f64, z: f64) -> [f64; 3] {
        [0.1 + 0.3 * z + 0.05 * (4.0 * t + x).sin(), 0.0, 0.02 * z]
    }
    fn uniform_along(&self, axis: usize) -> bool {
        self.says_uniform && axis == 1
    }
}

/// Reference: the update itself, with every row evaluated. A 3-D buffer whose inflow says it
/// is uniform across y copies the first lateral position's rows; the particles (positions,
/// velocities, densities, ids, kinds), the phases and the books must come out bit for bit
/// the same as evaluating each row, over a run that creates and moves particles.
#[test]
fn laterally_uniform_inflow_copies_rows_bit_for_bit() {
    let run = |says_uniform: bool| {
        let mut m = model();
        m.dim = Dim::Three;
        m.kernel = Wendland::new(m.h, 3);
        m.mass = 1000.0 * m.dp.powi(3);
        m.domain.max[1] = 0.1;
        m.periodic = [false, true];
        let mut z = Zone::x_plane(0.0, 1.0, [0.0, 0.2], Arc::new(Sheared { says_uniform }));
        z.lateral = [0.0, 0.1];
        z.layers = 4;
        let ob = OpenBoundaries::new(&m, vec![z]).unwrap();
        let mut st = State::default();
        ob.init(&m, &mut st);
        let dt = 2e-3;
        for _ in 0..400 {
            advect_and_regenerate(&ob, &m, &mut st, 0.1, dt);
        }
        let shared = update::laterally_shared(&ob.zones[0], &m, &ob.rows[0], &st.open.phase[0]);
        assert_eq!(shared, says_uniform.then_some(10));
        st
    };
    let (a, b) = (run(false), run(true));
    assert!(a.open.balance.created > 0, "{:?}", a.open.balance);
    assert_eq!(a.particles.pos, b.particles.pos);
    assert_eq!(a.particles.vel, b.particles.vel);
    assert_eq!(a.particles.rho, b.particles.rho);
    assert_eq!(a.particles.id, b.particles.id);
    assert_eq!(a.particles.kind, b.particles.kind);
    assert_eq!(a.open.phase, b.open.phase);
    assert_eq!(a.open.balance, b.open.balance);
}

/// The contract with a backend that evaluates the inflow itself: a deferred zone lays the
/// same points (positions, levels, ids, the rows advanced alike) and each carries only the
/// level control's extra normal velocity, so that adding the inflow's velocity there gives
/// the evaluated point's. Reference: the undeferred update of the same state.
#[test]
fn a_deferred_zone_leaves_only_the_extra_velocity() {
    let m = model();
    let mut z = inlet(0.3, 0.15);
    z.level_control = Some(LevelControl {
        tau: 0.2,
        filter: 1e-3,
        cross_section: 0.2,
    });
    let ob = OpenBoundaries::new(&m, vec![z]).unwrap();
    let mut st = State::default();
    ob.init(&m, &mut st);
    // A deficit, so that the control's extra velocity is not zero.
    st.removed_out_of_domain = 12;
    st.time = 0.05;
    let reads = ob.reads_from(&m, st.time, &[], &[]);
    let mut other = st.clone();
    let full = ob.points(&m, &mut st, &reads, 1e-3, &[false]);
    let deferred = ob.points(&m, &mut other, &reads, 1e-3, &[true]);
    assert_eq!(st.open.phase, other.open.phase);
    assert_eq!(full.len(), deferred.len());
    assert!(!full.is_empty());
    let extra = deferred[0].v[0];
    assert!(extra > 0.0, "the control adds a current ({extra})");
    for (a, b) in full.iter().zip(&deferred) {
        assert_eq!(
            (a.x, a.mirror, a.level, a.id),
            (b.x, b.mirror, b.level, b.id)
        );
        assert_eq!(b.v, [extra, 0.0, 0.0]);
        assert!(
            (a.v[0] - (0.3 + extra)).abs() < 1e-6,
            "{} against {extra}",
            a.v[0]
        );
    }
}
