//! Rubber viscoelasticity and the analytical hysteresis model (dissertation §2.3).

use std::f64::consts::PI;

use super::{rel, Check};
use skid_solver::hysteresis::contact::{f0, f1, f32_, invert_f32};
use skid_solver::hysteresis::friction::frequency_integral;
use skid_solver::hysteresis::{
    mu_hysteresis, mu_patch, HysteresisInput, Patch, PressureShape, SurfaceDescriptors,
};
use skid_solver::material::fit::{fit, DmaPoint, FitOptions};
use skid_solver::material::{Material, MaterialInput, Prony, PronyTerm, Wlf};
use skid_solver::quadrature::integrate_gk;

fn e<T>(r: Result<T, skid_solver::SolverError>) -> Result<T, String> {
    r.map_err(|e| e.to_string())
}

use skid_solver::test_problems::prony4 as test_prony;

fn single_maxwell(e1: f64, tau: f64) -> Material {
    e(Material::resolve(&MaterialInput {
        e_inf: Some(1e6),
        prony: vec![PronyTerm { modulus: e1, tau }],
        ..Default::default()
    }))
    .expect("valid")
}

fn maxwell_at_corner() -> Result<f64, String> {
    let p = Prony {
        e_inf: 2e6,
        terms: vec![PronyTerm {
            modulus: 6e6,
            tau: 1e-3,
        }],
    };
    Ok(rel(p.storage(1e3), 5e6)
        .max(rel(p.loss(1e3), 3e6))
        .max(rel(p.relaxation(1e-3), 2e6 + 6e6 / 1f64.exp())))
}

/// E'(ω) − E∞ = (2/π) PV∫₀^∞ (ω²/x) E''(x)/(ω² − x²) dx, with the singularity subtracted
/// (PV∫ dx/(ω² − x²) = 0) and the integral split at x = ω, in ln x.
fn kramers_kronig() -> Result<f64, String> {
    let p = test_prony();
    let mut worst: f64 = 0.0;
    for w in [1e2, 1e4, 3e5, 1e7] {
        let f = |x: f64| w * w / x * p.loss(x);
        let fw = f(w);
        let g = |s: f64| {
            let x = s.exp();
            (f(x) - fw) * x / (w * w - x * x)
        };
        let lw = w.ln();
        let a = e(integrate_gk(g, lw - 40.0, lw, 40, 1e-300, 1e-12, "KK"))?;
        let b = e(integrate_gk(g, lw, lw + 40.0, 40, 1e-300, 1e-12, "KK"))?;
        let recon = p.e_inf + 2.0 / PI * (a.value + b.value);
        worst = worst.max(rel(recon, p.storage(w)));
    }
    Ok(worst)
}

/// Sum rule: (2/π) ∫₀^∞ E''(ω)/ω dω = E0 − E∞.
fn kk_sum_rule() -> Result<f64, String> {
    let p = test_prony();
    let r = e(integrate_gk(
        |s: f64| p.loss(s.exp()),
        -60.0,
        60.0,
        120,
        1e-300,
        1e-13,
        "sum rule",
    ))?;
    Ok(rel(2.0 / PI * r.value, p.instantaneous() - p.e_inf))
}

/// ∮σ dε over one steady cycle of ε = ε0 sin ωt, by the exact recurrence and the
/// trapezoidal loop integral, against π E''(ω) ε0². Returns the relative error.
fn dissipation(steps_per_cycle: usize) -> f64 {
    let p = test_prony();
    let w = 1e3;
    let e0 = 0.01;
    let dt = 2.0 * PI / w / steps_per_cycle as f64;
    let cycles = 12; // the slowest branch (τ = 0.1 s) decays over ~1.6 cycles per e-fold... keep many
    let n = steps_per_cycle * cycles;
    let strain: Vec<f64> = (0..=n).map(|k| e0 * (w * k as f64 * dt).sin()).collect();
    let stress = p.stress_history(&strain, dt);
    let last = n - steps_per_cycle;
    let work: f64 = (last..n)
        .map(|k| 0.5 * (stress[k] + stress[k + 1]) * (strain[k + 1] - strain[k]))
        .sum();
    rel(work, PI * p.loss(w) * e0 * e0)
}

fn dissipation_order() -> Result<f64, String> {
    // Observed order of the loop-integral error between 500 and 1000 steps per cycle.
    let (a, b) = (dissipation(500), dissipation(1000));
    Ok(((a / b).log2() - 2.0).abs())
}

