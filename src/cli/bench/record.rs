//! `bench.json`: what a bench was asked for and what its runs gave.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::shard::Shard;

/// The result of one run of a bench.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunOutcome {
    pub env: String,
    pub method: String,
    pub seed: u64,
    pub model: String,
    pub success: f64,
    pub progress: f64,
    /// The run stopped at its budget; its figures are not counted.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub budget_stopped: bool,
    /// The run was to hold the agent's line to a grammar, but its server refused or ignored
    /// it: the run sent plain requests.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub grammar_plain: bool,
}

/// Whether a run asked for the action grammar and went plain (its server did not take it).
pub(super) fn went_plain(results: &crate::run::events::Results) -> bool {
    results.help.as_ref().is_some_and(|h| h.action_grammar && !h.grammar.as_deref().is_some_and(|g| g.starts_with("honoured")))
}

/// One run of a bench, named by its place in the table.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct RunKey {
    pub env: String,
    pub method: String,
    pub seed: u64,
}

impl std::fmt::Display for RunKey {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} {} seed {}", self.env, self.method, self.seed)
    }
}

/// `bench.json` in a bench's runs folder: what the bench was asked for and what its runs gave,
/// which is all `--merge` needs. It is written before the first run and after each one, so a
/// shard that was cancelled or failed says which of its runs it did not finish.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct BenchRecord {
    pub envs: Vec<String>,
    pub methods: Vec<String>,
    pub seeds: u64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shard: Option<Shard>,
    /// The runs this folder is to hold (a shard's share of the bench). Empty in records of
    /// older builds, which were written only once every run was done.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub planned: Vec<RunKey>,
    /// What makes folders parts of one bench besides its methods and seeds: models, preset,
    /// dialect, data, budget. Shards that differ here come from different benches.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub setup: BTreeMap<String, String>,
    pub runs: Vec<RunOutcome>,
}

impl BenchRecord {
    /// The planned runs that have no outcome yet.
    pub(super) fn unfinished(&self) -> Vec<&RunKey> {
        self.planned.iter().filter(|k| !self.runs.iter().any(|r| (&r.env, &r.method, r.seed) == (&k.env, &k.method, k.seed))).collect()
    }
}

pub(super) const RECORD: &str = "bench.json";
