//! Starting a run: the engine's entry point. A caller (the command line, the home screen,
//! `bench`) describes the run it wants as a plain [`RunRequest`], turns it into
//! [`RunSettings`] with [`settings`], and runs it with [`execute`]; `resume` passes the settings
//! it read back. Models are built here from the stored choices, so a resumed run gets the same
//! ones, and [`runtime`] is the one Tokio runtime every caller blocks on.

use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use anyhow::{bail, Context as _, Result};
use tokio::sync::mpsc::UnboundedSender;

use crate::agent::UsageExample;
use crate::env::alfworld::TaskType;
use crate::env::problem_set::{self, ProblemSet, SplitFile};
use crate::env::{catalog, Dialect};
use crate::llm::budget::{Budget, Ledger};
use crate::llm::cache::ModelCache;
use crate::llm::config::{default_price, resolve, FileConfig, ModelSettings};
use crate::llm::limits::shared_gate;
use crate::llm::model_id::Provider;
use crate::llm::openai::{ClientConfig, OpenAiClient};
use crate::llm::provider::{Backend, Model};
use crate::llm::secret::ApiKey;
use crate::python::runtime::RuntimeConfig;
use crate::run::events::{Event, EventRecord, Results};
use crate::run::liveness;
use crate::run::store::{new_run_id, EventLog, RunDir};

use super::context::{earlier_retries, earlier_spend};
use super::emitter::Emitter;
use super::fork::ForkStart;
use super::review::{ReviewMode, Reviewer};
use super::review_rules::{parse_duration, OnTimeout, ReviewConfig};
use super::settings::{Ablation, ForkOrigin, HelpChoice, Method, ModelChoice, Preset, RunSettings};
use super::Context;

/// A new run as its caller asks for it. `None` leaves a value to the preset (or, for the
/// review timeout, to the configuration file).
#[derive(Debug, Clone)]
pub struct RunRequest {
    /// A built-in environment, or with [`ProblemSource::problems`] the one whose texts the
    /// folder's problems use.
    pub env: String,
    pub method: Method,
    pub agent: ModelChoice,
    pub learner: ModelChoice,
    pub review: ReviewMode,
    /// K: samples per creation and learning step (at least 1).
    pub samples: Option<u32>,
    pub iterations: Option<u32>,
    pub seed: u64,
    pub preset: Preset,
    pub dialect: Option<Dialect>,
    pub source: ProblemSource,
    /// Training and test problems by name (default: the environment's split).
    pub train: Option<Vec<String>>,
    pub test: Option<Vec<String>>,
    /// Step limit of the test episodes.
    pub max_steps: Option<u32>,
    pub review_timeout_secs: Option<u64>,
    pub on_timeout: Option<OnTimeout>,
    /// Simulated latency of the scripted model.
    pub scripted_latency_ms: u64,
    /// Beneath it, the configuration file's budget.
    pub budget: Budget,
    /// The part of LearnAct to leave out (the paper's ablations; LearnAct only).
    pub ablation: Option<Ablation>,
    /// Where the agent prompt shows the library's usage example (default: the preset's).
    pub usage_example: Option<UsageExample>,
    /// The agent's help switches (default: the preset's).
    pub help: HelpChoice,
}

impl RunRequest {
    /// A run of `method` on `env` with every other choice at its default.
    pub fn new(env: impl Into<String>, method: Method, agent: ModelChoice, learner: ModelChoice) -> RunRequest {
        RunRequest {
            env: env.into(),
            method,
            agent,
            learner,
            review: ReviewMode::UNATTENDED,
            samples: None,
            iterations: None,
            seed: 0,
            preset: Preset::Improved,
            dialect: None,
            source: ProblemSource::default(),
            train: None,
            test: None,
            max_steps: None,
            review_timeout_secs: None,
            on_timeout: None,
            scripted_latency_ms: 0,
            budget: Budget::default(),
            ablation: None,
            usage_example: None,
            help: HelpChoice::default(),
        }
    }
}

