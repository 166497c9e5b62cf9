//! Building action libraries from learner code: checking the code (it must define functions of
//! its own, use only names that exist, load next to the library it joins, and its test case
//! must run without a Python error on a training problem), merging functions into a library by
//! name, and writing descriptions and the usage example with the learner, each checked for what
//! it must be (prose; a trajectory whose actions parse) before it is adopted.

use std::collections::HashSet;

use futures_util::future::join_all;
use serde::Serialize;

use crate::agent::{render, Template};
use crate::env::parse_call;
use crate::llm::Message;
use crate::python::names::undefined_names;
use crate::python::reach::{non_actions, restated_stubs, ActionNames};
use crate::python::runtime::ActionRuntime;
use crate::python::source::{analyze, FunctionInfo, LearnedModule};
use crate::run::events::{Event, LearnedAction, Library, ModelRole, ProposalKind, ReviewRequest};

use super::context::{stable_id, Context, EngineError, ModelCall};
use super::proposal::clean_description;
use super::settings::Ablation;

/// The name a reviewer's or learner's test-case block runs under in the checker's sandbox.
const TEST_CASE_FUNCTION: &str = "_learnact_test_case";

/// Checks `code` as an addition to `base`. Returns the functions it defines.
///
/// The checks, in order: it parses and defines functions; under the `improved` preset
/// (`drop_restated_stubs`) the stubs a small model writes of the basic actions and queries it
/// was shown (`def Pickup(block): pass`) are left out first, as declarations that redefine
/// nothing; no function takes the name of a basic
/// action (basic actions stay as they are; the refusal says how to write a fix instead); every
/// name a function reads exists (a static check over the whole body, with the line of the first
/// unknown name and the names that do exist); under the `improved` preset
/// (`refuse_non_actions`), every function can be an action (it reaches a basic action or a
/// learned function, is no copy of a basic action under another spelling, and takes no state
/// query's name: [`refuse_non_actions`]); and the statements after the functions (the test
/// case) run, as one block inside the sandbox, on a reset training problem without a Python
/// error, as the original ran them.
///
/// A function copied from a prompt's example is not refused for its name: the creation prompt
/// shows another task's example by default, whose copy fails the name check, and under the
/// paper's preset the environment's own example, whose copy is a real helper for the task.
pub async fn validate(ctx: &Context, base: &Library, code: &str) -> Result<Vec<FunctionInfo>, String> {
    validate_on(ctx, base, code, None).await
}

/// The first of the checks, which needs no environment: the code parses, imports only
/// `allowed_imports`, and defines a function.
fn defining_module(code: &str, allowed_imports: &[String]) -> Result<LearnedModule, String> {
    let module = analyze(code, allowed_imports).map_err(|e| e.to_string())?;
    if module.functions.is_empty() {
        return Err("the code defines no function".into());
    }
    Ok(module)
}

/// The quick check of a reviewer's edit, before it is sent and again when the engine receives
/// it: a note must say something and go to a function of the library, code must pass [`defining_module`] with the imports the
/// engine allows (which the request carries). The engine then checks code fully in the sandbox
/// ([`validate`]) and returns a refused edit with the reason.
pub fn pre_check_edit(request: &ReviewRequest, text: &str) -> Result<(), String> {
    if request.kind == ProposalKind::Plan {
        return crate::run::edit_seed::plan_edit_target(request, text).map(|_| ());
    }
    defining_module(text, &request.allowed_imports).map(|_| ())
}

