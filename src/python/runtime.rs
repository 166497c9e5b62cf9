//! Runs an agent's action line in an episode: basic actions go straight to the environment;
//! calls of learned functions run in the sandbox worker, and every basic action they take is
//! recorded as an atomic sub-step. The call's observation and validity follow the dialect: the
//! original LearnAct rules in `learnact`, stricter and more informative rules by default.

use std::path::PathBuf;

use serde::Serialize;

use super::interp::{BasicSignature, Budget, CallReport, HostReply};
use super::source::{analyze, LearnedModule, SourceError};
use super::worker::{Worker, WorkerConfig, WorkerError};
use crate::env::pddl::text::LEARNACT;
use crate::env::{parse_call, Call, Dialect, Environment, Reset, Value};

/// Runtime settings.
#[derive(Debug, Clone)]
pub struct RuntimeConfig {
    pub budget: Budget,
    /// Basic actions raise `ActionFailed` when the environment rejects them, instead of
    /// returning the error observation.
    pub strict: bool,
    pub memory_mb: u64,
    pub allowed_imports: Vec<String>,
    /// The executable that serves as the worker; by default this program itself.
    pub worker_exe: Option<PathBuf>,
    /// Learned code may call the environment's read-only state queries (the `improved`
    /// preset); the original's functions are open-loop.
    pub queries: bool,
}

impl Default for RuntimeConfig {
    fn default() -> Self {
        RuntimeConfig { budget: Budget::default(), strict: false, memory_mb: 256, allowed_imports: vec![], worker_exe: None, queries: true }
    }
}

/// One basic action taken inside a learned call.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SubStep {
    /// The call as written, e.g. `Stack('b1', 'b2')`.
    pub action: String,
    pub observation: String,
    pub valid: bool,
    /// A state query: it read the state and took no step (its observation is the answer).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub lookup: bool,
}

impl SubStep {
    /// A basic action taken inside a call.
    pub fn action(action: String, observation: String, valid: bool) -> SubStep {
        SubStep { action, observation, valid, lookup: false }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ActionKind {
    Basic,
    Learned,
}

/// The outcome of one action line.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ActionOutcome {
    pub kind: ActionKind,
    pub observation: String,
    pub valid: bool,
    pub done: bool,
    pub progress: f64,
    pub substeps: Vec<SubStep>,
    pub returned: Option<String>,
    pub output: String,
    /// The Python error or sandbox failure, when the call did not finish normally.
    pub error: Option<String>,
}

/// An episode with an action space of basic actions plus learned functions.
pub struct ActionRuntime {
    env: Box<dyn Environment>,
    dialect: Dialect,
    config: RuntimeConfig,
    module: Option<LearnedModule>,
    worker: Option<Worker>,
    /// A replacement worker being started in the background after a kill, so that the next
    /// learned call does not wait for a new interpreter.
    spare: Option<std::thread::JoinHandle<Result<Worker, WorkerError>>>,
    /// Whether the worker holds a namespace for the current episode.
    episode_ready: bool,
    restarts: usize,
}

impl ActionRuntime {
    pub fn new(env: Box<dyn Environment>, dialect: Dialect, config: RuntimeConfig) -> ActionRuntime {
        ActionRuntime { env, dialect, config, module: None, worker: None, spare: None, episode_ready: false, restarts: 0 }
    }

    pub fn env(&self) -> &dyn Environment {
        self.env.as_ref()
    }

    pub fn module(&self) -> Option<&LearnedModule> {
        self.module.as_ref()
    }

    /// The process id of the current sandbox worker, if one is running.
    pub fn worker_pid(&self) -> Option<u32> {
        self.worker.as_ref().map(Worker::pid)
    }

    /// How many times the worker was replaced after a crash or an overrun.
    pub fn restarts(&self) -> usize {
        self.restarts
    }

