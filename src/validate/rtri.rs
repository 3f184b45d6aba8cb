//! Case `rtri` (issue 10, validation 4; thesis §5.5, eqs. 5.6–5.7, Table 5.3, Figs. 5.20, 5.28,
//! 5.34–5.35): one car of the scenario on a rigid track whose lateral alignment follows the
//! bending-shape (BS) or translation-shape (TS) deflection of the RTRI rolling-stock test rig
//! (δ = 8 mm, spans 10–60 m), speeds 100–400 km/h.
//!
//! Deflection (reading of Fig. 5.20, which the OCR text does not contain): the structure line is
//! piecewise linear with rotation θ = δ/L; BS = two consecutive spans bending (0 → δ over the first
//! span, δ → 0 over the second: kinks +θ, −2θ, +θ at x = 0, L, 2L); TS = the first span rotating and
//! the second translated (0 → δ, then δ: kinks +θ, −θ at 0, L; "the functions defining the BS and
//! TS deflection models are the same for the first span", §5.5.3). The rail follows each kink
//! through the transition of eq. (5.6), the response of a rail on elastic pads to a kink θ at x_k:
//! y = θ/(4β) e^{−β|s|}(cos β|s| − sin β|s|) + θ max(s, 0), s = x − x_k, with β⁴ = k_t/(4 E I_r)
//! (eq. 5.7; Table 5.3 lateral: k_t = 47.2·10⁴ kN/m/m, I_r = 509 cm⁴). The kink responses are
//! superposed (exact for the rail on pads; (5.6) keeps each within ±L_t = 3 m, where the
//! neglected tail is e^{−βL_t} ≈ 6·10⁻⁵ of the peak). Both rails get the same lateral deviation
//! (gauge unchanged), no vertical deviation, no random irregularity.
//!
//! Vehicle: the scenario's car (the RTRI test car's data are confidential, §5.5.2.2), so the
//! thesis' acceleration values are not a reference; the checks are the trends of Fig. 5.28 and the
//! flange impacts of Fig. 5.34:
//! * `acc_grows_with_speed_<shape>`: fraction of spans whose maximum carbody lateral acceleration
//!   above the rear bogie is larger at the highest than at the lowest speed; reference 1, tol. 0.
//! * `acc_short_over_long_span_<shape>`: that maximum at the highest speed for the shortest span
//!   over the longest one (the shorter span deviates more abruptly); passes when > 1 (reference 1,
//!   tolerance recorded as 0, one-sided).
//! * `flange_impacts_detail`, `max_abs_Y_detail_N`: for the detail run (BS, 20 m, 300 km/h,
//!   Fig. 5.34) the flange-root impacts of the first wheelset (below; reference 3, the thesis'
//!   three impacts; passes when ≥ 1, tolerance recorded as 2, one-sided) and its largest |Y|
//!   (next to the ≈ 9–12 kN peaks of Fig. 5.34 read from its axis, tolerance 100 %: a different
//!   vehicle).
//! * `max_abs_Y_detail_over_compare`: that |Y| over the one of the compared run (default TS,
//!   40 m, at the detail speed: Fig. 5.35; the thesis finds the larger lateral forces in the BS
//!   test, whose deviation is more abrupt); passes when > 1 (reference 1, one-sided).
//! * reported: `flange_contact_steps_detail` (output steps with a contact angle above 20°,
//!   0.35 rad: contact on the flange flank) and `max_abs_dy_detail_mm` (against the outermost
//!   contact jump).
//!
//! What the thesis' flange impacts are: "three flange impacts can be observed when the contact
//! force suddenly increases" (§5.5.3), with peaks of 9–12 kN on wheels carrying about 55 kN, so
//! Y/Q ≈ 0.2, a contact angle near 10°: contact on the flange root, not on the flank (Y/Q there
//! would be above 1). The case therefore counts the arrivals of the wheelset at the contact jump
//! onto the flange root: the first jump of the contact table (|y| > 0) across which the contact
//! angle rises by at least `IMPACT_ANGLE_RISE` = 0.1 rad, where Y rises by about Q₀ Δ(tan γ) within
//! a few milliseconds. One impact is one episode of |dy| at or beyond that jump. S1002 on UIC60
//! 1:40 (r0 = 430 mm) jumps at |y| = 0.25 mm (on the tread, 0.027 → 0.064 rad), 5.05 mm (onto the
//! flange root, 0.126 → 0.305 rad) and 6.25 mm (onto the flank, 0.505 → 1.223 rad). Measured (table
//! mode, Δt = 2 ms): the detail run's wheelset reaches 5.15 mm and makes five impacts, Y rising
//! from ≈ 2.5 kN to 8–15 kN within 4–6 ms (left at 0.47 and 0.51 s, right at 0.75, 0.78 and
//! 0.82 s; the thesis: left at 1.1 s, right at 0.8 and 1.2 s on its time axis); the TS 40 m run
//! stays at 0.44 mm with |Y| ≤ 2.1 kN and no impact. BS 20 m at 250 and 400 km/h: 3 and 4
//! impacts; BS 10 m at 300 km/h: 1.
//!
//! Contact search (`contact_search`, default "table"): the detail run BS L = 20 m shows no flank
//! contact in either mode (measured, 2-core machine, spans [20], speeds [300, 400] km/h): table
//! mode max |Y| of the first wheelset 12.6 kN at 300 km/h and 14.6 kN at 400 km/h, 0 flange steps;
//! online mode 11.5 kN and 10.7 kN, 0 flange steps, about 10× the wall time (3.0 s vs 0.3 s for
//! the two runs; measured before the online law's second tread lobe and concavity ratio 1). The
//! case keeps table mode.
//!
//! Wheel profile (session 8, throw-away runs, detail run BS L = 20 m): the thesis' rig runs use a
//! Shinkansen conic-and-arc wheel on JIS60 (§5.5.2.3, Fig. 5.24) under a narrow-gauge test car
//! whose data are confidential. With the built-in approximations `cone40` and `shinkansen` on
//! UIC60 the first wheelset does reach the flange: 10 and 5 flange steps at 300 km/h (table
//! mode), but the impacts peak at 87 and 69 kN (online mode 58 and 57 kN; Δt = 0.001 s: 93 and
//! 165 kN), 5–15× the thesis' 9–12 kN, and the carbody acceleration then falls with speed. A
//! flange impact on the rigid rail is stiff (Hertz only), so its peak follows the lateral
//! approach velocity, which our car and profiles do not share with the thesis' car; the case
//! keeps the scenario's S1002 wheel.
//!
//! Acceleration above the rear bogie: a_y + (x_rb − x_cg) ψ̈ of the carbody (yaw ψ), read from
//! the carbody's free equations through extra output points of the passage.

