//! The direct method end to end (issue 10): static equilibrium (case 5), a short passage over the
//! 3-span viaduct, the RunEngine interface and the `railsafe run` outputs.

use railsafe::dynamics::direct::{simulate, simulate_full, DirectMethod};
use railsafe::dynamics::history::{RunEngine, RunOptions};
use railsafe::scenario::Scenario;

fn short(duration_s: f64) -> Scenario {
    let mut s = Scenario::builtin();
    s.structure.viaduct.spans = 3;
    s.train.cars = 1;
    s.excitation.seismic.enabled = false;
    s.solver.duration_s = Some(duration_s);
    s
}

fn opts(speed_kmh: f64) -> RunOptions {
    RunOptions {
        speed_kmh,
        no_earthquake: true,
        ..Default::default()
    }
}

/// A passage at 350 km/h over `spans` spans of the default viaduct with `cars` cars, no
/// irregularities and no earthquake; it must not fail.
fn smooth_run(spans: usize, cars: usize) -> railsafe::dynamics::direct::DirectRun {
    let mut s = Scenario::builtin();
    s.structure.viaduct.spans = spans;
    s.train.cars = cars;
    s.excitation.irregularity.enabled = false;
    s.excitation.seismic.enabled = false;
    let r = simulate_full(&s, &opts(350.0), false).unwrap();
    assert!(r.summary.failure.is_none(), "{:?}", r.summary.failure);
    r
}

// Case 5: wheel loads within 0.1 % of the static load on a rigid track, weight carried within 0.1 %
// on the viaduct, and a car at rest on a rigid track stays at rest: drift < 1e-9 m in 10 s (issue 10).
// Before the relative Newton test the wheelsets random-walked laterally by 2e-8 m.
#[test]
fn static_equilibrium_case_passes() {
    let recs = railsafe::validate::cases::static_equilibrium::static_equilibrium().unwrap();
    for r in &recs {
        eprintln!(
            "{} = {:.3e} (tolerance {:.1e})",
            r.quantity, r.value, r.tolerance
        );
    }
    assert_eq!(recs.len(), 4);
    for r in &recs {
        assert!(r.pass, "{r:?}");
    }
}

// A short passage (0.8 s at 200 km/h, the car enters the first span at 0.45 s) stays physical:
// every wheel keeps contact and carries its static load within ±60 % (regular-operation
// irregularities give a few tens of percent), lateral forces stay below 30 kN (no flange impacts
// on straight track without earthquake), and the outputs have consistent lengths.
#[test]
fn short_passage_is_physical_and_consistent() {
    let r = simulate_full(&short(0.8), &opts(200.0), false).unwrap();
    assert!(r.summary.failure.is_none(), "{:?}", r.summary.failure);
    let h = &r.history;
    assert_eq!(h.wheels.len(), 8);
    assert_eq!(h.wheels[0].name(), "w1.1L");
    assert_eq!(h.wheels[7].name(), "w1.4R");
    assert!((h.bridge_entry_s - 8.0 / (200.0 / 3.6)).abs() < 1e-9);
    let n = h.t.len();
    assert_eq!(n, 201);
    for w in &h.wheels {
        assert_eq!(w.q_n.len(), n);
        for i in 10..n {
            let q = w.q_n[i] / w.static_load_n;
            assert!(
                (0.4..1.6).contains(&q),
                "{} at t = {}: Q/Q0 = {q}",
                w.name(),
                h.t[i]
            );
            assert!(w.y_n[i].abs() < 30e3, "{} Y = {}", w.name(), w.y_n[i]);
            assert_eq!(w.contact[i], 1);
        }
    }
    for c in &r.channels {
        assert_eq!(c.1.len(), n, "{}", c.0);
        assert!(c.1.iter().all(|x| x.is_finite()), "{}", c.0);
    }
    // the deck of span 1 deflects downwards once the car is on it (relative to the dead load)
    let deck = r
        .channels
        .iter()
        .find(|c| c.0 == "deck_span1_uz_mm")
        .unwrap();
    assert!(deck.1.iter().fold(0.0f64, |m, x| m.min(*x)) < -0.05);
    assert!(r.summary.newton_iterations_mean >= 1.0 && r.summary.newton_iterations_max <= 30);

    // the run outputs
    let dir = tempfile::tempdir().unwrap();
    railsafe::cli::run::write_outputs(dir.path(), &r).unwrap();
    let csv = std::fs::read_to_string(dir.path().join("timeseries.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    assert!(header.starts_with("t_s,w1.1L_Q_N,w1.1L_Y_N,w1.1L_dy_mm,w1.1L_dz_mm,w1.1L_contact,"));
    assert_eq!(csv.lines().count(), n + 1);
    let js: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("summary.json")).unwrap())
            .unwrap();
    for k in [
        "wall_time_s",
        "simulated_time_s",
        "real_time_factor",
        "newton_iterations_mean",
        "newton_iterations_max",
        "max_Q_N",
        "min_Q_N",
        "max_abs_Y_N",
        "dof_structure",
        "dof_vehicle",
        "bridge_entry_s",
        "bridge_exit_s",
    ] {
        assert!(js.get(k).is_some(), "summary.json lacks {k}");
    }
    assert_eq!(js["wheels"].as_array().unwrap().len(), 8);
    assert!(dir.path().join("contact_forces.png").exists());
}