/// a_T(T_ref) = 1; the inverse recovers T; and re-referencing (Ferry): with
/// C1' = C1C2/(C2 + T1 − T_ref), C2' = C2 + T1 − T_ref at T1,
/// log a(T; T_ref) = log a(T; T1) + log a(T1; T_ref).
fn wlf_round_trip() -> Result<f64, String> {
    let w = Wlf {
        c1: 8.86,
        c2: 101.6,
        t_ref: 293.15,
    };
    let mut worst = (e(w.shift(293.15))? - 1.0).abs();
    for t in [253.15, 273.15, 313.15, 353.15] {
        worst = worst.max((w.temperature_of(e(w.log10_shift(t))?) - t).abs() / t);
        for t1 in [263.15, 303.15] {
            let c2p = w.c2 + t1 - w.t_ref;
            let w1 = Wlf {
                c1: w.c1 * w.c2 / c2p,
                c2: c2p,
                t_ref: t1,
            };
            let lhs = e(w.log10_shift(t))?;
            let rhs = e(w1.log10_shift(t))? + e(w.log10_shift(t1))?;
            worst = worst.max((lhs - rhs).abs() / lhs.abs().max(1.0));
        }
    }
    Ok(worst)
}

/// Synthetic DMA data: whole-decade τ (on the fit's grid), nine isotherms −20…60 °C.
fn synthetic_dma() -> (Prony, Wlf, Vec<DmaPoint>) {
    let truth = Prony {
        e_inf: 3e6,
        terms: (0..10)
            .map(|i| PronyTerm {
                modulus: 2e7 * (-(i as f64 - 3.0).powi(2) / 8.0).exp() + 5e5,
                tau: 10f64.powf(-8.0 + i as f64),
            })
            .collect(),
    };
    let temps: Vec<f64> = (0..9).map(|k| -20.0 + 10.0 * k as f64).collect();
    let (w, data) = skid_solver::test_problems::synthetic_dma(&truth, &temps);
    (truth, w, data)
}

fn fit_recovery() -> Result<f64, String> {
    let (_, w, data) = synthetic_dma();
    Ok(e(fit(
        &data,
        &FitOptions {
            t_ref: Some(w.t_ref),
            wlf: Some((w.c1, w.c2)),
            ..FitOptions::default()
        },
    ))?
    .rms_relative_error)
}

fn fit_shifts() -> Result<f64, String> {
    let (_, w, data) = synthetic_dma();
    let r = e(fit(
        &data,
        &FitOptions {
            t_ref: Some(w.t_ref),
            ..FitOptions::default()
        },
    ))?;
    let fw = r.wlf.ok_or("no WLF fitted")?;
    let mut worst: f64 = 0.0;
    for k in 0..9 {
        let t = 253.15 + 10.0 * k as f64;
        worst = worst.max((e(fw.log10_shift(t))? - e(w.log10_shift(t))?).abs());
    }
    Ok(worst)
}

fn gw_table() -> Result<f64, String> {
    // formulas.md table (scipy-checked), 6 decimals
    let rows = [
        (0.0, 0.5, 0.398942, 0.430020),
        (0.5, 0.308538, 0.197797, 0.195204),
        (1.0, 0.158655, 0.083315, 0.075668),
        (2.0, 0.022750, 0.008491, 0.006648),
    ];
    Ok(rows
        .iter()
        .map(|&(h, a, b, c)| {
            (f0(h) - a)
                .abs()
                .max((f1(h) - b).abs())
                .max((f32_(h) - c).abs())
        })
        .fold(0.0, f64::max))
}

fn gw_inversion() -> Result<f64, String> {
    let mut worst: f64 = 0.0;
    for t in [1e-12, 1e-6, 1e-3, 0.05, 0.43, 2.0, 40.0] {
        let h = e(invert_f32(t))?;
        worst = worst.max(rel(f32_(h.h), t));
    }
    Ok(worst)
}

/// I = E1 ω1^β τ^{β−2} ∫_{u1}^{u2} u^{2−β}/(1+u²) du for one Maxwell element:
/// β = 2 → arctan; β = 1 → ½ ln((1+u2²)/(1+u1²)); β = 3 → ln(u2/u1) − ½ ln((1+u2²)/(1+u1²)).
fn maxwell_integral(beta: f64) -> Result<f64, String> {
    let (e1, tau) = (5e6, 1e-4);
    let m = single_maxwell(e1, tau);
    let (w1, w2) = (50.0, 5e6);
    let (u1, u2) = (w1 * tau, w2 * tau);
    let inner = if beta == 2.0 {
        u2.atan() - u1.atan()
    } else if beta == 1.0 {
        0.5 * ((1.0 + u2 * u2) / (1.0 + u1 * u1)).ln()
    } else {
        (u2 / u1).ln() - 0.5 * ((1.0 + u2 * u2) / (1.0 + u1 * u1)).ln()
    };
    let exact = e1 * w1.powf(beta) * tau.powf(beta - 2.0) * inner;
    let (v, _) = e(frequency_integral(&m, 293.15, w1, w2, beta, 1e-11))?;
    Ok(rel(v, exact))
}

