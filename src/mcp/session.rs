//! One client's connection: the run directory it is recorded in (method `mcp`, the client's
//! name as the agent), the episode it plays, and each of its calls as the engine records an
//! episode's steps, so that `runs`, `show --follow`, `compare` and transcripts read it as any run.

use std::path::PathBuf;
use std::sync::{Arc, Weak};

use parking_lot::Mutex;
use std::time::Duration;

use serde::Serialize;

use crate::env::{Call, Value};
use crate::learn::context::stable_id;
use crate::learn::emitter::Emitter;
use crate::learn::episode::{failed_inside, recorded_substeps};
use crate::learn::review::AutoReviewer;
use crate::learn::settings::RunSettings;
use crate::learn::{run_started, summarize, Context};
use crate::llm::provider::Model;
use crate::python::runtime::{ActionKind, ActionRuntime, RuntimeConfig};
use crate::run::events::{Event, Library, ProblemResult, Stage, SubStep};
use crate::run::liveness::{self, EngineLock};
use crate::run::store::{new_run_id, EventLog, RunDir};

/// What every connection of one server shares.
pub struct Served {
    /// The settings each connection's run starts from (its id and client are its own).
    pub settings: RunSettings,
    pub library: Library,
    /// Where the library came from, as results name it (`run ID`, a file).
    pub library_source: String,
    /// Where the connections' runs are written.
    pub root: PathBuf,
    /// The connections, so that stopping the server closes their runs.
    open: Mutex<Vec<Weak<Mutex<Option<Connection>>>>>,
}

/// A connection's place: empty until its client's `initialize` opens the run.
pub type Slot = Arc<Mutex<Option<Connection>>>;

impl Served {
    pub fn new(settings: RunSettings, library: Library, library_source: String, root: PathBuf) -> Served {
        Served { settings, library, library_source, root, open: Mutex::new(Vec::new()) }
    }

    /// A new connection's slot, known to the server until the connection ends.
    pub fn slot(&self) -> Slot {
        let slot: Slot = Arc::new(Mutex::new(None));
        let mut open = self.open.lock();
        open.retain(|w| w.strong_count() > 0);
        open.push(Arc::downgrade(&slot));
        slot
    }

    /// Closes the run of every connection still open (the server is stopping).
    pub fn close_all(&self) {
        for slot in self.open.lock().iter().filter_map(Weak::upgrade) {
            if let Some(c) = slot.lock().as_mut() {
                c.close();
            }
        }
    }
}

/// What a call did, for the client: as text and as structured content.
#[derive(Debug, Clone, Serialize)]
pub struct StepReply {
    pub problem: String,
    pub action: String,
    pub observation: String,
    pub valid: bool,
    pub done: bool,
    pub progress: f64,
    pub steps: u32,
    pub max_steps: u32,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub substeps: Vec<SubStep>,
    /// The Python error or sandbox failure of a learned call: the call is a tool error.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
}

impl StepReply {
    pub fn text(&self) -> String {
        let yes = |b: bool| if b { "yes" } else { "no" };
        let mut text = format!(
            "Observation: {}\nValid: {}\nDone: {}\nProgress: {:.2}\nSteps: {} of {}",
            self.observation,
            yes(self.valid),
            yes(self.done),
            self.progress,
            self.steps,
            self.max_steps
        );
        if let Some(e) = &self.error {
            text.push_str(&format!("\nError: {e}"));
        }
        text
    }
}

struct Episode {
    id: u64,
    problem: String,
    steps: u32,
    valid_steps: u32,
    progress: f64,
    success: bool,
    finished: bool,
    runtime: ActionRuntime,
}

/// A connection's run and its episode.
pub struct Connection {
    ctx: Context,
    dir: RunDir,
    library: Library,
    episodes: u64,
    episode: Option<Episode>,
    results: Vec<ProblemResult>,
    closed: bool,
    _lock: EngineLock,
}

fn sentence<E: std::fmt::Display>(what: &str) -> impl Fn(E) -> String + '_ {
    move |e| format!("{what}: {e}")
}

