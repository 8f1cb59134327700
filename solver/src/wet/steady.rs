//! Steady tire film (dissertation §3.4.1.1): the dry contact of the spring bed first, then
//! the film switched on and λ continued from a small value (low speed: the film barely
//! lifts the tire) up to its target, each Newton solve warm-started from the last. On a
//! failed solve the λ factor is reduced (√ of itself) and the solve retried from the last
//! converged state; where that stalls, and where the continuation of a rough pavement's
//! heights does, the film's own transient is marched to its steady limit instead
//! ([`pseudo_transient`]).

use super::coupled::{
    pavement_between, residual_norm, solve, solve_unless_stalled, FilmState, NewtonSettings,
    Pattern, SolveReport, System, FB_SMOOTHING,
};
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
    /// Where the λ continuation stalls (its factor reduced below 1.05), march to the target
    /// λ by [`pseudo_transient`] from the last converged stage, and where the pavement
    /// continuation of a rough start stalls (its increment below 1/256), march onto the
    /// rough pavement from the last converged one (default true; session 10).
    pub pseudo_transient: bool,
    /// Steps the pseudo-transient march may take, failed ones included (default
    /// [`PSEUDO_TRANSIENT_STEPS`]).
    pub pseudo_transient_steps: usize,
    /// Restarts of the λ continuation one rung higher when its first stage fails (default
    /// [`FIRST_STAGE_RETRIES`]; 0 = fail with the first stage).
    pub first_stage_retries: usize,
}

impl Default for SteadySettings {
    fn default() -> Self {
        SteadySettings {
            newton: NewtonSettings {
                tolerance: 1e-9,
                max_iterations: 60,
            },
            continuation_start: 1e-4,
            continuation_factor: 10.0,
            pseudo_transient: true,
            pseudo_transient_steps: PSEUDO_TRANSIENT_STEPS,
            first_stage_retries: FIRST_STAGE_RETRIES,
        }
    }
}

/// How the steady solve went.
#[derive(Debug, Clone, PartialEq)]
pub struct SteadyReport {
    /// λ of each converged continuation stage and its Newton iterations.
    pub stages: Vec<(f64, usize)>,
    /// Newton iterations in total (dry contact and the grid sequencing's coarser grids
    /// included).
    pub iterations: usize,
    /// Of which on the coarser grids of the grid sequencing (0 without it).
    pub coarse_iterations: usize,
    /// Time steps of the pseudo-transient fallback ([`pseudo_transient`]; 0 when the λ
    /// continuation reached the target).
    pub pseudo_transient_steps: usize,
    /// The last solve's report.
    pub last: SolveReport,
}

/// Patterns reused across solves on one grid: dry (film off) and wet.
#[derive(Debug, Default)]
pub struct Patterns {
    pub dry: Option<Pattern>,
    pub wet: Option<Pattern>,
}

/// Solve the steady film over a pavement frozen at `roughness` (dimensionless heights):
/// over a smooth pavement first, then continued to the rough one
/// (`continue_pavement`), a geometry homotopy along which the contact set changes
/// gradually.
pub fn steady(
    t: &TireFilm,
    roughness: &[f64],
    settings: &SteadySettings,
    patterns: &mut Patterns,
) -> Result<(FilmState, SteadyReport), WetError> {
    let smooth = vec![0.0; t.len()];
    if roughness.iter().all(|r| *r == 0.0) {
        return steady_smooth(t, &smooth, settings, patterns);
    }
    let (state, mut rep) = steady_smooth(t, &smooth, settings, patterns)?;
    let template = System::steady(t, roughness);
    let (state, its, marched) = continue_pavement(
        &smooth,
        roughness,
        &state,
        &template,
        settings,
        &mut patterns.wet,
    )?;
    rep.iterations += its;
    rep.pseudo_transient_steps += marched;
    Ok((state, rep))
}

/// Grid sequencing of the smooth steady solve (skid's choice, session 9): a film of at least
/// this many cells along x or across is solved first on the grid with half the cells in
/// each such direction (recursively; a direction with fewer keeps its cells — semi-coarsening
/// since session 18, when `numerics.wet.grid_across` made one-direction refinements
/// possible: 800 × 24 and 800 × 8 failed the λ continuation's first stage unsequenced and
/// converge so), and that solution, interpolated, starts one Newton solve at the target λ
/// on the fine grid. The λ continuation then runs only on the coarsest grid, whose
/// factorisations are 4–16× cheaper. Grids below it (the canonical scenes' 16 and 40 cells)
/// keep the plain continuation.
pub const SEQUENCING_CELLS: usize = 48;

/// Newton budget of the direct solve from the interpolated coarse film (skid's choice,
/// session 14): where it converges it does so in 16–44 iterations; where it does not, the
/// march takes over, and every iteration spent first is lost. Measured (smooth, 1 mm,
/// budget 15 / 25 / 60): 48² at 30 mph 0.79 / 0.93 / 1.77 s, at 65 mph 1.03 / 1.11 / 2.07 s;
/// 100² at 30 mph 6.9 / 1.9 / 3.3 s (15 is too few for the direct solve that converges),
/// at 65 mph 6.8 / 7.3 / 13.5 s. Session 25 (the checked multifrontal LU, iterations ≈ 2.3×
/// cheaper; its round-off takes the 101² direct solve at 30 mph 27 iterations instead of 16):
/// budget 25 / 30 / 40 / 60 — 48² at 30 mph 0.41 / 0.42 / 0.45 / 0.57 s, at 65 mph 0.42 /
/// 0.42 / 0.47 / 0.58 s; 100² at 30 mph 2.56 / 0.99 / 1.06 / 1.21 s, at 65 mph 2.33 / 2.44 /
/// 2.83 / 3.28 s. Hence 30 (default: 30 iterations).
pub const SEQUENCED_ITERATIONS: usize = 30;

