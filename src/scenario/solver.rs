//! The `[solver]` section of a scenario: time integration, Newton iterations, contact search and
//! output of `railsafe run` (the direct method, thesis §4.6, §6.7.1).

use serde::{Deserialize, Serialize};

/// How the wheel–rail contact geometry is evaluated during the time integration (the contact
/// geometry's search mode, one enum for the dynamics and the sweeps).
pub use crate::contact::geometry::SearchMode as ContactSearch;

/// Velocity tangent of the creep forces in the Newton matrix of a step (`[solver] creep_tangent`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum CreepTangent {
    /// The creep model's own Jacobian ∂F/∂(ξ, η, φ) (`CreepModel::jacobian`) chained with the
    /// creepages' velocity derivatives: the consistent tangent, so Newton converges quadratically
    /// also where the creep forces saturate (default).
    #[default]
    Consistent,
    /// Kalker's linear-theory damping at the current normal force, as the thesis keeps it
    /// (§4.6.1.3): a modified Newton method that converges linearly once the creep saturates.
    Linear,
}

/// What the train runs on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TrackKind {
    /// The FE viaduct of `[structure]` with its track on both embankments; rigid rails beyond.
    Viaduct,
    /// Rigid rails everywhere, no structure (test rigs, hunting, rest checks).
    Rigid,
}

/// Largest accepted `[solver] max_cutbacks`: Δt/2^20 is 4 ns at the default 4 ms. A step that
/// still fails there does not fail for its size, and each further halving can double the work of
/// a failing step (two sub-steps per level), so a larger value only delays the report.
pub const MAX_CUTBACKS_LIMIT: usize = 20;

/// Solver settings. Every field has a default (the thesis' values of §6.7.1 where it gives them).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SolverConfig {
    /// Time step Δt [s]; default 0.004 (§6.7.1).
    pub dt: f64,
    /// HHT α ∈ [−1/3, 0]; default −0.1.
    pub alpha: f64,
    /// Newmark β; default 0.3025.
    pub beta: f64,
    /// Newmark γ; default 0.6.
    pub gamma: f64,
    /// Newton convergence tolerance on the condensed residual, expressed as a displacement [m]
    /// (flexibility form of eq. 4.90: ‖Z ψ‖∞ ≤ tolerance); default 1e-10 m.
    pub newton_tolerance_m: f64,
    /// Maximum Newton iterations per step before the step is halved; default 30.
    pub max_iterations: usize,
    /// How many times a failing step may be halved (down to Δt/2^n); default 10. Why 10: in
    /// online contact mode a flange climb under earthquake on the alert track can need Newton on
    /// sub-steps below Δt/16; with 4 halvings 9 of 40 earthquake runs of the 300/350 km/h ×
    /// T = 225/310 y × 5 offsets × 2 tracks grid failed, with 10 one did (the other runs, which
    /// never needed a fifth halving, are identical bit for bit). A level is factorised only when a
    /// step first needs it.
    /// At most [`MAX_CUTBACKS_LIMIT`].
    pub max_cutbacks: usize,
    /// Track model: "viaduct" (default) or "rigid".
    pub track: TrackKind,
    /// Simulated duration [s]; default none = until the trailing wheelset has run `run_out_m` past
    /// the viaduct (needed for a train at rest).
    pub duration_s: Option<f64>,
    /// Contact-search mode of the time integration: "table" (default, lookup-table
    /// interpolation) or "online" (contact search at each Newton iteration, up to three points per
    /// wheel); see [`ContactSearch`].
    pub contact_search: ContactSearch,
    /// Velocity tangent of the creep forces in the Newton matrix: "consistent" (default, the creep
    /// model's Jacobian) or "linear" (Kalker's linear-theory damping, thesis §4.6.1.3); see
    /// [`CreepTangent`]. Converged results agree within the Newton tolerance.
    pub creep_tangent: CreepTangent,
    /// Lateral half-range of the contact lookup table [m]; default 0.012 (beyond flange contact).
    pub table_half_range_m: f64,
    /// Lateral step of the contact lookup table [m]; default 0.0001.
    pub table_step_m: f64,
    /// Elastic approach of the contact lookup table [m]: each row's contact angle and rolling
    /// radius are averaged over the interpenetration of the wheel lowered by this much from its
    /// rigid pose (`contact::geometry::interpenetration`), so that the load passes between
    /// separate lobes of the profiles (tread and flange root) instead of jumping with the rigid
    /// point; 0 = the rigid table of Appendix A. Default (key absent): the Hertz approach of the
    /// car's static wheel load with the table's Hertz constants (0.071 mm for the default car).
    pub table_elastic_approach_m: Option<f64>,
    /// Output every `output_every` steps to `timeseries.csv`; default 1.
    pub output_every: usize,
    /// Distance [m] of the leading wheelset before the viaduct's first abutment at the start of a
    /// run without earthquake (and the smallest one with it); default 8 (one car then starts with
    /// all wheelsets on the modelled embankment track: a wheelset running from the rigid rails onto
    /// the free end of the modelled rail gets an artificial impact).
    pub lead_in_m: f64,
    /// Distance [m] the trailing wheelset runs past the last abutment before the run ends; default 5
    /// (the leading wheelset of one car is then still on the modelled track).
    pub run_out_m: f64,
    /// Half-width [m] of the window along the track in which the structure's dynamic flexibility
    /// between rail DOFs is kept (pairs of rail points further apart are decoupled in the Newton
    /// matrix; the displacement update is always exact). Default 30.
    pub flexibility_window_m: f64,
    /// Height of the rail head (contact point) above the rail node [m]; lever arm of the rail roll;
    /// default 0.172 (UIC60).
    pub rail_head_height_m: f64,
    /// Rolling radius of curvature of the rail head in the lateral direction [m] used with the wheel
    /// radius for the Hertz constants of the table mode; default 0.3 (UIC60 crown).
    pub rail_crown_radius_m: f64,
}

