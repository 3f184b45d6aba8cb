//! One checked quantity of a validation case (a row of `validation.json`).

use serde::{Deserialize, Serialize};

/// A computed value next to its reference, with the tolerance that decides `pass`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ValidationRecord {
    /// Case name, e.g. `moving_force`, `hunting`.
    pub case: String,
    /// Quantity name, e.g. `critical_speed_kmh`.
    pub quantity: String,
    /// Value computed by railsafe.
    pub value: f64,
    /// Reference value (analytical, thesis, benchmark).
    pub reference: f64,
    /// Tolerance: relative (fraction) unless `unit` says otherwise in the case documentation.
    pub tolerance: f64,
    /// Unit of `value` and `reference` (e.g. "m", "km/h", "N", "-").
    pub unit: String,
    /// Whether the value meets the reference within the tolerance.
    pub pass: bool,
}

impl ValidationRecord {
    /// A record that passes when `|value − reference| ≤ tolerance · |reference|`.
    pub fn relative(
        case: &str,
        quantity: &str,
        value: f64,
        reference: f64,
        tolerance: f64,
        unit: &str,
    ) -> Self {
        let limit = tolerance * reference.abs();
        Self::with_limit(case, quantity, value, reference, tolerance, limit, unit)
    }

    /// A record that passes when `|value − reference| ≤ tolerance` (absolute, in `unit`).
    pub fn absolute(
        case: &str,
        quantity: &str,
        value: f64,
        reference: f64,
        tolerance: f64,
        unit: &str,
    ) -> Self {
        Self::with_limit(case, quantity, value, reference, tolerance, tolerance, unit)
    }

    /// A value reported next to its reference without a tolerance (informative: `pass` only says
    /// that it is finite; `validation.json` writes the tolerance as null).
    pub fn reported(case: &str, quantity: &str, value: f64, reference: f64, unit: &str) -> Self {
        let mut r = Self::absolute(case, quantity, value, reference, f64::INFINITY, unit);
        r.pass = value.is_finite();
        r
    }

    /// Whether this is a [`Self::reported`] value, not a check.
    pub fn is_reported_only(&self) -> bool {
        self.tolerance.is_infinite()
    }

    fn with_limit(
        case: &str,
        quantity: &str,
        value: f64,
        reference: f64,
        tolerance: f64,
        limit: f64,
        unit: &str,
    ) -> Self {
        Self {
            case: case.into(),
            quantity: quantity.into(),
            value,
            reference,
            tolerance,
            unit: unit.into(),
            pass: value.is_finite() && (value - reference).abs() <= limit,
        }
    }
}
