//! `railsafe bench lockstep`: throughput of the lockstep ensemble engine (issue 8) against
//! independent runs. K realisations of one Monte Carlo cell (speed, PGA; the time offsets,
//! irregularities and accelerograms of rows 0..K of the `[ensemble]` sampling) run in lockstep;
//! the first N of them are also run independently as `railsafe run` does (each with its own
//! set-up, contact table, factorisation and flexibility columns, N in parallel), and the ratio
//! of the per-realisation wall times is printed, with the largest difference of the histories.

use crate::dynamics::direct::{simulate_full, simulate_lockstep, RunSummary};
use crate::dynamics::hht::StageTimers;
use crate::dynamics::history::RunHistory;
use crate::ensemble::sample::{pga_per_im, sample};
use crate::error::{Error, Result};
use rayon::prelude::*;
use serde::Serialize;
use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `bench lockstep`.
#[derive(Debug, clap::Args)]
#[command(
    after_help = "Example:\n  railsafe bench lockstep --realisations 64 --spans 3 --json out/bench_lockstep.json"
)]
pub struct LockstepArgs {
    /// Realisations K run in lockstep.
    #[arg(long, default_value_t = 64)]
    pub realisations: usize,
    /// Independent runs N measured (the first N realisations; the throughput is per run).
    #[arg(long, default_value_t = 4)]
    pub independent: usize,
    #[command(flatten)]
    pub passage: super::bench_step::PassageArgs,
    /// Peak ground acceleration, m/s² (0: no earthquake).
    #[arg(long, default_value_t = 1.6)]
    pub pga_ms2: f64,
    /// Also write the record as JSON here.
    #[arg(long)]
    pub json: Option<PathBuf>,
}

/// Per-stage wall times [s per realisation].
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct Stages {
    pub setup: f64,
    pub factorisation: f64,
    pub assembly: f64,
    pub structure_solve: f64,
    pub contact_and_creep: f64,
    pub coupled_solve: f64,
    pub update: f64,
}

/// What the benchmark measured.
#[derive(Debug, Clone, Serialize)]
pub struct LockstepRecord {
    /// Realisations in lockstep K and independent runs N.
    pub realisations: usize,
    pub independent_runs: usize,
    /// Spans of the viaduct, speed [km/h], PGA [m/s²], threads.
    pub spans: usize,
    pub speed_kmh: f64,
    pub pga_ms2: f64,
    pub threads: usize,
    /// Wall times [s]: the lockstep batch, the N independent runs.
    pub lockstep_wall_s: f64,
    pub independent_wall_s: f64,
    /// Wall time per realisation [s].
    pub lockstep_per_realisation_s: f64,
    pub independent_per_realisation_s: f64,
    /// Throughput ratio lockstep ÷ independent (wall time per realisation).
    pub ratio: f64,
    /// CPU time of the process [s] (user + system, all threads) in the lockstep batch and in the
    /// independent runs, and the ratio per realisation: the throughput on a machine shared with
    /// other work, where wall times also count the time the threads waited for a core.
    pub lockstep_cpu_s: f64,
    pub independent_cpu_s: f64,
    pub cpu_ratio: f64,
    /// Largest |Δ| of the wheel forces [N] and displacements [m] over the N compared histories,
    /// and whether they are bit-identical.
    pub max_abs_diff_force_n: f64,
    pub max_abs_diff_disp_m: f64,
    pub identical: bool,
    /// Steps taken alone (cut-backs).
    pub fallback_steps: usize,
    /// Stage times per realisation.
    pub lockstep_stages: Stages,
    pub independent_stages: Stages,
}

fn stages_of(t: &StageTimers, setup: f64, contact: f64, k: f64) -> Stages {
    let s = |d: std::time::Duration| d.as_secs_f64() / k;
    Stages {
        setup: setup / k,
        factorisation: s(t.factorisation),
        assembly: s(t.assembly),
        structure_solve: s(t.structure_solve),
        contact_and_creep: contact / k,
        coupled_solve: s(t.coupled_solve),
        update: s(t.update),
    }
}

