//! Which particles belong to which body, and where they sit on it.

use mbd::BodyId;

/// A body particle at the reference configuration (where the body frame is the world frame).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyParticle {
    /// The particle's id in the SPH state.
    pub id: u32,
    /// Position at the reference configuration (m).
    pub reference: [f64; 3],
    /// mDBC mirror vector x_ghost − x at the reference configuration; zero for none.
    pub ghost: [f32; 3],
}

/// The particles of one body of the graph.
#[derive(Clone, Debug)]
pub struct Attachment {
    pub body: BodyId,
    pub particles: Vec<BodyParticle>,
    /// Band edges along the body frame's z (strictly increasing; empty for none): the load on
    /// the particles of each band is reported apart, as the load on a part of the body.
    pub bands: Vec<f64>,
}

/// The band of reference height `z` among `edges` (edges[i] ≤ z < edges[i + 1]).
pub(crate) fn band_of(edges: &[f64], z: f64) -> Option<u32> {
    let i = edges.partition_point(|&e| e <= z);
    (i > 0 && i < edges.len()).then(|| (i - 1) as u32)
}

/// Per particle id (offset by the lowest body id): the body index and the reference data.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Slot {
    pub body: u32,
    pub reference: [f64; 3],
    pub ghost: [f64; 3],
    /// The particle's load band, if its body has bands and it lies in one.
    pub band: Option<u32>,
}

/// Dense table from particle id to slot, for ids in [lo, lo + len).
#[derive(Clone, Debug, Default)]
pub(crate) struct Table {
    pub lo: u32,
    pub slots: Vec<Option<Slot>>,
}

impl Table {
    pub fn new(attachments: &[Attachment]) -> Self {
        let ids = attachments
            .iter()
            .flat_map(|a| a.particles.iter().map(|p| p.id));
        let (lo, hi) = ids.fold((u32::MAX, 0u32), |(lo, hi), id| (lo.min(id), hi.max(id)));
        if lo > hi {
            return Table::default();
        }
        let mut slots = vec![None; (hi - lo + 1) as usize];
        for (b, a) in attachments.iter().enumerate() {
            for p in &a.particles {
                let g = p.ghost;
                slots[(p.id - lo) as usize] = Some(Slot {
                    body: b as u32,
                    reference: p.reference,
                    ghost: [g[0] as f64, g[1] as f64, g[2] as f64],
                    band: band_of(&a.bands, p.reference[2]),
                });
            }
        }
        Table { lo, slots }
    }

    #[inline]
    pub fn get(&self, id: u32) -> Option<&Slot> {
        self.slots.get(id.wrapping_sub(self.lo) as usize)?.as_ref()
    }
}

#[cfg(test)]
mod tests {
    use super::band_of;

    /// Bands are half-open, [edge, next edge); outside the edges, and with no edges, no band.
    #[test]
    fn a_height_falls_in_one_half_open_band() {
        let e = [-0.5, 0.0, 0.25];
        assert_eq!(band_of(&e, -0.6), None);
        assert_eq!(band_of(&e, -0.5), Some(0));
        assert_eq!(band_of(&e, -1e-12), Some(0));
        assert_eq!(band_of(&e, 0.0), Some(1));
        assert_eq!(band_of(&e, 0.2499), Some(1));
        assert_eq!(band_of(&e, 0.25), None);
        assert_eq!(band_of(&[], 0.0), None);
    }
}
