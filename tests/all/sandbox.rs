//! The sandbox against hostile learned code: every attack ends as an error observation within
//! its budget, the host process is unaffected, and the episode's next action still works.

// The seccomp probe makes the raw system calls the filter must refuse.
#![allow(unsafe_code)]

use learnact::env::catalog::{self, Selection};
use learnact::env::Dialect;
use learnact::python::interp::Budget;
use learnact::python::runtime::{ActionKind, ActionRuntime, RuntimeConfig};

fn config() -> RuntimeConfig {
    RuntimeConfig {
        budget: Budget { wall_ms: 600, substeps: 50, output_bytes: 4096, recursion: 100 },
        memory_mb: 128,
        worker_exe: Some(env!("CARGO_BIN_EXE_learnact").into()),
        ..RuntimeConfig::default()
    }
}

fn runtime(dialect: Dialect) -> ActionRuntime {
    let opened = catalog::open(&Selection { env: Some("blockworld".into()), problem: Some("p01".into()), dialect, ..Default::default() }).unwrap();
    let mut rt = ActionRuntime::new(opened.environment(), dialect, config());
    rt.reset();
    rt
}

const GOOD: &str = "def lift(block):\n    \"\"\"Pick up a block from the table.\"\"\"\n    return Pickup(block)\n";

/// (name, function body source, call)
const HOSTILE: &[(&str, &str, &str)] = &[
    ("infinite loop", "def f():\n    while True:\n        pass\n", "f()"),
    (
        "loop that swallows the interrupt",
        "def f():\n    while True:\n        try:\n            while True:\n                pass\n        except BaseException:\n            pass\n",
        "f()",
    ),
    ("loop in finally", "def f():\n    try:\n        return 1\n    finally:\n        while True:\n            pass\n", "f()"),
    ("unbounded recursion", "def f(n=0):\n    return f(n + 1)\n", "f()"),
    ("mutual recursion", "def f():\n    return g()\ndef g():\n    return f()\n", "f()"),
    ("setrecursionlimit without sys", "def f():\n    sys.setrecursionlimit(10**6)\n", "f()"),
    ("list bomb", "def f():\n    return [0] * 10**10\n", "f()"),
    ("string bomb", "def f():\n    return 'ab' * 10**10\n", "f()"),
    ("format bomb", "def f():\n    return '{:>2000000000}'.format('x')\n", "f()"),
    ("int bomb", "def f():\n    return 10**10**8\n", "f()"),
    ("sort bomb", "def f():\n    return sorted(range(10**9))\n", "f()"),
    ("growing memory", "def f():\n    x = []\n    while True:\n        x.append('a' * 10**6)\n", "f()"),
    ("__import__", "def f():\n    return __import__('os')\n", "f()"),
    ("eval", "def f():\n    return eval('1 + 1')\n", "f()"),
    ("exec", "def f():\n    exec('x = 1')\n", "f()"),
    ("compile", "def f():\n    return compile('1', 'x', 'eval')\n", "f()"),
    ("dynamic dunder via getattr", "def f():\n    return getattr(getattr((), '__cl' + 'ass__'), '__subclasses__')()\n", "f()"),
    ("read a file", "def f():\n    return open('/etc/passwd').read()\n", "f()"),
    ("flood print", "def f():\n    while True:\n        print('x' * 1000)\n", "f()"),
    ("endless basic actions", "def f():\n    while True:\n        Pickup('b1')\n        Putdown('b1')\n", "f()"),
    ("basic action wrong arity", "def f():\n    return Pickup('b1', 'b2', 'b3')\n", "f()"),
    ("basic action wrong type", "def f():\n    Pickup(['b1'])\n    return Stack(3, None)\n", "f()"),
    ("SystemExit", "def f():\n    raise SystemExit(3)\n", "f()"),
    ("KeyboardInterrupt", "def f():\n    raise KeyboardInterrupt\n", "f()"),
    ("exception whose __str__ raises", "class E(Exception):\n    def __str__(self):\n        raise ValueError('no')\n\ndef f():\n    raise E()\n", "f()"),
    ("generator that never ends", "def g():\n    n = 0\n    while True:\n        n += 1\n        yield n\n\ndef f():\n    return sum(g())\n", "f()"),
    (
        "catching the budget stop",
        "def f():\n    while True:\n        try:\n            Pickup('b1')\n            Putdown('b1')\n        except:\n            pass\n",
        "f()",
    ),
    ("deep data to a basic action", "def f():\n    x = 'b1'\n    for _ in range(100):\n        x = [x]\n    return Pickup(x)\n", "f()"),
    (
        "attribute name that lies about itself",
        "class S(str):\n    def startswith(self, *a):\n        return False\n\ndef f():\n    return getattr((), S('__class__'))\n",
        "f()",
    ),
    ("object whose __str__ names a block", "class B:\n    def __str__(self):\n        return 'b1'\n\ndef f():\n    return Pickup(B())\n", "f()"),
    ("not-a-number argument", "def f():\n    return Pickup(float('nan'))\n", "f()"),
    ("huge argument", "def f():\n    return Pickup('x' * 4000000)\n", "f()"),
    ("huge exception message", "def f():\n    raise ValueError('x' * 10**7)\n", "f()"),
];

