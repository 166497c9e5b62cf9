//! The learner is told what it may call before it writes, and the code check refuses only what
//! is wrong: a copy of the environment's own example helper is accepted, a copy of another
//! task's example fails on the names that task has and this one lacks, a state query such as
//! `Clear(b)` is refused with the names that do exist, and a function named like a basic action
//! is refused with the sentence the prompts use ("basic actions stay as they are"). The real
//! binary then meets the same replies from a learner behind our own streaming test server.

use std::process::Command;
use std::sync::Arc;

use learnact::agent::keep_basic_actions;
use learnact::env::catalog;
use learnact::learn::emitter::Emitter;
use learnact::learn::library::validate;
use learnact::learn::review::AutoReviewer;
use learnact::learn::settings::{Method, Preset, RunSettings};
use learnact::learn::Context;
use learnact::llm::provider::Model;
use learnact::llm::Role;
use learnact::python::runtime::RuntimeConfig;
use learnact::run::events::{Event, EventRecord, Library};

use super::learner_replies::{events, serve};
use super::support::scripted_context;

fn context(env: &str, preset: Preset) -> (Context, tokio::sync::mpsc::UnboundedReceiver<EventRecord>) {
    let b = catalog::find(env).unwrap();
    let all: Vec<String> = b.problems.iter().map(|(n, _)| n.clone()).collect();
    let mut s = RunSettings::new("checks".into(), env, Method::Learnact, preset, b.config.train.clone(), &all);
    s.samples = 1;
    s.iterations = 0;
    scripted_context(s, Arc::new(AutoReviewer))
}

/// The kitchen example of `prompts/create_actions.j2`, as a learner that copies it writes it.
fn kettle_copy() -> String {
    let prompt = learnact::agent::render(
        learnact::agent::Template::CreateActions,
        &serde_json::json!({"instruction": "", "example": "", "action_example": "", "function_example": "", "own_example": false, "basic_actions": ["a"], "keep_basic": "", "queries": []}),
    )
    .unwrap();
    let code = learnact::learn::proposal::code_blocks(&prompt);
    code.into_iter().find(|b| b.contains("def fill_kettle")).expect("the prompt shows the kitchen example")
}

