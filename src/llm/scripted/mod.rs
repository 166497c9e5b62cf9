//! The offline `scripted` model: a deterministic stand-in for an LLM that answers every prompt
//! this program sends from the request messages alone. It recognises the prompt by its task
//! heading, finds the environment by its instruction text, reads the state from the
//! observations and plans with the public domain, and writes learned functions from the
//! environment's repertoire — some of them flawed, so that learning has something to fix. Its
//! numbers are labelled `scripted` wherever results are shown.
//!
//! This stand-in is the one part of `llm` that knows environments: it reads the shipped
//! catalogue and plans with the PDDL planner of `env`, which no real provider needs. The arrow
//! `llm → env` points down the layers, so it may; nothing else in `llm` does.

mod answers;
mod generic;
mod household;
pub mod repertoire;
pub mod world;

use std::sync::LazyLock;

use sha2::{Digest, Sha256};

use crate::env::catalog;
use crate::llm::types::{ChatRequest, ChatResponse, Completion, Message, Usage};

use repertoire::Repertoire;
use world::PddlKnowledge;

/// What the model knows about one shipped environment.
pub(crate) struct Knowledge {
    pub name: String,
    pub instruction: String,
    pub example: String,
    pub pddl: Option<PddlKnowledge>,
    pub repertoire: Repertoire,
    /// For MCP tools: each problem's goal sentence with the basic calls that solve it.
    pub answers: Vec<(String, Vec<String>)>,
}

/// The goal sentences of an MCP-tools environment's answers, read from its task files.
fn answers_by_goal(env: &catalog::BuiltinEnv, repertoire: &Repertoire) -> Vec<(String, Vec<String>)> {
    repertoire
        .answers
        .iter()
        .filter_map(|a| {
            let (_, text) = env.problem(&a.problem)?;
            let goal = crate::env::mcp_tools::TaskFile::parse(&a.problem, text).ok()?.goal?;
            Some((goal.trim().to_string(), a.steps.clone()))
        })
        .collect()
}

static KNOWLEDGE: LazyLock<Vec<Knowledge>> = LazyLock::new(|| {
    catalog::builtin()
        .iter()
        .map(|env| {
            let repertoire = env
                .scripted
                .map(|t| Repertoire::parse(t).unwrap_or_else(|e| panic!("{}/scripted.toml: {e}", env.config.name)))
                .unwrap_or(Repertoire { policy: vec![], functions: vec![], answers: vec![], succeeded: vec![] });
            Knowledge {
                name: env.config.name.clone(),
                instruction: env.config.instruction.trim().to_string(),
                example: env.config.example.trim().to_string(),
                pddl: PddlKnowledge::new(env),
                answers: answers_by_goal(env, &repertoire),
                repertoire,
            }
        })
        .collect()
});

fn knowledge_for(text: &str) -> Option<&'static Knowledge> {
    KNOWLEDGE.iter().find(|k| !k.instruction.is_empty() && text.contains(k.instruction.as_str()))
}

/// Whether the scripted model has a repertoire for the environment this instruction describes
/// (on any other it acts from the text and writes no functions).
pub fn knows_environment(instruction: &str) -> bool {
    knowledge_for(instruction).is_some()
}

/// Looks an environment's knowledge up by name.
#[cfg(test)]
pub(crate) fn knowledge(name: &str) -> Option<&'static Knowledge> {
    KNOWLEDGE.iter().find(|k| k.name == name)
}

/// The scripted model. `seed` changes its choices the way a sampling seed would.
#[derive(Debug, Clone)]
pub struct ScriptedModel {
    pub seed: u64,
}

pub use crate::llm::tokens::estimate_tokens;

impl ScriptedModel {
    pub fn new(seed: u64) -> ScriptedModel {
        ScriptedModel { seed }
    }

    /// Answers a request: `n` samples. At temperature 0 every sample is the same answer, as a
    /// greedy decoder would give.
    pub fn chat(&self, request: &ChatRequest) -> ChatResponse {
        let mut completions = Vec::new();
        let mut usage = Usage::default();
        for sample in 0..request.n.max(1) {
            let (completion, u) = self.sample(request, sample);
            completions.push(completion);
            usage.prompt_tokens = u.prompt_tokens;
            usage.completion_tokens += u.completion_tokens;
            usage.source = u.source;
        }
        ChatResponse { completions, usage, attempts: 1 }
    }

