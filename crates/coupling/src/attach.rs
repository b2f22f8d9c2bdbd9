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
}

/// Per particle id (offset by the lowest body id): the body index and the reference data.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Slot {
    pub body: u32,
    pub reference: [f64; 3],
    pub ghost: [f64; 3],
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
