//! Semi-smooth Newton method for the steady-rolling tangential problem.
//!
//! The Coulomb law (eq. 4.48) with bound g = μp is written as the projection equation
//! `F(τ) = τ − P_g(τ − R s(τ)) = 0`, where `s = w + C τ` is the slip, `R` a positive scalar
//! (the inverse self-influence of an element; a scalar, so that slip stays opposite to τ) and `P_g` the projection on the disc
//! |τ| ≤ g (Alart & Curnier 1991; for rolling contact: González & Abascal 2002, Rodríguez-
//! Tembleque & Abascal 2010). `F = 0` holds exactly when each element either adheres (s = 0,
//! |τ| ≤ g) or slips (|τ| = g, τ opposite to s). Newton uses the generalised Jacobian
//! `J = I − ∂P (I − R C)` with `∂P = I` inside the disc and `g/|z| (I − ẑẑᵀ)` outside, and a
//! backtracking line search on ½|F|². Unlike Kalker's TANG it never switches an element
//! between adhesion and slip on its own: the switch follows from the projection of the current
//! iterate, and a step is taken only if it decreases the residual, so it cannot cycle; where no
//! descent is found the caller falls back to the transient march.
//!
//! Linear systems: up to `dense_limit` unknowns by dense LU of the reduced system (a slipping
//! element keeps only its angular unknown); above, by GMRES with FFT products of C, an
//! inexact-Newton tolerance and a block-Jacobi preconditioner over grid lines in the rolling
//! direction, or across it on slender ellipses (measured: 7–25 GMRES iterations per Newton step
//! at 40 × 40 in partial slip).

use super::convolution::Convolver;
use super::gmres::gmres;
use super::grid::Grid;
use super::small_lu::SmallLu;
use super::tangential::RollingOperator;
use crate::error::{Error, Result};
use faer::linalg::solvers::Solve;

/// Element aspect dx/dy above which the preconditioner's line blocks run across the rolling
/// direction. Measured on book chunks at ξ* = 0.44 (40 × 40, wall time, loaded machine): a/b = 7.7
/// 17.8 → 21.7 s (worse), 21.5: 27.6 → 25.6 s, 167: 40.5 → 28.3 s, 1292: 48.1 → 29.6 s.
const ACROSS_ASPECT: f64 = 15.0;

/// Outcome of the Newton iteration (the tractions are left at the last iterate).
pub(super) struct NewtonOutcome {
    /// Newton steps taken.
    pub iterations: usize,
    /// Whether max|F| ≤ tol · max(g) was reached.
    pub converged: bool,
}

/// Projection of `z` on the disc of radius `g`, and its Jacobian.
fn project(z: [f64; 2], g: f64) -> ([f64; 2], [[f64; 2]; 2]) {
    let nz = z[0].hypot(z[1]);
    if nz <= g {
        return (z, [[1.0, 0.0], [0.0, 1.0]]);
    }
    let (ex, ey) = (z[0] / nz, z[1] / nz);
    let f = g / nz;
    (
        [g * ex, g * ey],
        [
            [f * (1.0 - ex * ex), -f * ex * ey],
            [-f * ex * ey, f * (1.0 - ey * ey)],
        ],
    )
}

/// Dense `m v`.
fn matvec(m: &faer::Mat<f64>, v: &[f64]) -> Vec<f64> {
    let col = faer::Mat::<f64>::from_fn(v.len(), 1, |q, _| v[q]);
    let out = m * &col;
    (0..m.nrows()).map(|q| out[(q, 0)]).collect()
}

