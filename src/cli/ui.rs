//! Starting the terminal UI: the home screen (`learnact` with no arguments), the live view of
//! `learnact train` in a terminal, `learnact show` and `learnact attach`. The engine of `train`
//! runs in a process of its own (`detach`) and the UI follows its run directory, and so do the
//! home screen's runs; `train --in-process` runs the engine as a task beside the UI, talking to
//! it only through events and review tickets.

use std::io::IsTerminal;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

use anyhow::{Context as _, Result};
use tokio::sync::mpsc::unbounded_channel;

use crate::env::catalog;
use crate::learn::library::pre_check_edit;
use crate::learn::review::{AutoReviewer, ChannelReviewer, ReviewMode, Reviewer};
use crate::learn::session::{self, execute, Launch, RunRequest};
use crate::learn::settings::{Method, RunSettings};
use crate::llm::config::FileConfig;
use crate::run::review_files::local_reviewer_name;
use crate::run::store::{new_run_id, RunDir};
use crate::tui::{self, ColorChoice, HomeOptions, Launched, Launcher, LiveRun, RunChoice, UiOptions};

use super::models::{self, ModelArgs};

/// Terminal options shared by the commands that open the UI.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct UiArgs {
    /// Colours: auto (default; honours NO_COLOR), never, 16, 256 or truecolor.
    #[arg(long, default_value = "auto", value_parser = parse_color)]
    pub color: ColorChoice,
    /// Capture the mouse (off by default: it breaks copy and paste over SSH).
    #[arg(long)]
    pub mouse: bool,
    /// Where keymap.toml and theme.toml are read (default: $XDG_CONFIG_HOME/learnact).
    #[arg(long)]
    pub config_dir: Option<PathBuf>,
}

fn parse_color(s: &str) -> Result<ColorChoice, String> {
    s.parse()
}

impl UiArgs {
    pub fn options(&self) -> UiOptions {
        UiOptions { color: self.color, mouse: self.mouse, config_dir: self.config_dir.clone() }
    }
}

/// Starts the engine on `settings` as a task and returns what the UI watches.
fn start(settings: RunSettings, dir: RunDir, file: FileConfig, replay: bool) -> LiveRun {
    let (events_tx, events_rx) = unbounded_channel();
    let (channel, tickets) = ChannelReviewer::new();
    let reviewer: Arc<dyn Reviewer> = if settings.review == ReviewMode::Auto { Arc::new(AutoReviewer) } else { Arc::new(channel) };
    tokio::spawn(async move {
        // The outcome reaches the UI as run_finished / run_failed events.
        let _ = execute(Launch { settings, dir, file, reviewer, replay, watchers: vec![events_tx] }).await;
    });
    LiveRun { events: events_rx, reviews: tickets, validate_edit: Box::new(pre_check_edit) }
}

/// How `train` and `resume` run in a terminal.
pub struct LiveView<'a> {
    /// Where the engine's process finds the configuration (`--config`, `--max-concurrent`).
    pub models: &'a ModelArgs,
    pub replay: bool,
    /// The engine as a task of the UI's process, which quitting stops (tests, debugging).
    pub in_process: bool,
    pub ui: UiOptions,
}

/// `learnact train` or `resume` in a terminal: the engine in a process of its own and the UI
/// as a viewer that decides its reviews; quitting asks whether to leave the run going.
pub fn live_in_tui(settings: RunSettings, dir: RunDir, file: FileConfig, view: LiveView) -> Result<()> {
    let path = dir.path.clone();
    let rt = session::runtime()?;
    if view.in_process {
        rt.block_on(async { tui::run_live(start(settings, dir, file, view.replay), view.ui).await })?;
        rt.shutdown_background();
        super::output::note(format_args!("Run directory: {} (continue an unfinished run with `learnact resume {}`)", path.display(), path.display()));
        return Ok(());
    }
    super::detach::start(&settings, &dir, view.models, view.replay)?;
    let viewer = tui::Viewer { follow: true, review_as: Some(local_reviewer_name("tui")), stoppable: true };
    rt.block_on(tui::show_run(&path, viewer, Box::new(pre_check_edit), view.ui))?;
    rt.shutdown_background();
    super::output::note(super::detach::farewell(&dir));
    Ok(())
}

struct EngineLauncher {
    file: FileConfig,
    models: ModelArgs,
    /// The run directories started, for the words after the UI closes.
    started: Arc<Mutex<Vec<RunDir>>>,
}

impl Launcher for EngineLauncher {
    fn launch(&mut self, choice: &RunChoice) -> Result<Launched> {
        let method = Method::parse(&choice.method).with_context(|| format!("unknown method '{}'", choice.method))?;
        let review = match choice.review.as_str() {
            "each" => ReviewMode::Each,
            "best" => ReviewMode::Best,
            _ => ReviewMode::Auto,
        };
        let mut models = self.models.clone();
        models.model = Some(choice.agent_model.clone());
        models.learner_model = Some(choice.learner_model.clone());
        let path = PathBuf::from("runs").join(new_run_id(&choice.env, method.name()));
        let (agent, learner) = models::choices(&models, &self.file)?;
        let request = RunRequest {
            review,
            samples: Some(choice.samples),
            iterations: Some(choice.iterations),
            seed: choice.seed,
            scripted_latency_ms: choice.pace_ms,
            ..RunRequest::new(choice.env.clone(), method, agent, learner)
        };
        let settings = session::settings(&request, &self.file, &path)?;
        let dir = RunDir::create(&path)?;
        // In a process of its own, as `train` runs it, so that the run outlives the terminal.
        super::detach::start(&settings, &dir, &models, false)?;
        let launched = Launched::Detached { dir: path, reviewer: local_reviewer_name("tui"), validate: Box::new(pre_check_edit) };
        if let Ok(mut started) = self.started.lock() {
            started.push(dir);
        }
        Ok(launched)
    }
}

