//! The rails as seen by a moving wheel: which rail element lies under it and how the rail-head
//! displacement there follows from the element's nodal DOFs (thesis §4.2, target element of the
//! node-to-segment contact element; Hermite shape functions for the bending displacements).
//!
//! Rail head displacement at abscissa x inside element (k, k+1), ξ = (x − x_k)/ℓ:
//! `u_y = h0 u_y,k + h1 θ_z,k + h2 u_y,k+1 + h3 θ_z,k+1 − h_r θ_x(x)`,
//! `u_z = h0 u_z,k − h1 θ_y,k + h2 u_z,k+1 − h3 θ_y,k+1` (slopes dv/dx = θ_z, dw/dx = −θ_y),
//! with θ_x interpolated linearly and h_r the rail-head height above the rail node (lever arm of
//! the rail roll). Outside the modelled rails (far embankment, or a rigid track) the rail is rigid:
//! no terms.
//!
//! Ends of the modelled rails. The FE track is a finite piece of an endless one: its free rail
//! ends deflect several times more under a wheel than the rail further in (a beam on an elastic
//! foundation loaded at its free end: 4×), while the rigid rail beyond sits at the static
//! deflection under one wheel ([`super::coupling::TrainCoupling::rigid_offset`]). A wheel rolling
//! off the model end at 350 km/h met that step from below: measured on the default 8-car train,
//! 207–250 kN on the leading wheelset at the exit end (static 55 kN), a 4 mm hop and 552 kN on
//! landing; rolling onto the free start end, 55 → 15 → 85 kN. So near each end the wheel's load
//! passes gradually from the FE rail to the rigid one: the FE terms are scaled by a weight w
//! (1 beyond [`END_BLEND_M`] from the end, 0 within [`END_RIGID_M`], a half-cosine between) and the
//! rigid level enters with 1 − w² (the FE rail, loaded by w Q, deflects w δ there and is seen with
//! weight w: w² δ + (1 − w²) δ = δ, no static step). Consistent in virtual work: the contact force
//! acts on the FE rail through the same scaled terms. The blend stays on the embankments: with
//! less than [`END_BLEND_M`] of modelled embankment both distances shrink in proportion
//! ([`RailTrack::with_end_blend`]).

use crate::fe::{beam_shape_functions, Dof, DofMap};
use crate::model::track::RailLine;

/// DOF components of a rail node that enter the contact: uy, uz, θx, θy, θz.
pub const RAIL_COMPONENTS: [Dof; 5] = [Dof::Uy, Dof::Uz, Dof::Rx, Dof::Ry, Dof::Rz];

/// One rail: node abscissae and free equations of the components in [`RAIL_COMPONENTS`].
#[derive(Debug, Clone)]
pub struct RailDofs {
    /// x of each node, increasing [m].
    pub x: Vec<f64>,
    /// Free equation of each component at each node (`None` when not free).
    pub eqs: Vec<[Option<usize>; 5]>,
}

/// Linear map from free equations to the rail-head lateral and vertical displacement at a point.
#[derive(Debug, Clone, Default)]
pub struct RailPoint {
    /// Terms (equation, coefficient) of the lateral displacement.
    pub y: Vec<(usize, f64)>,
    /// Terms of the vertical displacement.
    pub z: Vec<(usize, f64)>,
    /// Element index under the point (`None` = rigid rail).
    pub element: Option<usize>,
    /// Share w of the FE rail in the rail-head displacement (the terms are already scaled by it):
    /// 1 on the modelled rails away from their ends, 0 on a rigid rail (module docs).
    pub weight: f64,
}

/// Distance [m] from an end of the modelled rails within which a wheel runs on the rigid rail only
/// (where the free end's extra compliance is largest).
pub const END_RIGID_M: f64 = 1.0;

/// Distance [m] from an end of the modelled rails beyond which a wheel runs on the FE rail only;
/// between [`END_RIGID_M`] and this the load passes over by a half-cosine (about 3 times the
/// rail's characteristic length on its pads: the free end's extra deflection has decayed to a few
/// per cent there; 70 ms at 350 km/h).
pub const END_BLEND_M: f64 = 8.0;

