//! The external-environment protocol against a small Python environment of ours
//! (`tests/data/external_env.py`): a normal episode, and the failures that must never hang the
//! caller (crash, hang, garbled output, death at start-up, no handshake), and the read-only
//! queries such a process may offer to learned code.

use std::path::Path;
use std::time::Duration;

use learnact::env::external::{ExternalEnv, ExternalError, ExternalOptions};
use learnact::env::{parse_call, Dialect, Environment, Value};
use learnact::python::interp::Budget;
use learnact::python::runtime::{ActionRuntime, RuntimeConfig};

fn script() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/external_env.py").display().to_string()
}

fn python() -> Option<&'static str> {
    ["python3", "python"].into_iter().find(|p| std::process::Command::new(p).arg("--version").output().is_ok())
}

fn spawn(extra: &[&str], timeout_ms: u64) -> Result<ExternalEnv, ExternalError> {
    let mut args = vec![script()];
    args.extend(extra.iter().map(|s| s.to_string()));
    let opts = ExternalOptions { timeout: Duration::from_millis(timeout_ms), ..Default::default() };
    ExternalEnv::spawn(python().expect("python3"), &args, opts)
}

#[test]
fn a_normal_episode() {
    if !super::support::require("external_env::a_normal_episode", "python3 is not on PATH", python().is_some()) {
        return;
    }
    let mut env = spawn(&["--target", "3"], 10_000).expect("starts");
    assert_eq!(env.name(), "counter");
    let names: Vec<&str> = env.basic_actions().iter().map(|a| a.name.as_str()).collect();
    assert_eq!(names, ["inc", "dec", "add"]);
    assert_eq!(env.basic_actions()[2].params[0].kind, "int");
    let r = env.reset();
    assert_eq!(r.observation, "The counter shows 0.");
    assert_eq!(r.goal, "make the counter show 3");
    assert_eq!(env.valid_actions(), ["inc()", "dec()", "add(2)"]);
    let s = env.step("inc()");
    assert!(s.valid && !s.done);
    let s = env.step("jump()");
    assert!(!s.valid);
    assert_eq!(s.observation, "Nothing happens.");
    let s = env.step_call(&parse_call("add(2)").unwrap());
    assert!(s.valid && s.done, "{s:?}");
    assert!(env.success());
    assert_eq!(env.progress(), 1.0);
    assert_eq!(env.steps(), 3);
    // An error reply is reported but the process lives on.
    let s = env.step("boom()");
    assert!(!s.valid && !s.done);
    assert!(s.observation.contains("boom is not an action here"), "{}", s.observation);
    assert_eq!(env.valid_actions_now(), ["inc()", "dec()", "add(2)"]);
    env.reset();
    assert_eq!(env.step("inc()").observation, "The counter shows 1.");
    assert_eq!(env.outside_failure(), None, "an error reply is an observation, not a failure of the process");
}

#[test]
fn a_crash_is_a_clear_error() {
    if !super::support::require("external_env::a_crash_is_a_clear_error", "python3 is not on PATH", python().is_some()) {
        return;
    }
    let mut env = spawn(&["--crash-after", "1"], 10_000).expect("starts");
    env.reset();
    assert!(env.step("inc()").valid);
    // Returning at all is the point: a dead environment must not leave the caller waiting.
    let s = env.step("inc()");
    assert!(!s.valid && s.done);
    assert!(s.observation.starts_with("the external environment exited"), "{}", s.observation);
    assert!(s.observation.contains("simulated crash in step 2"), "{}", s.observation);
    // Later calls fail at once with the same error.
    let again = env.step("inc()");
    assert_eq!(again.observation, s.observation);
    assert!(env.failure().is_some());
    // What a run takes it for: a failure outside learnact that leaves the episode not scored,
    // named with the process and its last words.
    let why = env.outside_failure().expect("the process failed");
    assert!(why.contains("simulated crash in step 2") && why.contains("python"), "{why}");
}

fn runtime_on(env: ExternalEnv) -> ActionRuntime {
    let config = RuntimeConfig {
        budget: Budget { wall_ms: 20_000, substeps: 60, output_bytes: 4096, recursion: 100 },
        memory_mb: 128,
        worker_exe: Some(env!("CARGO_BIN_EXE_learnact").into()),
        queries: true,
        ..RuntimeConfig::default()
    };
    let mut rt = ActionRuntime::new(Box::new(env), Dialect::Clean, config);
    rt.reset();
    rt
}

const LOOKING: &str = r#"
def reach(target):
    """Add one until the counter shows target, looking first."""
    while shows() < target:
        inc()

def hostile():
    return [is_at(1, 2)]