/// The steady smooth film: by grid sequencing on fine grids ([`SEQUENCING_CELLS`]). If the
/// Newton solve from the interpolated coarse film does not converge within
/// [`SEQUENCED_ITERATIONS`], the pseudo-transient
/// march ([`pseudo_transient`]) continues from that same start (session 14: with the
/// linear-gap face the direct solve from the interpolated film fails on most fine grids —
/// 48² at 30 and 65 mph, 101² at 65 mph — and the fallback was the whole λ continuation on the
/// fine grid; the march reaches the film in 6 pseudo-time steps, 46–75 Newton iterations,
/// and 101² at 65 mph takes 7.3 s instead of 43.5 s, the same film, docs/models/wet.md
/// "Grid sequencing"). Only if the march fails too does the λ continuation run on the grid
/// itself.
fn steady_smooth(
    t: &TireFilm,
    roughness: &[f64],
    settings: &SteadySettings,
    patterns: &mut Patterns,
) -> Result<(FilmState, SteadyReport), WetError> {
    let p = &t.params;
    if p.cells_x >= SEQUENCING_CELLS || p.cells_y >= SEQUENCING_CELLS {
        // each direction with at least SEQUENCING_CELLS cells is halved (semi-coarsening on
        // a grid refined in one direction, `numerics.wet.grid_across`)
        let halved = |n: usize| if n >= SEQUENCING_CELLS { n / 2 } else { n };
        let coarse = TireFilm::new(&super::TireFilmParams {
            cells_x: halved(p.cells_x),
            cells_y: halved(p.cells_y),
            ..p.clone()
        })?;
        let flat = vec![0.0; coarse.len()];
        if let Ok((cs, crep)) = steady_smooth(&coarse, &flat, settings, &mut Patterns::default()) {
            // (Setting the bed to touch wherever the interpolated contact presses was tried:
            // the fine solve then failed and fell back to the continuation.)
            let start = interpolated(&coarse, &cs, t).lifted_over(t, roughness);
            let sys = System::steady(t, roughness);
            // (fine-grid iterations, march steps, state, last report) of the direct solve or,
            // failing it, of the march from the same start (the failed solve's iterations
            // counted)
            let direct = NewtonSettings {
                max_iterations: settings.newton.max_iterations.min(SEQUENCED_ITERATIONS),
                ..settings.newton
            };
            let fine = match solve(&sys, &start, &direct, &mut patterns.wet, "steady", 0) {
                Ok((state, rep)) => Some((rep.iterations, 0, state, rep)),
                Err(e) if settings.pseudo_transient => {
                    pseudo_transient(t, roughness, &start, settings, &mut patterns.wet)
                        .ok()
                        .map(|m| (e.iterations() + m.iterations, m.steps, m.state, m.last))
                }
                Err(_) => None,
            };
            if let Some((fine_iterations, steps, state, last)) = fine {
                let mut stages = crep.stages;
                stages.push((t.lambda, fine_iterations));
                return Ok((
                    state,
                    SteadyReport {
                        stages,
                        iterations: fine_iterations + crep.iterations,
                        coarse_iterations: crep.iterations,
                        pseudo_transient_steps: crep.pseudo_transient_steps + steps,
                        last,
                    },
                ));
            }
        }
    }
    continuation(t, roughness, settings, patterns)
}

/// The film state of `coarse` interpolated onto the grid of `fine` (the same domain):
/// bilinear in the node coordinates (graded or not along x) for P, ϑ, W and C, the rigid approach H0 as it is (the
/// variables are dimensionless and grid-independent); P = 0 and ϑ = 0 on the fine boundary.
pub fn interpolated(coarse: &TireFilm, state: &FilmState, fine: &TireFilm) -> FilmState {
    let (cx, cy) = coarse.grid.shape();
    let (fx, fy) = fine.grid.shape();
    let (g, f) = (&coarse.grid, &fine.grid);
    let locate = |v: f64, v0: f64, d: f64, n: usize| -> (usize, f64) {
        let u = ((v - v0) / d).clamp(0.0, (n - 1) as f64);
        let i = (u.floor() as usize).min(n.saturating_sub(2));
        (i, u - i as f64)
    };
    let at = |field: &[f64], x: f64, y: f64| -> f64 {
        let (i, a) = g.locate_x(x);
        let (j, b) = locate(y, g.y0, g.dy(), cy);
        let v = |i: usize, j: usize| field[j * cx + i];
        let j1 = (j + 1).min(cy - 1);
        (1.0 - b) * ((1.0 - a) * v(i, j) + a * v(i + 1, j))
            + b * ((1.0 - a) * v(i, j1) + a * v(i + 1, j1))
    };
    let n = fine.len();
    let mut out = FilmState {
        pressure: vec![0.0; n],
        cavity: vec![0.0; n],
        deflection: vec![0.0; n],
        contact: vec![0.0; n],
        approach: state.approach,
    };
    for j in 0..fy {
        for i in 0..fx {
            let (x, y) = (f.x(i), f.y(j));
            let k = j * fx + i;
            out.deflection[k] = at(&state.deflection, x, y);
            out.contact[k] = at(&state.contact, x, y).max(0.0);
            if fine.interior(i, j) {
                out.pressure[k] = at(&state.pressure, x, y).max(0.0);
                out.cavity[k] = at(&state.cavity, x, y).clamp(0.0, 1.0);
            }
        }
    }
    out
}

/// Fischer–Burmeister smoothing of the λ continuation's intermediate stages (skid's choice,
/// session 10): they are only a path to the target, so they keep the smoothing μ = 1e-6
/// that every solve used until session 10, whose smooth kinks the line search passes more
/// easily; the stage at the target λ is exact ([`FB_SMOOTHING`] = 0). Measured (30 mph,
/// 1 mm): 48² 502 → 331 ms, 100² 1.04 → 0.83 s, the final film the same to 1e-13.
pub const STAGE_SMOOTHING: f64 = 1e-6;

