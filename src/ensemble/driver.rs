//! The Monte Carlo driver: the rows of this shard, batch by batch (excitation of K rows on the
//! kernel backend), each batch's rows in parallel (rayon) through the engine and the criteria;
//! every finished row is appended to `realisations.csv` at once. At the end the file is
//! rewritten sorted by realisation, so it is identical whatever the thread count, batch size,
//! shard split (after `merge`) or resume history.
//!
//! Files in the output folder: `realisations.csv` ([`super::record`]) and `ensemble.json`
//! (the manifest: grid, seed, shard, scenario; a resume must match it).

use super::backend::KernelBackend;
use super::config::{EnsembleConfig, OnFailure};
use super::excitation::{Excitation, ExcitationPlan};
use super::record::{self, Appender, CriteriaValues, Record};
use super::sample::{parameter_column, pga_per_im, sample, Sample};
use super::shard::Shard;
use crate::dynamics::history::{RunEngine, RunHistory, RunOptions};
use crate::error::{Error, Result};
use crate::scenario::Scenario;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// An engine for ensembles: runs one row, optionally from the excitation the driver synthesised.
pub trait EnsembleEngine: Sync {
    /// Whether [`EnsembleEngine::run_row`] uses `excitation` (else the driver does not
    /// synthesise it and passes `None`).
    fn uses_excitation(&self) -> bool;
    /// Runs `scenario` with `options`; `excitation` is the row's irregularities and ground motion
    /// (identical to what the engine would generate from `(options.seed, options.realisation)` at
    /// `options.pga_ms2`, within the backend's f32 tolerance on a GPU).
    fn run_row(
        &self,
        scenario: &Scenario,
        options: &RunOptions,
        excitation: Option<&Excitation>,
    ) -> Result<RunHistory>;
    /// Runs the rows of a batch (results in the same order); the default runs them one by one
    /// in parallel. A lockstep engine ([`super::lockstep::Lockstep`]) steps them together.
    fn run_rows(&self, rows: &[Row]) -> Vec<Result<RunHistory>> {
        rows.par_iter()
            .map(|r| self.run_row(&r.scenario, &r.options, r.excitation))
            .collect()
    }
}

/// One row of a batch as the engine gets it.
pub struct Row<'a> {
    /// The row's scenario (drawn parameters applied).
    pub scenario: Scenario,
    /// Its run options.
    pub options: RunOptions,
    /// Its synthesised excitation (when the engine uses it).
    pub excitation: Option<&'a Excitation>,
}

/// A [`RunEngine`] used as an ensemble engine: it regenerates its excitation from the options.
pub struct Regenerating<'a>(pub &'a dyn RunEngine);

impl EnsembleEngine for Regenerating<'_> {
    fn uses_excitation(&self) -> bool {
        false
    }
    fn run_row(&self, s: &Scenario, o: &RunOptions, _: Option<&Excitation>) -> Result<RunHistory> {
        self.0.run(s, o)
    }
}

/// The criteria hook: a passage's histories → criterion values and pass/fail.
pub type Evaluate<'a> = &'a (dyn Fn(&Scenario, &RunHistory) -> Result<CriteriaValues> + Sync);

/// How to run.
#[derive(Debug, Clone)]
pub struct EnsembleOptions {
    /// Output folder.
    pub out_dir: PathBuf,
    /// Deterministic slice of the rows.
    pub shard: Shard,
    /// Continue the rows already in `realisations.csv`.
    pub resume: bool,
    /// Print progress to stderr.
    pub progress: bool,
    /// Stop after this many new rows (testing a killed run); None: run all.
    pub stop_after: Option<usize>,
}

/// The manifest `ensemble.json`.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Manifest {
    /// The `[ensemble]` section used.
    pub ensemble: EnsembleConfig,
    /// This folder's shard `i/n` ("1/1" unsharded).
    pub shard: String,
    /// Rows of the whole study.
    pub total: u64,
    /// Parameter columns.
    pub parameter_columns: Vec<String>,
    /// Scenario file and its TOML text (the realised scenario, defaults filled in, without the
    /// `[ensemble]` section, which is `ensemble` above).
    pub scenario_name: String,
    pub scenario_toml: String,
    /// Kernel backend of the excitation synthesis.
    pub backend: String,
}

