//! Contact lookup table of a rigid wheelset on rigid rails (thesis Appendix A): one contact point
//! per wheel, vertical displacement and roll from the rigid equilibrium (A.6–A.8), stored against
//! the lateral displacement and optionally the yaw angle (Figs. A.5–A.7).
//!
//! Memory layout (for the GPU ensemble engine): one flat row-major array `data` of
//! `n_yaw × n_y` rows of [`FIELDS`] values; row index `iyaw·n_y + iy`, value index
//! `row·FIELDS + field`, fields in the order of [`Field`]. Grid: y_i = y0 + i·dy,
//! ψ_j = yaw0 + j·dyaw (n_yaw = 1 without yaw). SI units (m, rad). Interpolation is linear in y
//! and in ψ; [`ContactTable::data_f32`] gives the same layout in f32.
//!
//! [`ContactTable::build_elastic`] keeps the rigid rows but replaces each wheel's contact angle
//! and rolling radius by their average over the interpenetration at an elastic approach
//! ([`super::interpenetration`]), which removes the rigid point's jumps between separate lobes.

use super::interpenetration::interpenetration_average;
use super::pose::PoseTrig;
use super::profile::{Profile, WheelPart};
use super::search::{SearchSettings, SearchWorkspace, WarmStart};
use super::wheelset::{equilibrium, Side, TrackSetup};
use crate::error::{Error, Result};

/// Columns of a table row.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(usize)]
pub enum Field {
    /// Vertical displacement of the axle centre, positive up, relative to the centred wheelset [m].
    Rise = 0,
    /// Wheelset roll [rad] (right side down positive).
    Roll,
    /// Left wheel: rail surface parameter s_r [m] (left profile frame, mirrored).
    LeftSr,
    /// Left wheel: wheel surface parameter s_w [m].
    LeftSw,
    /// Left contact angle [rad].
    LeftAngle,
    /// Left rolling radius [m].
    LeftRadius,
    RightSr,
    RightSw,
    RightAngle,
    RightRadius,
}

/// Number of values per row.
pub const FIELDS: usize = 10;

/// A jump of one wheel's contact point between two rows of a [`ContactTable`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactJump {
    /// Lateral displacement midway between the two rows [m].
    pub y: f64,
    /// The wheel whose contact point jumps.
    pub side: Side,
    /// Its contact angle in the row nearer to y = 0 and in the row beyond [rad].
    pub angles: (f64, f64),
}

/// A contact lookup table.
#[derive(Debug, Clone)]
pub struct ContactTable {
    /// First lateral displacement [m], step [m], count.
    pub y0: f64,
    pub dy: f64,
    pub n_y: usize,
    /// First yaw [rad], step [rad], count (1 when the table has no yaw).
    pub yaw0: f64,
    pub dyaw: f64,
    pub n_yaw: usize,
    /// Row-major values, see the module documentation.
    pub data: Vec<f64>,
}

impl ContactTable {
    /// Build the table for y ∈ [y_min, y_max] with step dy and the given yaw values (uniform).
    /// Each yaw line is swept outwards from the lateral position nearest to 0 so that every
    /// point starts from its neighbour's solution.
    pub fn build(
        setup: &TrackSetup,
        y_min: f64,
        y_max: f64,
        dy: f64,
        yaws: &[f64],
        set: &SearchSettings,
    ) -> Result<Self> {
        Self::build_rows(setup, (y_min, y_max, dy), yaws, set, 0.0)
    }

    /// The zero-yaw table of [`ContactTable::build`] for y ∈ [y_min, y_max] with step dy, each
    /// wheel's contact angle and rolling radius averaged over the interpenetration of the wheel
    /// lowered by `approach` [m] from the rigid pose ([`interpenetration_average`]); `approach` =
    /// 0 gives the rigid table.
    pub fn build_elastic(
        setup: &TrackSetup,
        (y_min, y_max): (f64, f64),
        dy: f64,
        set: &SearchSettings,
        approach: f64,
    ) -> Result<Self> {
        Self::build_rows(setup, (y_min, y_max, dy), &[], set, approach)
    }

