//! Typed failures of the coupled tire-film solve (errors are data: each variant carries
//! what a user needs to see where and why it failed).

use thiserror::Error;

#[derive(Debug, Error, Clone, PartialEq)]
pub enum WetError {
    /// The semismooth Newton solve of (P, θ, w, contact, h0) did not converge.
    #[error(
        "wet tire film: Newton did not converge in {stage} (time step {step}, λ = {lambda:e}) after {iterations} iterations, scaled residual {residual:e}"
    )]
    NotConverged {
        /// `steady` (with its λ continuation) or `transient`.
        stage: &'static str,
        /// Time step (0 for the steady solve).
        step: usize,
        /// λ of the failing solve (the continuation may stop short of the target).
        lambda: f64,
        iterations: usize,
        residual: f64,
        /// Scaled residual (max norm) per Newton iteration.
        history: Vec<f64>,
    },

    /// The Jacobian could not be factorised.
    #[error("wet tire film: singular Jacobian ({reason})")]
    Singular { reason: String },

    /// The set-up is not a valid problem (a message names the parameter).
    #[error("wet tire film: {parameter} = {value} is invalid: {allowed}")]
    InvalidInput {
        parameter: &'static str,
        value: f64,
        allowed: String,
    },
}
