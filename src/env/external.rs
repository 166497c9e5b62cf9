//! External environments: any program that speaks the JSON-lines protocol of
//! `docs/external-env.md` on its stdin/stdout becomes an [`Environment`] (for example the real
//! ALFWorld behind a small Python bridge).
//!
//! Every reply is awaited with a timeout on a reader thread, so a process that crashes, hangs or
//! prints something that is not a protocol reply never blocks the caller: the failure becomes a
//! clear error (at start-up) or an error observation with `done = true` (during an episode), and
//! the process is killed.

use std::io::{BufRead, BufReader, Read, Write};
use std::process::{Child, ChildStdin, Command, Stdio};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError};
use std::sync::Mutex;
use std::time::Duration;

use serde::Deserialize;
use serde_json::{json, Value as Json};

use super::query::{QueryError, QuerySpec, OBJECTS};
use super::{ActionSpec, Call, Environment, ParamSpec, Reset, StepResult, Value};
use crate::shared::child_stderr::ChildStderr;

/// The protocol version this side speaks.
pub const PROTOCOL_VERSION: u64 = 1;

/// How long to wait for each reply unless told otherwise.
pub const DEFAULT_TIMEOUT: Duration = Duration::from_secs(30);

/// Why an external environment failed. Each renders as one sentence.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ExternalError {
    #[error("cannot start external environment '{program}': {error}")]
    Spawn { program: String, error: String },
    #[error("the external environment exited{status}{stderr}")]
    Exited { status: String, stderr: String },
    #[error("the external environment did not answer '{op}' within {secs:.1} s")]
    Timeout { op: String, secs: f64 },
    #[error("the external environment's reply to '{op}' is not valid: {detail}")]
    Garbled { op: String, detail: String },
    #[error("the external environment reported an error on '{op}': {message}")]
    Remote { op: String, message: String },
}

/// Options for starting an external environment.
#[derive(Debug, Clone)]
pub struct ExternalOptions {
    /// Limit for every reply, including the start-up handshake.
    pub timeout: Duration,
    /// Extra line passed to the process in the `hello` request (`"options"`), e.g. a problem id.
    pub options: Json,
}

impl Default for ExternalOptions {
    fn default() -> Self {
        ExternalOptions { timeout: DEFAULT_TIMEOUT, options: Json::Null }
    }
}

#[derive(Debug, Deserialize)]
struct WireParam {
    name: String,
    #[serde(default = "default_kind")]
    kind: String,
}

fn default_kind() -> String {
    "object".into()
}

#[derive(Debug, Deserialize)]
#[serde(untagged)]
enum WireParamOrName {
    Full(WireParam),
    Name(String),
}

#[derive(Debug, Deserialize)]
struct WireAction {
    name: String,
    #[serde(default)]
    params: Vec<WireParamOrName>,
    #[serde(default)]
    doc: String,
}

impl WireAction {
    fn params(self) -> (String, Vec<ParamSpec>, String) {
        let params = self
            .params
            .into_iter()
            .map(|p| match p {
                WireParamOrName::Full(p) => ParamSpec { name: p.name, kind: p.kind, default: None },
                WireParamOrName::Name(n) => ParamSpec { name: n, kind: default_kind(), default: None },
            })
            .collect();
        (self.name, params, self.doc)
    }
}

/// The longest reply line accepted. A process that writes without end (or without newlines)
/// must become an error, not a reader thread that eats all memory.
pub const MAX_REPLY_BYTES: usize = 16 << 20;

/// Reads one reply line (newline included), `None` at the end of the output, or an error when the
/// line is longer than [`MAX_REPLY_BYTES`] or not UTF-8.
fn read_reply_line(reader: &mut impl BufRead) -> std::io::Result<Option<String>> {
    let mut bytes = Vec::new();
    let n = reader.by_ref().take(MAX_REPLY_BYTES as u64 + 1).read_until(b'\n', &mut bytes)?;
    if n == 0 {
        return Ok(None);
    }
    if bytes.len() > MAX_REPLY_BYTES {
        return Err(std::io::Error::new(std::io::ErrorKind::InvalidData, format!("a reply line is longer than {} MiB", MAX_REPLY_BYTES >> 20)));
    }
    String::from_utf8(bytes).map(Some).map_err(|_| std::io::Error::new(std::io::ErrorKind::InvalidData, "a reply line is not UTF-8 text"))
}

