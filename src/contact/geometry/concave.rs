//! Concave contact search (thesis §4.3.2.2): both surfaces discretised, vertical projections
//! (4.22) identify the points inside the other body (4.23), each such rail point is paired with
//! the closest wheel point inside the rail (4.24) and the pair of largest distance is the contact,
//! its distance the penetration (4.25). Accuracy follows the discretisation step.
//!
//! Additions: the contact is refined from the wheel point of largest vertical overlap by
//! maximising the vertical overlap v(s_w) = z_w − z_r around it (golden section; the
//! penetration is then v·cos γ), which keeps the result continuous in the pose (the rigid
//! equilibrium needs it); separate intersection regions give separate contact points (hollow
//! and flange at once); when the bodies do not overlap the same maximisation over the whole range
//! gives the closest point and a negative penetration (gap).

use super::pose::PoseTrig;
use super::profile::Profile;

/// Reusable buffers of the concave search (no allocation once sized).
#[derive(Debug, Clone, Default)]
pub struct ConcaveWorkspace {
    /// Fine wheel samples (s_w, vertical overlap z_w − z_r; −∞ off the rail).
    samples: Vec<(f64, f64)>,
}

/// Result of the concave search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConcaveSolution {
    /// Rail and wheel surface parameters of the contact pair [m].
    pub s_r: f64,
    pub s_w: f64,
    /// Distance of the pair (4.25) [m]: the penetration.
    pub penetration: f64,
}

/// Largest number of separate intersection regions reported (tread/hollow and flange).
pub const MAX_REGIONS: usize = 2;

/// Discretised search over s_w ∈ wheel_range with step `step` [m]: the deepest contact pair of
/// the whole intersection (the first of [`solve_regions`]).
pub fn solve(
    rail: &Profile,
    wheel: &Profile,
    pose: &PoseTrig,
    wheel_range: (f64, f64),
    step: f64,
    ws: &mut ConcaveWorkspace,
) -> Option<ConcaveSolution> {
    solve_regions(rail, wheel, pose, wheel_range, step, ws)[0]
}