use super::case::{all_positive, CaseContext, CaseOutput};
use super::ValidationRecord;
use crate::dynamics::direct::setup::{build, DeckPoint};
use crate::dynamics::direct::{simulate_passage, DirectRun};
use crate::dynamics::history::RunOptions;
use crate::error::{Error, Result};
use crate::excitation::irregularity::RailIrregularities;
use crate::fe::Dof;
use crate::model::vehicle::params_for;
use crate::plot::{Chart, Series};
use crate::scenario::solver::{ContactSearch, TrackKind};
use crate::scenario::Scenario;
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::time::Instant;

/// Case name in the registry and `validation.json`.
pub const NAME: &str = "rtri";

/// Change of a wheel's rail contact parameter between two contact-table rows that counts as a
/// jump of the contact point [m]: on the tread it moves by at most about 0.5 mm per 0.1 mm row
/// (S1002/UIC60), a jump moves it by 5–11 mm.
const CONTACT_JUMP_M: f64 = 2e-3;

/// Smallest rise of the contact angle across a contact jump [rad] for the jump to count as the
/// one onto the flange root, where an arriving wheelset is an impact (Fig. 5.34): the sudden rise
/// of Y is about Q₀ · Δ(tan γ), ≥ 5.5 kN at Q₀ = 55 kN. S1002 on UIC60 1:40: the tread jump at
/// 0.25 mm rises by 0.04 rad (no impact), the jump at 5.05 mm onto the flange root by 0.18 rad.
const IMPACT_ANGLE_RISE: f64 = 0.1;

