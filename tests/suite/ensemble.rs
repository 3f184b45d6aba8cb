//! Monte Carlo ensemble engine (issue 8) with synthetic engines: the lognormal MLE on data drawn
//! from a known fragility, shard/merge and resume identity, thread/batch independence, the
//! batched excitation against the per-realisation generators, and CPU/GPU agreement.

use railsafe::dynamics::history::{RunEngine, RunHistory, RunOptions, WheelHistory};
use railsafe::ensemble::config::{Apply, Distribution, EnsembleConfig, ParameterSpec};
use railsafe::ensemble::excitation::{Excitation, ExcitationPlan};
use railsafe::ensemble::fragility::{bootstrap, fit_lognormal, normal_cdf, percentile, LevelCount};
use railsafe::ensemble::merge::merge;
use railsafe::ensemble::sample::{pga_per_im, sample};
use railsafe::ensemble::study_output::write_fragility;
use railsafe::ensemble::{
    run_ensemble, CpuBackend, CriteriaValues, EnsembleEngine, EnsembleOptions, KernelBackend,
    Regenerating, Shard,
};
use railsafe::model::vehicle::car::Side;
use railsafe::scenario::Scenario;
use railsafe::util::rng::{stream, Purpose};
use rand::Rng;
use rand_distr::{Binomial, Distribution as _};
use std::path::Path;

/// True fragility of the synthetic engine: the capacity of stream index s is lognormal
/// (θ = 1.5 m/s², β = 0.4), and Nadal Y/Q = 0.8 · PGA / capacity.
const THETA: f64 = 1.5;
const BETA: f64 = 0.4;

fn capacity(seed: u64, s: u64) -> f64 {
    let u: f64 = stream(seed, s, Purpose::Test).random_range(1e-9..1.0 - 1e-9);
    // inverse of Φ by bisection (test-local, independent of the library's quantile)
    let (mut lo, mut hi) = (-10.0, 10.0);
    for _ in 0..100 {
        let m = 0.5 * (lo + hi);
        if normal_cdf(m) < u {
            lo = m
        } else {
            hi = m
        }
    }
    THETA * (BETA * 0.5 * (lo + hi)).exp()
}

fn history(yq: f64, o: &RunOptions) -> RunHistory {
    let q = 1.0e5;
    RunHistory {
        t: vec![0.0, 0.01, 0.02],
        wheels: vec![WheelHistory {
            y_n: vec![0.0, yq * q, 0.5 * yq * q],
            ..WheelHistory::steady(1, 1, Side::Left, q, 3)
        }],
        bridge_entry_s: 0.0,
        bridge_exit_s: 0.02,
        speed_kmh: o.speed_kmh,
        pga_ms2: o.pga_ms2.unwrap_or(0.0),
    }
}

/// Regenerating engine: Y/Q from the options only (speed adds a small term).
struct Synthetic;

impl RunEngine for Synthetic {
    fn run(&self, _: &Scenario, o: &RunOptions) -> railsafe::Result<RunHistory> {
        let pga = o.pga_ms2.unwrap_or(0.0);
        let yq = 0.8 * pga / capacity(o.seed, o.realisation)
            + 1e-4 * o.speed_kmh / 350.0
            + 1e-6 * o.offset_index as f64 / o.offset_count as f64;
        Ok(history(yq, o))
    }
}

/// Criteria of the synthetic histories: Nadal limit 0.8, Weinstock 1.2, the rest scaled.
fn evaluate(_: &Scenario, h: &RunHistory) -> railsafe::Result<CriteriaValues> {
    let w = &h.wheels[0];
    let nadal = w
        .y_n
        .iter()
        .zip(&w.q_n)
        .fold(0.0f64, |m, (y, q)| m.max(y / q));
    let c = CriteriaValues {
        nadal,
        weinstock: 1.1 * nadal,
        prudhomme: nadal * w.static_load_n,
        rail_roll: 0.5 * nadal,
        unloading: 0.3 * nadal,
        wheel_lift_mm: 0.0,
        safe: [
            nadal < 0.8,
            1.1 * nadal < 1.2,
            nadal * w.static_load_n < 0.9e5,
            true,
            true,
            true,
        ],
    };
    Ok(c)
}

