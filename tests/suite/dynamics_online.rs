//! Contact search mode `online` of the dynamics (issue 10): the wheel law from the online search
//! (thesis §4.3.2, up to three points per wheel: tread, a second tread lobe, flange) against the table law (Appendix A), flange contact,
//! two-point tread contact, a short passage in both modes, an earthquake passage into flange-root
//! contact, a flange climb under earthquake that needs sub-steps below Δt/16, and the `railsafe run`
//! option.

use railsafe::contact::geometry::{ContactTable, ElasticMaterial};
use railsafe::contact::mechanics::hertz::HertzConstants;
use railsafe::contact::mechanics::linear::KalkerLinear;
use railsafe::dynamics::direct::simulate_full;
use railsafe::dynamics::direct::wheel_law::{
    smooth_row, wheel_force, wheel_force_online, LawData, OnlineGeometry, OnlineWarm,
};
use railsafe::dynamics::history::RunOptions;
use railsafe::scenario::solver::{ContactSearch, TrackKind};
use railsafe::scenario::structure::PierStiffness;
use railsafe::scenario::Scenario;
use std::process::Command;

/// Table and online laws of the built-in geometry, creep off (normal forces only).
fn laws(table: &ContactTable) -> (LawData<'_>, LawData<'_>) {
    let s = Scenario::builtin();
    let g = &s.contact.geometry;
    let make = |online| {
        let mut law = LawData::with_table(
            table,
            HertzConstants::new(1.0 / 0.43, 1.0 / 0.3, 210e9, 0.28, "test").unwrap(),
            &KalkerLinear,
            [82e9, 0.28, 0.3, 0.1],
            0.75,
            online,
        );
        law.creep_on = false;
        law
    };
    let online = OnlineGeometry::new(
        g.setup().unwrap(),
        g.search_settings(),
        ElasticMaterial::from_shear(82e9, 0.28),
    )
    .unwrap();
    (make(None), make(Some(online)))
}

fn table() -> ContactTable {
    let s = Scenario::builtin();
    let g = &s.contact.geometry;
    g.table(0.012, 1e-4).unwrap()
}

/// Relative kinematics `[Δx, Δy, Δz, y_axle, ψ, φ]` of the wheel on `side` with the rigid
/// wheelset of the table at lateral position `y_axle` (dynamics frame, y to the left) lowered by
/// `approach` [m]: Δz = R + s e φ − approach, roll φ of the table.
fn disp_at(table: &ContactTable, side: usize, y_axle: f64, approach: f64) -> [f64; 6] {
    let row = smooth_row(table, -y_axle);
    let s = if side == 0 { 1.0 } else { -1.0 };
    [
        0.0,
        0.0,
        row[0] + s * 0.75 * row[1] - approach,
        y_axle,
        0.0,
        row[1],
    ]
}

