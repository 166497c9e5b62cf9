//! Reading a streamed answer: the server-sent events, how their chunks add up to completions, and the rules by which a stream without a finish reason is a cut or a whole reply.

use std::time::Duration;

use futures_util::StreamExt;
use serde_json::Value as Json;

use super::errors::classify;
use crate::llm::retry::AttemptError;
use crate::llm::types::{Completion, LlmError, StreamEvent, Usage};

/// How a stream that a one-request-at-a-time server cut off for another request is reported.
/// It is retried like a stream that ended early; `provider` also puts the endpoint's requests
/// one at a time from then on.
pub const INTERRUPTED: &str =
    "the server closed the stream with no text and no finish reason, as a server that serves one request at a time does when another request arrives";

/// How a stream that ended with `[DONE]` in the middle of a reply is reported: text came, but
/// no finish reason. A server cuts a reply so when it gives the model to another request, or
/// when it fails; the text is a part, not the reply, and is asked again like a stream that
/// ended early (and, like [`INTERRUPTED`], puts the endpoint's requests one at a time when it
/// happened beside another request). Some servers never send a finish reason at all: see
/// [`FinishReasons`] for how such a server is told apart from one that cuts replies.
pub const CUT_MID_REPLY: &str = "the server ended the stream in the middle of the reply (text, then [DONE] with no finish reason)";

/// What an endpoint has shown of how it ends a whole reply. A streamed reply that ends with
/// `[DONE]` after some text but without a finish reason is a cut ([`CUT_MID_REPLY`]) on an
/// endpoint that is known to send finish reasons (it sent one once) and while nothing is known
/// yet. An endpoint is taken to never send finish reasons, and such replies to be whole, once
/// one call proves it with attempts that ran alone at the endpoint (no other request of this
/// process beside them, so no other request can have cut them): two attempts in a row with
/// the identical reply (a cut at the same place twice is not what a server that gives the
/// model to another request does), or a cut on every try of the call. A finish reason seen
/// later puts the endpoint back among those that send them.
#[derive(Debug, Default)]
pub struct FinishReasons(std::sync::atomic::AtomicU8);

const FINISH_UNKNOWN: u8 = 0;
const FINISH_SENT: u8 = 1;
const FINISH_NEVER: u8 = 2;

impl FinishReasons {
    fn get(&self) -> u8 {
        self.0.load(std::sync::atomic::Ordering::SeqCst)
    }

    /// Whether the endpoint has been proven to end whole replies without a finish reason.
    pub fn never_sent(&self) -> bool {
        self.get() == FINISH_NEVER
    }

    /// Whether the endpoint has sent a finish reason (so a reply without one is a cut).
    pub fn sent(&self) -> bool {
        self.get() == FINISH_SENT
    }
}

/// Which attempt of a call this is, as [`crate::llm::retry::retrying`] counts them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Try {
    /// From 1.
    pub number: u32,
    /// No retry follows this one, whatever it ends in.
    pub last: bool,
}

/// The attempts of one call that ended mid-reply so far (see [`FinishReasons`]).
#[derive(Debug, Default)]
pub struct CutTries {
    cuts: u32,
    /// The reply of the last attempt, if it ran alone and was cut.
    last_alone: Option<Vec<String>>,
}

/// How the replies of one attempt are judged: what the endpoint has shown, this call's cuts so
/// far, whether the attempt ran alone at the endpoint and which try it is.
pub struct Judge<'a> {
    pub finish: &'a FinishReasons,
    pub cuts: &'a std::sync::Mutex<CutTries>,
    pub alone: bool,
    pub try_: Try,
}

impl Judge<'_> {
    /// The completions of a streamed attempt, or [`CUT_MID_REPLY`] when one of them ended
    /// without a finish reason on an endpoint not proven to send none.
    pub(super) fn judge(&self, completions: Vec<Completion>) -> Result<Vec<Completion>, LlmError> {
        use std::sync::atomic::Ordering;
        if completions.iter().all(|c| c.finish_reason.is_some()) {
            self.finish.0.store(FINISH_SENT, Ordering::SeqCst);
            return Ok(completions);
        }
        let mut cuts = self.cuts.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        match self.finish.get() {
            FINISH_NEVER => return Ok(completions),
            FINISH_SENT => {}
            _ if self.alone => {
                let texts: Vec<String> = completions.iter().map(|c| c.text.clone()).collect();
                let repeated = cuts.last_alone.as_ref() == Some(&texts);
                let every_try = self.try_.last && cuts.cuts + 1 == self.try_.number;
                if repeated || every_try {
                    let _ = self.finish.0.compare_exchange(FINISH_UNKNOWN, FINISH_NEVER, Ordering::SeqCst, Ordering::SeqCst);
                    return Ok(completions);
                }
                cuts.last_alone = Some(texts);
            }
            _ => cuts.last_alone = None,
        }
        cuts.cuts += 1;
        Err(LlmError::BadResponse(CUT_MID_REPLY.into()))
    }
}

/// Accumulates the chunks of a streamed answer.
#[derive(Default)]
struct StreamState {
    texts: Vec<String>,
    finish: Vec<Option<String>>,
    usage: Usage,
    /// llama.cpp's server tells in `timings.cache_n` how much of the prompt its cache held.
    cache_n: Option<u64>,
    saw_choice: bool,
    done: bool,
}

