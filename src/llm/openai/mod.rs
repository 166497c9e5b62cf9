//! An OpenAI-compatible Chat Completions client: streaming (server-sent events) and plain
//! requests, timeouts for connecting, the first token and the whole request, retries with
//! exponential backoff and jitter that honour `Retry-After`, and a concurrency limit. Works with
//! OpenAI, Azure OpenAI, Ollama, vLLM and any compatible server. Cancelling is dropping the
//! future.

use std::sync::Arc;
use std::time::Duration;

use serde_json::{json, Value as Json};
use tokio::sync::Semaphore;

use super::retry::{retrying, AttemptError, EventSink, RetryPolicy};
use super::types::{ChatRequest, ChatResponse, Completion, LlmError, StreamEvent, Usage};

mod body;
mod client_config;
mod errors;
mod stream;

use body::apply_stop;
pub use body::{accepts_stop, is_reasoning_model};
pub use client_config::{ClientConfig, DEFAULT_REASONING_ALLOWANCE};
use errors::{classify, root_cause, status_error};
use stream::{completions, usage_of};
pub use stream::{CutTries, FinishReasons, Judge, Try, CUT_MID_REPLY, INTERRUPTED};

pub struct OpenAiClient {
    config: ClientConfig,
    http: reqwest::Client,
    slots: Arc<Semaphore>,
    finish_reasons: FinishReasons,
    /// The server's tokenizer endpoint, found on first use.
    tokenizer: Arc<tokio::sync::OnceCell<Tokenizer>>,
}

/// Where a local server counts tokens with the model's own tokenizer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Tokenizer {
    /// llama-cpp-python: `POST /extras/tokenize/count {"input": TEXT}` → `{"count": N}`.
    LlamaCppPython,
    /// llama.cpp's server: `POST /tokenize {"content": TEXT}` → `{"tokens": [...]}`.
    LlamaCpp,
    None,
}

impl OpenAiClient {
    pub fn new(config: ClientConfig) -> Result<OpenAiClient, LlmError> {
        let http = reqwest::Client::builder()
            .connect_timeout(config.connect_timeout)
            .build()
            .map_err(|e| LlmError::Config(format!("cannot build the HTTP client: {}", root_cause(&e))))?;
        let slots = Arc::new(Semaphore::new(config.max_concurrent.max(1)));
        Ok(OpenAiClient { config, http, slots, finish_reasons: FinishReasons::default(), tokenizer: Arc::new(tokio::sync::OnceCell::new()) })
    }

    pub fn config(&self) -> &ClientConfig {
        &self.config
    }

    fn url(&self) -> String {
        let base = self.config.base_url.trim_end_matches('/');
        match &self.config.azure_api_version {
            Some(v) => format!("{base}/openai/deployments/{}/chat/completions?api-version={v}", self.config.model),
            None => format!("{base}/chat/completions"),
        }
    }

    fn request(&self, body: &Json) -> reqwest::RequestBuilder {
        let mut r = self.http.post(self.url()).json(body);
        if let Some(key) = &self.config.api_key {
            r = match self.config.azure_api_version {
                Some(_) => r.header("api-key", key.expose()),
                None => r.bearer_auth(key.expose()),
            };
        }
        r
    }

    async fn stream_once(&self, body: &Json, on_event: &mut (dyn FnMut(StreamEvent) + Send)) -> Result<(Vec<Completion>, Usage), AttemptError> {
        let idle = self.config.first_token_timeout;
        let resp = tokio::time::timeout(idle, self.request(body).send())
            .await
            .map_err(|_| LlmError::Timeout(format!("no response within {} s", idle.as_secs_f64())))?
            .map_err(classify)?;
        if !resp.status().is_success() {
            return Err(status_error(resp).await);
        }
        stream::read(resp, idle, on_event).await
    }

