//! The `[excitation]` section of a scenario (the lead wires it into the scenario file).
//! Every field has a default; `ExcitationConfig::default()` is the thesis' case (§6.3, §6.6):
//! Claus & Schiehlen PSDs at the regular-operation limit, wavelengths 3–25 m, N = 2000; artificial
//! accelerograms for the Portuguese annex, Type 2, ground A, T_R = 310 years (PGA 1.42 m/s²),
//! trapezoidal envelope 2 + 10 + 2 s, lateral direction.

use super::irregularity::{
    table::read_psd_table, IrregularityOptions, Method, PsdSet, Rescale, TrackQuality,
};
use super::seismic::{
    artificial_accelerogram, read_record, resample, Accelerogram, ArtificialOptions,
    ElasticSpectrum, Envelope, GroundType, NationalAnnex, SpectrumType, Units,
    THESIS_RETURN_PERIODS,
};
use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Both excitations.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct ExcitationConfig {
    /// Track irregularities.
    pub irregularity: IrregularityConfig,
    /// Ground motion at the pier bases.
    pub seismic: SeismicConfig,
}

/// Which PSD family.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PsdFamily {
    /// Claus & Schiehlen, eq. (3.6), scale factors by `quality`.
    ClausSchiehlen,
    /// US FRA class `fra_class`.
    Fra,
    /// CSV table `table`.
    Table,
}

/// Amplitude of the generated irregularity profiles (also the values of `--irregularity-amplitude`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum Amplitude {
    /// As synthesised from the PSD (standard deviation √∫S dΩ over the band); the default.
    #[default]
    Psd,
    /// Each component rescaled to its peak in the thesis' Table 6.5 for `quality` = high
    /// (regular operation limit) or alert ([`THESIS_TABLE_6_5_PEAKS_MM`]). The thesis' profiles are
    /// 1.27× larger in standard deviation than √∫S dΩ of eq. (3.6) (see
    /// `irregularity/psd.rs`); this reproduces their size for comparisons with its results.
    #[serde(rename = "thesis-table-6.5")]
    #[value(name = "thesis-table-6.5")]
    ThesisTable65,
}

/// Peaks [mm] of the thesis' generated profiles, Table 6.5 (alignment, vertical level, gauge,
/// cross level), for the regular operation limit (`high`) and the alert limit. Gauge: the larger
/// of |min| and max (3.42/3.85 and 3.83/3.88 mm).
pub const THESIS_TABLE_6_5_PEAKS_MM: [(TrackQuality, [f64; 4]); 2] = [
    (TrackQuality::High, [3.01, 2.57, 3.85, 3.85]),
    (TrackQuality::Alert, [3.07, 6.03, 3.88, 5.86]),
];

/// Track-irregularity settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct IrregularityConfig {
    /// Generate irregularities at all; default true.
    pub enabled: bool,
    /// PSD family; default `claus-schiehlen`.
    pub psd: PsdFamily,
    /// Quality for Claus & Schiehlen: low | medium | high (= regular operation limit) | alert; default high.
    pub quality: TrackQuality,
    /// FRA class 1..6 when `psd = "fra"`; default 6.
    pub fra_class: u8,
    /// CSV PSD table (Ω [rad/m], S [m²/(rad/m)], 2 or 5 columns) when `psd = "table"`, relative to the
    /// scenario file; default none.
    pub table: Option<PathBuf>,
    /// Shortest wavelength [m]; default 3.
    pub wavelength_min_m: f64,
    /// Longest wavelength [m]; default 25.
    pub wavelength_max_m: f64,
    /// Number of frequencies N of eq. (3.8); default 2000.
    pub n_frequencies: usize,
    /// spectral (eq. 3.8) | fft; default spectral.
    pub method: Method,
    /// Optional target peaks [mm] of alignment, vertical, gauge, cross level (rescaling); default none.
    pub rescale_peak_mm: Option<[f64; 4]>,
    /// Optional target standard deviations [mm], same order; default none.
    pub rescale_std_mm: Option<[f64; 4]>,
    /// psd | thesis-table-6.5 (rescale each component to the Table 6.5 peak of `quality`, high or
    /// alert only; not together with `rescale_peak_mm` / `rescale_std_mm`); default psd.
    pub amplitude: Amplitude,
    /// Sample spacing of the generated profiles [m]; default 0.1.
    pub dx_m: f64,
}

impl Default for IrregularityConfig {
    fn default() -> Self {
        IrregularityConfig {
            enabled: true,
            psd: PsdFamily::ClausSchiehlen,
            quality: TrackQuality::High,
            fra_class: 6,
            table: None,
            wavelength_min_m: 3.0,
            wavelength_max_m: 25.0,
            n_frequencies: 2000,
            method: Method::Spectral,
            rescale_peak_mm: None,
            rescale_std_mm: None,
            amplitude: Amplitude::Psd,
            dx_m: 0.1,
        }
    }
}

