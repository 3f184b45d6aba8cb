//! Case 6 (issue 10): convergence in the time step. The default scenario (30 spans, regular-
//! operation irregularities, no earthquake, exact book of tables) with one car (the study's car
//! count) at 350 km/h, run with Δt and Δt/2: the peak contact forces while the train is on the
//! bridge (max Q, min Q, max |Y| over all wheels) change by less than 3 % (issue 10).
//!
//! Known failure, min Q. Measured (Δt vs Δt/2): max Q 75.80 vs 76.19 kN (0.5 %), max |Y| 3.83 vs
//! 3.90 kN (1.7 %), min Q 19.27 vs 20.86 kN (−7.6 %); before the table-mode Hertz constants got
//! the ½ of eq. 4.32 (Δt, Δt/2, Δt/4): min Q 19.37, 20.82, 20.92 kN. On the first
//! three spans alone: min Q 27.78, 28.99, 28.90, 28.88 kN (Δt/8; −4.2 %), max |Y| 3.44, 3.32, 3.34,
//! 3.34 kN (3.5 %), the same with Polach (27.76 … 28.87 kN; 3.40, 3.28 kN). The minimum is a wheel
//! unloading just past a deck joint, where the rail kinks over the simply supported span ends (it
//! is there without irregularities too: 31.17 kN at Δt vs 31.73 kN at Δt/8). The errors fall
//! ≈ 10× per halving: clean convergence of a sharp, high-frequency event (wheel–track bounce,
//! tens of Hz) that Δt = 0.004 s (chosen in §6.7.1 for 8 steps per 3 m wavelength at 350 km/h)
//! resolves only to ≈ 4–7 %. Newton tolerance, contact tangent and irregularity sampling change
//! it by ≤ 1 N; Newmark (α = 0) gives 28.04 kN on three spans. Not loosened.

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
