//! Online contact search for one wheel on one rail (thesis §4.3.2): a convex Newton search on
//! the tread and on the flange part (up to two contact points), the convexity (4.19) and
//! intersection (4.20) checks, and the concave search where the convex one lands in a concave
//! region near contact; its separate intersection regions give two points at once (hollow and
//! flange). Inputs are the wheel pose in the rail frame, so a flexible rail and an independent
//! wheel can call it as well as the rigid wheelset.
//!
//! Warm starts: a previous solution is re-converged and then checked against a scan of the part
//! for a deeper local overlap (a jump the previous solution cannot follow; without the check the
//! result depends on the path, e.g. table vs online sweep); a lookup-table prediction
//! ([`WarmStart::from_table`]) is trusted and skips the flange where the table shows none.
//!
//! Two-point tread contact: a second, separate gap minimum of the tread within [`SECOND_GAP`] of
//! contact is reported as [`WheelContact::tread_second`] and tracked by its own warm start; the
//! dynamics' online law loads it ([`WheelContact::loaded`]) with the share of `saddle_share`,
//! which keeps the force continuous where the deepest tread point jumps. The geometry's own
//! single-point analyses ([`WheelContact::contacts`]) leave it out.

use super::concave::{self, ConcaveWorkspace};
use super::contact_point::{ContactPoint, SearchMethod};
use super::convex::{self, NewtonSettings};
use super::pose::{PoseTrig, WheelPose};
use super::profile::{Profile, WheelPart};

/// Settings of the online search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SearchSettings {
    /// Newton settings of the convex search.
    pub newton: NewtonSettings,
    /// Discretisation step of the concave search [m] (default 0.05 mm).
    pub concave_step: f64,
    /// Number of samples per wheel part for the initial guess without warm start (default 48).
    pub scan_points: usize,
    /// A convex solution is accepted on a concave wheel region only while the wheel's concave
    /// curvature is below this fraction of the rail's convex curvature (default 0.9; the S1002 tread is
    /// itself hollow, R ≈ 300–1000 mm, so the literal κ_w > 0 would reject nominal contact); beyond it
    /// the concave search is used (condition 4.19, relaxed so mildly hollow treads stay convex).
    pub concavity_ratio: f64,
    /// Search and report a second tread point ([`WheelContact::tread_second`]); default false
    /// (the geometry's single-point analyses), true in the dynamics' online law.
    pub two_point_tread: bool,
}

impl Default for SearchSettings {
    fn default() -> Self {
        SearchSettings {
            newton: NewtonSettings::default(),
            concave_step: 5e-5,
            scan_points: 48,
            concavity_ratio: 0.9,
            two_point_tread: false,
        }
    }
}

/// Warm start per wheel part: (s_r, s_w) of the previous solution or a table prediction.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WarmStart {
    pub tread: Option<(f64, f64)>,
    /// The second tread point ([`WheelContact::tread_second`]) of a previous solution.
    pub tread_second: Option<(f64, f64)>,
    pub flange: Option<(f64, f64)>,
    /// The warm start is a lookup-table prediction (thesis §4.3.2.1, [`super::ContactTable::warm_starts`]):
    /// a point Newton finds from it is accepted without the scan for deeper points of its part,
    /// and the flange part is searched only when `flange` is given (the table predicts flange
    /// contact near this position; otherwise the result has no flange candidate). Default false:
    /// a previous solution, checked against the scan so that no deeper point (a jump) is missed.
    pub from_table: bool,
}

impl WarmStart {
    fn get(&self, part: WheelPart) -> Option<(f64, f64)> {
        match part {
            WheelPart::Tread => self.tread,
            WheelPart::Flange => self.flange,
        }
    }
}

/// Outcome of the search on one wheel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SearchStatus {
    /// At least one point with positive penetration.
    Contact,
    /// The bodies are apart (closest points are reported with negative penetration).
    NoContact,
    /// Newton did not converge on any part and the concave search found no overlap.
    LostConvergence,
}

