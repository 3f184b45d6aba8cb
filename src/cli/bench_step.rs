//! `railsafe bench step`: one
//! realisation of the default scenario with one car at 350 km/h, Δt = 0.004 s, without earthquake;
//! prints the real-time factor (wall ÷ simulated) and the per-stage breakdown of the direct method.

use crate::dynamics::direct::{simulate_full, RunSummary};
use crate::dynamics::history::RunOptions;
use crate::error::{Error, Result};
use crate::scenario::Scenario;
use std::path::PathBuf;

/// Arguments of `bench step`.
#[derive(Debug, clap::Args)]
#[command(
    after_help = "Example:\n  railsafe bench step --cars 1 --speed-kmh 350\n  railsafe bench step --spans 3 --json out/bench_step.json"
)]
pub struct StepArgs {
    #[command(flatten)]
    pub passage: PassageArgs,
    /// Also write the summary as JSON here.
    #[arg(long)]
    pub json: Option<PathBuf>,
}

/// The passage of a benchmark (shared by `bench step` and `bench lockstep`).
#[derive(Debug, clap::Args)]
pub struct PassageArgs {
    /// Scenario file; default: the built-in default scenario.
    #[arg(long)]
    pub scenario: Option<PathBuf>,
    /// Train speed, km/h.
    #[arg(long, default_value_t = 350.0)]
    pub speed_kmh: f64,
    /// Number of cars.
    #[arg(long, default_value_t = 1)]
    pub cars: usize,
    /// Number of spans (overrides the scenario; default: the scenario's 30).
    #[arg(long)]
    pub spans: Option<usize>,
    /// Simulated duration, s (default: the whole passage).
    #[arg(long)]
    pub duration_s: Option<f64>,
}

impl PassageArgs {
    /// The scenario with these cars, spans and duration (and the earthquake off unless `seismic`).
    pub fn scenario(&self, seismic: bool) -> Result<Scenario> {
        let mut sc = match &self.scenario {
            Some(p) => Scenario::load(p)?,
            None => Scenario::builtin(),
        };
        if self.cars == 0 {
            return Err(Error::input("<cli>", "--cars", "expected at least one car"));
        }
        sc.train.cars = self.cars;
        if let Some(n) = self.spans {
            if n == 0 {
                return Err(Error::input(
                    "<cli>",
                    "--spans",
                    "expected at least one span",
                ));
            }
            sc.structure.viaduct.spans = n;
        }
        if !seismic {
            sc.excitation.seismic.enabled = false;
        }
        sc.solver.duration_s = self.duration_s;
        sc.validate()?;
        Ok(sc)
    }
}

/// Prints a summary's timing block.
pub fn print_breakdown(s: &RunSummary) {
    let b = &s.stage_s;
    println!(
        "structure DOF {}, vehicle DOF {}, {} steps, simulated {:.3} s, wall {:.2} s, real-time factor {:.3}",
        s.dof_structure, s.dof_vehicle, s.steps, s.simulated_time_s, s.wall_time_s, s.real_time_factor
    );
    println!(
        "Newton iterations/step mean {:.2} max {}, cut-backs {}, rail flexibility columns {}",
        s.newton_iterations_mean, s.newton_iterations_max, s.cutbacks, s.flexibility_solves
    );
    println!(
        "factor L: {} entries, mean elimination-tree path from the coupled DOFs {}",
        s.factor_nnz,
        s.factor_mean_path
            .map_or("(supernodal factor)".into(), |p| format!("{p:.0} columns"))
    );
    let rows = [
        ("setup (model, table, loads)", b.setup),
        ("static equilibrium", b.static_equilibrium),
        ("factorisation", b.factorisation),
        ("assembly (rhs, Z_SS)", b.assembly),
        ("structure solves (pred.+corr.)", b.structure_solve),
        ("flexibility columns", b.flexibility_columns),
        ("contact search (table)", b.contact_search),
        ("creep", b.creep),
        ("coupled Newton solves", b.coupled_solve),
        ("update", b.update),
    ];
    for (name, v) in rows {
        println!(
            "  {name:<30} {v:>9.3} s  {:>6.1} %  {:>8.3} ms/step",
            100.0 * v / s.wall_time_s.max(1e-12),
            1e3 * v / (s.steps.max(1) as f64)
        );
    }
}

/// Runs the benchmark.
pub fn run(a: StepArgs) -> Result<()> {
    let sc = a.passage.scenario(false)?;
    let opt = RunOptions {
        speed_kmh: a.passage.speed_kmh,
        no_earthquake: true,
        ..Default::default()
    };
    let run = simulate_full(&sc, &opt, false)?;
    print_breakdown(&run.summary);
    if let Some(p) = &a.json {
        if let Some(d) = p.parent() {
            std::fs::create_dir_all(d).map_err(|e| Error::io(d, e))?;
        }
        let t =
            serde_json::to_string_pretty(&run.summary).map_err(|e| Error::Other(e.to_string()))?;
        std::fs::write(p, t).map_err(|e| Error::io(p, e))?;
    }
    if let Some(f) = &run.summary.failure {
        return Err(f.in_context("bench step"));
    }
    Ok(())
}
