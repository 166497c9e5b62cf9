//! One model as the engine uses it: the HTTP client or the scripted model behind the same call,
//! with the run's record/replay cache in front, the request and token limits, and usage and cost
//! accounting per call. `replay` mode answers from the cache alone and fails clearly on a miss.

use std::collections::VecDeque;
use std::sync::{Arc, Mutex};
use std::time::Duration;

use tokio::time::Instant;

use tokio::sync::Semaphore;

use super::cache::{CallKey, ModelCache};
use super::config::{Limits, Price};
use super::openai::OpenAiClient;
use super::scripted::{estimate_tokens, ScriptedModel};
use super::types::{ChatRequest, Completion, LlmError, StreamEvent, Usage};

/// What answers the requests.
pub enum Backend {
    Http(OpenAiClient),
    /// The offline model, with an optional simulated latency per call (benchmarks, demos).
    Scripted { model: ScriptedModel, latency: Duration },
}

/// The answer to one sample of a request.
#[derive(Debug, Clone, PartialEq)]
pub struct SampleAnswer {
    pub completion: Completion,
    pub usage: Usage,
    pub cached: bool,
    pub cost_usd: f64,
}

/// Requests and tokens per minute, over a sliding window.
struct RateLimiter {
    rpm: Option<u32>,
    tpm: Option<u64>,
    window: Mutex<VecDeque<(Instant, u64)>>,
}

impl RateLimiter {
    /// Waits until a request of about `tokens` tokens fits in the last minute's budget, then
    /// books it.
    async fn acquire(&self, tokens: u64) {
        if self.rpm.is_none() && self.tpm.is_none() {
            return;
        }
        loop {
            let wait = {
                let mut w = self.window.lock().expect("rate window");
                let now = Instant::now();
                while w.front().is_some_and(|(t, _)| now.duration_since(*t) >= Duration::from_secs(60)) {
                    w.pop_front();
                }
                let used: u64 = w.iter().map(|(_, n)| n).sum();
                let too_many = self.rpm.is_some_and(|r| w.len() as u32 >= r);
                let too_big = self.tpm.is_some_and(|t| !w.is_empty() && used + tokens > t);
                if !too_many && !too_big {
                    w.push_back((now, tokens));
                    None
                } else {
                    w.front().map(|(t, _)| Duration::from_secs(60).saturating_sub(now.duration_since(*t)) + Duration::from_millis(5))
                }
            };
            match wait {
                None => return,
                Some(d) => tokio::time::sleep(d).await,
            }
        }
    }
}

/// A model with its cache, limits and prices.
pub struct Model {
    /// `provider/model` as shown wherever results appear (`scripted` for the offline model).
    pub label: String,
    backend: Backend,
    cache: Option<Arc<Mutex<ModelCache>>>,
    replay: bool,
    price: Option<Price>,
    concurrency: Arc<Semaphore>,
    limiter: RateLimiter,
}

impl Model {
    pub fn new(label: impl Into<String>, backend: Backend, limits: Limits, price: Option<Price>) -> Model {
        Model {
            label: label.into(),
            backend,
            cache: None,
            replay: false,
            price,
            concurrency: Arc::new(Semaphore::new(limits.max_concurrent.max(1))),
            limiter: RateLimiter { rpm: limits.requests_per_minute, tpm: limits.tokens_per_minute, window: Mutex::new(VecDeque::new()) },
        }
    }

    pub fn scripted(seed: u64, latency: Duration) -> Model {
        Model::new("scripted", Backend::Scripted { model: ScriptedModel::new(seed), latency }, Limits { max_concurrent: 64, ..Limits::default() }, None)
    }

    pub fn with_cache(mut self, cache: Arc<Mutex<ModelCache>>, replay: bool) -> Model {
        self.cache = Some(cache);
        self.replay = replay;
        self
    }

    pub fn is_scripted(&self) -> bool {
        matches!(self.backend, Backend::Scripted { .. })
    }

    fn cost(&self, usage: Usage) -> f64 {
        self.price.map(|p| p.cost(usage)).unwrap_or(0.0)
    }