/// Result for one wheel: the tread and flange candidates (potential contact points, possibly
/// with negative penetration), and the status.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelContact {
    /// The deepest point of the tread part.
    pub tread: Option<ContactPoint>,
    /// A second, separate local minimum of the gap on the tread within [`SECOND_GAP`] of contact
    /// (two-point tread contact). Why: on a worn-in pair such as S1002/UIC60 the tread has
    /// several gap minima, and where a change of roll or height makes another one the deepest, a
    /// single point jumps (contact angle 0.064 ↔ 0.026 rad, the normal force by its Hertz
    /// constants), which makes the online law discontinuous and stalls Newton. Loading every
    /// penetrating minimum (multi-Hertzian contact) keeps the force continuous: a point's
    /// normal force rises from zero as its own penetration does.
    pub tread_second: Option<ContactPoint>,
    /// Share of `tread_second`'s penetration that loads it, in [0, 1]: 1 while its overlap
    /// region is separate from the tread point's, falling to 0 as the two regions merge (the
    /// second minimum then vanishes into the saddle between them), see [`saddle_share`].
    pub tread_second_share: f64,
    /// The flange point.
    pub flange: Option<ContactPoint>,
    pub status: SearchStatus,
}

impl WheelContact {
    /// The points in contact (penetration > 0).
    /// (The second tread point is not among them: the rigid-profile analyses of the geometry,
    /// the loaded equilibria of Appendix A and the benchmarks, are single-point per part; the
    /// dynamics' online law uses [`WheelContact::loaded`].)
    pub fn contacts(&self) -> impl Iterator<Item = &ContactPoint> {
        self.tread
            .iter()
            .chain(self.flange.iter())
            .filter(|p| p.in_contact())
    }
    /// The points that carry load with their effective penetrations [m] (> 0): tread, second
    /// tread point (its penetration times `tread_second_share`), flange.
    pub fn loaded(&self) -> impl Iterator<Item = (&ContactPoint, f64)> {
        let share = self.tread_second_share;
        self.tread
            .iter()
            .map(|p| (p, p.penetration))
            .chain(
                self.tread_second
                    .iter()
                    .map(move |p| (p, p.penetration * share)),
            )
            .chain(self.flange.iter().map(|p| (p, p.penetration)))
            .filter(|(_, d)| *d > 0.0)
    }
    /// Every candidate: tread, second tread point, flange.
    pub fn candidates(&self) -> impl Iterator<Item = &ContactPoint> {
        self.tread
            .iter()
            .chain(self.tread_second.iter())
            .chain(self.flange.iter())
    }
    /// The candidate with the largest penetration (the single point of the rigid model).
    pub fn deepest(&self) -> Option<&ContactPoint> {
        self.candidates()
            .max_by(|a, b| a.penetration.total_cmp(&b.penetration))
    }
    /// Warm start for the next call.
    pub fn warm_start(&self) -> WarmStart {
        let conv = |p: &Option<ContactPoint>| {
            p.filter(|p| p.method == SearchMethod::Convex)
                .map(|p| (p.s_rail, p.s_wheel))
        };
        WarmStart {
            tread: conv(&self.tread),
            tread_second: conv(&self.tread_second),
            flange: conv(&self.flange),
            from_table: false,
        }
    }
    /// Total Newton iterations used (a part's points carry the part's running count, so the
    /// second tread point's is already in the tread's or counted from it; the two parts are summed).
    pub fn iterations(&self) -> usize {
        let tread = self
            .tread
            .iter()
            .chain(self.tread_second.iter())
            .map(|p| p.iterations)
            .max()
            .unwrap_or(0);
        tread + self.flange.map_or(0, |p| p.iterations)
    }
}

/// Reusable state of the search (buffers of the concave search).
#[derive(Debug, Clone, Default)]
pub struct SearchWorkspace {
    concave: ConcaveWorkspace,
}

/// Why a part yielded no convex point.
#[derive(Clone, Copy)]
enum PartOutcome {
    /// The deepest point and, on the tread, a second separate one near contact.
    Point(ContactPoint, Option<ContactPoint>),
    /// Converged onto a concave region (4.19 fails): needs the concave search.
    Concave,
    /// No stationary point inside the part (solution on the part's bound).
    Outside,
    /// Newton did not converge.
    Failed,
}