    /// Checks and installs a module of learned functions. Names of basic actions cannot be
    /// redefined.
    pub fn load(&mut self, source: &str) -> Result<&LearnedModule, SourceError> {
        let module = analyze(source, &self.config.allowed_imports)?;
        if let Some(name) = module.names.iter().find(|n| self.env.basic_actions().iter().any(|b| &b.name == *n)) {
            let line = module.function(name).map(|f| f.line).unwrap_or(1);
            return Err(SourceError { kind: "NameError".into(), line, col: 1, message: format!("'{name}' is a basic action and cannot be redefined") });
        }
        if let Some(name) = module.names.iter().find(|n| self.query_names().contains(n)) {
            let line = module.function(name).map(|f| f.line).unwrap_or(1);
            return Err(SourceError { kind: "NameError".into(), line, col: 1, message: format!("'{name}' is a state query and cannot be redefined") });
        }
        if let Some(w) = self.worker.as_mut() {
            match w.load(&module.runnable) {
                Ok(Ok(())) => {}
                Ok(Err(e)) => return Err(SourceError { kind: e.kind, line: 1, col: 1, message: e.message }),
                Err(_) => self.drop_worker(),
            }
        }
        self.episode_ready = false;
        Ok(self.module.insert(module))
    }

    /// The state queries learned code may call here (none when the config offers none or the
    /// environment has none).
    pub fn query_names(&self) -> Vec<String> {
        self.query_signatures().into_iter().map(|(name, _)| name).collect()
    }

    fn query_signatures(&self) -> Vec<(String, Vec<String>)> {
        if self.config.queries {
            self.env.query_signatures()
        } else {
            Vec::new()
        }
    }

    pub fn reset(&mut self) -> Reset {
        self.episode_ready = false;
        self.env.reset()
    }

    fn drop_worker(&mut self) {
        if let Some(mut w) = self.worker.take() {
            w.kill();
        }
        self.episode_ready = false;
    }

    /// Replaces a killed worker: the old one is gone, a new one starts in the background.
    fn replace_worker(&mut self) {
        self.drop_worker();
        self.restarts += 1;
        if self.spare.is_none() {
            let config = self.worker_config();
            self.spare = Some(std::thread::spawn(move || Worker::spawn(&config)));
        }
    }

    fn worker_config(&self) -> WorkerConfig {
        let exe = self.config.worker_exe.clone().or_else(|| std::env::var_os("LEARNACT_WORKER_EXE").map(PathBuf::from)).unwrap_or_else(own_executable);
        WorkerConfig {
            exe,
            memory_mb: self.config.memory_mb,
            strict: self.config.strict,
            actions: self
                .env
                .basic_actions()
                .iter()
                .map(|a| BasicSignature { name: a.name.clone(), params: a.params.iter().map(crate::env::ParamSpec::written).collect() })
                .collect(),
            queries: self.query_signatures().into_iter().map(|(name, params)| BasicSignature { name, params }).collect(),
        }
    }

    /// A worker with the module loaded and a namespace for this episode.
    fn ready_worker(&mut self) -> Result<&mut Worker, String> {
        if self.worker.is_none() {
            let started = match self.spare.take() {
                Some(handle) => handle.join().unwrap_or_else(|_| Err(WorkerError::Spawn("the starting thread panicked".into()))),
                None => Worker::spawn(&self.worker_config()),
            };
            let w = self.worker.insert(started.map_err(|e| e.to_string())?);
            self.episode_ready = false;
            if let Some(m) = &self.module {
                match w.load(&m.runnable) {
                    Ok(Ok(())) => {}
                    Ok(Err(e)) => {
                        self.drop_worker();
                        return Err(format!("{}: {}", e.kind, e.message));
                    }
                    Err(e) => {
                        self.drop_worker();
                        return Err(e.to_string());
                    }
                }
            }
        }
        let lost = || "the worker is gone".to_string();
        if !self.episode_ready {
            let budget = self.config.budget.clone();
            match self.worker.as_mut().ok_or_else(lost)?.episode(&budget) {
                Ok(Ok(())) => self.episode_ready = true,
                Ok(Err(e)) => return Err(format!("the learned module failed to run: {}: {}", e.kind, e.message)),
                Err(e) => {
                    self.replace_worker();
                    return Err(e.to_string());
                }
            }
        }
        self.worker.as_mut().ok_or_else(lost)
    }

