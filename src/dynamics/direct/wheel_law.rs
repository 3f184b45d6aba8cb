//! The local wheel–rail contact law of one wheel (thesis §4.2, §4.4–4.5): contact geometry from the
//! rigid-wheelset lookup table (or an online search), Hertz normal force from the penetration,
//! creepages from the relative velocities and the creep model of the scenario.
//!
//! Inputs are relative kinematic quantities of the wheel's nominal contact point with respect to the
//! rail head (global frame, wheel minus rail minus irregularity):
//! `disp = [Δx, Δy, Δz, y_axle, ψ]` (contact-point translations, lateral position of the axle
//! centre relative to this rail, wheelset yaw) and `vel = [Δẋ, Δẏ, Δż, ψ̇]`.
//!
//! Geometry (table mode, Appendix A): for the axle's lateral position the table gives the rigid
//! pair's rise `R(y)`, roll `φ(y)`, contact angle `δ_s(y)` and rolling radius `r_s(y)` (the last
//! two averaged over the interpenetration at the static elastic approach, `[solver]
//! table_elastic_approach_m`, so that they turn continuously where the rigid point jumps between
//! tread and flange root); the wheel
//! just touches when `Δz = R + s e φ` (s = +1 left, −1 right; e = contact semi-spacing), so the
//! vertical approach is `δ_v = R + s e φ − Δz` and the normal penetration `δ_n = δ_v cos δ_s`.
//! Normal force `N = K_h δ_n^{3/2}` (eq. 4.39) along `n = (0, −s sin δ, cos δ)` (towards the track
//! centre for a positive contact angle). Creepages (eqs. 4.42–4.43, linearised):
//! `ξ = (Δẋ − V Δr/r_c)/V`, `η = ((Δẏ − Vψ) cos δ + Δż s sin δ)/V`, `φ = (−s V sin δ / r_c + ψ̇ cos δ)/V`
//! (V regularised; the wheelset turns at Ω = V/r_c, r_c the centred rolling radius, in ξ and φ
//! alike), with the creep forces along `x` and `t_y = (0, cos δ, s sin δ)`. The spin moment is not
//! applied (small).
//!
//! Newton tangent: displacement derivatives by forward differences of the whole law; velocity
//! derivatives from the creep model's Jacobian (`[solver] creep_tangent = "consistent"`, default) or
//! Kalker's linear-theory damping (`"linear"`, the thesis' choice, §4.6.1.3). Measured on
//! `railsafe bench step` (default scenario, 350 km/h): mean Newton iterations per step 8.77 with the
//! linear-theory damping, 6.05 with the consistent tangent, 4.75 with it and the force-based start
//! of the step (`CoupledStep::newton`).

use crate::contact::creep_model::{CreepInput, CreepModel};
use crate::contact::geometry::convex::NewtonSettings;
use crate::contact::geometry::{
    equilibrium, search_wheel, ContactPoint, ContactTable, ElasticMaterial, SearchMethod,
    SearchSettings, SearchStatus, SearchWorkspace, Side, TrackSetup, WarmStart, WheelContact,
    WheelPose, FIELDS,
};
use crate::contact::mechanics::hertz::HertzConstants;
use crate::contact::mechanics::kalker_coefficients::kalker;
use crate::error::Result;
pub use crate::scenario::solver::CreepTangent;
use std::cell::{Cell, RefCell};
use std::time::{Duration, Instant};

/// Contact-angle magnitude above which a contact counts as a flange contact [rad] (≈ 20°).
pub const FLANGE_ANGLE: f64 = 0.35;

/// Result of the law for one wheel.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct WheelForce {
    /// Force on the wheel at its contact point, global (x, y, z) [N].
    pub f: [f64; 3],
    /// Normal force [N].
    pub normal: f64,
    /// Vertical approach δ_v [m] (positive = penetration).
    pub approach: f64,
    /// Contact angle [rad].
    pub angle: f64,
    /// Rolling radius at the contact point [m] (table mode; 0 where not evaluated).
    pub radius: f64,
    /// Contact flag: 0 none, 1 tread, 2 flange (a loaded point with |contact angle| >
    /// [`FLANGE_ANGLE`]).
    pub flag: u8,
    /// Number of loaded contact points (0, 1; up to 3 in online mode: tread, a second tread
    /// lobe, flange). Default 0.
    pub points: u8,
}