fn scenario(realisations: usize) -> Scenario {
    let mut s = Scenario::builtin();
    s.ensemble = EnsembleConfig {
        realisations,
        speeds_kmh: vec![200.0, 300.0],
        im_levels: vec![0.0, 0.5, 1.0, 1.5, 2.0, 3.0],
        batch: 16,
        bootstrap: 50,
        ..Default::default()
    };
    s
}

fn opts(dir: &Path, shard: Shard) -> EnsembleOptions {
    EnsembleOptions {
        out_dir: dir.to_path_buf(),
        shard,
        resume: false,
        progress: false,
        stop_after: None,
    }
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap()
}

// MLE validation (Baker 2015 binomial likelihood) on data drawn from a known lognormal:
// θ = 0.9, β = 0.35, 8 levels × 150 independent trials. Tolerances 3 standard errors:
// SE(ln θ) ≈ β/√(N·φ̄) ≈ 0.015 → 5 %; SE(β)/β ≈ 0.05 → 15 %.
#[test]
fn mle_recovers_a_known_lognormal_and_bootstrap_covers_it() {
    let (theta, beta) = (0.9, 0.35);
    for seed in [1u64, 2, 3] {
        let mut rng = stream(seed, 0, Purpose::Test);
        let levels: Vec<LevelCount> = (1..=8)
            .map(|i| {
                let im = 0.2 * i as f64;
                let p = normal_cdf((im / theta).ln() / beta);
                let z = Binomial::new(150, p).unwrap().sample(&mut rng) as usize;
                LevelCount {
                    im,
                    n: 150,
                    unsafe_: z,
                }
            })
            .collect();
        let f = fit_lognormal(&levels).expect("a fit exists");
        assert!(
            (f.theta / theta - 1.0).abs() < 0.05,
            "seed {seed}: θ = {}",
            f.theta
        );
        assert!(
            (f.beta / beta - 1.0).abs() < 0.15,
            "seed {seed}: β = {}",
            f.beta
        );
        let b: Vec<f64> = bootstrap(&levels, 200, seed)
            .iter()
            .map(|f| f.theta)
            .collect();
        let (lo, hi) = (percentile(&b, 0.005), percentile(&b, 0.995));
        assert!(
            lo < theta && theta < hi,
            "seed {seed}: 99 % CI [{lo}, {hi}]"
        );
    }
    // No unsafe realisation, or only unsafe ones: no MLE.
    let none = [LevelCount {
        im: 1.0,
        n: 10,
        unsafe_: 0,
    }];
    assert!(fit_lognormal(&none).is_none());
    let all = [LevelCount {
        im: 1.0,
        n: 10,
        unsafe_: 10,
    }];
    assert!(fit_lognormal(&all).is_none());
}