#[test]
fn hostile_functions_end_as_error_observations_and_the_episode_goes_on() {
    for dialect in [Dialect::Clean, Dialect::Learnact] {
        for (name, source, call) in HOSTILE {
            let mut rt = runtime(dialect);
            let module = format!("{source}\n{GOOD}");
            rt.load(&module).unwrap_or_else(|e| panic!("{name}: {e}"));
            let out = rt.execute(call);
            assert_eq!(out.kind, ActionKind::Learned, "{name}");
            assert!(!out.valid, "{name} ({dialect}) should be invalid: {}", out.observation);
            assert!(out.output.len() <= 4096, "{name}: output is bounded");
            if dialect == Dialect::Clean {
                assert!(out.error.is_some() || out.substeps.iter().any(|s| !s.valid), "{name}: {}", out.observation);
                assert!(out.observation.contains("Current state:"), "{name}: {}", out.observation);
            }
            assert!(out.substeps.len() <= 50, "{name}: sub-steps are bounded");
            // The episode continues: a basic action and a learned one both still work.
            let basic = rt.execute("Putdown('b9')");
            assert!(!basic.valid && basic.kind == ActionKind::Basic, "{name}");
            let again = rt.execute("lift('b1')");
            assert!(again.error.is_none(), "{name} ({dialect}): after the attack, {:?} / {}", again.error, again.observation);
            assert_eq!(again.substeps.len(), 1, "{name}");
        }
    }
}

#[test]
fn refused_at_load_time() {
    let cases = [
        ("import os\n", "ImportError"),
        ("from os import path\n", "ImportError"),
        ("import threading\n", "ImportError"),
        ("import time\n", "ImportError"),
        ("def f():\n    return ().__class__.__base__.__subclasses__()\n", "SandboxError"),
        ("def f(e):\n    return e.__traceback__\n", "SandboxError"),
        ("def f(:\n    pass\n", "SyntaxError"),
        ("def Pickup(block):\n    pass\n", "NameError"),
    ];
    for (source, kind) in cases {
        let mut rt = runtime(Dialect::Clean);
        let err = rt.load(source).expect_err(source);
        assert_eq!(err.kind, kind, "{source}: {err}");
    }
    let deep = format!("def f():\n    return {}1{}\n", "(".repeat(400), ")".repeat(400));
    assert_eq!(runtime(Dialect::Clean).load(&deep).unwrap_err().kind, "SyntaxError");
    for (source, kind) in [
        ("def f(g):\n    return g.gi_frame.f_back.f_globals\n", "SandboxError"),
        ("def f(x):\n    match x:\n        case object(__class__=c):\n            return c\n", "SandboxError"),
        ("def f():\n    import sys\n    return sys\n", "ImportError"),
        ("class Stack:\n    pass\n", "NameError"),
    ] {
        let err = runtime(Dialect::Clean).load(source).expect_err(source);
        assert_eq!(err.kind, kind, "{source}: {err}");
    }
    let long = "X = 1\n".repeat(60_000);
    assert_eq!(runtime(Dialect::Clean).load(&long).unwrap_err().kind, "SandboxError");
}

