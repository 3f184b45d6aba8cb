//! Creep-force table ("book of tables", thesis §4.5.3.3).
//!
//! Inputs normalised as eq. (4.65): a/b, ξ* = abG c11 ξ/(3μF_n), η* = abG c22 η/(3μF_n), and the
//! spin as u = (ab)^{3/2} G c_φ φ/(3μF_n) — the thesis φ* with c23 replaced by the coefficient c_φ
//! of [`spin_coefficient`] (equal at a/b = 1), which resolves the spin response of elongated
//! ellipses on the same grid (deviation from eq. 4.65, file format v2); outputs as eq. (4.66): F_x* = F_x/(μF_n), F_y* = F_y/(μF_n),
//! M_z* = M_z/(μF_n √(ab)). The c_ij are evaluated at the table's ν (stored in the header).
//!
//! **Flat layout** (for a GPU kernel): `values[3·idx + k]`, k = 0, 1, 2 for F_x*, F_y*, M_z*, with
//! `idx = ((i_ab·n_xi + i_xi)·n_eta + i_eta)·n_phi + i_phi`. Every axis has `linear_points` equally
//! spaced nodes in [lower, 1] followed by `log_points − 1` log-spaced nodes in (1, upper]; the cell of
//! a value x is found in O(1) (`i = (x − lower)/(1 − lower)·(n_lin − 1)` or
//! `n_lin − 1 + ln x / ln upper · (n_log − 1)`; the a/b axis is logarithmic below 1 too, see
//! [`grid::TableGrid::thesis`]), then the nodes are blended as a tensor product of
//! per-axis stencils (`stencil.rs`): linear in a/b and u, cubic Lagrange through four nodes in ξ*
//! and η* (2 × 4 × 4 × 2 = 64 entries per evaluation).
//! φ* is mirrored (nodes −upper … upper); ξ* ≥ 0 and η* ≥ 0 are stored and the rest follows from the
//! symmetries F(−ξ, η, φ) = (−F_x, F_y, M_z) and F(ξ, −η, −φ) = (F_x, −F_y, −M_z).
//! The file format is in [`file`]; the resumable builder in [`build`].
//!
//! **Outside the table** (a/b or a normalised creepage beyond the grid) the thesis falls back to
//! Polach. To keep the force continuous at the boundary, the value is the table at the projected
//! (clamped) point plus the Polach increment from that point: F = T(P x) + Polach(x) − Polach(P x),
//! then limited to |F_t| ≤ μF_n. Polach gives no M_z, so M_z is the boundary value.

pub mod build;
pub mod file;
pub mod grid;

/// Path of the shipped exact book of tables (Kalker's exact theory, 40 × 40, ν = 0.28; built with
/// `railsafe creep-table build --method exact`), relative to the source tree: the default creep
/// model of every scenario (issue 6).
pub const SHIPPED_BOOK: &str = "data/creep/exact-book.rsct";

/// The shipped book's bytes, compiled in so that the default scenario runs wherever the binary is.
static SHIPPED_BOOK_BYTES: &[u8] = include_bytes!("../../../../data/creep/exact-book.rsct");
mod stencil;

use crate::contact::creep_model::{CreepForces, CreepInput, CreepModel};
use crate::contact::mechanics::kalker;
use crate::contact::mechanics::polach::polach_forces;
use crate::error::{Error, Result};
use file::TableHeader;
use grid::AxisLocator;
use std::path::Path;
use stencil::{CubicAxis, Stencil};

/// A loaded creep-force table, usable as a [`CreepModel`].
#[derive(Debug, Clone)]
pub struct CreepTable {
    /// Header (generator, grid, ν, date).
    pub header: TableHeader,
    /// Flat values, see the module doc.
    pub values: Vec<f64>,
    dims: [usize; 4],
    name: String,
    /// (c11, c22, c_φ) at the table's ν on a fine log grid of a/b (see [`COEFF_DECADES`]).
    coeffs: Vec<[f64; 3]>,
    /// Cubic windows of the ξ* and η* axes (`None`: linear, for axes with fewer than 4 nodes).
    cubic: [Option<CubicAxis>; 2],
    /// The grid's axes (a/b, ξ*, η*, u) prepared for locating.
    axes: [AxisLocator; 4],
}

/// The Kalker-coefficient cache spans a/b ∈ [10^−8, 10^8] with [`COEFF_PER_DECADE`] points per decade;
/// linear interpolation in ln(a/b) on it differs from `kalker()` by < 1e-4 relative (measured 1.2e-5).
pub const COEFF_DECADES: f64 = 8.0;
/// Points per decade of the Kalker-coefficient cache.
pub const COEFF_PER_DECADE: f64 = 250.0;