// Whole pipeline: the engine's true fragility (θ = 1.5, β = 0.4) is recovered from 60
// realisations per cell. With common random numbers the fit is that of the empirical CDF of
// 60 capacities: SE(ln θ) ≈ 1.25 β/√60 ≈ 0.065 → tolerance 20 % (3 SE); β within 40 %.
#[test]
fn shards_merge_and_resume_reproduce_the_unsharded_run_and_its_fragility() {
    let tmp = tempfile::tempdir().unwrap();
    let s = scenario(60);
    let full = tmp.path().join("full");
    let sum = run_ensemble(
        &s,
        &Regenerating(&Synthetic),
        &evaluate,
        &CpuBackend,
        &opts(&full, Shard::default()),
    )
    .unwrap();
    assert!(sum.complete && sum.computed == 720);
    let groups = write_fragility(&full, &full).unwrap();
    let nadal: Vec<_> = groups.iter().filter(|g| g.criterion == "nadal").collect();
    assert_eq!(nadal.len(), 2);
    for g in nadal {
        let f = g.fit.expect("nadal fit");
        assert!(
            (f.theta / THETA - 1.0).abs() < 0.2,
            "θ = {} at {} km/h",
            f.theta,
            g.speed_kmh
        );
        assert!((f.beta / BETA - 1.0).abs() < 0.4, "β = {}", f.beta);
        assert!(g.theta_ci.0 < f.theta && f.theta < g.theta_ci.1);
    }
    for f in [
        "fragility.csv",
        "fragility_points.csv",
        "convergence.csv",
        "fragility.png",
        "fragility.svg",
        "probabilistic_chart.png",
        "probabilistic_chart.svg",
        "convergence.png",
        "report.md",
    ] {
        assert!(full.join(f).exists(), "{f} missing");
    }
    assert!(read(&full.join("fragility.csv"))
        .starts_with("criterion,speed_kmh,im,theta,beta,theta_ci_low,theta_ci_high,n\n"));
    // the report's cell table: one line per (speed, level), 60 realisations each
    let report = read(&full.join("report.md"));
    let cells: Vec<&str> = report
        .lines()
        .filter(|l| l.starts_with("| 200 |") || l.starts_with("| 300 |"))
        .collect();
    assert_eq!(cells.len(), 12, "{report}");
    assert!(
        cells.iter().all(|l| l.matches("/60 |").count() == 7),
        "{report}"
    );
    assert!(report.contains("common random numbers"), "{report}");
    assert!(report.contains("amplitude `psd`"), "{report}");
    let reference = read(&full.join("realisations.csv"));
    assert_eq!(reference.lines().count(), 721);

    // Three shards with another batch size, merged.
    let mut dirs = Vec::new();
    for i in 1..=3 {
        let d = tmp.path().join(format!("shard{i}"));
        let mut sc = s.clone();
        sc.ensemble.batch = 7;
        let mut o = opts(&d, Shard { index: i, count: 3 });
        o.progress = i == 1;
        run_ensemble(&sc, &Regenerating(&Synthetic), &evaluate, &CpuBackend, &o).unwrap();
        dirs.push(d);
    }
    let merged = tmp.path().join("merged");
    let refs: Vec<&Path> = dirs.iter().map(|d| d.as_path()).collect();
    let (n, missing) = merge(&refs, &merged).unwrap();
    assert_eq!((n, missing), (720, 0));
    assert_eq!(read(&merged.join("realisations.csv")), reference);
    write_fragility(&merged, &merged).unwrap();
    assert_eq!(
        read(&merged.join("fragility.csv")),
        read(&full.join("fragility.csv"))
    );

    // Simulated kill: 100 rows, then a torn row (the process died mid-write), then --resume.
    let res = tmp.path().join("resume");
    let mut o = opts(&res, Shard::default());
    o.stop_after = Some(100);
    let first = run_ensemble(&s, &Regenerating(&Synthetic), &evaluate, &CpuBackend, &o).unwrap();
    assert!(!first.complete && first.computed == 100);
    {
        use std::io::Write;
        let mut f = std::fs::OpenOptions::new()
            .append(true)
            .open(res.join("realisations.csv"))
            .unwrap();
        f.write_all(b"701,1,300,2,58,58,2,41").unwrap();
    }
    o.stop_after = None;
    o.resume = true;
    let second = run_ensemble(&s, &Regenerating(&Synthetic), &evaluate, &CpuBackend, &o).unwrap();
    assert_eq!((second.resumed, second.computed), (100, 620));
    assert_eq!(read(&res.join("realisations.csv")), reference);
    // A resume of a different study is refused.
    let mut other = s.clone();
    other.ensemble.seed = 9;
    let e = run_ensemble(
        &other,
        &Regenerating(&Synthetic),
        &evaluate,
        &CpuBackend,
        &o,
    )
    .unwrap_err();
    assert_eq!(e.exit_code(), 2);
}

