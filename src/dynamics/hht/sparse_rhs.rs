//! Triangular solves with a sparse right-hand side on the simplicial Cholesky factor of the linear
//! block (Appendix C, eq. C.4: the flexibility columns `A⁻¹ e_j` and the contact-force correction).
//!
//! For `A = Pᵀ L Lᵀ P` and a right-hand side with few nonzeros, `L y = P b` only touches the
//! ancestors of those nonzeros in the elimination tree (the nonzero pattern of `L⁻¹ e_j` is the
//! path from j to the root), and the entries of `x = L⁻ᵀ y` at a set of rows R only need x at R and
//! its ancestors. The default model's factor is very sparse (≈ 14 entries per column) and its
//! elimination tree is shallow compared with n, so a flexibility column restricted to the rail rows
//! near the wheel costs a small fraction of a full solve. Arithmetic per entry is the same as the
//! full solve's (zeros skipped), so results agree with it to round-off.

use super::multi_rhs::ColumnWork;
use faer::sparse::linalg::cholesky::{SymbolicCholesky, SymbolicCholeskyRaw};

/// The node set of `eqs` (original equations) and their elimination-tree ancestors, ascending
/// (factor ordering); `mark` (all false, n) and `list` (empty) are work arrays, left so.
pub(super) fn closure_of(
    parent: &[usize],
    perm_inv: &[usize],
    eqs: &[usize],
    mark: &mut [bool],
    list: &mut Vec<usize>,
) -> Vec<usize> {
    for &e in eqs {
        let mut k = perm_inv[e];
        while k != usize::MAX && !mark[k] {
            mark[k] = true;
            list.push(k);
            k = parent[k];
        }
    }
    let mut nodes = std::mem::take(list);
    for &k in &nodes {
        mark[k] = false;
    }
    nodes.sort_unstable();
    nodes
}

/// The simplicial factor `L` (CSC, diagonal first in each column) with its permutation and
/// elimination tree, plus work arrays (allocation-free after construction).
pub(crate) struct SimplicialFactor {
    pub(super) n: usize,
    pub(super) col_ptr: Vec<usize>,
    /// Row indices (u32: less memory traffic in the bandwidth-bound solves).
    pub(super) row_idx: Vec<u32>,
    pub(super) val: Vec<f64>,
    /// `perm_inv[e]`: position of original equation e in the factor's ordering.
    pub(super) perm_inv: Vec<usize>,
    /// `perm_fwd[k]`: original equation at position k.
    pub(super) perm_fwd: Vec<usize>,
    /// Elimination-tree parent (usize::MAX at a root).
    pub(super) parent: Vec<usize>,
    /// Work arrays of the single-column solves (dense work vector kept all-zero between calls,
    /// marks, cached closure of the coupled set).
    col: ColumnWork,
    /// Local index of a node within the current batch's node set.
    local: Vec<usize>,
    /// Batch work (nodes × right-hand sides, row-major).
    block: Vec<f64>,
    /// Forward-solved predicted right-hand side (factor ordering).
    y: Vec<f64>,
}

impl SimplicialFactor {
    /// Wraps a simplicial factor; None for a supernodal one (callers then use the dense solve).
    pub fn new(symbolic: &SymbolicCholesky<usize>, values: &[f64]) -> Option<Self> {
        let SymbolicCholeskyRaw::Simplicial(s) = symbolic.raw() else {
            return None;
        };
        let n = s.nrows();
        if n >= u32::MAX as usize {
            return None;
        }
        let col_ptr = s.col_ptr().to_vec();
        let row_idx: Vec<u32> = s.row_idx().iter().map(|&i| i as u32).collect();
        let parent = (0..n)
            .map(|k| {
                row_idx[col_ptr[k] + 1..col_ptr[k + 1]]
                    .iter()
                    .map(|&i| i as usize)
                    .min()
                    .unwrap_or(usize::MAX)
            })
            .collect();
        let (perm_fwd, perm_inv) = match symbolic.perm() {
            Some(p) => (p.arrays().0.to_vec(), p.arrays().1.to_vec()),
            None => ((0..n).collect(), (0..n).collect()),
        };
        Some(Self {
            n,
            col_ptr,
            row_idx,
            val: values.to_vec(),
            perm_inv,
            perm_fwd,
            parent,
            col: ColumnWork::new(n),
            local: vec![0; n],
            block: Vec::new(),
            y: vec![0.0; n],
        })
    }