def not_a_number():
    return is_at('x')

def caught():
    try:
        return is_at('x')
    except ValueError as e:
        return str(e)
"#;

/// The process's queries reach learned code: a function that looks before it acts reaches its
/// target from any count, a look takes no step, and hostile use is a Python exception with a
/// sentence (the arity checked by the sandbox, a wrong value by the process), never a crash.
#[test]
fn queries_of_an_external_environment_serve_learned_code() {
    if !super::support::require("external_env::queries_of_an_external_environment_serve_learned_code", "python3 is not on PATH", python().is_some()) {
        return;
    }
    let env = spawn(&["--target", "3"], 10_000).expect("starts");
    let names: Vec<&str> = env.queries().iter().map(|q| q.name.as_str()).collect();
    assert_eq!(names, ["shows", "is_at"]);
    assert_eq!(env.query("shows", &[]), Ok(Value::Int(0)));
    let mut rt = runtime_on(env);
    rt.load(LOOKING).unwrap();
    assert!(rt.execute("inc()").valid);
    let out = rt.execute("reach(3)");
    assert!(out.error.is_none() && out.valid, "{:?} {}", out.error, out.observation);
    assert_eq!(out.substeps.iter().filter(|s| !s.lookup).count(), 2, "two more steps from 1");
    assert_eq!(out.substeps.iter().filter(|s| s.lookup).count(), 3, "three looks: 1, 2, 3");
    assert_eq!(rt.env().steps(), 3, "look-ups take no step");
    assert!(rt.env().success());
    for (call, words) in [("hostile()", "TypeError"), ("not_a_number()", "is_at() wants a whole number, not 'x'")] {
        let out = rt.execute(call);
        let error = out.error.unwrap_or_else(|| panic!("{call} raised nothing: {}", out.observation));
        assert!(error.contains(words), "{call}: {error}");
    }
    let out = rt.execute("caught()");
    assert!(out.error.is_none(), "{:?}", out.error);
    assert_eq!(rt.env().outside_failure(), None, "an error reply to a query leaves the process alive");
    // The agent's own line cannot be a query.
    assert!(!rt.execute("shows()").valid);
}

/// A process that dies answering a query fails as it would in a step: the learned call gets a
/// RuntimeError with the process's last words, and the episode is the outside failure's.
#[test]
fn a_process_that_dies_in_a_query_is_an_outside_failure() {
    if !super::support::require("external_env::a_process_that_dies_in_a_query_is_an_outside_failure", "python3 is not on PATH", python().is_some()) {
        return;
    }
    let env = spawn(&["--crash-on-query"], 10_000).expect("starts");
    let mut rt = runtime_on(env);
    rt.load(LOOKING).unwrap();
    let out = rt.execute("reach(3)");
    let error = out.error.expect("the query failed");
    assert!(error.contains("RuntimeError") && error.contains("simulated crash in a query"), "{error}");
    let why = rt.env().outside_failure().expect("the process failed");
    assert!(why.contains("simulated crash in a query"), "{why}");
}

/// Without a `queries` list the process offers none, and learned code that looks gets a
/// NameError, as everywhere without queries.
#[test]
fn a_process_without_queries_offers_none() {
    if !super::support::require("external_env::a_process_without_queries_offers_none", "python3 is not on PATH", python().is_some()) {
        return;
    }
    let env = spawn(&["--no-queries"], 10_000).expect("starts");
    assert!(env.queries().is_empty());
    let mut rt = runtime_on(env);
    rt.load(LOOKING).unwrap();
    let error = rt.execute("reach(3)").error.expect("no query to call");
    assert!(error.contains("NameError") && error.contains("shows"), "{error}");
}

#[test]
fn a_hang_times_out() {
    if !super::support::require("external_env::a_hang_times_out", "python3 is not on PATH", python().is_some()) {
        return;
    }
    // Long enough for python to start on a loaded machine; the hang is what must time out.
    let mut env = spawn(&["--hang-on-step", "2"], 5_000).expect("starts");
    env.reset();
    env.step("inc()");
    let s = env.step("inc()");
    assert!(!s.valid && s.done);
    assert_eq!(s.observation, "the external environment did not answer 'step' within 5.0 s");
}

#[test]
fn garbled_output_is_an_error() {
    if !super::support::require("external_env::garbled_output_is_an_error", "python3 is not on PATH", python().is_some()) {
        return;
    }
    let mut env = spawn(&["--garble-on-step", "1"], 5_000).expect("starts");
    env.reset();
    let s = env.step("inc()");
    assert!(!s.valid && s.done);
    assert!(s.observation.starts_with("the external environment's reply to 'step' is not valid"), "{}", s.observation);
}

