//! Building one passage: the FE model of viaduct + train, the linear system, the loads (gravity and
//! ground motion), the wheels' coupling data and the timing of the run (thesis §6.6–6.7, eq. 6.1).
//!
//! Ground motion: relative-motion formulation with uniform support excitation. Displacements are
//! relative to the moving ground, and every mass gets the effective force `−M ι a_g(t)` (ι = rigid
//! translation in the direction of the motion), the vehicles included (they run on the same,
//! shaking ground, also where they are off the modelled track). Equivalent to imposing the same
//! base displacement at all pier bases and at the embankments.
//!
//! Timing (eq. 6.1): with the earthquake duration t_e and the crossing time t_v = L/V, offset i of n
//! puts the first wheelset at x_i = V[−t_e + i (t_e + t_v)/(n − 1)] when the earthquake starts. When
//! x_i lies before the start position (−lead_in) the run starts with the earthquake, the train at
//! x_i; otherwise the train starts at −lead_in and the earthquake when it reaches x_i.

use super::coupling::WheelDef;
use super::rail::RailTrack;
use crate::dynamics::hht::LinearSystem;
use crate::dynamics::history::RunOptions;
use crate::excitation::config::Direction;
use crate::excitation::irregularity::{rail_irregularities, RailIrregularities};
use crate::excitation::seismic::Accelerogram;
use crate::fe::{part_matrices, AssemblyOptions, Dof, DofMap, ElementRef, NodeId};
use crate::model::tagged::{Part, TaggedModel};
use crate::model::vehicle::{add_train, params_for, CarInfo, VehicleParams};
use crate::model::Viaduct;
use crate::scenario::solver::TrackKind;
use crate::scenario::Scenario;
use crate::{Error, Result};
use std::path::Path;

/// Acceleration of gravity [m/s²].
pub const GRAVITY: f64 = 9.81;

/// The applied earthquake.
#[derive(Debug, Clone)]
pub struct Earthquake {
    /// Ground acceleration (already scaled) [m/s²].
    pub record: Accelerogram,
    /// Time of the run at which it starts [s].
    pub start_s: f64,
    /// `M ι` for the direction of the motion (n).
    pub m_iota: Vec<f64>,
    /// Peak ground acceleration [m/s²].
    pub pga_ms2: f64,
}

impl Earthquake {
    /// Ground acceleration at run time t (zero outside the record; linear between samples).
    pub fn at(&self, t: f64) -> f64 {
        let tau = (t - self.start_s) / self.record.dt;
        if tau < 0.0 || self.record.acc.is_empty() {
            return 0.0;
        }
        let i = tau.floor() as usize;
        if i + 1 >= self.record.acc.len() {
            return 0.0;
        }
        let w = tau - i as f64;
        self.record.acc[i] * (1.0 - w) + self.record.acc[i + 1] * w
    }
}

/// One deck point whose response is written out.
#[derive(Debug, Clone)]
pub struct DeckPoint {
    /// Name (e.g. `deck_span1`).
    pub name: String,
    /// Free equations of uy and uz.
    pub eqs: [Option<usize>; 2],
}

/// Everything a passage needs.
pub struct Passage {
    /// Linear system (n free equations).
    pub sys: LinearSystem,
    /// Equation numbering.
    pub dofs: DofMap,
    /// Wheels.
    pub wheels: Vec<WheelDef>,
    /// Wheelset equations (for the static regularisation).
    pub wheelset_eqs: Vec<(usize, Dof)>,
    /// Rails.
    pub track: RailTrack,
    /// Irregularities along x (None when disabled).
    pub irregularities: Option<RailIrregularities>,
    /// Gravity load (n).
    pub gravity: Vec<f64>,
    /// Earthquake (None = none).
    pub earthquake: Option<Earthquake>,
    /// Cars.
    pub cars: Vec<CarInfo>,
    /// Car data.
    pub params: VehicleParams,
    /// Speed [m/s].
    pub speed: f64,
    /// End of the run [s].
    pub t_end: f64,
    /// Leading-axle entry and trailing-axle exit of the viaduct [s].
    pub bridge_entry_s: f64,
    pub bridge_exit_s: f64,
    /// Leading wheelset abscissa at t = 0 [m].
    pub x_start: f64,
    /// Deck points written out.
    pub deck_points: Vec<DeckPoint>,
    /// Free equations of the structure and of the vehicles.
    pub dof_structure: usize,
    pub dof_vehicle: usize,
}

