//! `learnact train`, `resume` and `eval`: turn the flags into a run request (or reopen a run),
//! pick its reviewer, start it through `learn::session`, and report progress headless (or hand
//! it to the TUI).

use std::io::IsTerminal;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

use anyhow::{bail, Result};
use tokio::sync::mpsc::{unbounded_channel, UnboundedReceiver};
use tokio::sync::oneshot;

use crate::env::Dialect;
use crate::learn::emitter::Emitter;
use crate::learn::given::{self, LoadedLibrary};
use crate::learn::review::{AutoReviewer, DetachedReviewer, ReviewMode, Reviewer};
use crate::learn::review_rules::OnTimeout;
use crate::learn::session::{self, execute, parse_review_timeout, Launch, ProblemSource, RunRequest};
use crate::learn::settings::{Ablation, Method, Preset, RunSettings};
use crate::learn::{self, Context, EngineError};
use crate::llm::budget::Budget;
use crate::llm::cache::ModelCache;
use crate::llm::config::FileConfig;
use crate::python::runtime::RuntimeConfig;
use crate::run::events::{Event, EventRecord, Library, Phase, Results};
use crate::run::names::{kept_sentence, proposal_name};
use crate::run::store::{new_run_id, results_markdown, RunDir};

use super::help_args::HelpArgs;
use super::models::{self, ModelArgs};
use super::output;
use super::status_line::StatusLine;

#[derive(Debug, Clone, clap::Args)]
pub struct TrainArgs {
    /// Built-in environment (see `learnact envs`).
    #[arg(long, default_value = "blockworld")]
    pub env: String,
    #[arg(long, value_enum, default_value_t = Method::Learnact)]
    pub method: Method,
    #[command(flatten)]
    pub models: ModelArgs,
    #[command(flatten)]
    pub help: HelpArgs,
    /// When a person is asked about proposals: each (every proposal, before it enters the
    /// pool; the default, as on the home screen), best (each iteration's winner, before it is
    /// adopted), or auto (never). Without a terminal a review waits for
    /// `learnact show --follow DIR --review`.
    #[arg(long, value_enum, default_value_t = ReviewMode::COMMAND_LINE)]
    pub review: ReviewMode,
    /// K: samples per creation and learning step (default 4; at least 1).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..))]
    pub samples: Option<u32>,
    /// Learning iterations (default 2).
    #[arg(long)]
    pub iterations: Option<u32>,
    /// Leave out one part of LearnAct, as the paper's ablations do (method learnact only).
    #[arg(long, value_enum)]
    pub ablation: Option<Ablation>,
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// The run directory (default: runs/<time>-<env>-<method>).
    #[arg(long)]
    pub run_dir: Option<PathBuf>,
    /// improved (default) or learnact-paper (the original code's choices).
    #[arg(long, value_enum, default_value_t = Preset::Improved)]
    pub preset: Preset,
    /// Environment text: clean (default) or learnact.
    #[arg(long, value_enum)]
    pub dialect: Option<Dialect>,
    /// Training problems, comma-separated (default: the environment's split).
    #[arg(long, value_delimiter = ',')]
    pub train: Option<Vec<String>>,
    /// Test problems, comma-separated (default: the rest, or all with learnact-paper).
    #[arg(long, value_delimiter = ',')]
    pub test: Option<Vec<String>>,
    /// Step limit of the test episodes.
    #[arg(long)]
    pub max_steps: Option<u32>,
    /// How long a review waits for a person, e.g. 30m (default: forever, or the
    /// configuration's `[review] timeout`).
    #[arg(long, value_parser = parse_review_timeout)]
    pub review_timeout: Option<u64>,
    /// What a review that timed out becomes: accept, reject, or pause (keep waiting).
    #[arg(long, value_enum)]
    pub on_timeout: Option<OnTimeout>,
    /// Run without the terminal UI.
    #[arg(long)]
    pub headless: bool,
    /// In a terminal, run the engine inside the UI's process (quitting the UI stops the run)
    /// instead of in a process of its own.
    #[arg(long, hide = true)]
    pub in_process: bool,
    /// Headless output as JSON lines (one event per line) on stdout.
    #[arg(long)]
    pub json: bool,
    /// How long the offline `scripted` model takes per reply, in milliseconds: a pace a person
    /// can follow (the home screen's Pace; 0 runs as fast as it goes).
    #[arg(long, default_value_t = 0)]
    pub scripted_latency_ms: u64,
    #[command(flatten)]
    pub data: DataArgs,
    #[command(flatten)]
    pub budget: BudgetArgs,
    #[command(flatten)]
    pub ui: super::ui::UiArgs,
}

