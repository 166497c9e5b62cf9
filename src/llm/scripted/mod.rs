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
}

static KNOWLEDGE: LazyLock<Vec<Knowledge>> = LazyLock::new(|| {
    catalog::builtin()
        .iter()
        .map(|env| Knowledge {
            name: env.config.name.clone(),
            instruction: env.config.instruction.trim().to_string(),
            example: env.config.example.trim().to_string(),
            pddl: PddlKnowledge::new(env),
            repertoire: env
                .scripted
                .map(|t| Repertoire::parse(t).unwrap_or_else(|e| panic!("{}/scripted.toml: {e}", env.config.name)))
                .unwrap_or(Repertoire { policy: vec![], functions: vec![] }),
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
        let digest = Sha256::digest(serde_json::to_vec(&request.messages).unwrap_or_default());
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
