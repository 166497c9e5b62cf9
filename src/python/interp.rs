//! The sandboxed interpreter that runs learned actions: one long-lived rustpython VM with a
//! restricted set of builtins, basic actions bound as native functions, captured output, and a
//! watchdog that interrupts Python code at its deadline. It runs inside a worker process (see
//! `worker`), which supplies the hard limits that an interpreter cannot enforce on itself.

use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

use parking_lot::{Condvar, Mutex};
use std::time::{Duration, Instant};

use rustpython_vm::builtins::{PyBaseExceptionRef, PyDictRef, PyFloat, PyInt, PyStr, PyType};
use rustpython_vm::compiler::Mode;
use rustpython_vm::scope::Scope;
use rustpython_vm::signal::{user_signal_channel, UserSignalSender};
use rustpython_vm::{AsObject, Interpreter, PyObjectRef, PyRef, PyResult, Settings, VirtualMachine};
use serde::{Deserialize, Serialize};

use super::source::attribute_allowed;

use crate::env::python_names;
use crate::env::Value;

/// Limits of one learned-action call.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Budget {
    pub wall_ms: u64,
    pub substeps: usize,
    pub output_bytes: usize,
    pub recursion: usize,
}

impl Default for Budget {
    fn default() -> Self {
        Budget { wall_ms: 2000, substeps: 200, output_bytes: 16 * 1024, recursion: 200 }
    }
}

/// Highest recursion limit accepted: each Python frame needs tens of KB of native stack, and
/// the VM thread's stack is sized for this many.
pub const MAX_RECURSION: usize = 1000;
/// Longest wall budget accepted for one call (ten minutes).
pub const MAX_WALL_MS: u64 = 600_000;
pub const VM_STACK_BYTES: usize = 256 * 1024 * 1024;

/// A basic action as Python sees it: a function with named parameters; an optional one is
/// written `name=default` with a Python literal as its default (`max_count=10`).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct BasicSignature {
    pub name: String,
    pub params: Vec<String>,
}

impl BasicSignature {
    /// The parameters' names, defaults left off.
    fn names(&self) -> Vec<&str> {
        self.params.iter().map(|p| p.split_once('=').map_or(p.as_str(), |(n, _)| n)).collect()
    }

    /// The first parameter that cannot be written in Python: a name that is not an identifier,
    /// or a default that is not a literal.
    fn bad_param(&self) -> Option<&str> {
        self.params
            .iter()
            .find(|p| match p.split_once('=') {
                None => !python_names::is_identifier(p),
                Some((n, d)) => !python_names::is_identifier(n) || crate::env::parse_call(&format!("f({d})")).map_or(true, |c| c.args.len() != 1),
            })
            .map(String::as_str)
    }
}

/// What the host answers when learned code calls a basic action.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum HostReply {
    Done {
        observation: String,
        valid: bool,
    },
    /// Stop the call (the sub-step budget is spent, or the host gave up).
    Abort {
        reason: String,
    },
    /// A state query's answer.
    Answer {
        value: Value,
    },
    /// A state query that could not be answered: raised in Python as `kind` (`TypeError`,
    /// `ValueError`, `NameError`) with the sentence.
    Raise {
        kind: String,
        message: String,
    },
}

/// How a call ended, as Python saw it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct CallReport {
    /// `repr()` of the return value (bounded), when the call returned.
    pub returned: Option<String>,
    pub output: String,
    pub output_truncated: bool,
    /// The exception's type name and its rendered traceback, when the call raised.
    pub error: Option<PyError>,
}

#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct PyError {
    pub kind: String,
    pub message: String,
    pub traceback: String,
}

type Host = Box<dyn FnMut(&str, Vec<Value>) -> HostReply>;

#[derive(Default)]
struct CallState {
    host: Option<Host>,
    output: String,
    output_limit: usize,
    output_truncated: bool,
    abort: Option<String>,
    strict: bool,
}

