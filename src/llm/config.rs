//! Model configuration: a TOML file (in the XDG config folder, or given per run), environment
//! variables, and command-line flags, where flags win over the environment and the environment
//! over the file. API keys are only ever read from the environment or the file and are never
//! written anywhere by learnact.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Deserialize;

use super::model_id::{ModelId, Provider};
use super::secret::ApiKey;
use super::types::{LlmError, Sampling};

/// Settings of one model role (the agent or the learner), every field optional so that layers
/// can be merged.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelSettings {
    pub model: Option<String>,
    pub base_url: Option<String>,
    pub temperature: Option<f32>,
    pub top_p: Option<f32>,
    pub max_tokens: Option<u32>,
    pub stop: Option<Vec<String>>,
    pub seed: Option<u64>,
    /// The model's context window in tokens, prompt and reply together (default: the known
    /// window of well-known models, else no limit is applied).
    pub context_window: Option<u64>,
    /// Reasoning models (o-series, GPT-5-class): tokens of hidden reasoning allowed on top of
    /// the role's reply limit (default [`super::openai::DEFAULT_REASONING_ALLOWANCE`]); other
    /// models ignore it.
    pub reasoning_allowance: Option<u32>,
}

impl ModelSettings {
    /// `self` with every unset field taken from `lower`.
    pub fn over(self, lower: &ModelSettings) -> ModelSettings {
        ModelSettings {
            model: self.model.or_else(|| lower.model.clone()),
            base_url: self.base_url.or_else(|| lower.base_url.clone()),
            temperature: self.temperature.or(lower.temperature),
            top_p: self.top_p.or(lower.top_p),
            max_tokens: self.max_tokens.or(lower.max_tokens),
            stop: self.stop.or_else(|| lower.stop.clone()),
            seed: self.seed.or(lower.seed),
            context_window: self.context_window.or(lower.context_window),
            reasoning_allowance: self.reasoning_allowance.or(lower.reasoning_allowance),
        }
    }
}

/// Per-provider connection settings in the file.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProviderSettings {
    pub base_url: Option<String>,
    pub api_key: Option<ApiKey>,
    pub api_version: Option<String>,
}

/// `config.toml`.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FileConfig {
    #[serde(default)]
    pub agent: ModelSettings,
    #[serde(default)]
    pub learner: ModelSettings,
    #[serde(default)]
    pub providers: BTreeMap<String, ProviderSettings>,
    /// Prices by model name (`openai/gpt-4o`), for cost accounting.
    #[serde(default)]
    pub prices: BTreeMap<String, Price>,
    #[serde(default)]
    pub limits: Limits,
    /// The `[review]` section (timeout and rules), kept raw here: it belongs to the engine's
    /// review policy (`learn::review_rules::ReviewConfig`), which reads it.
    #[serde(default)]
    pub review: Option<toml::Value>,
    /// A budget for every run (`max_cost_usd`, `max_tokens`, `max_model_calls`); the flags
    /// of `train`, `bench` and `fork` win over it.
    #[serde(default)]
    pub budget: super::budget::Budget,
}

/// US dollars per million tokens.
#[derive(Debug, Clone, Copy, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Price {
    pub prompt: f64,
    pub completion: f64,
}

impl Price {
    pub fn cost(&self, usage: super::types::Usage) -> f64 {
        (usage.prompt_tokens as f64 * self.prompt + usage.completion_tokens as f64 * self.completion) / 1e6
    }
}

/// Request limits shared by all calls of a run.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(try_from = "LimitsFile")]
pub struct Limits {
    /// Requests under way at once: the figure a person gave, or with `auto` the most a run
    /// sends when the server does not say how many it serves (see `llm::slots`).
    pub max_concurrent: usize,
    /// Nobody gave a figure (or `auto` was): the server is asked how many requests it serves
    /// at once, and `max_concurrent` is the most it gets.
    pub auto: bool,
    pub requests_per_minute: Option<u32>,
    pub tokens_per_minute: Option<u64>,
    /// The order of requests once the endpoint serves one at a time.
    pub order: RequestOrder,
    /// In cache-aware order, how long the turn waits for the lane that had it before it goes
    /// to another (`[limits] turn_hold_secs`; see [`super::turns::HOLD`]).
    pub turn_hold: std::time::Duration,
}

/// The longest `[limits] turn_hold_secs`: a day.
pub const MAX_TURN_HOLD_SECS: f64 = 86_400.0;