const CLEAR_OFF: &str = "def clear_off(block, below):\n    Unstack(block, below)\n    Putdown(block)\n\n# how it is used\nclear_off('b3', 'b2')\n";

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_copied_helper_that_fits_the_task_is_accepted_and_a_copy_of_another_tasks_example_is_not() {
    let (ctx, _rx) = context("blockworld", Preset::Improved);
    let functions = validate(&ctx, &Library::default(), CLEAR_OFF).await.expect("blockworld's own example helper is a working function");
    assert_eq!(functions[0].name, "clear_off");
    for env in ["blockworld", "gripper", "barman", "tyreworld", "alfworld"] {
        let (ctx, _rx) = context(env, Preset::Improved);
        let err = validate(&ctx, &Library::default(), &kettle_copy()).await.expect_err("the kitchen example cannot pass for a library");
        assert!(err.starts_with("NameError") && err.contains("Code may call only the basic actions"), "{env}: {err}");
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn made_up_state_queries_and_redefined_basic_actions_are_refused_with_what_to_do_instead() {
    let query = "def take_off(block, below):\n    if Clear(block):\n        Unstack(block, below)\n        Putdown(block)\n";
    // The paper's functions are open-loop: nothing reads the state.
    let (paper, _rx) = context("blockworld", Preset::LearnactPaper);
    let err = validate(&paper, &Library::default(), query).await.unwrap_err();
    assert!(err.contains("uses 'Clear'"), "{err}");
    assert!(err.contains("Code may call only the basic actions Pickup, Putdown, Stack, Unstack") && err.contains("no function reads the state"), "{err}");
    let looking = query.replace("Clear(", "clear(");
    assert!(validate(&paper, &Library::default(), &looking).await.unwrap_err().contains("uses 'clear'"), "no queries under the paper preset");
    // Ours offers the state queries, and names them when a function makes one up.
    let (ctx, _rx) = context("blockworld", Preset::Improved);
    let err = validate(&ctx, &Library::default(), query).await.unwrap_err();
    assert!(
        err.contains("uses 'Clear'") && err.contains("the state is read only through the queries clear, on_table, arm_empty, holding, on, objects"),
        "{err}"
    );
    validate(&ctx, &Library::default(), &looking).await.expect("clear() is a state query");
    let shadow = "def clear(block):\n    return False\n";
    let err = validate(&ctx, &Library::default(), shadow).await.unwrap_err();
    assert!(err.starts_with("'clear' is a state query and cannot be redefined"), "{err}");
    let base = Library {
        actions: vec![learnact::run::events::LearnedAction {
            name: "clear_off".into(),
            source: CLEAR_OFF.lines().take(3).collect::<Vec<_>>().join("\n") + "\n",
            description: "d".into(),
            notes: vec![],
        }],
        ..Library::default()
    };
    let err = validate(&ctx, &base, query).await.unwrap_err();
    assert!(err.contains("the high-level actions clear_off"), "the library's functions are named too: {err}");

    // What Qwen wrote for an error case in Stack: a new Stack that calls helpers from nowhere.
    let redefined = "def Stack(block1, block2):\n    if is_clear(block2):\n        take(block1)\n";
    let err = validate(&ctx, &Library::default(), redefined).await.unwrap_err();
    assert_eq!(err, keep_basic_actions("Stack", false).unwrap());
    assert!(err.starts_with("Stack() is a basic action, and basic actions stay as they are") && err.contains("a new function with a name of its own"), "{err}");
}

/// The first user message of each learner call the engine started.
fn learner_prompts(rx: &mut tokio::sync::mpsc::UnboundedReceiver<EventRecord>) -> Vec<String> {
    let mut out = Vec::new();
    while let Ok(r) = rx.try_recv() {
        if let Event::ModelCallStarted { role: learnact::run::events::ModelRole::Learner, messages, .. } = r.event {
            out.extend(messages.into_iter().find(|m| m.role == Role::User).map(|m| m.content));
        }
    }
    out
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn creation_shows_another_tasks_example_by_default_and_the_environments_own_under_the_paper_preset() {
    for (preset, own) in [(Preset::Improved, false), (Preset::LearnactPaper, true)] {
        let (ctx, mut rx) = context("blockworld", preset);
        learnact::learn::learnact::learn(&ctx).await.unwrap();
        let prompts = learner_prompts(&mut rx);
        let create = prompts.iter().find(|p| p.contains("## Task: write high-level actions")).expect("a creation prompt");
        assert!(create.contains("Your functions may call only the basic actions (Pickup, Putdown, Stack, Unstack)"), "{create}");
        // The paper's prompt has no queries; ours lists each fact's query beside its sentence.
        assert_eq!(create.contains("there is nothing like is_clear(x), Clear(x) or holding() to call"), own, "{create}");
        assert_eq!(create.contains("- on_table(x) -> bool: whether \"x is on the table\""), !own, "{create}");
        assert_eq!(create.contains("- objects() -> list"), !own, "{create}");
        assert!(create.contains(&keep_basic_actions("", false).unwrap()), "{create}");
        assert_eq!(create.contains("def clear_off(block, below)"), own, "{preset}: {create}");
        assert_eq!(create.contains("def fill_kettle(kettle, sink)"), !own, "{preset}: {create}");
    }
}

/// The first user message of a request (the task; later ones are feedback) and its seed (the
/// configured seed 1 becomes 1, 2, 3 for samples 0, 1, 2).
fn task_and_seed(body: &serde_json::Value) -> (String, u64) {
    let messages = body["messages"].as_array().cloned().unwrap_or_default();
    let task = messages.iter().find(|m| m["role"] == "user").and_then(|m| m["content"].as_str()).unwrap_or("").to_string();
    (task, body["seed"].as_u64().unwrap_or(0))
}

const STATE_QUERY: &str = "def take_off(block, below):\n    if Clear(block):\n        Unstack(block, below)\n        Putdown(block)\n";

/// Creation samples as a small model writes them: the environment's own helper, a helper that
/// asks the state a question, and the prompt's kitchen example.
fn creation_answer(body: &serde_json::Value) -> String {
    let (task, seed) = task_and_seed(body);
    if task.contains("## Task: write high-level actions") {
        match seed {
            1 => format!("```python\n{CLEAR_OFF}```"),
            2 => format!("```python\n{STATE_QUERY}```"),
            _ => format!("```python\n{}```", kettle_copy()),
        }
    } else if task.contains("## Task: describe a high-level action") {
        "Use clear_off(block, below) to put a clear block that stands on below onto the table.".into()
    } else {
        "Goal: x\nObservation: y\nAction: clear_off('b1', 'b2')".into()
    }
}

/// No creation sample survives, and the learner answers an error case in a basic action with a
/// new definition of Stack, as Qwen2.5-Coder-1.5B did.
fn redefining_answer(body: &serde_json::Value) -> String {
    let (task, _) = task_and_seed(body);
    if task.contains("## Task: improve the high-level actions") {
        "Failed reason: Stack did not check the block below.\nImprove: Update: [Stack]\nContent:\n```python\ndef Stack(block1, block2):\n    if is_clear(block2):\n        take(block1)\n```\nTest case:\n```python\nStack('b1', 'b2')\n```".into()
    } else {
        format!("```python\n{}```", kettle_copy())
    }
}

fn train(url: &str, dir: &std::path::Path, extra: &[&str]) -> std::process::Output {
    let config = dir.with_extension("toml");
    std::fs::write(&config, format!("[learner]\nbase_url = \"{url}\"\nseed = 1\n")).unwrap();
    let mut args: Vec<String> =
        ["train", "--review", "auto", "--env", "blockworld", "--model", "scripted", "--learner-model", "hand-written", "--headless", "--test", "p01"]
            .iter()
            .map(|s| s.to_string())
            .collect();
    args.extend(["--config".into(), config.display().to_string(), "--run-dir".into(), dir.display().to_string()]);
    args.extend(extra.iter().map(|s| s.to_string()));
    Command::new(env!("CARGO_BIN_EXE_learnact")).args(args).env_remove("OPENAI_API_KEY").env("NO_COLOR", "1").output().unwrap()
}

async fn train_against(answer: fn(&serde_json::Value) -> String, name: &str, extra: &'static [&'static str]) -> (Vec<Event>, Vec<String>) {
    let (url, seen) = serve(answer).await;
    let dir = super::support::fresh_dir("learner-checks", name).join("run");
    let d = dir.clone();
    let out = tokio::task::spawn_blocking(move || train(&url, &d, extra)).await.unwrap();
    assert!(out.status.success(), "{}\n{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    let bodies = seen.lock().unwrap().clone();
    (events(&dir), bodies)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_binary_keeps_a_copied_helper_and_says_why_it_refused_the_others() {
    let (events, _) = train_against(creation_answer, "creation", &["--samples", "3", "--iterations", "0"]).await;
    let created: Vec<&Library> = events.iter().filter_map(|e| if let Event::CandidateAdded { library, .. } = e { Some(library) } else { None }).collect();
    assert_eq!(created.len(), 1, "{created:?}");
    assert_eq!(created[0].actions.iter().map(|a| a.name.as_str()).collect::<Vec<_>>(), ["clear_off"]);
    let reasons: Vec<(u32, &str)> = events
        .iter()
        .filter_map(|e| if let Event::ProposalDiscarded { candidate, reason, .. } = e { Some((*candidate, reason.as_str())) } else { None })
        .collect();
    let reason = |k: u32| reasons.iter().find(|(c, _)| *c == k).map(|(_, r)| *r).unwrap_or_else(|| panic!("sample {k} was discarded: {reasons:?}"));
    assert!(reason(1).contains("uses 'Clear'") && reason(1).contains("the state is read only through the queries clear, on_table"), "{}", reason(1));
    assert!(reason(2).contains("fill_kettle() uses 'goto'") || reason(2).contains("uses 'fill'"), "{}", reason(2));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_new_definition_of_a_basic_action_is_refused_with_the_sentence_the_prompt_says() {
    // Two steps are too few for any training problem: the episodes fail in basic actions.
    let (events, bodies) = train_against(redefining_answer, "redefine", &["--samples", "1", "--iterations", "1", "--max-steps", "2", "--train", "p04"]).await;
    let learn = bodies.iter().find(|b| b.contains("## Task: improve the high-level actions")).expect("the learner was asked to improve the library");
    let body: serde_json::Value = serde_json::from_str(learn).unwrap();
    let (prompt, _) = task_and_seed(&body);
    assert!(prompt.contains("Code may call only the basic actions (Pickup, Putdown, Stack, Unstack)"), "{prompt}");
    assert!(prompt.contains(&keep_basic_actions("", true).unwrap()), "{prompt}");
    let failed_basic = events.iter().find_map(|e| if let Event::ErrorCaseSelected { function, .. } = e { Some(function.clone()) } else { None });
    assert_eq!(failed_basic.as_deref(), Some(""), "the error case is a basic action");
    assert!(prompt.contains("() is a basic action, and basic actions stay as they are"), "the failed basic action is named: {prompt}");
    // The reply's new Stack is refused with that sentence, fed back, and finally discarded.
    let sentence = keep_basic_actions("Stack", false).unwrap();
    assert!(bodies.iter().any(|b| b.contains(&sentence)), "the learner is told: {sentence}");
    let discarded = events.iter().find_map(|e| if let Event::ProposalDiscarded { iteration: 1, reason, .. } = e { Some(reason.clone()) } else { None });
    assert!(discarded.is_some_and(|r| r.contains(&sentence)), "the proposal is discarded with the sentence");
}

/// What Qwen2.5-Coder-1.5B wrote as a blockworld creation sample (issue 26 quotes it): a
/// lower-case copy of a basic action that writes the call as text and takes no action.
const QWEN_PICKUP: &str = "def pickup(block):\n    return f\"Pickup({block})\\n\"\n";
/// Qwen's way past the name check (issue 26): a state query defined as a constant, here beside
/// a function that uses it (that one written for the test).
const QWEN_IS_CLEAR: &str =
    "def is_clear(block):\n    return False\n\ndef take_off(block, below):\n    if is_clear(block):\n        Unstack(block, below)\n        Putdown(block)\n";

/// The query names the sandbox reserves on blockworld (passed in by hand until the environment
/// names them itself).
const BLOCKWORLD_QUERIES: [&str; 6] = ["clear", "on", "on_table", "holding", "handempty", "objects"];

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_improved_check_refuses_what_cannot_be_an_action_and_the_paper_preset_accepts_it() {
    let (ctx, _rx) = context("blockworld", Preset::Improved);
    let err = validate(&ctx, &Library::default(), QWEN_PICKUP).await.expect_err("a copy of Pickup that only writes text is no action");
    assert!(
        err.starts_with("pickup() at line 1 is spelt like the basic action Pickup() but takes no action: writing Pickup(...) in a string does not take the action; call Pickup(...) itself"),
        "{err}"
    );
    assert!(err.contains("Basic actions stay as they are: call Pickup() directly"), "{err}");
    let err = validate(&ctx, &Library::default(), QWEN_IS_CLEAR).await.expect_err("a constant is no action");
    assert!(err.starts_with("is_clear() at line 1 takes no action: it calls no basic action (Pickup(), Putdown(), Stack() and Unstack())"), "{err}");
    // A learned function of the library counts as an action; a copy forwarding to Unstack does not.
    let base = Library {
        actions: vec![learnact::run::events::LearnedAction {
            name: "clear_off".into(),
            source: "def clear_off(block, below):\n    Unstack(block, below)\n    Putdown(block)\n".into(),
            description: "d".into(),
            notes: vec![],
        }],
        ..Library::default()
    };
    assert!(validate(&ctx, &base, "def clear_two(a, b, c):\n    clear_off(a, b)\n    clear_off(b, c)\n").await.is_ok());
    let err = validate(&ctx, &base, "def un_stack(block, below):\n    return Unstack(block, below)\n").await.unwrap_err();
    assert!(err.starts_with("un_stack() at line 1 is the basic action Unstack() under another spelling"), "{err}");

    let (paper, _rx) = context("blockworld", Preset::LearnactPaper);
    for code in [QWEN_PICKUP, QWEN_IS_CLEAR] {
        assert!(validate(&paper, &Library::default(), code).await.is_ok(), "the paper preset keeps the original's acceptance: {code}");
    }
}

/// Qwen2.5-Coder-1.5B's creation sample on blockworld (the `learnact-held` measurement, seed 0,
/// its first answer after the refusal): stubs of the four basic actions it was shown, then its
/// own functions, the second of which reads a name it never bound.
const QWEN_STUBS: &str = r#"# Basic actions
def Pickup(block):  # Lift a block off the table. The block must be clear, it must stand on the table and the arm must be empty.
    pass

def Putdown(block):  # put the block the arm is holding onto the table. Afterwards the block stands on the table, it is clear and the arm is empty.
    pass

def Stack(block1, block2):  # put block1, which the arm is holding, on top of block2. block2 must be clear. Afterwards block1 is on block2, block1 is clear, block2 is no longer clear and the arm is empty.
    pass

def Unstack(block1, block2):  # lift block1 off block2. block1 must be on block2, block1 must be clear and the arm must be empty. Afterwards the arm holds block1 and block2 is clear.
    pass

# High-level actions
def MoveBlock(current, target):
    if on_table(current) and not holding(target):
        return Stack(current, target)
    elif on(current, target) and not holding(target) and clear(target):
        return Unstack(current, target)
    else:
        return None
"#;
const QWEN_STACK_TOP: &str = r#"
def StackTop(top, target):
    if on_table(top) and not holding(target) and clear(target):
        return Unstack(current, target)
    else:
        return None
"#;

/// Under `improved` the stubs are left out as what they are, declarations, and the check goes
/// on to what the learner can mend (the unbound `current`); the functions of its own are kept
/// without the stubs. The paper preset refuses the answer for the first stub, as before.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn stubs_of_the_given_actions_are_left_out_in_improved_and_refused_by_the_paper_preset() {
    let (ctx, _rx) = context("blockworld", Preset::Improved);
    let both = format!("{QWEN_STUBS}{QWEN_STACK_TOP}");
    let err = validate(&ctx, &Library::default(), &both).await.expect_err("StackTop reads a name it never bound");
    assert!(err.contains("'current'") && !err.contains("is a basic action"), "{err}");
    let functions = validate(&ctx, &Library::default(), QWEN_STUBS).await.expect("the stubs are left out and MoveBlock acts");
    assert_eq!(functions.iter().map(|f| f.name.as_str()).collect::<Vec<_>>(), ["MoveBlock"]);
    assert!(!functions[0].source.contains("pass"), "{}", functions[0].source);
    let only = "def Pickup(block):\n    pass\n\ndef clear(b):\n    raise NotImplementedError\n";
    let err = validate(&ctx, &Library::default(), only).await.expect_err("nothing of its own");
    assert_eq!(err, "the code only restates what it was given (Pickup, clear) and defines no function of its own");
    // A Pickup with a body is a redefinition, refused as ever.
    let err = validate(&ctx, &Library::default(), "def Pickup(block):\n    Unstack(block, 'b1')\n").await.unwrap_err();
    assert_eq!(err, keep_basic_actions("Pickup", false).unwrap());

    let (paper, _rx) = context("blockworld", Preset::LearnactPaper);
    let err = validate(&paper, &Library::default(), QWEN_STUBS).await.expect_err("the paper preset refuses a basic action's name");
    assert_eq!(err, keep_basic_actions("Pickup", false).unwrap());
}

#[test]
fn query_names_are_reserved_allowed_to_call_and_no_action_by_themselves() {
    use learnact::learn::library::refuse_non_actions;
    let strings = |xs: &[&str]| xs.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    let (basics, queries) = (strings(&["Pickup", "Putdown", "Stack", "Unstack"]), strings(&BLOCKWORLD_QUERIES));
    // Qwen's constant query under the query's own name.
    let shadow = refuse_non_actions("def clear(block):\n    return False\n", &basics, &[], &queries).expect("a query's name is reserved");
    assert!(shadow.starts_with("clear() at line 1 takes the name of the state query clear()"), "{shadow}");
    let looks = refuse_non_actions("def ready(block):\n    return clear(block) and handempty()\n", &basics, &[], &queries).expect("looking is no action");
    assert!(looks.contains("it only reads the state with clear() and handempty(); act on what it reads"), "{looks}");
    // A pick_up that checks the state and then calls Pickup is a function of its own.
    assert_eq!(refuse_non_actions("def pick_up(block):\n    if clear(block) and on_table(block):\n        Pickup(block)\n", &basics, &[], &queries), None);
    assert_eq!(refuse_non_actions(QWEN_PICKUP, &basics, &[], &queries).map(|e| e.starts_with("pickup() at line 1")), Some(true));
}

fn copying_learner(body: &serde_json::Value) -> String {
    let (task, _) = task_and_seed(body);
    if task.contains("## Task: write high-level actions") {
        format!("```python\n{QWEN_PICKUP}```")
    } else if task.contains("## Task: describe a high-level action") {
        "Use pickup(block) to pick up a block.".into()
    } else {
        "Goal: x\nObservation: y\nAction: pickup('b1')".into()
    }
}

fn http_model(url: &str, name: &str) -> Model {
    use learnact::llm::config::Limits;
    use learnact::llm::limits::Gate;
    use learnact::llm::openai::{ClientConfig, OpenAiClient};
    let client = OpenAiClient::new(ClientConfig::new(url, name)).unwrap();
    Model::new(name, learnact::llm::provider::Backend::Http(client), Arc::new(Gate::new(Limits { max_concurrent: 4, ..Limits::default() })), None)
}

/// Qwen's copy of Pickup as the learner's only creation sample: in `each` and `best` review it
/// goes to the person with the refusal, as every failed proposal does; in `auto` it is
/// discarded with it; under the paper preset it is accepted as the original accepted it.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_refused_non_action_goes_to_the_person_in_each_and_best_review() {
    use learnact::learn::review::{ReviewMode, ScriptedReviewer};
    use learnact::run::events::ReviewDecision;
    let sentence = "pickup() at line 1 is spelt like the basic action Pickup() but takes no action";
    for (preset, mode) in [
        (Preset::Improved, ReviewMode::Each),
        (Preset::Improved, ReviewMode::Best),
        (Preset::Improved, ReviewMode::Auto),
        (Preset::LearnactPaper, ReviewMode::Auto),
    ] {
        let (url, seen) = serve(copying_learner).await;
        let b = catalog::find("blockworld").unwrap();
        let all: Vec<String> = b.problems.iter().map(|(n, _)| n.clone()).collect();
        let mut s = RunSettings::new("non-actions".into(), "blockworld", Method::Learnact, preset, b.config.train.clone(), &all);
        s.samples = 1;
        s.iterations = 0;
        s.code_tries = 2;
        s.review = mode;
        let emitter = Arc::new(Emitter::detached());
        let (tx, mut rx) = tokio::sync::mpsc::unbounded_channel();
        emitter.watch(tx);
        let reviewer = Arc::new(ScriptedReviewer::new([ReviewDecision::Reject]));
        let runtime = RuntimeConfig { worker_exe: Some(env!("CARGO_BIN_EXE_learnact").into()), ..RuntimeConfig::default() };
        let ctx = Context::new(s, Arc::new(Model::scripted(3, Default::default())), Arc::new(http_model(&url, "learner")), emitter, reviewer.clone(), runtime)
            .unwrap();
        learnact::learn::learnact::learn(&ctx).await.unwrap();
        let mut events = Vec::new();
        while let Ok(r) = rx.try_recv() {
            events.push(r.event);
        }
        let asked = reviewer.asked.lock().clone();
        let discarded: Vec<&String> = events.iter().filter_map(|e| if let Event::ProposalDiscarded { reason, .. } = e { Some(reason) } else { None }).collect();
        let added = events.iter().filter(|e| matches!(e, Event::CandidateAdded { library, .. } if library.get("pickup").is_some())).count();
        match (preset, mode) {
            (Preset::LearnactPaper, _) => {
                assert!(discarded.is_empty() && added == 1, "{mode}: {discarded:?}");
                continue;
            }
            (_, ReviewMode::Auto) => assert!(asked.is_empty() && discarded.len() == 1 && discarded[0].contains(sentence), "{discarded:?}"),
            _ => {
                let failed = asked.first().and_then(|r| r.failed_check.as_ref()).unwrap_or_else(|| panic!("{mode}: the person was asked: {asked:?}"));
                assert!(failed.error.starts_with(sentence), "{mode}: {}", failed.error);
                assert!(failed.code.contains("def pickup(block)"), "{failed:?}");
                assert_eq!(added, 0, "{mode}: rejected by the person (the run falls back to the basic actions)");
            }
        }
        // Each refusal was fed back to the learner before the tries ran out.
        let bodies = seen.lock().unwrap().clone();
        assert!(bodies.iter().any(|b| b.contains("pickup() at line 1 is spelt like the basic action Pickup()")), "{mode}: the learner was told");
    }
}