    /// Rows on the lateral grid `(y_min, y_max, dy)` and the yaw values `yaws` at the elastic
    /// `approach` (0: rigid).
    fn build_rows(
        setup: &TrackSetup,
        (y_min, y_max, dy): (f64, f64, f64),
        yaws: &[f64],
        set: &SearchSettings,
        approach: f64,
    ) -> Result<Self> {
        if !(dy > 0.0 && y_max >= y_min && y_min.is_finite() && y_max.is_finite()) {
            return Err(Error::input(
                "<table>",
                "y range",
                "expected y_min ≤ y_max and a positive step",
            ));
        }
        let n_y = ((y_max - y_min) / dy + 1e-6).floor() as usize + 1;
        let yaws = if yaws.is_empty() { &[0.0][..] } else { yaws };
        let dyaw = if yaws.len() > 1 {
            yaws[1] - yaws[0]
        } else {
            0.0
        };
        let mut data = vec![0.0; n_y * yaws.len() * FIELDS];
        let mut ws = SearchWorkspace::default();
        let centred = equilibrium(setup, 0.0, 0.0, 0.0, None, set, &mut ws)?;
        let i0 = ((-y_min / dy).round().max(0.0) as usize).min(n_y - 1);
        for (j, &yaw) in yaws.iter().enumerate() {
            for dir in [1i64, -1] {
                let mut start = Some((
                    centred.z,
                    centred.roll,
                    centred.left.warm_start(),
                    centred.right.warm_start(),
                ));
                let mut i = i0 as i64 + if dir < 0 { -1 } else { 0 };
                while i >= 0 && (i as usize) < n_y {
                    let y = y_min + dy * i as f64;
                    let e = equilibrium(setup, y, yaw, 0.0, start, set, &mut ws)?;
                    start = Some((e.z, e.roll, e.left.warm_start(), e.right.warm_start()));
                    let row = &mut data[(j * n_y + i as usize) * FIELDS..][..FIELDS];
                    row[Field::Rise as usize] = centred.z - e.z;
                    row[Field::Roll as usize] = e.roll;
                    for (k, side) in Side::BOTH.into_iter().enumerate() {
                        let p = e.wheel(side).deepest().copied().ok_or_else(|| {
                            Error::numerical(
                                f64::NAN,
                                format!("table y = {:.3} mm", y * 1e3),
                                "no contact point",
                            )
                        })?;
                        let base = 2 + 4 * k;
                        row[base] = p.s_rail;
                        row[base + 1] = p.s_wheel;
                        row[base + 2] = p.contact_angle;
                        row[base + 3] = p.rolling_radius;
                        let pose = PoseTrig::new(&setup.wheel_pose(side, y, e.z, e.roll, yaw));
                        if let Some((angle, radius)) =
                            interpenetration_average(&setup.rail, &setup.wheel, &pose, approach)
                        {
                            row[base + 2] = angle;
                            row[base + 3] = radius;
                        }
                    }
                    i += dir;
                }
            }
        }
        Ok(ContactTable {
            y0: y_min,
            dy,
            n_y,
            yaw0: yaws[0],
            dyaw,
            n_yaw: yaws.len(),
            data,
        })
    }

    /// One stored row.
    pub fn row(&self, iyaw: usize, iy: usize) -> &[f64] {
        &self.data[(iyaw * self.n_y + iy) * FIELDS..][..FIELDS]
    }

    /// Lateral displacement of grid index `i` [m].
    pub fn y_at(&self, i: usize) -> f64 {
        self.y0 + self.dy * i as f64
    }

    /// Linear interpolation at (y, yaw), clamped to the grid; writes all fields into `out`.
    #[inline]
    pub fn interpolate(&self, y: f64, yaw: f64, out: &mut [f64; FIELDS]) {
        let (iy, ty) = cell(y, self.y0, self.dy, self.n_y);
        if self.n_yaw == 1 {
            let (r0, r1) = (self.row(0, iy), self.row(0, (iy + 1).min(self.n_y - 1)));
            for f in 0..FIELDS {
                out[f] = r0[f] + ty * (r1[f] - r0[f]);
            }
            return;
        }
        let (ij, tj) = cell(yaw, self.yaw0, self.dyaw, self.n_yaw);
        let r00 = self.row(ij, iy);
        let r01 = self.row(ij, (iy + 1).min(self.n_y - 1));
        let j1 = (ij + 1).min(self.n_yaw - 1);
        let r10 = self.row(j1, iy);
        let r11 = self.row(j1, (iy + 1).min(self.n_y - 1));
        for f in 0..FIELDS {
            let a = r00[f] + ty * (r01[f] - r00[f]);
            let b = r10[f] + ty * (r11[f] - r10[f]);
            out[f] = a + tj * (b - a);
        }
    }