/// Data shared by all wheels.
pub struct LawData<'a> {
    /// Contact lookup table (rigid wheelset).
    pub table: &'a ContactTable,
    /// Hertz constants (fixed curvatures in table mode).
    pub hertz: HertzConstants,
    /// Tangential model of the scenario.
    pub creep: &'a dyn CreepModel,
    /// Shear modulus G [Pa], Poisson ν, friction μ.
    pub g: f64,
    pub nu: f64,
    pub mu: f64,
    /// Regularisation speed [m/s].
    pub v_reg: f64,
    /// Contact semi-spacing e [m].
    pub semi_spacing: f64,
    /// Rolling radius of each side at the centred position [m] (left, right).
    pub r_centre: [f64; 2],
    /// When false, creep forces are zero (e.g. frictionless static check).
    pub creep_on: bool,
    /// Accumulated wall time of the geometry (table) evaluations and of the creep model.
    pub search_time: Cell<Duration>,
    pub creep_time: Cell<Duration>,
    /// Online contact search (`[solver] contact_search = "online"`); None (default) = table mode.
    pub online: Option<OnlineGeometry>,
    /// Velocity tangent of the creep forces in the Newton matrix (`[solver] creep_tangent`).
    pub creep_tangent: CreepTangent,
}

impl<'a> LawData<'a> {
    /// A law on `table` with its centred rolling radii, creep on, zero timers; `material` =
    /// [G (Pa), ν, μ, v_reg (m/s)], `semi_spacing` e [m], `online` None for table mode.
    pub fn with_table(
        table: &'a ContactTable,
        hertz: HertzConstants,
        creep: &'a dyn CreepModel,
        material: [f64; 4],
        semi_spacing: f64,
        online: Option<OnlineGeometry>,
    ) -> Self {
        let mut row = [0.0; FIELDS];
        table.interpolate(0.0, 0.0, &mut row);
        let [g, nu, mu, v_reg] = material;
        LawData {
            table,
            hertz,
            creep,
            g,
            nu,
            mu,
            v_reg,
            semi_spacing,
            r_centre: [row[5], row[9]],
            creep_on: true,
            search_time: Default::default(),
            creep_time: Default::default(),
            online,
            creep_tangent: CreepTangent::default(),
        }
    }
}

/// The online contact search of the dynamics (thesis §4.3.2, `contact_search = "online"`): each
/// wheel's contact points from [`search_wheel`] at its pose relative to its rail, up to three per
/// wheel (tread, a second tread lobe where the tread has two gap minima near contact, flange),
/// each with its own penetration, contact angle, rolling radius and Hertz constants from its
/// local curvatures (eqs. 4.32–4.35, 4.40).
pub struct OnlineGeometry {
    /// Profiles and their placement (gauge, flange-back spacing, r0) of `[contact.geometry]`.
    pub setup: TrackSetup,
    /// Settings of the search (defaults of [`SearchSettings`], concavity ratio at least
    /// [`ONLINE_CONCAVITY_RATIO`]).
    pub settings: SearchSettings,
    /// Pose height (downwards) of each wheel's axis point (left, right) at the centred rigid
    /// equilibrium [m]: with Δz = 0 the centred wheel just touches its rail, as in table mode.
    pub z_centre: [f64; 2],
    /// Elastic constants of wheel and rail for the Hertz constants (E = 2G(1 + ν) of `[contact.creep]`).
    pub material: ElasticMaterial,
    /// Lateral window [m] of the table's flange-jump prediction (thesis §4.3.2.1): when the
    /// previous solution has no flange candidate, the flange is searched from the nearest table
    /// row with flange contact within ± this of the wheelset position. Default 2 mm.
    pub flange_margin: f64,
    /// Buffers of the concave search.
    pub workspace: RefCell<SearchWorkspace>,
    /// Searches that lost convergence (each reported as a failed Newton iteration; the step is
    /// then cut back, and the run fails with the time and the wheel if the cut-backs do not help).
    pub failures: Cell<usize>,
}

/// Concavity ratio of the online search in the dynamics ([`SearchSettings::concavity_ratio`],
/// raised from the geometry's default 0.9 to the conformal limit 1): a convex Newton point is
/// kept while it is a local maximum of the overlap, i.e. while the wheel's hollowness stays below
/// the rail's crown curvature (relative curvature B > 0; Hertz near B → 0 with the floor
/// [`ONLINE_MIN_B_OVER_A`]); beyond it the stationary point is a local minimum of the overlap and
/// the concave search takes over. Why not lower: in a band below 1 a valid point is handed to the
/// discretised concave search or kept depending on the iterate, and near-conformal contacts lie
/// in that band. Measured: on the S1002 flange root against the UIC60 gauge corner (wheel
/// curvature −0.68 … −0.9 of the rail's 1/13 mm) under the default scenario's T = 310 y
/// earthquake (offset 2) the convex point (accepted at 0.897) and the concave search's point
/// 0.56 mm away (46 mrad steeper, 8.7 kN more normal force) alternated between Newton iterations,
/// a 2-cycle at 3.9e-5 / 4.6e-5 m that failed the run at t = 8.49 s with 0.9; with 1 it runs
/// (test `online_mode_runs_earthquake_flange_root_contact`). The same flip had been seen on the
/// S1002 tread against the UIC60 crown (κ_w ≈ −0.9 κ_r near y ≈ ±1 mm).
pub const ONLINE_CONCAVITY_RATIO: f64 = 1.0;