/// The figure a run may send at once when it asks the server and the server does not say.
pub const DEFAULT_MAX_CONCURRENT: usize = 8;

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_concurrent: DEFAULT_MAX_CONCURRENT,
            auto: true,
            requests_per_minute: None,
            tokens_per_minute: None,
            order: RequestOrder::default(),
            turn_hold: super::turns::HOLD,
        }
    }
}

impl Limits {
    /// These limits with `max_concurrent` as told (`--max-concurrent auto|N`).
    pub fn told(mut self, max: MaxConcurrent) -> Limits {
        match max {
            MaxConcurrent::Auto => self.auto = true,
            MaxConcurrent::Fixed(n) => {
                self.max_concurrent = n.max(1);
                self.auto = false;
            }
        }
        self
    }
}

/// `--max-concurrent` and `[limits] max_concurrent`: `auto` (ask the server) or a figure.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MaxConcurrent {
    Auto,
    Fixed(usize),
}

impl std::str::FromStr for MaxConcurrent {
    type Err = String;

    fn from_str(s: &str) -> Result<MaxConcurrent, String> {
        match s.trim() {
            "auto" => Ok(MaxConcurrent::Auto),
            n => match n.parse::<usize>() {
                Ok(n) if n >= 1 => Ok(MaxConcurrent::Fixed(n)),
                _ => Err(format!("'{s}' is neither auto nor a number of requests of at least 1")),
            },
        }
    }
}

/// `[limits]` as written: `max_concurrent` is a number, `"auto"`, or absent (auto).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LimitsFile {
    #[serde(default)]
    max_concurrent: Option<toml::Value>,
    requests_per_minute: Option<u32>,
    tokens_per_minute: Option<u64>,
    #[serde(default)]
    order: RequestOrder,
    turn_hold_secs: Option<f64>,
}

impl TryFrom<LimitsFile> for Limits {
    type Error = String;

    fn try_from(f: LimitsFile) -> Result<Limits, String> {
        let max = match f.max_concurrent {
            None => MaxConcurrent::Auto,
            Some(toml::Value::Integer(n)) if n >= 1 => MaxConcurrent::Fixed(n as usize),
            Some(toml::Value::String(s)) if s == "auto" => MaxConcurrent::Auto,
            Some(other) => return Err(format!("max_concurrent must be \"auto\" or a number of at least 1, not {other}")),
        };
        let turn_hold = match f.turn_hold_secs {
            None => super::turns::HOLD,
            Some(s) if (0.0..=MAX_TURN_HOLD_SECS).contains(&s) => std::time::Duration::from_secs_f64(s),
            Some(s) => return Err(format!("turn_hold_secs must be a number of seconds from 0 to {MAX_TURN_HOLD_SECS}, not {s}")),
        };
        let base =
            Limits { requests_per_minute: f.requests_per_minute, tokens_per_minute: f.tokens_per_minute, order: f.order, turn_hold, ..Limits::default() };
        Ok(base.told(max))
    }
}

/// In what order an endpoint that serves one request at a time gets its requests.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Deserialize, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum RequestOrder {
    /// Each episode's (and each learner sample's) requests back to back, so every request
    /// extends the prompt of the one before and the server's prompt cache is reused.
    #[default]
    CacheAware,
    /// In the order they arrive: side-by-side episodes take turns, one request each.
    Arrival,
}

impl RequestOrder {
    pub fn name(self) -> &'static str {
        match self {
            RequestOrder::CacheAware => "cache-aware",
            RequestOrder::Arrival => "arrival",
        }
    }
}

/// Built-in prices for well-known models (USD per million tokens), overridable in the file.
pub fn default_price(model: &str) -> Option<Price> {
    let (prompt, completion) = match model {
        "openai/gpt-4o" => (2.5, 10.0),
        "openai/gpt-4o-mini" => (0.15, 0.6),
        "openai/gpt-4" => (30.0, 60.0),
        "openai/gpt-3.5-turbo" => (0.5, 1.5),
        "openai/gpt-4.1" => (2.0, 8.0),
        "openai/gpt-4.1-mini" => (0.4, 1.6),
        _ => return None,
    };
    Some(Price { prompt, completion })
}

impl FileConfig {
    pub fn parse(text: &str, source: &str) -> Result<FileConfig, LlmError> {
        toml::from_str(text).map_err(|e| LlmError::Config(format!("{source}: {}", e.message())))
    }

