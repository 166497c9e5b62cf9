//! The run outlives its terminal: `learnact train` (and `resume`) in a terminal starts the
//! engine as a process of its own, in a session of its own (`learnact __engine DIR`, its
//! output in `DIR/engine.log`), and the UI is one more viewer of the run directory, as
//! `learnact attach DIR` is. Closing the terminal, a dropped SSH connection or `q` then
//! "leave it running" take only the viewer away; `attach` comes back to the run.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::Duration;

use anyhow::{bail, Context as _, Result};

use crate::learn::settings::RunSettings;
use crate::run::liveness;
use crate::run::store::RunDir;

use super::models::ModelArgs;

/// `learnact __engine DIR`: the engine of a run started from a terminal.
#[derive(Debug, Clone, clap::Args)]
pub struct EngineArgs {
    /// The run directory (its `run.toml` holds the settings).
    pub dir: PathBuf,
    /// Answer every model call from the run's cache.
    #[arg(long)]
    pub replay: bool,
    /// The configuration file the starting command read.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// As `train --max-concurrent`.
    #[arg(long)]
    pub max_concurrent: Option<crate::llm::config::MaxConcurrent>,
    /// As `train --request-order`.
    #[arg(long)]
    pub request_order: Option<String>,
}

/// The log of a detached engine.
pub fn engine_log(dir: &Path) -> PathBuf {
    dir.join("engine.log")
}

/// Writes the run's settings and starts its engine in a process of its own; returns once the
/// engine holds the run (or has already finished it).
pub fn start(settings: &RunSettings, dir: &RunDir, models: &ModelArgs, replay: bool) -> Result<()> {
    if liveness::is_live(&dir.path) {
        bail!("{} is already running; `learnact attach {}` comes back to it", dir.path.display(), dir.path.display());
    }
    dir.write_config(settings)?;
    let log_path = engine_log(&dir.path);
    let log = std::fs::OpenOptions::new().create(true).append(true).open(&log_path).with_context(|| format!("cannot write {}", log_path.display()))?;
    let mut command = Command::new(own_executable());
    command.arg("__engine").arg(&dir.path);
    if replay {
        command.arg("--replay");
    }
    if let Some(config) = &models.config {
        command.arg("--config").arg(config);
    }
    if let Some(order) = &models.request_order {
        command.arg("--request-order").arg(order);
    }
    match models.max_concurrent {
        Some(crate::llm::config::MaxConcurrent::Fixed(n)) => {
            command.arg("--max-concurrent").arg(n.to_string());
        }
        Some(crate::llm::config::MaxConcurrent::Auto) => {
            command.arg("--max-concurrent").arg("auto");
        }
        None => {}
    }
    let child = command.stdin(Stdio::null()).stdout(log.try_clone()?).stderr(log).spawn().context("cannot start the run's engine")?;
    wait_until_started(&dir.path, child)
}

/// How long a new engine has to take its run's lock. It starts in well under a second; two
/// busy cores and a cold disk make that seconds, never minutes.
const START_TIMEOUT: Duration = Duration::from_secs(120);

/// Waits until the engine holds the run's lock and its log exists, or has ended (a run so
/// short it finished, or an engine that failed: its last words are the error).
fn wait_until_started(dir: &Path, child: Child) -> Result<()> {
    wait_until_started_within(dir, child, START_TIMEOUT)
}

/// [`wait_until_started`] with a bound: an engine that has not started by then is stopped, and
/// the error says so and where its output is, rather than a terminal waiting for ever.
fn wait_until_started_within(dir: &Path, mut child: Child, timeout: Duration) -> Result<()> {
    let log = dir.join("events.jsonl");
    let deadline = std::time::Instant::now() + timeout;
    loop {
        if liveness::is_live(dir) && log.exists() {
            return Ok(());
        }
        if let Some(status) = child.try_wait()? {
            if status.success() && log.exists() {
                return Ok(());
            }
            let text = std::fs::read_to_string(engine_log(dir)).unwrap_or_default();
            let last = text.lines().rev().find(|l| !l.trim().is_empty()).unwrap_or("no message");
            bail!("the run's engine stopped at once ({status}): {}", last.trim_start_matches("learnact: error: "));
        }
        if std::time::Instant::now() >= deadline {
            let _ = child.kill();
            let _ = child.wait();
            bail!(
                "the run's engine (pid {}) had not started its run after {} s, so it was stopped; its output is in {}, and `learnact resume {}` tries again",
                child.id(),
                timeout.as_secs(),
                engine_log(dir).display(),
                dir.display()
            );
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// The program this process runs: the running image even when its file was rebuilt.
fn own_executable() -> PathBuf {
    let running = PathBuf::from("/proc/self/exe");
    if cfg!(target_os = "linux") && running.exists() {
        return running;
    }
    std::env::current_exe().unwrap_or_else(|_| PathBuf::from("learnact"))
}

/// What the terminal says when its viewer of a detached run quits.
pub fn farewell(dir: &RunDir) -> String {
    let d = dir.path.display();
    // Results with problems not scored are a stopped run's, to be resumed.
    if dir.read_results().is_some_and(|r| r.is_complete()) {
        return format!("Run directory: {d}");
    }
    match liveness::engine_pid(&dir.path) {
        Some(pid) => format!("The run goes on in the background (pid {pid}, log {}): `learnact attach {d}` comes back to it.", engine_log(&dir.path).display()),
        None => format!("The run stopped: `learnact resume {d}` continues it (its engine's output: {}).", engine_log(&dir.path).display()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An engine that never takes its run's lock (here a process that only sleeps) is stopped
    /// at the bound with a sentence naming its log, instead of a wait with no end.
    #[test]
    fn an_engine_that_never_starts_is_stopped_with_a_sentence() {
        let dir = std::env::temp_dir().join(format!("learnact-detach-start-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("a temporary folder");
        let child = Command::new("sleep").arg("600").spawn().expect("sleep starts");
        let pid = child.id();
        let err = wait_until_started_within(&dir, child, Duration::from_millis(100)).expect_err("it never starts");
        let text = format!("{err:#}");
        assert!(text.contains("had not started its run") && text.contains("engine.log") && text.contains("learnact resume"), "{text}");
        // The process was stopped and reaped: no process of that pid is left running.
        let status = std::fs::read_to_string(format!("/proc/{pid}/status")).unwrap_or_default();
        assert!(!status.contains("State:\tS") && !status.contains("State:\tR"), "the engine process still runs: {status}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