/// Tolerance of the convex Newton search in the dynamics [m] (the geometry default is 1e-10):
/// the contact angle's error from the stopping point (κ·Δs ≈ 1e-9 rad at 1e-10 m) moves the lateral
/// force by ~1e-4 N, which the vehicle's flexibility turns into ~1e-10 m of residual, the dynamic
/// Newton tolerance (and 100× the static one); the quadratic convergence makes this one extra
/// iteration.
pub const ONLINE_NEWTON_TOLERANCE: f64 = 1e-13;

/// Default of [`OnlineGeometry::flange_margin`] [m].
pub const FLANGE_MARGIN: f64 = 2e-3;

impl OnlineGeometry {
    /// The search of `setup` with its centred rigid equilibrium (Appendix A, eq. A.6).
    pub fn new(
        setup: TrackSetup,
        settings: SearchSettings,
        material: ElasticMaterial,
    ) -> Result<Self> {
        let settings = SearchSettings {
            concavity_ratio: settings.concavity_ratio.max(ONLINE_CONCAVITY_RATIO),
            newton: NewtonSettings {
                tolerance: settings.newton.tolerance.min(ONLINE_NEWTON_TOLERANCE),
                ..settings.newton
            },
            ..settings
        };
        let mut ws = SearchWorkspace::default();
        let e = equilibrium(&setup, 0.0, 0.0, 0.0, None, &settings, &mut ws)?;
        let z_centre = Side::BOTH.map(|side| setup.wheel_pose(side, 0.0, e.z, e.roll, 0.0).z);
        // the law loads a second tread lobe (the centred equilibrium above is the rigid
        // single-point one, as the table's)
        let settings = SearchSettings {
            two_point_tread: true,
            ..settings
        };
        Ok(OnlineGeometry {
            setup,
            settings,
            z_centre,
            material,
            flange_margin: FLANGE_MARGIN,
            workspace: RefCell::new(ws),
            failures: Cell::new(0),
        })
    }

    /// Pose of the wheel on side `side_index` (0 left, 1 right) in its rail frame for the
    /// relative kinematics `disp = [Δx, Δy, Δz, y_axle, ψ, φ]` of the law (global frame: y to the
    /// left, z up; φ the wheelset roll θx). The geometry's track frame has y to the right and z
    /// down, so its lateral position is −y_axle and its yaw −ψ; the roll (right side down) is θx.
    /// The height is the centred one lowered by the contact point's approach −Δz (which already
    /// holds the roll's lever arm e φ, linearised as in table mode).
    pub fn pose(&self, side_index: usize, disp: &[f64; 6]) -> WheelPose {
        let side = if side_index == 0 {
            Side::Left
        } else {
            Side::Right
        };
        let mut p = self
            .setup
            .wheel_pose(side, -disp[3], 0.0, disp[5], -disp[4]);
        p.z = self.z_centre[side_index] - disp[2];
        p
    }

    /// Warm start of a wheel: the previous step's solution `prev`, its missing parts from the
    /// table's prediction at the wheelset position (the flange from the nearest flange row within
    /// ±[`Self::flange_margin`], thesis §4.3.2.1); always checked against the scan of each part
    /// (`from_table` false) so that a jump is not missed.
    pub fn warm_start(
        &self,
        table: &ContactTable,
        side_index: usize,
        prev: &OnlineWarm,
        disp: &[f64; 6],
    ) -> OnlineWarm {
        let pred = table.warm_starts(&self.setup.wheel, -disp[3], -disp[4], self.flange_margin)
            [side_index.min(1)];
        OnlineWarm {
            start: WarmStart {
                tread: prev.start.tread.or(pred.tread),
                tread_second: prev.start.tread_second,
                flange: prev.start.flange.or(pred.flange),
                from_table: false,
            },
        }
    }
}

/// The contact points of one wheel found by the online law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OnlineContact {
    /// Tread and flange candidates of [`search_wheel`].
    pub contact: WheelContact,
}

impl OnlineContact {
    /// The points that carry load (up to three: tread, second tread lobe, flange).
    pub fn contacts(&self) -> impl Iterator<Item = &ContactPoint> {
        self.contact.loaded().map(|(p, _)| p)
    }
    /// Warm start of the next evaluation.
    pub fn warm(&self) -> OnlineWarm {
        OnlineWarm {
            start: self.contact.warm_start(),
        }
    }
}