fn independent_stages(runs: &[RunSummary]) -> Stages {
    let k = runs.len().max(1) as f64;
    let mut o = Stages::default();
    for r in runs {
        let b = &r.stage_s;
        o.setup += (b.setup + b.static_equilibrium) / k;
        o.factorisation += b.factorisation / k;
        o.assembly += (b.assembly + b.flexibility_columns) / k;
        o.structure_solve += b.structure_solve / k;
        o.contact_and_creep += (b.contact_search + b.creep) / k;
        o.coupled_solve += b.coupled_solve / k;
        o.update += b.update / k;
    }
    o
}

/// Largest |Δ| of forces and displacements between two histories (∞ when their shapes differ).
fn diff(a: &RunHistory, b: &RunHistory) -> (f64, f64) {
    if a.t != b.t || a.wheels.len() != b.wheels.len() {
        return (f64::INFINITY, f64::INFINITY);
    }
    let m = |x: &[f64], y: &[f64]| {
        x.iter().zip(y).fold(0.0f64, |m, (p, q)| {
            m.max(if p == q { 0.0 } else { (p - q).abs() })
        })
    };
    let (mut f, mut d) = (0.0f64, 0.0f64);
    for (u, v) in a.wheels.iter().zip(&b.wheels) {
        f = f.max(m(&u.q_n, &v.q_n)).max(m(&u.y_n, &v.y_n));
        d = d.max(m(&u.dy_m, &v.dy_m)).max(m(&u.dz_m, &v.dz_m));
    }
    (f, d)
}

/// Runs the benchmark.
pub fn run(a: LockstepArgs) -> Result<()> {
    if a.realisations < 1 || a.independent < 1 || a.independent > a.realisations {
        return Err(Error::input(
            "command line",
            "--realisations/--independent",
            "expected 1 ≤ independent ≤ realisations",
        ));
    }
    let sc = a.passage.scenario(true)?;
    let mut cfg = sc.ensemble.clone();
    cfg.speeds_kmh = vec![a.passage.speed_kmh];
    cfg.im_levels = vec![a.pga_ms2];
    cfg.realisations = a.realisations;
    cfg.parameters.clear();
    let per_im = pga_per_im(&cfg, &sc)?;
    let opts: Vec<_> = (0..a.realisations as u64)
        .map(|r| sample(&cfg, r, per_im).run_options(cfg.seed))
        .collect();

    eprintln!(
        "bench lockstep: {} realisations in lockstep ({} spans, {} km/h, PGA {} m/s²)…",
        a.realisations, sc.structure.viaduct.spans, a.passage.speed_kmh, a.pga_ms2
    );
    let (t0, c0) = (Instant::now(), cpu_s());
    let lock = simulate_lockstep(&sc, &opts, None)?;
    let (lockstep_wall_s, lockstep_cpu_s) = (t0.elapsed().as_secs_f64(), cpu_s() - c0);
    eprintln!("bench lockstep: {} independent runs…", a.independent);
    let (t0, c0) = (Instant::now(), cpu_s());
    let indep: Vec<Result<crate::dynamics::direct::DirectRun>> = opts[..a.independent]
        .par_iter()
        .map(|o| simulate_full(&sc, o, false))
        .collect();
    let (independent_wall_s, independent_cpu_s) = (t0.elapsed().as_secs_f64(), cpu_s() - c0);
    let (mut df, mut dd) = (0.0f64, 0.0f64);
    let mut summaries = Vec::new();
    for (i, r) in indep.into_iter().enumerate() {
        let r = r?;
        match (&lock.histories[i], &r.summary.failure) {
            (Ok(h), None) => {
                let (f, d) = diff(h, &r.history);
                df = df.max(f);
                dd = dd.max(d);
            }
            (Err(_), Some(_)) => {}
            _ => {
                df = f64::INFINITY;
                dd = f64::INFINITY;
            }
        }
        summaries.push(r.summary);
    }
    let k = a.realisations as f64;
    let rec = LockstepRecord {
        realisations: a.realisations,
        independent_runs: a.independent,
        spans: sc.structure.viaduct.spans,
        speed_kmh: a.passage.speed_kmh,
        pga_ms2: a.pga_ms2,
        threads: rayon::current_num_threads(),
        lockstep_wall_s,
        independent_wall_s,
        lockstep_per_realisation_s: lockstep_wall_s / k,
        independent_per_realisation_s: independent_wall_s / a.independent as f64,
        ratio: (independent_wall_s / a.independent as f64) / (lockstep_wall_s / k),
        lockstep_cpu_s,
        independent_cpu_s,
        cpu_ratio: (independent_cpu_s / a.independent as f64) / (lockstep_cpu_s / k),
        max_abs_diff_force_n: df,
        max_abs_diff_disp_m: dd,
        identical: df == 0.0 && dd == 0.0,
        fallback_steps: lock.fallback_steps,
        lockstep_stages: stages_of(&lock.timers, lock.setup_s, lock.contact_s, k),
        independent_stages: independent_stages(&summaries),
    };
    print_record(&rec);
    if let Some(p) = &a.json {
        if let Some(d) = p.parent() {
            std::fs::create_dir_all(d).map_err(|e| Error::io(d, e))?;
        }
        let t = serde_json::to_string_pretty(&rec).map_err(|e| Error::Other(e.to_string()))?;
        std::fs::write(p, t).map_err(|e| Error::io(p, e))?;
    }
    Ok(())
}