    /// Runs one action line.
    pub fn execute(&mut self, line: &str) -> ActionOutcome {
        let call = match parse_call(line) {
            Ok(call) => call,
            // Not a call with literal arguments: the environment words the refusal (or, in the
            // `learnact` dialect, reads it as the original's free text).
            Err(_) => return self.basic(line, None),
        };
        let learned = self.module.as_ref().is_some_and(|m| m.function(&call.name).is_some());
        if learned {
            self.learned(line.trim())
        } else {
            self.basic(line, Some(&call))
        }
    }

    fn basic(&mut self, line: &str, call: Option<&Call>) -> ActionOutcome {
        let r = match call {
            Some(c) => self.env.step_call(c),
            None => self.env.step(line),
        };
        let observation = match (call, &self.module) {
            // The original's harness lists the basic actions alone; the clean dialect tells
            // the whole list once there are learned functions.
            (Some(c), Some(module)) if self.dialect == Dialect::Clean && !r.valid => {
                super::unknown_call::complete_refusal(&r.observation, &c.name, self.env.basic_actions(), module)
            }
            _ => r.observation,
        };
        ActionOutcome {
            kind: ActionKind::Basic,
            observation,
            valid: r.valid,
            done: r.done,
            progress: r.progress,
            substeps: vec![],
            returned: None,
            output: String::new(),
            error: None,
        }
    }

    fn learned(&mut self, line: &str) -> ActionOutcome {
        let before = self.env.observation().to_string();
        let budget = self.config.budget.clone();
        let mut substeps: Vec<SubStep> = Vec::new();
        let result: Result<CallReport, String> = match self.ready_worker() {
            Err(e) => Err(e),
            Ok(_) => {
                let queries = self.query_names();
                let env = &mut self.env;
                let worker = self.worker.as_mut();
                let limit = budget.substeps;
                let steps = &mut substeps;
                let mut host = |name: &str, args: Vec<Value>| -> HostReply {
                    // Look-ups count against the budget too: a loop of queries is still a loop.
                    if steps.len() >= limit {
                        return HostReply::Abort { reason: format!("the action took more than {limit} basic steps and look-ups") };
                    }
                    let call = Call { name: name.to_string(), args, kwargs: vec![] };
                    if queries.iter().any(|q| q == name) {
                        return match env.query(name, &call.args) {
                            Ok(value) => {
                                steps.push(SubStep { action: call.to_string(), observation: value.to_string(), valid: true, lookup: true });
                                HostReply::Answer { value }
                            }
                            Err(e) => HostReply::Raise { kind: e.kind, message: e.message },
                        };
                    }
                    let r = env.step_call(&call);
                    steps.push(SubStep::action(call.to_string(), r.observation.clone(), r.valid));
                    HostReply::Done { observation: r.observation, valid: r.valid }
                };
                match worker.map(|w| w.call(line, &budget, &mut host)) {
                    None => Err("the worker is gone".to_string()),
                    Some(Ok(report)) => Ok(report),
                    Some(Err(e)) => {
                        if matches!(e, WorkerError::Spawn(_)) {
                            self.drop_worker();
                        } else {
                            self.replace_worker();
                        }
                        Err(e.to_string())
                    }
                }
            }
        };
        let (report, error) = match result {
            Ok(report) => {
                // A call stopped at its budget may have swallowed interrupts or half-built its
                // data anywhere in the interpreter, and whether the interpreter stopped it or the
                // parent had to kill it depends on timing. Either way the next call gets a fresh
                // worker, so what follows an overrun never depends on how busy the machine was.
                if report.error.as_ref().is_some_and(|e| e.kind == "TimeoutError" || e.kind == "MemoryError") {
                    self.replace_worker();
                }
                let error = report.error.as_ref().map(|e| python_error_text(e.kind.as_str(), &e.message, &e.traceback));
                (report, error)
            }
            Err(e) => (CallReport::default(), Some(e)),
        };
        let (observation, valid) = match self.dialect {
            Dialect::Learnact => self.learnact_observation(&before, &substeps, error.is_some()),
            Dialect::Clean => self.clean_observation(line, &substeps, error.as_deref(), report.returned.as_deref()),
        };
        ActionOutcome {
            kind: ActionKind::Learned,
            observation,
            valid,
            done: self.env.success(),
            progress: self.env.progress(),
            substeps,
            returned: report.returned,
            output: report.output,
            error,
        }
    }

