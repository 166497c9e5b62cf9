//! `learnact export DIR --transcripts md|jsonl [--out FILE]`: what happened in a run, from its
//! event log (the prompts and replies of learner calls are in the log).

use std::path::{Path, PathBuf};

use anyhow::Result;

use crate::run::store::{read_log, write_atomic, RunDir};
use crate::run::transcript::Transcript;

/// The `--transcripts` formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Markdown, for reading.
    Md,
    /// JSON lines, one episode or learner exchange a line, for tools.
    Jsonl,
}

pub fn export(dir: &Path, format: Format, out: Option<&PathBuf>) -> Result<()> {
    let run = RunDir::open(dir)?;
    let log = read_log(&run.events_path())?;
    let transcript = Transcript::from_events(&log.records);
    let text = match format {
        Format::Md => transcript.to_markdown(),
        Format::Jsonl => transcript.to_json_lines(),
    };
    match out {
        None => super::output::text(&text)?,
        Some(path) => {
            write_atomic(path, text.as_bytes())?;
            super::output::note(format_args!("wrote {}", path.display()));
        }
    }
    Ok(())
}
