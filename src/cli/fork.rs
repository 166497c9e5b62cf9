//! `learnact fork RUN --iteration N`: a new run that takes over a LearnAct run up to the start
//! of its iteration N (its events, its model cache and its library versions) and goes on from
//! there with the flags given: another model, more samples or iterations, a budget, or a library
//! a person wrote (`--library FILE.py`, checked in the sandbox before anything is written).
//! The new run's `run.toml` names its parent and fork point under `[fork]`; from then on it is
//! a run like any other (`resume`, `show`, `export`).

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Duration;

use anyhow::{anyhow, bail, Context as _, Result};

use crate::learn::emitter::Emitter;
use crate::learn::review::{AutoReviewer, ReviewMode};
use crate::learn::settings::{ForkOrigin, Method, Preset, RunSettings};
use crate::learn::{fork, Context};
use crate::llm::provider::Model;
use crate::python::runtime::RuntimeConfig;
use crate::run::events::Event;
use crate::run::store::{new_run_id, read_log, EventLog, RunDir};

use super::models::{self, ModelArgs};
use super::run_cmd::{run_headless, wants_tui, BudgetArgs};

/// The file a fork's own starting library is kept in, inside the fork's directory.
const FORK_LIBRARY: &str = "fork-library.py";

#[derive(Debug, Clone, clap::Args)]
pub struct ForkArgs {
    /// The run to fork (a LearnAct run directory, finished or stopped).
    pub run: PathBuf,
    /// The iteration to start again, from 1: everything before it is taken from the run.
    #[arg(long)]
    pub iteration: u32,
    /// Start iteration N from this library instead of the run's (a Python file of functions,
    /// such as an edited `learnact export`); it is checked like a reviewer's edit.
    #[arg(long, value_name = "FILE.py")]
    pub library: Option<PathBuf>,
    /// The new run's directory (default: runs/<time>-<env>-fork).
    #[arg(long)]
    pub run_dir: Option<PathBuf>,
    /// Models: a role keeps the run's model unless a flag for it is given.
    #[command(flatten)]
    pub models: ModelArgs,
    /// When a person is asked about proposals (default: as the run did).
    #[arg(long, value_enum)]
    pub review: Option<ReviewMode>,
    /// K: samples per learning step (default: as the run did).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..))]
    pub samples: Option<u32>,
    /// Learning iterations in all, the parent's included (default: as the run did).
    #[arg(long)]
    pub iterations: Option<u32>,
    /// Step limit of the test episodes.
    #[arg(long)]
    pub max_steps: Option<u32>,
    /// The fork's own budget (the parent's spending does not count against it).
    #[command(flatten)]
    pub budget: BudgetArgs,
    /// Run without the terminal UI.
    #[arg(long)]
    pub headless: bool,
    /// Headless output as JSON lines (one event per line) on stdout.
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub ui: super::ui::UiArgs,
}

/// The fork's settings: the parent's, with what the flags change.
fn fork_settings(args: &ForkArgs, parent: &RunSettings, file: &crate::llm::config::FileConfig) -> Result<RunSettings> {
    let mut s = parent.clone();
    let m = &args.models;
    let agent_flag = m.model.is_some()
        || m.base_url.is_some()
        || m.temperature.is_some()
        || m.agent_max_tokens.is_some()
        || !m.agent_stop.is_empty()
        || m.agent_context_window.is_some();
    let learner_flag = m.model.is_some()
        || m.learner_model.is_some()
        || m.base_url.is_some()
        || m.learner_max_tokens.is_some()
        || !m.learner_stop.is_empty()
        || m.learner_context_window.is_some();
    // Resolved only when asked for: the parent's models need no key to be taken over.
    if agent_flag || learner_flag {
        let (agent, learner) = models::choices(m, file)?;
        if agent_flag {
            s.agent = agent;
        }
        if learner_flag {
            s.learner = learner;
        }
    }
    if let Some(review) = args.review {
        s.review = review;
    }
    s.samples = args.samples.unwrap_or(s.samples);
    s.iterations = args.iterations.unwrap_or(s.iterations);
    if s.iterations < args.iteration {
        bail!("a fork at iteration {} needs at least {} iterations; give --iterations {}", args.iteration, args.iteration, args.iteration);
    }
    if let Some(max) = args.max_steps {
        s.test_max_steps = max.max(1);
        if s.preset == Preset::Improved {
            s.learn_max_steps = s.test_max_steps;
        }
    }
    s.budget = args.budget.budget().over(&file.budget);
    Ok(s)
}

