//! Typed failures of the coupled tire-film solve (errors are data: each variant carries
//! what a user needs to see where and why it failed).

use thiserror::Error;

#[derive(Debug, Error, Clone, PartialEq)]
pub enum WetError {
    /// The semismooth Newton solve of (P, θ, w, contact, h0) did not converge.
    #[error(
        "wet tire film: Newton did not converge in {stage} (time step {step}, λ = {lambda:e}) after {iterations} iterations{}, scaled residual {residual:e}",
        stall_note(.stalled)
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
        /// The solve stopped early because its line search stalled
        /// ([`crate::wet::coupled::STALL_ITERATIONS`] steps in a row at α ≤
        /// [`crate::wet::coupled::STALL_STEP`]), not because its budget ran out.
        stalled: bool,
    },

    /// The pseudo-transient march ([`crate::wet::steady::pseudo_transient`]) did not reach
    /// the steady film: its step budget ran out, or ΔT fell to 1e-6 of its start after
    /// repeated failures.
    #[error(
        "wet tire film: the pseudo-transient march stopped after {steps} steps (ΔT = {dt:e}) at a steady residual of {steady_residual:e}; its last failing solve: {last}"
    )]
    MarchFailed {
        /// Pseudo-time steps tried, failed ones included.
        steps: usize,
        /// The last ΔT tried (dimensionless).
        dt: f64,
        /// Scaled steady residual (max norm) of the last accepted state.
        steady_residual: f64,
        /// Scaled steady residual after the start and after each accepted step.
        history: Vec<f64>,
        /// Newton iterations spent by the march in total.
        iterations: usize,
        /// The last solve of the march that failed (a pseudo-time step or the steady
        /// solve tried from the state reached).
        last: Box<WetError>,
    },

    /// A continuation of the steady start stalled and the pseudo-transient march tried as
    /// its fallback failed too: both failures, the continuation's first.
    #[error("{continuation}; the pseudo-transient fallback failed too: {march}")]
    FallbackFailed {
        continuation: Box<WetError>,
        march: Box<WetError>,
    },

    /// The Jacobian could not be factorised.
    #[error("wet tire film: singular Jacobian ({reason})")]
    Singular { reason: String },

    /// The probe film of [`crate::wet::inlet_zone::inlet_zone`] has no pressure rise along its
    /// centre row (no film to refine the grid for).
    #[error("wet tire film: the probe film has no pressure rise to place the inlet zone at (largest ∂p/∂x = {largest_rise:e} Pa/m)")]
    NoInletZone { largest_rise: f64 },

    /// The set-up is not a valid problem (a message names the parameter).
    #[error("wet tire film: {parameter} = {value} is invalid: {allowed}")]
    InvalidInput {
        parameter: &'static str,
        value: f64,
        allowed: String,
    },
}

/// The clause of [`WetError::NotConverged`]'s message that says why it stopped early.
fn stall_note(stalled: &bool) -> &'static str {
    if *stalled {
        " (stopped early: its line search stalled)"
    } else {
        ""
    }
}

impl WetError {
    /// Newton iterations the failed solve spent, over every stage the error covers (0 where
    /// the failure was not a Newton solve's).
    pub fn iterations(&self) -> usize {
        match self {
            WetError::NotConverged { iterations, .. } => *iterations,
            WetError::MarchFailed { iterations, .. } => *iterations,
            WetError::FallbackFailed {
                continuation,
                march,
            } => continuation.iterations() + march.iterations(),
            WetError::Singular { .. }
            | WetError::InvalidInput { .. }
            | WetError::NoInletZone { .. } => 0,
        }
    }
}
