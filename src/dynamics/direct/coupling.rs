//! The wheel–rail coupling of the whole train for one time step: which DOFs are coupled (the
//! wheelsets' and, per step, the rail DOFs of the elements under the wheels), the contact forces at
//! those DOFs and their tangents (thesis §4.2, §4.6.1).
//!
//! Each wheel's relative kinematics are linear maps of the coupled DOFs (rigid link of the contact
//! point to its wheelset, rail shape functions, [`super::rail`]) plus the rail irregularities at
//! its current abscissa x(t) = x₀ + V t. The force on the wheel F (from [`super::wheel_law`]) acts on
//! the wheel and −F on the rail head, so the internal force is f = −Tᵀ F with T = ∂Δ/∂u, and the
//! tangents are K_t = −Tᵀ ∂F/∂Δ D, C_t = −Tᵀ ∂F/∂Δ̇ D (forward differences of the law).
//!
//! Contact coordinates. A wheel sees its rail only through the rail-head displacement at its
//! contact abscissa, q = (q_y, q_z) = N u_rail (the shape-function rows of [`super::rail`]), and
//! loads it only through Nᵀ. So the forces and tangents are evaluated, and Newton iterates, on the
//! contact coordinates c = P u_S: the vehicle equations of S, then q_y, q_z of each wheel on the FE
//! rails: per wheel 2 unknowns instead of its rail element's 8 nodal ones (a car: 40 instead of
//! 88; the 8-car train: 320 instead of 700). Exact: projecting the Newton system on S,
//! (I + Z Pᵀ G P) δ = r, with P gives (I + P Z Pᵀ G) P δ = P r, the same iterates; the forces on S
//! are Pᵀ f_c ([`TrainCoupling::expand_to_set`]), the flexibility P Z Pᵀ
//! ([`TrainCoupling::project_flexibility`]).

use super::rail::RailTrack;
use super::wheel_law::{
    wheel_force_tangent, wheel_force_tangent_online, LawData, OnlineContact, OnlineWarm, WheelForce,
};
use crate::excitation::irregularity::RailIrregularities;

/// A wheel of the train as the coupling needs it.
#[derive(Debug, Clone)]
pub struct WheelDef {
    /// Car, 1-based.
    pub car: usize,
    /// Axle within its car, 1-based.
    pub axle: usize,
    /// Bogie within its car, 1-based.
    pub bogie: usize,
    /// 0 left, 1 right.
    pub side: usize,
    /// Abscissa of the contact point at t = 0 [m].
    pub x0: f64,
    /// Free-equation terms of the contact point's ux, uy, uz.
    pub point: [Vec<(usize, f64)>; 3],
    /// Terms of the wheelset centre's uy.
    pub axle_y: Vec<(usize, f64)>,
    /// Terms of the wheelset yaw θz.
    pub yaw: Vec<(usize, f64)>,
    /// Terms of the wheelset roll θx (used by the online contact search only).
    pub roll: Vec<(usize, f64)>,
    /// Static wheel load [N].
    pub static_load: f64,
}

/// Per-step maps of one wheel onto the contact coordinates (module docs).
#[derive(Debug, Clone, Default)]
struct WheelMap {
    disp: [Vec<(usize, f64)>; 5],
    offset: [f64; 5],
    /// Wheelset roll θx (online contact search).
    roll: Vec<(usize, f64)>,
    /// Element under the wheel (None = rigid rail).
    element: Option<usize>,
    /// Contact index of q_y (q_z follows) when the wheel is on the FE rails.
    q: Option<usize>,
    /// Terms of q_y and q_z over S (coupled index, coefficient).
    rail_set: [Vec<(usize, f64)>; 2],
}

