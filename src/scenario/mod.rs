//! The TOML scenario format.
//!
//! A scenario file has optional top-level sections; an empty file is the default scenario (the
//! idealised Alverca viaduct of thesis §6.2 crossed by the Shinkansen-like train of §6.5):
//! * `[structure]` ([`Structure`]): viaduct layout, deck, bearings, piers, track, damping;
//! * `[train]` ([`Train`]): built-in car, number of cars, coupling, data overrides;
//! * `[contact]` ([`crate::contact::config::ContactConfig`]): wheel/rail profiles and creep model;
//! * `[excitation]` ([`crate::excitation::config::ExcitationConfig`]): irregularities, earthquake;
//! * `[safety]` ([`crate::safety::SafetyConfig`]): derailment-criteria limits and rules;
//! * `[study]` ([`crate::study::StudyConfig`]): the grid of a running-safety study.
//!
//! Later issues add `[solver]` and `[study]` as new optional fields of
//! [`Scenario`], so existing files stay valid. Unknown keys are rejected (`deny_unknown_fields`).
//! Every error names the file, the line/column and key path, and the expected form (exit code 2).

pub mod check;
pub mod locate;
pub mod solver;
pub mod structure;
pub mod train;
pub mod validate;

pub use structure::Structure;
pub use train::Train;

use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Text of the default scenario, compiled into the binary.
pub const DEFAULT_SCENARIO_TOML: &str = include_str!("../../scenarios/alverca-shinkansen.toml");

/// Name used in messages for the compiled-in default scenario.
pub const DEFAULT_SCENARIO_NAME: &str = "<builtin>/alverca-shinkansen.toml";

/// A whole scenario. All sections optional, defaults = the thesis case.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct Scenario {
    /// The structure (`[structure]`).
    pub structure: Structure,
    /// The train (`[train]`).
    pub train: Train,
    /// Wheel–rail contact (`[contact]`): geometry and creep model.
    pub contact: crate::contact::config::ContactConfig,
    /// Track irregularities and seismic input (`[excitation]`).
    pub excitation: crate::excitation::config::ExcitationConfig,
    /// Running-safety limits and evaluation rules (`[safety]`, see
    /// [`crate::safety::config`]); default the thesis preset (Table 3.1, raw signals).
    pub safety: crate::safety::SafetyConfig,
    /// Scenario study grid (`[study]`, see [`crate::study::config`]); default the quick preset.
    pub study: crate::study::StudyConfig,
    /// Monte Carlo ensemble grid, intensity measure and parameter uncertainty (`[ensemble]`,
    /// [`crate::ensemble::config::EnsembleConfig`]).
    pub ensemble: crate::ensemble::config::EnsembleConfig,
    /// Time integration, Newton iterations, contact search and output of `railsafe run` (`[solver]`).
    pub solver: solver::SolverConfig,
    /// File the scenario came from (for messages); not a TOML key.
    #[serde(skip)]
    pub source_name: String,
    /// Source text (for locating keys in later error messages); not a TOML key.
    #[serde(skip)]
    pub source_text: String,
}

