//! HHT-α time stepping of the train–structure system with a per-step coupled set (thesis
//! eqs. 4.67–4.90, Appendix C in its dynamic-flexibility form).
//!
//! Design. The linear block `A = M/(βΔt²) + (1+α)γ/(βΔt) C + (1+α) K` (structure, track and the
//! linear part of the vehicles) is factorised once per Δt. The coupled set S of a step holds the
//! wheelsets' equations (fixed) and the rail equations of the elements under the wheels at t+Δt
//! (they change as the train advances). Each step:
//! 1. assembles the HHT right-hand side and starts `A u₀ = rhs` (linear predictor): forward half
//!    only; u₀ is needed just at S (back solve on the ancestors of S in the elimination tree);
//! 2. builds `Z_SS = Eᵀ A⁻¹ E`: the vehicle block is computed once (vehicle and structure are
//!    uncoupled in A), the rail block comes from the [`FlexCache`] of rail columns;
//! 3. Newton on u_S in flexibility form ([`super::newton`]), contact forces from the coupling;
//! 4. applies the converged coupling forces, `u = A⁻¹ (rhs − (1+α) E f)`, and updates velocities
//!    and accelerations (4.79–4.80). `E f` has only |S| nonzeros: its forward solve runs along
//!    their elimination-tree paths and is added to the predictor's, then one full back solve.
//!    So a step costs about one full structure solve (`StructureBlock::{predict, finish}`).
//!
//! Cost notes (`railsafe bench step`): the right-hand side is one fused pass over M, C, K
//! ([`FusedMatrices`]); the rail columns of `A⁻¹` are computed only at the rail rows of their
//! window by sparse triangular solves ([`FlexCache`]); the step loop reuses its work arrays.
//!
//! A failing step is halved up to `max_cutbacks` times (each Δt level factorised on first need).

use super::coupling::{CoupledEval, TrainCoupling};
use super::flexibility::{dense_flexibility, FlexCache};
use super::newton::{solve as newton_solve, NewtonWork};
use super::wheel_law::LawData;
use crate::dynamics::hht::structure_block::StructureBlock;
use crate::dynamics::hht::{
    FusedMatrices, HhtCoefficients, HhtParams, LinearSystem, NewtonStats, StageTimers,
};
use crate::{Error, Result};
use std::time::Instant;

/// Kinematic state and the forces of the α-weighted terms.
#[derive(Debug, Clone)]
pub struct DynState {
    /// Time [s].
    pub t: f64,
    /// Displacements, velocities, accelerations (n).
    pub u: Vec<f64>,
    pub v: Vec<f64>,
    pub a: Vec<f64>,
    /// External load at t (n) [N].
    pub f_ext: Vec<f64>,
    /// Coupling (contact) internal force at t, scattered on the equations (n) [N].
    pub g: Vec<f64>,
}

struct Level {
    block: StructureBlock,
    flex: FlexCache,
    z_vehicle: Vec<f64>,
}

/// Per-step counters beyond the integrator's stage timers.
#[derive(Debug, Clone, Copy, Default)]
pub struct StepCounters {
    /// Rail columns of A⁻¹ computed (sparse solves).
    pub flexibility_solves: usize,
    /// Wall time of those solves [s].
    pub flexibility_s: f64,
}

/// The time stepper.
pub struct Stepper {
    params: HhtParams,
    sys: LinearSystem,
    fused: FusedMatrices,
    levels: Vec<Option<Level>>,
    window: usize,
    tolerance: f64,
    max_iterations: usize,
    /// Current state.
    pub state: DynState,
    /// Stage timers.
    pub timers: StageTimers,
    /// Newton statistics.
    pub stats: NewtonStats,
    /// Flexibility counters.
    pub counters: StepCounters,
    work: NewtonWork,
    /// A rail-column cache from an earlier run, used for level 0 when it fits.
    reuse: Option<FlexCache>,
    f1: Vec<f64>,
    rhs: Vec<f64>,
    p: Vec<f64>,
    /// Scratch of the coupled set (s): forces for the correction, predictor, previous state.
    fs: Vec<f64>,
    z: Vec<f64>,
    u0s: Vec<f64>,
    us: Vec<f64>,
    vs: Vec<f64>,
    prev: Vec<(f64, f64, f64)>,
    dofs: Vec<usize>,
    /// S and Δt level that `z` was built for.
    z_dofs: Vec<usize>,
    z_of: Option<usize>,
}

