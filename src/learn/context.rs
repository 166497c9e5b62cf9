//! What every stage of a run shares: the settings, the two models, the event emitter, the
//! reviewer, the runtime configuration and the environment's prompt parts; plus the one place
//! where model calls become events.

use std::collections::HashMap;
use std::sync::Arc;

use parking_lot::Mutex;
use std::time::Instant;

use crate::agent::{EnvParts, PromptBudget};
use crate::env::catalog::{self, Opened, Selection};
use crate::env::Environment;
use crate::llm::budget::{budget_sentence, Budget, BudgetLimit, Ledger, Spend};
use crate::llm::provider::Model;
use crate::llm::{ChatRequest, GrammarField, LlmError, Message, Sampling, StreamEvent, Usage, UsageSource};
use crate::python::runtime::RuntimeConfig;
use crate::run::events::{Event, EventRecord, ModelRole, Phase, PhaseUsage};
use crate::run::store::{RunDir, StoreError};
use crate::shared::RetrySpent;

use super::emitter::Emitter;
use super::fork::ForkStart;
use super::review::Reviewer;
use super::settings::RunSettings;

/// Why a run stopped. Each renders as one sentence; every one leaves a resumable run.
#[derive(Debug, thiserror::Error)]
pub enum EngineError {
    #[error("model call failed ({purpose}): {error}")]
    Model { purpose: String, error: LlmError },
    /// The model server failed a call (see [`LlmError::is_server_failure`]): what the call was
    /// for is not scored, and the run stops once the calls beside it are done.
    #[error("{SERVER_FAILED} ({purpose}): {error}; what it was for is not scored, and `learnact resume` asks again")]
    ServerFailed { purpose: String, error: LlmError },
    /// A process outside learnact that serves the environment failed mid-episode (it exited,
    /// stopped answering, or answered what is no reply): the episode is not scored, and the
    /// run stops once the episodes beside it are done.
    #[error("{0}; the episode is not scored, and `learnact resume` runs it again")]
    OutsideFailed(String),
    #[error("{0}")]
    Store(#[from] StoreError),
    #[error("{0}")]
    Setup(String),
    #[error("the reviewer went away before deciding; resume the run to continue")]
    ReviewAbandoned,
    #[error("no candidate action library survived creation: {0}")]
    NoCandidates(String),
    /// Not a failure: the run stopped where its budget says, and resumes with a larger one.
    #[error("{}", budget_sentence(*.limit, .budget, .spent))]
    BudgetReached { limit: BudgetLimit, budget: Budget, spent: Spend },
}

impl EngineError {
    /// The model's failure that belongs to this one call (see [`LlmError::is_call_failure`]):
    /// the caller gives up the call's episode or sample and the run goes on. `None` for
    /// anything that stops the run.
    pub fn call_failure(&self) -> Option<String> {
        match self {
            EngineError::Model { purpose, error } if error.is_learnacts_own() => {
                Some(format!("the server refused learnact's request ({purpose}) as learnact made it, learnact's own failure: {error}"))
            }
            EngineError::Model { purpose, error } if error.is_call_failure() => Some(format!("the model call ({purpose}) failed: {error}")),
            _ => None,
        }
    }

    /// Why the model server failed, for an error that is its failure.
    pub fn server_failure(&self) -> Option<String> {
        match self {
            EngineError::ServerFailed { purpose, error } => Some(format!("{SERVER_FAILED} ({purpose}): {error}")),
            _ => None,
        }
    }

    /// For a failure of a process outside learnact (the model server, an external
    /// environment's process): what failed, in the words "not scored: …" takes, and why. What
    /// it cut short is not scored; the run stops and `resume` does it again.
    pub fn outside_failure(&self) -> Option<(&'static str, String)> {
        match self {
            EngineError::OutsideFailed(reason) => Some((ENV_FAILED, reason.clone())),
            e => e.server_failure().map(|reason| (SERVER_FAILED, reason)),
        }
    }
}

/// How a model server's failure is named wherever it shows: an episode or sample it cut short
/// is "not scored: the model server failed".
pub const SERVER_FAILED: &str = "the model server failed";

/// How the failure of an external environment's process is named wherever it shows.
pub const ENV_FAILED: &str = "the external environment failed";

/// Where a model call stands in the run, which its events and its cache key are made of: who
/// answers, what for, its place (`scope`: the same prompt at another place is asked again),
/// which sample of that place, and the episode it belongs to (its events name it, so a watcher
/// knows where its streamed text goes while episodes run side by side).
#[derive(Debug, Clone, Copy)]
pub struct ModelCall<'a> {
    pub role: ModelRole,
    pub purpose: &'a str,
    pub scope: &'a str,
    pub sample: u32,
    pub episode: Option<u64>,
}