/// Deflection model of Fig. 5.20.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Shape {
    /// Bending shape: two consecutive spans bend (0 → δ → 0).
    Bending,
    /// Translation shape: one span rotates, the next is translated (0 → δ, then δ).
    Translation,
}

impl Shape {
    /// Short label (BS, TS).
    pub fn label(self) -> &'static str {
        match self {
            Shape::Bending => "BS",
            Shape::Translation => "TS",
        }
    }

    /// Kinks (abscissa from the start of the deflection, rotation change) for span `l` and δ.
    pub fn kinks(self, l: f64, delta: f64) -> Vec<(f64, f64)> {
        let th = delta / l;
        match self {
            Shape::Bending => vec![(0.0, th), (l, -2.0 * th), (2.0 * l, th)],
            Shape::Translation => vec![(0.0, th), (l, -th)],
        }
    }
}

/// `scenarios/validation/rtri.toml`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RtriConfig {
    /// Maximum lateral deflection δ, m. Default 0.008 (§5.5.1).
    pub delta_m: f64,
    /// Span lengths L, m. Default [10, 20, 40, 60] (§5.5.3).
    pub spans_m: Vec<f64>,
    /// Speeds, km/h. Default [100, 250, 400] (coarse; the thesis uses 100–400 by 50).
    pub speeds_kmh: Vec<f64>,
    /// Deflection models. Default ["bending", "translation"].
    pub shapes: Vec<Shape>,
    /// Lateral pad stiffness per unit length k_t, N/m². Default 4.72e8 (Table 5.3).
    pub pad_stiffness_n_m2: f64,
    /// Lateral second moment of area of the rail I_r, m⁴. Default 509e-8 (JIS60, Table 5.3).
    pub rail_inertia_m4: f64,
    /// Young modulus of the rail E, Pa. Default 210e9.
    pub young_pa: f64,
    /// Sample spacing of the prescribed alignment, m. Default 0.05.
    pub dx_m: f64,
    /// Time step, s. Default 0.002 (the thesis: 0.001).
    pub dt_s: f64,
    /// Newmark/HHT parameters [α, β, γ]. Default [0, 0.25, 0.5] (no numerical dissipation, §5.5.3).
    pub hht: [f64; 3],
    /// Distance of the leading wheelset before the deflection at t = 0, m. Default 10.
    pub lead_in_m: f64,
    /// Distance the trailing wheelset runs past the last kink, m. Default 20.
    pub run_out_m: f64,
    /// Detail run (contact-force plot, flange checks): shape, span [m], speed [km/h].
    /// Default bending, 20 m, 300 km/h (Fig. 5.34).
    pub detail: (Shape, f64, f64),
    /// Run compared with the detail run at the detail speed: shape, span [m]. Default
    /// translation, 40 m (Fig. 5.35; the thesis finds the larger lateral forces in the BS 20 m
    /// test, whose deviation is more abrupt).
    pub compare: (Shape, f64),
    /// Contact-search mode of the runs (`solver.contact_search`): "table" or "online".
    /// Default "table".
    pub contact_search: ContactSearch,
}

impl Default for RtriConfig {
    fn default() -> Self {
        Self {
            delta_m: 0.008,
            spans_m: vec![10.0, 20.0, 40.0, 60.0],
            speeds_kmh: vec![100.0, 250.0, 400.0],
            shapes: vec![Shape::Bending, Shape::Translation],
            pad_stiffness_n_m2: 4.72e8,
            rail_inertia_m4: 509e-8,
            young_pa: 210e9,
            dx_m: 0.05,
            dt_s: 0.002,
            hht: [0.0, 0.25, 0.5],
            lead_in_m: 10.0,
            run_out_m: 20.0,
            detail: (Shape::Bending, 20.0, 300.0),
            compare: (Shape::Translation, 40.0),
            contact_search: ContactSearch::Table,
        }
    }
}

