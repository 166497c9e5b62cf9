//! The environment layer: what an agent acts in. Every environment (PDDL domains, the household
//! game, external processes) implements [`Environment`], so the agent, the Python runtime and the
//! learner never depend on which one they drive.

pub mod alfworld;
pub mod call;
pub mod catalog;
pub mod external;
pub mod mcp_tools;
pub mod pddl;
pub mod problem_set;
pub mod python_names;
pub mod query;

use serde::Serialize;

pub use call::{parse_call, Call, CallError, Value};
pub use query::{QueryError, QuerySpec};

/// What a plan's cost counts, as classical planners (Fast Downward, VAL) count it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum CostMeasure {
    /// The sum of what the actions add to `total-cost`: the problem says
    /// `(:metric minimize (total-cost))`.
    TotalCost,
    /// One per action: the domain has action costs, but the problem names no metric, so
    /// planners charge 1 for each action.
    Actions,
}

impl CostMeasure {
    /// What the cost is, as a results table says it.
    pub fn sentence(self) -> &'static str {
        match self {
            CostMeasure::TotalCost => "the sum of what the actions add to total-cost, as the problem's (:metric minimize (total-cost)) asks",
            CostMeasure::Actions => {
                "the number of actions taken: the problem names no (:metric minimize (total-cost)), so each action costs 1, as Fast Downward counts it"
            }
        }
    }
}

/// How an environment words its text. `Clean` is our default: correct English, full state after
/// every step, explicit reasons for invalid actions. `Learnact` reproduces, byte for byte, the
/// environment text of the original LearnAct experiments.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Dialect {
    #[default]
    Clean,
    Learnact,
}

impl std::fmt::Display for Dialect {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Dialect::Clean => "clean",
            Dialect::Learnact => "learnact",
        })
    }
}

/// The start of an episode.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Reset {
    pub observation: String,
    pub goal: String,
}

/// The outcome of one action.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StepResult {
    pub observation: String,
    /// Whether the action was understood and changed the state.
    pub valid: bool,
    pub done: bool,
    /// Progress rate in [0, 1]: the running maximum of the share of goal conditions satisfied.
    pub progress: f64,
}

/// One parameter of a basic action.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct ParamSpec {
    pub name: String,
    /// The kind of object expected (a PDDL type, or `object`; for an MCP tool the JSON
    /// schema's type: `str`, `int`, `bool`, `list[str]`).
    pub kind: String,
    /// The value an optional parameter takes when the call leaves it out, as a Python literal
    /// (`10`, `None`); `None` for a required one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub default: Option<String>,
}

impl ParamSpec {
    /// The parameter as a Python signature writes it: `name`, or `name=default`.
    pub fn written(&self) -> String {
        match &self.default {
            Some(d) => format!("{}={d}", self.name),
            None => self.name.clone(),
        }
    }
}

/// A basic action as the agent sees it: a Python function name, its parameters and what it does.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct ActionSpec {
    pub name: String,
    pub params: Vec<ParamSpec>,
    pub doc: String,
}

impl ActionSpec {
    /// `Stack(block1, block2)`; an optional parameter shows its default (`git_log(max_count=10)`).
    pub fn signature(&self) -> String {
        let params: Vec<String> = self.params.iter().map(ParamSpec::written).collect();
        format!("{}({})", self.name, params.join(", "))
    }
}

/// An environment an agent can act in. Implementations are deterministic: the same problem and
/// the same actions give the same observations, which lets a crashed sandbox worker rebuild an
/// episode by replaying it.
pub trait Environment: Send {
    /// Starts the episode again from the problem's initial state.
    fn reset(&mut self) -> Reset;

    /// Runs one action line as a person or an agent writes it: a basic-action call such as
    /// `Stack('b1', 'b2')` (or the dialect's free text, where it accepts any).
    fn step(&mut self, action: &str) -> StepResult;

    /// Runs one basic action given by name and already-parsed arguments (what the Python runtime
    /// calls when learned code invokes a basic action).
    fn step_call(&mut self, call: &Call) -> StepResult;

    /// The basic actions, in the order the prompt lists them.
    fn basic_actions(&self) -> &[ActionSpec];

    /// Whether the goal holds now.
    fn success(&self) -> bool;

    /// The basic actions that are applicable now, written as calls.
    fn valid_actions(&self) -> Vec<String>;

    /// The most recent observation (the initial one right after a reset).
    fn observation(&self) -> &str;

    /// The goal sentence.
    fn goal(&self) -> &str;

    /// The full current state in words (what a valid step would show).
    fn state_text(&self) -> String;

    /// The whole state, where the text states every fact (a fully observable world): for
    /// noticing that a step changed nothing or brought back an earlier state. `None` where the
    /// text leaves facts out (the household game shows only what the agent has seen).
    fn whole_state(&self) -> Option<String> {
        None
    }

    /// The goal's conditions that do not hold now, in words (`b3 is on b2`), where the world
    /// can tell them: for the goal-left help. `None` where it cannot (the household game, or
    /// the original's dialect, which the help leaves alone).
    fn goal_left(&self) -> Option<Vec<String>> {
        None
    }

    /// The progress rate so far.
    fn progress(&self) -> f64;

    /// The number of actions taken since the reset.
    fn steps(&self) -> usize;

    /// The total cost of the actions taken since the reset, as planners count it (see
    /// [`Environment::plan_cost_measure`]), for environments whose actions have costs (PDDL's
    /// `total-cost`); `None` elsewhere.
    fn plan_cost(&self) -> Option<u64> {
        None
    }

    /// What [`Environment::plan_cost`] counts, where there is a plan cost.
    fn plan_cost_measure(&self) -> Option<CostMeasure> {
        None
    }

    /// The action line for one step of a planner's plan, `(name arg …)` as IPC plan files
    /// write it, for environments that come from PDDL; `None` elsewhere or when the text is
    /// not such a step.
    fn plan_step_line(&self, _step: &str) -> Option<String> {
        None
    }

    /// The raw commands the environment itself lists as admissible now, for environments that
    /// have such a list (the household game); `None` elsewhere.
    fn admissible_commands(&self) -> Option<Vec<String>> {
        None
    }

    /// The read-only state queries learned code may call (see [`query`]); none by default.
    fn queries(&self) -> &[QuerySpec] {
        &[]
    }

    /// Every query learned code may call, as (name, parameter names): [`Environment::queries`]
    /// and then `objects` (whose one optional parameter the sandbox defines itself); none where
    /// the environment has no queries.
    fn query_signatures(&self) -> Vec<(String, Vec<String>)> {
        let specs = self.queries();
        let objects = (!specs.is_empty()).then(|| (query::OBJECTS.to_string(), Vec::new()));
        specs.iter().map(|q| (q.name.clone(), q.params.iter().map(|p| p.name.clone()).collect())).chain(objects).collect()
    }

    /// Answers one query (a name from [`Environment::queries`] or [`query::OBJECTS`]) on the
    /// current state, without taking a step.
    fn query(&self, name: &str, _args: &[Value]) -> Result<Value, QueryError> {
        Err(QueryError { kind: "NameError".into(), message: format!("name '{name}' is not defined: this environment offers no state queries") })
    }

    /// For an environment served by a process outside learnact: the sentence that names the
    /// process and its last words, once it has failed (exited, stopped answering, or answered
    /// what is no reply). An episode that met such a failure is not scored; `None` elsewhere.
    fn outside_failure(&self) -> Option<String> {
        None
    }
}
