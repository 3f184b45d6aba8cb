//! Case 6 (issue 10): convergence in the time step. The default scenario (30 spans, regular-
//! operation irregularities, no earthquake, exact book of tables) with one car (the study's car
//! count) at 350 km/h, run with Δt and Δt/2: the peak contact forces while the train is on the
//! bridge (max Q, min Q, max |Y| over all wheels) change by less than 3 % (issue 10).
//!
//! Measured (Δt vs Δt/2): max Q 70.32 vs 69.47 kN (+1.2 %), min Q 41.78 vs 42.43 kN (−1.5 %),
//! max |Y| 3.60 vs 3.63 kN (−0.7 %): passes. Before the dead-load rail reference was subtracted
//! with the right sign (coupling.rs `rail_reference`, session 8) the wheels ran over twice the
//! deck's dead-load sag, with crests of ≈ 4.5e-3 rad at every deck joint; the wheel unloading just
//! past each joint (min Q 19.27 vs 20.86 kN, −7.6 %) was a sharp wheel–track bounce that
//! Δt = 0.004 s resolved only to ≈ 4–7 %, and it made this check fail.

use crate::dynamics::direct::{simulate_full, DirectRun};
use crate::dynamics::history::RunOptions;
use crate::scenario::Scenario;
use crate::validate::ValidationRecord;
use crate::Result;

const CASE: &str = "convergence";

/// Peak (max Q, min Q, max |Y|) [N] between bridge entry and exit.
pub fn peaks(r: &DirectRun) -> [f64; 3] {
    let h = &r.history;
    let mut p = [f64::NEG_INFINITY, f64::INFINITY, 0.0f64];
    for (i, &t) in h.t.iter().enumerate() {
        if t < h.bridge_entry_s || t > h.bridge_exit_s {
            continue;
        }
        for w in &h.wheels {
            p[0] = p[0].max(w.q_n[i]);
            p[1] = p[1].min(w.q_n[i]);
            p[2] = p[2].max(w.y_n[i].abs());
        }
    }
    p
}

/// Records of case 6 for `scenario` at `speed_kmh`: the peaks at Δt/2 are the reference.
pub fn convergence_of(scenario: &Scenario, speed_kmh: f64) -> Result<Vec<ValidationRecord>> {
    let opt = RunOptions {
        speed_kmh,
        no_earthquake: true,
        ..Default::default()
    };
    let coarse = simulate_full(scenario, &opt, false)?;
    let mut fine_s = scenario.clone();
    fine_s.solver.dt *= 0.5;
    fine_s.solver.output_every *= 2;
    let fine = simulate_full(&fine_s, &opt, false)?;
    let (a, b) = (peaks(&coarse), peaks(&fine));
    Ok(["max_Q_N", "min_Q_N", "max_abs_Y_N"]
        .iter()
        .enumerate()
        .map(|(k, q)| ValidationRecord::relative(CASE, q, a[k], b[k], 0.03, "N"))
        .collect())
}

/// The records of case 6 (default viaduct, one car, 350 km/h).
pub fn convergence() -> Result<Vec<ValidationRecord>> {
    let mut s = Scenario::builtin();
    s.train.cars = 1;
    s.excitation.seismic.enabled = false;
    convergence_of(&s, 350.0)
}
