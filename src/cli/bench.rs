//! `railsafe bench`: headless benchmarks, one subcommand each (`kernels`: ensemble kernels;
//! `step`: one passage of the direct method, [`super::bench_step`]; `lockstep`: the lockstep
//! ensemble engine against independent runs, [`super::bench_lockstep`]).
use crate::ensemble::kernel_bench::{bench_kernels, KernelBenchRecord};
use crate::ensemble::{CpuBackend, KernelBackend};
use crate::error::{Error, Result};
use crate::gpu::GpuBackend;
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(subcommand)]
    pub command: BenchCommand,
}

#[derive(Debug, clap::Subcommand)]
pub enum BenchCommand {
    /// Evaluations per second of the ensemble kernels (contact table, Hertz + creep table,
    /// irregularity, accelerogram, one lockstep contact step) on the CPU and/or GPU backend.
    Kernels(KernelsArgs),
    /// Real-time factor and per-stage time of one passage by the direct method (one car by default).
    Step(super::bench_step::StepArgs),
    /// Throughput of K realisations in lockstep against independent runs (issue 8).
    Lockstep(super::bench_lockstep::LockstepArgs),
}

#[derive(Debug, clap::Args)]
#[command(
    after_help = "Example:\n  railsafe bench kernels --backend both --batch 1000000 --json kernels.json"
)]
pub struct KernelsArgs {
    /// cpu | gpu | both (gpu without an adapter is an error; both skips the GPU with a note).
    #[arg(long, default_value = "both")]
    pub backend: String,
    /// Evaluations per call of kernels 1–2 (wheelset poses / contacts); kernels 3–4 use
    /// batch/10⁵ realisations (1–256).
    #[arg(long, default_value_t = 1_000_000)]
    pub batch: usize,
    /// Timed repetitions (best one reported).
    #[arg(long, default_value_t = 3)]
    pub reps: usize,
    /// Write the records as a JSON array of {kernel, backend, adapter, batch, evals_per_s,
    /// max_rel_diff_vs_cpu}.
    #[arg(long)]
    pub json: Option<PathBuf>,
}

pub fn run(a: Args) -> Result<()> {
    match a.command {
        BenchCommand::Kernels(k) => kernels(k),
        BenchCommand::Step(s) => super::bench_step::run(s),
        BenchCommand::Lockstep(l) => super::bench_lockstep::run(l),
    }
}

fn kernels(a: KernelsArgs) -> Result<()> {
    let (cpu, gpu) = match a.backend.as_str() {
        "cpu" => (true, false),
        "gpu" => (false, true),
        "both" => (true, true),
        s => {
            return Err(Error::input(
                "command line",
                "--backend",
                format!("expected cpu, gpu or both, got `{s}`"),
            ))
        }
    };
    if a.batch < 2 {
        return Err(Error::input(
            "command line",
            "--batch",
            "expected at least 2 evaluations",
        ));
    }
    if a.reps == 0 {
        return Err(Error::input(
            "command line",
            "--reps",
            "expected at least 1 timed repetition",
        ));
    }
    let mut rows: Vec<KernelBenchRecord> = Vec::new();
    if cpu {
        rows.extend(bench_kernels(
            &CpuBackend as &dyn KernelBackend,
            "cpu",
            a.batch,
            a.reps,
        )?);
    }
    if gpu {
        match GpuBackend::new()? {
            Some(g) => rows.extend(bench_kernels(&g, "gpu", a.batch, a.reps)?),
            None if a.backend == "both" => eprintln!("GPU skipped: no adapter"),
            None => {
                return Err(Error::input(
                    "command line",
                    "--backend gpu",
                    "no GPU adapter found (install a Vulkan driver, e.g. lavapipe)",
                ))
            }
        }
    }
    println!(
        "{:<17} {:<4} {:>10} {:>14} {:>12}  adapter",
        "kernel", "", "batch", "evals/s", "rel diff"
    );
    for r in &rows {
        println!(
            "{:<17} {:<4} {:>10} {:>14.4e} {:>12.3e}  {}",
            r.kernel, r.backend, r.batch, r.evals_per_s, r.max_rel_diff_vs_cpu, r.adapter
        );
    }
    if let Some(p) = &a.json {
        let text = serde_json::to_string_pretty(&rows).map_err(|e| Error::Other(e.to_string()))?;
        std::fs::write(p, text).map_err(|e| Error::io(p, e))?;
    }
    Ok(())
}
