//! One MCP client session over a server process of its own (stdio), for one episode: start the
//! process in the episode's working directory with the task's fixed variables, list its
//! tools, call one, and stop it. The environment layer is synchronous, so every request runs
//! on one small runtime shared by all sessions and is awaited with the task's timeout: a
//! server that exits, hangs or answers what is no reply becomes a [`ServerFailure`] naming it
//! and its last words on stderr, never a hang.

use std::collections::BTreeMap;
use std::future::Future;
use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::sync::{Arc, LazyLock};
use std::time::Duration;

use parking_lot::Mutex;
use rmcp::model::CallToolRequestParams;
use rmcp::service::{RoleClient, RunningService};
use rmcp::ServiceExt;
use tokio::io::AsyncReadExt;

use super::task::McpTask;
use super::tools::ListedTool;

/// The runtime every session's requests run on. It lives for the process, so that no runtime
/// is ever dropped inside the engine's own.
static RUNTIME: LazyLock<Option<tokio::runtime::Runtime>> =
    LazyLock::new(|| tokio::runtime::Builder::new_multi_thread().worker_threads(1).thread_name("learnact-mcp-client").enable_all().build().ok());

/// How much of the server's stderr is kept: the end holds the last words.
const STDERR_KEEP: usize = 4096;

/// The server failed: it could not be started, exited, stopped answering, or broke the
/// protocol. Renders as one sentence naming the server.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct ServerFailure(pub String);

/// What a tool call gave: its text and whether the server marked it an error.
#[derive(Debug, Clone, PartialEq)]
pub struct ToolReply {
    pub text: String,
    pub is_error: bool,
}

/// A running server and the client session on it.
pub struct Session {
    label: String,
    service: Option<RunningService<RoleClient, ()>>,
    child: Arc<Mutex<Option<tokio::process::Child>>>,
    pid: Option<u32>,
    stderr: Arc<Mutex<String>>,
    timeout: Duration,
}

/// Runs `fut` on the shared runtime and waits for it at most `timeout`.
fn run<T: Send + 'static>(timeout: Duration, fut: impl Future<Output = T> + Send + 'static) -> Option<T> {
    let rt = RUNTIME.as_ref()?;
    let (tx, rx) = mpsc::channel();
    let handle = rt.spawn(async move {
        let _ = tx.send(fut.await);
    });
    let out = rx.recv_timeout(timeout).ok();
    if out.is_none() {
        handle.abort();
    }
    out
}

/// The program to start: a relative path with a `/` from the current directory when it is
/// there, else from the crate's own folder (so a build finds the venv its scripts install);
/// made absolute, since the server starts in the episode's working directory.
pub fn resolve_command(command: &str) -> PathBuf {
    let path = Path::new(command);
    if path.is_absolute() || !command.contains('/') {
        return path.to_path_buf();
    }
    if path.exists() {
        return std::env::current_dir().map(|d| d.join(path)).unwrap_or_else(|_| path.to_path_buf());
    }
    let beside_crate = Path::new(env!("CARGO_MANIFEST_DIR")).join(path);
    if beside_crate.exists() {
        beside_crate
    } else {
        path.to_path_buf()
    }
}

impl Session {
    /// Starts the task's server in `workdir` with `env` (and nothing else of learnact's own
    /// environment) and performs the MCP handshake.
    pub fn start(task: &McpTask, workdir: &Path, env: &BTreeMap<String, String>) -> Result<Session, ServerFailure> {
        let label = task.command.clone();
        let program = resolve_command(&task.command);
        let install = task.install.as_ref().map(|i| format!("; install it with {i}")).unwrap_or_default();
        let rt = RUNTIME.as_ref().ok_or_else(|| ServerFailure("the MCP client's runtime could not be started".into()))?;
        let spawned = {
            let _inside = rt.enter();
            tokio::process::Command::new(&program)
                .args(&task.args)
                .current_dir(workdir)
                .env_clear()
                .envs(env)
                .stdin(std::process::Stdio::piped())
                .stdout(std::process::Stdio::piped())
                .stderr(std::process::Stdio::piped())
                .kill_on_drop(true)
                .spawn()
        };
        let mut child = spawned.map_err(|e| ServerFailure(format!("cannot start the MCP server {label} ({}): {e}{install}", program.display())))?;
        let pid = child.id();
        let (Some(stdin), Some(stdout), Some(mut stderr)) = (child.stdin.take(), child.stdout.take(), child.stderr.take()) else {
            return Err(ServerFailure(format!("the MCP server {label} was started without its pipes")));
        };
        let tail = Arc::new(Mutex::new(String::new()));
        let keep = tail.clone();
        rt.spawn(async move {
            let mut buf = [0u8; 2048];
            while let Ok(n) = stderr.read(&mut buf).await {
                if n == 0 {
                    break;
                }
                let mut t = keep.lock();
                t.push_str(&String::from_utf8_lossy(&buf[..n]));
                if t.len() > 2 * STDERR_KEEP {
                    let cut = t.len() - STDERR_KEEP;
                    let cut = (cut..t.len()).find(|&i| t.is_char_boundary(i)).unwrap_or(t.len());
                    t.drain(..cut);
                }
            }
        });
        let mut session = Session { label, service: None, child: Arc::new(Mutex::new(Some(child))), pid, stderr: tail, timeout: task.timeout };
        match run(task.timeout, async move { ().serve((stdout, stdin)).await.map_err(|e| e.to_string()) }) {
            Some(Ok(service)) => session.service = Some(service),
            Some(Err(e)) => return Err(session.failed(&format!("failed the MCP handshake ({e})"))),
            None => return Err(session.failed(&format!("did not answer the MCP handshake within {:.0} s", task.timeout.as_secs_f64()))),
        }
        Ok(session)
    }

