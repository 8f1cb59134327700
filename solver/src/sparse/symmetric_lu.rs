//! Sparse LU of an unsymmetric matrix whose sparsity pattern is (made) symmetric, by the
//! multifrontal method with the pivots restricted to each supernode's fully summed block.
//!
//! faer's sparse LU pivots rows freely (partial pivoting over the whole column), so its
//! symbolic phase must allow for every row order: it orders the columns by COLAMD and bounds
//! the fill by the Cholesky factor of AᵀA (George & Ng 1987, *SIAM J. Sci. Stat. Comput.* 8,
//! 877). For the wet film's Jacobians — a 2-D grid with two unknowns per node, diagonally
//! strong — that bound is loose: on the 101² rough time step (20 402 unknowns) faer's numeric
//! LU takes 26.6 ms and this factorisation 7.2 ms (criterion `wet/film_lu_*`,
//! docs/performance.md). It takes the symmetric route for an unsymmetric matrix: the
//! pattern of A + Aᵀ is ordered by AMD and analysed by faer's supernodal symbolic Cholesky; the numeric phase is a
//! multifrontal LU on that assembly tree (Duff & Reid 1983, *ACM TOMS* 9, 302; Liu 1992, *SIAM
//! Review* 34, 82), so L and Uᵀ have the Cholesky factor's pattern. Each front is
//!
//! $$F = \begin{pmatrix} F_{11} & F_{12} \\ F_{21} & F_{22} \end{pmatrix}
//!     = \begin{pmatrix} L_{11} & 0 \\ L_{21} & I \end{pmatrix}
//!       \begin{pmatrix} U_{11} & U_{12} \\ 0 & S \end{pmatrix},\qquad
//!   S = F_{22} - L_{21} U_{12},$$
//!
//! with $F_{11}$ (the supernode's k fully summed columns) factorised by dense partial
//! pivoting among its own k rows, and the Schur complement S handed to the parent front.
//!
//! Pivoting is *restricted* (static across supernodes): a pivot that is small against its
//! column's entries outside the block is not delayed. Stability is therefore not guaranteed
//! the way partial pivoting's is; the factorisation reports a zero or non-finite pivot as
//! an error, and [`crate::sparse::checked_lu`] checks the backward error of every solve and
//! falls back to faer's partial-pivoting LU when it is not at round-off
//! (MUMPS-style static pivoting with a check; Li & Demmel 2003, *ACM TOMS* 29, 110, on the
//! backward-error test and iterative refinement for static pivoting).

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::lu::partial_pivoting::factor::{lu_in_place, lu_in_place_scratch};
use faer::linalg::matmul::matmul;
use faer::linalg::triangular_solve::{
    solve_lower_triangular_in_place, solve_unit_lower_triangular_in_place,
    solve_upper_triangular_in_place,
};
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, CholeskySymbolicParams, SymbolicCholeskyRaw, SymmetricOrdering,
};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::{Pair, SymbolicSparseColMat, SymbolicSparseColMatRef};
use faer::{Accum, MatMut, MatRef, Par, Side};

/// One supernode of the assembly tree: its columns `begin..end` (in the AMD order), the rows
/// below them (`pattern`, ascending), and where its factors live in the value arrays.
#[derive(Debug, Clone)]
struct Supernode {
    begin: usize,
    end: usize,
    pattern: Vec<usize>,
    /// Offset of the k × k block L₁₁\U₁₁ (column-major) in `lu11`; U₁₂ (k × r) and L₂₁ (r × k)
    /// sit at `k·r`-sized offsets in `u12` and `l21`.
    at11: usize,
    at12: usize,
    /// Entries of A assembled into this front: (position in the f × f front, CSC slot).
    assembly: std::ops::Range<usize>,
    /// Children whose Schur complements this front adds, each with the front positions of
    /// the child's pattern rows and those positions as runs of consecutive rows
    /// (child row, front row, length), so that the extend-add adds slices.
    children: Vec<Child>,
}

