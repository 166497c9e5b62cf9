//! The environments that ship with learnact (data in `envs/`, embedded in the binary) and how a
//! command line's `--env/--domain/--problem` choice becomes a running environment.

use std::path::Path;
use std::sync::{Arc, LazyLock};

use include_dir::{include_dir, Dir};
use serde::Deserialize;

use super::pddl::spec::{ActionConfig, CleanConfig, PddlSpec};
use super::pddl::{self, LoadError, PddlEnv, PddlWorld, Source};
use super::{Dialect, Environment};

static ENVS: Dir<'static> = include_dir!("$CARGO_MANIFEST_DIR/envs");

/// `envs/<name>/env.toml`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnvConfig {
    pub name: String,
    pub title: String,
    pub summary: String,
    /// System message of the agent prompt.
    pub system: String,
    /// Task description of the agent prompt.
    pub instruction: String,
    /// Default training problems.
    pub train: Vec<String>,
    pub actions: Vec<ActionConfig>,
    #[serde(default)]
    pub clean: CleanConfig,
    /// An in-context example trajectory for the agent prompt (clean dialect), recorded on
    /// `example_problem`.
    #[serde(default)]
    pub example: String,
    #[serde(default)]
    pub example_problem: String,
}

/// A shipped environment with its domain and problems.
#[derive(Debug)]
pub struct BuiltinEnv {
    pub config: EnvConfig,
    pub domain_text: &'static str,
    /// (name, PDDL text), sorted by name.
    pub problems: Vec<(String, &'static str)>,
    /// `scripted.toml`: what the offline scripted model knows about this environment.
    pub scripted: Option<&'static str>,
}

impl BuiltinEnv {
    /// The problems not in the training split, in order.
    pub fn test_problems(&self) -> Vec<&str> {
        self.problems.iter().map(|(n, _)| n.as_str()).filter(|n| !self.config.train.iter().any(|t| t == n)).collect()
    }

    pub fn spec(&self, domain: &pddl::Domain) -> Result<PddlSpec, String> {
        PddlSpec::from_config(domain, &self.config.name, &self.config.actions, &self.config.clean)
    }

    /// Finds a problem by name (`p04`) or by 1-based position (`4`).
    pub fn problem(&self, id: &str) -> Option<&(String, &'static str)> {
        self.problems.iter().find(|(n, _)| n == id).or_else(|| {
            let i: usize = id.parse().ok()?;
            self.problems.get(i.checked_sub(1)?)
        })
    }
}

static BUILTIN: LazyLock<Vec<BuiltinEnv>> = LazyLock::new(|| {
    let mut envs: Vec<BuiltinEnv> = ENVS
        .dirs()
        .filter_map(|dir| {
            let config_text = dir.get_file(dir.path().join("env.toml"))?.contents_utf8()?;
            let config: EnvConfig = toml::from_str(config_text)
                .unwrap_or_else(|e| panic!("built-in {}/env.toml is invalid: {e}", dir.path().display()));
            let domain_text = dir.get_file(dir.path().join("domain.pddl"))?.contents_utf8()?;
            let mut problems: Vec<(String, &'static str)> = dir
                .get_dir(dir.path().join("problems"))
                .map(|p| {
                    p.files()
                        .filter(|f| f.path().extension().is_some_and(|e| e == "pddl"))
                        .filter_map(|f| {
                            let name = f.path().file_stem()?.to_str()?.to_string();
                            Some((name, f.contents_utf8()?))
                        })
                        .collect()
                })
                .unwrap_or_default();
            problems.sort_by(|a, b| a.0.cmp(&b.0));
            let scripted = dir.get_file(dir.path().join("scripted.toml")).and_then(|f| f.contents_utf8());
            Some(BuiltinEnv { config, domain_text, problems, scripted })
        })
        .collect();
    envs.sort_by(|a, b| a.config.name.cmp(&b.config.name));
    envs
});

pub fn builtin() -> &'static [BuiltinEnv] {
    &BUILTIN
}

pub fn find(name: &str) -> Option<&'static BuiltinEnv> {
    BUILTIN.iter().find(|e| e.config.name == name)
}

