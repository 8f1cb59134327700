//! The coupled tire-film solve: pressure P, cavity fraction ϑ = 1 − θ, bed deflection W,
//! solid-contact pressure C and rigid approach H0, converged together by a semismooth
//! Newton method (issue #5: "converged together rather than by slow fixed-point
//! relaxation").
//!
//! Equations, in the variables of [`TireFilm`] (gap $H = H_0 + S + W - R_r$):
//!
//! * **Mass** at interior nodes (eq. 3.10 with the JFO fill fraction, Elrod–Adams):
//!   $\sum_{nb}\bar\varepsilon_f\,(P_{nb} - P_k)/\Delta^2 - \delta_X(\theta H)_k -
//!   \sigma\,[(\theta H)_k - (\theta H)_k^{old}]/\Delta T = 0$, $\varepsilon = H^3/\lambda$
//!   (a turbulent film: $(12/k_{x,y})\,H^3/\lambda$ on the x and y faces, Hirs' coefficients,
//!   [`TireFilm::conductance`]),
//!   $\bar\varepsilon_f$ the face conductance (linear-gap by default, or the arithmetic mean:
//!   [`super::tire::FaceConductance`]), δ_X the upwind (or second-order upwind) difference,
//!   σ = 1 for a backward-Euler time step, 0 steady. The inlet column supplies
//!   $\theta H = \min(H, 2D)$ (the standing water layer, starved inlet); P = 0 on the
//!   boundary.
//! * **Cavitation complementarity** $P \ge 0$, $\vartheta \ge 0$, $P\vartheta = 0$ as the
//!   Fischer–Burmeister equation $\phi(P, \vartheta) = P + \vartheta - \sqrt{P^2 + \vartheta^2} = 0$
//!   (Woloszynski, Podsiadlo & Stachowiak 2015, "Efficient solution of the Reynolds equation
//!   with cavitation", Tribol. Lett. 58).
//! * **Spring bed** at every node (finite volumes, free edges):
//!   $\kappa\chi_k A_k W_k + \tau\sum_f (W_k - W_{nb})\,\ell_f/d_f = A_k (P_k + C_k)$,
//!   the continuum $k_a\chi w - t_s\nabla^2 w = p + c$ (see `spring_bed.rs`).
//! * **Solid contact** where the film would fall below $H_{min}$:
//!   $\phi(C_k, (H_k - H_{min})/H_{min}) = 0$.
//! * **Load balance** $\sum_k A_k (P_k + C_k) = 2\pi/3$ for H0 (a bordered row and column,
//!   eliminated with two solves of the sparse LU).
//!
//! Every equation is scaled to be O(1) for an O(1) relative error: mass by ΔX/Q (Q the
//! water supply flux or the film threshold flux), bed by 1/A_k, load by its target.
//! Convergence: the max-norm of the scaled residual below the tolerance.

use faer::sparse::{Pair, SymbolicSparseColMat};
use faer::Mat;

use super::error::WetError;
use super::tire::{FluxScheme, TireFilm};
use crate::sparse::checked_lu::CheckedLu;

/// The unknowns of the coupled problem (dimensionless, row-major nodes).
#[derive(Debug, Clone, PartialEq)]
pub struct FilmState {
    /// P at the nodes (0 on the boundary).
    pub pressure: Vec<f64>,
    /// ϑ = 1 − θ, the cavity (unfilled) fraction.
    pub cavity: Vec<f64>,
    /// Bed deflection W (positive away from the pavement).
    pub deflection: Vec<f64>,
    /// Solid-contact pressure C.
    pub contact: Vec<f64>,
    /// Rigid approach H0.
    pub approach: f64,
}

/// Newton settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonSettings {
    /// Max-norm of the scaled residual at convergence.
    pub tolerance: f64,
    pub max_iterations: usize,
}

/// What a converged solve reports.
#[derive(Debug, Clone, PartialEq)]
pub struct SolveReport {
    pub iterations: usize,
    pub residual: f64,
    pub history: Vec<f64>,
}

/// The time-step data of a transient solve: the previous flux θH and ΔT.
#[derive(Debug, Clone, Copy)]
pub struct Transient<'a> {
    pub old_flux: &'a [f64],
    pub dt: f64,
}

/// One system to solve: the problem, the pavement at this instant, λ (for continuation),
/// and whether the film is on (off = dry contact: P = 0, ϑ = 0).
#[derive(Debug, Clone, Copy)]
pub struct System<'a> {
    pub film: &'a TireFilm,
    /// Dimensionless pavement height at the nodes.
    pub roughness: &'a [f64],
    pub lambda: f64,
    pub transient: Option<Transient<'a>>,
    pub film_on: bool,
    /// Smoothing μ of the Fischer–Burmeister functions ([`FB_SMOOTHING`] = 0, exact, at the
    /// end of every solve; larger values start a failed step's fallback away from the kink).
    pub smoothing: f64,
}

impl<'a> System<'a> {
    /// The steady film problem at the target λ with the final smoothing: the system a
    /// converged [`crate::wet::steady::steady`] solution satisfies.
    pub fn steady(film: &'a TireFilm, roughness: &'a [f64]) -> System<'a> {
        System {
            film,
            roughness,
            lambda: film.lambda,
            transient: None,
            film_on: true,
            smoothing: FB_SMOOTHING,
        }
    }

    /// One backward-Euler time step of ΔT = `dt` from the water content `old_flux` (θH of
    /// the previous step) over `roughness`, at the target λ with the final smoothing: the
    /// system of a transient step ([`crate::wet::transient`]) and of a pseudo-time step of
    /// the steady march.
    pub fn time_step(
        film: &'a TireFilm,
        roughness: &'a [f64],
        old_flux: &'a [f64],
        dt: f64,
    ) -> System<'a> {
        System {
            transient: Some(Transient { old_flux, dt }),
            ..System::steady(film, roughness)
        }
    }
}

/// Smoothing μ of the Fischer–Burmeister function every production solve ends with: none.
/// μ = 0 is the plain FB function $\phi(a, b) = a + b - \sqrt{a^2 + b^2}$ (Fischer 1992,
/// Optimization 24, 269–284): φ = 0 ⇔ a, b ≥ 0, ab = 0 exactly, semismooth, and its merit
/// ½‖Φ‖² is continuously differentiable (De Luca, Facchinei & Kanzow 1996, Math. Programming
/// 75, 407–439), so the Armijo search on it copes where the min function's kinks cost twice
/// the iterations. The smoothed $\phi_\mu = a + b - \sqrt{a^2 + b^2 + 2\mu^2}$ vanishes on
/// $a, b > 0$, $ab = \mu^2$ (Kanzow 1996, SIAM J. Matrix Anal. Appl. 17) and moves the
/// solution by O(μ); μ = 1e-2 and 1e-4 remain the rungs of a failed transient step's
/// fallback ladder. (Until session 10 the production μ was 1e-6: its solution has
/// ϑ = μ²/P at nodes where P → 0⁺, and Newton reached it by doubling ϑ per iteration — 8 of
/// the 15 fine iterations of the 100² steady film; with μ = 0 the default scene at full
/// takes 12.7 s instead of 22 s and lands on the min function's solution to 1e-11.)
pub const FB_SMOOTHING: f64 = 0.0;

/// Smoothed Fischer–Burmeister function and its partial derivatives (μ = 0: the plain FB
/// function; at a = b = 0 the element (1 − 1/√2, 1 − 1/√2) of its generalised Jacobian).
fn fb(a: f64, b: f64, mu: f64) -> (f64, f64, f64) {
    let r = (a * a + b * b + 2.0 * mu * mu).sqrt();
    if r < 1e-300 {
        let c = 1.0 - std::f64::consts::FRAC_1_SQRT_2;
        return (0.0, c, c);
    }
    (a + b - r, 1.0 - a / r, 1.0 - b / r)
}

