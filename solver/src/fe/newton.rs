//! Quasi-static time stepping with Newton–Raphson, a backtracking line search and automatic
//! step cut-back.
//!
//! Each step: a linear predictor from the last tangent,
//! $K_{ff}\,\delta u_f = -(r_f + K_{fp}\,\Delta u_p)$, then full Newton iterations
//! $K_{ff}\,\delta u_f = -r_f$ with the consistent tangent, each scaled by the largest
//! $\alpha \in \{1, \tfrac12, \dots\}$ that lowers $\lVert r\rVert$ (Armijo on the residual
//! norm) and keeps every element un-inverted. Converged when
//! $\lVert r_f\rVert_2 \le \text{tol}\cdot\max(\lVert f_{int}\rVert_2, \lVert f_{ext}\rVert_2)$.
//! A failed step is halved and retried up to `max_cutbacks` times; then the solve returns
//! [`FeError::NotConverged`] with the residual history.
//!
//! The sparse Cholesky (faer) reuses the symbolic factorisation built once with the model;
//! a tangent that is not positive definite (instability, or the non-symmetric parts of
//! later contact terms) falls back to sparse LU.
//!
//! Energy: external work by the trapezoidal rule in time,
//! $W_{ext} \mathrel{+}= \tfrac12 (R_n + R_{n+1})\cdot\Delta u_p + \tfrac12(f_n + f_{n+1})\cdot\Delta u$,
//! which converges at O(Δt²) to stored + dissipated energy.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, LltRef, SymbolicCholesky, SymmetricOrdering,
};
use faer::sparse::linalg::lu::{
    factorize_symbolic_lu, LuRef, LuSymbolicParams, NumericLu, SymbolicLu,
};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::{Pair, SparseColMatRef, SymbolicSparseColMat};
use faer::{Conj, Mat, Side};

use super::contact::SlipState;
use super::element::ElementState;
use super::error::FeError;
use super::model::{Assembly, ContactInput, DofKind, Model};

/// Newton and stepping controls.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FeNumerics {
    /// Relative force tolerance (default: 1e-9 — eight orders below the load, well under
    /// every check's bound).
    pub tolerance: f64,
    /// Newton iterations per step attempt (default: 25).
    pub max_iterations: usize,
    /// Step halvings before giving up (default: 10).
    pub max_cutbacks: usize,
    /// Backtracking line search on (default: true).
    pub line_search: bool,
    /// Carry displacements and contact multipliers along with a sliding periodic surface as
    /// the step's starting guess (default: true; only acts on periodic cells in contact).
    pub transport_predictor: bool,
}

impl Default for FeNumerics {
    fn default() -> Self {
        FeNumerics {
            tolerance: 1e-9,
            max_iterations: 25,
            max_cutbacks: 10,
            line_search: true,
            transport_predictor: true,
        }
    }
}

/// One converged step.
#[derive(Debug, Clone, PartialEq)]
pub struct StepRecord {
    pub time: f64,
    pub iterations: usize,
    /// Relative residual per iteration of the accepted attempt.
    pub history: Vec<f64>,
    /// Reaction force per group and direction (N).
    pub reactions: Vec<[f64; 3]>,
    /// Cumulative external work (J).
    pub external_work: f64,
    /// Cumulative internal work (J), trapezoidal at the Gauss points.
    pub internal_work: f64,
    /// Stored elastic energy (J).
    pub stored: f64,
    /// Viscous energy dissipated so far (J).
    pub dissipated: f64,
    /// Ogden–Roxburgh damage energy (J).
    pub mullins: f64,
    /// Energy dissipated by Coulomb friction at the contact so far (J; 0 frictionless).
    pub interface_dissipated: f64,
    /// Total contact force on the rubber (N), its active nodes, the largest penetration
    /// (m) and the Uzawa updates this step needed.
    pub contact_force: [f64; 3],
    pub contact_nodes: usize,
    pub max_penetration: f64,
    pub uzawa_updates: usize,
}