impl<'a> ModelCall<'a> {
    /// The first sample of a call outside any episode.
    pub fn new(role: ModelRole, purpose: &'a str, scope: &'a str) -> ModelCall<'a> {
        ModelCall { role, purpose, scope, sample: 0, episode: None }
    }

    pub fn sample(self, sample: u32) -> ModelCall<'a> {
        ModelCall { sample, ..self }
    }

    pub fn in_episode(self, episode: u64) -> ModelCall<'a> {
        ModelCall { episode: Some(episode), ..self }
    }
}

/// A model's answer with how it ended.
#[derive(Debug, Clone, PartialEq)]
pub struct Reply {
    pub text: String,
    pub finish_reason: Option<String>,
    pub completion_tokens: u64,
}

impl Reply {
    /// Whether the server stopped the reply at its token limit.
    pub fn was_cut(&self) -> bool {
        self.finish_reason.as_deref() == Some("length")
    }
}

/// A setup error from anything printable (a template that does not render, a bad problem).
pub fn setup<E: std::fmt::Display>(e: E) -> EngineError {
    EngineError::Setup(e.to_string())
}

/// A problem's parsed form, empty until the first lane that needs it has grounded it.
type OpenedSlot = Arc<Mutex<Option<Arc<Opened>>>>;

/// A stable id from a scope text, so that ids are the same when a run is replayed.
pub fn stable_id(scope: &str) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in scope.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h & ((1 << 53) - 1)
}

fn builtin(name: &str) -> Result<&'static catalog::BuiltinEnv, EngineError> {
    catalog::find(name).ok_or_else(|| EngineError::Setup(format!("unknown environment '{name}'")))
}

/// How to open one of the run's problems: by name in a shipped environment, or by the path
/// its problem set recorded.
fn selection(settings: &RunSettings, problem: &str) -> Result<Selection, EngineError> {
    let Some(set) = &settings.problem_set else {
        return Ok(Selection { env: Some(settings.env.clone()), problem: Some(problem.to_string()), dialect: settings.dialect, ..Default::default() });
    };
    let file = set.get(problem).ok_or_else(|| EngineError::Setup(format!("the run's problems (from {}) have no problem '{problem}'", set.dir.display())))?;
    Ok(Selection {
        env: set.domain.is_none().then(|| settings.env.clone()),
        domain: set.domain.as_ref().map(|d| d.path.display().to_string()),
        problem: Some(file.path.display().to_string()),
        dialect: settings.dialect,
        grammar: None,
    })
}

pub struct Context {
    pub settings: RunSettings,
    pub agent: Arc<Model>,
    pub learner: Arc<Model>,
    pub emitter: Arc<Emitter>,
    pub reviewer: Arc<dyn Reviewer>,
    pub runtime: RuntimeConfig,
    pub parts: EnvParts,
    /// Where libraries and results are written (none for detached runs).
    pub run_dir: Option<RunDir>,
    /// What the run has spent on models against its budget.
    pub ledger: Ledger,
    /// Set for a fork: the state it starts iteration `iteration` from.
    pub fork: Option<ForkStart>,
    /// What was found out before the run started (how many requests a server serves at
    /// once), given as notices once the run has opened its log.
    pub notices: Vec<String>,
    /// Each problem's slot, filled by the first lane that opens it.
    opened: Mutex<HashMap<String, OpenedSlot>>,
    /// How many calls each scope and sample has had, for [`Context::call_id`].
    calls: Mutex<HashMap<(String, u32), u32>>,
    /// The agent's grammar field once probed (see [`Context::agent_grammar`]).
    grammar: tokio::sync::OnceCell<Option<GrammarField>>,
    grammar_status: Mutex<Option<String>>,
    phase: Mutex<Phase>,
    usage: Mutex<Vec<PhaseUsage>>,
}

