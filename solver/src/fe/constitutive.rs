//! Finite-strain hyper-viscoelastic rubber with Mullins softening, at one material point.
//!
//! **Energy split** (Flory; the decoupled form ANSYS and the dissertation's eq. 1.9 use):
//! $\Psi = U(J) + \bar W(\bar C)$ with $\bar C = J^{-2/3}C$ and the Mooney–Rivlin isochoric
//! part (eq. 1.17)
//! $\bar W = C_{10}(\bar I_1 - 3) + C_{01}(\bar I_2 - 3)
//!        = C_{10}(I_1 I_3^{-1/3} - 3) + C_{01}(I_2 I_3^{-2/3} - 3)$.
//! The volumetric part $U(J) = \tfrac K2 (J-1)^2$ (ANSYS's $\tfrac1d(J-1)^2$ with $d = 2/K$) is
//! evaluated per element on the mean dilatation (see [`super::element`]), not here.
//!
//! **Stress and tangent from the invariants.** For $W(I_1, I_2, I_3)$,
//! $S = 2\,[W_1 I + W_2 (I_1 I - C) + W_3 I_3 C^{-1}]$ and
//!
//! $\mathbb C = 4\,[\sum_{ab} W_{ab}\, A_a \otimes A_b + W_2 (I\otimes I - \mathbb I) +
//! W_3 I_3 (C^{-1}\otimes C^{-1} - C^{-1}\odot C^{-1})]$ with $A_1 = I$, $A_2 = I_1 I - C$,
//! $A_3 = I_3 C^{-1}$ (Holzapfel 2000, *Nonlinear Solid Mechanics*, §6.2 and §6.6).
//!
//! **Viscoelasticity** (Simo 1987, *CMAME* 60:153; Holzapfel 1996, *IJNME* 39:3903): each Prony
//! branch $i$ (eq. 1.18) carries a non-equilibrium stress $Q_i$ driven by the isochoric
//! long-term stress, $\dot Q_i + Q_i/\tau_i = \beta_i \dot{\bar S}$ with
//! $\beta_i = E_i/E_\infty$ (the Mooney–Rivlin constants are the *long-term* response, see
//! [`crate::material`]). For a history piecewise linear in time the exact update is
//! $Q_i^{n+1} = e^{-x_i} Q_i^n + \beta_i\,\gamma(x_i)\,(\bar S^{n+1} - \bar S^n)$,
//! $x_i = \Delta t/\tau_i$, $\gamma(x) = (1 - e^{-x})/x$, so the algorithmic tangent is
//! $(1 + \sum_i \beta_i\gamma_i)\,\mathbb C_{iso}$. In the small-strain limit this is the
//! generalised Maxwell model exactly.
//!
//! **Mullins** (Ogden & Roxburgh 1999, *Proc. R. Soc. A* 455:2861; eq. 1.21): the equilibrium
//! isochoric stress is $\eta \bar S$ with
//! $\eta = 1 - \tfrac1r \operatorname{erf}\big((W_m - \bar W)/(m + \beta W_m)\big)$, $W_m$ the
//! largest $\bar W$ so far. Its pseudo-energy $\eta\bar W + \phi(\eta)$ with
//! $\phi'(\eta) = -\bar W$ has the closed form
//! $\phi = (1-\eta)W_m - (m+\beta W_m)\,(1 - e^{-z^2})/(r\sqrt\pi)$,
//! $z = (W_m - \bar W)/(m + \beta W_m)$ — Ogden and Roxburgh's energy dissipated on unloading.
//! The viscous branches are driven by the undamaged $\bar S$ (a modelling choice; the
//! dissertation's ANSYS set-up does not say how it combines the two).
//!
//! **Energy bookkeeping.** Each branch is given the quadratic energy
//! $\Psi_i = Q_i : Q_i / (4\beta_i\mu_\infty)$, exact for the small-strain Maxwell branch of
//! shear modulus $\beta_i\mu_\infty$; its dissipation over a step is the trapezoidal branch
//! work minus $\Delta\Psi_i$. Over a closed cycle $\Delta\Psi_i = 0$, so the dissipation per
//! cycle is exactly the hysteresis-loop area (§1.8.1.1); within a cycle the split between
//! stored and dissipated carries an O(strain) error at finite strain.
#![allow(non_snake_case)]

