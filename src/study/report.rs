//! `report.md` of a study: inputs, the thesis' Tables 6.6–6.8 side by side with ours, the
//! running-safety chart (Fig. 6.59) and the trends of §6.8 checked on the results.

use super::config::{track_key, track_title, Grid, Intensity};
use super::envelope::{envelope, ChartPoint};
use super::runs_csv::Row;
use crate::error::{Error, Result};
use crate::excitation::config::Amplitude;
use crate::excitation::irregularity::TrackQuality;
use crate::safety::{Criterion, Rules};
use std::fmt::Write;
use std::path::Path;

/// Columns of Tables 6.6–6.8: modified Nadal, Prud'homme, rail roll, wheel unloading.
const COLUMNS: [&str; 4] = ["nadal", "prudhomme", "rail_roll", "unloading"];

/// Thesis Table 6.6: 350 km/h, regular operation limit; by return period (0 = none).
const TABLE_6_6: [(f64, [f64; 4]); 5] = [
    (0.0, [0.26, 0.37, 0.16, 0.72]),
    (95.0, [0.71, 0.89, 0.41, 0.76]),
    (150.0, [0.70, 1.17, 0.69, 0.82]),
    (225.0, [1.02, 1.35, 0.69, 0.89]),
    (310.0, [1.05, 1.42, 0.72, 0.90]),
];

/// Thesis Table 6.7: alert limit, T = 150 years; by speed.
const TABLE_6_7: [(f64, [f64; 4]); 4] = [
    (200.0, [0.75, 0.90, 0.46, 0.88]),
    (250.0, [0.82, 0.99, 0.52, 0.89]),
    (300.0, [0.95, 0.97, 1.04, 0.90]),
    (350.0, [2.64, 1.68, 1.15, 1.00]),
];

/// Thesis Table 6.8: 350 km/h, no earthquake; by track quality.
const TABLE_6_8: [(TrackQuality, [f64; 4]); 2] = [
    (TrackQuality::High, [0.26, 0.37, 0.16, 0.72]),
    (TrackQuality::Alert, [1.45, 1.68, 0.70, 0.90]),
];

/// What the report says about the study's set-up.
pub struct ReportInputs<'a> {
    /// Scenario name.
    pub scenario: &'a str,
    /// Study preset key.
    pub preset: &'a str,
    /// The grid.
    pub grid: &'a Grid,
    /// The safety rules.
    pub rules: &'a Rules,
    /// Runs simulated by the last call / found finished.
    pub executed: usize,
    /// Runs found finished.
    pub skipped: usize,
    /// Wall time of the last call, s.
    pub elapsed_s: f64,
    /// The compared-histories plots written.
    pub figures: &'a [std::path::PathBuf],
    /// Amplitude of the irregularity profiles (`excitation.irregularity.amplitude`).
    pub amplitude: Amplitude,
}

fn pga_of(grid: &Grid, years: f64) -> Option<f64> {
    grid.intensities.iter().find_map(|i| match i {
        Intensity::None if years == 0.0 => Some(0.0),
        Intensity::ReturnPeriod { years: y, pga_ms2 } if *y == years => Some(*pga_ms2),
        _ => None,
    })
}

fn cells(rows: &[Row], track: &str, speed: f64, pga: Option<f64>, thesis: [f64; 4]) -> String {
    let e = pga.and_then(|p| envelope(rows, track, speed, p));
    let mut s = String::new();
    for (k, c) in COLUMNS.iter().enumerate() {
        match &e {
            Some(e) => write!(s, " {:.2} ({:.2}) |", e.value(c), thesis[k]).ok(),
            None => write!(s, " – ({:.2}) |", thesis[k]).ok(),
        };
    }
    s
}

const TABLE_HEAD: &str = "| Modified Nadal | Prud'homme | Rail roll | Wheel unloading |\n";

