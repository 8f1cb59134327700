//! The spring-bed tire (dissertation §3.3.2, eqs. 3.11–3.20), distributed so that the
//! deflection does not depend on the grid.
//!
//! The dissertation gives one radial stiffness k and one interconnecting stiffness q
//! (eqs. 3.12, 3.14: both $(2.68\,P_{inf}\sqrt{L B} + 33.1)\cdot 10^4$ with P in MPa and L, B
//! in mm) and the nodal balance $k w_i + q\sum_{nb}(w_i - w_{nb}) = F_i$ (its printed
//! update formulas 3.19–3.21 have inconsistent signs; this balance is derived afresh).
//! A fixed k per node would make the bed stiffer as the grid is refined. Here k is the
//! stiffness of the whole patch, spread as a Winkler foundation of modulus
//! $k_a = k/(LB)$ (N/m³), and q acts as a shear layer of tension $t_s = q$ (N/m) — the
//! continuum $k_a w - t_s\nabla^2 w = p$ — discretised per node as
//! $k_a w_i\,\Delta A + t_s\sum_{nb}(w_i - w_{nb})\,\Delta A/\Delta^2 = p_i\,\Delta A$ with free
//! (zero-flux) edges. Uniform pressure then gives w = p/k_a exactly; the spreading length
//! is $\sqrt{t_s/k_a} = \sqrt{LB}$ for the dissertation's q = k.

use faer::prelude::Solve;
use faer::sparse::{SparseColMat, Triplet};
use faer::Mat;

use crate::SolverError;

/// Cells per direction of the dissertation's grid (§3.4.1.1: 100 × 100 elements).
pub const DISSERTATION_CELLS: f64 = 100.0;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpringBed {
    /// Foundation modulus k_a (N/m³).
    pub foundation: f64,
    /// Shear-layer tension t_s (N/m).
    pub tension: f64,
}

/// Eq. 3.12 (= eq. 3.14): $(2.68\,P_{inf}\sqrt{L B} + 33.1)\cdot 10^4$ N/m, P in MPa, L and B in mm.
pub fn dissertation_stiffness(inflation: f64, length: f64, width: f64) -> f64 {
    (2.68 * (inflation / 1e6) * (length * 1e3 * width * 1e3).sqrt() + 33.1) * 1e4
}

impl SpringBed {
    /// The dissertation's bed for a patch L × B at inflation P (Pa): k and q (eqs. 3.12,
    /// 3.14) split evenly over the nodes of its 100 × 100 grid (§3.4.1.1), so that the
    /// nodal balance $\tfrac kN w_i + \tfrac qN\sum(w_i - w_{nb}) = p_i\,LB/N$ becomes the
    /// continuum $k_a w - t_s\nabla^2 w = p$ with $k_a = k/(LB)$ and
    /// $t_s = q\,\Delta x_d\Delta y_d/(LB) = q/100^2$ (Δx_d, Δy_d the dissertation's cell;
    /// isotropic form). The spreading length $\sqrt{t_s/k_a} = \sqrt{LB}/100$ is one cell of
    /// the dissertation's grid, as in its discrete model, but fixed in metres here, so the
    /// deflection no longer depends on the grid.
    pub fn dissertation(inflation: f64, length: f64, width: f64) -> SpringBed {
        let k = dissertation_stiffness(inflation, length, width);
        let q = k; // eq. 3.14 = eq. 3.12
        SpringBed {
            foundation: k / (length * width),
            tension: q / DISSERTATION_CELLS.powi(2),
        }
    }

    /// Deflection (m) under node pressures `p` (Pa) on an `nx × ny`-node grid of spacings
    /// `dx`, `dy` (m), row-major. One sparse Cholesky solve.
    pub fn deflection(
        &self,
        nx: usize,
        ny: usize,
        dx: f64,
        dy: f64,
        p: &[f64],
    ) -> Result<Vec<f64>, SolverError> {
        if p.len() != nx * ny || nx < 1 || ny < 1 {
            return Err(SolverError::InsufficientData {
                what: "spring bed",
                message: format!("{} pressures for {nx}×{ny} nodes", p.len()),
            });
        }
        if !(self.foundation > 0.0 && self.tension >= 0.0) {
            return Err(SolverError::OutOfRange {
                parameter: "foundation",
                value: self.foundation,
                allowed: "k_a > 0 and t_s >= 0".into(),
            });
        }
        let n = nx * ny;
        let (cx, cy) = (self.tension / (dx * dx), self.tension / (dy * dy));
        let mut t = Vec::with_capacity(5 * n);
        let mut rhs = Mat::<f64>::zeros(n, 1);
        for j in 0..ny {
            for i in 0..nx {
                let k = j * nx + i;
                let mut diag = self.foundation;
                let mut link = |other: usize, c: f64, t: &mut Vec<Triplet<usize, usize, f64>>| {
                    diag += c;
                    t.push(Triplet::new(k, other, -c));
                };
                if i > 0 {
                    link(k - 1, cx, &mut t);
                }
                if i + 1 < nx {
                    link(k + 1, cx, &mut t);
                }
                if j > 0 {
                    link(k - nx, cy, &mut t);
                }
                if j + 1 < ny {
                    link(k + nx, cy, &mut t);
                }
                t.push(Triplet::new(k, k, diag));
                rhs[(k, 0)] = p[k];
            }
        }
        let a = SparseColMat::<usize, f64>::try_new_from_triplets(n, n, &t).map_err(|e| {
            SolverError::InsufficientData {
                what: "spring bed matrix",
                message: format!("{e:?}"),
            }
        })?;
        let llt = a
            .sp_cholesky(faer::Side::Lower)
            .map_err(|e| SolverError::InsufficientData {
                what: "spring bed matrix",
                message: format!("Cholesky failed: {e:?}"),
            })?;
        let x = llt.solve(&rhs);
        Ok((0..n).map(|k| x[(k, 0)]).collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dissertation_numbers() {
        // 25 psi, 180 × 80 mm: 2.68·0.172369·120 + 33.1 = 88.54 → 8.854e5 N/m
        let k = dissertation_stiffness(25.0 * crate::units::PSI, 0.18, 0.08);
        assert!((k - 8.8536e5).abs() < 1e2, "{k}");
    }
}