impl Context {
    pub fn new(
        settings: RunSettings,
        agent: Arc<Model>,
        learner: Arc<Model>,
        emitter: Arc<Emitter>,
        reviewer: Arc<dyn Reviewer>,
        mut runtime: RuntimeConfig,
    ) -> Result<Context, EngineError> {
        runtime.queries = settings.state_queries;
        let parts = match &settings.problem_set {
            Some(set) => {
                // `eval` and `resume` must run on the files the run started with.
                set.verify().map_err(setup)?;
                if set.domain.is_some() {
                    let first = settings.train.first().or(settings.test.first()).or(set.problems.first().map(|p| &p.name));
                    let first = first.ok_or_else(|| EngineError::Setup("the run's problem set is empty".into()))?;
                    let opened = catalog::open(&selection(&settings, first)?).map_err(setup)?;
                    let world = opened.pddl().ok_or_else(|| EngineError::Setup(format!("{first} is not a PDDL problem")))?;
                    EnvParts::for_domain(world).map_err(setup)?
                } else {
                    EnvParts::from_config(&builtin(&settings.env)?.config)
                }
            }
            None => EnvParts::from_config(&builtin(&settings.env)?.config),
        }
        .in_dialect(settings.dialect);
        let ledger = Ledger::new(settings.budget, Spend::default());
        let mut ctx = Context {
            settings,
            agent,
            learner,
            emitter,
            reviewer,
            runtime,
            parts,
            run_dir: None,
            ledger,
            fork: None,
            notices: Vec::new(),
            opened: Mutex::new(HashMap::new()),
            calls: Mutex::new(HashMap::new()),
            grammar: tokio::sync::OnceCell::new(),
            grammar_status: Mutex::new(None),
            phase: Mutex::new(Phase::Create),
            usage: Mutex::new(Vec::new()),
        };
        if ctx.settings.state_queries {
            // Query names and sentences come from the domain, so any of the run's problems tells
            // them; the one opened here stays in the cache for the run's own episodes.
            let first = ctx.settings.train.first().or(ctx.settings.test.first()).cloned();
            if let Some(env) = first.and_then(|p| ctx.environment(&p).ok()) {
                ctx.parts.queries = crate::agent::query_lines(env.as_ref());
            }
        }
        Ok(ctx)
    }

    pub fn emit(&self, event: Event) -> Result<(), EngineError> {
        if let Event::PhaseStarted { phase, .. } = &event {
            *self.phase.lock() = *phase;
        }
        Ok(self.emitter.emit(event)?)
    }

    /// Model calls and tokens per phase so far, in phase order.
    pub fn usage(&self) -> Vec<PhaseUsage> {
        let mut u = self.usage.lock().clone();
        u.sort_by_key(|p| p.phase);
        u
    }

    /// The usage of `phase`, added if it has none yet.
    fn phase_usage<R>(&self, phase: Phase, f: impl FnOnce(&mut PhaseUsage) -> R) -> R {
        let mut usage = self.usage.lock();
        let i = match usage.iter().position(|p| p.phase == phase) {
            Some(i) => i,
            None => {
                usage.push(PhaseUsage { phase, ..PhaseUsage::default() });
                usage.len() - 1
            }
        };
        f(&mut usage[i])
    }

    /// Adds what failed and cut attempts consumed to the current phase's usage: a figure of
    /// its own, never a call and never booked against the budget.
    fn count_retries(&self, spent: RetrySpent) {
        if !spent.is_zero() {
            let phase = *self.phase.lock();
            self.phase_usage(phase, |u| u.spent_on_retries.add(spent));
        }
    }

    /// What the earlier processes of a resumed run spent on retries, per phase (their calls
    /// now come from the cache, which retries nothing).
    pub fn count_earlier_retries(&self, earlier: Vec<(Phase, RetrySpent)>) {
        for (phase, spent) in earlier {
            self.phase_usage(phase, |u| u.spent_on_retries.add(spent));
        }
    }

    fn count(&self, call: Usage, cost: f64, truncated: bool) {
        let phase = *self.phase.lock();
        self.phase_usage(phase, |entry| Self::count_into(entry, call, cost, truncated));
    }

    fn count_into(entry: &mut PhaseUsage, call: Usage, cost: f64, truncated: bool) {
        entry.calls += 1;
        entry.prompt_tokens += call.prompt_tokens;
        entry.completion_tokens += call.completion_tokens;
        entry.cached_prompt_tokens += call.cached_prompt_tokens;
        entry.cost_usd += cost;
        entry.counted_calls += u64::from(!call.source.is_reported());
        entry.estimated_calls += u64::from(call.source == UsageSource::Estimated);
        entry.truncated_calls += u64::from(truncated);
    }

