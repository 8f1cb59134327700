//! Finite-difference Reynolds solver on a uniform node grid (dissertation eq. 3.10):
//! central diffusion with face-averaged ε, ε_{i±1/2} = (ε_i + ε_{i±1})/2; the wedge term
//! ∂H/∂X upwind (first order, as eq. 3.10) or central (second order); the squeeze term
//! given as a field ∂H/∂T (a prescribed approach, or backward Euler (H − H_old)/ΔT from the
//! caller). P = 0 (ambient) on the boundary. With the gap known, the system is
//! symmetric positive definite: one sparse Cholesky solve (`faer`).

use faer::prelude::Solve;
use faer::sparse::{SparseColMat, Triplet};
use faer::Mat;

use super::grading::Grading;
use crate::SolverError;

/// Discretisation of the wedge term.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Wedge {
    /// (H_i − H_{i−1})/ΔX, first order (dissertation eq. 3.10).
    Upwind,
    /// (H_{i+1} − H_{i−1})/(2ΔX), second order.
    Central,
}

/// A node grid over [x0, x1] × [y0, y1] (dimensionless), uniform across and uniform or
/// graded along x ([`Grading`]). `ny = 0` is the infinite-width (1-D) case: one row, no
/// flux across.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    pub nx: usize,
    pub ny: usize,
    pub x0: f64,
    pub x1: f64,
    pub y0: f64,
    pub y1: f64,
    /// Node spacing along x (uniform for the pads and the Reynolds checks; the tire film may
    /// cluster its cells, [`super::grading`]).
    pub grading: Grading,
}

