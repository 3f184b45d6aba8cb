//! The linear block, factorised once per Δt and condensed onto the coupled DOFs (Appendix C).

use super::dense_lu::DenseLu;
use super::sparse_rhs::SimplicialFactor;
use super::{HhtCoefficients, LinearSystem};
use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::sparse::linalg::cholesky::{factorize_symbolic_cholesky, LltRef, SymbolicCholesky};
use faer::sparse::SparseColMat;
use faer::{Conj, MatMut, Par, Side};

/// Cholesky factor of `A = a_u M + (1+α) v_u C + (1+α) K` (eq. 4.84, linear part; eq. C.3) and the
/// condensed dynamic stiffness at the coupled DOFs.
pub(crate) struct StructureBlock {
    /// Integration constants for this block's Δt.
    pub coeffs: HhtCoefficients,
    symbolic: SymbolicCholesky<usize>,
    values: Vec<f64>,
    stack: MemBuffer,
    /// Right-hand sides the scratch space is sized for.
    stack_cols: usize,
    /// `K_S = (Eᵀ A⁻¹ E)⁻¹`, s × s row-major: dynamic stiffness of the linear part seen from S.
    pub k_s: Vec<f64>,
    /// `W = A⁻¹ E K_S`, n × s column-major: full response to a unit displacement of one coupled DOF.
    pub w: Vec<f64>,
    /// The factor for sparse right-hand sides (None when faer chose a supernodal factor).
    sparse: Option<SimplicialFactor>,
    /// Predicted solution when the factor is supernodal.
    pred: Vec<f64>,
}