impl IrregularityConfig {
    /// The PSDs; `base` is the folder of the scenario file (for `table`).
    pub fn psd_set(&self, base: &Path) -> Result<PsdSet> {
        match self.psd {
            PsdFamily::ClausSchiehlen => Ok(PsdSet::claus_schiehlen(self.quality)),
            PsdFamily::Fra => PsdSet::fra(self.fra_class),
            PsdFamily::Table => {
                let t = self.table.as_ref().ok_or_else(|| {
                    Error::input(
                        "<scenario>",
                        "excitation.irregularity.table",
                        "psd = \"table\" needs `table = \"file.csv\"`",
                    )
                })?;
                read_psd_table(&base.join(t))
            }
        }
    }

    /// Synthesis options.
    pub fn options(&self) -> Result<IrregularityOptions> {
        if self.rescale_peak_mm.is_some() && self.rescale_std_mm.is_some() {
            return Err(Error::input(
                "<scenario>",
                "excitation.irregularity",
                "give rescale_peak_mm or rescale_std_mm, not both",
            ));
        }
        let mut peak_mm = self.rescale_peak_mm;
        if self.amplitude == Amplitude::ThesisTable65 {
            if self.rescale_peak_mm.is_some() || self.rescale_std_mm.is_some() {
                return Err(Error::input(
                    "<scenario>",
                    "excitation.irregularity.amplitude",
                    "amplitude = \"thesis-table-6.5\" sets the peaks itself: remove rescale_peak_mm / rescale_std_mm",
                ));
            }
            let row = THESIS_TABLE_6_5_PEAKS_MM
                .iter()
                .find(|(q, _)| *q == self.quality)
                .ok_or_else(|| {
                    Error::input(
                        "<scenario>",
                        "excitation.irregularity.amplitude",
                        "amplitude = \"thesis-table-6.5\" needs quality = \"high\" or \"alert\" (Table 6.5 has no other level)",
                    )
                })?;
            peak_mm = Some(row.1);
        }
        let mut rescale = [None; 4];
        for i in 0..4 {
            rescale[i] = peak_mm
                .map(|p| Rescale::Peak(p[i] * 1e-3))
                .or(self.rescale_std_mm.map(|s| Rescale::Std(s[i] * 1e-3)));
        }
        Ok(IrregularityOptions {
            wavelength_min_m: self.wavelength_min_m,
            wavelength_max_m: self.wavelength_max_m,
            n_frequencies: self.n_frequencies,
            method: self.method,
            rescale,
        })
    }
}

/// Where the ground motion comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SeismicSource {
    /// Spectrum-compatible artificial accelerograms, one per realisation.
    Artificial,
    /// The recorded motion `record` (the same for every realisation).
    Record,
}

/// Direction of the ground motion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Direction {
    /// Transverse to the track (the thesis' case).
    Lateral,
    /// Along the track.
    Longitudinal,
    /// Vertical (use the vertical spectrum).
    Vertical,
}

/// Seismic settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SeismicConfig {
    /// Apply a ground motion at all; default true.
    pub enabled: bool,
    /// artificial | record; default artificial.
    pub source: SeismicSource,
    /// EN 1998-1 spectrum type "1" | "2"; default "2".
    pub spectrum_type: SpectrumType,
    /// Ground type A..E; default A.
    pub ground: GroundType,
    /// cen | portugal parameter set; default portugal.
    pub annex: NationalAnnex,
    /// Return period [years] of the thesis' cases (95, 150, 225, 310) selecting the PGA of Table 6.2;
    /// ignored when `pga_ms2` is given; default 310.
    pub return_period_years: f64,
    /// Reference peak ground acceleration a_gR on ground A [m/s²]; default none (use the return period).
    pub pga_ms2: Option<f64>,
    /// Importance factor γ_I [-]; default 1.0.
    pub importance_factor: f64,
    /// Damping ratio of the target spectrum [-]; default 0.05.
    pub damping: f64,
    /// Intensity envelope; default 2 s rise, 10 s stationary, 2 s decay.
    pub envelope: Envelope,
    /// Time step of the accelerogram [s]; default 0.01.
    pub dt_s: f64,
    /// Direction of the motion; default lateral.
    pub direction: Direction,
    /// Record file (two-column t a, PEER .AT2, or railsafe CSV) when source = record; default none.
    pub record: Option<PathBuf>,
    /// Units of a two-column record: g | ms2; default none (required for two-column files).
    pub record_units: Option<Units>,
}

impl Default for SeismicConfig {
    fn default() -> Self {
        SeismicConfig {
            enabled: true,
            source: SeismicSource::Artificial,
            spectrum_type: SpectrumType::Type2,
            ground: GroundType::A,
            annex: NationalAnnex::Portugal,
            return_period_years: 310.0,
            pga_ms2: None,
            importance_factor: 1.0,
            damping: 0.05,
            envelope: Envelope::default(),
            dt_s: 0.01,
            direction: Direction::Lateral,
            record: None,
            record_units: None,
        }
    }
}