impl FilmState {
    /// Fill the cavity fraction by pure transport of the inlet supply along each row
    /// (P = 0): θ = min(1, q/H) with q the inlet flux, a start for the film switch-on.
    pub fn transported(mut self, t: &TireFilm, roughness: &[f64]) -> FilmState {
        let (nxn, nyn) = t.grid.shape();
        let h = self.gap(t, roughness);
        for j in 0..nyn {
            let q = h[j * nxn].min(t.supply);
            for i in 0..nxn {
                let k = j * nxn + i;
                self.cavity[k] = if t.interior(i, j) {
                    1.0 - (q / h[k]).min(1.0)
                } else {
                    0.0
                };
            }
        }
        self
    }

    /// The dry start: the contact of the foundation alone (no shear layer), with H0 found
    /// by bisection so that the Winkler contact pressure $\kappa\chi\,(H_{min} - H_0 - S + R_r)^+$
    /// carries the load; W takes up the penetration. The Newton solve then adds the shear
    /// layer from a nearly right contact set (a start at one touching node would grow the
    /// contact set one ring per iteration).
    pub fn winkler_contact(t: &TireFilm, roughness: &[f64]) -> FilmState {
        let n = t.len();
        let pen = |h0: f64, k: usize| (t.min_film - h0 - t.shape[k] + roughness[k]).max(0.0);
        let carried = |h0: f64| -> f64 {
            (0..n)
                .map(|k| t.area[k] * t.kappa * t.footprint[k] * pen(h0, k))
                .sum()
        };
        let lowest = (0..n)
            .filter(|&k| t.footprint[k] > 0.0)
            .map(|k| t.shape[k] - roughness[k])
            .fold(f64::INFINITY, f64::min);
        // carried(h0) falls from +∞ to 0 at h0 = H_min − lowest
        let mut hi = t.min_film - lowest;
        let mut step = 1.0;
        let mut lo = hi - step;
        while carried(lo) < t.load && step < 1e12 {
            step *= 2.0;
            lo = hi - step;
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if carried(mid) > t.load {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let h0 = 0.5 * (lo + hi);
        let deflection: Vec<f64> = (0..n).map(|k| pen(h0, k)).collect();
        let contact = (0..n)
            .map(|k| t.kappa * t.footprint[k] * deflection[k])
            .collect();
        FilmState {
            pressure: vec![0.0; n],
            cavity: vec![0.0; n],
            deflection,
            contact,
            approach: h0,
        }
    }

    /// A start over a changed pavement: the bed lifted where the pavement now reaches above
    /// the film threshold, so that every gap starts at H_min or more (the film terms are
    /// floored below H_min/10 and have no derivative there: a start with the pavement
    /// through the tire left Newton without a descent direction, and the rough transient
    /// stalled at its first step). Newton then restores the bed balance and the contact.
    pub fn lifted_over(&self, t: &TireFilm, roughness: &[f64]) -> FilmState {
        let mut out = self.clone();
        out.lift_over(t, roughness);
        out
    }

    /// A start over a pavement that moved from `r_old` to `r_new` in one time step: the bed
    /// moved with the pavement wherever the tire has springs (χ > 0, the footprint),
    /// $W_k \leftarrow W_k + R_{new,k} - R_{old,k}$, so that every gap of the footprint starts
    /// where the previous step left it, and then [`FilmState::lifted_over`] `r_new` (outside
    /// the footprint the bed does not follow). With the gaps kept, the film's conductances
    /// and its water content θH start at their old values and the step's mass residual at
    /// the old step's squeeze term; what is wrong is the bed balance, which is linear in
    /// (W, P, C), so that a full Newton step corrects it up to the projection onto gaps
    /// ≥ H_min (measured: bed residual 0.64 → 0.04 in the first iteration). The plain lifted start keeps W
    /// instead, so that the pavement's move reappears whole as a change of the gap — on the
    /// default scene at full (field pavement, 40² × 120, 30 mph) a scaled starting residual
    /// of 3e2 where this start has 8, and 31 Newton iterations per step where it needs 11
    /// (session 17, docs/models/wet.md "A conforming start"). The tire frame's physics
    /// behind it: where the film is thin the tread follows the pavement it rides on.
    pub fn conformed(&self, t: &TireFilm, r_old: &[f64], r_new: &[f64]) -> FilmState {
        let mut out = self.clone();
        for (k, w) in out.deflection.iter_mut().enumerate() {
            if t.footprint[k] > 0.0 {
                *w += r_new[k] - r_old[k];
            }
        }
        out.lift_over(t, r_new);
        out
    }

    /// [`FilmState::lifted_over`] in place (the line search's projection of every trial).
    fn lift_over(&mut self, t: &TireFilm, roughness: &[f64]) {
        let h0 = self.approach;
        for ((w, s), r) in self.deflection.iter_mut().zip(&t.shape).zip(roughness) {
            let h = h0 + s + *w - r;
            if h < t.min_film {
                *w += t.min_film - h;
            }
        }
    }

    /// Film gap H at the nodes.
    pub fn gap(&self, t: &TireFilm, roughness: &[f64]) -> Vec<f64> {
        (0..t.len())
            .map(|k| self.approach + t.shape[k] + self.deflection[k] - roughness[k])
            .collect()
    }

    /// Couette flux θH at the nodes (the inlet column: the supply min(H, 2D)), on the gap the
    /// film terms see (`flux_at`; an accepted state's gaps are ≥ H_min, above the floor).
    pub fn flux(&self, t: &TireFilm, roughness: &[f64]) -> Vec<f64> {
        let h = floored_gap(t, roughness, self);
        (0..t.len()).map(|k| flux_at(t, self, &h, k)).collect()
    }
}

/// The Jacobian's sparsity and the LU's storage, built once per grid and reused by every
/// iteration: the CSC slot of each assembled entry, the CSC values, and the checked LU
/// (its symbolic analysis and factor storage; a profile of the 81² steady solve had a
/// quarter of its time in allocating and first touching a new LU every iteration).
pub struct Pattern {
    slots: Vec<u32>,
    /// The checked sparse LU of the condensed system (restricted pivoting on the symmetric
    /// pattern, partial pivoting when its backward error is not at round-off; session 25).
    solver: CheckedLu,
    values: Vec<f64>,
    entries: usize,
    /// Assembly-order indices of the entries in the kept (mass and bed) rows: the entries
    /// of the condensed system ([`newton_step`]), in the order of `slots`.
    kept: Vec<u32>,
}

/// Row or slot of the condensed system for a full row or column: node k's mass row and its
/// (P, ϑ) pair → 2k, its bed row and its (W, C) pair → 2k + 1.
fn condensed(full: usize) -> usize {
    2 * (full / FIELDS) + usize::from(full % FIELDS >= 2)
}

/// A kept row of the condensed system: mass (field 0) or bed (field 2); the cavitation (1)
/// and contact (3) rows are eliminated.
fn kept_row(full: usize) -> bool {
    full.is_multiple_of(2)
}

/// Residual (scaled), Jacobian values in assembly order, the H0 column and the load row.
struct Linearised {
    residual: Vec<f64>,
    /// Round-off floor of each scaled residual: 8ε times the sum of the magnitudes of the
    /// terms that make it up (a residual below it carries no information).
    floor: Vec<f64>,
    load_residual: f64,
    values: Vec<f64>,
    pairs: Vec<Pair<usize, usize>>,
    approach_column: Vec<f64>,
    load_row: Vec<f64>,
}

const FIELDS: usize = 4;

/// The floor H_min/10 of the gap the film terms see (below every converged gap, H ≥ H_min):
/// one definition for the assembly and the water balance.
fn film_floor(t: &TireFilm) -> f64 {
    0.1 * t.min_film
}

/// Mass-row scale ΔX_i/Q of column i (ΔX_i its control volume's width, Q the film-threshold
/// flux 10·H_min, capped by the water supply): the scaled residual is the flux imbalance of a
/// cell per unit width relative to Q. (A per-row scale by each row's diagonal size was tried:
/// the Newton direction does not change, but the merit of the line search did, and the
/// smooth steady solve stopped converging.)
fn mass_scale(t: &TireFilm, i: usize) -> f64 {
    t.grid.control_x(i) / t.supply.min(10.0 * t.min_film).max(t.min_film)
}

/// Coefficients of the Couette face flux $F_{i+1/2}$ on $q_i = (\theta H)_i$ and $q_{i-1}$:
/// first-order upwind $F_{i+1/2} = q_i$, or second-order upwind
/// $F_{i+1/2} = q_i + c_i\,(q_i - q_{i-1})$, $c_i = (x_{i+1/2} - x_i)/(x_i - x_{i-1})$, the
/// linear extrapolation from upstream to the face half-way to the next node ($c_i = ½$ on a
/// uniform grid: $\tfrac32 q_i - \tfrac12 q_{i-1}$), where an upstream neighbour exists (i ≥ 1;
/// the face behind the inlet column takes the inlet's own supply).
fn face_coeffs(t: &TireFilm, i: usize) -> [f64; 2] {
    match t.params.scheme {
        FluxScheme::Upwind2 if i >= 1 => {
            let c = t.grid.spacing(i) / (2.0 * t.grid.spacing(i - 1));
            [1.0 + c, -c]
        }
        _ => [1.0, 0.0],
    }
}

/// Coefficients of the wedge difference $\Delta X\,\delta_X(\theta H)_i = F_{i+1/2} - F_{i-1/2}$
/// on $q_i, q_{i-1}, q_{i-2}$, taken from [`face_coeffs`] so that the scheme is conservative
/// by construction: summed over a row the interior differences telescope to outflow − inflow
/// (what [`mass_balance`] checks). Upwind: (1, −1, 0); second-order upwind: (1.5, −1.5, 0) in
/// the first interior column, (1.5, −2, 0.5) after it. (Until session 4 the second column used
/// (1.5, −2, 0.5) against a first-order face behind it, which lost ½(q₀ − q₁) per row.)
fn wedge_coeffs(t: &TireFilm, i: usize) -> [f64; 3] {
    let f = face_coeffs(t, i);
    let g = face_coeffs(t, i - 1);
    [f[0], f[1] - g[0], -g[1]]
}

/// The global water balance of a solution, in the film's dimensionless flux units (θH times
/// a length in X, Y; time in T): every term is a sum of the same face fluxes the mass rows
/// difference, so that inflow = outflow + storage holds to the solver tolerance when the
/// scheme is conservative.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassBalance {
    /// Couette flux into the first interior column from the inlet's supply.
    pub inflow: f64,
    /// Couette flux out of the last interior column.
    pub couette_outflow: f64,
    /// Pressure-driven (Poiseuille) flux out through every boundary face.
    pub pressure_outflow: f64,
    /// Rate of change of the stored water $\sum (\theta H - (\theta H)^{old})/\Delta T\,A$
    /// (0 steady).
    pub storage: f64,
}

impl MassBalance {
    /// |inflow − outflow − storage| / inflow.
    pub fn relative_error(&self) -> f64 {
        let gap = self.inflow - self.couette_outflow - self.pressure_outflow - self.storage;
        gap.abs() / self.inflow.abs().max(f64::MIN_POSITIVE)
    }
}

/// The pavement a fraction `f` of the way from `from` to `to`, $r_0 + f\,(r_1 - r_0)$ (the
/// steady start's pavement continuation and the transient step's pavement homotopy).
pub(crate) fn pavement_between(from: &[f64], to: &[f64], f: f64) -> Vec<f64> {
    from.iter().zip(to).map(|(a, b)| a + f * (b - a)).collect()
}

/// The gap the film terms see: H floored at [`film_floor`].
fn floored_gap(t: &TireFilm, roughness: &[f64], s: &FilmState) -> Vec<f64> {
    let floor = film_floor(t);
    s.gap(t, roughness).iter().map(|v| v.max(floor)).collect()
}

/// Couette flux θH at node k on the floored gap `h` (the inlet column: the supply
/// min(H, 2D)), as the mass rows and the water balance use it.
fn flux_at(t: &TireFilm, s: &FilmState, h: &[f64], k: usize) -> f64 {
    if k.is_multiple_of(t.grid.shape().0) {
        h[k].min(t.supply)
    } else {
        (1.0 - s.cavity[k]) * h[k]
    }
}

/// The water held in the film over the interior control volumes, $\sum_k (\theta H)_k\,
/// \Delta X_i\,\Delta Y$ (the quantity whose rate of change is [`MassBalance::storage`]): the
/// run-level water account of a transient compares its change over the run with the
/// time-integrated inflow − outflow.
pub fn stored_water(t: &TireFilm, roughness: &[f64], s: &FilmState) -> f64 {
    let (nxn, nyn) = t.grid.shape();
    let h = floored_gap(t, roughness, s);
    let mut total = 0.0;
    if t.grid.is_uniform() {
        for j in 1..nyn - 1 {
            for i in 1..nxn - 1 {
                total += flux_at(t, s, &h, j * nxn + i);
            }
        }
        return total * t.grid.dx() * t.grid.dy();
    }
    for j in 1..nyn - 1 {
        for i in 1..nxn - 1 {
            total += flux_at(t, s, &h, j * nxn + i) * t.grid.control_x(i);
        }
    }
    total * t.grid.dy()
}

/// The water balance of state `s` of system `sys` over the interior nodes (issue #5 check:
/// "inflow = outflow + storage"): boundary face fluxes and storage evaluated independently
/// of the residual, with the film terms' floored gap exactly as `assemble` uses it.
pub fn mass_balance(sys: &System, s: &FilmState) -> MassBalance {
    let t = sys.film;
    let (nxn, nyn) = t.grid.shape();
    let dy = t.grid.dy();
    let h = floored_gap(t, sys.roughness, s);
    let id = |i: usize, j: usize| j * nxn + i;
    let q = |k: usize| flux_at(t, s, &h, k);
    let face = |i: usize, j: usize| -> f64 {
        let c = face_coeffs(t, i);
        c[0] * q(id(i, j))
            + if c[1] != 0.0 {
                c[1] * q(id(i - 1, j))
            } else {
                0.0
            }
    };
    let mut b = MassBalance {
        inflow: 0.0,
        couette_outflow: 0.0,
        pressure_outflow: 0.0,
        storage: 0.0,
    };
    for j in 1..nyn - 1 {
        b.inflow += face(0, j) * dy;
        b.couette_outflow += face(nxn - 2, j) * dy;
        for i in 1..nxn - 1 {
            let k = id(i, j);
            let cond = |kk: usize, along: bool| t.conductance(h[kk], sys.lambda, along);
            // face length over node distance: Δy/(x_nb − x_i) along x, ΔX_i/Δy across
            let dx = t.grid.control_x(i);
            let faces = [
                (i + 1, j, dy / t.grid.spacing(i), true),
                (i - 1, j, dy / t.grid.spacing(i - 1), true),
                (i, j + 1, dx / dy, false),
                (i, j - 1, dx / dy, false),
            ];
            for (ii, jj, w, along) in faces {
                if !t.interior(ii, jj) {
                    let nb = id(ii, jj);
                    let e = t
                        .params
                        .face_conductance
                        .face(h[k], cond(k, along), h[nb], cond(nb, along))
                        .0;
                    b.pressure_outflow += e * (s.pressure[k] - s.pressure[nb]) * w;
                }
            }
            if let Some(tr) = sys.transient {
                b.storage += (q(k) - tr.old_flux[k]) / tr.dt * dx * dy;
            }
        }
    }
    b
}

fn assemble(sys: &System, s: &FilmState, jacobian: bool) -> Linearised {
    let t = sys.film;
    let (nxn, nyn) = t.grid.shape();
    let n = t.len();
    let dy = t.grid.dy();
    let lam = sys.lambda;
    // The film terms see the gap floored at H_min/10 (a Newton iterate may dip below the
    // threshold before the contact complementarity pushes it back; at convergence H ≥ H_min
    // and the floor is inactive). `dh_on` zeroes the derivative below the floor.
    let floor = film_floor(t);
    let h_true = s.gap(t, sys.roughness);
    let h: Vec<f64> = h_true.iter().map(|v| v.max(floor)).collect();
    let dh_on: Vec<f64> = h_true
        .iter()
        .map(|v| if *v > floor { 1.0 } else { 0.0 })
        .collect();
    // pressure scale of the complementarity: P grows with λ (1 at the target λ)
    let p_ref = (lam / t.lambda).min(1.0);
    // each node's conductance and its H-derivative, along x and across, evaluated once (a
    // node's value enters its own faces and its four neighbours')
    let cond: Vec<[(f64, f64); 2]> = h
        .iter()
        .map(|&hk| [t.conductance(hk, lam, true), t.conductance(hk, lam, false)])
        .collect();
    let mut res = vec![0.0; FIELDS * n];
    let mut floor_r = vec![0.0; FIELDS * n];
    let mut vals: Vec<f64> = Vec::new();
    let mut pairs: Vec<Pair<usize, usize>> = Vec::new();
    let mut col_h0 = vec![0.0; FIELDS * n];
    let mut row_load = vec![0.0; FIELDS * n];
    let mut push = |r: usize, c: usize, v: f64, vals: &mut Vec<f64>| {
        if jacobian {
            pairs.push(Pair::new(r, c));
            vals.push(v);
        }
    };
    let id = |i: usize, j: usize| j * nxn + i;
    // flux and its derivatives at a node
    let flux = |k: usize| -> (f64, f64, f64) {
        // (q, dq/dϑ, dq/dH)
        if k.is_multiple_of(nxn) {
            if h[k] < t.supply {
                (h[k], 0.0, 1.0)
            } else {
                (t.supply, 0.0, 0.0)
            }
        } else {
            ((1.0 - s.cavity[k]) * h[k], -h[k], 1.0 - s.cavity[k])
        }
    };
    for j in 0..nyn {
        for i in 0..nxn {
            let k = id(i, j);
            let (rp, rv, rw, rc) = (FIELDS * k, FIELDS * k + 1, FIELDS * k + 2, FIELDS * k + 3);
            // --- mass and cavitation rows
            if t.interior(i, j) && sys.film_on {
                // the control volume's width and the faces' node distances along x (all Δx
                // on a uniform grid: the rows are then eq. 3.10 as printed)
                let dx = t.grid.control_x(i);
                let (d_e, d_w) = (t.grid.spacing(i), t.grid.spacing(i - 1));
                let mass_scale = mass_scale(t, i);
                let mut m = 0.0;
                let mut mag = 0.0;
                // dM/dH at k, E, W, N, S, WW (accumulated, then mapped to W and H0)
                let mut dh: [(usize, f64); 6] = [(k, 0.0); 6];
                let mut dp_diag = 0.0;
                let nbs = [
                    (id(i + 1, j), d_e * dx, true),
                    (id(i - 1, j), d_w * dx, true),
                    (id(i, j + 1), dy * dy, false),
                    (id(i, j - 1), dy * dy, false),
                ];
                for (slot, &(nb, d2, along)) in nbs.iter().enumerate() {
                    let dir = usize::from(!along);
                    let (e, de_k, de_nb) =
                        t.params
                            .face_conductance
                            .face(h[k], cond[k][dir], h[nb], cond[nb][dir]);
                    let dpres = s.pressure[nb] - s.pressure[k];
                    m += e * dpres / d2;
                    mag += e * (s.pressure[nb].abs() + s.pressure[k].abs()) / d2;
                    dp_diag -= e / d2;
                    dh[0].1 += de_k * dpres / d2;
                    dh[slot + 1] = (nb, de_nb * dpres / d2);
                    push(rp, FIELDS * nb, mass_scale * e / d2, &mut vals);
                }
                push(rp, rp, mass_scale * dp_diag, &mut vals);
                // wedge (Couette) term
                let wc = wedge_coeffs(t, i);
                let cs = &wc[..if wc[2] == 0.0 { 2 } else { 3 }];
                let mut dvar: [(usize, f64); 3] = [(k, 0.0); 3];
                for (o, &c) in cs.iter().enumerate() {
                    let kk = id(i - o, j);
                    let (q, dqv, dqh) = flux(kk);
                    m -= c * q / dx;
                    mag += (c * q / dx).abs();
                    dvar[o] = (kk, -c * dqv / dx);
                    if o == 0 {
                        dh[0].1 -= c * dqh / dx;
                    } else if o == 1 {
                        dh[2].1 -= c * dqh / dx; // (i−1, j) is slot 2
                    } else {
                        dh[5] = (kk, -c * dqh / dx);
                    }
                }
                if let Some(tr) = sys.transient {
                    let (q, dqv, dqh) = flux(k);
                    m -= (q - tr.old_flux[k]) / tr.dt;
                    mag += (q.abs() + tr.old_flux[k].abs()) / tr.dt;
                    dvar[0].1 -= dqv / tr.dt;
                    dh[0].1 -= dqh / tr.dt;
                }
                let used = cs.len();
                for &(kk, v) in dvar.iter().take(used) {
                    push(rp, FIELDS * kk + 1, mass_scale * v, &mut vals);
                }
                let slots = if used == 3 { 6 } else { 5 };
                let mut sum_dh = 0.0;
                for &(kk, v) in dh.iter().take(slots) {
                    let v = v * dh_on[kk];
                    push(rp, FIELDS * kk + 2, mass_scale * v, &mut vals);
                    sum_dh += v;
                }
                col_h0[rp] = mass_scale * sum_dh;
                res[rp] = mass_scale * m;
                floor_r[rp] = 8.0 * f64::EPSILON * mass_scale * mag;
                let (phi, da, db) = fb(s.pressure[k] / p_ref, s.cavity[k], sys.smoothing);
                res[rv] = phi;
                push(rv, rp, da / p_ref, &mut vals);
                push(rv, rv, db, &mut vals);
            } else {
                res[rp] = s.pressure[k];
                push(rp, rp, 1.0, &mut vals);
                res[rv] = s.cavity[k];
                push(rv, rv, 1.0, &mut vals);
            }
            // --- spring bed row (scaled by 1/A_k)
            let ak = t.area[k];
            let wyf = |jj: usize| if jj == 0 || jj == nyn - 1 { 0.5 } else { 1.0 };
            let mut diag = t.kappa * t.footprint[k] * ak;
            let mut b = diag * s.deflection[k] - ak * (s.pressure[k] + s.contact[k]);
            let mut links: [(usize, f64); 4] = [(k, 0.0); 4];
            let mut nl = 0;
            if i + 1 < nxn {
                links[nl] = (id(i + 1, j), t.tau * dy * wyf(j) / t.grid.spacing(i));
                nl += 1;
            }
            if i > 0 {
                links[nl] = (id(i - 1, j), t.tau * dy * wyf(j) / t.grid.spacing(i - 1));
                nl += 1;
            }
            if j + 1 < nyn {
                links[nl] = (id(i, j + 1), t.tau * t.grid.control_x(i) / dy);
                nl += 1;
            }
            if j > 0 {
                links[nl] = (id(i, j - 1), t.tau * t.grid.control_x(i) / dy);
                nl += 1;
            }
            for &(nb, c) in links.iter().take(nl) {
                b += c * (s.deflection[k] - s.deflection[nb]);
                diag += c;
                push(rw, FIELDS * nb + 2, -c / ak, &mut vals);
            }
            push(rw, rw, diag / ak, &mut vals);
            push(rw, rp, -1.0, &mut vals);
            push(rw, rc, -1.0, &mut vals);
            res[rw] = b / ak;
            // --- contact row
            let g = (h_true[k] - t.min_film) / t.min_film;
            let (phi, da, db) = fb(s.contact[k], g, sys.smoothing);
            res[rc] = phi;
            push(rc, rc, da, &mut vals);
            push(rc, rw, db / t.min_film, &mut vals);
            col_h0[rc] = db / t.min_film;
            // --- load row
            row_load[rp] = ak / t.load;
            row_load[rc] = ak / t.load;
        }
    }
    let total: f64 = (0..n)
        .map(|k| t.area[k] * (s.pressure[k] + s.contact[k]))
        .sum();
    Linearised {
        residual: res,
        floor: floor_r,
        load_residual: total / t.load - 1.0,
        values: vals,
        pairs,
        approach_column: col_h0,
        load_row: row_load,
    }
}

impl std::fmt::Debug for Pattern {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Pattern")
            .field("entries", &self.entries)
            .finish_non_exhaustive()
    }
}

