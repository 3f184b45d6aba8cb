//! A rigid wheelset on two rails: placement of the profiles (gauge, flange-back spacing, rolling
//! radius), the per-side wheel poses, and the rigid contact equilibrium of Appendix A: vertical
//! displacement and roll adjusted until both wheels just touch their rails (A.6), the roll update
//! being Newton's generalisation of (A.8) (it uses the contact points' lever arms).

use super::pose::WheelPose;
use super::profile::Profile;
use super::search::{
    search_wheel, SearchSettings, SearchStatus, SearchWorkspace, WarmStart, WheelContact,
};
use crate::error::{Error, Result};

/// Side of the track (seen in the running direction).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    Left,
    Right,
}

impl Side {
    /// Mirror sign: +1 right (profiles as defined), −1 left (mirrored).
    pub fn sign(self) -> f64 {
        match self {
            Side::Left => -1.0,
            Side::Right => 1.0,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Side::Left => "left",
            Side::Right => "right",
        }
    }
    pub const BOTH: [Side; 2] = [Side::Left, Side::Right];
}

/// Geometry of the track and the wheelset (SI).
#[derive(Debug, Clone)]
pub struct TrackSetup {
    /// Rail profile as installed (inclination applied), right-side convention.
    pub rail: Profile,
    /// Wheel profile, right-side convention.
    pub wheel: Profile,
    /// Track gauge [m] (1.435).
    pub gauge: f64,
    /// Depth below the rail top where the gauge is measured [m] (0.014).
    pub gauge_depth: f64,
    /// Flange-back (back-to-back) spacing [m] (1.360).
    pub flange_back: f64,
    /// Distance from the flange back to the wheel profile origin [m] (0.070 for S1002).
    pub profile_offset: f64,
    /// Nominal rolling radius [m] (0.460).
    pub r0: f64,
    /// Lateral distance from the track centre to each rail profile origin [m] (derived).
    pub rail_y: f64,
    /// Lateral distance from the wheelset centre to each wheel profile origin [m] (derived).
    pub wheel_y: f64,
}

impl TrackSetup {
    /// Place the profiles: the rail's gauge point (gauge face at `gauge_depth`) at ±gauge/2.
    pub fn new(
        rail: Profile,
        wheel: Profile,
        gauge: f64,
        gauge_depth: f64,
        flange_back: f64,
        profile_offset: f64,
        r0: f64,
    ) -> Result<Self> {
        let y_g = gauge_point(&rail, gauge_depth)?;
        let rail_y = 0.5 * gauge - y_g;
        let wheel_y = 0.5 * flange_back + profile_offset;
        for (v, what) in [
            (gauge, "gauge"),
            (flange_back, "flange-back spacing"),
            (r0, "rolling radius"),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::input(
                    "<geometry>",
                    what,
                    format!("expected a positive value, got {v}"),
                ));
            }
        }
        Ok(TrackSetup {
            rail,
            wheel,
            gauge,
            gauge_depth,
            flange_back,
            profile_offset,
            r0,
            rail_y,
            wheel_y,
        })
    }

    /// Pose of the wheel of `side` in its rail frame for a wheelset pose in the track frame:
    /// `y` lateral (towards the right rail), `z` vertical downwards of the axle centre relative to
    /// the rail tops, `roll` (right side down positive), `yaw` [rad]. The left side is mirrored.
    pub fn wheel_pose(&self, side: Side, y: f64, z: f64, roll: f64, yaw: f64) -> WheelPose {
        let s = side.sign();
        let (sr, cr) = roll.sin_cos();
        let cy = yaw.cos();
        WheelPose {
            y: s * y + self.wheel_y * cy * cr - self.rail_y,
            z: z + self.wheel_y * cy * sr * s,
            roll: s * roll,
            yaw: s * yaw,
            r0: self.r0,
        }
    }

    /// Lateral position in the track frame of a rail-frame lateral coordinate on `side`.
    pub fn track_y(&self, side: Side, y_rail: f64) -> f64 {
        side.sign() * (self.rail_y + y_rail)
    }
}

