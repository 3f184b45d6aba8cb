//! Newton iterations on the coupled DOFs in flexibility form (eqs. 4.81–4.90 condensed onto S).
//! The callers pass the contact coordinates of S (coupling.rs docs): then `u_S`, `Z` below are
//! P u_S and P Z Pᵀ, the same iterates in 40 instead of 88 unknowns per car.
//!
//! With the linear predictor `u₀` (one structure solve) and the flexibility `Z = Eᵀ A⁻¹ E` of the
//! coupled DOFs, the coupled displacements satisfy `u_S = u₀_S − w Z f(u_S)` (w = 1 + α in the
//! HHT-α step, 1 in statics). Newton solves `r(u_S) = u_S − u₀_S + w Z f(u_S) = 0` with
//! `J = I + Z (w K_t + c C_t)` (c = (1 + α) γ/(βΔt) for the velocity dependence). The residual is a
//! displacement (the flexibility-weighted force residual ψ of eq. 4.90); convergence when
//! ‖r‖∞ ≤ tolerance [m] and the last correction is below it too.

use super::coupling::CoupledEval;
use crate::dynamics::hht::FastLu;

/// Relative convergence test: the last correction must also be below this fraction of the total
/// correction from the initial guess. The absolute tolerance alone accepts the first iterate
/// whenever the whole motion of a step is below it (a train at rest): with the modified tangent
/// (linear-theory damping, §4.6.1.3, `creep_tangent = "linear"`) that iterate carries the explicit predictor's error, which
/// under the stiff low-speed creep damping grows ×20 per step up to the tolerance level and then
/// random-walks (rest drift 2e-8 m over 10 s; 6e-13 m with this test).
pub const STEP_RELATIVE: f64 = 1e-4;

/// Smallest last correction the relative test asks for [m] (round-off level of the coupled DOFs).
pub const STEP_FLOOR: f64 = 1e-15;

/// Step halvings of the line search before the last (shortest) trial is taken anyway.
pub const MAX_BACKTRACKS: usize = 12;

/// Armijo sufficient-decrease constant of the line search.
const ARMIJO: f64 = 1e-4;

/// Outcome of a failed solve.
#[derive(Debug, Clone)]
pub struct NewtonFailure {
    /// Coupled index with the largest residual.
    pub worst: usize,
    /// Last ‖r‖∞ [m].
    pub residual: f64,
    /// What went wrong.
    pub message: String,
}

/// Work arrays, reused across steps.
#[derive(Default)]
pub struct NewtonWork {
    r: Vec<f64>,
    start: Vec<f64>,
    /// Iterate before the line-search trial, and the Newton correction.
    prev: Vec<f64>,
    dir: Vec<f64>,
    jac: Vec<f64>,
    lu: FastLu,
    /// Nonzeros (column, value) of `w K + c C` by row, and their row starts.
    g_nz: Vec<(usize, f64)>,
    g_ptr: Vec<usize>,
    /// Last evaluation (forces at the converged point on success).
    pub eval: CoupledEval,
    /// Backtracking line search on ‖r‖₂ (off: the full Newton step, as in the time stepping).
    pub line_search: bool,
    /// Step halvings taken by the line search (cumulative, for diagnostics).
    pub backtracks: usize,
}

/// Residual `r = u − u₀ + w Z f` into `r`; returns (‖r‖∞, its index, ‖r‖₂).
fn residual(
    z: &[f64],
    u0: &[f64],
    u: &[f64],
    w: f64,
    f: &[f64],
    r: &mut [f64],
) -> (f64, usize, f64) {
    let s = u.len();
    let mut worst = 0;
    let mut norm = 0.0f64;
    let mut sq = 0.0f64;
    for i in 0..s {
        let zf: f64 = z[i * s..(i + 1) * s]
            .iter()
            .zip(f)
            .map(|(a, b)| a * b)
            .sum();
        let ri = u[i] - u0[i] + w * zf;
        r[i] = ri;
        sq += ri * ri;
        if !(ri.abs() <= norm) {
            norm = ri.abs();
            worst = i;
        }
    }
    (norm, worst, sq.sqrt())
}

