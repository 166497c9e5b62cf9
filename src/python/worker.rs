//! The worker process that hosts the sandbox interpreter, and the parent's handle on it. The
//! worker is this same binary started with a hidden subcommand; it limits its own address
//! space, file creation and open files, and filters its own system calls, before it runs any
//! learned code, and the parent kills it when a call overruns. Messages are JSON lines on the worker's stdin and stdout; every basic
//! action the learned code calls is a round trip to the parent, which owns the environment.

// The one place with unsafe code: the worker's own system calls (poll, setrlimit, getppid,
// _exit) and taking over its stdin descriptor, each a plain libc call on values it owns.
#![allow(unsafe_code)]

use std::cell::RefCell;
use std::io::{Read, Write};
use std::os::fd::AsRawFd;
use std::path::PathBuf;
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};
use std::rc::Rc;
use std::time::{Duration, Instant};

use serde::{Deserialize, Serialize};

use super::interp::{BasicSignature, Budget, CallReport, HostReply, PyError, Sandbox, MAX_WALL_MS, VM_STACK_BYTES};
use crate::env::Value;
use crate::shared::child_stderr::ChildStderr;

/// The hidden subcommand that starts a worker.
pub const WORKER_SUBCOMMAND: &str = "__sandbox-worker";

#[derive(Debug, Serialize, Deserialize)]
#[serde(tag = "op", rename_all = "snake_case")]
pub enum ToWorker {
    Init {
        actions: Vec<BasicSignature>,
        #[serde(default)]
        queries: Vec<BasicSignature>,
        strict: bool,
        memory_mb: u64,
    },
    Load {
        runnable: String,
    },
    Episode {
        budget: Budget,
    },
    Call {
        line: String,
        budget: Budget,
    },
    Reply {
        reply: HostReply,
    },
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(tag = "op", rename_all = "snake_case")]
pub enum FromWorker {
    Ready,
    Ok,
    Failed { error: PyError },
    Basic { name: String, args: Vec<Value> },
    Done { report: CallReport },
}

/// How the worker process failed (as opposed to the Python code failing inside it).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum WorkerError {
    #[error("TimeoutError: the action ignored the interrupt at its {0} ms budget, so its sandbox was stopped")]
    Timeout(u64),
    #[error("MemoryError: the action used more than its {0} MiB memory budget, so its sandbox was stopped")]
    OutOfMemory(u64),
    #[error("SandboxError: the sandbox process crashed ({0})")]
    Crashed(String),
    #[error("SandboxError: the sandbox process could not be started ({0})")]
    Spawn(String),
}

/// Settings for starting workers.
#[derive(Debug, Clone)]
pub struct WorkerConfig {
    pub exe: PathBuf,
    pub memory_mb: u64,
    pub strict: bool,
    pub actions: Vec<BasicSignature>,
    /// Read-only state queries defined beside the basic actions.
    pub queries: Vec<BasicSignature>,
}

/// Extra time the parent allows beyond a call's wall budget, for the interpreter's own
/// interrupt to end it gracefully before the process is killed.
const GRACE: Duration = Duration::from_millis(300);
const START_TIMEOUT: Duration = Duration::from_secs(20);

/// Reads lines from the worker's stdout in the calling thread, waiting with `poll` so that a
/// deadline can be kept without a reader thread (a thread hop per message would double the
/// latency of every basic action a learned function takes).
struct LineReader<R> {
    out: R,
    buf: Vec<u8>,
}

enum ReadError {
    Timeout,
    Closed,
}

impl<R: Read + AsRawFd> LineReader<R> {
    fn read_line(&mut self, deadline: Instant) -> Result<String, ReadError> {
        loop {
            if let Some(i) = self.buf.iter().position(|&b| b == b'\n') {
                let line: Vec<u8> = self.buf.drain(..=i).collect();
                return Ok(String::from_utf8_lossy(&line[..i]).into_owned());
            }
            let wait = deadline.saturating_duration_since(Instant::now());
            if wait.is_zero() {
                return Err(ReadError::Timeout);
            }
            let ms = wait.as_millis().clamp(1, i32::MAX as u128) as i32;
            let ready = wait_readable(self.out.as_raw_fd(), ms);
            if ready < 0 {
                if std::io::Error::last_os_error().kind() == std::io::ErrorKind::Interrupted {
                    continue;
                }
                return Err(ReadError::Closed);
            }
            if ready == 0 {
                continue;
            }
            let mut chunk = [0u8; 16 * 1024];
            match self.out.read(&mut chunk) {
                Ok(0) | Err(_) => return Err(ReadError::Closed),
                Ok(n) => {
                    self.buf.extend_from_slice(&chunk[..n]);
                    if self.buf.len() > MAX_MESSAGE_BYTES {
                        return Err(ReadError::Closed);
                    }
                }
            }
        }
    }
}

