//! Why a ground action cannot be taken, in the clean dialect's words, for the parts of a
//! precondition beyond its positive atoms (which `env` words itself): negations, equality,
//! disjunctions, quantifiers and derived predicates. The lifted conditions are evaluated on the
//! state directly, so the sentence names the first conjunct that fails as the domain wrote it.

use super::ast::{Condition, Term};
use super::condition_text::pddl_text;
use super::spec::PddlSpec;
use super::task::{ObjId, State, Task};
use super::text::{clean_literal, lower_first};

/// The reason, as a clause after "… is not possible now: ", or None when every extra conjunct
/// holds.
pub fn unmet_condition(task: &Task, spec: &PddlSpec, schema: usize, objects: &[ObjId], state: &State) -> Option<String> {
    let mut binding = objects.to_vec();
    let failed = task.domain.actions[schema].condition.iter().find(|c| !holds(task, c, &mut binding, state))?;
    Some(describe(task, spec, failed, objects))
}

fn object<'a>(task: &'a Task, term: &Term, binding: &[ObjId]) -> Option<&'a str> {
    match term {
        Term::Param(i) => binding.get(*i).map(|&o| task.objects[o as usize].as_str()),
        Term::Const(c) => task.object_id(c).map(|o| task.objects[o as usize].as_str()),
    }
}

/// Whether a lifted condition holds in `state` under `binding` (extended while quantifiers are
/// read).
pub fn holds(task: &Task, cond: &Condition, binding: &mut Vec<ObjId>, state: &State) -> bool {
    match cond {
        Condition::Atom(pattern) => {
            let (pred, args) = task.resolve(pattern, binding);
            task.atom_id(pred, &args).is_some_and(|a| state.contains(a))
        }
        Condition::Not(inner) => !holds(task, inner, binding, state),
        Condition::And(parts) => parts.iter().all(|p| holds(task, p, binding, state)),
        Condition::Or(parts) => parts.iter().any(|p| holds(task, p, binding, state)),
        Condition::Equal(a, b) => object(task, a, binding) == object(task, b, binding),
        Condition::Forall(vars, body) => every_binding(task, vars.iter().map(|v| v.ty.as_str()).collect(), binding, &mut |b| holds(task, body, b, state)),
        Condition::Exists(vars, body) => !every_binding(task, vars.iter().map(|v| v.ty.as_str()).collect(), binding, &mut |b| !holds(task, body, b, state)),
    }
}

/// Whether `f` is true for every extension of `binding` by objects of the types.
fn every_binding(task: &Task, types: Vec<&str>, binding: &mut Vec<ObjId>, f: &mut dyn FnMut(&mut Vec<ObjId>) -> bool) -> bool {
    let Some((first, rest)) = types.split_first() else {
        return f(binding);
    };
    for obj in 0..task.objects.len() as ObjId {
        if !task.fits(obj, first) {
            continue;
        }
        binding.push(obj);
        let ok = every_binding(task, rest.to_vec(), binding, f);
        binding.pop();
        if !ok {
            return false;
        }
    }
    true
}

fn describe(task: &Task, spec: &PddlSpec, cond: &Condition, objects: &[ObjId]) -> String {
    let literal = |pattern: &super::ast::AtomPattern| {
        let args: Vec<&str> = pattern.args.iter().map(|t| object(task, t, objects).unwrap_or("?")).collect();
        lower_first(clean_literal(spec, &pattern.predicate, &args).trim_end_matches('.'))
    };
    match cond {
        Condition::Atom(pattern) => format!("it requires that {}, which is not the case", literal(pattern)),
        Condition::Not(inner) => match inner.as_ref() {
            Condition::Atom(pattern) => format!("it requires this to be false, and it is true: {}", literal(pattern)),
            Condition::Equal(a, _) => format!("it requires two different objects, and '{}' is given twice", object(task, a, objects).unwrap_or("?")),
            _ => format!("its condition {} does not hold", pddl_text(task, cond, objects)),
        },
        Condition::Equal(a, b) => {
            format!("it requires that '{}' and '{}' are the same object", object(task, a, objects).unwrap_or("?"), object(task, b, objects).unwrap_or("?"))
        }
        _ => format!("its condition {} does not hold", pddl_text(task, cond, objects)),
    }
}