/// CPU time of this process [s] (user + system, all threads; Linux `/proc/self/stat`, in the
/// fixed 100 Hz clock ticks of its ABI); NaN elsewhere.
fn cpu_s() -> f64 {
    let Ok(text) = std::fs::read_to_string("/proc/self/stat") else {
        return f64::NAN;
    };
    // the fields after the command name (which may hold spaces) in parentheses
    let rest = text.rsplit_once(')').map_or("", |(_, r)| r);
    let f: Vec<&str> = rest.split_whitespace().collect();
    let tick = |i: usize| {
        f.get(i)
            .and_then(|v| v.parse::<f64>().ok())
            .unwrap_or(f64::NAN)
    };
    // utime and stime are fields 14 and 15 of the line, 12 and 13 after the name
    (tick(11) + tick(12)) / 100.0
}

fn print_record(r: &LockstepRecord) {
    println!(
        "lockstep: {} realisations in {:.2} s ({:.3} s each); independent: {} runs in {:.2} s ({:.3} s each); {} threads",
        r.realisations,
        r.lockstep_wall_s,
        r.lockstep_per_realisation_s,
        r.independent_runs,
        r.independent_wall_s,
        r.independent_per_realisation_s,
        r.threads
    );
    println!(
        "throughput ratio lockstep / independent: {:.2}x by wall time, {:.2}x by CPU time ({:.1} s vs {:.1} s of CPU)",
        r.ratio, r.cpu_ratio, r.lockstep_cpu_s, r.independent_cpu_s
    );
    println!(
        "histories {} (max |dF| {:.3e} N, |du| {:.3e} m); {} steps taken alone",
        if r.identical {
            "bit-identical"
        } else {
            "differ"
        },
        r.max_abs_diff_force_n,
        r.max_abs_diff_disp_m,
        r.fallback_steps
    );
    println!("per realisation [s] (stage times summed over threads):");
    println!("  {:<22} {:>10} {:>12}", "stage", "lockstep", "independent");
    let (l, i) = (&r.lockstep_stages, &r.independent_stages);
    for (name, a, b) in [
        ("setup + statics", l.setup, i.setup),
        ("factorisation", l.factorisation, i.factorisation),
        ("assembly (+flex cols)", l.assembly, i.assembly),
        ("structure solves", l.structure_solve, i.structure_solve),
        ("contact + creep", l.contact_and_creep, i.contact_and_creep),
        ("coupled Newton", l.coupled_solve, i.coupled_solve),
        ("update", l.update, i.update),
    ] {
        println!("  {name:<22} {a:>10.4} {b:>12.4}");
    }
}