impl Grid {
    /// The mean cell along x, (x1 − x0)/nx: every cell on a uniform grid; on a graded grid
    /// the pavement's travel per time step (Δt = Δx̄/V) and nothing else — per-cell
    /// quantities use [`Grid::spacing`] and [`Grid::control_x`].
    pub fn dx(&self) -> f64 {
        (self.x1 - self.x0) / self.nx as f64
    }
    /// Whether the cells along x are equal.
    pub fn is_uniform(&self) -> bool {
        self.grading == Grading::Uniform
    }
    /// An input error naming the grid's finest-cell ratio unless the grid is uniform, for
    /// the `solver` that has no graded form.
    pub fn require_uniform(&self, solver: &str) -> Result<(), SolverError> {
        match &self.grading {
            Grading::Uniform => Ok(()),
            Grading::Clustered(c) => Err(SolverError::OutOfRange {
                parameter: "grid.grading (finest ratio)",
                value: c.finest_ratio,
                allowed: format!("a uniform grid ({solver} has no graded form)"),
            }),
        }
    }
    /// The cell between nodes i and i + 1 along x.
    pub fn spacing(&self, i: usize) -> f64 {
        match &self.grading {
            Grading::Uniform => self.dx(),
            Grading::Clustered(c) => c.node(i + 1) - c.node(i),
        }
    }
    /// Width along x of node i's control volume, [x_{i−1/2}, x_{i+1/2}] with the faces
    /// half-way between nodes, clipped to the domain (half a cell on the end nodes).
    pub fn control_x(&self, i: usize) -> f64 {
        let lo = if i == 0 {
            0.0
        } else {
            0.5 * self.spacing(i - 1)
        };
        let hi = if i == self.nx {
            0.0
        } else {
            0.5 * self.spacing(i)
        };
        lo + hi
    }
    /// The cell index i and fraction a in [0, 1] with x = (1 − a) x_i + a x_{i+1}, clamped
    /// to the domain (for interpolation between grids).
    pub fn locate_x(&self, x: f64) -> (usize, f64) {
        let n = self.nx;
        match &self.grading {
            Grading::Uniform => {
                let u = ((x - self.x0) / self.dx()).clamp(0.0, n as f64);
                let i = (u.floor() as usize).min(n - 1);
                (i, u - i as f64)
            }
            Grading::Clustered(_) => {
                let x = x.clamp(self.x0, self.x1);
                // the last node at or before x
                let (mut lo, mut hi) = (0, n);
                while hi - lo > 1 {
                    let mid = (lo + hi) / 2;
                    if self.x(mid) <= x {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                let (a, b) = (self.x(lo), self.x(lo + 1));
                (lo, ((x - a) / (b - a)).clamp(0.0, 1.0))
            }
        }
    }
    pub fn dy(&self) -> f64 {
        if self.ny == 0 {
            1.0
        } else {
            (self.y1 - self.y0) / self.ny as f64
        }
    }
    /// Nodes per row and rows.
    pub fn shape(&self) -> (usize, usize) {
        (self.nx + 1, self.ny + 1)
    }
    /// Node i along x.
    pub fn x(&self, i: usize) -> f64 {
        match &self.grading {
            Grading::Uniform => self.x0 + i as f64 * self.dx(),
            Grading::Clustered(c) => c.node(i),
        }
    }
    pub fn y(&self, j: usize) -> f64 {
        if self.ny == 0 {
            0.5 * (self.y0 + self.y1)
        } else {
            self.y0 + j as f64 * self.dy()
        }
    }
    pub fn len(&self) -> usize {
        let (a, b) = self.shape();
        a * b
    }
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// One pressure solve.
#[derive(Debug, Clone)]
pub struct Problem<'a> {
    pub grid: Grid,
    /// Dimensionless gap H at the nodes, row-major.
    pub h: &'a [f64],
    /// ∂H/∂T at the nodes (squeeze term), or `None` for steady state.
    pub dh_dt: Option<&'a [f64]>,
    /// Multiplies the wedge term (1 for sliding at u_s, 0 for pure squeeze).
    pub wedge_factor: f64,
    pub lambda: f64,
    pub wedge: Wedge,
}

/// Solve for P (row-major, zero on the boundary).
pub fn solve(p: &Problem) -> Result<Vec<f64>, SolverError> {
    let g = &p.grid;
    let (nxn, nyn) = g.shape();
    if p.h.len() != nxn * nyn || g.nx < 2 || (g.ny == 1) {
        return Err(SolverError::InsufficientData {
            what: "Reynolds grid",
            message: format!("{}×{} nodes for {} gap values", nxn, nyn, p.h.len()),
        });
    }
    if let Some(&bad) = p.h.iter().find(|v| !(v.is_finite() && **v > 0.0)) {
        return Err(SolverError::OutOfRange {
            parameter: "film_thickness",
            value: bad,
            allowed: "> 0 everywhere in the film".into(),
        });
    }
    g.require_uniform("the rigid-gap Reynolds solve")?;
    let one_d = g.ny == 0;
    let (dx, dy) = (g.dx(), g.dy());
    let eps: Vec<f64> = p.h.iter().map(|h| h * h * h / p.lambda).collect();
    let id = |i: usize, j: usize| j * nxn + i;
    // unknown numbering over interior nodes
    let (j_lo, j_hi) = if one_d { (0, 0) } else { (1, nyn - 2) };
    let ni = nxn - 2;
    let unk = |i: usize, j: usize| -> Option<usize> {
        if i == 0 || i == nxn - 1 || (!one_d && (j == 0 || j == nyn - 1)) {
            None
        } else {
            Some((j - j_lo) * ni + (i - 1))
        }
    };
    let n = ni * (j_hi - j_lo + 1);
    let mut trip = Vec::with_capacity(5 * n);
    let mut rhs = Mat::<f64>::zeros(n, 1);
    for j in j_lo..=j_hi {
        for i in 1..nxn - 1 {
            let row = unk(i, j).expect("interior");
            let c = id(i, j);
            let mut diag = 0.0;
            let nb = |ii: usize,
                      jj: usize,
                      coef: f64,
                      diag: &mut f64,
                      trip: &mut Vec<Triplet<usize, usize, f64>>| {
                *diag += coef;
                if let Some(col) = unk(ii, jj) {
                    trip.push(Triplet::new(row, col, -coef));
                }
            };
            let cxm = 0.5 * (eps[c] + eps[id(i - 1, j)]) / (dx * dx);
            let cxp = 0.5 * (eps[c] + eps[id(i + 1, j)]) / (dx * dx);
            nb(i - 1, j, cxm, &mut diag, &mut trip);
            nb(i + 1, j, cxp, &mut diag, &mut trip);
            if !one_d {
                let cym = 0.5 * (eps[c] + eps[id(i, j - 1)]) / (dy * dy);
                let cyp = 0.5 * (eps[c] + eps[id(i, j + 1)]) / (dy * dy);
                nb(i, j - 1, cym, &mut diag, &mut trip);
                nb(i, j + 1, cyp, &mut diag, &mut trip);
            }
            trip.push(Triplet::new(row, row, diag));
            let wedge = match p.wedge {
                Wedge::Upwind => (p.h[c] - p.h[id(i - 1, j)]) / dx,
                Wedge::Central => (p.h[id(i + 1, j)] - p.h[id(i - 1, j)]) / (2.0 * dx),
            };
            let squeeze = p.dh_dt.map_or(0.0, |d| d[c]);
            rhs[(row, 0)] = -(p.wedge_factor * wedge + squeeze);
        }
    }
    let a = SparseColMat::<usize, f64>::try_new_from_triplets(n, n, &trip).map_err(|e| {
        SolverError::InsufficientData {
            what: "Reynolds matrix",
            message: format!("{e:?}"),
        }
    })?;
    let llt = a
        .sp_cholesky(faer::Side::Lower)
        .map_err(|e| SolverError::InsufficientData {
            what: "Reynolds matrix",
            message: format!("Cholesky failed: {e:?}"),
        })?;
    let x = llt.solve(&rhs);
    let mut out = vec![0.0; nxn * nyn];
    for j in 0..nyn {
        for i in 0..nxn {
            if let Some(k) = unk(i, j) {
                out[id(i, j)] = x[(k, 0)];
            }
        }
    }
    if let Some(bad) = out.iter().find(|v: &&f64| !v.is_finite()) {
        return Err(SolverError::InsufficientData {
            what: "Reynolds pressure",
            message: format!("non-finite pressure {bad}"),
        });
    }
    Ok(out)
}
