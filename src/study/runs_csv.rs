//! `runs.csv`: one row per finished run, appended as each run ends so that a killed study keeps
//! its results; rows are re-read on `--resume` (a torn last line is dropped) and the file is
//! rewritten in grid order when the study completes.
//!
//! Columns: `speed_kmh,return_period_y,pga_ms2,offset_index,track` (the run; return period 0 when
//! none or given by PGA, PGA 0 without earthquake), then the maxima over the bridge crossing
//! `nadal` (Y/Q, also the modified Nadal's factor), `nadal_mod_duration_s` (longest time above the
//! modified Nadal's limit), `weinstock,prudhomme,rail_roll,unloading` (factors), `wheel_lift_mm`,
//! `safe` (true/false), `failed` (violated governing criteria, `;`-separated, or
//! `numerical_failure` when the simulation failed: factors NaN, location = where), `governing`
//! (the governing criterion closest to / furthest above its limit), `worst_location`
//! (`w1.2L`, `ws1.2` or `b1.1L`) and `worst_t_s` (when its maximum occurred).

use super::config::RunKey;
use crate::error::{Error, Result};
use crate::safety::{Assessment, Criterion};
use std::io::Write;
use std::path::Path;

/// The header line.
pub const HEADER: &str = "speed_kmh,return_period_y,pga_ms2,offset_index,track,nadal,\
nadal_mod_duration_s,weinstock,prudhomme,rail_roll,unloading,wheel_lift_mm,safe,failed,\
governing,worst_location,worst_t_s";

/// One row.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// The key fields as written (`RunKey::csv_key`).
    pub key: String,
    /// Speed, km/h.
    pub speed_kmh: f64,
    /// PGA, m/s².
    pub pga_ms2: f64,
    /// Return period, years (0 when none).
    pub return_period_y: f64,
    /// Offset index.
    pub offset_index: usize,
    /// Track key.
    pub track: String,
    /// Maxima: nadal, nadal_mod_duration_s, weinstock, prudhomme, rail_roll, unloading, wheel_lift_mm.
    pub values: [f64; 7],
    /// No governing criterion violated.
    pub safe: bool,
    /// Violated governing criteria (keys).
    pub failed: Vec<String>,
    /// Governing criterion closest to its limit.
    pub governing: String,
    /// Its location label.
    pub worst_location: String,
    /// When, s.
    pub worst_t_s: f64,
}

/// `failed` entry of a run whose simulation failed numerically (it violates every criterion).
pub const NUMERICAL_FAILURE: &str = "numerical_failure";

/// Names of `Row::values`.
pub const VALUE_NAMES: [&str; 7] = [
    "nadal",
    "nadal_mod_duration_s",
    "weinstock",
    "prudhomme",
    "rail_roll",
    "unloading",
    "wheel_lift_mm",
];

impl Row {
    /// The row of a judged run.
    pub fn new(key: &RunKey, a: &Assessment) -> Row {
        let v = |c: Criterion| a.result(c).max;
        let worst = a.worst();
        Row {
            key: key.csv_key(),
            speed_kmh: key.speed_kmh,
            pga_ms2: key.intensity.pga_ms2(),
            return_period_y: key.intensity.return_period_y(),
            offset_index: key.offset_index,
            track: super::config::track_key(key.track).to_string(),
            values: [
                v(Criterion::Nadal),
                a.result(Criterion::NadalModified).longest_above_s,
                v(Criterion::Weinstock),
                v(Criterion::Prudhomme),
                v(Criterion::RailRoll),
                v(Criterion::Unloading),
                v(Criterion::WheelLift) * 1e3,
            ],
            safe: a.safe,
            failed: a.failed().iter().map(|c| c.key().to_string()).collect(),
            governing: worst.map_or(String::new(), |r| r.criterion.key().to_string()),
            worst_location: worst.map_or(String::new(), |r| r.location_label.clone()),
            worst_t_s: worst.map_or(f64::NAN, |r| r.t_max_s),
        }
    }

    /// The row of a run whose simulation failed numerically at `time_s` in `location`: unsafe
    /// for every criterion, factors NaN, `failed` = [`NUMERICAL_FAILURE`].
    pub fn numerical_failure(key: &RunKey, time_s: f64, location: &str) -> Row {
        // CSV-safe: "rail under car 1, wheel 3R" → "rail under car 1 wheel 3R"
        let clean: String = location
            .replace(", ", " ")
            .chars()
            .map(|c| if c == ',' || c == '\n' { ' ' } else { c })
            .collect();
        Row {
            key: key.csv_key(),
            speed_kmh: key.speed_kmh,
            pga_ms2: key.intensity.pga_ms2(),
            return_period_y: key.intensity.return_period_y(),
            offset_index: key.offset_index,
            track: super::config::track_key(key.track).to_string(),
            values: [f64::NAN; 7],
            safe: false,
            failed: vec![NUMERICAL_FAILURE.to_string()],
            governing: String::new(),
            worst_location: clean,
            worst_t_s: time_s,
        }
    }