/// Discretised search over s_w ∈ wheel_range with step `step` [m], one contact pair per
/// separate intersection region (4.23: a run of consecutive wheel samples inside the rail),
/// deepest first, at most [`MAX_REGIONS`]. Separate regions are separate contact patches, e.g.
/// the tread/flange transition (hollow) and the flange at the same time. Without any overlap
/// the first entry is the closest approach (negative penetration).
pub fn solve_regions(
    rail: &Profile,
    wheel: &Profile,
    pose: &PoseTrig,
    wheel_range: (f64, f64),
    step: f64,
    ws: &mut ConcaveWorkspace,
) -> [Option<ConcaveSolution>; MAX_REGIONS] {
    ws.samples.clear();
    let mut out = [None; MAX_REGIONS];
    // Coarse pass (20 steps) to bound the region that can overlap (within a 0.5 mm margin), so the
    // fine discretisation covers only it.
    let coarse = 20.0 * step;
    let nc = (((wheel_range.1 - wheel_range.0) / coarse).ceil() as usize).max(1);
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for i in 0..=nc {
        let s = wheel_range.0 + (wheel_range.1 - wheel_range.0) * i as f64 / nc as f64;
        if overlap(rail, wheel, pose, s).0 > -0.5e-3 {
            lo = lo.min(s - coarse);
            hi = hi.max(s + coarse);
        }
    }
    // The fine grid stays aligned with the grid over the whole range (same points whatever the window).
    let (i0, i1) = if lo < hi {
        (
            ((lo - wheel_range.0) / step).floor().max(0.0) as usize,
            ((hi - wheel_range.0) / step).ceil() as usize,
        )
    } else {
        (0, usize::MAX)
    };
    let n_all = (((wheel_range.1 - wheel_range.0) / step).ceil() as usize).clamp(2, 200_000);
    let h = (wheel_range.1 - wheel_range.0) / n_all as f64;
    // (4.22b)/(4.23b): a wheel point is inside the rail when below the rail surface (z downwards).
    for i in i0..=i1.min(n_all) {
        let s = wheel_range.0 + h * i as f64;
        ws.samples.push((s, overlap(rail, wheel, pose, s).0));
    }
    // Intersection regions: runs of samples with positive overlap; each region's contact is its
    // wheel point of largest vertical overlap, refined. (The max–min distance pair of (4.24)–(4.25)
    // is not sharp on conformal, nearly flat contacts; the refined vertical overlap projected on
    // the rail normal is the same penetration to the discretisation and continuous in the pose.)
    let mut regions = [(f64::NEG_INFINITY, 0.0); MAX_REGIONS + 1];
    let mut count = 0;
    let mut cur: Option<(f64, f64)> = None;
    for k in 0..=ws.samples.len() {
        let sample = ws.samples.get(k).copied();
        match sample {
            Some((sw, v)) if v > 0.0 => {
                if cur.is_none_or(|c| v > c.0) {
                    cur = Some((v, sw));
                }
            }
            _ => {
                if let Some(c) = cur.take() {
                    // Insert keeping the deepest MAX_REGIONS.
                    let mut j = count.min(MAX_REGIONS);
                    regions[j] = c;
                    while j > 0 && regions[j - 1].0 < regions[j].0 {
                        regions.swap(j - 1, j);
                        j -= 1;
                    }
                    count = (count + 1).min(MAX_REGIONS);
                }
            }
        }
    }
    if count == 0 {
        // No overlap: closest approach by the largest (negative) vertical overlap.
        let best = ws
            .samples
            .iter()
            .filter(|w| w.1.is_finite())
            .max_by(|a, b| a.1.total_cmp(&b.1));
        out[0] = best.map(|b| refine(rail, wheel, pose, b.0, step, wheel_range));
        return out;
    }
    for (o, r) in out.iter_mut().zip(&regions[..count]) {
        *o = Some(refine(rail, wheel, pose, r.1, step, wheel_range));
    }
    // Refinement may reorder close regions.
    if let [Some(a), Some(b)] = out {
        if b.penetration > a.penetration {
            out.swap(0, 1);
        }
    }
    out
}

/// Vertical overlap of the wheel trace point `s` with the rail (negative when above it).
#[inline]
pub(super) fn overlap(rail: &Profile, wheel: &Profile, pose: &PoseTrig, s: f64) -> (f64, f64) {
    let (y, z) = pose.trace_yz(wheel, s);
    if rail.contains(y) {
        (z - rail.z(y), y)
    } else {
        (f64::NEG_INFINITY, y)
    }
}

/// Golden-section maximisation of the vertical overlap on s_w ± 2 steps; penetration v·cos γ.
fn refine(
    rail: &Profile,
    wheel: &Profile,
    pose: &PoseTrig,
    s0: f64,
    step: f64,
    range: (f64, f64),
) -> ConcaveSolution {
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut a, mut b) = (
        (s0 - 2.0 * step).max(range.0),
        (s0 + 2.0 * step).min(range.1),
    );
    let mut c = b - g * (b - a);
    let mut d = a + g * (b - a);
    let (mut fc, mut fd) = (
        overlap(rail, wheel, pose, c).0,
        overlap(rail, wheel, pose, d).0,
    );
    for _ in 0..48 {
        if fc > fd {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = overlap(rail, wheel, pose, c).0;
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = overlap(rail, wheel, pose, d).0;
        }
    }
    let s = 0.5 * (a + b);
    let (v, y) = overlap(rail, wheel, pose, s);
    let slope = rail.eval(y).d1;
    ConcaveSolution {
        s_r: y,
        s_w: s,
        penetration: v / (1.0 + slope * slope).sqrt(),
    }
}
