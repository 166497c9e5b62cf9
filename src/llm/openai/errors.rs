//! How the OpenAI-compatible client maps what went wrong (transport errors, failing statuses, `Retry-After`) to model errors.

use std::time::Duration;

use serde_json::Value as Json;

use crate::llm::retry::AttemptError;
use crate::llm::types::LlmError;

pub(super) fn classify(e: reqwest::Error) -> LlmError {
    if e.is_timeout() {
        LlmError::Timeout("the request timed out".into())
    } else if e.is_connect() {
        LlmError::Connection(root_cause(&e))
    } else if e.is_body() || e.is_decode() {
        LlmError::BadResponse(format!("the stream ended early ({})", root_cause(&e)))
    } else {
        LlmError::Connection(root_cause(&e))
    }
}

pub(super) fn root_cause(e: &dyn std::error::Error) -> String {
    let mut cur = e;
    while let Some(next) = cur.source() {
        cur = next;
    }
    cur.to_string()
}

fn parse_retry_after(headers: &reqwest::header::HeaderMap) -> Option<Duration> {
    let v = headers.get(reqwest::header::RETRY_AFTER)?.to_str().ok()?;
    v.trim().parse::<f64>().ok().filter(|s| s.is_finite() && *s >= 0.0).map(|s| Duration::from_secs_f64(s.min(300.0)))
}

/// The error of an attempt the server answered with a failing status.
pub(super) async fn status_error(resp: reqwest::Response) -> AttemptError {
    let status = resp.status().as_u16();
    let retry_after = parse_retry_after(resp.headers());
    let text = resp.text().await.unwrap_or_default();
    let message = serde_json::from_str::<Json>(&text)
        .ok()
        .and_then(|j| j.pointer("/error/message").and_then(Json::as_str).map(str::to_string))
        .unwrap_or_else(|| text.chars().take(200).collect());
    let error = if status == 401 || status == 403 { LlmError::Auth(status) } else { LlmError::Http { status, message } };
    AttemptError { error, retry_after, consumed: None }
}
