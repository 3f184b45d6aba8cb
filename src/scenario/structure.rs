//! `[structure]`: the viaduct, its deck, bearings, piers, the ballasted track and the damping.
//!
//! Defaults reproduce the idealised Alverca viaduct of thesis §6.2 (Table 6.1), with the documented
//! assumptions of issue 2 for the deck and pier data that are not public.

use serde::{Deserialize, Serialize};

/// The whole structure. TOML `[structure]`; every sub-table is optional.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct Structure {
    /// Span layout and embankments (`[structure.viaduct]`).
    pub viaduct: ViaductLayout,
    /// Deck beams (`[structure.deck]`).
    pub deck: Deck,
    /// Elastomeric bearings (`[structure.bearings]`).
    pub bearings: Bearings,
    /// Piers (`[structure.pier]`).
    pub pier: Pier,
    /// Ballasted track (`[structure.track]`).
    pub track: Track,
    /// Rayleigh damping of the structure (`[structure.damping]`).
    pub damping: Damping,
}

/// Span layout. Thesis §6.2.2: 30 simply supported spans of 21 m on 10 m piers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ViaductLayout {
    /// Number of simply supported spans, –. Default 30.
    pub spans: usize,
    /// Length of one span (bearing to bearing), m. Default 21.0. Must be a multiple of the
    /// sleeper spacing so deck nodes fall under the sleepers.
    pub span_length: f64,
    /// Length of track modelled on each embankment beyond the abutments, m (≥ 30 m). Default 30.0.
    pub embankment_length: f64,
}

impl Default for ViaductLayout {
    fn default() -> Self {
        ViaductLayout {
            spans: 30,
            span_length: 21.0,
            embankment_length: 30.0,
        }
    }
}

/// Deck of one span as a beam along x. The deck axis lies at bearing level (pier top).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Deck {
    /// Young's modulus of the prefabricated beam concrete, Pa. Default 48.08e9 (Table 6.1).
    pub e: f64,
    /// Poisson's ratio of the deck concrete, –. Default 0.2.
    pub poisson: f64,
    /// Cross-section area (axial stiffness only; mass is given separately), m². Default 4.0 (assumed
    /// U-girder + top slab).
    pub area: f64,
    /// Second moment of area for vertical bending, m⁴. Default 0.93: with 13.4 t/m the simply
    /// supported 21 m span has f₁ = (π/L)²√(EI/m)/2π = 6.51 Hz (issue 2: 6–7 Hz).
    pub iy: f64,
    /// Second moment of area for lateral bending, m⁴. Default 10.0 (assumed; wide box section).
    pub iz: f64,
    /// Saint-Venant torsion constant, m⁴. Default 3.0 (assumed single-cell box).
    pub j: f64,
    /// Total mass per length of the deck with ballast, track and non-structural elements, kg/m.
    /// Default 13_400 (281 t per 21 m span, thesis §6.4.2). The rails and sleepers, modelled
    /// separately, are subtracted; the rest (structure, ballast, safeguards, edge beams) is carried
    /// by the deck beam.
    pub total_mass_per_length: f64,
    /// Radius of gyration of the deck mass about the deck axis (torsional inertia m·r²), m.
    /// Default 1.0 (assumed).
    pub roll_radius_of_gyration: f64,
    /// Beam elements per span, –. Default 0 = one element per sleeper bay (nodes under every
    /// sleeper; 36 elements for 21 m). A positive value must be ≥ 10 and is rounded up so nodes still
    /// fall under sleepers where possible.
    pub elements_per_span: usize,
    /// Height of the rail-seat level above the deck axis (deck depth above the bearings plus
    /// ballast and sleeper), m. Default 1.9 (assumed). Track springs are zero-length, so rail,
    /// sleeper and deck-surface nodes coincide at this level; the deck-surface points are rigidly
    /// linked to the deck axis.
    pub track_height: f64,
}

