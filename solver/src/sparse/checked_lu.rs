//! A sparse LU solve that takes the fast restricted-pivoting factorisation
//! ([`super::symmetric_lu`]) when it is accurate and faer's partial-pivoting LU when not.
//!
//! Every solve is checked by its normwise backward error (Rigal & Gaches 1967; Higham 2002,
//! *Accuracy and Stability of Numerical Algorithms*, 2nd ed., §7.1), per right-hand side,
//!
//! $$\omega = \frac{\lVert b - A x\rVert_\infty}{\lVert A\rVert_\infty \lVert x\rVert_\infty + \lVert b\rVert_\infty},$$
//!
//! the smallest relative perturbation of A and b that x solves exactly. A solve whose ω
//! exceeds [`BACKWARD_ERROR_TOLERANCE`] gets up to [`REFINEMENT_STEPS`] steps of iterative
//! refinement with the same factors (x ← x + A⁻¹(b − A x); Li & Demmel 2003, *ACM TOMS* 29,
//! 110, pair static pivoting with exactly this test); one that still fails, or a
//! factorisation that meets a zero pivot, is redone by partial pivoting.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::sparse::linalg::lu::{factorize_symbolic_lu, LuSymbolicParams, NumericLu, SymbolicLu};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat};
use faer::{Conj, Mat, MatMut, Par};

use super::symmetric_lu::SymmetricPatternLu;

/// Largest accepted normwise backward error ω of a solve (default: 1e-12 ≈ 4500 ε). faer's
/// partial-pivoting solves of the wet film's Jacobians measure ω of order 1e-16; the
/// restricted-pivoting factors of the same matrices agree with them to 1e-11 in x. The
/// bound leaves three orders for element growth and still makes a Newton step equal the
/// pivoted one far below every golden tolerance (≥ 1e-6 relative).
pub const BACKWARD_ERROR_TOLERANCE: f64 = 1e-12;

/// Refinement steps with the restricted-pivoting factors before falling back (default: 2;
/// each roughly squares a contraction that is small when the factors are usable).
pub const REFINEMENT_STEPS: usize = 2;

/// Which path produced a solve.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LuRoute {
    /// Restricted-pivoting factors, accepted at once.
    Restricted,
    /// Restricted-pivoting factors after iterative refinement.
    Refined,
    /// faer's partial-pivoting LU (after a pivot breakdown or a failed backward-error test).
    PartialPivoting,
}

/// How often each route was taken over the life of a [`CheckedLu`].
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct RouteCounts {
    pub restricted: usize,
    pub refined: usize,
    pub partial_pivoting: usize,
}

/// faer's partial-pivoting LU of the pattern, built on the first fallback.
struct Pivoting {
    symbolic: SymbolicLu<usize>,
    numeric: NumericLu<usize, f64>,
    scratch: MemBuffer,
}

/// A checked sparse solver for matrices of one pattern (CSC, rows sorted in each column).
pub struct CheckedLu {
    pattern: SymbolicSparseColMat<usize>,
    fast: SymmetricPatternLu,
    pivoting: Option<Pivoting>,
    pub counts: RouteCounts,
}

impl std::fmt::Debug for CheckedLu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CheckedLu")
            .field("fast", &self.fast)
            .field("pivoting_built", &self.pivoting.is_some())
            .field("counts", &self.counts)
            .finish()
    }
}

impl CheckedLu {
    pub fn new(pattern: SymbolicSparseColMat<usize>) -> Result<CheckedLu, String> {
        let fast = SymmetricPatternLu::new(pattern.as_ref())?;
        Ok(CheckedLu {
            pattern,
            fast,
            pivoting: None,
            counts: RouteCounts::default(),
        })
    }

    /// The pattern the solver was built for.
    pub fn pattern(&self) -> &SymbolicSparseColMat<usize> {
        &self.pattern
    }

