//! An MCP server's tools as an [`Environment`]. Each episode gets a fresh working directory,
//! the task's setup command run in it, and a server process of its own; a tool's text result is
//! the observation, a tool error an invalid step with its text, the task's `observe` command the
//! state text, and its check command (exit status 0) says when the goal holds. Every command
//! and the server run with the task's fixed variables (author, committer, dates), so an episode
//! replays identically; the working directory's path never shows in what the agent reads.

use std::collections::BTreeMap;
use std::process::Command;
use std::sync::Arc;

use super::client::{ServerFailure, Session};
use super::task::{McpTask, WORKDIR};
use super::tools::ToolAction;
use crate::env::{parse_call, ActionSpec, Call, Environment, Reset, StepResult};

/// What a task's episodes share: the task and the server's tools as basic actions.
#[derive(Debug, Clone)]
pub struct McpWorld {
    pub task: McpTask,
    pub tools: Vec<ToolAction>,
    pub actions: Vec<ActionSpec>,
}

impl McpWorld {
    /// Starts the task's server once (in an empty directory) to read its tool list.
    pub fn open(task: McpTask) -> Result<McpWorld, ServerFailure> {
        let dir = tempfile::tempdir().map_err(|e| ServerFailure(format!("cannot make a working directory for {}: {e}", task.source)))?;
        let workdir = dir.path().display().to_string();
        let mut session = Session::start(&task, dir.path(), &variables(&task, &workdir))?;
        let listed = session.list_tools()?;
        session.stop();
        let tools = super::tools::map_tools(&listed, &task.fixed);
        let actions = tools.iter().map(|t| t.spec.clone()).collect();
        Ok(McpWorld { task, tools, actions })
    }
}

/// The variables every command and the server run with: the task's, with `{workdir}` filled
/// in, over a plain locale and where programs are (nothing else of learnact's own
/// environment: not the user's git configuration or identity).
fn variables(task: &McpTask, workdir: &str) -> BTreeMap<String, String> {
    let mut env: BTreeMap<String, String> = base_env().into_iter().collect();
    env.insert("LC_ALL".into(), "C".into());
    env.extend(task.env.iter().map(|(k, v)| (k.clone(), v.replace(WORKDIR, workdir))));
    env
}

/// One episode's live parts.
struct Live {
    dir: tempfile::TempDir,
    session: Session,
}

pub struct McpToolsEnv {
    world: Arc<McpWorld>,
    live: Option<Live>,
    observation: String,
    steps: usize,
    progress: f64,
    success: bool,
    failure: Option<String>,
}

impl McpToolsEnv {
    pub fn new(world: Arc<McpWorld>) -> McpToolsEnv {
        McpToolsEnv { world, live: None, observation: String::new(), steps: 0, progress: 0.0, success: false, failure: None }
    }

    /// The server process of the running episode, for tests that kill it.
    pub fn server_pid(&self) -> Option<u32> {
        self.live.as_ref().and_then(|l| l.session.pid())
    }

    fn workdir(&self) -> String {
        self.live.as_ref().map(|l| l.dir.path().display().to_string()).unwrap_or_default()
    }

    /// `text` as the agent reads it: the working directory's path written as `.`.
    fn masked(&self, text: &str) -> String {
        let dir = self.workdir();
        if dir.is_empty() {
            text.to_string()
        } else {
            text.replace(&dir, ".")
        }
    }

    /// Runs a shell command in the working directory: (exit status 0, its output).
    fn shell(&self, command: &str) -> (bool, String) {
        let Some(live) = &self.live else { return (false, String::new()) };
        let dir = live.dir.path();
        let out = Command::new("sh").arg("-c").arg(command).current_dir(dir).env_clear().envs(variables(&self.world.task, &dir.display().to_string())).output();
        match out {
            Ok(o) => {
                let mut text = String::from_utf8_lossy(&o.stdout).to_string();
                text.push_str(&String::from_utf8_lossy(&o.stderr));
                (o.status.success(), self.masked(text.trim_end()))
            }
            Err(e) => (false, format!("cannot run `{command}`: {e}")),
        }
    }

    /// Reads the goal's state after a step: the check, then the progress checks.
    fn judge(&mut self) {
        let (solved, _) = self.shell(&self.world.task.check.clone());
        self.success = solved;
        let share = if solved {
            1.0
        } else if self.world.task.progress.is_empty() {
            0.0
        } else {
            let checks = self.world.task.progress.clone();
            checks.iter().filter(|c| self.shell(c).0).count() as f64 / checks.len() as f64
        };
        self.progress = self.progress.max(share);
    }