/// Where a run's problems come from when they are not a shipped environment's own.
#[derive(Debug, Clone, Default)]
pub struct ProblemSource {
    /// A folder of PDDL problem files, or of real ALFWorld games found below it.
    pub problems: Option<PathBuf>,
    /// Any STRIPS domain, with `problems`.
    pub domain: Option<PathBuf>,
    /// A split file, or `paper` for the original code's training problems.
    pub split: Option<String>,
}

/// The one way every caller builds the runtime the engine runs on.
pub fn runtime() -> std::io::Result<tokio::runtime::Runtime> {
    tokio::runtime::Builder::new_multi_thread().enable_all().build()
}

/// The problems a run may use: all names in order, the default training split, and the set
/// read from a folder (if any).
pub struct Problems {
    pub env: String,
    pub all: Vec<String>,
    pub default_train: Vec<String>,
    pub set: Option<ProblemSet>,
}

/// Without --train, the first three problems of a folder train (as the paper's M = 3).
const DEFAULT_TRAIN: usize = 3;

fn unknown_env(name: &str) -> anyhow::Error {
    let names: Vec<&str> = catalog::builtin().iter().map(|e| e.config.name.as_str()).collect();
    anyhow::anyhow!("unknown environment '{name}'; known environments: {}", names.join(", "))
}

/// Reads the problems an `--env`/`--domain`/`--problems` choice names.
pub fn problems_from(env: &str, data: &ProblemSource) -> Result<Problems> {
    let from_set = |env: String, set: ProblemSet| {
        let all = set.names();
        let default_train = all.iter().take(DEFAULT_TRAIN).cloned().collect();
        Problems { env, all, default_train, set: Some(set) }
    };
    match (&data.problems, &data.domain) {
        (None, Some(_)) => bail!("--domain FILE needs --problems DIR, the folder of its problem files"),
        (Some(dir), Some(domain)) => {
            let (set, d) = problem_set::scan_pddl(dir, Some(domain), None)?;
            Ok(from_set(d.name, set))
        }
        (Some(dir), None) => {
            let b = catalog::find(env).ok_or_else(|| unknown_env(env))?;
            let set = if b.is_household() {
                let only = env.strip_prefix("alfworld-").and_then(TaskType::from_id);
                problem_set::scan_household(dir, only)?
            } else if b.kind == catalog::EnvKind::McpTools {
                problem_set::scan_tasks(dir, b)?
            } else {
                problem_set::scan_pddl(dir, None, Some(b))?.0
            };
            Ok(from_set(env.to_string(), set))
        }
        (None, None) => {
            let b = catalog::find(env).ok_or_else(|| unknown_env(env))?;
            Ok(Problems { env: env.to_string(), all: b.problems.iter().map(|(n, _)| n.clone()).collect(), default_train: b.config.train.clone(), set: None })
        }
    }
}

/// The training and test problems from --split, --train and --test; `None` for a test list
/// means the preset's default (the rest, or all problems).
fn split_from(
    problems: &Problems,
    data: &ProblemSource,
    train: Option<&Vec<String>>,
    test: Option<&Vec<String>>,
) -> Result<(Vec<String>, Option<Vec<String>>)> {
    let (train, test) = match data.split.as_deref() {
        Some(_) if train.is_some() || test.is_some() => bail!("give --split or --train/--test, not both"),
        Some("paper") => {
            let Some(set) = &problems.set else {
                bail!(
                    "--split paper needs --problems DIR with the paper's problem files (AgentBoard's folder for {}, or ALFWorld's valid_unseen games)",
                    problems.env
                );
            };
            (problem_set::paper_training(&problems.env, set).map_err(anyhow::Error::msg)?, None)
        }
        Some(file) => {
            let split = SplitFile::read(Path::new(file)).map_err(anyhow::Error::msg)?;
            (split.train, split.test)
        }
        None => (train.cloned().unwrap_or_else(|| problems.default_train.clone()), test.cloned()),
    };
    let label = match &problems.set {
        Some(set) => format!("the folder {}", set.dir.display()),
        None => format!("environment '{}'", problems.env),
    };
    // A shipped environment's problems may also be named by their 1-based number.
    let resolve = |list: Vec<String>| -> Vec<String> {
        if problems.set.is_some() {
            return list;
        }
        let b = catalog::find(&problems.env);
        list.into_iter().map(|p| b.and_then(|b| b.problem(&p)).map(|(n, _)| n.clone()).unwrap_or(p)).collect()
    };
    let train = resolve(train);
    problem_set::check_names("the training problems", &train, &problems.all, &label).map_err(anyhow::Error::msg)?;
    let test = test.map(resolve);
    if let Some(t) = &test {
        problem_set::check_names("the test problems", t, &problems.all, &label).map_err(anyhow::Error::msg)?;
    }
    Ok((train, test))
}

