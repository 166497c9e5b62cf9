//! A PDDL problem's state queries: one read-only Python function per predicate, named through
//! the same mapping as the actions (`on-table` → `on_table`, tyreworld's `in` → `in_`, a
//! predicate named like an action or a builtin gets a mapped name), plus `objects(kind)`.
//! Queries read the state itself, hidden and static facts included, so gripper's type facts
//! (`ball`, `room`, `gripper`), which the observation leaves out, are kinds `objects` lists.

use std::collections::BTreeMap;

use super::spec::PddlSpec;
use super::task::{ObjId, State, Task};
use super::text::clean_literal;
use crate::env::python_names;
use crate::env::query::{string_args, QueryError, OBJECTS};
use crate::env::{ParamSpec, QuerySpec, Value};

/// The queries of one problem, indexed like the domain's predicates.
#[derive(Debug, Clone)]
pub struct Queries {
    pub specs: Vec<QuerySpec>,
    /// The kinds `objects(kind)` knows, by every name it answers to (the PDDL name and the
    /// query name of a unary static predicate), with their members in the problem's order.
    kinds: BTreeMap<String, Vec<ObjId>>,
}

impl Queries {
    pub fn new(task: &Task, spec: &PddlSpec) -> Queries {
        let actions: Vec<&str> = spec.actions.iter().map(|a| a.python.as_str()).collect();
        let predicates: Vec<&str> = task.domain.predicates.iter().map(|p| p.name.as_str()).collect();
        let names = python_names::unique_identifiers(&predicates, |n| python_names::reserved_for_actions(n) || n == OBJECTS || actions.contains(&n));
        let specs: Vec<QuerySpec> = task
            .domain
            .predicates
            .iter()
            .zip(names)
            .map(|(p, name)| {
                let pddl_params: Vec<&str> = p.params.iter().map(|t| t.name.as_str()).collect();
                let params: Vec<ParamSpec> = python_names::parameter_names(&pddl_params)
                    .into_iter()
                    .zip(&p.params)
                    .map(|(n, t)| ParamSpec { name: n, kind: t.ty.clone(), default: None })
                    .collect();
                let words: Vec<&str> = params.iter().map(|p| p.name.as_str()).collect();
                QuerySpec { name, sentence: clean_literal(spec, &p.name, &words), params }
            })
            .collect();
        let mut kinds: BTreeMap<String, Vec<ObjId>> = BTreeMap::new();
        let all: Vec<ObjId> = (0..task.objects.len() as ObjId).collect();
        kinds.insert("object".into(), all.clone());
        for ty in &task.domain.types {
            kinds.insert(ty.name.clone(), all.iter().copied().filter(|&o| task.fits(o, &ty.name)).collect());
        }
        let statics = task.domain.static_predicates();
        for (i, p) in task.domain.predicates.iter().enumerate() {
            if p.params.len() != 1 || !statics.contains(p.name.as_str()) {
                continue;
            }
            let members: Vec<ObjId> = all.iter().copied().filter(|&o| task.atom_id(i as u16, &[o]).is_some_and(|a| task.init.contains(a))).collect();
            for name in [p.name.clone(), specs[i].name.clone()] {
                kinds.entry(name).or_insert_with(|| members.clone());
            }
        }
        Queries { specs, kinds }
    }

    /// The kinds `objects(kind)` accepts, by their PDDL names.
    pub fn kind_names(&self) -> Vec<&str> {
        self.kinds.keys().map(String::as_str).collect()
    }

    /// Answers `name(*args)` in `state`.
    pub fn answer(&self, task: &Task, state: &State, name: &str, args: &[Value]) -> Result<Value, QueryError> {
        if name == OBJECTS {
            return self.objects(task, args);
        }
        let Some(pred) = self.specs.iter().position(|q| q.name == name) else {
            return Err(QueryError { kind: "NameError".into(), message: format!("name '{name}' is not a state query") });
        };
        let names = string_args(name, self.specs[pred].params.len(), args)?;
        let mut objects = Vec::with_capacity(names.len());
        for n in names {
            match task.object_id(n) {
                Some(o) => objects.push(o),
                None => return Err(QueryError::value_error(format!("{name}(): there is no object '{}' in this problem", short(n)))),
            }
        }
        // An atom that was never grounded can never hold.
        Ok(Value::Bool(task.atom_id(pred as u16, &objects).is_some_and(|a| state.contains(a))))
    }

    fn objects(&self, task: &Task, args: &[Value]) -> Result<Value, QueryError> {
        let members: Vec<ObjId> = match args {
            [] => (0..task.objects.len() as ObjId).collect(),
            [Value::Str(kind)] => match self.kinds.get(kind.as_str()) {
                Some(m) => m.clone(),
                None => {
                    let known = self.kind_names().join(", ");
                    return Err(QueryError::value_error(format!("objects(): '{}' is not a kind of object here; the kinds are {known}", short(kind))));
                }
            },
            [other] => return Err(QueryError::type_error(format!("objects() takes a kind as a string, not {}", other.type_name()))),
            _ => return Err(QueryError::type_error(format!("objects() takes at most 1 argument ({} given)", args.len()))),
        };
        Ok(Value::List(members.into_iter().map(|o| Value::Str(task.objects[o as usize].clone())).collect()))
    }
}

/// A name as an error message quotes it: long names are cut so a hostile call cannot make the
/// message huge.
fn short(name: &str) -> String {
    if name.chars().count() <= 40 {
        name.to_string()
    } else {
        format!("{}…", name.chars().take(40).collect::<String>())
    }
}