/// Why a step failed (retried with a smaller Δt).
struct StepFailure {
    t: f64,
    worst: usize,
    residual: f64,
    message: String,
}

impl Stepper {
    /// A stepper for `sys` starting from `state`; `window` = flexibility window in rail nodes.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        sys: LinearSystem,
        params: HhtParams,
        state: DynState,
        window: usize,
        tolerance: f64,
        max_iterations: usize,
        max_cutbacks: usize,
        coupling: &TrainCoupling,
        reuse: Option<FlexCache>,
    ) -> Result<Self> {
        params.validate()?;
        let n = sys.n();
        let fused = FusedMatrices::new(&sys.mass, &sys.damping, &sys.stiffness);
        let mut me = Self {
            params,
            sys,
            fused,
            levels: (0..=max_cutbacks).map(|_| None).collect(),
            window,
            tolerance,
            max_iterations,
            state,
            timers: StageTimers::default(),
            stats: NewtonStats::default(),
            counters: StepCounters::default(),
            work: NewtonWork::default(),
            reuse,
            f1: vec![0.0; n],
            rhs: vec![0.0; n],
            p: vec![0.0; n],
            fs: Vec::new(),
            z: Vec::new(),
            u0s: Vec::new(),
            us: Vec::new(),
            vs: Vec::new(),
            prev: Vec::new(),
            dofs: Vec::new(),
            z_dofs: Vec::new(),
            z_of: None,
        };
        me.ensure_level(0, coupling)?;
        Ok(me)
    }

    fn ensure_level(&mut self, level: usize, coupling: &TrainCoupling) -> Result<()> {
        if self.levels[level].is_none() {
            let start = Instant::now();
            let dt = self.params.dt / f64::powi(2.0, level as i32);
            let mut block =
                StructureBlock::new(&self.sys, HhtCoefficients::new(&self.params, dt), &[])?;
            let z_vehicle = dense_flexibility(&mut block, coupling.vehicle_eqs());
            let (track, n) = (coupling.track(), self.sys.n());
            let flex = match self.reuse.take() {
                Some(c) if level == 0 && c.fits(track, self.window, n) => c,
                _ => FlexCache::new(track, self.window, n),
            };
            self.levels[level] = Some(Level {
                block,
                flex,
                z_vehicle,
            });
            StageTimers::add(&mut self.timers.factorisation, start);
        }
        Ok(())
    }

    /// Entries of the full-step factor L and the mean elimination-tree path length from the
    /// equations `eqs` (None for a supernodal factor): the cost indicators of the sparse solves.
    pub fn factor_stats(&self, eqs: &[usize]) -> Option<(usize, Option<f64>)> {
        self.levels[0].as_ref().map(|l| l.block.factor_stats(eqs))
    }

    /// The full-step rail-column cache, for the next run of the same model and Δt.
    pub fn take_flex_cache(&mut self) -> Option<FlexCache> {
        self.levels[0].take().map(|l| l.flex)
    }

    /// Advances one step Δt (halving on failure).
    pub fn step(
        &mut self,
        coupling: &mut TrainCoupling,
        law: &LawData,
        load: &mut dyn FnMut(f64, &mut [f64]),
    ) -> Result<usize> {
        match self.advance(0, coupling, law, load) {
            Ok(it) => Ok(it),
            Err(f) => Err(Error::numerical(
                f.t,
                describe(coupling, f.worst),
                format!(
                    "{} (last residual {:.3e} m, after {} cut-backs)",
                    f.message,
                    f.residual,
                    self.levels.len() - 1
                ),
            )),
        }
    }

    fn advance(
        &mut self,
        level: usize,
        coupling: &mut TrainCoupling,
        law: &LawData,
        load: &mut dyn FnMut(f64, &mut [f64]),
    ) -> std::result::Result<usize, StepFailure> {
        let t = self.state.t;
        self.ensure_level(level, coupling)
            .map_err(|e| StepFailure {
                t,
                worst: usize::MAX,
                residual: f64::NAN,
                message: e.to_string(),
            })?;
        match self.single_step(level, coupling, law, load) {
            Ok(it) => {
                self.stats.steps += 1;
                self.stats.iterations += it;
                self.stats.max_iterations = self.stats.max_iterations.max(it);
                Ok(it)
            }
            Err(f) if level + 1 < self.levels.len() && f.worst != usize::MAX => {
                self.stats.cutbacks += 1;
                let a = self.advance(level + 1, coupling, law, load)?;
                let b = self.advance(level + 1, coupling, law, load)?;
                Ok(a + b)
            }
            Err(f) => Err(f),
        }
    }

    fn single_step(
        &mut self,
        level: usize,
        coupling: &mut TrainCoupling,
        law: &LawData,
        load: &mut dyn FnMut(f64, &mut [f64]),
    ) -> std::result::Result<usize, StepFailure> {
        let lv = self.levels[level].as_mut().expect("level built");
        let c = lv.block.coeffs;
        let st = &mut self.state;
        let n = self.sys.n();
        let t1 = st.t + c.dt;

        // 1. right-hand side (eqs. 4.75–4.76 with 4.79–4.80) and the linear predictor
        let start = Instant::now();
        self.f1.iter_mut().for_each(|x| *x = 0.0);
        load(t1, &mut self.f1);
        let (opa, al) = (c.one_plus_alpha, c.alpha);
        for i in 0..n {
            self.rhs[i] = opa * self.f1[i] - al * st.f_ext[i] + al * st.g[i];
        }
        // M p + C q + α K u with p = a_u u + a_v v + a_a a, q = (1+α)(v_u u − v_v v − v_a a) + α v
        self.fused.apply_hht(
            &mut self.rhs,
            &st.u,
            &st.v,
            &st.a,
            [c.a_u, c.a_v, c.a_a],
            [opa * c.v_u, -opa * c.v_v + al, -opa * c.v_a],
            al,
        );
        StageTimers::add(&mut self.timers.assembly, start);
        let start = Instant::now();
        lv.block.predict(&self.rhs);
        StageTimers::add(&mut self.timers.structure_solve, start);

        // 2. coupled set and its flexibility
        let start = Instant::now();
        coupling.prepare(t1);
        self.dofs.clear();
        self.dofs.extend_from_slice(coupling.dofs());
        let dofs = &self.dofs;
        let nv = coupling.vehicle_eqs().len();
        let s = dofs.len();
        // Z_SS only changes when S does (a wheel moves onto the next element) or with the Δt level
        if self.z_of != Some(level) || self.z_dofs != *dofs {
            let fstart = Instant::now();
            let before = lv.flex.solves;
            lv.flex.ensure(&dofs[nv..], &mut lv.block);
            if lv.flex.solves > before {
                self.counters.flexibility_solves += lv.flex.solves - before;
                self.counters.flexibility_s += fstart.elapsed().as_secs_f64();
            }
            let z = &mut self.z;
            z.clear();
            z.resize(s * s, 0.0);
            for i in 0..nv {
                z[i * s..i * s + nv].copy_from_slice(&lv.z_vehicle[i * nv..(i + 1) * nv]);
            }
            for i in nv..s {
                for j in nv..s {
                    z[i * s + j] = lv.flex.get(dofs[i], dofs[j]);
                }
            }
            self.z_dofs.clone_from(dofs);
            self.z_of = Some(level);
        }
        let z = &self.z;
        StageTimers::add(&mut self.timers.assembly, start);

        // 3. Newton on the coupled DOFs
        let half_minus_beta = 0.5 - 1.0 / (c.a_u * c.dt * c.dt);
        let (u0s, us, prev, vs) = (&mut self.u0s, &mut self.us, &mut self.prev, &mut self.vs);
        let start = Instant::now();
        u0s.clear();
        u0s.resize(s, 0.0);
        lv.block.predicted_at(dofs, u0s);
        StageTimers::add(&mut self.timers.structure_solve, start);
        if let Some(k) = u0s.iter().position(|x| !x.is_finite()) {
            return Err(StepFailure {
                t: t1,
                worst: usize::MAX,
                residual: f64::NAN,
                message: format!("non-finite predicted displacement at equation {}", dofs[k]),
            });
        }
        us.clear();
        us.extend(
            dofs.iter()
                .map(|&d| st.u[d] + c.dt * st.v[d] + c.dt * c.dt * half_minus_beta * st.a[d]),
        );
        prev.clear();
        prev.extend(dofs.iter().map(|&d| (st.u[d], st.v[d], st.a[d])));
        vs.clear();
        vs.resize(s, 0.0);
        let nl_time = std::cell::Cell::new(std::time::Duration::ZERO);
        let start = Instant::now();
        let mut eval = |u: &[f64], out: &mut CoupledEval| {
            let t0 = Instant::now();
            for k in 0..s {
                let (pu, pv, pa) = prev[k];
                vs[k] = c.velocity(u[k] - pu, pv, pa);
            }
            coupling.evaluate(law, u, &vs, out);
            nl_time.set(nl_time.get() + t0.elapsed());
        };
        let res = newton_solve(
            z,
            u0s,
            us,
            opa,
            opa * c.v_u,
            self.tolerance,
            self.max_iterations,
            &mut self.work,
            &mut eval,
        );
        let total = start.elapsed();
        self.timers.nonlinear_eval += nl_time.get();
        self.timers.coupled_solve += total.saturating_sub(nl_time.get());
        let iterations = res.map_err(|f| StepFailure {
            t: t1,
            worst: f.worst,
            residual: f.residual,
            // a contact-search failure (online mode) names its wheel
            message: match coupling.search_failure.take() {
                Some(m) => format!("{m} ({})", f.message),
                None => f.message,
            },
        })?;
        coupling.accept();

        // 4. exact update with the converged coupling forces
        let start = Instant::now();
        let f = &self.work.eval.force;
        self.fs.clear();
        self.fs.extend(f.iter().map(|&fk| -opa * fk));
        lv.block.finish(dofs, &self.fs, &mut self.p);
        StageTimers::add(&mut self.timers.structure_solve, start);
        if let Some(i) = self.p.iter().position(|x| !x.is_finite()) {
            return Err(StepFailure {
                t: t1,
                worst: usize::MAX,
                residual: f64::NAN,
                message: format!("non-finite displacement at equation {i}"),
            });
        }
        let start = Instant::now();
        // clear the previous step's coupling forces (rail DOFs may have left S)
        st.g.iter_mut().for_each(|x| *x = 0.0);
        for (k, &d) in dofs.iter().enumerate() {
            st.g[d] = f[k];
        }
        for i in 0..n {
            let u1 = self.p[i];
            let d = u1 - st.u[i];
            let a1 = c.acceleration(d, st.v[i], st.a[i]);
            st.v[i] = c.velocity(d, st.v[i], st.a[i]);
            st.a[i] = a1;
            st.u[i] = u1;
        }
        st.t = t1;
        std::mem::swap(&mut st.f_ext, &mut self.f1);
        StageTimers::add(&mut self.timers.update, start);
        Ok(iterations)
    }
}

/// Names coupled index `k` for messages: the wheel whose terms contain it, or a rail equation.
pub fn describe(coupling: &TrainCoupling, k: usize) -> String {
    let Some(&eq) = coupling.dofs().get(k) else {
        return "structure".into();
    };
    for w in &coupling.wheels {
        if w.point.iter().flatten().any(|t| t.0 == eq) {
            return format!(
                "car {}, wheel {}{} (equation {eq})",
                w.car,
                w.axle,
                if w.side == 0 { 'L' } else { 'R' }
            );
        }
    }
    format!("rail equation {eq}")
}
