//! One passage by the direct method: static equilibrium, HHT-α time stepping with the wheel–rail
//! coupling, and the histories of `railsafe run` ([`simulate`], [`simulate_full`], [`DirectMethod`]).

use super::coupling::TrainCoupling;
use super::flexibility::FlexPool;
use super::setup::{build, Earthquake, Passage};
use super::statics::{static_equilibrium, StaticState};
use super::stepper::{DynState, Stepper};
use super::wheel_law::{LawData, OnlineGeometry};
use crate::contact::creep_model::CreepModel;
use crate::contact::geometry::{ContactTable, ElasticMaterial};
use crate::contact::mechanics::hertz::HertzConstants;
use crate::dynamics::hht::StageTimers;
use crate::dynamics::history::{RunEngine, RunHistory, RunOptions, WheelHistory};
use crate::fe::Dof;
use crate::model::vehicle::{Side, VehicleParams};
use crate::scenario::solver::ContactSearch;
use crate::scenario::Scenario;
use crate::{Error, Result};
use serde::Serialize;
use std::time::Instant;

/// Scalars of `summary.json` (issue 10) plus solver counters.
#[derive(Debug, Clone, Default, Serialize)]
#[allow(non_snake_case)]
pub struct RunSummary {
    pub wall_time_s: f64,
    pub simulated_time_s: f64,
    /// wall ÷ simulated.
    pub real_time_factor: f64,
    pub newton_iterations_mean: f64,
    pub newton_iterations_max: usize,
    pub max_Q_N: f64,
    pub min_Q_N: f64,
    pub max_abs_Y_N: f64,
    pub dof_structure: usize,
    pub dof_vehicle: usize,
    pub steps: usize,
    pub cutbacks: usize,
    pub static_newton_iterations: usize,
    pub speed_kmh: f64,
    pub pga_ms2: f64,
    pub earthquake_start_s: Option<f64>,
    pub x_start_m: f64,
    pub bridge_entry_s: f64,
    pub bridge_exit_s: f64,
    /// Wall time per stage [s]: setup (model, table, static), factorisation, assembly, structure
    /// solves, flexibility columns, contact (search + creep), coupled Newton solves, update.
    pub stage_s: StageBreakdown,
    /// Rail columns of A⁻¹ computed.
    pub flexibility_solves: usize,
    /// Entries of the Cholesky factor of the effective matrix (full Δt).
    pub factor_nnz: usize,
    /// Mean elimination-tree path length from the coupled equations at the end of the run (cost of
    /// a sparse-right-hand-side solve, in factor columns; None for a supernodal factor).
    pub factor_mean_path: Option<f64>,
    /// Numerical failure when the run stopped early: time, location and message (in
    /// `summary.json` as the error's text).
    pub failure: Option<RunFailure>,
    /// Contact-search mode of the run ("table" or "online", `solver.contact_search`).
    pub contact_search: String,
    /// Online mode: contact searches that lost convergence during the run (each failed its Newton
    /// iteration and had the step cut back; a run that could not recover reports `failure`). 0 in
    /// table mode.
    pub contact_search_failures: usize,
    /// Residual [m] of the static solve's lateral release when it did not converge (the run then
    /// starts from the laterally held equilibrium; also printed as a warning); `None` otherwise.
    pub static_lateral_residual_m: Option<f64>,
}

/// Per-stage wall times [s].
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct StageBreakdown {
    pub setup: f64,
    pub static_equilibrium: f64,
    pub factorisation: f64,
    pub assembly: f64,
    pub structure_solve: f64,
    pub flexibility_columns: f64,
    pub contact_search: f64,
    pub creep: f64,
    pub coupled_solve: f64,
    pub update: f64,
}

/// A passage with everything `railsafe run` writes.
#[derive(Debug, Clone)]
pub struct DirectRun {
    /// Per-wheel histories (shared interface).
    pub history: RunHistory,
    /// Further columns of `timeseries.csv` (name with unit, values at the output times).
    pub channels: Vec<(String, Vec<f64>)>,
    /// Summary.
    pub summary: RunSummary,
}