/// Lateral coordinate of the gauge face at `depth` below the crown (the gauge point).
pub fn gauge_point(rail: &Profile, depth: f64) -> Result<f64> {
    let (a, b) = rail.y_range();
    // Walk from the crown towards the gauge side to the first point at the gauge depth.
    let crown =
        (0..=2000)
            .map(|i| a + (b - a) * i as f64 / 2000.0)
            .fold((a, f64::INFINITY), |acc, y| {
                let z = rail.z(y);
                if z < acc.1 {
                    (y, z)
                } else {
                    acc
                }
            });
    let n = 20000;
    let mut prev = crown.0;
    for i in 1..=n {
        let y = crown.0 - (crown.0 - a) * i as f64 / n as f64;
        if rail.z(y) - crown.1 >= depth {
            // Bisection between prev and y.
            let (mut lo, mut hi) = (y, prev);
            for _ in 0..60 {
                let m = 0.5 * (lo + hi);
                if rail.z(m) - crown.1 >= depth {
                    lo = m
                } else {
                    hi = m
                }
            }
            return Ok(0.5 * (lo + hi));
        }
        prev = y;
    }
    Err(Error::input(
        &rail.name,
        "gauge",
        format!(
            "rail profile does not reach {:.1} mm below its crown on the gauge side",
            depth * 1e3
        ),
    ))
}

/// Tolerance of (A.6) on each wheel's penetration [m].
pub const EQUILIBRIUM_TOLERANCE: f64 = 1e-10;
/// Iteration limit of the equilibrium.
pub const MAX_EQUILIBRIUM_ITERATIONS: usize = 80;

/// Rigid equilibrium of the wheelset at one lateral position and yaw.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Equilibrium {
    /// Lateral displacement [m] and yaw [rad] (inputs).
    pub y: f64,
    pub yaw: f64,
    /// Vertical position of the axle centre (downwards) [m] and roll [rad].
    pub z: f64,
    pub roll: f64,
    /// Contact of the left and right wheels.
    pub left: WheelContact,
    pub right: WheelContact,
    /// Outer iterations used.
    pub iterations: usize,
}

impl Equilibrium {
    pub fn wheel(&self, side: Side) -> &WheelContact {
        match side {
            Side::Left => &self.left,
            Side::Right => &self.right,
        }
    }
}

/// Find z and roll such that the deepest point of each wheel has penetration `target` [m]
/// (0 for rigid contact), starting from `start` = (z, roll, left warm start, right warm start).
/// A start from a neighbour's solution that fails (wrong branch near a jump) is retried cold.
pub fn equilibrium(
    setup: &TrackSetup,
    y: f64,
    yaw: f64,
    target: f64,
    start: Option<(f64, f64, WarmStart, WarmStart)>,
    set: &SearchSettings,
    ws: &mut SearchWorkspace,
) -> Result<Equilibrium> {
    match equilibrium_from(setup, y, yaw, target, start, set, ws) {
        Err(_) if start.is_some() => equilibrium_from(setup, y, yaw, target, None, set, ws),
        r => r,
    }
}

