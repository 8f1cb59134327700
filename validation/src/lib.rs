//! # skid-validation
//!
//! The harness as users meet it: the scene runner and its stage plan, output tables and
//! plots, the checks registry (`skid validate`), golden-file comparison, and the `skid`
//! command line.

pub mod bench_report;
pub mod checks;
pub mod cli;
pub mod converge;
pub mod error;
pub mod fe_block;
pub mod fe_footprint;
pub mod fe_sliding;
pub mod golden;
pub mod output;
pub mod plot;
pub mod report;
pub mod reproduce;
pub mod runner;
pub mod shard;
pub mod stages;
pub mod table;
pub mod wet_tire;

pub use error::RunError;

/// Tool version written into every output's provenance.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
