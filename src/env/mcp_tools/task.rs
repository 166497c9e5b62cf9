//! The task file of an MCP-tools environment (TOML): which MCP server to start, the shell
//! commands that set up, observe and check an episode's fresh working directory, the goal
//! sentence, the tool parameters the environment fills in itself, and the fixed variables
//! (author, committer, dates) under which every command and the server run, so that an episode
//! replays identically. A folder of tasks may put what they share in a defaults file; a task's
//! own fields win.

use std::collections::BTreeMap;
use std::time::Duration;

use serde::Deserialize;

/// The placeholder for the episode's working directory in fixed parameters and server
/// arguments.
pub const WORKDIR: &str = "{workdir}";

/// How long a server may take to answer one request unless the task file says otherwise.
pub const DEFAULT_TIMEOUT_SECS: f64 = 30.0;

/// A task file or defaults file as written: every field optional, so that a folder's defaults
/// and a task's own fields can be merged before anything is required.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TaskFile {
    pub server: Option<ServerFile>,
    /// Shell command run in the fresh working directory before each episode.
    pub setup: Option<String>,
    pub goal: Option<String>,
    /// Shell command whose exit status 0 means the task is solved.
    pub check: Option<String>,
    /// Shell commands, each one condition of the goal: the progress is the share that pass.
    pub progress: Option<Vec<String>>,
    /// Shell command whose output is the state text (for git: status and the log).
    pub observe: Option<String>,
    /// Tool parameters the environment fills in and hides from the agent (`repo_path`), by
    /// name; `{workdir}` stands for the episode's working directory.
    pub fixed: Option<BTreeMap<String, String>>,
    /// Variables for the server and every command (author, committer, dates).
    pub env: Option<BTreeMap<String, String>>,
}

#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ServerFile {
    /// The program that serves MCP over stdio; a relative path with a `/` is looked up from
    /// the current directory, then from the crate's own folder.
    pub command: Option<String>,
    pub args: Option<Vec<String>>,
    /// What installs the server, named when it cannot be started.
    pub install: Option<String>,
    pub timeout_secs: Option<f64>,
}

/// A task ready to run: every required field present.
#[derive(Debug, Clone, PartialEq)]
pub struct McpTask {
    /// Where the task came from (`git-tools/tasks/p01.toml`), for messages.
    pub source: String,
    pub command: String,
    pub args: Vec<String>,
    pub install: Option<String>,
    pub timeout: Duration,
    pub setup: String,
    pub goal: String,
    pub check: String,
    pub progress: Vec<String>,
    pub observe: String,
    pub fixed: BTreeMap<String, String>,
    pub env: BTreeMap<String, String>,
}

/// Why a task file cannot be used: one sentence naming the file and, where there is one, the
/// field.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TaskError {
    #[error("the task file {file} is not valid TOML for a task: {detail}")]
    Syntax { file: String, detail: String },
    #[error("the task file {file} has no `{field}` ({why})")]
    Missing { file: String, field: &'static str, why: &'static str },
    #[error("the task file {file} has a bad `{field}`: {detail}")]
    Bad { file: String, field: &'static str, detail: String },
}

impl TaskFile {
    /// Parses one file; `file` names it in errors.
    pub fn parse(file: &str, text: &str) -> Result<TaskFile, TaskError> {
        toml::from_str(text).map_err(|e| TaskError::Syntax { file: file.to_string(), detail: one_line(&e.to_string()) })
    }

    /// `self` with `defaults` beneath it (a task's own fields win; tables merge by key).
    pub fn over(self, defaults: &TaskFile) -> TaskFile {
        let d = defaults.clone();
        let server = match (self.server, d.server) {
            (Some(s), Some(ds)) => Some(ServerFile {
                command: s.command.or(ds.command),
                args: s.args.or(ds.args),
                install: s.install.or(ds.install),
                timeout_secs: s.timeout_secs.or(ds.timeout_secs),
            }),
            (s, ds) => s.or(ds),
        };
        let merge = |own: Option<BTreeMap<String, String>>, base: Option<BTreeMap<String, String>>| match (own, base) {
            (Some(o), Some(mut b)) => {
                b.extend(o);
                Some(b)
            }
            (o, b) => o.or(b),
        };
        TaskFile {
            server,
            setup: self.setup.or(d.setup),
            goal: self.goal.or(d.goal),
            check: self.check.or(d.check),
            progress: self.progress.or(d.progress),
            observe: self.observe.or(d.observe),
            fixed: merge(self.fixed, d.fixed),
            env: merge(self.env, d.env),
        }
    }