/// Simulates one passage; a numerical failure is an error (see [`simulate_full`] for the partial results).
pub fn simulate(scenario: &Scenario, options: &RunOptions, progress: bool) -> Result<RunHistory> {
    history_or_error(simulate_full(scenario, options, progress)?)
}

/// The histories of a finished run, or its numerical failure as an error.
fn history_or_error(run: DirectRun) -> Result<RunHistory> {
    history_or_failure(run.history, run.summary.failure)
}

/// The histories, or the run's numerical failure (with its own time and location) as an error.
pub(super) fn history_or_failure(
    history: RunHistory,
    failure: Option<RunFailure>,
) -> Result<RunHistory> {
    match failure {
        Some(f) => Err(f.into_error()),
        None => Ok(history),
    }
}

/// Why and where a run stopped: the fields of [`Error::Numerical`] (time, location such as
/// "rail under car 1, wheel 3R", message), kept so that a study row or the CLI names the wheel
/// and the time of the failure rather than only the method.
#[derive(Debug, Clone, PartialEq)]
pub struct RunFailure {
    /// Time of the failed step [s].
    pub time_s: f64,
    /// Where (wheel, rail under a wheel, structure, …).
    pub location: String,
    /// What failed.
    pub message: String,
}

impl RunFailure {
    /// The failure of a run stopped by `e` at simulated time `t` [s] (the time of a
    /// non-numerical error, which has none of its own).
    pub fn of(e: Error, t: f64) -> Self {
        match e {
            Error::Numerical {
                time_s,
                location,
                message,
            } => RunFailure {
                time_s,
                location,
                message,
            },
            other => RunFailure {
                time_s: t,
                location: "direct method".into(),
                message: other.to_string(),
            },
        }
    }

    /// As an [`Error::Numerical`].
    pub fn into_error(self) -> Error {
        Error::numerical(self.time_s, self.location, self.message)
    }

    /// As an [`Error::Numerical`] whose location is prefixed with `context` (which of several
    /// runs failed).
    pub fn in_context(&self, context: &str) -> Error {
        Error::numerical(
            self.time_s,
            format!("{context}: {}", self.location),
            self.message.clone(),
        )
    }
}

impl std::fmt::Display for RunFailure {
    /// The text of the [`Error::Numerical`] it stands for.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.clone().into_error())
    }
}

