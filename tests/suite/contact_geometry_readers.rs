//! Profile readers and CLI: good files are read, bad ones give input errors naming the file and
//! the line (exit code 2), never a panic.
use railsafe::contact::geometry::reader::{read_profile, ReadOptions};
use railsafe::contact::geometry::{builtin, ProfileKind};
use std::io::Write;
use std::process::Command;

fn write(dir: &tempfile::TempDir, name: &str, text: &str) -> std::path::PathBuf {
    let p = dir.path().join(name);
    std::fs::File::create(&p)
        .unwrap()
        .write_all(text.as_bytes())
        .unwrap();
    p
}

/// Two-column text of the built-in S1002 in mm, z up and flange at +y (as EN 15302 files).
fn s1002_columns() -> String {
    let w = builtin::wheel("s1002").unwrap().unwrap();
    let mut s = String::from("y_mm z_mm\n");
    for (y, z) in w.points().step_by(10) {
        s.push_str(&format!("{:.5} {:.5}\n", -y * 1e3, -z * 1e3));
    }
    s
}

// Reference: the built-in S1002 itself: orientation detection must undo z-up and the mirrored y
// exactly (to the 1e-5 mm print precision).
#[test]
fn two_column_wheel_is_oriented() {
    let dir = tempfile::tempdir().unwrap();
    let p = write(&dir, "w.csv", &s1002_columns());
    let read = read_profile(&p, ProfileKind::Wheel, ReadOptions::default()).unwrap();
    let ours = builtin::wheel("s1002").unwrap().unwrap();
    for y in [-50e-3, -30e-3, 0.0, 40e-3] {
        assert!((read.z(y) - ours.z(y)).abs() < 1e-7, "y = {y}");
    }
    // The split (maximum concave curvature) is located within the 0.5 mm point spacing.
    assert!(
        (read.split_y() - ours.split_y()).abs() < 1.0e-3,
        "{} vs {}",
        read.split_y(),
        ours.split_y()
    );
}

fn input_error(path: &std::path::Path, kind: ProfileKind) -> String {
    match read_profile(path, kind, ReadOptions::default()) {
        Err(e @ railsafe::Error::Input { .. }) => e.to_string(),
        other => panic!("expected an input error, got {other:?}"),
    }
}

#[test]
fn bad_files_are_reported() {
    let dir = tempfile::tempdir().unwrap();
    let few = write(&dir, "few.txt", "0 0\n1 0.1\n2 0.3\n");
    assert!(input_error(&few, ProfileKind::Rail).contains("at least 5"));
    let nan = write(&dir, "nan.txt", "0 0\n1 0.1\n2 nan\n3 0.4\n4 0.9\n5 1.6\n");
    assert!(input_error(&nan, ProfileKind::Rail).contains("NaN"));
    let text = write(&dir, "text.txt", "0 0\n1 0.1\n2 x\n3 0.4\n4 0.9\n5 1.6\n");
    let m = input_error(&text, ProfileKind::Rail);
    assert!(m.contains("text.txt") && m.contains("line 3"), "{m}");
    let back = write(&dir, "back.txt", "-10 5\n-5 1\n0 0\n5 1\n3 3\n10 5\n");
    assert!(input_error(&back, ProfileKind::Rail).contains("monotone"));
    let cross = write(&dir, "cross.txt", "-10 5\n-5 1\n0 0\n5 1\n-6 0.5\n10 5\n");
    assert!(input_error(&cross, ProfileKind::Rail).contains("self-intersecting"));
    let prw = write(&dir, "bad.prw", "header.begin\n type = 1\nheader.end\n");
    assert!(input_error(&prw, ProfileKind::Wheel).contains("point.begin"));
}

#[test]
fn cli_preset_writes_rows_and_bad_input_exits_2() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("a11.csv");
    let st = Command::new(env!("CARGO_BIN_EXE_railsafe"))
        .args(["geometry", "--preset", "manchester-a11", "--out"])
        .arg(&out)
        .status()
        .unwrap();
    assert!(st.success());
    let text = std::fs::read_to_string(&out).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next().unwrap(), "y_mm,yaw_mrad,side,patch,y_rail_mm,z_rail_mm,y_wheel_mm,rolling_radius_mm,contact_angle_rad,roll_mrad,dz_mm,penetration_mm");
    assert_eq!(
        lines.count(),
        42,
        "21 positions × 2 wheels, single contacts"
    );
    let bad = Command::new(env!("CARGO_BIN_EXE_railsafe"))
        .args(["geometry", "--wheel", "/nonexistent/w.prw", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("/nonexistent/w.prw"));
    // a binary file given as a profile is bad input too (exit 2), not an I/O failure
    let bin = dir.path().join("w.bin");
    std::fs::write(&bin, [0xff_u8, 0xfe, 0x00, 0x9c, 0x80]).unwrap();
    let bad = Command::new(env!("CARGO_BIN_EXE_railsafe"))
        .args(["geometry", "--wheel"])
        .arg(&bin)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&bad.stderr);
    assert_eq!(bad.status.code(), Some(2), "{err}");
    assert!(err.contains("w.bin") && err.contains("UTF-8 text"), "{err}");
    let con = dir.path().join("c.csv");
    let st = Command::new(env!("CARGO_BIN_EXE_railsafe"))
        .args(["conicity", "--amplitude-mm", "1:3:1", "--out"])
        .arg(&con)
        .status()
        .unwrap();
    assert!(st.success());
    assert!(std::fs::read_to_string(&con)
        .unwrap()
        .starts_with("amplitude_mm,tan_gamma_e"));
}