    /// The CSV line (no newline).
    pub fn line(&self) -> String {
        let mut f = vec![self.key.clone()];
        f.extend(self.values.iter().map(|v| format!("{v:.5}")));
        f.push(self.safe.to_string());
        f.push(self.failed.join(";"));
        f.push(self.governing.clone());
        f.push(self.worst_location.clone());
        f.push(format!("{:.4}", self.worst_t_s));
        f.join(",")
    }

    /// Parses a line; `None` when it is not a complete row (e.g. torn by a kill).
    pub fn parse(line: &str) -> Option<Row> {
        let f: Vec<&str> = line.trim_end_matches(['\r', '\n']).split(',').collect();
        if f.len() != 17 {
            return None;
        }
        let num = |s: &str| s.parse::<f64>().ok();
        let mut values = [0.0; 7];
        for (i, v) in values.iter_mut().enumerate() {
            *v = num(f[5 + i])?;
        }
        Some(Row {
            key: f[..5].join(","),
            speed_kmh: num(f[0])?,
            return_period_y: num(f[1])?,
            pga_ms2: num(f[2])?,
            offset_index: f[3].parse().ok()?,
            track: f[4].to_string(),
            values,
            safe: match f[12] {
                "true" => true,
                "false" => false,
                _ => return None,
            },
            failed: f[13]
                .split(';')
                .filter(|s| !s.is_empty())
                .map(String::from)
                .collect(),
            governing: f[14].to_string(),
            worst_location: f[15].to_string(),
            worst_t_s: num(f[16])?,
        })
    }

    /// The value named `name` (one of [`VALUE_NAMES`]).
    pub fn value(&self, name: &str) -> f64 {
        VALUE_NAMES
            .iter()
            .position(|n| *n == name)
            .map_or(f64::NAN, |i| self.values[i])
    }
}

/// Reads the complete rows of an existing `runs.csv` (torn or foreign lines are skipped).
pub fn read(path: &Path) -> Result<Vec<Row>> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    let mut lines = text.split_inclusive('\n');
    match lines.next() {
        Some(h) if h.trim_end() == HEADER => {}
        _ => {
            return Err(Error::input(
                path.display().to_string(),
                "line 1",
                format!("not a runs.csv of this version; expected the header `{HEADER}`"),
            ))
        }
    }
    // a line without its newline was torn by a kill
    Ok(lines
        .filter(|l| l.ends_with('\n'))
        .filter_map(Row::parse)
        .collect())
}

/// Writes `rows` as a complete file (atomically: a temporary file renamed over `path`).
pub fn write(path: &Path, rows: &[Row]) -> Result<()> {
    let tmp = path.with_extension("csv.tmp");
    {
        let f = std::fs::File::create(&tmp).map_err(|e| Error::io(&tmp, e))?;
        let mut w = std::io::BufWriter::new(f);
        let io = |e| Error::io(&tmp, e);
        writeln!(w, "{HEADER}").map_err(io)?;
        for r in rows {
            writeln!(w, "{}", r.line()).map_err(io)?;
        }
        w.flush().map_err(io)?;
    }
    std::fs::rename(&tmp, path).map_err(|e| Error::io(path, e))
}

/// Appends one row and flushes it to the file.
pub fn append(file: &mut std::fs::File, path: &Path, row: &Row) -> Result<()> {
    let line = format!("{}\n", row.line());
    file.write_all(line.as_bytes())
        .and_then(|_| file.flush())
        .map_err(|e| Error::io(path, e))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_round_trip_and_torn_lines_are_dropped() {
        let r = Row {
            key: "300.0,95,0.8620,2,high".into(),
            speed_kmh: 300.0,
            pga_ms2: 0.862,
            return_period_y: 95.0,
            offset_index: 2,
            track: "high".into(),
            values: [0.5, 0.0, 0.7, 0.9, 0.3, 0.6, 0.1],
            safe: false,
            failed: vec!["prudhomme".into(), "rail_roll".into()],
            governing: "prudhomme".into(),
            worst_location: "ws1.2".into(),
            worst_t_s: 3.25,
        };
        assert_eq!(HEADER.split(',').count(), 17);
        let back = Row::parse(&r.line()).unwrap();
        assert_eq!(back, r);
        assert_eq!(back.value("prudhomme"), 0.9);
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("runs.csv");
        write(&p, &[r.clone(), r.clone()]).unwrap();
        let mut text = std::fs::read_to_string(&p).unwrap();
        let torn = &r.line()[..20];
        text.push_str(torn);
        std::fs::write(&p, text).unwrap();
        assert_eq!(read(&p).unwrap().len(), 2);
        std::fs::write(&p, "a,b\n").unwrap();
        assert_eq!(read(&p).unwrap_err().exit_code(), 2);
    }
}
