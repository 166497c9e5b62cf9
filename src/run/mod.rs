//! Runs on disk and in flight: the event stream (the contract between the engine and its
//! watchers), the run directory with its append-only log, resume, results tables, and transcripts of what happened.

pub mod events;
pub mod store;
pub mod transcript;
