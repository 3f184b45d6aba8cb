//! Lockstep solves (issue 8): K right-hand sides through the simplicial factor in one pass over
//! `L` (each entry loaded once for all K; the K independent columns vectorise where a single
//! column's back solve is a latency-bound dot-product chain), plus the per-realisation sparse
//! pieces of a step on one column of such a batch.
//!
//! Cost (default viaduct, 36 336 equations, 513 563 entries of L; forward + back per column on
//! this 2-core machine): single column 1.15 ms; wide K = 8 / 16 / 32: 0.78 / 0.58 / 0.57 ms with
//! the baseline SSE2 code (bound by the 2-wide arithmetic); 0.42–0.46 / 0.35–0.36 / 0.31–0.33 ms
//! (two runs) compiled for AVX2 (selected at run time; separate multiplies and subtractions, so
//! bit-identical).
//!
//! Batch layout: node-major, `y[k·K + j]` = column j at factor position k. The arithmetic of each
//! column, in the same order, is that of the single-column solves of [`SimplicialFactor`]
//! (`predict`, `predicted_at`, `finish`), so a realisation's results do not depend on the batch
//! (the single solve's skip of zero pivots only changes the sign of zeros).

use super::sparse_rhs::{closure_of, SimplicialFactor};

/// Columns per fixed-width group of the wide solves (a batch is padded to a multiple).
pub(crate) const LANES: usize = 4;

/// Nodes per block of the batch layout changes (state vectors → n × K node-major buffers and
/// back): a block of K-lane rows stays in cache while the K realisations are read or written one
/// at a time, so each pass has one or three sequential streams instead of K or 3K interleaved.
pub(crate) const NODE_BLOCK: usize = 64;

