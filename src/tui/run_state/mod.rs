//! The run as the UI knows it: every engine event folded into plain data (episodes with their
//! steps, model calls, candidate libraries, adopted versions, decisions, results). Pure and
//! deterministic, so `show` (replaying a log), `--follow` (tailing one) and a live run build
//! exactly the same state, and tests can assert on it without a terminal.
//!
//! Streaming replies go to the episode `ModelCallStarted` names. Logs written before calls
//! named their episode (event schema 2 and older) are tied by a documented rule instead (see
//! `guess_agent_call`).

mod guess;
mod history;
mod names;
mod reduce;

use std::collections::HashMap;

use crate::llm::budget::{Budget, Spend};
use crate::llm::types::{Message, UsageSource};
use crate::run::compare::ReviewTally;
use crate::run::events::{Library, ModelRole, PersonEdit, Phase, ProposalKind, Results, ReviewDecision, ReviewRequest, Stage, SubStep};
use crate::run::names::{candidate_letter, proposal_name, EpisodeNames};

pub use history::{decision_line, decision_text, review_summary};
pub use names::{kind_name, phase_name};

/// Header facts from `RunStarted`.
#[derive(Debug, Clone, Default)]
pub struct RunInfo {
    pub run_id: String,
    pub env: String,
    pub method: String,
    pub preset: String,
    pub agent_model: String,
    pub learner_model: String,
    pub samples: u32,
    pub iterations: u32,
    pub seed: u64,
    pub review: String,
    pub train: Vec<String>,
    pub test: Vec<String>,
}