impl CreepTable {
    /// Wrap header + values (checks the length).
    pub fn new(header: TableHeader, values: Vec<f64>) -> Result<Self> {
        let dims = header.grid.dims();
        if values.len() != header.grid.entries() * 3 {
            return Err(Error::Other(format!(
                "table has {} values, grid needs {}",
                values.len(),
                header.grid.entries() * 3
            )));
        }
        let n = (2.0 * COEFF_DECADES * COEFF_PER_DECADE) as usize + 1;
        let coeffs = (0..n)
            .map(|i| {
                let r = 10f64.powf(i as f64 / COEFF_PER_DECADE - COEFF_DECADES);
                let k = kalker(r, header.nu);
                [k.c11, k.c22, spin_coefficient(r, header.nu)]
            })
            .collect();
        let cubic = [&header.grid.xi, &header.grid.eta]
            .map(|ax| ax.cubic_interpolation().then(|| CubicAxis::new(ax)));
        let g = &header.grid;
        let axes = [&g.a_over_b, &g.xi, &g.eta, &g.phi].map(AxisLocator::new);
        Ok(CreepTable {
            name: "table".into(),
            cubic,
            axes,
            header,
            values,
            dims,
            coeffs,
        })
    }

    /// The normalisation-coefficient cache (c11, c22, c_φ of [`spin_coefficient`]) at a/b = 10^(i/[`COEFF_PER_DECADE`] − [`COEFF_DECADES`])
    /// (for the GPU creep kernel, which interpolates it like [`CreepTable::coefficients`]).
    pub fn coefficient_cache(&self) -> &[[f64; 3]] {
        &self.coeffs
    }

    /// Read a table file. The shipped book ([`SHIPPED_BOOK`]) is also compiled into the binary:
    /// when that path is not found (a binary installed away from the source tree) the embedded
    /// copy is used.
    pub fn load(path: &Path) -> Result<Self> {
        let (h, v) = if path == Path::new(SHIPPED_BOOK) && !path.exists() {
            file::parse_table(SHIPPED_BOOK_BYTES, path)?
        } else {
            file::read_table(path)?
        };
        CreepTable::new(h, v)
    }

    /// Normalised forces (F_x*, F_y*, M_z*) at a table point (a/b, ξ*, η*, u), or `None` outside
    /// the grid (u is the spin coordinate: [`spin_coefficient`], [`phi_star_from_u`]).
    #[inline]
    pub fn lookup(&self, a_over_b: f64, xi: f64, eta: f64, phi: f64) -> Option<[f64; 3]> {
        self.lookup_ln(a_over_b, a_over_b.ln(), xi, eta, phi)
    }

    /// [`CreepTable::lookup`] with ln(a/b) given.
    #[inline]
    fn lookup_ln(
        &self,
        a_over_b: f64,
        ln_ab: f64,
        xi: f64,
        eta: f64,
        phi: f64,
    ) -> Option<[f64; 3]> {
        // Symmetries (module doc): map to ξ* ≥ 0, η* ≥ 0.
        let sx = if xi < 0.0 { -1.0 } else { 1.0 };
        let sy = if eta < 0.0 { -1.0 } else { 1.0 };
        let g = &self.axes;
        let (xi, eta, phi) = (xi * sx, eta * sy, phi * sy);
        let st = [
            stencil::linear(g[0].locate_ln(a_over_b, ln_ab)?),
            self.creep_stencil(0, g[1].locate(xi)?, xi),
            self.creep_stencil(1, g[2].locate(eta)?, eta),
            stencil::linear(g[3].locate(phi)?),
        ];
        let v = self.blend(&st);
        Some([v[0] * sx, v[1] * sy, v[2] * sy])
    }

    /// Stencil of creepage axis `k` (0: ξ*, 1: η*) at `x` in cell `c`: cubic where available.
    #[inline]
    fn creep_stencil(&self, k: usize, c: (usize, f64), x: f64) -> Stencil {
        match &self.cubic[k] {
            Some(cub) => cub.stencil(c.0, x),
            None => stencil::linear(c),
        }
    }