/// A child front: its supernode, the front positions of its pattern rows, and those as runs
/// (child row, front row, length).
type Child = (usize, Vec<u32>, Vec<(u32, u32, u32)>);

/// Numeric breakdown of [`SymmetricPatternLu::factorize`]: a supernode's fully summed block
/// had a zero (or non-finite) pivot, which restricted pivoting cannot move elsewhere.
#[derive(Debug, Clone, PartialEq)]
pub struct PivotBreakdown {
    /// Column (original numbering) whose pivot failed.
    pub column: usize,
    pub pivot: f64,
}

/// The symbolic analysis and the numeric factors of a matrix of one sparsity pattern.
pub struct SymmetricPatternLu {
    n: usize,
    /// AMD order: new index i is original index `fwd[i]`.
    fwd: Vec<usize>,
    nodes: Vec<Supernode>,
    /// (front position, CSC slot) pairs, grouped by supernode (`Supernode::assembly`).
    assembly: Vec<(u32, u32)>,
    lu11: Vec<f64>,
    u12: Vec<f64>,
    l21: Vec<f64>,
    /// The row order chosen within each supernode's block (forward: new row i of the block
    /// is its row `perm[begin + i]`).
    perm: Vec<usize>,
    scratch: MemBuffer,
    /// Front buffers reused across factorisations.
    pool: Vec<Vec<f64>>,
    factorized: bool,
}

impl std::fmt::Debug for SymmetricPatternLu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SymmetricPatternLu")
            .field("dim", &self.n)
            .field("supernodes", &self.nodes.len())
            .field("factor_entries", &self.factor_entries())
            .field("factorized", &self.factorized)
            .finish()
    }
}