impl Manifest {
    /// Read `dir/ensemble.json`.
    pub fn load(dir: &Path) -> Result<Manifest> {
        let p = dir.join("ensemble.json");
        let text = std::fs::read_to_string(&p).map_err(|e| {
            Error::input(
                p.display().to_string(),
                "",
                format!("cannot read the ensemble manifest ({e}): expected a folder written by a Monte Carlo study or `railsafe merge`"),
            )
        })?;
        serde_json::from_str(&text).map_err(|e| {
            Error::input(
                p.display().to_string(),
                "",
                format!("not an ensemble manifest: {e}"),
            )
        })
    }

    /// Write `dir/ensemble.json`.
    pub fn save(&self, dir: &Path) -> Result<()> {
        let p = dir.join("ensemble.json");
        let text = serde_json::to_string_pretty(self).map_err(|e| Error::Other(e.to_string()))?;
        std::fs::write(&p, text).map_err(|e| Error::io(&p, e))
    }

    /// Same study (everything but the shard, the backend and the batch size, which do not
    /// change the rows).
    pub fn same_study(&self, o: &Manifest) -> bool {
        let norm = |c: &EnsembleConfig| EnsembleConfig {
            batch: 1,
            ..c.clone()
        };
        norm(&self.ensemble) == norm(&o.ensemble)
            && self.total == o.total
            && self.parameter_columns == o.parameter_columns
            && self.scenario_toml == o.scenario_toml
    }
}

/// What a run did.
#[derive(Debug, Clone, PartialEq)]
pub struct EnsembleSummary {
    /// Rows of this shard.
    pub shard_rows: usize,
    /// Rows found in the file at start (resume).
    pub resumed: usize,
    /// Rows computed now.
    pub computed: usize,
    /// Whether the shard is complete.
    pub complete: bool,
}

