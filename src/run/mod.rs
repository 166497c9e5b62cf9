//! Runs on disk and in flight: the event stream (the contract between the engine and its
//! watchers), the run directory with its append-only log, resume, results tables, and
//! transcripts of what happened; and what is read back from finished runs: learning curves,
//! comparisons and their pictures.

pub mod compare;
pub mod curve;
pub mod edit_seed;
pub mod events;
pub mod failed_check;
pub mod liveness;
pub mod names;
pub mod plot;
pub mod results_text;
pub mod review_files;
pub mod review_tally;
pub mod store;
pub mod transcript;