/// Arms the VM's interrupt at a deadline, and keeps re-arming it while the call runs, so that
/// loops which catch the interrupt are interrupted again.
#[derive(Clone)]
struct Watchdog {
    shared: Arc<(Mutex<WatchState>, Condvar)>,
    generation: Arc<AtomicU64>,
}

#[derive(Default)]
struct WatchState {
    shutdown: bool,
    deadline: Option<(u64, Instant)>,
    /// Interrupt now (the host aborted the call), independent of the deadline.
    force: Option<u64>,
}

const TIMEOUT_MARK: &str = "__learnact_timeout__";

impl Watchdog {
    fn start(tx: UserSignalSender, reason: Arc<Mutex<String>>) -> Result<Watchdog, String> {
        let shared = Arc::new((Mutex::new(WatchState::default()), Condvar::new()));
        let generation = Arc::new(AtomicU64::new(0));
        let (s, g) = (shared.clone(), generation.clone());
        std::thread::Builder::new()
            .name("learnact-watchdog".into())
            .spawn(move || watchdog_loop(s, g, tx, reason))
            .map_err(|e| format!("cannot start the watchdog thread: {e}"))?;
        Ok(Watchdog { shared, generation })
    }

    fn arm(&self, wall: Duration) -> u64 {
        let id = self.generation.fetch_add(1, Ordering::SeqCst) + 1;
        let (lock, cv) = &*self.shared;
        let mut st = lock.lock();
        st.deadline = Some((id, Instant::now() + wall));
        st.force = None;
        cv.notify_all();
        id
    }

    fn current(&self) -> u64 {
        self.generation.load(Ordering::SeqCst)
    }

    fn force(&self, id: u64) {
        let (lock, cv) = &*self.shared;
        lock.lock().force = Some(id);
        cv.notify_all();
    }

    fn shutdown(&self) {
        let (lock, cv) = &*self.shared;
        lock.lock().shutdown = true;
        cv.notify_all();
    }

    fn disarm(&self) {
        // Bumping the generation makes any interrupt still queued for this call a no-op.
        self.generation.fetch_add(1, Ordering::SeqCst);
        let (lock, cv) = &*self.shared;
        let mut st = lock.lock();
        st.deadline = None;
        st.force = None;
        cv.notify_all();
    }
}

fn watchdog_loop(shared: Arc<(Mutex<WatchState>, Condvar)>, generation: Arc<AtomicU64>, tx: UserSignalSender, reason: Arc<Mutex<String>>) {
    let (lock, cv) = &*shared;
    let mut st = lock.lock();
    loop {
        if st.shutdown {
            return;
        }
        let fire_for = match (st.force, st.deadline) {
            (Some(id), _) => Some(id),
            (None, Some((id, at))) if Instant::now() >= at => {
                *reason.lock() = TIMEOUT_MARK.to_string();
                Some(id)
            }
            _ => None,
        };
        match fire_for {
            Some(id) if generation.load(Ordering::SeqCst) == id => {
                let g = generation.clone();
                let _ = tx.send(Box::new(move |vm: &VirtualMachine| {
                    if g.load(Ordering::SeqCst) == id {
                        Err(vm.new_exception_msg(vm.ctx.exceptions.keyboard_interrupt.to_owned(), "learnact: the action was stopped".into()))
                    } else {
                        Ok(())
                    }
                }));
                cv.wait_for(&mut st, Duration::from_millis(1));
            }
            Some(_) => cv.wait(&mut st),
            None => match st.deadline {
                Some((_, at)) => {
                    cv.wait_for(&mut st, at.saturating_duration_since(Instant::now()));
                }
                None => cv.wait(&mut st),
            },
        }
    }
}

/// Builtins that learned code may not use (files, input, dynamic code, imports, the REPL).
pub(crate) const REMOVED_BUILTINS: &[&str] = &["open", "input", "eval", "exec", "compile", "__import__", "breakpoint", "help", "exit", "quit", "memoryview"];