    /// The original harness: the last sub-step's text (or its Python-error message), the last
    /// good state appended to an error, and "does not change any state" when the text is as before.
    fn learnact_observation(&self, before: &str, substeps: &[SubStep], raised: bool) -> (String, bool) {
        let substeps: Vec<&SubStep> = substeps.iter().filter(|s| !s.lookup).collect();
        let mut state = if raised { LEARNACT.python_error.clone() } else { self.env.observation().to_string() };
        if state.contains("not valid") {
            if let Some(good) = substeps.iter().rev().find(|s| !s.observation.contains("not valid")) {
                state = format!("{state} {}", good.observation);
            }
        }
        if state == before {
            state = LEARNACT.unchanged.clone();
        }
        let valid = !state.contains("not valid");
        (state, valid)
    }

    /// Ours: invalid as soon as any sub-step failed or the code raised; the observation says
    /// where it failed and ends with the state the episode is now in.
    fn clean_observation(&self, line: &str, all: &[SubStep], error: Option<&str>, returned: Option<&str>) -> (String, bool) {
        let state = self.env.state_text();
        let substeps: Vec<&SubStep> = all.iter().filter(|s| !s.lookup).collect();
        if let Some(i) = substeps.iter().position(|s| !s.valid) {
            let s = &substeps[i];
            let mut obs = format!("{line} failed at step {} of {}, {}: {}", i + 1, substeps.len(), s.action, s.observation);
            if let Some(e) = error {
                obs.push_str(&format!(" It then stopped with {e}."));
            }
            return (format!("{obs} Current state: {state}"), false);
        }
        if let Some(e) = error {
            let done =
                if substeps.is_empty() { String::new() } else { format!(" after {} valid step{}", substeps.len(), if substeps.len() == 1 { "" } else { "s" }) };
            return (format!("{line} stopped with {e}{done}. Current state: {state}"), false);
        }
        if substeps.is_empty() {
            let value = returned.map(|r| format!(" (it returned {r})")).unwrap_or_default();
            // A call that looked and found its sub-goal already reached did its job.
            if !all.is_empty() {
                return (format!("{line} looked at the state and took no action: nothing needed doing{value}. Current state: {state}"), true);
            }
            return (format!("{line} took no action{value}. Current state: {state}"), false);
        }
        (self.env.observation().to_string(), true)
    }
}

/// `TypeError: … (line 3)`: the exception and where in the learned code it happened.
fn python_error_text(kind: &str, message: &str, traceback: &str) -> String {
    let line = traceback
        .lines()
        .rfind(|l| l.contains("learned_actions.py"))
        .and_then(|l| l.split("line ").nth(1))
        .and_then(|rest| rest.split(|c: char| !c.is_ascii_digit()).next())
        .map(|n| format!(" (line {n})"))
        .unwrap_or_default();
    let message = message.trim();
    if message.is_empty() {
        format!("{kind}{line}")
    } else {
        format!("{kind}: {message}{line}")
    }
}

/// The program this process runs, for starting workers. On Linux `/proc/self/exe` names the
/// running image even after its file was replaced or deleted (a rebuild or an upgrade while a
/// run goes on), where `current_exe` would name a new program or a path that is gone.
fn own_executable() -> PathBuf {
    let running = PathBuf::from("/proc/self/exe");
    if cfg!(target_os = "linux") && running.exists() {
        return running;
    }
    std::env::current_exe().unwrap_or_else(|_| PathBuf::from("learnact"))
}
