//! The command line of `learnact bench`.

use std::path::PathBuf;

use crate::cli::help_args::HelpArgs;
use crate::cli::models::ModelArgs;
use crate::cli::run_cmd::{BudgetArgs, DataArgs};
use crate::env::Dialect;
use crate::learn::settings::Preset;

use super::shard::{parse_shard, Shard};

#[derive(Debug, Clone, clap::Args)]
pub struct BenchArgs {
    /// Environments, comma-separated (not needed with --domain or --merge).
    #[arg(long, value_delimiter = ',', required_unless_present_any = ["domain", "merge"])]
    pub env: Vec<String>,
    /// Methods, comma-separated (default: all). The paper's ablations of LearnAct are methods
    /// too: learnact-no-descriptions, learnact-no-usage, learnact-sampling-only,
    /// learnact-no-updates, learnact-no-notes, learnact-no-sampling. A row may switch the
    /// agent's help on or off after a `+`: act+repeat-guard, react+action-grammar+valid-actions,
    /// learnact+no-repeat-guard (switches: repeat-guard, action-grammar, valid-actions).
    #[arg(long, value_delimiter = ',')]
    pub methods: Option<Vec<String>>,
    /// A library to test with the bench's agent, as one more row: a run directory (its learned
    /// library) or a library file or folder (`learnact export`, maybe edited); repeatable. A
    /// run's library is tested on its own environment only.
    #[arg(long, value_name = "SOURCE")]
    pub library: Vec<PathBuf>,
    #[command(flatten)]
    pub models: ModelArgs,
    /// The agent's help for every row (a row's own `+switch` wins).
    #[command(flatten)]
    pub help: HelpArgs,
    /// Seeds per cell.
    #[arg(long, default_value_t = 1)]
    pub seeds: u64,
    /// K: samples per creation and learning step (at least 1).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..))]
    pub samples: Option<u32>,
    #[arg(long)]
    pub iterations: Option<u32>,
    #[arg(long, value_enum, default_value_t = Preset::Improved)]
    pub preset: Preset,
    /// Environment text: clean (default) or learnact.
    #[arg(long, value_enum)]
    pub dialect: Option<Dialect>,
    #[command(flatten)]
    pub data: DataArgs,
    /// Run only share I of N (0 ≤ I < N) of the runs, e.g. 3/8: those whose position in the
    /// fixed (environment × method × seed) order is I modulo N. Combine the shards' folders with
    /// --merge.
    #[arg(long, value_name = "I/N", value_parser = parse_shard)]
    pub shard: Option<Shard>,
    /// Combine the run folders of a sharded bench into one table: --merge OUT DIR...
    #[arg(long, num_args = 2.., value_names = ["OUT", "DIR"], conflicts_with_all = ["shard", "env"])]
    pub merge: Option<Vec<PathBuf>>,
    /// Write the table here: `table.md` writes the Markdown table with `table.csv` and
    /// `table.json` beside it (the extension replaced); a name ending in .json or .csv writes
    /// only that.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Where the runs go (default: runs/bench-<time>).
    #[arg(long)]
    pub runs_dir: Option<PathBuf>,
    /// A budget for each run of the bench (each method, environment and seed).
    #[command(flatten)]
    pub budget: BudgetArgs,
}
