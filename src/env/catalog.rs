//! The environments that ship with learnact (data in `envs/`, embedded in the binary) and how a
//! command line's `--env/--domain/--problem` choice becomes a running environment.

use std::path::Path;
use std::sync::{Arc, LazyLock};

use include_dir::{include_dir, Dir};
use serde::Deserialize;

use super::alfworld::{self, AlfworldEnv, Game, Grammar};
use super::mcp_tools::{McpTask, McpToolsEnv, McpWorld};
use super::pddl::spec::{ActionConfig, CleanConfig, PddlSpec};
use super::pddl::{self, LoadError, PddlEnv, PddlWorld, Source};
use super::{Dialect, Environment};

static ENVS: Dir<'static> = include_dir!("$CARGO_MANIFEST_DIR/envs");

/// The embedded `envs/` folder.
pub(crate) fn data_dir() -> &'static Dir<'static> {
    &ENVS
}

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
    /// The PDDL actions' Python names and texts; none for MCP tools, whose server lists them.
    #[serde(default)]
    pub actions: Vec<ActionConfig>,
    #[serde(default)]
    pub clean: CleanConfig,
    /// An in-context example trajectory for the agent prompt (clean dialect), recorded on
    /// `example_problem`.
    #[serde(default)]
    pub example: String,
    #[serde(default)]
    pub example_problem: String,
    /// An in-context example of learned functions for ActionCreation (empty: none is shown).
    #[serde(default)]
    pub function_example: String,
    /// The thoughts of the ReAct agent's example: the same trajectory with a thought before
    /// some of its actions.
    #[serde(default)]
    pub react_thoughts: Vec<ReactThought>,
    /// A worked example for the Reflexion learner: a failed attempt on `example_problem`,
    /// recorded from the environment, and the plan written from it.
    #[serde(default)]
    pub reflexion_example: String,
}

/// A thought in the ReAct example, shown before the `before`-th action (counted from 1).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReactThought {
    pub before: usize,
    pub text: String,
}

/// What a shipped environment is made of.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EnvKind {
    /// A PDDL domain and its problems.
    Pddl,
    /// The household game and its scenes.
    Household,
    /// An MCP server's tools and task files (`tasks/*.toml` over `server.toml`).
    McpTools,
}

impl EnvKind {
    /// How `learnact envs --json` names it.
    pub fn name(self) -> &'static str {
        match self {
            EnvKind::Pddl => "pddl",
            EnvKind::Household => "household",
            EnvKind::McpTools => "mcp-tools",
        }
    }
}

/// The name `--env` takes for a task file of one's own (`--env mcp --problem TASK.toml`).
pub const MCP_ENV: &str = "mcp";

/// A shipped environment with its domain and problems.
#[derive(Debug)]
pub struct BuiltinEnv {
    pub config: EnvConfig,
    pub kind: EnvKind,
    /// For MCP tools: `server.toml`, what every task of the folder shares.
    pub task_defaults: Option<&'static str>,
    /// The PDDL domain; `None` for the household game, whose rules are built in.
    pub domain_text: Option<&'static str>,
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

    /// Whether this is the household game.
    pub fn is_household(&self) -> bool {
        self.kind == EnvKind::Household
    }

    /// Whether this is a PDDL domain.
    pub fn is_pddl(&self) -> bool {
        self.kind == EnvKind::Pddl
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
            let config: EnvConfig = toml::from_str(config_text).unwrap_or_else(|e| panic!("built-in {}/env.toml is invalid: {e}", dir.path().display()));
            let domain_text = dir.get_file(dir.path().join("domain.pddl")).and_then(|f| f.contents_utf8());
            let files = |folder: &str, ext: &str| -> Vec<(String, &'static str)> {
                dir.get_dir(dir.path().join(folder))
                    .map(|p| {
                        p.files()
                            .filter(|f| f.path().extension().is_some_and(|e| e == ext))
                            .filter_map(|f| {
                                let name = f.path().file_stem()?.to_str()?.to_string();
                                Some((name, f.contents_utf8()?))
                            })
                            .collect()
                    })
                    .unwrap_or_default()
            };
            let task_defaults = dir.get_file(dir.path().join("server.toml")).and_then(|f| f.contents_utf8());
            let (kind, mut problems) = match domain_text {
                Some(_) => (EnvKind::Pddl, files("problems", "pddl")),
                // The household game's problems are its scenes.
                None if dir.get_dir(dir.path().join("scenes")).is_some() => {
                    (EnvKind::Household, alfworld::builtin_scenes().iter().map(|s| (s.name.clone(), s.text)).collect())
                }
                None if task_defaults.is_some() => (EnvKind::McpTools, files("tasks", "toml")),
                None => return None,
            };
            problems.sort_by(|a, b| a.0.cmp(&b.0));
            let scripted = dir.get_file(dir.path().join("scripted.toml")).and_then(|f| f.contents_utf8());
            Some(BuiltinEnv { config, kind, task_defaults, domain_text, problems, scripted })
        })
        .collect();
    let per_type = envs.iter().find(|e| e.config.name == "alfworld").map(household_task_types).unwrap_or_default();
    envs.extend(per_type);
    envs.sort_by(|a, b| a.config.name.cmp(&b.config.name));
    envs
});