// The RunEngine is the same computation as `simulate`, also when its second run reuses the rail
// columns cached by the first (bit-identical: columns are always solved in the same fixed batch),
// and a realisation depends on its seed.
#[test]
fn run_engine_matches_simulate_and_seed_matters() {
    let s = short(0.2);
    let engine = DirectMethod::new();
    let a = engine.run(&s, &opts(300.0)).unwrap();
    let b = simulate(&s, &opts(300.0), false).unwrap();
    assert_eq!(a, b);
    let a2 = engine.run(&s, &opts(300.0)).unwrap();
    assert_eq!(a2, b);
    let c = simulate(
        &s,
        &RunOptions {
            seed: 2,
            ..opts(300.0)
        },
        false,
    )
    .unwrap();
    assert_ne!(a.wheels[0].q_n, c.wheels[0].q_n);
}

// Bad input is an input error (exit code 2), not a panic.
#[test]
fn negative_speed_is_an_input_error() {
    let e = simulate(&short(0.1), &opts(-10.0), false).unwrap_err();
    assert_eq!(e.exit_code(), 2, "{e}");
}

// `railsafe run` refuses a time-offset index outside 0..count and a zero count (they used to be
// clamped silently to the last offset and to one offset), naming the flag, before any model work.
#[test]
fn out_of_range_time_offset_is_a_cli_input_error() {
    for (args, flag) in [
        (&["--offset-index", "5"][..], "--offset-index"),
        (
            &["--offset-index", "9", "--offset-count", "3"][..],
            "--offset-index",
        ),
        (&["--offset-count", "0"][..], "--offset-count"),
    ] {
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_railsafe"))
            .args(["run", "scenarios/alverca-shinkansen.toml", "--quiet"])
            .args(["--out", "/nonexistent/never-written"])
            .args(args)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.contains(flag) && err.contains("expected"),
            "{args:?}: {err}"
        );
    }
}

// A second run of the same model and Δt takes the rail columns from the pool: no new sparse
// solves, and the same histories as the first run.
#[test]
fn flexibility_pool_is_reused_between_runs() {
    use railsafe::dynamics::direct::flexibility::FlexPool;
    use railsafe::dynamics::direct::setup::build;
    use railsafe::dynamics::direct::simulate_passage_with;
    let s = short(0.2);
    let pool = FlexPool::default();
    let run = |pool: &FlexPool| {
        let p = build(&s, &opts(300.0)).unwrap();
        simulate_passage_with(
            &s,
            &opts(300.0),
            p,
            std::time::Instant::now(),
            false,
            Some(pool),
        )
        .unwrap()
    };
    let first = run(&pool);
    let second = run(&pool);
    assert!(first.summary.flexibility_solves > 0);
    assert_eq!(second.summary.flexibility_solves, 0);
    assert_eq!(first.history, second.history);
}