    async fn plain_once(&self, body: &Json) -> Result<(Vec<Completion>, Usage), AttemptError> {
        let resp = self.request(body).send().await.map_err(classify)?;
        if !resp.status().is_success() {
            return Err(status_error(resp).await);
        }
        let text = resp.text().await.map_err(classify)?;
        let j: Json = serde_json::from_str(&text).map_err(|e| LlmError::BadResponse(format!("the answer is not JSON ({e})")))?;
        let choices = j.get("choices").and_then(Json::as_array).filter(|c| !c.is_empty());
        let Some(choices) = choices else {
            return Err(LlmError::BadResponse("the answer has no choices".into()).into());
        };
        let items = choices
            .iter()
            .map(|c| {
                let text = c.pointer("/message/content").and_then(Json::as_str).unwrap_or("").to_string();
                (text, c.get("finish_reason").and_then(Json::as_str).map(str::to_string))
            })
            .collect();
        let mut usage = j.get("usage").map(usage_of).unwrap_or_default();
        if let (0, Some(n)) = (usage.cached_prompt_tokens, j.pointer("/timings/cache_n").and_then(Json::as_u64)) {
            usage.cached_prompt_tokens = n;
        }
        Ok(completions(items, usage)?)
    }

    /// The tokens of `text` as the server's own tokenizer counts them, where the server offers
    /// a tokenizer endpoint (llama-cpp-python, llama.cpp); `None` elsewhere. The endpoint is
    /// probed once.
    pub async fn count_tokens(&self, text: &str) -> Option<u64> {
        let kind = *self
            .tokenizer
            .get_or_init(|| async {
                if self.config.azure_api_version.is_some() {
                    return Tokenizer::None;
                }
                for kind in [Tokenizer::LlamaCppPython, Tokenizer::LlamaCpp] {
                    if self.count_with(kind, "hello").await.is_some() {
                        return kind;
                    }
                }
                Tokenizer::None
            })
            .await;
        self.count_with(kind, text).await
    }

    async fn count_with(&self, kind: Tokenizer, text: &str) -> Option<u64> {
        // The tokenizer endpoints sit at the server's root, beside `/v1`.
        let root = self.config.base_url.trim_end_matches('/');
        let root = root.strip_suffix("/v1").unwrap_or(root);
        let (url, body) = match kind {
            Tokenizer::LlamaCppPython => (format!("{root}/extras/tokenize/count"), json!({"input": text})),
            Tokenizer::LlamaCpp => (format!("{root}/tokenize"), json!({"content": text})),
            Tokenizer::None => return None,
        };
        let mut r = self.http.post(url).json(&body).timeout(Duration::from_secs(10));
        if let Some(key) = &self.config.api_key {
            r = r.bearer_auth(key.expose());
        }
        let resp = r.send().await.ok().filter(|r| r.status().is_success())?;
        let j: Json = resp.json().await.ok()?;
        match kind {
            Tokenizer::LlamaCppPython => j.get("count").and_then(Json::as_u64),
            _ => j.get("tokens").and_then(Json::as_array).map(|t| t.len() as u64),
        }
    }

    /// How this client's requests are retried.
    pub fn retry_policy(&self) -> RetryPolicy {
        RetryPolicy {
            max_retries: self.config.max_retries,
            backoff_base: self.config.backoff_base,
            backoff_max: self.config.backoff_max,
            deadline: self.config.call_deadline,
        }
    }

