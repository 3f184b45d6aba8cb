//! The default ensemble engine of Monte Carlo studies (issue 8): the direct method with the rows
//! of a batch that share their scenario (same drawn non-speed parameters) run in lockstep
//! ([`crate::dynamics::direct::lockstep`]); the rows are the same as independent runs', so
//! `realisations.csv` does not depend on the batch size.

use super::driver::{EnsembleEngine, Row};
use super::excitation::Excitation;
use crate::dynamics::direct::flexibility::FlexPool;
use crate::dynamics::direct::{simulate_lockstep, DirectMethod};
use crate::dynamics::history::{RunEngine, RunHistory, RunOptions};
use crate::error::Result;
use crate::scenario::Scenario;

/// The lockstep direct method (keeps the rail columns of `A⁻¹` between batches).
#[derive(Default)]
pub struct Lockstep {
    direct: DirectMethod,
    pool: FlexPool,
}

impl Lockstep {
    /// An engine with empty caches.
    pub fn new() -> Self {
        Self::default()
    }
}

impl EnsembleEngine for Lockstep {
    fn uses_excitation(&self) -> bool {
        false
    }

    fn run_row(&self, s: &Scenario, o: &RunOptions, _: Option<&Excitation>) -> Result<RunHistory> {
        self.direct.run(s, o)
    }

    fn run_rows(&self, rows: &[Row]) -> Vec<Result<RunHistory>> {
        // groups of rows with the same scenario, in order of first appearance
        let mut groups: Vec<Vec<usize>> = Vec::new();
        for (i, r) in rows.iter().enumerate() {
            match groups
                .iter_mut()
                .find(|g| rows[g[0]].scenario == r.scenario)
            {
                Some(g) => g.push(i),
                None => groups.push(vec![i]),
            }
        }
        let mut out: Vec<Option<Result<RunHistory>>> = rows.iter().map(|_| None).collect();
        for g in groups {
            let sc = &rows[g[0]].scenario;
            let opts: Vec<RunOptions> = g.iter().map(|&i| rows[i].options.clone()).collect();
            let batch = if g.len() > 1 {
                simulate_lockstep(sc, &opts, Some(&self.pool)).ok()
            } else {
                None
            };
            match batch {
                Some(b) => {
                    for (&i, h) in g.iter().zip(b.histories) {
                        out[i] = Some(h);
                    }
                }
                // one row, or a batch error (e.g. a supernodal factor): the rows one by one
                None => {
                    use rayon::prelude::*;
                    let hs: Vec<Result<RunHistory>> = g
                        .par_iter()
                        .map(|&i| self.direct.run(&rows[i].scenario, &rows[i].options))
                        .collect();
                    for (&i, h) in g.iter().zip(hs) {
                        out[i] = Some(h);
                    }
                }
            }
        }
        out.into_iter()
            .map(|h| h.unwrap_or_else(|| Err(crate::Error::Other("lockstep: row lost".into()))))
            .collect()
    }
}
