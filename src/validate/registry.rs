//! The validation cases by name: `railsafe validate [CASE…]` and the tests dispatch through [`CASES`].
//!
//! To add a case: write `pub fn run(ctx: &CaseContext) -> Result<CaseOutput>` in its own module
//! (records via [`super::ValidationRecord::relative`]/`absolute`; a plain `Vec<ValidationRecord>`
//! converts with `.into()`), add its configuration file `scenarios/validation/<name>.toml` when it
//! has one, and add one [`Case`] line to [`CASES`].

use super::case::{CaseContext, CaseOutput};
use super::ValidationRecord;
use crate::error::{Error, Result};
use std::time::Instant;

/// A validation case.
#[derive(Debug, Clone, Copy)]
pub struct Case {
    /// Name used on the command line and in `validation.json`.
    pub name: &'static str,
    /// One line for `railsafe validate --list` and the report.
    pub summary: &'static str,
    /// Computes the case.
    pub run: fn(&CaseContext) -> Result<CaseOutput>,
}

/// All cases, in the order `railsafe validate` runs them by default.
pub const CASES: &[Case] = &[
    Case {
        name: super::moving_force::NAME,
        summary: "constant force on an FE simply supported beam vs Frýba's modal series (midspan within 1 %)",
        run: super::moving_force::run,
    },
    Case {
        name: super::sprung_mass::NAME,
        summary: "sprung mass over a simply supported beam, Yang & Yau (1997) benchmark, FE moving contact vs modal solution",
        run: super::sprung_mass::run,
    },
    Case {
        name: super::hunting::NAME,
        summary: "suspended wheelset hunting (§5.4): FE critical speed and wavelength vs the 2-DOF model (5.2)–(5.4) and the thesis",
        run: super::hunting::run,
    },
    Case {
        name: "static_equilibrium",
        summary: "one car under gravity: wheel loads within 0.1 % of the static loads, at rest on a rigid track drift < 1e-9 m over 10 s",
        run: |_| Ok(super::cases::static_equilibrium::static_equilibrium()?.into()),
    },
    Case {
        name: "convergence",
        summary: "default scenario, one car, 350 km/h, no earthquake: peak contact forces at Δt and Δt/2 within 3 %",
        run: |_| Ok(super::cases::convergence::convergence()?.into()),
    },
    Case {
        name: "default_scenario",
        summary: "default scenario (one car), 350 km/h with and without the T = 310 years accelerogram: the findings of §6.7",
        run: |_| Ok(super::cases::default_scenario::default_scenario()?.into()),
    },
    Case {
        name: super::rtri::NAME,
        summary: "RTRI test rig (§5.5): one car on a rigid track with the BS/TS lateral deflections of eq. (5.6); Fig. 5.28 trends, flange impacts (Fig. 5.34)",
        run: super::rtri::run,
    },
];

/// Names of all cases.
pub fn names() -> Vec<&'static str> {
    CASES.iter().map(|c| c.name).collect()
}

/// The case called `name`.
pub fn find(name: &str) -> Option<&'static Case> {
    CASES.iter().find(|c| c.name == name)
}

/// The named cases in the given order (all cases when `names` is empty); an unknown name is an
/// input error (exit code 2) listing the known ones.
pub fn select(names: &[String]) -> Result<Vec<&'static Case>> {
    if names.is_empty() {
        return Ok(CASES.iter().collect());
    }
    names
        .iter()
        .map(|n| {
            find(n).ok_or_else(|| {
                Error::input(
                    "<cli>",
                    "CASE",
                    format!(
                        "unknown validation case `{n}`; known cases: {}",
                        self::names().join(", ")
                    ),
                )
            })
        })
        .collect()
}

/// One case's outcome.
#[derive(Debug, Clone)]
pub struct CaseResult {
    /// Case name.
    pub name: &'static str,
    /// Records, notes and files.
    pub output: CaseOutput,
    /// Wall time of the case, s.
    pub wall_s: f64,
}

/// Runs `cases` in order. A case that fails with a numerical or internal error is recorded as a
/// failed quantity `error` (and the message kept in its notes) so the others still run; bad input
/// (a malformed configuration file) stops with that error.
pub fn run_cases(
    cases: &[&'static Case],
    ctx: &CaseContext,
    mut progress: impl FnMut(&Case, Option<&CaseResult>),
) -> Result<Vec<CaseResult>> {
    let mut results = Vec::new();
    for case in cases {
        progress(case, None);
        let start = Instant::now();
        let output = match (case.run)(ctx) {
            Ok(o) => o,
            Err(e @ Error::Input { .. }) => return Err(e),
            Err(e) => CaseOutput {
                records: vec![ValidationRecord::absolute(
                    case.name,
                    "error",
                    f64::NAN,
                    0.0,
                    0.0,
                    "-",
                )],
                notes: vec![format!("The case failed: {e}")],
                files: Vec::new(),
            },
        };
        let r = CaseResult {
            name: case.name,
            output,
            wall_s: start.elapsed().as_secs_f64(),
        };
        progress(case, Some(&r));
        results.push(r);
    }
    Ok(results)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_unknown_names_are_input_errors() {
        let mut n = names();
        n.sort();
        n.dedup();
        assert_eq!(n.len(), CASES.len());
        let e = select(&["moving_force".into(), "nope".into()]).unwrap_err();
        assert_eq!(e.exit_code(), 2);
        assert!(e.to_string().contains("nope") && e.to_string().contains("hunting"));
        assert_eq!(select(&[]).unwrap().len(), CASES.len());
    }
}
