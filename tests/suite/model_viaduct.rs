//! The default viaduct (thesis §6.2): size, mass, and the pier–deck lateral frequency of
//! 1.84 Hz ± 3 % with uncracked piers (issue 2 §6); the first vertical frequency of one span in 6–7 Hz.

use railsafe::fe::{modal, AssemblyOptions};
use railsafe::model::deck::span_vertical_frequency;
use railsafe::model::modes::{describe, mode_energy};
use railsafe::model::{ModelSummary, Viaduct};
use railsafe::scenario::structure::{PierStiffness, Structure};

fn modes_of(s: &Structure, n: usize) -> (Vec<(String, f64)>, ModelSummary) {
    let v = Viaduct::build(s).unwrap();
    let a = v.model.fe.assemble(&AssemblyOptions::default()).unwrap();
    let summary = ModelSummary::of(&v.model, &a);
    let modes = modal(&a, n).unwrap();
    let list = modes
        .shapes
        .iter()
        .zip(&modes.freq_hz)
        .map(|(sh, f)| (describe(&mode_energy(&v.model, &a, sh)), *f))
        .collect();
    (list, summary)
}

#[test]
fn default_viaduct_pier_deck_lateral_frequency() {
    // the reference is the uncracked pier (the default scenario has the cracked EI_eff = 0.43 EI)
    let mut s = Structure::default();
    s.pier.stiffness = PierStiffness::elastic();
    let (modes, summary) = modes_of(&s, 6);
    println!("{}", summary.text());
    for (d, f) in &modes {
        println!("{f:8.4} Hz  {d}");
    }
    assert!(
        (30_000..=50_000).contains(&summary.dof_free),
        "{} free DOF",
        summary.dof_free
    );
    // 30 spans × 21 m × 13.4 t/m = 8442 t of deck (with track on it), plus piers and the track on
    // the embankments.
    let deck_and_track =
        summary.total_mass_kg - summary.mass_by_part_kg[&railsafe::model::Part::Pier];
    assert!(
        deck_and_track > 8442e3 && deck_and_track < 8442e3 + 60.0 * 700.0,
        "{deck_and_track}"
    );
    // Reference: thesis §6.4.2, uncracked piers with the deck: 1.84 Hz; tolerance 3 % (issue 2).
    let (d, f) = &modes[0];
    assert_eq!(d, "pier lateral");
    assert!(
        (f - 1.84).abs() / 1.84 <= 0.03,
        "first lateral frequency {f} Hz"
    );
}

#[test]
fn one_span_vertical_frequency() {
    let mut s = Structure::default();
    s.viaduct.spans = 1;
    s.viaduct.embankment_length = 6.0;
    let closed = span_vertical_frequency(&s.deck, s.viaduct.span_length);
    let (modes, _) = modes_of(&s, 12);
    for (d, f) in &modes {
        println!("{f:8.4} Hz  {d}");
    }
    let fe = modes
        .iter()
        .find(|(d, _)| d == "deck vertical")
        .expect("a deck vertical mode")
        .1;
    println!("closed form {closed:.3} Hz, FE with track and bearings {fe:.3} Hz");
    // Reference: simply supported beam f₁ = (π/L)²√(EI/m)/2π; the issue asks for 6–7 Hz. The FE
    // span adds bearing flexibility, the rails' continuity and the track's own resilience (±3 %).
    assert!((6.0..=7.0).contains(&closed));
    assert!((fe - closed).abs() / closed < 0.03, "{fe} vs {closed}");
}

#[test]
fn cracked_piers_lower_the_lateral_frequency() {
    // the full 30 spans: with few spans the abutments, through the deck's torsion, stiffen the
    // in-phase mode with a stiffness that does not scale with the pier's
    let mut s = Structure::default();
    s.pier.stiffness = PierStiffness::elastic();
    let (elastic, _) = modes_of(&s, 1);
    s.pier.stiffness = PierStiffness::Factor { factor: 0.43 };
    let (cracked, _) = modes_of(&s, 1);
    let ratio = cracked[0].1 / elastic[0].1;
    println!(
        "elastic {:.4} Hz, cracked {:.4} Hz, ratio {ratio:.4}",
        elastic[0].1, cracked[0].1
    );
    // Reference: thesis §6.4.3, EI_eff = 0.43 EI. The pier-dominated mode scales as √0.43 = 0.656;
    // the track and bearings, whose stiffness is not scaled, raise the ratio slightly (< 3 %).
    assert_eq!(cracked[0].0, "pier lateral");
    assert!(
        ratio > 0.43f64.sqrt() && ratio < 1.03 * 0.43f64.sqrt(),
        "{ratio}"
    );
}
