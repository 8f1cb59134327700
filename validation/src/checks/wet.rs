//! Wet model: the Reynolds solver on the closed-form geometries (§3.4.1.1, Fig. 3.5).

use super::{rel, Check};
use skid_solver::wet::pads::closed_form;
use skid_solver::wet::{inclined_pad, squeeze_strip, InclinedPad, Scales, SqueezeStrip, Wedge};

fn e<T>(r: Result<T, skid_solver::SolverError>) -> Result<T, String> {
    r.map_err(|e| e.to_string())
}

const ETA: f64 = 1.0016e-3;
const U: f64 = 13.4;
/// The dissertation's §3.4.1.1 pad: 100 mm long, infinite width; gaps 0.22 → 0.1 mm (k = 1.2,
/// near the load-optimal 1.19).
const PAD: InclinedPad = InclinedPad {
    length: 0.1,
    width: None,
    inlet_gap: 2.2e-4,
    outlet_gap: 1e-4,
};

fn k() -> f64 {
    PAD.inlet_gap / PAD.outlet_gap - 1.0
}

fn load_error(n: usize, w: Wedge) -> Result<f64, String> {
    let r = e(inclined_pad(&PAD, U, ETA, n, 0, w))?;
    Ok(rel(
        r.forces.lift,
        closed_form::load(ETA, U, PAD.length, PAD.outlet_gap, k()),
    ))
}

/// Observed order from the last three levels of 50, 100, 200, 400 cells, minus nominal.
fn order(w: Wedge, nominal: f64) -> Result<f64, String> {
    let errs: Vec<f64> = [100, 200, 400]
        .iter()
        .map(|&n| load_error(n, w))
        .collect::<Result<_, _>>()?;
    let p = (errs[0] / errs[1]).log2().min((errs[1] / errs[2]).log2());
    Ok((p - nominal).abs())
}

/// Self-convergence on a curved converging gap H = 1 + 1.2(1 − X)² (the upwind difference
/// is exact for the linear pad, so its first order only shows on a curved gap): order
/// from |W_n − W_2n| / |W_2n − W_4n| with n = 100, 200 (finest 800 cells), minus nominal.
fn curved_order(w: Wedge, nominal: f64) -> Result<f64, String> {
    use skid_solver::wet::reynolds::{solve, Grid, Problem};
    let load = |n: usize| -> Result<f64, String> {
        let grid = Grid {
            nx: n,
            ny: 0,
            x0: 0.0,
            x1: 1.0,
            y0: 0.0,
            y1: 1.0,
            grading: skid_solver::wet::Grading::Uniform,
        };
        let h: Vec<f64> = (0..=n)
            .map(|i| 1.0 + 1.2 * (1.0 - grid.x(i)).powi(2))
            .collect();
        let p = e(solve(&Problem {
            grid,
            h: &h,
            dh_dt: None,
            wedge_factor: 1.0,
            lambda: 1.0,
            wedge: w,
        }))?;
        Ok(p.iter()
            .enumerate()
            .map(|(i, v)| if i == 0 || i == n { 0.5 * v } else { *v })
            .sum::<f64>()
            / n as f64)
    };
    let w1 = [load(100)?, load(200)?, load(400)?, load(800)?];
    let p1 = ((w1[0] - w1[1]) / (w1[1] - w1[2])).abs().log2();
    let p2 = ((w1[1] - w1[2]) / (w1[2] - w1[3])).abs().log2();
    Ok((p1 - nominal).abs().max((p2 - nominal).abs()))
}

fn profile() -> Result<f64, String> {
    let r = e(inclined_pad(&PAD, U, ETA, 400, 0, Wedge::Central))?;
    let (nxn, _) = r.grid.shape();
    let pmax = closed_form::pressure(
        ETA,
        U,
        PAD.length,
        PAD.outlet_gap,
        k(),
        PAD.length * 2.0 * (1.0 + k()) / (2.0 + k()) / 1.0,
    );
    let mut worst: f64 = 0.0;
    for i in 0..nxn {
        let x = r.grid.x(i) * PAD.length;
        let exact = closed_form::pressure(ETA, U, PAD.length, PAD.outlet_gap, k(), x);
        worst = worst.max((r.pressure[i] * r.scales.p_h - exact).abs() / pmax.abs());
    }
    Ok(worst)
}

fn shears() -> Result<f64, String> {
    let r = e(inclined_pad(&PAD, U, ETA, 400, 0, Wedge::Central))?;
    let (l, ht) = (PAD.length, PAD.outlet_gap);
    Ok(rel(
        r.forces.viscous_drag,
        closed_form::shear_pad(ETA, U, l, ht, k()),
    )
    .max(rel(
        r.forces.pavement_shear,
        closed_form::shear_moving(ETA, U, l, ht, k()),
    )))
}

fn momentum_balance() -> Result<f64, String> {
    let r = e(inclined_pad(&PAD, U, ETA, 200, 0, Wedge::Upwind))?;
    let f = r.forces;
    Ok(((f.viscous_drag + f.pressure_drag - f.pavement_shear) / f.pavement_shear).abs())
}

/// The 3-point stencil is exact for the parabolic squeeze profile; the trapezoid sum of the
/// concave P = X(1−X)/2 over n cells is (1 − ΔX²)/12 exactly (Euler–Maclaurin), so the
/// relative load error is −ΔX².
fn squeeze() -> Result<f64, String> {
    let st = SqueezeStrip {
        length: 0.05,
        width: None,
        gap: 1e-4,
        approach_speed: 1e-3,
    };
    let n = 100;
    let r = e(squeeze_strip(&st, ETA, n, 0))?;
    let w = ETA * st.approach_speed * st.length.powi(3) / st.gap.powi(3);
    let dx = 1.0 / n as f64;
    Ok(((r.forces.lift / w - 1.0) + dx * dx).abs())
}