impl Serialize for RunFailure {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

/// The direct method as a [`RunEngine`]. It keeps the rail columns of the structure's dynamic
/// flexibility between runs ([`FlexPool`]), so the runs of a study or an ensemble after the first
/// (per thread) skip those sparse solves; results are bit-identical with or without the pool (each
/// column is always computed in the same fixed batch, see [`super::flexibility::FlexCache`]).
#[derive(Default)]
pub struct DirectMethod {
    pool: FlexPool,
}

impl DirectMethod {
    /// An engine with an empty cache.
    pub fn new() -> Self {
        Self::default()
    }
}

impl RunEngine for DirectMethod {
    fn run(&self, scenario: &Scenario, options: &RunOptions) -> Result<RunHistory> {
        let wall = Instant::now();
        let p = build(scenario, options)?;
        history_or_error(simulate_passage_with(
            scenario,
            options,
            p,
            wall,
            false,
            Some(&self.pool),
        )?)
    }
}

/// Builds the contact table and law constants of the scenario for the car `params` (wheel
/// radius; static wheel load for the table's default elastic approach).
pub(super) fn law_inputs(
    scenario: &Scenario,
    params: &VehicleParams,
) -> Result<(ContactTable, HertzConstants)> {
    let sol = &scenario.solver;
    let wheel_radius = params.wheel_radius;
    let g = scenario
        .contact
        .geometry
        .for_wheel_radius(wheel_radius, &scenario.source_name)?;
    let c = &scenario.contact.creep;
    let young = 2.0 * c.g_pa * (1.0 + c.nu);
    // A = ½(1/R_wx + 1/R_rx), B = ½(1/R_wy + 1/R_ry) (eq. 4.32): the rail is straight along x and
    // the table mode takes the wheel as straight across (conical tread), so A = ½/r, B = ½/R_crown.
    let hertz = HertzConstants::new(
        0.5 / wheel_radius,
        0.5 / sol.rail_crown_radius_m,
        young,
        c.nu,
        "solver.rail_crown_radius_m",
    )?;
    // default: the Hertz approach of the static wheel load (eq. 4.39 inverted)
    let approach = sol
        .table_elastic_approach_m
        .unwrap_or_else(|| hertz.approach(params.static_wheel_load()));
    let table = g.table_elastic(sol.table_half_range_m, sol.table_step_m, approach)?;
    Ok((table, hertz))
}

/// Simulates one passage and returns the histories, extra channels and the summary. A numerical
/// failure during the time stepping stops the run: what was computed so far is returned with
/// `summary.failure` set.
pub fn simulate_full(
    scenario: &Scenario,
    options: &RunOptions,
    progress: bool,
) -> Result<DirectRun> {
    let wall = Instant::now();
    let p = build(scenario, options)?;
    simulate_passage(scenario, options, p, wall, progress)
}

/// [`simulate_full`] of an already built passage (hook for callers that prescribe their own
/// irregularities or extra output points in `p`, e.g. the RTRI rig case); `wall` is when the
/// set-up started (for the timings).
pub fn simulate_passage(
    scenario: &Scenario,
    options: &RunOptions,
    p: Passage,
    wall: Instant,
    progress: bool,
) -> Result<DirectRun> {
    simulate_passage_with(scenario, options, p, wall, progress, None)
}

/// The wheel–rail law of a passage (table geometry or the online search of
/// `solver.contact_search`, Hertz, the scenario's creep model).
pub(super) fn law_data<'a>(
    scenario: &Scenario,
    p: &Passage,
    table: &'a ContactTable,
    hertz: HertzConstants,
    creep: &'a dyn CreepModel,
) -> Result<LawData<'a>> {
    let online = match scenario.solver.contact_search {
        ContactSearch::Table => None,
        ContactSearch::Online => {
            let g = scenario
                .contact
                .geometry
                .for_wheel_radius(p.params.wheel_radius, &scenario.source_name)?;
            let c = &scenario.contact.creep;
            Some(OnlineGeometry::new(
                g.setup()?,
                g.search_settings(),
                ElasticMaterial::from_shear(c.g_pa, c.nu),
            )?)
        }
    };
    let c = &scenario.contact.creep;
    let mut law = LawData::with_table(
        table,
        hertz,
        creep,
        [c.g_pa, c.nu, c.mu, c.v_reg_m_s],
        p.params.contact_semi_spacing,
        online,
    );
    law.creep_tangent = scenario.solver.creep_tangent;
    Ok(law)
}

/// The wheels of a passage coupled to its track and irregularities.
pub(super) fn coupling_of(p: &Passage) -> TrainCoupling {
    TrainCoupling::new(
        p.wheels.clone(),
        p.speed,
        p.track.clone(),
        p.irregularities.clone(),
        p.sys.n(),
    )
}

/// Static equilibrium under gravity at t = 0 (§4.6.4), at the static tolerance (1 % of the
/// dynamic Newton tolerance).
fn passage_equilibrium(
    scenario: &Scenario,
    p: &Passage,
    coupling: &mut TrainCoupling,
    law: &LawData,
) -> Result<StaticState> {
    let st = static_equilibrium(
        &p.sys,
        coupling,
        law,
        &p.wheelset_eqs,
        &p.gravity,
        scenario.solver.newton_tolerance_m * 1e-2,
    );
    // a failed contact search (online mode) names its wheel
    match (st, coupling.search_failure.take()) {
        (Err(e), Some(m)) => Err(Error::numerical(
            0.0,
            "static equilibrium",
            format!("{m}: {e}"),
        )),
        (st, _) => st,
    }
}