/// The settings of a new run in `dir`: the request checked against its problems, with the
/// configuration file's review policy and budget beneath it.
pub fn settings(request: &RunRequest, file: &FileConfig, dir: &Path) -> Result<RunSettings> {
    let problems = problems_from(&request.env, &request.source)?;
    let (train, test) = split_from(&problems, &request.source, request.train.as_ref(), request.test.as_ref())?;
    let run_id = dir.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_else(|| new_run_id(&problems.env, request.method.name()));
    let mut s = RunSettings::new(run_id, &problems.env, request.method, request.preset, train, &problems.all);
    if let Some(test) = test {
        s.test = test;
    }
    if s.test.is_empty() {
        bail!(
            "no problem is left to test on: {} problems, {} of them training; give --test (or --split FILE), or add problems",
            problems.all.len(),
            s.train.len()
        );
    }
    s.problem_set = problems.set;
    s.agent = request.agent.clone();
    s.learner = request.learner.clone();
    s.review = request.review;
    s.seed = request.seed;
    s.samples = request.samples.unwrap_or(s.samples);
    if s.samples == 0 {
        bail!("--samples must be at least 1");
    }
    s.iterations = request.iterations.unwrap_or(s.iterations);
    if let Some(a) = request.ablation {
        if request.method != Method::Learnact {
            bail!("the ablation {a} is a variant of LearnAct, not of {}", request.method);
        }
        match a {
            Ablation::SamplingOnly => s.iterations = 0,
            Ablation::NoSampling => s.samples = 1,
            _ => {}
        }
        s.ablation = Some(a);
    }
    if let Some(d) = request.dialect {
        s.dialect = d;
    }
    if let Some(u) = request.usage_example {
        s.usage_example = u;
    }
    request.help.apply(&mut s);
    if let Some(m) = request.max_steps {
        s.test_max_steps = m.max(1);
        if request.preset == Preset::Improved {
            s.learn_max_steps = s.test_max_steps;
        }
    }
    s.scripted_latency_ms = request.scripted_latency_ms;
    let policy = ReviewConfig::from_value(file.review.as_ref()).map_err(anyhow::Error::msg)?;
    s.review_rules = policy.rules;
    s.review_timeout_secs = match (request.review_timeout_secs, &policy.timeout) {
        (Some(secs), _) => Some(secs),
        (None, Some(text)) => Some(parse_review_timeout(text).map_err(anyhow::Error::msg)?),
        (None, None) => None,
    };
    s.on_timeout = request.on_timeout.or(policy.on_timeout).unwrap_or_default();
    s.budget = request.budget.over(&file.budget);
    Ok(s)
}

/// A review timeout in whole seconds (at least one).
pub fn parse_review_timeout(text: &str) -> Result<u64, String> {
    parse_duration(text).map(|d| d.as_secs().max(1))
}

/// Everything a run needs besides its settings.
pub struct Launch {
    pub settings: RunSettings,
    pub dir: RunDir,
    pub file: FileConfig,
    pub reviewer: Arc<dyn Reviewer>,
    pub replay: bool,
    pub watchers: Vec<UnboundedSender<EventRecord>>,
}