/// Direction of a triangular sweep of the wide solves.
#[derive(Clone, Copy)]
enum Sweep {
    /// `L⁻¹`.
    Forward,
    /// `L⁻ᵀ`.
    Back,
}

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

    /// Forward half of `A x = b` for K full right-hand sides: `y ← L⁻¹ P b` with `b` in original
    /// ordering and `y` in factor ordering, both n × K node-major; K a multiple of [`LANES`]
    /// (padded with zero columns). Each row is handled as K/W fixed-width groups (W = 8 when K
    /// allows, else 4) whose inner loops the compiler unrolls and vectorises, so an entry of L
    /// costs one index, one value and K multiply-adds.
    pub fn predict_wide(&self, b: &[f64], y: &mut [f64], kk: usize) {
        for (k, &e) in self.perm_fwd.iter().enumerate() {
            y[k * kk..(k + 1) * kk].copy_from_slice(&b[e * kk..(e + 1) * kk]);
        }
        self.sweep_wide(y, kk, Sweep::Forward);
    }

    /// Back half for K columns, `y ← L⁻ᵀ y` (factor ordering, n × K node-major), K a multiple of
    /// [`LANES`]: per column the operations of the single-column back solve of `finish`, in the
    /// same order (the groups as in [`Self::predict_wide`]).
    pub fn back_wide(&self, y: &mut [f64], kk: usize) {
        self.sweep_wide(y, kk, Sweep::Back);
    }

    /// One triangular sweep of the batch, on the AVX2 path where the CPU has it.
    fn sweep_wide(&self, y: &mut [f64], kk: usize, sweep: Sweep) {
        debug_assert_eq!(kk % LANES, 0);
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2 (checked just above)
            return unsafe { self.sweep_avx2(y, kk, sweep) };
        }
        self.sweep_groups(y, kk, sweep);
    }

    /// [`Self::sweep_groups`] compiled for AVX2: 4-wide f64 registers for the same separate
    /// multiplies and subtractions (no fused multiply-add), so bit-identical to the SSE2 path.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn sweep_avx2(&self, y: &mut [f64], kk: usize, sweep: Sweep) {
        self.sweep_groups(y, kk, sweep);
    }

    /// The sweep on rows of K/W groups of W columns.
    #[inline(always)]
    fn sweep_groups(&self, y: &mut [f64], kk: usize, sweep: Sweep) {
        match (kk % 8 == 0, sweep) {
            (true, Sweep::Forward) => self.forward_groups::<8>(bytemuck::cast_slice_mut(y), kk / 8),
            (true, Sweep::Back) => self.back_groups::<8>(bytemuck::cast_slice_mut(y), kk / 8),
            (false, Sweep::Forward) => {
                self.forward_groups::<4>(bytemuck::cast_slice_mut(y), kk / 4)
            }
            (false, Sweep::Back) => self.back_groups::<4>(bytemuck::cast_slice_mut(y), kk / 4),
        }
    }

    /// `L⁻¹` on rows of `g` groups of W columns (row k, then the rows below it).
    #[inline(always)]
    fn forward_groups<const W: usize>(&self, y: &mut [[f64; W]], g: usize) {
        for k in 0..self.n {
            let (a, c) = (self.col_ptr[k], self.col_ptr[k + 1]);
            let d = self.val[a];
            let (head, tail) = y.split_at_mut((k + 1) * g);
            let xk = &mut head[k * g..];
            xk.iter_mut().flatten().for_each(|x| *x /= d);
            for (&i, &l) in self.row_idx[a + 1..c].iter().zip(&self.val[a + 1..c]) {
                let o = (i as usize - k - 1) * g;
                for (t, x) in tail[o..o + g].iter_mut().zip(xk.iter()) {
                    for q in 0..W {
                        t[q] -= l * x[q];
                    }
                }
            }
        }
    }

    /// `L⁻ᵀ` on rows of `g` groups of W columns (dot-product form, entries in column order).
    #[inline(always)]
    fn back_groups<const W: usize>(&self, y: &mut [[f64; W]], g: usize) {
        for k in (0..self.n).rev() {
            let (a, c) = (self.col_ptr[k], self.col_ptr[k + 1]);
            let (head, tail) = y.split_at_mut((k + 1) * g);
            let sk = &mut head[k * g..];
            for (&i, &l) in self.row_idx[a + 1..c].iter().zip(&self.val[a + 1..c]) {
                let o = (i as usize - k - 1) * g;
                for (s, x) in sk.iter_mut().zip(&tail[o..o + g]) {
                    for q in 0..W {
                        s[q] -= l * x[q];
                    }
                }
            }
            let d = self.val[a];
            sk.iter_mut().flatten().for_each(|x| *x /= d);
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
        // one column at a time inside a block of factor rows ([`NODE_BLOCK`])
        for k0 in (0..self.n).step_by(NODE_BLOCK) {
            let k1 = (k0 + NODE_BLOCK).min(self.n);
            let perm = &self.perm_fwd[k0..k1];
            let blk = &y[k0 * kk..k1 * kk];
            for (j, x) in xs.iter_mut().enumerate() {
                for (&e, row) in perm.iter().zip(blk.chunks_exact(kk)) {
                    x[e] = row[j];
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::dynamics::direct::setup::build;
    use crate::dynamics::hht::structure_block::StructureBlock;
    use crate::dynamics::hht::{HhtCoefficients, HhtParams};
    use crate::dynamics::history::RunOptions;

    // The wide solves give each column bit for bit the single-column solve (the lockstep
    // engine's histories equal independent runs'): K = 12 (groups of 4) and 16 (groups of 8),
    // on the AVX2 path where the CPU has it and on the portable path, for the structure block
    // of a one-span viaduct with a car.
    #[test]
    fn wide_solves_equal_single_column_solves_bit_for_bit() {
        let mut sc = crate::scenario::Scenario::builtin();
        sc.structure.viaduct.spans = 1;
        sc.train.cars = 1;
        let o = RunOptions {
            speed_kmh: 300.0,
            no_earthquake: true,
            ..Default::default()
        };
        let p = build(&sc, &o).unwrap();
        let params = HhtParams::default();
        let c = HhtCoefficients::new(&params, params.dt);
        let block = StructureBlock::new(&p.sys, c, &[]).unwrap();
        let mut single = StructureBlock::new(&p.sys, c, &[]).unwrap();
        let n = p.sys.n();
        let f = block.simplicial().expect("simplicial factor");
        for kk in [12usize, 16] {
            let b: Vec<f64> = (0..n * kk)
                .map(|i| ((i * 7919) % 1000) as f64 * 1e-3 - 0.5)
                .collect();
            let (mut y, mut y_any) = (vec![0.0; n * kk], vec![0.0; n * kk]);
            f.predict_wide(&b, &mut y, kk);
            f.back_wide(&mut y, kk);
            for (k, &e) in f.perm_fwd.iter().enumerate() {
                y_any[k * kk..(k + 1) * kk].copy_from_slice(&b[e * kk..(e + 1) * kk]);
            }
            f.sweep_groups(&mut y_any, kk, super::Sweep::Forward);
            f.sweep_groups(&mut y_any, kk, super::Sweep::Back);
            assert!(y
                .iter()
                .zip(&y_any)
                .all(|(a, b)| a.to_bits() == b.to_bits()));
            let mut cols: Vec<Vec<f64>> = vec![vec![0.0; n]; kk];
            let mut refs: Vec<&mut [f64]> = cols.iter_mut().map(|c| &mut c[..]).collect();
            f.gather_columns(&y, kk, &mut refs);
            for (j, col) in cols.iter().enumerate() {
                let bj: Vec<f64> = (0..n).map(|i| b[i * kk + j]).collect();
                let mut x = vec![0.0; n];
                single.predict(&bj);
                single.finish(&[], &[], &mut x);
                assert!(
                    col.iter().zip(&x).all(|(a, b)| a.to_bits() == b.to_bits()),
                    "K {kk}, column {j}"
                );
            }
        }
    }
}
