//! Counting tokens where the server does not: with the model's own tokenizer for OpenAI model
//! names (the BPE tables of `tiktoken-rs` are compiled into the binary, so counting needs no
//! network), else with a rough estimate of one token per four characters, the average for
//! English text and code under the common BPE vocabularies. Counted figures are marked
//! [`UsageSource::Counted`] and estimates [`UsageSource::Estimated`], never passed off as the
//! server's. Also the context windows of well-known models.

use tiktoken_rs::CoreBPE;

use super::types::{Message, UsageSource};

/// The estimate: characters / 4, rounded up. Exact for nothing, of the right scale for
/// English and code; it undercounts text in scripts with large characters (Chinese, emoji).
pub fn estimate_tokens(text: &str) -> u64 {
    (text.chars().count() as u64).div_ceil(4)
}

/// Tokens the chat format adds around each message (role and separators), and before the
/// reply, per OpenAI's published counting recipe for the gpt-3.5/4 family.
const PER_MESSAGE: u64 = 3;
const REPLY_PRIMING: u64 = 3;

/// How one model's text is turned into token counts.
#[derive(Clone, Copy)]
pub struct TokenCounter {
    bpe: Option<&'static CoreBPE>,
}

impl std::fmt::Debug for TokenCounter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("TokenCounter").field("source", &self.source()).finish()
    }
}

impl TokenCounter {
    /// The counter for a model named `provider/model` (or a bare name): its tokenizer when the
    /// name is a known OpenAI model, else the estimate.
    pub fn for_model(label: &str) -> TokenCounter {
        let name = label.rsplit('/').next().unwrap_or(label);
        let bpe = tiktoken_rs::tokenizer::get_tokenizer(name).and_then(|t| tiktoken_rs::bpe_for_tokenizer(t).ok());
        TokenCounter { bpe }
    }

    /// A counter that always estimates.
    pub fn estimate() -> TokenCounter {
        TokenCounter { bpe: None }
    }

    /// What figures from this counter are.
    pub fn source(&self) -> UsageSource {
        if self.bpe.is_some() {
            UsageSource::Counted
        } else {
            UsageSource::Estimated
        }
    }

    pub fn count(&self, text: &str) -> u64 {
        match self.bpe {
            Some(bpe) => bpe.encode_with_special_tokens(text).len() as u64,
            None => estimate_tokens(text),
        }
    }

    /// The prompt tokens of a chat request with these messages.
    pub fn count_messages(&self, messages: &[Message]) -> u64 {
        messages.iter().map(|m| self.count(&m.content)).sum::<u64>() + chat_overhead(messages.len())
    }

    /// The tokens at the start of `now` that a server with one prompt cache can take from the
    /// request before, `before`: the messages both share whole, then the shared start of the
    /// first one that differs.
    pub fn count_shared_prefix(&self, before: &[Message], now: &[Message]) -> u64 {
        let mut tokens = 0;
        for (a, b) in before.iter().zip(now) {
            if a == b {
                tokens += PER_MESSAGE + self.count(&b.content);
                continue;
            }
            if a.role == b.role {
                let shared =
                    a.content.char_indices().zip(b.content.chars()).find(|((_, x), y)| x != y).map_or(a.content.len().min(b.content.len()), |((i, _), _)| i);
                // The last shared token may be split differently once the texts part.
                tokens += (PER_MESSAGE + self.count(&b.content[..shared])).saturating_sub(1);
            }
            break;
        }
        tokens
    }
}

/// The tokens a chat request of `messages` messages adds around their texts.
pub fn chat_overhead(messages: usize) -> u64 {
    messages as u64 * PER_MESSAGE + REPLY_PRIMING
}

/// The context window (prompt and reply together, in tokens) of well-known models, by the name
/// after the provider (`gpt-4o`, `azure/gpt-4o` and `openai/gpt-4o` alike).
pub fn known_context_window(label: &str) -> Option<u64> {
    let name = label.rsplit('/').next().unwrap_or(label);
    let table: &[(&str, u64)] = &[
        ("gpt-4.1", 1_047_576),
        ("gpt-4o", 128_000),
        ("gpt-4-turbo", 128_000),
        ("gpt-4-32k", 32_768),
        ("gpt-4", 8_192),
        ("gpt-3.5-turbo", 16_385),
        ("o1", 200_000),
        ("o3", 200_000),
        ("o4-mini", 200_000),
    ];
    // Longest prefix first, so `gpt-4o-mini` is not taken for `gpt-4`; dated names
    // (`gpt-4o-2024-08-06`) share their family's window.
    table
        .iter()
        .filter(|(prefix, _)| name == *prefix || name.strip_prefix(prefix).is_some_and(|rest| rest.starts_with('-')))
        .max_by_key(|(prefix, _)| prefix.len())
        .map(|(_, w)| *w)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shared_prefix_is_whole_messages_then_the_shared_start_of_the_next() {
        let c = TokenCounter::estimate();
        let history = "Action: Pickup('b1')\nObservation: You pick up b1.\n";
        let before = vec![Message::system("You are an agent."), Message::user(format!("{history}Action:"))];
        let longer = vec![Message::system("You are an agent."), Message::user(format!("{history}Action: Stack('b1', 'b2')\nObservation: ok\nAction:"))];
        let other = vec![Message::system("You are an agent."), Message::user("Goal: b3 on b4.\nAction:".to_string())];
        let all = c.count_messages(&longer);
        let shared = c.count_shared_prefix(&before, &longer);
        assert!(shared > c.count_messages(&before[..1]) && shared < all, "{shared} of {all}");
        assert!(c.count_shared_prefix(&before, &other) < shared, "another episode's prompt shares only the system message");
        assert_eq!(c.count_shared_prefix(&[], &longer), 0);
        assert_eq!(c.count_shared_prefix(&longer, &longer), all - REPLY_PRIMING);
    }

    #[test]
    fn openai_names_are_counted_with_their_tokenizer_and_others_estimated() {
        let c = TokenCounter::for_model("openai/gpt-4o");
        assert_eq!(c.source(), UsageSource::Counted);
        assert_eq!(c.count("hello world"), 2);
        assert_eq!(TokenCounter::for_model("azure/gpt-35-turbo").source(), UsageSource::Counted);
        let local = TokenCounter::for_model("ollama/qwen2.5-coder");
        assert_eq!(local.source(), UsageSource::Estimated);
        assert_eq!(local.count("hello world"), 3, "eleven characters, four a token");
        let prompt = [Message::system("You are a helpful assistant."), Message::user("hello world")];
        assert_eq!(c.count_messages(&prompt), 3 + 6 + 3 + 2 + 3);
    }

    #[test]
    fn known_windows_take_the_longest_matching_family() {
        assert_eq!(known_context_window("openai/gpt-4o-mini"), Some(128_000));
        assert_eq!(known_context_window("gpt-4"), Some(8_192));
        assert_eq!(known_context_window("azure/gpt-4-0613"), Some(8_192));
        assert_eq!(known_context_window("openai/gpt-4.1-mini"), Some(1_047_576));
        assert_eq!(known_context_window("openai/gpt-3.5-turbo"), Some(16_385));
        assert_eq!(known_context_window("ollama/llama3"), None);
        assert_eq!(known_context_window("gpt-4omni"), None);
    }
}