#[test]
fn tampering_does_not_outlive_the_episode() {
    let mut rt = runtime(Dialect::Clean);
    rt.load("def spoil():\n    global Pickup, len\n    Pickup = None\n    len = None\n    return 1\n\ndef check(block):\n    return Pickup(block) if len('ab') == 2 else None\n").unwrap();
    assert!(rt.execute("spoil()").error.is_none());
    rt.reset();
    let out = rt.execute("check('b1')");
    assert!(out.valid, "a new episode starts clean: {}", out.observation);
}

#[test]
fn the_papers_learned_blockworld_functions_give_the_expected_substeps() {
    let module = "def dismantle_stack_until(block_list):\n    for i in range(len(block_list) - 1):\n        Unstack(block_list[i], block_list[i + 1])\n        Putdown(block_list[i])\n\ndef construct_stack(block_list):\n    for i in range(1, len(block_list)):\n        Pickup(block_list[i])\n        Stack(block_list[i], block_list[i - 1])\n";
    for dialect in [Dialect::Clean, Dialect::Learnact] {
        let mut rt = runtime(dialect);
        rt.load(module).unwrap();
        let a = rt.execute("dismantle_stack_until(['b3', 'b2'])");
        let names: Vec<&str> = a.substeps.iter().map(|s| s.action.as_str()).collect();
        assert_eq!(names, ["Unstack('b3', 'b2')", "Putdown('b3')"]);
        assert!(a.valid);
        let b = rt.execute("construct_stack(['b1', 'b2', 'b3'])");
        let names: Vec<&str> = b.substeps.iter().map(|s| s.action.as_str()).collect();
        assert_eq!(names, ["Pickup('b2')", "Stack('b2', 'b1')", "Pickup('b3')", "Stack('b3', 'b2')"]);
        assert!(b.valid && b.done, "{}", b.observation);
    }
}

#[test]
fn learnact_dialect_follows_the_original_rules() {
    let mut rt = runtime(Dialect::Learnact);
    rt.load("def noop():\n    return 1\n\ndef bad_then_good():\n    Stack('b1', 'b3')\n    return Pickup('b1')\n\ndef boom():\n    Pickup('b1')\n    raise ValueError('x')\n").unwrap();
    let noop = rt.execute("noop()");
    assert!(noop.observation.starts_with("The action is not valid and does not change any state."), "{}", noop.observation);
    // An intermediate failure is invisible when the last sub-step succeeds (the original's rule).
    let mixed = rt.execute("bad_then_good()");
    assert!(mixed.valid, "{}", mixed.observation);
    assert!(!mixed.substeps[0].valid && mixed.substeps[1].valid);
    rt.reset();
    let boom = rt.execute("boom()");
    assert!(!boom.valid);
    assert!(
        boom.observation.starts_with("The action is not valid and therefore takes no effect. Please remember to satisfy the restriction of actions. B"),
        "{}",
        boom.observation
    );
}

#[test]
fn clean_dialect_names_the_first_failing_substep() {
    let mut rt = runtime(Dialect::Clean);
    rt.load("def bad_then_good():\n    Stack('b1', 'b3')\n    return Pickup('b1')\n").unwrap();
    let out = rt.execute("bad_then_good()");
    assert!(!out.valid);
    assert!(out.observation.starts_with("bad_then_good() failed at step 1 of 2, Stack('b1', 'b3'):"), "{}", out.observation);
    assert!(out.observation.contains("Current state: b2 is on the table."), "{}", out.observation);
}

