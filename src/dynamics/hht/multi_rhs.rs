//! Lockstep solves (issue 8): K right-hand sides through the simplicial factor in one pass over
//! `L` (each entry loaded once for all K; the K independent columns vectorise where a single
//! column's back solve is a latency-bound dot-product chain), plus the per-realisation sparse
//! pieces of a step on one column of such a batch.
//!
//! Batch layout: node-major, `y[k·K + j]` = column j at factor position k. The arithmetic of each
//! column, in the same order, is that of the single-column solves of [`SimplicialFactor`]
//! (`predict`, `predicted_at`, `finish`), so a realisation's results do not depend on the batch
//! (the single solve's skip of zero pivots only changes the sign of zeros).

use super::sparse_rhs::{closure_of, SimplicialFactor};

/// Columns per fixed-width group of the wide solves (a batch is padded to a multiple).
pub(crate) const LANES: usize = 4;

/// Work arrays of the sparse solves on one column (one per realisation, so that the realisations
/// of a batch can run in parallel on the shared factor).
pub(crate) struct ColumnWork {
    work: Vec<f64>,
    pub(super) mark: Vec<bool>,
    pub(super) list: Vec<usize>,
    /// Equations and node set of the last closure (the coupled set changes every few steps).
    key: Vec<usize>,
    nodes: Vec<usize>,
}

impl ColumnWork {
    /// Work arrays for a factor of n equations.
    pub fn new(n: usize) -> Self {
        Self {
            work: vec![0.0; n],
            mark: vec![false; n],
            list: Vec::new(),
            key: Vec::new(),
            nodes: Vec::new(),
        }
    }
}

impl SimplicialFactor {
    fn closure_in(&self, eqs: &[usize], w: &mut ColumnWork) -> Vec<usize> {
        if w.key != eqs {
            w.nodes = closure_of(&self.parent, &self.perm_inv, eqs, &mut w.mark, &mut w.list);
            w.key.clear();
            w.key.extend_from_slice(eqs);
        }
        std::mem::take(&mut w.nodes)
    }

    /// Row k of the batch `y` (`kk` wide), the rows after it, and column k of L below the
    /// diagonal as (offset of the row in those rows, value); with the diagonal value.
    #[allow(clippy::type_complexity)]
    fn column_parts<'y>(
        &'y self,
        y: &'y mut [f64],
        k: usize,
        kk: usize,
    ) -> (
        &'y mut [f64],
        &'y mut [f64],
        impl Iterator<Item = (usize, f64)> + 'y,
        f64,
    ) {
        let (a, c) = (self.col_ptr[k], self.col_ptr[k + 1]);
        let (head, tail) = y.split_at_mut((k + 1) * kk);
        let below = self.row_idx[a + 1..c]
            .iter()
            .zip(&self.val[a + 1..c])
            .map(move |(&i, &l)| ((i as usize - k - 1) * kk, l));
        (&mut head[k * kk..], tail, below, self.val[a])
    }

    /// Forward half of `A x = b` for K full right-hand sides: `y ← L⁻¹ P b` with `b` in original
    /// ordering and `y` in factor ordering, both n × K node-major; K a multiple of [`LANES`]
    /// (padded with zero columns): fixed-width inner loops the compiler vectorises.
    pub fn predict_wide(&self, b: &[f64], y: &mut [f64], kk: usize) {
        debug_assert_eq!(kk % LANES, 0);
        for (k, &e) in self.perm_fwd.iter().enumerate() {
            y[k * kk..(k + 1) * kk].copy_from_slice(&b[e * kk..(e + 1) * kk]);
        }
        for k in 0..self.n {
            let (xk, tail, below, d) = self.column_parts(y, k, kk);
            xk.iter_mut().for_each(|x| *x /= d);
            for (o, l) in below {
                let lanes = tail[o..o + kk].chunks_exact_mut(LANES);
                for (t, x) in lanes.zip(xk.chunks_exact(LANES)) {
                    for q in 0..LANES {
                        t[q] -= l * x[q];
                    }
                }
            }
        }
    }

    /// Back half for K columns, `y ← L⁻ᵀ y` (factor ordering, n × K node-major), K a multiple of
    /// [`LANES`]: per column the operations of the single-column back solve of `finish`.
    pub fn back_wide(&self, y: &mut [f64], kk: usize) {
        debug_assert_eq!(kk % LANES, 0);
        for k in (0..self.n).rev() {
            let (yk, tail, below, d) = self.column_parts(y, k, kk);
            for (o, l) in below {
                let lanes = yk.chunks_exact_mut(LANES);
                for (s, x) in lanes.zip(tail[o..o + kk].chunks_exact(LANES)) {
                    for q in 0..LANES {
                        s[q] -= l * x[q];
                    }
                }
            }
            yk.iter_mut().for_each(|s| *s /= d);
        }
    }

    /// The predictor of column j of the batch `y` (after [`Self::predict_multi`]) at equations
    /// `rows` (back solve on their ancestors only), as `predicted_at` for one column.
    pub fn predicted_at_column(
        &self,
        y: &[f64],
        kk: usize,
        j: usize,
        rows: &[usize],
        out: &mut [f64],
        w: &mut ColumnWork,
    ) {
        let nodes = self.closure_in(rows, w);
        for &k in &nodes {
            w.work[k] = y[k * kk + j];
        }
        for &k in nodes.iter().rev() {
            Self::back_at(&mut w.work, &self.col_ptr, &self.row_idx, &self.val, k);
        }
        for (o, &e) in out.iter_mut().zip(rows) {
            *o = w.work[self.perm_inv[e]];
        }
        for &k in &nodes {
            w.work[k] = 0.0;
        }
        w.nodes = nodes;
    }

    /// Adds the forward-solved sparse vector (values `vals` at equations `idx`, duplicates
    /// summed) to column j of the batch `y`: the first half of `finish` for one column.
    pub fn add_sparse_column(
        &self,
        idx: &[usize],
        vals: &[f64],
        y: &mut [f64],
        kk: usize,
        j: usize,
        w: &mut ColumnWork,
    ) {
        let nodes = self.closure_in(idx, w);
        for (&e, &v) in idx.iter().zip(vals) {
            w.work[self.perm_inv[e]] += v;
        }
        Self::forward(&mut w.work, &self.col_ptr, &self.row_idx, &self.val, &nodes);
        for &k in &nodes {
            y[k * kk + j] += w.work[k];
            w.work[k] = 0.0;
        }
        w.nodes = nodes;
    }

    /// The first columns of the batch `y` (factor ordering, `kk` columns) into `xs[j]` (original
    /// ordering), node by node (contiguous reads of `y`).
    pub fn gather_columns(&self, y: &[f64], kk: usize, xs: &mut [&mut [f64]]) {
        for (k, &e) in self.perm_fwd.iter().enumerate() {
            for (x, &v) in xs.iter_mut().zip(&y[k * kk..(k + 1) * kk]) {
                x[e] = v;
            }
        }
    }
}
