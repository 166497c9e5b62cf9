//! The settings of a run: which method, which preset of the algorithm's choices, the models,
//! and every number the original code hard-wired. The whole struct is written to `run.toml`
//! (without secrets), which is all `resume` needs.

use serde::{Deserialize, Serialize};

use crate::agent::UsageExample;
use crate::env::problem_set::ProblemSet;
use crate::env::Dialect;
use crate::llm::budget::Budget;

use super::given::GivenLibrary;
use super::review::ReviewMode;
use super::review_rules::{OnTimeout, ReviewRule};

/// The learning method or baseline.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Method {
    Learnact,
    Act,
    React,
    #[serde(rename = "act+reflexion")]
    ActReflexion,
    #[serde(rename = "react+reflexion")]
    ReactReflexion,
    Codeaspolicy,
    Voyager,
    /// Not a method a run is started with: the record of an outside agent's play through
    /// `learnact mcp` (the client's connection is the run). Not in [`Method::ALL`].
    Mcp,
}

impl Method {
    pub const ALL: [Method; 7] =
        [Method::Learnact, Method::Act, Method::React, Method::ActReflexion, Method::ReactReflexion, Method::Codeaspolicy, Method::Voyager];

    pub fn name(self) -> &'static str {
        match self {
            Method::Learnact => "learnact",
            Method::Act => "act",
            Method::React => "react",
            Method::ActReflexion => "act+reflexion",
            Method::ReactReflexion => "react+reflexion",
            Method::Codeaspolicy => "codeaspolicy",
            Method::Voyager => "voyager",
            Method::Mcp => "mcp",
        }
    }

    pub fn parse(s: &str) -> Option<Method> {
        Method::ALL.into_iter().find(|m| m.name() == s.trim())
    }

    /// Whether the agent thinks before acting (ReAct style).
    pub fn reacts(self) -> bool {
        matches!(self, Method::React | Method::ReactReflexion)
    }
}

impl std::fmt::Display for Method {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Named sets of the algorithm's choices.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Preset {
    /// Our defaults, which fix the original code's quirks.
    #[default]
    Improved,
    /// The original code's choices, for reproducing the paper.
    LearnactPaper,
}

impl std::fmt::Display for Preset {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Preset::Improved => "improved",
            Preset::LearnactPaper => "learnact-paper",
        })
    }
}

/// The paper's ablations of LearnAct (its two ablation tables: the form of actions, and the
/// learning method), each one part of the method left out.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Ablation {
    /// The agent sees the learned functions' signatures without descriptions (none are written).
    NoDescriptions,
    /// No usage example of the learned functions is written or shown to the agent.
    NoUsage,
    /// ActionCreation's K samples and the choice of the best, with no ActionLearn.
    SamplingOnly,
    /// ActionLearn writes notes only; functions are never rewritten.
    NoUpdates,
    /// ActionLearn rewrites functions only; no notes are written.
    NoNotes,
    /// One sample (K = 1) in ActionCreation and in every ActionLearn step.
    NoSampling,
}

impl Ablation {
    pub const ALL: [Ablation; 6] =
        [Ablation::NoDescriptions, Ablation::NoUsage, Ablation::SamplingOnly, Ablation::NoUpdates, Ablation::NoNotes, Ablation::NoSampling];

    pub fn name(self) -> &'static str {
        match self {
            Ablation::NoDescriptions => "no-descriptions",
            Ablation::NoUsage => "no-usage",
            Ablation::SamplingOnly => "sampling-only",
            Ablation::NoUpdates => "no-updates",
            Ablation::NoNotes => "no-notes",
            Ablation::NoSampling => "no-sampling",
        }
    }

    pub fn parse(s: &str) -> Option<Ablation> {
        Ablation::ALL.into_iter().find(|a| a.name() == s.trim())
    }

    /// What is left out, as the paper's tables name it.
    pub fn summary(self) -> &'static str {
        match self {
            Ablation::NoDescriptions => "without descriptions of the learned functions",
            Ablation::NoUsage => "without a usage example",
            Ablation::SamplingOnly => "sampling only: the best of K created libraries, no learning iterations",
            Ablation::NoUpdates => "without updating functions: learning writes notes only",
            Ablation::NoNotes => "without notes: learning rewrites functions only",
            Ablation::NoSampling => "without sampling: K = 1",
        }
    }

    /// Which improvements ActionLearn may propose under `ablation`.
    pub fn improvement_kinds(ablation: Option<Ablation>) -> ImprovementKinds {
        match ablation {
            Some(Ablation::NoUpdates) => ImprovementKinds::Plan,
            Some(Ablation::NoNotes) => ImprovementKinds::Update,
            _ => ImprovementKinds::Both,
        }
    }
}