/// Warm start of the online law for one wheel.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct OnlineWarm {
    /// Tread and flange parts of [`search_wheel`].
    pub start: WarmStart,
}

/// Smallest relative lateral curvature B of the online law as a fraction of the rolling one A
/// (the geometry's own floor, [`crate::contact::geometry::elastic::MIN_B_OVER_A`], is 0.01).
/// Near a conformal contact (S1002 hollow against the UIC60 crown, B → 0) Hertz is outside its
/// validity and K_h, a function of the local curvature, changes by a factor of several over
/// tenths of a millimetre of contact position, which itself moves by millimetres per micrometre
/// of pose there: the dynamic Newton diverges. The floor keeps such patches at B/A ≥ 0.3.
pub const ONLINE_MIN_B_OVER_A: f64 = 0.3;

/// Hertz constants of a contact point of the online law: A = ½(κ_wx + κ_rx),
/// B = ½(κ_wy + κ_ry) (eq. 4.32) floored at [`ONLINE_MIN_B_OVER_A`]·A.
fn online_hertz(p: &ContactPoint, m: &ElasticMaterial) -> Result<HertzConstants> {
    let c = &p.curvatures;
    let a = 0.5 * (c.wheel_x + c.rail_x);
    let b = (0.5 * (c.wheel_y + c.rail_y)).max(ONLINE_MIN_B_OVER_A * a);
    HertzConstants::new(a, b, m.young, m.nu, "online contact search (Hertz)")
}

/// A loaded contact point of the online law.
#[derive(Debug, Clone, Copy)]
pub struct PointLoad {
    /// Hertz constants from the point's curvatures (eqs. 4.32–4.40).
    pub hertz: HertzConstants,
    /// Normal force [N].
    pub normal: f64,
    /// Contact angle [rad].
    pub angle: f64,
    /// Rolling radius [m].
    pub radius: f64,
}

/// Why the online law could not be evaluated.
pub type SearchFailure = String;

/// The online law of one wheel: contact search at the wheel's pose from `warm`, each point's
/// Hertz normal force `N = K_h δ^{3/2}` (eq. 4.39, K_h from its curvatures, eq. 4.40) and creep
/// forces as in [`wheel_force`]; the forces of the (up to three) points are summed. The vertical
/// approach reported is the tread candidate's (the deepest one without tread candidate),
/// `δ_n / cos δ`; the angle is the one of the point with the largest normal force. Also returns
/// the loaded points (tread, second tread lobe, flange: the order of [`WheelContact::loaded`]).
pub fn wheel_force_online(
    d: &LawData,
    g: &OnlineGeometry,
    side_index: usize,
    speed: f64,
    disp: &[f64; 6],
    vel: &[f64; 4],
    warm: &OnlineWarm,
) -> std::result::Result<(WheelForce, OnlineContact, [Option<PointLoad>; 3]), SearchFailure> {
    let t0 = Instant::now();
    let pose = g.pose(side_index, disp);
    let c = search_wheel(
        &g.setup.rail,
        &g.setup.wheel,
        &pose,
        &warm.start,
        &g.settings,
        &mut g.workspace.borrow_mut(),
    );
    if c.status == SearchStatus::LostConvergence {
        g.failures.set(g.failures.get() + 1);
        d.search_time.set(d.search_time.get() + t0.elapsed());
        return Err(format!(
            "online contact search lost convergence (no convex solution and no concave overlap) \
             at wheel pose y = {:.3} mm, z = {:.3} mm, roll = {:.3} mrad, yaw = {:.3} mrad",
            pose.y * 1e3,
            pose.z * 1e3,
            pose.roll * 1e3,
            pose.yaw * 1e3
        ));
    }
    let mut out = WheelForce::default();
    if let Some(p) = c.tread.as_ref().or(c.deepest()) {
        out.approach = p.penetration / p.contact_angle.cos();
        out.angle = p.contact_angle;
    }
    let c = OnlineContact { contact: c };
    let mut loads: [Option<PointLoad>; 3] = [None; 3];
    for (k, (p, pen)) in c.contact.loaded().enumerate().take(3) {
        let hertz = online_hertz(p, &g.material).map_err(|e| e.to_string())?;
        let (normal, _) = hertz.normal_force(pen);
        if normal > 0.0 {
            let load = PointLoad {
                hertz,
                normal,
                angle: p.contact_angle,
                radius: p.rolling_radius,
            };
            loads[k] = Some(load);
        }
    }
    d.search_time.set(d.search_time.get() + t0.elapsed());
    let mut largest = 0.0;
    for l in loads.iter().flatten() {
        let f = contact_force(
            d, &l.hertz, side_index, speed, disp, vel, l.angle, l.radius, l.normal,
        );
        for i in 0..3 {
            out.f[i] += f[i];
        }
        out.normal += l.normal;
        out.points += 1;
        if l.normal > largest {
            largest = l.normal;
            out.angle = l.angle;
        }
        out.flag = out
            .flag
            .max(if l.angle.abs() > FLANGE_ANGLE { 2 } else { 1 });
    }
    Ok((out, c, loads))
}