/// An environment served by a child process.
pub struct ExternalEnv {
    program: String,
    /// The process and its pipes. Behind a lock because a query (`&self`, as learned code
    /// asks it between steps) writes a request and reads its reply too.
    io: Mutex<Io>,
    stderr: ChildStderr,
    timeout: Duration,
    name: String,
    actions: Vec<ActionSpec>,
    goal: String,
    observation: String,
    steps: usize,
    progress: f64,
    success: bool,
    /// The applicable actions the last reset/step reply listed (`"valid_actions"`), if any.
    valid: Vec<String>,
    /// The read-only queries the process offers (`"queries"` in its hello), answered by
    /// `query` requests.
    queries: Vec<QuerySpec>,
}

/// The child process, its pipes, and the failure that ended it.
struct Io {
    child: Option<Child>,
    stdin: Option<ChildStdin>,
    lines: Receiver<std::io::Result<String>>,
    failure: Option<ExternalError>,
}

impl Io {
    fn kill(&mut self) {
        self.stdin = None;
        if let Some(mut c) = self.child.take() {
            let _ = c.kill();
            let _ = c.wait();
        }
    }
}

impl ExternalEnv {
    /// Starts `program args...` and performs the `hello` handshake.
    pub fn spawn(program: &str, args: &[String], opts: ExternalOptions) -> Result<ExternalEnv, ExternalError> {
        let mut child = Command::new(program)
            .args(args)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .map_err(|e| ExternalError::Spawn { program: program.to_string(), error: e.to_string() })?;
        let stdin = child.stdin.take();
        let (Some(stdout), Some(stderr)) = (child.stdout.take(), child.stderr.take()) else {
            let _ = child.kill();
            return Err(ExternalError::Spawn { program: program.to_string(), error: "its output pipes were not set up".into() });
        };
        let (tx, rx) = mpsc::channel();
        std::thread::spawn(move || {
            let mut reader = BufReader::new(stdout);
            loop {
                match read_reply_line(&mut reader) {
                    Ok(None) => break,
                    Ok(Some(line)) => {
                        if tx.send(Ok(line)).is_err() {
                            break;
                        }
                    }
                    Err(e) => {
                        let _ = tx.send(Err(e));
                        break;
                    }
                }
            }
        });
        let stderr = ChildStderr::read(stderr);
        let mut env = ExternalEnv {
            program: program.to_string(),
            io: Mutex::new(Io { child: Some(child), stdin, lines: rx, failure: None }),
            stderr,
            timeout: opts.timeout,
            name: program.to_string(),
            actions: Vec::new(),
            goal: String::new(),
            observation: String::new(),
            steps: 0,
            progress: 0.0,
            success: false,
            valid: Vec::new(),
            queries: Vec::new(),
        };
        let hello = env.request("hello", json!({"op": "hello", "version": PROTOCOL_VERSION, "options": opts.options}))?;
        if let Some(n) = hello.get("name").and_then(Json::as_str) {
            env.name = n.to_string();
        }
        let actions = hello.get("actions").cloned().unwrap_or(Json::Array(vec![]));
        let actions: Vec<WireAction> =
            serde_json::from_value(actions).map_err(|e| ExternalError::Garbled { op: "hello".into(), detail: format!("\"actions\": {e}") })?;
        env.actions = actions
            .into_iter()
            .map(|a| {
                let (name, params, doc) = a.params();
                ActionSpec { name, params, doc }
            })
            .collect();
        let queries = hello.get("queries").cloned().unwrap_or(Json::Array(vec![]));
        let queries: Vec<WireAction> =
            serde_json::from_value(queries).map_err(|e| ExternalError::Garbled { op: "hello".into(), detail: format!("\"queries\": {e}") })?;
        for q in queries {
            let (name, params, sentence) = q.params();
            if name == OBJECTS || env.actions.iter().any(|a| a.name == name) {
                return Err(ExternalError::Garbled { op: "hello".into(), detail: format!("the query name '{name}' is reserved or an action's") });
            }
            env.queries.push(QuerySpec { name, params, sentence });
        }
        Ok(env)
    }

