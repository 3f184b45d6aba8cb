//! The HHT right-hand side `M p + C q + s K u` (eqs. 4.75–4.76) in one pass over the union
//! pattern of M, C and K: one index traversal and one scatter per entry instead of three. When the
//! three matrices are exactly symmetric (as the FE assembly makes them, `fe::sparse::symmetrised`)
//! only the upper triangle is stored and each off-diagonal entry serves both of its rows, halving
//! the memory traffic of this bandwidth-bound product. Default viaduct with 8 cars (36 336
//! equations): 128 846 stored entries instead of 221 356; one product 0.30 ms instead of
//! 0.37–0.40 ms (best of three runs of 320 products on this 2-core machine).

use super::multi_rhs::NODE_BLOCK;
use faer::sparse::SparseColMat;

/// M, C and K on their union pattern (CSC, three values per entry).
#[derive(Debug, Clone)]
pub struct FusedMatrices {
    col_ptr: Vec<usize>,
    row_idx: Vec<u32>,
    /// (m, c, k) per entry.
    val: Vec<[f64; 3]>,
    /// Only the upper triangle (rows ≤ column) is stored.
    symmetric: bool,
    /// Per-column (p, q, s·u) of the last product.
    x3: Vec<[f64; 3]>,
}

impl FusedMatrices {
    /// Merges three n × n CSC matrices.
    pub fn new(
        m: &SparseColMat<usize, f64>,
        c: &SparseColMat<usize, f64>,
        k: &SparseColMat<usize, f64>,
    ) -> Self {
        let n = m.ncols();
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut row_idx: Vec<usize> = Vec::new();
        let mut val: Vec<[f64; 3]> = Vec::new();
        let mut col: Vec<(usize, usize, f64)> = Vec::new();
        col_ptr.push(0);
        for j in 0..n {
            col.clear();
            for (w, a) in [m, c, k].into_iter().enumerate() {
                let a = a.as_ref();
                for (i, v) in a.row_idx_of_col(j).zip(a.val_of_col(j)) {
                    col.push((i, w, *v));
                }
            }
            col.sort_unstable_by_key(|e| e.0);
            for &(i, w, v) in &col {
                if row_idx.len() == col_ptr[j] || *row_idx.last().unwrap_or(&usize::MAX) != i {
                    row_idx.push(i);
                    val.push([0.0; 3]);
                }
                if let Some(last) = val.last_mut() {
                    last[w] += v;
                }
            }
            col_ptr.push(row_idx.len());
        }
        // exact symmetry: entry (i, j) equals entry (j, i) bit for bit
        let at = |i: usize, j: usize| -> Option<[f64; 3]> {
            let (a, b) = (col_ptr[j], col_ptr[j + 1]);
            row_idx[a..b].binary_search(&i).ok().map(|p| val[a + p])
        };
        let symmetric = n < u32::MAX as usize
            && (0..n)
                .all(|j| (col_ptr[j]..col_ptr[j + 1]).all(|p| at(j, row_idx[p]) == Some(val[p])));
        let (mut cp, mut ri, mut va) = (vec![0usize], Vec::new(), Vec::new());
        for j in 0..n {
            for p in col_ptr[j]..col_ptr[j + 1] {
                if !symmetric || row_idx[p] <= j {
                    ri.push(row_idx[p] as u32);
                    va.push(val[p]);
                }
            }
            cp.push(ri.len());
        }
        Self {
            col_ptr: cp,
            row_idx: ri,
            val: va,
            symmetric,
            x3: vec![[0.0; 3]; n],
        }
    }