    /// Reads `path`, or the default file when `path` is None (a missing default file is an
    /// empty configuration; a missing named file is an error).
    pub fn load(path: Option<&Path>, env: &dyn Fn(&str) -> Option<String>) -> Result<FileConfig, LlmError> {
        let (path, required) = match path {
            Some(p) => (p.to_path_buf(), true),
            None => match default_path(env) {
                Some(p) => (p, false),
                None => return Ok(FileConfig::default()),
            },
        };
        match std::fs::read_to_string(&path) {
            Ok(text) => FileConfig::parse(&text, &path.display().to_string()),
            Err(e) if !required && e.kind() == std::io::ErrorKind::NotFound => Ok(FileConfig::default()),
            Err(e) => Err(LlmError::Config(format!("cannot read {}: {e}", path.display()))),
        }
    }
}

/// `$XDG_CONFIG_HOME/learnact/config.toml`, else `~/.config/learnact/config.toml`.
pub fn default_path(env: &dyn Fn(&str) -> Option<String>) -> Option<PathBuf> {
    let base = env("XDG_CONFIG_HOME").filter(|v| !v.is_empty()).map(PathBuf::from).or_else(|| env("HOME").map(|h| Path::new(&h).join(".config")))?;
    Some(base.join("learnact").join("config.toml"))
}

/// Everything needed to talk to one model.
#[derive(Debug, Clone, PartialEq)]
pub struct ResolvedModel {
    pub id: ModelId,
    pub base_url: Option<String>,
    pub api_key: Option<ApiKey>,
    pub api_version: Option<String>,
    pub sampling: Sampling,
}

impl ResolvedModel {
    /// The name results and logs show: `provider/model`, `scripted`, or the bare name of a
    /// custom server's model.
    pub fn label(&self) -> String {
        match self.id.provider {
            Provider::Scripted => "scripted".into(),
            Provider::OpenAi => format!("openai/{}", self.id.model),
            Provider::Azure => format!("azure/{}", self.id.model),
            Provider::Ollama => format!("ollama/{}", self.id.model),
            Provider::Vllm => format!("vllm/{}", self.id.model),
            Provider::Custom => self.id.model.clone(),
        }
    }
}

/// Settings from the environment variables the OpenAI and Azure tools use.
fn env_settings(provider: Provider, env: &dyn Fn(&str) -> Option<String>) -> ProviderSettings {
    let get = |k: &str| env(k).filter(|v| !v.is_empty());
    match provider {
        Provider::Azure => ProviderSettings {
            base_url: get("AZURE_OPENAI_ENDPOINT"),
            api_key: get("AZURE_OPENAI_API_KEY").map(ApiKey::new),
            api_version: get("OPENAI_API_VERSION"),
        },
        Provider::OpenAi | Provider::Custom => {
            ProviderSettings { base_url: get("OPENAI_BASE_URL"), api_key: get("OPENAI_API_KEY").map(ApiKey::new), api_version: None }
        }
        Provider::Ollama | Provider::Vllm | Provider::Scripted => ProviderSettings::default(),
    }
}

fn provider_key(p: Provider) -> &'static str {
    match p {
        Provider::OpenAi => "openai",
        Provider::Azure => "azure",
        Provider::Ollama => "ollama",
        Provider::Vllm => "vllm",
        Provider::Custom => "custom",
        Provider::Scripted => "scripted",
    }
}

