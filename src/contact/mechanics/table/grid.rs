//! Discretisation of the book-of-tables inputs (§4.5.3.3): per axis a linear part [lower, 1] and a
//! logarithmic part [1, upper] (the thesis uses 10 + 10 values), optionally mirrored to negative values.

use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};

/// One table axis.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxisSpec {
    /// First node of the linear part [-] (0 for creepages, 1e-4 for a/b); must be < 1.
    pub lower: f64,
    /// Number of equally spaced nodes in [lower, 1], both ends included (thesis: 10).
    pub linear_points: usize,
    /// Number of logarithmically spaced nodes in [1, upper], both ends included, 1 shared with the
    /// linear part (thesis: 10).
    pub log_points: usize,
    /// Last node [-] (10 for creepages, 1e4 for a/b); must be > 1.
    pub upper: f64,
    /// Mirror the nodes to negative values (signed input; requires `lower = 0`).
    pub mirrored: bool,
    /// Space the lower part [lower, 1] logarithmically instead of linearly (requires `lower > 0`;
    /// default false). Used for a/b, see [`TableGrid::thesis`].
    #[serde(default)]
    pub lower_log: bool,
}

impl AxisSpec {
    /// Number of distinct non-negative nodes.
    fn half_len(&self) -> usize {
        self.linear_points + self.log_points - 1
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        if self.mirrored {
            2 * self.half_len() - 1
        } else {
            self.half_len()
        }
    }

    /// Whether the axis has no nodes (never true for a validated axis).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Node values in increasing order.
    pub fn nodes(&self) -> Vec<f64> {
        let nl = self.linear_points;
        let frac = |i: usize| i as f64 / (nl - 1) as f64;
        let mut half: Vec<f64> = if self.lower_log {
            (0..nl)
                .map(|i| {
                    if i + 1 == nl {
                        1.0
                    } else {
                        (self.lower.ln() * (1.0 - frac(i))).exp()
                    }
                })
                .collect()
        } else {
            (0..nl)
                .map(|i| self.lower + (1.0 - self.lower) * frac(i))
                .collect()
        };
        half[0] = self.lower;
        let lg = self.upper.ln();
        half.extend(
            (1..self.log_points).map(|i| (lg * i as f64 / (self.log_points - 1) as f64).exp()),
        );
        if let Some(last) = half.last_mut() {
            *last = self.upper; // exact end node (exp(ln u) may round above u)
        }
        if !self.mirrored {
            return half;
        }
        let mut all: Vec<f64> = half.iter().skip(1).rev().map(|v| -v).collect();
        all.extend(half);
        all
    }

    /// Cell index `i` and local coordinate t ∈ [0, 1] of `x` (between nodes i and i+1);
    /// `None` outside [lower, upper] (or [−upper, upper] when mirrored). O(1), no search. (For
    /// repeated calls, [`AxisLocator`] keeps the logarithms of the axis ends.)
    #[inline]
    pub fn locate(&self, x: f64) -> Option<(usize, f64)> {
        AxisLocator::new(self).locate(x)
    }
}

/// An [`AxisSpec`] prepared for repeated [`AxisLocator::locate`] calls: the logarithms of the
/// axis ends are taken once (they were two of the creep table's five logarithms per lookup).
#[derive(Debug, Clone)]
pub struct AxisLocator {
    spec: AxisSpec,
    ln_lower: f64,
    ln_upper: f64,
}

impl AxisLocator {
    /// The locator of `spec`.
    pub fn new(spec: &AxisSpec) -> Self {
        AxisLocator {
            spec: spec.clone(),
            ln_lower: spec.lower.ln(),
            ln_upper: spec.upper.ln(),
        }
    }

    /// [`AxisSpec::locate`].
    #[inline]
    pub fn locate(&self, x: f64) -> Option<(usize, f64)> {
        self.locate_with(x, f64::ln)
    }

    /// [`AxisSpec::locate`] of a positive `x` whose logarithm `ln_x` = ln x is already known (saves
    /// the logarithm of a logarithmic axis; the creep table shares ln(a/b) with its coefficient cache).
    #[inline]
    pub fn locate_ln(&self, x: f64, ln_x: f64) -> Option<(usize, f64)> {
        self.locate_with(x, |_| ln_x)
    }