impl Pattern {
    /// The condensed system's pattern (2 unknowns per node, [`newton_step`]) from the full
    /// linearisation's entries; the same for every choice of eliminated unknowns, because both
    /// members of a pair map to one slot.
    fn new(lin: &Linearised, n_full: usize) -> Result<Pattern, WetError> {
        let sing = |e: String| WetError::Singular { reason: e };
        let n = n_full / FIELDS * 2;
        let kept: Vec<u32> = (0..lin.pairs.len())
            .filter(|&i| kept_row(lin.pairs[i].row))
            .map(|i| i as u32)
            .collect();
        let pairs: Vec<Pair<usize, usize>> = kept
            .iter()
            .map(|&i| {
                let p = lin.pairs[i as usize];
                Pair::new(condensed(p.row), condensed(p.col))
            })
            .collect();
        let (symbolic, _) = SymbolicSparseColMat::try_new_from_indices(n, n, &pairs)
            .map_err(|e| sing(format!("{e:?}")))?;
        let slots = crate::sparse::csc_slots(&symbolic, &pairs).map_err(sing)?;
        Ok(Pattern {
            values: vec![0.0; symbolic.row_idx().len()],
            solver: CheckedLu::new(symbolic).map_err(sing)?,
            slots,
            entries: lin.values.len(),
            kept,
        })
    }
}

