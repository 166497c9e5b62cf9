//! The JSON body of a Chat Completions request: sampling, the fields reasoning models take instead, and the grammar field each server reads.

use serde_json::{json, Value as Json};

use super::client_config::ClientConfig;
use crate::llm::types::{ChatRequest, Completion, GrammarField};

/// OpenAI's reasoning models (the o1, o3 and o4 families, and gpt-5 but for its chat model),
/// by the name after the provider.
pub fn is_reasoning_model(model: &str) -> bool {
    let name = model.rsplit('/').next().unwrap_or(model).to_ascii_lowercase();
    let family = |prefix: &str| name == prefix || name.strip_prefix(prefix).is_some_and(|rest| rest.starts_with('-'));
    ["o1", "o3", "o4-mini", "o4"].iter().any(|p| family(p)) || (family("gpt-5") || name.starts_with("gpt-5.")) && !name.contains("-chat")
}

/// Whether a reasoning model takes `stop`: OpenAI's reference says o3 and o4-mini do not, and
/// o1-mini, o1-preview and the GPT-5 family refuse it too; o1 and o3-mini take it.
pub fn accepts_stop(model: &str) -> bool {
    let name = model.rsplit('/').next().unwrap_or(model).to_ascii_lowercase();
    let family = |prefix: &str| name == prefix || name.strip_prefix(prefix).is_some_and(|rest| rest.starts_with('-'));
    if !is_reasoning_model(&name) {
        return true;
    }
    (family("o1") && !name.starts_with("o1-mini") && !name.starts_with("o1-preview")) || family("o3-mini")
}

/// A reply to a request whose stop sequences the model does not take, cut where the first of
/// them begins, as the server would have cut it (the stop itself is not part of the reply).
pub(super) fn apply_stop(mut c: Completion, stop: &[String]) -> Completion {
    if let Some(at) = stop.iter().filter(|s| !s.is_empty()).filter_map(|s| c.text.find(s.as_str())).min() {
        c.text.truncate(at);
        c.finish_reason = Some("stop".into());
    }
    c
}