    /// The server process's id, while it runs.
    pub fn pid(&self) -> Option<u32> {
        self.pid
    }

    /// The server's tools.
    pub fn list_tools(&mut self) -> Result<Vec<ListedTool>, ServerFailure> {
        let peer = self.peer()?;
        match run(self.timeout, async move { peer.list_all_tools().await }) {
            Some(Ok(tools)) => Ok(tools
                .into_iter()
                .map(|t| ListedTool {
                    name: t.name.to_string(),
                    description: t.description.map(|d| d.to_string()).unwrap_or_default(),
                    input_schema: (*t.input_schema).clone(),
                    read_only: t.annotations.and_then(|a| a.read_only_hint).unwrap_or(false),
                })
                .collect()),
            Some(Err(e)) => Err(self.failed(&format!("failed to list its tools ({e})"))),
            None => Err(self.failed(&format!("did not list its tools within {:.0} s", self.timeout.as_secs_f64()))),
        }
    }

    /// Calls one tool. A tool's own error (`isError`) is a reply; a protocol error (an
    /// unknown tool, arguments the server refuses before running) is a reply marked as an
    /// error too; only a server that is gone or silent is a failure.
    pub fn call(&mut self, tool: &str, arguments: serde_json::Map<String, serde_json::Value>) -> Result<ToolReply, ServerFailure> {
        let peer = self.peer()?;
        let params = CallToolRequestParams::new(tool.to_string()).with_arguments(arguments);
        match run(self.timeout, async move { peer.call_tool(params).await }) {
            Some(Ok(result)) => {
                let text: Vec<String> = result.content.iter().filter_map(|c| c.as_text().map(|t| t.text.clone())).collect();
                Ok(ToolReply { text: text.join("\n"), is_error: result.is_error.unwrap_or(false) })
            }
            Some(Err(rmcp::ServiceError::McpError(e))) => Ok(ToolReply { text: e.message.to_string(), is_error: true }),
            Some(Err(e)) => Err(self.failed(&format!("failed the call of {tool} ({e})"))),
            None => Err(self.failed(&format!("did not answer the call of {tool} within {:.0} s", self.timeout.as_secs_f64()))),
        }
    }

    fn peer(&self) -> Result<rmcp::service::Peer<RoleClient>, ServerFailure> {
        self.service.as_ref().map(|s| s.peer().clone()).ok_or_else(|| ServerFailure(format!("the MCP server {} is not running", self.label)))
    }

    /// The failure sentence: what the server did, how it exited, its last words; the process
    /// is stopped.
    fn failed(&mut self, what: &str) -> ServerFailure {
        // Give the stderr reader a moment to collect the last words.
        std::thread::sleep(Duration::from_millis(100));
        let status = self.child.lock().as_mut().and_then(|c| c.try_wait().ok().flatten());
        let exited = status.map(|s| format!("; it exited ({s})")).unwrap_or_default();
        let tail = self.stderr.lock().clone();
        let last = tail.lines().rev().find(|l| !l.trim().is_empty()).map(str::trim).unwrap_or("");
        let words = if last.is_empty() { "; it wrote nothing on stderr".to_string() } else { format!("; its last words on stderr: {last}") };
        self.stop();
        ServerFailure(format!("the MCP server {} {what}{exited}{words}", self.label))
    }

    /// Ends the session and the process.
    pub fn stop(&mut self) {
        self.service = None;
        let child = self.child.lock().take();
        if let Some(mut child) = child {
            let _ = run(Duration::from_secs(3), async move {
                let _ = child.start_kill();
                let _ = child.wait().await;
            });
        }
    }
}

impl Drop for Session {
    fn drop(&mut self) {
        self.stop();
    }
}