/// Which improvements ActionLearn may propose in a run: both kinds, or the one an ablation
/// leaves. It is written as the learning prompt's `kinds` (`both`, `update`, `plan`), the words
/// the template and recorded prompt contexts hold.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ImprovementKinds {
    /// Updates (rewritten functions) and Plans (notes on a function).
    Both,
    /// Updates only: notes are not used.
    Update,
    /// Plans only: functions are not rewritten.
    Plan,
}

impl ImprovementKinds {
    /// Whether notes on functions are part of the run.
    pub fn has_notes(self) -> bool {
        self != ImprovementKinds::Update
    }
}

impl std::fmt::Display for Ablation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// How a candidate is scored.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Scoring {
    /// μ = success rate + share of valid steps, where a learned call counts as invalid when any
    /// of its sub-steps failed.
    SuccessPlusStepAccuracy,
    /// The original code's `step_correction_call_ratio_success` (its planning domains):
    /// success + (valid learned calls / learned calls) + (valid learned calls / all steps),
    /// judging a learned call by its last sub-step only.
    OriginalCallRatio,
    /// The original code's `call_ratio_success` (its ALFWorld runs): success + (valid learned
    /// calls / all steps), judging a learned call by its last sub-step only.
    OriginalCallRatioSuccess,
}

impl Scoring {
    /// Whether a learned call counts as valid when its last sub-step is, whatever failed
    /// before it (the original looks only at the call's final observation).
    pub fn judges_last_substep(self) -> bool {
        matches!(self, Scoring::OriginalCallRatio | Scoring::OriginalCallRatioSuccess)
    }
}

/// The help switches a run is asked for (`--repeat-guard`, `--action-grammar`,
/// `--valid-actions`, or a bench row's `+repeat-guard`): `None` keeps the preset's choice.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct HelpChoice {
    pub repeat_guard: Option<bool>,
    pub action_grammar: Option<bool>,
    pub valid_actions: Option<bool>,
    pub goal_left: Option<bool>,
    pub learned_only: Option<bool>,
}

impl HelpChoice {
    /// The switches named on top of `lower` (a bench row's over the bench's flags).
    pub fn over(self, lower: HelpChoice) -> HelpChoice {
        HelpChoice {
            repeat_guard: self.repeat_guard.or(lower.repeat_guard),
            action_grammar: self.action_grammar.or(lower.action_grammar),
            valid_actions: self.valid_actions.or(lower.valid_actions),
            goal_left: self.goal_left.or(lower.goal_left),
            learned_only: self.learned_only.or(lower.learned_only),
        }
    }

    pub fn apply(self, settings: &mut RunSettings) {
        settings.repeat_guard = self.repeat_guard.unwrap_or(settings.repeat_guard);
        settings.action_grammar = self.action_grammar.unwrap_or(settings.action_grammar);
        settings.valid_actions = self.valid_actions.unwrap_or(settings.valid_actions);
        settings.goal_left = self.goal_left.unwrap_or(settings.goal_left);
        settings.learned_only = self.learned_only.unwrap_or(settings.learned_only);
    }

    /// Reads one switch of a bench row: `repeat-guard`, `action-grammar`, `valid-actions`,
    /// or one of them after `no-` (off). False for any other name.
    pub fn set(&mut self, name: &str) -> bool {
        let (on, switch) = match name.strip_prefix("no-") {
            Some(rest) => (false, rest),
            None => (true, name),
        };
        match switch {
            "repeat-guard" => self.repeat_guard = Some(on),
            "action-grammar" => self.action_grammar = Some(on),
            "valid-actions" => self.valid_actions = Some(on),
            "goal-left" => self.goal_left = Some(on),
            "learned-only" => self.learned_only = Some(on),
            _ => return false,
        }
        true
    }
}

/// The family of an environment, which the original code configured separately (A7 of the
/// reference): the household game, or PDDL planning (any other domain).
pub fn is_household(env: &str) -> bool {
    env == "alfworld" || env.starts_with("alfworld-")
}