/// The largest scaled residual of `sys` at `s` (the load balance included): the quantity
/// [`solve`] drives below its tolerance.
pub fn residual_norm(sys: &System, s: &FilmState) -> f64 {
    max_norm(&assemble(sys, s, false))
}

fn max_norm(lin: &Linearised) -> f64 {
    lin.residual
        .iter()
        .fold(lin.load_residual.abs(), |m, v| m.max(v.abs()))
}

/// Every scaled residual below the tolerance or its own round-off floor.
fn converged(lin: &Linearised, tol: f64) -> bool {
    lin.load_residual.abs() <= tol
        && lin
            .residual
            .iter()
            .zip(&lin.floor)
            .all(|(r, f)| r.abs() <= tol.max(*f))
}

/// Newton step (dx over the 4n unknowns, dH0) from a linearisation, by condensing each
/// node's two complementarity rows first (as FBNS-type solvers do; Woloszynski et al. 2015).
///
/// The cavitation row of node k involves only its (P, ϑ) pair and the contact row only its
/// (W, C) pair and H0: each row gives one member of its pair as an affine function of the
/// other, $\delta e = \gamma + \beta\,\delta u + \delta_0\,\delta H_0$, which is substituted
/// into the mass and bed rows. The eliminated member is the one whose Fischer–Burmeister
/// partial is ≥ 1/4 (ϑ, resp. C, when possible; the smoothed partials sum to at least
/// 2 − √2, so one of them always is). The condensed system has 2 unknowns per node (the
/// survivor of each pair; both members share a slot, so its pattern does not depend on the
/// choice) and the bordered H0 row and column; its LU is ≈ 3× cheaper than the full one's.
/// The step equals the full system's up to round-off (test `condensed_step_equals_full_step`).
#[allow(non_snake_case)]
fn newton_step(lin: &Linearised, pat: &mut Pattern) -> Result<(Vec<f64>, f64), WetError> {
    let sing = |e: String| WetError::Singular { reason: e };
    let n_full = lin.residual.len();
    if lin.values.len() != pat.entries {
        return Err(sing("Jacobian pattern changed between iterations".into()));
    }
    let nodes = n_full / FIELDS;
    // the complementarity rows' entries: [on the kept-slot partner, on itself] per pair
    let mut local = vec![[0.0f64; 2]; 2 * nodes];
    for (p, v) in lin.pairs.iter().zip(&lin.values) {
        if !kept_row(p.row) {
            let pair = condensed(p.row);
            if p.col == p.row {
                local[pair][1] += v;
            } else if p.col + 1 == p.row {
                local[pair][0] += v;
            } else {
                return Err(sing(format!(
                    "complementarity row {} has an entry in column {}",
                    p.row, p.col
                )));
            }
        }
    }
    // every unknown c as γ_c + m_c·y[slot c] + d_c·δH0 (kept: 0, 1, 0)
    let (mut g, mut m, mut d) = (vec![0.0; n_full], vec![1.0; n_full], vec![0.0; n_full]);
    for (pair, &[on_partner, on_self]) in local.iter().enumerate() {
        // the pair's complementarity row, its lower member (P or W) and upper (ϑ or C)
        let row = FIELDS * (pair / 2) + 2 * (pair % 2) + 1;
        let (lower, upper) = (row - 1, row);
        let (e, coef, other) = if on_self.abs() >= 0.25 {
            (upper, on_self, on_partner)
        } else {
            (lower, on_partner, on_self)
        };
        if !(coef.abs() > 0.0) {
            return Err(sing(format!("complementarity row {row} has no pivot")));
        }
        g[e] = -lin.residual[row] / coef;
        m[e] = -other / coef;
        d[e] = -lin.approach_column[row] / coef;
    }
    // the condensed rows: −F, the H0 column, and the values through the pattern's slots
    let n = 2 * nodes;
    let mut rhs = vec![0.0; n];
    let mut col = vec![0.0; n];
    for r in (0..n_full).filter(|&r| kept_row(r)) {
        rhs[condensed(r)] = -lin.residual[r];
        col[condensed(r)] = lin.approach_column[r];
    }
    pat.values.fill(0.0);
    for (&i, &slot) in pat.kept.iter().zip(&pat.slots) {
        let (p, v) = (lin.pairs[i as usize], lin.values[i as usize]);
        pat.values[slot as usize] += v * m[p.col];
        let r = condensed(p.row);
        rhs[r] -= v * g[p.col];
        col[r] += v * d[p.col];
    }
    // the load row: L'·y + e0·δH0 = −(load residual + Σ L γ)
    let mut L = vec![0.0; n];
    let (mut lres, mut e0) = (lin.load_residual, 0.0);
    for c in 0..n_full {
        let l = lin.load_row[c];
        if l != 0.0 {
            L[condensed(c)] += l * m[c];
            lres += l * g[c];
            e0 += l * d[c];
        }
    }
    let mut sol = Mat::from_fn(n, 2, |i, c| if c == 0 { rhs[i] } else { col[i] });
    pat.solver.solve(&pat.values, sol.as_mut()).map_err(sing)?;
    let cy: f64 = (0..n).map(|i| L[i] * sol[(i, 0)]).sum();
    let cz: f64 = (0..n).map(|i| L[i] * sol[(i, 1)]).sum::<f64>() - e0;
    if !(cz.abs() > 0.0 && cz.is_finite()) {
        return Err(sing(format!(
            "load balance insensitive to the approach (c·A⁻¹b = {cz:e})"
        )));
    }
    let dh0 = (lres + cy) / cz;
    let dx: Vec<f64> = (0..n_full)
        .map(|c| {
            let y = sol[(condensed(c), 0)] - sol[(condensed(c), 1)] * dh0;
            g[c] + m[c] * y + d[c] * dh0
        })
        .collect();
    if dx.iter().any(|v| !v.is_finite()) || !dh0.is_finite() {
        return Err(sing("non-finite Newton step".into()));
    }
    Ok((dx, dh0))
}

