//! Hysteresis friction from a sliding run (dissertation eqs. 1.6–1.8, §2.2.5), two ways:
//!
//! - **energy:** $\mu_E = \Delta E_{diss} / (l_s F_N)$ — the viscous energy dissipated in the
//!   rubber over a sliding distance $l_s$, over the mean normal load;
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
    /// Viscous energy dissipated in the window (J).
    pub dissipated: f64,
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
    Some(Friction {
        mu_energy: dissipated / (distance * normal),
        mu_force: tangential / normal,
        normal_force: normal,
        tangential_force: tangential,
        dissipated,
        drive_work: drive,
        stored_change: (last.stored + last.mullins) - (first.stored + first.mullins),
        distance,
    })
}