/// An `f32` setting as a person wrote it: `0.7`, not the `0.699999988079071` its widening to
/// the f64 of TOML and JSON would give.
fn as_written<S: serde::Serializer>(value: &f32, serializer: S) -> Result<S::Ok, S::Error> {
    let shortest: f64 = value.to_string().parse().unwrap_or(f64::from(*value));
    serializer.serialize_f64(shortest)
}

/// One model role as configured (no secrets).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelChoice {
    pub model: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub base_url: Option<String>,
    #[serde(serialize_with = "as_written")]
    pub temperature: f32,
    #[serde(serialize_with = "as_written")]
    pub top_p: f32,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_tokens: Option<u32>,
    #[serde(default)]
    pub stop: Vec<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    /// The context window in tokens, when it is set rather than known from the model's name.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub context_window: Option<u64>,
    /// A reasoning model's allowance of hidden reasoning tokens on top of `max_tokens` (set
    /// for reasoning models only; a run written before it has none and gets the default).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reasoning_allowance: Option<u32>,
}

/// The agent writes one line a turn, so its reply ends where the environment would answer;
/// without a stop a model goes on to invent observations and whole trajectories.
pub const AGENT_STOP: [&str; 2] = ["\nObservation", "\nObs:"];
/// One line of action, or a short thought, fits well within this.
pub const AGENT_MAX_TOKENS: u32 = 256;
/// The learner writes whole functions; this bounds a reply that never ends.
pub const LEARNER_MAX_TOKENS: u32 = 2048;
/// CodeAsPolicy's agent writes one whole program a problem, as long as the learner's code.
pub const PROGRAM_MAX_TOKENS: u32 = LEARNER_MAX_TOKENS;

impl ModelChoice {
    /// The offline model without role limits (tests and fixtures; runs get the role defaults
    /// through the command line's model settings).
    pub fn scripted() -> ModelChoice {
        ModelChoice {
            model: "scripted".into(),
            base_url: None,
            temperature: 0.0,
            top_p: 1.0,
            max_tokens: None,
            stop: vec![],
            seed: None,
            context_window: None,
            reasoning_allowance: None,
        }
    }