/// The static equilibrium of a built passage alone: the initial state [`simulate_passage`] starts
/// from (for checks of the start without a time integration).
pub fn passage_statics(scenario: &Scenario, p: &Passage) -> Result<StaticState> {
    let (table, hertz) = law_inputs(scenario, &p.params)?;
    let creep = scenario.contact.creep.build(&scenario.source_name)?;
    let law = law_data(scenario, p, &table, hertz, creep.as_ref())?;
    let mut coupling = coupling_of(p);
    passage_equilibrium(scenario, p, &mut coupling, &law)
}

/// What builds the effective matrix `A` and the rail layout of a run: runs with equal keys can
/// share the rail columns of `A⁻¹` ([`FlexPool`]); speed and excitation do not enter `A`.
pub(super) fn flex_key(scenario: &Scenario, n: usize) -> String {
    let json = |v: serde_json::Result<String>| v.unwrap_or_default();
    format!(
        "{n}|{}|{}|{}",
        json(serde_json::to_string(&scenario.structure)),
        json(serde_json::to_string(&scenario.train)),
        json(serde_json::to_string(&scenario.solver)),
    )
}

/// The static equilibrium at t = 0 (warning printed when its lateral release did not converge)
/// and the dynamic state starting from it, with the ground motion's load at t = 0.
pub(super) fn start_state(
    scenario: &Scenario,
    options: &RunOptions,
    p: &Passage,
    coupling: &mut TrainCoupling,
    law: &LawData,
) -> Result<(DynState, StaticState)> {
    let mut st = passage_equilibrium(scenario, p, coupling, law)?;
    if let Some(r) = st.lateral_release_residual_m {
        eprintln!(
            "warning: static equilibrium at {:.1} km/h: the lateral release did not converge \
             (residual {r:.2e} m); starting from the laterally held equilibrium",
            options.speed_kmh
        );
    }
    let mut f0 = p.gravity.clone();
    external_load(&p.gravity, p.earthquake.as_ref(), 0.0, &mut f0);
    // the structure's deflection bowls move with the wheels (statics.rs, `convected_velocity`)
    // and the vehicles roll from the first step: their contact points follow the profile
    let mut v = std::mem::take(&mut st.v);
    for (e, ve) in coupling.rolling_velocities(0.0) {
        v[e] = ve;
    }
    let state = DynState {
        t: 0.0,
        u: std::mem::take(&mut st.u),
        v,
        a: vec![0.0; p.sys.n()],
        f_ext: f0,
        g: std::mem::take(&mut st.g),
    };
    Ok((state, st))
}

/// The external load at t: gravity and the relative-motion ground-motion load −M ι a_g(t).
pub(super) fn external_load(gravity: &[f64], eq: Option<&Earthquake>, t: f64, f: &mut [f64]) {
    f.copy_from_slice(gravity);
    if let Some(e) = eq {
        let ag = e.at(t);
        if ag != 0.0 {
            f.iter_mut().zip(&e.m_iota).for_each(|(f, m)| *f -= m * ag);
        }
    }
}

/// Time steps of a passage at Δt = `dt` [s].
pub(super) fn step_count(p: &Passage, dt: f64) -> u64 {
    (p.t_end / dt - 1e-9).ceil().max(1.0) as u64
}

/// Empty histories of the wheels of a passage.
pub(super) fn new_history(p: &Passage, options: &RunOptions) -> RunHistory {
    let mut hist = RunHistory {
        bridge_entry_s: p.bridge_entry_s,
        bridge_exit_s: p.bridge_exit_s,
        speed_kmh: options.speed_kmh,
        pga_ms2: p.earthquake.as_ref().map_or(0.0, |e| e.pga_ms2),
        ..Default::default()
    };
    hist.wheels = p
        .wheels
        .iter()
        .map(|w| WheelHistory {
            car: w.car,
            axle: w.axle,
            bogie: w.bogie,
            side: if w.side == 0 { Side::Left } else { Side::Right },
            static_load_n: w.static_load,
            q_n: Vec::new(),
            y_n: Vec::new(),
            dy_m: Vec::new(),
            dz_m: Vec::new(),
            contact: Vec::new(),
        })
        .collect();
    hist
}