    fn fail(&mut self, failure: ServerFailure) -> StepResult {
        let sentence = self.masked(&failure.0);
        self.failure = Some(sentence.clone());
        if let Some(mut live) = self.live.take() {
            live.session.stop();
        }
        self.observation = sentence;
        StepResult { observation: self.observation.clone(), valid: false, done: true, progress: self.progress }
    }

    fn invalid(&mut self, text: String) -> StepResult {
        self.observation = text;
        StepResult { observation: self.observation.clone(), valid: false, done: false, progress: self.progress }
    }

    fn start(&mut self) -> Result<(), ServerFailure> {
        let task = &self.world.task;
        let dir = tempfile::tempdir().map_err(|e| ServerFailure(format!("cannot make a working directory for {}: {e}", task.source)))?;
        let workdir = dir.path().display().to_string();
        if !task.setup.trim().is_empty() {
            let out = Command::new("sh").arg("-c").arg(&task.setup).current_dir(dir.path()).env_clear().envs(variables(task, &workdir)).output();
            match out {
                Ok(o) if o.status.success() => {}
                Ok(o) => {
                    let err = String::from_utf8_lossy(&o.stderr).trim().replace(&workdir, ".");
                    return Err(ServerFailure(format!("the setup command of {} failed ({}): {err}", task.source, o.status)));
                }
                Err(e) => return Err(ServerFailure(format!("cannot run the setup command of {}: {e}", task.source))),
            }
        }
        let session = Session::start(task, dir.path(), &variables(task, &workdir))?;
        self.live = Some(Live { dir, session });
        Ok(())
    }
}

/// What a command keeps of learnact's own environment.
fn base_env() -> Vec<(String, String)> {
    ["PATH", "TMPDIR"].iter().filter_map(|k| std::env::var(k).ok().map(|v| (k.to_string(), v))).collect()
}

impl Environment for McpToolsEnv {
    fn reset(&mut self) -> Reset {
        if let Some(mut live) = self.live.take() {
            live.session.stop();
        }
        (self.steps, self.progress, self.success, self.failure) = (0, 0.0, false, None);
        self.observation = match self.start() {
            Ok(()) => {
                self.judge();
                self.state_text()
            }
            Err(f) => {
                self.failure = Some(f.0.clone());
                f.0
            }
        };
        Reset { observation: self.observation.clone(), goal: self.world.task.goal.clone() }
    }

    fn step(&mut self, action: &str) -> StepResult {
        match parse_call(action) {
            Ok(call) => self.step_call(&call),
            Err(e) => {
                self.steps += 1;
                self.invalid(format!("{action} is not a call of one of the tools: {e}"))
            }
        }
    }

    fn step_call(&mut self, call: &Call) -> StepResult {
        self.steps += 1;
        if let Some(f) = &self.failure {
            let f = f.clone();
            return StepResult { observation: f, valid: false, done: true, progress: self.progress };
        }
        let world = self.world.clone();
        let Some(tool) = world.tools.iter().find(|t| t.spec.name == call.name) else {
            let names: Vec<&str> = world.actions.iter().map(|a| a.name.as_str()).collect();
            return self.invalid(format!("{} is not one of the tools; they are {}.", call.name, names.join(", ")));
        };
        let arguments = match tool.arguments(call, &world.task.fixed, &self.workdir()) {
            Ok(a) => a,
            Err(e) => return self.invalid(e),
        };
        let Some(live) = self.live.as_mut() else {
            return self.invalid("no episode is running: reset first".into());
        };
        match live.session.call(&tool.tool, arguments) {
            Ok(reply) => {
                let text = self.masked(&reply.text);
                if reply.is_error {
                    return self.invalid(text);
                }
                self.judge();
                self.observation = if text.trim().is_empty() { format!("{} done.", call.name) } else { text };
                StepResult { observation: self.observation.clone(), valid: true, done: self.success, progress: self.progress }
            }
            Err(f) => self.fail(f),
        }
    }

    fn basic_actions(&self) -> &[ActionSpec] {
        &self.world.actions
    }

    fn success(&self) -> bool {
        self.success
    }

    fn valid_actions(&self) -> Vec<String> {
        Vec::new()
    }

    fn observation(&self) -> &str {
        &self.observation
    }

    fn goal(&self) -> &str {
        &self.world.task.goal
    }

    fn state_text(&self) -> String {
        if self.live.is_none() {
            return self.observation.clone();
        }
        self.shell(&self.world.task.observe).1
    }

    fn progress(&self) -> f64 {
        self.progress
    }

    fn steps(&self) -> usize {
        self.steps
    }

    fn outside_failure(&self) -> Option<String> {
        self.failure.clone()
    }
}

impl Drop for McpToolsEnv {
    fn drop(&mut self) {
        if let Some(mut live) = self.live.take() {
            live.session.stop();
        }
    }
}