/// Runs the `[ensemble]` study of `scenario` with `engine` and `evaluate` into `opts.out_dir`.
pub fn run_ensemble(
    scenario: &Scenario,
    engine: &dyn EnsembleEngine,
    evaluate: Evaluate,
    backend: &dyn KernelBackend,
    opts: &EnsembleOptions,
) -> Result<EnsembleSummary> {
    let cfg = &scenario.ensemble;
    cfg.validate(&scenario.source_name)?;
    let dir = &opts.out_dir;
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let params: Vec<String> = cfg.parameters.iter().map(parameter_column).collect();
    let header = record::header(&params);
    let manifest = Manifest {
        ensemble: cfg.clone(),
        shard: opts.shard.to_string(),
        total: cfg.total(),
        parameter_columns: params.clone(),
        scenario_name: scenario.source_name.clone(),
        scenario_toml: study_toml(scenario)?,
        backend: backend.name(),
    };
    let csv = dir.join("realisations.csv");
    let mut done = std::collections::BTreeSet::new();
    let keep = if opts.resume && csv.exists() {
        let old = Manifest::load(dir)?;
        if !old.same_study(&manifest) || old.shard != manifest.shard {
            return Err(Error::input(
                dir.join("ensemble.json").display().to_string(),
                "",
                "--resume: the folder holds a different study or shard (scenario, [ensemble] or --shard changed)",
            ));
        }
        let (h, rows, good) = record::read(&csv)?;
        if h != header {
            return Err(Error::input(
                csv.display().to_string(),
                "line 1",
                "--resume: the header differs from this study's",
            ));
        }
        done.extend(rows.keys().copied());
        Some(good)
    } else {
        None
    };
    manifest.save(dir)?;
    let resumed = done.len();
    let appender = Mutex::new(Appender::open(&csv, &header, keep)?);
    let per_im = pga_per_im(cfg, scenario)?;
    let todo: Vec<Sample> = opts
        .shard
        .rows(cfg.total())
        .filter(|r| !done.contains(r))
        .map(|r| sample(cfg, r, per_im))
        .collect();
    let shard_rows = opts.shard.rows(cfg.total()).count();
    let limit = opts.stop_after.unwrap_or(usize::MAX).min(todo.len());
    let plan = if engine.uses_excitation() {
        Some(ExcitationPlan::new(
            scenario,
            cfg.seed,
            &scenario_dir(scenario),
        )?)
    } else {
        None
    };
    let mut computed = 0;
    // rows finished by this call, for the per-row progress line
    let finished = std::sync::atomic::AtomicUsize::new(0);
    let t0 = std::time::Instant::now();
    for batch in todo[..limit].chunks(cfg.batch) {
        let excitation = match &plan {
            Some(p) => Some(p.synthesise(batch, backend)?),
            None => None,
        };
        let rows = batch
            .iter()
            .enumerate()
            .map(|(i, s)| {
                Ok(Row {
                    scenario: s.apply(cfg, scenario)?,
                    options: s.run_options(cfg.seed),
                    excitation: excitation.as_ref().map(|e| &e[i]),
                })
            })
            .collect::<Result<Vec<Row>>>()?;
        let results = engine.run_rows(&rows);
        batch
            .par_iter()
            .zip(rows.par_iter())
            .zip(results.into_par_iter())
            .map(|((s, row), result)| {
                let sc = &row.scenario;
                let criteria = match result {
                    Ok(h) => evaluate(sc, &h)?,
                    Err(Error::Numerical {
                        time_s,
                        location,
                        message,
                    }) => {
                        // name the realisation, so that `railsafe run` can reproduce it
                        let location = format!(
                            "{location}; realisation {} ({} km/h, IM {}, PGA {} m/s², offset {}/{}, \
                             seed {}, stream {})",
                            s.realisation,
                            s.speed_kmh,
                            s.im,
                            s.pga_ms2,
                            s.offset_index,
                            s.offset_count,
                            cfg.seed,
                            s.stream
                        );
                        let e = Error::Numerical {
                            time_s,
                            location,
                            message,
                        };
                        if cfg.on_numerical_failure == OnFailure::Abort {
                            return Err(e);
                        }
                        eprintln!(
                            "ensemble: {e}; recorded with NaN values ({})",
                            if cfg.on_numerical_failure == OnFailure::Unsafe {
                                "counted unsafe"
                            } else {
                                "excluded from the fragility fits"
                            }
                        );
                        CriteriaValues {
                            nadal: f64::NAN,
                            weinstock: f64::NAN,
                            prudhomme: f64::NAN,
                            rail_roll: f64::NAN,
                            unloading: f64::NAN,
                            wheel_lift_mm: f64::NAN,
                            safe: [false; 6],
                        }
                    }
                    Err(e) => return Err(e),
                };
                let line = Record {
                    sample: s.clone(),
                    seed: cfg.seed,
                    criteria,
                }
                .line();
                appender
                    .lock()
                    .map_err(|_| Error::Other("realisations.csv writer poisoned".into()))?
                    .push(&line)?;
                if opts.progress {
                    let k = 1 + finished.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    let el = t0.elapsed().as_secs_f64();
                    eprintln!(
                        "ensemble: row {}/{} of shard {} done ({:.0} s elapsed, eta {:.0} s)",
                        resumed + k,
                        shard_rows,
                        opts.shard,
                        el,
                        el / k as f64 * (limit - k) as f64
                    );
                }
                Ok(())
            })
            .collect::<Result<Vec<()>>>()?;
        computed += batch.len();
    }
    drop(appender);
    let complete = resumed + computed == shard_rows;
    if complete {
        let (_, rows, _) = record::read(&csv)?;
        record::write_sorted(&csv, &header, &rows)?;
    }
    Ok(EnsembleSummary {
        shard_rows,
        resumed,
        computed,
        complete,
    })
}

/// The scenario's TOML without its `[ensemble]` section.
fn study_toml(scenario: &Scenario) -> Result<String> {
    let s = Scenario {
        ensemble: EnsembleConfig::default(),
        ..scenario.clone()
    };
    toml::to_string(&s).map_err(|e| Error::Other(format!("scenario to TOML: {e}")))
}

/// Folder of the scenario file (for relative paths), "." for the built-in one.
pub fn scenario_dir(s: &Scenario) -> PathBuf {
    Path::new(&s.source_name)
        .parent()
        .filter(|p| !p.as_os_str().is_empty() && !s.source_name.starts_with("<builtin>"))
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from("."))
}
