//! A built-in scene with its fluid stirred (random velocities, densities ±0.5%) and sorted, for
//! the tests that hold two ways of summing the same terms against each other: every term then
//! has something to add.

use sph_core::{Grid, Kind, Model, Particles};

/// A xorshift generator of numbers in [−0.5, 0.5).
pub struct Rng(u64);

impl Rng {
    pub fn next(&mut self) -> f64 {
        let s = &mut self.0;
        *s ^= *s << 13;
        *s ^= *s >> 7;
        *s ^= *s << 17;
        (*s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    }
}

pub struct Stirred {
    pub model: Model,
    pub p: Particles,
    pub grid: Grid,
}

/// Scene `name` at spacing `dp`, its fluid stirred from `seed`, the particles in cell order;
/// the generator, to draw more.
pub fn stirred(name: &str, dp: f64, seed: u64) -> (Stirred, Rng) {
    let s = scenarios::builtin::resolve(name).unwrap();
    let built = scenarios::build::build(&s, Some(dp)).unwrap();
    let mut p = built.state.particles.clone();
    let mut rng = Rng(seed);
    for i in 0..p.len() {
        if p.kind[i] == Kind::Fluid {
            p.vel[i] = [
                rng.next() as f32,
                rng.next() as f32 * 0.5,
                rng.next() as f32,
            ];
            p.rho[i] *= 1.0 + 0.01 * rng.next() as f32;
        }
    }
    let mut grid = Grid::new(&built.model);
    grid.sort(&mut p);
    let s = Stirred {
        model: built.model,
        p,
        grid,
    };
    (s, rng)
}