/// [`wheel_force_online`] with its derivatives with respect to `disp` (3 × 6, forward
/// differences of the whole law, search included, each perturbed search warm-started from the
/// unperturbed solution) and `vel` (3 × 4, the velocity tangent of `[solver] creep_tangent`
/// summed over the points). Δx and Δy do not enter the law (zero columns).
#[allow(clippy::type_complexity)]
pub fn wheel_force_tangent_online(
    d: &LawData,
    g: &OnlineGeometry,
    side_index: usize,
    speed: f64,
    disp: &[f64; 6],
    vel: &[f64; 4],
    warm: &OnlineWarm,
) -> std::result::Result<(WheelForce, OnlineContact, [[f64; 6]; 3], [[f64; 4]; 3]), SearchFailure> {
    let (f0, c0, loads) = wheel_force_online(d, g, side_index, speed, disp, vel, warm)?;
    let mut kd = [[0.0; 6]; 3];
    let mut kv = [[0.0; 4]; 3];
    if f0.normal <= 0.0 {
        return Ok((f0, c0, kd, kv));
    }
    // A concave point cannot be warm-started: search the perturbed poses fully then.
    let concave = c0
        .contact
        .candidates()
        .any(|p| p.method == SearchMethod::Concave);
    let mut fd_warm = c0.warm();
    fd_warm.start.from_table = !concave;
    const HD: [f64; 6] = [1e-9, 1e-9, 1e-9, 1e-8, 1e-8, 1e-8];
    for j in 2..6 {
        let mut p = *disp;
        p[j] += HD[j];
        let (f1, _, _) = wheel_force_online(d, g, side_index, speed, &p, vel, &fd_warm)?;
        for i in 0..3 {
            kd[i][j] = (f1.f[i] - f0.f[i]) / HD[j];
        }
    }
    for l in loads.iter().flatten() {
        let k = point_creep_tangent(d, side_index, speed, disp, vel, l);
        for i in 0..3 {
            for j in 0..4 {
                kv[i][j] += k[i][j];
            }
        }
    }
    Ok((f0, c0, kd, kv))
}

/// Table fields of side `side_index` (0 left, 1 right): (contact angle, rolling radius).
fn side_fields(row: &[f64; FIELDS], side_index: usize) -> (f64, f64) {
    let b = 2 + 4 * side_index;
    (row[b + 2], row[b + 3])
}

/// Table row at lateral position `y` by Catmull–Rom (C¹) interpolation between the stored rows
/// (the table's own linear interpolation has kinks at the grid points, e.g. at y = 0 for the
/// symmetric rise, which stall Newton). Clamped to the grid.
pub fn smooth_row(t: &ContactTable, y: f64) -> [f64; FIELDS] {
    let n = t.n_y;
    let mut out = [0.0; FIELDS];
    if n < 2 {
        out.copy_from_slice(t.row(0, 0));
        return out;
    }
    let u = ((y - t.y0) / t.dy).clamp(0.0, (n - 1) as f64);
    let i = (u.floor() as usize).min(n - 2);
    let x = u - i as f64;
    let r = |k: isize| t.row(0, k.clamp(0, n as isize - 1) as usize);
    let (p0, p1, p2, p3) = (
        r(i as isize - 1),
        r(i as isize),
        r(i as isize + 1),
        r(i as isize + 2),
    );
    let (x2, x3) = (x * x, x * x * x);
    for f in 0..FIELDS {
        let m1 = 0.5 * (p2[f] - p0[f]);
        let m2 = 0.5 * (p3[f] - p1[f]);
        out[f] = (2.0 * x3 - 3.0 * x2 + 1.0) * p1[f]
            + (x3 - 2.0 * x2 + x) * m1
            + (-2.0 * x3 + 3.0 * x2) * p2[f]
            + (x3 - x2) * m2;
    }
    out
}

/// Table geometry of a wheel: ((contact angle, rolling radius), vertical approach δ_v) at the
/// axle's lateral position (module doc).
fn table_point(d: &LawData, side_index: usize, disp: &[f64; 5]) -> ((f64, f64), f64) {
    let s = if side_index == 0 { 1.0 } else { -1.0 };
    // table y is positive towards the right rail
    let row = smooth_row(d.table, -disp[3]);
    let approach = row[0] + s * d.semi_spacing * row[1] - disp[2];
    (side_fields(&row, side_index), approach)
}