/// Checks a person's library in the sandbox, as a reviewer's edit is checked, before the fork
/// is written (the check runs no model).
fn check_library(settings: &RunSettings, path: &std::path::Path) -> Result<String> {
    let code = std::fs::read_to_string(path).with_context(|| format!("cannot read the library {}", path.display()))?;
    let scripted = || Arc::new(Model::scripted(0, Duration::ZERO));
    let ctx = Context::new(settings.clone(), scripted(), scripted(), Arc::new(Emitter::detached()), Arc::new(AutoReviewer), RuntimeConfig::default())?;
    let checked = crate::learn::session::runtime()?.block_on(fork::check_code(&ctx, &code));
    checked.map_err(|e| anyhow!("the library {} does not pass the check: {e}", path.display()))?;
    Ok(code)
}

pub fn run(args: &ForkArgs) -> Result<()> {
    let parent = RunDir::open(&args.run)?;
    let parent_settings: RunSettings = parent.read_config()?;
    if parent_settings.method != Method::Learnact {
        bail!("{} is a {} run; only learnact runs learn in iterations that can be forked", args.run.display(), parent_settings.method);
    }
    let log = read_log(&parent.events_path())?;
    let cut = fork::cut_point(&log.records, args.iteration).map_err(|e| anyhow!("cannot fork {}: {e}", args.run.display()))?;
    // The parent's own stops and restarts are its history, not the work a fork takes over.
    let taken: Vec<_> = log.records[..cut]
        .iter()
        .filter(|r| !matches!(r.event, Event::RunResumed { .. } | Event::RunFailed { .. } | Event::BudgetReached { .. } | Event::RunForked { .. }))
        .cloned()
        .collect();
    let file = models::load_config(&args.models)?;
    let mut settings = fork_settings(args, &parent_settings, &file)?;
    let start = fork::start(&taken, args.iteration, &settings.train, None).map_err(|e| anyhow!("cannot fork {}: {e}", args.run.display()))?;
    let code = args.library.as_deref().map(|p| check_library(&settings, p)).transpose()?;

    let path = args.run_dir.clone().unwrap_or_else(|| PathBuf::from("runs").join(new_run_id(&settings.env, "fork")));
    if path.join("events.jsonl").exists() {
        bail!("{} already holds a run; give another --run-dir", path.display());
    }
    let dir = RunDir::create(&path)?;
    settings.run_id = path.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_else(|| new_run_id(&settings.env, "fork"));
    // The parent's cache answers every call the fork repeats; the fork appends its own.
    if parent.cache_path().exists() {
        std::fs::copy(parent.cache_path(), dir.cache_path()).with_context(|| format!("cannot copy the model cache into {}", path.display()))?;
    }
    for version in 1..=start.version {
        for ext in ["py", "json"] {
            let name = format!("actions/v{version}.{ext}");
            if parent.path.join(&name).exists() {
                std::fs::copy(parent.path.join(&name), path.join(&name)).with_context(|| format!("cannot copy {name} into {}", path.display()))?;
            }
        }
    }
    if let Some(code) = &code {
        crate::run::store::write_atomic(&path.join(FORK_LIBRARY), code.as_bytes())?;
    }
    let origin = ForkOrigin {
        parent: args.run.display().to_string(),
        parent_run_id: parent_settings.run_id.clone(),
        iteration: args.iteration,
        parent_events: taken.len() as u64,
        library: code.as_ref().map(|_| FORK_LIBRARY.to_string()),
    };
    {
        let (mut events, _) = EventLog::open(&dir.events_path())?;
        for r in taken {
            events.append_at(r.event, r.time_ms)?;
        }
        events.append(Event::RunForked {
            parent: origin.parent.clone(),
            parent_run_id: origin.parent_run_id.clone(),
            iteration: origin.iteration,
            parent_events: origin.parent_events,
            library: origin.library.clone(),
        })?;
    }
    settings.fork = Some(origin);
    dir.write_config(&settings)?;
    if wants_tui(args.headless, args.json) {
        let view = super::ui::LiveView { models: &args.models, replay: false, in_process: false, ui: args.ui.options() };
        return super::ui::live_in_tui(settings, dir, file, view);
    }
    run_headless(settings, dir, file, false, args.json)
}
