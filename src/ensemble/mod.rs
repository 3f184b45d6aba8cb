//! Monte Carlo ensembles of train passages (issue 8, thesis §6.9, §7.2 i).
//!
//! * [`backend`]: the kernel backends (CPU f64 reference / GPU f32) and kernels 3–4;
//!   [`contact_kernels`]: kernels 1–2 (contact geometry table, Hertz + creep table);
//!   [`kernel_bench`]: the headless kernel benchmark.
//! * [`config`]: the `[ensemble]` scenario section; [`sample`]: the inputs of each row from
//!   (master seed, stream index); [`excitation`]: batched irregularity/accelerogram synthesis.
//! * [`driver`]: `run_ensemble` (shards, resume, rayon); [`lockstep`]: the default engine (rows of a
//!   batch stepped together); [`record`]: `realisations.csv`;
//!   [`shard`], [`merge`].
//! * [`fragility`]: lognormal MLE + bootstrap; [`study_output`]: fragility CSVs, charts, report;
//!   [`study`]: the `monte-carlo` study method (flags, run, outputs).
pub mod backend;
pub mod config;
pub mod contact_kernels;
pub mod driver;
pub mod excitation;
pub mod fragility;
pub mod kernel_bench;
pub mod lockstep;
pub mod merge;
pub mod record;
pub mod sample;
pub mod shard;
pub mod study;
pub mod study_output;

pub use backend::{
    backend, AccelerogramBatch, BackendChoice, CpuBackend, IrregularityBatch, KernelBackend,
};
pub use contact_kernels::{ContactBatch, ContactState, CreepBatch, HertzInput, CREEP_OUTPUTS};
pub use driver::{run_ensemble, EnsembleEngine, EnsembleOptions, Evaluate, Regenerating, Row};
pub use lockstep::Lockstep;
pub use record::CriteriaValues;
pub use shard::Shard;
