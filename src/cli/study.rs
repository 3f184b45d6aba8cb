//! `railsafe study [SCENARIO] [--method monte-carlo|deterministic] [--preset quick|thesis]
//! [--safety-preset P] [--out DIR] [--resume] [--threads N] [Monte Carlo flags]`: the
//! running-safety study of a scenario. The default method (`[study].method`) is Monte Carlo
//! over the `[ensemble]` grid (issue #8: `realisations.csv`, `fragility.csv`,
//! `fragility.png/svg`, `probabilistic_chart.png/svg`, `report.md`); the deterministic study
//! (thesis §6.8: `runs.csv`, `chart.csv`, `running_safety_chart.png/.svg`, `report.md`) runs with
//! `--method deterministic` or whenever `--preset` is given without `--method` (the presets are
//! deterministic grids). Without SCENARIO the default scenario compiled into the binary is used.

use crate::error::Result;
use crate::safety::Preset;
use crate::scenario::Scenario;
use crate::study::{self, Method, RunControl, StudyPreset, StudyRequest};
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Scenario file (TOML); default the built-in Alverca/Shinkansen scenario.
    pub scenario: Option<PathBuf>,
    /// Deterministic study grid: quick (18 runs) or thesis (§6.8: 16 speeds × 5 intensities × 5
    /// offsets × 2 tracks); default the scenario's [study].preset (quick). Without --method it
    /// selects the deterministic method.
    #[arg(long)]
    pub preset: Option<String>,
    /// Safety limits and rules: thesis, tsi, rtri, aar, china; default the scenario's [safety].preset.
    #[arg(long)]
    pub safety_preset: Option<String>,
    /// Output folder.
    #[arg(long, default_value = "out/study")]
    pub out: PathBuf,
    /// monte-carlo (fragility curves over realisations, the `[ensemble]` section) or
    /// deterministic (the §6.8 grid of --preset); default the scenario's [study].method
    /// (monte-carlo), or deterministic when --preset is given.
    #[arg(long)]
    pub method: Option<String>,
    /// Parallel runs; default the scenario's [study].threads (0 = one per core).
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// Monte Carlo flags (`--realisations`, `--backend`, `--shard`, `--seed`) and `--resume`
    /// (both methods: keep the finished runs in DIR and run only the missing ones).
    #[command(flatten)]
    pub ensemble: crate::ensemble::study::MonteCarloFlags,
    /// Monte Carlo engine: independent (each realisation on its own, rayon over realisations) or
    /// lockstep (the realisations of a batch stepped together; bit-identical results).
    #[arg(long, default_value = "independent", value_parser = ["independent", "lockstep"])]
    pub engine: String,
    /// Irregularity amplitude (overrides `excitation.irregularity.amplitude`): `psd` (as
    /// synthesised from the PSDs) or `thesis-table-6.5` (each track quality's profiles rescaled
    /// to the peaks of the thesis' Table 6.5; the study's tracks must be high and/or alert).
    #[arg(long, value_enum)]
    pub irregularity_amplitude: Option<crate::excitation::config::Amplitude>,
}

pub fn run(a: Args) -> Result<()> {
    let mut scenario = match &a.scenario {
        Some(p) => Scenario::load(p)?,
        None => Scenario::builtin(),
    };
    if let Some(amp) = a.irregularity_amplitude {
        scenario.excitation.irregularity.amplitude = amp;
    }
    if let Some(m) = &a.method {
        scenario.study.method = match m.as_str() {
            "deterministic" => Method::Deterministic,
            "monte-carlo" => Method::MonteCarlo,
            other => {
                return Err(crate::Error::input(
                    "command line",
                    "--method",
                    format!("expected deterministic or monte-carlo, got `{other}`"),
                ))
            }
        };
    } else if a.preset.is_some() {
        // the presets are grids of the deterministic study
        scenario.study.method = Method::Deterministic;
    }
    if scenario.study.method == Method::MonteCarlo {
        return monte_carlo(&scenario, &a);
    }
    let req = StudyRequest {
        preset: a
            .preset
            .as_deref()
            .map(|p| StudyPreset::parse(p, "--preset"))
            .transpose()?,
        safety_preset: a
            .safety_preset
            .as_deref()
            .map(|p| Preset::parse(p, "--safety-preset"))
            .transpose()?,
        control: RunControl {
            resume: a.ensemble.resume,
            progress: true,
            threads: a.threads,
        },
    };
    // validate the grid before asking for the engine
    scenario.study.grid(req.preset, &scenario.source_name)?;
    let engine = study::default_engine()?;
    let t0 = std::time::Instant::now();
    let o = study::run_study(&scenario, engine.as_ref(), &a.out, &req)?;
    let unsafe_runs = o.rows.iter().filter(|r| !r.safe).count();
    println!(
        "study: {} runs ({} simulated, {} resumed) in {:.1} s; {} unsafe",
        o.rows.len(),
        o.executed,
        o.skipped,
        t0.elapsed().as_secs_f64(),
        unsafe_runs
    );
    println!("wrote {}", a.out.join("report.md").display());
    Ok(())
}

/// `method = "monte-carlo"`: the ensemble engine over the `[ensemble]` grid, then fragility fits.
fn monte_carlo(scenario: &Scenario, a: &Args) -> Result<()> {
    let mut scenario = scenario.clone();
    if let Some(p) = &a.safety_preset {
        scenario.safety.preset = Preset::parse(p, "--safety-preset")?;
    }
    let scenario = &scenario;
    // Both engines give bit-identical rows. Independent is the default: measured on the default
    // scenario (30 spans, 350 km/h, PGA 2.5 m/s², 2 threads, `bench lockstep --realisations 4
    // --independent 2`), lockstep took 0.67× the throughput by wall time (0.93× by CPU time):
    // Newton dominates and failed batch steps are retaken alone.
    let lockstep = crate::ensemble::Lockstep::new();
    let direct = study::default_engine()?;
    let independent = crate::ensemble::Regenerating(direct.as_ref());
    let engine: &dyn crate::ensemble::EnsembleEngine = if a.engine == "lockstep" {
        &lockstep
    } else {
        &independent
    };
    let s = crate::ensemble::study::run_monte_carlo(
        scenario,
        engine,
        &crate::safety::ensemble_values,
        &a.ensemble,
        &a.out,
    )?;
    println!(
        "monte-carlo study: {} realisations ({} computed, {} resumed) on the {} backend in {:.1} s; fragility {}",
        s.ensemble.shard_rows,
        s.ensemble.computed,
        s.ensemble.resumed,
        s.backend,
        s.elapsed_s,
        if s.fragility_written {
            "written"
        } else {
            "not written (shard or incomplete)"
        }
    );
    println!("wrote {}", a.out.join("report.md").display());
    Ok(())
}
