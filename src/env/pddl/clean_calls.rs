//! The clean dialect's reading of calls: resolving a call's arguments to objects, and the wording of why a call is unknown, malformed or not possible now.

use super::call_args::bind_arguments;
use super::explain::unmet_condition;
use super::task::{ObjId, State, Task};
use super::text::{clean_literal, lower_first};
use super::world::PddlWorld;
use crate::env::{parse_call, ActionSpec, Call, CallError};

/// Checks a call's arguments against the action's parameters: the objects, or the reason
/// they are wrong. This depends on the call alone, not on the state.
pub(super) fn clean_resolve(world: &PddlWorld, schema: usize, call: &Call) -> Result<Vec<ObjId>, String> {
    let task = &world.task;
    let text = &world.spec.actions[schema];
    let args = bind_arguments(&text.params, call).map_err(|message| format!("{message} Usage: {}.", world.actions[schema].signature()))?;
    let params = &task.domain.actions[schema].params;
    let mut objects = Vec::with_capacity(args.len());
    for (i, v) in args.iter().enumerate() {
        let Some(name) = v.as_str() else {
            return Err(format!(
                "Argument '{}' of {} must be a string naming an object, such as '{}', not the {} {v}.",
                text.params[i],
                text.python,
                example_object(task, &params[i].ty),
                v.type_name()
            ));
        };
        let Some(obj) = task.object_id(name) else {
            return Err(format!("There is no object named {}.", short_quote(name)));
        };
        if !task.fits(obj, &params[i].ty) {
            return Err(format!(
                "{} cannot take '{name}' as '{}': that needs {}, and '{name}' is {}.",
                text.python,
                text.params[i],
                with_article(&params[i].ty),
                with_article(&task.object_types[obj as usize])
            ));
        }
        objects.push(obj);
    }
    Ok(objects)
}

/// Why a resolved action that is not applicable in `state` cannot be taken: the first
/// precondition that fails, or what else keeps it from applying.
pub(super) fn not_possible(world: &PddlWorld, state: &State, schema: usize, objects: &[ObjId], call: &Call) -> String {
    let task = &world.task;
    for pattern in &task.domain.actions[schema].precondition {
        let (pred, pargs) = task.resolve(pattern, objects);
        let holds = task.atom_id(pred, &pargs).is_some_and(|a| state.contains(a));
        if !holds {
            let names: Vec<&str> = pargs.iter().map(|&o| task.objects[o as usize].as_str()).collect();
            let condition = clean_literal(&world.spec, &pattern.predicate, &names);
            return format!("{call} is not possible now: it requires that {}, which is not the case.", lower_first(condition.trim_end_matches('.')));
        }
    }
    if let Some(reason) = unmet_condition(task, &world.spec, schema, objects, state) {
        return format!("{call} is not possible now: {reason}.");
    }
    format!("{call} is not possible now.")
}

/// What an action line means in the clean dialect, independent of the state.
pub(super) fn clean_line(world: &PddlWorld, line: &str) -> Result<(usize, Vec<ObjId>), String> {
    let call = parse_call(line).map_err(|e| clean_parse_error(world, &e))?;
    let schema = world.spec.schema_of_python(&call.name).ok_or_else(|| clean_unknown(world, &call.name))?;
    Ok((schema, clean_resolve(world, schema, &call)?))
}

pub(super) fn clean_unknown(world: &PddlWorld, name: &str) -> String {
    let names: Vec<String> = world.actions.iter().map(ActionSpec::signature).collect();
    format!("Unknown action '{name}'. The actions are: {}.", names.join(", "))
}

fn clean_parse_error(world: &PddlWorld, err: &CallError) -> String {
    let example = world.actions.first().map(|a| a.signature()).unwrap_or_default();
    match err {
        CallError::Empty => format!("The action is empty. Write one call such as {example}."),
        CallError::NotACall(text) => {
            format!("{text} is not an action. Write one call with quoted arguments, such as {example}.")
        }
        CallError::Trailing(rest) => {
            format!("Write exactly one action per line; unexpected text after the call: {rest:?}.")
        }
        CallError::Syntax { pos, message } => format!("The action could not be read (at character {pos}: {message})."),
    }
}

/// `'name'`, shortened when long, for messages that echo what the agent wrote.
fn short_quote(name: &str) -> String {
    let short: String = name.chars().take(40).collect();
    if short.len() < name.len() {
        format!("'{short}…'")
    } else {
        format!("'{name}'")
    }
}

fn example_object<'a>(task: &'a Task, ty: &str) -> &'a str {
    (0..task.objects.len()).find(|&o| task.fits(o as ObjId, ty)).map(|o| task.objects[o].as_str()).unwrap_or("name")
}

/// A type's name after "a" or "an", as it is said: `a block`, `an obj`.
fn with_article(ty: &str) -> String {
    let an = ty.chars().next().is_some_and(|c| "aeiouAEIOU".contains(c));
    format!("{} {ty}", if an { "an" } else { "a" })
}

#[cfg(test)]
mod article_tests {
    #[test]
    fn types_take_the_article_they_are_said_with() {
        assert_eq!(super::with_article("obj"), "an obj");
        assert_eq!(super::with_article("block"), "a block");
    }
}