    /// Overwrite the columns of `rhs` with A⁻¹ rhs for the matrix with CSC values `values`.
    /// An error says the matrix is singular to both factorisations.
    pub fn solve(&mut self, values: &[f64], mut rhs: MatMut<'_, f64>) -> Result<LuRoute, String> {
        let b = rhs.to_owned();
        if self.fast.factorize(values).is_ok() {
            self.fast.solve_in_place(rhs.as_mut());
            let mut refined = false;
            for step in 0..=REFINEMENT_STEPS {
                let (residual, omega) = self.backward_error(values, &b, rhs.as_ref());
                if omega <= BACKWARD_ERROR_TOLERANCE {
                    let route = if refined {
                        self.counts.refined += 1;
                        LuRoute::Refined
                    } else {
                        self.counts.restricted += 1;
                        LuRoute::Restricted
                    };
                    return Ok(route);
                }
                if step == REFINEMENT_STEPS || !omega.is_finite() {
                    break;
                }
                let mut d = residual;
                self.fast.solve_in_place(d.as_mut());
                rhs += &d;
                refined = true;
            }
        }
        rhs.copy_from(&b);
        self.solve_pivoting(values, rhs.as_mut())?;
        if !rhs.as_ref().is_all_finite() {
            return Err("the matrix is singular to partial pivoting (non-finite solve)".into());
        }
        self.counts.partial_pivoting += 1;
        Ok(LuRoute::PartialPivoting)
    }

    /// R = B − A X and the largest normwise backward error ω over the columns.
    fn backward_error(
        &self,
        values: &[f64],
        b: &Mat<f64>,
        x: faer::MatRef<'_, f64>,
    ) -> (Mat<f64>, f64) {
        let (col_ptr, rows) = (self.pattern.col_ptr(), self.pattern.row_idx());
        let n = self.pattern.nrows();
        let mut row_sum = vec![0.0f64; n];
        let mut r = b.clone();
        for j in 0..n {
            for slot in col_ptr[j]..col_ptr[j + 1] {
                let (i, a) = (rows[slot], values[slot]);
                row_sum[i] += a.abs();
                for c in 0..b.ncols() {
                    r[(i, c)] -= a * x[(j, c)];
                }
            }
        }
        let norm_a = row_sum.iter().fold(0.0f64, |m, v| m.max(*v));
        let omega = (0..b.ncols())
            .map(|c| {
                let rn = r.col(c).norm_max();
                let den = norm_a * x.col(c).norm_max() + b.col(c).norm_max();
                if rn == 0.0 {
                    0.0
                } else {
                    rn / den
                }
            })
            .fold(0.0f64, |m, w| {
                if w.is_nan() || m.is_nan() {
                    f64::NAN
                } else {
                    m.max(w)
                }
            });
        (r, omega)
    }