/// How long a reader spins before it sleeps in `poll`. A basic action's round trip takes a few
/// microseconds of work but, on small virtual machines, tens of microseconds to wake a sleeping
/// process; spinning briefly on both ends keeps a learned call's sub-steps fast.
const SPIN: Duration = Duration::from_micros(200);

/// Waits until `fd` is readable, spinning for at most `SPIN` first, then sleeping up to `ms`.
/// Returns poll's result: positive when readable, 0 on timeout, negative on error.
fn wait_readable(fd: i32, ms: i32) -> i32 {
    let start = Instant::now();
    let mut pfd = libc::pollfd { fd, events: libc::POLLIN, revents: 0 };
    while start.elapsed() < SPIN {
        // SAFETY: one valid pollfd for the duration of the call.
        let ready = unsafe { libc::poll(&mut pfd, 1, 0) };
        if ready != 0 {
            return ready;
        }
        std::hint::spin_loop();
    }
    // SAFETY: as above.
    unsafe { libc::poll(&mut pfd, 1, ms) }
}

/// Longest message accepted from a worker.
const MAX_MESSAGE_BYTES: usize = 1024 * 1024;

/// A running worker, as seen by the parent.
pub struct Worker {
    child: Child,
    stdin: ChildStdin,
    lines: LineReader<ChildStdout>,
    stderr: ChildStderr,
    memory_mb: u64,
}

impl Worker {
    pub fn spawn(config: &WorkerConfig) -> Result<Worker, WorkerError> {
        let mut child = Command::new(&config.exe)
            .arg(WORKER_SUBCOMMAND)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .env("RUST_BACKTRACE", "0")
            .spawn()
            .map_err(|e| WorkerError::Spawn(format!("{}: {e}", config.exe.display())))?;
        let (Some(stdin), Some(stdout), Some(stderr_pipe)) = (child.stdin.take(), child.stdout.take(), child.stderr.take()) else {
            let _ = child.kill();
            return Err(WorkerError::Spawn("the worker's pipes were not set up".into()));
        };
        let lines = LineReader { out: stdout, buf: Vec::new() };
        let stderr = ChildStderr::read(stderr_pipe);
        let mut worker = Worker { child, stdin, lines, stderr, memory_mb: config.memory_mb };
        worker.send(&ToWorker::Init {
            actions: config.actions.clone(),
            queries: config.queries.clone(),
            strict: config.strict,
            memory_mb: config.memory_mb,
        })?;
        match worker.recv(Instant::now() + START_TIMEOUT, 0)? {
            FromWorker::Ready => Ok(worker),
            other => Err(WorkerError::Crashed(format!("unexpected first message {other:?}"))),
        }
    }

    fn send(&mut self, msg: &ToWorker) -> Result<(), WorkerError> {
        let mut line = serde_json::to_string(msg).map_err(|e| WorkerError::Crashed(format!("a message could not be encoded: {e}")))?;
        line.push('\n');
        self.stdin.write_all(line.as_bytes()).and_then(|_| self.stdin.flush()).map_err(|_| self.death())
    }

    /// What a dead worker left behind, classified.
    fn death(&mut self) -> WorkerError {
        let _ = self.child.kill();
        let _ = self.child.wait();
        // Wait until the reader has drained the pipe (it ends once the dead worker's end is
        // closed), so that how the worker died never depends on how busy the machine is. The
        // bound only matters if something else still holds the pipe open.
        let err = self.stderr.text_after_end(Duration::from_secs(5));
        if err.contains("memory allocation") || err.contains("out of memory") || err.contains("MemoryError") {
            WorkerError::OutOfMemory(self.memory_mb)
        } else {
            // A panic's own line says what happened; the "note: run with RUST_BACKTRACE" line
            // after it does not.
            let lines: Vec<&str> = err.lines().map(str::trim).filter(|l| !l.is_empty() && !l.starts_with("note: run with")).collect();
            let said = lines
                .iter()
                .position(|l| l.contains("panicked at"))
                .map(|i| lines[i..].iter().take(2).copied().collect::<Vec<_>>().join(" "))
                .or_else(|| lines.last().map(|l| l.to_string()));
            WorkerError::Crashed(said.unwrap_or_else(|| "no message".into()).chars().take(300).collect())
        }
    }

    fn recv(&mut self, deadline: Instant, budget_ms: u64) -> Result<FromWorker, WorkerError> {
        match self.lines.read_line(deadline) {
            Ok(line) => serde_json::from_str(&line).map_err(|e| {
                let _ = self.child.kill();
                WorkerError::Crashed(format!("garbled message: {e}"))
            }),
            Err(ReadError::Timeout) => {
                self.kill();
                Err(WorkerError::Timeout(budget_ms))
            }
            Err(ReadError::Closed) => Err(self.death()),
        }
    }

