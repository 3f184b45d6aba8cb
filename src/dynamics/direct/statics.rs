//! Static equilibrium under gravity as the initial state (thesis §4.6.4).
//!
//! The vehicles float in K (they are held only by the contact), so the static stiffness is
//! regularised with springs `R` from every wheelset DOF to the ground: `K_R = K + E R Eᵀ`. The
//! regularisation is then removed again on the DOFs the contact holds (wheelset uy, uz, θx) by adding
//! `−R` to the coupling's stiffness: the coupled equations `u_S = u₀_S − Z (f(u_S) − R u_S)` with
//! `Z = Eᵀ K_R⁻¹ E` are exact for those DOFs. It stays on ux, θy, θz, which gravity does not load
//! and the contact does not hold statically (creep forces vanish at rest): they stay at zero.

use super::coupling::TrainCoupling;
use super::flexibility::dense_flexibility;
use super::newton::{solve as newton_solve, NewtonWork};
use super::wheel_law::LawData;
use crate::dynamics::hht::structure_block::StructureBlock;
use crate::dynamics::hht::{HhtCoefficients, LinearSystem};
use crate::fe::Dof;
use crate::{Error, Result};
use faer::sparse::{SparseColMat, Triplet};

/// Regularisation stiffness of the static solve [N/m, N·m/rad].
pub const REGULARISATION: f64 = 1e7;

/// Newton iterations allowed for the lateral release. The line search crawls along the weakly
/// held lateral direction past the table law's contact-point jumps: measured on the first 16
/// realisations of the default ensemble cell (`bench lockstep`, 21 release solves), 2–3
/// iterations for 15, then 17, 19, 66, 66, 103, 103 (Newton on contact coordinates, whose Armijo
/// norm no longer counts every rail DOF of S; before, all within 30).
pub const LATERAL_RELEASE_ITERATIONS: usize = 200;

/// Result of the static solve.
#[derive(Debug, Clone)]
pub struct StaticState {
    /// Displacements (n).
    pub u: Vec<f64>,
    /// Coupling force scattered on the equations (n).
    pub g: Vec<f64>,
    /// Velocities (n) of the structure's quasi-static state as the train rolls on at its speed
    /// ([`convected_velocity`]); zero on the vehicle equations.
    pub v: Vec<f64>,
    /// Newton iterations.
    pub iterations: usize,
    /// Residual [m] of the second pass (wheelsets released laterally) when it did not converge: the
    /// state is then the first pass's, with the wheelsets held laterally by the regularisation
    /// springs, so the start carries a small lateral out-of-balance. `None` when fully released.
    pub lateral_release_residual_m: Option<f64>,
}