use nalgebra::{Matrix3, Matrix6, Vector6};

use super::tensor::{contract_stress, stress_voigt, PAIRS};
#[cfg(test)]
use super::tensor::{kron, tensor4};
use crate::material::{Material, OgdenRoxburgh};
use crate::SolverError;

/// One Prony branch in the FE law: $\beta_i = E_i/E_\infty$ and $\tau_i$ (s) at the analysis
/// temperature.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Branch {
    pub beta: f64,
    pub tau: f64,
}

/// The constitutive law of one material region.
#[derive(Debug, Clone, PartialEq)]
pub struct Law {
    /// Long-term Mooney–Rivlin constants (Pa).
    pub c10: f64,
    pub c01: f64,
    /// Bulk modulus K (Pa).
    pub bulk_modulus: f64,
    pub branches: Vec<Branch>,
    pub mullins: Option<OgdenRoxburgh>,
}

impl Law {
    /// The FE law of a resolved rubber at `temperature` (°C; `None` = the reference
    /// temperature): relaxation times scale by the WLF shift, $\tau_i(T) = a_T\tau_i$, since
    /// $E^*(\omega, T) = E^*(a_T\omega, T_{ref})$.
    pub fn from_material(m: &Material, temperature: Option<f64>) -> Result<Law, SolverError> {
        let a_t = match temperature {
            Some(t) => m.shift(t)?,
            None => 1.0,
        };
        Ok(Law {
            c10: m.mooney_rivlin.c10,
            c01: m.mooney_rivlin.c01,
            bulk_modulus: m.bulk_modulus,
            branches: m
                .prony
                .terms
                .iter()
                .map(|p| Branch {
                    beta: p.modulus / m.prony.e_inf,
                    tau: a_t * p.tau,
                })
                .collect(),
            mullins: m.mullins,
        })
    }

    /// A compressible neo-Hookean law (C01 = 0) of small-strain Young's modulus `youngs` (Pa)
    /// and Poisson ratio `poisson`: $C_{10} = \mu/2$, $\mu = E/(2(1+\nu))$,
    /// $K = E/(3(1-2\nu))$ — a stiff layer such as a tire belt.
    pub fn neo_hookean(youngs: f64, poisson: f64) -> Law {
        Law::hyperelastic(
            0.25 * youngs / (1.0 + poisson),
            0.0,
            youngs / (3.0 * (1.0 - 2.0 * poisson)),
        )
    }

    /// A purely hyperelastic Mooney–Rivlin law.
    pub fn hyperelastic(c10: f64, c01: f64, bulk_modulus: f64) -> Law {
        Law {
            c10,
            c01,
            bulk_modulus,
            branches: Vec::new(),
            mullins: None,
        }
    }

    /// Long-term shear modulus $\mu_\infty = 2(C_{10} + C_{01})$ (Pa).
    pub fn shear_modulus(&self) -> f64 {
        2.0 * (self.c10 + self.c01)
    }

    /// Instantaneous shear modulus $\mu_0 = \mu_\infty(1 + \sum\beta_i)$ (Pa).
    pub fn instantaneous_shear_modulus(&self) -> f64 {
        self.shear_modulus() * (1.0 + self.branches.iter().map(|b| b.beta).sum::<f64>())
    }

    /// Volumetric energy $U(J) = \tfrac K2 (J-1)^2$ and its first two derivatives, given
    /// $J - 1$ (passed directly to keep its relative precision).
    pub fn volumetric(&self, J_minus_1: f64) -> (f64, f64, f64) {
        let k = self.bulk_modulus;
        (0.5 * k * J_minus_1 * J_minus_1, k * J_minus_1, k)
    }

    /// A fresh (undeformed, unloaded) material-point state; its branch stresses (one
    /// [`Vector6`] per branch, zero) live in the element's flat store.
    pub fn initial_state(&self) -> PointState {
        PointState {
            s_iso: Vector6::zeros(),
            s_dev: Vector6::zeros(),
            e: Vector6::zeros(),
            w_max: 0.0,
            dissipated: 0.0,
            pressure: 0.0,
            dilatation: 0.0,
        }
    }
}