// Tread contact (wheelset within ±3 mm of the centre, 50 µm vertical approach): the online
// law finds a loaded tread point (and possibly a second tread lobe, `tread_second`) whose contact
// angle is the table's within 5 mrad and whose
// vertical approach is the table's within 3 µm (the table is the rigid wheelset's contact,
// interpolated in y; the search is exact at the pose). The normal forces differ by the Hertz
// constants only: table mode uses fixed curvatures (wheel radius, 300 mm rail crown), the online
// law the local ones of eq. (4.32), so they agree in sign and order (ratio 0.3–3), not in value.
#[test]
fn online_law_agrees_with_table_on_the_tread() {
    let t = table();
    let (tab, onl) = laws(&t);
    let g = onl.online.as_ref().unwrap();
    for side in [0, 1] {
        for y in [-3e-3, -1e-3, 0.0, 0.5e-3, 2e-3] {
            let d6 = disp_at(&t, side, y, 5e-5);
            let d5 = [d6[0], d6[1], d6[2], d6[3], d6[4]];
            let ft = wheel_force(&tab, side, 0.0, &d5, &[0.0; 4]);
            let (fo, c, _) =
                wheel_force_online(&onl, g, side, 0.0, &d6, &[0.0; 4], &OnlineWarm::default())
                    .unwrap();
            eprintln!(
                "side {side} y {:.1} mm: table angle {:.4} N {:.0}, online angle {:.4} N {:.0} approach {:.2e} points {}",
                y * 1e3,
                ft.angle,
                ft.normal,
                fo.angle,
                fo.normal,
                fo.approach,
                fo.points
            );
            // the tread point is the table's; a second tread lobe may carry load as well (at
            // y = 0 the S1002/UIC60 overlap at 50 µm has a second minimum 10.6 mm further in,
            // 41 µm deep, joined to the first: share 0.17)
            let tread = c.contact.tread.expect("a tread point");
            assert_eq!(fo.flag, 1);
            assert!(c.contact.flange.is_none_or(|p| !p.in_contact()));
            assert!((1..=2).contains(&fo.points), "side {side} y {y}");
            assert!(
                (tread.contact_angle - ft.angle).abs() < 5e-3,
                "side {side} y {y}"
            );
            assert!((fo.approach - 5e-5).abs() < 3e-6, "side {side} y {y}");
            let ratio = fo.normal / ft.normal;
            assert!((0.3..3.0).contains(&ratio), "{ratio}");
            if fo.points == 1 {
                // the lateral/vertical force ratio is −s tan δ in both modes
                let s = if side == 0 { 1.0 } else { -1.0 };
                assert!((fo.f[1] / fo.f[2] + s * fo.angle.tan()).abs() < 1e-9);
            }
        }
    }
}

// A wheelset pushed 6.4 mm to the left (the left flange past the flange jump at ≈ 6.3 mm of the
// S1002/UIC60 pair, rigid table position) and lowered by 0.3 mm: the left wheel's load is on its
// flange (contact angle ≈ 1.22 rad, flag 2) with a lateral force towards the track centre larger
// than twice its vertical force, while at 6.0 mm it is still on the flange root (angle ≈ 0.40,
// flag 2 by the angle, lateral force below the vertical one). With the tread lifted (the rigid
// wheelset rolls and rises on the flange) the tread candidate carries no load at these poses.
#[test]
fn flange_contact_gives_a_large_lateral_force() {
    let t = table();
    let (tab, onl) = laws(&t);
    let g = onl.online.as_ref().unwrap();
    let at = |y: f64| {
        let d6 = disp_at(&t, 0, y, 3e-4);
        let (fo, c, _) =
            wheel_force_online(&onl, g, 0, 0.0, &d6, &[0.0; 4], &OnlineWarm::default()).unwrap();
        eprintln!(
            "y {y}: {fo:?}\n  tread {:?}\n  flange {:?}",
            c.contact
                .tread
                .map(|p| (p.s_wheel, p.penetration, p.contact_angle)),
            c.contact
                .flange
                .map(|p| (p.s_wheel, p.penetration, p.contact_angle))
        );
        (fo, c, d6)
    };
    let (fo, c, d6) = at(6.4e-3);
    assert_eq!(fo.flag, 2);
    assert!(fo.points >= 1);
    let flange = c.contact.flange.expect("flange point");
    assert!(flange.in_contact() && flange.contact_angle > 1.0);
    // left wheel: towards the centre is −y
    assert!(fo.f[1] < -2.0 * fo.f[2], "{:?}", fo.f);
    let d5 = [d6[0], d6[1], d6[2], d6[3], d6[4]];
    let ft = wheel_force(&tab, 0, 0.0, &d5, &[0.0; 4]);
    assert_eq!((ft.points, ft.flag), (1, 2));
    let (root, _, _) = at(6.0e-3);
    assert_eq!(root.flag, 2);
    assert!(root.f[1] < 0.0 && -root.f[1] < root.f[2], "{:?}", root.f);
}

fn rigid_short(mode: ContactSearch, duration_s: f64) -> Scenario {
    let mut s = Scenario::builtin();
    s.structure.viaduct.spans = 3;
    s.train.cars = 1;
    s.excitation.seismic.enabled = false;
    s.excitation.irregularity.enabled = false;
    s.solver.track = TrackKind::Rigid;
    s.solver.duration_s = Some(duration_s);
    s.solver.contact_search = mode;
    s
}

