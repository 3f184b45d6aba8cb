//! Lookup table (Appendix A) and the scenario section.
use railsafe::contact::geometry::sweep::equilibria;
use railsafe::contact::geometry::{
    builtin, search_wheel, ContactGeometryConfig, ContactTable, Field, SearchSettings,
    SearchWorkspace, Side, TrackSetup, FIELDS,
};

fn setup() -> TrackSetup {
    let rail = builtin::rail("uic60", 1.0 / 40.0).unwrap().unwrap();
    let wheel = builtin::wheel("s1002").unwrap().unwrap();
    TrackSetup::new(rail, wheel, 1.435, 0.014, 1.360, 0.070, 0.460).unwrap()
}

// Reference: the online rigid equilibrium at the same positions: table grid values equal it (to
// 1e-9), the flat layout is row-major with FIELDS values per row, and between grid points on the
// tread (no jump in the cell) linear interpolation is within 0.05 mm of the online rolling radius.
#[test]
fn table_matches_online_equilibrium() {
    let s = setup();
    let set = SearchSettings::default();
    let t = ContactTable::build(&s, -2e-3, 5e-3, 0.05e-3, &[], &set).unwrap();
    assert_eq!(t.data.len(), t.n_y * FIELDS);
    assert_eq!(t.data_f32().len(), t.data.len());
    let pts: Vec<(f64, f64)> = [1.0e-3, 3.0e-3, 3.025e-3, -1.5e-3]
        .iter()
        .map(|&y| (y, 0.0))
        .collect();
    let (_, eqs) = equilibria(&s, &pts, &set).unwrap();
    let mut v = [0.0; FIELDS];
    for e in &eqs {
        t.interpolate(e.y, 0.0, &mut v);
        let r = e.right.deepest().unwrap();
        let l = e.left.deepest().unwrap();
        assert!((v[Field::RightRadius as usize] - r.rolling_radius).abs() < 0.05e-3);
        assert!((v[Field::LeftRadius as usize] - l.rolling_radius).abs() < 0.05e-3);
        assert!((v[Field::Roll as usize] - e.roll).abs() < 2e-6);
    }
    let i = ((1.0e-3 - t.y0) / t.dy).round() as usize;
    assert!(
        (t.row(0, i)[Field::RightSw as usize] - eqs[0].right.deepest().unwrap().s_wheel).abs()
            < 1e-9
    );
}

#[test]
fn config_section_defaults_and_unknown_keys() {
    let c: ContactGeometryConfig = toml::from_str("wheel = \"s1002\"\nmode = \"table\"").unwrap();
    assert_eq!(c.gauge_mm, 1435.0);
    assert!(toml::from_str::<ContactGeometryConfig>("wheel = \"s1002\"\ngauge = 1435").is_err());
    assert!(c.setup().is_ok());
    let bad = ContactGeometryConfig {
        wheel: "nope".into(),
        ..Default::default()
    };
    assert!(matches!(bad.setup(), Err(railsafe::Error::Input { .. })));
}

// Reference: thesis §4.3.2.1 (the table predicts flange contact and gives the initial guess):
// at y = 3 mm no wheel has flange contact within ±1 mm, so the flange search is skipped and the
// table-started search finds the same tread point as the full search (to 1e-9 m); at 5.8 mm the
// right flange (contact from 6.28 mm) is within the margin and is predicted (searched).
#[test]
fn table_prediction_warm_starts_and_flange_skip() {
    let s = setup();
    let set = SearchSettings::default();
    let t = ContactTable::build(&s, -1e-3, 8e-3, 0.05e-3, &[], &set).unwrap();
    let w = t.warm_starts(&s.wheel, 3.0e-3, 0.0, 1e-3);
    assert!(w[0].flange.is_none() && w[1].flange.is_none() && w[1].tread.is_some());
    let w58 = t.warm_starts(&s.wheel, 5.8e-3, 0.0, 1e-3);
    assert!(w58[1].flange.is_some() && w58[0].flange.is_none() && w58[1].tread.is_some());
    let e = equilibria(&s, &[(3.03e-3, 0.0)], &set).unwrap().1[0];
    let wp = t.warm_starts(&s.wheel, e.y, 0.0, 1e-3);
    let mut ws = SearchWorkspace::default();
    for (k, side) in Side::BOTH.into_iter().enumerate() {
        let pose = s.wheel_pose(side, e.y, e.z, e.roll, 0.0);
        let c = search_wheel(&s.rail, &s.wheel, &pose, &wp[k], &set, &mut ws);
        let full = e.wheel(side).deepest().unwrap();
        let p = c.tread.unwrap();
        assert!(c.flange.is_none());
        assert!((p.s_wheel - full.s_wheel).abs() < 1e-9 && (p.s_rail - full.s_rail).abs() < 1e-9);
        assert!(p.iterations <= 5, "{}", p.iterations);
    }
}