impl Default for Deck {
    fn default() -> Self {
        Deck {
            e: 48.08e9,
            poisson: 0.2,
            area: 4.0,
            iy: 0.93,
            iz: 10.0,
            j: 3.0,
            total_mass_per_length: 13_400.0,
            roll_radius_of_gyration: 1.0,
            elements_per_span: 0,
            track_height: 1.9,
        }
    }
}

/// Elastomeric bearings at each span end (Table 6.1). One end of each span is fixed
/// longitudinally, the other guided (longitudinal elastomer stiffness only); transverse fixed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Bearings {
    /// Vertical stiffness of one bearing, N/m. Default 5200e6 (Table 6.1).
    pub vertical_stiffness: f64,
    /// Longitudinal stiffness of one bearing at the guided end, N/m. Default 4.4e6 (Table 6.1).
    pub longitudinal_stiffness: f64,
    /// Stiffness used for the "fixed" directions (transverse, longitudinal at the fixed end), N/m.
    /// Default 1e11 (≈ 100× the pier-top stiffness; rigid for the frequencies of interest).
    pub fixed_stiffness: f64,
    /// Bearings per span end (≥ 2, evenly spread over `lateral_spacing`), –. Default 2.
    pub per_support: usize,
    /// Lateral distance between the two bearings of a span end, m. Default 2.5 (assumed).
    pub lateral_spacing: f64,
}

impl Default for Bearings {
    fn default() -> Self {
        Bearings {
            vertical_stiffness: 5200e6,
            longitudinal_stiffness: 4.4e6,
            fixed_stiffness: 1e11,
            per_support: 2,
            lateral_spacing: 2.5,
        }
    }
}

/// EI_eff/EI of the thesis' piers, "adopted in all calculations" (§6.4.3: the minimum over the
/// four return periods, set by T = 310 years).
pub const THESIS_EI_EFF_OVER_EI: f64 = 0.43;

/// Pier stiffness switch: `"elastic"` (uncracked), `{ factor = 0.43 }` (effective cracked EI as
/// a fraction of the elastic EI, thesis §6.4.3) or `"calibrated"` (EI_eff/EI from the pier
/// calibration of thesis §3.4.4: read from `structure.pier.calibration_file` when given, else
/// computed when the scenario is loaded; the loaded scenario then holds the resulting factor).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum PierStiffness {
    /// A named stiffness: `"elastic"` or `"calibrated"`.
    Named(String),
    /// Effective flexural stiffness = factor × elastic EI (both bending planes).
    Factor {
        /// EI_eff / EI_elastic, –, in (0, 1].
        factor: f64,
    },
}

impl PierStiffness {
    /// The uncracked gross section (`"elastic"`).
    pub fn elastic() -> Self {
        PierStiffness::Named("elastic".into())
    }

    /// Multiplier on the elastic flexural stiffness.
    pub fn factor(&self) -> f64 {
        match self {
            PierStiffness::Named(_) => 1.0,
            PierStiffness::Factor { factor } => *factor,
        }
    }
}

