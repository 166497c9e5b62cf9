//! State queries in the sandbox: learned functions that look before they act work from any
//! state, a query takes no step, hostile queries are Python exceptions with a sentence, and
//! the paper's open-loop runtime offers none.

use learnact::env::catalog::{self, Selection};
use learnact::env::{Dialect, Environment, Value};
use learnact::python::interp::Budget;
use learnact::python::runtime::{ActionRuntime, RuntimeConfig};

fn config(queries: bool) -> RuntimeConfig {
    RuntimeConfig {
        budget: Budget { wall_ms: 5000, substeps: 60, output_bytes: 4096, recursion: 100 },
        memory_mb: 128,
        worker_exe: Some(env!("CARGO_BIN_EXE_learnact").into()),
        queries,
        ..RuntimeConfig::default()
    }
}

fn runtime_on(env: &str, problem: &str, queries: bool) -> ActionRuntime {
    let opened = catalog::open(&Selection { env: Some(env.into()), problem: Some(problem.into()), dialect: Dialect::Clean, ..Default::default() }).unwrap();
    let mut rt = ActionRuntime::new(opened.environment(), Dialect::Clean, config(queries));
    rt.reset();
    rt
}

fn ask(env: &dyn Environment, name: &str, args: &[&str]) -> Value {
    let args: Vec<Value> = args.iter().map(|a| Value::Str(a.to_string())).collect();
    env.query(name, &args).unwrap_or_else(|e| panic!("{name}{args:?}: {e:?}"))
}

const CLEAR_BLOCK: &str = r#"
def clear_block(b):
    """Unstack whatever stands on b, recursively, and put it on the table."""
    if clear(b):
        return
    for x in objects():
        if on(x, b):
            clear_block(x)
            Unstack(x, b)
            Putdown(x)
            return
"#;

#[test]
fn a_function_that_looks_before_it_acts_clears_any_block_from_several_states() {
    let mut cleared_something = 0;
    let mut already_clear = 0;
    for problem in ["p01", "p02", "p03", "p05", "p06"] {
        let mut rt = runtime_on("blockworld", problem, true);
        rt.load(CLEAR_BLOCK).unwrap();
        let blocks = match ask(rt.env(), "objects", &[]) {
            Value::List(items) => items.into_iter().map(|v| v.as_str().unwrap().to_string()).collect::<Vec<_>>(),
            other => panic!("objects() gave {other:?}"),
        };
        assert!(blocks.len() >= 3, "{problem}: {blocks:?}");
        for b in &blocks {
            rt.reset();
            let was_clear = ask(rt.env(), "clear", &[b]) == Value::Bool(true);
            let steps_before = rt.env().steps();
            let out = rt.execute(&format!("clear_block('{b}')"));
            assert!(out.error.is_none(), "{problem} {b}: {:?}", out.error);
            assert!(out.valid, "{problem} {b}: {}", out.observation);
            assert_eq!(ask(rt.env(), "clear", &[b]), Value::Bool(true), "{problem}: {b} is not clear after clear_block: {}", out.observation);
            let actions = out.substeps.iter().filter(|s| !s.lookup).count();
            assert_eq!(rt.env().steps() - steps_before, actions, "look-ups take no step");
            assert!(out.substeps.iter().any(|s| s.lookup), "the trace shows the look-ups");
            if was_clear {
                already_clear += 1;
                assert_eq!(actions, 0, "{problem} {b} was clear already");
                assert!(out.observation.contains("nothing needed doing"), "{}", out.observation);
            } else {
                cleared_something += 1;
                assert!(actions >= 2, "{problem} {b}: {actions} actions");
            }
        }
    }
    assert!(cleared_something >= 5 && already_clear >= 5, "both kinds of start state were tried: {cleared_something} / {already_clear}");
}