    /// Forward substitution `L y = b` over the (ascending) node list `nodes`, in `work`.
    pub(super) fn forward(
        work: &mut [f64],
        col_ptr: &[usize],
        row_idx: &[u32],
        val: &[f64],
        nodes: &[usize],
    ) {
        for &k in nodes {
            let (a, b) = (col_ptr[k], col_ptr[k + 1]);
            let xk = work[k] / val[a];
            work[k] = xk;
            if xk != 0.0 {
                for (&i, &l) in row_idx[a + 1..b].iter().zip(&val[a + 1..b]) {
                    work[i as usize] -= l * xk;
                }
            }
        }
    }

    /// Back substitution `Lᵀ x = y` at node `k` (its ancestors already solved).
    #[inline]
    pub(super) fn back_at(
        work: &mut [f64],
        col_ptr: &[usize],
        row_idx: &[u32],
        val: &[f64],
        k: usize,
    ) {
        let (a, b) = (col_ptr[k], col_ptr[k + 1]);
        let mut s = work[k];
        for (&i, &l) in row_idx[a + 1..b].iter().zip(&val[a + 1..b]) {
            s -= l * work[i as usize];
        }
        work[k] = s / val[a];
    }

    /// The node set of `eqs` and their ancestors, ascending (factor ordering).
    fn closure(&mut self, eqs: &[usize]) -> Vec<usize> {
        let w = &mut self.col;
        closure_of(&self.parent, &self.perm_inv, eqs, &mut w.mark, &mut w.list)
    }

    /// `out[j·r + i] = (A⁻¹ e_{rhs[j]})[rows[i]]` (r = rows.len()): a forward solve along the
    /// elimination-tree paths of the right-hand sides and a back solve restricted to the rows and
    /// their ancestors, all right-hand sides together (each L entry loaded once per batch; the
    /// arithmetic of each column does not depend on the batch, so a column is bit-identical
    /// whichever batch computes it).
    pub fn columns(&mut self, rhs: &[usize], rows: &[usize], out: &mut [f64]) {
        let (r, m) = (rows.len(), rhs.len());
        assert!(out.len() >= r * m);
        if m == 0 {
            return;
        }
        let all: Vec<usize> = rows.iter().chain(rhs).copied().collect();
        let nodes = self.closure(&all);
        for (li, &k) in nodes.iter().enumerate() {
            self.local[k] = li;
        }
        let nl = nodes.len();
        let w = &mut self.block;
        w.clear();
        w.resize(nl * m, 0.0);
        for (j, &e) in rhs.iter().enumerate() {
            w[self.local[self.perm_inv[e]] * m + j] = 1.0;
        }
        let (cp, ri, va, local) = (&self.col_ptr, &self.row_idx, &self.val, &self.local);
        // forward, ascending: ancestors have larger local indices
        for (lk, &k) in nodes.iter().enumerate() {
            let (a, b) = (cp[k], cp[k + 1]);
            let (head, tail) = w.split_at_mut((lk + 1) * m);
            let xk = &mut head[lk * m..];
            let d = va[a];
            xk.iter_mut().for_each(|x| *x /= d);
            for (&i, &l) in ri[a + 1..b].iter().zip(&va[a + 1..b]) {
                let o = (local[i as usize] - lk - 1) * m;
                for (y, &x) in tail[o..o + m].iter_mut().zip(xk.iter()) {
                    *y -= l * x;
                }
            }
        }
        // back, descending
        for (lk, &k) in nodes.iter().enumerate().rev() {
            let (a, b) = (cp[k], cp[k + 1]);
            let (head, tail) = w.split_at_mut((lk + 1) * m);
            let xk = &mut head[lk * m..];
            for (&i, &l) in ri[a + 1..b].iter().zip(&va[a + 1..b]) {
                let o = (local[i as usize] - lk - 1) * m;
                for (y, &x) in xk.iter_mut().zip(&tail[o..o + m]) {
                    *y -= l * x;
                }
            }
            let d = va[a];
            xk.iter_mut().for_each(|x| *x /= d);
        }
        for (i, &e) in rows.iter().enumerate() {
            let li = local[self.perm_inv[e]] * m;
            for j in 0..m {
                out[j * r + i] = w[li + j];
            }
        }
        self.col.list = nodes;
        self.col.list.clear();
    }

