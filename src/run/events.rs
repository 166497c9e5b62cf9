//! The event stream of a run: everything the engine does, as data. The same events feed the
//! run's append-only log (`events.jsonl`), the TUI and headless output, so this file is the
//! contract between the engine and everything that watches it. The schema is versioned: readers
//! accept any older version they know and say clearly when a log is newer than they are.

use serde::{Deserialize, Serialize};

pub use super::failed_check::{CheckFailed, FailedCheck};
use crate::env::CostMeasure;
use crate::shared::{Budget, BudgetLimit, Message, RetrySpent, Spend, UsageSource};
pub use crate::shared::{LearnedAction, Library};

/// The version written into `run_started`. Bump it when an event changes shape; keep the reader
/// able to load older logs. 2: `budget_set`, `budget_reached`, `run_forked` and the `forked`
/// proposal kind. 3: `model_call_retried`; `episode_finished` may say why a model call cut the
/// episode short (`failure`); `library_adopted` has no `mu` when the library was not scored;
/// `model_call_started` names its `episode` and `sample` (absent in older logs, where readers
/// fall back to guessing); `by_person` on `candidate_added` and `library_adopted`, `unscored`
/// on `library_adopted`, `failed_check` on review requests, an Edit decision's `unscored`;
/// candidate numbers keep their proposal's number (older logs renumbered the pool after a
/// rejection).
pub const EVENT_SCHEMA: u32 = 3;

/// One line of `events.jsonl`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EventRecord {
    /// Position in the log, from 0, without gaps.
    pub seq: u64,
    /// Wall-clock time, milliseconds since the Unix epoch.
    pub time_ms: u64,
    #[serde(flatten)]
    pub event: Event,
}

/// The stage of the method a phase belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Phase {
    /// ActionCreation: the learner writes candidate functions.
    #[default]
    Create,
    /// Descriptions and usage examples of new or changed functions.
    Describe,
    /// SolveProblem on the training problems, one episode per candidate and problem.
    Solve,
    /// SelectErrorCase and ActionLearn.
    Learn,
    /// The test stage on the test problems.
    Test,
}

/// Which model a call went to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ModelRole {
    Agent,
    Learner,
}

/// What an episode is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Stage {
    Train,
    Test,
}

/// Where a candidate action library came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ProposalKind {
    /// Written from scratch by ActionCreation (or a baseline's skill or policy step).
    Creation,
    /// ActionLearn rewrote or added functions.
    Update,
    /// ActionLearn wrote a note onto a function's description.
    Plan,
    /// The incumbent best library carried into the next round.
    Incumbent,
    /// The library a person gave when forking the run (`learnact fork --library`).
    Forked,
}

/// A basic action executed inside a learned call.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct SubStep {
    pub action: String,
    pub observation: String,
    pub valid: bool,
    /// A state query: it read the state and took no step; `observation` is its answer.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub lookup: bool,
}

/// What a person made of a proposal before it entered the pool or was adopted.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PersonEdit {
    /// A reviewer replaced the proposal with their own edit.
    Edited,
    /// The proposal had failed its code check after the automatic tries, and a reviewer's edit
    /// put it into shape.
    Rescued,
}

/// A proposal the engine asks a reviewer about before it enters the candidate pool.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReviewRequest {
    pub iteration: u32,
    pub candidate: u32,
    pub kind: ProposalKind,
    /// The function an Update or Plan is aimed at.
    #[serde(default)]
    pub target: Option<String>,
    /// The learner's stated reason for the failure.
    #[serde(default)]
    pub reason: Option<String>,
    /// The failed case the proposal answers: trajectory up to the failing step and its sub-steps.
    #[serde(default)]
    pub failed_case: Option<String>,
    /// The learner's test case (Update only).
    #[serde(default)]
    pub test_case: Option<String>,
    /// The action space now.
    pub current: Library,
    /// The action space if the proposal is accepted.
    pub proposed: Library,
    /// Set when a previous edit of this proposal was refused: why.
    #[serde(default)]
    pub edit_error: Option<String>,
    /// The proposal's score μ, when it was scored before the question (an iteration's winner).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mu: Option<f64>,
    /// The score of the action space now, when there is one to compare with.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub current_mu: Option<f64>,
    /// Set for a proposal that failed its code check: it can only be edited or rejected, and
    /// `proposed` is the action space unchanged.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub failed_check: Option<FailedCheck>,
    /// The modules the engine lets code import, so that a reviewer's quick check of an edit
    /// refuses what the engine refuses and nothing more (none: nothing is imported).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub allowed_imports: Vec<String>,
}