/// Python run once when the interpreter starts: output capture and guarded attribute access.
const PRELUDE: &str = include_str!("prelude.py");

/// The sandboxed interpreter.
pub struct Sandbox {
    interp: Interpreter,
    state: Rc<RefCell<CallState>>,
    watchdog: Watchdog,
    stop_reason: Arc<Mutex<String>>,
    safe_builtins: PyDictRef,
    builtins_snapshot: Vec<(PyObjectRef, PyObjectRef)>,
    /// The native every basic action calls, and the code defining the basic actions.
    basics: (PyObjectRef, PyRef<rustpython_vm::builtins::PyCode>),
    module_code: Option<PyRef<rustpython_vm::builtins::PyCode>>,
    episode: Option<Scope>,
    call_cache: HashMap<String, PyRef<rustpython_vm::builtins::PyCode>>,
}

fn err_text(vm: &VirtualMachine, exc: &PyBaseExceptionRef) -> PyError {
    let kind = bounded(exc.class().name().to_string(), 100);
    let message = exc.as_object().str(vm).map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|_| "<unprintable>".into());
    let message = bounded(message, 1000);
    let mut traceback = String::new();
    if vm.write_exception(&mut traceback, exc).is_err() {
        traceback = format!("{kind}: {message}");
    }
    PyError { kind, message, traceback: bounded(traceback, 4000) }
}

fn bounded(mut s: String, max: usize) -> String {
    if s.len() > max {
        let mut cut = max;
        while !s.is_char_boundary(cut) {
            cut -= 1;
        }
        s.truncate(cut);
        s.push('…');
    }
    s
}

/// Converts a Python value to a literal; other objects become their `str()`.
fn to_value(vm: &VirtualMachine, obj: &PyObjectRef, depth: usize) -> PyResult<Value> {
    if depth > 16 {
        return Err(vm.new_value_error("argument is nested too deeply".to_string()));
    }
    if vm.is_none(obj) {
        return Ok(Value::None);
    }
    if let Some(s) = obj.downcast_ref_if_exact::<PyStr>(vm) {
        let s = s.to_string_lossy().into_owned();
        if s.len() > MAX_ARG_STRING {
            return Err(vm.new_value_error(format!("a string argument of a basic action may be at most {MAX_ARG_STRING} characters")));
        }
        return Ok(Value::Str(s));
    }
    if obj.class().is(vm.ctx.types.bool_type) {
        return Ok(Value::Bool(obj.clone().try_to_bool(vm)?));
    }
    if let Some(i) = obj.downcast_ref::<PyInt>() {
        return match i.try_to_primitive::<i64>(vm) {
            Ok(v) => Ok(Value::Int(v)),
            Err(_) => Err(vm.new_type_error("an integer argument of a basic action must fit in 64 bits".to_string())),
        };
    }
    if let Some(f) = obj.downcast_ref::<PyFloat>() {
        let x = f.to_f64();
        if !x.is_finite() {
            return Err(vm.new_type_error("a float argument of a basic action must be finite".to_string()));
        }
        return Ok(Value::Float(x));
    }
    if obj.class().is(vm.ctx.types.list_type) || obj.class().is(vm.ctx.types.tuple_type) {
        let items: Vec<PyObjectRef> = obj.try_to_value(vm)?;
        if items.len() > MAX_ARG_ITEMS {
            return Err(vm.new_value_error(format!("a list argument of a basic action may have at most {MAX_ARG_ITEMS} items")));
        }
        let values = items.iter().map(|o| to_value(vm, o, depth + 1)).collect::<PyResult<Vec<_>>>()?;
        return Ok(if obj.class().is(vm.ctx.types.list_type) { Value::List(values) } else { Value::Tuple(values) });
    }
    if let Some(d) = obj.downcast_ref::<rustpython_vm::builtins::PyDict>() {
        if d.__len__() > MAX_ARG_ITEMS {
            return Err(vm.new_value_error(format!("a dict argument of a basic action may have at most {MAX_ARG_ITEMS} items")));
        }
        let mut items = Vec::new();
        for (k, v) in d {
            items.push((to_value(vm, &k, depth + 1)?, to_value(vm, &v, depth + 1)?));
        }
        return Ok(Value::Dict(items));
    }
    Err(vm.new_type_error(format!("basic actions take strings, numbers, booleans, None, lists, tuples or dicts, not {}", obj.class().name())))
}