/// Load per width of a finite pad approaches the infinite-width value as B/L grows:
/// returns the deficit at B/L = 8; fails unless the deficit falls monotonically.
fn finite_width() -> Result<f64, String> {
    let inf = e(inclined_pad(&PAD, U, ETA, 80, 0, Wedge::Central))?
        .forces
        .lift;
    let mut deficits = Vec::new();
    for bl in [1.0, 2.0, 4.0, 8.0] {
        let pad = InclinedPad {
            width: Some(bl * PAD.length),
            ..PAD
        };
        let r = e(inclined_pad(
            &pad,
            U,
            ETA,
            80,
            (20.0 * bl) as usize,
            Wedge::Central,
        ))?;
        deficits.push(1.0 - r.forces.lift / pad.width.unwrap_or(1.0) / inf);
    }
    if deficits.windows(2).any(|w| w[1] >= w[0]) || deficits.iter().any(|d| *d < 0.0) {
        return Err(format!(
            "deficit not falling monotonically to 0: {deficits:?}"
        ));
    }
    Ok(*deficits.last().unwrap_or(&1.0))
}

/// Two physical pads with the same k and grid but different L, h_T, η, U give identical
/// dimensionless pressures.
fn invariance() -> Result<f64, String> {
    let a = e(inclined_pad(&PAD, U, ETA, 120, 0, Wedge::Upwind))?;
    let pad2 = InclinedPad {
        length: 0.037,
        width: None,
        inlet_gap: 2.2 * 3.3e-5,
        outlet_gap: 3.3e-5,
    };
    let b = e(inclined_pad(&pad2, 41.0, 0.7e-3, 120, 0, Wedge::Upwind))?;
    Ok(a.pressure
        .iter()
        .zip(&b.pressure)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
        / a.pressure.iter().fold(0.0f64, |m, v| m.max(v.abs())))
}

fn hertz_scales() -> Result<f64, String> {
    let s = Scales::hertz(4850.0, 0.35, 8e6, 20.0, ETA);
    let mean = 4850.0 / (std::f64::consts::PI * s.a * s.a);
    Ok(rel(s.p_h, 1.5 * mean).max(rel(s.a.powi(3), 3.0 * 4850.0 * 0.35 / (2.0 * 8e6))))
}

