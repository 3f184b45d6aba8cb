//! HHT-α integration of `M a + C v + K u + f_nl(u, v) = f_ext(t) + Gᵀ λ`, `G u = r(t)` (eqs. 4.67–4.102).
//!
//! Design (the "dynamic flexibility" form of the Appendix C block factorisation):
//! the linear part `M, C, K` (structure, track and the linear part of the vehicles) gives the
//! effective matrix `A = M/(βΔt²) + (1+α)γ/(βΔt) C + (1+α) K`, constant for a fixed Δt. It is
//! factorised once (sparse Cholesky, eq. C.3) and condensed onto the few *coupled* DOFs `S` where
//! nonlinear forces act or constraints apply: `K_S = (Eᵀ A⁻¹ E)⁻¹` (eqs. C.4, C.9). Each step does one
//! sparse solve for the linear predictor; each Newton iteration solves only the small dense system
//! in (Δu_S, Δλ) (eq. 4.101 condensed onto `S`); the full displacement is recovered with the
//! precomputed `A⁻¹ E K_S`. This is algebraically identical to eqs. C.1–C.18.
//!
//! Conventions: `f_nl` is an internal force (same side as `K u`); constraint forces `Gᵀλ` act like
//! external loads, so λ is the force the constraint applies (eq. 4.69). Loads, nonlinear and
//! constraint forces are α-weighted as in eq. (4.67); the constraints hold exactly at t + Δt (4.94).
//! The active constraint set (contact search) is fixed per (sub)step from the predicted
//! displacements; a failing step is halved up to `NewtonParams::max_cutbacks` times, each Δt level
//! factorised once and cached.
mod coefficients;
mod coupling;
mod dense_lu;
mod fused_rhs;
mod integrator;
mod linear_system;
pub(crate) mod multi_rhs;
mod params;
pub(crate) mod sparse_rhs;
mod state;
pub(crate) mod structure_block;
mod timers;

pub use coefficients::HhtCoefficients;
pub use coupling::{ConstraintRows, CoupledForces, Coupling, LinearCoupling};
pub use dense_lu::{DenseLu, FastLu};
pub use fused_rhs::FusedMatrices;
pub use integrator::{HhtIntegrator, StepReport};
pub use linear_system::{csc_matvec_add, LinearSystem};
pub use params::{HhtParams, NewtonParams};
pub use state::State;
pub use timers::{NewtonStats, StageTimers};
