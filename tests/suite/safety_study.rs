//! Running-safety studies with a synthetic engine (no simulator needed): grid, outputs,
//! determinism over thread counts, resuming a killed study, and the `criteria`/`study` CLIs.

use railsafe::dynamics::history::{RunEngine, RunHistory, RunOptions, WheelHistory};
use railsafe::excitation::irregularity::TrackQuality;
use railsafe::model::vehicle::car::Side;
use railsafe::scenario::Scenario;
use railsafe::study::{run_study, RunControl, StudyRequest};
use std::process::Command;
use std::sync::atomic::{AtomicUsize, Ordering};

/// One four-axle car, Q₀ = 50 kN. Lateral force on wheel 2L grows with speed², PGA and the
/// track quality; the left wheels of the first wheelset unload with the track quality.
/// The offset shifts the earthquake's lateral peak in time and scales it a little.
struct Synthetic;

fn history(track: TrackQuality, o: &RunOptions) -> RunHistory {
    let dt = 0.002;
    let n = 1500;
    let t: Vec<f64> = (0..n).map(|i| i as f64 * dt).collect();
    let v = o.speed_kmh / 350.0;
    let rough = if track == TrackQuality::Alert {
        2.0
    } else {
        1.0
    };
    let pga = if o.no_earthquake {
        0.0
    } else {
        o.pga_ms2.unwrap_or(0.0)
    };
    let peak_t = 0.6 + 0.3 * o.offset_index as f64 / o.offset_count.max(1) as f64;
    let eq_scale = 1.0 + 0.05 * o.offset_index as f64;
    let mut wheels = Vec::new();
    for axle in 1..=4 {
        for side in [Side::Left, Side::Right] {
            let mut w = WheelHistory::steady(1, axle, side, 50e3, n);
            for (i, ti) in t.iter().enumerate() {
                let irr = (2.0 * std::f64::consts::PI * 7.0 * ti).sin();
                let quake = (-((ti - peak_t) / 0.05).powi(2)).exp();
                let y = 6e3 * rough * v * v * irr + 18e3 * pga * eq_scale * quake;
                if axle == 2 && side == Side::Left {
                    w.y_n[i] = y;
                } else if axle == 2 {
                    w.y_n[i] = -0.3 * y;
                } else {
                    w.y_n[i] = 0.3 * y;
                }
                if axle == 1 {
                    w.q_n[i] = 50e3 * (1.0 - 0.5 * rough * v * v * irr);
                }
                w.dz_m[i] = 1e-4 * quake * pga;
            }
            wheels.push(w);
        }
    }
    RunHistory {
        t,
        wheels,
        bridge_entry_s: 0.2,
        bridge_exit_s: 2.6,
        speed_kmh: o.speed_kmh,
        pga_ms2: pga,
    }
}

impl RunEngine for Synthetic {
    fn run(&self, s: &Scenario, o: &RunOptions) -> railsafe::Result<RunHistory> {
        // a study runs one car (§6.8.1) and the earthquake exactly when it has an intensity
        if s.train.cars != 1 || o.no_earthquake == o.pga_ms2.is_some() {
            return Err(railsafe::Error::Other(format!("unexpected inputs {o:?}")));
        }
        Ok(history(s.excitation.irregularity.quality, o))
    }
}

/// Fails every run after the first `ok` (a kill in the middle of a study).
struct Killed {
    ok: usize,
    calls: AtomicUsize,
}

impl RunEngine for Killed {
    fn run(&self, s: &Scenario, o: &RunOptions) -> railsafe::Result<RunHistory> {
        if self.calls.fetch_add(1, Ordering::SeqCst) >= self.ok {
            return Err(railsafe::Error::Other("killed".into()));
        }
        Synthetic.run(s, o)
    }
}

/// Counts its runs.
struct Counting(AtomicUsize);

impl RunEngine for Counting {
    fn run(&self, s: &Scenario, o: &RunOptions) -> railsafe::Result<RunHistory> {
        self.0.fetch_add(1, Ordering::SeqCst);
        Synthetic.run(s, o)
    }
}

const GRID: &str = "[study]\nmethod = \"deterministic\"\nspeeds_kmh = [200, 300, 350]\n\
return_periods_years = [95, 310]\noffsets = 3\noffset_indices = [0, 1, 2]\n";

fn scenario() -> Scenario {
    Scenario::parse(GRID, "grid.toml").unwrap()
}