fn apply(s: &FilmState, dx: &[f64], dh0: f64, alpha: f64) -> FilmState {
    let mut out = s.clone();
    for k in 0..s.pressure.len() {
        out.pressure[k] += alpha * dx[FIELDS * k];
        out.cavity[k] += alpha * dx[FIELDS * k + 1];
        out.deflection[k] += alpha * dx[FIELDS * k + 2];
        out.contact[k] += alpha * dx[FIELDS * k + 3];
    }
    out.approach += alpha * dh0;
    out
}

/// Line-search step α at or below which a Newton iteration counts as stalled (skid's
/// choice, session 17: the stalled solves of the rough transients sit at α ≈ 1e-9 … 5e-4 with
/// the residual unchanged to four digits, while the slow but progressing phases of the
/// converging ones take α ≥ 1/128 within a few iterations).
pub const STALL_STEP: f64 = 1.0 / 1024.0;

/// Consecutive stalled iterations ([`STALL_STEP`]) after which [`solve_unless_stalled`] gives
/// up and returns [`WetError::NotConverged`] with `stalled: true` instead of spending its
/// whole budget (skid's choice, session 17). Used where the caller has somewhere else to
/// go: a time step (its other starts, the homotopy, the smoothing ladder, a halved step) and
/// the steady rough start's pavement continuation (a smaller increment, then the march).
/// Their stalled solves do not recover: `wet-roughness`'s 2 mm point at `ci` took 4.8 s with
/// the whole budget spent on its stalls and 2.3 s with this exit (docs/models/wet.md "A
/// conforming start and a stall exit"). The λ continuation and the pseudo-transient march
/// keep their whole budget ([`solve`]): the λ continuation's first stages progress at
/// α ≤ 1/1024 for several iterations and then converge (tests
/// `continuation_restarts_a_failed_first_stage`, `steady_power_balance_closes_under_refinement`
/// fail with the exit there).
pub const STALL_ITERATIONS: usize = 3;