fn equilibrium_from(
    setup: &TrackSetup,
    y: f64,
    yaw: f64,
    target: f64,
    start: Option<(f64, f64, WarmStart, WarmStart)>,
    set: &SearchSettings,
    ws: &mut SearchWorkspace,
) -> Result<Equilibrium> {
    let (mut z, mut roll, mut wl, mut wr) =
        start.unwrap_or((-setup.r0, 0.0, WarmStart::default(), WarmStart::default()));
    let fail = |msg: String| {
        Error::numerical(
            f64::NAN,
            format!(
                "wheelset y = {:.3} mm, yaw = {:.2} mrad",
                y * 1e3,
                yaw * 1e3
            ),
            msg,
        )
    };
    // Damping halves whenever the residual grows and recovers while it shrinks (the deepest point may switch between tread
    // and flange near a jump, where plain Newton on the max of two functions can cycle).
    let (mut damping, mut last) = (1.0f64, f64::INFINITY);
    for it in 1..=MAX_EQUILIBRIUM_ITERATIONS {
        let mut rows = [[0.0; 3]; 2];
        let mut res = [WheelContact {
            tread: None,
            tread_second: None,
            tread_second_share: 1.0,
            flange: None,
            status: SearchStatus::NoContact,
        }; 2];
        for (k, side) in Side::BOTH.into_iter().enumerate() {
            let pose = setup.wheel_pose(side, y, z, roll, yaw);
            let warm = if k == 0 { &wl } else { &wr };
            let c = search_wheel(&setup.rail, &setup.wheel, &pose, warm, set, ws);
            let Some(p) = c.deepest().copied() else {
                return Err(fail(format!(
                    "{} wheel: no potential contact point ({:?})",
                    side.name(),
                    c.status
                )));
            };
            // dδ/dz = cos γ; dδ/dφ_side = ((y_w − y_c) + f_r'(z_w − z_c))·cos γ, about the axle centre.
            let cg = p.contact_angle.cos();
            let slope = -p.contact_angle.tan();
            let (yc, zc) = (side.sign() * y - setup.rail_y, z);
            let arm = ((p.y_wheel - yc) + slope * (p.z_wheel - zc)) * cg;
            rows[k] = [cg, side.sign() * arm, p.penetration - target];
            res[k] = c;
        }
        wl = res[0].warm_start();
        wr = res[1].warm_start();
        let norm = rows[0][2].abs() + rows[1][2].abs();
        let done = rows.iter().all(|r| r[2].abs() < EQUILIBRIUM_TOLERANCE);
        if done {
            return Ok(Equilibrium {
                y,
                yaw,
                z,
                roll,
                left: res[0],
                right: res[1],
                iterations: it,
            });
        }
        let det = rows[0][0] * rows[1][1] - rows[0][1] * rows[1][0];
        if !det.is_finite() || det.abs() < 1e-14 {
            return Err(fail(
                "singular contact equilibrium (both contacts on the same lever arm)".into(),
            ));
        }
        let dz = -(rows[0][2] * rows[1][1] - rows[1][2] * rows[0][1]) / det;
        let dphi = -(rows[0][0] * rows[1][2] - rows[1][0] * rows[0][2]) / det;
        damping = if norm >= last {
            (damping * 0.5).max(1.0 / 64.0)
        } else {
            (damping * 2.0).min(1.0)
        };
        last = norm;
        z += damping * dz.clamp(-2e-3, 2e-3);
        roll += damping * dphi.clamp(-2e-3, 2e-3);
    }
    Err(fail(format!(
        "rigid contact equilibrium (A.6) not reached in {MAX_EQUILIBRIUM_ITERATIONS} iterations"
    )))
}

/// One wheel lowered onto its rail with the wheelset roll neglected (each wheel on its own, the
/// model of simple conicity tools and of the EN 15302 Annex E reference Δr tables): the axle
/// height z is adjusted until the deepest point just touches (penetration `target`).
pub fn wheel_on_rail(
    setup: &TrackSetup,
    side: Side,
    y: f64,
    yaw: f64,
    target: f64,
    set: &SearchSettings,
    ws: &mut SearchWorkspace,
) -> Result<WheelContact> {
    let mut z = -setup.r0;
    let mut warm = WarmStart::default();
    for _ in 0..MAX_EQUILIBRIUM_ITERATIONS {
        let c = search_wheel(
            &setup.rail,
            &setup.wheel,
            &setup.wheel_pose(side, y, z, 0.0, yaw),
            &warm,
            set,
            ws,
        );
        let Some(p) = c.deepest().copied() else { break };
        if (p.penetration - target).abs() < EQUILIBRIUM_TOLERANCE {
            return Ok(c);
        }
        // dδ/dz = cos γ.
        z -= ((p.penetration - target) / p.contact_angle.cos()).clamp(-2e-3, 2e-3);
        warm = c.warm_start();
    }
    Err(Error::numerical(
        f64::NAN,
        format!("{} wheel at y = {:.3} mm", side.name(), y * 1e3),
        "wheel could not be lowered onto the rail",
    ))
}