/// Writes `report.md`.
pub fn write(path: &Path, inp: &ReportInputs, rows: &[Row], chart: &[ChartPoint]) -> Result<()> {
    let g = inp.grid;
    let mut md = String::new();
    let w = &mut md;
    writeln!(w, "# Running-safety study\n").ok();
    writeln!(
        w,
        "Scenario `{}`, study preset `{}`, safety rules `{}`; {} runs in the grid \
         ({} simulated by the last call in {:.0} s, {} found finished).\n",
        inp.scenario,
        inp.preset,
        inp.rules.name,
        g.runs().len(),
        inp.executed,
        inp.elapsed_s,
        inp.skipped
    )
    .ok();
    writeln!(w, "## Inputs\n").ok();
    let speeds: Vec<String> = g.speeds_kmh.iter().map(|v| format!("{v}")).collect();
    let ints: Vec<String> = g
        .intensities
        .iter()
        .map(|i| format!("{} ({:.3} m/s²)", i.label(), i.pga_ms2()))
        .collect();
    let tracks: Vec<String> = g
        .tracks
        .iter()
        .map(|t| track_title(*t).to_string())
        .collect();
    writeln!(w, "* speeds [km/h]: {}", speeds.join(", ")).ok();
    writeln!(w, "* seismic intensities: {}", ints.join(", ")).ok();
    writeln!(
        w,
        "* time offsets (eq. 6.1): n = {}, run: {:?} (0-based){}",
        g.offset_count,
        g.offset_indices,
        if g.no_earthquake_all_offsets {
            ""
        } else {
            "; the no-earthquake case once (the offset only moves the earthquake)"
        }
    )
    .ok();
    writeln!(w, "* tracks: {}", tracks.join(", ")).ok();
    let amp = match inp.amplitude {
        Amplitude::Psd => {
            "as synthesised from the PSDs (standard deviation √∫S dΩ; the thesis' Table 6.5 \
             profiles are 1.27× larger, `amplitude = \"thesis-table-6.5\"` reproduces them)"
        }
        Amplitude::ThesisTable65 => {
            "each component rescaled to its peak in the thesis' Table 6.5 \
             (`amplitude = \"thesis-table-6.5\"`)"
        }
    };
    writeln!(w, "* irregularity amplitude: {amp}").ok();
    writeln!(w, "* master seed {} (realisation 0 for every run)", g.seed).ok();
    if g.cars > 0 {
        writeln!(w, "* cars per run: {} (§6.8.1)\n", g.cars).ok();
    } else {
        writeln!(w, "* cars per run: as in the scenario's [train]\n").ok();
    }
    writeln!(
        w,
        "Criteria (evaluated while the train is on the bridge{}; low-pass {}):\n",
        if inp.rules.whole_run {
            " — here: whole run"
        } else {
            ""
        },
        inp.rules
            .low_pass_hz
            .map_or("none (raw)".to_string(), |f| format!("{f} Hz"))
    )
    .ok();
    writeln!(
        w,
        "| criterion | limit | duration rule | sliding mean | governs |"
    )
    .ok();
    writeln!(w, "|---|---|---|---|---|").ok();
    for c in Criterion::ALL {
        let r = inp.rules.rule(c);
        writeln!(
            w,
            "| {} | {}{} | {} | {} | {} |",
            c.title(),
            if c == Criterion::WheelLift {
                r.limit * 1e3
            } else {
                r.limit
            },
            if c == Criterion::WheelLift { " mm" } else { "" },
            if r.min_duration_s > 0.0 {
                format!("> {} s", r.min_duration_s)
            } else {
                "instant".into()
            },
            r.sliding_window_m
                .map_or("–".to_string(), |l| format!("{l} m")),
            if r.governs { "yes" } else { "no" }
        )
        .ok();
    }
    let vmax = g.speeds_kmh[g.speeds_kmh.len() - 1];
    writeln!(
        w,
        "\n## Tables 6.6–6.8: ours (thesis)\n\nEnvelopes over the offsets and all wheels, wheelsets \
         and bogie sides; \"Modified Nadal\" is the maximum Y/Q. The thesis' values are for its \
         Shinkansen car data; ours come from this scenario's car, contact and irregularity \
         realisation, so only trends and orders of magnitude are comparable. – = not in this \
         study's grid.\n"
    )
    .ok();
    writeln!(
        w,
        "**Table 6.6** — {vmax} km/h (thesis 350), regular operation limit\n"
    )
    .ok();
    writeln!(w, "| T (years) {TABLE_HEAD}|---|---|---|---|---|").ok();
    for (t, th) in TABLE_6_6 {
        let label = if t == 0.0 {
            "no earthquake".into()
        } else {
            format!("{t}")
        };
        let c = cells(rows, "high", vmax, pga_of(g, t), th);
        writeln!(w, "| {label} |{c}").ok();
    }
    writeln!(w, "\n**Table 6.7** — alert limit, T = 150 years\n").ok();
    writeln!(w, "| speed (km/h) {TABLE_HEAD}|---|---|---|---|---|").ok();
    for (v, th) in TABLE_6_7 {
        let c = cells(rows, "alert", v, pga_of(g, 150.0), th);
        writeln!(w, "| {v} |{c}").ok();
    }
    writeln!(
        w,
        "\n**Table 6.8** — {vmax} km/h (thesis 350), no earthquake\n"
    )
    .ok();
    writeln!(w, "| track {TABLE_HEAD}|---|---|---|---|---|").ok();
    for (t, th) in TABLE_6_8 {
        let c = cells(rows, track_key(t), vmax, pga_of(g, 0.0), th);
        writeln!(w, "| {} |{c}", track_title(t)).ok();
    }
    writeln!(
        w,
        "\n## Running-safety chart (Fig. 6.59)\n\n![running safety chart](running_safety_chart.png)\n"
    )
    .ok();
    writeln!(
        w,
        "Largest safe PGA [m/s²] per speed (0 = safe only without earthquake, ✗ = unsafe even \
         at the lowest intensity); data in `chart.csv`.\n"
    )
    .ok();
    for &track in &g.tracks {
        let tk = track_key(track);
        writeln!(w, "*{}*\n", track_title(track)).ok();
        let mut names: Vec<&str> = chart
            .iter()
            .filter(|p| p.track == tk)
            .map(|p| p.criterion.as_str())
            .collect();
        names.dedup();
        write!(w, "| speed |").ok();
        for n in &names {
            write!(
                w,
                " {} |",
                Criterion::from_key(n).map_or("all (safe zone)", |c| c.title())
            )
            .ok();
        }
        writeln!(w, "\n|---|{}", "---|".repeat(names.len())).ok();
        for &v in &g.speeds_kmh {
            write!(w, "| {v} |").ok();
            for n in &names {
                let p = chart
                    .iter()
                    .find(|p| p.track == tk && p.criterion == *n && (p.speed_kmh - v).abs() < 1e-9);
                match p.and_then(|p| p.max_safe_pga_ms2) {
                    Some(x) => write!(w, " {x:.2} |").ok(),
                    None => write!(w, " ✗ |").ok(),
                };
            }
            writeln!(w).ok();
        }
        writeln!(w).ok();
    }
    if !inp.figures.is_empty() {
        writeln!(
            w,
            "## Criteria histories (as Figs. 6.47–6.58)\n\nMiddle-offset runs compared versus \
             intensity, speed and track quality (`figures/`, data in `histories/`):\n"
        )
        .ok();
        for f in inp.figures {
            let name = f.file_name().and_then(|n| n.to_str()).unwrap_or("");
            writeln!(w, "* [{name}](figures/{name})").ok();
        }
        writeln!(w).ok();
    }
    trends(w, g, rows, chart);
    differences(w, g, inp.rules, rows);
    std::fs::write(path, md).map_err(|e| Error::io(path, e))
}