impl StepRecord {
    /// $W_{ext} - (\text{stored} + \text{dissipated} + \phi)$, relative to $W_{ext}$.
    pub fn energy_balance_error(&self) -> f64 {
        let e = self.external_work - (self.stored + self.dissipated + self.mullins);
        e / self.external_work.abs().max(f64::MIN_POSITIVE)
    }
}

/// The solution of a run.
#[derive(Debug, Clone)]
pub struct FeSolution {
    pub steps: Vec<StepRecord>,
    /// Final displacements, node-major (m).
    pub u: Vec<f64>,
    /// Final element states.
    pub states: Vec<ElementState>,
    /// Viscous dissipation per element (J).
    pub element_dissipated: Vec<f64>,
    /// Step attempts that were cut back.
    pub cutbacks: usize,
    /// Final contact gap φ (m) and force (N) per contact node.
    pub contact: Vec<(f64, f64)>,
    /// Final slip state per contact node (Coulomb friction; empty frictionless): its
    /// `traction` is the friction force on the rubber node (N).
    pub slip: Vec<SlipState>,
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// The sparse linear solver of the free equations: faer's supernodal Cholesky on the
/// lower triangle, with the symbolic analysis (ordering, elimination tree) done once per
/// model; sparse LU on the mirrored full matrix when the tangent is not positive definite.
/// The tangent's CSC values, the Cholesky factor's values and the factorisation's scratch
/// memory are allocated once and reused by every factorisation (the 3-D 40×40×10 block's
/// factor alone is 220 MB: allocating and first touching it every iteration cost ≈ 0.1 s).
pub struct LinearSolver<'m> {
    model: &'m Model,
    llt: SymbolicCholesky<usize>,
    lu: Option<FullLu>,
    lower_values: Vec<f64>,
    factor_values: Vec<f64>,
    scratch: MemBuffer,
}

impl std::fmt::Debug for LinearSolver<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LinearSolver")
            .field("equations", &self.model.equations)
            .field("factor_entries", &self.llt.len_val())
            .finish_non_exhaustive()
    }
}

/// The full (mirrored) pattern of the tangent for sparse LU — a tangent that is not positive
/// definite, or one with an antisymmetric part (slipping friction) — built on first use and
/// reused: the CSC structure, each lower-triangle value's two slots in it, the symbolic LU
/// (supernodal: on the 2-D sliding cell faer's automatic choice, simplicial, spent half of a
/// frictional run in the factorisation), the numeric LU's storage, values and scratch.
struct FullLu {
    symbolic: SymbolicSparseColMat<usize>,
    /// Per lower-triangle CSC value: its slots at (i, j) and (j, i) (equal on the diagonal).
    mirror: Vec<(u32, u32)>,
    lu: SymbolicLu<usize>,
    numeric: NumericLu<usize, f64>,
    values: Vec<f64>,
    scratch: MemBuffer,
}

impl FullLu {
    fn new(lower: faer::sparse::SymbolicSparseColMatRef<'_, usize>) -> Result<FullLu, String> {
        let n = lower.ncols();
        let mut pairs = Vec::new();
        for j in 0..n {
            for &i in lower.row_idx_of_col_raw(j) {
                pairs.push(Pair::new(i, j));
                pairs.push(Pair::new(j, i));
            }
        }
        let (symbolic, _) = SymbolicSparseColMat::try_new_from_indices(n, n, &pairs)
            .map_err(|e| format!("{e:?}"))?;
        let slots = crate::sparse::csc_slots(&symbolic, &pairs)?;
        let mirror = slots.chunks(2).map(|c| (c[0], c[1])).collect();
        let lu = factorize_symbolic_lu(
            symbolic.as_ref(),
            LuSymbolicParams {
                supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SUPERNODAL,
                ..Default::default()
            },
        )
        .map_err(|e| format!("{e:?}"))?;
        let par = faer::get_global_parallelism();
        let scratch = MemBuffer::new(
            lu.factorize_numeric_lu_scratch::<f64>(par, Default::default())
                .or(lu.solve_in_place_scratch::<f64>(1, par)),
        );
        Ok(FullLu {
            values: vec![0.0; symbolic.row_idx().len()],
            symbolic,
            mirror,
            lu,
            numeric: NumericLu::new(),
            scratch,
        })
    }