fn is_vehicle(p: Part) -> bool {
    matches!(
        p,
        Part::Carbody
            | Part::Bogie
            | Part::Wheelset
            | Part::PrimarySuspension
            | Part::SecondarySuspension
            | Part::Coupler
    )
}

/// Free-equation terms of a nodal DOF (rigid-link slaves expanded).
fn terms(dofs: &DofMap, node: NodeId, d: Dof) -> Vec<(usize, f64)> {
    dofs.terms(node, d)
        .iter()
        .copied()
        .filter(|&(u, _)| u < dofs.n_free())
        .collect()
}

/// `M ι` for a rigid unit translation in direction `d`.
fn mass_times_iota(sys: &LinearSystem, dofs: &DofMap, d: Dof) -> Vec<f64> {
    let n = sys.n();
    let iota: Vec<f64> = (0..n)
        .map(|e| if dofs.free_owner(e).1 == d { 1.0 } else { 0.0 })
        .collect();
    let mut y = vec![0.0; n];
    crate::dynamics::hht::csc_matvec_add(&mut y, &sys.mass, &iota, 1.0);
    y
}

/// The part of a passage that no run option changes: the FE model of viaduct + train, its
/// linear system, the wheels (abscissae at the model's reference start), the rails and the
/// static loads. The realisations of an ensemble share one (issue 8), so that it is assembled once.
#[derive(Clone)]
pub struct PassageModel {
    sys: LinearSystem,
    dofs: DofMap,
    /// Wheels, `x0` at the reference start −lead_in.
    wheels: Vec<WheelDef>,
    wheelset_eqs: Vec<(usize, Dof)>,
    track: RailTrack,
    gravity: Vec<f64>,
    /// `M ι` in the direction of the scenario's ground motion.
    m_iota: Vec<f64>,
    cars: Vec<CarInfo>,
    params: VehicleParams,
    deck_points: Vec<DeckPoint>,
    dof_structure: usize,
    dof_vehicle: usize,
}

/// Refuses a speed that is not a finite value ≥ 0 and a time offset outside 0..count (eq. 6.1);
/// returns the speed [m/s].
fn check_options(options: &RunOptions) -> Result<f64> {
    let speed = options.speed_kmh / 3.6;
    if !(speed.is_finite() && speed >= 0.0) {
        return Err(Error::input(
            "<cli>",
            "speed_kmh",
            format!("{}: expected a speed ≥ 0 km/h", options.speed_kmh),
        ));
    }
    if options.offset_count == 0 {
        return Err(Error::input(
            "<cli>",
            "--offset-count",
            "expected at least one time-offset scenario",
        ));
    }
    if options.offset_index >= options.offset_count {
        return Err(Error::input(
            "<cli>",
            "--offset-index",
            format!(
                "expected an index from 0 to {} (--offset-count {}), got {}",
                options.offset_count - 1,
                options.offset_count,
                options.offset_index
            ),
        ));
    }
    Ok(speed)
}

/// Builds the passage of `scenario` with `options`.
pub fn build(scenario: &Scenario, options: &RunOptions) -> Result<Passage> {
    // a bad speed or offset is refused before the model is assembled
    check_options(options)?;
    passage_of(scenario, options, &build_model(scenario)?)
}

