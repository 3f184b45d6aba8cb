//! Command-line interface: one file per subcommand, each with its clap `Args` and a `run`.
//!
//! Exit codes: 0 success, 2 bad input (scenario, profile, record, CLI value), 3 numerical failure,
//! 1 anything else.

use clap::{Parser, Subcommand};

pub mod accelerogram;
pub mod bench;
pub mod bench_lockstep;
pub mod bench_step;
pub mod conicity;
pub mod creep;
pub mod creep_table;
pub mod criteria;
pub mod fragility;
pub mod geometry;
pub mod irregularity;
pub mod merge;
pub mod modal;
pub mod pier;
pub mod run;
pub mod spectrum;
pub mod study;
pub mod validate;

#[derive(Debug, Parser)]
#[command(
    name = "railsafe",
    version,
    about = "Running safety of trains on bridges under track irregularities and earthquakes",
    long_about = "railsafe models a viaduct (beams, springs, masses), the track and the train (rigid bodies, \
nonlinear suspensions), couples them through wheel-rail contact and evaluates derailment criteria.\n\n\
Units: SI inside; millimetres or km/h only where a flag says so (e.g. --y-mm, --speed-kmh).",
    after_help = "Example:\n  railsafe modal scenarios/alverca-shinkansen.toml --part bridge --modes 10 --out out/modal"
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Natural frequencies and mode shapes of the bridge or the vehicle.
    Modal(modal::Args),
    /// Seismic behaviour of the piers: pushover and effective-stiffness calibration (thesis §3.4, §6.4).
    Pier(pier::Args),
    /// Rail irregularity profiles from a track PSD (CSV, Welch PSD check, plots).
    Irregularity(irregularity::Args),
    /// Spectrum-compatible artificial accelerogram (EN 1998-1 target).
    Accelerogram(accelerogram::Args),
    /// Response spectrum of a recorded or generated ground motion.
    Spectrum(spectrum::Args),
    /// Wheel-rail contact points of a rigid wheelset over lateral positions (Manchester benchmark).
    Geometry(geometry::Args),
    /// EN 15302 equivalent conicity of a wheel/rail pair versus wheelset amplitude.
    Conicity(conicity::Args),
    /// Creep forces of one contact ellipse over a creepage sweep (linear, Polach, FASTSIM, table).
    Creep(creep::Args),
    /// Build or inspect creep-force tables (book of tables).
    CreepTable(creep_table::Args),
    /// Derailment criteria of a finished run (Nadal, Prud'homme, rail roll, unloading, …).
    Criteria(criteria::Args),
    /// Running-safety study: Monte Carlo fragility curves (default) or the deterministic §6.8 grid
    /// (`--method deterministic`, `--preset quick|thesis`).
    Study(study::Args),
    /// Validation cases (moving force, sprung mass, hunting, …): validation.json and report.md.
    Validate(validate::Args),
    /// Headless benchmarks (`bench kernels`: the ensemble kernels on CPU/GPU; `bench step`: one passage).
    Bench(bench::Args),
    /// Combine the shard folders of an ensemble study and refit its fragility curves.
    Merge(merge::Args),
    /// Refit fragility curves, probabilistic chart and report from an ensemble folder.
    Fragility(fragility::Args),
    /// One train passage over the viaduct by the direct method (contact forces, deck and vehicle response).
    Run(run::Args),
}

/// Parse the command line, run, and return the process exit code.
pub fn main() -> i32 {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return code;
        }
    };
    let result = match cli.command {
        Command::Modal(a) => modal::run(a),
        Command::Pier(a) => pier::run(a),
        Command::Irregularity(a) => irregularity::run(a),
        Command::Accelerogram(a) => accelerogram::run(a),
        Command::Spectrum(a) => spectrum::run(a),
        Command::Geometry(a) => geometry::run(a),
        Command::Conicity(a) => conicity::run(a),
        Command::Creep(a) => creep::run(a),
        Command::CreepTable(a) => creep_table::run(a),
        Command::Criteria(a) => criteria::run(a),
        Command::Study(a) => study::run(a),
        Command::Validate(a) => validate::run(a),
        Command::Bench(a) => bench::run(a),
        Command::Merge(a) => merge::run(a),
        Command::Fragility(a) => fragility::run(a),
        Command::Run(a) => run::run(a),
    };
    match result {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("error: {e}");
            e.exit_code()
        }
    }
}