    /// The slot of entry (row, col) of the full pattern.
    fn slot(&self, row: usize, col: usize) -> Option<usize> {
        let start = self.symbolic.col_ptr()[col];
        let rows = &self.symbolic.row_idx()[start..self.symbolic.col_ptr()[col + 1]];
        rows.binary_search(&row).ok().map(|k| start + k)
    }
}

/// A numeric factorisation of one tangent.
#[derive(Debug)]
pub enum Factorization<'s> {
    /// Supernodal Cholesky factor values over the solver's symbolic structure.
    Cholesky(&'s SymbolicCholesky<usize>, &'s [f64]),
    /// Sparse LU of the full tangent.
    Lu(LuRef<'s, usize, f64>),
}

impl Factorization<'_> {
    /// Solve K x = b.
    pub fn solve(&self, b: &[f64]) -> Vec<f64> {
        let n = b.len();
        match self {
            Factorization::Cholesky(sym, values) => {
                let mut x = Mat::from_fn(n, 1, |i, _| b[i]);
                let par = faer::get_global_parallelism();
                let mut mem = MemBuffer::new(sym.solve_in_place_scratch::<f64>(1, par));
                LltRef::new(sym, values).solve_in_place_with_conj(
                    Conj::No,
                    x.as_mut(),
                    par,
                    MemStack::new(&mut mem),
                );
                (0..n).map(|i| x[(i, 0)]).collect()
            }
            Factorization::Lu(lu) => {
                let mut x = Mat::from_fn(n, 1, |i, _| b[i]);
                let par = faer::get_global_parallelism();
                let mut mem = MemBuffer::new(lu.symbolic().solve_in_place_scratch::<f64>(1, par));
                lu.solve_in_place_with_conj(Conj::No, x.as_mut(), par, MemStack::new(&mut mem));
                (0..n).map(|i| x[(i, 0)]).collect()
            }
        }
    }
}

impl<'m> LinearSolver<'m> {
    /// Symbolic analysis of the model's pattern, kept in the model's (nested-dissection)
    /// equation order.
    pub fn new(model: &'m Model) -> Result<Self, FeError> {
        // Two fill-reducing orderings, keep the one with the smaller factor: the model's
        // nested-dissection equation order (passed as the identity *custom* permutation —
        // faer's `Identity` ordering skips the conversion to the upper triangle that its
        // elimination tree needs), and faer's approximate minimum degree. Nested dissection
        // wins on 3-D blocks, AMD on thin 2-D strips.
        let n = model.equations;
        let identity = faer::perm::Perm::new_checked(
            (0..n).collect::<Vec<_>>().into_boxed_slice(),
            (0..n).collect::<Vec<_>>().into_boxed_slice(),
            n,
        );
        let analyse = |ord| {
            factorize_symbolic_cholesky(
                model.symbolic.as_ref(),
                Side::Lower,
                ord,
                Default::default(),
            )
            .map_err(|e| FeError::Singular {
                step: 0,
                iteration: 0,
                reason: format!("symbolic factorisation: {e:?}"),
            })
        };
        let nd = analyse(SymmetricOrdering::Custom(identity.as_ref()))?;
        let amd = analyse(SymmetricOrdering::Amd)?;
        let llt = if nd.len_val() <= amd.len_val() {
            nd
        } else {
            amd
        };
        let par = faer::get_global_parallelism();
        let scratch = MemBuffer::new(
            llt.factorize_numeric_llt_scratch::<f64>(par, Default::default())
                .or(llt.solve_in_place_scratch::<f64>(1, par)),
        );
        Ok(LinearSolver {
            model,
            lower_values: vec![0.0; model.symbolic.row_idx().len()],
            factor_values: vec![0.0; llt.len_val()],
            llt,
            lu: None,
            scratch,
        })
    }

    /// Entries of the Cholesky factor (memory: 8 bytes each).
    pub fn factor_entries(&self) -> usize {
        self.llt.len_val()
    }