/// The condensed Newton matrix of `sys` at `s` — the one every Newton iteration factorises
/// ([`newton_step`]: two unknowns per node, CSC with rows sorted) — and its values: the
/// linear-solver benches' test matrix (`benches/benches/wet.rs`).
pub fn condensed_matrix(
    sys: &System,
    s: &FilmState,
) -> Result<(SymbolicSparseColMat<usize>, Vec<f64>), WetError> {
    let lin = assemble(sys, s, true);
    let mut pat = Pattern::new(&lin, lin.residual.len())?;
    newton_step(&lin, &mut pat)?;
    Ok((pat.solver.pattern().clone(), pat.values))
}

/// Solve one system by semismooth Newton with an Armijo line search on ½‖F‖². `pattern` is
/// built on first use and reused. Stops with [`WetError::NotConverged`] when the budget is
/// spent.
pub fn solve(
    sys: &System,
    start: &FilmState,
    settings: &NewtonSettings,
    pattern: &mut Option<Pattern>,
    stage: &'static str,
    step: usize,
) -> Result<(FilmState, SolveReport), WetError> {
    solve_with(sys, start, settings, pattern, stage, step, false)
}

/// [`solve`] that stops early, `stalled: true`, after [`STALL_ITERATIONS`] consecutive line
/// searches ended at α ≤ [`STALL_STEP`]: for the solves of a time step and of the pavement
/// continuation, which have fallbacks.
pub fn solve_unless_stalled(
    sys: &System,
    start: &FilmState,
    settings: &NewtonSettings,
    pattern: &mut Option<Pattern>,
    stage: &'static str,
    step: usize,
) -> Result<(FilmState, SolveReport), WetError> {
    solve_with(sys, start, settings, pattern, stage, step, true)
}