/// History of one material point at the last converged step.
#[derive(Debug, Clone, PartialEq)]
pub struct PointState {
    /// Undamaged isochoric long-term stress $\bar S$ (Voigt, Pa).
    pub s_iso: Vector6<f64>,
    /// Total deviatoric stress $\eta\bar S + \sum Q_i$ (Voigt, Pa).
    pub s_dev: Vector6<f64>,
    /// Green–Lagrange strain (Voigt stress layout: tensor components).
    pub e: Vector6<f64>,
    /// Largest isochoric energy so far $W_m$ (J/m³).
    pub w_max: f64,
    /// Viscous energy dissipated so far (J/m³ of reference volume).
    pub dissipated: f64,
    /// Point-wise volumetric stress U'(J) and J − 1 (only with
    /// [`super::element::Volumetric::PointWise`]).
    pub pressure: f64,
    pub dilatation: f64,
}

/// The response of a material point to a trial right Cauchy–Green tensor.
#[derive(Debug, Clone, PartialEq)]
pub struct PointResponse {
    /// Deviatoric second Piola–Kirchhoff stress $\eta\bar S + \sum Q_i$ (Pa).
    pub S: Matrix3<f64>,
    /// Its algorithmic tangent $2\,\partial S/\partial C$ (Voigt, Pa).
    pub D: Matrix6<f64>,
    /// The state if this step is accepted.
    pub state: PointState,
    /// Stored isochoric energy $\eta\bar W + \sum_i\Psi_i$ (J/m³).
    pub stored: f64,
    /// Ogden–Roxburgh damage energy $\phi(\eta)$ (J/m³).
    pub mullins_energy: f64,
    /// Isochoric work of this step, trapezoidal (J/m³).
    pub work: f64,
}

/// Invariant-based energy: value, gradient and Hessian in $(I_1, I_2, I_3)$.
struct Invariants {
    w: f64,
    d: [f64; 3],
    dd: [[f64; 3]; 3],
}

/// Mooney–Rivlin isochoric energy in the principal invariants of C.
fn mooney_rivlin(c10: f64, c01: f64, i1: f64, i2: f64, i3: f64) -> Invariants {
    let a = i3.powf(-1.0 / 3.0); // I3^{-1/3}
    let b = a * a; // I3^{-2/3}
    let w = c10 * (i1 * a - 3.0) + c01 * (i2 * b - 3.0);
    let w3 = -c10 * i1 * a / (3.0 * i3) - 2.0 * c01 * i2 * b / (3.0 * i3);
    let w13 = -c10 * a / (3.0 * i3);
    let w23 = -2.0 * c01 * b / (3.0 * i3);
    let w33 = 4.0 * c10 * i1 * a / (9.0 * i3 * i3) + 10.0 * c01 * i2 * b / (9.0 * i3 * i3);
    Invariants {
        w,
        d: [c10 * a, c01 * b, w3],
        dd: [[0.0, 0.0, w13], [0.0, 0.0, w23], [w13, w23, w33]],
    }
}

/// Isochoric Mooney–Rivlin energy $\bar W$, stress $\bar S$ and tangent $\mathbb C_{iso}$.
pub fn isochoric(c10: f64, c01: f64, C: &Matrix3<f64>) -> (f64, Matrix3<f64>, Matrix6<f64>) {
    let i1 = C.trace();
    let i2 = 0.5 * (i1 * i1 - (C * C).trace());
    let i3 = C.determinant();
    let Ci = C.try_inverse().unwrap_or_else(Matrix3::zeros);
    let inv = mooney_rivlin(c10, c01, i1, i2, i3);
    let I = Matrix3::identity();
    let A = [I, I * i1 - C, Ci * i3];
    let S = (A[0] * inv.d[0] + A[1] * inv.d[1] + A[2] * inv.d[2]) * 2.0;
    let (w2, w3) = (inv.d[1], inv.d[2]);
    // The same tensor assembled from Voigt outer products (the tensor4 form is the
    // reference in the tests): Σ W_ab A_a⊗A_b + W2(I⊗I − 𝕀) + W3 I3(C⁻¹⊗C⁻¹ − C⁻¹⊙C⁻¹).
    let a: [Vector6<f64>; 3] = [
        stress_voigt(&A[0]),
        stress_voigt(&A[1]),
        stress_voigt(&A[2]),
    ];
    let ci = stress_voigt(&Ci);
    let mut D = Matrix6::zeros();
    for (x, ax) in a.iter().enumerate() {
        for (y, ay) in a.iter().enumerate() {
            if inv.dd[x][y] != 0.0 {
                D += ax * ay.transpose() * inv.dd[x][y];
            }
        }
    }
    D += (a[0] * a[0].transpose()) * w2;
    for v in 0..6 {
        D[(v, v)] -= w2 * if v < 3 { 1.0 } else { 0.5 };
    }
    D += ci * ci.transpose() * (w3 * i3);
    for v in 0..6 {
        let (i, j) = PAIRS[v];
        for w in v..6 {
            let (k, l) = PAIRS[w];
            let odot = 0.5 * (Ci[(i, k)] * Ci[(j, l)] + Ci[(i, l)] * Ci[(j, k)]) * w3 * i3;
            D[(v, w)] -= odot;
            if w != v {
                D[(w, v)] -= odot;
            }
        }
    }
    let D = D * 4.0;
    (inv.w, S, D)
}