impl Connection {
    /// Creates the connection's run directory under the server's root and opens its log.
    pub fn open(served: &Served, client: &str) -> Result<Connection, String> {
        let label = if client.trim().is_empty() { "unknown client".to_string() } else { client.trim().to_string() };
        let base = served.root.join(new_run_id(&served.settings.env, "mcp"));
        let mut path = base.clone();
        let mut n = 2;
        while path.exists() {
            path = PathBuf::from(format!("{}-{n}", base.display()));
            n += 1;
        }
        let dir = RunDir::create(&path).map_err(sentence("cannot create the connection's run"))?;
        let lock = liveness::hold(&dir.path).map_err(sentence("cannot lock the connection's run"))?;
        let mut settings = served.settings.clone();
        settings.run_id = path.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_default();
        settings.agent.model = label.clone();
        settings.learner.model = "none".into();
        dir.write_config(&settings).map_err(sentence("cannot write run.toml"))?;
        let (log, _) = EventLog::open(&dir.events_path()).map_err(sentence("cannot open the run's log"))?;
        let emitter = Arc::new(Emitter::with_log(log, Vec::new()));
        let mut agent = Model::scripted(settings.seed, Duration::ZERO);
        agent.label = label;
        let mut learner = Model::scripted(settings.seed, Duration::ZERO);
        learner.label = "none".into();
        let mut ctx =
            Context::new(settings, Arc::new(agent), Arc::new(learner), emitter, Arc::new(AutoReviewer), RuntimeConfig::default()).map_err(|e| e.to_string())?;
        ctx.run_dir = Some(dir.clone());
        let emit = |ctx: &Context, e: Event| ctx.emit(e).map_err(|e| e.to_string());
        emit(&ctx, run_started(&ctx))?;
        dir.write_library(1, &served.library).map_err(|e| e.to_string())?;
        emit(&ctx, Event::LibraryGiven { source: served.library_source.clone(), library: served.library.clone() })?;
        emit(&ctx, Event::PhaseStarted { iteration: 0, phase: crate::run::events::Phase::Test })?;
        Ok(Connection { ctx, dir, library: served.library.clone(), episodes: 0, episode: None, results: Vec::new(), closed: false, _lock: lock })
    }

    pub fn run_dir(&self) -> &std::path::Path {
        &self.dir.path
    }

    fn max_steps(&self) -> u32 {
        self.ctx.settings.test_max_steps
    }

    /// Starts `problem` again from its initial state (ending the episode before, if any).
    pub fn reset(&mut self, problem: &str) -> Result<serde_json::Value, String> {
        let problems = &self.ctx.settings.test;
        if !problems.iter().any(|p| p == problem) {
            return Err(format!("there is no problem '{problem}' here; the problems are: {}", problems.join(", ")));
        }
        self.end_episode(None)?;
        let env = self.ctx.environment(problem).map_err(|e| e.to_string())?;
        let mut runtime = ActionRuntime::new(env, self.ctx.settings.dialect, self.ctx.runtime.clone());
        let source = self.library.module_source();
        if !source.trim().is_empty() {
            runtime.load(&source).map_err(|e| format!("the library does not load: {e}"))?;
        }
        let reset = runtime.reset();
        self.episodes += 1;
        let id = stable_id(&format!("mcp/{}/episode/{}/{problem}", self.ctx.settings.run_id, self.episodes));
        self.ctx
            .emit(Event::EpisodeStarted {
                episode: id,
                iteration: 0,
                candidate: None,
                stage: Stage::Test,
                problem: problem.to_string(),
                goal: reset.goal.clone(),
                observation: reset.observation.clone(),
                max_steps: self.max_steps(),
            })
            .map_err(|e| e.to_string())?;
        let objects = objects(&runtime);
        self.episode = Some(Episode { id, problem: problem.to_string(), steps: 0, valid_steps: 0, progress: 0.0, success: false, finished: false, runtime });
        Ok(serde_json::json!({"problem": problem, "goal": reset.goal, "observation": reset.observation, "objects": objects, "max_steps": self.max_steps()}))
    }

    fn playing(&mut self) -> Result<&mut Episode, String> {
        let problems = self.ctx.settings.test.join(", ");
        match self.episode.as_mut() {
            None => Err(format!("no episode is under way: call reset with a problem first (the problems are: {problems})")),
            Some(e) if e.finished => {
                let how = if e.success { "solved" } else { "at its step limit" };
                Err(format!("the episode on {} is over ({how}): call reset to play again", e.problem))
            }
            Some(e) => Ok(e),
        }
    }

