//! Turning a run's model choices into models: configuration file and environment merged with
//! the flags (flags win), the offline scripted model when nothing else is configured, and the
//! run's record/replay cache in front of each.

use std::sync::{Arc, Mutex};
use std::time::Duration;

use anyhow::{Context as _, Result};

use crate::learn::settings::ModelChoice;
use crate::llm::cache::ModelCache;
use crate::llm::config::{default_price, resolve, FileConfig, ModelSettings};
use crate::llm::limits::shared_gate;
use crate::llm::secret::ApiKey;
use crate::llm::model_id::Provider;
use crate::llm::openai::{ClientConfig, OpenAiClient};
use crate::llm::provider::{Backend, Model};

/// Flags that choose models, shared by `train`, `bench` and the home screen.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct ModelArgs {
    /// The agent's model: openai/NAME, azure/DEPLOYMENT, ollama/NAME, vllm/NAME, scripted, or a
    /// bare name with --base-url. Default: the configuration, else `scripted` when no API key is set.
    #[arg(long)]
    pub model: Option<String>,
    /// The learner's model (default: the agent's).
    #[arg(long)]
    pub learner_model: Option<String>,
    /// Base URL of an OpenAI-compatible server.
    #[arg(long)]
    pub base_url: Option<String>,
    /// Sampling temperature of the agent.
    #[arg(long)]
    pub temperature: Option<f32>,
    /// A configuration file instead of $XDG_CONFIG_HOME/learnact/config.toml.
    #[arg(long)]
    pub config: Option<std::path::PathBuf>,
}

fn env_var(k: &str) -> Option<String> {
    std::env::var(k).ok()
}

pub fn load_config(args: &ModelArgs) -> Result<FileConfig> {
    Ok(FileConfig::load(args.config.as_deref(), &env_var)?)
}

/// The agent's and the learner's choices from flags, environment and file.
pub fn choices(args: &ModelArgs, file: &FileConfig) -> Result<(ModelChoice, ModelChoice)> {
    let agent_flags = ModelSettings { model: args.model.clone(), base_url: args.base_url.clone(), temperature: args.temperature, ..Default::default() };
    let learner_flags = ModelSettings { model: args.learner_model.clone().or(args.model.clone()), base_url: args.base_url.clone(), ..Default::default() };
    let agent = resolve(&agent_flags, &file.agent, file, &env_var)?;
    let learner_file = file.learner.clone().over(&file.agent);
    let learner = resolve(&learner_flags, &learner_file, file, &env_var)?;
    let choice = |flags: &ModelSettings, fallback: &ModelSettings, r: &crate::llm::config::ResolvedModel| ModelChoice {
        model: flags.model.clone().or(fallback.model.clone()).unwrap_or_else(|| label_of(r)),
        base_url: flags.base_url.clone().or(fallback.base_url.clone()),
        temperature: r.sampling.temperature,
        top_p: r.sampling.top_p,
        max_tokens: r.sampling.max_tokens,
        stop: r.sampling.stop.clone(),
        seed: r.sampling.seed,
    };
    Ok((choice(&agent_flags, &file.agent, &agent), choice(&learner_flags, &learner_file, &learner)))
}

fn label_of(r: &crate::llm::config::ResolvedModel) -> String {
    match r.id.provider {
        Provider::Scripted => "scripted".into(),
        Provider::OpenAi => format!("openai/{}", r.id.model),
        Provider::Azure => format!("azure/{}", r.id.model),
        Provider::Ollama => format!("ollama/{}", r.id.model),
        Provider::Vllm => format!("vllm/{}", r.id.model),
        Provider::Custom => r.id.model.clone(),
    }
}

/// Builds a model for a stored choice, with the run's cache in front.
pub fn build(choice: &ModelChoice, file: &FileConfig, seed: u64, latency_ms: u64, cache: Arc<Mutex<ModelCache>>, replay: bool) -> Result<Model> {
    let flags = ModelSettings { model: Some(choice.model.clone()), base_url: choice.base_url.clone(), ..Default::default() };
    let resolved = resolve(&flags, &ModelSettings::default(), file, &env_var).with_context(|| format!("model '{}'", choice.model))?;
    let model = if resolved.id.provider == Provider::Scripted {
        Model::scripted(seed, Duration::from_millis(latency_ms))
    } else {
        let base_url = resolved.base_url.clone().context("no server address for this model")?;
        let mut config = ClientConfig::new(base_url.clone(), resolved.id.model.clone());
        config.api_key = resolved.api_key.clone();
        let gate = shared_gate(&base_url, resolved.api_key.as_ref().map(ApiKey::expose), file.limits);
        config.azure_api_version = (resolved.id.provider == Provider::Azure).then(|| resolved.api_version.clone()).flatten();
        config.max_concurrent = file.limits.max_concurrent.max(1);
        let client = OpenAiClient::new(config)?;
        let label = label_of(&resolved);
        let price = file.prices.get(&label).copied().or_else(|| default_price(&label));
        Model::new(label, Backend::Http(client), gate, price)
    };
    Ok(model.with_cache(cache, replay))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_agent_and_a_learner_on_one_key_share_their_limits() {
        let file = FileConfig::parse("[limits]\nmax_concurrent = 2\nrequests_per_minute = 7\n[providers.vllm]\nbase_url = \"http://shared-limits-test:8000/v1\"\n", "config.toml").unwrap();
        let dir = tempfile::tempdir().unwrap();
        let cache = Arc::new(Mutex::new(ModelCache::open(&dir.path().join("cache.jsonl")).unwrap()));
        let agent = ModelChoice { model: "vllm/m".into(), ..ModelChoice::scripted() };
        let learner = ModelChoice { model: "vllm/other".into(), ..ModelChoice::scripted() };
        let a = build(&agent, &file, 0, 0, cache.clone(), false).unwrap();
        let b = build(&learner, &file, 0, 0, cache.clone(), false).unwrap();
        assert!(Arc::ptr_eq(a.gate(), b.gate()), "two roles on one endpoint and key get one gate");
        let elsewhere = ModelChoice { model: "vllm/m".into(), base_url: Some("http://shared-limits-test:9000/v1".into()), ..ModelChoice::scripted() };
        let c = build(&elsewhere, &file, 0, 0, cache, false).unwrap();
        assert!(!Arc::ptr_eq(a.gate(), c.gate()));
    }
}
