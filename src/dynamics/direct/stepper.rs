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
//! 3. Newton in flexibility form ([`super::newton`]) on the contact coordinates c = P u_S (the
//!    vehicle equations and each wheel's rail-head point; P Z Pᵀ, coupling.rs docs), the contact
//!    forces on S as Pᵀ f_c;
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
//!
//! The per-realisation part of a step (coupled set, Z, Newton, commit) is [`CoupledStep`], shared
//! with the lockstep engine ([`super::lockstep`]), which does the structure solves of many
//! realisations at once.

use super::coupling::{CoupledEval, TrainCoupling};
use super::flexibility::{dense_flexibility, FlexCache};
use super::newton::{solve as newton_solve, NewtonWork};
use super::wheel_law::LawData;
use crate::dynamics::hht::multi_rhs::NODE_BLOCK;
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
    coupled: CoupledStep,
    /// A rail-column cache from an earlier run, used for level 0 when it fits.
    reuse: Option<FlexCache>,
    f1: Vec<f64>,
    rhs: Vec<f64>,
    p: Vec<f64>,
}

/// Why a step failed (retried with a smaller Δt).
pub(crate) struct StepFailure {
    /// Time aimed at [s].
    pub t: f64,
    /// Coupled index with the largest residual (usize::MAX: not a Newton failure, no retry).
    pub worst: usize,
    /// Last residual ‖r‖∞ [m].
    pub residual: f64,
    /// What went wrong.
    pub message: String,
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
            coupled: CoupledStep::default(),
            reuse,
            f1: vec![0.0; n],
            rhs: vec![0.0; n],
            p: vec![0.0; n],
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
        let t1 = st.t + c.dt;

        // 1. right-hand side (eqs. 4.75–4.76 with 4.79–4.80) and the linear predictor
        let start = Instant::now();
        self.f1.iter_mut().for_each(|x| *x = 0.0);
        load(t1, &mut self.f1);
        load_terms(&c, &[(&self.f1, &*st)], &mut self.rhs);
        let (opa, al) = (c.one_plus_alpha, c.alpha);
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
        let cs = &mut self.coupled;
        cs.take_set(coupling);
        // Z_SS only changes when S does (a wheel moves onto the next element) or with the Δt level
        if cs.z_stale(level) {
            let fstart = Instant::now();
            let before = lv.flex.solves;
            lv.flex
                .ensure(&cs.dofs[coupling.vehicle_eqs().len()..], &mut lv.block);
            if lv.flex.solves > before {
                self.counters.flexibility_solves += lv.flex.solves - before;
                self.counters.flexibility_s += fstart.elapsed().as_secs_f64();
            }
            cs.build_z(level, coupling.vehicle_eqs().len(), &lv.z_vehicle, &lv.flex);
        }
        StageTimers::add(&mut self.timers.assembly, start);

        // 3. Newton on the coupled DOFs
        let start = Instant::now();
        let (dofs, u0s) = cs.predictor_slot();
        lv.block.predicted_at(dofs, u0s);
        StageTimers::add(&mut self.timers.structure_solve, start);
        let iterations = cs.newton(
            &c,
            st,
            coupling,
            law,
            (self.tolerance, self.max_iterations),
            &mut self.timers,
        )?;

        // 4. exact update with the converged coupling forces
        let start = Instant::now();
        let (dofs, fs) = cs.correction(opa);
        lv.block.finish(dofs, fs, &mut self.p);
        StageTimers::add(&mut self.timers.structure_solve, start);
        let start = Instant::now();
        cs.commit(&c, st, &self.p, &mut self.f1)?;
        StageTimers::add(&mut self.timers.update, start);
        Ok(iterations)
    }
}

/// `out[i·K + r] = (1+α) f₁ᵢ − α f_ext,ᵢ + α gᵢ` of realisation r = (f₁, state) of `rs`: the load
/// terms of the HHT right-hand side (before the matrix products), node-major for a batch of K
/// (K = 1 for a single run).
pub(crate) fn load_terms(c: &HhtCoefficients, rs: &[(&[f64], &DynState)], out: &mut [f64]) {
    let (opa, al, kk) = (c.one_plus_alpha, c.alpha, rs.len());
    let n = rs.first().map_or(0, |r| r.0.len());
    // realisation by realisation inside a block of nodes ([`NODE_BLOCK`])
    for i0 in (0..n).step_by(NODE_BLOCK) {
        let i1 = (i0 + NODE_BLOCK).min(n);
        let blk = &mut out[i0 * kk..i1 * kk];
        for (r, (f1, st)) in rs.iter().enumerate() {
            let rows = f1[i0..i1].iter().zip(&st.f_ext[i0..i1]).zip(&st.g[i0..i1]);
            for (row, ((f1, fe), g)) in blk.chunks_exact_mut(kk).zip(rows) {
                row[r] = opa * f1 - al * fe + al * g;
            }
        }
    }
}