#[test]
fn hostile_queries_are_python_exceptions_with_a_sentence_and_the_episode_goes_on() {
    let code = r#"
def wrong_arity():
    return clear('b1', 'b2')

def unknown_object():
    return on('b1', 'no-such-block')

def not_a_string():
    return clear(['b1'])

def unknown_kind():
    return objects('dragon')

def endless_looking():
    while True:
        clear('b1')

def caught(x):
    try:
        return clear(x)
    except (TypeError, ValueError) as e:
        return str(e)
"#;
    let mut rt = runtime_on("blockworld", "p01", true);
    rt.load(code).unwrap();
    for (call, kind, words) in [
        ("wrong_arity()", "TypeError", "clear() takes 1 positional argument but 2 were given"),
        ("unknown_object()", "ValueError", "there is no object 'no-such-block'"),
        ("not_a_string()", "TypeError", "must be an object name as a string, not list"),
        ("unknown_kind()", "ValueError", "'dragon' is not a kind of object here"),
        ("endless_looking()", "BudgetError", "more than 60 basic steps and look-ups"),
    ] {
        let out = rt.execute(call);
        let error = out.error.unwrap_or_else(|| panic!("{call} raised nothing: {}", out.observation));
        assert!(error.contains(kind) && error.contains(words), "{call}: {error}");
        assert!(!out.valid, "{call}");
        assert_eq!(rt.env().steps(), 0, "{call}: no step was taken");
    }
    let out = rt.execute("caught(7)");
    assert_eq!(out.returned.as_deref(), Some("'argument 1 of clear() must be an object name as a string, not int'"), "{:?}", out.error);
    // The agent's own line cannot be a query: it is not an action.
    let out = rt.execute("clear('b1')");
    assert!(!out.valid && out.substeps.is_empty(), "{}", out.observation);
    assert_eq!(rt.env().steps(), 1, "a refused line is a step like any other");
}

#[test]
fn a_function_cannot_take_a_query_name_and_the_open_loop_runtime_has_no_queries() {
    let mut rt = runtime_on("blockworld", "p01", true);
    let err = rt.load("def clear(b):\n    return False\n").unwrap_err();
    assert!(err.to_string().contains("'clear' is a state query and cannot be redefined"), "{err}");

    let mut paper = runtime_on("blockworld", "p01", false);
    assert_eq!(paper.query_names().len(), 0);
    paper.load("def clear(b):\n    return Pickup(b)\n").expect("without queries the name is free");
    paper.load(CLEAR_BLOCK).unwrap();
    paper.reset();
    let out = paper.execute("clear_block('b1')");
    assert!(out.error.as_deref().is_some_and(|e| e.contains("NameError")), "{:?} {}", out.error, out.observation);
}