/// [`validate`] with the test case run on `problem` (reset), the error case's own when the code
/// answers one; else on the first training problem.
pub async fn validate_on(ctx: &Context, base: &Library, code: &str, problem: Option<&str>) -> Result<Vec<FunctionInfo>, String> {
    let module = defining_module(code, &ctx.runtime.allowed_imports)?;
    let Some(problem) = problem.or(ctx.settings.train.first().map(String::as_str)) else { return Ok(module.functions) };
    let env = ctx.environment(problem).map_err(|e| e.to_string())?;
    let basics: Vec<String> = env.basic_actions().iter().map(|a| a.name.clone()).collect();
    let queries = query_names(ctx, env.as_ref());
    let without_stubs = if ctx.settings.drop_restated_stubs { without_restated_stubs(code, &basics, &queries) } else { None };
    let (code, module) = match &without_stubs {
        Some((code, dropped)) => {
            let module = analyze(code, &ctx.runtime.allowed_imports).map_err(|e| e.to_string())?;
            if module.functions.is_empty() {
                return Err(format!("the code only restates what it was given ({}) and defines no function of its own", dropped.join(", ")));
            }
            (code.as_str(), module)
        }
        None => (code, module),
    };
    let functions = module.functions.clone();
    let merged = merge(base, &functions).0.module_source();
    if let Some(f) = functions.iter().find(|f| basics.contains(&f.name)) {
        return Err(crate::agent::keep_basic_actions(&f.name, false).map_err(|e| e.to_string())?);
    }
    if let Some(f) = functions.iter().find(|f| queries.contains(&f.name)) {
        return Err(format!(
            "'{}' is a state query and cannot be redefined: call {}(...) to read the state, and give your function another name",
            f.name, f.name
        ));
    }
    let mut known: HashSet<String> = basics.iter().cloned().collect();
    known.extend(queries.iter().cloned());
    known.extend(base.actions.iter().map(|a| a.name.clone()));
    known.extend(functions.iter().map(|f| f.name.clone()));
    if let Some(undefined) = undefined_names(code, &known).into_iter().next() {
        let learned: Vec<&str> = base.actions.iter().map(|a| a.name.as_str()).filter(|n| !functions.iter().any(|f| f.name == *n)).collect();
        let learned = if learned.is_empty() { String::new() } else { format!(", the high-level actions {}", learned.join(", ")) };
        let reads = if queries.is_empty() {
            "no function reads the state".to_string()
        } else {
            format!("the state is read only through the queries {}", queries.join(", "))
        };
        return Err(format!(
            "{undefined}. Code may call only the basic actions {}{learned}, the functions it defines and Python builtins; {reads}",
            basics.join(", ")
        ));
    }
    if ctx.settings.refuse_non_actions {
        let learned: Vec<String> = base.actions.iter().map(|a| a.name.clone()).filter(|n| !functions.iter().any(|f| f.name == *n)).collect();
        if let Some(refusal) = refuse_non_actions(code, &basics, &learned, &queries) {
            return Err(refusal);
        }
    }
    let test_case = test_case_block(&module.dropped.iter().map(|d| d.text.as_str()).collect::<Vec<_>>());
    let config = ctx.runtime.clone();
    let dialect = ctx.settings.dialect;
    tokio::task::spawn_blocking(move || {
        let mut runtime = ActionRuntime::new(env, dialect, config);
        let Some((wrapper, block)) = test_case else {
            runtime.load(&merged).map_err(|e| e.to_string())?;
            return Ok(functions);
        };
        runtime.load(&format!("{merged}\n\n{wrapper}")).map_err(|e| format!("the test case does not load: {e}"))?;
        runtime.reset();
        let outcome = runtime.execute(&format!("{TEST_CASE_FUNCTION}()"));
        match outcome.error {
            Some(error) => Err(format!("running the test case raised {error}. The test case was:\n{block}")),
            None => Ok(functions),
        }
    })
    .await
    .map_err(|e| format!("the checker crashed: {e}"))?
}

/// `code` without the stubs it writes of basic actions and queries (see
/// [`crate::python::reach::restated_stubs`]), and their names; `None` when it has none.
fn without_restated_stubs(code: &str, basics: &[String], queries: &[String]) -> Option<(String, Vec<String>)> {
    let given: Vec<String> = basics.iter().chain(queries).cloned().collect();
    let stubs = restated_stubs(code, &given);
    if stubs.is_empty() {
        return None;
    }
    let mut out = code.to_string();
    for (_, range) in stubs.iter().rev() {
        out.replace_range(range.start().to_usize()..range.end().to_usize(), "");
    }
    Some((out, stubs.into_iter().map(|(name, _)| name).collect()))
}

/// The state queries learned code may call in this run, `objects` last; none when the run
/// offers none (the paper's preset) or the environment has none.
pub fn query_names(ctx: &Context, env: &dyn crate::env::Environment) -> Vec<String> {
    if !ctx.runtime.queries {
        return Vec::new();
    }
    env.query_signatures().into_iter().map(|(name, _)| name).collect()
}