impl ReviewRequest {
    /// Names of functions the proposal would take out of the action space.
    pub fn removed_functions(&self) -> Vec<&str> {
        self.current.actions.iter().map(|a| a.name.as_str()).filter(|n| self.proposed.get(n).is_none()).collect()
    }
}

/// A reviewer's answer.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(tag = "decision", rename_all = "snake_case")]
pub enum ReviewDecision {
    Accept,
    Reject,
    /// Replace the proposal: for code proposals the Python source of all proposed functions, for
    /// a Plan the note's text.
    Edit {
        text: String,
        /// Adopt the edit without scoring it first (`best` mode; the adoption says "not scored").
        #[serde(default, skip_serializing_if = "is_false")]
        unscored: bool,
    },
}

impl ReviewDecision {
    /// An edit to be scored before it is adopted.
    pub fn edit(text: impl Into<String>) -> ReviewDecision {
        ReviewDecision::Edit { text: text.into(), unscored: false }
    }

    /// What the reviewer did, as the end of a sentence: "accepted the proposal".
    pub fn sentence(&self) -> String {
        match self {
            ReviewDecision::Accept => "accepted the proposal".into(),
            ReviewDecision::Reject => "rejected the proposal".into(),
            ReviewDecision::Edit { text, unscored } => {
                let lines = text.lines().count();
                let unscored = if *unscored { ", to be adopted without scoring" } else { "" };
                format!("replaced the proposal with their own edit ({lines} line{}{unscored})", if lines == 1 { "" } else { "s" })
            }
        }
    }
}

impl std::fmt::Display for ProposalKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            ProposalKind::Creation => "creation",
            ProposalKind::Update => "update",
            ProposalKind::Plan => "plan",
            ProposalKind::Incumbent => "incumbent",
            ProposalKind::Forked => "forked",
        })
    }
}

/// One test-stage (or evaluation) result row.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ProblemResult {
    pub problem: String,
    pub success: bool,
    pub progress: f64,
    pub steps: u32,
    pub valid_steps: u32,
    /// The plan's cost, in domains with action costs (PDDL's `total-cost`), as planners count
    /// it: see `cost_measure`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cost: Option<u64>,
    /// What `cost` counts: the sum of the actions' costs when the problem's metric minimises
    /// total-cost, else the number of actions. Absent in results written before it was recorded.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cost_measure: Option<CostMeasure>,
    /// Refusals of a line that the repeat guard had already warned about (the third and
    /// later refusals of the same line), when the guard is on.
    #[serde(default, skip_serializing_if = "is_zero_u32")]
    pub repeats: u32,
}

fn is_zero_u32(n: &u32) -> bool {
    *n == 0
}

/// The help the agent had (`--repeat-guard`, `--action-grammar`, `--valid-actions`), in a
/// run's results when any of it was on.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct AgentHelp {
    pub repeat_guard: bool,
    pub action_grammar: bool,
    pub valid_actions: bool,
    /// Whether each observation ended with the goal's conditions not yet reached.
    #[serde(default)]
    pub goal_left: bool,
    /// Whether a line that called no learned function was refused (with a library).
    #[serde(default)]
    pub learned_only: bool,
    /// What became of the grammar: honoured by the server, or why the requests went plain.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub grammar: Option<String>,
    /// Refusals past the repeat guard's warning, over the test problems.
    #[serde(default)]
    pub repeats: u32,
}

fn is_zero(n: &u64) -> bool {
    *n == 0
}

fn is_false(b: &bool) -> bool {
    !*b
}

/// Model use in one phase of a run.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct PhaseUsage {
    pub phase: Phase,
    pub calls: u64,
    pub prompt_tokens: u64,
    pub completion_tokens: u64,
    pub cost_usd: f64,
    /// Prompt tokens the servers answered from their prompt caches.
    #[serde(default)]
    pub cached_prompt_tokens: u64,
    /// Calls whose figures were counted here rather than reported by the server (estimates
    /// included).
    #[serde(default)]
    pub counted_calls: u64,
    /// Calls of those whose figures are only an estimate (no tokenizer for the model).
    #[serde(default)]
    pub estimated_calls: u64,
    /// Replies cut at the token limit.
    #[serde(default)]
    pub truncated_calls: u64,
    /// What failed and cut attempts consumed, apart from the calls' own figures above.
    #[serde(default, skip_serializing_if = "RetrySpent::is_zero")]
    pub spent_on_retries: RetrySpent,
}

