//! Contact angle and rolling radius of a rigid-table row averaged over the interpenetration of a
//! slightly lowered wheel (`[solver] table_elastic_approach_m`).
//!
//! Why: the rigid table (Appendix A) carries each wheel on its single deepest point. Where two
//! separate lobes of the profiles come within an elastic approach of each other (S1002/UIC60:
//! tread 0.12 rad and flange root 0.31 rad at |y| ≈ 5.05 mm), that point jumps between rows and
//! the normal force turns with it at once, an impact that the elastic wheel–rail contact does not
//! have: its load passes from one lobe to the other while both are compressed. Lowering the wheel
//! by the static elastic approach δ and weighting every point of the interpenetration by its
//! vertical overlap v(y) = z_w − z_r + δ > 0 (the interpenetration area of Kik & Piotrowski's
//! approximate contact, 1996, whose normal force is proportional to that area; for a single
//! parabolic lobe the area grows as δ^{3/2}, as Hertz's load) gives the direction of the resultant
//! normal force, which turns continuously across the jump. One lobe alone keeps its rigid angle to
//! within its curvature over the patch.

use super::concave::overlap as vertical_overlap;
use super::pose::PoseTrig;
use super::profile::Profile;

/// Sampling step of the interpenetration along the wheel profile [m] (a 0.1 mm approach on the
/// S1002 flange root gives a patch ≈ 6 mm wide: 300 samples).
pub const SAMPLE_STEP: f64 = 2e-5;

/// Coarse step bounding the sampled window [m]; a coarse point counts when its vertical gap is
/// below the approach plus [`COARSE_MARGIN`].
const COARSE_STEP: f64 = 5e-4;

/// Gap margin of the coarse pass [m]: larger than any gap change over one coarse step where the
/// profiles are within reach (steepest flange slope ≈ 3 × 0.5 mm).
const COARSE_MARGIN: f64 = 2e-3;

/// Contact angle [rad] (the rail slope angle γ = −atan f_r', as [`super::ContactPoint`]) and
/// rolling radius [m] at the wheel `pose` lowered by `approach` [m], averaged over the
/// interpenetration: angle of the resultant Σ v (sin γ, cos γ), radius Σ v r / Σ v. None where
/// nothing overlaps (approach ≤ 0 or the wheel above the rail by more than it).
pub fn interpenetration_average(
    rail: &Profile,
    wheel: &Profile,
    pose: &PoseTrig,
    approach: f64,
) -> Option<(f64, f64)> {
    if !(approach > 0.0) {
        return None;
    }
    let (s0, s1) = wheel.y_range();
    // the concave search's vertical overlap (−∞ off the rail), of the lowered wheel
    let overlap = |s: f64| {
        let (v, y) = vertical_overlap(rail, wheel, pose, s);
        v.is_finite().then_some((v + approach, y))
    };
    let nc = ((s1 - s0) / COARSE_STEP).ceil().max(1.0) as usize;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for i in 0..=nc {
        let s = s0 + (s1 - s0) * i as f64 / nc as f64;
        if overlap(s).is_some_and(|(v, _)| v > -COARSE_MARGIN) {
            lo = lo.min(s - COARSE_STEP);
            hi = hi.max(s + COARSE_STEP);
        }
    }
    let (lo, hi) = (lo.max(s0), hi.min(s1));
    if !(hi > lo) {
        return None;
    }
    let n = ((hi - lo) / SAMPLE_STEP).ceil().max(1.0) as usize;
    let (mut sin_sum, mut cos_sum, mut r_sum, mut w_sum) = (0.0, 0.0, 0.0, 0.0);
    for i in 0..=n {
        let s = lo + (hi - lo) * i as f64 / n as f64;
        let Some((v, y)) = overlap(s) else { continue };
        if v <= 0.0 {
            continue;
        }
        let (sg, cg) = (-rail.eval(y).d1.atan()).sin_cos();
        sin_sum += v * sg;
        cos_sum += v * cg;
        r_sum += v * pose.trace(wheel, s).radius;
        w_sum += v;
    }
    (w_sum > 0.0).then(|| (sin_sum.atan2(cos_sum), r_sum / w_sum))
}