/// The coupling of all wheels.
pub struct TrainCoupling {
    /// Wheels in train order.
    pub wheels: Vec<WheelDef>,
    /// Train speed [m/s].
    pub speed: f64,
    track: RailTrack,
    irr: Option<RailIrregularities>,
    /// Vehicle equations (fixed part of S).
    vehicle_eqs: Vec<usize>,
    /// Current coupled set S (vehicle equations first, then rail equations).
    dofs: Vec<usize>,
    /// Number of contact coordinates (module docs): the vehicle equations, then 2 per wheel on
    /// the FE rails.
    ncontact: usize,
    slot: Vec<u32>,
    maps: Vec<WheelMap>,
    /// Last evaluated force of each wheel.
    pub last: Vec<WheelForce>,
    /// The wheel forces of the last accepted state ([`Self::accept`]; empty before the first).
    accepted: Vec<WheelForce>,
    /// Extra stiffness on the diagonal (static regularisation), by contact coordinate (the vehicle
    /// equations come first, as in S).
    pub diag_extra: Vec<f64>,
    /// Dead-load displacement of the structure (n; None = zero): the track is levelled after
    /// the structure has deflected under its own weight, so the rail-head reference position is
    /// the dead-load position (keeps the rigid rails beyond the model level with the FE rails).
    pub rail_reference: Option<Vec<f64>>,
    /// Height [m] of the rigid rails beyond the modelled track relative to the reference: the
    /// static deflection of the FE track under a wheel (set by the static solve), so that a wheel
    /// runs from the rigid onto the FE track (and off it) without a step.
    pub rigid_offset: f64,
    /// Online mode: each wheel's contact search result at the last evaluation (None in table mode).
    pub contacts: Vec<Option<OnlineContact>>,
    /// Online mode: each wheel's warm start, the search result of the last accepted state
    /// ([`Self::accept`]); default: none (cold search with scans).
    warm: Vec<OnlineWarm>,
    /// Online mode: each wheel's contact branch within the current step, the solution of its
    /// first evaluation after [`Self::prepare`] (scan-checked, so a jump is found there); later
    /// evaluations of the step follow it with trusted warm starts (`from_table`), so that within
    /// the Newton iterations the force is a smooth function of the pose (a tread point jumping
    /// between the two overlap regions of S1002/UIC60 made Newton cycle).
    step_warm: Vec<Option<OnlineWarm>>,
    /// Online mode: follow the step's contact branch ([`Self::step_warm`]); default false (the
    /// static solve, whose iterations move the wheels far from their start, searches every
    /// evaluation scan-checked). Set for the time stepping.
    pub follow_branch: bool,
    /// Online mode: the last contact-search failure (wheel and reason), for the step's error.
    pub search_failure: Option<String>,
}

/// Forces and tangents at the coupled DOFs.
#[derive(Debug, Clone, Default)]
pub struct CoupledEval {
    /// Internal force f_nl (s) [N].
    pub force: Vec<f64>,
    /// ∂f/∂u, s × s row-major.
    pub stiffness: Vec<f64>,
    /// ∂f/∂v, s × s row-major.
    pub damping: Vec<f64>,
}

impl TrainCoupling {
    /// A coupling for `wheels` on `track` with irregularities `irr` (abscissa along x), `n` free equations.
    pub fn new(
        wheels: Vec<WheelDef>,
        speed: f64,
        track: RailTrack,
        irr: Option<RailIrregularities>,
        n: usize,
    ) -> Self {
        let mut vehicle_eqs: Vec<usize> = wheels
            .iter()
            .flat_map(|w| {
                w.point
                    .iter()
                    .flatten()
                    .chain(&w.axle_y)
                    .chain(&w.yaw)
                    .map(|t| t.0)
                    .collect::<Vec<_>>()
            })
            .collect();
        vehicle_eqs.sort_unstable();
        vehicle_eqs.dedup();
        let nw = wheels.len();
        Self {
            wheels,
            speed,
            track,
            irr,
            dofs: vehicle_eqs.clone(),
            ncontact: vehicle_eqs.len(),
            vehicle_eqs,
            slot: vec![u32::MAX; n],
            maps: vec![WheelMap::default(); nw],
            last: vec![WheelForce::default(); nw],
            accepted: Vec::new(),
            diag_extra: Vec::new(),
            rail_reference: None,
            rigid_offset: 0.0,
            contacts: vec![None; nw],
            warm: vec![OnlineWarm::default(); nw],
            step_warm: vec![None; nw],
            follow_branch: false,
            search_failure: None,
        }
    }

    /// The vehicle equations (the fixed part of S).
    pub fn vehicle_eqs(&self) -> &[usize] {
        &self.vehicle_eqs
    }

    /// Current coupled equations S.
    pub fn dofs(&self) -> &[usize] {
        &self.dofs
    }

    /// Number of contact coordinates (module docs; the vehicle equations of S come first).
    pub fn ncontact(&self) -> usize {
        self.ncontact
    }