/// A test problem that was not scored, and why (the model server's failure).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct NotScored {
    pub problem: String,
    /// What failed, as "not scored: …" says it: "the model server failed", "the external
    /// environment failed".
    pub what: String,
    pub reason: String,
}

/// A rate that is `null` in JSON when it was not computed.
fn nan_if_null<'de, D: serde::Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
}

impl Results {
    /// Whether every test problem was scored (the rates are the run's result).
    pub fn is_complete(&self) -> bool {
        self.not_scored.is_empty()
    }
}

/// The results of a run's test stage.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Results {
    pub env: String,
    pub method: String,
    /// The agent model's name as shown wherever results appear (`scripted` for the offline model).
    pub model: String,
    pub problems: Vec<ProblemResult>,
    /// Not computed (NaN, `null` in JSON) while problems are [`Results::not_scored`].
    #[serde(deserialize_with = "nan_if_null")]
    pub success_rate: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub progress_rate: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub step_accuracy: f64,
    /// Test problems whose episode the model server cut short: not scored, and no rate is
    /// computed while any is. Written by a run that stopped for it; `resume` runs them again.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub not_scored: Vec<NotScored>,
    /// The library the run was given rather than learned (`run ID` or a file), if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub library: Option<String>,
    /// Model calls and tokens per phase, over the whole run.
    #[serde(default)]
    pub usage: Vec<PhaseUsage>,
    /// The agent's help switches, when any was on.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub help: Option<AgentHelp>,
}