/// Search the contact between `wheel` at `pose` and `rail`.
pub fn search_wheel(
    rail: &Profile,
    wheel: &Profile,
    pose: &WheelPose,
    warm: &WarmStart,
    set: &SearchSettings,
    ws: &mut SearchWorkspace,
) -> WheelContact {
    let trig = PoseTrig::new(pose);
    let mut out = [None, None];
    let mut second = None;
    let mut need_concave = false;
    let mut failed = 0;
    for (k, part) in [WheelPart::Tread, WheelPart::Flange]
        .into_iter()
        .enumerate()
    {
        if part == WheelPart::Flange && warm.from_table && warm.flange.is_none() {
            continue;
        }
        let warm_second = if part == WheelPart::Tread {
            warm.tread_second
        } else {
            None
        };
        match solve_part(
            rail,
            wheel,
            &trig,
            part,
            [warm.get(part), warm_second],
            warm.from_table,
            set,
        ) {
            PartOutcome::Point(p, p2) => {
                out[k] = Some(p);
                second = second.or(p2); // only the tread reports one
            }
            PartOutcome::Concave => need_concave = true,
            PartOutcome::Outside => {}
            PartOutcome::Failed => failed += 1,
        }
    }
    // Two parts (or the second tread point and the flange) converging onto the same point near
    // the split: keep one.
    let same_point = |a: &ContactPoint, b: &ContactPoint| (a.s_wheel - b.s_wheel).abs() < 1e-4;
    if let (Some(a), Some(b)) = (out[0], out[1]) {
        if same_point(&a, &b) {
            out[if a.penetration >= b.penetration { 1 } else { 0 }] = None;
        }
    }
    if second.is_some_and(|q| out[1].is_some_and(|f| same_point(&q, &f))) {
        second = None;
    }
    let have_contact = out.iter().flatten().any(|p| p.in_contact());
    // The concave search also runs where no part gave any candidate (it then reports the
    // closest approach), so that every pose has a potential contact point.
    let nothing = out.iter().all(|p| p.is_none());
    if need_concave || nothing || (failed > 0 && !have_contact) {
        let regions = concave::solve_regions(
            rail,
            wheel,
            &trig,
            wheel.y_range(),
            set.concave_step,
            &mut ws.concave,
        );
        for c in regions.into_iter().flatten() {
            let mut p =
                ContactPoint::at(rail, wheel, &trig, c.s_r, c.s_w, SearchMethod::Concave, 0);
            p.penetration = c.penetration;
            let k = if p.part == WheelPart::Tread { 0 } else { 1 };
            // A concave point replaces a convex candidate of its part only where it is another,
            // deeper point (the same point found both ways keeps the exact convex solution); of
            // two regions on the same part the deeper (first) one stays.
            let same = |q: &ContactPoint| (q.s_wheel - p.s_wheel).abs() < 4.0 * set.concave_step;
            if out[k].is_none_or(|q| {
                q.method == SearchMethod::Convex && !same(&q) && q.penetration < p.penetration
            }) {
                out[k] = Some(p);
            }
        }
        // a second tread point that the concave search replaced as the tread point, or that
        // is no longer a separate minimum beside the concave one, is dropped
        if second.is_some_and(|q| {
            out[0].is_none_or(|t| t.method == SearchMethod::Concave && !separated(&t, &q))
        }) {
            second = None;
        }
    }
    let share = match (out[0], second) {
        (Some(t), Some(q)) => saddle_share(rail, wheel, &trig, &t, &q),
        _ => 1.0,
    };
    let status = if out
        .iter()
        .flatten()
        .chain(second.iter())
        .any(|p| p.in_contact())
    {
        SearchStatus::Contact
    } else if failed == 2 && out.iter().all(|p| p.is_none()) {
        SearchStatus::LostConvergence
    } else {
        SearchStatus::NoContact
    };
    WheelContact {
        tread: out[0],
        tread_second: second,
        tread_second_share: share,
        flange: out[1],
        status,
    }
}

