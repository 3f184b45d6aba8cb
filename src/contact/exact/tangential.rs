//! The tangential steady-state rolling problem (Kalker 1990, ch. 5; thesis eqs. 4.44–4.48):
//! slip `s = w + C τ`, with the rigid slip `w = (ξ − φ y, η + φ x)` (4.44) and the discrete
//! steady-rolling operator `C` (4.47, see [`RollingKernels`]), subject to the Coulomb law (4.48)
//! with bound μ p.
//!
//! Solver: a semi-smooth Newton method with line search on the projection form of the law
//! ([`super::newton`]), which is exact in one step in full adhesion and converges in a few
//! steps in partial and full slip; should it stall, the transient rolling problem marched to its
//! steady state ([`super::transient`]) takes over from the Newton iterate. Either way the final
//! residual of the law is recomputed with a fresh slip and reported. Pointwise Gauss–Seidel on
//! C itself diverges: the upstream neighbour couples as strongly as the element itself, so
//! errors accumulate along each line; this is why no SteadyGS sweep on C is used here.

use super::convolution::{Convolver, Spectrum};
use super::element_law::{element_traction, ElementState};
use super::grid::Grid;
use super::influence::{Kernel, RollingKernels, RollingScheme};
use super::newton::{semismooth_newton, NewtonOutcome};
use super::transient::transient_gauss_seidel;
use crate::error::{Error, Result};

/// Steady-rolling operator of one grid: the kernels and their spectra.
pub struct RollingOperator {
    /// Slip kernels C_xx, C_xy, C_yy [1/Pa].
    pub kernels: RollingKernels,
    spectra: [Spectrum; 3],
    /// Spectra of the two-steps-upstream part `c_2 A(k + 2, l)/dx` (second-order scheme only),
    /// which the transient march takes from the time level before the last one.
    lag: Option<[Spectrum; 3]>,
}

impl RollingOperator {
    /// Build the operator for `grid`, shear modulus `g` [Pa], Poisson's ratio `nu` and the
    /// difference scheme of the rolling derivative.
    pub fn new(
        grid: &Grid,
        g: f64,
        nu: f64,
        scheme: RollingScheme,
        conv: &mut Convolver,
    ) -> RollingOperator {
        let kernels = RollingKernels::new(grid, g, nu, scheme);
        let spectra = [
            conv.spectrum_of_kernel(&kernels.xx),
            conv.spectrum_of_kernel(&kernels.xy),
            conv.spectrum_of_kernel(&kernels.yy),
        ];
        let lag = (kernels.scheme.weights().len() == 3).then(|| {
            let c2 = kernels.scheme.weights()[2] / grid.dx;
            let shifted = |c: usize| {
                let d = &kernels.disp[c];
                Kernel::tabulate(grid, |k, l| c2 * d.at(k + 2, l))
            };
            [
                conv.spectrum_of_kernel(&shifted(0)),
                conv.spectrum_of_kernel(&shifted(1)),
                conv.spectrum_of_kernel(&shifted(2)),
            ]
        });
        RollingOperator {
            kernels,
            spectra,
            lag,
        }
    }

    /// Adds `c_2 S² A d / dx` (the two-steps-upstream part of the operator) applied to the
    /// field `d` to `s`; nothing for the first-order scheme.
    pub(super) fn add_lag(
        &self,
        conv: &mut Convolver,
        d: (&[f64], &[f64]),
        s: (&mut [f64], &mut [f64]),
    ) {
        let Some([sxx, sxy, syy]) = &self.lag else {
            return;
        };
        let n = d.0.len();
        let (mut ox, mut oy) = (vec![0.0; n], vec![0.0; n]);
        conv.convolve_pair([sxx, sxy, syy], d.0, d.1, &mut ox, &mut oy);
        for m in 0..n {
            s.0[m] += ox[m];
            s.1[m] += oy[m];
        }
    }

    /// `s = w + C τ` by FFT.
    pub(super) fn slip(
        &self,
        conv: &mut Convolver,
        tx: &[f64],
        ty: &[f64],
        w: (&[f64], &[f64]),
        s: (&mut [f64], &mut [f64]),
    ) {
        let [sxx, sxy, syy] = &self.spectra;
        conv.convolve_pair([sxx, sxy, syy], tx, ty, s.0, s.1);
        for m in 0..tx.len() {
            s.0[m] += w.0[m];
            s.1[m] += w.1[m];
        }
    }
}

/// Iterative method of the tangential problem.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TangentialMethod {
    /// Semi-smooth Newton with line search, the transient march as fall-back (default).
    #[default]
    Newton,
    /// The transient march alone (slow; for cross-checks).
    Transient,
}

/// Creepages of the rolling problem.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Creepages {
    /// Longitudinal creepage ξ [-].
    pub xi: f64,
    /// Lateral creepage η [-].
    pub eta: f64,
    /// Spin creepage φ [1/m].
    pub phi: f64,
}

/// Result of the tangential problem.
#[derive(Debug, Clone)]
pub struct TangentialSolution {
    /// Tangential tractions on the wheel, x component [Pa].
    pub tx: Vec<f64>,
    /// Tangential tractions on the wheel, y component [Pa].
    pub ty: Vec<f64>,
    /// Slip (relative slip velocity over rolling speed), x component [-].
    pub sx: Vec<f64>,
    /// Slip, y component [-].
    pub sy: Vec<f64>,
    /// Adhesion/slip map.
    pub state: Vec<ElementState>,
    /// Iterations used: Newton steps plus, where the march took over, its Gauss–Seidel sweeps.
    pub sweeps: usize,
    /// Fixed-point residual max|τ − law(τ)| / max(μ p) with a freshly computed slip.
    pub residual: f64,
    /// Longitudinal force F_x [N] (eq. 4.49a).
    pub fx: f64,
    /// Lateral force F_y [N] (eq. 4.49b).
    pub fy: f64,
    /// Spin moment M_z [N·m] (eq. 4.49c).
    pub mz: f64,
}