pub(super) fn checks() -> Vec<Check> {
    vec![
        Check { id: "wet.slider.load_order_central", source: "§3.4.1.1 slider W' closed form; eq. 3.10 central wedge", tolerance: 0.2, justification: "|observed order − 2| over 100/200/400 cells (issue #8's flag)", measure: || order(Wedge::Central, 2.0) },
        Check { id: "wet.curved_gap.order_upwind", source: "eq. 3.10 upwind wedge (as printed), self-convergence", tolerance: 0.2, justification: "|observed order − 1|, levels 100–800 cells (upwind is exact on the linear pad)", measure: || curved_order(Wedge::Upwind, 1.0) },
        Check { id: "wet.curved_gap.order_central", source: "central wedge, self-convergence", tolerance: 0.2, justification: "|observed order − 2|, levels 100–800 cells", measure: || curved_order(Wedge::Central, 2.0) },
        Check { id: "wet.slider.pressure_profile", source: "slider p(x) closed form (Fig. 3.5)", tolerance: 1e-4, justification: "max error / peak at 400 cells, central: O(ΔX²) ≈ 6e-6 times the profile's curvature", measure: profile },
        Check { id: "wet.slider.shear_forces", source: "slider shear on pad and moving surface", tolerance: 1e-4, justification: "400 cells, central; trapezoid and 2nd-order ∂p/∂x: O(ΔX²)", measure: shears },
        Check { id: "wet.slider.momentum_balance", source: "pavement shear = tire shear + pressure drag", tolerance: 1e-3, justification: "discrete identity up to the O(ΔX²) quadrature of h∂p/∂x (200 cells)", measure: momentum_balance },
        Check { id: "wet.squeeze.strip_load", source: "squeeze strip p = 6ηV(B²/4 − x²)/h³", tolerance: 1e-10, justification: "stencil exact for the parabola; trapezoid error is exactly −ΔX² (checked to round-off)", measure: squeeze },
        Check { id: "wet.pad.finite_width_limit", source: "finite pad → infinite-width load", tolerance: 0.1, justification: "side leakage ~ L/B: deficit at B/L = 8 below 10 %, falling monotonically", measure: finite_width },
        Check { id: "wet.nondim.invariance", source: "eq. 3.9: same groups ⇒ same P", tolerance: 1e-12, justification: "identical dimensionless systems: round-off only", measure: invariance },
        Check { id: "wet.tire.load_balance", source: "§3.4.2 criterion 1 (UL + contact = W) on the steady smooth tire film (§3.4.1.1)", tolerance: 1e-8, justification: "the load row of the converged Newton system (tolerance 1e-8 on it)", measure: tire_load_balance },
        Check { id: "wet.tire.power_balance_refinement", source: "power balance of the film, V·(viscous + pressure + contact form drag) = ∫θηV²/h + h³|∇p|²/12η dA (Reynolds eq. 3.5 times p, integrated by parts, p = 0 on the boundary), on the steady smooth tire film at 65 mph (§3.4.1.1): the discrete mismatch must fall with the grid", tolerance: 0.5, justification: "mismatch(48 cells)/mismatch(24 cells): the first-order upwind wedge at least halves it per doubling in the asymptotic range (measured 0.118/0.325 = 0.36; 0.035 at 96 cells)", measure: tire_power_balance_refinement },
        Check { id: "wet.tire.rough_power_balance_refinement", source: "the film's power balance over a rough transient, V·mean(viscous + pressure + contact form drag) = mean Φ + (ΔE + F Δh0)/T (docs/models/wet.md \"Contact form drag and the power balance\"): 45 mph over a pavement of 1 mm rms with a 20 mm correlation length, 12/16/24 cells, steps = 2 × cells; the mismatch must fall at each refinement", tolerance: 0.95, justification: "each refinement (×4/3, ×3/2 in cells) must lower the mismatch by at least 5 %: first order would give 25 % and 33 %; measured 11 % and 27 %, pre-asymptotic (0.74/0.64/0.57/0.41/0.30 at 8/12/16/24/32 cells)", measure: tire_rough_power_balance_refinement },
        Check { id: "wet.tire.time_step_order", source: "backward-Euler squeeze term of eq. 3.10 (first order in Δt), refined at a fixed grid: the rough transient of test_problems::rough_time_steps (24², 30 mph, 0.5 mm rms with a 20 mm correlation length, 48 steps) with the pavement moving Δx/m per step (numerics.wet.substeps), time-averaged total drag at m = 8/16/32", tolerance: 0.2, justification: "|observed order − 1| (issue #8's flag); measured 0.94 (0.91/0.89/0.94 over m = 2…32; on 32 cells 0.66/0.83/0.94/1.08 over m = 1…32)", measure: tire_time_step_order },
        Check { id: "wet.tire.rough_grid_converged", source: "§3.5 grid sensitivity, where the grid limit is reached: the rough transient of test_problems::rough_graded_thick_threshold (30 mph, 0.5 mm rms with a 20 mm correlation length, cells along x graded about the inlet zone, film threshold 40 µm, one step per cell over two domain crossings), time-averaged total drag at 96 and 192 cells along x: |D₁₉₂ − D₉₆| / D₁₉₂", tolerance: 1e-2, justification: "measured 2.5e-3 (5.110 → 5.122 N; 5.110 N at 384 cells, docs/reports/convergence.md); a ladder still approaching at first order from its 48→96 step (3.0 %) would move 1.5 % here, the default 10 µm threshold's ladder moves 6.5 %", measure: tire_rough_grid_converged },
        Check { id: "wet.tire.complementarity", source: "JFO P ≥ 0, θ ≤ 1, Pϑ = 0 and contact C ≥ 0, (H − H_min)C = 0; Fischer–Burmeister (Fischer 1992), exact (unsmoothed) since session 10", tolerance: 2e-8, justification: "the Newton tolerance 1e-8 on the complementarity rows bounds ab and the negative parts (the retired smoothing μ = 1e-6 left ab = μ² = 1e-12 on top)", measure: tire_complementarity },
        Check { id: "wet.tire.mass_conservation", source: "issue #5: inflow = outflow + storage to 0.1 % (eq. 3.10 in conservation form, JFO); transient tire over the §3.6 pavement", tolerance: 1e-3, justification: "the issue's 0.1 %; a converged step leaves ≤ tolerance × cells × threshold flux ≈ 1e-5 of the inflow (Newton's last quadratic step usually leaves round-off)", measure: tire_mass_conservation },
        Check { id: "wet.tire.water_account", source: "issue #5 (mass conservation, inflow = outflow + storage) over a whole transient run: the backward-Euler storage terms telescope across steps only if each step starts from the water its predecessor left (session 4's half-step bug broke this while every step balanced)", tolerance: 1e-6, justification: "each step leaves ≤ its Newton tolerance (1e-6 of the threshold flux per cell) unbalanced, and 20 steps of 14² cells accumulate ≤ 1e-6 of the supplied water; a broken chain is off by per cents", measure: tire_water_account },
        Check { id: "wet.tire.graded_mass_conservation", source: "issue #5: inflow = outflow + storage to 0.1 %, on a grid refined along x (numerics.wet.grading, session 19: each node's own control volume and face distances); the transient of wet.tire.mass_conservation", tolerance: 1e-3, justification: "the issue's 0.1 %, as wet.tire.mass_conservation: the graded rows telescope to the boundary fluxes like the uniform ones (unit test mass_residuals_telescope_to_the_global_balance)", measure: graded_mass_conservation },
        Check { id: "wet.tire.graded_water_account", source: "issue #5 (mass conservation) over a whole transient on a graded grid, where each node sees the pavement interpolated at its own position: the storage terms telescope across steps", tolerance: 1e-6, justification: "as wet.tire.water_account: each step leaves ≤ its Newton tolerance (1e-6 of the threshold flux per cell) unbalanced, 20 steps of 14² cells ≤ 1e-6 of the supplied water", measure: graded_water_account },
        Check { id: "wet.tire.graded_cell_average", source: "pavement_sampling: cell_average on a graded grid (session 20): each node the mean of the surface over its own control volume [x_{i−1/2}, x_{i+1/2}] moved with the pavement, A(sin kb − sin ka)/(k(b − a)) for a cosine (test_problems::graded_cosine_strip: 7 mean cells per wave, samples at 1/40 of a cell, every node, row and sub-step)", tolerance: 1.0, justification: "the error as a fraction of the linear interpolant's pointwise bound d²·max|z''|/8 = A(kd)²/8 (6e-5 A here): the windows integrate the interpolant exactly, so only the interpolation error remains", measure: graded_cell_average },
        Check { id: "wet.tire.inlet_length", source: "issue #5: the domain's inlet length must not change the result (steady tire film, 30 mph, 10 mm of water)", tolerance: 1e-3, justification: "0.1 % of the drag, 20× below the ±2 % grid spread of the steady film; measured at the same cell size (the cell size alone moves the drag by per cents)", measure: tire_inlet_length },
        Check { id: "wet.tire.pseudo_transient_passes_a_stall", source: "pseudo-transient continuation (Kelley & Keyes 1998, SIAM J. Numer. Anal. 35, 508) where the λ continuation of the steady smooth film stalls: wet-width's 85 mm point at full (40², 45 mph) with the arithmetic face mean (test_problems::tire_film_lambda_stall; the linear-gap default does not stall there); the check fails if the continuation no longer stalls there", tolerance: 1e-9, justification: "the steady Newton tolerance: the marched film must satisfy the steady system (§3.4.1.1) itself, not only the last pseudo-time step's", measure: tire_pseudo_transient },
        Check { id: "wet.turbulence.hirs_linearisation", source: "Hirs 1973 bulk flow (wall friction factor f = n Re^m, as San Andrés, Notes 8 states it), linearised about Couette flow: k_x = n(2+m)(Re/2)^(1+m), k_y = n(Re/2)^(1+m), C_f = (n/4)(Re/2)^(1+m); Blasius n, m", tolerance: 1e-6, justification: "central differences of the nonlinear closure with step 1e-5·V: O(step²) ≈ 1e-10 truncation, round-off ≈ 1e-11/step ≈ 1e-6 at worst", measure: turbulence_linearisation },
        Check { id: "wet.turbulence.laminar_limit", source: "the turbulent film held laminar (transition Re 1e7, above every film Re of the steady 30 mph tire film) is the laminar film", tolerance: 0.0, justification: "bit for bit: the laminar branch returns the laminar conductance and shear, so Newton takes the same path", measure: turbulence_laminar_limit },
        Check { id: "wet.turbulence.mass_conservation", source: "issue #5: inflow = outflow + storage to 0.1 %, for the turbulent film's direction-dependent conductances (steady smooth tire film, 60 mph, 1 mm of water, Hirs/Blasius)", tolerance: 1e-3, justification: "the issue's 0.1 %; the converged steady system leaves ≤ tolerance × cells × threshold flux ≈ 1e-5 of the inflow", measure: turbulence_mass_conservation },
        Check { id: "wet.scales.hertz", source: "eqs. 3.7–3.8 with Hertz's 3 (not 2.5)", tolerance: 1e-14, justification: "p_h = 1.5 × mean pressure, a³ = 3FR/(2E'): round-off", measure: hertz_scales },
    ]
}