/// Everything that happens in a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum Event {
    RunStarted {
        schema: u32,
        run_id: String,
        env: String,
        method: String,
        preset: String,
        agent_model: String,
        learner_model: String,
        samples: u32,
        iterations: u32,
        seed: u64,
        review: String,
        train: Vec<String>,
        test: Vec<String>,
    },
    /// The process was restarted on this run; events before `seq` are from the earlier process.
    RunResumed {
        from_seq: u64,
    },
    PhaseStarted {
        iteration: u32,
        phase: Phase,
    },
    ModelCallStarted {
        call: u64,
        role: ModelRole,
        purpose: String,
        model: String,
        messages: Vec<Message>,
        /// The episode whose next step the call produces (agent calls inside an episode).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        episode: Option<u64>,
        /// Which of the step's samples the call is (the learner's K proposals count 0..K).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        sample: Option<u32>,
    },
    /// A piece of a streamed reply. Live only: never written to the log (the finished call
    /// carries the whole text).
    ModelToken {
        call: u64,
        text: String,
    },
    ModelCallFinished {
        call: u64,
        text: String,
        prompt_tokens: u64,
        completion_tokens: u64,
        cost_usd: f64,
        /// Answered from the record/replay cache.
        cached: bool,
        duration_ms: u64,
        /// Whether the token figures are the server's or were counted here (absent in logs
        /// written before they could be counted: those are the server's).
        #[serde(default, skip_serializing_if = "UsageSource::is_reported")]
        usage_source: UsageSource,
        /// Prompt tokens served from the server's prompt cache, where it tells.
        #[serde(default, skip_serializing_if = "is_zero")]
        cached_prompt_tokens: u64,
        /// Why the reply ended as the server said: `stop`, or `length` for a reply cut at the
        /// token limit (used as far as it goes).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        finish_reason: Option<String>,
        /// What the call's failed and cut attempts before this answer consumed.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        spent_on_retries: Option<RetrySpent>,
    },
    ModelCallFailed {
        call: u64,
        error: String,
        /// What the call's failed and cut attempts consumed (all of its attempts, here).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        spent_on_retries: Option<RetrySpent>,
    },
    /// Attempt `attempt` of the call failed for a reason that may pass (a stream cut off, a
    /// reset connection, a server error, a rate limit); it is asked again after `delay_ms`, and
    /// the text streamed so far is void.
    ModelCallRetried {
        call: u64,
        attempt: u32,
        reason: String,
        delay_ms: u64,
    },
    /// A candidate library entered the pool of iteration `iteration`.
    /// A candidate number keeps the number its proposal was reviewed under (creation: the
    /// sample; learning: the sample + 1, the incumbent being 0). The same number added again
    /// is that candidate as a person edited it, to be scored anew.
    CandidateAdded {
        iteration: u32,
        candidate: u32,
        kind: ProposalKind,
        library: Library,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        by_person: Option<PersonEdit>,
    },
    /// A learner reply that could not be used (no code, no known format, code that never ran).
    ProposalDiscarded {
        iteration: u32,
        candidate: u32,
        reason: String,
        reply: String,
    },
    ReviewRequested {
        review: u64,
        request: ReviewRequest,
    },
    ReviewDecided {
        review: u64,
        decision: ReviewDecision,
        reviewer: String,
    },
    /// Nobody answered a review within `--review-timeout`; `outcome` is what happened then
    /// (`accepted`, `rejected`, or `paused`: still waiting for a person).
    ReviewTimedOut {
        review: u64,
        waited_secs: u64,
        outcome: String,
    },
    EpisodeStarted {
        episode: u64,
        iteration: u32,
        /// The candidate library the episode uses (none for the test stage of a baseline).
        candidate: Option<u32>,
        stage: Stage,
        problem: String,
        goal: String,
        observation: String,
        max_steps: u32,
    },
    EpisodeStep {
        episode: u64,
        step: u32,
        /// The agent's whole reply.
        reply: String,
        /// The action parsed from it.
        action: String,
        observation: String,
        valid: bool,
        progress: f64,
        #[serde(default)]
        substeps: Vec<SubStep>,
        /// A Python error or sandbox failure of a learned call.
        #[serde(default)]
        error: Option<String>,
    },
    EpisodeFinished {
        episode: u64,
        success: bool,
        steps: u32,
        valid_steps: u32,
        progress: f64,
        /// Set when a model call failed for good and ended the episode before its step limit:
        /// why. The episode counts as failed; the run went on.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        failure: Option<String>,
        /// The cost of the actions taken, in domains with action costs (PDDL's `total-cost`).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        cost: Option<u64>,
    },
    /// The episode was cut short because a process outside learnact failed: the model server (a
    /// malformed or empty answer, a reply cut on every try, a refused or reset connection, no
    /// answer in time) or an external environment's process (it exited, stopped answering, or
    /// garbled its reply). It is not scored, no score is computed with it, and the run stops
    /// once the episodes beside it are done. `resume` runs it again; an `episode_finished` of the same episode later in the log
    /// replaces this.
    EpisodeNotScored {
        episode: u64,
        /// The failure, one sentence that names the process.
        reason: String,
    },
    CandidateScored {
        iteration: u32,
        candidate: u32,
        p_succ: f64,
        p_stepacc: f64,
        mu: f64,
    },
    /// The best candidate of an iteration, adopted as the action space.
    LibraryAdopted {
        iteration: u32,
        candidate: u32,
        version: u32,
        /// The adopted candidate's score, when it was scored before it was adopted (not for a
        /// Reflexion policy, which is adopted before its episodes run, nor for Voyager's skills,
        /// verified by one program's success, nor for a person's edit adopted `unscored`).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        mu: Option<f64>,
        library: Library,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        by_person: Option<PersonEdit>,
        /// A person's edit adopted without scoring it, as they chose.
        #[serde(default, skip_serializing_if = "is_false")]
        unscored: bool,
    },
    /// The library in use was chosen again over the round's proposals: no new version. `mu` is
    /// its score this round; `proposals` the others' (candidate, μ), best first.
    LibraryKept {
        iteration: u32,
        version: u32,
        mu: f64,
        proposals: Vec<(u32, f64)>,
    },
    /// The library a run was given to test instead of learning one (`eval SOURCE --model`).
    LibraryGiven {
        /// Where it came from: `run ID` or a file's path.
        source: String,
        library: Library,
    },
    ErrorCaseSelected {
        iteration: u32,
        episode: u64,
        step: u32,
        /// The failing atomic sub-step inside the learned call, from 0.
        substep: Option<u32>,
        function: String,
        info: String,
    },
    /// No training episode failed at a learned call: learning stops early.
    LearningConverged {
        iteration: u32,
    },
    /// Free text worth showing (a retry, a skipped step).
    Notice {
        message: String,
    },
    RunFinished {
        results: Results,
    },
    /// The run stopped on an error; it can be resumed.
    RunFailed {
        error: String,
    },
    /// The run's budget (logged when a run starts with one, and again whenever a resume
    /// changes it).
    BudgetSet {
        budget: Budget,
    },
    /// The run stopped at a limit of its budget; it can be resumed with a larger one.
    BudgetReached {
        limit: BudgetLimit,
        budget: Budget,
        spent: Spend,
    },
    /// This run is a fork: the events before this one are its parent's, up to the start of
    /// iteration `iteration`; what follows is the fork's own.
    RunForked {
        /// The parent's run directory, as given to `learnact fork`.
        parent: String,
        parent_run_id: String,
        iteration: u32,
        /// How many of the parent's events were taken over.
        parent_events: u64,
        /// The library file the fork starts from (inside the fork's directory), if one was given.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        library: Option<String>,
    },
}