fn solve_with(
    sys: &System,
    start: &FilmState,
    settings: &NewtonSettings,
    pattern: &mut Option<Pattern>,
    stage: &'static str,
    step: usize,
    stop_when_stalled: bool,
) -> Result<(FilmState, SolveReport), WetError> {
    let mut s = start.clone();
    let mut history = Vec::new();
    let mut lin = assemble(sys, &s, true);
    let mut stalled = 0;
    for it in 0..=settings.max_iterations {
        let r = max_norm(&lin);
        history.push(r);
        if converged(&lin, settings.tolerance) {
            return Ok((
                s,
                SolveReport {
                    iterations: it,
                    residual: r,
                    history,
                },
            ));
        }
        if it == settings.max_iterations || !r.is_finite() {
            break;
        }
        if pattern.is_none() {
            *pattern = Some(Pattern::new(&lin, lin.residual.len())?);
        }
        let (dx, dh0) = newton_step(&lin, pattern.as_mut().expect("built above"))?;
        let merit = |l: &Linearised| {
            0.5 * (l.residual.iter().map(|v| v * v).sum::<f64>() + l.load_residual.powi(2))
        };
        let f0 = merit(&lin);
        // Projected trials: with the film on, every trial's bed is lifted where its gap
        // would fall below h_min (`lift_over`), so the film terms never see a gap below
        // their floor, where they have no derivative and Newton loses its descent direction.
        // It replaced (session 8) a fraction-to-the-boundary rule that held α short of the
        // floor: that rule pinned any node approaching the floor (α shrinking ×0.1 per
        // iteration). Measured on the default scene at full: 1132 instead of 2325 Newton
        // iterations at the same tolerances, and at tight tolerances the same solution as
        // the guarded solve's to 3e-10 (docs/models/wet.md, session 8).
        let mut alpha: f64 = 1.0;
        let mut accepted = None;
        for _ in 0..30 {
            let mut trial = apply(&s, &dx, dh0, alpha);
            if sys.film_on {
                trial.lift_over(sys.film, sys.roughness);
            }
            let tl = assemble(sys, &trial, false);
            let f1 = merit(&tl);
            if f1.is_finite() && f1 <= (1.0 - 1e-4 * alpha) * f0 {
                accepted = Some(trial);
                break;
            }
            alpha *= 0.5;
        }
        // A semismooth merit may not decrease near a kink: take the smallest step tried
        // rather than stall (the next linearisation sees the new active set).
        s = accepted.unwrap_or_else(|| apply(&s, &dx, dh0, alpha));
        lin = assemble(sys, &s, true);
        stalled = if alpha <= STALL_STEP { stalled + 1 } else { 0 };
        if stop_when_stalled && stalled >= STALL_ITERATIONS {
            history.push(max_norm(&lin));
            break;
        }
    }
    let residual = *history.last().unwrap_or(&f64::NAN);
    Err(WetError::NotConverged {
        stage,
        step,
        lambda: sys.lambda,
        iterations: history.len().saturating_sub(1),
        residual,
        history,
        stalled: stop_when_stalled && stalled >= STALL_ITERATIONS,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wet::tire::{FaceConductance, TireFilm};

    /// Deterministic uniform numbers in [0, 1) (a 64-bit LCG; the tests need no quality).
    struct Lcg(u64);

    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((self.0 >> 11) as f64) / ((1u64 << 53) as f64)
        }
    }

    /// A small tire film (30 mph-ish, 1 mm of water) over a pavement of ±1.5 H_min white
    /// noise, and its Winkler dry-contact start.
    fn rough_start(
        cells: usize,
        cells_y: usize,
        scheme: FluxScheme,
        rng: &mut Lcg,
    ) -> (TireFilm, Vec<f64>, FilmState) {
        let mut p = crate::test_problems::tire_film(cells, 13.4, 1e-3);
        p.cells_y = cells_y;
        p.scheme = scheme;
        let t = TireFilm::new(&p).unwrap();
        let rough: Vec<f64> = (0..t.len())
            .map(|_| 3.0 * t.min_film * (rng.next() - 0.5))
            .collect();
        let s = FilmState::winkler_contact(&t, &rough);
        (t, rough, s)
    }

    /// A rough, partly cavitated, partly touching state on a 10 × 6 film: P > 0 at a fraction
    /// `pressured` of the nodes (ϑ ≲ 1e-3 there, up to 0.5 elsewhere), contact pressure at
    /// ≈ 30 %, the bed lifted by up to 2 H_min — away from every kink, so that derivatives and
    /// linear solves can be compared.
    fn touching_state(
        scheme: FluxScheme,
        pressured: f64,
        rng: &mut Lcg,
    ) -> (TireFilm, Vec<f64>, FilmState) {
        let (t, rough, mut s) = rough_start(10, 6, scheme, rng);
        for k in 0..t.len() {
            s.pressure[k] = if rng.next() < pressured {
                rng.next()
            } else {
                0.0
            };
            s.cavity[k] = if s.pressure[k] == 0.0 {
                0.5 * rng.next()
            } else {
                1e-3 * rng.next()
            };
            s.contact[k] = if rng.next() < 0.3 { rng.next() } else { 0.0 };
            s.deflection[k] += 2.0 * t.min_film * rng.next();
        }
        (t, rough, s)
    }

    /// The same film with another face conductance.
    /// `t` with face conductance `face`, and on a grid refined along x over a zone at
    /// X = −0.3 of width 0.15 (finest cell 0.3 of the mean, far cells ≈ 1.5 of it) if
    /// `graded`.
    fn with_face(t: &TireFilm, face: FaceConductance, graded: bool) -> TireFilm {
        let mut p = t.params.clone();
        p.face_conductance = face;
        if graded {
            p.grading = Some(crate::wet::GradingParams {
                centre: -0.3 * t.scales.a,
                width: 0.15 * t.scales.a,
                finest_ratio: 0.3,
            });
        }
        let g = TireFilm::new(&p).unwrap();
        assert_eq!(g.grid.is_uniform(), !graded);
        g
    }

    /// The graded-grid variants the residual tests run: every face conductance, uniform and
    /// graded.
    const FACES_AND_GRIDS: [(FaceConductance, bool); 4] = [
        (FaceConductance::Arithmetic, false),
        (FaceConductance::LinearGap, false),
        (FaceConductance::Arithmetic, true),
        (FaceConductance::LinearGap, true),
    ];

    /// The film `t` made turbulent ([`crate::wet::turbulence`], Blasius constants, laminar
    /// range none) with a water density that puts the geometric mean of the smallest and
    /// largest gap of `s` at Re = 1500, above where Hirs' k_x overtakes 12 (Re ≈ 980): the
    /// nodes then sit on both branches (laminar where Hirs' value is below 12, turbulent
    /// above) — asserted, so that the tests see both.
    fn turbulent(t: &TireFilm, rough: &[f64], s: &FilmState) -> TireFilm {
        let gaps = floored_gap(t, rough, s);
        let (lo, hi) = gaps
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(a, b), &h| (a.min(h), b.max(h)));
        let mean = (lo * hi).sqrt();
        let p = &t.params;
        let per_gap_at_unit_density = p.speed * t.scales.gap() / p.viscosity;
        let mut q = p.clone();
        q.turbulence = Some(crate::wet::turbulence::Turbulence::blasius(
            1500.0 / (mean * per_gap_at_unit_density),
        ));
        let tt = TireFilm::new(&q).unwrap();
        let lam = tt.lambda;
        let laminar = gaps
            .iter()
            .filter(|&&h| tt.conductance(h, lam, true).0 == h * h * h / lam)
            .count();
        assert!(
            laminar > 0 && laminar < gaps.len(),
            "{laminar} of {}",
            gaps.len()
        );
        tt
    }

    /// The steady system over `rough`, or a transient one (ΔT = 0.05) from `old` fluxes.
    fn test_system<'a>(t: &'a TireFilm, rough: &'a [f64], old: Option<&'a [f64]>) -> System<'a> {
        System {
            transient: old.map(|old_flux| Transient { old_flux, dt: 0.05 }),
            ..System::steady(t, rough)
        }
    }

    /// J·v from the assembled pairs, plus the H0 column times dh0.
    fn jv(lin: &Linearised, v: &[f64], dh0: f64) -> Vec<f64> {
        let mut out = vec![0.0; lin.residual.len()];
        for (p, val) in lin.pairs.iter().zip(&lin.values) {
            out[p.row] += val * v[p.col];
        }
        for (o, c) in out.iter_mut().zip(&lin.approach_column) {
            *o += c * dh0;
        }
        out
    }

    /// Discrete conservation: on an arbitrary (unconverged) rough, cavitated, touching state
    /// the mass residuals summed over the interior cells equal the global imbalance that
    /// [`mass_balance`] computes from the boundary face fluxes and the storage — the interior
    /// faces cancel — to round-off (1e-12 of the terms' magnitudes: a sum of O(10²) terms),
    /// both flux schemes, steady and transient. A non-conservative second-order form (the one
    /// used before session 4: (1.5, −2, 0.5) behind a first-order face) fails it by ½(q₀ − q₁)
    /// per row. The turbulent film's direction-dependent conductances
    /// ([`crate::wet::turbulence`]) keep it, and so does a graded grid along x (session 19:
    /// the finite-volume rows with each column's control volume and face distances).
    #[test]
    fn mass_residuals_telescope_to_the_global_balance() {
        for (scheme, transient, turbulent_film) in [
            (FluxScheme::Upwind, false, false),
            (FluxScheme::Upwind, true, false),
            (FluxScheme::Upwind2, false, false),
            (FluxScheme::Upwind2, true, false),
            (FluxScheme::Upwind, true, true),
            (FluxScheme::Upwind2, false, true),
        ] {
            let mut rng = Lcg(777);
            let (t, rough, mut s) = rough_start(12, 7, scheme, &mut rng);
            let n = t.len();
            for k in 0..n {
                s.pressure[k] = if rng.next() < 0.7 { rng.next() } else { 0.0 };
                s.cavity[k] = 0.6 * rng.next();
                s.deflection[k] += 2.0 * t.min_film * rng.next();
            }
            let t = if turbulent_film {
                turbulent(&t, &rough, &s)
            } else {
                t
            };
            for (face, graded) in FACES_AND_GRIDS {
                let t = with_face(&t, face, graded);
                let old: Vec<f64> = s.flux(&t, &rough).iter().map(|q| q * 0.9).collect();
                let sys = test_system(&t, &rough, transient.then_some(&old[..]));
                let lin = assemble(&sys, &s, false);
                let nxn = t.grid.shape().0;
                // each row times its control volume over its scale: the cell's imbalance
                let cell = |i: usize| t.grid.control_x(i) * t.grid.dy() / mass_scale(&t, i);
                let summed: f64 = (0..n)
                    .filter(|&k| t.interior(k % nxn, k / nxn))
                    .map(|k| lin.residual[FIELDS * k] * cell(k % nxn))
                    .sum::<f64>();
                let b = mass_balance(&sys, &s);
                let imbalance = b.inflow - b.couette_outflow - b.pressure_outflow - b.storage;
                let size = b.inflow.abs()
                    + b.couette_outflow.abs()
                    + b.pressure_outflow.abs()
                    + b.storage.abs();
                assert!(
                (summed - imbalance).abs() <= 1e-12 * size,
                "{scheme:?} {face:?} graded {graded} transient {transient}: residual sum {summed:e} vs balance {imbalance:e} (terms {size:e})"
            );
                // the state is not a solution: the balance is far from closed, so the identity
                // is not met trivially
                assert!(b.relative_error() > 1e-3, "{scheme:?}: {b:?}");
            }
        }
    }

    /// The conforming start of a time step ([`FilmState::conformed`]) keeps every gap of the
    /// footprint where the previous state had it: the bed moves with the pavement there, so
    /// $H_{new} = H_0 + S + W + \delta R - R_{new} = H_{old}$ to round-off (1e-12 of the gap
    /// scale: two additions of O(1) numbers); outside the footprint (χ = 0, the free rim)
    /// it is the lifted start ([`FilmState::lifted_over`]), so no gap starts below H_min.
    /// The previous state is lifted over its own pavement first, as an accepted state is.
    #[test]
    fn conformed_start_keeps_the_footprint_gaps() {
        let mut rng = Lcg(17);
        // the test problem's domain is the patch alone: take twice its inlet, so that the
        // grid has a rim ahead of the footprint
        let mut p = crate::test_problems::tire_film(12, 13.4, 1e-3);
        p.inlet *= 2.0;
        let t = TireFilm::new(&p).unwrap();
        let mut pavement = || -> Vec<f64> {
            (0..t.len())
                .map(|_| 3.0 * t.min_film * (rng.next() - 0.5))
                .collect()
        };
        let (r_old, r_new) = (pavement(), pavement());
        let mut s = FilmState::winkler_contact(&t, &r_old);
        for (k, w) in s.deflection.iter_mut().enumerate() {
            *w += 2.0 * t.min_film * ((k * 7919) % 13) as f64 / 13.0;
        }
        let s = s.lifted_over(&t, &r_old);
        let conformed = s.conformed(&t, &r_old, &r_new);
        let lifted = s.lifted_over(&t, &r_new);
        let (h_old, h_new, h_lifted) = (
            s.gap(&t, &r_old),
            conformed.gap(&t, &r_new),
            lifted.gap(&t, &r_new),
        );
        let (mut inside, mut outside) = (0, 0);
        for k in 0..t.len() {
            if t.footprint[k] > 0.0 {
                inside += 1;
                assert!(
                    (h_new[k] - h_old[k]).abs() < 1e-12,
                    "node {k}: {} vs {}",
                    h_new[k],
                    h_old[k]
                );
            } else {
                outside += 1;
                assert_eq!(conformed.deflection[k], lifted.deflection[k], "node {k}");
                assert!(h_lifted[k] >= t.min_film * (1.0 - 1e-12), "node {k}");
            }
        }
        assert!(
            inside > 0 && outside > 0,
            "{inside} footprint and {outside} rim nodes"
        );
        assert_eq!(conformed.pressure, s.pressure);
        assert_eq!(conformed.approach, s.approach);
    }

    /// The condensed Newton step ([`newton_step`]: the complementarity rows eliminated node by
    /// node, a 2n system) equals the full bordered system's step, solved densely with partial
    /// pivoting, to round-off (1e-9 of the step's size: both are direct solves of a system
    /// whose scaled condition number is ≲ 1e6), on rough, partly cavitated, partly touching
    /// states where both choices of eliminated unknown occur, steady and transient. A wrong
    /// sign or a dropped H0 term in the condensation moves the step by O(1).
    #[test]
    fn condensed_step_equals_full_step() {
        for (scheme, transient) in [(FluxScheme::Upwind, false), (FluxScheme::Upwind2, true)] {
            let mut rng = Lcg(4242);
            let (t, rough, s) = touching_state(scheme, 0.6, &mut rng);
            let old: Vec<f64> = s.flux(&t, &rough).iter().map(|q| q * 1.05).collect();
            let sys = test_system(&t, &rough, transient.then_some(&old[..]));
            let lin = assemble(&sys, &s, true);
            // both eliminations occur: P eliminated where ϑ's partial is small, and W where
            // C's is
            let small = |field: usize| {
                lin.pairs
                    .iter()
                    .zip(&lin.values)
                    .filter(|(p, v)| p.row == p.col && p.row % FIELDS == field && v.abs() < 0.25)
                    .count()
            };
            assert!(small(1) > 0 && small(3) > 0, "{} {}", small(1), small(3));
            let mut pattern = Pattern::new(&lin, lin.residual.len()).unwrap();
            let (dx, dh0) = newton_step(&lin, &mut pattern).unwrap();
            let nf = lin.residual.len();
            let mut a = Mat::<f64>::zeros(nf + 1, nf + 1);
            for (p, v) in lin.pairs.iter().zip(&lin.values) {
                a[(p.row, p.col)] += v;
            }
            let mut b = Mat::<f64>::zeros(nf + 1, 1);
            for i in 0..nf {
                a[(i, nf)] = lin.approach_column[i];
                a[(nf, i)] = lin.load_row[i];
                b[(i, 0)] = -lin.residual[i];
            }
            b[(nf, 0)] = -lin.load_residual;
            use faer::linalg::solvers::Solve;
            let full = a.partial_piv_lu().solve(&b);
            let size = (0..=nf).fold(0.0f64, |m, i| m.max(full[(i, 0)].abs()));
            let worst = (0..nf)
                .map(|i| (dx[i] - full[(i, 0)]).abs())
                .fold((dh0 - full[(nf, 0)]).abs(), f64::max);
            assert!(
                worst <= 1e-9 * size,
                "{scheme:?} transient {transient}: condensed vs full step differ by {worst:e} (size {size:e})"
            );
        }
    }

    /// The Jacobian (pairs, the H0 column and the load row) against central differences of
    /// the residual, on a rough, partly cavitated, partly touching state, steady and
    /// transient, both flux schemes, laminar and turbulent (Hirs' conductances, whose
    /// H-derivative carries d ln k/d ln Re), on uniform and graded grids.
    #[test]
    fn jacobian_matches_finite_differences() {
        for (scheme, transient, turbulent_film) in [
            (FluxScheme::Upwind, false, false),
            (FluxScheme::Upwind2, true, false),
            (FluxScheme::Upwind, false, true),
            (FluxScheme::Upwind2, true, true),
        ] {
            // deterministic pseudo-random fields
            let mut rng = Lcg(12345);
            let (t, rough, s) = touching_state(scheme, 0.7, &mut rng);
            let t = if turbulent_film {
                turbulent(&t, &rough, &s)
            } else {
                t
            };
            for (face, graded) in FACES_AND_GRIDS {
                let t = with_face(&t, face, graded);
                let n = t.len();
                let mut rnd = || rng.next();
                let old: Vec<f64> = s.flux(&t, &rough).iter().map(|q| q * 1.1).collect();
                let sys = test_system(&t, &rough, transient.then_some(&old[..]));
                let lin = assemble(&sys, &s, true);
                let v: Vec<f64> = (0..FIELDS * n).map(|_| rnd() - 0.5).collect();
                let dh0 = rnd() - 0.5;
                // scale each field's direction to its magnitude
                let scale = [1.0, 1e-3, t.min_film, 1.0];
                let v: Vec<f64> = v
                    .iter()
                    .enumerate()
                    .map(|(i, x)| x * scale[i % FIELDS])
                    .collect();
                let dh0 = dh0 * t.min_film;
                let analytic = jv(&lin, &v, dh0);
                let e = 1e-6;
                let plus = assemble(&sys, &apply(&s, &v, dh0, e), false);
                let minus = assemble(&sys, &apply(&s, &v, dh0, -e), false);
                let mut worst: f64 = 0.0;
                for (i, an) in analytic.iter().enumerate() {
                    let fd = (plus.residual[i] - minus.residual[i]) / (2.0 * e);
                    let d = (fd - an).abs() / (1.0 + fd.abs().max(an.abs()));
                    if d > worst {
                        worst = d;
                        if d > 1e-5 {
                            eprintln!(
                                "row {i} field {} node {}: fd {fd:e} analytic {:e}",
                                i % FIELDS,
                                i / FIELDS,
                                an
                            );
                        }
                    }
                }
                let load_fd = (plus.load_residual - minus.load_residual) / (2.0 * e);
                let load_an: f64 = lin.load_row.iter().zip(&v).map(|(a, b)| a * b).sum();
                assert!(
                    (load_fd - load_an).abs() < 1e-8,
                    "load row: {load_fd} vs {load_an}"
                );
                assert!(
                worst < 1e-5,
                "{scheme:?} {face:?} graded {graded} transient {transient} turbulent {turbulent_film}: worst {worst}"
            );
            }
        }
    }
}