/// Spring bed: uniform pressure on free edges gives w = p/k_a exactly.
fn bed_uniform() -> Result<f64, String> {
    use skid_solver::wet::SpringBed;
    let bed = SpringBed::dissertation(25.0 * skid_solver::units::PSI, 0.18, 0.08);
    let (nx, ny) = (61, 27);
    let w = e(bed.deflection(nx, ny, 0.18 / 60.0, 0.08 / 26.0, &vec![1.5e5; nx * ny]))?;
    let exact = 1.5e5 / bed.foundation;
    Ok(w.iter().map(|v| rel(*v, exact)).fold(0.0, f64::max))
}

/// Spring bed: a central patch load (the middle third in x and y, aligned with cell edges
/// on every grid) gives the same centre deflection on grids refined twice; returns the
/// change between the two finest grids, and fails unless the order is about 2.
fn bed_refinement() -> Result<f64, String> {
    use skid_solver::wet::SpringBed;
    let bed = SpringBed::dissertation(25.0 * skid_solver::units::PSI, 0.18, 0.08);
    let centre = |m: usize| -> Result<f64, String> {
        // m cells per third: nodes at cell centres of a 3m × 3m grid
        let n = 3 * m;
        let (dx, dy) = (0.18 / n as f64, 0.08 / n as f64);
        let p: Vec<f64> = (0..n * n)
            .map(|k| {
                if (m..2 * m).contains(&(k % n)) && (m..2 * m).contains(&(k / n)) {
                    2e5
                } else {
                    0.0
                }
            })
            .collect();
        let w = e(bed.deflection(n, n, dx, dy, &p))?;
        // the centre lies between the four middle nodes (n even) or on the middle node
        let c = n / 2;
        Ok(if n.is_multiple_of(2) {
            0.25 * (w[(c - 1) * n + c - 1] + w[(c - 1) * n + c] + w[c * n + c - 1] + w[c * n + c])
        } else {
            w[c * n + c]
        })
    };
    // the shear layer's spreading length √(LB)/100 ≈ 1.2 mm must be resolved: cells of
    // 0.94, 0.47 and 0.23 mm along x
    let (a, b, c) = (centre(64)?, centre(128)?, centre(256)?);
    let order = ((a - b) / (b - c)).abs().log2();
    if (order - 2.0).abs() > 0.3 {
        return Err(format!("observed order {order} (expected 2)"));
    }
    Ok(((b - c) / c).abs())
}

/// Squeeze approach under constant load: the solver's lift is low by exactly ΔX² (trapezoid
/// on the parabola), so the predicted time must be t_exact·(1 − ΔX²); RK4 error remains.
fn approach() -> Result<f64, String> {
    let st = SqueezeStrip {
        length: 0.05,
        width: None,
        gap: 1e-3,
        approach_speed: 1.0,
    };
    let (load, h_end, n) = (2000.0, 1e-4, 50);
    let t = e(skid_solver::wet::pads::approach_time(
        &st, ETA, load, h_end, n, 0, 800,
    ))?;
    let exact =
        ETA * st.length.powi(3) / (2.0 * load) * (1.0 / (h_end * h_end) - 1.0 / (st.gap * st.gap));
    let dx = 1.0 / n as f64;
    Ok((t / exact - (1.0 - dx * dx)).abs())
}

pub(super) fn more_checks() -> Vec<Check> {
    vec![
        Check { id: "wet.spring_bed.uniform_pressure", source: "§3.3.2 spring bed, k w = p (free edges)", tolerance: 1e-11, justification: "shear terms vanish for uniform w: round-off κ·ε with κ ≈ 1 + 8t_s/(k_aΔ²) ≈ 1.3e4, ~3e-12", measure: bed_uniform },
        Check { id: "wet.spring_bed.grid_independent", source: "§3.3.2 distributed as a Winkler + shear layer", tolerance: 5e-3, justification: "centre deflection changes < 0.5 % between 48² and 96² nodes, observed order ≈ 2", measure: bed_refinement },
        Check { id: "wet.squeeze.approach_time", source: "t = ηB³/(2W')(1/h2² − 1/h1²)", tolerance: 1e-8, justification: "|t/t_exact − (1 − ΔX²)|; RK4 in h = Simpson: Δh⁴/2880·|f'''(h_end)|/t ≈ 7e-10 at 800 steps", measure: approach },
    ]
}