    /// The context window: as set, else known from the model's name.
    pub fn window(&self) -> Option<u64> {
        self.context_window.or_else(|| crate::llm::tokens::known_context_window(&self.model))
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunSettings {
    pub run_id: String,
    pub env: String,
    pub dialect: Dialect,
    pub method: Method,
    pub preset: Preset,
    pub agent: ModelChoice,
    pub learner: ModelChoice,
    /// K: samples per creation and per learning step.
    pub samples: u32,
    /// Learning iterations (ActionLearn rounds); the paper's best is 2.
    pub iterations: u32,
    pub seed: u64,
    pub review: ReviewMode,
    pub train: Vec<String>,
    pub test: Vec<String>,
    pub learn_max_steps: u32,
    pub test_max_steps: u32,
    /// How many earlier turns the agent prompt shows.
    pub memory: usize,
    /// Tries for learner code that fails to run (the first try included).
    pub code_tries: u32,
    /// Temperature of the learner's K samples.
    #[serde(serialize_with = "as_written")]
    pub sample_temperature: f32,
    pub scoring: Scoring,
    /// Plan notes go to the function the reply names (else to the function that failed).
    pub note_to_named_function: bool,
    /// When no learned call failed, learn from the first failed basic step of an unsolved
    /// episode (the original learns only from failed learned calls).
    #[serde(default = "yes")]
    pub learn_from_basic_failures: bool,
    /// ActionCreation shows the environment's own example functions, as the original code did
    /// (its `tool_example`); otherwise an example from another task, so that a copy of it
    /// fails the name check instead of passing for the learner's own work.
    #[serde(default)]
    pub creation_example_from_env: bool,
    /// Learned functions may read the state through the environment's queries before they
    /// act (`clear('b1')`, `objects('ball')`); the original's functions are open-loop. Runs
    /// written before queries existed had none.
    #[serde(default)]
    pub state_queries: bool,
    /// The code check refuses functions that cannot be actions: one that reaches no basic
    /// action or learned function, a copy of a basic action under another spelling, and one
    /// named like a state query. The original accepts them; a run written before this check
    /// existed reads as without it.
    #[serde(default)]
    pub refuse_non_actions: bool,
    /// The code check leaves out stubs of given names (a basic action or state query restated
    /// with an empty body, `def Pickup(block): pass`) instead of refusing the answer for
    /// redefining a basic action. Small models copy the API they were shown that way above their
    /// own functions. The paper preset refuses them as before; a run written before this
    /// existed reads as without it.
    #[serde(default)]
    pub drop_restated_stubs: bool,
    /// A library given to the run instead of learned (`eval SOURCE --model M`, `bench
    /// --library`): the run only tests it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub given_library: Option<GivenLibrary>,
    /// The part of LearnAct this run leaves out, if any (the paper's ablations).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ablation: Option<Ablation>,
    /// Simulated latency of the scripted model per call, in milliseconds.
    #[serde(default)]
    pub scripted_latency_ms: u64,
    /// Where the agent prompt shows the library's usage example.
    #[serde(default)]
    pub usage_example: UsageExample,
    /// Help for small agents, each for the agent of every method of the run: the second
    /// refusal of the same line says it was refused before and why (the later ones are
    /// counted).
    #[serde(default)]
    pub repeat_guard: bool,
    /// The agent's line is held to a grammar of the calls it may write, where its server
    /// honours one (a probe finds out; otherwise plain requests, with a notice).
    #[serde(default)]
    pub action_grammar: bool,
    /// The basic actions valid now are listed after the latest observation (and, with the
    /// grammar, are the only basic calls the line may be).
    #[serde(default)]
    pub valid_actions: bool,
    /// Each observation ends with the goal's conditions that do not hold yet, where the world
    /// can tell them (PDDL, clean dialect).
    #[serde(default)]
    pub goal_left: bool,
    /// With a library, the agent's line must call a learned function: another line is not
    /// run, and the grammar (where on) offers only learned calls. Nothing changes without one.
    #[serde(default)]
    pub learned_only: bool,
    /// How long a review may wait for a person before `on_timeout` applies (none: forever).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub review_timeout_secs: Option<u64>,
    #[serde(default)]
    pub on_timeout: OnTimeout,
    /// Rules that decide some proposals without asking (first match wins).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub review_rules: Vec<ReviewRule>,
    /// Problems read from a folder (`--problems DIR`) with their paths and content hashes;
    /// absent when the run uses a shipped environment's own problems.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub problem_set: Option<ProblemSet>,
    /// Limits of model use (`[budget]` in `run.toml`); a resume may raise them.
    #[serde(default, skip_serializing_if = "Budget::is_unlimited")]
    pub budget: Budget,
    /// Set when the run is a fork of another (`[fork]` in `run.toml`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fork: Option<ForkOrigin>,
}

/// Where a forked run comes from: its parent and the point it forked at. The fork's
/// `events.jsonl` begins with the parent's first `parent_events` events (then a `run_forked`
/// event), and its model cache begins as a copy of the parent's.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ForkOrigin {
    /// The parent's run directory, as given to `learnact fork`.
    pub parent: String,
    pub parent_run_id: String,
    /// The iteration the fork starts again (the parent's events before its start are kept).
    pub iteration: u32,
    pub parent_events: u64,
    /// The library file the fork starts from, relative to the fork's directory; none when it
    /// starts from the parent's library at that point.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub library: Option<String>,
}

fn yes() -> bool {
    true
}

impl RunSettings {
    /// Settings for `method` on `env` with a preset's choices; `train`/`all` are the
    /// environment's default split and all its problems.
    pub fn new(run_id: String, env: &str, method: Method, preset: Preset, train: Vec<String>, all: &[String]) -> RunSettings {
        let paper = preset == Preset::LearnactPaper;
        let household = is_household(env);
        let test: Vec<String> = if paper { all.to_vec() } else { all.iter().filter(|p| !train.contains(p)).cloned().collect() };
        RunSettings {
            run_id,
            env: env.to_string(),
            dialect: Dialect::Clean,
            method,
            preset,
            agent: ModelChoice::scripted(),
            learner: ModelChoice::scripted(),
            samples: 4,
            iterations: 2,
            seed: 0,
            review: ReviewMode::UNATTENDED,
            train,
            test,
            learn_max_steps: if paper { 10 } else { 30 },
            // The original: `--max_steps 30` for planning, 20 for ALFWorld.
            test_max_steps: if paper && household { 20 } else { 30 },
            // The original's `--memory_size` (20 planning, 50 ALFWorld) counts messages, an
            // Action and an Observation each; `memory` counts turns.
            memory: match (paper, household) {
                (true, false) => 10,
                (true, true) => 25,
                (false, _) => 20,
            },
            code_tries: 4,
            sample_temperature: if paper { 0.0 } else { 0.7 },
            scoring: match (paper, household) {
                (true, false) => Scoring::OriginalCallRatio,
                (true, true) => Scoring::OriginalCallRatioSuccess,
                (false, _) => Scoring::SuccessPlusStepAccuracy,
            },
            note_to_named_function: !paper,
            learn_from_basic_failures: !paper,
            creation_example_from_env: paper,
            state_queries: !paper,
            refuse_non_actions: !paper,
            drop_restated_stubs: !paper,
            ablation: None,
            given_library: None,
            scripted_latency_ms: 0,
            usage_example: UsageExample::First,
            // Off in both presets until measured (issue 26).
            repeat_guard: false,
            action_grammar: false,
            valid_actions: false,
            goal_left: false,
            learned_only: false,
            review_timeout_secs: None,
            on_timeout: OnTimeout::default(),
            review_rules: Vec::new(),
            problem_set: None,
            budget: Budget::default(),
            fork: None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn temperatures_are_written_as_a_person_wrote_them() {
        let all: Vec<String> = (1..=5).map(|i| format!("p{i:02}")).collect();
        let s = RunSettings::new("r".into(), "blockworld", Method::Learnact, Preset::Improved, vec!["p01".into()], &all);
        let text = toml::to_string_pretty(&s).unwrap();
        assert!(text.contains("sample_temperature = 0.7\n"), "{text}");
        let back: RunSettings = toml::from_str(&text).unwrap();
        assert_eq!(back.sample_temperature, s.sample_temperature, "read back to the same f32");
    }

    #[test]
    fn help_switches_are_recorded_and_off_by_default_and_older_runs_read_them_as_off() {
        let all: Vec<String> = (1..=5).map(|i| format!("p{i:02}")).collect();
        for preset in [Preset::Improved, Preset::LearnactPaper] {
            let s = RunSettings::new("r".into(), "gripper", Method::Act, preset, vec!["p01".into()], &all);
            assert!(!s.repeat_guard && !s.action_grammar && !s.valid_actions, "{preset}");
        }
        let mut s = RunSettings::new("r".into(), "gripper", Method::Act, Preset::Improved, vec!["p01".into()], &all);
        let mut row = HelpChoice::default();
        assert!(row.set("repeat-guard") && row.set("no-valid-actions") && !row.set("grammar"));
        let flags = HelpChoice { action_grammar: Some(true), valid_actions: Some(true), ..HelpChoice::default() };
        row.over(flags).apply(&mut s);
        assert!(s.repeat_guard && s.action_grammar && !s.valid_actions, "the row's switch wins over the flag");
        let text = toml::to_string_pretty(&s).unwrap();
        assert!(text.contains("repeat_guard = true\n") && text.contains("action_grammar = true\n") && text.contains("valid_actions = false\n"), "{text}");
        let older: String = text
            .lines()
            .filter(|l| !l.starts_with("repeat_guard") && !l.starts_with("action_grammar") && !l.starts_with("valid_actions"))
            .collect::<Vec<_>>()
            .join("\n");
        let back: RunSettings = toml::from_str(&older).unwrap();
        assert!(!back.repeat_guard && !back.action_grammar && !back.valid_actions);
    }

    #[test]
    fn improvement_kinds_are_written_with_the_words_the_prompt_contexts_hold() {
        for (kinds, word) in [(ImprovementKinds::Both, "both"), (ImprovementKinds::Update, "update"), (ImprovementKinds::Plan, "plan")] {
            assert_eq!(serde_json::to_value(kinds).unwrap(), serde_json::json!(word));
            assert_eq!(serde_json::from_value::<ImprovementKinds>(serde_json::json!(word)).unwrap(), kinds);
        }
        assert_eq!(Ablation::improvement_kinds(Some(Ablation::NoNotes)), ImprovementKinds::Update);
        assert_eq!(Ablation::improvement_kinds(Some(Ablation::NoUpdates)), ImprovementKinds::Plan);
        assert_eq!(Ablation::improvement_kinds(None), ImprovementKinds::Both);
    }
}