#[test]
fn rows_do_not_depend_on_thread_count_and_parameters_reach_the_scenario() {
    let tmp = tempfile::tempdir().unwrap();
    let mut s = scenario(5);
    s.ensemble.parameters = vec![
        ParameterSpec {
            key: "contact.creep.mu".into(),
            distribution: Distribution::Normal,
            mean: 0.3,
            std: 0.03,
            min: Some(0.2),
            max: Some(0.4),
            apply: Apply::Absolute,
        },
        ParameterSpec {
            key: "speed_kmh".into(),
            distribution: Distribution::Lognormal,
            mean: 1.0,
            std: 0.02,
            min: None,
            max: None,
            apply: Apply::Factor,
        },
    ];
    // An engine that checks the drawn friction arrived in the scenario.
    struct Check;
    impl RunEngine for Check {
        fn run(&self, s: &Scenario, o: &RunOptions) -> railsafe::Result<RunHistory> {
            let mu = s.contact.creep.mu;
            assert!((0.2..=0.4).contains(&mu) && mu != 0.3, "mu = {mu}");
            Synthetic.run(s, o)
        }
    }
    let mut outs = Vec::new();
    for threads in [1, 3] {
        let d = tmp.path().join(format!("t{threads}"));
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            run_ensemble(
                &s,
                &Regenerating(&Check),
                &evaluate,
                &CpuBackend,
                &opts(&d, Shard::default()),
            )
        })
        .unwrap();
        outs.push(read(&d.join("realisations.csv")));
    }
    assert_eq!(outs[0], outs[1]);
    assert!(outs[0]
        .lines()
        .next()
        .unwrap()
        .contains(",contact_creep_mu,speed_kmh_run,nadal,"));
    // A numerical failure aborts (exit 3, naming the realisation), or, with
    // on_numerical_failure = "unsafe", is an unsafe row for every criterion, or (exclude, the
    // default) a NaN row left out of the fragility counts.
    struct Fails;
    impl RunEngine for Fails {
        fn run(&self, s: &Scenario, o: &RunOptions) -> railsafe::Result<RunHistory> {
            if o.realisation == 1 && o.pga_ms2.is_some() {
                return Err(railsafe::Error::numerical(
                    1.0,
                    "synthetic",
                    "left the rails",
                ));
            }
            Synthetic.run(s, o)
        }
    }
    let d = tmp.path().join("fails");
    let mut sa = s.clone();
    sa.ensemble.on_numerical_failure = railsafe::ensemble::config::OnFailure::Abort;
    let e = run_ensemble(
        &sa,
        &Regenerating(&Fails),
        &evaluate,
        &CpuBackend,
        &opts(&d, Shard::default()),
    )
    .unwrap_err();
    assert_eq!(e.exit_code(), 3);
    assert!(e.to_string().contains("stream 1)"), "{e}");
    let mut su = s.clone();
    su.ensemble.on_numerical_failure = railsafe::ensemble::config::OnFailure::Unsafe;
    run_ensemble(
        &su,
        &Regenerating(&Fails),
        &evaluate,
        &CpuBackend,
        &opts(&d, Shard::default()),
    )
    .unwrap();
    let text = read(&d.join("realisations.csv"));
    let failed: Vec<&str> = text.lines().filter(|l| l.contains("NaN")).collect();
    assert_eq!(
        failed.len(),
        10,
        "stream 1 at the 5 non-zero IM levels × 2 speeds"
    );
    assert!(failed.iter().all(|l| l.ends_with(",0,0,0,0,0,0,0")));
    let unsafe_all = |dir: &Path| -> Vec<(usize, usize)> {
        let groups = write_fragility(dir, dir).unwrap();
        groups
            .iter()
            .filter(|g| g.criterion == "all")
            .flat_map(|g| g.levels.iter().map(|l| (l.n, l.unsafe_)))
            .collect()
    };
    let counted = unsafe_all(&d);
    let dx = tmp.path().join("fails_excluded");
    assert_eq!(
        s.ensemble.on_numerical_failure,
        railsafe::ensemble::config::OnFailure::Exclude
    );
    run_ensemble(
        &s,
        &Regenerating(&Fails),
        &evaluate,
        &CpuBackend,
        &opts(&dx, Shard::default()),
    )
    .unwrap();
    assert_eq!(read(&dx.join("realisations.csv")), text);
    let excluded = unsafe_all(&dx);
    // the 10 failed rows: counted (n and unsafe one higher) or left out (n one lower)
    let dn: usize = counted.iter().zip(&excluded).map(|(a, b)| a.0 - b.0).sum();
    let du: usize = counted.iter().zip(&excluded).map(|(a, b)| a.1 - b.1).sum();
    assert_eq!((dn, du), (10, 10));
    assert!(read(&dx.join("report.md")).contains("## Numerical failures"));
    // A key that is not in the scenario is an input error.
    s.ensemble.parameters[0].key = "contact.creep.nope".into();
    let e = run_ensemble(
        &s,
        &Regenerating(&Synthetic),
        &evaluate,
        &CpuBackend,
        &opts(&tmp.path().join("bad"), Shard::default()),
    )
    .unwrap_err();
    assert_eq!(e.exit_code(), 2, "{e}");
}