/// Evaluates the law for a wheel on side `side_index` (0 left, s = +1; 1 right, s = −1) at speed `speed`.
pub fn wheel_force(
    d: &LawData,
    side_index: usize,
    speed: f64,
    disp: &[f64; 5],
    vel: &[f64; 4],
) -> WheelForce {
    let t0 = Instant::now();
    let ((angle, radius), approach) = table_point(d, side_index, disp);
    let ca = angle.sin_cos().1;
    let pen = approach * ca;
    let (normal, _) = d.hertz.normal_force(pen);
    d.search_time.set(d.search_time.get() + t0.elapsed());
    let mut out = WheelForce {
        approach,
        angle,
        radius,
        ..Default::default()
    };
    if normal <= 0.0 {
        return out;
    }
    out.f = contact_force(
        d, &d.hertz, side_index, speed, disp, vel, angle, radius, normal,
    );
    out.normal = normal;
    out.flag = if angle.abs() > FLANGE_ANGLE { 2 } else { 1 };
    out.points = 1;
    out
}

/// Force on the wheel [N] of one contact point with normal force `normal` > 0, contact angle
/// `angle` and rolling radius `radius`: the normal force along `n = (0, −s sin δ, cos δ)` and the
/// creep forces (eqs. 4.42–4.43 linearised, patch from `hertz`, eq. 4.37) along `x` and
/// `t_y = (0, cos δ, s sin δ)`.
#[allow(clippy::too_many_arguments)]
fn contact_force(
    d: &LawData,
    hertz: &HertzConstants,
    side_index: usize,
    speed: f64,
    disp: &[f64],
    vel: &[f64; 4],
    angle: f64,
    radius: f64,
    normal: f64,
) -> [f64; 3] {
    let s = if side_index == 0 { 1.0 } else { -1.0 };
    let (sa, ca) = angle.sin_cos();
    let n = [0.0, -s * sa, ca];
    let ty = [0.0, ca, s * sa];
    let mut f = [normal * n[0], normal * n[1], normal * n[2]];
    if d.creep_on {
        let t1 = Instant::now();
        let point = PointLoad {
            hertz: *hertz,
            normal,
            angle,
            radius,
        };
        let c = d
            .creep
            .forces(&creep_input(d, side_index, speed, disp, vel, &point).input);
        f[0] += c.fx;
        f[1] += c.fy * ty[1];
        f[2] += c.fy * ty[2];
        d.creep_time.set(d.creep_time.get() + t1.elapsed());
    }
    f
}

/// The creep model's input at a loaded point with the frame quantities its velocity tangent
/// reuses.
struct PointCreep {
    input: CreepInput,
    /// Side sign s (+1 left, −1 right), sin δ, cos δ of the contact angle.
    s: f64,
    sa: f64,
    ca: f64,
    /// Regularised speed √(V² + v_reg²) [m/s].
    v_eff: f64,
}

/// The creep model's input at a loaded point: patch (eq. 4.37) and creepages (eqs. 4.42–4.43
/// linearised, speed regularised by `v_reg`), see the module doc.
fn creep_input(
    d: &LawData,
    side_index: usize,
    speed: f64,
    disp: &[f64],
    vel: &[f64; 4],
    p: &PointLoad,
) -> PointCreep {
    let s = if side_index == 0 { 1.0 } else { -1.0 };
    let (sa, ca) = p.angle.sin_cos();
    let v_eff = (speed * speed + d.v_reg * d.v_reg).sqrt();
    let rc = d.r_centre[side_index];
    let patch = p.hertz.patch(p.normal);
    let input = CreepInput {
        a: patch.a,
        b: patch.b,
        g: d.g,
        nu: d.nu,
        mu: d.mu,
        fn_: p.normal,
        xi: (vel[0] - speed * (p.radius - rc) / rc) / v_eff,
        eta: ((vel[1] - speed * disp[4]) * ca + vel[2] * s * sa) / v_eff,
        phi: (-s * speed * sa / rc + vel[3] * ca) / v_eff,
    };
    PointCreep {
        input,
        s,
        sa,
        ca,
        v_eff,
    }
}