    fn expect_ok(&mut self, timeout: Duration) -> Result<Result<(), PyError>, WorkerError> {
        match self.recv(Instant::now() + timeout, timeout.as_millis() as u64)? {
            FromWorker::Ok => Ok(Ok(())),
            FromWorker::Failed { error } => Ok(Err(error)),
            other => Err(WorkerError::Crashed(format!("unexpected message {other:?}"))),
        }
    }

    /// Compiles a checked module in the worker.
    pub fn load(&mut self, runnable: &str) -> Result<Result<(), PyError>, WorkerError> {
        self.send(&ToWorker::Load { runnable: runnable.to_string() })?;
        self.expect_ok(START_TIMEOUT)
    }

    /// Starts a fresh Python namespace for a new episode.
    pub fn episode(&mut self, budget: &Budget) -> Result<Result<(), PyError>, WorkerError> {
        self.send(&ToWorker::Episode { budget: budget.clone() })?;
        self.expect_ok(Duration::from_millis(budget.wall_ms.min(MAX_WALL_MS)) + GRACE)
    }

    /// Runs one call; `host` performs the basic actions it asks for.
    pub fn call(&mut self, line: &str, budget: &Budget, host: &mut dyn FnMut(&str, Vec<Value>) -> HostReply) -> Result<CallReport, WorkerError> {
        self.send(&ToWorker::Call { line: line.to_string(), budget: budget.clone() })?;
        let started = Instant::now();
        // Time spent in the host (the environment) does not count against the code.
        let mut host_time = Duration::ZERO;
        let wall = Duration::from_millis(budget.wall_ms.min(MAX_WALL_MS));
        loop {
            let deadline = started + wall + GRACE + host_time;
            let message = self.recv(deadline, budget.wall_ms).map_err(|e| crash_while_stopped(e, started.elapsed(), wall + host_time, budget.wall_ms))?;
            match message {
                FromWorker::Basic { name, args } => {
                    let t = Instant::now();
                    let reply = host(&name, args);
                    host_time += t.elapsed();
                    self.send(&ToWorker::Reply { reply })?;
                }
                FromWorker::Done { report } => return Ok(report),
                other => return Err(WorkerError::Crashed(format!("unexpected message {other:?}"))),
            }
        }
    }

    pub fn kill(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }

    pub fn pid(&self) -> u32 {
        self.child.id()
    }
}

/// A worker that died after its call ran out of time died while being stopped: the interpreter
/// can fall over when the interrupt lands on an awkward instruction (rustpython has panicked in
/// its frame code then). The call overran its budget, and that is what it reports, so the
/// outcome does not depend on where the interrupt happened to land.
fn crash_while_stopped(error: WorkerError, elapsed: Duration, budget: Duration, budget_ms: u64) -> WorkerError {
    match error {
        WorkerError::Crashed(_) if elapsed >= budget => WorkerError::Timeout(budget_ms),
        other => other,
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        self.kill();
    }
}

// ---- the worker side ----------------------------------------------------------------------

/// Entry point of `learnact __sandbox-worker`. Returns the process exit code.
pub fn worker_main() -> i32 {
    let handle = std::thread::Builder::new().name("learnact-sandbox".into()).stack_size(VM_STACK_BYTES).spawn(serve);
    match handle.map(|h| h.join()) {
        Ok(Ok(code)) => code,
        _ => 70,
    }
}

struct Io {
    /// Unbuffered standard input (so `poll` on it tells the truth), read a line at a time.
    input: LineReader<std::fs::File>,
    output: std::io::Stdout,
}

impl Io {
    fn read(&mut self) -> Option<ToWorker> {
        let far = Instant::now() + Duration::from_secs(365 * 24 * 3600);
        let line = self.input.read_line(far).ok()?;
        serde_json::from_str(&line).ok()
    }

    fn write(&mut self, msg: &FromWorker) {
        // Every message is plain data; one that cannot be encoded ends the worker like a closed pipe.
        let Ok(mut line) = serde_json::to_string(msg) else { std::process::exit(0) };
        line.push('\n');
        let mut out = self.output.lock();
        if out.write_all(line.as_bytes()).and_then(|_| out.flush()).is_err() {
            std::process::exit(0);
        }
    }
}

fn vm_size_bytes() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmSize:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

fn set_limit(resource: libc::__rlimit_resource_t, value: u64) {
    let lim = libc::rlimit { rlim_cur: value as libc::rlim_t, rlim_max: value as libc::rlim_t };
    // SAFETY: setrlimit only reads the struct we pass.
    unsafe {
        libc::setrlimit(resource, &lim);
    }
}

