//! Model names of the form `provider/model` and where each provider listens by default.

use super::types::LlmError;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Provider {
    OpenAi,
    Azure,
    Ollama,
    Vllm,
    /// Any other OpenAI-compatible server, given by `--base-url`.
    Custom,
    Scripted,
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ModelId {
    pub provider: Provider,
    /// The model (or, for Azure, the deployment) name.
    pub model: String,
}

impl ModelId {
    /// `openai/gpt-4o`, `azure/DEPLOYMENT`, `ollama/qwen2.5-coder`, `vllm/NAME`, `scripted`, or a
    /// bare name for a server given with `--base-url`.
    pub fn parse(text: &str) -> Result<ModelId, LlmError> {
        let text = text.trim();
        if text == "scripted" || text.starts_with("scripted/") {
            return Ok(ModelId { provider: Provider::Scripted, model: text.trim_start_matches("scripted").trim_start_matches('/').to_string() });
        }
        let (provider, model) = match text.split_once('/') {
            Some((p, m)) => (p, m),
            None => ("custom", text),
        };
        let provider = match provider {
            "openai" => Provider::OpenAi,
            "azure" => Provider::Azure,
            "ollama" => Provider::Ollama,
            "vllm" => Provider::Vllm,
            "custom" => Provider::Custom,
            other => {
                return Err(LlmError::Config(format!(
                    "unknown model provider '{other}'; use openai/, azure/, ollama/, vllm/, scripted, or --base-url with a model name"
                )))
            }
        };
        if model.is_empty() {
            return Err(LlmError::Config(format!("'{text}' names no model")));
        }
        Ok(ModelId { provider, model: model.to_string() })
    }

    /// The provider's usual base URL, when it has one.
    pub fn default_base_url(&self) -> Option<&'static str> {
        match self.provider {
            Provider::OpenAi => Some("https://api.openai.com/v1"),
            Provider::Ollama => Some("http://localhost:11434/v1"),
            Provider::Vllm => Some("http://localhost:8000/v1"),
            Provider::Azure | Provider::Custom | Provider::Scripted => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_provider_names() {
        assert_eq!(ModelId::parse("openai/gpt-4o").unwrap(), ModelId { provider: Provider::OpenAi, model: "gpt-4o".into() });
        assert_eq!(ModelId::parse("ollama/qwen2.5-coder").unwrap().default_base_url(), Some("http://localhost:11434/v1"));
        assert_eq!(ModelId::parse("vllm/meta/llama-3").unwrap().model, "meta/llama-3");
        assert_eq!(ModelId::parse("scripted").unwrap().provider, Provider::Scripted);
        assert_eq!(ModelId::parse("my-model").unwrap().provider, Provider::Custom);
        assert!(ModelId::parse("acme/x").is_err());
        assert!(ModelId::parse("openai/").is_err());
    }
}