/// Velocity tangent (3 × 4) of the creep force of one loaded point, by `d.creep_tangent`: the
/// creep model's Jacobian ∂(F_x, F_y)/∂(ξ, η, φ) chained with ∂(ξ, η, φ)/∂vel (consistent), or the
/// linear-theory damping of [`point_creep_damping`].
fn point_creep_tangent(
    d: &LawData,
    side_index: usize,
    speed: f64,
    disp: &[f64],
    vel: &[f64; 4],
    p: &PointLoad,
) -> [[f64; 4]; 3] {
    if d.creep_tangent == CreepTangent::Linear || !d.creep_on || p.normal <= 0.0 {
        return point_creep_damping(d, &p.hertz, side_index, speed, p.normal, p.angle);
    }
    let t1 = Instant::now();
    let PointCreep {
        input,
        s,
        sa,
        ca,
        v_eff,
    } = creep_input(d, side_index, speed, disp, vel, p);
    let mut kv = [[0.0; 4]; 3];
    if !(input.a > 0.0 && input.b > 0.0) {
        return kv;
    }
    let j = d.creep.jacobian(&input);
    d.creep_time.set(d.creep_time.get() + t1.elapsed());
    // ∂(ξ, η, φ)/∂vel: ξ ← Δẋ, η ← (Δẏ cos δ + Δż s sin δ), φ ← ψ̇ cos δ, all over V
    let dc: [[f64; 4]; 3] = [
        [1.0 / v_eff, 0.0, 0.0, 0.0],
        [0.0, ca / v_eff, s * sa / v_eff, 0.0],
        [0.0, 0.0, 0.0, ca / v_eff],
    ];
    let row = |r: usize| -> [f64; 4] {
        let mut o = [0.0; 4];
        for (c, oc) in o.iter_mut().enumerate() {
            *oc = (0..3).map(|k| j[r][k] * dc[k][c]).sum();
        }
        o
    };
    let (dfx, dfy) = (row(0), row(1));
    // force on the wheel: F_x along x, F_y along t_y = (0, cos δ, s sin δ)
    for c in 0..4 {
        kv[0][c] = dfx[c];
        kv[1][c] = dfy[c] * ca;
        kv[2][c] = dfy[c] * s * sa;
    }
    kv
}

/// Tangent of the creep force with respect to `vel` (3 × 4) from Kalker's linear theory
/// (eq. 4.53) at the current normal force: the thesis keeps the contact element's tangent damping
/// at the linear-theory value (§4.6.1.3) because Polach's and Kalker's exact laws have no closed-form
/// derivative. It is also the only well-defined tangent at rest: Polach's force is homogeneous of
/// degree one in the creepages (direction-weighted coefficient, eq. 4.56) and not differentiable at
/// zero creepage, where forward differences give the slope along the difference step instead of
/// along the motion (an inconsistent tangent that let sub-tolerance Newton errors grow step by step).
pub fn creep_damping(d: &LawData, side_index: usize, speed: f64, f: &WheelForce) -> [[f64; 4]; 3] {
    point_creep_damping(d, &d.hertz, side_index, speed, f.normal, f.angle)
}

/// [`creep_damping`] of one contact point (normal force `normal`, contact angle `angle`, Hertz
/// constants `hertz`).
fn point_creep_damping(
    d: &LawData,
    hertz: &HertzConstants,
    side_index: usize,
    speed: f64,
    normal: f64,
    angle: f64,
) -> [[f64; 4]; 3] {
    let mut kv = [[0.0; 4]; 3];
    if !d.creep_on || normal <= 0.0 {
        return kv;
    }
    let s = if side_index == 0 { 1.0 } else { -1.0 };
    let (sa, ca) = angle.sin_cos();
    let patch = hertz.patch(normal);
    let (a, b) = (patch.a, patch.b);
    if !(a > 0.0 && b > 0.0) {
        return kv;
    }
    let k = kalker(a / b, d.nu);
    let ab = a * b;
    let v_eff = (speed * speed + d.v_reg * d.v_reg).sqrt();
    // ∂F_x/∂ξ, ∂F_y/∂η, ∂F_y/∂φ (eq. 4.53, forces opposite to the creepages)
    let fx_xi = -d.g * ab * k.c11;
    let fy_eta = -d.g * ab * k.c22;
    let fy_phi = -d.g * ab * ab.sqrt() * k.c23;
    // ∂(ξ, η, φ)/∂vel from the creepages of [`wheel_force`]
    kv[0][0] = fx_xi / v_eff;
    let dfy = [
        0.0,
        fy_eta * ca / v_eff,
        fy_eta * s * sa / v_eff,
        fy_phi * ca / v_eff,
    ];
    for j in 0..4 {
        kv[1][j] = dfy[j] * ca;
        kv[2][j] = dfy[j] * s * sa;
    }
    kv
}

