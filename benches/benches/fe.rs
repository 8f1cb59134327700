//! FE core (issue #6 targets): one Newton iteration — tangent assembly + sparse Cholesky
//! factorisation + solve — of a 3-D 40×40×10 H8 block (≈ 55 000 dofs, 45 387 free) under
//! 1 s, and of a 2-D 400×40 Q4 strip under 0.1 s, on 2 cores. Each part is timed on its
//! own too. The law has every part (Mooney–Rivlin + two Prony branches + Ogden–Roxburgh).
//! Memory (factor entries × 8 B) is printed once per mesh.

use criterion::{criterion_group, criterion_main, Criterion};
use skid_solver::fe::test_problems::{block_compression_shear, laws};
use skid_solver::fe::{Kind, LinearSolver, Model};

fn block(kind: Kind) -> Model {
    let law = laws()[3].1.clone();
    let p = if kind == Kind::Hex8 {
        block_compression_shear(kind, [0.05, 0.05, 0.01], [40, 40, 10], 4.0, law, 0.05, 0.05)
    } else {
        block_compression_shear(kind, [0.4, 0.04, 0.0], [400, 40, 1], 4.0, law, 0.05, 0.05)
    };
    Model::new(p.expect("a valid block")).expect("a valid model")
}

fn bench(c: &mut Criterion) {
    for (kind, name) in [(Kind::Hex8, "3d_40x40x10"), (Kind::Quad4, "2d_400x40")] {
        let model = block(kind);
        let states = model.initial_states();
        let u = vec![0.0; model.dofs.len()];
        let f = vec![0.0; model.dofs.len()];
        let mut linear = LinearSolver::new(&model).expect("symbolic");
        let a = model
            .assemble(&u, &states, 0.01, true, None, &f)
            .expect("assembly");
        eprintln!(
            "fe/{name}: {} equations, {} tangent entries (lower, before summing), factor {} entries = {:.0} MB",
            model.equations,
            a.values.len(),
            linear.factor_entries(),
            linear.factor_entries() as f64 * 8.0 / 1e6
        );
        c.bench_function(&format!("fe/assembly_{name}"), |b| {
            b.iter(|| {
                model
                    .assemble(&u, &states, 0.01, true, None, &f)
                    .expect("assembly")
            })
        });
        c.bench_function(&format!("fe/factorize_{name}"), |b| {
            b.iter(|| {
                linear.factorize(&a.values, 0, 0).expect("factorisation");
            })
        });
        {
            let fac = linear.factorize(&a.values, 0, 0).expect("factorisation");
            c.bench_function(&format!("fe/solve_{name}"), |b| {
                b.iter(|| fac.solve(&a.residual))
            });
        }
        c.bench_function(&format!("fe/newton_iteration_{name}"), |b| {
            b.iter(|| {
                let a = model
                    .assemble(&u, &states, 0.01, true, None, &f)
                    .expect("assembly");
                linear
                    .factorize(&a.values, 0, 0)
                    .expect("factorisation")
                    .solve(&a.residual)
            })
        });
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = bench
}
criterion_main!(benches);