impl RtriConfig {
    /// β of eq. (5.7), 1/m.
    pub fn beta(&self) -> f64 {
        (self.pad_stiffness_n_m2 / (4.0 * self.young_pa * self.rail_inertia_m4)).powf(0.25)
    }

    fn check(&self) -> Result<()> {
        let file = "rtri.toml";
        let scalars = [
            self.delta_m,
            self.pad_stiffness_n_m2,
            self.rail_inertia_m4,
            self.young_pa,
            self.dx_m,
            self.dt_s,
            self.lead_in_m,
            self.run_out_m,
            self.detail.1,
            self.detail.2,
            self.compare.1,
        ];
        if !all_positive(&scalars)
            || !all_positive(&self.spans_m)
            || !all_positive(&self.speeds_kmh)
        {
            return Err(Error::input(
                file,
                "rtri",
                "delta_m, spans_m, speeds_kmh, stiffness, inertia, modulus, dx_m, dt_s, lead_in_m, run_out_m, detail and compare must be positive",
            ));
        }
        if self.spans_m.is_empty() || self.speeds_kmh.is_empty() || self.shapes.is_empty() {
            return Err(Error::input(
                file,
                "rtri",
                "spans_m, speeds_kmh and shapes need at least one entry",
            ));
        }
        Ok(())
    }
}

/// Rail lateral deviation at `x` (from the start of the deflection): superposed kink responses
/// of eq. (5.6) with β of eq. (5.7).
pub fn alignment(kinks: &[(f64, f64)], beta: f64, x: f64) -> f64 {
    kinks
        .iter()
        .map(|&(xk, th)| {
            let s = x - xk;
            let a = beta * s.abs();
            th * ((-a).exp() * (a.cos() - a.sin()) / (4.0 * beta) + s.max(0.0))
        })
        .sum()
}

/// One flange-root impact of the first wheelset ([`RtriRun::impacts`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Impact {
    /// Time the wheelset reaches the contact jump [s].
    pub t_s: f64,
    /// The wheel with the larger |Y| during the impact: 0 left, 1 right.
    pub wheel: usize,
    /// Its largest |Y| during the impact [N].
    pub peak_y_n: f64,
}

/// One passage's outcome.
#[derive(Debug, Clone)]
pub struct RtriRun {
    /// Time [s].
    pub t: Vec<f64>,
    /// Carbody lateral acceleration above the rear bogie [m/s²].
    pub acc_rear: Vec<f64>,
    /// Lateral contact forces Y of the first wheelset, left and right [N].
    pub y_first: [Vec<f64>; 2],
    /// Contact flags of the first wheelset, left and right (2 = flange).
    pub flag_first: [Vec<u8>; 2],
    /// Relative lateral wheel–rail displacements of the first wheelset, left and right [m].
    pub dy_first: [Vec<f64>; 2],
}

impl RtriRun {
    /// max |a| above the rear bogie [m/s²].
    pub fn max_acc(&self) -> f64 {
        self.acc_rear.iter().fold(0.0f64, |m, a| m.max(a.abs()))
    }
    /// max |Y| of the first wheelset [N].
    pub fn max_y(&self) -> f64 {
        self.y_first
            .iter()
            .flatten()
            .fold(0.0f64, |m, y| m.max(y.abs()))
    }
    /// max |relative lateral wheel–rail displacement| of the first wheelset [m].
    pub fn max_dy(&self) -> f64 {
        self.dy_first
            .iter()
            .flatten()
            .fold(0.0f64, |m, y| m.max(y.abs()))
    }
    /// Flange-root impacts of the first wheelset: the episodes in which its relative lateral
    /// displacement |dy| is at or beyond `y_jump`, the contact jump onto the flange root (a
    /// wheelset grazing the jump for several samples is one impact). Each gives its start time,
    /// the wheel with the larger |Y| during it and that |Y|.
    pub fn impacts(&self, y_jump: f64) -> Vec<Impact> {
        let mut out: Vec<Impact> = Vec::new();
        let mut inside = false;
        for i in 0..self.t.len() {
            let dy = self.dy_first[0][i].abs().max(self.dy_first[1][i].abs());
            let now = dy >= y_jump;
            if now && !inside {
                out.push(Impact {
                    t_s: self.t[i],
                    wheel: 0,
                    peak_y_n: 0.0,
                });
            }
            if now {
                let last = out.last_mut().expect("an impact was opened");
                for k in 0..2 {
                    let y = self.y_first[k][i].abs();
                    if y > last.peak_y_n {
                        (last.wheel, last.peak_y_n) = (k, y);
                    }
                }
            }
            inside = now;
        }
        out
    }

