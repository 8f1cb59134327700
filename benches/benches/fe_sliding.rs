//! FE sliding (issue #7 target): a 2-D periodic sliding run — graded mesh, 0.1 mm elements
//! at the contact face (20 per 2 mm pitch), 10 pitches slid — in under 30 s. The run is the
//! canonical `fe-sliding-2d` scene at its full level (80 steps per pitch, the default chosen
//! from the time-step ladder of docs/reports/convergence.md) at one speed, 30 mph: the press
//! to 24 psi, then the sliding, then μ from energy and force.

use criterion::{criterion_group, criterion_main, Criterion};

/// A canonical scene's first point and its inline rubber.
fn scene_and_rubber(name: &str) -> (skid_spec::Scene, skid_solver::material::Material) {
    let set = skid_spec::scenes::canonical(name)
        .expect("a canonical scene")
        .expect("it resolves");
    let scene = set.points[0].clone();
    let material = scene
        .tire
        .as_ref()
        .expect("the scene has a tire")
        .rubber
        .material()
        .expect("the scene's inline rubber")
        .clone();
    (scene, material)
}

fn bench(c: &mut Criterion) {
    let (mut scene, material) = scene_and_rubber("fe-sliding-2d");
    scene.conditions.speeds.truncate(1);
    let surface = skid_solver::surface::generate(&scene.pavement.surface).expect("the lattice");
    c.bench_function("fe/sliding_2d_full_one_speed", |b| {
        b.iter(|| {
            skid_validation::fe_sliding::run(&scene, &material, &surface).expect("sliding run")
        })
    });
    // The same run with Coulomb friction μ_c = 0.3 at the contact (no target): the slipping
    // tangent is unsymmetric, so every iteration factorises by sparse LU instead of Cholesky.
    scene.numerics.fe.contact_friction = 0.3;
    c.bench_function("fe/sliding_2d_full_one_speed_coulomb", |b| {
        b.iter(|| {
            skid_validation::fe_sliding::run(&scene, &material, &surface).expect("sliding run")
        })
    });
}

/// The tire footprint behind `numerics.hysteresis.pressure: fe` (issue #7, no target): the
/// canonical `hysteresis-footprint` scene's section at its full level (300 × (5 + 2) Q4,
/// 20 ramp steps), inflated and loaded onto a flat ground.
fn footprint(c: &mut Criterion) {
    let (scene, material) = scene_and_rubber("hysteresis-footprint");
    c.bench_function("fe/footprint_lwst_300", |b| {
        b.iter(|| skid_validation::fe_footprint::run(&scene, &material).expect("footprint"))
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = bench, footprint
}
criterion_main!(benches);