// Reference: issue 3 (A1.2, y = 5.5 mm, table and online search on different points): at the
// A1.2 positions, which lie on the table grid (0.05 mm × 1.2 mrad), table interpolation must
// reproduce the online sweep: same wheel part, s_w within 1e-6 m, contact angle within 1e-6 rad.
#[test]
fn a12_table_equals_online_on_the_grid() {
    use railsafe::contact::geometry::sweep::{sweep_rows, NormalModel};
    use railsafe::contact::geometry::SearchMode;
    let s = setup();
    let set = SearchSettings::default();
    let pts: Vec<(f64, f64)> = (0..=20)
        .map(|i| {
            let y_mm = i as f64 * 0.5;
            (y_mm * 1e-3, 0.0024 * y_mm)
        })
        .collect();
    let on = sweep_rows(&s, &pts, SearchMode::Online, NormalModel::Rigid, &set).unwrap();
    let tb = sweep_rows(&s, &pts, SearchMode::Table, NormalModel::Rigid, &set).unwrap();
    assert_eq!(on.len(), tb.len(), "one point per wheel in both modes");
    for (a, b) in on.iter().zip(&tb) {
        assert_eq!((a.side, a.part), (b.side, b.part), "y = {} mm", a.y * 1e3);
        assert!(
            (a.y_wheel - b.y_wheel).abs() < 1e-6
                && (a.contact_angle - b.contact_angle).abs() < 1e-6,
            "y = {} mm {:?}: online s_w {} γ {}, table s_w {} γ {}",
            a.y * 1e3,
            a.side,
            a.y_wheel * 1e3,
            a.contact_angle,
            b.y_wheel * 1e3,
            b.contact_angle
        );
    }
}

// The contact jumps of S1002/UIC60 1:40 (r0 460 mm, step 0.05 mm over ±8 mm): the jumps are
// mirror images (same |y| on both sides, the other wheel), read outwards, and the outermost one
// lands on the flange (contact angle above 1 rad, the flange flank's ≈ 70°; the Manchester
// benchmark's flange contact starts near 6 mm). A 2 mm threshold on the rail contact parameter
// separates them from the tread's continuous motion (≤ 0.5 mm per 0.1 mm row).
#[test]
fn contact_jumps_are_symmetric_and_end_on_the_flange() {
    let s = setup();
    let t = ContactTable::build(&s, -8e-3, 8e-3, 0.05e-3, &[], &SearchSettings::default()).unwrap();
    let jumps = t.contact_jumps(2e-3);
    let pos: Vec<_> = jumps.iter().filter(|j| j.y > 0.0).collect();
    let neg: Vec<_> = jumps.iter().rev().filter(|j| j.y < 0.0).collect();
    assert!(!pos.is_empty() && pos.len() == neg.len(), "{jumps:?}");
    for (p, n) in pos.iter().zip(&neg) {
        assert!((p.y + n.y).abs() < 0.06e-3, "{p:?} vs {n:?}");
        assert_ne!(p.side, n.side);
        assert!((p.angles.0 - n.angles.0).abs() < 0.02 && (p.angles.1 - n.angles.1).abs() < 0.02);
    }
    let last = pos.last().unwrap();
    assert_eq!(last.side, Side::Right);
    assert!(
        last.angles.1 > 1.0 && last.angles.0 < last.angles.1,
        "{last:?}"
    );
    assert!(last.y > 5e-3 && last.y < 7.5e-3, "{last:?}");
}