/// Solid rectangular reinforced-concrete pier, fixed at the base (issue 2 agreed specification).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Pier {
    /// Height from the fixed base to the bearing level, m. Default 10.0 (thesis §6.2.2).
    pub height: f64,
    /// Section dimension along the track (x), m. Default 4.0.
    pub length_along_track: f64,
    /// Section dimension across the track (y), m. Default 1.0740: solved numerically
    /// ([`crate::model::pier::solve_transverse_dimension`], test `model_pier`) so that the
    /// standalone pier (consistent mass, 10 elements) with 281 t lumped at its top has a first
    /// lateral frequency of 1.84 Hz.
    pub transverse_dimension: f64,
    /// Young's modulus of the pier concrete, Pa. Default 33.0e9 (Table 6.1, EN 1992-1-1).
    pub e: f64,
    /// Poisson's ratio, –. Default 0.2.
    pub poisson: f64,
    /// Weight density of reinforced concrete, N/m³. Default 24e3 (Table 6.3); mass density = /9.81.
    pub weight_density: f64,
    /// Beam elements per pier, –. Default 10.
    pub elements: usize,
    /// `{ factor = 0.43 }` (default: the cracked effective stiffness EI_eff = 0.43 EI that the
    /// thesis adopts in all its train–structure analyses, §6.4.3), `"elastic"` (uncracked) or
    /// `"calibrated"` (this model's own calibration, `railsafe pier calibrate`: 0.50).
    pub stiffness: PierStiffness,
    /// Reinforced-concrete section and nonlinear-analysis parameters used by `railsafe pier`
    /// (`[structure.pier.rc]`: reinforcement, materials, fibre mesh, pushover and time-history
    /// settings; see [`crate::structure::pier::PierConfig`]). The geometry and the concrete modulus
    /// and weight come from the keys above; setting `height_m`, `along_track_m` or `transverse_m`
    /// here to other values is an error. Default: the thesis pier (§6.4.1, Table 6.3).
    pub rc: crate::structure::pier::PierConfig,
    /// `calibration.json` written by `railsafe pier calibrate`, read when `stiffness = "calibrated"`
    /// (path relative to the working directory). Default: none (the calibration is run on load,
    /// with the thesis return periods 95/150/225/310 years and seed 1).
    pub calibration_file: Option<std::path::PathBuf>,
}

impl Default for Pier {
    fn default() -> Self {
        Pier {
            height: 10.0,
            length_along_track: 4.0,
            transverse_dimension: 1.0740,
            e: 33.0e9,
            poisson: 0.2,
            weight_density: 24e3,
            elements: 10,
            stiffness: PierStiffness::Factor {
                factor: THESIS_EI_EFF_OVER_EI,
            },
            rc: crate::structure::pier::PierConfig::default(),
            calibration_file: None,
        }
    }
}

/// Ballasted track on the deck and the embankments.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct Track {
    /// Rails (`[structure.track.rail]`).
    pub rail: Rail,
    /// Rail pads / fasteners, per rail seat (`[structure.track.pad]`).
    pub pad: Pad,
    /// Sleepers (`[structure.track.sleeper]`).
    pub sleeper: Sleeper,
    /// Ballast (`[structure.track.ballast]`).
    pub ballast: Ballast,
}

/// One rail as a beam (UIC60, issue 2).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Rail {
    /// Young's modulus, Pa. Default 210e9.
    pub e: f64,
    /// Poisson's ratio, –. Default 0.3.
    pub poisson: f64,
    /// Area, m². Default 76.70e-4.
    pub area: f64,
    /// Second moment of area for vertical bending, m⁴. Default 3038e-8.
    pub iy: f64,
    /// Second moment of area for lateral bending, m⁴. Default 512e-8.
    pub iz: f64,
    /// Torsion constant, m⁴. Default 2.15e-6 (assumed; UIC60 literature value ≈ 2.1–2.3e-6).
    pub j: f64,
    /// Mass per length, kg/m. Default 60.21.
    pub mass_per_length: f64,
    /// Track gauge, m. Default 1.435.
    pub gauge: f64,
    /// Distance between the two rail axes (gauge + head width), m. Default 1.507.
    pub axis_spacing: f64,
}

impl Default for Rail {
    fn default() -> Self {
        Rail {
            e: 210e9,
            poisson: 0.3,
            area: 76.70e-4,
            iy: 3038e-8,
            iz: 512e-8,
            j: 2.15e-6,
            mass_per_length: 60.21,
            gauge: 1.435,
            axis_spacing: 1.507,
        }
    }
}