    /// The name the process reported.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The failure that ended the process, if any.
    pub fn failure(&self) -> Option<ExternalError> {
        self.io().failure.clone()
    }

    fn io(&self) -> std::sync::MutexGuard<'_, Io> {
        self.io.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// Records a fatal failure: the process is killed and every later request gets `e`.
    fn fail(&self, e: ExternalError) {
        let mut io = self.io();
        io.failure = Some(e);
        io.kill();
    }

    fn exited_error(&self, io: &mut Io) -> ExternalError {
        let status = match io.child.as_mut().map(|c| c.wait_timeout_ms(500)) {
            Some(Some(s)) => format!(" ({s})"),
            _ => String::new(),
        };
        // Give the stderr reader a moment to collect the last words.
        let tail = self.stderr.text_after_end(Duration::from_millis(50));
        let last = tail.lines().rev().find(|l| !l.trim().is_empty()).unwrap_or("").trim().to_string();
        ExternalError::Exited { status, stderr: if last.is_empty() { String::new() } else { format!(": {last}") } }
    }

    /// Sends one request and waits for its reply object.
    fn request(&self, op: &str, msg: Json) -> Result<Json, ExternalError> {
        let mut io = self.io();
        if let Some(f) = &io.failure {
            return Err(f.clone());
        }
        let result = self.request_inner(&mut io, op, msg);
        if let Err(e) = &result {
            if !matches!(e, ExternalError::Remote { .. }) {
                io.failure = Some(e.clone());
                io.kill();
            }
        }
        result
    }

    fn request_inner(&self, io: &mut Io, op: &str, msg: Json) -> Result<Json, ExternalError> {
        let mut line = msg.to_string();
        line.push('\n');
        let written = match io.stdin.as_mut() {
            Some(stdin) => stdin.write_all(line.as_bytes()).and_then(|_| stdin.flush()).is_ok(),
            None => false,
        };
        if !written {
            return Err(self.exited_error(io));
        }
        let reply = match io.lines.recv_timeout(self.timeout) {
            Ok(Ok(l)) => l,
            Ok(Err(e)) => return Err(ExternalError::Garbled { op: op.into(), detail: e.to_string() }),
            Err(RecvTimeoutError::Timeout) => return Err(ExternalError::Timeout { op: op.into(), secs: self.timeout.as_secs_f64() }),
            Err(RecvTimeoutError::Disconnected) => return Err(self.exited_error(io)),
        };
        let value: Json = serde_json::from_str(reply.trim())
            .map_err(|e| ExternalError::Garbled { op: op.into(), detail: format!("{e} in {:?}", reply.trim().chars().take(120).collect::<String>()) })?;
        if !value.is_object() {
            return Err(ExternalError::Garbled { op: op.into(), detail: "the reply is not a JSON object".into() });
        }
        if let Some(m) = value.get("error") {
            let message = m.as_str().map(str::to_string).unwrap_or_else(|| m.to_string());
            return Err(ExternalError::Remote { op: op.into(), message });
        }
        Ok(value)
    }

    fn field_str(op: &str, v: &Json, key: &str) -> Result<String, ExternalError> {
        v.get(key).and_then(Json::as_str).map(str::to_string).ok_or_else(|| ExternalError::Garbled { op: op.into(), detail: format!("no \"{key}\" text") })
    }

    fn failed_step(&mut self, e: ExternalError) -> StepResult {
        self.observation = e.to_string();
        let fatal = !matches!(e, ExternalError::Remote { .. });
        StepResult { observation: self.observation.clone(), valid: false, done: fatal, progress: self.progress }
    }