    /// Numeric factorisation of the tangent whose lower-triangle values (in the pattern's
    /// order) are `values`.
    pub fn factorize(
        &mut self,
        values: &[f64],
        step: usize,
        it: usize,
    ) -> Result<Factorization<'_>, FeError> {
        self.factorize_unsymmetric(values, &[], step, it)
    }

    /// Numeric factorisation of a tangent with the symmetric part `values` (lower
    /// triangle, the pattern's order) and the antisymmetric entries `skew` of
    /// [`Assembly::unsymmetric`] (slipping friction): sparse LU of the full matrix when
    /// `skew` is not empty, else as [`LinearSolver::factorize`].
    pub fn factorize_unsymmetric(
        &mut self,
        values: &[f64],
        skew: &[(usize, usize, f64)],
        step: usize,
        it: usize,
    ) -> Result<Factorization<'_>, FeError> {
        let sing = |reason: String| FeError::Singular {
            step,
            iteration: it,
            reason,
        };
        if values.len() != self.model.slots.len() {
            return Err(sing(format!(
                "{} tangent values for a pattern of {}",
                values.len(),
                self.model.slots.len()
            )));
        }
        crate::sparse::scatter(&self.model.slots, values, &mut self.lower_values);
        let lower = SparseColMatRef::new(self.model.symbolic.as_ref(), &self.lower_values);
        let par = faer::get_global_parallelism();
        if skew.is_empty()
            && self
                .llt
                .factorize_numeric_llt(
                    &mut self.factor_values,
                    lower,
                    Side::Lower,
                    Default::default(),
                    par,
                    MemStack::new(&mut self.scratch),
                    Default::default(),
                )
                .is_ok()
        {
            return Ok(Factorization::Cholesky(&self.llt, &self.factor_values));
        }
        // Not positive definite, or not symmetric: the full matrix and sparse LU.
        if self.lu.is_none() {
            self.lu = Some(FullLu::new(self.model.symbolic.as_ref()).map_err(sing)?);
        }
        let full = self.lu.as_mut().expect("built above");
        full.values.fill(0.0);
        for (&v, &(a, b)) in self.lower_values.iter().zip(&full.mirror) {
            full.values[a as usize] += v;
            if b != a {
                full.values[b as usize] += v;
            }
        }
        for &(r, c, a) in skew {
            let (Some(rc), Some(cr)) = (full.slot(r, c), full.slot(c, r)) else {
                return Err(sing(format!(
                    "antisymmetric entry ({r}, {c}) outside the tangent's pattern"
                )));
            };
            full.values[rc] += a;
            full.values[cr] -= a;
        }
        let matrix = SparseColMatRef::new(full.symbolic.as_ref(), &full.values);
        let lu = full
            .lu
            .factorize_numeric_lu(
                &mut full.numeric,
                matrix,
                par,
                MemStack::new(&mut full.scratch),
                Default::default(),
            )
            .map_err(|e| sing(format!("{e:?}")))?;
        Ok(Factorization::Lu(lu))
    }

    /// Factorise and solve; a non-finite solution is a singular tangent.
    fn solve(
        &mut self,
        a: &Assembly,
        b: &[f64],
        step: usize,
        it: usize,
    ) -> Result<Vec<f64>, FeError> {
        let x = self
            .factorize_unsymmetric(&a.values, &a.unsymmetric, step, it)?
            .solve(b);
        if x.iter().any(|v| !v.is_finite()) {
            return Err(FeError::Singular {
                step,
                iteration: it,
                reason: "the solution is not finite".into(),
            });
        }
        Ok(x)
    }
}

/// Apply a free-equation increment to full displacements (slaves follow masters).
fn apply(model: &Model, u: &mut [f64], du: &[f64], alpha: f64) {
    for (g, kind) in model.dofs.iter().enumerate() {
        if let DofKind::Free(eq) = kind {
            u[g] += alpha * du[*eq];
        }
    }
}