    /// The state now, without taking a step.
    pub fn observe(&mut self) -> Result<serde_json::Value, String> {
        let max = self.max_steps();
        let problems = self.ctx.settings.test.join(", ");
        let e = self.episode.as_ref().ok_or_else(|| format!("no episode is under way: call reset with a problem first (the problems are: {problems})"))?;
        let env = e.runtime.env();
        Ok(serde_json::json!({
            "problem": e.problem, "goal": env.goal(), "observation": env.state_text(), "done": env.success(),
            "progress": env.progress(), "steps": e.steps, "max_steps": max, "objects": objects(&e.runtime),
        }))
    }

    /// A state query's answer on the state now (no step is taken).
    pub fn query(&mut self, name: &str, args: Vec<String>) -> Result<Result<Value, String>, String> {
        let problems = self.ctx.settings.test.join(", ");
        let e = self.episode.as_ref().ok_or_else(|| format!("no episode is under way: call reset with a problem first (the problems are: {problems})"))?;
        let args: Vec<Value> = args.into_iter().map(Value::Str).collect();
        Ok(e.runtime.env().query(name, &args).map_err(|e| format!("{}: {}", e.kind, e.message)))
    }

    /// Runs a basic action or a learned function with `args` as one step of the episode.
    pub fn act(&mut self, name: &str, args: Vec<String>, request: &str) -> Result<StepReply, String> {
        let max = self.max_steps();
        let episode = self.playing()?;
        let line = Call { name: name.to_string(), args: args.into_iter().map(Value::Str).collect(), kwargs: vec![] }.to_string();
        let outcome = episode.runtime.execute(&line);
        if let Some(reason) = episode.runtime.env().outside_failure() {
            return Err(format!("the environment failed: {reason}"));
        }
        episode.steps += 1;
        let substeps = recorded_substeps(outcome.substeps);
        if outcome.valid && !failed_inside(outcome.kind == ActionKind::Learned, outcome.error.as_deref(), &substeps) {
            episode.valid_steps += 1;
        }
        episode.progress = outcome.progress;
        episode.success = outcome.done;
        let reply = StepReply {
            problem: episode.problem.clone(),
            action: line.clone(),
            observation: outcome.observation,
            valid: outcome.valid,
            done: outcome.done,
            progress: outcome.progress,
            steps: episode.steps,
            max_steps: max,
            substeps,
            error: outcome.error,
        };
        let (id, steps) = (episode.id, episode.steps);
        self.ctx
            .emit(Event::EpisodeStep {
                episode: id,
                step: steps,
                reply: request.to_string(),
                action: line,
                observation: reply.observation.clone(),
                valid: reply.valid,
                progress: reply.progress,
                substeps: reply.substeps.clone(),
                error: reply.error.clone(),
            })
            .map_err(|e| e.to_string())?;
        if reply.done || steps >= max {
            self.end_episode(None)?;
        }
        Ok(reply)
    }

    /// Records the end of the episode under way, if one is.
    fn end_episode(&mut self, failure: Option<String>) -> Result<(), String> {
        let Some(e) = self.episode.as_mut().filter(|e| !e.finished) else { return Ok(()) };
        e.finished = true;
        let cost = e.runtime.env().plan_cost();
        let (episode, success, steps, valid_steps, progress) = (e.id, e.success, e.steps, e.valid_steps, e.progress);
        let measure = if cost.is_some() { e.runtime.env().plan_cost_measure() } else { None };
        self.results.push(ProblemResult { problem: e.problem.clone(), success, progress, steps, valid_steps, cost, cost_measure: measure, repeats: 0 });
        self.ctx.emit(Event::EpisodeFinished { episode, success, steps, valid_steps, progress, failure, cost }).map_err(|e| e.to_string())
    }

    /// Ends the run: the episode under way, the results, `run_finished`.
    pub fn close(&mut self) {
        if self.closed {
            return;
        }
        self.closed = true;
        let _ = self.end_episode(Some("the client went away before the episode ended".into()));
        let results = summarize(&self.ctx, std::mem::take(&mut self.results));
        let _ = self.dir.write_results(&results);
        let _ = self.ctx.emit(Event::RunFinished { results });
    }
}

impl Drop for Connection {
    fn drop(&mut self) {
        self.close();
    }
}

/// The problem's objects, where the environment can list them.
fn objects(runtime: &ActionRuntime) -> Vec<String> {
    match runtime.env().query(crate::env::query::OBJECTS, &[]) {
        Ok(Value::List(items)) => items.iter().filter_map(|v| v.as_str().map(str::to_string)).collect(),
        _ => Vec::new(),
    }
}