/// Limits on what learned code may pass to a basic action, so that it cannot make the host
/// hold or echo huge values.
const MAX_ARG_STRING: usize = 1024;
const MAX_ARG_ITEMS: usize = 256;

impl Sandbox {
    /// Starts an interpreter with the given basic actions. Must run on a thread whose stack is
    /// at least [`VM_STACK_BYTES`].
    pub fn new(basic: &[BasicSignature], queries: &[BasicSignature], strict: bool) -> Result<Sandbox, String> {
        // The wrappers below are Python source: a name that is not an identifier would make
        // every call fail with a SyntaxError that names nothing. Environments map their names
        // with `env::python_names`; this says which one slipped through.
        for b in basic.iter().chain(queries) {
            if let Some(bad) = (!python_names::is_identifier(&b.name)).then_some(b.name.as_str()).or_else(|| b.bad_param()) {
                return Err(format!("the basic action {}({}) cannot be defined in Python: '{bad}' is not a Python name", b.name, b.params.join(", ")));
            }
        }
        let (tx, rx) = user_signal_channel();
        let mut settings = Settings::default();
        settings.hash_seed = Some(0);
        settings.install_signal_handlers = false;
        let interp = Interpreter::with_init(settings, move |vm| vm.set_user_signal_channel(rx));
        let state = Rc::new(RefCell::new(CallState { strict, ..CallState::default() }));
        let stop_reason = Arc::new(Mutex::new(String::new()));
        let watchdog = Watchdog::start(tx, stop_reason.clone())?;
        let st = state.clone();
        let watchdog_for_setup = watchdog.clone();
        let setup = interp.enter(|vm| -> PyResult<_> {
            let prelude_scope = vm.new_scope_with_builtins();
            let st_write = st.clone();
            let write = vm.new_function("_learnact_write", move |text: PyRef<PyStr>| -> usize {
                let mut s = st_write.borrow_mut();
                let room = s.output_limit.saturating_sub(s.output.len());
                let t_owned = text.to_string_lossy();
                let t: &str = &t_owned;
                if t.len() <= room {
                    s.output.push_str(t);
                } else {
                    let mut cut = room;
                    while !t.is_char_boundary(cut) {
                        cut -= 1;
                    }
                    s.output.push_str(&t[..cut]);
                    s.output_truncated = true;
                }
                t.len()
            });
            prelude_scope.globals.set_item("_learnact_write", write.into(), vm)?;
            let code = vm.compile(PRELUDE, Mode::Exec, "<learnact prelude>".to_owned()).map_err(|e| vm.new_syntax_error(&e, Some(PRELUDE)))?;
            vm.run_code_obj(code, prelude_scope.clone())?;
            let stdout = prelude_scope.globals.get_item("_learnact_stdout", vm)?;
            vm.sys_module.set_attr("stdout", stdout.clone(), vm)?;
            vm.sys_module.set_attr("stderr", stdout, vm)?;
            let action_failed = prelude_scope.globals.get_item("ActionFailed", vm)?;
            let stop = prelude_scope.globals.get_item("SandboxStop", vm)?;

            // The builtins learned code sees: the real ones less the dangerous ones, with guarded
            // attribute access.
            let builtins_dict = vm.builtins.dict();
            for name in REMOVED_BUILTINS {
                let _ = builtins_dict.del_item(*name, vm);
            }
            let safe = vm.ctx.new_dict();
            for (k, v) in &builtins_dict {
                safe.set_item(&*k, v, vm)?;
            }
            for name in ["getattr", "setattr", "delattr", "hasattr"] {
                safe.set_item(name, prelude_scope.globals.get_item(&format!("_safe_{name}"), vm)?, vm)?;
            }
            for name in ["vars", "globals", "locals", "dir"] {
                let _ = safe.del_item(name, vm);
            }
            safe.set_item("ActionFailed", action_failed.clone(), vm)?;
            let snapshot: Vec<(PyObjectRef, PyObjectRef)> = (&builtins_dict).into_iter().collect();

            // Basic actions: Python functions with the real parameter names that call one native.
            // They are defined afresh in each episode's own namespace, so nothing an episode
            // reaches through them is shared with another episode.
            let st_basic = st.clone();
            let failed_cls = action_failed.clone();
            let stop_cls = stop.clone();
            let wd = watchdog_for_setup.clone();
            let native = vm.new_function("_learnact_basic", move |name: PyRef<PyStr>, args: PyObjectRef, vm: &VirtualMachine| -> PyResult {
                let items: Vec<PyObjectRef> = args.try_to_value(vm)?;
                let values = items.iter().map(|o| to_value(vm, o, 0)).collect::<PyResult<Vec<_>>>()?;
                let mut s = st_basic.borrow_mut();
                if let Some(reason) = &s.abort {
                    let reason = reason.clone();
                    drop(s);
                    return Err(raise(vm, &stop_cls, &reason));
                }
                let Some(host) = s.host.as_mut() else {
                    drop(s);
                    return Err(vm.new_runtime_error("basic actions can only run inside an action call".to_string()));
                };
                match host(&name.to_string_lossy(), values) {
                    HostReply::Done { observation, valid } => {
                        if !valid && s.strict {
                            drop(s);
                            return Err(raise(vm, &failed_cls, &observation));
                        }
                        Ok(vm.ctx.new_str(observation).into())
                    }
                    HostReply::Answer { value } => {
                        drop(s);
                        Ok(from_value(vm, &value))
                    }
                    HostReply::Raise { kind, message } => {
                        drop(s);
                        Err(match kind.as_str() {
                            "TypeError" => vm.new_type_error(message),
                            "NameError" => vm.new_name_error(message, vm.ctx.new_str(name.to_string_lossy().into_owned())),
                            _ => vm.new_value_error(message),
                        })
                    }
                    HostReply::Abort { reason } => {
                        s.abort = Some(reason.clone());
                        drop(s);
                        // Keep interrupting, so code that swallows the exception still stops.
                        wd.force(wd.current());
                        Err(raise(vm, &stop_cls, &reason))
                    }
                }
            });
            let mut wrappers = String::new();
            for b in basic {
                let params = b.params.join(", ");
                let names = b.names().join(", ");
                let tuple = if b.params.len() == 1 { format!("({names},)") } else { format!("({names})") };
                wrappers.push_str(&format!("def {}({params}):\n    return _learnact_basic({:?}, {tuple})\n\n", b.name, b.name));
            }
            // State queries go through the same native: the host tells them apart by name.
            for q in queries {
                if q.name == crate::env::query::OBJECTS {
                    wrappers.push_str(&format!("def {0}(kind=None):\n    return _learnact_basic({0:?}, () if kind is None else (kind,))\n\n", q.name));
                    continue;
                }
                let params = q.params.join(", ");
                let tuple = if q.params.len() == 1 { format!("({params},)") } else { format!("({params})") };
                wrappers.push_str(&format!("def {}({params}):\n    return _learnact_basic({:?}, {tuple})\n\n", q.name, q.name));
            }
            let code = vm.compile(&wrappers, Mode::Exec, "<basic actions>".to_owned()).map_err(|e| vm.new_syntax_error(&e, Some(&wrappers)))?;
            let attr_ok = vm.new_function("_learnact_attr_ok", |name: PyRef<PyStr>| -> bool { attribute_allowed(&name.to_string_lossy()) });
            prelude_scope.globals.set_item("_learnact_attr_ok", attr_ok.into(), vm)?;
            Ok((safe, snapshot, (native.into(), code)))
        });
        let (safe_builtins, builtins_snapshot, basics) = setup.map_err(|e| interp.enter(|vm| err_text(vm, &e).traceback))?;
        Ok(Sandbox {
            interp,
            state,
            watchdog,
            stop_reason,
            safe_builtins,
            builtins_snapshot,
            basics,
            module_code: None,
            episode: None,
            call_cache: HashMap::new(),
        })
    }