fn req(threads: usize, resume: bool) -> StudyRequest {
    StudyRequest {
        control: RunControl {
            resume,
            progress: false,
            threads,
        },
        ..Default::default()
    }
}

#[test]
fn study_writes_all_outputs_and_does_not_depend_on_threads() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    let o = run_study(&scenario(), &Synthetic, &a, &req(3, false)).unwrap();
    // 2 tracks × 3 speeds × (1 no-earthquake + 2 intensities × 3 offsets)
    assert_eq!(o.rows.len(), 2 * 3 * 7);
    assert_eq!(o.executed, 42);
    run_study(&scenario(), &Synthetic, &b, &req(1, false)).unwrap();
    let ra = std::fs::read_to_string(a.join("runs.csv")).unwrap();
    assert_eq!(ra, std::fs::read_to_string(b.join("runs.csv")).unwrap());
    assert!(ra.starts_with(
        "speed_kmh,return_period_y,pga_ms2,offset_index,track,nadal,nadal_mod_duration_s,\
         weinstock,prudhomme,rail_roll,unloading,wheel_lift_mm,safe"
    ));
    // risk grows with speed and intensity: the synthetic Prud'homme factor must too
    let get = |speed: &str, t: &str, track: &str| -> f64 {
        ra.lines()
            .filter(|l| l.starts_with(speed) && l.split(',').nth(1) == Some(t))
            .filter(|l| l.split(',').nth(4) == Some(track))
            .map(|l| l.split(',').nth(8).unwrap().parse::<f64>().unwrap())
            .fold(0.0, f64::max)
    };
    assert!(get("200.0", "0", "high") < get("350.0", "0", "high"));
    assert!(get("350.0", "95", "high") < get("350.0", "310", "high"));
    let chart = std::fs::read_to_string(a.join("chart.csv")).unwrap();
    assert!(chart.starts_with("criterion,track,speed_kmh,max_safe_pga_ms2\n"));
    // 2 tracks × (4 governing criteria + the envelope) × 3 speeds
    assert_eq!(chart.lines().count(), 1 + 2 * 5 * 3);
    // the envelope is never above any single criterion
    for p in &o.chart {
        if p.criterion == "all" {
            for q in o
                .chart
                .iter()
                .filter(|q| q.track == p.track && q.speed_kmh == p.speed_kmh)
            {
                assert!(p.max_safe_pga_ms2.unwrap_or(-1.0) <= q.max_safe_pga_ms2.unwrap_or(-1.0));
            }
        }
    }
    for f in [
        "running_safety_chart.png",
        "running_safety_chart.svg",
        "study.json",
    ] {
        assert!(std::fs::metadata(a.join(f)).unwrap().len() > 100, "{f}");
    }
    // compared histories (Figs. 6.47–6.58): vs intensity (3 runs), speed (3), track (2)
    let hist = std::fs::read_dir(a.join("histories")).unwrap().count();
    assert_eq!(
        hist,
        3 + 3 + 1,
        "the 350 km/h no-earthquake high-track run is shared"
    );
    for g in ["intensity", "speed", "track"] {
        assert!(a.join(format!("figures/{g}_prudhomme.png")).exists(), "{g}");
    }
    let report = std::fs::read_to_string(a.join("report.md")).unwrap();
    assert!(report.contains("Table 6.6") && report.contains("Table 6.8"));
    assert!(report.contains("0.37)"), "thesis value next to ours");
    // the differences section: utilisation per track and intensity at 350 km/h (2 tracks × 3
    // intensities) and the thesis' Prud'homme ÷ Y/Q span of Table 6.6 (0.89/0.71 … 1.17/0.70)
    let diff = &report[report
        .find("## Differences from the thesis")
        .expect("section")..];
    assert!(diff.contains("thesis Table 6.6: 1.25–1.67"), "{diff}");
    let rows = diff
        .lines()
        .filter(|l| l.starts_with("| ") && !l.starts_with("| track"))
        .count();
    assert_eq!(rows, 6, "{diff}");
}