    /// The task, once every required field is there.
    pub fn into_task(self, file: &str) -> Result<McpTask, TaskError> {
        let missing = |field, why| TaskError::Missing { file: file.to_string(), field, why };
        let bad = |field, detail: String| TaskError::Bad { file: file.to_string(), field, detail };
        let server = self.server.ok_or_else(|| missing("server", "a [server] table with the command that serves MCP over stdio"))?;
        let command = server.command.ok_or_else(|| missing("server.command", "the program that serves MCP over stdio"))?;
        if command.trim().is_empty() {
            return Err(bad("server.command", "it is empty".into()));
        }
        let secs = server.timeout_secs.unwrap_or(DEFAULT_TIMEOUT_SECS);
        if !(secs.is_finite() && secs > 0.0 && secs <= 3600.0) {
            return Err(bad("server.timeout_secs", format!("{secs} is not a number of seconds between 0 and 3600")));
        }
        let goal = self.goal.ok_or_else(|| missing("goal", "the sentence the agent is given"))?;
        if goal.trim().is_empty() {
            return Err(bad("goal", "it is empty".into()));
        }
        let check = self.check.ok_or_else(|| missing("check", "the shell command whose exit status 0 means solved"))?;
        let progress = self.progress.unwrap_or_default();
        if let Some(i) = progress.iter().position(|p| p.trim().is_empty()) {
            return Err(bad("progress", format!("check {} is empty", i + 1)));
        }
        let fixed = self.fixed.unwrap_or_default();
        if let Some(name) = fixed.keys().find(|k| !k.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') || k.is_empty()) {
            return Err(bad("fixed", format!("'{name}' is not a parameter name")));
        }
        Ok(McpTask {
            source: file.to_string(),
            command,
            args: server.args.unwrap_or_default(),
            install: server.install,
            timeout: Duration::from_secs_f64(secs),
            setup: self.setup.unwrap_or_default(),
            goal: goal.trim().to_string(),
            check,
            progress,
            observe: self.observe.ok_or_else(|| missing("observe", "the shell command whose output is the state text"))?,
            fixed,
            env: self.env.unwrap_or_default(),
        })
    }
}

impl McpTask {
    /// Reads a task from its text with a defaults file beneath it (`None`: the task stands
    /// alone).
    pub fn read(file: &str, text: &str, defaults: Option<(&str, &str)>) -> Result<McpTask, TaskError> {
        let own = TaskFile::parse(file, text)?;
        let merged = match defaults {
            Some((dfile, dtext)) => own.over(&TaskFile::parse(dfile, dtext)?),
            None => own,
        };
        merged.into_task(file)
    }

    /// The key under which tasks of one server share their tool list.
    pub fn server_key(&self) -> String {
        format!("{} {}", self.command, self.args.join(" "))
    }
}

fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    const DEFAULTS: &str = r#"
observe = "git status"
[server]
command = "srv"
[fixed]
repo_path = "{workdir}"
[env]
A = "1"
"#;

    #[test]
    fn a_task_over_its_defaults_has_every_field() {
        let t = McpTask::read("t.toml", "goal = 'Do it.'\ncheck = 'true'\n[env]\nB = '2'\n", Some(("d.toml", DEFAULTS))).unwrap();
        assert_eq!((t.command.as_str(), t.goal.as_str(), t.observe.as_str()), ("srv", "Do it.", "git status"));
        assert_eq!(t.fixed["repo_path"], WORKDIR);
        assert_eq!(t.env.len(), 2, "the tables merge");
        assert_eq!(t.timeout, Duration::from_secs(30));
    }

    #[test]
    fn a_bad_task_file_names_the_file_and_the_field() {
        let e = McpTask::read("t.toml", "check = 'true'\n", Some(("d.toml", DEFAULTS))).unwrap_err();
        assert_eq!(e.to_string(), "the task file t.toml has no `goal` (the sentence the agent is given)");
        let e = McpTask::read("t.toml", "goal = 'g'\ncheck = 'true'\nobserve = 'x'\n", None).unwrap_err();
        assert!(e.to_string().starts_with("the task file t.toml has no `server`"), "{e}");
        let e = McpTask::read("t.toml", "goal = 3\n", None).unwrap_err();
        assert!(e.to_string().starts_with("the task file t.toml is not valid TOML for a task:"), "{e}");
        let e = McpTask::read("t.toml", "goal = 'g'\ncheck = 'c'\nprogres = []\n", None).unwrap_err();
        assert!(e.to_string().contains("progres"), "an unknown field is named: {e}");
        let e = McpTask::read("t.toml", "goal = 'g'\ncheck = 'c'\n[server]\ncommand = 's'\ntimeout_secs = -1\n", Some(("d.toml", DEFAULTS))).unwrap_err();
        assert!(e.to_string().contains("`server.timeout_secs`"), "{e}");
    }
}