    /// One attempt at a request with `n` samples (streamed when `stream`), not retried, within
    /// the total timeout. The caller retries it (see `retry`).
    pub async fn attempt(
        &self,
        req: &ChatRequest,
        n: u32,
        stream: bool,
        on_event: &mut (dyn FnMut(StreamEvent) + Send),
        judge: &Judge<'_>,
    ) -> Result<(Vec<Completion>, Usage), AttemptError> {
        let _slot = self.slots.acquire().await.map_err(|_| LlmError::Config("the client is shut down".into()))?;
        let body = self.config.body(req, n, stream);
        let total = self.config.total_timeout;
        let streaming = std::sync::atomic::AtomicBool::new(false);
        let mut received = String::new();
        let once = async {
            if stream {
                let mut noting = |e: StreamEvent| {
                    streaming.store(true, std::sync::atomic::Ordering::SeqCst);
                    if let StreamEvent::Delta { text, .. } = e {
                        received.push_str(text);
                    }
                    on_event(e)
                };
                let (completions, usage) = self.stream_once(&body, &mut noting).await?;
                Ok((judge.judge(completions)?, usage))
            } else {
                self.plain_once(&body).await
            }
        };
        let late = || {
            let secs = total.as_secs_f64();
            // Text that keeps coming to the limit is the model's reply running away (the reply
            // limit should have cut it), not the server failing to answer.
            if streaming.load(std::sync::atomic::Ordering::SeqCst) {
                LlmError::Timeout(format!("{} of {secs} s came", super::types::RUNAWAY_REPLY))
            } else {
                LlmError::Timeout(format!("the request took longer than {secs} s"))
            }
        };
        let mut outcome = match tokio::time::timeout(total, once).await {
            Ok(outcome) => outcome,
            Err(_) => Err(late().into()),
        };
        if !req.sampling.stop.is_empty() && is_reasoning_model(&self.config.model) && !accepts_stop(&self.config.model) {
            if let Ok((completions, _)) = &mut outcome {
                *completions = std::mem::take(completions).into_iter().map(|c| apply_stop(c, &req.sampling.stop)).collect();
            }
        }
        // What the server took up before failing: it answered, or was given the time.
        outcome.map_err(|mut e| {
            if !received.is_empty() || matches!(e.error, LlmError::BadResponse(_) | LlmError::Timeout(_)) {
                e.consumed = Some(std::mem::take(&mut received));
            }
            e
        })
    }

    /// What this client has seen of its endpoint's finish reasons (a [`super::provider::Model`]
    /// judges by its endpoint's [`super::limits::Gate`] instead, shared by every model there).
    pub fn finish_reasons(&self) -> &FinishReasons {
        &self.finish_reasons
    }

    /// One request with `n` samples, retried as configured. A caller of `chat` asks one request
    /// at a time: each attempt counts as alone at the endpoint (requests side by side go
    /// through [`super::provider::Model`], which knows).
    async fn with_retries(&self, req: &ChatRequest, n: u32, stream: bool, on_event: &mut (dyn FnMut(StreamEvent) + Send)) -> Result<ChatResponse, LlmError> {
        let sink = EventSink::new(on_event);
        let cuts = std::sync::Mutex::new(CutTries::default());
        let ((completions, usage), attempts) = retrying(&self.retry_policy(), &sink, |try_| {
            let (sink, cuts) = (&sink, &cuts);
            async move {
                let mut on_event = sink.lock().await;
                let judge = Judge { finish: &self.finish_reasons, cuts, alone: true, try_ };
                self.attempt(req, n, stream, &mut **on_event, &judge).await
            }
        })
        .await?;
        Ok(ChatResponse { completions, usage, attempts })
    }

    /// Runs a request to completion under the retry policy, each request within the call's
    /// deadline. `req.n` samples come from one request when the server supports `n`, else from
    /// separate requests (with deltas numbered by sample).
    pub async fn chat(&self, req: &ChatRequest, stream: bool, on_event: &mut (dyn FnMut(StreamEvent) + Send)) -> Result<ChatResponse, LlmError> {
        let n = req.n.max(1);
        if n == 1 || self.config.supports_n {
            return self.with_retries(req, n, stream, on_event).await;
        }
        let mut all = ChatResponse { completions: vec![], usage: Usage::default(), attempts: 0 };
        for i in 0..n as usize {
            let mut shift = |e: StreamEvent| match e {
                StreamEvent::Delta { text, .. } => on_event(StreamEvent::Delta { index: i, text }),
                other => on_event(other),
            };
            let r = self.with_retries(req, 1, stream, &mut shift).await?;
            all.completions.extend(r.completions);
            all.usage.add(r.usage);
            all.attempts += r.attempts;
        }
        Ok(all)
    }
}