#[test]
fn start_up_failures() {
    if !super::support::require("external_env::start_up_failures", "python3 is not on PATH", python().is_some()) {
        return;
    }
    let e = spawn(&["--die-at-start"], 5_000).err().expect("fails");
    let text = e.to_string();
    assert!(text.contains("exited") && text.contains("cannot load the game"), "{text}");
    let e = spawn(&["--no-hello"], 700).err().expect("fails");
    assert_eq!(e.to_string(), "the external environment did not answer 'hello' within 0.7 s");
    let e = ExternalEnv::spawn("/nonexistent/program", &[], ExternalOptions::default()).err().expect("fails");
    assert!(e.to_string().starts_with("cannot start external environment '/nonexistent/program'"), "{e}");
}

/// A reply nested 100000 deep, and one longer than the limit with no newline: both are clear
/// errors at start-up (the second without reading the whole line into memory first).
#[test]
fn deep_and_huge_replies_are_errors() {
    let sh = |script: &str| {
        let opts = ExternalOptions { timeout: Duration::from_secs(20), ..Default::default() };
        ExternalEnv::spawn("sh", &["-c".to_string(), script.to_string()], opts).err().expect("fails").to_string()
    };
    let e = sh("read l; head -c 100000 /dev/zero | tr '\\0' '['; echo");
    assert!(e.starts_with("the external environment's reply to 'hello' is not valid") && e.contains("recursion limit"), "{e}");
    let e = sh("read l; printf '{\"name\": '; head -c 100000 /dev/zero | tr '\\0' '{'; echo");
    assert!(e.contains("is not valid"), "{e}");
    let limit = learnact::env::external::MAX_REPLY_BYTES;
    let e = sh(&format!("read l; head -c {} /dev/zero | tr '\\0' 'x'", limit + (4 << 20)));
    assert_eq!(e, format!("the external environment's reply to 'hello' is not valid: a reply line is longer than {} MiB", limit >> 20));
    let e = sh("read l; printf '\\377\\376\\n'");
    assert!(e.contains("not UTF-8"), "{e}");
}

/// The real ALFWorld engine behind `tests/data/alfworld_bridge.py` answers exactly like our
/// native engine, including Python calls. Needs the oracle's venv:
/// `LEARNACT_ALFWORLD_PYTHON=../shared/tools/alfworld-oracle/venv/bin/python cargo test --test all real_alfworld -- --ignored`.
#[test]
#[ignore = "opt-in: set LEARNACT_ALFWORLD_PYTHON to the oracle venv's python and run with --ignored"]
fn real_alfworld_behind_the_bridge_matches_the_native_engine() {
    use learnact::env::alfworld::{load_game_path, AlfworldEnv, Grammar};
    let py = std::env::var_os("LEARNACT_ALFWORLD_PYTHON").expect("LEARNACT_ALFWORLD_PYTHON names the oracle venv's python");
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let oracle = std::env::var("LEARNACT_ALFWORLD_ORACLE").unwrap_or_else(|_| root.join("../shared/tools/alfworld-oracle").display().to_string());
    let game = root.join("tests/data/alfworld/games/slice_kitchen/0.3.5/game.tw-pddl");
    let args = vec![root.join("tests/data/alfworld_bridge.py").display().to_string(), oracle, game.display().to_string()];
    let opts = ExternalOptions { timeout: Duration::from_secs(60), ..Default::default() };
    let mut real = ExternalEnv::spawn(py.to_str().unwrap(), &args, opts).expect("bridge starts");
    let mut native = AlfworldEnv::new(load_game_path(&game).unwrap(), Grammar::V035, false);
    assert_eq!(real.reset(), native.reset());
    assert_eq!(real.valid_actions(), native.admissible_commands());
    let lines = [
        "goto('countertop 1')",
        "take knife 1 from countertop 1",
        "slice('apple 1', 'knife 1')",
        "slice apple 1 with knife 1",
        "put('knife 1', 'countertop 2')",
        "look",
        "take('apple 1', 'countertop 1')",
        "examine('apple 1')",
        "goto('microwave 1')",
        "heat('apple 1', 'microwave 1')",
        "examine apple 1",
        "GO TO fridge 1",
        "goto('garbagecan 1')",
        "put('apple 1', 'garbagecan 1')",
    ];
    for line in lines {
        let r = real.step(line);
        let n = native.step(line);
        assert_eq!(r.observation, n.observation, "{line}");
        assert_eq!((r.valid, r.done), (n.valid, n.done), "{line}");
        assert_eq!(real.valid_actions(), native.admissible_commands(), "{line}");
    }
    assert!(real.success() && native.success());
}