    #[inline]
    fn locate_with(&self, x: f64, ln: impl FnOnce(f64) -> f64) -> Option<(usize, f64)> {
        let sp = &self.spec;
        let ax = if sp.mirrored { x.abs() } else { x };
        if !(ax >= sp.lower && ax <= sp.upper) {
            return None;
        }
        let nl1 = (sp.linear_points - 1) as f64;
        let p = if ax <= 1.0 {
            if sp.lower_log {
                (1.0 - ln(ax) / self.ln_lower) * nl1
            } else {
                (ax - sp.lower) / (1.0 - sp.lower) * nl1
            }
        } else {
            nl1 + ln(ax) / self.ln_upper * (sp.log_points - 1) as f64
        };
        let h = (sp.half_len() - 1) as f64;
        let pos = if !sp.mirrored {
            p
        } else if x < 0.0 {
            h - p
        } else {
            h + p
        };
        let last = sp.len() - 2;
        let i = (pos.floor().max(0.0) as usize).min(last);
        Some((i, (pos - i as f64).clamp(0.0, 1.0)))
    }
}

impl AxisSpec {
    /// Whether the table interpolates along this axis with cubic Lagrange windows (`stencil.rs`):
    /// a non-mirrored creepage axis starting at 0 with at least four nodes (ξ*, η*); the other
    /// axes are interpolated linearly.
    pub fn cubic_interpolation(&self) -> bool {
        self.lower == 0.0 && !self.lower_log && !self.mirrored && self.len() >= 4
    }

    /// Clamp `x` into the axis range.
    pub fn clamp(&self, x: f64) -> f64 {
        let lo = if self.mirrored {
            -self.upper
        } else {
            self.lower
        };
        x.clamp(lo, self.upper)
    }

    fn validate(&self, what: &str, file: &str) -> Result<()> {
        let bad = |m: &str| Err(Error::input(file, format!("grid.{what}"), m.to_string()));
        if self.linear_points < 2 || self.log_points < 2 {
            return bad("need at least 2 linear and 2 logarithmic points");
        }
        if self.linear_points + self.log_points > 10_000 {
            return bad("too many points (at most 10000 per axis)");
        }
        if !(self.lower >= 0.0 && self.lower < 1.0) {
            return bad("lower must be in [0, 1)");
        }
        if !(self.upper > 1.0 && self.upper.is_finite()) {
            return bad("upper must be a finite number > 1");
        }
        if self.mirrored && self.lower != 0.0 {
            return bad("a mirrored axis needs lower = 0");
        }
        if self.lower_log && self.lower <= 0.0 {
            return bad("a logarithmic lower part needs lower > 0");
        }
        Ok(())
    }
}

/// The four table inputs: a/b, the normalised creepages ξ*, η* of eq. (4.65) and the spin
/// coordinate u (φ* of eq. 4.65 with c23 replaced by c_φ, see [`super::spin_coefficient`]).
///
/// Symmetries exploited (forces on the wheel, any isotropic elastic/Coulomb model):
/// F(−ξ, η, φ) = (−F_x, F_y, M_z) and F(ξ, −η, −φ) = (F_x, −F_y, −M_z), so ξ* ≥ 0 and η* ≥ 0 are
/// stored and φ* is signed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TableGrid {
    /// Semi-axis ratio a/b (thesis limits 1e-4 … 1e4).
    pub a_over_b: AxisSpec,
    /// Normalised longitudinal creepage ξ* ≥ 0.
    pub xi: AxisSpec,
    /// Normalised lateral creepage η* ≥ 0.
    pub eta: AxisSpec,
    /// Spin coordinate u (signed; u = φ* at a/b = 1, see [`super::spin_coefficient`]).
    pub phi: AxisSpec,
}