// The dynamics take the nominal rolling radius from the vehicle: an r0 left out becomes the
// wheel radius, the same value is accepted, a different one is refused with the key named.
#[test]
fn geometry_follows_the_vehicle_wheel_radius() {
    let c = ContactGeometryConfig::default();
    assert_eq!(
        c.for_wheel_radius(0.43, "s.toml").unwrap().r0_mm,
        Some(430.0)
    );
    let same = ContactGeometryConfig {
        r0_mm: Some(430.2),
        ..Default::default()
    };
    assert!(same.for_wheel_radius(0.43, "s.toml").is_ok());
    let other = ContactGeometryConfig {
        r0_mm: Some(460.0),
        ..Default::default()
    };
    let e = other
        .for_wheel_radius(0.43, "s.toml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("s.toml") && e.contains("contact.geometry.r0_mm"),
        "{e}"
    );
}

/// Right-wheel contact angles of a table's rows [rad].
fn right_angles(t: &ContactTable) -> Vec<f64> {
    (0..t.n_y)
        .map(|i| t.row(0, i)[Field::RightAngle as usize])
        .collect()
}

// The interpenetration-averaged table (`[solver] table_elastic_approach_m`). References: the
// rigid table itself (Appendix A), which the average must equal at zero approach (exactly) and
// approach as δ → 0 (1e-7 m: within 2e-3 rad, the sampling of a 0.1 mm wide patch, on every row
// whose rigid point does not jump next to it); and the physics of the S1002/UIC60 tread →
// flange-root jump (rigid: 0.127 → 0.306 rad between two rows near 5.05 mm): at the static
// approach of a 55 kN wheel (0.07 mm) both lobes are compressed over ≈ 0.7 mm of lateral travel,
// so between 3 and 5.8 mm the angle turns monotonically and by less than half the rigid jump per
// 0.1 mm row (measured: 0.072 rad against 0.179).
#[test]
fn elastic_table_turns_the_contact_through_the_flange_root_jump() {
    let s = setup();
    let set = SearchSettings::default();
    let (lo, hi, dy) = (-8e-3, 8e-3, 1e-4);
    let rigid = ContactTable::build(&s, lo, hi, dy, &[], &set).unwrap();
    let zero = ContactTable::build_elastic(&s, (lo, hi), dy, &set, 0.0).unwrap();
    assert_eq!(zero.data, rigid.data);
    let (r, tiny) = (
        right_angles(&rigid),
        right_angles(&ContactTable::build_elastic(&s, (lo, hi), dy, &set, 1e-7).unwrap()),
    );
    let mut checked = 0;
    for i in 1..r.len() - 1 {
        if (r[i] - r[i - 1]).abs() < 0.02 && (r[i + 1] - r[i]).abs() < 0.02 {
            assert!(
                (tiny[i] - r[i]).abs() < 2e-3,
                "y = {:.2} mm: {} vs rigid {}",
                rigid.y_at(i) * 1e3,
                tiny[i],
                r[i]
            );
            checked += 1;
        }
    }
    assert!(checked > 100, "{checked}");
    let el = right_angles(&ContactTable::build_elastic(&s, (lo, hi), dy, &set, 7e-5).unwrap());
    let ys: Vec<f64> = (0..rigid.n_y).map(|i| rigid.y_at(i)).collect();
    let rows = |a: f64, b: f64| -> Vec<usize> {
        (0..ys.len())
            .filter(|&i| ys[i] >= a - 1e-9 && ys[i] <= b + 1e-9)
            .collect()
    };
    let rigid_jump = rows(4.5e-3, 5.5e-3)
        .into_iter()
        .map(|i| r[i + 1] - r[i])
        .fold(0.0f64, f64::max);
    assert!(rigid_jump > 0.15, "rigid jump {rigid_jump}");
    let mut steepest = 0.0f64;
    for i in rows(3e-3, 5.8e-3) {
        let d = el[i + 1] - el[i];
        assert!(
            d >= 0.0,
            "y = {:.2} mm: the angle turns back ({d})",
            ys[i] * 1e3
        );
        steepest = steepest.max(d);
    }
    println!("largest change per row: rigid {rigid_jump:.3} rad, elastic {steepest:.3} rad");
    assert!(steepest < 0.5 * rigid_jump, "{steepest}");
    // between the lobes the resultant lies between their rigid angles
    let mid = rows(5.0e-3, 5.0e-3)[0];
    assert!(el[mid] > 0.13 && el[mid] < 0.30, "{}", el[mid]);
}
