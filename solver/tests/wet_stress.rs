//! Stress (issue #5): over random valid tire-film scenes — speeds 5–100 m/s, standing water
//! 0.1–20 mm, inflation 100–400 kPa, pavement roughness 0–3 mm rms, laminar or turbulent
//! film (Hirs/Blasius, `water.turbulence`; a third of the cases) — a run either converges
//! with finite forces, a closed water balance and p ≥ 0, or returns a typed
//! `WetError` (`NotConverged`, `Singular`, or a failed pseudo-transient fallback carrying
//! both failures) whose residual histories are finite: never a panic,
//! never NaN, never an `InvalidInput` for valid input. Coarse grids (8–12 cells, 12–16 steps)
//! keep the case count affordable (24 cases ≈ 6 s; with the fixed seed 22 converge — 10 of
//! them turbulent — and the 2 others, both rough and laminar, fail typed).

use proptest::prelude::*;
use skid_solver::surface::{generate, GaussianAmplitude, GaussianParams, Grid, SurfaceParams};
use skid_solver::wet::coupled::NewtonSettings;
use skid_solver::wet::steady::{steady, Patterns, SteadySettings};
use skid_solver::wet::transient::{transient, Strip, TransientSettings};
use skid_solver::wet::{TireFilm, WetError};

/// A typed failure must carry a finite history (the solver never hands back NaN).
fn typed(e: &WetError) -> Result<(), TestCaseError> {
    match e {
        WetError::NotConverged {
            residual, history, ..
        } => {
            prop_assert!(!residual.is_nan(), "residual NaN: {e}");
            prop_assert!(history.iter().all(|r| !r.is_nan()), "NaN in history: {e}");
            Ok(())
        }
        WetError::MarchFailed {
            steady_residual,
            history,
            dt,
            last,
            ..
        } => {
            prop_assert!(
                !steady_residual.is_nan() && !dt.is_nan(),
                "NaN in the march: {e}"
            );
            prop_assert!(history.iter().all(|r| !r.is_nan()), "NaN in history: {e}");
            typed(last)
        }
        WetError::FallbackFailed {
            continuation,
            march,
        } => {
            typed(continuation)?;
            typed(march)
        }
        WetError::Singular { .. } => Ok(()),
        // the stress runs do not probe for a graded zone
        WetError::NoInletZone { .. } => Err(TestCaseError::fail(format!("no probe asked: {e}"))),
        WetError::InvalidInput { .. } => {
            Err(TestCaseError::fail(format!("valid input refused: {e}")))
        }
    }
}

proptest! {
    // A fixed seed keeps CI deterministic; PROPTEST_RNG_SEED and PROPTEST_CASES explore more.
    #![proptest_config(ProptestConfig {
        cases: 24,
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x00c0_ffee),
        ..ProptestConfig::default()
    })]

    #[test]
    fn tire_film_converges_or_fails_typed(
        speed in 5.0..100.0f64,
        depth_mm in 0.1..20.0f64,
        inflation_kpa in 100.0..400.0f64,
        rms_mm in prop_oneof![Just(0.0), 0.0..3.0f64],
        cells in 8usize..=12,
        seed in 0u64..1000,
        turbulent in prop::bool::weighted(1.0 / 3.0),
    ) {
        let mut p = skid_solver::test_problems::tire_film_inflated(cells, speed, depth_mm * 1e-3, inflation_kpa * 1e3);
        if turbulent {
            p.turbulence = Some(skid_solver::wet::turbulence::Turbulence::blasius(998.21));
        }
        let t = TireFilm::new(&p).expect("valid by construction");
        let steady_settings = SteadySettings::default();
        let outcome = if rms_mm == 0.0 {
            let r = vec![0.0; t.len()];
            steady(&t, &r, &steady_settings, &mut Patterns::default()).map(|(s, _)| (s, r, 0.0))
        } else {
            let surface = generate(&SurfaceParams::Gaussian(GaussianParams {
                amplitude: GaussianAmplitude::Rms(rms_mm * 1e-3),
                correlation_length: None,
                grid: Grid { length: 0.5, width: Some(0.1), spacing: 2e-3, seed },
            }))
            .expect("valid grid");
            let steps = cells + 4;
            let strip = Strip::from_surface(&surface, &t, steps).expect("complete surface");
            let settings = TransientSettings {
                steps,
                average_from: cells,
                steady: steady_settings,
                newton: NewtonSettings { tolerance: 1e-6, max_iterations: 60 },
                max_halvings: 1,
                snapshot_step: None,
            };
            transient(&t, &strip, &settings).map(|run| {
                (run.final_state.clone(), run.final_roughness.clone(), run.mass_error)
            })
        };
        match outcome {
            Ok((s, r, mass_error)) => {
                let f = skid_solver::wet::forces::tire_forces(&t, &s, &r);
                for v in [f.lift, f.contact_load, f.viscous_drag, f.pressure_drag, f.min_film] {
                    prop_assert!(v.is_finite(), "non-finite force in {f:?}");
                }
                // The film's total drag on the tire is ≥ 0: with ambient pressure on the
                // boundary the film pushes the tire and the pavement with opposite forces, and
                // the pavement's power −F·V is the film's dissipation, ≥ 0. Its viscous part
                // alone is not bounded on coarse grids: a lifted film's Poiseuille shear
                // (h/2)∂p/∂x and its pressure drag nearly cancel and are under-resolved apart
                // (5 m/s, 0.1 mm water, 100 kPa, smooth, linear-gap faces: viscous −38.3 /
                // −1.7 / 1.9 / 3.6 N at 8 / 16 / 32 / 64 cells, the sum 47.8 / 11.1 / 7.1 /
                // 5.4 N; docs/models/wet.md, "Face conductance"). Until session 13 this
                // asserted viscous ≥ 0, which held while coarse films rested on h_min.
                let total = f.viscous_drag + f.pressure_drag;
                prop_assert!(total >= 0.0, "negative total drag {total} ({f:?})");
                prop_assert!(mass_error <= 1e-3, "water balance {mass_error:e}");
                // p ≥ 0 to within the Newton tolerance on the complementarity rows
                prop_assert!(s.pressure.iter().all(|p| *p >= -1e-6), "negative pressure");
            }
            Err(e) => typed(&e)?,
        }
    }
}