/// The smooth steady film on the grid itself: the dry contact, then λ continued from
/// `continuation_start` of its target.
fn continuation(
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
        smoothing: FB_SMOOTHING,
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
    let mut pseudo_steps = 0;
    let mut first_retries = 0;
    let last = loop {
        let sys = System {
            film_on: true,
            lambda,
            smoothing: if lambda < t.lambda {
                STAGE_SMOOTHING
            } else {
                FB_SMOOTHING
            },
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
            Err(e) if stages.is_empty() => {
                // the first stage from the dry contact failed: start one rung higher (at
                // most `first_stage_retries` times, never beyond the target)
                if first_retries == settings.first_stage_retries || lambda >= t.lambda {
                    return Err(e);
                }
                first_retries += 1;
                iterations += e.iterations();
                lambda = (lambda * settings.continuation_factor).min(t.lambda);
            }
            Err(e) => {
                let previous = stages.last().map_or(lambda / factor, |s| s.0);
                factor = factor.sqrt();
                if factor < 1.05 && !settings.pseudo_transient {
                    return Err(e);
                }
                if factor < 1.05 {
                    // the continuation cannot pass this λ: march to the target instead
                    // (if that fails too, both failures are reported)
                    let marched =
                        pseudo_transient(t, roughness, &state, settings, &mut patterns.wet)
                            .map_err(|m| fallback_failed(e, m))?;
                    iterations += marched.iterations;
                    pseudo_steps = marched.steps;
                    stages.push((t.lambda, marched.iterations));
                    state = marched.state;
                    break marched.last;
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
            coarse_iterations: 0,
            pseudo_transient_steps: pseudo_steps,
            last,
        },
    ))
}

/// Default of [`SteadySettings::first_stage_retries`]: how many times the λ continuation may restart one rung (× `continuation_factor`) higher
/// when its first stage, the film switched on over the dry contact at
/// `continuation_start` × λ, does not converge (skid's choice, session 14: the smooth 65 mph
/// film at 25 cells failed at 1e-4 λ and converges from 1e-3 λ — and from 1e-5 and 1e-2 λ; 12,
/// 24, 48 and 100 cells converge at 1e-4 λ).
pub const FIRST_STAGE_RETRIES: usize = 2;

/// Steps of the pseudo-transient fallback, failed ones included (skid's choice: the one
/// smooth steady film that needed it, wet-width's 85 mm point at 40², took 36 steps).
pub const PSEUDO_TRANSIENT_STEPS: usize = 200;

/// The steady residual below which [`pseudo_transient`] tries the steady solve from the
/// state it has reached (skid's choice: on wet-width's 85 mm point the steady solve
/// converged from there in 2–3 Newton iterations, docs/models/wet.md).
pub const PSEUDO_TRANSIENT_SWITCH: f64 = 1e-3;

/// Both failures of a continuation whose pseudo-transient fallback failed too.
fn fallback_failed(continuation: WetError, march: WetError) -> WetError {
    WetError::FallbackFailed {
        continuation: Box::new(continuation),
        march: Box::new(march),
    }
}

/// What the pseudo-transient fallback reached.
#[derive(Debug, Clone)]
pub struct Marched {
    pub state: FilmState,
    /// Time steps taken (failed ones included).
    pub steps: usize,
    /// Newton iterations in total, the final steady solve included.
    pub iterations: usize,
    /// The final steady solve's report.
    pub last: SolveReport,
}

/// Pseudo-transient continuation (Ψtc; Kelley & Keyes 1998, "Convergence analysis of
/// pseudo-transient continuation", SIAM J. Numer. Anal. 35(2), 508–523): the steady film at
/// the target λ reached by following the film's own transient from `start` (a converged
/// state at a lower λ) instead of continuing in λ. Each step is the transient system of
/// §3.4.1.2 over the frozen pavement — backward Euler of the squeeze term
/// $\partial(\theta H)/\partial T$, solved to the Newton tolerance, the load balanced at every
/// step (a DAE: Coffey, Kelley & Keyes 2003, SIAM J. Sci. Comput. 25, 553–569) — so every
/// state on the way is a physical one: the tire's film evolving at the new speed. ΔT starts
/// at the transient's own step ΔX/2 and grows by switched evolution relaxation
/// (Mulder & Van Leer 1985, J. Comput. Phys. 59, 232–246): ΔT ← ΔT·‖F(u_{n−1})‖/‖F(u_n)‖
/// with F the *steady* residual, the factor clamped to [1, 10] and at least 2 after a step
/// that took at most a third of the Newton budget; a step that fails is retried at ΔT/4.
/// Once ‖F‖ < [`PSEUDO_TRANSIENT_SWITCH`] the steady system is solved from the state
/// reached (again after each tenfold fall of ‖F‖ if that fails). Where the natural
/// continuation in λ stalls — near a turning point of the solution curve, or where the film
/// changes regime — the transient passes, because its steps are small perturbations of a
/// well-conditioned system (the squeeze term adds ΔX ΔY/ΔT to the mass rows' diagonal).
pub fn pseudo_transient(
    t: &TireFilm,
    roughness: &[f64],
    start: &FilmState,
    settings: &SteadySettings,
    pattern: &mut Option<Pattern>,
) -> Result<Marched, WetError> {
    let steady_sys = System::steady(t, roughness);
    let dt_start = 0.5 * t.grid.dx();
    let mut dt = dt_start;
    let mut state = start.clone();
    let mut r_prev = residual_norm(&steady_sys, &state);
    let mut history = vec![r_prev];
    let mut next_attempt = PSEUDO_TRANSIENT_SWITCH;
    let mut iterations = 0;
    let mut last_error = None;
    let mut steps = 0;
    for n in 1..=settings.pseudo_transient_steps {
        steps = n;
        if r_prev < next_attempt {
            match solve(&steady_sys, &state, &settings.newton, pattern, "steady", 0) {
                Ok((s, rep)) => {
                    return Ok(Marched {
                        state: s,
                        steps: n - 1,
                        iterations: iterations + rep.iterations,
                        last: rep,
                    })
                }
                Err(e) => {
                    iterations += e.iterations();
                    last_error = Some(e);
                    next_attempt = r_prev / 10.0;
                }
            }
        }
        let old_flux = state.flux(t, roughness);
        let sys = System::time_step(t, roughness, &old_flux, dt);
        match solve(
            &sys,
            &state,
            &settings.newton,
            pattern,
            "pseudo-transient",
            n,
        ) {
            Ok((s, rep)) => {
                iterations += rep.iterations;
                let r = residual_norm(&steady_sys, &s);
                let mut grow = (r_prev / r).clamp(1.0, 10.0);
                if rep.iterations <= settings.newton.max_iterations / 3 {
                    grow = grow.max(2.0);
                }
                dt *= grow;
                state = s;
                r_prev = r;
                history.push(r);
            }
            Err(e) => {
                iterations += e.iterations();
                last_error = Some(e);
                dt *= 0.25;
                if dt < 1e-6 * dt_start {
                    break;
                }
            }
        }
    }
    let last = last_error.unwrap_or(WetError::NotConverged {
        stage: "pseudo-transient",
        step: steps,
        lambda: t.lambda,
        iterations: 0,
        residual: r_prev,
        history: vec![],
        stalled: false,
    });
    Err(WetError::MarchFailed {
        steps,
        dt,
        steady_residual: r_prev,
        history,
        iterations,
        last: Box::new(last),
    })
}

/// Continue a converged state from the pavement `from` to `to` (dimensionless heights) by
/// solving along $r_s = r_{from} + s\,(r_{to} - r_{from})$, s: 0 → 1, with an adaptive
/// increment (halved on failure down to 1/256, doubled after an easy solve). `template` is
/// the steady system whose pavement is replaced along the path. Returns the state at s = 1
/// and the Newton iterations spent.
fn continue_pavement(
    from: &[f64],
    to: &[f64],
    start: &FilmState,
    template: &System,
    settings: &SteadySettings,
    pattern: &mut Option<Pattern>,
) -> Result<(FilmState, usize, usize), WetError> {
    let newton = &settings.newton;
    let (mut s, mut ds) = (0.0f64, 1.0f64);
    let mut state = start.clone();
    let mut iterations = 0;
    loop {
        let s_try = (s + ds).min(1.0);
        let r = pavement_between(from, to, s_try);
        let sys = System {
            roughness: &r,
            ..*template
        };
        // the solve from a lifted start, then from the last state itself
        let res = solve_unless_stalled(
            &sys,
            &state.lifted_over(template.film, &r),
            newton,
            pattern,
            "steady",
            0,
        )
        .or_else(|_| solve_unless_stalled(&sys, &state, newton, pattern, "steady", 0));
        match res {
            Ok((next, rep)) => {
                iterations += rep.iterations;
                state = next;
                s = s_try;
                if s >= 1.0 {
                    return Ok((state, iterations, 0));
                }
                if rep.iterations <= newton.max_iterations / 4 {
                    ds *= 2.0;
                }
            }
            Err(e) => {
                ds *= 0.5;
                if ds < 1.0 / 256.0 {
                    if !settings.pseudo_transient {
                        return Err(e);
                    }
                    let start = state.lifted_over(template.film, to);
                    let marched = pseudo_transient(template.film, to, &start, settings, pattern)
                        .map_err(|m| fallback_failed(e, m))?;
                    return Ok((
                        marched.state,
                        iterations + marched.iterations,
                        marched.steps,
                    ));
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wet::forces::tire_forces;

    /// The smooth 65 mph film of `test_problems::tire_film` (1 mm of water) on `cells` cells.
    fn smooth_film_65mph(cells: usize) -> TireFilm {
        TireFilm::new(&crate::test_problems::tire_film(
            cells,
            65.0 * crate::units::MPH,
            1e-3,
        ))
        .unwrap()
    }

    /// Where the smooth film's remaining solid contact sits: the spring bed is the continuum
    /// $k_a w - t_s\nabla^2 w = p + c$ with spreading length $\ell = \sqrt{t_s/k_a}$
    /// (= √(LB)/100 for the dissertation's bed, `spring_bed.rs`: 1.68 mm for this patch,
    /// L = W/(p_i B) = 352 mm, B = 80 mm), and at the lateral
    /// edges y = ±B/2 the film pressure falls to 0 (the boundary condition), so within a few
    /// ℓ of them the bed is no longer held off and returns to the pavement. Asserted on the
    /// smooth 65 mph film at 50 cells (Δy = 1.6 mm ≈ ℓ, the strip resolved): the contact
    /// carries 2–5 % of the load, all of it within 2 ℓ of the lateral edges (measured: 162 N
    /// of 4850 N; 164 and 174 N at 100 and 200 cells, all within 3.6 mm), and the edge rows alone
    /// carry part of it, not all (96 N at 50 cells, halving with Δy: their share of the strip is
    /// their half cell).
    #[test]
    fn smooth_film_contact_is_the_lateral_edge_strip() {
        let t = smooth_film_65mph(50);
        let r = vec![0.0; t.len()];
        let (s, _) = steady(&t, &r, &SteadySettings::default(), &mut Patterns::default()).unwrap();
        let bed = t.params.bed;
        let ell = (bed.tension / bed.foundation).sqrt();
        let patch = (t.params.patch_length * t.params.width).sqrt() / 100.0;
        assert!(
            (ell / patch - 1.0).abs() < 1e-12,
            "spreading length {ell} m"
        );
        let (nx, ny) = t.grid.shape();
        let newtons = t.scales.p_h * t.scales.a * t.scales.a;
        let (mut total, mut strip, mut edge_rows) = (0.0, 0.0, 0.0);
        for j in 0..ny {
            let from_edge = 0.5 * t.params.width - (t.grid.y(j) * t.scales.a).abs();
            for i in 0..nx {
                let k = j * nx + i;
                let load = t.area[k] * s.contact[k] * newtons;
                total += load;
                if from_edge <= 2.0 * ell {
                    strip += load;
                }
                if j == 0 || j == ny - 1 {
                    edge_rows += load;
                }
            }
        }
        let share = total / t.params.load;
        assert!((0.02..0.05).contains(&share), "contact share {share}");
        assert!(
            (strip / total - 1.0).abs() < 1e-9,
            "{strip} N of {total} N within 2 ℓ of the edges"
        );
        assert!(
            edge_rows < 0.8 * total,
            "edge rows {edge_rows} N of {total} N"
        );
    }

    /// The stall exit of a time step's solves ([`crate::wet::coupled::solve_unless_stalled`],
    /// [`STALL_ITERATIONS`]): the smooth 65 mph film's first continuation stage (1e-4 λ from
    /// the transported dry contact, the system `continuation_restarts_a_failed_first_stage`
    /// sees fail) creeps at line-search steps α ≤ `coupled::STALL_STEP`. `solve` spends its whole
    /// budget on it and says it was not stalled; `solve_unless_stalled` stops after exactly
    /// [`STALL_ITERATIONS`] iterations, says so, and carries their finite residual history.
    #[test]
    fn a_time_step_solve_stops_when_its_line_search_stalls() {
        use crate::wet::coupled::STALL_ITERATIONS;
        let t = smooth_film_65mph(25);
        let r = vec![0.0; t.len()];
        let settings = SteadySettings::default();
        let dry = System {
            film: &t,
            roughness: &r,
            lambda: t.lambda,
            transient: None,
            film_on: false,
            smoothing: FB_SMOOTHING,
        };
        let (dry_state, _) = solve(
            &dry,
            &FilmState::winkler_contact(&t, &r),
            &settings.newton,
            &mut None,
            "dry contact",
            0,
        )
        .unwrap();
        let start = dry_state.transported(&t, &r);
        let sys = System {
            film_on: true,
            lambda: t.lambda * settings.continuation_start,
            smoothing: STAGE_SMOOTHING,
            ..dry
        };
        let budget = settings.newton.max_iterations;
        match solve(&sys, &start, &settings.newton, &mut None, "steady", 0) {
            Err(WetError::NotConverged {
                iterations,
                stalled,
                ..
            }) => assert!(
                iterations == budget && !stalled,
                "{iterations} its, stalled {stalled}"
            ),
            other => panic!("the stage did not fail: {:?}", other.map(|_| "converged")),
        }
        match solve_unless_stalled(&sys, &start, &settings.newton, &mut None, "steady", 0) {
            Err(WetError::NotConverged {
                iterations,
                stalled,
                history,
                ..
            }) => {
                assert!(
                    stalled && iterations == STALL_ITERATIONS,
                    "{iterations} its, stalled {stalled}"
                );
                assert_eq!(history.len(), STALL_ITERATIONS + 1);
                assert!(history.iter().all(|r| r.is_finite()), "{history:?}");
            }
            other => panic!("no stall exit: {:?}", other.map(|_| "converged")),
        }
    }

    /// The λ continuation restarts one rung higher when its first stage fails
    /// ([`FIRST_STAGE_RETRIES`]): the smooth 65 mph film on 25 cells (1 mm of water) fails
    /// its first stage at 1e-4 λ (asserted: without restarts the continuation fails there) and converges
    /// with it, its first converged stage at 1e-3 λ; the film it reaches carries the load
    /// (the converged load balance, to the 1e-9 tolerance).
    #[test]
    fn continuation_restarts_a_failed_first_stage() {
        let t = smooth_film_65mph(25);
        let r = vec![0.0; t.len()];
        let settings = SteadySettings::default();
        let without = SteadySettings {
            first_stage_retries: 0,
            ..settings
        };
        match continuation(&t, &r, &without, &mut Patterns::default()) {
            Err(WetError::NotConverged { lambda, .. }) => assert!(
                (lambda / (t.lambda * settings.continuation_start) - 1.0).abs() < 1e-12,
                "failed at {lambda:e}, not at the first stage"
            ),
            other => {
                panic!(
                    "the first stage did not fail: the restart is not exercised ({:?})",
                    other.map(|_| "converged")
                )
            }
        }
        let (s, rep) = continuation(&t, &r, &settings, &mut Patterns::default()).unwrap();
        let first_lambda = rep.stages[0].0 / t.lambda;
        assert!(
            (first_lambda / (settings.continuation_start * settings.continuation_factor) - 1.0)
                .abs()
                < 1e-12,
            "first converged stage at {first_lambda:e} λ"
        );
        let load: f64 = (0..t.len())
            .map(|k| t.area[k] * (s.pressure[k] + s.contact[k]))
            .sum();
        assert!(
            (load / t.load - 1.0).abs() < 1e-9,
            "load {load} of {}",
            t.load
        );
    }

    /// Grid sequencing reaches the same film as the λ continuation on the fine grid itself:
    /// 48 cells (sequenced through 24), 30 mph, 1 mm of water, with both face conductances.
    /// With the arithmetic face (the film resting on the h_min floor) the direct solve from
    /// the interpolated coarse film converges; with the linear-gap default (the film lifted)
    /// it does not within [`SEQUENCED_ITERATIONS`] and the pseudo-transient march from the
    /// same start takes over (asserted: the test covers both paths). Both solves stop at a
    /// scaled residual of 1e-9, so their films differ by about that: drag and lift within
    /// 1e-7 relative, every pressure within 1e-6 p_h. The sequenced fine solve needs fewer
    /// fine-grid iterations than the continuation (the failed direct attempt counted).
    #[test]
    fn grid_sequencing_reaches_the_continuation_film() {
        use crate::wet::FaceConductance;
        for (face, marched) in [
            (FaceConductance::Arithmetic, false),
            (FaceConductance::LinearGap, true),
        ] {
            grid_sequencing_case(face, marched);
        }
    }

    fn grid_sequencing_case(face: crate::wet::FaceConductance, marched: bool) {
        let t = TireFilm::new(&crate::wet::TireFilmParams {
            face_conductance: face,
            grading: None,
            ..crate::test_problems::tire_film(SEQUENCING_CELLS, 30.0 * crate::units::MPH, 1e-3)
        })
        .unwrap();
        let r = vec![0.0; t.len()];
        let settings = SteadySettings::default();
        let (seq, seq_rep) = steady(&t, &r, &settings, &mut Patterns::default()).unwrap();
        let (cont, cont_rep) = continuation(&t, &r, &settings, &mut Patterns::default()).unwrap();
        assert!(
            seq_rep.coarse_iterations > 0,
            "{face:?}: sequencing was not used"
        );
        assert_eq!(
            seq_rep.pseudo_transient_steps > 0,
            marched,
            "{face:?}: {} march steps",
            seq_rep.pseudo_transient_steps
        );
        let fine = seq_rep.iterations - seq_rep.coarse_iterations;
        assert!(
            fine < cont_rep.iterations,
            "{fine} fine iterations sequenced against {} continued",
            cont_rep.iterations
        );
        let (fs, fc) = (tire_forces(&t, &seq, &r), tire_forces(&t, &cont, &r));
        let rel = |a: f64, b: f64| ((a - b) / b).abs();
        assert!(rel(fs.total_drag(), fc.total_drag()) < 1e-7);
        let lift = |s: &FilmState| (0..t.len()).map(|k| t.area[k] * s.pressure[k]).sum::<f64>();
        assert!(
            rel(lift(&seq), lift(&cont)) < 1e-7,
            "{} vs {}",
            lift(&seq),
            lift(&cont)
        );
        let worst = pressure_difference(&seq, &cont);
        assert!(worst < 1e-6, "pressures differ by {worst:e} p_h");
    }

    /// Semi-coarsening (session 18): a film refined along x only (96 × 12 cells, 30 mph,
    /// 1 mm of water) is grid-sequenced over its x-direction alone (96 → 48 → 24 along x, 12
    /// across throughout) and reaches the film the λ continuation finds on the grid itself —
    /// the same solution of the steady system (polished, [`assert_same_film`]).
    #[test]
    fn semi_coarsened_sequencing_reaches_the_continuation_film() {
        let t = TireFilm::new(&crate::wet::TireFilmParams {
            cells_y: 12,
            ..crate::test_problems::tire_film(2 * SEQUENCING_CELLS, 30.0 * crate::units::MPH, 1e-3)
        })
        .unwrap();
        let r = vec![0.0; t.len()];
        let settings = SteadySettings::default();
        let (seq, seq_rep) = steady(&t, &r, &settings, &mut Patterns::default()).unwrap();
        let (cont, _) = continuation(&t, &r, &settings, &mut Patterns::default()).unwrap();
        assert!(seq_rep.coarse_iterations > 0, "sequencing was not used");
        assert_same_film(&t, &r, &seq, &cont);
    }

    /// Whether two converged steady films are the same solution of the steady system:
    /// each is polished by a Newton solve to a scaled residual of 1e-12, and the polished
    /// films must agree — drag within 1e-8 relative, every pressure within 1e-8 p_h. (At
    /// the production tolerance of 1e-9 the films need not: on the rough 16² case a
    /// residual of 1.9e-10 left the drag 8e-7 from the polished value, so the drag is
    /// ≈ 4e3 times as sensitive as the residual, and 1e-12 bounds it by ≈ 4e-9.)
    fn assert_same_film(t: &TireFilm, r: &[f64], a: &FilmState, b: &FilmState) {
        let newton = NewtonSettings {
            tolerance: 1e-12,
            max_iterations: 20,
        };
        let sys = System::steady(t, r);
        let polish = |s: &FilmState| solve(&sys, s, &newton, &mut None, "polish", 0).unwrap().0;
        let (a, b) = (polish(a), polish(b));
        let (fa, fb) = (tire_forces(t, &a, r), tire_forces(t, &b, r));
        let d = (fa.total_drag() - fb.total_drag()) / fb.total_drag();
        assert!(
            d.abs() < 1e-8,
            "drag {} vs {}",
            fa.total_drag(),
            fb.total_drag()
        );
        let worst = pressure_difference(&a, &b);
        assert!(worst < 1e-8, "pressures differ by {worst:e} p_h");
    }

    /// The largest difference of two films' pressures (p_h).
    fn pressure_difference(a: &FilmState, b: &FilmState) -> f64 {
        a.pressure
            .iter()
            .zip(&b.pressure)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    }

    /// The small film both pseudo-transient tests march: 16², 30 mph, 1 mm of water.
    fn marching_film() -> TireFilm {
        TireFilm::new(&crate::test_problems::tire_film(
            16,
            30.0 * crate::units::MPH,
            1e-3,
        ))
        .unwrap()
    }

    /// Pseudo-transient continuation reaches the film the λ continuation reaches: 16²,
    /// 30 mph, 1 mm of water, marched at the target λ from the steady film at a tenth of
    /// it, taking time steps (not the steady solve alone).
    #[test]
    fn pseudo_transient_reaches_the_continuation_film() {
        let t = marching_film();
        let r = vec![0.0; t.len()];
        let settings = SteadySettings::default();
        let (cont, _) = steady(&t, &r, &settings, &mut Patterns::default()).unwrap();
        let mut slow = t.clone();
        slow.lambda *= 0.1;
        let (start, _) = steady(&slow, &r, &settings, &mut Patterns::default()).unwrap();
        let marched = pseudo_transient(&t, &r, &start, &settings, &mut None).unwrap();
        assert!(marched.steps > 0, "no time step taken");
        assert_same_film(&t, &r, &marched.state, &cont);
    }

    /// The same on the other path the march serves, the pavement continuation: from the
    /// smooth steady film lifted over a rough pavement (±1.5 H_min, deterministic), the
    /// march reaches the film the pavement continuation reaches.
    #[test]
    fn pseudo_transient_reaches_the_rough_film() {
        let t = marching_film();
        let r: Vec<f64> = (0..t.len())
            .map(|k| 1.5 * t.min_film * (((k * 7919) % 101) as f64 / 50.0 - 1.0))
            .collect();
        let settings = SteadySettings::default();
        let (cont, rep) = steady(&t, &r, &settings, &mut Patterns::default()).unwrap();
        assert_eq!(
            rep.pseudo_transient_steps, 0,
            "the continuation itself marched"
        );
        let flat = vec![0.0; t.len()];
        let (smooth, _) = steady(&t, &flat, &settings, &mut Patterns::default()).unwrap();
        let start = smooth.lifted_over(&t, &r);
        let marched = pseudo_transient(&t, &r, &start, &settings, &mut None).unwrap();
        assert!(marched.steps > 0, "no time step taken");
        assert_same_film(&t, &r, &marched.state, &cont);
    }

    /// A rough start that neither the pavement continuation nor the pseudo-transient march
    /// can reach (16², 30 mph, a deterministic ±500 H_min pavement — 5 mm, far beyond any
    /// road; the march held to 4 steps) reports both failures as data: the continuation's
    /// error exactly as it is without the fallback, the march's steps, its steady-residual
    /// history and its last failing solve, and the Newton iterations of both. With the
    /// arithmetic face mean: with the linear-gap default even this start converges.
    #[test]
    fn failed_fallback_reports_both_failures() {
        let t = TireFilm::new(&crate::wet::TireFilmParams {
            face_conductance: crate::wet::FaceConductance::Arithmetic,
            grading: None,
            ..marching_film().params
        })
        .unwrap();
        let r: Vec<f64> = (0..t.len())
            .map(|k| {
                let mut z = (k as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
                z ^= z >> 29;
                z = z.wrapping_mul(0xBF58_476D_1CE4_E5B9);
                z ^= z >> 32;
                500.0 * t.min_film * ((z % 1000) as f64 / 500.0 - 1.0)
            })
            .collect();
        let settings = SteadySettings {
            pseudo_transient_steps: 4,
            ..SteadySettings::default()
        };
        let e = steady(&t, &r, &settings, &mut Patterns::default()).unwrap_err();
        let WetError::FallbackFailed {
            continuation,
            march,
        } = &e
        else {
            panic!("expected FallbackFailed, got {e}");
        };
        let without = steady(
            &t,
            &r,
            &SteadySettings {
                pseudo_transient: false,
                ..settings
            },
            &mut Patterns::default(),
        )
        .unwrap_err();
        assert_eq!(**continuation, without, "the continuation's error changed");
        let WetError::MarchFailed {
            steps,
            history,
            steady_residual,
            iterations,
            last,
            ..
        } = &**march
        else {
            panic!("expected MarchFailed, got {march}");
        };
        assert_eq!(*steps, 4);
        assert!(!history.is_empty() && history.iter().all(|r| r.is_finite()));
        assert_eq!(*steady_residual, *history.last().unwrap());
        assert!(matches!(**last, WetError::NotConverged { .. }), "{last}");
        assert!(*iterations >= last.iterations() && *iterations > 0);
        assert_eq!(e.iterations(), without.iterations() + iterations);
        let text = e.to_string();
        assert!(text.starts_with(&without.to_string()) && text.contains("pseudo-transient march"));
    }

    /// A crowned tire (issue #5: "flat or crowned across"): the undeformed surface rises
    /// by y²/(2R_c) towards the shoulders, so the steady smooth film puts more of the load
    /// on the centre line than the flat tire does — as much more as the foundation alone
    /// (bisection, no shear layer, no film) predicts on the same grid; the load balance still holds to the
    /// Newton tolerance, the solution is mirror-symmetric across (the problem is; 1e-6 of
    /// p_h: the Newton tolerance on the pressure rows), and a crown of 10⁶ m is the flat
    /// tire (its shoulders rise 10⁻⁴ h_min: the drag moves < 1e-6).
    #[test]
    fn crowned_tire_carries_more_load_on_the_centre_line() {
        let solve = |crown: Option<f64>| {
            let mut p = crate::test_problems::tire_film(16, 30.0 * crate::units::MPH, 1e-3);
            p.crown_radius = crown;
            let t = TireFilm::new(&p).unwrap();
            let r = vec![0.0; t.len()];
            let (s, _) =
                steady(&t, &r, &SteadySettings::default(), &mut Patterns::default()).unwrap();
            (t, s, r)
        };
        let centre_share = |t: &TireFilm, s: &FilmState| {
            let (nxn, nyn) = t.grid.shape();
            let row = |j: usize| -> f64 {
                (0..nxn)
                    .map(|i| {
                        let k = j * nxn + i;
                        t.area[k] * (s.pressure[k] + s.contact[k])
                    })
                    .sum()
            };
            row(nyn / 2) / (0..nyn).map(row).sum::<f64>()
        };
        let (tf, flat, rf) = solve(None);
        let (tc, crowned, rc) = solve(Some(0.2));
        let (flat_share, crowned_share) = (centre_share(&tf, &flat), centre_share(&tc, &crowned));
        // The foundation alone (no shear layer, no film), solved by bisection on the same
        // grid (`FilmState::winkler_contact`): the coupled solution should share its load
        // the same way (the shear layer's spreading length, ≈ 1.5 mm, is a tenth of a cell,
        // and the film lifts ≈ 1 N of 4850 N)
        let winkler = FilmState::winkler_contact(&tc, &rc);
        let winkler_share = centre_share(&tc, &winkler);
        let flat_winkler_share = centre_share(&tf, &FilmState::winkler_contact(&tf, &rf));
        // the shear layer's load under the crown's curvature, t_s/R_c ≈ 0.4 kPa, against the
        // foundation's k_a·δ̄ ≈ 140 kPa: ≈ 3e-3 of the load moves, hence 5e-3
        assert!(
            (crowned_share / winkler_share - 1.0).abs() < 5e-3,
            "centre-row share: coupled {crowned_share} vs foundation alone {winkler_share}"
        );
        assert!((flat_share / flat_winkler_share - 1.0).abs() < 5e-3);
        // and the crown concentrates the load: the foundation alone gives 1.17× the flat share
        assert!(
            crowned_share > 1.1 * flat_share,
            "crowned {crowned_share} vs flat {flat_share}"
        );
        let total: f64 = (0..tc.len())
            .map(|k| tc.area[k] * (crowned.pressure[k] + crowned.contact[k]))
            .sum();
        assert!((total / tc.load - 1.0).abs() < 1e-8, "load balance {total}");
        let (nxn, nyn) = tc.grid.shape();
        for j in 0..nyn {
            for i in 0..nxn {
                let (a, b) = (j * nxn + i, (nyn - 1 - j) * nxn + i);
                for (u, v) in [
                    (crowned.pressure[a], crowned.pressure[b]),
                    (crowned.contact[a], crowned.contact[b]),
                ] {
                    assert!((u - v).abs() < 1e-6, "asymmetric at ({i}, {j}): {u} vs {v}");
                }
            }
        }
        let (tl, limit, rl) = solve(Some(1e6));
        let (d_flat, d_limit) = (
            tire_forces(&tf, &flat, &rf).total_drag(),
            tire_forces(&tl, &limit, &rl).total_drag(),
        );
        assert!(
            (d_limit / d_flat - 1.0).abs() < 1e-6,
            "R_c = 1e6 m: drag {d_limit} vs flat {d_flat}"
        );
        // the crown lifts the shoulders by B²/(8R_c) = 4 mm here: the crowned drag differs
        let d_crowned = tire_forces(&tc, &crowned, &rc).total_drag();
        assert!(
            (d_crowned / d_flat - 1.0).abs() > 1e-3,
            "{d_crowned} vs {d_flat}"
        );
    }

    /// Two independent solvers of the same discrete JFO equations agree: the coupled Newton
    /// solution's gap H (bed deflection and approach included), handed as a rigid gap to the
    /// Gauss–Seidel JFO solver (`cavitation::solve_with`, flooded inlet: 50 mm of water
    /// floods every row), gives back the Newton film pressure: the production solve (exact
    /// complementarity, μ = 0, polished to a scaled residual of 1e-12) agrees to 1e-7 of
    /// max P (1.1e-8 measured; Gauss–Seidel stops at 1e-13), and the comparison is sharp enough
    /// to see a smoothing — re-solved with μ = 1e-6 (the production value until session 10)
    /// the difference is ≥ 100× larger (5e-3 of max P measured).
    #[test]
    fn coupled_film_matches_gauss_seidel_jfo_on_its_own_gap() {
        // the Gauss–Seidel JFO solver (`cavitation.rs`, shared with the rigid validation
        // problems) takes the arithmetic face mean of eq. 3.10: compare like with like
        let p = crate::wet::TireFilmParams {
            face_conductance: crate::wet::FaceConductance::Arithmetic,
            grading: None,
            ..crate::test_problems::tire_film(12, 30.0 * crate::units::MPH, 50e-3)
        };
        let t = TireFilm::new(&p).unwrap();
        let r = vec![0.0; t.len()];
        let (start, _) =
            steady(&t, &r, &SteadySettings::default(), &mut Patterns::default()).unwrap();
        let difference = |mu: f64| -> (f64, f64) {
            let sys = System {
                smoothing: mu,
                ..System::steady(&t, &r)
            };
            // polished to 1e-12 so that the comparison is not limited by where the
            // production solve stopped (1e-9 left 5e-9 to 6e-7 of max P, by path)
            let newton = NewtonSettings {
                tolerance: 1e-12,
                max_iterations: 20,
            };
            let (s, _) = solve(&sys, &start, &newton, &mut None, "test", 0).unwrap();
            let h = s.gap(&t, &r);
            assert!(
                h[0] < t.supply,
                "a flooded inlet needs 2D above the inlet gap"
            );
            let gs = crate::wet::cavitation::solve_with(
                &t.grid,
                &h,
                t.lambda,
                &crate::wet::cavitation::Options::flooded(1.0, 1e-13, 100_000),
            )
            .unwrap();
            let pmax = s.pressure.iter().fold(0.0f64, |a, v| a.max(*v));
            let worst = s
                .pressure
                .iter()
                .zip(&gs.pressure)
                .fold(0.0f64, |a, (x, y)| a.max((x - y).abs()));
            (worst, pmax)
        };
        let (production, pmax) = difference(FB_SMOOTHING);
        let (smoothed, _) = difference(1e-6);
        assert!(pmax > 0.0);
        assert!(
            production <= 1e-7 * pmax,
            "Newton vs Gauss–Seidel {production:e} of max P {pmax:e}"
        );
        assert!(
            smoothed >= 100.0 * production,
            "the comparison does not resolve a smoothing of 1e-6: {smoothed:e} vs {production:e}"
        );
    }

    /// Power balance of the steady smooth film (no storage): the pavement's power
    /// V·(viscous + pressure + contact form drag) equals the film's dissipation Φ
    /// ([`crate::wet::forces::FilmEnergy`]) — an identity of the continuum Reynolds equation
    /// (multiply by p, integrate by parts, p = 0 on the boundary) that the discrete scheme
    /// meets to its truncation error. The smooth 65 mph film on 12/24/48 cells: the relative
    /// mismatch must fall at every refinement and at least halve from 24 to 48 cells, the rate
    /// of the first-order upwind wedge (measured: 0.505/0.325/0.118, and 0.035 at 96 cells —
    /// the drag moves 1 % from 48 to 96 cells, Φ/V 8 %: the mismatch is mostly Φ's, whose
    /// face sums weight the one-cell pressure rise at the inlet).
    #[test]
    fn steady_power_balance_closes_under_refinement() {
        let mismatch: Vec<f64> = [12, 24, 48]
            .iter()
            .map(|&cells| {
                let e = crate::test_problems::smooth_power_balance(cells).unwrap();
                assert!(e.input > 0.0 && e.dissipation > 0.0, "{e:?}");
                e.relative_error()
            })
            .collect();
        assert!(
            mismatch[1] < mismatch[0] && mismatch[2] < 0.5 * mismatch[1],
            "power-balance mismatch {mismatch:?}"
        );
    }

    /// The power balance's mismatch is mostly the film's inlet zone (the test above): on a
    /// 48² grid refined over that zone ([`crate::test_problems::inlet_zone_grading`], finest
    /// cell 0.05 of the uniform one) it is less than 0.6 of the uniform 48² grid's (measured
    /// 0.050 against 0.118; on 24² the zone is too narrow for the grid and the graded
    /// mismatch is the larger, 0.37 against 0.33 — docs/models/wet.md, "A graded grid along
    /// x"), and the graded film meets its water balance like the uniform one (to 1e-5 of the
    /// inflow: a converged solve leaves at most tolerance × cells × the threshold flux, the
    /// bound of the check `wet.tire.mass_conservation`; measured ≈ 1e-15).
    #[test]
    fn steady_power_balance_closes_better_on_the_inlet_zone() {
        use crate::test_problems::{inlet_zone_grading, smooth_power_balance_graded};
        let uniform = smooth_power_balance_graded(48, None).unwrap();
        let graded = smooth_power_balance_graded(48, Some(inlet_zone_grading())).unwrap();
        assert!(graded.input > 0.0 && graded.dissipation > 0.0, "{graded:?}");
        assert!(
            graded.relative_error() < 0.6 * uniform.relative_error(),
            "graded {} against uniform {}",
            graded.relative_error(),
            uniform.relative_error()
        );
        let t = TireFilm::new(&crate::wet::TireFilmParams {
            grading: Some(inlet_zone_grading()),
            ..crate::test_problems::tire_film(48, 65.0 * crate::units::MPH, 1e-3)
        })
        .unwrap();
        let r = vec![0.0; t.len()];
        let (s, _) = steady(&t, &r, &SteadySettings::default(), &mut Patterns::default()).unwrap();
        let b = crate::wet::coupled::mass_balance(&System::steady(&t, &r), &s);
        assert!(b.relative_error() < 1e-5, "{b:?}");
    }

    /// The contact form drag is taken exactly as the pressure drag is (the same slope of the
    /// deflected tire, the same quadrature, the same sign): on a Winkler bed (no shear layer)
    /// w = (p + c)/k_a node by node, so −∫(p + c) ∂_x w telescopes to zero along every row
    /// (central differences, p + c = 0 on the inlet and outlet columns) and the two drags must
    /// sum to −∫(p + c) ∂_x s, the undeformed tire's share. Checked on the steady film over a
    /// frozen rough pavement (16 cells, 45 mph, 1 mm rms with a 20 mm correlation length),
    /// where the contact form drag is newtons, not round-off (asserted; −5.6 N, so a wrong
    /// sign would miss by 11 N); to 1e-9 N: the bed rows are linear, so the converged Newton
    /// iterate meets them to round-off (measured 1.2e-14 N on sums of ≈ 10 N).
    #[test]
    fn contact_and_film_form_drags_sum_to_the_undeformed_share_on_a_winkler_bed() {
        use crate::wet::forces::ddx;
        use crate::wet::transient::Strip;
        let mut p = crate::test_problems::tire_film(16, 45.0 * crate::units::MPH, 1e-3);
        p.bed.tension = 0.0;
        let t = TireFilm::new(&p).unwrap();
        let strip = Strip::from_surface(
            &crate::test_problems::correlated_pavement(1e-3, 20e-3),
            &t,
            0,
        )
        .unwrap();
        let r = strip.at(&t, 0, 0);
        let (s, _) = steady(&t, &r, &SteadySettings::default(), &mut Patterns::default()).unwrap();
        let f = tire_forces(&t, &s, &r);
        let sc = &t.scales;
        let ds = ddx(&t.grid, &t.shape);
        let undeformed: f64 = (0..t.len())
            .map(|k| {
                -t.area[k]
                    * sc.a
                    * sc.a
                    * sc.p_h
                    * (s.pressure[k] + s.contact[k])
                    * (sc.a / sc.r)
                    * ds[k]
            })
            .sum();
        assert!(f.contact_form_drag.abs() > 0.1, "{f:?}");
        let sum = f.pressure_drag + f.contact_form_drag;
        assert!(
            (sum - undeformed).abs() < 1e-9,
            "pressure {} + contact form {} = {sum} N against {undeformed} N",
            f.pressure_drag,
            f.contact_form_drag
        );
    }
}