/// Run the model through the output `times` (s, increasing from 0).
pub fn solve(model: &Model, numerics: &FeNumerics, times: &[f64]) -> Result<FeSolution, FeError> {
    solve_observed(model, numerics, times, &mut |_| {})
}

/// [`solve`], handing the displacements of every output step to `observe`.
pub fn solve_observed(
    model: &Model,
    numerics: &FeNumerics,
    times: &[f64],
    observe: &mut dyn FnMut(&[f64]),
) -> Result<FeSolution, FeError> {
    let dim = model.dim;
    let n_groups = model
        .problem
        .dirichlet
        .iter()
        .map(|d| d.group + 1)
        .max()
        .unwrap_or(0);
    let mut linear = LinearSolver::new(model)?;
    let mut u = vec![0.0; model.dofs.len()];
    let mut states = model.initial_states();
    let mut t = 0.0;
    let mut steps = Vec::new();
    let mut w_ext = 0.0;
    let mut w_int = 0.0;
    let mut cutbacks_total = 0;
    let f0 = model.loads_at(0.0);
    let n_contact = model.problem.contact.as_ref().map_or(0, |c| c.nodes.len());
    let mut lambda = vec![0.0; n_contact];
    // Coulomb friction's history: every contact node starts at rest where it is.
    let mut slip: Vec<SlipState> = match &model.problem.contact {
        Some(c) if c.coulomb.is_some() => c
            .nodes
            .iter()
            .map(|&n| c.rest_state(model.problem.mesh.nodes[n], dim, 0.0))
            .collect(),
        _ => Vec::new(),
    };
    let mut interface_dissipated = 0.0;
    let mut last = model.assemble_with(
        &u,
        &states,
        0.0,
        false,
        None,
        &f0,
        Some(ContactInput {
            multipliers: &lambda,
            slip: &slip,
            time: 0.0,
            load_time: Some(0.0),
        }),
    )?;
    // The work integrals start at the undeformed, unloaded state, where equilibrium makes
    // every force zero. The initial assembly's contact force is the penalty of a set-up
    // overlap (a sliding cell starts with the lattice 1e-3 R into the rubber so that contact
    // holds the plate from the first step) at zero multipliers — not an equilibrium force:
    // counted as the trapezoid's first point it added 1.2e-4 J of external work to the first
    // press step of `fe-sliding-2d` (4.7e-4 of the whole run's work; session 5).
    last.contact_force.iter_mut().for_each(|c| *c = 0.0);
    let mut f_prev = f0;
    let mut element_dissipated = vec![0.0; states.len()];
    for (k, &target) in times.iter().enumerate() {
        let mut dt = target - t;
        let mut cutbacks = 0;
        while t < target - 1e-14 * target.abs().max(1.0) {
            let t_new = (t + dt).min(target);
            let h = t_new - t;
            match step(
                model,
                numerics,
                &mut linear,
                &u,
                &states,
                (&lambda, &slip),
                t,
                h,
                k,
            ) {
                Ok((u_new, a, history, lambda_new, updates)) => {
                    let up_old = model.prescribed_at(t);
                    let up_new = model.prescribed_at(t_new);
                    let f_new = model.loads_at(t_new);
                    for (g, kind) in model.dofs.iter().enumerate() {
                        if let DofKind::Prescribed(_) = kind {
                            w_ext +=
                                0.5 * (last.internal[g] + a.internal[g]) * (up_new[g] - up_old[g]);
                        } else {
                            w_ext += 0.5 * (f_prev[g] + f_new[g]) * (u_new[g] - u[g]);
                        }
                        if let (DofKind::Free(_), false) = (kind, a.pressure_force.is_empty()) {
                            // Work of the follower pressure (trapezoidal, as the contact's).
                            w_ext += 0.5
                                * (last.pressure_force.get(g).copied().unwrap_or(0.0)
                                    + a.pressure_force[g])
                                * (u_new[g] - u[g]);
                        }
                        if !a.contact_force.is_empty() {
                            // Work of the rigid surface's push on the rubber.
                            w_ext += 0.5
                                * (last.contact_force.get(g).copied().unwrap_or(0.0)
                                    + a.contact_force[g])
                                * (u_new[g] - u[g]);
                        }
                    }
                    lambda = lambda_new;
                    if !slip.is_empty() {
                        slip.clone_from(&a.slip);
                        interface_dissipated += a.interface_dissipated;
                    }
                    w_int += a.work;
                    u = u_new;
                    t = t_new;
                    f_prev = f_new;
                    states = a.states.clone();
                    element_dissipated = a.element_dissipated.clone();
                    if t >= target - 1e-14 * target.abs().max(1.0) {
                        let mut reactions = vec![[0.0; 3]; n_groups];
                        for d in &model.problem.dirichlet {
                            reactions[d.group][d.dof] += a.internal[d.node * dim + d.dof];
                        }
                        observe(&u);
                        let mut contact_force = [0.0; 3];
                        for (g, f) in a.contact_force.iter().enumerate() {
                            contact_force[g % dim] += f;
                        }
                        let active = a.contact.iter().filter(|c| c.1 > 0.0).count();
                        let pen = a.max_penetration();
                        steps.push(StepRecord {
                            contact_force,
                            contact_nodes: active,
                            max_penetration: pen,
                            uzawa_updates: updates,
                            time: t,
                            iterations: history.len(),
                            history,
                            reactions,
                            external_work: w_ext,
                            internal_work: w_int,
                            stored: a.stored,
                            dissipated: a.dissipated,
                            mullins: a.mullins,
                            interface_dissipated,
                        });
                    }
                    last = a;
                }
                Err(err) => {
                    cutbacks += 1;
                    cutbacks_total += 1;
                    if cutbacks > numerics.max_cutbacks {
                        return Err(match err {
                            FeError::NotConverged {
                                history, residual, ..
                            } => FeError::NotConverged {
                                step: k,
                                time: t_new,
                                dt: h,
                                cutbacks: cutbacks - 1,
                                residual,
                                history,
                            },
                            FeError::Inverted { .. } => FeError::NotConverged {
                                step: k,
                                time: t_new,
                                dt: h,
                                cutbacks: cutbacks - 1,
                                residual: f64::INFINITY,
                                history: Vec::new(),
                            },
                            other => other,
                        });
                    }
                    dt = h / 2.0;
                }
            }
        }
    }
    Ok(FeSolution {
        steps,
        u,
        states,
        element_dissipated,
        cutbacks: cutbacks_total,
        contact: last.contact,
        slip,
    })
}

