//! Running-safety studies (thesis §6.8): a grid of speeds × seismic intensities × time offsets
//! (eq. 6.1) × track qualities, run in parallel and resumable, judged by the safety criteria,
//! enveloped over offsets, wheels, wheelsets and bogie sides, and summarised as the running
//! safety chart (Fig. 6.59) and Tables 6.6–6.8.
//!
//! * [`config`]: the `[study]` section and its presets (`quick`, `thesis`) → [`Grid`];
//! * [`deterministic`]: running the grid (rayon, progress bar, `runs.csv` appended per run);
//! * [`runs_csv`], [`envelope`], [`chart`], [`figures`], [`report`]: outputs.
//!
//! Outputs in the study folder: `study.json` (grid and rules, checked on `--resume`),
//! `runs.csv`, `chart.csv`, `running_safety_chart.png`/`.svg`, `report.md`, and the compared
//! criteria histories `histories/*.csv` + `figures/*.png` (as Figs. 6.47–6.58).

pub mod chart;
pub mod config;
pub mod deterministic;
pub mod envelope;
pub mod figures;
pub mod report;
pub mod runs_csv;

pub use config::{Grid, Intensity, Method, RunKey, StudyConfig, StudyPreset};
pub use deterministic::RunControl;

use crate::dynamics::history::RunEngine;
use crate::error::{Error, Result};
use crate::safety::Preset;
use crate::scenario::Scenario;
use std::path::Path;

/// The engine `railsafe study` simulates with: the direct method (thesis §4.6).
pub fn default_engine() -> Result<Box<dyn RunEngine>> {
    Ok(Box::new(crate::dynamics::direct::DirectMethod::new()))
}

/// Choices of `railsafe study` on top of the scenario's `[study]` and `[safety]` sections.
#[derive(Debug, Clone, Default)]
pub struct StudyRequest {
    /// Study preset replacing `[study].preset`.
    pub preset: Option<StudyPreset>,
    /// Safety preset replacing `[safety].preset`.
    pub safety_preset: Option<Preset>,
    /// Resume, progress, threads (threads 0 here = `[study].threads`).
    pub control: RunControl,
}

/// What a finished study produced.
#[derive(Debug, Clone)]
pub struct StudyOutcome {
    /// The grid.
    pub grid: Grid,
    /// All rows, in grid order.
    pub rows: Vec<runs_csv::Row>,
    /// Runs simulated by this call.
    pub executed: usize,
    /// Runs found finished.
    pub skipped: usize,
    /// The chart points.
    pub chart: Vec<envelope::ChartPoint>,
}

/// Runs the study of `scenario` with `engine` into `out` and writes all outputs.
pub fn run_study(
    scenario: &Scenario,
    engine: &dyn RunEngine,
    out: &Path,
    req: &StudyRequest,
) -> Result<StudyOutcome> {
    let cfg = &scenario.study;
    match cfg.method {
        Method::Deterministic => run_deterministic(scenario, engine, out, req),
        Method::MonteCarlo => run_monte_carlo(scenario, engine, out, req),
    }
}

/// `method = "monte-carlo"` needs the ensemble flags (realisations, backend, shard): it is run by
/// [`crate::ensemble::study::run_monte_carlo`] (`railsafe study` dispatches there), not here.
fn run_monte_carlo(
    scenario: &Scenario,
    _engine: &dyn RunEngine,
    _out: &Path,
    _req: &StudyRequest,
) -> Result<StudyOutcome> {
    Err(Error::input(
        scenario.source_name.as_str(),
        "study.method",
        "a monte-carlo study is run by `railsafe study` (crate::ensemble::study::run_monte_carlo); \
         run_study only runs method = \"deterministic\"",
    ))
}

/// The deterministic grid study (§6.8) and all its outputs.
pub fn run_deterministic(
    scenario: &Scenario,
    engine: &dyn RunEngine,
    out: &Path,
    req: &StudyRequest,
) -> Result<StudyOutcome> {
    let file = scenario.source_name.as_str();
    let cfg = &scenario.study;
    let grid = cfg.grid(req.preset, file)?;
    let rules = scenario.safety.rules(req.safety_preset, file)?;
    std::fs::create_dir_all(out).map_err(|e| Error::io(out, e))?;
    // every track of the grid must have valid irregularity settings (e.g. the thesis amplitude
    // exists for high and alert only), checked before any run
    let irr = &scenario.excitation.irregularity;
    for &t in &grid.tracks {
        let mut at_track = irr.clone();
        at_track.quality = t;
        at_track
            .options()
            .map_err(|e| Error::input(file, "study.tracks", format!("track {t:?}: {e}")))?;
    }
    let amplitude = irr.amplitude;
    let meta =
        serde_json::json!({ "scenario": file, "grid": grid, "rules": rules, "irregularity": irr });
    let meta_path = out.join("study.json");
    if req.control.resume && meta_path.exists() {
        let old: serde_json::Value = std::fs::read_to_string(&meta_path)
            .ok()
            .and_then(|t| serde_json::from_str(&t).ok())
            .unwrap_or_default();
        // the finished runs depend on the irregularity settings too (folders written before
        // they were recorded are not checked for them)
        let irregularity_differs = old
            .get("irregularity")
            .is_some_and(|o| Some(o) != meta.get("irregularity"));
        if old.get("grid") != meta.get("grid")
            || old.get("rules") != meta.get("rules")
            || irregularity_differs
        {
            return Err(Error::input(
                meta_path.display().to_string(),
                "grid",
                "the study in this folder has another grid, other safety rules or other \
                 track-irregularity settings (e.g. another irregularity amplitude); resume it \
                 with the same scenario and presets, or use another --out",
            ));
        }
    }
    let text = serde_json::to_string_pretty(&meta).map_err(|e| Error::Other(e.to_string()))?;
    std::fs::write(&meta_path, text).map_err(|e| Error::io(&meta_path, e))?;
    let mut ctl = req.control.clone();
    if ctl.threads == 0 {
        ctl.threads = cfg.threads;
    }
    let t0 = std::time::Instant::now();
    let runs = deterministic::run(scenario, &grid, &rules, engine, out, &ctl)?;
    let elapsed_s = t0.elapsed().as_secs_f64();
    let governing = rules.governing();
    let points = envelope::chart(&grid, &runs.rows, &governing);
    chart::write_csv(&out.join("chart.csv"), &points)?;
    chart::plot(out, &grid, &points)?;
    let figures = figures::plot_all(out, &grid, &rules)?;
    let preset = req.preset.unwrap_or(cfg.preset);
    report::write(
        &out.join("report.md"),
        &report::ReportInputs {
            scenario: file,
            preset: preset.key(),
            grid: &grid,
            rules: &rules,
            executed: runs.executed,
            skipped: runs.skipped,
            elapsed_s,
            figures: &figures,
            amplitude,
        },
        &runs.rows,
        &points,
    )?;
    Ok(StudyOutcome {
        grid,
        rows: runs.rows,
        executed: runs.executed,
        skipped: runs.skipped,
        chart: points,
    })
}
