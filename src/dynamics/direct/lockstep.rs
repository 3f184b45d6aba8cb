//! The lockstep ensemble engine (issue 8): K realisations of one scenario (irregularities, ground
//! motion, time offset and speed may differ) advanced step by step together.
//!
//! Shared by the batch: the contact table and creep model, the factorised structure block `A`
//! (speed and excitation do not enter it), the fused M, C, K, the vehicle flexibility block and
//! the rail columns of `A⁻¹` ([`FlexCache`]). Per step the linear algebra over the whole structure
//! is done for all realisations of a chunk at once in structure-of-arrays buffers: the right-hand
//! side (one pass over M, C, K), the forward and the back solve (one pass over the factor,
//! [`crate::dynamics::hht::multi_rhs`]). Per realisation (rayon over chunks): the coupled set, the
//! predictor at it, Newton with the contact law, the sparse force correction and the update.
//!
//! Each realisation's arithmetic is that of [`super::Stepper`], in the same order, so the
//! histories are those of independent runs. A realisation whose full step fails takes that step
//! alone with its own [`super::Stepper`] from the state before it (which cuts back or reports the
//! failure exactly as an independent run would) and rejoins the batch after it.

use super::coupling::TrainCoupling;
use super::flexibility::{dense_flexibility, FlexCache, FlexPool};
use super::setup::{build_model, passage_of, Earthquake};
use super::simulate::{
    coupling_of, external_load, flex_key, forces_at_rest, history_or_failure, law_data, law_inputs,
    new_history, record_wheels, start_state, step_count, RunFailure,
};
use super::stepper::{load_terms, CoupledStep, DynState, Stepper};
use super::wheel_law::LawData;
use crate::dynamics::hht::multi_rhs::{ColumnWork, LANES};
use crate::dynamics::hht::sparse_rhs::SimplicialFactor;
use crate::dynamics::hht::structure_block::StructureBlock;
use crate::dynamics::hht::{FusedMatrices, HhtCoefficients, LinearSystem, StageTimers};
use crate::dynamics::history::{RunHistory, RunOptions};
use crate::scenario::Scenario;
use crate::{Error, Result};
use rayon::prelude::*;
use std::time::Instant;

/// What a lockstep batch produced.
pub struct LockstepOutcome {
    /// Per realisation (in the order of the options): its histories, or its error (a numerical
    /// failure as [`super::simulate()`] reports it).
    pub histories: Vec<Result<RunHistory>>,
    /// Stage wall times summed over the batch (the shared stages once, the per-realisation ones
    /// over all realisations) [s].
    pub timers: StageTimers,
    /// Wall time of the set-up: passages, static equilibria, factorisation [s].
    pub setup_s: f64,
    /// Contact-table and creep evaluations, summed over the realisations [s].
    pub contact_s: f64,
    /// Steps taken alone after a failed full step in the batch (cut-backs), all realisations.
    pub fallback_steps: usize,
}

/// One realisation of the batch.
struct Member<'a> {
    law: LawData<'a>,
    coupling: TrainCoupling,
    state: DynState,
    gravity: Vec<f64>,
    earthquake: Option<Earthquake>,
    hist: RunHistory,
    cs: CoupledStep,
    work: ColumnWork,
    /// Load at t + Δt and new displacements (n).
    f1: Vec<f64>,
    p: Vec<f64>,
    steps: u64,
    /// Stepper on the batch's matrices for the steps a full step failed (kept for reuse).
    fallback: Option<Stepper>,
    /// Whether this step's lockstep attempt failed (the realisation then leaves the batch).
    failed: bool,
    failure: Option<RunFailure>,
    timers: StageTimers,
}

/// Structure-of-arrays buffers of one chunk of the batch (n × K node-major, K padded to a
/// multiple of [`LANES`] with zero columns).
#[derive(Default)]
struct ChunkBuffers {
    rhs: Vec<f64>,
    y: Vec<f64>,
    x3: Vec<f64>,
    /// A zero state and load for the padding columns.
    zero: Option<(DynState, Vec<f64>)>,
    timers: StageTimers,
}

/// What every realisation shares during the stepping.
struct Shared<'s> {
    factor: &'s SimplicialFactor,
    fused: &'s FusedMatrices,
    flex: &'s FlexCache,
    z_vehicle: &'s [f64],
    coeffs: HhtCoefficients,
    limits: (f64, usize),
}