    /// The wheel whose rail contact coordinates (q_y or q_z) include index `k`.
    pub fn rail_wheel(&self, k: usize) -> Option<&WheelDef> {
        self.maps
            .iter()
            .position(|m| m.q.is_some_and(|q| k == q || k == q + 1))
            .map(|i| &self.wheels[i])
    }

    /// Contact coordinates `out` of a vector given by its value `at(k)` at each coupled index k.
    fn project_with(&self, at: impl Fn(usize) -> f64, out: &mut Vec<f64>) {
        out.clear();
        out.extend((0..self.vehicle_eqs.len()).map(&at));
        out.resize(self.ncontact, 0.0);
        for (q, terms) in self.rail_rows() {
            out[q] = terms.iter().map(|&(k, c)| c * at(k)).sum();
        }
    }

    /// The rail rows of P: (contact index, its terms over S) of each wheel's q_y and q_z.
    fn rail_rows(&self) -> impl Iterator<Item = (usize, &[(usize, f64)])> + Clone {
        self.maps.iter().flat_map(|m| {
            m.q.into_iter()
                .flat_map(move |q| [(q, &m.rail_set[0][..]), (q + 1, &m.rail_set[1][..])])
        })
    }

    /// Contact coordinates `out` of a vector `x` over S (indexed like [`Self::dofs`]).
    pub fn project_set(&self, x: &[f64], out: &mut Vec<f64>) {
        self.project_with(|k| x[k], out);
    }

    /// Contact coordinates `out` of a full vector `x` (n equations).
    pub fn project_full(&self, x: &[f64], out: &mut Vec<f64>) {
        self.project_with(|k| x[self.dofs[k]], out);
    }

    /// Forces over S (`out`, indexed like [`Self::dofs`]) of forces `f` at the contact
    /// coordinates: Pᵀ f.
    pub fn expand_to_set(&self, f: &[f64], out: &mut Vec<f64>) {
        let nv = self.vehicle_eqs.len();
        out.clear();
        out.extend_from_slice(&f[..nv]);
        out.resize(self.dofs.len(), 0.0);
        for (q, terms) in self.rail_rows() {
            for &(k, c) in terms {
                out[k] += c * f[q];
            }
        }
    }

    /// The flexibility at the contact coordinates, `out = P Z Pᵀ`, of the flexibility `z` over S
    /// (row-major, |S| × |S|); row-major ncontact × ncontact. P's vehicle rows are unit rows.
    pub fn project_flexibility(&self, z: &[f64], out: &mut Vec<f64>) {
        let (s, nv, nc) = (self.dofs.len(), self.vehicle_eqs.len(), self.ncontact);
        out.clear();
        out.resize(nc * nc, 0.0);
        for a in 0..nv {
            out[a * nc..a * nc + nv].copy_from_slice(&z[a * s..a * s + nv]);
        }
        for (qa, ta) in self.rail_rows() {
            for b in 0..nv {
                out[qa * nc + b] = ta.iter().map(|&(i, ci)| ci * z[i * s + b]).sum();
                out[b * nc + qa] = ta.iter().map(|&(j, cj)| z[b * s + j] * cj).sum();
            }
            for (qb, tb) in self.rail_rows() {
                let mut sum = 0.0;
                for &(i, ci) in ta {
                    for &(j, cj) in tb {
                        sum += ci * z[i * s + j] * cj;
                    }
                }
                out[qa * nc + qb] = sum;
            }
        }
    }

    /// Rail track.
    pub fn track(&self) -> &RailTrack {
        &self.track
    }

    /// Abscissa of wheel `i` at time t.
    pub fn x_of(&self, i: usize, t: f64) -> f64 {
        self.wheels[i].x0 + self.speed * t
    }

    /// Rail irregularities (lateral, vertical) of rail `side` at x, times [`Self::irregularity_taper`].
    fn deviation(&self, side: usize, x: f64) -> (f64, f64) {
        match &self.irr {
            None => (0.0, 0.0),
            Some(r) => {
                let d = r.at(x);
                let k = self.irregularity_taper(side, x);
                if side == 0 {
                    (k * d.left_lat, k * d.left_vert)
                } else {
                    (k * d.right_lat, k * d.right_vert)
                }
            }
        }
    }