/// Samples of the vertical overlap between the two tread points for [`saddle_share`].
const SADDLE_SAMPLES: usize = 24;
/// Golden-section steps refining the saddle (bracket 2/24 of the points' distance × 0.618^30).
const SADDLE_REFINE: usize = 30;

/// Share w ∈ [0, 1] of the second tread point's penetration that loads it. With v₁, v₂ the
/// vertical overlaps at the tread and the second point and h⁺ = max(h, 0), h the smallest
/// vertical overlap sampled between them (the saddle of the gap):
/// w = (v₂ − h⁺) / ((v₂ − h⁺) + h⁺ (v₁ − v₂)/v₁).
/// w = 1 while the overlap regions are separate (h ≤ 0: two Hertz contacts) and where the two
/// points are equally deep (so the force is continuous when they swap roles); w → 0 where the
/// second gap minimum vanishes into the saddle (v₂ → h), which it does with a positive
/// penetration of its own, so loading it fully until then would be a jump of the force.
/// A heuristic of multi-Hertzian contact for joined patches (no closed theory for them).
fn saddle_share(
    rail: &Profile,
    wheel: &Profile,
    trig: &PoseTrig,
    first: &ContactPoint,
    second: &ContactPoint,
) -> f64 {
    let overlap = |s: f64| concave::overlap(rail, wheel, trig, s).0;
    let (v1, v2) = (overlap(first.s_wheel), overlap(second.s_wheel));
    if !(v2 > 0.0 && v1 > 0.0) {
        return 1.0;
    }
    // the saddle: the smallest sample, then golden-section refinement in its bracket, so that
    // h is a smooth function of the pose (a sampled minimum has kinks where its sample changes)
    let (a, b) = (first.s_wheel, second.s_wheel);
    let at = |i: usize| a + (b - a) * i as f64 / SADDLE_SAMPLES as f64;
    let (mut k, mut hmin) = (1, f64::INFINITY);
    for i in 1..SADDLE_SAMPLES {
        let v = overlap(at(i));
        if v < hmin {
            (k, hmin) = (i, v);
        }
    }
    let (mut lo, mut hi) = (at(k - 1), at(k + 1));
    const G: f64 = 0.618_033_988_749_894_9;
    let (mut x1, mut x2) = (hi - G * (hi - lo), lo + G * (hi - lo));
    let (mut f1, mut f2) = (overlap(x1), overlap(x2));
    for _ in 0..SADDLE_REFINE {
        if f1 < f2 {
            (hi, x2, f2) = (x2, x1, f1);
            x1 = hi - G * (hi - lo);
            f1 = overlap(x1);
        } else {
            (lo, x1, f1) = (x1, x2, f2);
            x2 = lo + G * (hi - lo);
            f2 = overlap(x2);
        }
    }
    let h = hmin.min(f1).min(f2).max(0.0);
    let prominence = (v2 - h).max(0.0);
    let merged = h * (v1 - v2).max(0.0) / v1;
    if prominence + merged > 0.0 {
        prominence / (prominence + merged)
    } else {
        1.0
    }
}

/// Two points of a part are separate gap minima (not one found twice) when they lie this far
/// apart on the wheel profile [m].
const SECOND_SEPARATION: f64 = 1e-3;

/// A second tread minimum is tracked (searched and reported) while its gap is below this [m]:
/// it is loaded as soon as it penetrates, and its warm start follows it until then.
pub const SECOND_GAP: f64 = 0.1e-3;

/// Whether `a` and `b` are separate gap minima ([`SECOND_SEPARATION`]).
fn separated(a: &ContactPoint, b: &ContactPoint) -> bool {
    (a.s_wheel - b.s_wheel).abs() > SECOND_SEPARATION
}