#[test]
fn killed_study_resumes_without_loss_or_duplicates() {
    let dir = tempfile::tempdir().unwrap();
    let (full, cut) = (dir.path().join("full"), dir.path().join("cut"));
    run_study(&scenario(), &Synthetic, &full, &req(2, false)).unwrap();
    let killed = Killed {
        ok: 17,
        calls: AtomicUsize::new(0),
    };
    assert!(run_study(&scenario(), &killed, &cut, &req(2, false)).is_err());
    let path = cut.join("runs.csv");
    let mut text = std::fs::read_to_string(&path).unwrap();
    let finished = text.lines().count() - 1;
    assert!(finished > 0 && finished <= 17, "{finished}");
    // the kill also tore the line being written
    text.push_str("300.0,95,0.8620,1,high,0.1");
    std::fs::write(&path, text).unwrap();
    let counting = Counting(AtomicUsize::new(0));
    let o = run_study(&scenario(), &counting, &cut, &req(2, true)).unwrap();
    assert_eq!(o.skipped, finished);
    assert_eq!(counting.0.load(Ordering::SeqCst), 42 - finished);
    assert_eq!(
        std::fs::read_to_string(&path).unwrap(),
        std::fs::read_to_string(full.join("runs.csv")).unwrap()
    );
    // resuming a finished study runs nothing; another grid in the folder is refused
    let again = Counting(AtomicUsize::new(0));
    run_study(&scenario(), &again, &cut, &req(2, true)).unwrap();
    assert_eq!(again.0.load(Ordering::SeqCst), 0);
    let other = Scenario::parse(
        "[study]\nmethod = \"deterministic\"\nspeeds_kmh = [250]\n",
        "other.toml",
    )
    .unwrap();
    let e = run_study(&other, &again, &cut, &req(2, true)).unwrap_err();
    assert_eq!(e.exit_code(), 2);
}

#[test]
fn monte_carlo_is_dispatched_elsewhere() {
    let s = Scenario::parse("[study]\nmethod = \"monte-carlo\"\n", "mc.toml").unwrap();
    let dir = tempfile::tempdir().unwrap();
    let e = run_study(&s, &Synthetic, dir.path(), &req(1, false)).unwrap_err();
    assert!(e.to_string().contains("study.method"), "{e}");
}

// amplitude = "thesis-table-6.5" has Table 6.5 peaks for the high and alert tracks only: a study
// with another track is refused before any run, naming the key; with the default tracks it
// runs, records the amplitude in study.json and the report, and a resume with the PSD
// amplitude in the same folder is refused (the finished runs have other profiles).
#[test]
fn thesis_amplitude_is_checked_and_recorded() {
    let dir = tempfile::tempdir().unwrap();
    let amp = "[excitation.irregularity]\namplitude = \"thesis-table-6.5\"\n";
    let low = Scenario::parse(&format!("{GRID}tracks = [\"low\"]\n{amp}"), "low.toml").unwrap();
    let e = run_study(&low, &Synthetic, &dir.path().join("low"), &req(1, false)).unwrap_err();
    assert!(e.to_string().contains("study.tracks"), "{e}");
    let s = Scenario::parse(&format!("{GRID}{amp}"), "amp.toml").unwrap();
    let out = dir.path().join("amp");
    run_study(&s, &Synthetic, &out, &req(2, false)).unwrap();
    let meta = std::fs::read_to_string(out.join("study.json")).unwrap();
    assert!(meta.contains("thesis-table-6.5"), "{meta}");
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("rescaled to its peak in the thesis' Table 6.5"));
    let e = run_study(&scenario(), &Synthetic, &out, &req(2, true)).unwrap_err();
    assert!(e.to_string().contains("irregularity amplitude"), "{e}");
}

fn railsafe() -> Command {
    Command::new(env!("CARGO_BIN_EXE_railsafe"))
}