impl TableGrid {
    /// The thesis grid (§4.5.3.3) with `linear` + `log` points per half axis (thesis: 10 + 10):
    /// normalised creepages 10 linear in [0, 1] + 10 logarithmic in [1, 10]; a/b ∈ [1e-4, 1e4].
    ///
    /// Deviation: the a/b part below 1 is spaced logarithmically in [1e-4, 1] (not linearly in [0, 1]
    /// as in the thesis). A linear spacing puts the first two nodes at 1e-4 and 0.11, and the normalised
    /// forces with spin change by up to 0.7 μF_n across that single cell (measured with FASTSIM), far
    /// beyond the 1 % target; with log spacing both halves of the a/b axis are resolved alike.
    pub fn thesis(linear: usize, log: usize) -> Self {
        let creep = |mirrored| AxisSpec {
            lower: 0.0,
            linear_points: linear,
            log_points: log,
            upper: 10.0,
            mirrored,
            lower_log: false,
        };
        TableGrid {
            a_over_b: AxisSpec {
                lower: 1e-4,
                linear_points: linear,
                log_points: log,
                upper: 1e4,
                mirrored: false,
                lower_log: true,
            },
            xi: creep(false),
            eta: creep(false),
            phi: creep(true),
        }
    }

    /// Node counts (a/b, ξ*, η*, φ*).
    pub fn dims(&self) -> [usize; 4] {
        [
            self.a_over_b.len(),
            self.xi.len(),
            self.eta.len(),
            self.phi.len(),
        ]
    }

    /// Number of table entries (each holds F_x*, F_y*, M_z*).
    pub fn entries(&self) -> usize {
        self.dims().iter().product()
    }

    /// Flat entry index of node (i_ab, i_xi, i_eta, i_phi): row-major, φ* fastest.
    #[inline]
    pub fn index(&self, i: [usize; 4]) -> usize {
        let d = self.dims();
        ((i[0] * d[1] + i[1]) * d[2] + i[2]) * d[3] + i[3]
    }

    /// Check every axis; `file` names the source for the error message.
    pub fn validate(&self, file: &str) -> Result<()> {
        self.a_over_b.validate("a_over_b", file)?;
        if self.a_over_b.lower <= 0.0 {
            return Err(Error::input(
                file,
                "grid.a_over_b",
                "lower must be > 0 (a/b = 0 is singular)",
            ));
        }
        self.xi.validate("xi", file)?;
        self.eta.validate("eta", file)?;
        self.phi.validate("phi", file)?;
        if self.entries() > 200_000_000 {
            return Err(Error::input(
                file,
                "grid",
                "table too large (more than 2e8 entries)",
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thesis_axes() {
        let g = TableGrid::thesis(10, 10);
        assert_eq!(g.dims(), [19, 19, 19, 37]);
        let n = g.xi.nodes();
        assert_eq!(n[0], 0.0);
        assert!((n[9] - 1.0).abs() < 1e-15 && (n[18] - 10.0).abs() < 1e-12);
        let p = g.phi.nodes();
        assert_eq!(p.len(), 37);
        assert!((p[0] + 10.0).abs() < 1e-12 && p[18] == 0.0);
        g.validate("<test>").unwrap();
    }

    // locate() must put every node at (i, 0) or (i-1, 1) and midpoints at t = 0.5 on linear parts.
    #[test]
    fn locate_hits_nodes() {
        let g = TableGrid::thesis(10, 10);
        for ax in [&g.a_over_b, &g.xi, &g.phi] {
            let nodes = ax.nodes();
            for (k, &x) in nodes.iter().enumerate() {
                let (i, t) = ax.locate(x).unwrap();
                let back = nodes[i] + t * (nodes[i + 1] - nodes[i]);
                assert!(
                    (back - x).abs() < 1e-9 * x.abs().max(1.0),
                    "node {k}: {x} → {i},{t}"
                );
            }
            assert!(ax.locate(ax.upper * 1.01).is_none());
        }
        let (i, t) = g
            .a_over_b
            .locate(1.0 / g.a_over_b.upper.powf(1.0 / 18.0))
            .unwrap();
        assert!(i == 8 && (t - 0.5).abs() < 1e-9, "{i} {t}");
        let (i, t) = g.xi.locate(0.5 / 9.0).unwrap();
        assert_eq!(i, 0);
        assert!((t - 0.5).abs() < 1e-12);
    }
}
