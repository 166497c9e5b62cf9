//! The acting side: what the agent is told (prompts built from the templates and the
//! environment's parts) and how its replies become actions. The episode loop itself lives in
//! `learn`, which owns the model calls and the runtime.

pub mod parse;
pub mod prompts;

use serde::Serialize;

use crate::env::catalog::EnvConfig;
use crate::llm::Message;
use crate::run::events::{LearnedAction, Library};

pub use parse::{parse_reply, AgentTurn};
pub use prompts::{render, RenderError, Template};

/// The per-environment parts every prompt uses.
#[derive(Debug, Clone, Serialize)]
pub struct EnvParts {
    pub name: String,
    pub system: String,
    pub instruction: String,
    /// The in-context trajectory with basic actions only.
    pub example: String,
    /// One basic-action call, for "for example" lines.
    pub action_example: String,
    /// The environment's own example of learned functions (may be empty).
    pub function_example: String,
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
            example,
            action_example,
            function_example: config.function_example.trim().to_string(),
        }
    }
}

/// `name(a, b)` from a function's source, for the action list of the agent prompt.
pub fn signature(action: &LearnedAction) -> String {
    let pattern = format!(r"def\s+{}\s*\(([^)]*)\)", regex::escape(&action.name));
    let params = regex::Regex::new(&pattern)
        .ok()
        .and_then(|re| re.captures(&action.source).map(|c| c[1].to_string()))
        .unwrap_or_default();
    let params: Vec<&str> = params.split(',').map(str::trim).filter(|p| !p.is_empty()).collect();
    format!("{}({})", action.name, params.join(", "))
}

/// One earlier turn of the episode as the prompt shows it.
#[derive(Debug, Clone, Serialize)]
pub struct HistoryEntry {
    /// `Action: …` or `Think: …`.
    pub line: String,
    pub observation: String,
}

#[derive(Serialize)]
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
    example: &'a str,
    react: bool,
    goal: &'a str,
    observation: &'a str,
    history: &'a [HistoryEntry],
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
    let shown = &history[history.len().saturating_sub(memory)..];
    let actions: Vec<ActionLine> = library
        .actions
        .iter()
        .map(|a| ActionLine { signature: signature(a), description: a.description.clone(), notes: a.notes.clone() })
        .collect();
    let has_notes = actions.iter().any(|a| !a.notes.is_empty());
    let user = render(
        Template::Agent,
        &AgentContext {
            instruction: &parts.instruction,
            actions,
            has_notes,
            policy: &library.policy,
            usage: library.usage.trim(),
            example: &parts.example,
            react,
            goal,
            observation,
            history: shown,
        },
    )?;
    Ok(vec![Message::system(parts.system.clone()), Message::user(user)])
}