    /// Blend the stencil nodes (tensor product): 2 a/b × 4 ξ* × 4 η* × 2 u slots with fixed loop
    /// bounds (a linear ξ*/η* stencil pads with zero weights). The u stencil is linear: its two
    /// nodes are adjacent entries, read as one run of 6 values. The (η*, u) weights are formed once
    /// and each (a/b, ξ*) line is contracted with them before its own weight is applied.
    #[inline]
    fn blend(&self, st: &[Stencil; 4]) -> [f64; 3] {
        let d = self.dims;
        let stride = [3 * d[1] * d[2] * d[3], 3 * d[2] * d[3], 3 * d[3]];
        let i3 = 3 * st[3].idx[0];
        let off2 = st[2].idx.map(|i| i * stride[2]);
        // the six values (2 u nodes × 3 components) of a run with their weights, lane by lane:
        // fixed-width arrays the compiler keeps in vector registers
        let w6 = st[2].w.map(|w| {
            let (a, b) = (w * st[3].w[0], w * st[3].w[1]);
            [a, a, a, b, b, b]
        });
        let mut out6 = [0.0; 6];
        for q0 in 0..2 {
            let b0 = st[0].idx[q0] * stride[0] + i3;
            for q1 in 0..4 {
                let b1 = b0 + st[1].idx[q1] * stride[1];
                let mut line = [0.0; 6];
                for (o, w) in off2.iter().zip(&w6) {
                    let v: &[f64; 6] = self.values[b1 + o..b1 + o + 6]
                        .try_into()
                        .expect("a run of six values");
                    for j in 0..6 {
                        line[j] += w[j] * v[j];
                    }
                }
                let w01 = st[0].w[q0] * st[1].w[q1];
                for j in 0..6 {
                    out6[j] += w01 * line[j];
                }
            }
        }
        [out6[0] + out6[3], out6[1] + out6[4], out6[2] + out6[5]]
    }

    /// Normalised forces anywhere: table inside, Polach continuation outside (module doc).
    pub fn normalised(&self, a_over_b: f64, xi: f64, eta: f64, phi: f64) -> [f64; 3] {
        self.normalised_ln(a_over_b, a_over_b.ln(), xi, eta, phi)
    }

    /// [`CreepTable::normalised`] with ln(a/b) given.
    fn normalised_ln(&self, a_over_b: f64, ln_ab: f64, xi: f64, eta: f64, phi: f64) -> [f64; 3] {
        if let Some(v) = self.lookup_ln(a_over_b, ln_ab, xi, eta, phi) {
            return v;
        }
        let g = &self.header.grid;
        let p = [
            g.a_over_b.clamp(a_over_b),
            g.xi.clamp(xi.abs()).copysign(xi),
            g.eta.clamp(eta.abs()).copysign(eta),
            g.phi.clamp(phi),
        ];
        let t = self.lookup(p[0], p[1], p[2], p[3]).unwrap_or([0.0; 3]);
        let far = self.polach_normalised(a_over_b, xi, eta, phi);
        let near = self.polach_normalised(p[0], p[1], p[2], p[3]);
        let (mut fx, mut fy) = (t[0] + far[0] - near[0], t[1] + far[1] - near[1]);
        let ft = fx.hypot(fy);
        if ft > 1.0 {
            fx /= ft;
            fy /= ft;
        }
        [fx, fy, t[2]]
    }

    /// (c11, c22, c_φ) at the table's ν: the normalisation coefficients of ξ*, η* and of the
    /// spin coordinate u ([`spin_coefficient`]); cached, exact outside the cache range.
    #[inline]
    pub fn coefficients(&self, a_over_b: f64) -> [f64; 3] {
        self.coefficients_ln(a_over_b, a_over_b.ln())
    }

    /// [`CreepTable::coefficients`] with ln(a/b) given.
    #[inline]
    fn coefficients_ln(&self, a_over_b: f64, ln_ab: f64) -> [f64; 3] {
        let p = (ln_ab * std::f64::consts::LOG10_E + COEFF_DECADES) * COEFF_PER_DECADE;
        if !(p >= 0.0 && p < (self.coeffs.len() - 1) as f64) {
            let k = kalker(a_over_b, self.header.nu);
            return [k.c11, k.c22, spin_coefficient(a_over_b, self.header.nu)];
        }
        let i = p as usize;
        let t = p - i as f64;
        let (a, b) = (self.coeffs[i], self.coeffs[i + 1]);
        [
            a[0] + t * (b[0] - a[0]),
            a[1] + t * (b[1] - a[1]),
            a[2] + t * (b[2] - a[2]),
        ]
    }

    fn polach_normalised(&self, a_over_b: f64, xi: f64, eta: f64, u: f64) -> [f64; 2] {
        let p = build::NormalisedPoint {
            a_over_b,
            xi,
            eta,
            phi: phi_star_from_u(a_over_b, u, self.header.nu),
            nu: self.header.nu,
        };
        let i = build::physical_input(&p);
        let (fx, fy) = polach_forces(&i);
        [fx / (i.mu * i.fn_), fy / (i.mu * i.fn_)]
    }
}