    /// Forward half of `A x = b` for a full right-hand side (kept for [`Self::predicted_at`] and
    /// [`Self::finish`]).
    pub fn predict(&mut self, b: &[f64]) {
        for (k, &e) in self.perm_fwd.iter().enumerate() {
            self.y[k] = b[e];
        }
        for k in 0..self.n {
            let (a, c) = (self.col_ptr[k], self.col_ptr[k + 1]);
            let xk = self.y[k] / self.val[a];
            self.y[k] = xk;
            if xk != 0.0 {
                for (&i, &l) in self.row_idx[a + 1..c].iter().zip(&self.val[a + 1..c]) {
                    self.y[i as usize] -= l * xk;
                }
            }
        }
    }

    /// The predicted solution `A⁻¹ b` at equations `rows` only (back solve on their ancestors).
    pub fn predicted_at(&mut self, rows: &[usize], out: &mut [f64]) {
        let mut w = std::mem::replace(&mut self.col, ColumnWork::new(0));
        self.predicted_at_column(&self.y, 1, 0, rows, out, &mut w);
        self.col = w;
    }

    /// `x = A⁻¹ (b + c)` with `b` the predicted right-hand side and `c` sparse (values `vals` at
    /// equations `idx`, duplicates summed): sparse forward solve of c, one full back solve.
    pub fn finish(&mut self, idx: &[usize], vals: &[f64], x: &mut [f64]) {
        assert_eq!(x.len(), self.n);
        let mut w = std::mem::replace(&mut self.col, ColumnWork::new(0));
        let mut y = std::mem::take(&mut self.y);
        self.add_sparse_column(idx, vals, &mut y, 1, 0, &mut w);
        // One column: the dot-product form of `back_multi` (same operations in the same order,
        // so bit-identical to the lockstep batch), without its per-entry slice overhead.
        for k in (0..self.n).rev() {
            Self::back_at(&mut y, &self.col_ptr, &self.row_idx, &self.val, k);
        }
        for (k, &e) in self.perm_fwd.iter().enumerate() {
            x[e] = y[k];
        }
        self.col = w;
        self.y = y;
    }

    /// Mean length of the elimination-tree path from an equation in `eqs` to the root (cost
    /// indicator of a sparse solve; n for a chain).
    pub fn mean_path(&self, eqs: &[usize]) -> f64 {
        if eqs.is_empty() {
            return 0.0;
        }
        let total: usize = eqs
            .iter()
            .map(|&e| {
                let (mut k, mut len) = (self.perm_inv[e], 0);
                while k != usize::MAX {
                    len += 1;
                    k = self.parent[k];
                }
                len
            })
            .sum();
        total as f64 / eqs.len() as f64
    }
}

#[cfg(test)]
mod tests {
    use super::super::linear_system::sparse;
    use super::*;
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::sparse::linalg::cholesky::{factorize_symbolic_cholesky, LltRef};
    use faer::{Conj, MatMut, Par, Side};