/// The weight w of the FE rail at distance `d` [m] from its nearer end (module docs), for the
/// blend distances `[rigid, full]` of [`RailTrack::end_blend`].
pub fn end_weight(d: f64, [rigid, full]: [f64; 2]) -> f64 {
    if d >= full {
        1.0
    } else if d <= rigid {
        0.0
    } else {
        let s = (d - rigid) / (full - rigid);
        0.5 - 0.5 * (std::f64::consts::PI * s).cos()
    }
}

/// Both rails (index 0 left, 1 right); empty for a rigid track.
#[derive(Debug, Clone, Default)]
pub struct RailTrack {
    /// Rails, left first; empty = rigid track everywhere.
    pub rails: Vec<RailDofs>,
    /// Rail-head height above the rail nodes [m].
    pub head_height: f64,
    /// Distances [m] from a rail end within which the wheel runs on the rigid rail only, and
    /// beyond which on the FE rail only (module docs); [0, 0] = no blend.
    pub end_blend: [f64; 2],
}

impl RailTrack {
    /// A rigid track (no rail DOFs anywhere).
    pub fn rigid() -> Self {
        Self::default()
    }

    /// The FE rails of a viaduct model.
    pub fn from_lines(lines: &[RailLine; 2], dofs: &DofMap, head_height: f64) -> Self {
        let rails = lines
            .iter()
            .map(|l| RailDofs {
                x: l.x.clone(),
                eqs: l
                    .nodes
                    .iter()
                    .map(|&n| RAIL_COMPONENTS.map(|d| dofs.free_eq(n, d)))
                    .collect(),
            })
            .collect();
        RailTrack {
            rails,
            head_height,
            end_blend: [END_RIGID_M, END_BLEND_M],
        }
    }

    /// Confines the end blend to `embankment_m` of modelled track beyond each abutment (so that
    /// wheels on the viaduct always load the FE rail): both distances scale by
    /// min(1, embankment / [`END_BLEND_M`]).
    pub fn with_end_blend(mut self, embankment_m: f64) -> Self {
        let k = (embankment_m / END_BLEND_M).clamp(0.0, 1.0);
        self.end_blend = [k * END_RIGID_M, k * END_BLEND_M];
        self
    }

    /// Number of nodes of each rail (0 for a rigid track).
    pub fn n_nodes(&self) -> usize {
        self.rails.first().map_or(0, |r| r.x.len())
    }

    /// The rail-head point of rail `side` (0 left, 1 right) at abscissa `x`.
    pub fn point(&self, side: usize, x: f64) -> RailPoint {
        let mut p = RailPoint::default();
        let Some(r) = self.rails.get(side) else {
            return p;
        };
        let n = r.x.len();
        if n < 2 || x < r.x[0] || x > r.x[n - 1] {
            return p;
        }
        let w = end_weight((x - r.x[0]).min(r.x[n - 1] - x), self.end_blend);
        if w == 0.0 {
            return p;
        }
        let k = match r.x.binary_search_by(|v| v.total_cmp(&x)) {
            Ok(i) => i.min(n - 2),
            Err(i) => i - 1,
        };
        let len = r.x[k + 1] - r.x[k];
        let xi = (x - r.x[k]) / len;
        let s = beam_shape_functions(xi, len);
        let (a, b) = (&r.eqs[k], &r.eqs[k + 1]);
        let push = |v: &mut Vec<(usize, f64)>, eq: Option<usize>, c: f64| {
            if let Some(e) = eq {
                if c != 0.0 {
                    v.push((e, if w == 1.0 { c } else { w * c }));
                }
            }
        };
        // components: 0 uy, 1 uz, 2 θx, 3 θy, 4 θz
        push(&mut p.y, a[0], s.hermite[0]);
        push(&mut p.y, a[4], s.hermite[1]);
        push(&mut p.y, b[0], s.hermite[2]);
        push(&mut p.y, b[4], s.hermite[3]);
        push(&mut p.y, a[2], -self.head_height * s.linear[0]);
        push(&mut p.y, b[2], -self.head_height * s.linear[1]);
        push(&mut p.z, a[1], s.hermite[0]);
        push(&mut p.z, a[3], -s.hermite[1]);
        push(&mut p.z, b[1], s.hermite[2]);
        push(&mut p.z, b[3], -s.hermite[3]);
        p.element = Some(k);
        p.weight = w;
        p
    }