/// The code check's refusal of the functions in `code` that cannot be actions (see
/// [`crate::python::reach`]): one sentence per function, or `None` when every function can
/// act. `learned` are the library's functions that `code` does not redefine, `queries` the
/// environment's state queries.
pub fn refuse_non_actions(code: &str, basics: &[String], learned: &[String], queries: &[String]) -> Option<String> {
    let refused = non_actions(code, &ActionNames { basics, learned, queries });
    (!refused.is_empty()).then(|| refused.iter().map(|r| r.message.as_str()).collect::<Vec<_>>().join("\n"))
}

/// The statements after the functions, as one function the sandbox can run (its source and the
/// block as written), or `None` when there are none.
fn test_case_block(statements: &[&str]) -> Option<(String, String)> {
    let block = statements.iter().map(|s| s.trim_end()).filter(|s| !s.trim().is_empty()).collect::<Vec<_>>().join("\n");
    if block.trim().is_empty() {
        return None;
    }
    let body: String = block.lines().map(|l| format!("    {l}\n")).collect();
    Some((format!("def {TEST_CASE_FUNCTION}():\n{body}"), block))
}

/// `base` with `functions` replacing same-named ones (their descriptions and notes cleared) or
/// added at the end. Returns the library and the names that changed.
pub fn merge(base: &Library, functions: &[FunctionInfo]) -> (Library, Vec<String>) {
    let mut library = base.clone();
    let mut changed = Vec::new();
    for f in functions {
        let source = f.source.trim_end().to_string() + "\n";
        match library.actions.iter_mut().find(|a| a.name == f.name) {
            Some(existing) if existing.source == source => {}
            Some(existing) => {
                existing.source = source;
                existing.description.clear();
                existing.notes.clear();
                changed.push(f.name.clone());
            }
            None => {
                library.actions.push(LearnedAction { name: f.name.clone(), source, description: String::new(), notes: vec![] });
                changed.push(f.name.clone());
            }
        }
    }
    (library, changed)
}

#[derive(Serialize)]
struct DescribeContext<'a> {
    instruction: &'a str,
    name: &'a str,
    source: &'a str,
}

#[derive(Serialize)]
struct UsageContext<'a> {
    instruction: &'a str,
    example: &'a str,
    module: &'a str,
}

fn learner_messages(ctx: &Context, user: String) -> Vec<Message> {
    vec![Message::system(ctx.parts.system.clone()), Message::user(user)]
}

/// Longest description kept, in characters: anything longer is not the short instruction
/// that was asked for.
const MAX_DESCRIPTION_CHARS: usize = 800;

/// Why a reply is not a usable description, if it is not.
pub fn description_problem(reply: &str) -> Option<&'static str> {
    let text = clean_description(reply);
    if text.is_empty() {
        Some("the description is empty")
    } else if reply.contains("```") || reply.contains("~~~") {
        Some("the description is a code block, not prose")
    } else if reply.lines().any(|l| l.trim_start().starts_with("def ") || l.trim_start().starts_with("return ")) {
        Some("the description contains code")
    } else if text.chars().count() > MAX_DESCRIPTION_CHARS {
        Some("the description is longer than a few sentences")
    } else {
        None
    }
}

/// Why a reply is not a usable example trajectory, if it is not: it must hold Action lines in
/// the agent's own format whose calls parse, and no code.
pub fn usage_problem(reply: &str) -> Option<String> {
    let lines: Vec<&str> = reply.lines().map(str::trim).collect();
    if lines.iter().any(|l| l.starts_with("def ") || l.starts_with("```") || l.starts_with("~~~") || l.starts_with("import ")) {
        return Some("the example is Python code, not a trajectory".into());
    }
    let actions: Vec<&str> = lines.iter().filter_map(|l| l.strip_prefix("Action:")).map(str::trim).collect();
    if actions.is_empty() {
        return Some("the example has no Action lines".into());
    }
    // Environments that take text commands (the household game's own grammar) have actions
    // without parentheses; only what is written as a call has to parse as one.
    actions.iter().find(|a| a.contains('(') && parse_call(a).is_err()).map(|a| format!("the action `{a}` is not one call with literal arguments"))
}