impl SymmetricPatternLu {
    /// Analyse the pattern of a square CSC matrix (rows sorted within columns, as faer's
    /// symbolic matrices are): the AMD order of A + Aᵀ, its supernodes and assembly tree,
    /// and where every entry of A goes. Values are given later, in the CSC slot order of
    /// `a`'s own row indices.
    pub fn new(a: SymbolicSparseColMatRef<'_, usize>) -> Result<SymmetricPatternLu, String> {
        let n = a.nrows();
        if a.ncols() != n {
            return Err(format!("a {}×{} matrix is not square", n, a.ncols()));
        }
        let (col_ptr, row_idx) = (a.col_ptr(), a.row_idx());
        // the pattern of A + Aᵀ
        let mut pairs = Vec::with_capacity(2 * row_idx.len() + n);
        for j in 0..n {
            pairs.push(Pair::new(j, j));
            for &i in &row_idx[col_ptr[j]..col_ptr[j + 1]] {
                pairs.push(Pair::new(i, j));
                pairs.push(Pair::new(j, i));
            }
        }
        let (sym, _) = SymbolicSparseColMat::try_new_from_indices(n, n, &pairs)
            .map_err(|e| format!("{e:?}"))?;
        let chol = factorize_symbolic_cholesky(
            sym.as_ref(),
            Side::Lower,
            SymmetricOrdering::Amd,
            CholeskySymbolicParams {
                supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SUPERNODAL,
                ..Default::default()
            },
        )
        .map_err(|e| format!("{e:?}"))?;
        let perm = chol.perm().ok_or("no fill-reducing order")?;
        let (pf, pi) = perm.arrays();
        let (fwd, inv): (Vec<usize>, Vec<usize>) = (pf.to_vec(), pi.to_vec());
        let SymbolicCholeskyRaw::Supernodal(sn) = chol.raw() else {
            return Err("the symbolic Cholesky is not supernodal".into());
        };
        let ns = sn.n_supernodes();
        let mut of_column = vec![0usize; n];
        let mut nodes = Vec::with_capacity(ns);
        let (mut at11, mut at12) = (0, 0);
        for s in 0..ns {
            let (begin, end) = (sn.supernode_begin()[s], sn.supernode_end()[s]);
            let pattern = sn.supernode(s).pattern().to_vec();
            for c in of_column.iter_mut().take(end).skip(begin) {
                *c = s;
            }
            let k = end - begin;
            nodes.push(Supernode {
                begin,
                end,
                at11,
                at12,
                assembly: 0..0,
                children: Vec::new(),
                pattern,
            });
            at11 += k * k;
            at12 += k * nodes[s].pattern.len();
        }
        // front position of a (new) index within supernode s's index set
        let local = |node: &Supernode, idx: usize| -> Option<usize> {
            if (node.begin..node.end).contains(&idx) {
                Some(idx - node.begin)
            } else {
                node.pattern
                    .binary_search(&idx)
                    .ok()
                    .map(|p| node.end - node.begin + p)
            }
        };
        // every entry of A: its front is the supernode of its smaller (new) index
        let mut by_node: Vec<Vec<(u32, u32)>> = vec![Vec::new(); ns];
        for j in 0..n {
            for slot in col_ptr[j]..col_ptr[j + 1] {
                let (r, c) = (inv[row_idx[slot]], inv[j]);
                let s = of_column[r.min(c)];
                let node = &nodes[s];
                let f = node.end - node.begin + node.pattern.len();
                let (lr, lc) = (local(node, r), local(node, c));
                let (Some(lr), Some(lc)) = (lr, lc) else {
                    return Err(format!("entry ({r}, {c}) outside its front"));
                };
                by_node[s].push(((lr + lc * f) as u32, slot as u32));
            }
        }
        let mut assembly = Vec::with_capacity(row_idx.len());
        for (s, list) in by_node.into_iter().enumerate() {
            let start = assembly.len();
            assembly.extend(list);
            nodes[s].assembly = start..assembly.len();
        }
        // the assembly tree: a supernode's parent holds its first pattern row
        for c in 0..ns {
            let Some(&first) = nodes[c].pattern.first() else {
                continue;
            };
            let p = of_column[first];
            let rel: Option<Vec<u32>> = nodes[c]
                .pattern
                .iter()
                .map(|&i| local(&nodes[p], i).map(|x| x as u32))
                .collect();
            let rel = rel.ok_or_else(|| format!("supernode {c}'s rows not in its parent {p}"))?;
            if p <= c {
                return Err(format!("supernode {c}'s parent {p} precedes it"));
            }
            let mut runs: Vec<(u32, u32, u32)> = Vec::new();
            for (a, &ca) in rel.iter().enumerate() {
                match runs.last_mut() {
                    Some(run) if run.1 + run.2 == ca => run.2 += 1,
                    _ => runs.push((a as u32, ca, 1)),
                }
            }
            nodes[p].children.push((c, rel, runs));
        }
        let kmax = nodes.iter().map(|s| s.end - s.begin).max().unwrap_or(0);
        let scratch = MemBuffer::new(lu_in_place_scratch::<usize, f64>(
            kmax,
            kmax,
            Par::Seq,
            Default::default(),
        ));
        Ok(SymmetricPatternLu {
            n,
            fwd,
            nodes,
            assembly,
            lu11: vec![0.0; at11],
            u12: vec![0.0; at12],
            l21: vec![0.0; at12],
            perm: vec![0; n],
            scratch,
            pool: Vec::new(),
            factorized: false,
        })
    }

    /// Dimension of the matrix.
    pub fn dim(&self) -> usize {
        self.n
    }

    /// Entries of L and U together (diagonal blocks counted once).
    pub fn factor_entries(&self) -> usize {
        self.lu11.len() + self.u12.len() + self.l21.len()
    }

