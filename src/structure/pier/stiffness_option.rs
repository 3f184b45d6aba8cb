//! The calibrated EI_eff/EI that `structure.pier.stiffness = "calibrated"` puts into the
//! train–bridge model (issue 9, thesis §3.4.4, §6.4.3: 0.43). The switch itself (elastic, a factor
//! or calibrated) is [`crate::scenario::structure::PierStiffness`].

use super::calibration::{calibrate, thesis_motions};
use super::config::PierConfig;
use super::pushover::run_pushover;
use crate::error::{Error, Result};
use std::path::Path;

/// The adopted `ei_eff_over_ei` of the calibration: read from `calibration_json` when it exists,
/// otherwise computed by the thesis-preset calibration (return periods 95–310 years, `seed`).
pub fn calibrated_ratio(
    cfg: &PierConfig,
    calibration_json: Option<&Path>,
    seed: u64,
) -> Result<f64> {
    match calibration_json.filter(|p| p.exists()) {
        Some(p) => read_calibrated_ratio(p),
        None => {
            let curve = run_pushover(cfg)?;
            let motions = thesis_motions(&[95.0, 150.0, 225.0, 310.0], seed)?;
            Ok(calibrate(cfg, &curve, &motions)?.0.ei_eff_over_ei)
        }
    }
}

/// `ei_eff_over_ei` of a `calibration.json` written by `railsafe pier calibrate`.
pub fn read_calibrated_ratio(path: &Path) -> Result<f64> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    let v: serde_json::Value = serde_json::from_str(&text)
        .map_err(|e| Error::input(&file, "", format!("not valid JSON: {e}")))?;
    v.get("ei_eff_over_ei")
        .and_then(|x| x.as_f64())
        .filter(|f| *f > 0.0 && *f <= 1.0)
        .ok_or_else(|| Error::input(&file, "ei_eff_over_ei", "expected a number in (0, 1]"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_a_calibration_file() {
        let cfg = PierConfig::default();
        let dir = tempfile::tempdir().unwrap();
        let f = dir.path().join("calibration.json");
        std::fs::write(&f, "{\"ei_eff_over_ei\": 0.47}").unwrap();
        assert_eq!(calibrated_ratio(&cfg, Some(&f), 1).unwrap(), 0.47);
        std::fs::write(&f, "{\"other\": 1}").unwrap();
        assert!(read_calibrated_ratio(&f)
            .unwrap_err()
            .to_string()
            .contains("ei_eff_over_ei"));
        std::fs::write(&f, "{\"ei_eff_over_ei\": 1.5}").unwrap();
        assert_eq!(read_calibrated_ratio(&f).unwrap_err().exit_code(), 2);
    }
}