#[test]
fn every_shipped_pddl_environment_and_a_given_domain_offer_queries_named_for_python() {
    /// An environment, queries it must offer, and a kind with objects it must list.
    type Expected<'a> = (&'a str, &'a [&'a str], (&'a str, &'a [&'a str]));
    let expect: &[Expected] = &[
        ("blockworld", &["clear", "on_table", "arm_empty", "holding", "on"], ("object", &[])),
        ("gripper", &["at_robby", "at", "free", "carry", "room", "ball", "gripper"], ("ball", &["ball1"])),
        // `in` is a keyword, so its query is `in_`.
        ("tyreworld", &["isopen", "in_", "on_ground", "intact"], ("wheel", &[])),
        // `next` is a builtin, so its query is `next_`.
        ("barman", &["ontable", "handempty", "shaker_level", "next_", "cocktail_part1"], ("hand", &["left", "right"])),
    ];
    for (env, names, (kind, members)) in expect {
        let rt = runtime_on(env, "p01", true);
        let offered: Vec<String> = rt.query_names();
        for n in *names {
            assert!(offered.iter().any(|o| o == n), "{env}: {n} missing from {offered:?}");
        }
        assert_eq!(offered.last().map(String::as_str), Some("objects"), "{env}");
        for o in &offered {
            assert!(learnact::env::python_names::is_identifier(o), "{env}: {o}");
            assert!(!rt.env().basic_actions().iter().any(|a| &a.name == o), "{env}: {o} is also an action");
        }
        let Value::List(listed) = ask(rt.env(), "objects", &[kind]) else { panic!("{env}") };
        assert!(!listed.is_empty(), "{env}: no {kind}");
        for m in *members {
            assert!(listed.contains(&Value::Str(m.to_string())), "{env}: {m} not in objects('{kind}') = {listed:?}");
        }
    }
    // Gripper hides its type facts from the observation; the queries still read them.
    let rt = runtime_on("gripper", "p01", true);
    assert!(!rt.env().observation().contains("is a ball"));
    assert_eq!(ask(rt.env(), "ball", &["ball1"]), Value::Bool(true));
    assert_eq!(ask(rt.env(), "room", &["ball1"]), Value::Bool(false));

    // A domain given by path: hyphens become underscores, as for actions.
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("envs/blockworld");
    let opened = catalog::open(&Selection {
        domain: Some(dir.join("domain.pddl").display().to_string()),
        problem: Some(dir.join("problems/p01.pddl").display().to_string()),
        dialect: Dialect::Clean,
        ..Default::default()
    })
    .unwrap();
    let mut rt = ActionRuntime::new(opened.environment(), Dialect::Clean, config(true));
    rt.reset();
    assert!(rt.query_names().iter().any(|n| n == "on_table"), "{:?}", rt.query_names());
    let actions: Vec<String> = rt.env().basic_actions().iter().map(|a| a.name.clone()).collect();
    let code = format!(
        "def lift_any():\n    for b in objects():\n        if clear(b) and on_table(b):\n            return {}(b)\n",
        actions.iter().find(|a| a.to_lowercase().contains("pick")).unwrap()
    );
    rt.load(&code).unwrap();
    let out = rt.execute("lift_any()");
    assert!(out.valid && out.error.is_none(), "{:?} {}", out.error, out.observation);
}

/// The offline stand-in writes functions that look first, where the prompt offers queries: its
/// numbers stay `scripted`, but the offline demo shows a closed-loop function, and the paper's
/// preset (no queries) keeps the open-loop ones.
#[test]
fn the_scripted_learner_writes_functions_that_look_first_in_improved_and_not_in_the_paper_preset() {
    let base = super::support::fresh_dir("state-queries", "scripted-looks");
    for (preset, looks) in [("improved", true), ("learnact-paper", false)] {
        let run = base.join(preset);
        let out = super::support::learnact_command()
            .args(["train", "--method", "learnact", "--env", "blockworld", "--headless", "--review", "auto", "--preset", preset, "--run-dir"])
            .arg(&run)
            .stdin(std::process::Stdio::null())
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let first = std::fs::read_to_string(run.join("actions/v1.py")).unwrap();
        let guarded = first.contains("    if on(block, target):\n        return\n") || first.contains("    if on_table(block):\n        return\n");
        assert_eq!(guarded, looks, "{preset}: {first}");
    }
}

/// A line that calls neither a basic action nor a learned function is told the learned
/// functions and the name it meant in the clean dialect; the original's dialect keeps its own
/// refusal, and a refused basic action keeps the environment's sentence.
#[test]
fn an_unknown_name_is_told_the_learned_functions_in_the_clean_dialect_only() {
    let module = "def put_all_on(block):\n    Pickup(block)\n";
    let mut clean = runtime_on("blockworld", "p01", true);
    clean.load(module).unwrap();
    let told = clean.execute("Put_all_on('b1')");
    assert!(!told.valid);
    assert!(told.observation.starts_with("Unknown action 'Put_all_on'."), "{}", told.observation);
    assert!(told.observation.ends_with(" The learned functions are: put_all_on(block). Names are exact: did you mean put_all_on?"), "{}", told.observation);
    let refused = clean.execute("Pickup('b2')");
    assert!(!refused.valid && !refused.observation.contains("learned functions"), "{}", refused.observation);

    let opened =
        catalog::open(&Selection { env: Some("blockworld".into()), problem: Some("p01".into()), dialect: Dialect::Learnact, ..Default::default() }).unwrap();
    let mut original = ActionRuntime::new(opened.environment(), Dialect::Learnact, config(false));
    original.reset();
    original.load(module).unwrap();
    let plain = original.execute("Put_all_on('b1')");
    assert!(!plain.valid && !plain.observation.contains("learned functions"), "{}", plain.observation);
}