    #[allow(non_snake_case)]
    /// Factorise the matrix with CSC values `values` (the slot order of the pattern given to
    /// [`SymmetricPatternLu::new`]).
    pub fn factorize(&mut self, values: &[f64]) -> Result<(), PivotBreakdown> {
        self.factorized = false;
        let ns = self.nodes.len();
        // each front with a Schur complement stays whole until its parent adds it; spent
        // fronts go back to the pool (kept across factorisations)
        let mut updates: Vec<Option<Vec<f64>>> = vec![None; ns];
        let mut pool = std::mem::take(&mut self.pool);
        let mut rows = Vec::new();
        let mut perm_fwd = Vec::new();
        let mut perm_inv = Vec::new();
        for s in 0..ns {
            let node = &self.nodes[s];
            let k = node.end - node.begin;
            let r = node.pattern.len();
            let f = k + r;
            let mut front = pool.pop().unwrap_or_default();
            front.clear();
            front.resize(f * f, 0.0);
            for &(pos, slot) in &self.assembly[node.assembly.clone()] {
                front[pos as usize] += values[slot as usize];
            }
            for (c, rel, runs) in &node.children {
                let u = updates[*c]
                    .take()
                    .expect("a child's update is made before its parent");
                // the child's Schur complement: its front's trailing block
                let kc = self.nodes[*c].end - self.nodes[*c].begin;
                let fc = kc + rel.len();
                for (b, &cb) in rel.iter().enumerate() {
                    let col = &mut front[cb as usize * f..];
                    let ucol = &u[(kc + b) * fc + kc..(kc + b + 1) * fc];
                    for &(a, ca, len) in runs {
                        let (a, ca, len) = (a as usize, ca as usize, len as usize);
                        for (d, v) in col[ca..ca + len].iter_mut().zip(&ucol[a..a + len]) {
                            *d += v;
                        }
                    }
                }
                pool.push(u);
            }
            let mut F = MatMut::from_column_major_slice_mut(&mut front, f, f);
            let (mut f11, mut f12, mut f21, f22) = F.as_mut().split_at_mut(k, k);
            perm_fwd.resize(k, 0);
            perm_inv.resize(k, 0);
            lu_in_place(
                f11.as_mut(),
                &mut perm_fwd,
                &mut perm_inv,
                Par::Seq,
                MemStack::new(&mut self.scratch),
                Default::default(),
            );
            for i in 0..k {
                let p = f11[(i, i)];
                if !(p != 0.0 && p.is_finite()) {
                    return Err(PivotBreakdown {
                        column: self.fwd[node.begin + i],
                        pivot: p,
                    });
                }
            }
            // U₁₂ = L₁₁⁻¹ P F₁₂ (rows in the pivot order), L₂₁ = F₂₁ U₁₁⁻¹
            if r > 0 {
                rows.clear();
                rows.resize(k, 0.0);
                for j in 0..r {
                    for i in 0..k {
                        rows[i] = f12[(perm_fwd[i], j)];
                    }
                    for i in 0..k {
                        f12[(i, j)] = rows[i];
                    }
                }
                solve_unit_lower_triangular_in_place(f11.as_ref(), f12.as_mut(), Par::Seq);
                solve_lower_triangular_in_place(
                    f11.as_ref().transpose(),
                    f21.as_mut().transpose_mut(),
                    Par::Seq,
                );
                matmul(f22, Accum::Add, f21.as_ref(), f12.as_ref(), -1.0, Par::Seq);
            }
            let node = &self.nodes[s];
            self.perm[node.begin..node.end].copy_from_slice(&perm_fwd);
            let lu11 = &mut self.lu11[node.at11..node.at11 + k * k];
            for j in 0..k {
                lu11[j * k..(j + 1) * k].copy_from_slice(&front[j * f..j * f + k]);
            }
            if r > 0 {
                let u12 = &mut self.u12[node.at12..node.at12 + k * r];
                let l21 = &mut self.l21[node.at12..node.at12 + k * r];
                for j in 0..r {
                    u12[j * k..(j + 1) * k].copy_from_slice(&front[(k + j) * f..(k + j) * f + k]);
                }
                for j in 0..k {
                    l21[j * r..(j + 1) * r].copy_from_slice(&front[j * f + k..(j + 1) * f]);
                }
                updates[s] = Some(front);
            } else {
                pool.push(front);
            }
        }
        self.pool = pool;
        self.factorized = true;
        Ok(())
    }