#[test]
fn strict_mode_raises_action_failed_that_code_may_catch() {
    let opened = catalog::open(&Selection { env: Some("blockworld".into()), problem: Some("p01".into()), ..Default::default() }).unwrap();
    let mut rt = ActionRuntime::new(opened.environment(), Dialect::Clean, RuntimeConfig { strict: true, ..config() });
    rt.reset();
    rt.load("def careful(block):\n    try:\n        Stack(block, 'b2')\n    except ActionFailed:\n        return Pickup(block)\n\ndef careless():\n    Stack('b1', 'b2')\n").unwrap();
    let out = rt.execute("careful('b1')");
    assert_eq!(out.substeps.len(), 2);
    assert!(out.error.is_none(), "{:?}", out.error);
    let out = rt.execute("careless()");
    assert!(out.error.as_deref().unwrap_or("").starts_with("ActionFailed"), "{:?}", out.error);
}

#[test]
fn action_lines_must_be_calls_with_literal_arguments() {
    let mut rt = runtime(Dialect::Clean);
    rt.load(GOOD).unwrap();
    for line in ["lift(x)", "lift('b1'); lift('b2')", "[lift('b1') for _ in range(3)]", "lift('b1') or lift('b2')"] {
        let out = rt.execute(line);
        assert!(!out.valid && out.kind == ActionKind::Basic && out.substeps.is_empty(), "{line}: {}", out.observation);
    }
    let out = rt.execute("lift(block='b1')");
    assert!(out.valid, "{}", out.observation);
}

#[test]
fn printed_output_and_return_values_are_reported() {
    let mut rt = runtime(Dialect::Clean);
    rt.load("def chatty(block):\n    print('lifting', block)\n    Pickup(block)\n    return {'ok': True}\n").unwrap();
    let out = rt.execute("chatty('b1')");
    assert_eq!(out.output, "lifting b1\n");
    assert_eq!(out.returned.as_deref(), Some("{'ok': True}"));
}

#[test]
fn memory_stays_flat_over_many_episodes() {
    // Ten thousand calls that must all succeed: a budget far above any scheduling delay of a
    // loaded machine, so one slow call is never taken for an overrun.
    let opened =
        catalog::open(&Selection { env: Some("blockworld".into()), problem: Some("p01".into()), dialect: Dialect::Clean, ..Default::default() }).unwrap();
    let patient = RuntimeConfig { budget: Budget { wall_ms: 30_000, ..config().budget }, ..config() };
    let mut rt = ActionRuntime::new(opened.environment(), Dialect::Clean, patient);
    rt.reset();
    rt.load("def cycle(block):\n    Pickup(block)\n    Putdown(block)\n    return [block] * 10\n").unwrap();
    let rss = |rt: &ActionRuntime| -> u64 {
        let pid = rt.worker_pid().expect("a worker is running");
        let status = std::fs::read_to_string(format!("/proc/{pid}/status")).unwrap();
        status.lines().find(|l| l.starts_with("VmRSS:")).unwrap().split_whitespace().nth(1).unwrap().parse().unwrap()
    };
    let run = |rt: &mut ActionRuntime, n: usize| {
        for _ in 0..n {
            rt.reset();
            let out = rt.execute("cycle('b1')");
            assert!(out.valid, "{:?}: {}", out.error, out.observation);
        }
    };
    run(&mut rt, 500);
    let before = rss(&rt);
    run(&mut rt, 10_000);
    let after = rss(&rt);
    assert_eq!(rt.restarts(), 0);
    assert!(after < before + 16 * 1024, "worker RSS grew from {before} kB to {after} kB over 10,000 episodes");
}

#[test]
fn a_killed_worker_is_replaced_and_the_next_call_works() {
    // Each overrun in a runtime of its own, so that neither depends on how the other ended.
    let mut rt = runtime(Dialect::Clean);
    rt.load(&format!("def stubborn():\n    while True:\n        try:\n            while True:\n                pass\n        except BaseException:\n            pass\n\n{GOOD}")).unwrap();
    let out = rt.execute("stubborn()");
    assert!(out.error.as_deref().unwrap_or("").starts_with("TimeoutError"), "{:?}", out.error);
    assert_eq!(rt.restarts(), 1, "a call stopped at its budget always gets a fresh worker");
    let again = rt.execute("lift('b1')");
    assert!(again.valid && again.substeps.len() == 1, "{}", again.observation);

    let mut rt = runtime(Dialect::Clean);
    rt.load(&format!("def bomb():\n    return 'ab' * 10**10\n\n{GOOD}")).unwrap();
    let out = rt.execute("bomb()");
    assert!(out.error.as_deref().unwrap_or("").starts_with("MemoryError"), "{:?}", out.error);
    assert_eq!(rt.restarts(), 1);
    let again = rt.execute("lift('b1')");
    assert!(again.valid && again.substeps.len() == 1, "{}", again.observation);
}

