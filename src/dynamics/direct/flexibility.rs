//! Dynamic flexibility of the linear block at the rail DOFs, `Z = A⁻¹` restricted to rail
//! equations (Appendix C, eq. C.4), cached column by column as the train advances.
//!
//! A column `A⁻¹ e_j` of a rail equation j is computed the first time a wheel needs it (in batches:
//! all components of the node and of the next `GROUP_NODES`-node group of both rails), and only its
//! rows at rail equations within ±`window` nodes are kept. Only those rows are computed: a sparse
//! forward solve along the elimination tree and a back solve restricted to the rows and their
//! ancestors ([`StructureBlock::columns`]), a small fraction of a full solve. `A` is constant for a fixed Δt, so a column never changes: it is
//! computed once per run (or once per (model, Δt) when the cache is reused). Entries between rail
//! points further apart than the window are taken as zero in the condensed Newton matrix; the
//! dynamic flexibility decays within a few metres (mass-dominated `A`), and the displacement update
//! is an exact solve. Z also enters the Newton residual, so the truncation can shift the converged
//! coupled displacements slightly when wheels are more than the window apart (several cars; one
//! car's wheels all lie within the default 30 m); it is controlled by `solver.flexibility_window_m`.

use super::rail::RailTrack;
use crate::dynamics::hht::structure_block::StructureBlock;

/// Rail nodes whose columns are computed together in one multi-RHS solve (fixed groups by node
/// index: nodes `g·GROUP_NODES .. (g+1)·GROUP_NODES`).
pub const GROUP_NODES: usize = 6;
/// Components per rail node (see `rail::RAIL_COMPONENTS`) times two rails.
const PER_NODE: usize = 10;

/// Cache of rail columns of `A⁻¹` for one Δt.
#[derive(Clone)]
pub struct FlexCache {
    /// Compact rail index of each equation (u32::MAX = not a rail equation).
    compact: Vec<u32>,
    /// Equation of each compact index (usize::MAX = not free).
    eq_of: Vec<usize>,
    window: usize,
    n_nodes: usize,
    /// Columns by compact index: rows from `(node − window)·PER_NODE`.
    cols: Vec<Option<Box<[f64]>>>,
    /// Sparse solves performed (columns computed).
    pub solves: usize,
}

impl FlexCache {
    /// Empty cache for `track` with a window of `window` nodes, `n` equations.
    pub fn new(track: &RailTrack, window: usize, n: usize) -> Self {
        let n_nodes = track.n_nodes();
        let mut compact = vec![u32::MAX; n];
        let mut eq_of = vec![usize::MAX; n_nodes * PER_NODE];
        for (side, r) in track.rails.iter().enumerate() {
            for (k, eqs) in r.eqs.iter().enumerate() {
                for (c, e) in eqs.iter().enumerate() {
                    if let Some(e) = *e {
                        let ci = k * PER_NODE + side * 5 + c;
                        compact[e] = ci as u32;
                        eq_of[ci] = e;
                    }
                }
            }
        }
        Self {
            compact,
            eq_of,
            window,
            n_nodes,
            cols: vec![None; n_nodes * PER_NODE],
            solves: 0,
        }
    }

    fn lo(&self, ci: usize) -> usize {
        (ci / PER_NODE).saturating_sub(self.window) * PER_NODE
    }
    fn hi(&self, ci: usize) -> usize {
        ((ci / PER_NODE + self.window + 1).min(self.n_nodes)) * PER_NODE
    }