#[derive(Debug, Clone, PartialEq)]
pub enum RunStatus {
    /// No `RunStarted` yet.
    Waiting,
    Running,
    Finished,
    Failed(String),
    /// Stopped at a limit of its budget (the sentence says which); resumable.
    OverBudget(String),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CallStatus {
    Streaming,
    Done,
    Failed,
}

/// One model call with its prompt and (streamed or final) reply.
#[derive(Debug, Clone)]
pub struct ModelCall {
    pub id: u64,
    pub role: ModelRole,
    pub purpose: String,
    pub model: String,
    pub messages: Vec<Message>,
    pub reply: String,
    pub status: CallStatus,
    pub error: Option<String>,
    pub prompt_tokens: u64,
    pub completion_tokens: u64,
    pub cost_usd: f64,
    pub cached: bool,
    pub duration_ms: u64,
    /// Whether the token figures are the server's or were counted here.
    pub usage_source: UsageSource,
    pub cached_prompt_tokens: u64,
    /// `length` when the reply was cut at the token limit.
    pub finish_reason: Option<String>,
    /// The episode whose next step this agent call produces.
    pub episode: Option<u64>,
    /// Which of its step's samples the call is (absent in older logs).
    pub sample: Option<u32>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EpisodeStatus {
    Running,
    Solved,
    Failed,
    /// Cut short because the model server failed: not scored (resume runs it again).
    NotScored,
}

/// One agent step as the engine recorded it.
#[derive(Debug, Clone)]
pub struct Step {
    pub step: u32,
    pub reply: String,
    pub action: String,
    pub observation: String,
    pub valid: bool,
    pub progress: f64,
    pub substeps: Vec<SubStep>,
    pub error: Option<String>,
}

impl Step {
    /// Whether the step is a learned-action call (it has atomic sub-steps or a Python error).
    pub fn is_learned_call(&self) -> bool {
        !self.substeps.is_empty() || self.error.is_some()
    }
    /// The first failing sub-step, if any.
    pub fn failing_substep(&self) -> Option<usize> {
        self.substeps.iter().position(|s| !s.valid)
    }
}

#[derive(Debug, Clone)]
pub struct Episode {
    pub id: u64,
    /// What people see: `p03 · episode 2` (never the id).
    pub name: String,
    /// The candidate was a person's edit when the episode began (it scores the edit).
    pub edited: bool,
    pub iteration: u32,
    pub candidate: Option<u32>,
    pub stage: Stage,
    pub problem: String,
    pub goal: String,
    pub observation: String,
    pub max_steps: u32,
    pub steps: Vec<Step>,
    pub status: EpisodeStatus,
    pub valid_steps: u32,
    pub progress: f64,
    /// The agent call now streaming this episode's next step.
    pub live_call: Option<u64>,
    /// Set by `ErrorCaseSelected`: (index into `steps`, failing sub-step).
    pub error_case: Option<(usize, Option<u32>)>,
    /// Why the episode is not scored (`EpisodeNotScored`): the sentence naming the process
    /// outside learnact that failed.
    pub not_scored: Option<String>,
}

impl Episode {
    pub fn step_accuracy(&self) -> Option<f64> {
        let n = self.steps.len();
        if n == 0 {
            return None;
        }
        let valid = if self.status == EpisodeStatus::Running { self.steps.iter().filter(|s| s.valid).count() as u32 } else { self.valid_steps };
        Some(valid as f64 / n as f64)
    }
    /// The step to highlight as "the" failure: the selected error case, else the first invalid step.
    pub fn failing_step(&self) -> Option<usize> {
        self.error_case.map(|(s, _)| s).or_else(|| self.steps.iter().position(|s| !s.valid))
    }
}

/// A candidate library of one iteration with its score, under the number it was proposed
/// with. A rejected proposal stays listed, marked.
#[derive(Debug, Clone)]
pub struct Candidate {
    pub iteration: u32,
    pub candidate: u32,
    pub kind: ProposalKind,
    pub library: Library,
    pub score: Option<Score>,
    pub adopted: bool,
    /// A reviewer rejected it (in `each` mode before it was scored, in `best` mode after).
    pub rejected: bool,
    /// A person's edit replaced the proposal (or rescued one that failed its check).
    pub by_person: Option<PersonEdit>,
    /// The proposal's own score before a person's edit replaced it (`best` mode).
    pub score_before_edit: Option<Score>,
    /// A person's edit adopted without scoring, as they chose: it has no score of its own.
    pub unscored: bool,
}

impl Candidate {
    /// `B`, `B ✎` for a person's edit.
    pub fn label(&self) -> String {
        let mark = match self.by_person {
            Some(PersonEdit::Edited) => " ✎",
            Some(PersonEdit::Rescued) => " ✚",
            None => "",
        };
        format!("{}{mark}", candidate_letter(self.candidate))
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Score {
    pub p_succ: f64,
    pub p_stepacc: f64,
    pub mu: f64,
}

/// An adopted action space (`LibraryAdopted`), the library screen's version history.
#[derive(Debug, Clone)]
pub struct LibraryVersion {
    pub version: u32,
    pub iteration: u32,
    pub candidate: u32,
    /// None for a library adopted without a score (Reflexion, Voyager).
    pub mu: Option<f64>,
    /// A library the run was given to use, not one it learned.
    pub given: bool,
    pub library: Library,
    pub by_person: Option<PersonEdit>,
    /// Adopted without scoring, as a person chose (`mu` means nothing then).
    pub unscored: bool,
}

impl LibraryVersion {
    /// `μ 1.50`, or `not scored`.
    pub fn mu_text(&self) -> String {
        match self.mu {
            _ if self.unscored => "not scored".into(),
            Some(mu) => format!("μ {mu:.2}"),
            None => "μ –".into(),
        }
    }
}

/// A review as recorded in the log: the request and, once made, the decision.
#[derive(Debug, Clone)]
pub struct ReviewRecord {
    pub review: u64,
    pub request: ReviewRequest,
    pub decision: Option<(ReviewDecision, String)>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HistoryKind {
    Phase,
    Adopted,
    Decision,
    Discarded,
    ErrorCase,
    Notice,
    Problem,
    /// Where a forked run's own events begin.
    Fork,
}

/// One line of the run history screen.
#[derive(Debug, Clone)]
pub struct HistoryEntry {
    pub time_ms: u64,
    pub kind: HistoryKind,
    pub text: String,
}

/// The whole run, folded from its events.
#[derive(Debug, Clone)]
pub struct RunState {
    pub info: Option<RunInfo>,
    pub status: RunStatus,
    pub schema: Option<u32>,
    pub started_ms: Option<u64>,
    pub last_event_ms: u64,
    pub iteration: u32,
    pub phase: Option<Phase>,
    pub calls: Vec<ModelCall>,
    call_index: HashMap<u64, usize>,
    pub prompt_tokens: u64,
    pub completion_tokens: u64,
    pub cost_usd: f64,
    /// Finished calls whose token figures were counted here, not reported by the server.
    pub counted_calls: u64,
    pub episodes: Vec<Episode>,
    episode_index: HashMap<u64, usize>,
    episode_names: EpisodeNames,
    pub candidates: Vec<Candidate>,
    pub versions: Vec<LibraryVersion>,
    pub reviews: Vec<ReviewRecord>,
    /// Proposals discarded before any review: (iteration, candidate).
    pub discarded: std::collections::HashSet<(u32, u32)>,
    pub history: Vec<HistoryEntry>,
    pub results: Option<Results>,
    pub converged: bool,
    pub resumed: bool,
    /// The run's budget, when it has one.
    pub budget: Option<Budget>,
    /// What counts against the budget: calls a model answered (not the cache), from the fork
    /// point on for a fork.
    pub budget_spent: Spend,
    /// For a fork: the parent's run id and the iteration it forked at.
    pub forked: Option<(String, u32)>,
    /// Events applied so far (durable and live); a cheap change counter for caches.
    pub revision: u64,
    /// Reviews decided in this UI: their history line is written when the key is pressed, so
    /// the engine's `ReviewDecided` echo does not add a second one.
    pub decided_here: std::collections::HashSet<u64>,
}

impl Default for RunState {
    fn default() -> Self {
        RunState {
            info: None,
            status: RunStatus::Waiting,
            schema: None,
            started_ms: None,
            last_event_ms: 0,
            iteration: 0,
            phase: None,
            calls: Vec::new(),
            call_index: HashMap::new(),
            prompt_tokens: 0,
            completion_tokens: 0,
            cost_usd: 0.0,
            counted_calls: 0,
            episodes: Vec::new(),
            episode_index: HashMap::new(),
            episode_names: EpisodeNames::default(),
            candidates: Vec::new(),
            versions: Vec::new(),
            reviews: Vec::new(),
            discarded: Default::default(),
            history: Vec::new(),
            results: None,
            converged: false,
            resumed: false,
            budget: None,
            budget_spent: Spend::default(),
            forked: None,
            revision: 0,
            decided_here: Default::default(),
        }
    }
}

impl RunState {
    pub fn episode(&self, id: u64) -> Option<&Episode> {
        self.episode_index.get(&id).map(|&i| &self.episodes[i])
    }
    /// What a review is about, for people (`iteration 1 · candidate B`; never the review's id).
    pub fn review_name(&self, review: u64) -> String {
        self.reviews.iter().find(|r| r.review == review).map(|r| proposal_name(r.request.iteration, r.request.candidate)).unwrap_or_else(|| "a review".into())
    }

    /// An episode's short name for people (`p03 · episode 2`).
    pub fn episode_name(&self, id: u64) -> String {
        self.episode_names.name(id)
    }

    /// What people decided in this run's reviews, counted as `compare` counts them.
    pub fn review_tally(&self) -> ReviewTally {
        let mut settled: HashMap<(u32, u32), &ReviewDecision> = HashMap::new();
        for r in &self.reviews {
            let key = (r.request.iteration, r.request.candidate);
            match &r.decision {
                Some((d, _)) => {
                    settled.insert(key, d);
                }
                None => {
                    settled.remove(&key);
                }
            }
        }
        let asked: std::collections::HashSet<(u32, u32)> = self.reviews.iter().map(|r| (r.request.iteration, r.request.candidate)).collect();
        let person = |kind| self.candidates.iter().filter(|c| c.by_person == Some(kind)).count();
        ReviewTally {
            asked: asked.len(),
            accepted: settled.values().filter(|d| matches!(d, ReviewDecision::Accept)).count(),
            rejected: settled.values().filter(|d| matches!(d, ReviewDecision::Reject)).count(),
            edited: person(PersonEdit::Edited),
            rescued: person(PersonEdit::Rescued),
        }
    }

    /// How many proposals of `iteration` still wait for a decision, counting those `waiting`
    /// now (candidate numbers). In review mode `each` the engine asks about every sample of
    /// the iteration in turn (creation numbers them from 0, learning from 1, after the
    /// incumbent), so the count includes the samples it has yet to ask about, less those
    /// discarded or decided; in other modes only the waiting ones are known.
    pub fn proposals_left(&self, iteration: u32, waiting: &std::collections::BTreeSet<u32>) -> usize {
        let Some(info) = self.info.as_ref().filter(|i| i.review == "each") else { return waiting.len() };
        let numbers = if iteration == 0 { 0..info.samples } else { 1..info.samples + 1 };
        let decided = |n: u32| {
            let latest = self.reviews.iter().rev().find(|r| (r.request.iteration, r.request.candidate) == (iteration, n));
            latest.is_some_and(|r| r.decision.is_some())
        };
        numbers.filter(|n| waiting.contains(n) || !(self.discarded.contains(&(iteration, *n)) || decided(*n))).count()
    }

    pub fn call(&self, id: u64) -> Option<&ModelCall> {
        self.call_index.get(&id).map(|&i| &self.calls[i])
    }

    /// The adopted library the run uses now (the newest version), if any.
    pub fn current_library(&self) -> Option<&LibraryVersion> {
        self.versions.last()
    }

    /// The best μ of each iteration that has scores: (iteration, μ).
    /// The best μ of each iteration's candidates; none for an iteration whose library a person
    /// adopted without scoring (its other candidates' μ is not what it adopted).
    pub fn best_mu_per_iteration(&self) -> Vec<(u32, f64)> {
        let unscored = self.unscored_iterations();
        let mut best: Vec<(u32, f64)> = Vec::new();
        for c in self.candidates.iter().filter(|c| !unscored.contains(&c.iteration)) {
            let Some(s) = c.score else { continue };
            match best.iter_mut().find(|(i, _)| *i == c.iteration) {
                Some((_, m)) => *m = m.max(s.mu),
                None => best.push((c.iteration, s.mu)),
            }
        }
        best.sort_by_key(|(i, _)| *i);
        best
    }

    /// Iterations whose library a person adopted without scoring, in order.
    pub fn unscored_iterations(&self) -> Vec<u32> {
        let mut its: Vec<u32> = self.candidates.iter().filter(|c| c.adopted && c.unscored).map(|c| c.iteration).collect();
        its.sort_unstable();
        its.dedup();
        its
    }

    pub fn push_history(&mut self, time_ms: u64, kind: HistoryKind, text: String) {
        self.history.push(HistoryEntry { time_ms, kind, text });
    }
}