/// The per-realisation part of a step on the coupled set S, shared by [`Stepper`] and the
/// lockstep engine ([`super::lockstep`]): S and its flexibility Z, the predictor at S, Newton, the
/// coupling forces and the commit of the new state. Work arrays are reused across steps.
#[derive(Default)]
pub(crate) struct CoupledStep {
    work: NewtonWork,
    /// Coupled equations S of the step (vehicle equations first).
    pub dofs: Vec<usize>,
    /// Scratch of S: forces for the correction, flexibility, predictor, iterate, velocities,
    /// previous state.
    fs: Vec<f64>,
    z: Vec<f64>,
    u0s: Vec<f64>,
    us: Vec<f64>,
    vs: Vec<f64>,
    prev: Vec<(f64, f64, f64)>,
    /// S and Δt level that `z` was built for.
    z_dofs: Vec<usize>,
    z_of: Option<usize>,
    /// At the contact coordinates (coupling.rs docs): flexibility P Z Pᵀ and predictor P u₀_S.
    zc: Vec<f64>,
    u0c: Vec<f64>,
    /// Scratch of the projections of the previous state.
    proj: [Vec<f64>; 3],
    /// Converged coupling forces over S (Pᵀ f_c).
    f_set: Vec<f64>,
}

impl CoupledStep {
    /// Takes S from the coupling (after `prepare`).
    pub fn take_set(&mut self, coupling: &TrainCoupling) {
        self.dofs.clear();
        self.dofs.extend_from_slice(coupling.dofs());
    }

    /// Whether Z must be rebuilt (S or the Δt level changed).
    pub fn z_stale(&self, level: usize) -> bool {
        self.z_of != Some(level) || self.z_dofs != self.dofs
    }

    /// Rebuilds Z_SS from the vehicle block (the first `nv` equations of S) and the rail columns
    /// (already in `flex`).
    pub fn build_z(&mut self, level: usize, nv: usize, z_vehicle: &[f64], flex: &FlexCache) {
        let (dofs, s) = (&self.dofs, self.dofs.len());
        let z = &mut self.z;
        z.clear();
        z.resize(s * s, 0.0);
        for i in 0..nv {
            z[i * s..i * s + nv].copy_from_slice(&z_vehicle[i * nv..(i + 1) * nv]);
        }
        for i in nv..s {
            for j in nv..s {
                z[i * s + j] = flex.get(dofs[i], dofs[j]);
            }
        }
        self.z_dofs.clone_from(dofs);
        self.z_of = Some(level);
    }

    /// S and the predictor slot u₀_S (s entries) to be filled by the structure solve.
    pub fn predictor_slot(&mut self) -> (&[usize], &mut [f64]) {
        self.u0s.clear();
        self.u0s.resize(self.dofs.len(), 0.0);
        (&self.dofs, &mut self.u0s)
    }

