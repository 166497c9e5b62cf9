//! The acting side: what the agent is told (prompts built from the templates and the
//! environment's parts) and how its replies become actions. The episode loop itself lives in
//! `learn`, which owns the model calls and the runtime.

pub mod grammar;
pub mod help;
pub mod parse;
pub mod prompts;

use serde::Serialize;

use crate::env::catalog::{EnvConfig, ReactThought};
use crate::env::Dialect;
use crate::llm::tokens::TokenCounter;
use crate::llm::Message;
use crate::shared::{LearnedAction, Library};

pub use parse::{parse_reply, AgentTurn};
pub use prompts::{keep_basic_actions, render, RenderError, Template};

/// The per-environment parts every prompt uses.
#[derive(Debug, Clone, Serialize)]
pub struct EnvParts {
    pub name: String,
    pub system: String,
    pub instruction: String,
    /// The in-context trajectory with basic actions only.
    pub example: String,
    /// The same trajectory with thought lines, for the ReAct agent.
    pub react_example: String,
    /// A failed attempt and the plan written from it, for the Reflexion learner (may be empty).
    pub reflexion_example: String,
    /// One basic-action call, for "for example" lines.
    pub action_example: String,
    /// The environment's own example of learned functions (may be empty).
    pub function_example: String,
    /// The names of the basic actions, for the learner's "you may call" lines.
    pub basic_actions: Vec<String>,
    /// What the environment answers to a thought.
    pub thought_answer: &'static str,
    /// The state queries learned code may call, one line each (`clear(x) -> bool: x is
    /// clear.`); empty where the run offers none.
    pub queries: Vec<String>,
}

/// The answer to a ReAct thought: "OK." here, and the original's "Ok." in its dialect.
pub fn thought_answer(dialect: Dialect) -> &'static str {
    match dialect {
        Dialect::Clean => "OK.",
        Dialect::Learnact => "Ok.",
    }
}

impl EnvParts {
    /// These parts with thoughts answered as `dialect` answers them.
    pub fn in_dialect(mut self, dialect: Dialect) -> EnvParts {
        let answer = thought_answer(dialect);
        let (old, new) = (format!("Observation: {}", self.thought_answer), format!("Observation: {answer}"));
        let mut after_thought = false;
        let lines: Vec<String> = self
            .react_example
            .lines()
            .map(|line| {
                let answered = if after_thought && line == old { new.clone() } else { line.to_string() };
                after_thought = line.starts_with("Think: ");
                answered
            })
            .collect();
        self.react_example = lines.join("\n");
        self.thought_answer = answer;
        self
    }
}

/// The prompts' lines for an environment's state queries: each fact's query beside its
/// sentence, then `objects`.
pub fn query_lines(env: &dyn crate::env::Environment) -> Vec<String> {
    use crate::env::query::OBJECTS;
    if env.queries().is_empty() {
        return Vec::new();
    }
    let mut lines: Vec<String> = env
        .queries()
        .iter()
        .map(|q| format!("{} -> bool: whether \"{}\"", q.signature(), crate::env::pddl::text::lower_first(q.sentence.trim_end_matches('.'))))
        .collect();
    lines.push(format!(
        "{OBJECTS}() -> list: the names of every object; {OBJECTS}(kind) those of one kind (a type, or a fact about one object that never changes)"
    ));
    lines
}

impl EnvParts {
    pub fn from_config(config: &EnvConfig) -> EnvParts {
        let example = config.example.trim().to_string();
        let action_example = example
            .lines()
            .find_map(|l| l.strip_prefix("Action: "))
            .map(str::to_string)
            .or_else(|| config.actions.first().map(|a| format!("{}()", a.name)))
            .unwrap_or_default();
        EnvParts {
            name: config.name.clone(),
            system: config.system.trim().to_string(),
            instruction: config.instruction.trim().to_string(),
            react_example: with_thoughts(&example, &config.react_thoughts),
            reflexion_example: config.reflexion_example.trim().to_string(),
            example,
            action_example,
            function_example: config.function_example.trim().to_string(),
            basic_actions: config.actions.iter().map(|a| a.name.clone()).collect(),
            thought_answer: thought_answer(Dialect::Clean),
            queries: Vec::new(),
        }
    }
}