impl ClientConfig {
    /// The JSON body of a request with `n` samples (streamed when `stream`) under this configuration.
    pub(super) fn body(&self, req: &ChatRequest, n: u32, stream: bool) -> Json {
        let s = &req.sampling;
        let mut body = json!({
            "model": self.model,
            "messages": req.messages,
            "stream": stream,
        });
        if n > 1 {
            body["n"] = json!(n);
        }
        if is_reasoning_model(&self.model) {
            // These models count their hidden reasoning against the limit under its own name
            // (`max_completion_tokens`), so the reply's own cap gets the reasoning allowance on
            // top; they refuse temperature, top_p and seed, and all but o1 and o3-mini refuse
            // stop (the reply is then cut at the stop here, see `apply_stop`).
            if let Some(m) = s.max_tokens {
                body["max_completion_tokens"] = json!(m.saturating_add(self.reasoning_allowance));
            }
            if !s.stop.is_empty() && accepts_stop(&self.model) {
                body["stop"] = json!(s.stop);
            }
        } else {
            body["temperature"] = json!(s.temperature);
            body["top_p"] = json!(s.top_p);
            if let Some(m) = s.max_tokens {
                body["max_tokens"] = json!(m);
            }
            if !s.stop.is_empty() {
                body["stop"] = json!(s.stop);
            }
            if let Some(seed) = s.seed {
                body["seed"] = json!(seed);
            }
        }
        if stream {
            body["stream_options"] = json!({"include_usage": true});
        }
        if let Some(g) = &req.grammar {
            match g.field {
                GrammarField::Grammar => body["grammar"] = json!(g.gbnf),
                GrammarField::StructuredOutputs => body["structured_outputs"] = json!({"grammar": g.gbnf}),
                GrammarField::GuidedGrammar => body["guided_grammar"] = json!(g.gbnf),
            }
        }
        body
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::llm::openai::client_config::DEFAULT_REASONING_ALLOWANCE;
    use crate::llm::{Message, Sampling};

    fn body_for(model: &str) -> Json {
        let client = ClientConfig::new("http://127.0.0.1:9/v1", model);
        let sampling = Sampling { temperature: 0.7, top_p: 0.9, max_tokens: Some(300), stop: vec!["\nObservation".into()], seed: Some(3) };
        client.body(&ChatRequest { messages: vec![Message::user("hi")], sampling, n: 1, grammar: None }, 1, true)
    }

    #[test]
    fn a_grammar_goes_into_the_field_its_server_reads() {
        let client = ClientConfig::new("http://127.0.0.1:9/v1", "qwen");
        let mut request = ChatRequest::new(vec![Message::user("hi")], Sampling::default());
        assert!(["grammar", "structured_outputs", "guided_grammar"].iter().all(|f| client.body(&request, 1, true).get(f).is_none()), "no grammar, no field");
        let gbnf = "root ::= \"ok\"\n".to_string();
        for (field, pointer) in [
            (GrammarField::Grammar, "/grammar"),
            (GrammarField::StructuredOutputs, "/structured_outputs/grammar"),
            (GrammarField::GuidedGrammar, "/guided_grammar"),
        ] {
            request.grammar = Some(crate::llm::Grammar { gbnf: gbnf.clone(), field });
            let body = client.body(&request, 1, true);
            assert_eq!(body.pointer(pointer).and_then(Json::as_str), Some(gbnf.as_str()), "{field:?}: {body}");
            let others = ["grammar", "structured_outputs", "guided_grammar"].iter().filter(|f| body.get(**f).is_some()).count();
            assert_eq!(others, 1, "one field only: {body}");
        }
    }

    #[test]
    fn reasoning_models_get_their_allowance_on_top_of_the_cap_and_the_stop_where_it_is_taken() {
        for model in ["o1", "o1-mini", "o3", "o3-mini", "o4-mini-2025-04-16", "gpt-5", "gpt-5-mini", "openai/o3"] {
            let body = body_for(model);
            assert_eq!(body["max_completion_tokens"], 300 + DEFAULT_REASONING_ALLOWANCE, "{model}: {body}");
            for refused in ["max_tokens", "temperature", "top_p", "seed"] {
                assert!(body.get(refused).is_none(), "{model} is sent no {refused}: {body}");
            }
            let takes_stop = ["o1", "o3-mini"].contains(&model);
            assert_eq!(body.get("stop").is_some(), takes_stop, "{model}: {body}");
        }
        for model in ["gpt-4o", "gpt-5-chat-latest", "o1x", "qwen", "omni-o3"] {
            let body = body_for(model);
            assert_eq!((body["max_tokens"].as_u64(), body["stop"][0].as_str(), body["seed"].as_u64()), (Some(300), Some("\nObservation"), Some(3)), "{model}");
            assert!(body.get("max_completion_tokens").is_none() && (body["temperature"].as_f64().unwrap() - 0.7).abs() < 1e-6, "{model}: {body}");
        }
        let mut config = ClientConfig::new("http://127.0.0.1:9/v1", "o4-mini");
        config.reasoning_allowance = 1000;
        let client = config;
        let sampling = Sampling { max_tokens: Some(256), ..Sampling::default() };
        let body = client.body(&ChatRequest { messages: vec![Message::user("hi")], sampling, n: 1, grammar: None }, 1, false);
        assert_eq!(body["max_completion_tokens"], 1256, "the configured allowance: {body}");
    }

    #[test]
    fn a_reply_of_a_model_that_takes_no_stop_is_cut_at_the_stop_here() {
        let stop = ["\nObservation".to_string(), "\nObs:".to_string()];
        let c = Completion { text: "Action: Pickup('b1')\nObservation: b1 is held.\nObs: more".into(), finish_reason: Some("stop".into()) };
        assert_eq!(apply_stop(c, &stop).text, "Action: Pickup('b1')");
        let c = Completion { text: "Action: Pickup('b1')".into(), finish_reason: Some("length".into()) };
        assert_eq!(apply_stop(c.clone(), &stop), c, "a reply without a stop is left as it is");
    }
}
