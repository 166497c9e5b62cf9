//! Model providers. So far: model names (`provider/model`), the OpenAI-compatible HTTP client
//! with streaming and retries, and the record/replay cache of model calls. The offline scripted
//! model and configuration files come next.

pub mod cache;
pub mod config;
pub mod model_id;
pub mod openai;
pub mod scripted;
pub mod types;

pub use types::{ChatRequest, ChatResponse, Completion, LlmError, Message, Role, Sampling, StreamEvent, Usage};