    /// The id of the next call at `scope` for sample `sample`: unique within the run, and the
    /// same when the run is resumed or replayed, because it follows from the scope, the sample
    /// and how many calls of the run came there before (two samples that describe functions
    /// of one source ask at one scope). The first call at a scope for sample 0 keeps the id of
    /// the scope alone, as logs written before had it. The cache key is not this: it is the
    /// scope, the sample and the request.
    pub fn call_id(&self, scope: &str, sample: u32) -> u64 {
        let mut seen = self.calls.lock();
        let occurrence = seen.entry((scope.to_string(), sample)).or_insert(0);
        let id = match (sample, *occurrence) {
            (0, 0) => stable_id(scope),
            (sample, n) => stable_id(&format!("{scope}#sample/{sample}#occurrence/{n}")),
        };
        *occurrence += 1;
        id
    }

    /// A fresh environment on `problem` (the parsed problem is shared between episodes).
    pub fn environment(&self, problem: &str) -> Result<Box<dyn Environment>, EngineError> {
        Ok(self.opened(problem)?.environment())
    }

    /// The parsed problem `problem`, opened once per run.
    ///
    /// Grounding a large problem takes seconds: it runs off the runtime's worker and under its
    /// problem's own slot, so lanes on other problems neither wait for it nor hold up the
    /// worker, and lanes on the same problem wait for the one grounding instead of each
    /// grounding it again.
    pub fn opened(&self, problem: &str) -> Result<Arc<Opened>, EngineError> {
        let slot = self.opened.lock().entry(problem.to_string()).or_default().clone();
        crate::shared::blocking::off_runtime(|| {
            let mut slot = slot.lock();
            if let Some(o) = slot.as_ref() {
                return Ok(o.clone());
            }
            let o = Arc::new(catalog::open(&selection(&self.settings, problem)?).map_err(|e| EngineError::Setup(e.to_string()))?);
            *slot = Some(o.clone());
            Ok(o)
        })
    }

    /// Where the agent's server reads a grammar from, found once per run by a probe (see
    /// `provider::Model::probe_grammar`) when the run constrains action lines; `None` when it
    /// does not, or the server refuses or ignores grammars (a notice says so, and the agent's
    /// requests go plain).
    pub async fn agent_grammar(&self) -> Result<Option<GrammarField>, EngineError> {
        if !self.settings.action_grammar {
            return Ok(None);
        }
        let field = self
            .grammar
            .get_or_try_init(|| async {
                let support = self.agent.probe_grammar().await;
                let (field, status) = (support.field(), support.status());
                *self.grammar_status.lock() = Some(status);
                self.emit(Event::Notice { message: support.notice(&self.agent.label) })?;
                Ok::<_, EngineError>(field)
            })
            .await?;
        Ok(*field)
    }

    /// What became of the action grammar, once the probe ran: for the results.
    pub fn grammar_status(&self) -> Option<String> {
        self.grammar_status.lock().clone()
    }