/// One step attempt from (u, states) at time t over h: Newton with the contact
/// multipliers held, then Uzawa updates until the largest penetration is below the
/// contact tolerance.
#[allow(clippy::too_many_arguments, clippy::type_complexity)]
fn step(
    model: &Model,
    numerics: &FeNumerics,
    linear: &mut LinearSolver,
    u0: &[f64],
    states: &[ElementState],
    (lambda0, slip): (&[f64], &[SlipState]),
    t: f64,
    h: f64,
    k: usize,
) -> Result<(Vec<f64>, Assembly, Vec<f64>, Vec<f64>, usize), FeError> {
    let up_old = model.prescribed_at(t);
    let up_new = model.prescribed_at(t + h);
    let du_p: Vec<f64> = up_new.iter().zip(&up_old).map(|(a, b)| a - b).collect();
    let f_ext = model.loads_at(t + h);
    let mut lambda = lambda0.to_vec();
    // Predictor: tangent at the old state, the step's time increment for the rates; the
    // loads (nodal and follower pressures alike) at the step's end.
    let a0 = model.assemble_with(
        u0,
        states,
        h,
        true,
        Some(&du_p),
        &f_ext,
        Some(ContactInput {
            multipliers: &lambda,
            slip,
            time: t,
            load_time: Some(t + h),
        }),
    )?;
    let rhs: Vec<f64> = a0
        .residual
        .iter()
        .zip(&a0.coupling)
        .map(|(r, c)| -(r + c))
        .collect();
    let du = linear.solve(&a0, &rhs, k, 0)?;
    let mut u = u0.to_vec();
    for (g, kind) in model.dofs.iter().enumerate() {
        if let DofKind::Prescribed(_) = kind {
            u[g] = up_new[g];
        }
    }
    apply(model, &mut u, &du, 1.0);
    // A periodic cell sliding over a periodic surface: the fields travel with the surface,
    // so carry displacements and multipliers along by the surface's step (a far better
    // start than the linear predictor once sliding is steady).
    if let (Some(c), true) = (&model.problem.contact, numerics.transport_predictor) {
        let ds = c.offset(t + h)[0] - c.offset(t)[0];
        if ds != 0.0 && !model.problem.periodic.is_empty() {
            let mesh = &model.problem.mesh;
            u = mesh.carry_along_x(u0, model.dim, ds);
            for (g, kind) in model.dofs.iter().enumerate() {
                if let DofKind::Prescribed(_) = kind {
                    u[g] = up_new[g];
                }
            }
            // A material point on the periodic seam is two contact nodes (slave and master
            // copies) sharing one dof, each carrying part of its force: carry the point's
            // whole force (a smooth field, the same at both copies) and share it out again
            // — carried copy by copy, half a seam force landed on an interior node.
            let mut master: Vec<usize> = (0..mesh.nodes.len()).collect();
            for &(s, m) in &model.problem.periodic {
                master[s] = m;
            }
            let mut point = vec![0.0; mesh.nodes.len()];
            let mut copies = vec![0usize; mesh.nodes.len()];
            for (&n, l) in c.nodes.iter().zip(&lambda) {
                point[master[n]] += *l;
                copies[master[n]] += 1;
            }
            let field: Vec<f64> = (0..mesh.nodes.len()).map(|n| point[master[n]]).collect();
            let carried = mesh.carry_along_x(&field, 1, ds);
            lambda = c
                .nodes
                .iter()
                .map(|&n| carried[n] / copies[master[n]] as f64)
                .collect();
        }
    }
    let mut history = Vec::new();
    let max_updates = model.problem.contact.as_ref().map_or(0, |c| c.max_updates);
    let tol_pen = model
        .problem
        .contact
        .as_ref()
        .map_or(f64::INFINITY, |c| c.tolerance);
    let mut updates = 0;
    loop {
        let (u_c, a) = newton(
            model,
            numerics,
            linear,
            u,
            states,
            (&lambda, slip),
            &f_ext,
            t + h,
            h,
            k,
            &mut history,
        )?;
        u = u_c;
        let pen = a.max_penetration();
        let lambda_new: Vec<f64> = a.contact.iter().map(|c| c.1).collect();
        if pen <= tol_pen || a.contact.is_empty() {
            return Ok((u, a, history, lambda_new, updates));
        }
        if updates >= max_updates {
            return Err(FeError::NotConverged {
                step: k,
                time: t + h,
                dt: h,
                cutbacks: 0,
                residual: pen / tol_pen,
                history,
            });
        }
        lambda = lambda_new;
        updates += 1;
    }
}

