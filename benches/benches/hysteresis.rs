//! Hysteresis model hot paths (issue #4 targets): one μ_H(v) point under 20 µs; a
//! 100-speed curve for a 100-element patch under 50 ms. Plus a work–precision sweep of
//! the frequency integral's tolerance.

use criterion::{criterion_group, criterion_main, Criterion};
use skid_solver::hysteresis::{
    mu_hysteresis, mu_patch, HysteresisInput, Patch, PressureShape, SurfaceDescriptors,
};

use skid_solver::test_problems::{descriptors, material4 as material};

fn bench(c: &mut Criterion) {
    let m = material();
    let s = descriptors();
    for tol in [1e-4, 1e-8, 1e-10] {
        c.bench_function(&format!("hysteresis/point_rel_tol_{tol:e}"), |b| {
            b.iter(|| {
                mu_hysteresis(
                    &s,
                    &m,
                    &HysteresisInput {
                        speed: 17.88,
                        pressure: 165e3,
                        temperature: 293.15,
                        rel_tol: tol,
                    },
                )
                .expect("mu")
            })
        });
    }
    // 100-element patch: 0.1 m × 0.1 m at ξ∥ = 10 mm
    let s100 = SurfaceDescriptors { xi_par: 10e-3, ..s };
    let p = Patch {
        length: 0.1,
        width: 0.1,
        load: 1650.0,
    };
    c.bench_function("hysteresis/curve_100_speeds_100_elements_random", |b| {
        b.iter(|| {
            (0..100)
                .map(|k| {
                    mu_patch(
                        &s100,
                        &m,
                        &p,
                        &PressureShape::Random {
                            realisations: 8,
                            seed: 1,
                        },
                        5.0 + 0.5 * k as f64,
                        293.15,
                        1e-10,
                    )
                    .expect("mu")
                    .mu
                })
                .sum::<f64>()
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = bench
}
criterion_main!(benches);