    /// Factor on the irregularities at x: 1 on the modelled rails; on a viaduct's rigid rails
    /// beyond them 0, and near the ends of the modelled rails the FE rail's share
    /// ([`super::rail::end_weight`]; no step where the irregularities begin, they come in with the
    /// compliance that carries them). Why: an irregular *rigid* rail has no compliance under the
    /// wheel. At 340 km/h on the alert-limit profile the wheels of a train started 600 m before
    /// the viaduct (an early earthquake offset, eq. 6.1) lost contact in 792 of 886 steps and
    /// hopped up to 30 mm before reaching the modelled track, and then derailed on the viaduct;
    /// the same passage started on the modelled embankment does not. A rigid track everywhere
    /// (test rigs, `track = "rigid"`) keeps its irregularities (the RTRI alignment is one). Wheels
    /// farther than [`super::rail::END_BLEND_M`] from the model ends see the full profile.
    fn irregularity_taper(&self, side: usize, x: f64) -> f64 {
        let Some(rail) = self.track.rails.get(side) else {
            return 1.0;
        };
        let (Some(&x0), Some(&x1)) = (rail.x.first(), rail.x.last()) else {
            return 1.0;
        };
        let inside = (x - x0).min(x1 - x);
        if inside < 0.0 {
            0.0
        } else {
            super::rail::end_weight(inside, self.track.end_blend)
        }
    }

    /// Sets up S and the wheel maps for the configuration at time `t`.
    pub fn prepare(&mut self, t: f64) {
        for &d in &self.dofs {
            self.slot[d] = u32::MAX;
        }
        self.dofs.clear();
        self.dofs.extend_from_slice(&self.vehicle_eqs);
        self.step_warm.iter_mut().for_each(|w| *w = None);
        let mut rail_points = Vec::with_capacity(self.wheels.len());
        let mut rail_eqs: Vec<usize> = Vec::new();
        for i in 0..self.wheels.len() {
            let w = &self.wheels[i];
            let p = self.track.point(w.side, self.x_of(i, t));
            rail_eqs.extend(p.y.iter().chain(&p.z).map(|t| t.0));
            rail_points.push(p);
        }
        rail_eqs.sort_unstable();
        rail_eqs.dedup();
        self.dofs.extend_from_slice(&rail_eqs);
        for (k, &d) in self.dofs.iter().enumerate() {
            self.slot[d] = k as u32;
        }
        let mut next_q = self.vehicle_eqs.len();
        for (i, p) in rail_points.into_iter().enumerate() {
            let w = &self.wheels[i];
            let (mut lat, mut vert) = self.deviation(w.side, self.x_of(i, t));
            if !self.track.rails.is_empty() {
                // the rigid rail's share of the level near and beyond the model ends (rail.rs)
                vert += (1.0 - p.weight * p.weight) * self.rigid_offset;
            }
            // `lat`, `vert` are rail-head positions (offsets −lat, −vert below): the rail is seen
            // at N(u − r), level on the dead-load state r (a `+` here doubled the deck's sag)
            if let Some(r) = &self.rail_reference {
                lat -= p.y.iter().map(|&(e, c)| c * r[e]).sum::<f64>();
                vert -= p.z.iter().map(|&(e, c)| c * r[e]).sum::<f64>();
            }
            let slot = &self.slot;
            let map = |terms: &[(usize, f64)], sign: f64, out: &mut Vec<(usize, f64)>| {
                for &(e, c) in terms {
                    out.push((slot[e] as usize, sign * c));
                }
            };
            let m = &mut self.maps[i];
            for v in m.disp.iter_mut().chain(&mut m.rail_set) {
                v.clear();
            }
            // the rail enters through its contact coordinates q_y, q_z (module docs)
            m.q = (!p.y.is_empty() || !p.z.is_empty()).then(|| {
                next_q += 2;
                next_q - 2
            });
            map(&w.point[0], 1.0, &mut m.disp[0]);
            map(&w.point[1], 1.0, &mut m.disp[1]);
            map(&w.point[2], 1.0, &mut m.disp[2]);
            map(&w.axle_y, 1.0, &mut m.disp[3]);
            if let Some(q) = m.q {
                m.disp[1].push((q, -1.0));
                m.disp[2].push((q + 1, -1.0));
                m.disp[3].push((q, -1.0));
                map(&p.y, 1.0, &mut m.rail_set[0]);
                map(&p.z, 1.0, &mut m.rail_set[1]);
            }
            map(&w.yaw, 1.0, &mut m.disp[4]);
            m.roll.clear();
            map(&w.roll, 1.0, &mut m.roll);
            m.offset = [0.0, -lat, -vert, -lat, 0.0];
            m.element = p.element;
        }
        self.ncontact = next_q;
    }