impl TrainArgs {
    /// The run these flags ask for, with the models chosen from flags and configuration.
    pub fn request(&self, file: &FileConfig) -> Result<RunRequest> {
        let (agent, learner) = models::choices(&self.models, file)?;
        Ok(RunRequest {
            review: self.review,
            samples: self.samples,
            iterations: self.iterations,
            seed: self.seed,
            preset: self.preset,
            dialect: self.dialect,
            source: self.data.source(),
            train: self.train.clone(),
            test: self.test.clone(),
            max_steps: self.max_steps,
            review_timeout_secs: self.review_timeout,
            on_timeout: self.on_timeout,
            scripted_latency_ms: self.scripted_latency_ms,
            budget: self.budget.budget(),
            ablation: self.ablation,
            usage_example: self.models.usage_example,
            help: self.help.choice(),
            ..RunRequest::new(self.env.clone(), self.method, agent, learner)
        })
    }
}

/// Where a run's problems come from when they are not a shipped environment's own.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct DataArgs {
    /// A folder of problems: PDDL problem files (for --env NAME or --domain FILE), or real
    /// ALFWorld games found below it (for --env alfworld or alfworld-TYPE).
    #[arg(long, value_name = "DIR")]
    pub problems: Option<PathBuf>,
    /// Any STRIPS domain, with --problems: the Python names and sentences come from the PDDL
    /// (--env is then not used).
    #[arg(long, value_name = "FILE")]
    pub domain: Option<PathBuf>,
    /// The training/test split: a TOML file (`train = [...]`, `test = [...]`), or `paper` for
    /// the original code's training problems (needs --problems with the paper's files).
    #[arg(long, value_name = "FILE|paper")]
    pub split: Option<String>,
}

impl DataArgs {
    pub fn source(&self) -> ProblemSource {
        ProblemSource { problems: self.problems.clone(), domain: self.domain.clone(), split: self.split.clone() }
    }
}

/// Limits of a run's model use, shared by `train`, `resume`, `fork` and `bench`. What counts:
/// calls a model answered for this run, each once (answers from the run's cache are free).
#[derive(Debug, Clone, Default, clap::Args)]
pub struct BudgetArgs {
    /// Stop cleanly once the run's model calls cost this many US dollars (needs prices).
    #[arg(long, value_name = "USD", value_parser = positive_usd)]
    pub max_cost_usd: Option<f64>,
    /// Stop cleanly once the run's model calls took this many tokens (prompt and completion).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..))]
    pub max_tokens: Option<u64>,
    /// Stop cleanly after this many model calls.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..))]
    pub max_model_calls: Option<u64>,
}

impl BudgetArgs {
    pub fn budget(&self) -> Budget {
        Budget { max_cost_usd: self.max_cost_usd, max_tokens: self.max_tokens, max_model_calls: self.max_model_calls }
    }
}

fn positive_usd(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 => Ok(v),
        _ => Err(format!("'{s}' is not an amount of US dollars above 0")),
    }
}

/// A run that stopped at its budget: not a failure, but not finished either, so the command
/// says so in one sentence and exits with status 2.
#[derive(Debug)]
pub struct BudgetStop(pub String);

impl std::fmt::Display for BudgetStop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for BudgetStop {}

/// Whether `e` is the engine stopping at a budget limit.
pub fn budget_reached(e: &anyhow::Error) -> bool {
    matches!(e.downcast_ref::<EngineError>(), Some(EngineError::BudgetReached { .. }))
}

