//! Starting the terminal UI for `learnact`, `learnact train` and `learnact show`.

use anyhow::Result;

use crate::llm::config::FileConfig;
use crate::learn::settings::RunSettings;
use crate::run::store::RunDir;

/// `learnact train` in a terminal: the live view of the run.
pub fn train_in_tui(settings: RunSettings, dir: RunDir, file: FileConfig) -> Result<()> {
    let _ = (settings, dir, file);
    anyhow::bail!("the terminal UI is not built in yet; add --headless")
}