#[derive(Serialize)]
struct DomainAction {
    signature: String,
    requires: Vec<String>,
    adds: Vec<String>,
    deletes: Vec<String>,
    /// What the action costs, in domains with action costs: a number, or the functions of the
    /// problem it adds up, written as the state writes facts (`road-length(from_, to)`).
    cost: Option<String>,
}

#[derive(Serialize)]
struct DomainInstruction<'a> {
    domain: &'a str,
    actions: Vec<DomainAction>,
    stated_once: Vec<String>,
    action_example: &'a str,
    /// The domain has action costs (PDDL's `total-cost`).
    has_costs: bool,
    /// A cost that a function of the problem gives, as the instruction's example of one.
    cost_function_example: Option<String>,
}

/// An in-context example for a domain no environment file describes: the first steps of the
/// planner's plan for `world` (a training problem), which show the format, not a solution.
const DERIVED_EXAMPLE_STEPS: usize = 2;

impl EnvParts {
    /// The prompt parts of a STRIPS domain that ships no `env.toml`: the instruction lists the
    /// basic actions with their conditions and effects written as the state writes facts, and
    /// the example is the opening of a plan on one of the problems.
    pub fn for_domain(world: &std::sync::Arc<crate::env::pddl::PddlWorld>) -> Result<EnvParts, RenderError> {
        use crate::env::pddl::ast::{AtomPattern, CostTerm, Term};
        use crate::env::Environment;
        let domain = &world.task.domain;
        let actions: Vec<DomainAction> = domain
            .actions
            .iter()
            .zip(&world.actions)
            .map(|(schema, spec)| {
                let written = |name: &str, args: &[Term]| {
                    let args: Vec<String> = args
                        .iter()
                        .map(|t| match t {
                            Term::Param(i) => spec.params.get(*i).map(|p| p.name.clone()).unwrap_or_default(),
                            Term::Const(c) => format!("'{c}'"),
                        })
                        .collect();
                    format!("{name}({})", args.join(", "))
                };
                let fact = |p: &AtomPattern| written(&p.predicate, &p.args);
                let cost = domain.has_costs.then(|| {
                    let terms: Vec<String> = schema
                        .cost
                        .iter()
                        .map(|c| match c {
                            CostTerm::Number(n) => n.to_string(),
                            CostTerm::Function(name, args) => written(name, args),
                        })
                        .collect();
                    if terms.is_empty() {
                        "0".to_string()
                    } else {
                        terms.join(" + ")
                    }
                });
                DomainAction {
                    signature: spec.signature(),
                    requires: schema.precondition.iter().map(fact).collect(),
                    adds: schema.add.iter().map(fact).collect(),
                    deletes: schema.delete.iter().map(fact).collect(),
                    cost,
                }
            })
            .collect();
        let mut env = crate::env::pddl::PddlEnv::new(world.clone());
        let reset = env.reset();
        let plan = crate::env::pddl::planner::plan(&world.task, 50_000).unwrap_or_default();
        let first_valid = || world.task.applicable(&world.task.init).next();
        let steps: Vec<_> = if plan.is_empty() { first_valid().into_iter().collect() } else { plan.into_iter().take(DERIVED_EXAMPLE_STEPS).collect() };
        let mut example = format!("Goal: {}\nObservation: {}", reset.goal, reset.observation);
        for a in &steps {
            let call = world.call_text(*a);
            let r = env.step(&call);
            example.push_str(&format!("\nAction: {call}\nObservation: {}", r.observation));
        }
        let action_example = steps.first().map(|&a| world.call_text(a)).or_else(|| world.actions.first().map(|a| format!("{}()", a.name))).unwrap_or_default();
        let react_example = match steps.first() {
            Some(&a) => with_thoughts(
                &example,
                &[ReactThought { before: 1, text: format!("Of the actions whose conditions hold now, {} brings me closer to the goal.", world.call_text(a)) }],
            ),
            None => example.clone(),
        };
        let mut stated_once: Vec<String> = world.spec.stated_once.iter().cloned().collect();
        stated_once.sort();
        // The first cost that a function of the problem gives, written as in the action's line.
        let cost_function_example = actions.iter().filter_map(|a| a.cost.as_deref()).flat_map(|c| c.split(" + ")).find(|t| t.contains('(')).map(str::to_string);
        let instruction = render(
            Template::DomainInstruction,
            &DomainInstruction {
                domain: &domain.name,
                actions,
                stated_once,
                action_example: &action_example,
                has_costs: domain.has_costs,
                cost_function_example,
            },
        )?;
        Ok(EnvParts {
            name: domain.name.clone(),
            system: "You are an expert planner who solves problems step by step.".into(),
            instruction,
            example,
            react_example,
            reflexion_example: String::new(),
            action_example,
            function_example: String::new(),
            basic_actions: world.actions.iter().map(|a| a.name.clone()).collect(),
            thought_answer: thought_answer(Dialect::Clean),
            queries: Vec::new(),
        })
    }
}