    /// Sample `sample` of `request` alone (`request.n` is ignored).
    pub fn sample(&self, request: &ChatRequest, sample: u32) -> (Completion, Usage) {
        // The stand-in's choices are keyed on the prompt as it read before prompts listed state
        // queries, so that offering them changes what the learner may write, not which flaws
        // the stand-in happens to draw (the offline demo and the tests that pin its runs).
        let keyed: Vec<Message> = request.messages.iter().map(|m| Message { content: without_queries(&m.content), ..m.clone() }).collect();
        let digest = Sha256::digest(serde_json::to_vec(&keyed).unwrap_or_default());
        let mut first = [0u8; 8];
        first.copy_from_slice(&digest[..8]);
        let base = u64::from_le_bytes(first);
        let seed = base ^ self.seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ request.sampling.seed.unwrap_or(0);
        let sample_seed = if request.sampling.temperature > 0.0 { seed.wrapping_add(u64::from(sample) * 0x2545_F491) } else { seed };
        let mut rng = fastrand::Rng::with_seed(sample_seed);
        let text = apply_stops(answer(&request.messages, &mut rng), &request.sampling.stop);
        let usage = Usage {
            prompt_tokens: request.messages.iter().map(|m| estimate_tokens(&m.content)).sum(),
            completion_tokens: estimate_tokens(&text),
            cached_prompt_tokens: 0,
            source: crate::llm::UsageSource::Estimated,
        };
        (Completion { text, finish_reason: Some("stop".into()) }, usage)
    }
}

/// A learner prompt as the templates render it without state queries (see
/// `prompts/create_actions.j2` and `prompts/learn_action.j2`); other text is returned as it is.
pub fn without_queries(text: &str) -> String {
    const BLOCK: &str = "\n\nState queries read the current state";
    let Some(start) = text.find(BLOCK) else { return text.to_string() };
    let creation = text.contains("## Task: write high-level actions");
    let rest = &text[start + 2..];
    // The block runs to its last line: creation's closing sentence, or learning's last query.
    let end = if creation {
        rest.find("beside short macros of a few basic actions.").map(|i| i + "beside short macros of a few basic actions.".len())
    } else {
        let mut end = None;
        let mut offset = 0;
        for line in rest.split_inclusive('\n') {
            if offset > 0 && !line.starts_with("- ") {
                break;
            }
            offset += line.len();
            end = Some(offset);
        }
        end
    };
    let Some(end) = end else { return text.to_string() };
    let mut out = format!("{}{}", &text[..start], &rest[end..]);
    if creation {
        out = out.replacen(", the state queries below, the functions you write", ", the functions you write", 1).replacen(
            "Nothing else exists: there are no imports and no other interfaces. Each basic action",
            "Nothing else exists: there are no imports, no other interfaces, no function that lists the valid actions and no function that reads the state. The facts you see in an observation are not functions: there is nothing like is_clear(x), Clear(x) or holding() to call. Each basic action",
            1,
        );
    } else {
        out = out.replacen(", the state queries below, the high-level actions below", ", the high-level actions below", 1).replacen(
            "and Python builtins such as len and range. ",
            "and Python builtins such as len and range. There is no function that reads the state: the facts you see in an observation are not functions, so there is nothing like is_clear(x), Clear(x) or holding() to call. ",
            1,
        );
    }
    out
}

fn apply_stops(text: String, stops: &[String]) -> String {
    let cut = stops.iter().filter(|s| !s.is_empty()).filter_map(|s| text.find(s.as_str())).min();
    match cut {
        Some(i) => text[..i].to_string(),
        None => text,
    }
}

fn answer(messages: &[Message], rng: &mut fastrand::Rng) -> String {
    let first_user = messages.iter().find(|m| m.role == crate::llm::Role::User).map(|m| m.content.as_str()).unwrap_or("");
    let attempts = messages.iter().filter(|m| m.role == crate::llm::Role::Assistant).count();
    let knowledge = knowledge_for(first_user);
    answers::respond(first_user, attempts, knowledge, rng)
}