/// Builds the option-independent part of the passages of `scenario`.
pub fn build_model(scenario: &Scenario) -> Result<PassageModel> {
    let s = scenario;
    let sol = &s.solver;
    let params = params_for(&s.train, &s.checker())?;
    let n_cars = s.train.cars.max(1);
    let lead_offset = 0.5 * (params.bogie_spacing + params.wheelbase);
    // model
    let (mut m, rails, rayleigh, deck_nodes, z_rail) = match sol.track {
        TrackKind::Viaduct => {
            let v = Viaduct::build(&s.structure)?;
            let z = v.rails[0].z;
            (v.model, Some(v.rails), Some(v.rayleigh), v.deck_nodes, z)
        }
        TrackKind::Rigid => (TaggedModel::new(), None, None, Vec::new(), 0.0),
    };
    // The train is modelled at the reference start −lead_in whatever the time offset, and its
    // wheels' abscissae are shifted to the real start (`passage_of`): the round-off of absolute
    // coordinates would otherwise make the vehicle matrices of every offset differ in the last
    // bits, and the realisations of an ensemble could not share one factorised system (issue 8).
    let x_model = -sol.lead_in_m;
    let cars = add_train(
        &mut m,
        &params,
        n_cars,
        s.train.coupling,
        &s.train.coupler,
        x_model - lead_offset,
        z_rail,
    )?;
    let asm = m.fe.assemble(&AssemblyOptions::default())?;
    let mut damping = asm.c.clone();
    if let Some(r) = rayleigh {
        let keep = |e: ElementRef| {
            let p = match e {
                ElementRef::Beam(i) => m.beam_part[i],
                ElementRef::Spring(i) => m.spring_part[i],
                ElementRef::Mass(i) => m.mass_part[i],
            };
            !is_vehicle(p)
        };
        let (ks, ms) = part_matrices(&m.fe, &asm.dofs, &keep)?;
        let extra = crate::fe::sparse::lin_comb(r.a0, &ms, r.a1, &ks)?;
        damping = crate::fe::sparse::lin_comb(1.0, &damping, 1.0, &extra)?;
    }
    let sys = LinearSystem {
        mass: asm.m.clone(),
        damping,
        stiffness: asm.k.clone(),
    };
    let dofs = asm.dofs.clone();
    let n = sys.n();
    let dof_vehicle = (0..n)
        .filter(|&e| is_vehicle(m.node_part[dofs.free_owner(e).0 .0]))
        .count();

    let mut wheels = Vec::new();
    let mut wheelset_eqs = Vec::new();
    for car in &cars {
        for w in &car.wheels {
            let axle = w.wheelset - 4 * w.car + 1;
            wheels.push(WheelDef {
                car: w.car + 1,
                axle,
                bogie: if axle <= 2 { 1 } else { 2 },
                side: if w.side.sign() > 0.0 { 0 } else { 1 },
                x0: m.fe.nodes[w.node.0][0],
                point: [Dof::Ux, Dof::Uy, Dof::Uz].map(|d| terms(&dofs, w.node, d)),
                axle_y: terms(&dofs, w.wheelset_node, Dof::Uy),
                yaw: terms(&dofs, w.wheelset_node, Dof::Rz),
                roll: terms(&dofs, w.wheelset_node, Dof::Rx),
                static_load: w.static_load,
            });
        }
        for &ws in &car.wheelsets {
            for d in Dof::ALL {
                if let Some(e) = dofs.free_eq(ws, d) {
                    wheelset_eqs.push((e, d));
                }
            }
        }
    }
    let track = match &rails {
        Some(r) => RailTrack::from_lines(r, &dofs, sol.rail_head_height_m)
            .with_end_blend(s.structure.viaduct.embankment_length),
        None => RailTrack::rigid(),
    };
    let deck_points = if deck_nodes.is_empty() {
        Vec::new()
    } else {
        let mid = deck_nodes.len() / 2;
        let mut spans = vec![0];
        if mid != 0 {
            spans.push(mid);
        }
        spans
            .into_iter()
            .map(|i| {
                let nodes = &deck_nodes[i];
                let node = nodes[nodes.len() / 2];
                DeckPoint {
                    name: format!("deck_span{}", i + 1),
                    eqs: [dofs.free_eq(node, Dof::Uy), dofs.free_eq(node, Dof::Uz)],
                }
            })
            .collect()
    };

    // loads
    let gravity: Vec<f64> = mass_times_iota(&sys, &dofs, Dof::Uz)
        .into_iter()
        .map(|x| -GRAVITY * x)
        .collect();
    let direction = match s.excitation.seismic.direction {
        Direction::Lateral => Dof::Uy,
        Direction::Longitudinal => Dof::Ux,
        Direction::Vertical => Dof::Uz,
    };
    let m_iota = mass_times_iota(&sys, &dofs, direction);
    Ok(PassageModel {
        sys,
        dofs,
        wheels,
        wheelset_eqs,
        track,
        gravity,
        m_iota,
        cars,
        params,
        deck_points,
        dof_structure: n - dof_vehicle,
        dof_vehicle,
    })
}

