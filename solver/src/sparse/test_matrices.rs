//! Small sparse matrices for the factorisation tests: a two-field grid operator with an
//! unsymmetric pattern (the shape of the condensed film Jacobian) and a star whose leaves
//! have zero diagonals.

use faer::sparse::Pair;

/// Deterministic numbers in [-1, 1) (a 64-bit LCG; the tests need no quality).
pub fn lcg(state: &mut u64) -> f64 {
    *state = state
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    ((*state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
}

/// An unsymmetric matrix on an nx × ny grid with `fields` unknowns per node, coupled to
/// the four neighbours (one-sided: a node's first field sees its neighbours' fields, the
/// second only its own node and the neighbours' second field — an unsymmetric pattern
/// like the condensed film Jacobian's), with random values and a diagonal of `diag`.
pub fn grid_matrix(
    nx: usize,
    ny: usize,
    diag: f64,
    seed: u64,
) -> (Vec<Pair<usize, usize>>, Vec<f64>, usize) {
    let n = 2 * nx * ny;
    let mut st = seed;
    let (mut pairs, mut vals) = (Vec::new(), Vec::new());
    for j in 0..ny {
        for i in 0..nx {
            let k = i + nx * j;
            let mut nb = vec![k];
            if i > 0 {
                nb.push(k - 1);
            }
            if i + 1 < nx {
                nb.push(k + 1);
            }
            if j > 0 {
                nb.push(k - nx);
            }
            if j + 1 < ny {
                nb.push(k + nx);
            }
            for &q in &nb {
                for (r, c) in [(2 * k, 2 * q), (2 * k, 2 * q + 1), (2 * k + 1, 2 * q + 1)] {
                    pairs.push(Pair::new(r, c));
                    vals.push(lcg(&mut st) + if r == c { diag } else { 0.0 });
                }
            }
            pairs.push(Pair::new(2 * k + 1, 2 * k));
            vals.push(lcg(&mut st));
        }
    }
    (pairs, vals, n)
}

/// A hub (index 0, diagonal 4) and `leaves` leaves, each leaf i with a zero diagonal and a
/// private partner p (diagonal 1, coupled to the leaf by 1 and to the hub by ½ both ways):
/// every leaf–partner block [[0, 1], [1, 1]] has determinant −1, so the matrix is
/// nonsingular, but a leaf eliminated as a supernode of its own has no pivot.
pub fn star(leaves: usize) -> (Vec<Pair<usize, usize>>, Vec<f64>, usize) {
    let n = 1 + 2 * leaves;
    let (mut pairs, mut vals) = (vec![Pair::new(0, 0)], vec![4.0]);
    for i in 1..=leaves {
        let p = leaves + i;
        for (r, c, v) in [
            (i, i, 0.0),
            (i, p, 1.0),
            (p, i, 1.0),
            (p, p, 1.0),
            (p, 0, 0.5),
            (0, p, 0.5),
        ] {
            pairs.push(Pair::new(r, c));
            vals.push(v);
        }
    }
    (pairs, vals, n)
}
