//! The train on the bridge by the direct method (thesis §4.2, §4.6, Appendix C, §6.7).
//!
//! * [`rail`]: the rail element under a moving wheel (Hermite shape functions), or a rigid rail.
//! * [`wheel_law`]: the local contact law (table geometry, Hertz, creep model).
//! * [`coupling`]: all wheels, the per-step coupled DOF set and the contact forces/tangents.
//! * [`flexibility`]: cached dynamic flexibility `A⁻¹` at the rail DOFs (Appendix C).
//! * [`lockstep`]: K realisations stepped together, sharing the structure solves (issue 8).
//! * [`newton`]: Newton on the coupled DOFs in flexibility form.
//! * [`stepper`]: HHT-α stepping with the per-step coupled set (design in its docs).
//! * [`statics`]: static equilibrium under gravity (§4.6.4).
//! * [`setup`]: model, loads (gravity, relative-motion ground acceleration), timing (eq. 6.1).
//! * [`simulate`]: one passage ([`simulate()`], [`DirectMethod`]).
pub mod coupling;
pub mod flexibility;
pub mod lockstep;
pub mod newton;
pub mod rail;
pub mod setup;
pub mod simulate;
pub mod statics;
pub mod stepper;
pub mod wheel_law;

pub use lockstep::{simulate_lockstep, LockstepOutcome};
pub use simulate::{
    passage_statics, simulate, simulate_full, simulate_passage, simulate_passage_with,
    DirectMethod, DirectRun, RunSummary, StageBreakdown,
};