/// What `prompts/revise.j2` needs to ask again after an unusable answer.
#[derive(Serialize)]
pub(super) struct ReviseContext<'a> {
    pub problem: &'a str,
    /// `description`, `usage` or `improvement`.
    pub kind: &'a str,
    pub name: &'a str,
    pub action_example: &'a str,
}

/// Asks once more after an unusable answer, with the reason (`revise`, the feedback's words),
/// after the exchange so far. Returns the second answer.
async fn ask_again(ctx: &Context, mut messages: Vec<Message>, first: String, revise: &ReviseContext<'_>, call: ModelCall<'_>) -> Result<String, EngineError> {
    let revise = render(Template::Revise, revise).map_err(|e| EngineError::Setup(e.to_string()))?;
    messages.push(Message::assistant(first));
    messages.push(Message::user(revise));
    Ok(ctx.ask(call, messages, None).await?.text)
}

/// A description built from the code, for when the learner wrote none that can be used. It
/// says so, so that neither the agent nor a reviewer takes it for the learner's words.
fn description_from_code(action: &crate::run::events::LearnedAction, basics: &HashSet<String>) -> String {
    let signature = crate::agent::signature(action);
    let mut calls: Vec<String> = Vec::new();
    for word in action.source.split(|c: char| !(c.is_alphanumeric() || c == '_')) {
        if basics.contains(word) && !calls.iter().any(|c| c == word) {
            calls.push(word.to_string());
        }
    }
    let calls = if calls.is_empty() { String::new() } else { format!(" It calls {}.", calls.join(", ")) };
    format!("{signature} is a learned action.{calls} (Written by learnact from the code: the learner gave no usable description.)")
}

/// Fills in missing descriptions and writes the library's usage example. Each answer is
/// checked; an unusable one is asked for once more with the reason, and if the second is no
/// better the description is built from the code and the usage example is left out (each said
/// in a notice). The ablations without descriptions or without a usage example skip that part.
pub async fn describe(ctx: &Context, library: Library) -> Result<Library, EngineError> {
    let library = if ctx.settings.ablation == Some(Ablation::NoDescriptions) { library } else { describe_functions(ctx, library).await? };
    if ctx.settings.ablation == Some(Ablation::NoUsage) {
        return Ok(library);
    }
    write_usage(ctx, library).await
}

/// Fills in the descriptions a library lacks and, when it has none, writes its usage example:
/// for a library a person gave, whose own descriptions and example are kept.
pub async fn complete(ctx: &Context, library: Library) -> Result<Library, EngineError> {
    let library = describe_functions(ctx, library).await?;
    if library.usage.trim().is_empty() {
        write_usage(ctx, library).await
    } else {
        Ok(library)
    }
}

async fn describe_functions(ctx: &Context, mut library: Library) -> Result<Library, EngineError> {
    let basics: HashSet<String> = match ctx.settings.train.first() {
        Some(p) => ctx.environment(p)?.basic_actions().iter().map(|a| a.name.clone()).collect(),
        None => HashSet::new(),
    };
    let jobs = library.actions.iter().enumerate().filter(|(_, a)| a.description.is_empty()).map(|(i, a)| {
        let prompt = render(Template::DescribeAction, &DescribeContext { instruction: &ctx.parts.instruction, name: &a.name, source: &a.source });
        let scope = format!("describe/{}", stable_id(&a.source));
        let purpose = format!("describe {}", a.name);
        let basics = &basics;
        async move {
            let prompt = prompt.map_err(|e| EngineError::Setup(e.to_string()))?;
            let messages = learner_messages(ctx, prompt);
            let reply = ctx.ask(ModelCall::new(ModelRole::Learner, &purpose, &scope), messages.clone(), None).await?.text;
            let Some(problem) = description_problem(&reply) else { return Ok::<_, EngineError>((i, clean_description(&reply))) };
            let revise = ReviseContext { problem, kind: "description", name: &a.name, action_example: &ctx.parts.action_example };
            let again = ask_again(ctx, messages, reply, &revise, ModelCall::new(ModelRole::Learner, &purpose, &format!("{scope}/again"))).await?;
            if description_problem(&again).is_none() {
                return Ok((i, clean_description(&again)));
            }
            ctx.emit(Event::Notice {
                message: format!("the learner's description of {} was not usable twice ({problem}); learnact wrote one from the code", a.name),
            })?;
            Ok((i, description_from_code(a, basics)))
        }
    });
    for result in join_all(jobs).await {
        let (i, description) = result?;
        library.actions[i].description = description;
    }
    Ok(library)
}