/// `example` with each thought placed before its action, answered with "OK." as an episode
/// answers a thought. Thoughts past the last action are left out.
pub fn with_thoughts(example: &str, thoughts: &[ReactThought]) -> String {
    let mut out = Vec::new();
    let mut actions = 0;
    for line in example.lines() {
        if line.starts_with("Action: ") {
            actions += 1;
            for t in thoughts.iter().filter(|t| t.before == actions) {
                out.push(format!("Think: {}", t.text.trim()));
                out.push("Observation: OK.".to_string());
            }
        }
        out.push(line.to_string());
    }
    out.join("\n")
}

/// `name(a, b)` from a function's source, for the action list of the agent prompt.
pub fn signature(action: &LearnedAction) -> String {
    let pattern = format!(r"def\s+{}\s*\(([^)]*)\)", regex::escape(&action.name));
    let params = regex::Regex::new(&pattern).ok().and_then(|re| re.captures(&action.source).map(|c| c[1].to_string())).unwrap_or_default();
    let params: Vec<&str> = params.split(',').map(str::trim).filter(|p| !p.is_empty()).collect();
    format!("{}({})", action.name, params.join(", "))
}

/// Where the agent prompt shows the library's usage example beside the environment's own
/// example of basic actions. A small model continues the pattern nearest it, so the place
/// decides whether it calls learned functions at all (docs/qwen-measurement.md).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, serde::Deserialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum UsageExample {
    /// Before the basic example (as LearnAct's agent prompt has it).
    #[default]
    First,
    /// After the basic example, nearest the task.
    Last,
    /// Instead of the basic example, when the library has one.
    Only,
}

impl UsageExample {
    fn name(self) -> &'static str {
        match self {
            UsageExample::First => "first",
            UsageExample::Last => "last",
            UsageExample::Only => "only",
        }
    }
}

/// One earlier turn of the episode as the prompt shows it.
#[derive(Debug, Clone, Serialize)]
pub struct HistoryEntry {
    /// `Action: …` or `Think: …`.
    pub line: String,
    pub observation: String,
}

#[derive(Clone, Serialize)]
struct ActionLine {
    signature: String,
    description: String,
    notes: Vec<String>,
}

#[derive(Serialize)]
struct AgentContext<'a> {
    instruction: &'a str,
    actions: Vec<ActionLine>,
    has_notes: bool,
    policy: &'a [String],
    usage: &'a str,
    usage_example: &'static str,
    example: &'a str,
    react: bool,
    thought_answer: &'a str,
    goal: &'a str,
    observation: &'a str,
    history: &'a [HistoryEntry],
    /// Earlier steps left out to fit the model's context window.
    omitted: usize,
    /// What is offered after the latest observation (the valid actions now), or empty.
    offered: &'a str,
}

/// How many prompt tokens a request may take, and how to count them.
#[derive(Debug, Clone, Copy)]
pub struct PromptBudget<'a> {
    pub tokens: u64,
    pub counter: &'a TokenCounter,
}

impl PromptBudget<'_> {
    pub fn fits(&self, messages: &[Message]) -> bool {
        self.counter.count_messages(messages) <= self.tokens
    }
}

/// The messages of one agent turn: the system message and one user message ending where the
/// agent writes its next line. Only the last `memory` turns of the history are shown.
pub fn agent_messages(
    parts: &EnvParts,
    library: &Library,
    goal: &str,
    observation: &str,
    history: &[HistoryEntry],
    react: bool,
    memory: usize,
) -> Result<Vec<Message>, RenderError> {
    agent_messages_within(TurnPrompt { parts, library, goal, observation, history, react, memory }, None, UsageExample::First, "")
}

