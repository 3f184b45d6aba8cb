//! The creep-table file format (version 2; version 1 files, whose fourth axis was the thesis φ*,
//! are refused with a message to rebuild them) and the partial file of a resumable build.
//!
//! ```text
//! bytes 0..8    magic  "RSCRTAB1"            (partial file: "RSCRPRT1")
//! bytes 8..16   u64 LE: length L of the JSON header
//! bytes 16..    L bytes UTF-8 JSON: TableHeader (format, version, generator, nu, date_utc, grid, layout)
//! then          table: entries × 3 f64 LE, entry order of TableGrid::index (φ* fastest), values F_x*, F_y*, M_z*
//!               partial: chunk records [u32 LE chunk id][entries_per_chunk × 3 f64 LE][u32 LE !chunk id]
//! ```

use super::grid::TableGrid;
use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};
use std::io::{Read, Write};
use std::path::Path;

/// Magic bytes of a finished table.
pub const TABLE_MAGIC: &[u8; 8] = b"RSCRTAB1";
/// Magic bytes of a partial (resumable) build file.
pub const PARTIAL_MAGIC: &[u8; 8] = b"RSCRPRT1";
/// Current format version.
/// Version 2: the fourth axis is the spin coordinate u ([`super::spin_coefficient`]) instead of φ*.
pub const FORMAT_VERSION: u32 = 2;
/// Layout string stored in the header (for readers in other languages / GPU uploaders).
pub const LAYOUT: &str = "f64 little-endian; index ((i_ab*n_xi + i_xi)*n_eta + i_eta)*n_phi + i_phi; 3 values per entry: Fx/(mu Fn), Fy/(mu Fn), Mz/(mu Fn sqrt(ab))";

/// Versioned header of a creep-force table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TableHeader {
    /// Always `railsafe-creep-table`.
    pub format: String,
    /// Format version ([`FORMAT_VERSION`]).
    pub version: u32,
    /// Name of the model that generated the entries (`fastsim`, `exact`, …) with its settings.
    pub generator: String,
    /// Poisson's ratio the table was generated for [-].
    pub nu: f64,
    /// UTC date and time of generation (ISO 8601).
    pub date_utc: String,
    /// Input discretisation.
    pub grid: TableGrid,
    /// Data layout description ([`LAYOUT`]).
    pub layout: String,
}

impl TableHeader {
    /// New header dated now.
    pub fn new(generator: &str, nu: f64, grid: &TableGrid) -> Self {
        TableHeader {
            format: "railsafe-creep-table".into(),
            version: FORMAT_VERSION,
            generator: generator.into(),
            nu,
            date_utc: utc_now_iso(),
            grid: grid.clone(),
            layout: LAYOUT.into(),
        }
    }

    /// Same generator, ν and grid (the date may differ).
    pub fn same_content(&self, other: &TableHeader) -> bool {
        self.generator == other.generator
            && self.nu == other.nu
            && self.grid == other.grid
            && self.version == other.version
    }
}

/// Write magic + header.
pub fn write_header(
    w: &mut impl Write,
    magic: &[u8; 8],
    h: &TableHeader,
    path: &Path,
) -> Result<()> {
    let json = serde_json::to_vec(h)
        .map_err(|e| Error::Other(format!("cannot encode table header: {e}")))?;
    let io = |e| Error::io(path, e);
    w.write_all(magic).map_err(io)?;
    w.write_all(&(json.len() as u64).to_le_bytes())
        .map_err(io)?;
    w.write_all(&json).map_err(io)
}