    fn solve_pivoting(&mut self, values: &[f64], rhs: MatMut<'_, f64>) -> Result<(), String> {
        if self.pivoting.is_none() {
            let symbolic = factorize_symbolic_lu(
                self.pattern.as_ref(),
                LuSymbolicParams {
                    supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SUPERNODAL,
                    ..Default::default()
                },
            )
            .map_err(|e| format!("{e:?}"))?;
            let scratch = MemBuffer::new(
                symbolic
                    .factorize_numeric_lu_scratch::<f64>(Par::Seq, Default::default())
                    .or(symbolic.solve_in_place_scratch::<f64>(rhs.ncols().max(2), Par::Seq)),
            );
            self.pivoting = Some(Pivoting {
                symbolic,
                numeric: NumericLu::new(),
                scratch,
            });
        }
        let p = self.pivoting.as_mut().expect("built above");
        let a = SparseColMatRef::new(self.pattern.as_ref(), values);
        let lu = p
            .symbolic
            .factorize_numeric_lu(
                &mut p.numeric,
                a,
                Par::Seq,
                MemStack::new(&mut p.scratch),
                Default::default(),
            )
            .map_err(|e| format!("{e:?}"))?;
        lu.solve_in_place_with_conj(Conj::No, rhs, Par::Seq, MemStack::new(&mut p.scratch));
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sparse::test_matrices::{grid_matrix, lcg, star};
    use faer::linalg::solvers::Solve;
    use faer::sparse::{Pair, SparseColMat};

    fn build(
        pairs: &[Pair<usize, usize>],
        vals: &[f64],
        n: usize,
    ) -> (CheckedLu, SparseColMat<usize, f64>) {
        let (sym, argsort) = SymbolicSparseColMat::try_new_from_indices(n, n, pairs).unwrap();
        let a = SparseColMat::new_from_argsort(sym.clone(), &argsort, vals).unwrap();
        (CheckedLu::new(sym).unwrap(), a)
    }

    /// Each route gives the dense partial-pivoting solution (to 1e-10 relative: the test
    /// matrices' condition numbers are ≲ 1e4), and the route is the one its matrix calls
    /// for: a diagonally strong grid operator is accepted at once (ω ≈ 2e-16); a star
    /// whose leaves, supernodes of their own, have pivots of 1e-8 against their partners'
    /// 1 is accepted after refinement (first ω ≈ 3e-10, then ≈ 1e-17); the same star with
    /// zero leaf pivots breaks the restricted factorisation and is solved by partial
    /// pivoting. The counts record each route once.
    #[test]
    fn every_route_solves_to_round_off() {
        let star_with_leaf_pivots = |d: f64| {
            let (pairs, mut vals, n) = star(40);
            for (p, v) in pairs.iter().zip(vals.iter_mut()) {
                if p.row == p.col && (1..=40).contains(&p.row) {
                    *v = d;
                }
            }
            (pairs, vals, n)
        };
        let cases = [
            (
                "strong diagonal",
                grid_matrix(24, 17, 6.0, 3),
                LuRoute::Restricted,
            ),
            (
                "small leaf pivots",
                star_with_leaf_pivots(1e-8),
                LuRoute::Refined,
            ),
            (
                "zero leaf pivots",
                star_with_leaf_pivots(0.0),
                LuRoute::PartialPivoting,
            ),
        ];
        for (name, (pairs, vals, n), expected) in cases {
            let (mut lu, a) = build(&pairs, &vals, n);
            let mut st = 5;
            let b = Mat::from_fn(n, 2, |_, _| lcg(&mut st));
            let mut x = b.clone();
            let route = lu.solve(a.val(), x.as_mut()).unwrap();
            assert_eq!(route, expected, "{name}");
            let expect = a.to_dense().partial_piv_lu().solve(&b);
            let err = (&x - &expect).norm_max() / expect.norm_max();
            assert!(err < 1e-10, "{name}: relative error {err:e}");
            let c = lu.counts;
            assert_eq!(
                c.restricted + c.refined + c.partial_pivoting,
                1,
                "{name}: {c:?}"
            );
        }
    }

    /// A singular matrix (a zero column) is an error from both factorisations, not a
    /// solution of infinities.
    #[test]
    fn a_singular_matrix_is_an_error() {
        let (pairs, mut vals, n) = grid_matrix(6, 5, 6.0, 11);
        for (p, v) in pairs.iter().zip(vals.iter_mut()) {
            if p.col == 5 {
                *v = 0.0;
            }
        }
        let (mut lu, a) = build(&pairs, &vals, n);
        let mut x = Mat::from_fn(n, 1, |i, _| i as f64);
        let out = lu.solve(a.val(), x.as_mut());
        assert!(out.is_err(), "a zero column solved: {out:?}");
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig { cases: 64, ..Default::default() })]
        /// Stress: random two-field grid operators (1–30 × 1–20 nodes, random entries in
        /// [−1, 1), diagonals of 0–8, a random share of them zeroed) are either solved with
        /// a normwise backward error ≤ 1e-12 — recomputed here from the matrix, whatever the
        /// route — or reported singular; never a silent inaccurate or non-finite solution.
        #[test]
        fn every_solve_is_backward_stable_or_an_error(
            nx in 1usize..30, ny in 1usize..20, diag in 0.0..8.0f64,
            zeroed in 0.0..1.0f64, seed in 0u64..1000,
        ) {
            let (pairs, mut vals, n) = grid_matrix(nx, ny, diag, seed);
            let mut st = seed ^ 0x5eed;
            for (p, v) in pairs.iter().zip(vals.iter_mut()) {
                if p.row == p.col && 0.5 * (lcg(&mut st) + 1.0) < zeroed {
                    *v = 0.0;
                }
            }
            let (mut lu, a) = build(&pairs, &vals, n);
            let b = Mat::from_fn(n, 2, |_, _| lcg(&mut st));
            let mut x = b.clone();
            match lu.solve(a.val(), x.as_mut()) {
                Ok(_) => {
                    let r = &b - &a * &x;
                    let dense = a.to_dense();
                    let norm_a = (0..n)
                        .map(|i| (0..n).map(|j| dense[(i, j)].abs()).sum::<f64>())
                        .fold(0.0f64, f64::max);
                    for c in 0..2 {
                        let omega = r.col(c).norm_max()
                            / (norm_a * x.col(c).norm_max() + b.col(c).norm_max());
                        proptest::prop_assert!(omega <= BACKWARD_ERROR_TOLERANCE, "ω = {omega:e}");
                    }
                }
                // a reported failure is allowed: these matrices may be (near) singular
                Err(e) => proptest::prop_assert!(!e.is_empty()),
            }
        }
    }
}