    /// Compiles the learned module (already checked by `source::analyze`).
    pub fn load(&mut self, runnable: &str) -> Result<(), PyError> {
        let code = self.interp.enter(|vm| {
            vm.compile(runnable, Mode::Exec, "learned_actions.py".to_owned()).map_err(|e| err_text(vm, &vm.new_syntax_error(&e, Some(runnable))))
        })?;
        self.module_code = Some(code);
        self.episode = None;
        Ok(())
    }

    /// A fresh namespace for a new episode: basic actions, then the learned module. Module-level
    /// code runs under the same budget as a call.
    pub fn start_episode(&mut self, budget: &Budget) -> Result<(), PyError> {
        let code = self.module_code.clone();
        let (native, wrappers) = self.basics.clone();
        let safe = self.safe_builtins.clone();
        let scope = self.interp.enter(|vm| -> PyResult<Scope> {
            let globals = vm.ctx.new_dict();
            let own_builtins = vm.ctx.new_dict();
            for (k, v) in &safe {
                own_builtins.set_item(&*k, v, vm)?;
            }
            globals.set_item("__builtins__", own_builtins.into(), vm)?;
            globals.set_item("__name__", vm.ctx.new_str("learned_actions").into(), vm)?;
            globals.set_item("_learnact_basic", native, vm)?;
            let scope = Scope::with_builtins(None, globals, vm);
            vm.run_code_obj(wrappers, scope.clone())?;
            Ok(scope)
        });
        let scope = scope.map_err(|e| self.interp.enter(|vm| err_text(vm, &e)))?;
        self.episode = Some(scope.clone());
        if let Some(code) = code {
            let report = self.guarded(budget, None, move |vm| vm.run_code_obj(code, scope).map(|_| None));
            if let Some(e) = report.error {
                self.episode = None;
                return Err(e);
            }
        }
        Ok(())
    }