/// Reynolds-condition reference for the rigid cylinder on a plane (Martin's problem) in
/// the scaling a = √(2Rh0), λ = 1: H = (1 + X²)/2, P' = (H − H*)/H³ from a flooded inlet at
/// X = −10 to rupture at X* where P = 0 (and P' = 0): (X*, load ∫P dX), by bisection and a
/// 400 000-interval midpoint quadrature. JFO mass-conserving cavitation reduces to these
/// conditions at film rupture.
fn martin_reference() -> (f64, f64) {
    let hh = |x: f64| 0.5 * (1.0 + x * x);
    let a = -10.0;
    let at = |xs: f64| -> (f64, f64) {
        let n = 400_000;
        let hs = hh(xs);
        let d = (xs - a) / n as f64;
        let (mut p, mut w) = (0.0, 0.0);
        for k in 0..n {
            let x = a + (k as f64 + 0.5) * d;
            let dp = (hh(x) - hs) / hh(x).powi(3) * d;
            w += (p + 0.5 * dp) * d;
            p += dp;
        }
        (p, w)
    };
    let (mut lo, mut hi) = (0.05, 2.0);
    for _ in 0..50 {
        let m = 0.5 * (lo + hi);
        if at(m).0 > 0.0 {
            lo = m
        } else {
            hi = m
        }
    }
    let xs = 0.5 * (lo + hi);
    (xs, at(xs).1)
}

/// A solved 1-D film: grid, gap H and the film.
type Solved = (
    skid_solver::wet::reynolds::Grid,
    Vec<f64>,
    skid_solver::wet::cavitation::Film,
);

/// The rigid cylinder's gap H = (1 + X²)/2 on X ∈ [−10, 3] with `n` cells, solved with
/// inlet fill fraction `fill` (1 = flooded).
fn cylinder_filled(n: usize, fill: f64) -> Result<Solved, String> {
    use skid_solver::wet::cavitation::{solve_with, Options};
    let grid = skid_solver::wet::Grid {
        nx: n,
        ny: 0,
        x0: -10.0,
        x1: 3.0,
        y0: 0.0,
        y1: 1.0,
        grading: skid_solver::wet::Grading::Uniform,
    };
    let h: Vec<f64> = (0..=n).map(|i| 0.5 * (1.0 + grid.x(i).powi(2))).collect();
    let f = e(solve_with(
        &grid,
        &h,
        1.0,
        &Options {
            inlet_fill: fill,
            ..Options::flooded(1.9, 1e-13, 2_000_000)
        },
    ))?;
    Ok((grid, h, f))
}

fn cylinder(n: usize) -> Result<Solved, String> {
    cylinder_filled(n, 1.0)
}

/// Discrete face flux θ_iH_i − ε_{i+½}(P_{i+1} − P_i)/ΔX of a 1-D film (λ = 1): the quantity
/// the scheme conserves.
fn face_flux(h: &[f64], f: &skid_solver::wet::cavitation::Film, dx: f64) -> Vec<f64> {
    (0..h.len() - 1)
        .map(|i| {
            f.theta[i] * h[i]
                - 0.5 * (h[i].powi(3) + h[i + 1].powi(3)) * (f.pressure[i + 1] - f.pressure[i]) / dx
        })
        .collect()
}

/// First-order Richardson extrapolate of the load from 400 and 800 cells vs the reference.
fn cavitation_load() -> Result<f64, String> {
    let (_, reference) = martin_reference();
    let load = |n: usize| -> Result<f64, String> {
        let (g, _, f) = cylinder(n)?;
        Ok(f.pressure.iter().sum::<f64>() * g.dx())
    };
    let (a, b) = (load(400)?, load(800)?);
    Ok(rel(2.0 * b - a, reference))
}

/// Rupture point within 1.5 cells of X*, in cells.
fn cavitation_rupture() -> Result<f64, String> {
    let (xs, _) = martin_reference();
    let (g, _, f) = cylinder(800)?;
    let i = (0..=g.nx)
        .find(|&i| g.x(i) > 0.0 && f.theta[i] < 1.0)
        .ok_or("no cavitation found")?;
    Ok((g.x(i) - xs).abs() / g.dx())
}

/// Steady mass conservation: the discrete face flux θ_iH_i − ε_{i+½}(P_{i+1} − P_i)/ΔX is the
/// same on every face (inflow = outflow); returns the largest relative deviation, and fails
/// if any pressure is negative.
fn cavitation_mass() -> Result<f64, String> {
    let (g, h, f) = cylinder(800)?;
    if f.pressure.iter().any(|&p| p < 0.0) {
        return Err("negative pressure".into());
    }
    let flux = face_flux(&h, &f, g.dx());
    let mean = flux.iter().sum::<f64>() / flux.len() as f64;
    Ok(flux
        .iter()
        .map(|q| ((q - mean) / mean).abs())
        .fold(0.0, f64::max))
}

pub(super) fn cavitation_checks() -> Vec<Check> {
    vec![
        Check { id: "wet.cavitation.cylinder_load", source: "JFO cavitation vs Reynolds-condition cylinder (Martin)", tolerance: 5e-4, justification: "1st-order Richardson from 400/800 cells leaves O(ΔX²) ≈ 3e-4; the reference quadrature is exact to 1e-9", measure: cavitation_load },
        Check { id: "wet.cavitation.rupture_point", source: "film rupture at X* = 0.4748 (P = P' = 0)", tolerance: 1.5, justification: "cells: the first cavitated node lies within 1.5 cells of X* (800 cells)", measure: cavitation_rupture },
        Check { id: "wet.cavitation.mass_conservation", source: "steady JFO: inflow = outflow, P ≥ 0", tolerance: 1e-3, justification: "the issue's 0.1 %; the discrete face flux is constant to the Gauss–Seidel tolerance (1e-13)", measure: cavitation_mass },
    ]
}

