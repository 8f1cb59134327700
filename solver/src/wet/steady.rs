//! Steady tire film (dissertation §3.4.1.1): the dry contact of the spring bed first, then
//! the film switched on and λ continued from a small value (low speed: the film barely
//! lifts the tire) up to its target, each Newton solve warm-started from the last. On a
//! failed solve the λ factor is reduced (√ of itself) and the solve retried from the last
//! converged state.

use super::coupled::{solve, FilmState, NewtonSettings, Pattern, SolveReport, System};
use super::error::WetError;
use super::tire::TireFilm;

/// Settings of the steady solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteadySettings {
    pub newton: NewtonSettings,
    /// First λ of the continuation as a fraction of the target (default 1e-4).
    pub continuation_start: f64,
    /// λ factor per continuation stage (default 10).
    pub continuation_factor: f64,
}

impl Default for SteadySettings {
    fn default() -> Self {
        SteadySettings {
            newton: NewtonSettings {
                tolerance: 1e-9,
                max_iterations: 30,
            },
            continuation_start: 1e-4,
            continuation_factor: 10.0,
        }
    }
}

/// How the steady solve went.
#[derive(Debug, Clone, PartialEq)]
pub struct SteadyReport {
    /// λ of each converged continuation stage and its Newton iterations.
    pub stages: Vec<(f64, usize)>,
    /// Newton iterations in total (dry contact included).
    pub iterations: usize,
    /// The last solve's report.
    pub last: SolveReport,
}

/// Patterns reused across solves on one grid: dry (film off) and wet.
#[derive(Debug, Default)]
pub struct Patterns {
    pub dry: Option<Pattern>,
    pub wet: Option<Pattern>,
}

/// Solve the steady film over a pavement frozen at `roughness` (dimensionless heights).
pub fn steady(
    t: &TireFilm,
    roughness: &[f64],
    settings: &SteadySettings,
    patterns: &mut Patterns,
) -> Result<(FilmState, SteadyReport), WetError> {
    let dry = System {
        film: t,
        roughness,
        lambda: t.lambda,
        transient: None,
        film_on: false,
    };
    let (state, rep) = solve(
        &dry,
        &FilmState::winkler_contact(t, roughness),
        &settings.newton,
        &mut patterns.dry,
        "dry contact",
        0,
    )?;
    let mut iterations = rep.iterations;
    let mut state = state.transported(t, roughness);
    let mut stages = Vec::new();
    let mut lambda = t.lambda * settings.continuation_start;
    let mut factor = settings.continuation_factor;
    let last = loop {
        let sys = System {
            film_on: true,
            lambda,
            ..dry
        };
        match solve(
            &sys,
            &state,
            &settings.newton,
            &mut patterns.wet,
            "steady",
            0,
        ) {
            Ok((s, r)) => {
                iterations += r.iterations;
                stages.push((lambda, r.iterations));
                state = s;
                if lambda >= t.lambda {
                    break r;
                }
                lambda = (lambda * factor).min(t.lambda);
            }
            Err(e) => {
                let previous = stages.last().map_or(lambda / factor, |s| s.0);
                factor = factor.sqrt();
                if factor < 1.05 || stages.is_empty() {
                    return Err(e);
                }
                lambda = (previous * factor).min(t.lambda);
            }
        }
    };
    Ok((
        state,
        SteadyReport {
            stages,
            iterations,
            last,
        },
    ))
}