/// Read magic + header; returns the header and the number of bytes consumed.
pub fn read_header(r: &mut impl Read, magic: &[u8; 8], path: &Path) -> Result<(TableHeader, u64)> {
    let file = path.display().to_string();
    let mut m = [0u8; 8];
    r.read_exact(&mut m)
        .map_err(|_| Error::input(&file, "byte 0", "file too short for a creep-table header"))?;
    if &m != magic {
        return Err(Error::input(
            &file,
            "byte 0",
            format!(
                "not a railsafe creep table: expected magic {:?}",
                String::from_utf8_lossy(magic)
            ),
        ));
    }
    let mut l = [0u8; 8];
    r.read_exact(&mut l)
        .map_err(|_| Error::input(&file, "byte 8", "truncated header length"))?;
    let len = u64::from_le_bytes(l);
    if len > 10_000_000 {
        return Err(Error::input(
            &file,
            "byte 8",
            "header length is implausible (> 10 MB)",
        ));
    }
    let mut json = vec![0u8; len as usize];
    r.read_exact(&mut json)
        .map_err(|_| Error::input(&file, "byte 16", "truncated JSON header"))?;
    let h: TableHeader = serde_json::from_slice(&json).map_err(|e| {
        Error::input(
            &file,
            "header",
            format!("invalid JSON header ({e}); expected the fields of TableHeader"),
        )
    })?;
    if h.format == "railsafe-creep-table" && h.version == 1 {
        return Err(Error::input(&file, "header.version", "table format v1 (fourth axis φ* with c23) is no longer read: the v2 tables use the spin coordinate u (c_φ); rebuild it with `railsafe creep-table build`"));
    }
    if h.format != "railsafe-creep-table" || h.version != FORMAT_VERSION {
        return Err(Error::input(&file, "header.version", format!("unsupported table format `{}` v{}; expected railsafe-creep-table v{FORMAT_VERSION}", h.format, h.version)));
    }
    h.grid.validate(&file)?;
    Ok((h, 16 + len))
}

/// Append f64 values as little-endian bytes.
pub fn push_f64s(buf: &mut Vec<u8>, v: &[f64]) {
    for x in v {
        buf.extend_from_slice(&x.to_le_bytes());
    }
}

/// Decode little-endian f64 values.
pub fn read_f64s(bytes: &[u8], out: &mut [f64]) {
    for (o, c) in out.iter_mut().zip(bytes.chunks_exact(8)) {
        *o = f64::from_le_bytes(c.try_into().expect("8-byte chunk"));
    }
}

/// Write a finished table atomically (temporary file + rename).
pub fn write_table(path: &Path, h: &TableHeader, values: &[f64]) -> Result<()> {
    let mut buf = Vec::with_capacity(values.len() * 8 + 4096);
    write_header(&mut buf, TABLE_MAGIC, h, path)?;
    push_f64s(&mut buf, values);
    let tmp = path.with_extension("tmp-write");
    std::fs::write(&tmp, &buf).map_err(|e| Error::io(&tmp, e))?;
    std::fs::rename(&tmp, path).map_err(|e| Error::io(path, e))
}

/// Read a finished table: header and values (entries × 3).
pub fn read_table(path: &Path) -> Result<(TableHeader, Vec<f64>)> {
    // A missing or unreadable table is a user input problem (a path given on the CLI / in a scenario).
    let bytes = std::fs::read(path).map_err(|e| Error::input(path.display().to_string(), "", format!("cannot read the creep table ({e}); expected a file written by `railsafe creep-table build`")))?;
    parse_table(&bytes, path)
}

/// Parse the bytes of a finished table file; `path` names it in error messages.
pub fn parse_table(bytes: &[u8], path: &Path) -> Result<(TableHeader, Vec<f64>)> {
    let (h, off) = read_header(&mut &bytes[..], TABLE_MAGIC, path)?;
    let n = h.grid.entries() * 3;
    let data = &bytes[off as usize..];
    if data.len() != n * 8 {
        return Err(Error::input(
            path.display().to_string(),
            format!("byte {off}"),
            format!(
                "expected {n} f64 values ({} bytes) after the header, found {} bytes",
                n * 8,
                data.len()
            ),
        ));
    }
    let mut v = vec![0.0; n];
    read_f64s(data, &mut v);
    if let Some(k) = v.iter().position(|x| !x.is_finite()) {
        return Err(Error::input(
            path.display().to_string(),
            format!("value {k}"),
            "table holds a non-finite value",
        ));
    }
    Ok((h, v))
}

/// Current UTC time as `YYYY-MM-DDThh:mm:ssZ` (no time-zone crate needed).
pub fn utc_now_iso() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs())
        .unwrap_or(0);
    let (days, rem) = ((secs / 86_400) as i64, secs % 86_400);
    // Civil-from-days (H. Hinnant's algorithm).
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!(
        "{y:04}-{m:02}-{d:02}T{:02}:{:02}:{:02}Z",
        rem / 3600,
        rem % 3600 / 60,
        rem % 60
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn date_is_iso() {
        let d = utc_now_iso();
        assert_eq!(d.len(), 20);
        assert!(d.starts_with("20") && d.ends_with('Z'));
    }
}