/// Prints events as progress lines on stderr (under a live status line when stderr is a
/// terminal), or as JSON lines on stdout. Returns early, saying so on `reader_gone`, when the
/// reader of the JSON lines went away (`learnact train --json | head -2`).
pub async fn print_progress(mut rx: UnboundedReceiver<EventRecord>, json: bool, status: StatusLine, reader_gone: oneshot::Sender<()>) {
    let (mut phase, mut calls, mut episodes, mut tokens) = (String::new(), 0u64, 0u64, 0u64);
    // Reviews are named by their proposal: their numbers are 64-bit ids, for decision files.
    let mut review_names: std::collections::HashMap<u64, String> = std::collections::HashMap::new();
    // Model calls likewise, by what they were for.
    let mut call_names: std::collections::HashMap<u64, String> = std::collections::HashMap::new();
    while let Some(r) = rx.recv().await {
        match &r.event {
            Event::ReviewRequested { review, request } => {
                review_names.insert(*review, proposal_name(request.iteration, request.candidate));
            }
            Event::ModelCallStarted { call, purpose, .. } => {
                call_names.insert(*call, format!(" ({purpose})"));
            }
            _ => {}
        }
        let call_name = |call: &u64| call_names.get(call).cloned().unwrap_or_default();
        if status.is_shown() {
            match &r.event {
                Event::PhaseStarted { iteration, phase: p } => phase = format!("iteration {iteration} · {p:?}").to_lowercase(),
                Event::ModelCallFinished { prompt_tokens, completion_tokens, .. } => {
                    calls += 1;
                    tokens += prompt_tokens + completion_tokens;
                }
                Event::EpisodeFinished { .. } => episodes += 1,
                _ => {}
            }
            status.set_message(format!("{phase} · {episodes} episodes · {calls} model calls · {tokens} tokens"));
            if matches!(r.event, Event::EpisodeFinished { .. } | Event::ModelCallFinished { .. } | Event::ModelToken { .. }) {
                continue;
            }
        }
        if json {
            if r.event.is_durable() {
                if let Err(e) = output::line(serde_json::to_string(&r).unwrap_or_default()) {
                    if output::is_broken_pipe(&e) {
                        let _ = reader_gone.send(());
                        return;
                    }
                }
            }
            continue;
        }
        let line = match &r.event {
            Event::RunStarted { run_id, env, method, agent_model, learner_model, .. } => {
                format!("run {run_id}: {method} on {env}, agent {agent_model}, learner {learner_model}")
            }
            Event::RunResumed { .. } => "resuming: finished model calls come from the cache".into(),
            Event::PhaseStarted { phase: Phase::Test, .. } => "test stage".into(),
            Event::PhaseStarted { iteration, phase } => format!("iteration {iteration}: {phase:?}").to_lowercase(),
            Event::EpisodeFinished { success, steps, valid_steps, failure: None, cost, .. } => {
                let cost = cost.map(|c| format!(", plan cost {c}")).unwrap_or_default();
                format!("  episode {} in {steps} steps ({valid_steps} valid{cost})", if *success { "solved" } else { "failed" })
            }
            Event::EpisodeFinished { steps, failure: Some(why), .. } => format!("  episode failed after {steps} steps: {why}"),
            Event::EpisodeNotScored { reason, .. } => format!("  episode not scored: {reason}"),
            Event::CandidateScored { iteration, candidate, p_succ, p_stepacc, mu } => {
                format!("  {}: p_succ {p_succ:.2}  p_stepacc {p_stepacc:.2}  μ {mu:.3}", proposal_name(*iteration, *candidate))
            }
            Event::LibraryAdopted { iteration, candidate, version, library, by_person, unscored, .. } => {
                let names: Vec<&str> = library.actions.iter().map(|a| a.name.as_str()).collect();
                let whose = if by_person.is_some() { ", a person's edit" } else { "" };
                let unscored = if *unscored { ", not scored" } else { "" };
                format!("  adopted v{version} ({}{whose}{unscored}): {}", proposal_name(*iteration, *candidate), names.join(", "))
            }
            Event::LibraryKept { version, mu, proposals, .. } => format!("  {}", kept_sentence(*version, *mu, proposals)),
            Event::ErrorCaseSelected { function, info, .. } if function.is_empty() => format!("  error case (a basic action): {info}"),
            Event::ErrorCaseSelected { function, info, .. } => format!("  error case: {function}: {info}"),
            Event::ProposalDiscarded { iteration, candidate, reason, .. } => format!("  {} discarded: {reason}", proposal_name(*iteration, *candidate)),
            Event::ReviewRequested { review, request } if request.edit_error.is_some() => {
                let name = proposal_name(request.iteration, request.candidate);
                format!("  review waiting: the edit of {name} ({}) was refused ({})", request.kind, request.edit_error.as_deref().unwrap_or(""))
            }
            Event::ReviewRequested { request, .. } => {
                let failed = match &request.failed_check {
                    Some(f) => format!(", {}: edit it into shape or reject it", f.failed.short()),
                    None => String::new(),
                };
                format!("  review waiting: {} ({}{failed})", proposal_name(request.iteration, request.candidate), request.kind)
            }
            Event::ReviewTimedOut { review, waited_secs, outcome } => {
                let name = review_names.get(review).map(|n| format!(" of {n}")).unwrap_or_default();
                format!("  review{name}: nobody answered in {waited_secs} s; {outcome}")
            }
            Event::ReviewDecided { review, decision, reviewer } => {
                let name = review_names.get(review).map(|n| format!(" of {n}")).unwrap_or_default();
                format!("  review{name}: {reviewer} {}.", decision.sentence())
            }
            Event::LibraryGiven { source, library } => {
                let names: Vec<&str> = library.actions.iter().map(|a| a.name.as_str()).collect();
                format!("  library given from {source}: {}", names.join(", "))
            }
            Event::LearningConverged { iteration } => format!("  no error case left after iteration {iteration}"),
            Event::Notice { message } => format!("  note: {message}"),
            Event::ModelCallFailed { call, error, .. } => format!("  model call{} failed: {error}", call_name(call)),
            Event::ModelCallRetried { call, attempt, reason, delay_ms } => {
                format!("  model call{} asked again in {:.1} s (attempt {attempt} failed: {reason})", call_name(call), *delay_ms as f64 / 1000.0)
            }
            Event::RunFailed { error } => format!("run stopped: {error}"),
            Event::BudgetSet { budget } => format!("budget: {}", budget.summary()),
            Event::RunForked { parent_run_id, iteration, .. } => format!("forked from {parent_run_id} at iteration {iteration}"),
            _ => continue,
        };
        status.println(&line);
    }
    status.finish();
}

