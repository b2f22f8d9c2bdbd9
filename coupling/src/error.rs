//! What can go wrong setting a coupled run up.

#[derive(Debug, thiserror::Error)]
pub enum CouplingError {
    #[error("body `{body}`: {what}")]
    Body { body: String, what: String },
    #[error(transparent)]
    Mbd(#[from] mbd::MbdError),
    #[error("saved coupling state does not fit this scene: {0}")]
    State(String),
}