/// The fixed rule (no adaptivity: rel_tol 1) on 1, 2, 4, 8 panels over the 7 decades,
/// against the adaptive value at 1e-13: (largest ratio of successive actual errors while
/// above round-off, largest actual/estimated error).
fn fixed_rule_errors() -> Result<(f64, f64), String> {
    let m = e(Material::resolve(&MaterialInput {
        e_inf: Some(test_prony().e_inf),
        prony: test_prony().terms,
        ..Default::default()
    }))?;
    let (w1, w2) = (10.0, 1e8);
    let (exact, _) = e(frequency_integral(&m, 293.15, w1, w2, 2.4, 1e-13))?;
    let mut errs = Vec::new();
    let mut bound: f64 = 0.0;
    for panels in [1usize, 2, 4, 8] {
        let (v, est) = e(
            skid_solver::hysteresis::friction::frequency_integral_panels(
                &m, 293.15, w1, w2, 2.4, panels, 1.0,
            ),
        )?;
        let actual = rel(v, exact);
        bound = bound.max(actual / est.max(1e-300));
        errs.push(actual);
    }
    // Every refinement must reduce the error; the first (panels 16 → 8 ln-units wide, wider
    // than the integrand's peaks) is pre-asymptotic, so the tenfold claim starts at 2 panels.
    if errs.windows(2).any(|w| w[0] > 1e-13 && w[1] >= w[0]) {
        return Err(format!("error did not decrease under refinement: {errs:?}"));
    }
    let ratio = errs
        .windows(2)
        .skip(1)
        .filter(|w| w[0] > 1e-13)
        .map(|w| w[1] / w[0])
        .fold(0.0, f64::max);
    Ok((ratio, bound))
}

fn integral_refinement() -> Result<f64, String> {
    fixed_rule_errors().map(|r| r.0)
}

fn integral_estimate_bounds() -> Result<f64, String> {
    fixed_rule_errors().map(|r| r.1)
}

use skid_solver::test_problems::descriptors;

/// The patch checks' inputs: the test rubber, the LWST's 0.18 m × 0.08 m patch under
/// 4826 N, and the test surface's descriptors.
fn patch_inputs() -> Result<(Material, Patch, SurfaceDescriptors), String> {
    let m = e(Material::resolve(&MaterialInput {
        e_inf: Some(3e6),
        prony: test_prony().terms,
        ..Default::default()
    }))?;
    let p = Patch {
        length: 0.18,
        width: 0.08,
        load: 4826.0,
    };
    Ok((m, p, descriptors()))
}

fn uniform_patch() -> Result<f64, String> {
    let (m, p, s) = patch_inputs()?;
    let r = e(mu_patch(
        &s,
        &m,
        &p,
        &PressureShape::Uniform,
        17.88,
        293.15,
        1e-10,
    ))?;
    let pt = e(mu_hysteresis(
        &s,
        &m,
        &HysteresisInput {
            speed: 17.88,
            pressure: p.load / (p.length * p.width),
            temperature: 293.15,
            rel_tol: 1e-10,
        },
    ))?;
    Ok(rel(r.mu, pt.mu))
}

/// A pressure profile (the FE footprint's way in, `numerics.hysteresis.pressure: fe`)
/// sampled from the parabolic distribution at 2001 points gives the parabolic patch's μ:
/// relative difference of the two patch results.
fn profile_patch() -> Result<f64, String> {
    let (m, p, s) = patch_inputs()?;
    let x: Vec<f64> = (0..2001)
        .map(|i| p.length * (i as f64 / 2000.0 - 0.5))
        .collect();
    let shape = PressureShape::Profile {
        pressure: x
            .iter()
            .map(|v| 1.0 - 4.0 * v * v / (p.length * p.length))
            .collect(),
        x,
    };
    let run = |shape: &PressureShape| e(mu_patch(&s, &m, &p, shape, 17.88, 293.15, 1e-10));
    Ok(rel(run(&shape)?.mu, run(&PressureShape::Parabolic)?.mu))
}