/// Convex search on one part, from the warm start and from the local maxima of the vertical
/// overlap found by a scan (deepest first), so that a tread contact is found even when the
/// deepest overlap of the part lies in its hollow throat. A warm-start solution is kept unless
/// the scan shows a deeper local maximum that converges to a deeper point (a jump the previous
/// solution cannot follow); a trusted (table) warm start skips the scan. `warm[1]` (the tread's
/// second point) is re-converged too; on the tread (`warm[1]` given or not) scan maxima that lie
/// apart from the points found and within [`SECOND_GAP`] of contact are tried as the second
/// point ([`WheelContact::tread_second`]).
fn solve_part(
    rail: &Profile,
    wheel: &Profile,
    trig: &PoseTrig,
    part: WheelPart,
    warm: [Option<(f64, f64)>; 2],
    trust_warm: bool,
    set: &SearchSettings,
) -> PartOutcome {
    let wr = wheel.part_range(part);
    let rr = rail.y_range();
    let want_second = part == WheelPart::Tread && set.two_point_tread;
    let mut outcome = PartOutcome::Failed;
    let mut concave = false;
    let mut used = 0;
    let mut try_start = |start: (f64, f64), outcome: &mut PartOutcome| -> Option<ContactPoint> {
        let sol = convex::solve(rail, wheel, trig, start, rr, wr, &set.newton);
        used += sol.iterations;
        if !sol.converged || sol.on_bound {
            if sol.on_bound && !matches!(outcome, PartOutcome::Concave) {
                *outcome = PartOutcome::Outside;
            }
            return None;
        }
        // A folded trace (cusp: zero tangent under large yaw) satisfies (4.17) trivially.
        let t = trig.trace(wheel, sol.s_w);
        let p = ContactPoint::at(
            rail,
            wheel,
            trig,
            sol.s_r,
            sol.s_w,
            SearchMethod::Convex,
            used,
        );
        // (4.19), relaxed: accept while the wheel's hollowness is well below the rail's crown.
        let (kw, kr) = (p.curvatures.wheel_y, p.curvatures.rail_y);
        if t.dy.hypot(t.dz) < 0.05 || (kw < 0.0 && -kw > set.concavity_ratio * kr.max(0.0)) {
            // Only a concave region near contact needs the (costly) concave search; a far one
            // (the flange root while the tread runs) is no candidate.
            *outcome = if p.penetration > -CONCAVE_GAP {
                PartOutcome::Concave
            } else {
                PartOutcome::Outside
            };
            return None;
        }
        Some(p)
    };
    // The deepest point and the second one (deeper first).
    let mut best: [Option<ContactPoint>; 2] = [None, None];
    let keep = |best: &mut [Option<ContactPoint>; 2], p: ContactPoint| {
        match best {
            [None, _] => best[0] = Some(p),
            [Some(a), _] if !separated(a, &p) => {
                if p.penetration > a.penetration {
                    best[0] = Some(p);
                }
            }
            [Some(_), Some(b)] if !separated(b, &p) => {
                if p.penetration > b.penetration {
                    best[1] = Some(p);
                }
            }
            [Some(_), _] => {
                if best[1].is_none_or(|b| p.penetration > b.penetration) {
                    best[1] = Some(p);
                }
            }
        }
        if let [Some(a), Some(b)] = *best {
            if b.penetration > a.penetration {
                *best = [Some(b), Some(a)];
            }
        }
    };
    let finish = |best: [Option<ContactPoint>; 2]| {
        best[0].map(|p| {
            let second = best[1].filter(|q| want_second && q.penetration > -SECOND_GAP);
            PartOutcome::Point(p, second)
        })
    };
    for (k, w) in warm.iter().enumerate() {
        let Some(w) = *w else { continue };
        if k == 1 && !want_second {
            continue;
        }
        let mut o = outcome;
        if let Some(p) = try_start(w, &mut o) {
            keep(&mut best, p);
        } else if k == 0 {
            outcome = o;
        }
        if k == 0 {
            concave |= matches!(outcome, PartOutcome::Concave);
        }
    }
    if trust_warm && best[0].is_some() {
        return finish(best).expect("a point was found");
    }
    // Vertical overlap at the warm-start solution: scan maxima not deeper than it are its own.
    let v_found = best[0].map(|p: ContactPoint| {
        let (y, z) = trig.trace_yz(wheel, p.s_wheel);
        z - rail.z(y)
    });
    // Far from contact: the whole part lies laterally beside the rail profile (no sample can be
    // over the rail), so neither the scan nor Newton can find a point.
    let (ra, rb) = rail.y_range();
    if best[0].is_none()
        && trig
            .lateral_bounds(wheel, wr.0, wr.1)
            .is_some_and(|(lo, hi)| hi < ra || lo > rb)
    {
        return if concave {
            PartOutcome::Concave
        } else {
            PartOutcome::Outside
        };
    }
    let mut starts = [(f64::NEG_INFINITY, 0.0, 0.0); MAX_STARTS];
    let guesses = scan_guesses(rail, wheel, trig, wr, set.scan_points, &mut starts);
    if guesses.is_empty() && best[0].is_none() && matches!(outcome, PartOutcome::Failed) {
        // No sample of the part lies over the rail: nothing to find (not a failed search).
        outcome = PartOutcome::Outside;
    }
    // After a point found by the scan itself (no warm-start point), the shallower scan maxima
    // are only tried as the second tread point (as the first converged start was returned).
    let mut from_scan = false;
    for start in guesses {
        let deeper = !from_scan && v_found.is_none_or(|v| start.0 > v + DEEPER);
        let apart = best
            .iter()
            .flatten()
            .all(|q| (q.s_wheel - start.1).abs() > SECOND_SEPARATION);
        let second = want_second && best[0].is_some() && start.0 > -SECOND_GAP && apart;
        if !deeper && !second {
            continue;
        }
        let mut o = outcome;
        if let Some(p) = try_start((start.2, start.1), &mut o) {
            from_scan |= best[0].is_none();
            keep(&mut best, p);
            if from_scan && !want_second {
                break;
            }
        } else if best[0].is_none() {
            outcome = o;
            concave |= matches!(outcome, PartOutcome::Concave);
        }
    }
    if let Some(done) = finish(best) {
        return done;
    }
    if concave {
        PartOutcome::Concave
    } else {
        outcome
    }
}