/// Limit of each table column under `rules`: the modified Nadal's for max Y/Q, then
/// Prud'homme, rail roll, unloading.
fn column_limits(rules: &Rules) -> [f64; 4] {
    let nadal = if rules.rule(Criterion::NadalModified).governs {
        Criterion::NadalModified
    } else {
        Criterion::Nadal
    };
    [
        rules.rule(nadal).limit,
        rules.rule(Criterion::Prudhomme).limit,
        rules.rule(Criterion::RailRoll).limit,
        rules.rule(Criterion::Unloading).limit,
    ]
}

/// Utilisation (factor ÷ limit) of the four table criteria per track and intensity at the top
/// speed, ours next to the thesis' (Table 6.6 / 6.8 over the same limits), and the reasons the
/// numbers differ.
fn differences(w: &mut String, g: &Grid, rules: &Rules, rows: &[Row]) {
    let lim = column_limits(rules);
    let vmax = g.speeds_kmh[g.speeds_kmh.len() - 1];
    writeln!(
        w,
        "\n## Differences from the thesis\n\nUtilisation = factor ÷ limit (limits {:.2}, {:.2}, \
         {:.2}, {:.2}; max Y/Q against the modified Nadal's limit, whose duration rule a short \
         peak may still pass) at {vmax} km/h; the criterion closest to its limit governs even \
         where none is violated. In brackets the thesis' (Tables 6.6–6.8) where it has the case.\n",
        lim[0], lim[1], lim[2], lim[3]
    )
    .ok();
    writeln!(
        w,
        "| track | intensity | Nadal | Prud'homme | rail roll | unloading | closest to its limit |"
    )
    .ok();
    writeln!(w, "|---|---|---|---|---|---|---|").ok();
    // the thesis' value at this track, intensity and speed, where one of its tables has it
    let thesis = |track: &str, i: &Intensity| -> Option<[f64; 4]> {
        let at350 = vmax == 350.0;
        match (track, i) {
            ("alert", Intensity::None) if at350 => Some(TABLE_6_8[1].1),
            ("high", Intensity::None) if at350 => Some(TABLE_6_6[0].1),
            ("high", Intensity::ReturnPeriod { years, .. }) if at350 => {
                TABLE_6_6.iter().find(|(t, _)| t == years).map(|(_, v)| *v)
            }
            ("alert", Intensity::ReturnPeriod { years, .. }) if *years == 150.0 => {
                TABLE_6_7.iter().find(|(v, _)| *v == vmax).map(|(_, v)| *v)
            }
            _ => None,
        }
    };
    let names = ["Nadal", "Prud'homme", "rail roll", "unloading"];
    let mut ratio_ours = Vec::new();
    for &track in &g.tracks {
        let tk = track_key(track);
        for i in &g.intensities {
            let Some(e) = envelope(rows, tk, vmax, i.pga_ms2()) else {
                continue;
            };
            let th = thesis(tk, i);
            let u: Vec<f64> = COLUMNS
                .iter()
                .zip(lim)
                .map(|(c, l)| e.value(c) / l)
                .collect();
            write!(w, "| {} | {} |", track_title(track), i.label()).ok();
            for (k, x) in u.iter().enumerate() {
                match th {
                    Some(t) => write!(w, " {x:.2} ({:.2}) |", t[k] / lim[k]).ok(),
                    None => write!(w, " {x:.2} |").ok(),
                };
            }
            let top = |v: &[f64]| {
                (0..4)
                    .filter(|k| v[*k].is_finite())
                    .max_by(|a, b| v[*a].total_cmp(&v[*b]))
                    .map_or("–", |k| names[k])
            };
            let tv: Option<Vec<f64>> = th.map(|t| (0..4).map(|k| t[k] / lim[k]).collect());
            writeln!(
                w,
                " {}{} |",
                top(&u),
                tv.map_or(String::new(), |t| format!(" ({})", top(&t)))
            )
            .ok();
            if tk == "high" {
                ratio_ours.push(e.value("prudhomme") / e.value("nadal"));
            }
        }
    }
    let ratio_thesis: Vec<f64> = TABLE_6_6.iter().map(|(_, v)| v[1] / v[0]).collect();
    let span = |v: &[f64]| {
        let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        format!("{lo:.2}–{hi:.2}")
    };
    if !ratio_ours.is_empty() {
        writeln!(
            w,
            "\nPrud'homme factor ÷ max Y/Q on the regular-operation track: ours {} (thesis \
             Table 6.6: {}).",
            span(&ratio_ours),
            span(&ratio_thesis)
        )
        .ok();
    }
    writeln!(
        w,
        "\nWhy the values differ: (1) the car — ours is the calibrated CRH380A-derived \
         Shinkansen-like car (110 kN axle load, so the Prud'homme limit 10 + 2Q₀/3 = 46.7 kN) \
         with its own suspension, not the thesis' car data; (2) the excitation realisations — one \
         irregularity profile and one artificial accelerogram (seed, realisation 0) per run, \
         where the thesis used its own single draws, and the maxima of one realisation are \
         dominated by a few flange contacts; (3) the grid — offsets, speeds and intensities not \
         run here are `–` above. The criteria themselves follow eqs. (3.11)–(3.19) with the \
         thesis' raw evaluation: Prud'homme is |ΣY| of the two wheels of a wheelset in the \
         track's lateral axis (a flange force and the other wheel's creep force add when the \
         whole wheelset is pushed sideways) over 10 kN + 2Q₀/3 (Q₀ the static wheel load, P₀/3 \
         with P₀ the axle load), without the TSI 2 m sliding mean (`--safety-preset tsi` has it), \
         for every wheelset while the car is on the bridge.\n"
    )
    .ok();
}