/// The passage of `scenario` with `options` on the shared `model` (built by [`build_model`] from
/// the same scenario): the ground motion, the timing of eq. (6.1), the wheels at the real start
/// and the irregularities of the realisation.
pub fn passage_of(
    scenario: &Scenario,
    options: &RunOptions,
    model: &PassageModel,
) -> Result<Passage> {
    let s = scenario;
    let sol = &s.solver;
    let params = &model.params;
    let speed = check_options(options)?;
    let base = Path::new(&s.source_name)
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_default();
    let length = s.structure.viaduct.spans as f64 * s.structure.viaduct.span_length;
    let n_cars = s.train.cars.max(1);
    let lead_offset = 0.5 * (params.bogie_spacing + params.wheelbase);
    let train_span = (n_cars - 1) as f64 * params.car_length + 2.0 * lead_offset;

    // earthquake and timing (eq. 6.1)
    let eq_on = !options.no_earthquake
        && match options.pga_ms2 {
            Some(p) => p > 0.0,
            None => s.excitation.seismic.enabled,
        };
    let record = if eq_on {
        let mut r = s
            .excitation
            .seismic
            .ground_motion(options.seed, options.realisation, &base)?;
        if let Some(p) = options.pga_ms2 {
            let peak = r.acc.iter().fold(0.0f64, |m, a| m.max(a.abs()));
            if peak > 0.0 {
                r.acc.iter_mut().for_each(|a| *a *= p / peak);
            }
        }
        Some(r)
    } else {
        None
    };
    let mut x_start = -sol.lead_in_m;
    let mut eq_start = 0.0;
    if let Some(r) = &record {
        if speed > 0.0 {
            let (te, tv) = (r.duration(), length / speed);
            let nn = options.offset_count; // index < count ≥ 1 (check_options)
            let frac = if nn > 1 {
                options.offset_index as f64 / (nn - 1) as f64
            } else {
                0.0
            };
            let xi = speed * (-te + frac * (te + tv));
            if xi < x_start {
                x_start = xi;
            } else {
                eq_start = (xi - x_start) / speed;
            }
        }
    }
    let x_trail0 = x_start - train_span;
    let t_end = match sol.duration_s {
        Some(d) => d,
        None if speed > 0.0 => (length + sol.run_out_m - x_trail0) / speed,
        None => {
            return Err(Error::input(
                s.source_name.as_str(),
                "solver.duration_s",
                "a train at rest needs `duration_s`",
            ))
        }
    };
    let (bridge_entry_s, bridge_exit_s) = if speed > 0.0 {
        (-x_start / speed, (length - x_trail0) / speed)
    } else {
        (f64::INFINITY, f64::INFINITY)
    };

    let shift = x_start + sol.lead_in_m;
    let mut wheels = model.wheels.clone();
    wheels.iter_mut().for_each(|w| w.x0 += shift);
    let earthquake = record.map(|r| {
        let pga = r.acc.iter().fold(0.0f64, |m, a| m.max(a.abs()));
        Earthquake {
            record: r,
            start_s: eq_start,
            m_iota: model.m_iota.clone(),
            pga_ms2: pga,
        }
    });

    // irregularities over the whole path
    let ir = &s.excitation.irregularity;
    let irregularities = if ir.enabled {
        let x_min = x_trail0 - 5.0;
        let x_max = x_start + speed * t_end + 5.0;
        let mut r = rail_irregularities(
            &ir.psd_set(&base)?,
            &ir.options()?,
            (x_max - x_min).max(ir.dx_m * 4.0),
            ir.dx_m,
            options.seed,
            options.realisation,
        )?;
        r.x0 = x_min;
        Some(r)
    } else {
        None
    };

    Ok(Passage {
        sys: model.sys.clone(),
        dofs: model.dofs.clone(),
        wheels,
        wheelset_eqs: model.wheelset_eqs.clone(),
        track: model.track.clone(),
        irregularities,
        gravity: model.gravity.clone(),
        earthquake,
        params: model.params.clone(),
        cars: model.cars.clone(),
        speed,
        t_end,
        bridge_entry_s,
        bridge_exit_s,
        x_start,
        deck_points: model.deck_points.clone(),
        dof_structure: model.dof_structure,
        dof_vehicle: model.dof_vehicle,
    })
}