    fn send_step(&mut self, msg: Json) -> StepResult {
        self.steps += 1;
        match self.request("step", msg) {
            Ok(v) => {
                let observation = match Self::field_str("step", &v, "observation") {
                    Ok(o) => o,
                    Err(e) => {
                        self.fail(e.clone());
                        return self.failed_step(e);
                    }
                };
                let done = v.get("done").and_then(Json::as_bool).unwrap_or(false);
                self.success = v.get("success").and_then(Json::as_bool).unwrap_or(done);
                if let Some(p) = v.get("progress").and_then(Json::as_f64) {
                    self.progress = p.clamp(0.0, 1.0);
                } else if self.success {
                    self.progress = 1.0;
                }
                self.observation = observation;
                self.valid = string_list(&v, "valid_actions");
                StepResult {
                    observation: self.observation.clone(),
                    valid: v.get("valid").and_then(Json::as_bool).unwrap_or(true),
                    done,
                    progress: self.progress,
                }
            }
            Err(e) => self.failed_step(e),
        }
    }
}

/// `Child::wait` with a bound, so reporting an exit status never hangs.
trait WaitTimeout {
    fn wait_timeout_ms(&mut self, ms: u64) -> Option<std::process::ExitStatus>;
}

impl WaitTimeout for Child {
    fn wait_timeout_ms(&mut self, ms: u64) -> Option<std::process::ExitStatus> {
        for _ in 0..(ms / 10).max(1) {
            if let Ok(Some(s)) = self.try_wait() {
                return Some(s);
            }
            std::thread::sleep(Duration::from_millis(10));
        }
        None
    }
}

impl Drop for ExternalEnv {
    fn drop(&mut self) {
        let mut io = self.io();
        if io.failure.is_none() {
            if let Some(stdin) = io.stdin.as_mut() {
                let _ = stdin.write_all(b"{\"op\": \"close\"}\n");
                let _ = stdin.flush();
            }
            io.stdin = None;
            if let Some(c) = io.child.as_mut() {
                if c.wait_timeout_ms(300).is_some() {
                    io.child = None;
                }
            }
        }
        io.kill();
    }
}

impl Environment for ExternalEnv {
    fn reset(&mut self) -> Reset {
        self.steps = 0;
        self.progress = 0.0;
        self.success = false;
        match self.request("reset", json!({"op": "reset"})) {
            Ok(v) => match (Self::field_str("reset", &v, "observation"), Self::field_str("reset", &v, "goal")) {
                (Ok(o), Ok(g)) => {
                    self.observation = o;
                    self.goal = g;
                    self.valid = string_list(&v, "valid_actions");
                }
                (Err(e), _) | (_, Err(e)) => {
                    self.fail(e.clone());
                    self.observation = e.to_string();
                }
            },
            Err(e) => self.observation = e.to_string(),
        }
        Reset { observation: self.observation.clone(), goal: self.goal.clone() }
    }

    fn step(&mut self, action: &str) -> StepResult {
        match super::parse_call(action) {
            Ok(call) => self.send_step(json!({"op": "step", "action": action, "call": call_json(&call)})),
            Err(_) => self.send_step(json!({"op": "step", "action": action})),
        }
    }

    fn step_call(&mut self, call: &Call) -> StepResult {
        self.send_step(json!({"op": "step", "action": call.to_string(), "call": call_json(call)}))
    }

    fn basic_actions(&self) -> &[ActionSpec] {
        &self.actions
    }

    fn success(&self) -> bool {
        self.success
    }

    fn valid_actions(&self) -> Vec<String> {
        self.valid.clone()
    }

    fn observation(&self) -> &str {
        &self.observation
    }

    fn goal(&self) -> &str {
        &self.goal
    }

    fn state_text(&self) -> String {
        self.observation.clone()
    }

    fn progress(&self) -> f64 {
        self.progress
    }

    fn steps(&self) -> usize {
        self.steps
    }

    fn queries(&self) -> &[QuerySpec] {
        &self.queries
    }