/// Resolves one role: `flags` over the environment over `file`. With no model named anywhere,
/// the offline `scripted` model is chosen unless an OpenAI key is present.
pub fn resolve(flags: &ModelSettings, file_role: &ModelSettings, file: &FileConfig, env: &dyn Fn(&str) -> Option<String>) -> Result<ResolvedModel, LlmError> {
    let merged = flags.clone().over(file_role);
    let model = match &merged.model {
        Some(m) => m.clone(),
        None if env("OPENAI_API_KEY").is_some_and(|k| !k.is_empty()) => "openai/gpt-4o".to_string(),
        None => "scripted".to_string(),
    };
    let id = ModelId::parse(&model)?;
    let from_file = file.providers.get(provider_key(id.provider)).cloned().unwrap_or_default();
    let from_env = env_settings(id.provider, env);
    let base_url =
        flags.base_url.clone().or(from_env.base_url).or(file_role.base_url.clone()).or(from_file.base_url).or_else(|| id.default_base_url().map(String::from));
    let api_key = from_env.api_key.or(from_file.api_key);
    let api_version = from_env.api_version.or(from_file.api_version).or_else(|| (id.provider == Provider::Azure).then(|| "2024-06-01".to_string()));
    if matches!(id.provider, Provider::Azure | Provider::Custom) && base_url.is_none() {
        return Err(LlmError::Config(format!("model '{model}' needs a server address: give --base-url or set it in the configuration")));
    }
    if id.provider == Provider::OpenAi && api_key.is_none() && base_url.as_deref() == id.default_base_url() {
        return Err(LlmError::Config(format!("model '{model}' needs an API key: set OPENAI_API_KEY or providers.openai.api_key in the configuration")));
    }
    let defaults = Sampling::default();
    let sampling = Sampling {
        temperature: merged.temperature.unwrap_or(defaults.temperature),
        top_p: merged.top_p.unwrap_or(defaults.top_p),
        max_tokens: merged.max_tokens,
        stop: merged.stop.unwrap_or_default(),
        seed: merged.seed,
    };
    if !(0.0..=2.0).contains(&sampling.temperature) || !(0.0..=1.0).contains(&sampling.top_p) {
        return Err(LlmError::Config("temperature must be within 0–2 and top_p within 0–1".into()));
    }
    Ok(ResolvedModel { id, base_url, api_key, api_version, sampling })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn env_of(pairs: &'static [(&'static str, &'static str)]) -> impl Fn(&str) -> Option<String> {
        move |k| pairs.iter().find(|(n, _)| *n == k).map(|(_, v)| v.to_string())
    }

    const FILE: &str = r#"
[agent]
model = "ollama/qwen2.5-coder"
temperature = 0.2

[learner]
model = "openai/gpt-4o"
temperature = 0.7
seed = 3

[providers.openai]
api_key = "file-key"
"#;

    #[test]
    fn flags_win_over_environment_over_file() {
        let file = FileConfig::parse(FILE, "config.toml").unwrap();
        let env = env_of(&[("OPENAI_API_KEY", "env-key")]);
        let learner = resolve(&ModelSettings::default(), &file.learner, &file, &env).unwrap();
        assert_eq!(learner.api_key.as_ref().map(ApiKey::expose), Some("env-key"), "the environment wins over the file");
        assert_eq!((learner.sampling.temperature, learner.sampling.seed), (0.7, Some(3)));
        let flags = ModelSettings { temperature: Some(0.0), base_url: Some("http://127.0.0.1:9/v1".into()), ..Default::default() };
        let learner = resolve(&flags, &file.learner, &file, &env).unwrap();
        assert_eq!(learner.sampling.temperature, 0.0);
        assert_eq!(learner.base_url.as_deref(), Some("http://127.0.0.1:9/v1"));
        let agent = resolve(&ModelSettings::default(), &file.agent, &file, &env_of(&[])).unwrap();
        assert_eq!(agent.base_url.as_deref(), Some("http://localhost:11434/v1"));
        assert!(agent.api_key.is_none());
    }

    #[test]
    fn defaults_to_the_scripted_model_without_a_key() {
        let file = FileConfig::default();
        let m = resolve(&ModelSettings::default(), &file.agent, &file, &env_of(&[])).unwrap();
        assert_eq!(m.id.provider, Provider::Scripted);
        let m = resolve(&ModelSettings::default(), &file.agent, &file, &env_of(&[("OPENAI_API_KEY", "sk-very-secret")])).unwrap();
        assert_eq!(m.id.provider, Provider::OpenAi);
        assert_eq!(m.api_key.as_ref().map(ApiKey::expose), Some("sk-very-secret"));
        assert!(!format!("{m:?}").contains("sk-very-secret"), "keys never reach debug output");
    }

    #[test]
    fn no_configuration_type_prints_a_key() {
        let file = FileConfig::parse(
            "[providers.openai]\napi_key = \"sk-file-secret\"\n[providers.azure]\napi_key = \"az-file-secret\"\nbase_url = \"https://x\"\n",
            "config.toml",
        )
        .unwrap();
        let env = env_of(&[("OPENAI_API_KEY", "sk-env-secret"), ("AZURE_OPENAI_API_KEY", "az-env-secret"), ("AZURE_OPENAI_ENDPOINT", "https://x")]);
        let openai = resolve(&ModelSettings { model: Some("openai/gpt-4o".into()), ..Default::default() }, &file.agent, &file, &env).unwrap();
        let azure = resolve(&ModelSettings { model: Some("azure/dep".into()), ..Default::default() }, &file.agent, &file, &env).unwrap();
        let mut client = crate::llm::openai::ClientConfig::new("https://x", "gpt-4o");
        client.api_key = openai.api_key.clone();
        let printed = [
            format!("{file:?}"),
            format!("{file:#?}"),
            format!("{:?}", file.providers["openai"]),
            format!("{openai:?}"),
            format!("{azure:#?}"),
            format!("{client:?}"),
            format!("{}", openai.api_key.as_ref().unwrap()),
        ];
        for text in printed {
            assert!(!text.contains("secret"), "a key leaked: {text}");
        }
        assert_eq!(openai.api_key.as_ref().map(ApiKey::expose), Some("sk-env-secret"));
    }

    #[test]
    fn max_concurrent_is_auto_unless_a_figure_is_written() {
        let limits = |text: &str| FileConfig::parse(text, "config.toml").map(|f| f.limits);
        assert_eq!(limits("").unwrap(), Limits::default());
        assert!(Limits::default().auto && Limits::default().max_concurrent == DEFAULT_MAX_CONCURRENT, "the shipped figure is no instruction");
        let written = limits("[limits]\nmax_concurrent = 3\n").unwrap();
        assert_eq!((written.max_concurrent, written.auto), (3, false), "a figure the user wrote is one");
        let auto = limits("[limits]\nmax_concurrent = \"auto\"\norder = \"arrival\"\n").unwrap();
        assert_eq!((auto.max_concurrent, auto.auto, auto.order), (DEFAULT_MAX_CONCURRENT, true, RequestOrder::Arrival));
        assert!(limits("[limits]\nrequests_per_minute = 5\n").unwrap().auto, "a [limits] table without the figure asks the server");
        let e = limits("[limits]\nmax_concurrent = 0\n").unwrap_err().to_string();
        assert!(e.contains("max_concurrent must be \"auto\" or a number of at least 1"), "{e}");
        assert!(limits("[limits]\nmax_concurent = 2\n").is_err(), "unknown keys are still refused");
        assert_eq!("auto".parse(), Ok(MaxConcurrent::Auto));
        assert_eq!("4".parse(), Ok(MaxConcurrent::Fixed(4)));
        assert!("0".parse::<MaxConcurrent>().is_err() && "many".parse::<MaxConcurrent>().is_err());
        let told = written.told(MaxConcurrent::Auto);
        assert_eq!((told.max_concurrent, told.auto), (3, true), "--max-concurrent auto asks the server, at most the written figure");
        assert_eq!(Limits::default().told(MaxConcurrent::Fixed(1)), Limits { max_concurrent: 1, auto: false, ..Limits::default() });
    }

    #[test]
    fn the_turn_hold_is_three_seconds_unless_written() {
        let limits = |text: &str| FileConfig::parse(text, "config.toml").map(|f| f.limits);
        assert_eq!(limits("").unwrap().turn_hold, std::time::Duration::from_secs(3));
        assert_eq!(limits("[limits]\nturn_hold_secs = 0.5\n").unwrap().turn_hold, std::time::Duration::from_millis(500));
        assert_eq!(limits("[limits]\nturn_hold_secs = 600\n").unwrap().turn_hold, std::time::Duration::from_secs(600), "a whole number too");
        for bad in ["-1", "1e9", "nan"] {
            let e = limits(&format!("[limits]\nturn_hold_secs = {bad}\n")).unwrap_err().to_string();
            assert!(e.contains("turn_hold_secs must be a number of seconds from 0 to 86400"), "{bad}: {e}");
        }
    }

    #[test]
    fn clear_errors() {
        let file = FileConfig::default();
        let needs_key = ModelSettings { model: Some("openai/gpt-4o".into()), ..Default::default() };
        assert!(resolve(&needs_key, &file.agent, &file, &env_of(&[])).unwrap_err().to_string().contains("OPENAI_API_KEY"));
        let azure = ModelSettings { model: Some("azure/dep".into()), ..Default::default() };
        assert!(resolve(&azure, &file.agent, &file, &env_of(&[])).unwrap_err().to_string().contains("--base-url"));
        let azure_env = env_of(&[("AZURE_OPENAI_ENDPOINT", "https://x.openai.azure.com"), ("AZURE_OPENAI_API_KEY", "a")]);
        let m = resolve(&azure, &file.agent, &file, &azure_env).unwrap();
        assert_eq!(m.api_version.as_deref(), Some("2024-06-01"));
        let hot = ModelSettings { temperature: Some(3.0), ..Default::default() };
        assert!(resolve(&hot, &file.agent, &file, &env_of(&[])).is_err());
        let e = FileConfig::parse("[agent]\nmodle = 1\n", "config.toml").unwrap_err().to_string();
        assert!(e.starts_with("config.toml: unknown field `modle`"), "{e}");
        let missing = FileConfig::load(Some(Path::new("/nonexistent/learnact.toml")), &env_of(&[])).unwrap_err();
        assert!(missing.to_string().contains("cannot read /nonexistent/learnact.toml"));
        assert_eq!(FileConfig::load(None, &env_of(&[("XDG_CONFIG_HOME", "/nonexistent")])).unwrap(), FileConfig::default());
    }
}