/// The household task types as environments of their own (`alfworld-heat`, …), as the paper
/// learns and reports them: each with its own scenes and its three training scenes.
fn household_task_types(all: &BuiltinEnv) -> Vec<BuiltinEnv> {
    const TYPES: [(&str, &str); 6] = [
        ("put", "pick and place"),
        ("clean", "clean, then place"),
        ("heat", "heat, then place"),
        ("cool", "cool, then place"),
        ("examine", "look at an object under a lamp"),
        ("puttwo", "pick two objects and place them"),
    ];
    TYPES
        .iter()
        .map(|(ty, what)| {
            let prefix = format!("{ty}-");
            let mut config = all.config.clone();
            config.name = format!("alfworld-{ty}");
            config.title = format!("{} ({what})", all.config.title);
            config.summary = format!("Household tasks of one type: {what}.");
            config.train.retain(|t| t.starts_with(&prefix));
            BuiltinEnv {
                config,
                kind: EnvKind::Household,
                task_defaults: None,
                domain_text: None,
                problems: all.problems.iter().filter(|(n, _)| n.starts_with(&prefix)).cloned().collect(),
                scripted: all.scripted,
            }
        })
        .collect()
}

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
    #[error("{0}")]
    Household(String),
    #[error("{0}")]
    Mcp(String),
}

/// What to open: a built-in environment, optionally with its own domain or problem files.
#[derive(Debug, Clone, Default)]
pub struct Selection {
    pub env: Option<String>,
    pub domain: Option<String>,
    pub problem: Option<String>,
    pub dialect: Dialect,
    /// The household game's grammar (`alfworld-0.3.5` when unset); only for `--env alfworld`.
    pub grammar: Option<Grammar>,
}

/// What an opened problem is made of, shared by all its episodes.
pub enum World {
    Pddl(Arc<PddlWorld>),
    Household { game: Arc<Game>, grammar: Grammar, harness: bool },
    McpTools(Arc<McpWorld>),
}

/// An opened problem: the shared world and a label for messages.
pub struct Opened {
    pub world: World,
    pub env_name: String,
    pub problem_name: String,
}

impl Opened {
    pub fn environment(&self) -> Box<dyn Environment> {
        match &self.world {
            World::Pddl(w) => Box::new(PddlEnv::new(w.clone())),
            World::Household { game, grammar, harness } => Box::new(AlfworldEnv::new(game.clone(), *grammar, *harness)),
            World::McpTools(w) => Box::new(McpToolsEnv::new(w.clone())),
        }
    }

    /// The PDDL world, for PDDL problems.
    pub fn pddl(&self) -> Option<&Arc<PddlWorld>> {
        match &self.world {
            World::Pddl(w) => Some(w),
            World::Household { .. } | World::McpTools(_) => None,
        }
    }
}

fn open_household(sel: &Selection, env: &BuiltinEnv) -> Result<Opened, OpenError> {
    let name = env.config.name.as_str();
    if sel.domain.is_some() {
        return Err(OpenError::Household("the household game takes no --domain".into()));
    }
    // A number counts within this environment's scenes (`alfworld-heat` 2 is heat-02).
    let problem = match &sel.problem {
        Some(p) if !looks_like_path(p) => Some(env.problem(p).map(|(n, _)| n.clone()).unwrap_or_else(|| p.clone())),
        Some(p) => Some(p.clone()),
        None => env.problems.first().map(|(n, _)| n.clone()),
    };
    let game = alfworld::open_game(problem.as_deref()).map_err(|e| OpenError::Household(e.to_string()))?;
    let problem_name = problem.unwrap_or_default();
    Ok(Opened {
        world: World::Household { game, grammar: sel.grammar.unwrap_or(Grammar::V035), harness: sel.dialect == Dialect::Learnact },
        env_name: name.to_string(),
        problem_name,
    })
}

fn read(path: &str) -> Result<String, OpenError> {
    std::fs::read_to_string(path).map_err(|error| OpenError::Read { path: path.to_string(), error })
}

