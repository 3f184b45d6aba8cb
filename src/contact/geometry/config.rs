//! Scenario section of the contact geometry (`[contact.geometry]`, wired in by the scenario
//! module). Lengths in millimetres here because they are user input at the edge (names say so).

use super::builtin;
use super::incline::incline_points;
use super::profile::{Profile, ProfileKind};
use super::reader::{read_profile, ReadOptions};
use super::search::SearchSettings;
use super::wheelset::TrackSetup;
use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// How the contact points are obtained: by the dynamics (`[solver] contact_search`, where the
/// scenario module names it `ContactSearch`) and by a sweep (`railsafe geometry --mode`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SearchMode {
    /// Online search (§4.3.2: convex Newton + concave search) at every evaluation of the law: up
    /// to three contact points per wheel (tread, a second tread lobe, flange), each with its own
    /// penetration, contact angle, rolling radius and Hertz constants from its local curvatures;
    /// warm-started from the previous step, the flange jump predicted by the lookup table. Slower
    /// (see `src/validate/rtri.rs` for measured ratios).
    Online,
    /// Interpolated rigid-wheelset lookup table (Appendix A), built once per run (fast): one
    /// contact point per wheel, fixed Hertz curvatures (`[solver] rail_crown_radius_m`, wheel
    /// radius); contact angle and rolling radius averaged over the interpenetration at the static
    /// elastic approach (`[solver] table_elastic_approach_m`).
    Table,
}

/// Contact geometry set-up. Defaults: the Manchester benchmark (S1002 on UIC60 1:40, gauge 1435
/// mm at 14 mm depth, flange-back 1360 mm, profile origin 70 mm from the flange back); the nominal
/// rolling radius is the vehicle's wheel radius in the dynamics and [`DEFAULT_R0_MM`] elsewhere.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ContactGeometryConfig {
    /// Wheel profile: built-in name (`s1002`, `cone40`, `cone20`, `shinkansen`) or a file path
    /// (`.prw`, or two columns `y z` in mm). Default `s1002`.
    pub wheel: String,
    /// Rail profile: built-in name (`uic60` = `60e1`) or a file path (`.prr`, or two columns).
    /// Default `uic60`.
    pub rail: String,
    /// Rail inclination as the denominator n of 1:n (40 → 1:40; 0 = vertical rail). Applied to
    /// built-in rails, and to file rails only when `rail_file_inclined` is false. Default 40.
    pub inclination: f64,
    /// True when a rail file is already in its installed (inclined) position, as
    /// `MBench_UIC60_v3.prr`. Default true.
    pub rail_file_inclined: bool,
    /// Track gauge [mm]. Default 1435.
    pub gauge_mm: f64,
    /// Depth below the rail top where the gauge is measured [mm]. Default 14.
    pub gauge_depth_mm: f64,
    /// Flange-back (back-to-back) spacing [mm]. Default 1360.
    pub flange_back_mm: f64,
    /// Distance from the flange back to the wheel profile origin [mm]. Default 70 (S1002).
    pub profile_offset_mm: f64,
    /// Nominal rolling radius [mm]. Default: none, i.e. the vehicle's wheel radius in the dynamics
    /// (`run`, `study`, `validate`; a value that differs from it is refused) and
    /// [`DEFAULT_R0_MM`] for a standalone wheelset.
    pub r0_mm: Option<f64>,
    /// Contact search mode of a standalone sweep (`railsafe geometry`). The dynamics takes its mode
    /// from `[solver] contact_search` (default table); in a scenario this key may only repeat it
    /// (a different value is refused, naming both keys). Default: none (sweeps search online).
    pub mode: Option<SearchMode>,
}

impl Default for ContactGeometryConfig {
    fn default() -> Self {
        ContactGeometryConfig {
            wheel: "s1002".into(),
            rail: "uic60".into(),
            inclination: 40.0,
            rail_file_inclined: true,
            gauge_mm: 1435.0,
            gauge_depth_mm: 14.0,
            flange_back_mm: 1360.0,
            profile_offset_mm: 70.0,
            r0_mm: None,
            mode: None,
        }
    }
}

/// Nominal rolling radius of a standalone wheelset (the Manchester benchmark) [mm].
pub const DEFAULT_R0_MM: f64 = 460.0;