// One car on a rigid track without irregularities for 0.2 s at 200 km/h in both modes: every wheel
// carries its static load within 0.5 % (at rest and while running, no excitation) in both, the
// modes' wheel loads agree within 0.5 % of the static load, lateral forces stay below 2 kN, no
// contact search fails, and the summary names the mode.
#[test]
fn rigid_track_passage_agrees_between_modes() {
    let opt = RunOptions {
        speed_kmh: 200.0,
        no_earthquake: true,
        ..Default::default()
    };
    let tab = simulate_full(&rigid_short(ContactSearch::Table, 0.2), &opt, false).unwrap();
    let onl = simulate_full(&rigid_short(ContactSearch::Online, 0.2), &opt, false).unwrap();
    assert!(onl.summary.failure.is_none(), "{:?}", onl.summary.failure);
    assert_eq!(onl.summary.contact_search, "online");
    assert_eq!(tab.summary.contact_search, "table");
    assert_eq!(onl.summary.contact_search_failures, 0);
    for (wt, wo) in tab.history.wheels.iter().zip(&onl.history.wheels) {
        let q0 = wt.static_load_n;
        for (qt, qo) in wt.q_n.iter().zip(&wo.q_n) {
            assert!(
                (qt - q0).abs() < 5e-3 * q0,
                "{} table {qt} vs {q0}",
                wt.name()
            );
            assert!(
                (qo - q0).abs() < 5e-3 * q0,
                "{} online {qo} vs {q0}",
                wo.name()
            );
        }
        assert!(wo.y_n.iter().all(|y| y.abs() < 2e3), "{}", wo.name());
        assert!(wo.contact.iter().all(|&c| c == 1), "{}", wo.name());
    }
}