    /// `y += M p + C q + s K u` with `p = wp·(u, v, a)` and `q = wq·(u, v, a)` formed per column
    /// (the HHT combinations of eqs. 4.75–4.76).
    #[allow(clippy::too_many_arguments)]
    pub fn apply_hht(
        &mut self,
        y: &mut [f64],
        u: &[f64],
        v: &[f64],
        a: &[f64],
        wp: [f64; 3],
        wq: [f64; 3],
        s: f64,
    ) {
        for (j, x) in self.x3.iter_mut().enumerate() {
            *x = [
                wp[0] * u[j] + wp[1] * v[j] + wp[2] * a[j],
                wq[0] * u[j] + wq[1] * v[j] + wq[2] * a[j],
                s * u[j],
            ];
        }
        let x3 = &self.x3;
        for (j, xj) in x3.iter().enumerate() {
            let (lo, hi) = (self.col_ptr[j], self.col_ptr[j + 1]);
            let mut acc = 0.0;
            for (&i, w) in self.row_idx[lo..hi].iter().zip(&self.val[lo..hi]) {
                let i = i as usize;
                y[i] += w[0] * xj[0] + w[1] * xj[1] + w[2] * xj[2];
                if self.symmetric && i != j {
                    let xi = &x3[i];
                    acc += w[0] * xi[0] + w[1] * xi[1] + w[2] * xi[2];
                }
            }
            y[j] += acc;
        }
    }

    /// [`Self::apply_hht`] for K realisations in one pass over the matrices (issue 8):
    /// `y` is n × K node-major (`y[i·K + r]`), `states[r]` = (u, v, a) of realisation r, `x3` a
    /// work buffer. Each realisation's sums are those of `apply_hht`, in the same order.
    ///
    /// Layout of `x3`: per node j the K lanes of p, then of q, then of s·u
    /// (`x3[(3j + c)·K + r]`), so that every entry of the matrices meets contiguous lanes. When K
    /// is a multiple of 4 the lanes are processed as fixed 4-wide groups, compiled for AVX2 where
    /// the CPU has it (separate multiplies and adds, no fused multiply-add: bit-identical to the
    /// single product). Measured on the default viaduct (best of three runs of 40 products, per
    /// realisation): 0.33 ms at K = 8 and 16 against 0.30 ms for one single product. The shared
    /// matrix traffic is saved, but the K-lane rows of y and x (256 bytes per node at K = 8) leave
    /// L2, which costs as much. The previous layout ((p, q, s·u) interleaved per lane, filled from
    /// 3K interleaved streams) took 0.47–0.48 ms against 0.37–0.40 ms (non-symmetric storage).
    #[allow(clippy::too_many_arguments)]
    pub fn apply_hht_multi(
        &self,
        y: &mut [f64],
        x3: &mut Vec<f64>,
        states: &[(&[f64], &[f64], &[f64])],
        wp: [f64; 3],
        wq: [f64; 3],
        s: f64,
    ) {
        let kk = states.len();
        let n = self.col_ptr.len() - 1;
        // (p, q, s·u) rows, then K lanes of the column accumulator; every element of the rows is
        // written below (no clearing), the accumulator is zeroed per column
        x3.resize(3 * n * kk + kk, 0.0);
        let (rows, acc) = x3.split_at_mut(3 * n * kk);
        // realisation by realisation inside a block of nodes ([`NODE_BLOCK`])
        for j0 in (0..n).step_by(NODE_BLOCK) {
            let j1 = (j0 + NODE_BLOCK).min(n);
            let blk = &mut rows[3 * j0 * kk..3 * j1 * kk];
            for (r, (u, v, a)) in states.iter().enumerate() {
                let (u, v, a) = (&u[j0..j1], &v[j0..j1], &a[j0..j1]);
                for (jl, row) in blk.chunks_exact_mut(3 * kk).enumerate() {
                    let (uj, vj, aj) = (u[jl], v[jl], a[jl]);
                    row[r] = wp[0] * uj + wp[1] * vj + wp[2] * aj;
                    row[kk + r] = wq[0] * uj + wq[1] * vj + wq[2] * aj;
                    row[2 * kk + r] = s * uj;
                }
            }
        }
        if kk % 4 == 0 && kk > 0 {
            #[cfg(target_arch = "x86_64")]
            if std::arch::is_x86_feature_detected!("avx2") {
                // SAFETY: the CPU has AVX2 (checked just above)
                return unsafe { self.product_avx2(y, rows, acc) };
            }
            self.product_groups::<4>(
                bytemuck::cast_slice_mut(y),
                bytemuck::cast_slice(rows),
                bytemuck::cast_slice_mut(acc),
            );
        } else {
            self.product_groups::<1>(
                bytemuck::cast_slice_mut(y),
                bytemuck::cast_slice(rows),
                bytemuck::cast_slice_mut(acc),
            );
        }
    }