/// Who answers reviews in a headless run: the person at this terminal if there is one; in
/// every case also anyone attached with `learnact show --follow DIR --review`.
fn reviewer_for(mode: ReviewMode, dir: &RunDir, json: bool, status: &StatusLine) -> Arc<dyn Reviewer> {
    if mode == ReviewMode::Auto {
        return Arc::new(AutoReviewer);
    }
    let attach = format!("learnact show --follow {} --review", dir.path.display());
    if std::io::stdin().is_terminal() && !json {
        super::output::note(format_args!("Reviews are asked here; they can also be answered from another terminal with `{attach}`."));
        Arc::new(super::console_review::ConsoleReviewer::new(status.clone()))
    } else {
        super::output::note(format_args!("No terminal to ask on: reviews wait in the run directory; answer them with `{attach}`."));
        Arc::new(DetachedReviewer)
    }
}

fn report(results: &Results, dir: &RunDir, json: bool) -> std::io::Result<()> {
    if json {
        return Ok(());
    }
    output::line(results_markdown(results))?;
    output::line(format_args!("Run directory: {}", dir.path.display()))
}

/// Runs to the end without the UI, printing progress and then the results table.
pub(super) fn run_headless(settings: RunSettings, dir: RunDir, file: FileConfig, replay: bool, json: bool) -> Result<()> {
    let status = StatusLine::on_stderr(!json);
    let reviewer = reviewer_for(settings.review, &dir, json, &status);
    let (tx, rx) = unbounded_channel();
    let (gone_tx, gone_rx) = oneshot::channel();
    let rt = session::runtime()?;
    let results = rt.block_on(async {
        let printer = tokio::spawn(print_progress(rx, json, status, gone_tx));
        // Nobody reads the events any more: the run stops (resumable), quietly, as a
        // command whose pipe closed does.
        let out = tokio::select! {
            out = execute(Launch { settings, dir: dir.clone(), file, reviewer, replay, watchers: vec![tx] }) => out,
            Ok(()) = gone_rx => return None,
        };
        let _ = printer.await;
        Some(out)
    });
    rt.shutdown_background();
    let Some(results) = results else { return Err(std::io::Error::from(std::io::ErrorKind::BrokenPipe).into()) };
    let results = results.map_err(|e| failed(e, &dir))?;
    report(&results, &dir, json)?;
    Ok(())
}