/// Solve `F(τ) = 0` from the tractions `t` (grid fields, zero outside contact).
#[allow(clippy::too_many_arguments)]
pub(super) fn semismooth_newton(
    grid: &Grid,
    op: &RollingOperator,
    conv: &mut Convolver,
    bound: &[f64],
    w: (&[f64], &[f64]),
    t: (&mut [f64], &mut [f64]),
    tol: f64,
    max_iter: usize,
    dense_limit: usize,
) -> Result<NewtonOutcome> {
    let (tx, ty) = t;
    let contact: Vec<usize> = (0..grid.len()).filter(|&m| bound[m] > 0.0).collect();
    let nc = contact.len();
    let gmax = bound.iter().cloned().fold(0.0, f64::max);
    if nc == 0 {
        return Ok(NewtonOutcome {
            iterations: 0,
            converged: true,
        });
    }
    let k = &op.kernels;
    // R must be a scalar (per element) so that R s ∥ τ means s ∥ τ.
    let r = 2.0 / (k.xx.at(0, 0) + k.yy.at(0, 0));
    let r = [r, r];
    // Dense C on the contact elements, unknowns ordered (x, y) per element (small problems);
    // larger ones use GMRES with FFT products.
    let dim = 2 * nc;
    let cmat = (dim <= dense_limit).then(|| {
        faer::Mat::<f64>::from_fn(dim, dim, |row, col| {
            let (a, b) = (contact[row / 2], contact[col / 2]);
            let (dk, dl) = (
                (a % grid.mx) as i64 - (b % grid.mx) as i64,
                (a / grid.mx) as i64 - (b / grid.mx) as i64,
            );
            match (row % 2, col % 2) {
                (0, 0) => k.xx.at(dk, dl),
                (1, 1) => k.yy.at(dk, dl),
                _ => k.xy.at(dk, dl),
            }
        })
    });
    let mut tau: Vec<f64> = contact.iter().flat_map(|&m| [tx[m], ty[m]]).collect();
    let (mut sx, mut sy) = (vec![0.0; grid.len()], vec![0.0; grid.len()]);
    op.slip(conv, tx, ty, w, (&mut sx, &mut sy));
    let mut s: Vec<f64> = contact.iter().flat_map(|&m| [sx[m], sy[m]]).collect();
    let residual = |tau: &[f64], s: &[f64], f: &mut [f64]| -> f64 {
        let mut norm2 = 0.0;
        for (a, &m) in contact.iter().enumerate() {
            let (i, j) = (2 * a, 2 * a + 1);
            let z = [tau[i] - r[0] * s[i], tau[j] - r[1] * s[j]];
            let (p, _) = project(z, bound[m]);
            f[i] = tau[i] - p[0];
            f[j] = tau[j] - p[1];
            norm2 += f[i] * f[i] + f[j] * f[j];
        }
        norm2
    };
    let mut f = vec![0.0; dim];
    let mut phi = residual(&tau, &s, &mut f);
    let (mut trial_tau, mut trial_s, mut trial_f) = (tau.clone(), s.clone(), f.clone());
    let mut iterations = 0;
    let mut converged = false;
    while iterations < max_iter {
        let fmax = f.iter().fold(0.0f64, |acc, v| acc.max(v.abs()));
        if fmax <= tol * gmax {
            converged = true;
            break;
        }
        iterations += 1;
        let step = match &cmat {
            Some(cmat) => dense_step(cmat, &contact, bound, r, &tau, &s, &f),
            None => {
                // Inexact Newton (Eisenstat & Walker 1996): the linear tolerance follows the
                // nonlinear residual, so early steps are cheap and the last ones exact.
                let rtol = (1e-2 * fmax / gmax).clamp(1e-12, 1e-3);
                krylov_step(grid, op, conv, &contact, bound, r, (&tau, &s, &f), rtol)?
            }
        };
        let ds = match &cmat {
            Some(cmat) => matvec(cmat, &step),
            None => apply_c(grid, op, conv, &contact, &step),
        };
        if !step.iter().all(|v| v.is_finite()) {
            return Err(Error::numerical(
                f64::NAN,
                "exact tangential solver (semi-smooth Newton)",
                "singular Newton system",
            ));
        }
        // Backtracking line search on ½|F|² (s is linear in τ: no new convolution needed).
        let mut alpha = 1.0;
        let accepted = loop {
            for q in 0..dim {
                trial_tau[q] = tau[q] + alpha * step[q];
                trial_s[q] = s[q] + alpha * ds[q];
            }
            let trial_phi = residual(&trial_tau, &trial_s, &mut trial_f);
            if trial_phi <= (1.0 - 1e-4 * alpha) * phi {
                phi = trial_phi;
                break true;
            }
            alpha *= 0.5;
            if alpha < 1e-6 {
                break false;
            }
        };
        if !accepted {
            break;
        }
        std::mem::swap(&mut tau, &mut trial_tau);
        std::mem::swap(&mut s, &mut trial_s);
        std::mem::swap(&mut f, &mut trial_f);
    }
    for (a, &m) in contact.iter().enumerate() {
        tx[m] = tau[2 * a];
        ty[m] = tau[2 * a + 1];
    }
    Ok(NewtonOutcome {
        iterations,
        converged,
    })
}