    /// A `query` request; the sandbox has checked the arity against the process's list. An
    /// error reply is a `ValueError` with its sentence; a process that failed answers none, and
    /// its failure ends the episode as a failed step would.
    fn query(&self, name: &str, args: &[Value]) -> Result<Value, QueryError> {
        if self.queries.is_empty() {
            return Err(QueryError { kind: "NameError".into(), message: format!("name '{name}' is not defined: this environment offers no state queries") });
        }
        let args: Vec<Json> = args.iter().map(plain_json).collect();
        match self.request("query", json!({"op": "query", "name": name, "args": args})) {
            Ok(v) => match v.get("value") {
                Some(value) => Ok(json_value(value)),
                None => {
                    let e = ExternalError::Garbled { op: "query".into(), detail: "no \"value\"".into() };
                    self.fail(e.clone());
                    Err(QueryError { kind: "RuntimeError".into(), message: e.to_string() })
                }
            },
            Err(ExternalError::Remote { message, .. }) => Err(QueryError::value_error(message)),
            Err(e) => Err(QueryError { kind: "RuntimeError".into(), message: e.to_string() }),
        }
    }

    fn outside_failure(&self) -> Option<String> {
        self.failure().map(|e| format!("{e} (program: {})", self.program))
    }
}

impl ExternalEnv {
    /// Asks the process for the currently applicable actions (`valid_actions` request); empty
    /// when it does not support the request or has failed.
    pub fn valid_actions_now(&mut self) -> Vec<String> {
        match self.request("valid_actions", json!({"op": "valid_actions"})) {
            Ok(v) => string_list(&v, "valid_actions"),
            Err(_) => Vec::new(),
        }
    }

    /// The program this environment runs.
    pub fn program(&self) -> &str {
        &self.program
    }
}

/// `{"name": ..., "args": [...], "kwargs": {...}}` with plain JSON values.
fn call_json(call: &Call) -> Json {
    let args: Vec<Json> = call.args.iter().map(plain_json).collect();
    let kwargs: serde_json::Map<String, Json> = call.kwargs.iter().map(|(k, v)| (k.clone(), plain_json(v))).collect();
    json!({"name": call.name, "args": args, "kwargs": kwargs})
}

fn string_list(v: &Json, key: &str) -> Vec<String> {
    v.get(key).and_then(Json::as_array).map(|a| a.iter().filter_map(|x| x.as_str().map(str::to_string)).collect()).unwrap_or_default()
}

/// A JSON reply value as a Python value (objects become dicts with string keys).
fn json_value(v: &Json) -> Value {
    match v {
        Json::Null => Value::None,
        Json::Bool(b) => Value::Bool(*b),
        Json::Number(n) => n.as_i64().map(Value::Int).unwrap_or_else(|| Value::Float(n.as_f64().unwrap_or(f64::NAN))),
        Json::String(s) => Value::Str(s.clone()),
        Json::Array(items) => Value::List(items.iter().map(json_value).collect()),
        Json::Object(map) => Value::Dict(map.iter().map(|(k, v)| (Value::Str(k.clone()), json_value(v))).collect()),
    }
}

/// A Python literal as plain JSON (tuples become arrays; dicts with non-string keys become
/// arrays of pairs).
fn plain_json(v: &Value) -> Json {
    match v {
        Value::Str(s) => Json::String(s.clone()),
        Value::Int(i) => json!(i),
        Value::Float(f) => json!(f),
        Value::Bool(b) => Json::Bool(*b),
        Value::None => Json::Null,
        Value::List(items) | Value::Tuple(items) => Json::Array(items.iter().map(plain_json).collect()),
        Value::Dict(pairs) => {
            if pairs.iter().all(|(k, _)| matches!(k, Value::Str(_))) {
                Json::Object(pairs.iter().map(|(k, v)| (k.to_py_str(), plain_json(v))).collect())
            } else {
                Json::Array(pairs.iter().map(|(k, v)| Json::Array(vec![plain_json(k), plain_json(v)])).collect())
            }
        }
    }
}