impl Event {
    /// Whether the event goes into the durable log (live-only events do not).
    pub fn is_durable(&self) -> bool {
        !matches!(self, Event::ModelToken { .. })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn records_round_trip_as_flat_json() {
        let record = EventRecord { seq: 3, time_ms: 1_700_000_000_000, event: Event::PhaseStarted { iteration: 1, phase: Phase::Solve } };
        let line = serde_json::to_string(&record).unwrap();
        assert_eq!(line, r#"{"seq":3,"time_ms":1700000000000,"type":"phase_started","iteration":1,"phase":"solve"}"#);
        let back: EventRecord = serde_json::from_str(&line).unwrap();
        assert_eq!(back, record);
    }

    #[test]
    fn an_episode_from_an_older_log_has_no_failure_and_a_retry_round_trips() {
        let old = r#"{"seq":4,"time_ms":1,"type":"episode_finished","episode":7,"success":false,"steps":3,"valid_steps":1,"progress":0.5}"#;
        let back: EventRecord = serde_json::from_str(old).unwrap();
        assert!(matches!(&back.event, Event::EpisodeFinished { failure: None, steps: 3, .. }), "{back:?}");
        assert_eq!(serde_json::to_string(&back).unwrap(), old, "an episode without a failure is written as before");
        let retried = EventRecord { seq: 5, time_ms: 2, event: Event::ModelCallRetried { call: 1, attempt: 2, reason: "reset".into(), delay_ms: 900 } };
        let line = serde_json::to_string(&retried).unwrap();
        assert_eq!(line, r#"{"seq":5,"time_ms":2,"type":"model_call_retried","call":1,"attempt":2,"reason":"reset","delay_ms":900}"#);
        assert_eq!(serde_json::from_str::<EventRecord>(&line).unwrap(), retried);
    }

    #[test]
    fn a_finished_call_from_an_older_log_loads_as_reported() {
        let old = r#"{"seq":9,"time_ms":1,"type":"model_call_finished","call":4,"text":"hi","prompt_tokens":10,"completion_tokens":2,"cost_usd":0.0,"cached":false,"duration_ms":5}"#;
        let back: EventRecord = serde_json::from_str(old).unwrap();
        let Event::ModelCallFinished { usage_source, cached_prompt_tokens, finish_reason, .. } = &back.event else { panic!("{back:?}") };
        assert_eq!((*usage_source, *cached_prompt_tokens, finish_reason.clone()), (UsageSource::Reported, 0, None));
        assert_eq!(serde_json::to_string(&back).unwrap(), old, "reported figures are written as before");
        let counted = Event::ModelCallFinished {
            call: 4,
            text: "hi".into(),
            prompt_tokens: 10,
            completion_tokens: 2,
            cost_usd: 0.0,
            cached: false,
            duration_ms: 5,
            usage_source: UsageSource::Counted,
            cached_prompt_tokens: 3,
            finish_reason: Some("length".into()),
            spent_on_retries: None,
        };
        let line = serde_json::to_string(&counted).unwrap();
        assert!(line.contains(r#""usage_source":"counted","cached_prompt_tokens":3,"finish_reason":"length""#), "{line}");
        assert_eq!(serde_json::from_str::<Event>(&line).unwrap(), counted);
    }

    #[test]
    fn review_decisions_are_tagged() {
        let edit = ReviewDecision::edit("def f():\n    pass\n");
        let json = serde_json::to_string(&edit).unwrap();
        assert!(json.starts_with(r#"{"decision":"edit""#));
        assert_eq!(serde_json::from_str::<ReviewDecision>(&json).unwrap(), edit);
    }

    #[test]
    fn module_source_joins_functions() {
        let lib = Library {
            actions: vec![
                LearnedAction { name: "a".into(), source: "def a():\n    pass\n\n".into(), description: String::new(), notes: vec![] },
                LearnedAction { name: "b".into(), source: "def b():\n    pass".into(), description: String::new(), notes: vec![] },
            ],
            ..Library::default()
        };
        assert_eq!(lib.module_source(), "def a():\n    pass\n\n\ndef b():\n    pass\n");
    }
}