    /// Newton on u_S from the filled predictor; `limits` = (tolerance [m], max iterations).
    pub fn newton(
        &mut self,
        c: &HhtCoefficients,
        st: &DynState,
        coupling: &mut TrainCoupling,
        law: &LawData,
        limits: (f64, usize),
        timers: &mut StageTimers,
    ) -> std::result::Result<usize, StepFailure> {
        let t1 = st.t + c.dt;
        let dofs = &self.dofs;
        if let Some(k) = self.u0s.iter().position(|x| !x.is_finite()) {
            return Err(StepFailure {
                t: t1,
                worst: usize::MAX,
                residual: f64::NAN,
                message: format!("non-finite predicted displacement at equation {}", dofs[k]),
            });
        }
        // Newton on the contact coordinates (coupling.rs docs): the shape-function weights
        // change every step, so P Z Pᵀ is formed every step from Z over S
        let s = coupling.ncontact();
        coupling.project_flexibility(&self.z, &mut self.zc);
        coupling.project_set(&self.u0s, &mut self.u0c);
        let [pu, pv, pa] = &mut self.proj;
        coupling.project_full(&st.u, pu);
        coupling.project_full(&st.v, pv);
        coupling.project_full(&st.a, pa);
        let opa = c.one_plus_alpha;
        // Start: the linear response to the previous step's contact forces at the new wheel
        // positions, u = u₀ − (1+α) Z f_prev (the rail under an arriving wheel deflects within a
        // step or two, which an extrapolation from the rail's own motion misses by ~0.3 mm);
        // the Newmark constant-acceleration extrapolation where those forces are not finite.
        coupling.last_forces_at_set(&mut self.fs);
        let (u0s, us, prev, vs) = (&self.u0c, &mut self.us, &mut self.prev, &mut self.vs);
        let [pu, pv, pa] = &self.proj;
        us.clear();
        if self.fs.iter().all(|f| f.is_finite()) {
            us.extend(u0s.iter().enumerate().map(|(i, &u0)| {
                let zf: f64 = self.zc[i * s..(i + 1) * s]
                    .iter()
                    .zip(&self.fs)
                    .map(|(a, b)| a * b)
                    .sum();
                u0 - opa * zf
            }));
        } else {
            us.extend((0..s).map(|k| pu[k] + c.dt * pv[k] + 0.5 * c.dt * c.dt * pa[k]));
        }
        prev.clear();
        prev.extend((0..s).map(|k| (pu[k], pv[k], pa[k])));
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
            coupling.evaluate(law, u, vs, out);
            nl_time.set(nl_time.get() + t0.elapsed());
        };
        let res = newton_solve(
            &self.zc,
            u0s,
            us,
            opa,
            opa * c.v_u,
            limits.0,
            limits.1,
            &mut self.work,
            &mut eval,
        );
        let total = start.elapsed();
        timers.nonlinear_eval += nl_time.get();
        timers.coupled_solve += total.saturating_sub(nl_time.get());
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
        coupling.expand_to_set(&self.work.eval.force, &mut self.f_set);
        // online mode: the converged contact branches are the next step's start
        coupling.accept();
        Ok(iterations)
    }

    /// S and the correction load −(1+α) f at S of the converged coupling forces f.
    pub fn correction(&mut self, opa: f64) -> (&[usize], &[f64]) {
        self.fs.clear();
        self.fs.extend(self.f_set.iter().map(|&fk| -opa * fk));
        (&self.dofs, &self.fs)
    }

    /// Commits the step: the new displacements `p` (n), the coupling forces at S, velocities
    /// and accelerations (4.79–4.80), t + Δt, and `f1` (the load at t + Δt) as the new f_ext.
    pub fn commit(
        &self,
        c: &HhtCoefficients,
        st: &mut DynState,
        p: &[f64],
        f1: &mut Vec<f64>,
    ) -> std::result::Result<(), StepFailure> {
        if let Some(i) = p.iter().position(|x| !x.is_finite()) {
            return Err(StepFailure {
                t: st.t + c.dt,
                worst: usize::MAX,
                residual: f64::NAN,
                message: format!("non-finite displacement at equation {i}"),
            });
        }
        let f = &self.f_set;
        // clear the previous step's coupling forces (rail DOFs may have left S)
        st.g.iter_mut().for_each(|x| *x = 0.0);
        for (k, &d) in self.dofs.iter().enumerate() {
            st.g[d] = f[k];
        }
        for i in 0..p.len() {
            let u1 = p[i];
            let d = u1 - st.u[i];
            let a1 = c.acceleration(d, st.v[i], st.a[i]);
            st.v[i] = c.velocity(d, st.v[i], st.a[i]);
            st.a[i] = a1;
            st.u[i] = u1;
        }
        st.t += c.dt;
        std::mem::swap(&mut st.f_ext, f1);
        Ok(())
    }
}

/// Names contact coordinate `k` for messages: the wheel whose terms contain it, or the rail
/// under a wheel.
pub fn describe(coupling: &TrainCoupling, k: usize) -> String {
    let nv = coupling.vehicle_eqs().len();
    if k >= nv {
        return match coupling.rail_wheel(k) {
            Some(w) => format!(
                "rail under car {}, wheel {}{}",
                w.car,
                w.axle,
                if w.side == 0 { 'L' } else { 'R' }
            ),
            None => "structure".into(),
        };
    }
    let eq = coupling.dofs()[k];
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