    /// The coupling forces at the contact coordinates ([`Self::ncontact`]) of the wheel forces
    /// of the last accepted state (of the last evaluation before any), distributed with the
    /// current wheel maps: the previous step's converged forces at the new wheel positions
    /// (Newton's start; a retried step starts from the same forces as its first try).
    pub fn last_forces_at_set(&self, out: &mut Vec<f64>) {
        out.clear();
        out.resize(self.ncontact, 0.0);
        let forces = if self.accepted.is_empty() {
            &self.last
        } else {
            &self.accepted
        };
        for (m, f) in self.maps.iter().zip(forces) {
            if f.normal <= 0.0 {
                continue;
            }
            for (a, ta) in m.disp[..3].iter().enumerate() {
                for &(k, ck) in ta {
                    out[k] -= ck * f.f[a];
                }
            }
        }
    }

    /// Contact forces and tangents at the contact coordinates ([`Self::ncontact`]) for their
    /// displacements `u` and velocities `v`.
    pub fn evaluate(&mut self, law: &LawData, u: &[f64], v: &[f64], out: &mut CoupledEval) {
        let s = self.ncontact;
        out.force.clear();
        out.force.resize(s, 0.0);
        out.stiffness.clear();
        out.stiffness.resize(s * s, 0.0);
        out.damping.clear();
        out.damping.resize(s * s, 0.0);
        let dot = |t: &[(usize, f64)], x: &[f64]| t.iter().map(|&(k, c)| c * x[k]).sum::<f64>();
        for (i, m) in self.maps.iter().enumerate() {
            let w = &self.wheels[i];
            let disp: [f64; 5] = std::array::from_fn(|j| dot(&m.disp[j], u) + m.offset[j]);
            let vel: [f64; 4] = [
                dot(&m.disp[0], v),
                dot(&m.disp[1], v),
                dot(&m.disp[2], v),
                dot(&m.disp[4], v),
            ];
            let (f, kd, kv) = match &law.online {
                None => {
                    let (f, kd5, kv) = wheel_force_tangent(law, w.side, self.speed, &disp, &vel);
                    // no roll column in table mode (zero entries add nothing below)
                    let kd: [[f64; 6]; 3] = std::array::from_fn(|a| {
                        std::array::from_fn(|j| kd5[a].get(j).copied().unwrap_or(0.0))
                    });
                    (f, kd, kv)
                }
                Some(g) => {
                    let d6 = [disp[0], disp[1], disp[2], disp[3], disp[4], dot(&m.roll, u)];
                    let warm = match &self.step_warm[i] {
                        None => g.warm_start(law.table, w.side, &self.warm[i], &d6),
                        Some(b) => {
                            let mut ws = g.warm_start(law.table, w.side, b, &d6);
                            ws.start.from_table = true;
                            ws
                        }
                    };
                    match wheel_force_tangent_online(law, g, w.side, self.speed, &d6, &vel, &warm) {
                        Ok((f, c, kd, kv)) => {
                            self.contacts[i] = Some(c);
                            if self.follow_branch && self.step_warm[i].is_none() {
                                self.step_warm[i] = Some(c.warm());
                            }
                            (f, kd, kv)
                        }
                        Err(msg) => {
                            self.search_failure = Some(format!(
                                "car {}, wheel {}{}: {msg}",
                                w.car,
                                w.axle,
                                if w.side == 0 { 'L' } else { 'R' }
                            ));
                            self.contacts[i] = None;
                            self.last[i] = WheelForce::default();
                            // a non-finite force fails this Newton iteration (step cut back)
                            if let Some(x) = out.force.first_mut() {
                                *x = f64::NAN;
                            }
                            continue;
                        }
                    }
                }
            };
            self.last[i] = f;
            if f.normal <= 0.0 {
                continue;
            }
            for (a, ta) in m.disp[..3].iter().enumerate() {
                for &(k, ck) in ta {
                    out.force[k] -= ck * f.f[a];
                    for (j, dj) in m.disp.iter().chain([&m.roll]).enumerate() {
                        let g = kd[a][j];
                        if g != 0.0 {
                            for &(l, cl) in dj {
                                out.stiffness[k * s + l] -= ck * g * cl;
                            }
                        }
                    }
                    for jv in 0..4 {
                        let g = kv[a][jv];
                        if g != 0.0 {
                            let dj = &m.disp[if jv == 3 { 4 } else { jv }];
                            for &(l, cl) in dj {
                                out.damping[k * s + l] -= ck * g * cl;
                            }
                        }
                    }
                }
            }
        }
        for (k, &e) in self.diag_extra.iter().enumerate().take(s) {
            out.stiffness[k * s + k] += e;
            out.force[k] += e * u[k];
        }
    }