impl ContactGeometryConfig {
    /// This geometry for a vehicle whose wheels have the nominal radius `wheel_radius` [m]: the
    /// contact table and the online search then use that radius (rolling radii, spin creepage).
    /// An `r0_mm` given in the scenario that differs from it by more than 0.5 mm is refused,
    /// naming `file`.
    pub fn for_wheel_radius(&self, wheel_radius: f64, file: &str) -> Result<Self> {
        let r_mm = wheel_radius * 1e3;
        if let Some(r0) = self.r0_mm {
            if !((r0 - r_mm).abs() <= 0.5) {
                return Err(Error::input(
                    file,
                    "contact.geometry.r0_mm",
                    format!(
                        "got {r0} mm, but the vehicle's wheels have a nominal radius of {r_mm:.1} mm: \
                         leave the key out (the dynamics use the vehicle's) or give that value"
                    ),
                ));
            }
        }
        Ok(Self {
            r0_mm: Some(r_mm),
            ..self.clone()
        })
    }

    /// tan of the rail inclination (0 for `inclination` = 0).
    pub fn tan_cant(&self) -> Result<f64> {
        let n = self.inclination;
        if !n.is_finite() || (n != 0.0 && n < 10.0) {
            return Err(Error::input(
                "<geometry>",
                "inclination",
                format!("expected 0 or n ≥ 10 for a 1:n inclination, got {n}"),
            ));
        }
        Ok(if n == 0.0 { 0.0 } else { 1.0 / n })
    }

    /// Load both profiles and place them.
    pub fn setup(&self) -> Result<TrackSetup> {
        let tan = self.tan_cant()?;
        let wheel = load(&self.wheel, ProfileKind::Wheel, tan, true)?;
        let rail = load(&self.rail, ProfileKind::Rail, tan, self.rail_file_inclined)?;
        TrackSetup::new(
            rail,
            wheel,
            self.gauge_mm * 1e-3,
            self.gauge_depth_mm * 1e-3,
            self.flange_back_mm * 1e-3,
            self.profile_offset_mm * 1e-3,
            self.r0_mm.unwrap_or(DEFAULT_R0_MM) * 1e-3,
        )
    }

    /// Rigid-wheelset lookup table of this geometry for y ∈ [−half_range, half_range] [m] with
    /// step `step` [m], no yaw (Appendix A).
    pub fn table(&self, half_range: f64, step: f64) -> Result<super::table::ContactTable> {
        self.table_elastic(half_range, step, 0.0)
    }

    /// [`Self::table`] with contact angles and rolling radii averaged over the interpenetration
    /// at the elastic approach `approach` [m] ([`super::table::ContactTable::build_elastic`]).
    pub fn table_elastic(
        &self,
        half_range: f64,
        step: f64,
        approach: f64,
    ) -> Result<super::table::ContactTable> {
        super::table::ContactTable::build_elastic(
            &self.setup()?,
            (-half_range, half_range),
            step,
            &self.search_settings(),
            approach,
        )
    }

    /// Search settings (defaults; exposed for later tuning).
    pub fn search_settings(&self) -> SearchSettings {
        SearchSettings::default()
    }
}

/// A built-in profile by name, else a file. File rails are inclined here unless `inclined`.
pub fn load(spec: &str, kind: ProfileKind, tan_cant: f64, inclined: bool) -> Result<Profile> {
    let builtin = match kind {
        ProfileKind::Wheel => builtin::wheel(spec),
        ProfileKind::Rail => builtin::rail(spec, tan_cant),
    };
    if let Some(p) = builtin {
        return p;
    }
    let path = Path::new(spec);
    if !path.exists() {
        let names = match kind {
            ProfileKind::Wheel => builtin::WHEEL_NAMES,
            ProfileKind::Rail => builtin::RAIL_NAMES,
        };
        return Err(Error::input(
            spec,
            "",
            format!(
                "neither a built-in profile ({}) nor an existing file",
                names.join(", ")
            ),
        ));
    }
    let p = read_profile(path, kind, ReadOptions::default())?;
    if kind == ProfileKind::Rail && !inclined && tan_cant != 0.0 {
        return incline(&p, tan_cant);
    }
    Ok(p)
}

/// Rotate a rail profile by its inclination (crown towards −y) and re-reference it to its highest point.
pub fn incline(p: &Profile, tan_cant: f64) -> Result<Profile> {
    let pts: Vec<(f64, f64)> = p.points().collect();
    let (y, z) = incline_points(&pts, tan_cant).into_iter().unzip();
    Profile::from_points(&p.name, p.kind, y, z)
}