    /// Output steps with a flange contact on the first wheelset (both wheels counted).
    pub fn flange_steps(&self) -> usize {
        self.flag_first
            .iter()
            .flatten()
            .filter(|&&c| c >= 2)
            .count()
    }
}

/// The rig scenario: one car of `base` on the rigid track, no random irregularity, no earthquake.
pub fn rig_scenario(base: &Scenario, cfg: &RtriConfig) -> Scenario {
    let mut s = base.clone();
    s.train.cars = 1;
    s.excitation.irregularity.enabled = false;
    s.excitation.seismic.enabled = false;
    s.solver.track = TrackKind::Rigid;
    s.solver.dt = cfg.dt_s;
    [s.solver.alpha, s.solver.beta, s.solver.gamma] = cfg.hht;
    s.solver.lead_in_m = cfg.lead_in_m;
    s.solver.output_every = 1;
    s
}

/// Runs one passage over `shape` with span `l` at `speed_kmh`.
pub fn passage(
    rig: &Scenario,
    cfg: &RtriConfig,
    shape: Shape,
    l: f64,
    speed_kmh: f64,
) -> Result<RtriRun> {
    let wall = Instant::now();
    let kinks = shape.kinks(l, cfg.delta_m);
    let x_last = kinks.last().map_or(0.0, |k| k.0);
    let opt = RunOptions {
        speed_kmh,
        no_earthquake: true,
        ..Default::default()
    };
    // the timing needs the car geometry: build once without duration to read it
    let mut s = rig.clone();
    s.solver.duration_s = Some(cfg.dt_s);
    s.solver.contact_search = cfg.contact_search;
    let probe = build(&s, &opt)?;
    let cb = probe.cars[0].carbody;
    let x_trail0 = probe
        .wheels
        .iter()
        .map(|w| w.x0)
        .fold(f64::INFINITY, f64::min);
    let speed = speed_kmh / 3.6;
    s.solver.duration_s = Some((x_last + cfg.run_out_m - x_trail0) / speed);
    drop(probe);
    let mut p = build(&s, &opt)?;
    let car_x = p.params.bogie_spacing * 0.5;
    let eq = |d| p.dofs.free_eq(cb, d);
    p.deck_points = vec![
        DeckPoint {
            name: "rtri_carbody".into(),
            eqs: [eq(Dof::Uy), None],
        },
        DeckPoint {
            name: "rtri_carbody_yaw".into(),
            eqs: [eq(Dof::Rz), None],
        },
    ];
    // prescribed alignment, both rails, from behind the train to past the run-out
    let (x0, x1) = (x_trail0 - 5.0, x_last + cfg.run_out_m + 5.0);
    let n = ((x1 - x0) / cfg.dx_m).ceil() as usize + 1;
    let lat: Vec<f64> = (0..n)
        .map(|j| alignment(&kinks, cfg.beta(), x0 + j as f64 * cfg.dx_m))
        .collect();
    p.irregularities = Some(RailIrregularities {
        x0,
        dx: cfg.dx_m,
        left_lat: lat.clone(),
        right_lat: lat,
        left_vert: vec![0.0; n],
        right_vert: vec![0.0; n],
    });
    let run: DirectRun = simulate_passage(&s, &opt, p, wall, false)?;
    if let Some(f) = &run.summary.failure {
        return Err(f.in_context(&format!(
            "rtri {} L = {l} m, {speed_kmh} km/h",
            shape.label()
        )));
    }
    let ch = |name: &str| {
        run.channels
            .iter()
            .find(|c| c.0 == name)
            .map(|c| c.1.clone())
            .ok_or_else(|| Error::Other(format!("rtri: missing channel {name}")))
    };
    let ay = ch("rtri_carbody_ay_ms2")?;
    let yaw = ch("rtri_carbody_yaw_ay_ms2")?;
    // the rear bogie is behind the carbody centre (running in +x)
    let acc_rear = ay.iter().zip(&yaw).map(|(a, r)| a - car_x * r).collect();
    let first: Vec<_> = run
        .history
        .wheels
        .iter()
        .filter(|w| w.car == 1 && w.axle == 1)
        .collect();
    if first.len() != 2 {
        return Err(Error::Other("rtri: first wheelset not found".into()));
    }
    Ok(RtriRun {
        t: run.history.t.clone(),
        acc_rear,
        y_first: [first[0].y_n.clone(), first[1].y_n.clone()],
        flag_first: [first[0].contact.clone(), first[1].contact.clone()],
        dy_first: [first[0].dy_m.clone(), first[1].dy_m.clone()],
    })
}