/// Newton step `J Δ = −F` by dense LU of the reduced system.
fn dense_step(
    cmat: &faer::Mat<f64>,
    contact: &[usize],
    bound: &[f64],
    r: [f64; 2],
    tau: &[f64],
    s: &[f64],
    f: &[f64],
) -> Vec<f64> {
    let (dim, nc) = (tau.len(), contact.len());
    // J = I − ∂P + ∂P R C, reduced: for a slipping element (∂P = f (I − ẑẑᵀ), f = g/|z|)
    // the ẑ row of J is ẑᵀ, so the radial step ẑᵀΔ = −ẑᵀF is known and only the angular
    // component is unknown; adhering elements keep both components.
    let (mut rows, mut cols) = (Vec::new(), Vec::new());
    let mut known = vec![0.0; dim];
    let mut col_of = vec![usize::MAX; nc];
    for (a, &m) in contact.iter().enumerate() {
        let (i, j) = (2 * a, 2 * a + 1);
        let z = [tau[i] - r[0] * s[i], tau[j] - r[1] * s[j]];
        let nz = z[0].hypot(z[1]);
        col_of[a] = cols.len();
        if nz <= bound[m] {
            // (element, row direction, row scale, diagonal term)
            rows.push((a, [1.0, 0.0], r[0], 0.0, -f[i]));
            rows.push((a, [0.0, 1.0], r[1], 0.0, -f[j]));
            cols.push((a, [1.0, 0.0]));
            cols.push((a, [0.0, 1.0]));
        } else {
            let (e, fz) = ([z[0] / nz, z[1] / nz], bound[m] / nz);
            let perp = [-e[1], e[0]];
            let radial = -(e[0] * f[i] + e[1] * f[j]);
            known[i] = radial * e[0];
            known[j] = radial * e[1];
            rows.push((
                a,
                perp,
                fz * r[0],
                1.0 - fz,
                -(perp[0] * f[i] + perp[1] * f[j]),
            ));
            cols.push((a, perp));
        }
    }
    let c_known = matvec(cmat, &known);
    let block = |a: usize, b: usize, rho: [f64; 2], gam: [f64; 2]| {
        let (i, j, k, l) = (2 * a, 2 * a + 1, 2 * b, 2 * b + 1);
        rho[0] * (cmat[(i, k)] * gam[0] + cmat[(i, l)] * gam[1])
            + rho[1] * (cmat[(j, k)] * gam[0] + cmat[(j, l)] * gam[1])
    };
    let jac = faer::Mat::<f64>::from_fn(rows.len(), cols.len(), |ri, ci| {
        let ((a, rho, scale, diag, _), (b, gam)) = (rows[ri], cols[ci]);
        let v = scale * block(a, b, rho, gam);
        if a == b && diag != 0.0 && ci == col_of[a] {
            v + diag
        } else {
            v
        }
    });
    let mut reduced = faer::Mat::<f64>::from_fn(rows.len(), 1, |ri, _| {
        let (a, rho, scale, _, rhs) = rows[ri];
        rhs - scale * (rho[0] * c_known[2 * a] + rho[1] * c_known[2 * a + 1])
    });
    jac.partial_piv_lu().solve_in_place(&mut reduced);
    let mut step = known;
    for (ci, &(b, gam)) in cols.iter().enumerate() {
        let v = reduced[(ci, 0)];
        step[2 * b] += v * gam[0];
        step[2 * b + 1] += v * gam[1];
    }
    step
}

/// `C v` on the contact elements by FFT (v ordered (x, y) per contact element).
fn apply_c(
    grid: &Grid,
    op: &RollingOperator,
    conv: &mut Convolver,
    contact: &[usize],
    v: &[f64],
) -> Vec<f64> {
    let n = grid.len();
    let (mut vx, mut vy) = (vec![0.0; n], vec![0.0; n]);
    for (a, &m) in contact.iter().enumerate() {
        vx[m] = v[2 * a];
        vy[m] = v[2 * a + 1];
    }
    let zero = vec![0.0; n];
    let (mut ox, mut oy) = (vec![0.0; n], vec![0.0; n]);
    op.slip(conv, &vx, &vy, (&zero, &zero), (&mut ox, &mut oy));
    contact.iter().flat_map(|&m| [ox[m], oy[m]]).collect()
}