    /// Overwrite the columns of `rhs` (n × m) with A⁻¹ rhs. Panics unless the last
    /// [`SymmetricPatternLu::factorize`] succeeded.
    #[allow(non_snake_case)]
    pub fn solve_in_place(&self, mut rhs: MatMut<'_, f64>) {
        assert!(self.factorized, "solve before a successful factorisation");
        let (n, m) = (self.n, rhs.ncols());
        assert_eq!(rhs.nrows(), n);
        // y = P b, column-major n × m
        let mut y = vec![0.0; n * m];
        for c in 0..m {
            for i in 0..n {
                y[i + c * n] = rhs[(self.fwd[i], c)];
            }
        }
        let kmax = self
            .nodes
            .iter()
            .map(|s| s.end - s.begin)
            .max()
            .unwrap_or(0);
        let rmax = self
            .nodes
            .iter()
            .map(|s| s.pattern.len())
            .max()
            .unwrap_or(0);
        let mut ys = vec![0.0; kmax * m];
        let mut yr = vec![0.0; rmax * m];
        let mut tmp = vec![0.0; kmax];
        for node in &self.nodes {
            let (k, r) = (node.end - node.begin, node.pattern.len());
            for c in 0..m {
                let col = &y[c * n..];
                for i in 0..k {
                    tmp[i] = col[node.begin + self.perm[node.begin + i]];
                }
                ys[c * k..(c + 1) * k].copy_from_slice(&tmp[..k]);
            }
            let L11 = MatRef::from_column_major_slice(&self.lu11[node.at11..][..k * k], k, k);
            let mut YS = MatMut::from_column_major_slice_mut(&mut ys[..k * m], k, m);
            solve_unit_lower_triangular_in_place(L11, YS.as_mut(), Par::Seq);
            if r > 0 {
                let L21 = MatRef::from_column_major_slice(&self.l21[node.at12..][..k * r], r, k);
                let mut YR = MatMut::from_column_major_slice_mut(&mut yr[..r * m], r, m);
                matmul(YR.as_mut(), Accum::Replace, L21, YS.as_ref(), 1.0, Par::Seq);
                for c in 0..m {
                    let col = &mut y[c * n..];
                    for (a, &i) in node.pattern.iter().enumerate() {
                        col[i] -= yr[a + c * r];
                    }
                }
            }
            for c in 0..m {
                y[c * n + node.begin..c * n + node.end].copy_from_slice(&ys[c * k..(c + 1) * k]);
            }
        }
        for node in self.nodes.iter().rev() {
            let (k, r) = (node.end - node.begin, node.pattern.len());
            for c in 0..m {
                ys[c * k..(c + 1) * k].copy_from_slice(&y[c * n + node.begin..c * n + node.end]);
            }
            let mut YS = MatMut::from_column_major_slice_mut(&mut ys[..k * m], k, m);
            if r > 0 {
                for c in 0..m {
                    let col = &y[c * n..];
                    for (a, &i) in node.pattern.iter().enumerate() {
                        yr[a + c * r] = col[i];
                    }
                }
                let U12 = MatRef::from_column_major_slice(&self.u12[node.at12..][..k * r], k, r);
                let YR = MatRef::from_column_major_slice(&yr[..r * m], r, m);
                matmul(YS.as_mut(), Accum::Add, U12, YR, -1.0, Par::Seq);
            }
            let U11 = MatRef::from_column_major_slice(&self.lu11[node.at11..][..k * k], k, k);
            solve_upper_triangular_in_place(U11, YS.as_mut(), Par::Seq);
            for c in 0..m {
                y[c * n + node.begin..c * n + node.end].copy_from_slice(&ys[c * k..(c + 1) * k]);
            }
        }
        for c in 0..m {
            for i in 0..n {
                rhs[(self.fwd[i], c)] = y[i + c * n];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sparse::test_matrices::{grid_matrix, lcg};
    use faer::linalg::solvers::Solve;
    use faer::Mat;

    /// A·x = b solved by the multifrontal LU equals faer's dense partial-pivoting solve of
    /// the same matrix to round-off (1e-10 relative: the test matrices are diagonally
    /// strong, condition numbers ≲ 1e2), for several right-hand sides at once, on grids
    /// whose assembly trees have many levels; and a second factorisation with other values
    /// reuses the analysis.
    #[test]
    fn the_multifrontal_solve_equals_a_dense_solve() {
        for (nx, ny, seed) in [(1, 1, 1), (3, 2, 2), (9, 7, 3), (24, 17, 4)] {
            let (pairs, vals, n) = grid_matrix(nx, ny, 6.0, seed);
            let (sym, argsort) = SymbolicSparseColMat::try_new_from_indices(n, n, &pairs).unwrap();
            let mut lu = SymmetricPatternLu::new(sym.as_ref()).unwrap();
            for pass in 0..2 {
                let scaled: Vec<f64> = vals.iter().map(|v| v * (1.0 + pass as f64)).collect();
                let a =
                    faer::sparse::SparseColMat::new_from_argsort(sym.clone(), &argsort, &scaled)
                        .unwrap();
                lu.factorize(a.val()).unwrap();
                let dense = a.to_dense();
                let mut st = 99 + seed;
                let b = Mat::from_fn(n, 3, |_, _| lcg(&mut st));
                let mut x = b.clone();
                lu.solve_in_place(x.as_mut());
                let expect = dense.partial_piv_lu().solve(&b);
                let err = (&x - &expect).norm_max() / expect.norm_max();
                assert!(err < 1e-10, "{nx}×{ny} pass {pass}: relative error {err:e}");
            }
        }
    }

    /// The pivots of a fully summed block are chosen by partial pivoting within the block:
    /// a matrix whose diagonal is zero and whose nodes' two unknowns couple strongly (8
    /// against random neighbours in [−1, 1)) factorises — each node's pair falls into one
    /// supernode — where an LU without any pivoting would divide by zero at once.
    #[test]
    fn pivots_move_within_a_supernode() {
        let (pairs, mut vals, n) = grid_matrix(5, 4, 0.0, 7);
        for (p, v) in pairs.iter().zip(vals.iter_mut()) {
            if p.row == p.col {
                *v = 0.0;
            } else if p.row / 2 == p.col / 2 {
                *v = 8.0;
            }
        }
        let (sym, argsort) = SymbolicSparseColMat::try_new_from_indices(n, n, &pairs).unwrap();
        let a = faer::sparse::SparseColMat::new_from_argsort(sym.clone(), &argsort, &vals).unwrap();
        let mut lu = SymmetricPatternLu::new(sym.as_ref()).unwrap();
        lu.factorize(a.val()).unwrap();
        let b = Mat::from_fn(n, 1, |i, _| 1.0 + i as f64);
        let mut x = b.clone();
        lu.solve_in_place(x.as_mut());
        let r = &b - a.to_dense() * &x;
        // round-off of an n = 40 solve of a well-conditioned matrix (pivots ≈ 8, entries ≤ 8)
        assert!(
            r.norm_max() < 1e-13 * b.norm_max(),
            "residual {:e}",
            r.norm_max()
        );
    }

    /// A singular matrix (a zero column) is reported as a pivot breakdown naming a column,
    /// not factorised into infinities.
    #[test]
    fn a_zero_column_is_a_breakdown() {
        let (pairs, mut vals, n) = grid_matrix(4, 3, 6.0, 11);
        for (p, v) in pairs.iter().zip(vals.iter_mut()) {
            if p.col == 5 {
                *v = 0.0;
            }
        }
        let (sym, argsort) = SymbolicSparseColMat::try_new_from_indices(n, n, &pairs).unwrap();
        let a = faer::sparse::SparseColMat::new_from_argsort(sym.clone(), &argsort, &vals).unwrap();
        let mut lu = SymmetricPatternLu::new(sym.as_ref()).unwrap();
        let e = lu.factorize(a.val()).unwrap_err();
        assert!(
            e.column < n && (e.pivot == 0.0 || !e.pivot.is_finite()),
            "{e:?}"
        );
    }
}