/// Starved inlet on the rigid cylinder: when the supply θ0·H0 is below what a flooded film
/// accepts (0.614 here, so θ0 < 0.012 at H0 = 50.5), the steady film flux equals the supply
/// exactly (inflow = outflow) and the load rises with it; above that the excess is rejected
/// at the inlet and the film is flooded; below H_min·1 = 0.5 the film never fills. Returns the worst relative flux error over the
/// starved supplies.
fn starved_inlet() -> Result<f64, String> {
    let mut loads = Vec::new();
    let mut err: f64 = 0.0;
    // supplies 0.505, 0.556, 0.596: above H_min = 0.5 (below it the film never fills and
    // carries nothing) and below the flooded flux 0.614
    for fill in [0.0100, 0.0110, 0.0118, 1.0] {
        let (g, h, f) = cylinder_filled(800, fill)?;
        if fill < 1.0 {
            let supply = fill * h[0];
            err = err.max(
                face_flux(&h, &f, g.dx())
                    .iter()
                    .map(|q| ((q - supply) / supply).abs())
                    .fold(0.0, f64::max),
            );
        }
        loads.push(f.pressure.iter().sum::<f64>() * g.dx());
    }
    if loads.windows(2).any(|w| w[1] <= w[0]) {
        return Err(format!(
            "load does not rise with the water supply: {loads:?}"
        ));
    }
    Ok(err)
}

pub(super) fn starved_checks() -> Vec<Check> {
    vec![Check {
        id: "wet.cavitation.starved_inlet_mass",
        source: "starved inlet: supplied flux θ0H0 = film flux (§3.6.1's water depth)",
        tolerance: 1e-3,
        justification: "the issue's 0.1 % mass balance; Gauss–Seidel to 1e-13",
        measure: starved_inlet,
    }]
}

/// The steady tire film of the parametric study at 30 mph, 1 mm of water, 24 × 24 cells.
fn tire_steady() -> Result<
    (
        skid_solver::wet::TireFilm,
        skid_solver::wet::coupled::FilmState,
    ),
    String,
> {
    use skid_solver::wet::steady::{steady, Patterns, SteadySettings};
    let t = skid_solver::wet::TireFilm::new(&skid_solver::test_problems::tire_film(
        24,
        30.0 * skid_solver::units::MPH,
        1e-3,
    ))
    .map_err(|e| e.to_string())?;
    let r = vec![0.0; t.len()];
    let (s, _) = steady(&t, &r, &SteadySettings::default(), &mut Patterns::default())
        .map_err(|e| e.to_string())?;
    Ok((t, s))
}

/// Largest relative error of Hirs' linearised coefficients (k_x, k_y, C_f) against central
/// differences of the nonlinear closure, at film Reynolds numbers 5e3–2e5 (every
/// coefficient on its turbulent branch: asserted).
fn turbulence_linearisation() -> Result<f64, String> {
    use skid_solver::wet::turbulence::Turbulence;
    let t = Turbulence::blasius(998.21);
    let mut worst: f64 = 0.0;
    for (v, h) in [(13.4, 1e-3), (26.8, 2e-4), (40.0, 5e-3)] {
        let re = t.density * v * h / ETA;
        let closed = [t.k_along(re), t.k_across(re), t.shear_factor(re)];
        if closed.iter().any(|c| c.log_slope == 0.0) {
            return Err(format!("Re = {re}: a coefficient is on its laminar branch"));
        }
        let fd = t.coefficients_by_differences(ETA, h, v, 1e-5);
        for (c, d) in closed.iter().zip(fd) {
            worst = worst.max(rel(d, c.value));
        }
    }
    Ok(worst)
}

/// Largest relative difference of lift, contact load, viscous and pressure drag between the
/// steady tire film of [`tire_steady`] and the same film with the turbulence correction held
/// laminar by its transition Reynolds number.
fn turbulence_laminar_limit() -> Result<f64, String> {
    use skid_solver::wet::steady::{steady, Patterns, SteadySettings};
    let (t, s) = tire_steady()?;
    let mut p =
        skid_solver::test_problems::tire_film_turbulent(24, 30.0 * skid_solver::units::MPH, 1e-3);
    if let Some(tb) = p.turbulence.as_mut() {
        tb.transition_reynolds = 1e7;
    }
    let tt = skid_solver::wet::TireFilm::new(&p).map_err(|e| e.to_string())?;
    let r = vec![0.0; t.len()];
    let (ss, _) = steady(
        &tt,
        &r,
        &SteadySettings::default(),
        &mut Patterns::default(),
    )
    .map_err(|e| e.to_string())?;
    let (a, b) = (
        skid_solver::wet::forces::tire_forces(&t, &s, &r),
        skid_solver::wet::forces::tire_forces(&tt, &ss, &r),
    );
    Ok([
        (a.lift, b.lift),
        (a.contact_load, b.contact_load),
        (a.viscous_drag, b.viscous_drag),
        (a.pressure_drag, b.pressure_drag),
    ]
    .iter()
    .map(|&(x, y)| if x == y { 0.0 } else { rel(y, x) })
    .fold(0.0, f64::max))
}

