//! Wheel–rail contact geometry (thesis §4.3, Appendix A): profiles, online contact search
//! (convex Newton search and concave discretised search), Hertz penetration of a loaded wheel
//! or wheelset, rigid-wheelset lookup tables and EN 15302 equivalent conicity.
//!
//! Frames: every profile is stored as the right-hand side of the track (z downwards, flange and
//! gauge face at −y); the left side is handled as its mirror image (see [`profile`], [`wheelset`]).
//! SI units throughout.

// Profiles and their parameterisation.
pub mod builtin;
pub mod incline;
pub mod profile;
pub mod reader;
pub mod spline;

// Online contact search.
pub mod concave;
pub mod contact_point;
pub mod convex;
pub mod elastic;
pub mod pose;
pub mod search;

// Rigid wheelset, lookup table, sweeps, conicity, scenario section.
pub mod config;
pub mod conicity;
pub mod interpenetration;
pub mod sweep;
pub mod table;
pub mod wheelset;

pub use config::{ContactGeometryConfig, SearchMode, DEFAULT_R0_MM};
pub use conicity::DeltaR;
pub use contact_point::{ContactPoint, Curvatures, SearchMethod};
pub use elastic::{loaded_equilibrium, wheel_under_load, ElasticMaterial};
pub use pose::WheelPose;
pub use profile::{Profile, ProfileKind, WheelPart};
pub use search::{
    search_wheel, SearchSettings, SearchStatus, SearchWorkspace, WarmStart, WheelContact,
};
pub use table::{ContactJump, ContactTable, Field, FIELDS};
pub use wheelset::{equilibrium, wheel_on_rail, Equilibrium, Side, TrackSetup};
