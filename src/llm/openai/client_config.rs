//! Where and how the OpenAI-compatible client reaches a server: the URL, model, key, timeouts, retries and limits.

use std::time::Duration;

use crate::llm::secret::ApiKey;

/// Where and how to reach a server. The API key is kept out of `Debug` output.
#[derive(Clone)]
pub struct ClientConfig {
    pub base_url: String,
    pub model: String,
    pub api_key: Option<ApiKey>,
    /// Azure: the deployment is `model`, and requests carry this `api-version`.
    pub azure_api_version: Option<String>,
    pub connect_timeout: Duration,
    /// Longest wait for the first token, and between two chunks of a stream.
    pub first_token_timeout: Duration,
    /// Longest one attempt may take.
    pub total_timeout: Duration,
    /// Longest one call may take over all its attempts, the waits between them and the waits
    /// for its turn (see [`RetryPolicy::deadline`](crate::llm::retry::RetryPolicy::deadline)).
    pub call_deadline: Duration,
    /// Longest one attempt waits for its turn at an endpoint that serves one request at a time
    /// (the requests before it take the model meanwhile).
    pub turn_deadline: Duration,
    pub max_retries: u32,
    pub backoff_base: Duration,
    pub backoff_max: Duration,
    /// Whether the server honours `n` > 1; otherwise samples are separate requests.
    pub supports_n: bool,
    pub max_concurrent: usize,
    /// Reasoning models: hidden reasoning tokens allowed on top of a request's `max_tokens`
    /// (see [`is_reasoning_model`](super::is_reasoning_model)).
    pub reasoning_allowance: u32,
}

impl std::fmt::Debug for ClientConfig {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ClientConfig")
            .field("base_url", &self.base_url)
            .field("model", &self.model)
            .field("api_key", &self.api_key.as_ref().map(|_| "<set>"))
            .field("azure_api_version", &self.azure_api_version)
            .finish_non_exhaustive()
    }
}

impl ClientConfig {
    pub fn new(base_url: impl Into<String>, model: impl Into<String>) -> ClientConfig {
        ClientConfig {
            base_url: base_url.into(),
            model: model.into(),
            api_key: None,
            azure_api_version: None,
            connect_timeout: Duration::from_secs(10),
            first_token_timeout: Duration::from_secs(60),
            total_timeout: Duration::from_secs(600),
            call_deadline: Duration::from_secs(3600),
            turn_deadline: Duration::from_secs(1800),
            max_retries: 4,
            backoff_base: Duration::from_millis(500),
            backoff_max: Duration::from_secs(30),
            supports_n: true,
            max_concurrent: 8,
            reasoning_allowance: DEFAULT_REASONING_ALLOWANCE,
        }
    }
}

/// Hidden reasoning tokens a reasoning model may spend on top of a role's reply limit, unless
/// configured otherwise (`reasoning_allowance` in a role's settings). OpenAI's reasoning guide
/// suggests reserving about 25,000 tokens for reasoning and reply while experimenting; the
/// agent's replies are one line, so a smaller allowance is the default.
pub const DEFAULT_REASONING_ALLOWANCE: u32 = 8192;