/// Water balance |inflow − outflow| / inflow of the steady turbulent tire film at 60 mph on
/// 1 mm of water (24² cells); an error unless the turbulent branch acts somewhere (film
/// Re above Hirs' k_x crossing, ≈ 980).
fn turbulence_mass_conservation() -> Result<f64, String> {
    use skid_solver::wet::coupled::{mass_balance, System};
    use skid_solver::wet::steady::{steady, Patterns, SteadySettings};
    let p =
        skid_solver::test_problems::tire_film_turbulent(24, 60.0 * skid_solver::units::MPH, 1e-3);
    let t = skid_solver::wet::TireFilm::new(&p).map_err(|e| e.to_string())?;
    let r = vec![0.0; t.len()];
    let (s, _) = steady(&t, &r, &SteadySettings::default(), &mut Patterns::default())
        .map_err(|e| e.to_string())?;
    let h = s.gap(&t, &r);
    let turbulent = h
        .iter()
        .filter(|&&hk| t.conductance(hk, t.lambda, true).0 != hk * hk * hk / t.lambda)
        .count();
    if turbulent == 0 {
        return Err("the turbulent branch acts nowhere in the film".into());
    }
    Ok(mass_balance(&System::steady(&t, &r), &s).relative_error())
}

/// Ratio of the steady smooth film's power-balance mismatch at 48 cells to that at 24
/// (`test_problems::smooth_power_balance`, 65 mph, 1 mm of water).
fn tire_power_balance_refinement() -> Result<f64, String> {
    let m = |cells| {
        skid_solver::test_problems::smooth_power_balance(cells)
            .map(|e| e.relative_error())
            .map_err(|e| e.to_string())
    };
    Ok(m(48)? / m(24)?)
}

/// The larger of the rough transient's power-balance mismatch ratios 16/12 and 24/16 cells
/// (`test_problems::rough_power_balance`: 45 mph, 1 mm of water, 1 mm rms with a 20 mm
/// correlation length).
fn tire_rough_power_balance_refinement() -> Result<f64, String> {
    let m = |cells| {
        skid_solver::test_problems::rough_power_balance(cells)
            .map(|e| e.relative_error())
            .map_err(|e| e.to_string())
    };
    let (a, b, c) = (m(12)?, m(16)?, m(24)?);
    Ok((b / a).max(c / b))
}

/// |p − 1| for the observed order p of the time-averaged total drag of
/// The time-averaged total drag (N) of a rough transient at each level, the runs in
/// parallel; an error names the level (`unit` says what it counts) of a failed run.
fn rough_drags(
    levels: &[usize],
    unit: &str,
    run: impl Fn(usize) -> Result<skid_solver::wet::transient::TransientRun, skid_solver::wet::WetError>
        + Sync,
) -> Result<Vec<f64>, String> {
    use rayon::prelude::*;
    levels
        .par_iter()
        .map(|&l| {
            run(l)
                .map(|r| r.averaged.mean.total_drag())
                .map_err(|e| format!("{l} {unit}: {e}"))
        })
        .collect()
}

/// [`skid_solver::test_problems::rough_time_steps`] over m = 8, 16, 32 sub-steps per cell
/// (Celik et al. 2008's three-level order, `skid converge`'s; the three runs in parallel);
/// an error if the ladder oscillates or a run fails.
fn tire_time_step_order() -> Result<f64, String> {
    let d = rough_drags(
        &[8, 16, 32],
        "sub-steps per cell",
        skid_solver::test_problems::rough_time_steps,
    )?;
    let (a, b, c) = (d[0], d[1], d[2]);
    let p = crate::converge::observed_order(a, b, c, [8.0, 16.0, 32.0]).ok_or_else(|| {
        format!(
            "no observed order: {}",
            crate::converge::no_order_reason(a, b, c)
        )
    })?;
    Ok((p - 1.0).abs())
}

/// |D(192) − D(96)| / D(192) of the time-averaged total drag of
/// `test_problems::rough_graded_thick_threshold` (the two runs in parallel).
fn tire_rough_grid_converged() -> Result<f64, String> {
    let d = rough_drags(
        &[96, 192],
        "cells",
        skid_solver::test_problems::rough_graded_thick_threshold,
    )?;
    Ok(rel(d[0], d[1]))
}

/// |lift + contact load − W| / W of the steady tire film.
fn tire_load_balance() -> Result<f64, String> {
    let (t, s) = tire_steady()?;
    let f = skid_solver::wet::forces::tire_forces(&t, &s, &vec![0.0; t.len()]);
    Ok(rel(f.lift + f.contact_load, t.params.load))
}

/// Largest violation of the two complementarity conditions (in p_h and H_min units).
fn tire_complementarity() -> Result<f64, String> {
    let (t, s) = tire_steady()?;
    let h = s.gap(&t, &vec![0.0; t.len()]);
    let mut worst: f64 = 0.0;
    for (k, hk) in h.iter().enumerate() {
        let g = (hk - t.min_film) / t.min_film;
        let (p, v, c) = (s.pressure[k], s.cavity[k], s.contact[k]);
        worst = worst.max(-p).max(-v).max(-c).max(-g).max(p * v).max(c * g);
    }
    Ok(worst)
}

/// The transient tire film of the water checks (16 × 16 cells, 20 steps, 30 mph, 1 mm of
/// water, the §3.6 pavement), run once for both.
fn water_check_run() -> Result<&'static skid_solver::wet::transient::TransientRun, String> {
    static RUN: std::sync::OnceLock<Result<skid_solver::wet::transient::TransientRun, String>> =
        std::sync::OnceLock::new();
    RUN.get_or_init(|| water_run(None))
        .as_ref()
        .map_err(Clone::clone)
}

/// [`water_check_run`] on a grid refined along x over the film's inlet zone (session 19:
/// at −91 mm, 10 mm wide — wide enough for 16 cells to carry it — finest cell 0.2 of the
/// uniform one; the cells then range from 0.2 to ≈ 1.3 uniform cells), run once for both
/// graded water checks.
fn graded_water_check_run() -> Result<&'static skid_solver::wet::transient::TransientRun, String> {
    static RUN: std::sync::OnceLock<Result<skid_solver::wet::transient::TransientRun, String>> =
        std::sync::OnceLock::new();
    RUN.get_or_init(|| {
        water_run(Some(skid_solver::wet::GradingParams {
            centre: -91e-3,
            width: 10e-3,
            finest_ratio: 0.2,
        }))
    })
    .as_ref()
    .map_err(Clone::clone)
}