/// Coefficient c_φ of the table's spin coordinate u = (ab)^{3/2} G c_φ φ / (3μF_n), which replaces
/// the thesis φ* (c23 in place of c_φ, eq. 4.65) on the fourth table axis:
/// c_φ(a/b) = κ₀ · √(c11² b/a + c22² a/b) = κ₀ · √(c11² b² + c22² a²)/c, with κ₀ chosen so that
/// c_φ(1) = c23(1) (u = φ* for a circular patch).
///
/// Why: the spin slip at the patch edge, φ·b longitudinally and φ·a laterally, compared with the
/// translational creepages in the ξ*, η* scale, is φ* · c11/(c23 √(a/b)) and φ* · c22 √(a/b)/c23;
/// both grow without bound as a/b leaves 1 (c23 → 0 for a/b → 0), so on a fixed φ* grid the force
/// changes over a small fraction of the first cell for elongated ellipses (measured with FASTSIM:
/// 10.6 % of μF_n interpolation error for a/b ∈ [0.1, 10] and 74 % over [1e-4, 1e4] with the
/// thesis 10 + 10 grid). In u the spin slip is measured on the same scale as ξ*, η* for every a/b
/// (measured: 6.3 % and 7.2 %). The price: the linear lateral response F_y* ≈ −3(η* + φ*), which
/// is a/b-free in φ*, becomes −3(η* + u c23/c_φ) and varies with a/b, so the remaining error sits
/// mostly in the a/b interpolation (halving the a/b cells halves it, see the table tests).
pub fn spin_coefficient(a_over_b: f64, nu: f64) -> f64 {
    let k1 = kalker(1.0, nu);
    let kappa0 = k1.c23 / k1.c11.hypot(k1.c22);
    let k = kalker(a_over_b, nu);
    let r = a_over_b.sqrt();
    kappa0 * (k.c11 / r).hypot(k.c22 * r)
}

/// The thesis φ* (eq. 4.65, with c23) of a table spin coordinate u (with [`spin_coefficient`]).
pub fn phi_star_from_u(a_over_b: f64, u: f64, nu: f64) -> f64 {
    u * kalker(a_over_b, nu).c23 / spin_coefficient(a_over_b, nu)
}

#[cfg(test)]
mod tests {
    use super::*;
    // The coefficient cache must match kalker() closely (1e-4 relative) over the whole a/b range.
    #[test]
    fn coefficient_cache_matches_kalker() {
        let h = TableHeader::new("x", 0.28, &grid::TableGrid::thesis(2, 2));
        let n = h.grid.entries() * 3;
        let t = CreepTable::new(h, vec![0.0; n]).unwrap();
        for k in 0..200 {
            let ab = 10f64.powf(-7.9 + 15.8 * k as f64 / 199.0 + 1e-3);
            let c = t.coefficients(ab);
            let r = kalker(ab, 0.28);
            let cphi = spin_coefficient(ab, 0.28);
            for (x, y) in [(c[0], r.c11), (c[1], r.c22), (c[2], cphi)] {
                assert!((x / y - 1.0).abs() < 1e-4, "a/b {ab}: {x} vs {y}");
            }
        }
    }
}

impl CreepModel for CreepTable {
    fn name(&self) -> &str {
        &self.name
    }

    /// Forces from the table; the c_ij of the normalisation use the table's ν, not `input.nu`.
    fn forces(&self, i: &CreepInput) -> CreepForces {
        let mu_fn = i.mu * i.fn_;
        if !(mu_fn > 0.0 && i.a > 0.0 && i.b > 0.0 && i.g > 0.0) {
            return CreepForces::default();
        }
        let ab = i.a * i.b;
        let c = ab.sqrt();
        let (r, ln_r) = (i.a / i.b, (i.a / i.b).ln()); // one logarithm for the cache and the a/b axis
        let k = self.coefficients_ln(r, ln_r);
        let s = ab * i.g / (3.0 * mu_fn); // eq. (4.65)
        let v = self.normalised_ln(
            r,
            ln_r,
            s * k[0] * i.xi,
            s * k[1] * i.eta,
            s * c * k[2] * i.phi,
        );
        CreepForces {
            fx: v[0] * mu_fn,
            fy: v[1] * mu_fn,
            mz: v[2] * mu_fn * c,
            jacobian: None,
        } // eq. (4.66)
    }
}