/// Runs the passages of `scenario` for `options` in lockstep; `pool` shares the rail columns of
/// `A⁻¹` with other batches or runs of the same model and Δt.
pub fn simulate_lockstep(
    scenario: &Scenario,
    options: &[RunOptions],
    pool: Option<&FlexPool>,
) -> Result<LockstepOutcome> {
    let wall = Instant::now();
    let sol = &scenario.solver;
    let params = sol.hht();
    params.validate()?;
    let Some(first) = options.first() else {
        return Ok(LockstepOutcome {
            histories: Vec::new(),
            timers: StageTimers::default(),
            setup_s: 0.0,
            contact_s: 0.0,
            fallback_steps: 0,
        });
    };
    // the model is the same for every realisation (the offset moves the train, not its matrices):
    // assembled once
    let model = build_model(scenario)?;
    let p0 = passage_of(scenario, first, &model)?;
    let (table, hertz) = law_inputs(scenario, &p0.params)?;
    let creep = scenario.contact.creep.build(&scenario.source_name)?;
    let sys: LinearSystem = p0.sys.clone();
    let n = sys.n();
    let coeffs = HhtCoefficients::new(&params, params.dt);
    let mut timers = StageTimers::default();
    let start = Instant::now();
    let mut block = StructureBlock::new(&sys, coeffs, &[])?;
    if block.simplicial().is_none() {
        return Err(Error::Other(
            "lockstep: the structure factor is supernodal (no sparse solves); run the realisations independently".into(),
        ));
    }
    let vehicle_eqs = coupling_of(&p0).vehicle_eqs().to_vec();
    let z_vehicle = dense_flexibility(&mut block, &vehicle_eqs);
    let window =
        (sol.flexibility_window_m / scenario.structure.track.sleeper.spacing).ceil() as usize;
    let key = flex_key(scenario, n);
    let track = coupling_of(&p0).track().clone();
    let mut flex = match pool.and_then(|pl| pl.take(&key)) {
        Some(c) if c.fits(&track, window, n) => c,
        _ => FlexCache::new(&track, window, n),
    };
    StageTimers::add(&mut timers.factorisation, start);
    let fused = FusedMatrices::new(&sys.mass, &sys.damping, &sys.stiffness);
    drop(p0);

    // per realisation: passage, static equilibrium, first record
    let creep_ref = creep.as_ref();
    let made: Vec<Result<Member>> = options
        .par_iter()
        .map(|o| {
            let p = passage_of(scenario, o, &model)?;
            let law = law_data(scenario, &p, &table, hertz, creep_ref)?;
            let mut coupling = coupling_of(&p);
            let (state, _) = start_state(scenario, o, &p, &mut coupling, &law)?;
            let mut hist = new_history(&p, o);
            forces_at_rest(&mut coupling, &law, &state.u);
            record_wheels(&mut hist, &coupling, &state);
            Ok(Member {
                law,
                coupling,
                state,
                gravity: p.gravity.clone(),
                earthquake: p.earthquake.clone(),
                hist,
                cs: CoupledStep::default(),
                work: ColumnWork::new(n),
                f1: vec![0.0; n],
                p: vec![0.0; n],
                steps: step_count(&p, sol.dt),
                fallback: None,
                failed: false,
                failure: None,
                timers: StageTimers::default(),
            })
        })
        .collect();
    let mut slots: Vec<Option<Member>> = Vec::with_capacity(made.len());
    let mut errors: Vec<Option<Error>> = Vec::with_capacity(made.len());
    for m in made {
        match m {
            Ok(m) => {
                slots.push(Some(m));
                errors.push(None);
            }
            Err(e) => {
                slots.push(None);
                errors.push(Some(e));
            }
        }
    }
    let setup_s = wall.elapsed().as_secs_f64();
    let threads = rayon::current_num_threads().max(1);
    let mut bufs: Vec<ChunkBuffers> = (0..threads).map(|_| ChunkBuffers::default()).collect();
    let max_steps = slots.iter().flatten().map(|m| m.steps).max().unwrap_or(0);
    let nv = vehicle_eqs.len();
    let mut fallback_steps = 0;
    for k in 1..=max_steps {
        let mut batch: Vec<&mut Member> = slots
            .iter_mut()
            .flatten()
            .filter(|m| k <= m.steps && m.failure.is_none())
            .collect();
        // coupled sets at t + Δt and the rail columns they need (computed once for the batch)
        let start = Instant::now();
        let mut rail: Vec<usize> = Vec::new();
        for m in batch.iter_mut() {
            m.coupling.prepare(m.state.t + coeffs.dt);
            m.cs.take_set(&m.coupling);
            if m.cs.z_stale(0) {
                rail.extend_from_slice(&m.cs.dofs[nv..]);
            }
        }
        if !rail.is_empty() {
            flex.ensure(&rail, &mut block);
        }
        StageTimers::add(&mut timers.assembly, start);
        let shared = Shared {
            factor: block.simplicial().expect("simplicial factor checked above"),
            fused: &fused,
            flex: &flex,
            z_vehicle: &z_vehicle,
            coeffs,
            limits: (sol.newton_tolerance_m, sol.max_iterations),
        };
        let chunk = batch.len().div_ceil(threads).max(1);
        batch
            .par_chunks_mut(chunk)
            .zip(bufs.par_iter_mut())
            .for_each(|(ms, buf)| chunk_step(ms, buf, &shared, nv));
        // a failed full step in the batch: the step alone from the state before it, then back
        fallback_steps += batch.iter().filter(|m| m.failed).count();
        batch.par_iter_mut().filter(|m| m.failed).for_each(|m| {
            m.failed = false;
            let made = match m.fallback.take() {
                Some(s) => Ok(s),
                None => Stepper::new(
                    sys.clone(),
                    params,
                    m.state.clone(),
                    window,
                    sol.newton_tolerance_m,
                    sol.max_iterations,
                    sol.max_cutbacks,
                    &m.coupling,
                    Some(flex.clone()),
                ),
            };
            match made {
                Ok(mut stepper) => {
                    std::mem::swap(&mut stepper.state, &mut m.state);
                    m.failure = step_alone(&mut stepper, m);
                    std::mem::swap(&mut stepper.state, &mut m.state);
                    m.fallback = Some(stepper);
                }
                Err(e) => m.failure = Some(RunFailure::of(e, m.state.t)),
            }
        });
        for m in slots.iter_mut().flatten() {
            if k <= m.steps
                && m.failure.is_none()
                && (k as usize % sol.output_every == 0 || k == m.steps)
            {
                record_wheels(&mut m.hist, &m.coupling, &m.state);
            }
        }
    }
    if let Some(pl) = pool {
        pl.put(key, flex);
    }
    let mut contact_s = 0.0;
    for b in &bufs {
        add_timers(&mut timers, &b.timers);
    }
    let histories = slots
        .into_iter()
        .zip(errors)
        .map(|(m, e)| match (m, e) {
            (Some(m), _) => {
                add_timers(&mut timers, &m.timers);
                if let Some(s) = &m.fallback {
                    add_timers(&mut timers, &s.timers);
                }
                contact_s += (m.law.search_time.get() + m.law.creep_time.get()).as_secs_f64();
                history_or_failure(m.hist, m.failure)
            }
            (None, Some(e)) => Err(e),
            (None, None) => Err(Error::Other("lockstep: realisation lost".into())),
        })
        .collect();
    Ok(LockstepOutcome {
        histories,
        timers,
        setup_s,
        contact_s,
        fallback_steps,
    })
}