    /// Runs one action line (a call already validated by the caller) in the episode namespace.
    /// `host` answers the basic actions the code calls.
    pub fn call(&mut self, line: &str, budget: &Budget, host: Host) -> CallReport {
        if self.episode.is_none() {
            if let Err(e) = self.start_episode(budget) {
                return CallReport { error: Some(e), ..CallReport::default() };
            }
        }
        let Some(scope) = self.episode.clone() else {
            let error = PyError { kind: "SandboxError".into(), message: "the episode did not start".into(), traceback: String::new() };
            return CallReport { error: Some(error), ..CallReport::default() };
        };
        let code = match self.call_cache.get(line) {
            Some(c) => c.clone(),
            None => {
                let compiled =
                    self.interp.enter(|vm| vm.compile(line, Mode::Eval, "<action>".to_owned()).map_err(|e| err_text(vm, &vm.new_syntax_error(&e, Some(line)))));
                match compiled {
                    Ok(c) => {
                        if self.call_cache.len() > 1024 {
                            self.call_cache.clear();
                        }
                        self.call_cache.insert(line.to_string(), c.clone());
                        c
                    }
                    Err(e) => return CallReport { error: Some(e), ..CallReport::default() },
                }
            }
        };
        self.guarded(budget, Some(host), move |vm| {
            let value = vm.run_code_obj(code, scope)?;
            if vm.is_none(&value) {
                return Ok(None);
            }
            Ok(Some(bounded(value.repr(vm).map(|r| r.to_string_lossy().into_owned()).unwrap_or_else(|_| "<unprintable>".into()), 1000)))
        })
    }