/// Solve the steady rolling problem for element pressures `pressure` [Pa], friction `mu`;
/// `initial` optionally gives starting tractions (x, y grid fields) for the Newton iteration.
#[allow(clippy::too_many_arguments)]
pub fn solve_tangential(
    grid: &Grid,
    op: &RollingOperator,
    conv: &mut Convolver,
    pressure: &[f64],
    mu: f64,
    creep: Creepages,
    tol: f64,
    max_sweeps: usize,
    method: TangentialMethod,
    dense_limit: usize,
    initial: Option<(&[f64], &[f64])>,
) -> Result<TangentialSolution> {
    let n = grid.len();
    let bound: Vec<f64> = pressure.iter().map(|&p| mu * p.max(0.0)).collect();
    let gmax = bound.iter().cloned().fold(0.0, f64::max);
    let (mut wx, mut wy) = (vec![0.0; n], vec![0.0; n]);
    for j in 0..grid.my {
        for i in 0..grid.mx {
            let m = grid.index(i, j);
            wx[m] = creep.xi - creep.phi * grid.y(j); // eq. (4.44)
            wy[m] = creep.eta + creep.phi * grid.x(i);
        }
    }
    // Start from zero tractions, or from a neighbouring solution (a warm start: same fixed
    // point, fewer Newton steps), clipped to this problem's traction bound.
    let (mut tx, mut ty) = (vec![0.0; n], vec![0.0; n]);
    if let Some((ix, iy)) = initial.filter(|(ix, iy)| ix.len() == n && iy.len() == n) {
        for m in 0..n {
            let (x, y) = (ix[m], iy[m]);
            let scale = (bound[m] / x.hypot(y)).min(1.0);
            if bound[m] > 0.0 && scale.is_finite() {
                tx[m] = x * scale;
                ty[m] = y * scale;
            }
        }
    }
    let (mut sx, mut sy) = (wx.clone(), wy.clone());
    let mut sweeps = 0;
    let newton = match method {
        TangentialMethod::Newton => semismooth_newton(
            grid,
            op,
            conv,
            &bound,
            (&wx, &wy),
            (&mut tx, &mut ty),
            tol,
            max_sweeps,
            dense_limit,
        )?,
        TangentialMethod::Transient => NewtonOutcome {
            iterations: 0,
            converged: false,
        },
    };
    sweeps += newton.iterations;
    if !newton.converged {
        // Newton stalled (no descent along its direction): march the transient problem from
        // the Newton iterate; its fixed point is the same steady state.
        sweeps += transient_gauss_seidel(
            grid,
            op,
            conv,
            &bound,
            (&wx, &wy),
            (&mut tx, &mut ty),
            tol.max(1e-8),
            100 * max_sweeps,
        )
        .map_err(|e| match e {
            Error::Numerical { message, .. } => Error::numerical(
                f64::NAN,
                "exact tangential solver (semi-smooth Newton + transient Gauss-Seidel)",
                format!(
                    "{message} after {} Newton iterations (ξ={}, η={}, φ={} 1/m)",
                    newton.iterations, creep.xi, creep.eta, creep.phi
                ),
            ),
            other => other,
        })?;
    }
    op.slip(conv, &tx, &ty, (&wx, &wy), (&mut sx, &mut sy));
    // Any positive diagonal gives the same fixed point of the element law; use C's own.
    let diag = [op.kernels.xx.at(0, 0), op.kernels.yy.at(0, 0)];
    let mut state = vec![ElementState::Exterior; n];
    let mut residual = 0.0f64;
    for m in 0..n {
        if bound[m] <= 0.0 {
            continue;
        }
        let s0 = [sx[m] - diag[0] * tx[m], sy[m] - diag[1] * ty[m]];
        let (t, st) = element_traction(s0, diag, bound[m]);
        residual = residual.max((t[0] - tx[m]).abs().max((t[1] - ty[m]).abs()));
        state[m] = st;
        if st == ElementState::Adhesion {
            sx[m] = 0.0;
            sy[m] = 0.0;
        }
    }
    let residual = if gmax > 0.0 { residual / gmax } else { 0.0 };
    // Never a silent wrong answer: the law must hold to well within the force tolerances (the
    // element law's diagonal differs from Newton's scalar R, hence the margin over `tol`).
    if !(residual <= (10.0 * tol).max(1e-6)) {
        return Err(Error::numerical(
            f64::NAN,
            "exact tangential solver",
            format!(
                "Coulomb-law residual {residual:e} of max(μp) after {sweeps} iterations (ξ={}, η={}, φ={} 1/m)",
                creep.xi, creep.eta, creep.phi
            ),
        ));
    }
    let da = grid.area();
    let (mut fx, mut fy, mut mz) = (0.0, 0.0, 0.0);
    for j in 0..grid.my {
        for i in 0..grid.mx {
            let m = grid.index(i, j);
            fx += tx[m] * da;
            fy += ty[m] * da;
            mz += (grid.x(i) * ty[m] - grid.y(j) * tx[m]) * da;
        }
    }
    Ok(TangentialSolution {
        tx,
        ty,
        sx,
        sy,
        state,
        sweeps,
        residual,
        fx,
        fy,
        mz,
    })
}