impl StreamState {
    fn slot(&mut self, i: usize) {
        if self.texts.len() <= i {
            self.texts.resize(i + 1, String::new());
            self.finish.resize(i + 1, None);
        }
    }

    /// Applies one `data:` payload, reporting new text through `on_event`.
    fn apply(&mut self, data: &str, on_event: &mut (dyn FnMut(StreamEvent) + Send)) -> Result<(), LlmError> {
        if data.trim() == "[DONE]" {
            self.done = true;
            return Ok(());
        }
        let chunk: Json = serde_json::from_str(data).map_err(|e| LlmError::BadResponse(format!("a stream chunk is not JSON ({e})")))?;
        if let Some(err) = chunk.get("error") {
            let message = err.get("message").and_then(Json::as_str).unwrap_or("unknown error");
            return Err(LlmError::Http { status: 500, message: message.to_string() });
        }
        if let Some(u) = chunk.get("usage").filter(|u| !u.is_null()) {
            self.usage = usage_of(u);
        }
        if let Some(n) = chunk.pointer("/timings/cache_n").and_then(Json::as_u64) {
            self.cache_n = Some(n);
        }
        for choice in chunk.get("choices").and_then(Json::as_array).into_iter().flatten() {
            self.saw_choice = true;
            let i = choice.get("index").and_then(Json::as_u64).unwrap_or(0).min(1024) as usize;
            self.slot(i);
            if let Some(text) = choice.pointer("/delta/content").and_then(Json::as_str) {
                if !text.is_empty() {
                    self.texts[i].push_str(text);
                    on_event(StreamEvent::Delta { index: i, text });
                }
            }
            if let Some(f) = choice.get("finish_reason").and_then(Json::as_str) {
                self.finish[i] = Some(f.to_string());
            }
        }
        Ok(())
    }

    fn finish(mut self) -> Result<(Vec<Completion>, Usage), LlmError> {
        if let (0, Some(n)) = (self.usage.cached_prompt_tokens, self.cache_n) {
            self.usage.cached_prompt_tokens = n;
        }
        if !self.saw_choice {
            return Err(LlmError::BadResponse("the answer has no choices".into()));
        }
        if !self.done && self.finish.iter().any(Option::is_none) {
            return Err(LlmError::BadResponse("the stream ended before the answer was complete".into()));
        }
        // llama-cpp-python's server ends a stream this way when another request takes the model
        // from it: a role chunk, then [DONE], with neither text nor a finish reason. That is no
        // answer, not an empty one.
        if self.texts.iter().zip(&self.finish).any(|(t, f)| t.is_empty() && f.is_none()) {
            return Err(LlmError::BadResponse(INTERRUPTED.into()));
        }
        completions(self.texts.into_iter().zip(self.finish).collect(), self.usage)
    }
}

/// The server's figures. Missing fields read as zero, which `provider` takes for "not told"
/// and counts itself.
pub(super) fn usage_of(u: &Json) -> Usage {
    Usage {
        prompt_tokens: u.get("prompt_tokens").and_then(Json::as_u64).unwrap_or(0),
        completion_tokens: u.get("completion_tokens").and_then(Json::as_u64).unwrap_or(0),
        cached_prompt_tokens: u.pointer("/prompt_tokens_details/cached_tokens").and_then(Json::as_u64).unwrap_or(0),
        source: crate::llm::types::UsageSource::Reported,
    }
}

pub(super) fn completions(items: Vec<(String, Option<String>)>, usage: Usage) -> Result<(Vec<Completion>, Usage), LlmError> {
    if items.iter().any(|(_, f)| f.as_deref() == Some("content_filter")) {
        return Err(LlmError::ContentFilter);
    }
    Ok((items.into_iter().map(|(text, finish_reason)| Completion { text, finish_reason }).collect(), usage))
}

/// Reads a streamed answer's server-sent events, each chunk within `idle` of the last.
pub(super) async fn read(
    resp: reqwest::Response,
    idle: Duration,
    on_event: &mut (dyn FnMut(StreamEvent) + Send),
) -> Result<(Vec<Completion>, Usage), AttemptError> {
    let mut stream = resp.bytes_stream();
    let mut state = StreamState::default();
    let mut pending: Vec<u8> = Vec::new();
    loop {
        let next =
            tokio::time::timeout(idle, stream.next()).await.map_err(|_| LlmError::Timeout(format!("the stream stalled for {} s", idle.as_secs_f64())))?;
        let Some(chunk) = next else { break };
        pending.extend_from_slice(&chunk.map_err(classify)?);
        while let Some(i) = pending.iter().position(|&b| b == b'\n') {
            let line: Vec<u8> = pending.drain(..=i).collect();
            let line = String::from_utf8_lossy(&line);
            if let Some(data) = line.trim_end().strip_prefix("data:") {
                state.apply(data.trim_start(), on_event)?;
            }
        }
        if pending.len() > 16 * 1024 * 1024 {
            return Err(LlmError::BadResponse("a stream line is longer than 16 MiB".into()).into());
        }
    }
    Ok(state.finish()?)
}