/// Locks the calling process down as a worker, once its interpreter is set up: resource limits
/// (address space, CPU time, no file creation, few descriptors, no core dumps), an exit when the
/// parent is gone, and last the system-call filter (see `seccomp`). Irreversible. The worker
/// calls this before it reports `Ready`, and the sandbox tests' probe calls exactly this, so
/// what they find refused is what the worker is refused.
///
/// Fails when the filter cannot be installed (a kernel without seccomp filters, or before 3.17
/// without TSYNC); the worker then refuses to run rather than run learned code unfiltered. On
/// platforms without seccomp the filter is a no-op and this cannot fail.
pub fn lock_down(memory_mb: u64) -> Result<(), String> {
    confine(memory_mb);
    super::seccomp::install()
}

/// Limits the worker itself: address space (memory budget on top of what the interpreter
/// already uses), no file creation, no new file descriptors, no core dumps.
fn confine(memory_mb: u64) {
    if let Some(base) = vm_size_bytes() {
        set_limit(libc::RLIMIT_AS, base.saturating_add(memory_mb.saturating_mul(1024 * 1024)));
    }
    // Never more than an hour of CPU in all, whatever the parent does.
    set_limit(libc::RLIMIT_CPU, 3600);
    // Started before the filter, which allows no new processes but still allows new threads.
    exit_with_parent();
    set_limit(libc::RLIMIT_FSIZE, 0);
    set_limit(libc::RLIMIT_CORE, 0);
    set_limit(libc::RLIMIT_NOFILE, 8);
}

/// Ends the worker when its parent is gone, even in the middle of a long native operation that
/// never reads stdin. (PR_SET_PDEATHSIG would follow the parent *thread* that started the
/// worker, which may be a short-lived one.)
fn exit_with_parent() {
    // SAFETY: getppid has no preconditions.
    let parent = unsafe { libc::getppid() };
    std::thread::spawn(move || loop {
        std::thread::sleep(Duration::from_millis(200));
        // SAFETY: as above; _exit ends the process without running destructors.
        if unsafe { libc::getppid() } != parent {
            unsafe { libc::_exit(0) };
        }
    });
}

fn serve() -> i32 {
    // SAFETY: fd 0 is this process's standard input, open for its whole life; nothing else
    // reads it.
    let stdin = unsafe { <std::fs::File as std::os::fd::FromRawFd>::from_raw_fd(0) };
    let io = Rc::new(RefCell::new(Io { input: LineReader { out: stdin, buf: Vec::new() }, output: std::io::stdout() }));
    let Some(ToWorker::Init { actions, queries, strict, memory_mb }) = io.borrow_mut().read() else {
        return 64;
    };
    let mut sandbox = match Sandbox::new(&actions, &queries, strict) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("sandbox start failed: {e}");
            return 70;
        }
    };
    if let Err(e) = lock_down(memory_mb) {
        eprintln!("sandbox refused to start: {e}");
        return 71;
    }
    io.borrow_mut().write(&FromWorker::Ready);
    loop {
        let Some(msg) = io.borrow_mut().read() else { return 0 };
        match msg {
            ToWorker::Load { runnable } => {
                let reply = match sandbox.load(&runnable) {
                    Ok(()) => FromWorker::Ok,
                    Err(error) => FromWorker::Failed { error },
                };
                io.borrow_mut().write(&reply);
            }
            ToWorker::Episode { budget } => {
                let reply = match sandbox.start_episode(&budget) {
                    Ok(()) => FromWorker::Ok,
                    Err(error) => FromWorker::Failed { error },
                };
                io.borrow_mut().write(&reply);
            }
            ToWorker::Call { line, budget } => {
                let host_io = io.clone();
                let host = Box::new(move |name: &str, args: Vec<Value>| -> HostReply {
                    let mut io = host_io.borrow_mut();
                    io.write(&FromWorker::Basic { name: name.to_string(), args });
                    match io.read() {
                        Some(ToWorker::Reply { reply }) => reply,
                        Some(_) | None => std::process::exit(0),
                    }
                });
                let report = sandbox.call(&line, &budget, host);
                io.borrow_mut().write(&FromWorker::Done { report });
            }
            ToWorker::Init { .. } | ToWorker::Reply { .. } => return 64,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_crash_after_the_budget_ran_out_is_the_overrun_and_one_before_it_is_a_crash() {
        let budget = Duration::from_millis(500);
        let crash = || WorkerError::Crashed("panicked at frame.rs: stack underflow".into());
        assert!(matches!(crash_while_stopped(crash(), Duration::from_millis(700), budget, 500), WorkerError::Timeout(500)));
        assert!(matches!(crash_while_stopped(crash(), Duration::from_millis(100), budget, 500), WorkerError::Crashed(_)));
        assert!(matches!(crash_while_stopped(WorkerError::OutOfMemory(64), Duration::from_millis(700), budget, 500), WorkerError::OutOfMemory(64)));
    }
}
