//! The pier default: solid 4.0 m × t RC section, 10 m, fixed base, E = 33 GPa, 24 kN/m³, with
//! 281 t lumped at the top → first lateral frequency 1.84 Hz (thesis §6.4.2, uncracked).

use railsafe::model::pier::{solve_transverse_dimension, standalone_lateral_frequency};
use railsafe::scenario::structure::{Pier, PierStiffness};

const DECK_MASS: f64 = 281e3; // kg, thesis §6.4.2

/// The default pier with the uncracked (gross elastic) stiffness.
fn elastic() -> Pier {
    Pier {
        stiffness: PierStiffness::elastic(),
        ..Pier::default()
    }
}

#[test]
fn stored_transverse_dimension_is_the_solved_one() {
    // t is sized on the uncracked pier (the default scenario's piers are cracked, 0.43 EI)
    let p = elastic();
    let t = solve_transverse_dimension(&p, DECK_MASS, 1.84).unwrap();
    println!("solved t = {t:.6} m (stored {})", p.transverse_dimension);
    // the default scenario stores t rounded to 0.1 mm
    assert!(
        (t - p.transverse_dimension).abs() < 1e-4,
        "solved {t}, stored {}",
        p.transverse_dimension
    );
    assert!((1.0..=1.1).contains(&t));
    let f = standalone_lateral_frequency(&p, DECK_MASS).unwrap();
    // Reference: thesis §6.4.2, 1.84 Hz; the stored rounding moves f by < 0.02 %.
    assert!((f - 1.84).abs() / 1.84 < 2e-4, "f = {f}");
}

#[test]
fn cracked_stiffness_scales_the_frequency_by_its_square_root() {
    // Pure bending mode with unchanged mass: f ∝ √EI exactly (thesis §6.4.3, 43 % of EI).
    let elastic = elastic();
    let cracked = Pier {
        stiffness: PierStiffness::Factor { factor: 0.43 },
        ..Pier::default()
    };
    let (fe, fc) = (
        standalone_lateral_frequency(&elastic, DECK_MASS).unwrap(),
        standalone_lateral_frequency(&cracked, DECK_MASS).unwrap(),
    );
    println!("elastic {fe:.4} Hz, cracked {fc:.4} Hz");
    assert!((fc / fe - 0.43f64.sqrt()).abs() < 1e-6);
}