/// The §6.8 trends, checked on the results.
fn trends(w: &mut String, g: &Grid, rows: &[Row], chart: &[ChartPoint]) {
    writeln!(w, "## Trends of §6.8 on these results\n").ok();
    // 1. regular operation, no earthquake: all pass at every speed
    let calm: Vec<&Row> = rows
        .iter()
        .filter(|r| r.track == "high" && r.pga_ms2 == 0.0)
        .collect();
    if !calm.is_empty() {
        let bad: Vec<String> = calm
            .iter()
            .filter(|r| !r.safe)
            .map(|r| format!("{} km/h ({})", r.speed_kmh, r.failed.join(", ")))
            .collect();
        if bad.is_empty() {
            writeln!(
                w,
                "* Regular operation limit without earthquake: every criterion passes at every \
                 speed (thesis: the same)."
            )
            .ok();
        } else {
            writeln!(
                w,
                "* Regular operation limit without earthquake: violations at {} (thesis: none).",
                bad.join("; ")
            )
            .ok();
        }
    }
    // 2. which criterion governs (lowest safe intensity) per track
    for &track in &g.tracks {
        let tk = track_key(track);
        let mut count: Vec<(String, usize)> = Vec::new();
        // every criterion violated within the grid (safe zone below the top intensity), by speeds
        let mut violated: Vec<(String, usize)> = Vec::new();
        for &v in &g.speeds_kmh {
            let pts: Vec<&ChartPoint> = chart
                .iter()
                .filter(|p| p.track == tk && p.criterion != "all" && (p.speed_kmh - v).abs() < 1e-9)
                .collect();
            let key = |p: &ChartPoint| p.max_safe_pga_ms2.unwrap_or(-1.0);
            let Some(lo) = pts.iter().map(|p| key(p)).min_by(f64::total_cmp) else {
                continue;
            };
            let top = g.intensities.last().map_or(0.0, |i| i.pga_ms2());
            for p in pts.iter().filter(|p| key(p) < top) {
                match violated.iter_mut().find(|c| c.0 == p.criterion) {
                    Some(c) => c.1 += 1,
                    None => violated.push((p.criterion.clone(), 1)),
                }
            }
            if lo >= top {
                continue; // nothing limits at this speed
            }
            for p in pts.iter().filter(|p| key(p) == lo) {
                match count.iter_mut().find(|c| c.0 == p.criterion) {
                    Some(c) => c.1 += 1,
                    None => count.push((p.criterion.clone(), 1)),
                }
            }
        }
        let listed = |mut c: Vec<(String, usize)>| -> Vec<String> {
            c.sort_by(|a, b| b.1.cmp(&a.1));
            c.iter()
                .map(|(c, n)| {
                    format!(
                        "{} ({n} of {} speeds)",
                        Criterion::from_key(c).map_or(c.as_str(), |c| c.title()),
                        g.speeds_kmh.len()
                    )
                })
                .collect()
        };
        let (list, violated) = (listed(count), listed(violated));
        writeln!(
            w,
            "* {}: the criteria that limit the safe zone: {}{} (thesis: Prud'homme for the \
             regular operation limit; Nadal, rail roll and unloading for the alert limit).",
            track_title(track),
            if list.is_empty() {
                "none (safe everywhere)".to_string()
            } else {
                list.join(", ")
            },
            if violated != list {
                format!("; violated within the grid: {}", violated.join(", "))
            } else {
                String::new()
            }
        )
        .ok();
    }
    // 3. unloading insensitive to the lateral earthquake
    if g.intensities.len() > 1 {
        for &track in &g.tracks {
            let tk = track_key(track);
            let vmax = g.speeds_kmh[g.speeds_kmh.len() - 1];
            let range = |c: &str| {
                let v: Vec<f64> = g
                    .intensities
                    .iter()
                    .filter_map(|i| envelope(rows, tk, vmax, i.pga_ms2()).map(|e| e.value(c)))
                    .collect();
                let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
                let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                (lo, hi)
            };
            let (u0, u1) = range("unloading");
            let (p0, p1) = range("prudhomme");
            let (n0, n1) = range("nadal");
            writeln!(
                w,
                "* {} at {vmax} km/h, over the intensities: unloading {u0:.2}–{u1:.2}, \
                 Prud'homme {p0:.2}–{p1:.2}, Nadal {n0:.2}–{n1:.2} (thesis Table 6.6: unloading \
                 0.72–0.90 varies least, the lateral criteria grow strongly).",
                track_title(track)
            )
            .ok();
        }
    }
    let failed: Vec<String> = rows
        .iter()
        .filter(|r| {
            r.failed
                .iter()
                .any(|f| f == super::runs_csv::NUMERICAL_FAILURE)
        })
        .map(|r| {
            format!(
                "`{}` (t = {:.4} s, {})",
                r.key, r.worst_t_s, r.worst_location
            )
        })
        .collect();
    if !failed.is_empty() {
        writeln!(
            w,
            "* {} run(s) failed numerically and count as unsafe for every criterion: {}.",
            failed.len(),
            failed.join(", ")
        )
        .ok();
    }
    // 4. share of unsafe runs by speed and by intensity
    writeln!(w, "\nShare of unsafe runs (all offsets and tracks):\n").ok();
    write!(w, "| speed (km/h) |").ok();
    for i in &g.intensities {
        write!(w, " {} |", i.label()).ok();
    }
    writeln!(w, "\n|---|{}", "---|".repeat(g.intensities.len())).ok();
    for &v in &g.speeds_kmh {
        write!(w, "| {v} |").ok();
        for i in &g.intensities {
            let sel: Vec<&Row> = rows
                .iter()
                .filter(|r| {
                    (r.speed_kmh - v).abs() < 1e-9 && (r.pga_ms2 - i.pga_ms2()).abs() < 1e-9
                })
                .collect();
            let bad = sel.iter().filter(|r| !r.safe).count();
            write!(w, " {bad}/{} |", sel.len()).ok();
        }
        writeln!(w).ok();
    }
}