#[test]
fn criteria_cli_judges_a_run_folder_and_study_cli_checks_inputs() {
    let dir = tempfile::tempdir().unwrap();
    let o = RunOptions {
        speed_kmh: 350.0,
        pga_ms2: Some(1.42),
        ..Default::default()
    };
    let h = history(TrackQuality::Alert, &o);
    railsafe::safety::run_dir::write(dir.path(), &h).unwrap();
    let out = railsafe()
        .arg("criteria")
        .arg(dir.path())
        .args(["--preset", "aar"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("criteria.json")).unwrap())
            .unwrap();
    let results = json["assessment"]["results"].as_array().unwrap();
    assert_eq!(results.len(), 7);
    assert_eq!(json["assessment"]["rules"]["name"], "aar");
    // the AAR Nadal (15 Hz, > 0.05 s) of the synthetic wheel 2L, computed in-process
    let a = railsafe::safety::assess(&h, &railsafe::safety::Preset::Aar.rules()).unwrap();
    let nadal = results.iter().find(|r| r["criterion"] == "nadal").unwrap();
    assert!((nadal["max"].as_f64().unwrap() - a.results[0].max).abs() < 1e-3);
    assert_eq!(
        nadal["location_label"],
        a.results[0].location_label.as_str()
    );
    let csv = std::fs::read_to_string(dir.path().join("criteria_timeseries.csv")).unwrap();
    assert!(csv.starts_with("t_s,nadal_w1.1L,"));
    assert!(csv.contains("prudhomme_ws1.2") && csv.contains("rail_roll_b1.1L"));
    assert!(dir.path().join("prudhomme.png").exists());
    // bad preset: exit 2
    let bad = railsafe()
        .arg("criteria")
        .arg(dir.path())
        .args(["--preset", "nope"])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(2));
    // the study CLI checks its inputs before it asks for the engine
    let st = railsafe()
        .args(["study", "--preset", "huge", "--out"])
        .arg(dir.path().join("study"))
        .output()
        .unwrap();
    assert_eq!(st.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&st.stderr).contains("quick or thesis"));
}

#[test]
fn safety_and_study_sections_are_checked_with_the_key_named() {
    let e = Scenario::parse("[safety.nadal]\nlimt = 1.0\n", "s.toml").unwrap_err();
    assert_eq!(e.exit_code(), 2);
    assert!(e.to_string().contains("line 2"), "{e}");
    let e = Scenario::parse("[study]\nreturn_periods_years = [475]\n", "s.toml").unwrap_err();
    assert!(e.to_string().contains("study.return_periods_years"), "{e}");
    let e = Scenario::parse("[safety.unloading]\nmin_duration_s = -1\n", "s.toml").unwrap_err();
    assert!(
        e.to_string().contains("safety.unloading.min_duration_s"),
        "{e}"
    );
    let s = Scenario::builtin();
    assert_eq!(s.study.cars, 1);
    assert_eq!(s.safety.preset, railsafe::safety::Preset::Thesis);
}

/// Fails numerically at 350 km/h on the alert track under the strongest earthquake.
struct Diverging;

impl RunEngine for Diverging {
    fn run(&self, s: &Scenario, o: &RunOptions) -> railsafe::Result<RunHistory> {
        if o.speed_kmh == 350.0
            && s.excitation.irregularity.quality == TrackQuality::Alert
            && o.pga_ms2 == Some(1.42)
        {
            return Err(railsafe::Error::numerical(1.25, "w1.2L, contact", "lost"));
        }
        Synthetic.run(s, o)
    }
}

#[test]
fn numerical_failures_are_unsafe_runs_not_a_stopped_study() {
    let dir = tempfile::tempdir().unwrap();
    let o = run_study(&scenario(), &Diverging, dir.path(), &req(2, false)).unwrap();
    assert_eq!(o.rows.len(), 42);
    let bad: Vec<_> = o
        .rows
        .iter()
        .filter(|r| r.failed == ["numerical_failure"])
        .collect();
    assert_eq!(bad.len(), 3, "the three offsets");
    assert!(bad
        .iter()
        .all(|r| !r.safe && r.values[0].is_nan() && r.worst_t_s == 1.25));
    // the row survives the file round trip and counts against every criterion in the chart
    let text = std::fs::read_to_string(dir.path().join("runs.csv")).unwrap();
    assert!(text.contains(",NaN,") && text.contains("w1.2L contact"));
    for p in o
        .chart
        .iter()
        .filter(|p| p.track == "alert" && p.speed_kmh == 350.0)
    {
        assert!(p.max_safe_pga_ms2.unwrap_or(0.0) < 1.42, "{p:?}");
    }
    let report = std::fs::read_to_string(dir.path().join("report.md")).unwrap();
    assert!(report.contains("3 run(s) failed numerically"));
    // each with where and when it stopped
    assert!(report.contains("(t = 1.2500 s, w1.2L contact)"), "{report}");
    // an input error still stops the study
    struct Bad;
    impl RunEngine for Bad {
        fn run(&self, _: &Scenario, _: &RunOptions) -> railsafe::Result<RunHistory> {
            Err(railsafe::Error::input("x", "", "bad"))
        }
    }
    assert!(run_study(&scenario(), &Bad, &dir.path().join("b"), &req(1, false)).is_err());
}