fn failed(e: anyhow::Error, dir: &RunDir) -> anyhow::Error {
    if let Some(EngineError::BudgetReached { limit, .. }) = e.downcast_ref::<EngineError>() {
        let d = dir.path.display();
        return BudgetStop(format!("the run in {d} stopped: {e}: `learnact resume {d} {} N`", limit.flag())).into();
    }
    e.context(format!("the run in {} stopped; continue it with `learnact resume {}`", dir.path.display(), dir.path.display()))
}

pub fn train(args: &TrainArgs) -> Result<()> {
    let file = models::load_config(&args.models)?;
    // A run on a domain of one's own is named after the domain file.
    let label = match &args.data.domain {
        Some(d) => d.file_stem().map(|s| s.to_string_lossy().to_string()).unwrap_or_else(|| args.env.clone()),
        None => args.env.clone(),
    };
    let path = args.run_dir.clone().unwrap_or_else(|| PathBuf::from("runs").join(new_run_id(&label, args.method.name())));
    if path.join("events.jsonl").exists() {
        bail!("{} already holds a run; use `learnact resume {}` or another --run-dir", path.display(), path.display());
    }
    let settings = session::settings(&args.request(&file)?, &file, &path)?;
    let dir = RunDir::create(&path)?;
    if wants_tui(args.headless, args.json) {
        let view = super::ui::LiveView { models: &args.models, replay: false, in_process: args.in_process, ui: args.ui.options() };
        return super::ui::live_in_tui(settings, dir, file, view);
    }
    run_headless(settings, dir, file, false, args.json)
}

#[derive(Debug, Clone, clap::Args)]
pub struct ResumeArgs {
    /// The run directory.
    pub dir: PathBuf,
    /// Answer every model call from the run's cache, with no network.
    #[arg(long)]
    pub replay: bool,
    /// Run without the terminal UI (the default when stdin or stdout is not a terminal).
    #[arg(long)]
    pub headless: bool,
    /// As `train --in-process`.
    #[arg(long, hide = true)]
    pub in_process: bool,
    /// Headless output as JSON lines (one event per line) on stdout.
    #[arg(long)]
    pub json: bool,
    /// A configuration file instead of the default one.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// A new budget; limits not given stay as the run had them.
    #[command(flatten)]
    pub budget: BudgetArgs,
    #[command(flatten)]
    pub ui: super::ui::UiArgs,
}

/// Continues a run where it stopped, in the UI on a terminal like `train`, else headless.
pub fn resume(args: &ResumeArgs) -> Result<()> {
    let dir = RunDir::open(&args.dir)?;
    let mut settings: RunSettings = dir.read_config()?;
    settings.budget = args.budget.budget().over(&settings.budget);
    let file = FileConfig::load(args.config.as_deref(), &|k| std::env::var(k).ok())?;
    if wants_tui(args.headless, args.json) {
        // A finished run has nothing left to do: open it as `show` would.
        // Results with problems not scored are a stopped run's, to be resumed.
        if dir.read_results().is_some_and(|r| r.is_complete()) {
            let show = super::ui::ShowArgs { dir: dir.path.clone(), follow: false, review: false, reviewer_name: None, ui: args.ui.clone() };
            return super::ui::show(&show);
        }
        let models = ModelArgs { config: args.config.clone(), ..Default::default() };
        let view = super::ui::LiveView { models: &models, replay: args.replay, in_process: args.in_process, ui: args.ui.options() };
        return super::ui::live_in_tui(settings, dir, file, view);
    }
    run_headless(settings, dir, file, args.replay, args.json)
}