impl Scenario {
    /// Reads and validates a scenario file.
    pub fn load(path: impl AsRef<Path>) -> Result<Scenario> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| {
            Error::input(
                path.display().to_string(),
                "",
                format!("cannot read the scenario file: {e}; expected a TOML file"),
            )
        })?;
        Scenario::parse(&text, &path.display().to_string())
    }

    /// The compiled-in default scenario (`scenarios/alverca-shinkansen.toml`).
    pub fn builtin() -> Scenario {
        Scenario::parse(DEFAULT_SCENARIO_TOML, DEFAULT_SCENARIO_NAME)
            .expect("the built-in scenario is valid (tested)")
    }

    /// Parses and validates scenario text; `file` names it in messages.
    pub fn parse(text: &str, file: &str) -> Result<Scenario> {
        let mut s: Scenario = toml::from_str(text).map_err(|e| map_toml_error(&e, text, file))?;
        s.source_name = file.to_string();
        s.source_text = text.to_string();
        s.validate()?;
        s.resolve_pier_stiffness()?;
        Ok(s)
    }

    /// Replaces `structure.pier.stiffness = "calibrated"` by the calibrated factor (read from
    /// `structure.pier.calibration_file` or computed by the pier calibration, thesis §3.4.4).
    pub fn resolve_pier_stiffness(&mut self) -> Result<()> {
        use crate::scenario::structure::PierStiffness as Switch;
        if !matches!(&self.structure.pier.stiffness, Switch::Named(n) if n == "calibrated") {
            return Ok(());
        }
        if let Some(f) = &self.structure.pier.calibration_file {
            if !f.exists() {
                return Err(Error::input(
                    self.source_name.as_str(),
                    "structure.pier.calibration_file",
                    format!("{} not found; expected the calibration.json written by `railsafe pier calibrate`", f.display()),
                ));
            }
        }
        let cfg = crate::structure::pier::PierConfig::from_scenario(self)?;
        let factor = crate::structure::pier::calibrated_ratio(
            &cfg,
            self.structure.pier.calibration_file.as_deref(),
            1,
        )?;
        self.structure.pier.stiffness = Switch::Factor { factor };
        Ok(())
    }

    /// A value checker pointing into this scenario's source.
    pub fn checker(&self) -> check::Checker<'_> {
        check::Checker {
            file: &self.source_name,
            src: &self.source_text,
        }
    }

    /// Checks all values (also after programmatic edits).
    pub fn validate(&self) -> Result<()> {
        let c = self.checker();
        validate::structure(&self.structure, &c)?;
        validate::train(&self.train, &c)?;
        self.contact.creep.validate(&self.source_name)?;
        self.safety.rules(None, &self.source_name)?;
        self.study.grid(None, &self.source_name)?;
        self.ensemble.validate(&self.source_name)?;
        self.solver.validate(&self.source_name)?;
        self.check_search_mode()?;
        // the car data with its overrides merged must be valid too
        crate::model::vehicle::params_for(&self.train, &c).map(|_| ())
    }
}

impl Scenario {
    /// `[contact.geometry] mode` (a standalone sweep's search) may only repeat the dynamics'
    /// `[solver] contact_search`: a different value would otherwise be ignored silently.
    fn check_search_mode(&self) -> Result<()> {
        use solver::ContactSearch;
        let name = |c: ContactSearch| match c {
            ContactSearch::Online => "online",
            ContactSearch::Table => "table",
        };
        match self.contact.geometry.mode {
            Some(mode) if mode != self.solver.contact_search => Err(Error::input(
                &self.source_name,
                "contact.geometry.mode",
                format!(
                    "\"{}\" differs from solver.contact_search = \"{}\": the dynamics takes its contact search from solver.contact_search (\"table\" or \"online\"); set that key and remove this one",
                    name(mode),
                    name(self.solver.contact_search)
                ),
            )),
            _ => Ok(()),
        }
    }
}

/// Turns a toml/serde error into an input error with line/column, key path and the expected form.
pub fn map_toml_error(e: &toml::de::Error, text: &str, file: &str) -> Error {
    let msg = e.message().trim().to_string();
    let hint = if msg.contains("unknown field") {
        " (check the spelling; see the documented keys in src/scenario)"
    } else if msg.contains("did not match any variant") {
        " (expected \"elastic\", \"calibrated\" or { factor = x })"
    } else {
        ""
    };
    match e.span() {
        Some(span) => {
            let (line, col) = locate::line_col(text, span.start);
            let key = locate::key_path_at(text, span.start);
            let key = if key.is_empty() {
                "top level".to_string()
            } else {
                format!("key `{key}`")
            };
            Error::input(
                file,
                format!("line {line}, column {col}, {key}"),
                format!("{msg}{hint}"),
            )
        }
        None => Error::input(file, "", format!("{msg}{hint}")),
    }
}
