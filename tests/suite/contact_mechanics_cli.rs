//! `railsafe creep` and `railsafe creep-table`: columns, sign convention, input errors (exit code 2).
use std::process::Command;

fn railsafe() -> Command {
    Command::new(env!("CARGO_BIN_EXE_railsafe"))
}

#[test]
fn creep_csv_columns_and_sign() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("c.csv");
    let st = railsafe()
        .args([
            "creep",
            "--model",
            "polach",
            "--ab",
            "1.0",
            "--xi",
            "0.001,-0.001",
            "--eta",
            "0",
            "--out",
        ])
        .arg(&out)
        .status()
        .unwrap();
    assert!(st.success());
    let text = std::fs::read_to_string(&out).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next().unwrap(), "a_over_b,xi,eta,phi_per_m,xi_star,eta_star,phi_star,fx_over_mufn,fy_over_mufn,mz_over_mufn_c");
    let row: Vec<f64> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    assert_eq!(row.len(), 10);
    assert!(
        row[1] > 0.0 && row[7] < 0.0,
        "positive ξ gives negative F_x: {row:?}"
    );
    // ξ* = ρξ/(μc) with ρ = 2/(A+B) from Hertz: for a circle R_eff = 1/(A+B), c³ = 3F_nR(1−ν²)/(2E)·… > 0.
    assert!(row[4] > 0.0);
    let row2: Vec<f64> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    assert!((row2[7] + row[7]).abs() < 1e-12);
}

#[test]
fn creep_table_build_and_info() {
    let dir = tempfile::tempdir().unwrap();
    let t = dir.path().join("t.rsct");
    let st = railsafe()
        .args([
            "creep-table",
            "build",
            "--method",
            "fastsim",
            "--grid",
            "3,3",
            "--fastsim-grid",
            "6x6",
            "--no-progress",
            "--out",
        ])
        .arg(&t)
        .status()
        .unwrap();
    assert!(st.success());
    let o = railsafe()
        .args(["creep-table", "info"])
        .arg(&t)
        .output()
        .unwrap();
    let s = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success() && s.contains("fastsim 6x6 parabolic") && s.contains("entries"),
        "{s}"
    );
    let out = dir.path().join("c.csv");
    let st = railsafe()
        .args(["creep", "--model", "table", "--table"])
        .arg(&t)
        .args(["--xi", "0:0.002:0.001", "--out"])
        .arg(&out)
        .status()
        .unwrap();
    assert!(st.success());
}

#[test]
fn bad_input_exits_with_2() {
    for args in [
        vec!["creep", "--model", "nosuch", "--out", "/tmp/x.csv"],
        vec!["creep", "--xi", "1:0:1", "--out", "/tmp/x.csv"],
        vec!["creep", "--model", "table", "--out", "/tmp/x.csv"],
        vec!["creep", "--ab", "-1", "--out", "/tmp/x.csv"],
        vec![
            "creep-table",
            "build",
            "--grid",
            "1",
            "--out",
            "/tmp/x.rsct",
        ],
        vec!["creep-table", "info", "/nonexistent/table.rsct"],
    ] {
        let o = railsafe().args(&args).output().unwrap();
        let code = o.status.code().unwrap();
        assert!(
            code == 2,
            "{args:?}: exit {code}, {}",
            String::from_utf8_lossy(&o.stderr)
        );
        assert!(!String::from_utf8_lossy(&o.stderr).contains("panicked"));
    }
}

/// `railsafe creep --model exact --traction FILE.csv` writes the traction CSV and the pressure /
/// adhesion-slip plot next to it; a small exact book (`creep-table build --method exact`) loads
/// as `--model table` and reproduces its generator at a node (tolerance 1e-6 μF_n).
#[test]
fn exact_traction_plot_and_small_exact_book() {
    let dir = tempfile::tempdir().unwrap();
    let (csv, traction) = (dir.path().join("c.csv"), dir.path().join("t.csv"));
    let st = railsafe()
        .args([
            "creep",
            "--model",
            "exact",
            "--exact-grid",
            "8",
            "--xi",
            "0.002",
            "--traction",
        ])
        .arg(&traction)
        .arg("--out")
        .arg(&csv)
        .status()
        .unwrap();
    assert!(st.success());
    assert!(std::fs::read_to_string(&traction).unwrap().lines().count() == 65);
    assert!(
        std::fs::metadata(traction.with_extension("png"))
            .unwrap()
            .len()
            > 1000
    );
    let book = dir.path().join("exact.rsct");
    let st = railsafe()
        .args([
            "creep-table",
            "build",
            "--method",
            "exact",
            "--exact-grid",
            "8",
            "--grid",
            "2,2",
            "--no-progress",
            "--out",
        ])
        .arg(&book)
        .status()
        .unwrap();
    assert!(st.success());
    // ξ* = abGc11ξ/(3μF_n) = 1 (a table node) on the CLI's default patch.
    let (c11, ..) = railsafe::contact::mechanics::kalker_coefficients(1.0, 0.28);
    let xi = format!("{:e}", 3.0 * 0.3 * 1e5 / (36e-6 * 82e9 * c11));
    let row = |model: &str, out: &std::path::Path| {
        let st = railsafe()
            .args(["creep", "--model", model, "--exact-grid", "8", "--table"])
            .arg(&book)
            .args(["--ab", "1", "--xi", &xi, "--out"])
            .arg(out)
            .status()
            .unwrap();
        assert!(st.success());
        let text = std::fs::read_to_string(out).unwrap();
        let v: Vec<f64> = text
            .lines()
            .nth(1)
            .unwrap()
            .split(',')
            .map(|v| v.parse().unwrap())
            .collect();
        v
    };
    let (exact, table) = (
        row("exact", &dir.path().join("e.csv")),
        row("table", &dir.path().join("b.csv")),
    );
    println!("exact {exact:?}\ntable {table:?}");
    // a/b = 1, ξ* = 1, η* = φ* = 0 is a node: the table returns its generator's value.
    assert!(exact[7] < -0.5, "partial slip expected: {exact:?}");
    assert!((table[7] - exact[7]).abs() < 1e-6 && (table[8] - exact[8]).abs() < 1e-6);
}

// `--exact-grid` outside 2 ≤ N ≤ 400 is an input error naming the flag (it used to be clamped
// silently, so `--exact-grid 0` printed the 2 × 2 grid's forces as if they were asked for).
#[test]
fn exact_grid_out_of_range_is_an_input_error() {
    for n in ["0", "1", "401"] {
        let o = railsafe()
            .args(["creep", "--model", "exact", "--ab", "1", "--xi", "0.001"])
            .args(["--exact-grid", n, "--out", "/nonexistent/never-written.csv"])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{n}: {err}");
        assert!(
            err.contains("--exact-grid") && err.contains("got"),
            "{n}: {err}"
        );
    }
}