/// Rail pad and fastener, per rail seat (Table 6.1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Pad {
    /// Longitudinal stiffness, N/m. Default 20e6.
    pub kx: f64,
    /// Transverse stiffness, N/m. Default 20e6.
    pub ky: f64,
    /// Vertical stiffness, N/m. Default 500e6.
    pub kz: f64,
    /// Rotational stiffness about the rail axis (rail roll), N·m/rad. Default 45e3.
    pub krx: f64,
    /// Longitudinal damping, N·s/m. Default 50e3.
    pub cx: f64,
    /// Transverse damping, N·s/m. Default 50e3.
    pub cy: f64,
    /// Vertical damping, N·s/m. Default 200e3.
    pub cz: f64,
}

impl Default for Pad {
    fn default() -> Self {
        Pad {
            kx: 20e6,
            ky: 20e6,
            kz: 500e6,
            krx: 45e3,
            cx: 50e3,
            cy: 50e3,
            cz: 200e3,
        }
    }
}

/// Prestressed concrete monoblock sleeper, a beam between the two rail seats.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Sleeper {
    /// Spacing along the track, m. Default 0.6.
    pub spacing: f64,
    /// Young's modulus, Pa. Default 40.90e9 (Table 6.1).
    pub e: f64,
    /// Poisson's ratio, –. Default 0.2.
    pub poisson: f64,
    /// Density, kg/m³. Default 2590.4 (Table 6.1).
    pub density: f64,
    /// Overall length, m. Default 2.6 (the whole mass is carried by the beam between rail seats).
    pub length: f64,
    /// Width along the track, m. Default 0.25.
    pub width: f64,
    /// Mean height, m. Default 0.20.
    pub height: f64,
}

impl Default for Sleeper {
    fn default() -> Self {
        Sleeper {
            spacing: 0.6,
            e: 40.90e9,
            poisson: 0.2,
            density: 2590.4,
            length: 2.6,
            width: 0.25,
            height: 0.20,
        }
    }
}

impl Sleeper {
    /// Mass of one sleeper, kg.
    pub fn mass(&self) -> f64 {
        self.density * self.length * self.width * self.height
    }
}

/// Ballast layer (Table 6.1). Stiffness and damping are per metre of track and are split equally
/// between the two rail seats of each sleeper.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Ballast {
    /// Longitudinal stiffness per metre of track, N/m/m. Default 30e6.
    pub kx: f64,
    /// Transverse stiffness per metre of track, N/m/m. Default 7.5e6.
    pub ky: f64,
    /// Vertical stiffness per metre of track, N/m/m. Default 100e6.
    pub kz: f64,
    /// Damping in the three directions per metre of track, N·s/m/m. Default 50e3.
    pub c: f64,
    /// Density, kg/m³. Default 1995.9 (Table 6.1). On the deck, the ballast mass is part of
    /// `deck.total_mass_per_length`; this value is reported in the model summary.
    pub density: f64,
    /// Depth under the sleepers, m. Default 0.25 (thesis §6.2.1).
    pub depth: f64,
    /// Mean width of the ballast bed, m. Default 3.0 (assumed).
    pub width: f64,
}

impl Default for Ballast {
    fn default() -> Self {
        Ballast {
            kx: 30e6,
            ky: 7.5e6,
            kz: 100e6,
            c: 50e3,
            density: 1995.9,
            depth: 0.25,
            width: 3.0,
        }
    }
}

/// One (frequency, damping ratio) pair of a Rayleigh damping definition.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DampingPoint {
    /// Frequency, Hz. Required.
    pub frequency: f64,
    /// Damping ratio, –. Required.
    pub ratio: f64,
}

/// Rayleigh damping C = α M + β K of the structure from two points (thesis §6.4.2: 2 % at 0.76 and
/// 1.84 Hz).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Damping {
    /// The two `{ frequency, ratio }` points. Default `[{0.76, 0.02}, {1.84, 0.02}]`.
    pub rayleigh: [DampingPoint; 2],
}

impl Default for Damping {
    fn default() -> Self {
        Damping {
            rayleigh: [
                DampingPoint {
                    frequency: 0.76,
                    ratio: 0.02,
                },
                DampingPoint {
                    frequency: 1.84,
                    ratio: 0.02,
                },
            ],
        }
    }
}