fn looks_like_path(s: &str) -> bool {
    s.contains('/') || s.ends_with(".pddl") || Path::new(s).is_file()
}

/// Tool lists already read, by server and fixed parameters: every task of a server shares its
/// tools, so a run starts the server once to list them, not once per problem.
static TOOL_LISTS: LazyLock<parking_lot::Mutex<std::collections::HashMap<String, Arc<McpWorld>>>> = LazyLock::new(Default::default);

fn mcp_world(task: McpTask) -> Result<Arc<McpWorld>, OpenError> {
    let key = format!("{}\n{:?}", task.server_key(), task.fixed);
    let known = TOOL_LISTS.lock().get(&key).cloned();
    let listed = match known {
        Some(w) => w,
        None => {
            let w = Arc::new(McpWorld::open(task.clone()).map_err(|e| OpenError::Mcp(e.to_string()))?);
            TOOL_LISTS.lock().insert(key, w.clone());
            w
        }
    };
    Ok(Arc::new(McpWorld { task, tools: listed.tools.clone(), actions: listed.actions.clone() }))
}

fn open_mcp(sel: &Selection, env: Option<&BuiltinEnv>) -> Result<Opened, OpenError> {
    if sel.domain.is_some() || sel.grammar.is_some() || sel.dialect != Dialect::Clean {
        return Err(OpenError::Mcp("an MCP-tools environment takes no --domain and no --dialect but clean".into()));
    }
    let (env_name, problem_name, task) = match (env, &sel.problem) {
        (Some(b), Some(p)) if looks_like_path(p) || p.ends_with(".toml") => {
            let text = read(p)?;
            let defaults = b.task_defaults.map(|d| (format!("{}/server.toml", b.config.name), d));
            let task = McpTask::read(p, &text, defaults.as_ref().map(|(n, d)| (n.as_str(), *d))).map_err(|e| OpenError::Mcp(e.to_string()))?;
            (b.config.name.clone(), p.clone(), task)
        }
        (Some(b), problem) => {
            let (name, text) = match problem {
                Some(p) => b.problem(p).ok_or_else(|| OpenError::UnknownProblem {
                    env: b.config.name.clone(),
                    problem: p.clone(),
                    first: b.problems.first().map(|p| p.0.clone()).unwrap_or_default(),
                    last: b.problems.last().map(|p| p.0.clone()).unwrap_or_default(),
                })?,
                None => b.problems.first().ok_or(OpenError::Missing)?,
            };
            let file = format!("{}/tasks/{name}.toml", b.config.name);
            let defaults = b.task_defaults.map(|d| (format!("{}/server.toml", b.config.name), d));
            let task = McpTask::read(&file, text, defaults.as_ref().map(|(n, d)| (n.as_str(), *d))).map_err(|e| OpenError::Mcp(e.to_string()))?;
            (b.config.name.clone(), name.clone(), task)
        }
        (None, Some(p)) => {
            let task = McpTask::read(p, &read(p)?, None).map_err(|e| OpenError::Mcp(e.to_string()))?;
            (MCP_ENV.to_string(), p.clone(), task)
        }
        (None, None) => return Err(OpenError::Mcp("--env mcp needs --problem TASK.toml, a task file that names its MCP server".into())),
    };
    Ok(Opened { world: World::McpTools(mcp_world(task)?), env_name, problem_name })
}

pub fn open(sel: &Selection) -> Result<Opened, OpenError> {
    if sel.env.as_deref() == Some(MCP_ENV) {
        return open_mcp(sel, None);
    }
    let builtin = match &sel.env {
        Some(name) => Some(find(name).ok_or_else(|| {
            let names: Vec<&str> = BUILTIN.iter().map(|e| e.config.name.as_str()).collect();
            OpenError::UnknownEnv(name.clone(), names.join(", "))
        })?),
        None => None,
    };
    if let Some(b) = builtin.filter(|b| b.is_household()) {
        return open_household(sel, b);
    }
    if let Some(b) = builtin.filter(|b| b.kind == EnvKind::McpTools) {
        return open_mcp(sel, Some(b));
    }
    if sel.grammar.is_some() {
        return Err(OpenError::Household("the alfworld-* dialects are for --env alfworld; PDDL environments speak clean or learnact".into()));
    }
    let (domain_name, domain_text) = match (&sel.domain, builtin) {
        (Some(path), _) => (path.clone(), read(path)?),
        (None, Some(b)) => (format!("{}/domain.pddl", b.config.name), b.domain_text.unwrap_or_default().to_string()),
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
    Ok(Opened { world: World::Pddl(world), env_name, problem_name })
}