    /// Makes sure the columns of the rail equations `eqs` are available.
    ///
    /// Columns are computed a whole group of `GROUP_NODES` nodes (both rails, all components) at a
    /// time, in one multi-right-hand-side solve; the groups are fixed by node index, so every
    /// column is always computed in the same batch whatever the history of the cache (a reused
    /// cache gives bit-identical results to a fresh one).
    pub(crate) fn ensure(&mut self, eqs: &[usize], block: &mut StructureBlock) {
        let mut groups: Vec<usize> = eqs
            .iter()
            .map(|&e| self.compact[e] as usize)
            .filter(|&ci| self.cols[ci].is_none())
            .map(|ci| ci / PER_NODE / GROUP_NODES)
            .collect();
        groups.sort_unstable();
        groups.dedup();
        for g in groups {
            let first = g * GROUP_NODES * PER_NODE;
            let last = ((g + 1) * GROUP_NODES).min(self.n_nodes) * PER_NODE;
            let want: Vec<usize> = (first..last)
                .filter(|&cj| self.eq_of[cj] != usize::MAX)
                .collect();
            let m = want.len();
            if m == 0 {
                continue;
            }
            // rows: the union of the group's windows (rail equations only)
            let (ulo, uhi) = (self.lo(want[0]), self.hi(want[m - 1]));
            let rows: Vec<usize> = (ulo..uhi)
                .map(|ci| self.eq_of[ci])
                .filter(|&e| e != usize::MAX)
                .collect();
            let rhs: Vec<usize> = want.iter().map(|&cj| self.eq_of[cj]).collect();
            let r = rows.len();
            let mut x = vec![0.0; r * m];
            block.columns(&rhs, &rows, &mut x);
            for (j, &cj) in want.iter().enumerate() {
                let (lo, hi) = (self.lo(cj), self.hi(cj));
                // position of each compact index of the window in `rows`
                let mut pos = (ulo..lo).filter(|&ci| self.eq_of[ci] != usize::MAX).count();
                let col: Box<[f64]> = (lo..hi)
                    .map(|ci| match self.eq_of[ci] {
                        usize::MAX => 0.0,
                        _ => {
                            pos += 1;
                            x[j * r + pos - 1]
                        }
                    })
                    .collect();
                self.cols[cj] = Some(col);
            }
            self.solves += m;
        }
    }

    /// `(A⁻¹)_{ij}` for rail equations i, j (zero outside the window); column j must be cached.
    #[inline]
    pub fn get(&self, i: usize, j: usize) -> f64 {
        let (ci, cj) = (self.compact[i] as usize, self.compact[j] as usize);
        let lo = self.lo(cj);
        match &self.cols[cj] {
            Some(col) if ci >= lo && ci - lo < col.len() => col[ci - lo],
            _ => 0.0,
        }
    }

    /// Whether this cache was made for `track`, `window` and `n` equations (same layout), so its
    /// columns can serve another run of the same model and Δt.
    pub fn fits(&self, track: &RailTrack, window: usize, n: usize) -> bool {
        self.window == window
            && self.compact.len() == n
            && self.n_nodes == track.n_nodes()
            && self.compact == FlexCache::new(track, window, n).compact
    }

    /// Number of cached columns.
    pub fn cached(&self) -> usize {
        self.cols.iter().filter(|c| c.is_some()).count()
    }
}

/// The dense block `Eᵀ A⁻¹ E` for a fixed set of equations (e.g. the vehicle's), s × s row-major.
pub(crate) fn dense_flexibility(block: &mut StructureBlock, eqs: &[usize]) -> Vec<f64> {
    let s = eqs.len();
    let mut z = vec![0.0; s * s];
    if s == 0 {
        return z;
    }
    let mut x = vec![0.0; s * s];
    block.columns(eqs, eqs, &mut x);
    for i in 0..s {
        for j in 0..s {
            z[i * s + j] = x[j * s + i];
        }
    }
    z
}

/// Rail-column caches kept between runs of one engine (a study or an ensemble runs the same model
/// and Δt many times; only the excitation and the speed change, which do not enter `A`). Keyed by a
/// description of everything that builds `A` (structure, train, solver); a run takes a cache out
/// and gives it back when it ends, so parallel runs never share one at the same time.
#[derive(Default)]
pub struct FlexPool {
    slots: std::sync::Mutex<Vec<(String, FlexCache)>>,
}

/// Caches kept at most (one per parallel run is enough).
const POOL_SLOTS: usize = 8;

impl FlexPool {
    /// Takes the fullest cache stored under `key`, if any.
    pub fn take(&self, key: &str) -> Option<FlexCache> {
        let mut slots = self.slots.lock().unwrap_or_else(|e| e.into_inner());
        let best = slots
            .iter()
            .enumerate()
            .filter(|(_, (k, _))| k == key)
            .max_by_key(|(_, (_, c))| c.cached())
            .map(|(i, _)| i)?;
        Some(slots.swap_remove(best).1)
    }

    /// Gives a cache back under `key` (dropping the emptiest one when the pool is full).
    pub fn put(&self, key: String, cache: FlexCache) {
        let mut slots = self.slots.lock().unwrap_or_else(|e| e.into_inner());
        slots.push((key, cache));
        if slots.len() > POOL_SLOTS {
            let worst = (0..slots.len())
                .min_by_key(|&i| slots[i].1.cached())
                .unwrap_or(0);
            slots.swap_remove(worst);
        }
    }
}
