//! Where a graded grid should refine (issue #5; session 20): the film's inlet zone, located
//! from a probe film so that `numerics.wet.grading.at: auto` needs no prior run.
//!
//! The grid dependence of the tire film is along x, at its inlet zone, where the water wedge
//! ahead of the tire meets the footprint and the pressure rises over ≈ 0.5 mm
//! (docs/models/wet.md, "Session 18: the grid dependence is along x"). That zone moves with
//! the tire (inflation, width, load set the patch), less with speed and water depth. Sessions
//! 18–19 placed it by hand at the steepest pressure rise of a 400-cell uniform run (−90.6 mm
//! for the §3.4 tire at 30 and 65 mph). [`inlet_zone`] does the same run: the steady film
//! over the smooth pavement on a uniform probe grid of [`PROBE_CELLS_X`] × [`PROBE_CELLS_Y`]
//! cells, and the face of the centre row across which the film pressure rises fastest.
//! On the field tire at 30 mph the located point is −89.3 / −92.1 / −92.5 / −92.7 mm on
//! 100 / 200 / 400 / 800 cells along x (16 across; 8 across gives the same −92.5 mm at 400):
//! at 400 cells within half a probe cell (0.9 mm) of the 800-cell point, inside the 2 mm
//! zones the canonical graded scene uses.

use super::error::WetError;
use super::steady::{steady, Patterns, SteadySettings};
use super::tire::{FluxScheme, TireFilm, TireFilmParams};

/// Cells along x of the probe film (skid's choice, session 20: the located point moves by
/// 0.2 mm from 400 to 800 cells and by 3 mm from 100 to 400 on the field tire, see the
/// module notes; a 400 × 8 probe's steady solve takes ≈ 0.4 s).
pub const PROBE_CELLS_X: usize = 400;

/// Cells across of the probe film (skid's choice, session 20: 8 and 16 across locate the
/// same face on the field tire at 400 cells; the inlet zone is a feature along x).
pub const PROBE_CELLS_Y: usize = 8;

/// The located zone.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InletZone {
    /// x of the steepest pressure rise from the patch centre (m; negative ahead of it).
    pub at: f64,
    /// The rise there, ∂p/∂x (Pa/m).
    pub steepest_rise: f64,
    /// The probe's cells along x and across.
    pub probe_cells: (usize, usize),
}

/// Locate the inlet zone of the film `params` describes: its steady film over the smooth
/// pavement on a uniform [`PROBE_CELLS_X`] × [`PROBE_CELLS_Y`] grid with the first-order
/// upwind wedge (the grid, any grading and the wedge of `params` replaced; every physical
/// setting kept) solved with `settings`, and on the node
/// row nearest the centre line the face between nodes i, i + 1 with the largest
/// $(p_{i+1} - p_i)/(x_{i+1} - x_i)$; the zone is that face's midpoint. A probe that does not
/// converge returns its typed error; a film with no pressure rise anywhere
/// ([`WetError::NoInletZone`]) has no zone to refine.
pub fn inlet_zone(
    params: &TireFilmParams,
    settings: &SteadySettings,
) -> Result<InletZone, WetError> {
    // the first-order wedge: on a uniform grid the second-order one falls to the floor
    // solution of the smooth film (docs/models/wet.md, "Session 19"), whose pressure rise
    // is not the inlet zone's
    let probe = TireFilmParams {
        cells_x: PROBE_CELLS_X,
        cells_y: PROBE_CELLS_Y,
        grading: None,
        scheme: FluxScheme::Upwind,
        ..params.clone()
    };
    let t = TireFilm::new(&probe)?;
    let smooth = vec![0.0; t.len()];
    let (state, _) = steady(&t, &smooth, settings, &mut Patterns::default())?;
    let (nxn, nyn) = t.grid.shape();
    let j = (0..nyn)
        .min_by(|&a, &b| t.grid.y(a).abs().total_cmp(&t.grid.y(b).abs()))
        .unwrap_or(0);
    let (a, ph) = (t.scales.a, t.scales.p_h);
    let row = &state.pressure[j * nxn..(j + 1) * nxn];
    let (i, rise) = (0..nxn - 1)
        .map(|i| {
            let dx = (t.grid.x(i + 1) - t.grid.x(i)) * a;
            (i, (row[i + 1] - row[i]) * ph / dx)
        })
        .fold(
            (0, f64::NEG_INFINITY),
            |best, c| if c.1 > best.1 { c } else { best },
        );
    if !(rise > 0.0) {
        return Err(WetError::NoInletZone { largest_rise: rise });
    }
    Ok(InletZone {
        at: 0.5 * (t.grid.x(i) + t.grid.x(i + 1)) * a,
        steepest_rise: rise,
        probe_cells: (PROBE_CELLS_X, PROBE_CELLS_Y),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The probe finds the inlet zone sessions 18–19 placed by hand: on the §3.4 tire at
    /// 65 mph with 1 mm of water (`test_problems::tire_film`), the steepest rise of a
    /// 400-cell uniform film lies at −90.6 mm; the probe's face midpoint is within one probe
    /// cell (0.88 mm) of it, and where the film is (x < −L/2 + the inlet) — a point from which
    /// the canonical zone of `test_problems::inlet_zone_grading` (−93 mm, 2 mm wide) is at most
    /// 2.5 mm away. A graded or second-order `params` is probed on the uniform first-order
    /// film (grading and wedge replaced), so the answer does not depend on them.
    #[test]
    fn the_probe_finds_the_inlet_zone() {
        let p = crate::test_problems::tire_film(40, 65.0 * crate::units::MPH, 1e-3);
        let settings = SteadySettings::default();
        let zone = inlet_zone(&p, &settings).unwrap();
        let cell = (p.inlet + p.outlet) / PROBE_CELLS_X as f64;
        assert!(
            (zone.at + 0.0906).abs() < cell,
            "zone at {} mm",
            zone.at * 1e3
        );
        assert!(zone.steepest_rise > 0.0);
        let graded = TireFilmParams {
            grading: Some(crate::test_problems::inlet_zone_grading()),
            ..p.clone()
        };
        assert_eq!(inlet_zone(&graded, &settings).unwrap(), zone);
        let second_order = TireFilmParams {
            scheme: FluxScheme::Upwind2,
            ..p
        };
        assert_eq!(inlet_zone(&second_order, &settings).unwrap(), zone);
    }
}