/// Derivatives of the force with respect to `disp` (3 × 5, forward differences: Hertz, table
/// geometry, yaw in the creepages) and `vel` (3 × 4, the velocity tangent of
/// `[solver] creep_tangent`: the creep model's Jacobian, or the linear-theory damping of
/// [`creep_damping`]).
pub fn wheel_force_tangent(
    d: &LawData,
    side_index: usize,
    speed: f64,
    disp: &[f64; 5],
    vel: &[f64; 4],
) -> (WheelForce, [[f64; 5]; 3], [[f64; 4]; 3]) {
    let f0 = wheel_force(d, side_index, speed, disp, vel);
    let mut kd = [[0.0; 5]; 3];
    if f0.normal <= 0.0 {
        return (f0, kd, [[0.0; 4]; 3]);
    }
    const HD: [f64; 5] = [1e-9, 1e-9, 1e-9, 1e-8, 1e-8];
    for j in 0..5 {
        let mut p = *disp;
        p[j] += HD[j];
        let f1 = wheel_force(d, side_index, speed, &p, vel);
        for i in 0..3 {
            kd[i][j] = (f1.f[i] - f0.f[i]) / HD[j];
        }
    }
    let point = PointLoad {
        hertz: d.hertz,
        normal: f0.normal,
        angle: f0.angle,
        radius: f0.radius,
    };
    let kv = point_creep_tangent(d, side_index, speed, disp, vel, &point);
    (f0, kd, kv)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::mechanics::linear::KalkerLinear;
    use crate::scenario::Scenario;

    // The consistent velocity tangent (default `creep_tangent`) of a saturating law (Polach) is
    // the derivative of the force: forward differences (step 1e-7 m/s, relative error ~1e-4 from
    // the curvature of the creep curve) agree within 1e-3 of the largest entry, at a creepage
    // well into saturation (|ξ| ≈ 2e-3, lateral 1e-3) where the linear-theory damping is several
    // times too stiff; the linear-theory tangent is not the derivative there.
    #[test]
    fn consistent_tangent_is_the_velocity_derivative_of_a_saturating_law() {
        use crate::contact::mechanics::polach::Polach;
        let s = Scenario::builtin();
        let table = s.contact.geometry.table(0.012, 1e-4).unwrap();
        let hertz = HertzConstants::new(0.5 / 0.43, 0.5 / 0.3, 210e9, 0.28, "test").unwrap();
        let mut law =
            LawData::with_table(&table, hertz, &Polach, [82e9, 0.28, 0.3, 0.1], 0.75, None);
        let disp = [0.0, 0.0, -5e-5, 0.001, 5e-4];
        let vel = [0.2, 0.1, 0.0, 0.01];
        let speed = 97.0;
        let worst = |law: &LawData| {
            let (f0, _, kv) = wheel_force_tangent(law, 0, speed, &disp, &vel);
            assert!(f0.normal > 0.0);
            let scale = kv.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
            let mut worst = 0.0f64;
            for j in 0..4 {
                let h = 1e-7;
                let mut p = vel;
                p[j] += h;
                let f1 = wheel_force(law, 0, speed, &disp, &p);
                for i in 0..3 {
                    worst = worst.max(((f1.f[i] - f0.f[i]) / h - kv[i][j]).abs() / scale);
                }
            }
            worst
        };
        let consistent = worst(&law);
        assert!(
            consistent <= 1e-3,
            "consistent tangent off by {consistent:.2e}"
        );
        law.creep_tangent = CreepTangent::Linear;
        let linear = worst(&law);
        assert!(
            linear > 0.1,
            "linear-theory tangent unexpectedly exact ({linear:.2e})"
        );
    }

    // With Kalker's linear law the linear-theory damping is the exact velocity tangent: it must
    // equal forward differences of the force (relative 1e-5, the difference step's error), at
    // speed and at rest (regularised speed).
    #[test]
    fn linear_theory_damping_is_the_velocity_tangent_of_the_linear_law() {
        let s = Scenario::builtin();
        let g = &s.contact.geometry;
        let table = g.table(0.012, 1e-4).unwrap();
        let hertz = HertzConstants::new(0.5 / 0.43, 0.5 / 0.3, 210e9, 0.28, "test").unwrap();
        let law = LawData::with_table(
            &table,
            hertz,
            &KalkerLinear,
            [82e9, 0.28, 0.3, 0.1],
            0.75,
            None,
        );
        for (side, speed, y) in [(0, 97.0, 0.003), (1, 97.0, -0.002), (0, 0.0, 0.0)] {
            let disp = [0.0, 0.0, -5e-5, y, 1e-3];
            let vel = [1e-3, 2e-3, -1e-3, 1e-2];
            let (f0, _, kv) = wheel_force_tangent(&law, side, speed, &disp, &vel);
            assert!(f0.normal > 0.0);
            for j in 0..4 {
                let h = 1e-6;
                let mut p = vel;
                p[j] += h;
                let f1 = wheel_force(&law, side, speed, &disp, &p);
                for i in 0..3 {
                    let fd = (f1.f[i] - f0.f[i]) / h;
                    let scale = kv.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
                    assert!(
                        (fd - kv[i][j]).abs() <= 1e-5 * scale,
                        "side {side} speed {speed}: ∂F{i}/∂v{j} {fd} vs {}",
                        kv[i][j]
                    );
                }
            }
        }
    }
}
