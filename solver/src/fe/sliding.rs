//! Hysteresis friction from a sliding run (dissertation eqs. 1.6–1.8, §2.2.5), two ways:
//!
//! - **energy:** $\mu_E = \Delta E_{diss} / (l_s F_N)$ — the viscous energy dissipated in the
//!   rubber over a sliding distance $l_s$ (plus, with Coulomb friction at the contact, the
//!   energy the interface dissipates), over the mean normal load;
//! - **force:** $\mu_F = \bar F_T / F_N$ — the time-averaged tangential contact force.
//!
//! Both are averaged over whole lattice periods at the end of the run (the steady part).
//! The work of the drive that moves the surface, $W = \int F_T\,ds$, is also returned: in
//! steady state it equals the dissipation, so $\mu_E = \mu_F$ up to the change of stored
//! energy over the window.

use super::contact::Contact;
use super::newton::FeSolution;

/// Output times of the sliding procedure (§2.2.4.4): the press ramp over `press_time` in 10
/// equal steps, then `pitches` pitches (the cell's length `pitch`, m) slid at `speed` (m/s)
/// in `steps_per_pitch` equal steps each. `pitches = 0` gives the press alone.
pub fn sliding_times(
    press_time: f64,
    pitch: f64,
    speed: f64,
    pitches: usize,
    steps_per_pitch: usize,
) -> Vec<f64> {
    let mut times: Vec<f64> = (1..=10).map(|i| press_time * i as f64 / 10.0).collect();
    for i in 1..=pitches * steps_per_pitch {
        times.push(press_time + (i as f64 / steps_per_pitch as f64) * pitch / speed);
    }
    times
}

/// Friction of the averaging window.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Friction {
    /// μ from dissipated energy.
    pub mu_energy: f64,
    /// μ from the mean tangential force.
    pub mu_force: f64,
    /// Mean normal force (N; per metre in 2-D).
    pub normal_force: f64,
    /// Mean tangential force (N).
    pub tangential_force: f64,
    /// Viscous energy dissipated in the rubber in the window (J).
    pub dissipated: f64,
    /// Energy Coulomb friction dissipates at the contact in the window (J; 0 frictionless).
    pub interface_dissipated: f64,
    /// Work of the drive on the surface in the window (J).
    pub drive_work: f64,
    /// Change of stored (elastic + Mullins) energy over the window (J).
    pub stored_change: f64,
    /// Sliding distance of the window (m).
    pub distance: f64,
}

/// Friction over the output steps whose surface offset lies in the last `window` (m) of
/// sliding (choose whole periods). Steps must be uniform in the window. `None` when the
/// window is empty or carries no normal load (the rubber lost contact — node-to-surface
/// contact cannot see a cap narrower than the contact mesh).
pub fn friction(sol: &FeSolution, contact: &Contact, dim: usize, window: f64) -> Option<Friction> {
    let steps = &sol.steps;
    let h = dim - 1;
    let s_end = contact.offset(steps.last()?.time)[0];
    let start = steps
        .iter()
        .position(|s| contact.offset(s.time)[0] >= s_end - window - 1e-12 * window.abs())?;
    if start + 1 >= steps.len() || start == 0 {
        return None;
    }
    let first = &steps[start];
    let last = steps.last()?;
    let (mut drive, mut fn_int, mut ft_int) = (0.0, 0.0, 0.0);
    for w in steps[start - 1..].windows(2).skip(1) {
        let (a, b) = (&w[0], &w[1]);
        let ds = contact.offset(b.time)[0] - contact.offset(a.time)[0];
        let ft = 0.5 * (a.contact_force[0] + b.contact_force[0]);
        let fnorm = 0.5 * (a.contact_force[h] + b.contact_force[h]);
        drive += ft * ds;
        ft_int += ft * ds;
        fn_int += fnorm * ds;
    }
    let distance = s_end - contact.offset(first.time)[0];
    if !(distance > 0.0) {
        return None;
    }
    let normal = fn_int / distance;
    if !(normal > 0.0) {
        return None;
    }
    let tangential = ft_int / distance;
    let dissipated = last.dissipated - first.dissipated;
    let interface_dissipated = last.interface_dissipated - first.interface_dissipated;
    Some(Friction {
        mu_energy: (dissipated + interface_dissipated) / (distance * normal),
        mu_force: tangential / normal,
        normal_force: normal,
        tangential_force: tangential,
        dissipated,
        interface_dissipated,
        drive_work: drive,
        stored_change: (last.stored + last.mullins) - (first.stored + first.mullins),
        distance,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fe::test_problems::{coulomb_strip, COULOMB_STRIP};
    use crate::fe::{solve, FeNumerics, Model};

    /// A periodic elastic strip (2 × 2 mm, 10 × 4 Q4) pressed at 0.2 MPa onto a flat rigid
    /// surface with Coulomb friction μ_c = 0.3 and slid two cell lengths: once the strip has
    /// sheared to μ_c p every node slips, so the mean tangential force over the last length
    /// is μ_c F_N and the interface dissipates μ_c F_N per metre (the return mapping's
    /// dissipation g(|T_tr| − g)/ε_T is g·Δ at constant g), while the elastic rubber
    /// dissipates nothing. Bounds: the Newton tolerance (1e-9 of the load) and the
    /// contact tolerance (1e-3 of the 1 µm pre-contact) — 1e-6 relative. The rubber's own
    /// energy balance (friction as an external force) holds to the trapezoidal rule's
    /// O(Δt²), bounded at 1e-4. The slipping steps take the exact (unsymmetric) tangent:
    /// Newton needs few iterations per step.
    #[test]
    fn coulomb_on_a_flat_surface_gives_mu_c() {
        let [length, pressure, speed, t_press, ..] = COULOMB_STRIP;
        let cell = coulomb_strip(0.3, 2);
        let contact = cell.contact.clone().unwrap();
        let model = Model::new(cell).unwrap();
        let times = sliding_times(t_press, length, speed, 2, 10);
        let sol = solve(&model, &FeNumerics::default(), &times).unwrap();
        let f = friction(&sol, &contact, 2, length).unwrap();
        let rel = |a: f64, b: f64| ((a - b) / b).abs();
        assert!(
            rel(f.normal_force, pressure * length) < 1e-6,
            "F_N {}",
            f.normal_force
        );
        assert!(rel(f.mu_force, 0.3) < 1e-6, "μ_F {}", f.mu_force);
        assert!(rel(f.mu_energy, 0.3) < 1e-6, "μ_E {}", f.mu_energy);
        assert!(f.dissipated.abs() < 1e-9 * f.interface_dissipated);
        let last = sol.steps.last().unwrap();
        assert!(
            last.energy_balance_error().abs() < 1e-4,
            "{}",
            last.energy_balance_error()
        );
        let worst = sol.steps[10..].iter().map(|s| s.iterations).max().unwrap();
        assert!(
            worst <= 8,
            "Newton iterations per sliding step up to {worst}"
        );
    }
}