pub(super) fn checks() -> Vec<Check> {
    vec![
        Check { id: "material.prony.maxwell_corner", source: "eq. 1.18: E', E'' at ωτ = 1, E(τ)", tolerance: 1e-15, justification: "closed forms E∞ + E1/2, E1/2, E∞ + E1/e: round-off", measure: maxwell_at_corner },
        Check { id: "material.prony.kramers_kronig", source: "Kramers–Kronig (subtracted PV form)", tolerance: 1e-9, justification: "quadrature at rel. 1e-12 over 80 decades; cancellation ~1e-10", measure: kramers_kronig },
        Check { id: "material.prony.kk_sum_rule", source: "(2/π)∫E''/ω dω = E0 − E∞", tolerance: 1e-11, justification: "quadrature at rel. 1e-13; the Debye tails beyond ±60 in ln ω are E_iτ_ie⁻⁶⁰, E_i/(τ_ie⁶⁰) < 1e-19 relative", measure: kk_sum_rule },
        Check { id: "material.prony.dissipation_per_cycle", source: "∮σdε = πE''(ω)ε0² (recurrence)", tolerance: 1e-5, justification: "trapezoidal loop integral, 2000 steps/cycle: O((ωΔt)²) ≈ 1e-6; 12 cycles damp the start-up", measure: || Ok(dissipation(2000)) },
        Check { id: "material.prony.dissipation_order", source: "loop integral converges at O(Δt²)", tolerance: 0.1, justification: "|observed order − 2| between 500 and 1000 steps/cycle", measure: dissipation_order },
        Check { id: "material.wlf.round_trip", source: "WLF (Williams, Landel & Ferry 1955)", tolerance: 1e-12, justification: "a_T(T_ref) = 1; shift and inverse are the identity: round-off", measure: wlf_round_trip },
        Check { id: "material.fit.prony_recovery", source: "NNLS Prony fit (Lawson–Hanson)", tolerance: 1e-8, justification: "the truth lies on the τ grid: NNLS recovers it to solver precision", measure: fit_recovery },
        Check { id: "material.fit.wlf_shifts", source: "isotherm overlay + WLF fit", tolerance: 0.05, justification: "decades of log a_T; 5 points/decade, golden-section shift search", measure: fit_shifts },
        Check { id: "hysteresis.gw.table_values", source: "GW integrals F0, F1, F3/2 (formulas.md)", tolerance: 5e-7, justification: "absolute; the table has 6 decimals", measure: gw_table },
        Check { id: "hysteresis.gw.inversion_round_trip", source: "GW load relation inverted (eq. 2.36)", tolerance: 1e-10, justification: "Newton on ln F3/2 to 1e-14 steps; F3/2 quadrature at rel. 1e-13", measure: gw_inversion },
        Check { id: "hysteresis.integral.maxwell_beta2", source: "eq. 2.29 integral, one Maxwell element, D = 2.5", tolerance: 1e-9, justification: "closed form arctan; adaptive GK15 at rel. 1e-11 (conservative estimate)", measure: || maxwell_integral(2.0) },
        Check { id: "hysteresis.integral.maxwell_beta1", source: "eq. 2.29 integral, one Maxwell element, β = 1", tolerance: 1e-9, justification: "closed form ½ln((1+u2²)/(1+u1²)); GK15 at rel. 1e-11", measure: || maxwell_integral(1.0) },
        Check { id: "hysteresis.integral.maxwell_beta3", source: "eq. 2.29 integral, one Maxwell element, β = 3", tolerance: 1e-9, justification: "closed form ln(u2/u1) − ½ln(...); GK15 at rel. 1e-11", measure: || maxwell_integral(3.0) },
        Check { id: "hysteresis.integral.refinement", source: "GK15 rule refined: 1, 2, 4, 8 panels over 7 decades", tolerance: 0.1, justification: "error falls at every step; from 2 panels on each halving cuts it ≥ 10× until round-off", measure: integral_refinement },
        Check { id: "hysteresis.integral.estimate_bounds_error", source: "GK15 error estimate |K15 − G7|", tolerance: 1.0, justification: "actual/estimated error ≤ 1: the reported error is conservative", measure: integral_estimate_bounds },
        Check { id: "hysteresis.patch.profile_matches_parabolic", source: "§2.3.4 patch sum with a sampled pressure profile (the FE footprint's input): a 2001-point sample of the parabolic distribution against the parabolic patch", tolerance: 1e-6, justification: "linear interpolation of a parabola between samples L/2000 apart: element pressures off by ≤ (L/2000)²·|p''|/8 ≈ 1e-6 of the peak, μ by less", measure: profile_patch },
        Check { id: "hysteresis.patch.uniform_equals_point", source: "§2.3.4 patch sum, uniform pressure", tolerance: 1e-14, justification: "Σμσ_iA_i/W with σ_i = W/A is the point model: round-off of the sum", measure: uniform_patch },
    ]
}