/// The UI runs when neither flag asks otherwise and both ends of the terminal are one.
pub(super) fn wants_tui(headless: bool, json: bool) -> bool {
    !headless && !json && std::io::stdout().is_terminal() && std::io::stdin().is_terminal()
}

/// The last library a run adopted (empty for methods that learn none).
pub fn final_library(dir: &RunDir) -> Result<Library> {
    Ok(dir.final_library()?)
}

#[derive(Debug, Clone, clap::Args)]
pub struct EvalArgs {
    /// A run directory; or, with --env, a library: a file that `learnact export` wrote (maybe
    /// edited: actions.py, actions.json) or a folder holding one.
    pub dir: PathBuf,
    /// Test problems, comma-separated (default: the run's test split, or the environment's).
    #[arg(long, value_delimiter = ',')]
    pub problems: Option<Vec<String>>,
    /// The library to test instead of the run's own: another run directory, or a library file
    /// or folder (a person's edited export, for one).
    #[arg(long, value_name = "SOURCE")]
    pub library: Option<PathBuf>,
    /// The environment to test on, when DIR is a library rather than a run.
    #[arg(long)]
    pub env: Option<String>,
    /// Step limit of the test episodes (default: the run's, else 30).
    #[arg(long)]
    pub max_steps: Option<u32>,
    /// Where the new run goes (default: runs/<time>-<env>-eval).
    #[arg(long)]
    pub run_dir: Option<PathBuf>,
    /// The agent (and learner) models; with --model or --library, eval is a run of its own.
    #[command(flatten)]
    pub models: ModelArgs,
    #[command(flatten)]
    pub help: HelpArgs,
    #[arg(long)]
    pub json: bool,
}

/// Runs the test stage again with the run's learned library (model calls come from the cache
/// where they were made before) and prints the table. With another agent model (`--model`),
/// another library (`--library`), or a library for an environment (`DIR` a library file with
/// `--env`), it is a run of its own instead: a run directory that tests the library with the
/// agent, whose results name both.
pub fn eval(args: &EvalArgs) -> Result<()> {
    let is_run = args.dir.join("events.jsonl").exists();
    if !is_run || args.models.model.is_some() || args.models.learner_model.is_some() || args.library.is_some() || args.env.is_some() {
        return eval_as_run(args, is_run);
    }
    let dir = RunDir::open(&args.dir)?;
    let mut settings: RunSettings = dir.read_config()?;
    if let Some(p) = &args.problems {
        settings.test = p.clone();
    }
    if let Some(m) = args.max_steps {
        settings.test_max_steps = m.max(1);
    }
    args.help.apply(&mut settings);
    let library = final_library(&dir)?;
    let file = models::load_config(&args.models)?;
    let rt = session::runtime()?;
    let results = rt.block_on(async {
        let cache = Arc::new(Mutex::new(ModelCache::open(&dir.cache_path())?));
        let (agent, learner, notices) = session::build_models(&settings, &file, cache, false).await?;
        for notice in notices {
            super::output::note(notice);
        }
        let ctx = Context::new(settings, Arc::new(agent), Arc::new(learner), Arc::new(Emitter::detached()), Arc::new(AutoReviewer), RuntimeConfig::default())?;
        Ok::<_, anyhow::Error>(learn::test(&ctx, &library).await?)
    })?;
    if args.json {
        output::line(serde_json::to_string_pretty(&results)?)?;
    } else {
        output::line(results_markdown(&results))?;
    }
    Ok(())
}