impl Default for SolverConfig {
    fn default() -> Self {
        Self {
            dt: 0.004,
            alpha: -0.1,
            beta: 0.3025,
            gamma: 0.6,
            newton_tolerance_m: 1e-10,
            max_iterations: 30,
            max_cutbacks: 10,
            track: TrackKind::Viaduct,
            duration_s: None,
            contact_search: ContactSearch::Table,
            creep_tangent: CreepTangent::Consistent,
            table_half_range_m: 0.012,
            table_step_m: 1e-4,
            table_elastic_approach_m: None,
            output_every: 1,
            lead_in_m: 8.0,
            run_out_m: 5.0,
            flexibility_window_m: 30.0,
            rail_head_height_m: 0.172,
            rail_crown_radius_m: 0.3,
        }
    }
}

impl SolverConfig {
    /// Checks the values (input errors name `solver.<key>`).
    pub fn validate(&self, file: &str) -> crate::Result<()> {
        let bad = |k: &str, m: String| Err(crate::Error::input(file, format!("solver.{k}"), m));
        let pos = [
            ("dt", self.dt),
            ("newton_tolerance_m", self.newton_tolerance_m),
            ("table_half_range_m", self.table_half_range_m),
            ("table_step_m", self.table_step_m),
            ("flexibility_window_m", self.flexibility_window_m),
            ("rail_crown_radius_m", self.rail_crown_radius_m),
        ];
        for (k, v) in pos {
            if !(v.is_finite() && v > 0.0) {
                return bad(k, format!("{v}: expected a positive number"));
            }
        }
        for (k, v) in [
            ("lead_in_m", self.lead_in_m),
            ("run_out_m", self.run_out_m),
            ("rail_head_height_m", self.rail_head_height_m),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return bad(k, format!("{v}: expected a number ≥ 0"));
            }
        }
        if let Some(a) = self.table_elastic_approach_m {
            if !(a.is_finite() && a >= 0.0) {
                return bad(
                    "table_elastic_approach_m",
                    format!("{a}: expected an approach ≥ 0 m (0 = rigid table)"),
                );
            }
        }
        if let Some(d) = self.duration_s {
            if !(d.is_finite() && d > 0.0) {
                return bad("duration_s", format!("{d}: expected a positive duration"));
            }
        }
        for (k, v) in [
            ("output_every", self.output_every),
            ("max_iterations", self.max_iterations),
        ] {
            if v == 0 {
                return bad(k, format!("{v}: expected an integer ≥ 1"));
            }
        }
        if self.max_cutbacks > MAX_CUTBACKS_LIMIT {
            return bad(
                "max_cutbacks",
                format!(
                    "{}: expected at most {MAX_CUTBACKS_LIMIT} halvings (Δt/2^{MAX_CUTBACKS_LIMIT})",
                    self.max_cutbacks
                ),
            );
        }
        self.hht().validate().map_err(|e| match e {
            crate::Error::Input { message, .. } => crate::Error::input(file, "solver", message),
            e => e,
        })
    }

    /// The HHT-α parameters.
    pub fn hht(&self) -> crate::dynamics::hht::HhtParams {
        crate::dynamics::hht::HhtParams {
            alpha: self.alpha,
            beta: self.beta,
            gamma: self.gamma,
            dt: self.dt,
        }
    }
}
