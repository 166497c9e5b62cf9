//! A chat message and where a call's token figures come from: what the model layer sends and
//! the event log records, so both read it from here.

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Role {
    System,
    User,
    Assistant,
}

#[derive(Debug, Clone, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Message {
    pub role: Role,
    pub content: String,
}

impl Message {
    pub fn system(content: impl Into<String>) -> Self {
        Message { role: Role::System, content: content.into() }
    }
    pub fn user(content: impl Into<String>) -> Self {
        Message { role: Role::User, content: content.into() }
    }
    pub fn assistant(content: impl Into<String>) -> Self {
        Message { role: Role::Assistant, content: content.into() }
    }
}

/// Where a call's token figures come from. Old logs and caches carry no source: their figures
/// were the server's, so that is the default.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum UsageSource {
    /// The server said how many tokens the call took.
    #[default]
    Reported,
    /// The server said nothing in its answer, and its own tokenizer counted the text when asked
    /// (llama-cpp-python's `/extras/tokenize/count`, llama.cpp's `/tokenize`).
    CountedByServer,
    /// The server said nothing (or zero), and the tokens were counted here with the model's own
    /// tokenizer.
    Counted,
    /// The server said nothing and the model's tokenizer is unknown here: a rough estimate
    /// (see `llm::tokens`).
    Estimated,
}

impl UsageSource {
    /// Whether the figures are the server's own.
    pub fn is_reported(&self) -> bool {
        *self == UsageSource::Reported
    }

    /// How the figures were had, as results and the UI say it.
    pub fn label(&self) -> &'static str {
        match self {
            UsageSource::Reported => "reported",
            UsageSource::CountedByServer => "counted by server",
            UsageSource::Counted => "counted",
            UsageSource::Estimated => "estimated",
        }
    }
}
