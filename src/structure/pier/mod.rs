//! Seismic behaviour of a reinforced-concrete pier (thesis §3.4, §6.4; issue 9):
//!
//! 1. [`pushover`]: fibre-section frame model under constant gravity and increasing top
//!    displacement → capacity curve with cracking, first-yield and ultimate points (Fig. 6.15);
//! 2. [`time_history`]: the same model with the deck mass under a ground acceleration, HHT-α +
//!    Newton, Rayleigh damping (Figs. 6.16, 6.17);
//! 3. [`calibration`]: secant stiffness at δ_max on the capacity curve → EI_eff (eq. 6.2), the
//!    minimum over the intensities adopted, linear check (Fig. 6.18).
//!
//! Building blocks: [`material`] (Mander concrete, Menegotto–Pinto steel), [`fibre_section`],
//! [`frame_element`] (displacement-based, corotational), [`model`], [`static_solver`], [`modal`],
//! [`section_analysis`], [`annex_c`], [`sizing`], [`config`], [`stiffness_option`] (the calibrated
//! EI_eff/EI for the train–bridge model).

pub mod annex_c;
pub mod calibration;
pub mod config;
pub mod fibre_section;
pub mod frame_element;
pub mod linalg;
pub mod material;
pub mod modal;
pub mod model;
pub mod pushover;
pub mod section_analysis;
pub mod sizing;
pub mod static_solver;
pub mod stiffness_option;
pub mod time_history;

pub use calibration::{calibrate, Calibration, GroundMotion};
pub use config::PierConfig;
pub use pushover::{run_pushover, CapacityCurve};
pub use stiffness_option::calibrated_ratio;
pub use time_history::{run_time_history, Rayleigh, TimeHistory};