/// Opens the run's cache and log, then runs the engine to the end (a finished run returns its
/// results at once).
pub async fn execute(launch: Launch) -> Result<Results> {
    let Launch { settings, dir, file, reviewer, replay, watchers } = launch;
    // Held to the end: `learnact runs` reads it as "live", and a second engine is refused.
    let _lock = liveness::hold(&dir.path)?;
    // A resumed run, finished or not, must be on the files it started with.
    if let Some(set) = &settings.problem_set {
        set.verify()?;
    }
    dir.write_config(&settings)?;
    let cache = Arc::new(Mutex::new(ModelCache::open(&dir.cache_path()).with_context(|| format!("cannot open the model cache in {}", dir.path.display()))?));
    let (agent, learner, notices) = build_models(&settings, &file, cache, replay).await?;
    let (log, contents) = EventLog::open(&dir.events_path())?;
    let earlier = contents.records;
    let finished = earlier.iter().rev().find_map(|r| match &r.event {
        Event::RunFinished { results } => Some(results.clone()),
        _ => None,
    });
    // A fork's first process finds only its parent's events and the fork point: not a resume.
    let fresh_fork = matches!(earlier.last().map(|r| &r.event), Some(Event::RunForked { .. }));
    let resumed_from = (!earlier.is_empty() && !fresh_fork).then(|| log.next_seq());
    let spent = earlier_spend(&earlier);
    let retried = earlier_retries(&earlier);
    let fork = match &settings.fork {
        Some(origin) => Some(fork_start(&dir, origin, &earlier, &settings.train)?),
        None => None,
    };
    let emitter = Arc::new(Emitter::with_log(log, earlier));
    for w in watchers {
        emitter.watch(w);
    }
    if let Some(results) = finished {
        return Ok(results);
    }
    let mut ctx = Context::new(settings, Arc::new(agent), Arc::new(learner), emitter.clone(), reviewer, RuntimeConfig::default())?;
    ctx.run_dir = Some(dir);
    ctx.ledger = Ledger::new(ctx.settings.budget, spent);
    ctx.count_earlier_retries(retried);
    ctx.fork = fork;
    if let Some(from_seq) = resumed_from {
        ctx.emit(Event::RunResumed { from_seq })?;
    }
    ctx.notices = notices;
    Ok(super::run(&ctx).await?)
}

/// The state a fork starts from, rebuilt from the parent's events at the head of its log.
fn fork_start(dir: &RunDir, origin: &ForkOrigin, earlier: &[EventRecord], train: &[String]) -> Result<ForkStart> {
    let parents = earlier.iter().rposition(|r| matches!(r.event, Event::RunForked { .. })).unwrap_or(earlier.len());
    let code = match &origin.library {
        Some(file) => {
            let path = dir.path.join(file);
            Some(std::fs::read_to_string(&path).with_context(|| format!("cannot read the fork's library {}", path.display()))?)
        }
        None => None,
    };
    Ok(super::fork::start(&earlier[..parents], origin.iteration, train, code)?)
}

fn env_var(k: &str) -> Option<String> {
    std::env::var(k).ok()
}

/// The agent and the learner of a run, each with its endpoint's limits settled: an endpoint
/// whose figure nobody gave is asked how many requests it serves at once (`llm::slots`; not in
/// replay, which sends nothing), and the notices say what was found.
pub async fn build_models(settings: &RunSettings, file: &FileConfig, cache: Arc<Mutex<ModelCache>>, replay: bool) -> Result<(Model, Model, Vec<String>)> {
    let mut notices = Vec::new();
    let (agent_file, agent_notice) = settled_limits(&settings.agent, file, replay).await?;
    let (learner_file, learner_notice) = settled_limits(&settings.learner, file, replay).await?;
    notices.extend(agent_notice);
    // One endpoint for both roles: one notice.
    notices.extend(learner_notice.filter(|n| !notices.contains(n)));
    let agent = build_model(&settings.agent, &agent_file, settings.seed, settings.scripted_latency_ms, cache.clone(), replay)?;
    let learner = build_model(&settings.learner, &learner_file, settings.seed.wrapping_add(1), settings.scripted_latency_ms, cache, replay)?;
    Ok((agent, learner, notices))
}