/// Why an environment could not be opened. Each renders as one sentence.
#[derive(Debug, thiserror::Error)]
pub enum OpenError {
    #[error("unknown environment '{0}'; known environments: {1}")]
    UnknownEnv(String, String),
    #[error("environment '{env}' has no problem '{problem}'; it has {first} to {last}")]
    UnknownProblem { env: String, problem: String, first: String, last: String },
    #[error("cannot read {path}: {error}")]
    Read { path: String, error: std::io::Error },
    #[error("{0}")]
    Load(#[from] LoadError),
    #[error("give --env NAME, or both --domain FILE and --problem FILE")]
    Missing,
}

/// What to open: a built-in environment, optionally with its own domain or problem files.
#[derive(Debug, Clone, Default)]
pub struct Selection {
    pub env: Option<String>,
    pub domain: Option<String>,
    pub problem: Option<String>,
    pub dialect: Dialect,
}

/// An opened problem: the shared world and a label for messages.
pub struct Opened {
    pub world: Arc<PddlWorld>,
    pub env_name: String,
    pub problem_name: String,
}

impl Opened {
    pub fn environment(&self) -> Box<dyn Environment> {
        Box::new(PddlEnv::new(self.world.clone()))
    }
}

fn read(path: &str) -> Result<String, OpenError> {
    std::fs::read_to_string(path).map_err(|error| OpenError::Read { path: path.to_string(), error })
}

fn looks_like_path(s: &str) -> bool {
    s.contains('/') || s.ends_with(".pddl") || Path::new(s).is_file()
}

pub fn open(sel: &Selection) -> Result<Opened, OpenError> {
    let builtin = match &sel.env {
        Some(name) => Some(find(name).ok_or_else(|| {
            let names: Vec<&str> = BUILTIN.iter().map(|e| e.config.name.as_str()).collect();
            OpenError::UnknownEnv(name.clone(), names.join(", "))
        })?),
        None => None,
    };
    let (domain_name, domain_text) = match (&sel.domain, builtin) {
        (Some(path), _) => (path.clone(), read(path)?),
        (None, Some(b)) => (format!("{}/domain.pddl", b.config.name), b.domain_text.to_string()),
        (None, None) => return Err(OpenError::Missing),
    };
    let (problem_name, problem_text) = match (&sel.problem, builtin) {
        (Some(p), _) if looks_like_path(p) => (p.clone(), read(p)?),
        (Some(p), Some(b)) => match b.problem(p) {
            Some((name, text)) => (name.clone(), text.to_string()),
            None => {
                return Err(OpenError::UnknownProblem {
                    env: b.config.name.clone(),
                    problem: p.clone(),
                    first: b.problems.first().map(|p| p.0.clone()).unwrap_or_default(),
                    last: b.problems.last().map(|p| p.0.clone()).unwrap_or_default(),
                })
            }
        },
        (Some(p), None) => (p.clone(), read(p)?),
        (None, Some(b)) => match b.problems.first() {
            Some((name, text)) => (name.clone(), text.to_string()),
            None => return Err(OpenError::Missing),
        },
        (None, None) => return Err(OpenError::Missing),
    };
    let domain = pddl::parse_domain(&Source { name: &domain_name, text: &domain_text })?;
    let env_name = builtin.map(|b| b.config.name.clone()).unwrap_or_else(|| domain.name.clone());
    let world = pddl::load_world(
        domain,
        &Source { name: &problem_name, text: &problem_text },
        |d| match builtin {
            Some(b) => b.spec(d),
            None => Ok(PddlSpec::derive(d)),
        },
        sel.dialect,
    )?;
    Ok(Opened { world, env_name, problem_name })
}