/// Appends the state's time and the wheels' forces, relative displacements and contact flags.
pub(super) fn record_wheels(hist: &mut RunHistory, coupling: &TrainCoupling, st: &DynState) {
    hist.t.push(st.t);
    let mut us = Vec::new();
    coupling.project_full(&st.u, &mut us);
    let rel = coupling.relative(&us);
    for (i, w) in hist.wheels.iter_mut().enumerate() {
        let f = &coupling.last[i];
        let s = if coupling.wheels[i].side == 0 {
            1.0
        } else {
            -1.0
        };
        w.q_n.push(f.f[2]);
        w.y_n.push(-s * f.f[1]);
        w.dy_m.push(rel[i].0);
        w.dz_m.push(rel[i].1);
        w.contact.push(f.flag);
    }
}

/// The contact forces of the static state at t = 0 (train at rest), for the first record.
pub(super) fn forces_at_rest(coupling: &mut TrainCoupling, law: &LawData, u: &[f64]) {
    coupling.prepare(0.0);
    let mut us = Vec::new();
    coupling.project_full(u, &mut us);
    let zero = vec![0.0; us.len()];
    let mut ev = Default::default();
    let speed = coupling.speed;
    coupling.speed = 0.0;
    coupling.evaluate(law, &us, &zero, &mut ev);
    coupling.speed = speed;
    // online mode: the contact branches at rest start the first step, then are followed
    coupling.accept();
    coupling.follow_branch = true;
}