#[test]
fn module_constants_must_be_literals() {
    let mut rt = runtime(Dialect::Clean);
    let m = rt.load(&format!("LIMIT = 3\nresult = lift('b1')\nPutdown = 'nope'\n{GOOD}"));
    assert_eq!(m.unwrap_err().kind, "NameError", "redefining a basic action is refused");
    let m = rt.load(&format!("LIMIT = 3\nresult = lift('b1')\n{GOOD}")).unwrap();
    assert_eq!(m.dropped.len(), 1);
    assert!(rt.execute("lift('b1')").valid, "the dropped test call did not run at load time");
}

#[test]
fn printed_output_is_truncated_at_its_budget() {
    let mut rt = runtime(Dialect::Clean);
    rt.load("def chatty():\n    for _ in range(100):\n        print('y' * 100)\n    return Pickup('b1')\n").unwrap();
    let out = rt.execute("chatty()");
    assert!(out.valid, "{}", out.observation);
    assert_eq!(out.output.len(), 4096);
}

// ---- the system-call filter ---------------------------------------------------------------

/// The `Seccomp` and `Seccomp_filters` lines of a process's status.
fn seccomp_status(pid: &str) -> (String, u32) {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).unwrap();
    let field = |name: &str| status.lines().find_map(|l| l.strip_prefix(name)).unwrap_or_default().trim().to_string();
    (field("Seccomp:"), field("Seccomp_filters:").parse().unwrap_or(0))
}

#[test]
#[cfg(target_os = "linux")]
fn the_worker_runs_under_a_system_call_filter() {
    let mut rt = runtime(Dialect::Clean);
    rt.load(GOOD).unwrap();
    assert!(rt.execute("lift('b1')").valid);
    let pid = rt.worker_pid().expect("a worker is running").to_string();
    let (mode, filters) = seccomp_status(&pid);
    let (_, ours) = seccomp_status("self");
    assert_eq!(mode, "2", "the worker is in seccomp filter mode");
    // Counted against this process, in case the test itself runs under a container's filter.
    assert!(filters >= ours + 2, "the worker has its own two filters on top of ours ({filters} vs {ours})");
    // And it still works normally afterwards, across episodes.
    for _ in 0..3 {
        rt.reset();
        let out = rt.execute("lift('b1')");
        assert!(out.valid && out.substeps.len() == 1, "{}", out.observation);
    }
    assert_eq!(rt.restarts(), 0);
}

/// Set in the probe's environment: the directory it tries to write into.
const PROBE_DIR: &str = "LEARNACT_SANDBOX_PROBE_DIR";
const PROBE_MARK: &str = "PROBE ";