    /// [`Self::product_groups`] with 4-wide groups compiled for AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn product_avx2(&self, y: &mut [f64], x: &[f64], acc: &mut [f64]) {
        self.product_groups::<4>(
            bytemuck::cast_slice_mut(y),
            bytemuck::cast_slice(x),
            bytemuck::cast_slice_mut(acc),
        );
    }

    /// The sparse pass of [`Self::apply_hht_multi`] on rows of `g` groups of W lanes (`g` = the
    /// length of the accumulator `acc`): `y` has `g` groups per node, `x` `3g` (p, q, s·u).
    #[inline(always)]
    fn product_groups<const W: usize>(
        &self,
        y: &mut [[f64; W]],
        x: &[[f64; W]],
        acc: &mut [[f64; W]],
    ) {
        let n = self.col_ptr.len() - 1;
        let g = acc.len();
        for j in 0..n {
            acc.iter_mut().for_each(|a| *a = [0.0; W]);
            let xj = &x[3 * j * g..3 * (j + 1) * g];
            let (pj, qj, sj) = (&xj[..g], &xj[g..2 * g], &xj[2 * g..]);
            let (lo, hi) = (self.col_ptr[j], self.col_ptr[j + 1]);
            for (&i, w) in self.row_idx[lo..hi].iter().zip(&self.val[lo..hi]) {
                let i = i as usize;
                let yi = &mut y[i * g..(i + 1) * g];
                for (((yq, p), qq), ss) in yi.iter_mut().zip(pj).zip(qj).zip(sj) {
                    for l in 0..W {
                        yq[l] += w[0] * p[l] + w[1] * qq[l] + w[2] * ss[l];
                    }
                }
                if self.symmetric && i != j {
                    let xi = &x[3 * i * g..3 * (i + 1) * g];
                    let (pi, qi, si) = (&xi[..g], &xi[g..2 * g], &xi[2 * g..]);
                    for (((aq, p), qq), ss) in acc.iter_mut().zip(pi).zip(qi).zip(si) {
                        for l in 0..W {
                            aq[l] += w[0] * p[l] + w[1] * qq[l] + w[2] * ss[l];
                        }
                    }
                }
            }
            let yj = &mut y[j * g..(j + 1) * g];
            for (yq, aq) in yj.iter_mut().zip(acc.iter()) {
                for l in 0..W {
                    yq[l] += aq[l];
                }
            }
        }
    }

    /// Whether only the upper triangle is stored (exactly symmetric M, C, K).
    pub fn is_symmetric(&self) -> bool {
        self.symmetric
    }
}

#[cfg(test)]
mod tests {
    use super::super::linear_system::{csc_matvec_add, sparse};
    use super::*;

