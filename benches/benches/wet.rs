//! Reynolds solver: one steady pressure solve of a 2-D pad on 100 × 100 cells (assembly +
//! sparse Cholesky + solve), and the coupled steady tire film (film, cavitation, spring bed,
//! contact and load balance by Newton) on 48 × 48 and 100 × 100 cells, 30 mph, 1 mm of water
//! (both grid-sequenced since session 9: through 24² and 50², 25²), and the 48² film with the
//! turbulent-film correction (Hirs/Blasius, session 12: what the option costs). The issue #5
//! target is the tire on 101² nodes in under 50 ms (docs/performance.md says how far off).
//! And a rough transient (session 17): the tire at 45 mph over 1 mm of water on a pavement of
//! 1 mm rms with a 20 mm correlation length, 24² cells and 48 steps
//! (`test_problems::rough_power_balance`, the problem of check
//! `wet.tire.rough_power_balance_refinement`), for the 101² × 1500-step target.

use criterion::{criterion_group, criterion_main, Criterion};
use skid_solver::wet::steady::{steady, Patterns, SteadySettings};
use skid_solver::wet::{inclined_pad, InclinedPad, TireFilm, Wedge};

fn bench(c: &mut Criterion) {
    let pad = InclinedPad {
        length: 0.1,
        width: Some(0.1),
        inlet_gap: 2.2e-4,
        outlet_gap: 1e-4,
    };
    c.bench_function("wet/pad_steady_100x100", |b| {
        b.iter(|| inclined_pad(&pad, 13.4, 1e-3, 100, 100, Wedge::Upwind).expect("solve"))
    });
    let mph = skid_solver::units::MPH;
    for (name, params) in [
        (
            "tire_steady_48x48",
            skid_solver::test_problems::tire_film(48, 30.0 * mph, 1e-3),
        ),
        (
            "tire_steady_100x100",
            skid_solver::test_problems::tire_film(100, 30.0 * mph, 1e-3),
        ),
        (
            "tire_steady_turbulent_48x48",
            skid_solver::test_problems::tire_film_turbulent(48, 30.0 * mph, 1e-3),
        ),
    ] {
        let tire = TireFilm::new(&params).expect("valid tire film");
        let smooth = vec![0.0; tire.len()];
        c.bench_function(&format!("wet/{name}"), |b| {
            b.iter(|| {
                steady(
                    &tire,
                    &smooth,
                    &SteadySettings::default(),
                    &mut Patterns::default(),
                )
                .expect("steady tire film")
            })
        });
    }
}

fn bench_transient(c: &mut Criterion) {
    c.bench_function("wet/tire_transient_rough_24x24", |b| {
        b.iter(|| skid_solver::test_problems::rough_power_balance(24).expect("rough transient"))
    });
}

/// One Newton iteration of a rough time step (session 23): the third step of
/// `test_problems::rough_step` (30 mph, 0.5 mm rms correlated pavement) from its conformed
/// start, with the Jacobian's pattern and symbolic LU built once as a run builds them — the
/// unit cost behind the iteration counts of docs/performance.md (≈ 12 per step at 40², 52 at
/// 100²). Measured: `coupled::solve` with a budget of one iteration, i.e. the start's
/// assembly, the condensed LU and its solves, the line search's trial residuals and the
/// accepted trial's assembly.
fn bench_newton_iteration(c: &mut Criterion) {
    use skid_solver::wet::coupled::{solve, NewtonSettings, System};
    for cells in [40, 100] {
        let p = skid_solver::test_problems::rough_step(cells).expect("rough step");
        let sys = System::time_step(&p.film, &p.roughness, &p.old_flux, p.dt);
        let one = NewtonSettings {
            tolerance: 1e-8,
            max_iterations: 1,
        };
        let mut pattern = None;
        c.bench_function(&format!("wet/tire_newton_iteration_{cells}x{cells}"), |b| {
            b.iter(|| {
                let e = solve(&sys, &p.start, &one, &mut pattern, "bench", 3)
                    .expect_err("one iteration does not converge a rough step");
                assert_eq!(e.iterations(), 1);
            })
        });
    }
}

/// The numeric factorisation of one condensed Newton matrix of that rough step (session 25),
/// by faer's partial-pivoting sparse LU (COLAMD order, symbolic analysis reused) and by
/// skid's multifrontal LU with restricted pivoting (`sparse::symmetric_lu`, AMD order of
/// A + Aᵀ, analysis reused): the choice `sparse::checked_lu` makes, measured.
fn bench_film_lu(c: &mut Criterion) {
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::sparse::linalg::lu::{factorize_symbolic_lu, LuSymbolicParams, NumericLu};
    use faer::sparse::linalg::SupernodalThreshold;
    use faer::sparse::SparseColMatRef;
    use skid_solver::sparse::symmetric_lu::SymmetricPatternLu;
    use skid_solver::wet::coupled::{condensed_matrix, System};
    for cells in [40, 100] {
        let p = skid_solver::test_problems::rough_step(cells).expect("rough step");
        let sys = System::time_step(&p.film, &p.roughness, &p.old_flux, p.dt);
        let (pattern, values) = condensed_matrix(&sys, &p.start).expect("condensed matrix");
        let symbolic = factorize_symbolic_lu(
            pattern.as_ref(),
            LuSymbolicParams {
                supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SUPERNODAL,
                ..Default::default()
            },
        )
        .expect("symbolic LU");
        let par = faer::Par::Seq;
        let mut scratch =
            MemBuffer::new(symbolic.factorize_numeric_lu_scratch::<f64>(par, Default::default()));
        let mut numeric = NumericLu::new();
        c.bench_function(&format!("wet/film_lu_faer_{cells}x{cells}"), |b| {
            b.iter(|| {
                let a = SparseColMatRef::new(pattern.as_ref(), &values);
                symbolic
                    .factorize_numeric_lu(
                        &mut numeric,
                        a,
                        par,
                        MemStack::new(&mut scratch),
                        Default::default(),
                    )
                    .map(|_| ())
                    .expect("faer LU")
            })
        });
        let mut lu = SymmetricPatternLu::new(pattern.as_ref()).expect("analysis");
        c.bench_function(&format!("wet/film_lu_multifrontal_{cells}x{cells}"), |b| {
            b.iter(|| lu.factorize(&values).expect("multifrontal LU"))
        });
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = bench, bench_transient, bench_newton_iteration, bench_film_lu
}
criterion_main!(benches);