/// Newton iterations at fixed contact multipliers from `u`.
#[allow(clippy::too_many_arguments)]
fn newton(
    model: &Model,
    numerics: &FeNumerics,
    linear: &mut LinearSolver,
    mut u: Vec<f64>,
    states: &[ElementState],
    (lambda, slip): (&[f64], &[SlipState]),
    f_ext: &[f64],
    time: f64,
    h: f64,
    k: usize,
    history: &mut Vec<f64>,
) -> Result<(Vec<f64>, Assembly), FeError> {
    let ci = ContactInput {
        multipliers: lambda,
        slip,
        time,
        load_time: Some(time),
    };
    let mut a = model.assemble_with(&u, states, h, true, None, f_ext, Some(ci))?;
    for it in 1..=numerics.max_iterations {
        let scale = norm(&a.internal)
            .max(norm(f_ext))
            .max(norm(&a.contact_force))
            .max(norm(&a.pressure_force))
            .max(f64::MIN_POSITIVE);
        let rel = norm(&a.residual) / scale;
        history.push(rel);
        if !rel.is_finite() {
            break;
        }
        // Round-off floor: F = I + ∇u is known to ε, i.e. nodal positions to ε·(element
        // size + |u|), so the residual cannot fall below about ε·max|K|·(h + |u|∞)·√n —
        // with a bulk modulus 10⁶ times the shear modulus that is above 1e-12 of the load.
        let k_max = a.values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let u_max = u.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let floor = 8.0
            * f64::EPSILON
            * k_max
            * (model.element_size + u_max)
            * (model.equations as f64).sqrt()
            / scale;
        if rel <= numerics.tolerance.max(floor) {
            return Ok((u, a));
        }
        let rhs: Vec<f64> = a.residual.iter().map(|r| -r).collect();
        let du = linear.solve(&a, &rhs, k, it)?;
        let r0 = norm(&a.residual);
        let mut alpha = 1.0;
        let mut accepted = None;
        for _ in 0..if numerics.line_search { 8 } else { 1 } {
            let mut trial = u.clone();
            apply(model, &mut trial, &du, alpha);
            if let Ok(at) = model.assemble_with(&trial, states, h, true, None, f_ext, Some(ci)) {
                let r1 = norm(&at.residual);
                if !numerics.line_search
                    || r1 <= (1.0 - 1e-4 * alpha) * r0
                    || r1 <= numerics.tolerance * scale
                {
                    accepted = Some((trial, at));
                    break;
                }
            }
            alpha *= 0.5;
        }
        match accepted {
            Some((trial, at)) => {
                u = trial;
                a = at;
            }
            None => break,
        }
    }
    let residual = history.last().copied().unwrap_or(f64::INFINITY);
    Err(FeError::NotConverged {
        step: k,
        time,
        dt: h,
        cutbacks: 0,
        residual,
        history: history.clone(),
    })
}
#[cfg(test)]
mod tests {
    use super::*;
    use crate::fe::test_problems::stretched_block;
    use crate::fe::{Amplitude, Kind, Law};

