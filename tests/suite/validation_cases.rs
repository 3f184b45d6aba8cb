//! Validation cases of issue 10 (src/validate), run through the registry as `railsafe validate`
//! runs them, plus the CLI contract. References and tolerances (stated in each case module):
//! * moving_force: Frýba's modal series; midspan peak and history within 1 % of the peak;
//! * sprung_mass: Yang & Yau (1997) benchmark, converged modal solution; midspan peak within 1 %,
//!   vehicle acceleration and contact-force variation peaks within 3 %;
//! * hunting: 2-DOF model (5.2); FE critical speed within 3 % of the eigenvalue boundary, FE
//!   wavelengths within 2 % of (5.4), (5.4) within 0.5 % of the thesis' 22.754 m, the boundary
//!   within 3 % of the thesis' 234.4 km/h, eq. (5.3) as printed within 1 % of 234.4 km/h;
//! * rtri (reduced grid: BS, spans 10 and 40 m, 150 and 350 km/h): the carbody lateral acceleration
//!   above the rear bogie grows with speed and is larger on the shorter span (Fig. 5.28 trends);
//!   the detail run (BS 10 m, 350 km/h) has a flange-root impact and larger |Y| than TS 40 m.

use railsafe::validate::case::parse_config;
use railsafe::validate::hunting::HuntingConfig;
use railsafe::validate::moving_force::MovingForceConfig;
use railsafe::validate::rtri::{self, RtriConfig, Shape};
use railsafe::validate::sprung_mass::SprungMassConfig;
use railsafe::validate::{registry, CaseContext, ValidationRecord};
use std::path::Path;
use std::process::Command;

fn run_case(name: &str) -> Vec<ValidationRecord> {
    let case = registry::find(name).unwrap();
    let out = (case.run)(&CaseContext::compute_only()).unwrap();
    for n in &out.notes {
        println!("{n}");
    }
    for r in &out.records {
        println!(
            "{} {}: {:.6} vs {:.6} {} (tol {}) {}",
            r.case, r.quantity, r.value, r.reference, r.unit, r.tolerance, r.pass
        );
    }
    out.records
}

fn assert_all_pass(records: &[ValidationRecord]) {
    let failed: Vec<_> = records.iter().filter(|r| !r.pass).collect();
    assert!(failed.is_empty(), "failed: {failed:?}");
}

#[test]
fn moving_force_matches_fryba() {
    let r = run_case("moving_force");
    assert_eq!(r.len(), 2);
    assert_all_pass(&r);
}

#[test]
fn sprung_mass_matches_the_yang_yau_benchmark_solution() {
    let r = run_case("sprung_mass");
    assert_eq!(r.len(), 3);
    assert_all_pass(&r);
}

#[test]
fn hunting_critical_speed_and_wavelength() {
    let r = run_case("hunting");
    for q in [
        "critical_speed_kmh",
        "critical_speed_analytical_kmh",
        "wavelength_m",
        "wavelength_analytical_m",
    ] {
        assert!(r.iter().any(|x| x.quantity == q), "missing {q}");
    }
    assert_all_pass(&r);
}

#[test]
fn rtri_trends_on_a_reduced_grid() {
    let cfg = RtriConfig {
        spans_m: vec![10.0, 40.0],
        speeds_kmh: vec![150.0, 350.0],
        shapes: vec![Shape::Bending],
        detail: (Shape::Bending, 10.0, 350.0),
        ..RtriConfig::default()
    };
    let out = rtri::rtri_of(
        &CaseContext::compute_only(),
        &railsafe::scenario::Scenario::builtin(),
        &cfg,
    )
    .unwrap();
    for n in &out.notes {
        println!("{n}");
    }
    let get = |q: &str| out.records.iter().find(|r| r.quantity == q).unwrap();
    println!("{:?}", out.records);
    assert!(get("acc_grows_with_speed_BS").pass);
    assert!(get("acc_short_over_long_span_BS").pass);
    let y = get("max_abs_Y_detail_N").value;
    assert!(y.is_finite() && y > 0.0, "{y}");
    // BS 10 m at 350 km/h: the wheelset reaches the flange-root jump once (measured: 1 impact,
    // 18.2 kN, |dy| 5.47 mm; TS 40 m: 2.3 kN, 0.43 mm); the check is the case's own (≥ 1, and
    // larger lateral forces than on the less abrupt TS 40 m deviation, Fig. 5.35)
    assert!(get("flange_impacts_detail").pass);
    assert!(get("max_abs_Y_detail_over_compare").pass);
}

/// The files under scenarios/validation/ are the built-in defaults, key for key.
#[test]
fn scenario_files_equal_the_defaults() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/validation");
    let read = |case: &str| std::fs::read_to_string(dir.join(format!("{case}.toml"))).unwrap();
    let mf: MovingForceConfig = parse_config(&read("moving_force"), "moving_force.toml").unwrap();
    assert_eq!(mf, MovingForceConfig::default());
    let sm: SprungMassConfig = parse_config(&read("sprung_mass"), "sprung_mass.toml").unwrap();
    assert_eq!(sm, SprungMassConfig::default());
    let h: HuntingConfig = parse_config(&read("hunting"), "hunting.toml").unwrap();
    assert_eq!(h, HuntingConfig::default());
    let r: RtriConfig = parse_config(&read("rtri"), "rtri.toml").unwrap();
    assert_eq!(r, RtriConfig::default());
    // unknown keys are input errors naming the key (exit code 2)
    let e = parse_config::<HuntingConfig>("k1x_kn_m = 35", "h.toml").unwrap_err();
    assert_eq!(e.exit_code(), 2);
    assert!(e.to_string().contains("k1x_kn_m"), "{e}");
}

/// CLI: an unknown case is an input error (exit 2); a run writes validation.json (an array of
/// records with the documented keys) and report.md, and exits 0.
#[test]
fn cli_validate_writes_json_and_report() {
    let exe = env!("CARGO_BIN_EXE_railsafe");
    let dir = tempfile::tempdir().unwrap();
    let bad = Command::new(exe)
        .args(["validate", "no_such_case", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert_eq!(
        bad.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&bad.stderr)
    );
    let ok = Command::new(exe)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(["validate", "moving_force", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert_eq!(
        ok.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&ok.stderr)
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("validation.json")).unwrap())
            .unwrap();
    let rows = json.as_array().unwrap();
    assert_eq!(rows.len(), 2);
    for key in [
        "case",
        "quantity",
        "value",
        "reference",
        "tolerance",
        "unit",
        "pass",
    ] {
        assert!(rows[0].get(key).is_some(), "missing key {key}");
    }
    let report = std::fs::read_to_string(dir.path().join("report.md")).unwrap();
    assert!(report.contains("moving_force") && report.contains("2 of 2 checks pass"));
    assert!(dir.path().join("moving_force.png").exists());
}
