//! The `learnact` dialect's commands: how the original environment reads free text, the list of valid actions it words, and the text its Python wrapper sends for a call.

use super::call_args::bind_arguments;
use super::task::{ActionId, ObjId, State, Task};
use super::text::{learnact_literal, py_format, LEARNACT};
use super::tokenize::word_tokenize;
use super::world::PddlWorld;
use crate::env::{parse_call, Call};

/// A command text as the original parser reads it, independent of the state.
#[derive(Debug)]
pub(super) struct ParsedCommand {
    pub(super) check: bool,
    pub(super) look_around: bool,
    /// Every token naming an action, in order, with the objects named in the text (truncated
    /// to that action's arity).
    pub(super) candidates: Vec<(usize, Vec<ObjId>)>,
}

impl ParsedCommand {
    pub(super) fn parse(task: &Task, text: &str) -> ParsedCommand {
        let lower = text.to_lowercase();
        let tokens = word_tokenize(&lower);
        let objects: Vec<ObjId> = tokens.iter().filter_map(|t| task.object_id(t)).collect();
        let candidates = tokens
            .iter()
            .filter_map(|tok| task.domain.actions.iter().position(|a| a.name == *tok))
            .map(|s| {
                let arity = task.domain.actions[s].params.len();
                (s, objects.iter().copied().take(arity).collect())
            })
            .collect();
        ParsedCommand { check: lower.contains("check"), look_around: lower.contains("look around"), candidates }
    }
}

/// The applicable groundings of an action schema in `state`, without repeated objects.
pub(super) fn applicable_without_repeats<'a>(task: &'a Task, state: &'a State, schema: usize) -> impl Iterator<Item = ActionId> + 'a {
    task.actions_of_schema[schema].iter().copied().filter(move |&id| {
        let a = &task.actions[id as usize];
        !a.has_repeated_args() && a.applicable(state)
    })
}

/// What the original environment's "check valid actions" answers in `state`.
pub(super) fn valid_action_list(world: &PddlWorld, state: &State) -> String {
    let task = &world.task;
    let mut items: Vec<String> = (0..task.domain.actions.len())
        .flat_map(|s| applicable_without_repeats(task, state, s).collect::<Vec<_>>())
        .map(|id| {
            let a = &task.actions[id as usize];
            let args: Vec<&str> = a.args.iter().map(|&o| task.objects[o as usize].as_str()).collect();
            learnact_literal(&task.domain.actions[a.schema].name, &args)
        })
        .collect();
    items.push("check valid actions".into());
    if world.spec.lists_look_around {
        items.push("look around".into());
    }
    format!("{}{}", LEARNACT.valid_actions_prefix, items.join(", "))
}

/// The text the original Python wrapper sends for a call, or None when Python itself
/// would raise (wrong arguments).
pub(super) fn wrapper_command(world: &PddlWorld, schema: usize, call: &Call) -> Option<String> {
    let text = &world.spec.actions[schema];
    let args = bind_arguments(&text.params, call).ok()?;
    let strs: Vec<String> = args.iter().map(|v| v.to_py_str()).collect();
    let refs: Vec<&str> = strs.iter().map(String::as_str).collect();
    Some(py_format(&text.learnact, &refs))
}

/// The command text an action line stands for in the `learnact` dialect: Some(text) for a
/// wrapper call, Some(None) when Python would raise, None when the line is not a call.
pub(super) fn learnact_line(world: &PddlWorld, line: &str) -> Option<Option<String>> {
    let call = parse_call(line).ok()?;
    Some(match world.spec.schema_of_python(&call.name) {
        Some(schema) => wrapper_command(world, schema, &call),
        // The original executes the line as Python: an unknown function is a NameError.
        None => None,
    })
}
