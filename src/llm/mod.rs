//! Model providers. So far: model names (`provider/model`) and the OpenAI-compatible HTTP
//! client with streaming and retries. The offline scripted model, the record/replay cache and
//! configuration files come next.

pub mod model_id;
pub mod openai;
pub mod types;

pub use types::{ChatRequest, ChatResponse, Completion, LlmError, Message, Role, Sampling, StreamEvent, Usage};