impl SeismicConfig {
    /// a_g = γ_I·a_gR [m/s²].
    pub fn ag(&self) -> Result<f64> {
        let agr = match self.pga_ms2 {
            Some(p) if p > 0.0 && p.is_finite() => p,
            Some(p) => {
                return Err(Error::input(
                    "<scenario>",
                    "excitation.seismic.pga_ms2",
                    format!("{p}: expected a positive m/s² value"),
                ))
            }
            None => THESIS_RETURN_PERIODS
                .iter()
                .find(|(t, _)| (t - self.return_period_years).abs() < 1e-9)
                .map(|p| p.1)
                .ok_or_else(|| {
                    Error::input(
                        "<scenario>",
                        "excitation.seismic.return_period_years",
                        format!(
                            "{}: expected 95, 150, 225 or 310 (Table 6.2), or give pga_ms2",
                            self.return_period_years
                        ),
                    )
                })?,
        };
        if !(self.importance_factor > 0.0) {
            return Err(Error::input(
                "<scenario>",
                "excitation.seismic.importance_factor",
                "expected a positive factor",
            ));
        }
        Ok(agr * self.importance_factor)
    }

    /// Target spectrum (horizontal, or vertical for `direction = "vertical"`).
    pub fn target(&self) -> Result<ElasticSpectrum> {
        let ag = self.ag()?;
        Ok(match self.direction {
            Direction::Vertical => ElasticSpectrum::vertical(self.spectrum_type, ag, self.damping),
            _ => ElasticSpectrum::horizontal(
                self.spectrum_type,
                self.ground,
                ag,
                self.damping,
                self.annex,
            ),
        })
    }

    /// Generator options.
    pub fn artificial_options(&self) -> ArtificialOptions {
        ArtificialOptions {
            dt: self.dt_s,
            envelope: self.envelope,
            damping: self.damping,
            ..Default::default()
        }
    }

    /// The ground acceleration of realisation `index` [m/s²]; `base` is the scenario's folder.
    pub fn ground_motion(&self, seed: u64, index: u64, base: &Path) -> Result<Accelerogram> {
        match self.source {
            SeismicSource::Artificial => {
                artificial_accelerogram(&self.target()?, &self.artificial_options(), seed, index)
            }
            SeismicSource::Record => {
                let p = self.record.as_ref().ok_or_else(|| {
                    Error::input(
                        "<scenario>",
                        "excitation.seismic.record",
                        "source = \"record\" needs `record = \"file\"`",
                    )
                })?;
                let r = read_record(&base.join(p), self.record_units)?;
                if (r.dt - self.dt_s).abs() > 1e-12 {
                    resample(&r, self.dt_s)
                } else {
                    Ok(r)
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_is_the_thesis_case_and_toml_round_trips() {
        let c = ExcitationConfig::default();
        let t = c.seismic.target().unwrap();
        assert!((t.pga() - 1.42).abs() < 1e-12);
        assert_eq!(c.irregularity.options().unwrap().n_frequencies, 2000);
        let text = toml::to_string(&c).unwrap();
        let back: ExcitationConfig = toml::from_str(&text).unwrap();
        assert_eq!(back, c);
        let partial: ExcitationConfig =
            toml::from_str("[seismic]\nreturn_period_years = 95.0\nground = \"B\"\n").unwrap();
        assert!((partial.seismic.ag().unwrap() - 0.862).abs() < 1e-12);
        assert!(toml::from_str::<ExcitationConfig>("[seismic]\npga = 1.0\n").is_err());
    }

    // amplitude = "thesis-table-6.5" takes the peaks of Table 6.5 for the quality (alert vertical
    // level 6.03 mm, regular-operation alignment 3.01 mm) and refuses other qualities or a
    // second rescaling.
    #[test]
    fn thesis_amplitude_uses_table_6_5_peaks() {
        let parse = |t: &str| toml::from_str::<IrregularityConfig>(t).unwrap().options();
        let o = parse("amplitude = \"thesis-table-6.5\"\nquality = \"alert\"\n").unwrap();
        let peak = |r: Option<Rescale>| match r {
            Some(Rescale::Peak(p)) => p,
            other => panic!("{other:?}"),
        };
        assert!((peak(o.rescale[1]) - 6.03e-3).abs() < 1e-15);
        assert!((peak(o.rescale[3]) - 5.86e-3).abs() < 1e-15);
        let o = parse("amplitude = \"thesis-table-6.5\"\n").unwrap();
        assert!((peak(o.rescale[0]) - 3.01e-3).abs() < 1e-15);
        assert_eq!(parse("").unwrap().rescale, [None; 4]);
        let e = parse("amplitude = \"thesis-table-6.5\"\nquality = \"low\"\n").unwrap_err();
        assert!(e.to_string().contains("amplitude"), "{e}");
        let e =
            parse("amplitude = \"thesis-table-6.5\"\nrescale_std_mm = [1, 1, 1, 1]\n").unwrap_err();
        assert!(e.to_string().contains("rescale_std_mm"), "{e}");
    }
}