    /// The prompt tokens a request of `role` may take: the context window less the reply's
    /// token limit and a margin for the chat format and for counting that is only an estimate.
    /// None when the window is unknown.
    pub fn prompt_budget(&self, role: ModelRole) -> Option<PromptBudget<'_>> {
        let (model, choice) = match role {
            ModelRole::Agent => (&self.agent, &self.settings.agent),
            ModelRole::Learner => (&self.learner, &self.settings.learner),
        };
        let window = choice.window()?;
        let margin = (window / 20).max(64);
        let reply = u64::from(choice.max_tokens.unwrap_or(0));
        Some(PromptBudget { tokens: window.saturating_sub(reply + margin), counter: model.counter() })
    }

    /// The sampling parameters of `role` as configured, at `temperature` if one is given.
    pub fn sampling(&self, role: ModelRole, temperature: Option<f32>) -> Sampling {
        let choice = match role {
            ModelRole::Agent => &self.settings.agent,
            ModelRole::Learner => &self.settings.learner,
        };
        Sampling {
            temperature: temperature.unwrap_or(choice.temperature),
            top_p: choice.top_p,
            max_tokens: choice.max_tokens,
            stop: choice.stop.clone(),
            seed: choice.seed,
        }
    }

    /// Asks `call.role`'s model with the role's sampling (at `temperature` if one is given),
    /// with events for the call, its streamed text and its outcome; the reply says how it ended
    /// (a reply cut at the token limit says so).
    pub async fn ask(&self, call: ModelCall<'_>, messages: Vec<Message>, temperature: Option<f32>) -> Result<Reply, EngineError> {
        self.ask_request(call, ChatRequest::new(messages, self.sampling(call.role, temperature))).await
    }

    /// [`Context::ask`] with a whole request of the caller's own: sampling of another shape than
    /// the role's usual one, or a grammar the reply is held to.
    pub async fn ask_request(&self, call: ModelCall<'_>, request: ChatRequest) -> Result<Reply, EngineError> {
        let ModelCall { role, purpose, scope, sample, episode } = call;
        let model = match role {
            ModelRole::Agent => &self.agent,
            ModelRole::Learner => &self.learner,
        };
        let call = self.call_id(scope, sample);
        // Only a call the cache cannot answer is booked against the budget; it is booked before
        // it starts, so calls under way together never pass the call limit.
        let booked = !model.has_answer(&request, scope, sample);
        if booked {
            if let Err(limit) = self.ledger.book() {
                return Err(EngineError::BudgetReached { limit, budget: *self.ledger.budget(), spent: self.ledger.spent() });
            }
        }
        self.emit(Event::ModelCallStarted {
            call,
            role,
            purpose: purpose.to_string(),
            model: model.label.clone(),
            messages: request.messages.clone(),
            episode,
            sample: Some(sample),
        })?;
        let started = Instant::now();
        let emitter = self.emitter.clone();
        let mut on_event = move |event: StreamEvent| {
            let _ = match event {
                StreamEvent::Delta { text, .. } => emitter.emit(Event::ModelToken { call, text: text.to_string() }),
                StreamEvent::Retry { attempt, reason, delay } => {
                    emitter.emit(Event::ModelCallRetried { call, attempt, reason: reason.to_string(), delay_ms: delay.as_millis() as u64 })
                }
            };
        };
        let (answer, retries) = model.sample_spending(&request, scope, sample, &mut on_event).await;
        self.count_retries(retries);
        let retries = (!retries.is_zero()).then_some(retries);
        match answer {
            Ok(answer) => {
                match (booked, answer.cached) {
                    (true, false) => self.ledger.settle(answer.usage.prompt_tokens + answer.usage.completion_tokens, answer.cost_usd),
                    (true, true) => self.ledger.release(),
                    (false, _) => {}
                }
                let truncated = answer.completion.finish_reason.as_deref() == Some("length");
                self.count(answer.usage, answer.cost_usd, truncated);
                self.emit(Event::ModelCallFinished {
                    call,
                    text: answer.completion.text.clone(),
                    prompt_tokens: answer.usage.prompt_tokens,
                    completion_tokens: answer.usage.completion_tokens,
                    cost_usd: answer.cost_usd,
                    cached: answer.cached,
                    duration_ms: started.elapsed().as_millis() as u64,
                    usage_source: answer.usage.source,
                    cached_prompt_tokens: answer.usage.cached_prompt_tokens,
                    finish_reason: answer.completion.finish_reason.clone(),
                    spent_on_retries: retries,
                })?;
                Ok(Reply { text: answer.completion.text, finish_reason: answer.completion.finish_reason, completion_tokens: answer.usage.completion_tokens })
            }
            Err(error) => {
                if booked {
                    self.ledger.release();
                }
                self.emit(Event::ModelCallFailed { call, error: error.to_string(), spent_on_retries: retries })?;
                let purpose = purpose.to_string();
                Err(if error.is_server_failure() { EngineError::ServerFailed { purpose, error } } else { EngineError::Model { purpose, error } })
            }
        }
    }
}

/// What the earlier processes of a run asked of models (the calls its log shows answered by a
/// model rather than the cache), counted from its last `run_forked` event on: a fork's budget
/// covers the fork's own calls, not its parent's.
pub fn earlier_spend(records: &[EventRecord]) -> Spend {
    let start = records.iter().rposition(|r| matches!(r.event, Event::RunForked { .. })).map_or(0, |i| i + 1);
    let mut spent = Spend::default();
    for r in &records[start..] {
        if let Event::ModelCallFinished { cached: false, prompt_tokens, completion_tokens, cost_usd, .. } = &r.event {
            spent.add(prompt_tokens + completion_tokens, *cost_usd);
        }
    }
    spent
}