async fn write_usage(ctx: &Context, mut library: Library) -> Result<Library, EngineError> {
    if !library.actions.is_empty() {
        let module = library.module_source();
        let prompt = render(Template::UsageExample, &UsageContext { instruction: &ctx.parts.instruction, example: &ctx.parts.example, module: &module })
            .map_err(|e| EngineError::Setup(e.to_string()))?;
        let messages = learner_messages(ctx, prompt);
        let scope = format!("usage/{}", stable_id(&module));
        let reply = ctx.ask(ModelCall::new(ModelRole::Learner, "usage example", &scope), messages.clone(), None).await?.text;
        let cleaned = |r: &str| r.trim().trim_start_matches("Example:").trim().to_string();
        library.usage = match usage_problem(&reply) {
            None => cleaned(&reply),
            Some(problem) => {
                let revise = ReviseContext { problem: &problem, kind: "usage", name: "", action_example: &ctx.parts.action_example };
                let again = ask_again(ctx, messages, reply, &revise, ModelCall::new(ModelRole::Learner, "usage example", &format!("{scope}/again"))).await?;
                if usage_problem(&again).is_none() {
                    cleaned(&again)
                } else {
                    ctx.emit(Event::Notice { message: format!("the learner's usage example was not usable twice ({problem}); the library goes without one") })?;
                    String::new()
                }
            }
        };
    }
    Ok(library)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn descriptions_must_be_prose() {
        assert_eq!(description_problem(""), Some("the description is empty"));
        assert_eq!(description_problem("```python\ndef f():\n    pass\n```"), Some("the description is a code block, not prose"));
        assert_eq!(description_problem("def f(a):\n    Pickup(a)"), Some("the description contains code"));
        assert_eq!(description_problem(&"word ".repeat(400)), Some("the description is longer than a few sentences"));
        assert_eq!(description_problem("Instruction: Use lift(b) to pick up a clear block b from the table."), None);
    }

    #[test]
    fn usage_examples_must_be_trajectories_whose_actions_parse() {
        assert!(usage_problem("```python\nclear_off('b1', 'b2')\n```").unwrap().contains("code"));
        assert!(usage_problem("def f():\n    pass").unwrap().contains("code"));
        assert!(usage_problem("Goal: b1 on b2.\nObservation: b1 is clear.").unwrap().contains("no Action lines"));
        assert!(usage_problem("Goal: x\nAction: clear_off(b1, \nObservation: y").unwrap().contains("not one call"));
        assert_eq!(usage_problem("Goal: b1 on b2.\nObservation: b1 is clear.\nAction: move_block('b1', 'b3', 'b2')\nObservation: b1 is on b2."), None);
    }

    #[test]
    fn a_test_case_becomes_one_function() {
        let (wrapper, block) = test_case_block(&["for b in ['b1', 'b2']:\n    lift(b)", "", "put('b1')"]).unwrap();
        assert_eq!(block, "for b in ['b1', 'b2']:\n    lift(b)\nput('b1')");
        assert_eq!(wrapper, "def _learnact_test_case():\n    for b in ['b1', 'b2']:\n        lift(b)\n    put('b1')\n");
        assert!(test_case_block(&["  "]).is_none());
    }

    #[test]
    fn an_edit_is_pre_checked_with_the_imports_the_engine_allows() {
        let mut request: ReviewRequest = serde_json::from_value(
            serde_json::json!({"iteration": 1, "candidate": 0, "kind": "creation", "current": Library::default(), "proposed": Library::default()}),
        )
        .unwrap();
        let code = "import math

def f():
    return math.pi
";
        assert!(pre_check_edit(&request, code).unwrap_err().contains("math"));
        request.allowed_imports = vec!["math".into()];
        assert_eq!(pre_check_edit(&request, code), Ok(()));
        assert_eq!(pre_check_edit(&request, "x = 1\n").unwrap_err(), "the code defines no function");
        request.kind = ProposalKind::Plan;
        assert_eq!(pre_check_edit(&request, "  ").unwrap_err(), "the note is empty");
    }
}
