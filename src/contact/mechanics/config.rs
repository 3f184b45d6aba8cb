//! The `[creep]` scenario section: which tangential contact model to use and its material data.

use super::fastsim::FastsimOptions;
use super::registry::{creep_model, ModelOptions, MODEL_NAMES};
use crate::contact::creep_model::CreepModel;
use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// Tangential contact settings of a scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CreepConfig {
    /// Creep model: `linear`, `polach`, `fastsim`, `table`, `exact` (default `table`: the shipped
    /// exact book of tables, thesis §4.5.3.3; outside the table's range it falls back to Polach).
    pub model: String,
    /// Coulomb friction coefficient μ [-] (default 0.3).
    pub mu: f64,
    /// Combined shear modulus G [Pa] (default 82e9, steel).
    pub g_pa: f64,
    /// Poisson's ratio ν [-] (default 0.28, steel).
    pub nu: f64,
    /// Creep-force table file for model `table` (built with `railsafe creep-table build`; default
    /// `data/creep/exact-book.rsct`, the shipped exact book). A relative path is taken from the
    /// working directory or, when not found there, from the railsafe source tree; the shipped
    /// book is also compiled into the binary.
    pub table: Option<PathBuf>,
    /// FASTSIM grid and traction bound (default 10 × 10 parabolic).
    pub fastsim: FastsimOptions,
    /// Low-speed regularisation speed of the creepages [m/s] (default 0.1, see `creepage`).
    pub v_reg_m_s: f64,
}

impl Default for CreepConfig {
    fn default() -> Self {
        CreepConfig {
            model: "table".into(),
            mu: 0.3,
            g_pa: 82e9,
            nu: 0.28,
            table: Some(PathBuf::from(super::table::SHIPPED_BOOK)),
            fastsim: FastsimOptions::default(),
            v_reg_m_s: super::creepage::DEFAULT_V_REG,
        }
    }
}

impl CreepConfig {
    /// Check ranges; `file` names the scenario file for the message (keys are `creep.*`).
    pub fn validate(&self, file: &str) -> Result<()> {
        let bad = |key: &str, msg: String| Err(Error::input(file, format!("creep.{key}"), msg));
        if !MODEL_NAMES.contains(&self.model.as_str()) {
            return bad(
                "model",
                format!(
                    "unknown model `{}`; expected one of {}",
                    self.model,
                    MODEL_NAMES.join(", ")
                ),
            );
        }
        if !(self.mu >= 0.0 && self.mu.is_finite()) {
            return bad(
                "mu",
                format!("expected a friction coefficient ≥ 0, got {}", self.mu),
            );
        }
        if !(self.g_pa > 0.0 && self.g_pa.is_finite()) {
            return bad(
                "g_pa",
                format!("expected a shear modulus > 0 in Pa, got {}", self.g_pa),
            );
        }
        if !(0.0..=0.5).contains(&self.nu) {
            return bad(
                "nu",
                format!("expected Poisson's ratio in [0, 0.5], got {}", self.nu),
            );
        }
        if !(self.v_reg_m_s > 0.0 && self.v_reg_m_s.is_finite()) {
            return bad(
                "v_reg_m_s",
                format!(
                    "expected a regularisation speed > 0 in m/s, got {}",
                    self.v_reg_m_s
                ),
            );
        }
        if self.fastsim.nx == 0
            || self.fastsim.ny == 0
            || self.fastsim.nx * self.fastsim.ny > 1_000_000
        {
            return bad("fastsim", "expected 1 ≤ nx, ny and nx·ny ≤ 1e6".into());
        }
        if self.model == "table" && self.table.is_none() {
            return bad("table", "model `table` needs `table = \"FILE\"`".into());
        }
        Ok(())
    }

    /// Validate and construct the model.
    pub fn build(&self, file: &str) -> Result<Box<dyn CreepModel>> {
        self.validate(file)?;
        creep_model(
            &self.model,
            &ModelOptions {
                fastsim: self.fastsim,
                table: self.table.as_deref().map(resolve_table_path),
                ..Default::default()
            },
            &format!("{file}: creep.model"),
        )
    }
}

/// A relative table path that does not exist from the working directory is looked up in the
/// source tree, so the default scenario finds the shipped book wherever railsafe runs from.
pub fn resolve_table_path(path: &std::path::Path) -> PathBuf {
    if path.is_absolute() || path.exists() {
        return path.to_path_buf();
    }
    let shipped = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(path);
    if shipped.exists() {
        shipped
    } else {
        path.to_path_buf()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn parses_and_rejects() {
        let c: CreepConfig = toml::from_str(
            "model = \"fastsim\"\nmu = 0.25\n[fastsim]\nnx = 20\nny = 8\nbound = \"elliptic\"\n",
        )
        .unwrap();
        assert_eq!(c.fastsim.nx, 20);
        c.validate("s.toml").unwrap();
        assert!(toml::from_str::<CreepConfig>("modle = \"x\"").is_err());
        // `model = "table"` alone takes the shipped book; a table model without a file is refused
        let c: CreepConfig = toml::from_str("model = \"table\"").unwrap();
        c.validate("s.toml").unwrap();
        let c = CreepConfig { table: None, ..c };
        assert!(c.validate("s.toml").is_err());
        let c: CreepConfig = toml::from_str("nu = 0.7").unwrap();
        let e = c.validate("s.toml").unwrap_err().to_string();
        assert!(e.contains("s.toml") && e.contains("creep.nu"), "{e}");
    }
}