    fn law() -> Law {
        Law::hyperelastic(0.5e6, 0.1e6, 1e3 * 1.2e6)
    }

    /// Compression to λ = 0.25 asked in one step: the predictor overshoots, the step is cut
    /// back and the run still ends at the requested state with the closed-form stress
    /// (to the O(σ/K) = 1e-3 compressibility of K = 10³μ, bounded at 1e-2).
    #[test]
    fn large_step_is_cut_back_and_recovers() {
        let l: f64 = 0.25;
        let p = stretched_block(
            Kind::Hex8,
            1,
            law(),
            l,
            &[0],
            Amplitude::Ramp { duration: 1.0 },
        );
        let model = Model::new(p).unwrap();
        let sol = solve(
            &model,
            &FeNumerics {
                max_iterations: 4,
                ..Default::default()
            },
            &[1.0],
        )
        .unwrap();
        assert!(sol.cutbacks > 0, "expected a cut-back");
        let exact = 2.0 * (l - l.powi(-2)) * (0.5e6 + 0.1e6 / l);
        let got = sol.steps[0].reactions[0][0];
        assert!(((got - exact) / exact).abs() < 1e-2, "{got} vs {exact}");
    }

    /// A solve that cannot converge returns the typed error with its history, no panic.
    #[test]
    fn failure_is_a_typed_error_with_history() {
        let p = stretched_block(
            Kind::Hex8,
            1,
            law(),
            2.5,
            &[0],
            Amplitude::Ramp { duration: 1.0 },
        );
        let model = Model::new(p).unwrap();
        let numerics = FeNumerics {
            tolerance: 1e-300,
            max_iterations: 2,
            max_cutbacks: 2,
            line_search: true,
            transport_predictor: true,
        };
        match solve(&model, &numerics, &[1.0]) {
            Err(FeError::NotConverged {
                history, cutbacks, ..
            }) => {
                assert_eq!(cutbacks, 2);
                assert!(!history.is_empty() && history.iter().all(|r| r.is_finite()));
            }
            other => panic!("expected NotConverged, got {other:?}"),
        }
    }
}