/// What one agent turn is asked about: the environment's parts, the library, the task, the
/// turns so far, whether the agent thinks aloud (ReAct), and how many turns are shown.
#[derive(Debug, Clone, Copy)]
pub struct TurnPrompt<'a> {
    pub parts: &'a EnvParts,
    pub library: &'a Library,
    pub goal: &'a str,
    pub observation: &'a str,
    pub history: &'a [HistoryEntry],
    pub react: bool,
    pub memory: usize,
}

/// [`agent_messages`] within a prompt budget: the oldest shown turns are left out, one at a
/// time, until the prompt fits (the prompt then says how many), keeping the instruction, the
/// library, the goal and the first observation. A prompt that does not fit even with no turns
/// is sent as it is: the server's own error says more than a guess here would. `offered`
/// goes after the latest observation only (the valid actions now; empty: nothing).
pub fn agent_messages_within(turn: TurnPrompt, budget: Option<PromptBudget>, usage_example: UsageExample, offered: &str) -> Result<Vec<Message>, RenderError> {
    let TurnPrompt { parts, library, goal, observation, history, react, memory } = turn;
    let mut shown = &history[history.len().saturating_sub(memory)..];
    let actions: Vec<ActionLine> =
        library.actions.iter().map(|a| ActionLine { signature: signature(a), description: a.description.clone(), notes: a.notes.clone() }).collect();
    let has_notes = actions.iter().any(|a| !a.notes.is_empty());
    let mut omitted = 0;
    loop {
        let user = render(
            Template::Agent,
            &AgentContext {
                instruction: &parts.instruction,
                actions: actions.clone(),
                has_notes,
                policy: &library.policy,
                usage: library.usage.trim(),
                usage_example: usage_example.name(),
                example: if react { &parts.react_example } else { &parts.example },
                react,
                thought_answer: parts.thought_answer,
                goal,
                observation,
                history: shown,
                omitted,
                offered,
            },
        )?;
        let messages = vec![Message::system(parts.system.clone()), Message::user(user)];
        match budget {
            Some(b) if !shown.is_empty() && !b.fits(&messages) => {
                shown = &shown[1..];
                omitted += 1;
            }
            _ => return Ok(messages),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A turn on goal `g` in state `o`, showing up to ten turns.
    fn turn<'a>(parts: &'a EnvParts, library: &'a Library, history: &'a [HistoryEntry], react: bool) -> TurnPrompt<'a> {
        TurnPrompt { parts, library, goal: "g", observation: "o", history, react, memory: 10 }
    }

    fn parts() -> EnvParts {
        EnvParts {
            name: "t".into(),
            system: "You act.".into(),
            instruction: "Stack blocks.".into(),
            function_example: String::new(),
            basic_actions: vec!["Stack".into()],
            example: "Action: Stack('a', 'b')".into(),
            react_example: "Think: a goes on b.\nObservation: OK.\nAction: Stack('a', 'b')".into(),
            reflexion_example: String::new(),
            thought_answer: "OK.",
            action_example: "Stack('a', 'b')".into(),
            queries: vec![],
        }
    }

    #[test]
    fn without_a_usage_example_every_place_shows_the_basic_example_alone() {
        for place in [UsageExample::First, UsageExample::Last, UsageExample::Only] {
            let user = agent_messages_within(turn(&parts(), &Library::default(), &[], false), None, place, "").unwrap()[1].content.clone();
            assert_eq!(user.matches("Action: Stack('a', 'b')").count(), 1, "{place:?}: {user}");
            assert!(user.contains("Here are examples:\nAction: Stack('a', 'b')\n"), "{place:?}: {user}");
        }
    }

    #[test]
    fn what_is_offered_follows_the_latest_observation_only_and_nothing_else_changes() {
        let history = vec![
            HistoryEntry { line: "Action: Stack('a', 'b')".into(), observation: "a is on b.".into() },
            HistoryEntry { line: "Action: Stack('b', 'c')".into(), observation: "b is on c.".into() },
        ];
        let offered = "Valid actions now: Unstack('b', 'c')";
        for react in [false, true] {
            let ask = |offered| {
                agent_messages_within(turn(&parts(), &Library::default(), &history, react), None, UsageExample::First, offered).unwrap()[1].content.clone()
            };
            let (plain, with) = (ask(""), ask(offered));
            assert_eq!(with.matches(offered).count(), 1, "{with}");
            let tail = if react {
                "Observation: b is on c.\nValid actions now: Unstack('b', 'c')"
            } else {
                "Observation: b is on c.\nValid actions now: Unstack('b', 'c')\nAction:"
            };
            assert!(with.ends_with(tail), "after the latest observation: {with}");
            assert_eq!(with.replace(&format!("{offered}\n"), "").replace(&format!("\n{offered}"), ""), plain, "earlier turns keep their plain text");
        }
        let first = agent_messages_within(turn(&parts(), &Library::default(), &[], false), None, UsageExample::First, offered).unwrap()[1].content.clone();
        assert!(first.ends_with("Observation: o\nValid actions now: Unstack('b', 'c')\nAction:"), "{first}");
    }

    #[test]
    fn the_learnact_dialect_answers_thoughts_as_the_original_did() {
        let mut p = parts();
        p.react_example = "Goal: g\nObservation: OK.\nThink: a goes on b.\nObservation: OK.\nAction: Stack('a', 'b')".into();
        let original = p.in_dialect(Dialect::Learnact);
        assert_eq!(original.react_example, "Goal: g\nObservation: OK.\nThink: a goes on b.\nObservation: Ok.\nAction: Stack('a', 'b')");
        let user = agent_messages(&original, &Library::default(), "g", "o", &[], true, 10).unwrap()[1].content.clone();
        assert!(user.contains("answers \"Ok.\""), "{user}");
        assert_eq!(original.in_dialect(Dialect::Clean).react_example.matches("Observation: OK.").count(), 2);
    }

    #[test]
    fn thoughts_go_before_their_actions_and_past_the_last_one_nowhere() {
        let example = "Goal: g\nObservation: o\nAction: a()\nObservation: x\nAction: b()\nObservation: y";
        let thought = |before, text: &str| ReactThought { before, text: text.into() };
        let with = with_thoughts(example, &[thought(2, "then b"), thought(1, "first a"), thought(3, "never")]);
        assert_eq!(
            with,
            "Goal: g\nObservation: o\nThink: first a\nObservation: OK.\nAction: a()\nObservation: x\nThink: then b\nObservation: OK.\nAction: b()\nObservation: y"
        );
        assert_eq!(with_thoughts(example, &[]), example);
    }

    #[test]
    fn a_small_window_leaves_out_the_oldest_steps_and_says_so() {
        let history: Vec<HistoryEntry> = (0..30)
            .map(|i| HistoryEntry {
                line: format!("Action: Stack('b{i}', 'b{}')", i + 1),
                observation: format!("b{i} is on b{}. Nothing else changed at all.", i + 1),
            })
            .collect();
        let counter = TokenCounter::estimate();
        let full = agent_messages(&parts(), &Library::default(), "The goal is a tower.", "All blocks are on the table.", &history, false, 50).unwrap();
        let within = |budget| {
            let turn = TurnPrompt {
                parts: &parts(),
                library: &Library::default(),
                goal: "The goal is a tower.",
                observation: "All blocks are on the table.",
                history: &history,
                react: false,
                memory: 50,
            };
            agent_messages_within(turn, Some(budget), UsageExample::First, "").unwrap()
        };
        let whole = counter.count_messages(&full);
        let budget = PromptBudget { tokens: whole - 100, counter: &counter };
        let cut = within(budget);
        assert!(budget.fits(&cut));
        let user = &cut[1].content;
        assert!(
            user.contains("Stack blocks.") && user.contains("Goal: The goal is a tower.") && user.contains("Observation: All blocks are on the table."),
            "{user}"
        );
        assert!(user.contains("Stack('b29', 'b30')"), "the latest step stays");
        assert!(!user.contains("Stack('b0', 'b1')"), "the oldest step goes");
        let omitted = (0..30).take_while(|i| !user.contains(&format!("Stack('b{i}', "))).count();
        assert!(omitted > 0 && user.contains(&format!("({omitted} earlier steps are not shown.)")), "{user}");
        let roomy = PromptBudget { tokens: whole, counter: &counter };
        let same = within(roomy);
        assert_eq!(same, full, "a prompt that fits is left as it is");
        let tiny = PromptBudget { tokens: 1, counter: &counter };
        let bare = within(tiny);
        assert!(bare[1].content.contains("(30 earlier steps are not shown.)") && bare[1].content.ends_with("Action:"), "{}", bare[1].content);
    }
}