    /// Velocities of the vehicle equations with which the wheels roll along the rails' profile
    /// at time `t` (from the wheel abscissae and the irregularities; no `prepare` needed): a train
    /// placed at rest in static equilibrium on the irregular track and then moved at full speed
    /// would have its contact points follow the profile with a step in velocity, V ∂z_irr/∂x, which in the first step compresses the
    /// contact by that rate × Δt (measured: Q 55 → 96.7 kN and 11 kN at t = Δt on the default
    /// 8-car train, decayed in 0.02 s). Returns (equation, velocity) pairs: the minimum-norm
    /// velocities of the vehicle equations for which each wheel's contact point moves laterally
    /// and vertically at V times the slope of its rail's deviation, in the least-squares sense
    /// (a rigid wheelset cannot follow a gauge change). Empty at rest or without irregularities.
    pub fn rolling_velocities(&self, t: f64) -> Vec<(usize, f64)> {
        if self.speed == 0.0 || self.irr.is_none() {
            return Vec::new();
        }
        // rows: (terms of a contact point's uy or uz over the vehicle equations, target velocity)
        let h = 0.01; // m, central difference of the deviation (sampled at 0.25 m or finer)
        let mut rows: Vec<(&[(usize, f64)], f64)> = Vec::new();
        for (i, w) in self.wheels.iter().enumerate() {
            let x = self.x_of(i, t);
            let (lp, vp) = self.deviation(w.side, x + h);
            let (lm, vm) = self.deviation(w.side, x - h);
            let rate = |a: f64, b: f64| self.speed * (a - b) / (2.0 * h);
            rows.push((&w.point[1], rate(lp, lm)));
            rows.push((&w.point[2], rate(vp, vm)));
        }
        let mut eqs: Vec<usize> = rows.iter().flat_map(|r| r.0.iter().map(|t| t.0)).collect();
        eqs.sort_unstable();
        eqs.dedup();
        let col = |e: usize| eqs.binary_search(&e).expect("equation of a row");
        // minimum norm: x = Aᵀ y with (A Aᵀ + ε I) y = b (ε: the rows may be dependent)
        let m = rows.len();
        let mut aat = vec![0.0; m * m];
        let dense: Vec<Vec<f64>> = rows
            .iter()
            .map(|r| {
                let mut d = vec![0.0; eqs.len()];
                for &(e, c) in r.0 {
                    d[col(e)] += c;
                }
                d
            })
            .collect();
        for a in 0..m {
            for b in 0..m {
                aat[a * m + b] = dense[a].iter().zip(&dense[b]).map(|(p, q)| p * q).sum();
            }
        }
        let trace: f64 = (0..m).map(|a| aat[a * m + a]).sum();
        let eps = 1e-10 * trace / m.max(1) as f64;
        for a in 0..m {
            aat[a * m + a] += eps;
        }
        let mut y: Vec<f64> = rows.iter().map(|r| r.1).collect();
        let mut lu = crate::dynamics::hht::FastLu::default();
        if lu.factor(&aat, m).is_err() {
            return Vec::new();
        }
        lu.solve(&mut y);
        eqs.iter()
            .enumerate()
            .map(|(k, &e)| (e, (0..m).map(|a| dense[a][k] * y[a]).sum::<f64>()))
            .collect()
    }

    /// Online mode: takes the last evaluation's contact points as the warm starts of the next
    /// evaluations (call after a converged step or static state); no effect in table mode.
    pub fn accept(&mut self) {
        self.accepted.clone_from(&self.last);
        for (w, c) in self.warm.iter_mut().zip(&self.contacts) {
            *w = c.map(|c| c.warm()).unwrap_or_default();
        }
    }

