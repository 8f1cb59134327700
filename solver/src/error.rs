//! Solver errors are data: each variant carries what a user needs to see why.

use thiserror::Error;

#[derive(Debug, Error, Clone, PartialEq)]
pub enum SolverError {
    /// An input is outside the range where the model is defined.
    #[error("{parameter} = {value} is outside the model's range: {allowed}")]
    OutOfRange {
        parameter: &'static str,
        value: f64,
        allowed: String,
    },

    /// A surface or profile too short or too coarse for the requested statistic.
    #[error("{what}: {message}")]
    InsufficientData { what: &'static str, message: String },

    /// An iterative solve did not converge; `history` holds the residual per iteration.
    #[error("{solver} did not converge after {iterations} iterations (residual {residual:e})")]
    NotConverged {
        solver: &'static str,
        iterations: usize,
        residual: f64,
        history: Vec<f64>,
    },

    /// The finite-element solver failed (see [`crate::fe::FeError`]).
    #[error(transparent)]
    Fe(#[from] crate::fe::FeError),

    /// The coupled wet tire-film solve failed (see [`crate::wet::WetError`]).
    #[error(transparent)]
    Wet(#[from] crate::wet::WetError),
}