/// Newton step `J Δ = −F` by GMRES with FFT products of C, preconditioned by the exact
/// Jacobian of each grid line in the rolling direction (block Jacobi over lines: within a line
/// the upstream coupling is as strong as the self coupling, across lines it is weak).
#[allow(clippy::too_many_arguments)]
fn krylov_step(
    grid: &Grid,
    op: &RollingOperator,
    conv: &mut Convolver,
    contact: &[usize],
    bound: &[f64],
    r: [f64; 2],
    (tau, s, f): (&[f64], &[f64], &[f64]),
    rtol: f64,
) -> Result<Vec<f64>> {
    let (dim, k) = (tau.len(), &op.kernels);
    let dp: Vec<[[f64; 2]; 2]> = contact
        .iter()
        .enumerate()
        .map(|(a, &m)| {
            let z = [
                tau[2 * a] - r[0] * s[2 * a],
                tau[2 * a + 1] - r[1] * s[2 * a + 1],
            ];
            project(z, bound[m]).1
        })
        .collect();
    // Line blocks: grid lines in the rolling direction, or across it on slender ellipses
    // (a/b ≳ 15: elements much longer in x than in y, so lateral neighbours couple most).
    let across = grid.dx > ACROSS_ASPECT * grid.dy;
    let key = |m: usize| if across { m % grid.mx } else { m / grid.mx };
    let mut lines: Vec<Vec<usize>> = Vec::new();
    {
        let mut by: std::collections::BTreeMap<usize, Vec<usize>> = Default::default();
        for (a, &m) in contact.iter().enumerate() {
            by.entry(key(m)).or_default().push(a);
        }
        lines.extend(by.into_values());
    }
    let factors: Vec<SmallLu> = lines
        .iter()
        .map(|line| {
            // J on the line, filled per element pair (a, b): rows of a, columns of b.
            let size = 2 * line.len();
            let mut mat = vec![0.0; size * size];
            for (ra, &a) in line.iter().enumerate() {
                let d = &dp[a];
                for (rb, &b) in line.iter().enumerate() {
                    let dk = (contact[a] % grid.mx) as i64 - (contact[b] % grid.mx) as i64;
                    let dl = (contact[a] / grid.mx) as i64 - (contact[b] / grid.mx) as i64;
                    let c = [
                        [k.xx.at(dk, dl), k.xy.at(dk, dl)],
                        [k.xy.at(dk, dl), k.yy.at(dk, dl)],
                    ];
                    for p in 0..2 {
                        let row = (2 * ra + p) * size + 2 * rb;
                        for q in 0..2 {
                            let mut v = r[0] * (d[p][0] * c[0][q] + d[p][1] * c[1][q]);
                            if a == b {
                                v += if p == q { 1.0 } else { 0.0 } - d[p][q];
                            }
                            mat[row + q] = v;
                        }
                    }
                }
            }
            SmallLu::from_row_major(size, mat)
        })
        .collect();
    let apply = |v: &[f64], out: &mut [f64]| {
        let cv = apply_c(grid, op, conv, contact, v);
        for a in 0..contact.len() {
            let (i, j) = (2 * a, 2 * a + 1);
            let d = &dp[a];
            let (u0, u1) = (v[i] - r[0] * cv[i], v[j] - r[1] * cv[j]);
            // J v = v − ∂P (v − R C v)
            out[i] = v[i] - (d[0][0] * u0 + d[0][1] * u1);
            out[j] = v[j] - (d[1][0] * u0 + d[1][1] * u1);
        }
    };
    // gather/scatter buffers of one line, allocated once per Newton step (not per GMRES iteration)
    let longest = lines.iter().map(Vec::len).max().unwrap_or(0);
    let (mut buf_in, mut buf_out) = (
        Vec::with_capacity(2 * longest),
        Vec::with_capacity(2 * longest),
    );
    let precondition = |v: &[f64], out: &mut [f64]| {
        for (line, lu) in lines.iter().zip(&factors) {
            buf_in.clear();
            buf_in.extend(line.iter().flat_map(|&a| [v[2 * a], v[2 * a + 1]]));
            buf_out.resize(buf_in.len(), 0.0);
            lu.solve(&buf_in, &mut buf_out);
            for (r, &a) in line.iter().enumerate() {
                out[2 * a] = buf_out[2 * r];
                out[2 * a + 1] = buf_out[2 * r + 1];
            }
        }
    };
    let rhs: Vec<f64> = f.iter().map(|v| -v).collect();
    let mut step = vec![0.0; dim];
    let out = gmres(apply, precondition, &rhs, &mut step, rtol, 60, 600);
    // A poor direction is caught by the line search; only a useless one is an error.
    if !(out.relative_residual <= 0.5) {
        return Err(Error::numerical(
            f64::NAN,
            "exact tangential solver (semi-smooth Newton, GMRES)",
            format!(
                "Newton system not solved: relative residual {:e} after {} GMRES iterations",
                out.relative_residual, out.iterations
            ),
        ));
    }
    Ok(step)
}