/// The home screen's seed. With the offline model on blockworld, seed 7 is one whose run shows
/// the whole loop and learning that helps: creation, a failing sub-step, Update and Plan
/// proposals, an Update that fixes the failing function and is adopted above the library it
/// replaces (μ 1.833 to 2.000), and a test stage. (Seed 3, the demo before, kept its first
/// library in both rounds: its fix scored below it.) `tests/all/terminal.rs` checks that the
/// default run still does.
const DEMO_SEED: u64 = 7;

/// Half a second a reply: the default run then takes about forty seconds besides the person's
/// reviews, slow enough to watch the episodes move.
const DEMO_PACE_MS: u64 = 500;

/// `learnact` with no arguments.
pub fn home(ui: &UiArgs) -> Result<()> {
    let models_args = ModelArgs::default();
    let file = models::load_config(&models_args)?;
    let (agent, learner) = models::choices(&models_args, &file)?;
    let offline = agent.model == "scripted";
    let home = HomeOptions {
        envs: catalog::builtin().iter().map(|e| (e.config.name.clone(), e.config.summary.clone())).collect(),
        methods: Method::ALL.iter().map(|m| m.name().to_string()).collect(),
        models: vec!["scripted".into(), "openai/gpt-4o".into(), "openai/gpt-4o-mini".into(), "ollama/qwen2.5-coder".into()],
        default: RunChoice {
            env: "blockworld".into(),
            method: "learnact".into(),
            agent_model: agent.model.clone(),
            learner_model: learner.model.clone(),
            samples: 4,
            iterations: 2,
            review: "each".into(),
            seed: DEMO_SEED,
            pace_ms: DEMO_PACE_MS,
        },
        offline_notice: offline
            .then(|| "No API key found: using the offline `scripted` model, a deterministic stand-in (its results are not an LLM's).".to_string()),
    };
    let rt = session::runtime()?;
    let started = Arc::new(Mutex::new(Vec::new()));
    let launcher = EngineLauncher { file, models: models_args, started: started.clone() };
    rt.block_on(tui::run_home(home, Box::new(launcher), ui.options()))?;
    rt.shutdown_background();
    if let Ok(started) = started.lock() {
        for dir in started.iter() {
            super::output::note(super::detach::farewell(dir));
        }
    }
    Ok(())
}

/// `learnact show DIR [--follow] [--review]` and `learnact attach DIR`.
#[derive(Debug, Clone, clap::Args)]
pub struct ShowArgs {
    /// The run directory.
    pub dir: PathBuf,
    /// Keep watching: show what the run's process writes as it happens.
    #[arg(long)]
    pub follow: bool,
    /// Decide the run's waiting reviews from here (implies --follow); without it a viewer
    /// only watches.
    #[arg(long)]
    pub review: bool,
    /// The name your decisions are recorded under (default: user@host (attach)).
    #[arg(long = "as", value_name = "NAME")]
    pub reviewer_name: Option<String>,
    #[command(flatten)]
    pub ui: UiArgs,
}

/// Opens a run in the UI: finished, or followed as another process writes it. Without a
/// terminal (`show DIR </dev/null`, `show DIR | less`) it prints the run's summary instead.
pub fn show(args: &ShowArgs) -> Result<()> {
    view(args, false)
}

/// `learnact attach DIR`: back to a run, as the person running it: its reviews are decided
/// from here, and quitting asks whether to stop it or leave it running.
pub fn attach(args: &ShowArgs) -> Result<()> {
    view(&ShowArgs { follow: true, review: true, ..args.clone() }, true)
}

fn view(args: &ShowArgs, stoppable: bool) -> Result<()> {
    let run = RunDir::open(&args.dir)?;
    if !(std::io::stdout().is_terminal() && std::io::stdin().is_terminal()) {
        super::output::text(super::show_text::summary(&run.path)?)?;
        return Ok(());
    }
    let review_as = args.review.then(|| args.reviewer_name.clone().unwrap_or_else(|| local_reviewer_name("attach")));
    if let Some(name) = &review_as {
        if name.trim().is_empty() || name.len() > 200 || name.contains('\n') {
            anyhow::bail!("--as needs a short one-line name");
        }
    }
    let follow = args.follow || args.review;
    let rt = session::runtime()?;
    let viewer = tui::Viewer { follow, review_as, stoppable };
    rt.block_on(tui::show_run(&run.path, viewer, Box::new(pre_check_edit), args.ui.options()))?;
    rt.shutdown_background();
    if stoppable {
        super::output::note(super::detach::farewell(&run));
    }
    Ok(())
}