/// What the calls of earlier processes spent on retries, per phase, from the last
/// `run_forked` event on (as [`earlier_spend`]).
pub fn earlier_retries(records: &[EventRecord]) -> Vec<(Phase, RetrySpent)> {
    let start = records.iter().rposition(|r| matches!(r.event, Event::RunForked { .. })).map_or(0, |i| i + 1);
    let mut phase = Phase::Create;
    let mut out: Vec<(Phase, RetrySpent)> = Vec::new();
    for r in &records[start..] {
        let spent = match &r.event {
            Event::PhaseStarted { phase: p, .. } => {
                phase = *p;
                continue;
            }
            Event::ModelCallFinished { spent_on_retries: Some(s), .. } | Event::ModelCallFailed { spent_on_retries: Some(s), .. } => *s,
            _ => continue,
        };
        match out.iter_mut().find(|(p, _)| *p == phase) {
            Some((_, total)) => total.add(spent),
            None => out.push((phase, spent)),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::learn::review::AutoReviewer;
    use crate::learn::settings::{Method, Preset};

    fn context() -> (Context, tokio::sync::mpsc::UnboundedReceiver<EventRecord>) {
        let all: Vec<String> = ["p01", "p02"].map(String::from).to_vec();
        let s = RunSettings::new("ids".into(), "blockworld", Method::Act, Preset::Improved, vec!["p01".into()], &all);
        let emitter = Arc::new(Emitter::detached());
        let (tx, rx) = tokio::sync::mpsc::unbounded_channel();
        emitter.watch(tx);
        let scripted = || Arc::new(Model::scripted(1, Default::default()));
        (Context::new(s, scripted(), scripted(), emitter, Arc::new(AutoReviewer), RuntimeConfig::default()).unwrap(), rx)
    }

    /// The ids of the calls a context started, in order.
    async fn asked_twice_at_one_scope() -> Vec<u64> {
        let (ctx, mut rx) = context();
        // Two samples describe functions of one source: the same scope, twice.
        for _ in 0..2 {
            ctx.ask(ModelCall::new(ModelRole::Learner, "describe f", "describe/42"), vec![Message::user("Describe f.")], None).await.unwrap();
        }
        ctx.ask(ModelCall::new(ModelRole::Learner, "describe f", "describe/42").sample(1), vec![Message::user("Describe f.")], None).await.unwrap();
        let mut ids = Vec::new();
        while let Ok(r) = rx.try_recv() {
            if let Event::ModelCallStarted { call, .. } = r.event {
                ids.push(call);
            }
        }
        ids
    }

    /// While one lane grounds p01 (its slot held, as during a long grounding), another opens
    /// p02 without waiting for it, and p01 is opened once: the lane that waited for the slot
    /// gets the same parsed problem. (With one lock over every problem, p02's opening waits for
    /// p01's slot, the bounded wait below runs out and the test fails.)
    #[test]
    fn one_problem_opens_while_another_is_grounded() {
        let (ctx, _rx) = context();
        let ctx = Arc::new(ctx);
        let first = ctx.opened("p01").expect("p01 opens");
        let slot = ctx.opened.lock().get("p01").cloned().expect("p01 has a slot");
        let held = slot.lock();
        let (tx, rx) = std::sync::mpsc::channel();
        let lane = ctx.clone();
        std::thread::spawn(move || {
            let _ = tx.send(lane.opened("p02").map_err(|e| e.to_string()));
        });
        // The bound only ends a broken run; a working one answers at once.
        let other = rx.recv_timeout(std::time::Duration::from_secs(120)).expect("p02 opened while p01's slot was held").expect("p02 opens");
        assert!(!Arc::ptr_eq(&first, &other));
        drop(held);
        assert!(Arc::ptr_eq(&first, &ctx.opened("p01").expect("p01 again")), "p01 is parsed once and shared");
    }

    #[tokio::test]
    async fn call_ids_are_unique_per_call_and_the_same_in_a_replay() {
        let first = asked_twice_at_one_scope().await;
        assert_eq!(first.len(), 3);
        assert!(first[0] != first[1] && first[1] != first[2] && first[0] != first[2], "one id per call: {first:?}");
        assert_eq!(first[0], stable_id("describe/42"), "the first call at a scope keeps the id logs had before");
        assert_eq!(asked_twice_at_one_scope().await, first, "a run asked again gives its calls the same ids");
    }
}