    fn check(
        m: &[(usize, usize, f64)],
        c: &[(usize, usize, f64)],
        k: &[(usize, usize, f64)],
        symmetric: bool,
    ) {
        let (m, c, k) = (
            sparse(3, m, "m").unwrap(),
            sparse(3, c, "c").unwrap(),
            sparse(3, k, "k").unwrap(),
        );
        let mut f = FusedMatrices::new(&m, &c, &k);
        assert_eq!(f.is_symmetric(), symmetric);
        let (u, v, a) = ([2.0, 1.0, -3.0], [0.5, -1.5, 0.25], [3.0, 0.0, -2.0]);
        let (wp, wq, s) = ([1.5, -0.5, 2.0], [0.25, 1.0, -1.0], -0.1);
        let mut y = vec![1.0; 3];
        f.apply_hht(&mut y, &u, &v, &a, wp, wq, s);
        let p: Vec<f64> = (0..3)
            .map(|i| wp[0] * u[i] + wp[1] * v[i] + wp[2] * a[i])
            .collect();
        let q: Vec<f64> = (0..3)
            .map(|i| wq[0] * u[i] + wq[1] * v[i] + wq[2] * a[i])
            .collect();
        let mut want = vec![1.0; 3];
        csc_matvec_add(&mut want, &m, &p, 1.0);
        csc_matvec_add(&mut want, &c, &q, 1.0);
        csc_matvec_add(&mut want, &k, &u, s);
        for i in 0..3 {
            assert!((y[i] - want[i]).abs() < 1e-13, "{y:?} vs {want:?}");
        }
    }

    /// The batched product gives each realisation exactly (bit for bit) the single product.
    #[test]
    fn batched_product_equals_single_products_bitwise() {
        let m = sparse(3, &[(0, 0, 2.0), (1, 1, 3.0), (2, 2, 1.0)], "m").unwrap();
        let c = sparse(3, &[(0, 1, 0.5), (1, 0, 0.5), (2, 2, 4.0)], "c").unwrap();
        let k = [
            (0, 0, 5.0),
            (2, 0, -1.0),
            (0, 2, -1.0),
            (1, 1, 7.0),
            (1, 2, 0.3),
            (2, 1, 0.3),
        ];
        let k = sparse(3, &k, "k").unwrap();
        let mut f = FusedMatrices::new(&m, &c, &k);
        // 5 lanes: the one-lane path; 8: the 4-wide groups (AVX2 where the CPU has it)
        for kk in [5, 8] {
            batched_equals_single(&mut f, kk);
        }
    }

    fn batched_equals_single(f: &mut FusedMatrices, kk: usize) {
        let (wp, wq, s) = ([1.5, -0.5, 2.0], [0.25, 1.0, -1.0], -0.1);
        let vecs: Vec<[Vec<f64>; 3]> = (0..kk)
            .map(|r| {
                let x = |o: f64| {
                    (0..3)
                        .map(|i| ((r * 3 + i) as f64 * 0.37 + o).sin())
                        .collect()
                };
                [x(0.1), x(1.3), x(2.9)]
            })
            .collect();
        let states: Vec<(&[f64], &[f64], &[f64])> = vecs
            .iter()
            .map(|v| (&v[0][..], &v[1][..], &v[2][..]))
            .collect();
        let kk = states.len();
        let mut y = vec![0.5; 3 * kk];
        let mut x3 = Vec::new();
        f.apply_hht_multi(&mut y, &mut x3, &states, wp, wq, s);
        for (r, v) in vecs.iter().enumerate() {
            let mut one = vec![0.5; 3];
            f.apply_hht(&mut one, &v[0], &v[1], &v[2], wp, wq, s);
            for i in 0..3 {
                assert_eq!(y[i * kk + r].to_bits(), one[i].to_bits(), "r {r} i {i}");
            }
        }
    }

    /// Against three separate matrix–vector products (exact small data, round-off tolerance
    /// 1e-13), for symmetric matrices (upper-triangle storage) and a non-symmetric one (full).
    #[test]
    fn fused_product_equals_the_three_products() {
        let m = [(0, 0, 2.0), (1, 1, 3.0), (2, 2, 1.0)];
        let c = [(0, 1, 0.5), (1, 0, 0.5), (2, 2, 4.0)];
        let k = [(0, 0, 5.0), (2, 0, -1.0), (0, 2, -1.0), (1, 1, 7.0)];
        check(&m, &c, &k, true);
        let c_nonsym = [(0, 1, 0.5), (1, 0, 0.7), (2, 2, 4.0)];
        check(&m, &c_nonsym, &k, false);
    }
}