/// Solves `K u + f_contact(u) = f` for the train at rest at t = 0 (`coupling` prepared at t = 0,
/// its speed temporarily zero). `held[k]` lists the wheelset equations with their DOF kind.
pub fn static_equilibrium(
    sys: &LinearSystem,
    coupling: &mut TrainCoupling,
    law: &LawData,
    wheelset_eqs: &[(usize, Dof)],
    f: &[f64],
    tolerance: f64,
) -> Result<StaticState> {
    let n = sys.n();
    let k = sys.stiffness.as_ref();
    let mut trip = Vec::with_capacity(k.compute_nnz() + wheelset_eqs.len());
    for j in 0..k.ncols() {
        for (i, v) in k.row_idx_of_col(j).zip(k.val_of_col(j)) {
            trip.push(Triplet::new(i, j, *v));
        }
    }
    for &(e, _) in wheelset_eqs {
        trip.push(Triplet::new(e, e, REGULARISATION));
    }
    let k_reg = SparseColMat::try_new_from_triplets(n, n, &trip)
        .map_err(|e| Error::Other(format!("static stiffness: {e:?}")))?;
    let stat = LinearSystem {
        mass: sys.mass.clone(),
        damping: sys.damping.clone(),
        stiffness: k_reg,
    };
    let coeffs = HhtCoefficients {
        one_plus_alpha: 1.0,
        alpha: 0.0,
        a_u: 0.0,
        a_v: 0.0,
        a_a: 0.0,
        v_u: 0.0,
        v_v: 0.0,
        v_a: 0.0,
        dt: 1.0,
    };
    let mut block = StructureBlock::new(&stat, coeffs, &[]).map_err(|_| {
        Error::numerical(
            0.0,
            "static equilibrium",
            "the regularised static stiffness is not positive definite (is the structure supported?)",
        )
    })?;
    let mut u0 = f.to_vec();
    block.solve_in_place(&mut u0, 1);
    // the structure part of u0 is the dead-load deflection (vehicles and structure are uncoupled in K)
    let mut reference = u0.clone();
    for &(e, _) in wheelset_eqs {
        reference[e] = 0.0;
    }
    coupling.rail_reference = Some(reference);
    // two passes: the second with the rigid rails lowered by the FE track's static deflection
    let mut result = None;
    for pass in 0..2 {
        coupling.prepare(0.0);
        let dofs = coupling.dofs().to_vec();
        // Newton on the contact coordinates (coupling.rs docs; the vehicle equations first)
        let s = coupling.ncontact();
        let (mut z, mut u0s) = (Vec::new(), Vec::new());
        coupling.project_flexibility(&dense_flexibility(&mut block, &dofs), &mut z);
        coupling.project_full(&u0, &mut u0s);
        let mut extra = vec![0.0; s];
        for (k, d) in coupling.vehicle_eqs().iter().enumerate() {
            if let Some(&(_, dof)) = wheelset_eqs.iter().find(|(e, _)| e == d) {
                if matches!(dof, Dof::Uz | Dof::Rx) {
                    extra[k] = -REGULARISATION;
                }
            }
        }
        let speed = coupling.speed;
        coupling.speed = 0.0;
        coupling.diag_extra = extra;
        let zero = vec![0.0; s];
        let mut us = u0s.clone();
        let mut lateral_release_residual_m = None;
        // line search: the table law's contact-point jumps make plain Newton 2-cycle (newton.rs)
        let mut work = NewtonWork::default();
        work.line_search = true;
        let res = newton_solve(
            &z,
            &u0s,
            &mut us,
            1.0,
            0.0,
            tolerance,
            60,
            &mut work,
            &mut |u, out| coupling.evaluate(law, u, &zero, out),
        );
        // release the lateral DOFs too, starting from the converged point (kept when it fails)
        if res.is_ok() {
            let mut lateral = coupling.diag_extra.clone();
            for (k, d) in coupling.vehicle_eqs().iter().enumerate() {
                if wheelset_eqs
                    .iter()
                    .any(|&(e, dof)| e == *d && dof == Dof::Uy)
                {
                    lateral[k] = -REGULARISATION;
                }
            }
            let saved = (us.clone(), work.eval.clone());
            coupling.diag_extra = lateral;
            let r2 = newton_solve(
                &z,
                &u0s,
                &mut us,
                1.0,
                0.0,
                tolerance,
                LATERAL_RELEASE_ITERATIONS,
                &mut work,
                &mut |u, out| coupling.evaluate(law, u, &zero, out),
            );
            if let Err(e) = r2 {
                us = saved.0;
                work.eval = saved.1;
                lateral_release_residual_m = Some(e.residual);
            }
        }
        coupling.diag_extra.clear();
        // the contact force alone (without the regularisation correction) at the solution, at
        // rest; both over S
        let mut f_reg = Vec::new();
        coupling.expand_to_set(&work.eval.force, &mut f_reg);
        let mut g = vec![0.0; n];
        coupling.evaluate(law, &us, &zero, &mut work.eval);
        coupling.speed = speed;
        let mut f_contact = Vec::new();
        coupling.expand_to_set(&work.eval.force, &mut f_contact);
        for (k, &d) in dofs.iter().enumerate() {
            g[d] = f_contact[k];
        }
        let iterations = res.map_err(|e| {
            Error::numerical(
                0.0,
                super::stepper::describe(coupling, e.worst),
                format!(
                    "static equilibrium: {} (residual {:.3e} m)",
                    e.message, e.residual
                ),
            )
        })?;
        // full displacement: u = u₀ − K_R⁻¹ E (f_nl − R u_S)
        let mut x = vec![0.0; n];
        for (k, &d) in dofs.iter().enumerate() {
            x[d] = -f_reg[k];
        }
        block.solve_in_place(&mut x, 1);
        let u: Vec<f64> = u0.iter().zip(&x).map(|(a, b)| a + b).collect();

        let offset = coupling.mean_rail_deflection(&u, 0.0);
        result = Some(StaticState {
            u,
            g,
            v: Vec::new(),
            iterations,
            lateral_release_residual_m,
        });
        match offset {
            Some(o)
                if pass == 0
                    && !coupling.track().rails.is_empty()
                    && (o - coupling.rigid_offset).abs() > 1e-7 =>
            {
                coupling.rigid_offset = o;
            }
            _ => break,
        }
    }
    let mut st = result.expect("at least one pass");
    st.v = convected_velocity(coupling, &mut block, n);
    Ok(st)
}

/// Travel [m] of the central difference in [`convected_velocity`].
const CONVECTION_STEP_M: f64 = 1e-3;

/// Rate of the structure's quasi-static state as the train rolls on with its static wheel
/// forces F: u(t) = K⁻¹ (f − Pᵀ(x(t)) F), so u̇ = −K⁻¹ (dPᵀ/dt) F, the deflection bowls moving
/// with the wheels (dPᵀ/dt by a central difference over ±[`CONVECTION_STEP_M`] of travel; the
/// vehicle rows of P do not move and cancel). Why: a structure at rest under wheels moving at
/// speed is compressed ahead of each wheel in the first step and released behind it. Measured on
/// a smooth track (two cars, one span, 350 km/h), worst Q/Q0 in the first 12 ms: 1.137 and 0.853
/// from rest, 1.103 and 0.881 with this velocity (first step 1.008). What remains is the steady
/// moving bowl's damping and inertia, which this quasi-static rate leaves out (a quasi-static
/// initial acceleration as well changed it by < 0.01). The coupling is left prepared at t = 0.
fn convected_velocity(
    coupling: &mut TrainCoupling,
    block: &mut StructureBlock,
    n: usize,
) -> Vec<f64> {
    let mut rate = vec![0.0; n];
    if coupling.speed == 0.0 {
        return rate;
    }
    let tau = CONVECTION_STEP_M / coupling.speed.abs();
    let (mut fc, mut fs) = (Vec::new(), Vec::new());
    for (sign, t) in [(1.0, tau), (-1.0, -tau)] {
        coupling.prepare(t);
        coupling.last_forces_at_set(&mut fc);
        coupling.expand_to_set(&fc, &mut fs);
        for (k, &d) in coupling.dofs().iter().enumerate() {
            rate[d] -= sign * fs[k] / (2.0 * tau);
        }
    }
    coupling.prepare(0.0);
    block.solve_in_place(&mut rate, 1);
    rate
}