/// [`simulate_passage`] taking the rail-column cache from `pool` (when one fits) and giving it
/// back at the end, so later runs of the same model and Δt skip those solves.
pub fn simulate_passage_with(
    scenario: &Scenario,
    options: &RunOptions,
    p: Passage,
    wall: Instant,
    progress: bool,
    pool: Option<&FlexPool>,
) -> Result<DirectRun> {
    let sol = &scenario.solver;
    let (table, hertz) = law_inputs(scenario, &p.params)?;
    let creep = scenario.contact.creep.build(&scenario.source_name)?;
    let law = law_data(scenario, &p, &table, hertz, creep.as_ref())?;
    let n = p.sys.n();
    let mut coupling = coupling_of(&p);
    let setup_s = wall.elapsed().as_secs_f64();

    // static equilibrium under gravity (and the train at rest) at t = 0
    let t_static = Instant::now();
    let (state, st) = start_state(scenario, options, &p, &mut coupling, &law)?;
    let static_lateral_residual_m = st.lateral_release_residual_m;
    let static_s = t_static.elapsed().as_secs_f64();
    let window =
        (sol.flexibility_window_m / scenario.structure.track.sleeper.spacing).ceil() as usize;
    let mut stepper = Stepper::new(
        p.sys.clone(),
        sol.hht(),
        state,
        window,
        sol.newton_tolerance_m,
        sol.max_iterations,
        sol.max_cutbacks,
        &coupling,
        pool.and_then(|pl| pl.take(&flex_key(scenario, n))),
    )?;
    let gravity = p.gravity.clone();
    let eq = p.earthquake.clone();
    let mut load = move |t: f64, f: &mut [f64]| external_load(&gravity, eq.as_ref(), t, f);

    // outputs
    let mut hist = new_history(&p, options);
    let mut probes: Vec<(String, usize, f64, bool)> = Vec::new(); // name, eq, scale, acceleration?
    let mut rel_probes: Vec<(String, usize, f64)> = Vec::new(); // name, eq, x at t = 0 [m]
    for (ci, car) in p.cars.iter().enumerate() {
        for b in &car.bodies {
            if b.part == crate::model::tagged::Part::Wheelset {
                continue;
            }
            let label = b.name.replace(' ', "_");
            for (d, tag) in [(Dof::Uy, "ay"), (Dof::Uz, "az")] {
                if let Some(e) = p.dofs.free_eq(b.node, d) {
                    probes.push((format!("{label}_{tag}_ms2"), e, 1.0, true));
                }
            }
        }
        for (k, &ws) in car.wheelsets.iter().enumerate() {
            if let Some(e) = p.dofs.free_eq(ws, Dof::Uy) {
                probes.push((
                    format!("car_{}_wheelset_{}_uy_mm", ci + 1, k + 1),
                    e,
                    1e3,
                    false,
                ));
                probes.push((
                    format!("car_{}_wheelset_{}_ay_ms2", ci + 1, k + 1),
                    e,
                    1.0,
                    true,
                ));
            }
        }
        for (d, tag) in [(Dof::Uy, "uy"), (Dof::Uz, "uz")] {
            if let Some(e) = p.dofs.free_eq(car.carbody, d) {
                probes.push((format!("car_{}_carbody_{tag}_mm", ci + 1), e, 1e3, false));
            }
        }
        // lateral displacements relative to the track centreline (thesis Fig. 6.38)
        let axle_x = |k: usize| {
            let xs: Vec<f64> = p
                .wheels
                .iter()
                .filter(|w| w.car == ci + 1 && w.axle == k)
                .map(|w| w.x0)
                .collect();
            xs.iter().sum::<f64>() / xs.len().max(1) as f64
        };
        let n_axles = car.wheelsets.len();
        for (k, &ws) in car.wheelsets.iter().enumerate() {
            if let Some(e) = p.dofs.free_eq(ws, Dof::Uy) {
                let name = format!("car_{}_wheelset_{}_uy_rel_track_mm", ci + 1, k + 1);
                rel_probes.push((name, e, axle_x(k + 1)));
            }
        }
        if let Some(e) = p.dofs.free_eq(car.carbody, Dof::Uy) {
            let x = (1..=n_axles).map(axle_x).sum::<f64>() / n_axles.max(1) as f64;
            rel_probes.push((format!("car_{}_carbody_uy_rel_track_mm", ci + 1), e, x));
        }
    }
    for d in &p.deck_points {
        for (k, tag) in [(0, "uy"), (1, "uz")] {
            if let Some(e) = d.eqs[k] {
                probes.push((format!("{}_{tag}_mm", d.name), e, 1e3, false));
                probes.push((format!("{}_a{}_ms2", d.name, &tag[1..]), e, 1.0, true));
            }
        }
    }
    // references of the displacement outputs: the dead-load state for the structure, the static
    // state (t = 0) for the vehicles
    let mut reference = coupling
        .rail_reference
        .clone()
        .unwrap_or_else(|| vec![0.0; n]);
    for pr in &probes {
        if pr.0.starts_with("car") {
            reference[pr.1] = stepper.state.u[pr.1];
        }
    }
    let mut channels: Vec<(String, Vec<f64>)> = probes
        .iter()
        .map(|p| p.0.clone())
        .chain(rel_probes.iter().map(|p| p.0.clone()))
        .map(|name| (name, Vec::new()))
        .collect();
    let record = |stepper: &Stepper,
                  coupling: &TrainCoupling,
                  hist: &mut RunHistory,
                  channels: &mut Vec<(String, Vec<f64>)>| {
        let st = &stepper.state;
        record_wheels(hist, coupling, st);
        for (c, pr) in channels.iter_mut().zip(&probes) {
            // displacements relative to the dead-load state of the structure (the vehicles' own
            // reference entries are zero)
            let v = if pr.3 {
                st.a[pr.1]
            } else {
                st.u[pr.1] - reference[pr.1]
            };
            c.1.push(v * pr.2);
        }
        for (c, pr) in channels[probes.len()..].iter_mut().zip(&rel_probes) {
            let track = coupling.track_lateral(&st.u, pr.2 + coupling.speed * st.t);
            c.1.push((st.u[pr.1] - reference[pr.1] - track) * 1e3);
        }
    };
    // t = 0 (static state): evaluate the forces there
    forces_at_rest(&mut coupling, &law, &stepper.state.u);
    record(&stepper, &coupling, &mut hist, &mut channels);

    let n_steps = step_count(&p, sol.dt);
    let bar = if progress {
        let b = indicatif::ProgressBar::new(n_steps);
        b.set_style(
            indicatif::ProgressStyle::with_template(
                "{elapsed_precise} [{bar:40}] {pos}/{len} steps (t = {msg} s), eta {eta}",
            )
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        b
    } else {
        indicatif::ProgressBar::hidden()
    };
    let mut failure = None;
    let t_loop = Instant::now();
    for k in 1..=n_steps {
        if let Err(e) = stepper.step(&mut coupling, &law, &mut load) {
            failure = Some(RunFailure::of(e, stepper.state.t));
            break;
        }
        if k as usize % sol.output_every == 0 || k == n_steps {
            record(&stepper, &coupling, &mut hist, &mut channels);
        }
        if k % 25 == 0 {
            bar.set_position(k);
            bar.set_message(format!("{:.2}", stepper.state.t));
        }
    }
    bar.finish_and_clear();
    let loop_s = t_loop.elapsed().as_secs_f64();
    let _ = loop_s;

    let all_q = hist.wheels.iter().flat_map(|w| w.q_n.iter().copied());
    let (mut qmax, mut qmin) = (f64::NEG_INFINITY, f64::INFINITY);
    for q in all_q {
        qmax = qmax.max(q);
        qmin = qmin.min(q);
    }
    let ymax = hist
        .wheels
        .iter()
        .flat_map(|w| w.y_n.iter())
        .fold(0.0f64, |m, y| m.max(y.abs()));
    let simulated = stepper.state.t;
    let wall_s = wall.elapsed().as_secs_f64();
    let tm: StageTimers = stepper.timers;
    let flex_s = stepper.counters.flexibility_s;
    let (factor_nnz, factor_mean_path) = stepper.factor_stats(coupling.dofs()).unwrap_or((0, None));
    let summary = RunSummary {
        wall_time_s: wall_s,
        simulated_time_s: simulated,
        real_time_factor: if simulated > 0.0 {
            wall_s / simulated
        } else {
            f64::NAN
        },
        newton_iterations_mean: stepper.stats.mean_iterations(),
        newton_iterations_max: stepper.stats.max_iterations,
        max_Q_N: qmax,
        min_Q_N: qmin,
        max_abs_Y_N: ymax,
        dof_structure: p.dof_structure,
        dof_vehicle: p.dof_vehicle,
        steps: stepper.stats.steps,
        cutbacks: stepper.stats.cutbacks,
        static_newton_iterations: st.iterations,
        static_lateral_residual_m,
        speed_kmh: options.speed_kmh,
        pga_ms2: hist.pga_ms2,
        earthquake_start_s: p.earthquake.as_ref().map(|e| e.start_s),
        x_start_m: p.x_start,
        bridge_entry_s: p.bridge_entry_s,
        bridge_exit_s: p.bridge_exit_s,
        stage_s: StageBreakdown {
            setup: setup_s,
            static_equilibrium: static_s,
            factorisation: tm.factorisation.as_secs_f64(),
            assembly: tm.assembly.as_secs_f64() - flex_s,
            structure_solve: tm.structure_solve.as_secs_f64(),
            flexibility_columns: flex_s,
            contact_search: law.search_time.get().as_secs_f64(),
            creep: law.creep_time.get().as_secs_f64(),
            coupled_solve: tm.coupled_solve.as_secs_f64(),
            update: tm.update.as_secs_f64(),
        },
        flexibility_solves: stepper.counters.flexibility_solves,
        factor_nnz,
        factor_mean_path,
        failure,
        contact_search: match sol.contact_search {
            ContactSearch::Table => "table".into(),
            ContactSearch::Online => "online".into(),
        },
        contact_search_failures: law.online.as_ref().map_or(0, |g| g.failures.get()),
    };
    if let (Some(pl), Some(c)) = (pool, stepper.take_flex_cache()) {
        pl.put(flex_key(scenario, n), c);
    }
    Ok(DirectRun {
        history: hist,
        channels,
        summary,
    })
}