    /// A 1D chain with springs to ground and a few long-range links (a branched elimination tree):
    /// the sparse solves must equal the dense faer solve to round-off (1e-13 relative).
    #[test]
    fn sparse_solves_match_the_dense_solve() {
        let n = 300;
        let mut t = Vec::new();
        for i in 0..n {
            t.push((i, i, 4.0 + (i % 7) as f64));
            if i + 1 < n {
                t.push((i, i + 1, -1.0));
                t.push((i + 1, i, -1.0));
            }
            if i % 37 == 0 && i + 50 < n {
                t.push((i, i + 50, -0.5));
                t.push((i + 50, i, -0.5));
                t.push((i, i, 0.5));
                t.push((i + 50, i + 50, 0.5));
            }
        }
        let a = sparse(n, &t, "test").unwrap();
        let sym = factorize_symbolic_cholesky(
            a.symbolic(),
            Side::Lower,
            Default::default(),
            Default::default(),
        )
        .unwrap();
        let mut vals = vec![0.0; sym.len_val()];
        let mut buf =
            MemBuffer::new(sym.factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default()));
        sym.factorize_numeric_llt(
            &mut vals,
            a.as_ref(),
            Side::Lower,
            Default::default(),
            Par::Seq,
            MemStack::new(&mut buf),
            Default::default(),
        )
        .unwrap();
        let Some(mut f) = SimplicialFactor::new(&sym, &vals) else {
            panic!("expected a simplicial factor for this small matrix");
        };
        let dense = |b: &[f64]| {
            let mut x = b.to_vec();
            let mut st = MemBuffer::new(sym.solve_in_place_scratch::<f64>(1, Par::Seq));
            LltRef::new(&sym, &vals).solve_in_place_with_conj(
                Conj::No,
                MatMut::from_column_major_slice_mut(&mut x, n, 1),
                Par::Seq,
                MemStack::new(&mut st),
            );
            x
        };
        let rhs = [3usize, 120, 121, 299];
        let rows: Vec<usize> = (100..140).chain([0, 3, 299]).collect();
        let mut out = vec![0.0; rows.len() * rhs.len()];
        f.columns(&rhs, &rows, &mut out);
        for (j, &e) in rhs.iter().enumerate() {
            let mut b = vec![0.0; n];
            b[e] = 1.0;
            let x = dense(&b);
            let scale = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            for (i, &r) in rows.iter().enumerate() {
                assert!(
                    (out[j * rows.len() + i] - x[r]).abs() <= 1e-13 * scale,
                    "col {e} row {r}"
                );
            }
        }
        // twice (work arrays must be clean): predictor, its value at a few rows, and the
        // finished solution with a sparse addition (with a duplicate index)
        for round in 0..3 {
            let b: Vec<f64> = (0..n).map(|i| ((i * 7919) % 13) as f64 - 6.0).collect();
            let (idx, v) = if round == 1 {
                ([6usize, 140, 140, 260], [1.0, -2.0, 0.5, 3.0])
            } else {
                ([5usize, 77, 77, 250], [1.0, -2.0, 0.5, 3.0])
            };
            f.predict(&b);
            let want0 = dense(&b);
            let probe = [77usize, 3, 250];
            let mut at = [0.0; 3];
            f.predicted_at(&probe, &mut at);
            let scale0 = want0.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            for (k, &e) in probe.iter().enumerate() {
                assert!(
                    (at[k] - want0[e]).abs() <= 1e-13 * scale0,
                    "predicted row {e}"
                );
            }
            let mut bc = b.clone();
            idx.iter().zip(&v).for_each(|(&i, &x)| bc[i] += x);
            let want = dense(&bc);
            let mut x = vec![f64::NAN; n];
            f.finish(&idx, &v, &mut x);
            let scale = want.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            for i in 0..n {
                assert!((x[i] - want[i]).abs() <= 1e-13 * scale, "row {i}");
            }
        }
        assert!(f.mean_path(&[0, 150]) >= 1.0);
    }
}