/// `file` with the limits of `choice`'s endpoint settled by asking the server, when nobody gave
/// a figure (and the notice that says what was found).
async fn settled_limits(choice: &ModelChoice, file: &FileConfig, replay: bool) -> Result<(FileConfig, Option<String>)> {
    let flags = ModelSettings { model: Some(choice.model.clone()), base_url: choice.base_url.clone(), ..Default::default() };
    let resolved = resolve(&flags, &ModelSettings::default(), file, &env_var).with_context(|| format!("model '{}'", choice.model))?;
    let (base_url, provider) = match (&resolved.base_url, resolved.id.provider) {
        (Some(url), p) if p != Provider::Scripted && file.limits.auto && !replay => (url.clone(), p),
        _ => return Ok((file.clone(), None)),
    };
    let found = crate::llm::slots::probe(&base_url, resolved.api_key.as_ref().map(ApiKey::expose), provider).await;
    let (limits, notice) = crate::llm::slots::settle(file.limits, &base_url, &found);
    Ok((FileConfig { limits, ..file.clone() }, Some(notice)))
}

/// Builds a model for a stored choice, with the run's cache in front.
pub fn build_model(choice: &ModelChoice, file: &FileConfig, seed: u64, latency_ms: u64, cache: Arc<Mutex<ModelCache>>, replay: bool) -> Result<Model> {
    let flags = ModelSettings { model: Some(choice.model.clone()), base_url: choice.base_url.clone(), ..Default::default() };
    let resolved = resolve(&flags, &ModelSettings::default(), file, &env_var).with_context(|| format!("model '{}'", choice.model))?;
    let model = if resolved.id.provider == Provider::Scripted {
        Model::scripted(seed, Duration::from_millis(latency_ms))
    } else {
        let base_url = resolved.base_url.clone().context("no server address for this model")?;
        let mut config = ClientConfig::new(base_url.clone(), resolved.id.model.clone());
        config.api_key = resolved.api_key.clone();
        let gate = shared_gate(&base_url, resolved.api_key.as_ref().map(ApiKey::expose), file.limits);
        config.azure_api_version = (resolved.id.provider == Provider::Azure).then(|| resolved.api_version.clone()).flatten();
        config.max_concurrent = file.limits.max_concurrent.max(1);
        config.reasoning_allowance = choice.reasoning_allowance.unwrap_or(crate::llm::openai::DEFAULT_REASONING_ALLOWANCE);
        let client = OpenAiClient::new(config)?;
        let label = resolved.label();
        let price = file.prices.get(&label).copied().or_else(|| default_price(&label));
        Model::new(label, Backend::Http(client), gate, price)
    };
    Ok(model.with_cache(cache, replay))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_agent_and_a_learner_on_one_key_share_their_limits() {
        let file = FileConfig::parse(
            "[limits]\nmax_concurrent = 2\nrequests_per_minute = 7\n[providers.vllm]\nbase_url = \"http://shared-limits-test:8000/v1\"\n",
            "config.toml",
        )
        .unwrap();
        let dir = tempfile::tempdir().unwrap();
        let cache = Arc::new(Mutex::new(ModelCache::open(&dir.path().join("cache.jsonl")).unwrap()));
        let agent = ModelChoice { model: "vllm/m".into(), ..ModelChoice::scripted() };
        let learner = ModelChoice { model: "vllm/other".into(), ..ModelChoice::scripted() };
        let a = build_model(&agent, &file, 0, 0, cache.clone(), false).unwrap();
        let b = build_model(&learner, &file, 0, 0, cache.clone(), false).unwrap();
        assert!(Arc::ptr_eq(a.gate(), b.gate()), "two roles on one endpoint and key get one gate");
        let elsewhere = ModelChoice { model: "vllm/m".into(), base_url: Some("http://shared-limits-test:9000/v1".into()), ..ModelChoice::scripted() };
        let c = build_model(&elsewhere, &file, 0, 0, cache, false).unwrap();
        assert!(!Arc::ptr_eq(a.gate(), c.gate()));
    }
}
