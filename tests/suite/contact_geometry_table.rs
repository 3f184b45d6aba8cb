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