/// A convex solution rejected by (4.19) leads to the concave search only within this gap [m]
/// (the concave search's own window is 0.5 mm).
const CONCAVE_GAP: f64 = 0.5e-3;

/// A scan maximum is tried beside a warm-start solution only when its vertical overlap exceeds
/// the solution's by this much [m].
const DEEPER: f64 = 1e-8;

/// Number of scan maxima tried per part.
const MAX_STARTS: usize = 3;

/// Local maxima (overlap, s_w, y on the rail) of the vertical overlap over samples of the part,
/// deepest first, written into `out`; returns the filled slice.
fn scan_guesses<'a>(
    rail: &Profile,
    wheel: &Profile,
    trig: &PoseTrig,
    wr: (f64, f64),
    n: usize,
    out: &'a mut [(f64, f64, f64); MAX_STARTS],
) -> &'a [(f64, f64, f64)] {
    let n = n.max(2);
    let sample = |i: usize| {
        let s = wr.0 + (wr.1 - wr.0) * i as f64 / n as f64;
        let (y, z) = trig.trace_yz(wheel, s);
        let v = if rail.contains(y) {
            z - rail.z(y)
        } else {
            f64::NEG_INFINITY
        };
        (v, s, y)
    };
    let mut count = 0;
    let (mut prev, mut cur) = ((f64::NEG_INFINITY, 0.0, 0.0), sample(0));
    for i in 0..=n {
        let next = if i < n {
            sample(i + 1)
        } else {
            (f64::NEG_INFINITY, 0.0, 0.0)
        };
        if cur.0.is_finite() && cur.0 >= prev.0 && cur.0 >= next.0 {
            // Insert keeping the deepest MAX_STARTS.
            let mut k = count.min(MAX_STARTS - 1);
            if count < MAX_STARTS || cur.0 > out[k].0 {
                while k > 0 && out[k - 1].0 < cur.0 {
                    out[k] = out[k - 1];
                    k -= 1;
                }
                out[k] = cur;
                count = (count + 1).min(MAX_STARTS);
            }
        }
        prev = cur;
        cur = next;
    }
    &out[..count]
}
