//! `learnact bench`: methods × environments × seeds, each a full headless run in its own run
//! directory, summarised as a table like the paper's (success and progress rate per environment
//! and their average, mean ± spread over seeds).

mod args;
mod merge;
mod record;
mod run;
mod shard;
mod table;

pub use args::BenchArgs;
pub use run::run;
pub use table::beside;