/// An engine that uses the driver's excitation: Y/Q from the applied PGA and the profile.
struct UsesExcitation;

impl EnsembleEngine for UsesExcitation {
    fn uses_excitation(&self) -> bool {
        true
    }
    fn run_row(
        &self,
        _: &Scenario,
        o: &RunOptions,
        ex: Option<&Excitation>,
    ) -> railsafe::Result<RunHistory> {
        let ex = ex.expect("excitation");
        let pga = ex.ground_motion.as_ref().map_or(0.0, |g| g.pga());
        let irr = ex.irregularities.as_ref().unwrap();
        let peak = irr.left_lat.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert_eq!(ex.ground_motion.is_some(), o.pga_ms2.is_some());
        Ok(history(
            0.8 * pga / capacity(o.seed, o.realisation) + 10.0 * peak,
            o,
        ))
    }
}

/// Light excitation settings for fast tests (also used by the lockstep tests).
pub(crate) fn light(mut s: Scenario) -> Scenario {
    s.excitation.irregularity.n_frequencies = 200;
    s.excitation.irregularity.dx_m = 0.5;
    // A short record keeps the spectrum-matching generator fast (1 + 4 + 1 s at 0.02 s).
    s.excitation.seismic.envelope.rise_s = 1.0;
    s.excitation.seismic.envelope.stationary_s = 4.0;
    s.excitation.seismic.envelope.decay_s = 1.0;
    s.excitation.seismic.dt_s = 0.02;
    s.ensemble.realisations = 2;
    s.ensemble.im_levels = vec![0.0, 1.0, 2.5];
    s
}

// The batched excitation equals the per-realisation generators: irregularities as
// `rail_irregularities` (f64 sums in another order: 1e-9 of the peak) and the ground motion as
// the artificial accelerogram scaled to the row's PGA (re-synthesis of its sinusoids: 1e-6 of
// the PGA). Then a whole small ensemble gives the same rows on the GPU backend (pass/fail equal,
// criterion maxima within 1e-4 relative: f32 kernels).
#[test]
fn batched_excitation_matches_the_generators_and_backends_agree() {
    use railsafe::excitation::irregularity::rail_irregularities;
    use railsafe::excitation::seismic::artificial_accelerogram;
    let s = light(scenario(2));
    let cfg = &s.ensemble;
    let plan = ExcitationPlan::new(&s, cfg.seed, Path::new(".")).unwrap();
    let per = pga_per_im(cfg, &s).unwrap();
    let rows: Vec<_> = (0..12).map(|r| sample(cfg, r, per)).collect();
    let ex = plan.synthesise(&rows, &CpuBackend).unwrap();
    let ic = &s.excitation.irregularity;
    let sc = &s.excitation.seismic;
    let length = railsafe::ensemble::excitation::track_length_m(&s);
    let acc_ref =
        artificial_accelerogram(&sc.target().unwrap(), &sc.artificial_options(), cfg.seed, 1)
            .unwrap();
    for (r, e) in rows.iter().zip(&ex) {
        let want = rail_irregularities(
            &ic.psd_set(Path::new(".")).unwrap(),
            &ic.options().unwrap(),
            length,
            ic.dx_m,
            cfg.seed,
            r.stream,
        )
        .unwrap();
        let got = e.irregularities.as_ref().unwrap();
        let peak = want.left_lat.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let d = got
            .left_lat
            .iter()
            .zip(&want.left_lat)
            .chain(got.right_vert.iter().zip(&want.right_vert))
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        assert!(
            d < 1e-9 * peak.max(1e-3),
            "row {}: irregularity differs by {d}",
            r.realisation
        );
        match &e.ground_motion {
            None => assert_eq!(r.pga_ms2, 0.0),
            Some(g) => {
                assert!(
                    (g.pga() / r.pga_ms2 - 1.0).abs() < 1e-6,
                    "PGA {} vs {}",
                    g.pga(),
                    r.pga_ms2
                );
                if r.stream == 1 {
                    let f = r.pga_ms2 / acc_ref.pga();
                    let d = g
                        .acc
                        .iter()
                        .zip(&acc_ref.acc)
                        .fold(0.0f64, |m, (a, b)| m.max((a - b * f).abs()));
                    assert!(
                        d < 1e-6 * r.pga_ms2,
                        "accelerogram re-synthesis differs by {d}"
                    );
                }
            }
        }
    }

    let tmp = tempfile::tempdir().unwrap();
    let cpu_dir = tmp.path().join("cpu");
    run_ensemble(
        &s,
        &UsesExcitation,
        &evaluate,
        &CpuBackend,
        &opts(&cpu_dir, Shard::default()),
    )
    .unwrap();
    let Some(g) = railsafe::gpu::GpuBackend::new().unwrap() else {
        println!("GPU ensemble comparison skipped: no adapter");
        return;
    };
    let gpu_dir = tmp.path().join("gpu");
    run_ensemble(
        &s,
        &UsesExcitation,
        &evaluate,
        &g as &dyn KernelBackend,
        &opts(&gpu_dir, Shard::default()),
    )
    .unwrap();
    let (a, b) = (
        read(&cpu_dir.join("realisations.csv")),
        read(&gpu_dir.join("realisations.csv")),
    );
    let header: Vec<&str> = a.lines().next().unwrap().split(',').collect();
    let nadal = header.iter().position(|c| *c == "nadal").unwrap();
    for (la, lb) in a.lines().zip(b.lines()).skip(1) {
        let (fa, fb): (Vec<&str>, Vec<&str>) = (la.split(',').collect(), lb.split(',').collect());
        let (x, y): (f64, f64) = (fa[nadal].parse().unwrap(), fb[nadal].parse().unwrap());
        assert!(
            (x - y).abs() <= 1e-4 * x.abs().max(1e-3),
            "nadal {x} vs {y}"
        );
        assert_eq!(
            &fa[fa.len() - 7..],
            &fb[fb.len() - 7..],
            "pass/fail differs: {la} / {lb}"
        );
    }
}

