//! Small sparse helpers on faer's compressed-column matrices (full symmetric storage).

use faer::sparse::{SparseColMat, Triplet};

use crate::error::{Error, Result};

/// Sparse matrix type used throughout: compressed columns, `usize` indices, f64.
pub type SpMat = SparseColMat<usize, f64>;

/// y = A x (A in compressed columns; both triangles stored for symmetric matrices).
pub fn matvec(a: &SpMat, x: &[f64], y: &mut [f64]) {
    y.iter_mut().for_each(|v| *v = 0.0);
    matvec_add(a, x, 1.0, y);
}

/// y += alpha A x.
pub fn matvec_add(a: &SpMat, x: &[f64], alpha: f64, y: &mut [f64]) {
    let r = a.as_ref();
    let (rows, vals) = (r.symbolic().row_idx(), r.val());
    for (j, &xj) in x.iter().enumerate().take(r.ncols()) {
        if xj == 0.0 {
            continue;
        }
        let s = alpha * xj;
        for p in r.symbolic().col_range(j) {
            y[rows[p]] += vals[p] * s;
        }
    }
}

/// Diagonal of a square sparse matrix.
pub fn diagonal(a: &SpMat) -> Vec<f64> {
    let r = a.as_ref();
    let mut d = vec![0.0; r.ncols()];
    for (j, dj) in d.iter_mut().enumerate() {
        for p in r.symbolic().col_range(j) {
            if r.symbolic().row_idx()[p] == j {
                *dj += r.val()[p];
            }
        }
    }
    d
}

/// Builds an nrows × ncols matrix from triplets (duplicates summed).
pub fn from_triplets(
    nrows: usize,
    ncols: usize,
    t: &[Triplet<usize, usize, f64>],
) -> Result<SpMat> {
    SparseColMat::try_new_from_triplets(nrows, ncols, t)
        .map_err(|e| Error::Other(format!("sparse assembly failed: {e:?}")))
}

/// The symmetric part ½(A + Aᵀ) of a square matrix whose pattern is symmetric, on A's pattern.
///
/// Why: element matrices are symmetrised before scattering, but an entry and its transpose can
/// still be sums of the same contributions in different orders (rigid-link terms of the vehicle:
/// 32 of 221 324 entries of the default model's K differed by one ulp). The Cholesky reads one
/// triangle and the fused right-hand side ([`crate::dynamics::hht::FusedMatrices`]) stores only the
/// upper one when the matrices are exactly symmetric, so exact symmetry keeps both consistent.
/// Pairs that are already equal are returned bit for bit (½(x + x) = x); an entry without a
/// stored transpose is kept.
pub fn symmetrised(a: SpMat) -> SpMat {
    let r = a.as_ref();
    let (cp, ri, va) = (r.symbolic().col_ptr(), r.symbolic().row_idx(), r.val());
    let n = r.ncols();
    if r.nrows() != n || r.symbolic().col_nnz().is_some() {
        return a;
    }
    let mut vals = va.to_vec();
    let mut changed = false;
    for j in 0..n {
        for p in cp[j]..cp[j + 1] {
            let i = ri[p];
            if i >= j {
                continue;
            }
            // the transpose (j, i) in column i (rows sorted)
            if let Ok(q) = ri[cp[i]..cp[i + 1]].binary_search(&j) {
                let q = cp[i] + q;
                if va[p] != va[q] {
                    let v = 0.5 * (va[p] + va[q]);
                    vals[p] = v;
                    vals[q] = v;
                    changed = true;
                }
            }
        }
    }
    if !changed {
        return a;
    }
    SparseColMat::new(
        r.symbolic().to_owned().expect("copy of a valid pattern"),
        vals,
    )
}

/// alpha A + beta B for matrices of the same shape.
pub fn lin_comb(alpha: f64, a: &SpMat, beta: f64, b: &SpMat) -> Result<SpMat> {
    let mut t = Vec::with_capacity(a.compute_nnz() + b.compute_nnz());
    for (s, m) in [(alpha, a), (beta, b)] {
        if s == 0.0 {
            continue;
        }
        let r = m.as_ref();
        for j in 0..r.ncols() {
            for p in r.symbolic().col_range(j) {
                t.push(Triplet::new(r.symbolic().row_idx()[p], j, s * r.val()[p]));
            }
        }
    }
    from_triplets(a.nrows(), a.ncols(), &t)
}

/// Dense copy (for small models and tests).
pub fn to_dense(a: &SpMat) -> faer::Mat<f64> {
    let r = a.as_ref();
    let mut d = faer::Mat::<f64>::zeros(r.nrows(), r.ncols());
    for j in 0..r.ncols() {
        for p in r.symbolic().col_range(j) {
            d[(r.symbolic().row_idx()[p], j)] += r.val()[p];
        }
    }
    d
}

#[cfg(test)]
mod tests {
    use super::*;

    // An entry and its transpose that differ by one ulp become their mean in both places; pairs
    // already equal (and the diagonal) are kept bit for bit.
    #[test]
    fn symmetrised_evens_out_rounding_and_keeps_equal_pairs() {
        let x = 98000.0000000004_f64;
        let y = f64::from_bits(x.to_bits() - 1);
        let t = [
            Triplet::new(0, 0, 3.0),
            Triplet::new(0, 1, x),
            Triplet::new(1, 0, y),
            Triplet::new(1, 2, 0.1 + 0.2),
            Triplet::new(2, 1, 0.1 + 0.2),
            Triplet::new(2, 2, 7.0),
        ];
        let a = symmetrised(from_triplets(3, 3, &t).unwrap());
        let at = |i: usize, j: usize| a.as_ref().get(i, j).copied().unwrap();
        assert_eq!(at(0, 1).to_bits(), at(1, 0).to_bits());
        assert!(at(0, 1) == x || at(0, 1) == y, "{} vs {x}, {y}", at(0, 1));
        assert_eq!(at(1, 2).to_bits(), (0.1_f64 + 0.2).to_bits());
        assert_eq!(at(2, 1).to_bits(), (0.1_f64 + 0.2).to_bits());
        assert_eq!((at(0, 0), at(2, 2)), (3.0, 7.0));
    }
}