/// $\gamma(x) = (1 - e^{-x})/x$, with $\gamma(0) = 1$.
fn gamma(x: f64) -> f64 {
    if x < 1e-8 {
        1.0 - 0.5 * x
    } else {
        -(-x).exp_m1() / x
    }
}

/// Update one material point from its last converged state to the trial
/// $C = F^T F$ over a time step `dt` (s). The non-equilibrium branch stresses $Q_i$
/// (Voigt, Pa; one per branch) are read from `q_prev` and written to `q_new`.
pub fn update(
    law: &Law,
    C: &Matrix3<f64>,
    dt: f64,
    prev: &PointState,
    q_prev: &[Vector6<f64>],
    q_new: &mut [Vector6<f64>],
) -> PointResponse {
    let (w_iso, S_iso_t, D_iso) = isochoric(law.c10, law.c01, C);
    let s_iso = stress_voigt(&S_iso_t);
    // Mullins: η on the isochoric long-term energy.
    let (eta, deta, w_max, phi) = match law.mullins {
        Some(or) if w_iso < prev.w_max => {
            let den = or.m + or.beta * prev.w_max;
            let z = (prev.w_max - w_iso) / den;
            let eta = 1.0 - libm::erf(z) / or.r;
            let deta = 2.0 / std::f64::consts::PI.sqrt() * (-z * z).exp() / (or.r * den);
            let phi = (1.0 - eta) * prev.w_max
                - den * (1.0 - (-z * z).exp()) / (or.r * std::f64::consts::PI.sqrt());
            (eta, deta, prev.w_max, phi)
        }
        _ => (1.0, 0.0, w_iso.max(prev.w_max), 0.0),
    };
    let mut s_dev = s_iso * eta;
    let mut D = D_iso * eta + s_iso * s_iso.transpose() * deta;
    let mu = law.shear_modulus();
    let ds = s_iso - prev.s_iso;
    let mut branch_energy = 0.0;
    let e = stress_voigt(&((C - Matrix3::identity()) * 0.5));
    let de = e - prev.e;
    let mut dissipated = prev.dissipated;
    let mut g_sum = 0.0;
    for ((b, q_prev), q_out) in law.branches.iter().zip(q_prev).zip(q_new.iter_mut()) {
        let x = dt / b.tau;
        let g = b.beta * gamma(x);
        let q_next = q_prev * (-x).exp() + ds * g;
        g_sum += g;
        s_dev += q_next;
        let psi = |q: &Vector6<f64>| contract_stress(q, q) / (4.0 * b.beta * mu);
        let e_new = psi(&q_next);
        branch_energy += e_new;
        let branch_work = 0.5 * contract_stress(&(q_prev + q_next), &de);
        dissipated += branch_work - (e_new - psi(q_prev));
        *q_out = q_next;
    }
    D += D_iso * g_sum;
    let work = 0.5 * contract_stress(&(prev.s_dev + s_dev), &de);
    PointResponse {
        S: super::tensor::stress_tensor(&s_dev),
        D,
        state: PointState {
            s_iso,
            s_dev,
            e,
            w_max,
            dissipated,
            pressure: 0.0,
            dilatation: 0.0,
        },
        stored: eta * w_iso + branch_energy,
        mullins_energy: phi,
        work,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stretch(l1: f64, l2: f64, l3: f64) -> Matrix3<f64> {
        Matrix3::from_diagonal(&nalgebra::Vector3::new(l1 * l1, l2 * l2, l3 * l3))
    }

    /// Tangent = 2 ∂S/∂C by central differences; O(h²) error, h = 1e-6 on O(1) C gives
    /// ~1e-9 relative, so 1e-6 is a safe bound that a wrong term (O(1) error) cannot meet.
    #[test]
    fn isochoric_tangent_matches_finite_differences() {
        let C = {
            let F = Matrix3::new(1.2, 0.3, 0.05, -0.1, 0.9, 0.2, 0.04, 0.1, 1.1);
            F.transpose() * F
        };
        let (_, _, D) = isochoric(0.4e6, 0.1e6, &C);
        let h = 1e-6;
        for (w, &(k, l)) in super::super::tensor::PAIRS.iter().enumerate() {
            let mut dC = Matrix3::zeros();
            dC[(k, l)] += 0.5 * h;
            dC[(l, k)] += 0.5 * h;
            let (_, Sp, _) = isochoric(0.4e6, 0.1e6, &(C + dC));
            let (_, Sm, _) = isochoric(0.4e6, 0.1e6, &(C - dC));
            let col = stress_voigt(&((Sp - Sm) * (2.0 / (2.0 * h))));
            for v in 0..6 {
                let scale = D.abs().max();
                assert!(
                    (col[v] - D[(v, w)]).abs() < 1e-6 * scale,
                    "D[{v},{w}] = {} vs FD {}",
                    D[(v, w)],
                    col[v]
                );
            }
        }
    }

    /// The Voigt-outer-product tangent equals the index-notation formula entry by entry
    /// (round-off: the same products summed in another order).
    #[test]
    fn voigt_tangent_equals_index_form() {
        let F = Matrix3::new(1.1, 0.2, -0.05, 0.1, 0.95, 0.15, 0.0, -0.1, 1.2);
        let C = F.transpose() * F;
        let (c10, c01) = (0.4e6, 0.15e6);
        let (_, _, D) = isochoric(c10, c01, &C);
        let i1 = C.trace();
        let i2 = 0.5 * (i1 * i1 - (C * C).trace());
        let i3 = C.determinant();
        let Ci = C.try_inverse().unwrap();
        let inv = mooney_rivlin(c10, c01, i1, i2, i3);
        let I = Matrix3::identity();
        let A = [I, I * i1 - C, Ci * i3];
        let reference = tensor4(|i, j, k, l| {
            let mut c = 0.0;
            for a in 0..3 {
                for b in 0..3 {
                    c += inv.dd[a][b] * A[a][(i, j)] * A[b][(k, l)];
                }
            }
            let sym_i = 0.5 * (kron(i, k) * kron(j, l) + kron(i, l) * kron(j, k));
            c += inv.d[1] * (kron(i, j) * kron(k, l) - sym_i);
            let ci_odot = 0.5 * (Ci[(i, k)] * Ci[(j, l)] + Ci[(i, l)] * Ci[(j, k)]);
            c += inv.d[2] * i3 * (Ci[(i, j)] * Ci[(k, l)] - ci_odot);
            4.0 * c
        });
        assert!((D - reference).abs().max() < 1e-12 * reference.abs().max());
    }

    /// The isochoric stress does not see a pure dilatation: $\bar S(sC) = s^{-1}\bar S(C)$
    /// with $\bar W$ unchanged (exact identity; round-off bound).
    #[test]
    fn isochoric_part_ignores_dilatation() {
        let C = stretch(1.3, 0.8, 1.1);
        let (w, S, _) = isochoric(0.5e6, 0.2e6, &C);
        let (w2, S2, _) = isochoric(0.5e6, 0.2e6, &(C * 1.7));
        assert!((w - w2).abs() < 1e-9 * w.abs());
        assert!((S - S2 * 1.7).abs().max() < 1e-9 * S.abs().max());
    }
}