fn water_run(
    grading: Option<skid_solver::wet::GradingParams>,
) -> Result<skid_solver::wet::transient::TransientRun, String> {
    use skid_solver::wet::coupled::NewtonSettings;
    use skid_solver::wet::steady::SteadySettings;
    use skid_solver::wet::transient::{transient, Strip, TransientSettings};
    let t = skid_solver::wet::TireFilm::new(&skid_solver::wet::TireFilmParams {
        grading,
        ..skid_solver::test_problems::tire_film(16, 30.0 * skid_solver::units::MPH, 1e-3)
    })
    .map_err(|e| e.to_string())?;
    if t.grid.is_uniform() == grading.is_some() {
        return Err("the film's grid is not the one asked for".into());
    }
    let steps = 20;
    let strip = Strip::from_surface(
        &skid_solver::test_problems::parametric_pavement(),
        &t,
        steps,
    )
    .map_err(|e| e.to_string())?;
    let settings = TransientSettings {
        steps,
        average_from: 16,
        steady: SteadySettings::default(),
        newton: NewtonSettings {
            tolerance: WATER_CHECK_NEWTON_TOLERANCE,
            max_iterations: 60,
        },
        max_halvings: 1,
        snapshot_step: None,
    };
    transient(&t, &strip, &settings).map_err(|e| e.to_string())
}

/// Newton tolerance of each step of [`water_check_run`] (the scenes' transient default).
const WATER_CHECK_NEWTON_TOLERANCE: f64 = 1e-6;

/// Largest relative water imbalance |inflow − outflow − storage| / inflow over the steady
/// start and every time step of [`water_check_run`]; fails unless p ≥ 0 at the end to
/// within the step's Newton tolerance (1e-6 on the complementarity rows, in p_h).
fn tire_mass_conservation() -> Result<f64, String> {
    mass_conservation_of(water_check_run()?)
}

/// [`tire_mass_conservation`] on [`graded_water_check_run`].
fn graded_mass_conservation() -> Result<f64, String> {
    mass_conservation_of(graded_water_check_run()?)
}

/// [`skid_solver::test_problems::graded_cell_average_error`] of a 7-cell cosine.
fn graded_cell_average() -> Result<f64, String> {
    Ok(skid_solver::test_problems::graded_cell_average_error(7.0))
}

/// [`tire_water_account`] on [`graded_water_check_run`].
fn graded_water_account() -> Result<f64, String> {
    Ok(graded_water_check_run()?.run_mass_error)
}

fn mass_conservation_of(run: &skid_solver::wet::transient::TransientRun) -> Result<f64, String> {
    if let Some(p) = run
        .final_state
        .pressure
        .iter()
        .find(|p| **p < -WATER_CHECK_NEWTON_TOLERANCE)
    {
        return Err(format!("negative film pressure {p:e} p_h"));
    }
    Ok(run.mass_error)
}

/// The whole run's water account of [`water_check_run`]: |water supplied − drained −
/// change of the water held| / supplied from the steady start to the last step. It holds
/// only if every step's old flux is the water its predecessor left; a unit test
/// (`transient::tests::run_water_account_detects_a_broken_chain`) shows a step started from
/// another state failing it by 15 % while its own balance closes.
fn tire_water_account() -> Result<f64, String> {
    Ok(water_check_run()?.run_mass_error)
}

/// The largest scaled residual of the steady system at the film the pseudo-transient
/// fallback reaches where the λ continuation stalls; an error if the fallback was not needed
/// (the case would no longer exercise it) or if it failed.
fn tire_pseudo_transient() -> Result<f64, String> {
    use skid_solver::wet::coupled::{residual_norm, System};
    use skid_solver::wet::steady::{steady, Patterns, SteadySettings};
    let p = skid_solver::test_problems::tire_film_lambda_stall();
    let t = skid_solver::wet::TireFilm::new(&p).map_err(|e| e.to_string())?;
    let r = vec![0.0; t.len()];
    let (s, rep) = steady(&t, &r, &SteadySettings::default(), &mut Patterns::default())
        .map_err(|e| e.to_string())?;
    if rep.pseudo_transient_steps == 0 {
        return Err("the λ continuation converged: the case no longer stalls".into());
    }
    Ok(residual_norm(&System::steady(&t, &r), &s))
}

/// Relative change of the total drag of the steady smooth tire film (30 mph, 10 mm of water:
/// ample supply, the bow wave largest) when the domain's inlet moves from the patch's front
/// edge (L/2 ahead of the centre, skid's default) to 1.5 L ahead, at the same cell size
/// (24 cells over the default 2a-long domain, 48 over the long one).
fn tire_inlet_length() -> Result<f64, String> {
    use skid_solver::wet::steady::{steady, Patterns, SteadySettings};
    let drag = |inlet_over_l: f64| -> Result<f64, String> {
        let mut p =
            skid_solver::test_problems::tire_film(24, 30.0 * skid_solver::units::MPH, 10e-3);
        p.inlet = inlet_over_l * p.patch_length;
        // the domain runs from the inlet to L/2 behind the centre: keep ΔX = L/24
        p.cells_x = ((inlet_over_l + 0.5) * 24.0).round() as usize;
        let t = skid_solver::wet::TireFilm::new(&p).map_err(|e| e.to_string())?;
        let r = vec![0.0; t.len()];
        let (s, _) = steady(&t, &r, &SteadySettings::default(), &mut Patterns::default())
            .map_err(|e| e.to_string())?;
        Ok(skid_solver::wet::forces::tire_forces(&t, &s, &r).total_drag())
    };
    let (short, long) = (drag(0.5)?, drag(1.5)?);
    Ok(rel(short, long))
}