/// A library given to a command (`eval`, `mcp`) from `source` (a run directory, a library file
/// or a folder of one, as `given::load` reads them), the settings of the run whose conditions
/// it is used under (`source_run`, else the library's own run's, if it came from one), and the
/// environment: `env` when given (which must be that run's), else the run's. `named` is what
/// the sentences call the source.
pub(super) fn given_library(
    source: &std::path::Path,
    source_run: Option<RunSettings>,
    env: Option<&String>,
    named: &std::path::Path,
) -> Result<(LoadedLibrary, Option<RunSettings>, String)> {
    let loaded: LoadedLibrary = given::load(source).map_err(anyhow::Error::msg)?;
    let base = source_run.or_else(|| loaded.run.clone());
    let env = match (env, &base) {
        (Some(e), Some(b)) if e != &b.env => bail!("the run in {} is on {}, not {e}", named.display(), b.env),
        (Some(e), _) => e.clone(),
        (None, Some(b)) => b.env.clone(),
        (None, None) => bail!("{} is not a run directory: say which environment to use its library on with --env", named.display()),
    };
    Ok((loaded, base, env))
}

/// `eval` as a run of its own: the library (the run's, `--library`, or `DIR` itself) tested
/// with the chosen agent on the run's (or the environment's) test problems.
fn eval_as_run(args: &EvalArgs, is_run: bool) -> Result<()> {
    let file = models::load_config(&args.models)?;
    let (agent, learner) = models::choices(&args.models, &file)?;
    let source_run: Option<RunSettings> = if is_run { Some(RunDir::open(&args.dir)?.read_config()?) } else { None };
    let (loaded, base, env) = given_library(args.library.as_deref().unwrap_or(&args.dir), source_run, args.env.as_ref(), &args.dir)?;
    let path = args.run_dir.clone().unwrap_or_else(|| PathBuf::from("runs").join(new_run_id(&env, "eval")));
    if path.join("events.jsonl").exists() {
        bail!("{} already holds a run; use `learnact resume {}` or another --run-dir", path.display(), path.display());
    }
    let run_id = path.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_else(|| new_run_id(&env, "eval"));
    let mut settings = match base {
        Some(mut s) => {
            // The run's problems and harness; a role keeps the run's model unless a flag names one.
            s.run_id = run_id;
            if args.models.model.is_some() {
                s.agent = agent;
            }
            if args.models.model.is_some() || args.models.learner_model.is_some() {
                s.learner = learner;
            }
            s.fork = None;
            s.review = ReviewMode::Auto;
            s.review_rules.clear();
            s.budget = Budget::default();
            s
        }
        None => {
            let request = RunRequest { test: args.problems.clone(), ..RunRequest::new(env.clone(), Method::Learnact, agent, learner) };
            session::settings(&request, &file, &path)?
        }
    };
    if let Some(p) = &args.problems {
        settings.test = p.clone();
    }
    if let Some(m) = args.max_steps {
        settings.test_max_steps = m.max(1);
    }
    if let Some(u) = args.models.usage_example {
        settings.usage_example = u;
    }
    args.help.apply(&mut settings);
    let dir = RunDir::create(&path)?;
    settings.given_library = Some(given::store(&dir, &loaded).map_err(anyhow::Error::msg)?);
    run_headless(settings, dir, file, false, args.json)
}

/// Runs the engine of `args.dir` to its end, as a headless run with nobody to ask: its reviews
/// wait in the run directory for a viewer (the UI that started it, or `attach`).
pub fn engine(args: &super::detach::EngineArgs) -> Result<()> {
    // A session of its own: the terminal's hangup is not sent here. (Fails only for a process
    // group leader, which a freshly spawned child is not.)
    let _ = rustix::process::setsid();
    let dir = RunDir::open(&args.dir)?;
    let settings: RunSettings = dir.read_config()?;
    let file = models::load_config(&ModelArgs {
        config: args.config.clone(),
        max_concurrent: args.max_concurrent,
        request_order: args.request_order.clone(),
        ..Default::default()
    })?;
    run_headless(settings, dir, file, args.replay, false)
}