    fn guarded(&mut self, budget: &Budget, host: Option<Host>, run: impl FnOnce(&VirtualMachine) -> PyResult<Option<String>>) -> CallReport {
        {
            let mut s = self.state.borrow_mut();
            s.host = host;
            s.output.clear();
            s.output_truncated = false;
            s.output_limit = budget.output_bytes;
            s.abort = None;
        }
        self.stop_reason.lock().clear();
        self.watchdog.arm(Duration::from_millis(budget.wall_ms.min(MAX_WALL_MS)));
        let result = self.interp.enter(|vm| {
            vm.recursion_limit.set(budget.recursion.clamp(10, MAX_RECURSION));
            let r = run(vm);
            r.map_err(|e| err_text(vm, &e))
        });
        self.watchdog.disarm();
        self.restore_builtins();
        let mut s = self.state.borrow_mut();
        s.host = None;
        let abort = s.abort.take();
        let timed_out = *self.stop_reason.lock() == TIMEOUT_MARK;
        let mut report = CallReport { output: std::mem::take(&mut s.output), output_truncated: s.output_truncated, ..CallReport::default() };
        match result {
            Ok(returned) => report.returned = returned,
            Err(e) => report.error = Some(e),
        }
        // However the code handled the interrupt, the call ends as stopped.
        if timed_out {
            report.error = Some(PyError {
                kind: "TimeoutError".into(),
                message: format!("the action ran longer than its {} ms budget", budget.wall_ms),
                traceback: report.error.map(|e| e.traceback).unwrap_or_default(),
            });
            report.returned = None;
        } else if let Some(reason) = abort {
            report.error = Some(PyError { kind: "BudgetError".into(), message: reason, traceback: String::new() });
            report.returned = None;
        }
        report
    }

    /// Undoes any change learned code made to the builtins module through a back door.
    fn restore_builtins(&self) {
        let snapshot = &self.builtins_snapshot;
        self.interp.enter(|vm| {
            let dict = vm.builtins.dict();
            let current: Vec<PyObjectRef> = (&dict).into_iter().map(|(k, _)| k).collect();
            for k in current {
                if !snapshot.iter().any(|(sk, _)| sk.is(&k)) {
                    let _ = dict.del_item(&*k, vm);
                }
            }
            for (k, v) in snapshot {
                let same = dict.get_item_opt(&**k, vm).ok().flatten().is_some_and(|cur| cur.is(v));
                if !same {
                    let _ = dict.set_item(&**k, v.clone(), vm);
                }
            }
        });
    }
}

impl Drop for Sandbox {
    fn drop(&mut self) {
        self.watchdog.shutdown();
    }
}

/// A value from the host as a Python object (query answers: booleans and lists of names).
fn from_value(vm: &VirtualMachine, value: &Value) -> PyObjectRef {
    match value {
        Value::Str(s) => vm.ctx.new_str(s.as_str()).into(),
        Value::Int(i) => vm.ctx.new_int(*i).into(),
        Value::Float(x) => vm.ctx.new_float(*x).into(),
        Value::Bool(b) => vm.ctx.new_bool(*b).into(),
        Value::None => vm.ctx.none(),
        Value::List(items) => vm.ctx.new_list(items.iter().map(|v| from_value(vm, v)).collect()).into(),
        Value::Tuple(items) => vm.ctx.new_tuple(items.iter().map(|v| from_value(vm, v)).collect()).into(),
        Value::Dict(items) => {
            let dict = vm.ctx.new_dict();
            for (k, v) in items {
                let _ = dict.set_item(&*from_value(vm, k), from_value(vm, v), vm);
            }
            dict.into()
        }
    }
}

fn raise(vm: &VirtualMachine, class: &PyObjectRef, message: &str) -> PyBaseExceptionRef {
    match class.clone().downcast::<PyType>() {
        Ok(cls) => vm.new_exception_msg(cls, message.to_string().into()),
        Err(_) => vm.new_runtime_error(message.to_string()),
    }
}