/// Solves for `u` (in: predictor, out: solution). `eval(u, out)` fills the forces and tangents.
/// Returns the number of iterations.
#[allow(clippy::too_many_arguments)]
pub fn solve(
    z: &[f64],
    u0: &[f64],
    u: &mut [f64],
    w_force: f64,
    w_damping: f64,
    tolerance: f64,
    max_iterations: usize,
    work: &mut NewtonWork,
    eval: &mut dyn FnMut(&[f64], &mut CoupledEval),
) -> Result<usize, NewtonFailure> {
    let s = u.len();
    work.r.resize(s, 0.0);
    let mut last;
    let mut step = f64::INFINITY;
    work.start.clear();
    work.start.extend_from_slice(u);
    // Some((‖r‖∞, worst, ‖r‖₂)) when `work.r` and `work.eval` already hold the current iterate's
    // residual and evaluation (an accepted line-search trial)
    let mut current: Option<(f64, usize, f64)> = None;
    for iter in 0..=max_iterations {
        let (norm, worst, norm2) = match current.take() {
            Some(c) => c,
            None => {
                eval(u, &mut work.eval);
                residual(z, u0, u, w_force, &work.eval.force, &mut work.r)
            }
        };
        last = norm;
        if !norm.is_finite() {
            return Err(NewtonFailure {
                worst,
                residual: norm,
                message: "non-finite contact force or residual (NaN)".into(),
            });
        }
        let moved = u
            .iter()
            .zip(&work.start)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        let step_ok = step <= (STEP_RELATIVE * moved).max(STEP_FLOOR) || norm == 0.0;
        if norm <= tolerance && (iter > 0 || step <= tolerance || norm == 0.0) && step_ok {
            return Ok(iter);
        }
        if iter == max_iterations {
            return Err(NewtonFailure {
                worst,
                residual: last,
                message: format!(
                    "Newton did not converge in {max_iterations} iterations (tolerance {tolerance:.1e} m)"
                ),
            });
        }
        // J = I + Z (w K + c C), using the sparsity of the tangents: row i of J adds
        // z_ik · (row k of G) over k ascending (the same sums, in the same order, as column by
        // column; rows keep the writes contiguous)
        let (kt, ct) = (&work.eval.stiffness, &work.eval.damping);
        work.g_ptr.clear();
        work.g_nz.clear();
        work.g_ptr.push(0);
        for k in 0..s {
            for l in 0..s {
                let g = w_force * kt[k * s + l] + w_damping * ct[k * s + l];
                if g != 0.0 {
                    work.g_nz.push((l, g));
                }
            }
            work.g_ptr.push(work.g_nz.len());
        }
        work.jac.clear();
        work.jac.resize(s * s, 0.0);
        for i in 0..s {
            let row = &mut work.jac[i * s..(i + 1) * s];
            row[i] = 1.0;
            for k in 0..s {
                let zik = z[i * s + k];
                if zik == 0.0 {
                    continue; // Z is block-diagonal (vehicle | rail): adds nothing
                }
                for &(l, g) in &work.g_nz[work.g_ptr[k]..work.g_ptr[k + 1]] {
                    row[l] += zik * g;
                }
            }
        }
        if let Err(p) = work.lu.factor(&work.jac, s) {
            return Err(NewtonFailure {
                worst: p.min(s.saturating_sub(1)),
                residual: last,
                message: format!("singular Newton matrix (pivot {p})"),
            });
        }
        work.lu.solve(&mut work.r);
        if !work.line_search {
            step = 0.0;
            for i in 0..s {
                u[i] -= work.r[i];
                step = step.max(work.r[i].abs());
            }
            continue;
        }
        work.prev.clear();
        work.prev.extend_from_slice(u);
        std::mem::swap(&mut work.dir, &mut work.r);
        work.r.resize(s, 0.0);
        let mut lambda = 1.0;
        for halving in 0..=MAX_BACKTRACKS {
            for i in 0..s {
                u[i] = work.prev[i] - lambda * work.dir[i];
            }
            eval(u, &mut work.eval);
            let trial = residual(z, u0, u, w_force, &work.eval.force, &mut work.r);
            current = Some(trial);
            // NaN fails the test: halve (and report it at the top if it stays)
            if trial.2 <= (1.0 - ARMIJO * lambda) * norm2 || halving == MAX_BACKTRACKS {
                break;
            }
            lambda *= 0.5;
            work.backtracks += 1;
        }
        step = lambda * work.dir.iter().fold(0.0f64, |m, d| m.max(d.abs()));
    }
    unreachable!("the loop returns")
}