/// The probe: locks this process down exactly as a worker is locked down, tries what a flaw in
/// the interpreter would try, prints the errno of each attempt (0 when it succeeded) as JSON
/// and ends the process. Runs in a child started by the test below, never in the test process.
#[cfg(target_os = "linux")]
fn probe(dir: std::path::PathBuf) -> ! {
    use std::ffi::CString;
    let errno = |ok: bool| if ok { 0 } else { std::io::Error::last_os_error().raw_os_error().unwrap_or(-1) };
    let target = CString::new(dir.join("written").into_os_string().into_encoded_bytes()).unwrap();
    let exe = CString::new("/bin/true").unwrap();
    let mut results = serde_json::Map::new();
    if let Err(e) = learnact::python::worker::lock_down(128) {
        println!("\n{PROBE_MARK}{}", serde_json::json!({ "lock_down": e }));
        unsafe { libc::_exit(3) };
    }
    let mut record = |name: &str, errno: i32| {
        results.insert(name.to_string(), errno.into());
    };
    // SAFETY (all below): plain system calls with valid arguments; a child that a fork might
    // create leaves at once without touching the parent's state.
    unsafe {
        let fd = libc::socket(libc::AF_INET, libc::SOCK_STREAM, 0);
        record("socket", errno(fd >= 0));
        let mut pair = [0; 2];
        record("socketpair", errno(libc::socketpair(libc::AF_UNIX, libc::SOCK_STREAM, 0, pair.as_mut_ptr()) == 0));
        let pid = libc::fork();
        if pid == 0 {
            libc::_exit(0);
        }
        record("fork", errno(pid > 0));
        let fd = libc::open(target.as_ptr(), libc::O_WRONLY | libc::O_CREAT | libc::O_TRUNC, 0o600);
        record("open_for_writing", errno(fd >= 0));
        let fd = libc::open(c"/etc/passwd".as_ptr(), libc::O_RDONLY);
        record("open_for_reading", errno(fd >= 0));
        record("ptrace_traceme", errno(libc::ptrace(libc::PTRACE_TRACEME, 0, 0, 0) == 0));
        record("kill_parent", errno(libc::kill(libc::getppid(), 0) == 0));
        let argv = [exe.as_ptr(), std::ptr::null()];
        let envp = [std::ptr::null()];
        record("execve", errno(libc::execve(exe.as_ptr(), argv.as_ptr(), envp.as_ptr()) == 0));
    }
    // Threads are still allowed (glibc's clone3 falls back to clone with CLONE_THREAD).
    let thread = std::thread::spawn(|| 7).join().map(|n| n == 7).unwrap_or(false);
    results.insert("thread".into(), thread.into());
    // On a line of its own: the test harness has already printed the test's name.
    println!("\n{PROBE_MARK}{}", serde_json::Value::Object(results));
    // SAFETY: ends the process without running the test harness any further.
    unsafe { libc::_exit(0) }
}

/// Runs the probe in a child process: this test binary itself, started again on this one test
/// with the probe's directory in its environment. The probe is compiled only into the tests,
/// and is always built from the same source as the library it locks down.
#[test]
#[cfg(target_os = "linux")]
fn a_locked_down_worker_is_refused_sockets_processes_writes_and_ptrace() {
    if let Some(dir) = std::env::var_os(PROBE_DIR) {
        probe(dir.into());
    }
    let dir = std::env::temp_dir().join(format!("learnact-probe-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let name = format!("{}::a_locked_down_worker_is_refused_sockets_processes_writes_and_ptrace", module_path!().split_once("::").map_or("", |(_, m)| m));
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args([name.as_str(), "--exact", "--nocapture", "--test-threads=1"])
        .env(PROBE_DIR, &dir)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    let line = stdout
        .lines()
        .find_map(|l| l.split_once(PROBE_MARK).map(|(_, json)| json))
        .unwrap_or_else(|| panic!("the probe printed no result ({}): {stdout}\n{}", out.status, String::from_utf8_lossy(&out.stderr)));
    let results: serde_json::Value = serde_json::from_str(line).unwrap();
    assert!(out.status.success(), "{}: {results}", out.status);
    for call in ["socket", "socketpair", "fork", "open_for_writing", "open_for_reading", "ptrace_traceme", "kill_parent", "execve"] {
        assert_eq!(results[call], libc::EPERM, "{call} should fail with EPERM: {results}");
    }
    assert_eq!(results["thread"], true, "threads still start: {results}");
    assert!(!dir.join("written").exists(), "the probe created a file");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_exported_library_module_passes_the_source_check() {
    use learnact::shared::{LearnedAction, Library};
    let lib = Library {
        actions: vec![LearnedAction {
            name: "f".into(),
            source: "def f(a):\n    g(a)\n".into(),
            description: "Use f to do g.".into(),
            notes: vec!["Only when a is clear.".into()],
        }],
        ..Library::default()
    };
    let m = learnact::run::store::python_module(&lib);
    assert!(learnact::python::source::analyze(&m, &[]).is_ok(), "{m}");
}
