//! The lockstep ensemble engine (issue 8) gives the histories of independent runs: three
//! realisations of a short 3-span passage (different irregularities, accelerograms, time offsets
//! and two speeds, so different coupled sets and step counts) in one batch against `simulate` of
//! each, wheel by wheel and sample by sample (bit-identical: the same arithmetic in the same
//! order), and the Monte Carlo driver gives the same `realisations.csv` with the lockstep engine
//! as with independent runs.

use railsafe::dynamics::direct::{simulate, simulate_lockstep, DirectMethod};
use railsafe::dynamics::history::{RunHistory, RunOptions};
use railsafe::ensemble::{
    run_ensemble, CpuBackend, EnsembleOptions, Lockstep, Regenerating, Shard,
};
use railsafe::scenario::Scenario;

fn short() -> Scenario {
    let mut s = super::ensemble::light(Scenario::builtin());
    s.structure.viaduct.spans = 3;
    s.train.cars = 1;
    // a shorter record (0.5 + 1 + 0.5 s): the early offsets start the train 2 s before the bridge
    s.excitation.seismic.envelope.rise_s = 0.5;
    s.excitation.seismic.envelope.stationary_s = 1.0;
    s.excitation.seismic.envelope.decay_s = 0.5;
    s
}

fn options(speed_kmh: f64, offset_index: usize, realisation: u64) -> RunOptions {
    RunOptions {
        speed_kmh,
        pga_ms2: Some(2.0),
        no_earthquake: false,
        offset_index,
        offset_count: 5,
        seed: 7,
        realisation,
    }
}

fn assert_same(a: &RunHistory, b: &RunHistory, what: &str) {
    assert_eq!(a.t, b.t, "{what}: output times");
    assert_eq!(a.wheels.len(), b.wheels.len());
    for (i, (u, v)) in a.wheels.iter().zip(&b.wheels).enumerate() {
        assert_eq!(u.q_n, v.q_n, "{what}: Q of wheel {i}");
        assert_eq!(u.y_n, v.y_n, "{what}: Y of wheel {i}");
        assert_eq!(u.dy_m, v.dy_m, "{what}: lateral displacement of wheel {i}");
        assert_eq!(u.dz_m, v.dz_m, "{what}: wheel lift of wheel {i}");
        assert_eq!(u.contact, v.contact, "{what}: contact flags of wheel {i}");
    }
}

// A numerical failure names the wheel (or the rail under it) and the time of the failed step,
// alone and in a batch alike (a study's runs.csv then says where the run stopped; until session
// 12 it said only "direct method", at the last recorded time). One Newton iteration per step
// (convergence also asks for a last correction far below the first) with no cut-back fails the
// first step of every realisation.
#[test]
fn a_numerical_failure_names_its_wheel_and_time_alone_and_in_a_batch() {
    let mut s = short();
    s.solver.max_iterations = 1;
    s.solver.max_cutbacks = 0;
    let opts = [options(350.0, 0, 0), options(300.0, 2, 1)];
    let batch = simulate_lockstep(&s, &opts, None).unwrap();
    for (o, h) in opts.iter().zip(batch.histories) {
        let fields = |e: railsafe::Error| match e {
            railsafe::Error::Numerical {
                time_s,
                location,
                message,
            } => (time_s, location, message),
            e => panic!("not a numerical failure: {e}"),
        };
        let (t, loc, msg) = fields(simulate(&s, o, false).unwrap_err());
        assert!(
            (t - s.solver.dt).abs() < 1e-12,
            "the first step fails: t = {t}"
        );
        assert!(loc.contains("wheel") && loc != "direct method", "{loc}");
        assert!(msg.contains("Newton did not converge"), "{msg}");
        assert_eq!(fields(h.unwrap_err()), (t, loc, msg), "batch = alone");
    }
}

#[test]
fn lockstep_batch_equals_independent_runs() {
    let s = short();
    let opts = [
        options(350.0, 0, 0),
        options(300.0, 2, 1),
        options(350.0, 4, 2),
    ];
    let batch = simulate_lockstep(&s, &opts, None).unwrap();
    assert_eq!(batch.histories.len(), opts.len());
    let mut lengths = Vec::new();
    for (k, (o, h)) in opts.iter().zip(&batch.histories).enumerate() {
        let alone = simulate(&s, o, false).unwrap();
        let h = h.as_ref().unwrap();
        assert!(h.t.len() > 10, "realisation {k} ran");
        assert_same(h, &alone, &format!("realisation {k}"));
        lengths.push(h.t.len());
    }
    // the batch really held passages of different lengths (realisations finish apart)
    assert!(lengths.iter().any(|&l| l != lengths[0]), "{lengths:?}");
}

#[test]
fn monte_carlo_rows_are_the_same_with_the_lockstep_engine() {
    let mut s = short();
    s.ensemble.realisations = 2;
    s.ensemble.speeds_kmh = vec![350.0];
    s.ensemble.im_levels = vec![0.0, 2.0];
    s.ensemble.batch = 4;
    let dir = std::env::temp_dir().join(format!("railsafe_lockstep_{}", std::process::id()));
    let run = |engine: &dyn railsafe::ensemble::EnsembleEngine, sub: &str| {
        let out = dir.join(sub);
        let _ = std::fs::remove_dir_all(&out);
        let o = EnsembleOptions {
            out_dir: out.clone(),
            shard: Shard { index: 1, count: 1 },
            resume: false,
            progress: false,
            stop_after: None,
        };
        run_ensemble(
            &s,
            engine,
            &railsafe::safety::ensemble_values,
            &CpuBackend,
            &o,
        )
        .unwrap();
        std::fs::read_to_string(out.join("realisations.csv")).unwrap()
    };
    let direct = DirectMethod::new();
    let independent = run(&Regenerating(&direct), "independent");
    let lockstep = run(&Lockstep::new(), "lockstep");
    assert_eq!(independent.lines().count(), 5);
    assert_eq!(lockstep, independent);
    let _ = std::fs::remove_dir_all(&dir);
}