    /// Free equations of the nodes of rail `side` from node `k0` to `k1` (inclusive, clamped).
    pub fn node_eqs(&self, side: usize, k0: usize, k1: usize) -> Vec<usize> {
        let Some(r) = self.rails.get(side) else {
            return Vec::new();
        };
        let k1 = k1.min(r.x.len().saturating_sub(1));
        (k0..=k1)
            .flat_map(|k| r.eqs[k].iter().flatten().copied())
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A rail of nodes at −20, 0, 1 and 20 m (equations 0–4, 5–9, 10–14, 15–19).
    fn rail() -> RailTrack {
        let eq = |k: usize| std::array::from_fn(|c| Some(5 * k + c));
        RailTrack {
            rails: vec![RailDofs {
                x: vec![-20.0, 0.0, 1.0, 20.0],
                eqs: (0..4).map(eq).collect(),
            }],
            head_height: 0.2,
            end_blend: [END_RIGID_M, END_BLEND_M],
        }
    }

    // In the element (0, 1) m, far from the rail ends: at a node the point reduces to the nodal
    // DOF, in between the Hermite weights sum to one for a rigid translation.
    #[test]
    fn point_interpolates_nodal_values() {
        let t = rail();
        let p = t.point(0, 0.0);
        assert_eq!(p.weight, 1.0);
        assert!(p.z.iter().any(|&(e, c)| e == 6 && (c - 1.0).abs() < 1e-15));
        let p = t.point(0, 0.3);
        let sum: f64 =
            p.z.iter()
                .filter(|(e, _)| [6, 11].contains(e))
                .map(|x| x.1)
                .sum();
        assert!((sum - 1.0).abs() < 1e-14);
        let roll: f64 =
            p.y.iter()
                .filter(|(e, _)| [7, 12].contains(e))
                .map(|x| x.1)
                .sum();
        assert!((roll + 0.2).abs() < 1e-14);
        assert!(t.point(0, 20.5).element.is_none());
        assert!(RailTrack::rigid().point(0, 0.5).y.is_empty());
    }

    // Near the rail ends the FE terms fade out (module docs): rigid within END_RIGID_M of an end,
    // the terms scaled by the weight in the blend, full beyond END_BLEND_M; the weight rises
    // monotonically and without a jump (steps of 1 cm change it by < 0.3 %).
    #[test]
    fn the_rail_ends_pass_the_load_to_the_rigid_rail_gradually() {
        let t = rail();
        let p = t.point(0, -20.0 + 0.5 * END_RIGID_M);
        assert!(p.element.is_none() && p.z.is_empty() && p.weight == 0.0);
        let p = t.point(0, 20.0 - END_BLEND_M - 0.1);
        assert_eq!(p.weight, 1.0);
        let x = 20.0 - 0.5 * (END_RIGID_M + END_BLEND_M);
        let p = t.point(0, x);
        assert!((p.weight - 0.5).abs() < 1e-12);
        let sum: f64 =
            p.z.iter()
                .filter(|(e, _)| [11, 16].contains(e))
                .map(|x| x.1)
                .sum();
        assert!((sum - 0.5).abs() < 1e-14, "{sum}");
        let mut prev = 0.0;
        for k in 0..=1000 {
            let w = end_weight(0.01 * k as f64, t.end_blend);
            assert!(w >= prev && w - prev < 3e-3, "{k}: {prev} -> {w}");
            prev = w;
        }
        assert_eq!(prev, 1.0);
        // 4 m of embankment: the blend shrinks to [0.5, 4] m; none without embankment
        let short = rail().with_end_blend(4.0);
        assert_eq!(short.end_blend, [0.5 * END_RIGID_M, 4.0]);
        assert_eq!(short.point(0, 16.0).weight, 1.0);
        assert!(short.point(0, 18.0).weight < 1.0);
        let none = rail().with_end_blend(0.0);
        assert_eq!(none.point(0, 19.99).weight, 1.0);
    }
}
