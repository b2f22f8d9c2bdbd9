//! Errors of graph construction and stepping.

/// What can go wrong building or stepping a [`BodyGraph`](crate::BodyGraph).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MbdError {
    /// A body's data is unusable (mass, inertia, pose).
    #[error("body `{name}`: {what}")]
    InvalidBody { name: String, what: String },
    /// An element's data is unusable or does not fit its body.
    #[error("element `{name}`: {what}")]
    InvalidElement { name: String, what: String },
    /// Two bodies or two elements share a name; names are how results are reported.
    #[error("the name `{0}` is used twice")]
    DuplicateName(String),
    /// A [`BodyId`](crate::BodyId) from another graph.
    #[error("no body with index {0} in this graph")]
    UnknownBody(usize),
    /// Two elements both want to decide how one body is held (fixed, hinged, prescribed, free).
    #[error("body `{body}` is already held by `{held_by}`; `{element}` cannot also hold it")]
    SupportConflict {
        body: String,
        held_by: String,
        element: String,
    },
    /// A time step that is zero, negative or not finite.
    #[error("time step {0} s must be positive and finite")]
    InvalidTimeStep(f64),
    /// A force or torque handed in that is not finite.
    #[error("body `{body}`: non-finite force or torque")]
    NonFiniteLoad { body: String },
    /// The solver produced a non-finite state (rapier quarantined these bodies).
    #[error("non-finite body state at t = {time} s in {bodies:?}: the step diverged")]
    Diverged { time: f64, bodies: Vec<String> },
    /// A snapshot taken from a graph with other bodies or elements.
    #[error("snapshot does not belong to this body graph (different bodies or elements)")]
    SnapshotMismatch,
}
