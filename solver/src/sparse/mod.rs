//! Sparse-matrix plumbing shared by the FE and wet Newton solvers: the map from an
//! assembly-order list of (row, col) entries onto the CSC value array of its pattern, so that
//! each iteration scatters its values into one reused array (faer's `Argsort` route builds a
//! new matrix, and clones the symbolic structure, every time).

pub mod checked_lu;
pub mod symmetric_lu;
#[cfg(test)]
pub(crate) mod test_matrices;

use faer::sparse::{Pair, SymbolicSparseColMat};

/// The CSC slot of every (row, col) pair (duplicates share a slot; their values are summed
/// by the caller's scatter). Rows are sorted within each column of a faer symbolic matrix,
/// so a binary search finds each. An error names a pair missing from the pattern or a
/// pattern too large for 32-bit slots.
pub fn csc_slots(
    symbolic: &SymbolicSparseColMat<usize>,
    pairs: &[Pair<usize, usize>],
) -> Result<Vec<u32>, String> {
    let col_ptr = symbolic.col_ptr();
    let rows = symbolic.row_idx();
    if rows.len() > u32::MAX as usize {
        return Err(format!(
            "{} matrix entries exceed the 2^32 slot index",
            rows.len()
        ));
    }
    pairs
        .iter()
        .map(|p| {
            let (lo, hi) = (col_ptr[p.col], col_ptr[p.col + 1]);
            rows[lo..hi]
                .binary_search(&p.row)
                .map(|i| (lo + i) as u32)
                .map_err(|_| format!("pattern entry ({}, {}) not in the matrix", p.row, p.col))
        })
        .collect()
}

/// Sum `values` (assembly order) into `csc` through `slots`.
pub fn scatter(slots: &[u32], values: &[f64], csc: &mut [f64]) {
    csc.fill(0.0);
    for (&slot, &v) in slots.iter().zip(values) {
        csc[slot as usize] += v;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The scattered values equal faer's own assembly of the same pairs (duplicates summed).
    #[test]
    fn scatter_matches_faer_assembly() {
        let pairs =
            [(2, 0), (0, 0), (1, 1), (2, 0), (0, 2), (1, 2), (1, 1)].map(|(r, c)| Pair::new(r, c));
        let values = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0];
        let (sym, argsort) = SymbolicSparseColMat::try_new_from_indices(3, 3, &pairs).unwrap();
        let faer_values =
            faer::sparse::SparseColMat::new_from_argsort(sym.clone(), &argsort, &values)
                .unwrap()
                .val()
                .to_vec();
        let slots = csc_slots(&sym, &pairs).unwrap();
        let mut ours = vec![f64::NAN; sym.row_idx().len()];
        scatter(&slots, &values, &mut ours);
        assert_eq!(ours, faer_values);
    }
}