// `railsafe run --contact-search online` runs and records the mode; the scenario key
// `solver.contact_search` rejects an unknown mode with an error naming the key.
#[test]
fn cli_run_accepts_the_contact_search_mode() {
    let dir = std::env::temp_dir().join(format!("railsafe_online_cli_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let scen = dir.join("s.toml");
    std::fs::write(
        &scen,
        "[train]\ncars = 1\n[excitation.seismic]\nenabled = false\n\
         [excitation.irregularity]\nenabled = false\n\
         [solver]\ntrack = \"rigid\"\nduration_s = 0.02\n",
    )
    .unwrap();
    let out = dir.join("out");
    let st = Command::new(env!("CARGO_BIN_EXE_railsafe"))
        .args([
            "run",
            scen.to_str().unwrap(),
            "--quiet",
            "--contact-search",
            "online",
        ])
        .args(["--speed-kmh", "100", "--out", out.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        st.status.success(),
        "{}",
        String::from_utf8_lossy(&st.stderr)
    );
    let summary = std::fs::read_to_string(out.join("summary.json")).unwrap();
    assert!(
        summary.contains("\"contact_search\": \"online\""),
        "{summary}"
    );

    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "[solver]\ncontact_search = \"bogus\"\n").unwrap();
    let st = Command::new(env!("CARGO_BIN_EXE_railsafe"))
        .args(["run", bad.to_str().unwrap(), "--quiet", "--out"])
        .arg(dir.join("out_bad"))
        .output()
        .unwrap();
    assert!(!st.status.success());
    let err = String::from_utf8_lossy(&st.stderr);
    assert!(err.contains("contact_search"), "{err}");
    assert!(err.contains("online"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

// The default scenario's T = 310 y earthquake at offset 2 (one car, 350 km/h) pushes the left
// wheels into flange-root contact at t ≈ 8.5 s (relative lateral displacement 6–7 mm, contact
// angle 0.4–0.56 rad), where the S1002 flange root and the UIC60 gauge corner are nearly
// conformal (wheel curvature −0.68 … −0.9 of the rail's 1/13 mm). With the online concavity
// ratio at 0.9 the same contact region was taken by the convex point in one Newton iteration and
// by the concave search's (0.56 mm away, 46 mrad steeper) in the next, and Newton cycled between
// them until the run failed at 8.49 s; with `ONLINE_CONCAVITY_RATIO` = 1 it runs. Reference: the
// table mode (Appendix A law) over the same 9 s: peaks agree within 35 % (measured: single-point
// online law max Q +4.5 %, min Q −8.6 %, max |Y| −4.4 %; with the second tread lobe
// (`tread_second`) +14.6 %, −8.5 %, −4.8 %; both modes with flange contact; since the track is
// levelled on the dead-load state (coupling.rs `rail_reference`, session 8) −20.5 %, +8.2 %,
// −20.9 %: the table mode's maximum is one flange-root impact, 96.4 kN at t = 8.516 s, a single
// 4 ms step, against the online law's 76.6 kN; with the contact geometry at the car's wheel
// radius 430 mm instead of the benchmark's 460 mm, session 9: −14.5 %, +8.0 %, −26.9 %, the
// table's max |Y| 39.1 kN against 28.6 kN, again single flange-root impacts; with the spin
// creepage at the wheelset's rolling speed V/r_c instead of V/r, session 10: −14.5 %, +31.0 %,
// −26.9 %, the table's min Q 29.4 kN against 38.5 kN, one unloading during a flange-root impact,
// where the table law's spin is 4–5 % larger than before; band 30 → 35 %). The band is that of two contact models in
// flange-root contact: the table's one point with fixed Hertz constants against the online law's
// points with their local curvatures, the second lobe loaded as well. The comparison keeps the
// uncracked piers it was measured with; since session 11 the default scenario has the cracked
// EI_eff = 0.43 EI (§6.4.3), whose stronger sway gives (measured) online against table −14.8 %
// max Q (80.4 against 94.4 kN), +91 % min Q (29.7 against 15.5 kN: the table's unloading during
// a flange-root impact), −7.3 % max |Y|; there the test checks that the online mode runs through
// the flange-root contact.
#[test]
fn online_mode_runs_earthquake_flange_root_contact() {
    let mut s = Scenario::builtin();
    s.train.cars = 1;
    s.solver.duration_s = Some(9.0);
    let cracked = s.clone();
    s.structure.pier.stiffness = PierStiffness::elastic();
    let opt = RunOptions {
        offset_index: 2,
        ..Default::default()
    };
    let peaks = |s: &Scenario, mode| {
        let mut s = s.clone();
        s.solver.contact_search = mode;
        let r = simulate_full(&s, &opt, false).unwrap();
        assert!(r.summary.failure.is_none(), "{:?}", r.summary.failure);
        let flange = r
            .history
            .wheels
            .iter()
            .any(|w| w.contact.iter().any(|&c| c == 2));
        (
            r.summary.max_Q_N,
            r.summary.min_Q_N,
            r.summary.max_abs_Y_N,
            flange,
        )
    };
    let (on, tab) = (
        peaks(&s, ContactSearch::Online),
        peaks(&s, ContactSearch::Table),
    );
    println!("online {on:?}\ntable  {tab:?}");
    assert!(on.3 && tab.3, "flange contact in both modes");
    for (a, b) in [(on.0, tab.0), (on.1, tab.1), (on.2, tab.2)] {
        assert!((a / b - 1.0).abs() < 0.35, "{a} vs {b}");
    }
    let c = peaks(&cracked, ContactSearch::Online);
    println!("online, cracked piers {c:?}");
    assert!(c.3, "flange contact with the default cracked piers");
}

// Two-point tread contact (`WheelContact::tread_second`): at y = 0.6 mm the S1002/UIC60 tread
// has two gap minima (contact angles ≈ 0.026 and 0.064 rad), and a roll sweep of the wheel
// (−0.6 … −0.2 mrad in 0.005 mrad steps, 50 µm approach) makes the other one the deepest. The
// single deepest point (the law before, recomputed here from the candidates with the online
// Hertz constants) jumps there by more than 8 kN in one step; the law with both points (the
// second by its share, `saddle_share` in search.rs) changes by less than 2 kN per step, i.e.
// a slope below the Hertz stiffness 1.5 N/δ ≈ 1.5e9 N/m over the 3.75 µm a step moves the
// contact (measured: largest single-point jump 10.6 kN; largest step of the law 0.92 kN).
#[test]
fn two_point_tread_contact_keeps_the_law_continuous() {
    let t = table();
    let (_tab, onl) = laws(&t);
    let g = onl.online.as_ref().unwrap();
    let material = ElasticMaterial::from_shear(82e9, 0.28);
    let single = |c: &railsafe::contact::geometry::search::WheelContact| {
        let p = c.deepest().unwrap();
        let a = 0.5 * (p.curvatures.wheel_x + p.curvatures.rail_x);
        let b = (0.5 * (p.curvatures.wheel_y + p.curvatures.rail_y)).max(0.3 * a);
        HertzConstants::new(a, b, material.young, material.nu, "test")
            .unwrap()
            .normal_force(p.penetration)
            .0
    };
    let mut warm = OnlineWarm::default();
    let (mut last, mut last_single) = (f64::NAN, f64::NAN);
    let (mut law_step, mut single_step, mut two) = (0.0f64, 0.0f64, 0);
    for k in -120..=-40 {
        let mut d6 = disp_at(&t, 0, 0.6e-3, 5e-5);
        d6[5] += k as f64 * 0.005e-3;
        let (fo, c, _) = wheel_force_online(&onl, g, 0, 0.0, &d6, &[0.0; 4], &warm).unwrap();
        let n1 = single(&c.contact);
        if k > -120 {
            law_step = law_step.max((fo.normal - last).abs());
            single_step = single_step.max((n1 - last_single).abs());
        }
        two += (fo.points == 2) as usize;
        (last, last_single) = (fo.normal, n1);
        warm = c.warm();
    }
    println!("largest step: law {law_step:.0} N, single point {single_step:.0} N; {two} poses with two points");
    assert!(single_step > 8e3, "{single_step}");
    assert!(law_step < 2e3, "{law_step}");
    assert!(two > 40, "{two}");
}

// Online mode, alert-limit track (Table 6.5 amplitudes), 350 km/h, PGA 1.42 m/s², offset 3 of 5,
// one car: the right wheel of the third wheelset climbs its flange at t ≈ 7.75 s (Y/Q ≈ 2.6,
// Q down to 8.6 kN). With at most 4 halvings of the step (the default until session 14) Newton
// failed at t = 7.776 s on the rail under that wheel; with the default 10 the passage goes on,
// through the impact, with its contact forces. Reference: the run completes and its flange
// contact recovers (Q back above 50 % of the static 55 kN before t = 8 s).
#[test]
fn online_flange_climb_under_earthquake_needs_deeper_cutbacks_and_completes() {
    use railsafe::excitation::config::Amplitude;
    use railsafe::excitation::irregularity::TrackQuality;
    use railsafe::model::vehicle::car::Side;
    let mut s = Scenario::builtin();
    s.train.cars = 1;
    s.solver.duration_s = Some(8.0);
    s.solver.contact_search = ContactSearch::Online;
    s.excitation.irregularity.quality = TrackQuality::Alert;
    s.excitation.irregularity.amplitude = Amplitude::ThesisTable65;
    assert_eq!(s.solver.max_cutbacks, 10, "default");
    let opt = RunOptions {
        speed_kmh: 350.0,
        pga_ms2: Some(1.42),
        offset_index: 2,
        offset_count: 5,
        ..Default::default()
    };
    let r = simulate_full(&s, &opt, false).unwrap();
    assert!(r.summary.failure.is_none(), "{:?}", r.summary.failure);
    assert!(
        r.summary.cutbacks > 0,
        "the impact is resolved on sub-steps"
    );
    let h = &r.history;
    let w = h
        .wheels
        .iter()
        .find(|w| w.car == 1 && w.axle == 3 && w.side == Side::Right)
        .expect("wheel w1.3R");
    let (mut climb, mut recovered) = (false, false);
    for (k, &t) in h.t.iter().enumerate() {
        if (7.70..7.80).contains(&t) && w.q_n[k] < 15e3 && w.y_n[k] > 15e3 {
            climb = true;
        }
        if climb && t > 7.78 && w.q_n[k] > 27.5e3 {
            recovered = true;
        }
    }
    assert!(climb, "the flange climb of w1.3R is in this run");
    assert!(recovered, "the wheel is loaded again after the climb");
}