    /// Relative lateral position of each wheelset centre to the rail of each wheel [m] and the
    /// vertical wheel lift (−approach) [m], from the last evaluation; `u` at the contact
    /// coordinates ([`Self::project_full`]).
    pub fn relative(&self, u: &[f64]) -> Vec<(f64, f64)> {
        let dot = |t: &[(usize, f64)], x: &[f64]| t.iter().map(|&(k, c)| c * x[k]).sum::<f64>();
        self.maps
            .iter()
            .zip(&self.last)
            .map(|(m, f)| (dot(&m.disp[3], u) + m.offset[3], -f.approach))
            .collect()
    }

    /// Mean vertical displacement of the FE rail under the wheels wholly on it, relative to the rail
    /// reference, for the full displacement vector `u` at the last prepared time (None when no
    /// wheel is on the FE rails).
    pub fn mean_rail_deflection(&self, u: &[f64], t: f64) -> Option<f64> {
        let mut sum = 0.0;
        let mut k = 0;
        for (i, w) in self.wheels.iter().enumerate() {
            let p = self.track.point(w.side, self.x_of(i, t));
            // only wheels wholly on the FE rail (not in the blend near its ends)
            if p.weight == 1.0 {
                let r = |e: usize| self.rail_reference.as_ref().map_or(0.0, |r| r[e]);
                sum += p.z.iter().map(|&(e, c)| c * (u[e] - r(e))).sum::<f64>();
                k += 1;
            }
        }
        (k > 0).then(|| sum / k as f64)
    }

    /// Lateral displacement of the track centreline (mean of the two rail heads) at abscissa `x`
    /// for the full displacement vector `u`, relative to the rail reference [m]; 0 on rigid rails
    /// (thesis §6.7.3.2 gives the vehicle's lateral displacements relative to it).
    pub fn track_lateral(&self, u: &[f64], x: f64) -> f64 {
        let r = |e: usize| self.rail_reference.as_ref().map_or(0.0, |r| r[e]);
        let sides = self.track.rails.len();
        if sides == 0 {
            return 0.0;
        }
        let sum: f64 = (0..sides)
            .map(|side| {
                let p = self.track.point(side, x);
                p.y.iter().map(|&(e, c)| c * (u[e] - r(e))).sum::<f64>()
            })
            .sum();
        sum / sides as f64
    }

    /// Element under each wheel (None on a rigid rail).
    pub fn elements(&self) -> Vec<Option<usize>> {
        self.maps.iter().map(|m| m.element).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::direct::rail::RailDofs;

    // The irregularity taper: 1 on the modelled rails beyond the ramp (so runs there see exactly
    // the synthesised profile), 0 on a viaduct's rigid rails, a continuous half-cosine in between;
    // a rigid track everywhere keeps the full irregularities.
    #[test]
    fn irregularities_fade_out_on_the_rigid_rails_of_a_viaduct() {
        let rail = RailDofs {
            x: vec![-30.0, 0.0, 660.0],
            eqs: vec![[None; 5]; 3],
        };
        let track = RailTrack {
            rails: vec![rail.clone(), rail],
            head_height: 0.172,
            end_blend: [
                super::super::rail::END_RIGID_M,
                super::super::rail::END_BLEND_M,
            ],
        };
        let c = TrainCoupling::new(Vec::new(), 97.0, track, None, 0);
        let (r0, r1) = (
            super::super::rail::END_RIGID_M,
            super::super::rail::END_BLEND_M,
        );
        assert_eq!(c.irregularity_taper(0, -30.0 + r1), 1.0);
        assert_eq!(c.irregularity_taper(1, 300.0), 1.0);
        assert_eq!(c.irregularity_taper(0, 660.0 - r1), 1.0);
        assert_eq!(c.irregularity_taper(0, -30.0), 0.0);
        assert_eq!(c.irregularity_taper(0, -30.0 + r0), 0.0);
        assert_eq!(c.irregularity_taper(0, -600.0), 0.0);
        assert_eq!(c.irregularity_taper(1, 700.0), 0.0);
        let mid = c.irregularity_taper(0, -30.0 + 0.5 * (r0 + r1));
        assert!((mid - 0.5).abs() < 1e-12);
        let mut prev = 0.0;
        for k in 0..=100 {
            let x = -30.0 + r1 * k as f64 / 100.0;
            let f = c.irregularity_taper(0, x);
            assert!(f >= prev && f - prev < 0.03, "x {x}: {prev} -> {f}");
            prev = f;
        }
        let rigid = TrainCoupling::new(Vec::new(), 97.0, RailTrack::rigid(), None, 0);
        assert_eq!(rigid.irregularity_taper(0, -600.0), 1.0);
    }
}
