//! Writes `validation.json` (the array of [`ValidationRecord`]s of all cases run) and `report.md`.

use super::registry::CaseResult;
use super::ValidationRecord;
use crate::error::{Error, Result};
use std::fmt::Write as _;
use std::path::Path;

/// All records of `results`, in case order.
pub fn records(results: &[CaseResult]) -> Vec<ValidationRecord> {
    results
        .iter()
        .flat_map(|r| r.output.records.iter().cloned())
        .collect()
}

/// Writes `dir/validation.json` and `dir/report.md` (creating `dir`).
pub fn write(dir: &Path, results: &[CaseResult]) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let json = serde_json::to_string_pretty(&records(results))
        .map_err(|e| Error::Other(format!("validation.json: {e}")))?;
    let path = dir.join("validation.json");
    std::fs::write(&path, json + "\n").map_err(|e| Error::io(&path, e))?;
    let path = dir.join("report.md");
    std::fs::write(&path, markdown(dir, results)).map_err(|e| Error::io(&path, e))?;
    Ok(())
}

/// A number with 6 significant digits (NaN written as such).
fn num(v: f64) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    let a = v.abs();
    if a != 0.0 && !(1e-3..1e6).contains(&a) {
        format!("{v:.5e}")
    } else {
        let digits = if a == 0.0 {
            0
        } else {
            (5 - a.log10().floor() as i32).max(0) as usize
        };
        format!("{v:.digits$}")
    }
}

/// ((checks, checks passed), values only reported) of `records`.
pub fn count(records: &[ValidationRecord]) -> ((usize, usize), usize) {
    let checks = records.iter().filter(|r| !r.is_reported_only());
    let n = checks.clone().count();
    let p = checks.filter(|r| r.pass).count();
    ((n, p), records.len() - n)
}

/// The text of `report.md`: a summary, one table per case, the case notes and links to its plots.
pub fn markdown(dir: &Path, results: &[CaseResult]) -> String {
    let all = records(results);
    let (checks, reported) = count(&all);
    let mut s = String::new();
    let _ = writeln!(s, "# railsafe validation report\n");
    let _ = writeln!(
        s,
        "{} of {} checks pass; {reported} more values are reported next to their reference without \
         a tolerance (\"reported\"). Tolerances are relative (fraction of the reference) unless the \
         unit is `-` with reference 0, where they are absolute. Machine-readable: `validation.json`.\n",
        checks.1, checks.0
    );
    let _ = writeln!(
        s,
        "| case | checks | pass | wall time (s) |\n|---|---|---|---|"
    );
    for r in results {
        let ((n, p), _) = count(&r.output.records);
        let _ = writeln!(s, "| {} | {n} | {p} | {:.2} |", r.name, r.wall_s);
    }
    for r in results {
        let _ = writeln!(s, "\n## {}\n", r.name);
        if let Some(c) = super::registry::find(r.name) {
            let _ = writeln!(s, "{}\n", c.summary);
        }
        let _ = writeln!(
            s,
            "| quantity | value | reference | tolerance | unit | pass |\n|---|---|---|---|---|---|"
        );
        for x in &r.output.records {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} | {} |",
                x.quantity,
                num(x.value),
                num(x.reference),
                if x.is_reported_only() {
                    "–".to_string()
                } else {
                    x.tolerance.to_string()
                },
                x.unit,
                match (x.is_reported_only(), x.pass) {
                    (true, _) => "reported",
                    (false, true) => "yes",
                    (false, false) => "**no**",
                }
            );
        }
        for n in &r.output.notes {
            let _ = writeln!(s, "\n{n}");
        }
        for f in &r.output.files {
            let rel = f.strip_prefix(dir).unwrap_or(f);
            let _ = writeln!(s, "\n![{}]({})", rel.display(), rel.display());
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::validate::case::CaseOutput;

    #[test]
    fn json_is_an_array_of_records_and_the_report_flags_failures() {
        let results = vec![CaseResult {
            name: "moving_force",
            output: CaseOutput::from(vec![
                ValidationRecord::relative("moving_force", "a", 1.0, 1.001, 0.01, "m"),
                ValidationRecord::relative("moving_force", "b", 2.0, 1.0, 0.01, "m"),
            ]),
            wall_s: 0.1,
        }];
        let dir = tempfile::tempdir().unwrap();
        write(dir.path(), &results).unwrap();
        let text = std::fs::read_to_string(dir.path().join("validation.json")).unwrap();
        let back: Vec<ValidationRecord> = serde_json::from_str(&text).unwrap();
        assert_eq!(back, records(&results));
        let md = std::fs::read_to_string(dir.path().join("report.md")).unwrap();
        assert!(md.contains("1 of 2 checks pass") && md.contains("**no**"));
        assert_eq!(num(1.0012345), "1.00123");
        // a value reported without a tolerance is listed as such and is not counted as a check
        let reported = vec![CaseResult {
            name: "default_scenario",
            output: CaseOutput::from(vec![
                ValidationRecord::relative("default_scenario", "a", 1.0, 1.0, 0.1, "-"),
                ValidationRecord::reported("default_scenario", "q", 70e3, 110e3, "N"),
            ]),
            wall_s: 0.1,
        }];
        let md = markdown(dir.path(), &reported);
        assert!(
            md.contains("1 of 1 checks pass; 1 more values are reported"),
            "{md}"
        );
        assert!(
            md.contains("| q | 70000.0 | 110000 | – | N | reported |"),
            "{md}"
        );
        assert_eq!(num(2.5e-7), "2.50000e-7");
    }
}