#[test]
fn cli_fragility_merge_and_bench_kernels() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("run");
    run_ensemble(
        &scenario(4),
        &Regenerating(&Synthetic),
        &evaluate,
        &CpuBackend,
        &opts(&dir, Shard::default()),
    )
    .unwrap();
    let exe = env!("CARGO_BIN_EXE_railsafe");
    let run = |args: &[&str]| std::process::Command::new(exe).args(args).output().unwrap();
    let refit = tmp.path().join("refit");
    let o = run(&[
        "fragility",
        dir.to_str().unwrap(),
        "--out",
        refit.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(refit.join("probabilistic_chart.svg").exists() && refit.join("report.md").exists());
    let merged = tmp.path().join("merged");
    let o = run(&[
        "merge",
        dir.to_str().unwrap(),
        "--out",
        merged.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(
        read(&merged.join("fragility.csv")),
        read(&refit.join("fragility.csv"))
    );
    // A folder without an ensemble is an input error (exit 2).
    let o = run(&[
        "fragility",
        tmp.path().to_str().unwrap(),
        "--out",
        refit.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    // zero cars, spans or repetitions are refused (they used to be raised to one silently)
    for (args, flag) in [
        (
            &["bench", "step", "--cars", "0", "--duration-s", "0.01"][..],
            "--cars",
        ),
        (
            &["bench", "step", "--spans", "0", "--duration-s", "0.01"][..],
            "--spans",
        ),
        (&["bench", "kernels", "--reps", "0"][..], "--reps"),
    ] {
        let o = run(args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{flag}: {err}");
        assert!(err.contains(flag), "{flag}: {err}");
    }
    let json = tmp.path().join("k.json");
    let o = run(&[
        "bench",
        "kernels",
        "--backend",
        "cpu",
        "--batch",
        "4000",
        "--reps",
        "1",
        "--json",
        json.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let rows: Vec<serde_json::Value> = serde_json::from_str(&read(&json)).unwrap();
    let kernels: Vec<&str> = rows.iter().map(|r| r["kernel"].as_str().unwrap()).collect();
    assert_eq!(
        kernels,
        [
            "contact_geometry",
            "hertz_creep",
            "lockstep_step",
            "irregularity",
            "accelerogram"
        ]
    );
    for r in &rows {
        assert!(r["evals_per_s"].as_f64().unwrap() > 0.0);
        for k in ["backend", "adapter", "batch", "max_rel_diff_vs_cpu"] {
            assert!(r.get(k).is_some(), "{k} missing");
        }
    }
}