/// Runs the case.
pub fn run(ctx: &CaseContext) -> Result<CaseOutput> {
    let cfg: RtriConfig = ctx.config(NAME)?;
    cfg.check()?;
    rtri_of(ctx, &Scenario::builtin(), &cfg)
}

/// The case for the car of `base` with `cfg`.
pub fn rtri_of(ctx: &CaseContext, base: &Scenario, cfg: &RtriConfig) -> Result<CaseOutput> {
    let rig = rig_scenario(base, cfg);
    let mut out = CaseOutput::default();
    let mut csv = String::from(
        "shape,span_m,speed_kmh,max_carbody_ay_rear_ms2,max_abs_Y_first_N,flange_steps_first\n",
    );
    let mut charts = Vec::new();
    let (v_lo, v_hi) = (cfg.speeds_kmh[0], *cfg.speeds_kmh.last().unwrap_or(&0.0));
    for &shape in &cfg.shapes {
        let mut chart = Chart::new(
            format!(
                "{}: max carbody lateral acceleration above the rear bogie (Fig. 5.28)",
                shape.label()
            ),
            "speed (km/h)",
            "max |a_y| (m/s²)",
        );
        let mut grows = 0usize;
        let mut at_top = Vec::new();
        for &l in &cfg.spans_m {
            let mut pts = Vec::new();
            for &v in &cfg.speeds_kmh {
                let r = passage(&rig, cfg, shape, l, v)?;
                let a = r.max_acc();
                let _ = writeln!(
                    csv,
                    "{},{l},{v},{a:.6},{:.1},{}",
                    shape.label(),
                    r.max_y(),
                    r.flange_steps()
                );
                pts.push((v, a));
            }
            let (a_lo, a_hi) = (pts[0].1, pts[pts.len() - 1].1);
            grows += usize::from(a_hi > a_lo);
            at_top.push(a_hi);
            chart = chart.with(Series::line(format!("L = {l} m"), pts));
        }
        out.records.push(ValidationRecord::absolute(
            NAME,
            &format!("acc_grows_with_speed_{}", shape.label()),
            grows as f64 / cfg.spans_m.len() as f64,
            1.0,
            0.0,
            "-",
        ));
        if at_top.len() > 1 {
            let ratio = at_top[0] / at_top[at_top.len() - 1];
            let mut r = ValidationRecord::absolute(
                NAME,
                &format!("acc_short_over_long_span_{}", shape.label()),
                ratio,
                1.0,
                0.0,
                "-",
            );
            r.pass = ratio.is_finite() && ratio > 1.0;
            out.records.push(r);
        }
        charts.push(chart);
    }
    out.notes.push(format!(
        "Rigid track, one car of the default scenario (the RTRI test car's data are confidential), \
         lateral alignment of eq. (5.6) with β = {:.3} 1/m (eq. 5.7, Table 5.3), δ = {} mm, \
         speeds {v_lo}–{v_hi} km/h, Δt = {} s. Checked: trends of Fig. 5.28 and the flange \
         impacts of Fig. 5.34, not the thesis' values (different vehicle).",
        cfg.beta(),
        cfg.delta_m * 1e3,
        cfg.dt_s
    ));

    // detail run: contact forces of the first wheelset (Fig. 5.34)
    let (shape, l, v) = cfg.detail;
    let d = passage(&rig, cfg, shape, l, v)?;
    // the jumps of the contact point (contact table of the rig's profiles): the impacts of the
    // plot are where the wheelset reaches the jump onto the flange root
    let wheel_radius = params_for(&rig.train, &rig.checker())?.wheel_radius;
    let table = rig
        .contact
        .geometry
        .for_wheel_radius(wheel_radius, &rig.source_name)?
        .table(rig.solver.table_half_range_m, rig.solver.table_step_m)?;
    let jumps: Vec<_> = table
        .contact_jumps(CONTACT_JUMP_M)
        .into_iter()
        .filter(|j| j.y > 0.0)
        .collect();
    let root = jumps
        .iter()
        .find(|j| j.angles.1.abs() - j.angles.0.abs() >= IMPACT_ANGLE_RISE);
    let impacts = root.map_or_else(Vec::new, |j| d.impacts(j.y));
    let mut r = ValidationRecord::absolute(
        NAME,
        "flange_impacts_detail",
        impacts.len() as f64,
        3.0,
        2.0,
        "impacts",
    );
    r.pass = !impacts.is_empty();
    out.records.push(r);
    out.records.push(ValidationRecord::relative(
        NAME,
        "max_abs_Y_detail_N",
        d.max_y(),
        10e3,
        1.0,
        "N",
    ));
    let flanges = d.flange_steps();
    out.records.push(ValidationRecord::reported(
        NAME,
        "flange_contact_steps_detail",
        flanges as f64,
        0.0,
        "steps",
    ));
    let outermost = jumps.last().map_or(f64::NAN, |j| j.y);
    out.records.push(ValidationRecord::reported(
        NAME,
        "max_abs_dy_detail_mm",
        d.max_dy() * 1e3,
        outermost * 1e3,
        "mm",
    ));
    let listed: Vec<String> = impacts
        .iter()
        .map(|i| {
            format!(
                "{:.3} s {} {:.1} kN",
                i.t_s,
                ["left", "right"][i.wheel],
                i.peak_y_n * 1e-3
            )
        })
        .collect();
    out.notes.push(format!(
        "Detail run {} L = {l} m at {v} km/h: max |Y| of the first wheelset {:.2} kN; {} \
         flange-root impacts (time, wheel, peak |Y|: {}); thesis, Fig. 5.34: three flange \
         impacts, peaks ≈ 9–12 kN read from the axis. {flanges} output steps with a contact \
         angle above 20° (0.35 rad).",
        shape.label(),
        d.max_y() * 1e-3,
        impacts.len(),
        if listed.is_empty() {
            "none".to_string()
        } else {
            listed.join(", ")
        }
    ));
    let listed: Vec<String> = jumps
        .iter()
        .map(|j| {
            format!(
                "{:.2} mm ({:.3} → {:.3} rad)",
                j.y * 1e3,
                j.angles.0,
                j.angles.1
            )
        })
        .collect();
    out.notes.push(format!(
        "Detail run: max |relative lateral wheel–rail displacement| of the first wheelset {:.2} mm \
         (reported against the outermost contact jump). Contact jumps of the profile pair at \
         r0 = {:.0} mm (|y|, contact angle before → after): {}. An impact is the wheelset \
         reaching the first jump whose contact angle rises by at least {IMPACT_ANGLE_RISE} rad \
         ({}): there Y rises suddenly.",
        d.max_dy() * 1e3,
        wheel_radius * 1e3,
        listed.join(", "),
        root.map_or("none".to_string(), |j| format!("{:.2} mm", j.y * 1e3))
    ));
    // the less abrupt deviation of Fig. 5.35 at the detail speed
    let (c_shape, c_l) = cfg.compare;
    let c = passage(&rig, cfg, c_shape, c_l, v)?;
    let ratio = d.max_y() / c.max_y();
    let mut r =
        ValidationRecord::absolute(NAME, "max_abs_Y_detail_over_compare", ratio, 1.0, 0.0, "-");
    r.pass = ratio.is_finite() && ratio > 1.0;
    out.records.push(r);
    out.notes.push(format!(
        "Compared run {} L = {c_l} m at {v} km/h (Fig. 5.35): max |Y| of the first wheelset \
         {:.2} kN, {} flange-root impacts; the detail run's is {ratio:.2} times larger (the \
         thesis: larger lateral forces in the BS test, whose deviation is more abrupt).",
        c_shape.label(),
        c.max_y() * 1e-3,
        root.map_or(0, |j| c.impacts(j.y).len()),
    ));
    let series = |k: usize| {
        d.t.iter()
            .copied()
            .zip(d.y_first[k].iter().map(|y| y * 1e-3))
            .collect()
    };
    charts.push(
        Chart::new(
            format!(
                "{} L = {l} m, {v} km/h: lateral contact forces, first wheelset (Fig. 5.34)",
                shape.label()
            ),
            "time (s)",
            "Y (kN)",
        )
        .with(Series::line("left wheel", series(0)))
        .with(Series::dashed("right wheel", series(1))),
    );
    out.plot_grid(ctx, "rtri.png", &charts, 1)?;
    if let Some(p) = ctx.output("rtri_maxima.csv") {
        std::fs::write(&p, csv).map_err(|e| Error::io(&p, e))?;
        out.files.push(p);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Impacts are episodes at or beyond the jump: a wheelset grazing it for several samples is
    /// one impact, each attributed to the wheel with the larger |Y| during it.
    #[test]
    fn impacts_are_episodes_beyond_the_jump() {
        let dy = [4.0, 5.1, 5.2, 5.0, 4.0, -5.06, -5.3, -4.9, 5.05, 4.0].map(|v| v * 1e-3);
        let yl = [2.0, 12.0, 9.0, 3.0, 2.0, 1.0, 1.5, 1.0, 7.0, 1.0].map(|v| v * 1e3);
        let yr = [0.0, 1.0, 1.0, 0.0, 2.0, 10.0, 14.0, 1.0, 0.5, 1.0].map(|v| v * 1e3);
        let r = RtriRun {
            t: (0..10).map(|i| i as f64 * 0.01).collect(),
            acc_rear: vec![0.0; 10],
            y_first: [yl.to_vec(), yr.to_vec()],
            flag_first: [vec![1; 10], vec![1; 10]],
            dy_first: [dy.to_vec(), dy.to_vec()],
        };
        let got = r.impacts(5.05e-3);
        let want = [(0.01, 0, 12e3), (0.05, 1, 14e3), (0.08, 0, 7e3)];
        assert_eq!(got.len(), want.len(), "{got:?}");
        for (g, (t, w, y)) in got.iter().zip(want) {
            assert!(
                (g.t_s - t).abs() < 1e-12 && g.wheel == w && g.peak_y_n == y,
                "{g:?}"
            );
        }
        assert!(r.impacts(6e-3).is_empty());
    }

    /// (5.6): the rail leaves the first kink with slope θ/2 at x_k, is smooth there, and is the
    /// structure line (θ (x − x_k)) far from it; BS returns to zero, TS stays at δ.
    #[test]
    fn transition_follows_eq_5_6() {
        let c = RtriConfig::default();
        let b = c.beta();
        assert!((b - 3.2415).abs() < 1e-3, "{b}");
        for shape in [Shape::Bending, Shape::Translation] {
            let k = shape.kinks(20.0, 0.008);
            let h = 1e-5;
            let slope = (alignment(&k, b, h) - alignment(&k, b, -h)) / (2.0 * h);
            assert!((slope - 0.5 * 0.008 / 20.0).abs() < 1e-8, "{slope}");
            assert!((alignment(&k, b, 20.0) - 0.008).abs() < 2e-4);
            assert!((alignment(&k, b, 10.0) - 0.004).abs() < 1e-9);
            let end = alignment(&k, b, 60.0);
            let want = if shape == Shape::Bending { 0.0 } else { 0.008 };
            assert!((end - want).abs() < 1e-9, "{end}");
        }
    }
}