impl StructureBlock {
    pub fn new(sys: &LinearSystem, coeffs: HhtCoefficients, dofs: &[usize]) -> crate::Result<Self> {
        let n = sys.n();
        let a = effective_matrix(sys, &coeffs)?;
        let fail =
            |what: &str| crate::Error::numerical(f64::NAN, "structure block", what.to_string());
        let symbolic = factorize_symbolic_cholesky(
            a.symbolic(),
            Side::Lower,
            Default::default(),
            Default::default(),
        )
        .map_err(|e| fail(&format!("symbolic Cholesky failed: {e:?}")))?;
        let mut values = vec![0.0; symbolic.len_val()];
        {
            let req = symbolic.factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default());
            let mut buf = MemBuffer::new(req);
            symbolic
                .factorize_numeric_llt(&mut values, a.as_ref(), Side::Lower, Default::default(), Par::Seq, MemStack::new(&mut buf), Default::default())
                .map_err(|_| fail(&format!("effective matrix (dt = {} s) is not positive definite: check masses and supports", coeffs.dt)))?;
        }
        let s = dofs.len();
        let sparse = SimplicialFactor::new(&symbolic, &values);
        let stack = MemBuffer::new(StackReq::any_of(&[
            symbolic.solve_in_place_scratch::<f64>(s.max(1), Par::Seq)
        ]));
        let mut block = Self {
            coeffs,
            symbolic,
            values,
            stack,
            stack_cols: s.max(1),
            k_s: vec![0.0; s * s],
            w: vec![0.0; n * s],
            sparse,
            pred: Vec::new(),
        };
        block.condense(dofs)?;
        Ok(block)
    }

    /// `x ← A⁻¹ x` for `ncols` column-major right-hand sides.
    pub fn solve_in_place(&mut self, x: &mut [f64], ncols: usize) {
        let n = self.symbolic.nrows();
        if ncols > self.stack_cols {
            self.stack =
                MemBuffer::new(self.symbolic.solve_in_place_scratch::<f64>(ncols, Par::Seq));
            self.stack_cols = ncols;
        }
        let llt = LltRef::new(&self.symbolic, &self.values);
        let rhs = MatMut::from_column_major_slice_mut(x, n, ncols);
        llt.solve_in_place_with_conj(Conj::No, rhs, Par::Seq, MemStack::new(&mut self.stack));
    }

    /// `out[j·r + i] = (A⁻¹ e_{rhs[j]})[rows[i]]` (r = rows.len()): columns of `A⁻¹` at selected
    /// rows, by sparse triangular solves when the factor is simplicial (else full solves).
    pub fn columns(&mut self, rhs: &[usize], rows: &[usize], out: &mut [f64]) {
        if let Some(f) = &mut self.sparse {
            return f.columns(rhs, rows, out);
        }
        let (n, m, r) = (self.n(), rhs.len(), rows.len());
        let mut x = vec![0.0; n * m];
        for (j, &e) in rhs.iter().enumerate() {
            x[j * n + e] = 1.0;
        }
        self.solve_in_place(&mut x, m);
        for j in 0..m {
            for (i, &e) in rows.iter().enumerate() {
                out[j * r + i] = x[j * n + e];
            }
        }
    }

    /// Starts the solve of `A x = b` for the step's right-hand side `b` (the linear predictor):
    /// its forward half on a simplicial factor, else the whole solve.
    pub fn predict(&mut self, b: &[f64]) {
        if let Some(f) = &mut self.sparse {
            return f.predict(b);
        }
        self.pred.clear();
        self.pred.extend_from_slice(b);
        let mut x = std::mem::take(&mut self.pred);
        self.solve_in_place(&mut x, 1);
        self.pred = x;
    }

    /// The predictor `A⁻¹ b` at equations `rows` (after [`Self::predict`]).
    pub fn predicted_at(&mut self, rows: &[usize], out: &mut [f64]) {
        if let Some(f) = &mut self.sparse {
            return f.predicted_at(rows, out);
        }
        for (o, &e) in out.iter_mut().zip(rows) {
            *o = self.pred[e];
        }
    }

    /// `x = A⁻¹ (b + c)` for the predicted `b` and a sparse `c` (values `vals` at equations `idx`,
    /// duplicates summed): the displacement with the coupling forces. One full back solve.
    pub fn finish(&mut self, idx: &[usize], vals: &[f64], x: &mut [f64]) {
        if let Some(f) = &mut self.sparse {
            return f.finish(idx, vals, x);
        }
        x.iter_mut().for_each(|v| *v = 0.0);
        for (&e, &v) in idx.iter().zip(vals) {
            x[e] += v;
        }
        self.solve_in_place(x, 1);
        x.iter_mut().zip(&self.pred).for_each(|(a, b)| *a += b);
    }

    /// Entries of the factor L and the mean elimination-tree path length from `eqs` (None for a
    /// supernodal factor): what a sparse solve costs.
    pub fn factor_stats(&self, eqs: &[usize]) -> (usize, Option<f64>) {
        (
            self.values.len(),
            self.sparse.as_ref().map(|f| f.mean_path(eqs)),
        )
    }

    /// The simplicial factor (None when faer chose a supernodal one), for the lockstep solves of
    /// several realisations on this block ([`super::multi_rhs`]).
    pub fn simplicial(&self) -> Option<&SimplicialFactor> {
        self.sparse.as_ref()
    }

    /// Number of equations.
    pub fn n(&self) -> usize {
        self.symbolic.nrows()
    }

    /// Flexibility `Z = A⁻¹ E` (eq. C.4), `K_S = (Eᵀ Z)⁻¹` (Schur complement, eq. C.9), `W = Z K_S`.
    fn condense(&mut self, dofs: &[usize]) -> crate::Result<()> {
        let (n, s) = (self.symbolic.nrows(), dofs.len());
        if s == 0 {
            return Ok(());
        }
        let mut z = vec![0.0; n * s];
        for (k, &d) in dofs.iter().enumerate() {
            z[k * n + d] = 1.0;
        }
        self.solve_in_place(&mut z, s);
        let mut z_s = vec![0.0; s * s];
        for i in 0..s {
            for j in 0..s {
                z_s[i * s + j] = z[j * n + dofs[i]];
            }
        }
        let mut lu = DenseLu::default();
        lu.factor(&z_s, s).map_err(|k| {
            crate::Error::numerical(
                f64::NAN,
                "structure block",
                format!("flexibility at coupled DOF {k} is singular (repeated coupled DOF?)"),
            )
        })?;
        let mut work = Vec::new();
        let mut col = vec![0.0; s];
        for j in 0..s {
            col.iter_mut()
                .enumerate()
                .for_each(|(i, c)| *c = if i == j { 1.0 } else { 0.0 });
            lu.solve(&mut col, &mut work);
            for (i, &c) in col.iter().enumerate() {
                self.k_s[i * s + j] = c;
            }
        }
        for j in 0..s {
            for k in 0..s {
                let c = self.k_s[k * s + j];
                if c != 0.0 {
                    let (wj, zk) = (j * n, k * n);
                    for r in 0..n {
                        self.w[wj + r] += z[zk + r] * c;
                    }
                }
            }
        }
        Ok(())
    }
}

/// Assembles the linear effective matrix from the three system matrices.
fn effective_matrix(
    sys: &LinearSystem,
    c: &HhtCoefficients,
) -> crate::Result<SparseColMat<usize, f64>> {
    let mut trip = Vec::new();
    for (m, w) in [
        (&sys.mass, c.mass_weight()),
        (&sys.damping, c.damping_weight()),
        (&sys.stiffness, c.stiffness_weight()),
    ] {
        let m = m.as_ref();
        for j in 0..m.ncols() {
            for (i, v) in m.row_idx_of_col(j).zip(m.val_of_col(j)) {
                trip.push((i, j, w * v));
            }
        }
    }
    super::linear_system::sparse(sys.n(), &trip, "effective")
}