    /// Warm starts of the online search of both wheels (left, right) at (y, yaw) predicted by the
    /// table (thesis §4.3.2.1, `from_table` set): the nearest grid row's (s_r, s_w) for the tread,
    /// and for the flange the nearest row within ±`margin` [m] of y with flange contact on that
    /// wheel (none: the flange is not searched). `wheel` is the table's wheel profile.
    pub fn warm_starts(&self, wheel: &Profile, y: f64, yaw: f64, margin: f64) -> [WarmStart; 2] {
        let near = |v: f64, v0: f64, dv: f64, n: usize| {
            if n < 2 || dv <= 0.0 {
                0
            } else {
                (((v - v0) / dv).round().max(0.0) as usize).min(n - 1)
            }
        };
        let iy = near(y, self.y0, self.dy, self.n_y);
        let j = near(yaw, self.yaw0, self.dyaw, self.n_yaw);
        let lo = near(y - margin, self.y0, self.dy, self.n_y);
        let hi = near(y + margin, self.y0, self.dy, self.n_y);
        let mut out = [WarmStart::default(); 2];
        for (k, w) in out.iter_mut().enumerate() {
            let (fsr, fsw) = (2 + 4 * k, 3 + 4 * k);
            let at = |i: usize| {
                let r = self.row(j, i);
                (r[fsr], r[fsw])
            };
            let flange = |i: &usize| wheel.part_of(at(*i).1) == WheelPart::Flange;
            if !flange(&iy) {
                w.tread = Some(at(iy));
            }
            w.flange = (lo..=hi)
                .filter(flange)
                .min_by_key(|i| i.abs_diff(iy))
                .map(at);
            w.from_table = true;
        }
        out
    }

    /// The jumps of the contact points across the profiles on the zero-yaw line (the flange jumps
    /// of §4.3.2.3, and jumps on the tread or onto the tread/flange transition zone): every pair
    /// of neighbouring rows where a wheel's rail surface parameter changes by more than `jump_m`,
    /// in the order of y.
    pub fn contact_jumps(&self, jump_m: f64) -> Vec<ContactJump> {
        let j = (0..self.n_yaw)
            .min_by(|&a, &b| {
                let y = |k: usize| (self.yaw0 + self.dyaw * k as f64).abs();
                y(a).total_cmp(&y(b))
            })
            .unwrap_or(0);
        let mut out = Vec::new();
        for i in 0..self.n_y.saturating_sub(1) {
            let (r0, r1) = (self.row(j, i), self.row(j, i + 1));
            for (side, sr, angle) in [
                (Side::Left, Field::LeftSr, Field::LeftAngle),
                (Side::Right, Field::RightSr, Field::RightAngle),
            ] {
                let (sr, angle) = (sr as usize, angle as usize);
                if (r1[sr] - r0[sr]).abs() > jump_m {
                    let y = 0.5 * (self.y_at(i) + self.y_at(i + 1));
                    let (inner, outer) = if y < 0.0 { (r1, r0) } else { (r0, r1) };
                    out.push(ContactJump {
                        y,
                        side,
                        angles: (inner[angle], outer[angle]),
                    });
                }
            }
        }
        out
    }

    /// The table values in f32, same layout (for GPU buffers).
    pub fn data_f32(&self) -> Vec<f32> {
        self.data.iter().map(|&v| v as f32).collect()
    }
}

/// Cell index and fraction of `v` on a uniform grid, clamped.
#[inline]
fn cell(v: f64, v0: f64, dv: f64, n: usize) -> (usize, f64) {
    if n < 2 || dv <= 0.0 {
        return (0, 0.0);
    }
    let u = ((v - v0) / dv).clamp(0.0, (n - 1) as f64);
    let i = (u.floor() as usize).min(n - 2);
    (i, u - i as f64)
}