fn add_timers(to: &mut StageTimers, t: &StageTimers) {
    to.factorisation += t.factorisation;
    to.assembly += t.assembly;
    to.structure_solve += t.structure_solve;
    to.nonlinear_eval += t.nonlinear_eval;
    to.coupled_solve += t.coupled_solve;
    to.update += t.update;
}

/// One step of a realisation on `stepper` (the fallback holding its state); the failure message,
/// if any.
fn step_alone(s: &mut Stepper, m: &mut Member) -> Option<RunFailure> {
    let (g, eq) = (&m.gravity, m.earthquake.as_ref());
    let mut load = |t: f64, f: &mut [f64]| external_load(g, eq, t, f);
    let t = s.state.t;
    s.step(&mut m.coupling, &m.law, &mut load)
        .err()
        .map(|e| RunFailure::of(e, t))
}

/// One full step of the realisations `ms` of a chunk, their structure solves together.
fn chunk_step(ms: &mut [&mut Member], buf: &mut ChunkBuffers, sh: &Shared, nv: usize) {
    let c = sh.coeffs;
    if ms.is_empty() {
        return;
    }
    let n = ms[0].state.u.len();
    let kk = ms.len().div_ceil(LANES) * LANES;
    let zero = buf.zero.get_or_insert_with(|| {
        let z = vec![0.0; n];
        let st = DynState {
            t: 0.0,
            u: z.clone(),
            v: z.clone(),
            a: z.clone(),
            f_ext: z.clone(),
            g: z.clone(),
        };
        (st, z)
    });
    let (opa, al) = (c.one_plus_alpha, c.alpha);
    // 1. right-hand sides and the linear predictors
    let start = Instant::now();
    buf.rhs.resize(n * kk, 0.0);
    for m in ms.iter_mut() {
        let t1 = m.state.t + c.dt;
        external_load(&m.gravity, m.earthquake.as_ref(), t1, &mut m.f1);
    }
    let (zst, zf) = (&zero.0, &zero.1[..]);
    let pad = kk - ms.len();
    let loads: Vec<(&[f64], &DynState)> = ms
        .iter()
        .map(|m| (&m.f1[..], &m.state))
        .chain(std::iter::repeat_n((zf, zst), pad))
        .collect();
    load_terms(&c, &loads, &mut buf.rhs);
    drop(loads);
    let states: Vec<(&[f64], &[f64], &[f64])> = ms
        .iter()
        .map(|m| (&m.state.u[..], &m.state.v[..], &m.state.a[..]))
        .chain(std::iter::repeat_n((zf, zf, zf), pad))
        .collect();
    sh.fused.apply_hht_multi(
        &mut buf.rhs,
        &mut buf.x3,
        &states,
        [c.a_u, c.a_v, c.a_a],
        [opa * c.v_u, -opa * c.v_v + al, -opa * c.v_a],
        al,
    );
    drop(states);
    StageTimers::add(&mut buf.timers.assembly, start);
    let start = Instant::now();
    buf.y.resize(n * kk, 0.0);
    sh.factor.predict_wide(&buf.rhs, &mut buf.y, kk);
    StageTimers::add(&mut buf.timers.structure_solve, start);

    // 2.–3. per realisation: flexibility of S, predictor at S, Newton, force correction
    for (j, m) in ms.iter_mut().enumerate() {
        let start = Instant::now();
        if m.cs.z_stale(0) {
            m.cs.build_z(0, nv, sh.z_vehicle, sh.flex);
        }
        StageTimers::add(&mut m.timers.assembly, start);
        let start = Instant::now();
        let (dofs, u0s) = m.cs.predictor_slot();
        sh.factor
            .predicted_at_column(&buf.y, kk, j, dofs, u0s, &mut m.work);
        StageTimers::add(&mut m.timers.structure_solve, start);
        let res = m.cs.newton(
            &c,
            &m.state,
            &mut m.coupling,
            &m.law,
            sh.limits,
            &mut m.timers,
        );
        if res.is_err() {
            m.failed = true;
            continue;
        }
        let start = Instant::now();
        let (dofs, fs) = m.cs.correction(opa);
        sh.factor
            .add_sparse_column(dofs, fs, &mut buf.y, kk, j, &mut m.work);
        StageTimers::add(&mut m.timers.structure_solve, start);
    }

    // 4. back solves together, then each realisation's update
    let start = Instant::now();
    sh.factor.back_wide(&mut buf.y, kk);
    StageTimers::add(&mut buf.timers.structure_solve, start);
    let start = Instant::now();
    let mut ps: Vec<&mut [f64]> = ms.iter_mut().map(|m| &mut m.p[..]).collect();
    sh.factor.gather_columns(&buf.y, kk, &mut ps);
    drop(ps);
    StageTimers::add(&mut buf.timers.update, start);
    for m in ms.iter_mut() {
        if m.failed {
            continue;
        }
        let start = Instant::now();
        let Member {
            cs, state, p, f1, ..
        } = &mut **m;
        if cs.commit(&c, state, p, f1).is_err() {
            m.failed = true;
        }
        StageTimers::add(&mut m.timers.update, start);
    }
}