    /// Answers sample `sample` of `request` (request.n is ignored). Streamed text is passed to
    /// `on_delta` as it arrives; an answer from the cache is passed whole.
    pub async fn sample(
        &self,
        request: &ChatRequest,
        sample: u32,
        on_delta: &mut (dyn FnMut(&str) + Send),
    ) -> Result<SampleAnswer, LlmError> {
        let key = CallKey { model: &self.label, messages: &request.messages, sampling: &request.sampling, sample };
        if let Some(cache) = &self.cache {
            if let Some(hit) = cache.lock().expect("cache lock").get(&key) {
                on_delta(&hit.completion.text);
                return Ok(SampleAnswer { completion: hit.completion.clone(), usage: hit.usage, cached: true, cost_usd: 0.0 });
            }
        }
        if self.replay {
            return Err(LlmError::Config(format!(
                "replay mode: the cache holds no answer for this {} call; run without --replay to ask the model",
                self.label
            )));
        }
        let _permit = self.concurrency.acquire().await.map_err(|_| LlmError::Config("the model is shut down".into()))?;
        let estimate: u64 = request.messages.iter().map(|m| estimate_tokens(&m.content)).sum::<u64>()
            + u64::from(request.sampling.max_tokens.unwrap_or(256));
        self.limiter.acquire(estimate).await;
        let (completion, usage) = match &self.backend {
            Backend::Http(client) => {
                let mut one = request.clone();
                one.n = 1;
                if sample > 0 {
                    // A distinct seed per sample, so servers that honour seeds give K different samples.
                    one.sampling.seed = one.sampling.seed.map(|s| s.wrapping_add(u64::from(sample)));
                }
                let mut forward = |e: StreamEvent| {
                    if let StreamEvent::Delta { text, .. } = e {
                        on_delta(text);
                    }
                };
                let response = client.chat(&one, true, &mut forward).await?;
                let completion = response.completions.into_iter().next().ok_or_else(|| LlmError::BadResponse("no choices in the answer".into()))?;
                (completion, response.usage)
            }
            Backend::Scripted { model, latency } => {
                let (completion, usage) = model.sample(request, sample);
                if !latency.is_zero() {
                    tokio::time::sleep(*latency).await;
                }
                for chunk in completion.text.split_inclusive(' ') {
                    on_delta(chunk);
                }
                (completion, usage)
            }
        };
        if let Some(cache) = &self.cache {
            cache
                .lock()
                .expect("cache lock")
                .put(&key, completion.clone(), usage)
                .map_err(|e| LlmError::Config(format!("cannot write the model cache: {e}")))?;
        }
        Ok(SampleAnswer { cost_usd: self.cost(usage), completion, usage, cached: false })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::llm::types::{Message, Sampling};

    fn request(temperature: f32) -> ChatRequest {
        ChatRequest {
            messages: vec![Message::user("Could you help?")],
            sampling: Sampling { temperature, ..Sampling::default() },
            n: 1,
        }
    }

    #[tokio::test]
    async fn cached_answers_are_replayed_and_misses_fail_in_replay_mode() {
        let dir = std::env::temp_dir().join(format!("learnact-provider-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let cache = Arc::new(Mutex::new(ModelCache::open(&dir.join("cache.jsonl")).unwrap()));
        let model = Model::scripted(1, Duration::ZERO).with_cache(cache.clone(), false);
        let first = model.sample(&request(0.0), 0, &mut |_| {}).await.unwrap();
        assert!(!first.cached);
        let again = model.sample(&request(0.0), 0, &mut |_| {}).await.unwrap();
        assert!(again.cached);
        assert_eq!(again.completion, first.completion);
        let replay = Model::scripted(1, Duration::ZERO).with_cache(cache, true);
        assert!(replay.sample(&request(0.0), 0, &mut |_| {}).await.unwrap().cached);
        let miss = replay.sample(&request(0.0), 7, &mut |_| {}).await.unwrap_err();
        assert!(miss.to_string().contains("replay mode"), "{miss}");
        std::fs::remove_dir_all(&dir).ok();
    }

    #[tokio::test(start_paused = true)]
    async fn requests_per_minute_are_limited() {
        let limiter = RateLimiter { rpm: Some(2), tpm: None, window: Mutex::new(VecDeque::new()) };
        let start = tokio::time::Instant::now();
        limiter.acquire(1).await;
        limiter.acquire(1).await;
        assert!(start.elapsed() < Duration::from_secs(1));
        // The third request in a minute waits for the window to move; with paused time the
        // sleep completes at once, so only the ordering is checked here.
        limiter.acquire(1).await;
        assert_eq!(limiter.window.lock().unwrap().len(), 1);
    }

    #[test]
    fn costs_follow_the_price_table() {
        let p = Price { prompt: 2.5, completion: 10.0 };
        let c = p.cost(Usage { prompt_tokens: 1_000_000, completion_tokens: 100_000 });
        assert!((c - 3.5).abs() < 1e-9);
    }
}