// A train longer than the modelled track: two cars over one span (the modelled rails end 30 m
// beyond each abutment). The second car starts on the rigid rail before the model and rolls onto
// it, the first rolls off its far end. Reference: the static wheel load; without irregularities
// the dynamic loads are the start and the deck (measured Q/Q0 0.85–1.14, both in the first 8 ms;
// 0.97–1.03 after 20 ms). Before the end
// blend (rail.rs) the free rail ends gave Q/Q0 = 0.27 on entry and a 4× impact, a 4 mm hop and
// loss of contact on exit (8-car default train, 350 km/h). Tolerance: contact kept, Q/Q0 within
// ±40 % everywhere.
#[test]
fn wheels_run_onto_and_off_the_modelled_track_without_impacts() {
    let r = smooth_run(1, 2);
    let h = &r.history;
    // the leading wheelset ends beyond the model end (x = 51 m), the trailing car started before it
    let x_end = -8.0 + 350.0 / 3.6 * h.t[h.t.len() - 1];
    assert!(x_end > 60.0, "{x_end}");
    for w in &h.wheels {
        for (i, q) in w.q_n.iter().enumerate() {
            let r = q / w.static_load_n;
            assert!(
                (0.6..1.4).contains(&r) && w.contact[i] == 1,
                "{} at t = {}: Q/Q0 = {r}, contact {}",
                w.name(),
                h.t[i],
                w.contact[i]
            );
        }
    }
}

// The track is laid level on the deck after the deck has deflected under its own weight (the
// dead-load state is the rail reference, coupling.rs `rail_reference`), so on a smooth track
// the wheel loads on the bridge stay close to the static load: the only dynamic loads are the
// deck deflection under the car and the span ends' rotations at the joints (≈ 1e-4 rad).
// Reference: the static wheel load. Measured (3 spans, one car, 350 km/h, no irregularities):
// Q/Q0 0.977–1.026 on the bridge. Before the reference was subtracted with the right sign the
// wheels ran over twice the dead-load sag (crests of 4.5e-3 rad at each joint): Q/Q0 0.57–1.18.
// Tolerance: ±5 %.
#[test]
fn a_smooth_track_is_level_over_the_deck_joints() {
    let r = smooth_run(3, 1);
    let h = &r.history;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for w in &h.wheels {
        for (i, q) in w.q_n.iter().enumerate() {
            if h.t[i] >= h.bridge_entry_s && h.t[i] <= h.bridge_exit_s {
                lo = lo.min(q / w.static_load_n);
                hi = hi.max(q / w.static_load_n);
            }
        }
    }
    eprintln!("smooth track on the bridge: Q/Q0 {lo:.3}–{hi:.3}");
    assert!(lo > 0.95 && hi < 1.05, "Q/Q0 {lo}–{hi}");
    // The first step: the structure starts with the rate of its quasi-static state (statics.rs,
    // `convected_velocity`). Measured Q/Q0 1.003–1.021; from a structure at rest 1.003–1.137.
    // Tolerance ±4 %.
    for w in &h.wheels {
        let r = w.q_n[1] / w.static_load_n;
        assert!((r - 1.0).abs() < 0.04, "{} first step Q/Q0 {r}", w.name());
    }
}

// The first steps from the static state at full speed on the irregular track: the wheelsets start
// with the velocities that make their contact points follow the profile (coupling.rs,
// `rolling_velocities`), and the structure with the rate of its quasi-static state
// (statics.rs, `convected_velocity`). Reference: the static wheel load. Measured here (3 spans,
// one car, 350 km/h, first 0.05 s): worst Q/Q0 1.569 (first step) when starting at rest, 0.731
// with the rolling start, 0.704 once the track was levelled on the dead-load state, 1.211 with
// the convected structure velocity as well. Tolerance: Q/Q0 within 0.6–1.35.
#[test]
fn a_train_starts_rolling_without_a_contact_force_jump() {
    let r = simulate_full(&short(0.05), &opts(350.0), false).unwrap();
    assert!(r.summary.failure.is_none(), "{:?}", r.summary.failure);
    let h = &r.history;
    let mut worst: (f64, String, f64) = (1.0, String::new(), 0.0);
    for w in &h.wheels {
        for (i, q) in w.q_n.iter().enumerate() {
            let ratio = q / w.static_load_n;
            if (ratio - 1.0).abs() > (worst.0 - 1.0).abs() {
                worst = (ratio, w.name(), h.t[i]);
            }
        }
    }
    eprintln!(
        "start: worst Q/Q0 {:.3} ({} at t = {} s)",
        worst.0, worst.1, worst.2
    );
    assert!((0.6..1.35).contains(&worst.0), "{worst:?}");
}
