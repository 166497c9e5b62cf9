//! Why a ground action cannot be taken, in the clean dialect's words, for the parts of a
//! precondition beyond its positive atoms (which `env` words itself): negations, equality,
//! disjunctions, quantifiers and derived predicates. Each lifted conjunct is read by grounding's
//! own evaluator ([`lifted_condition`]) with its atoms decided in the state, so the sentence
//! names the first conjunct that fails as the domain wrote it.

use super::ast::{Condition, Term};
use super::condition_text::pddl_text;
use super::formulas::{lifted_condition, AtomLeaves};
use super::spec::PddlSpec;
use super::task::{GCond, GroundError, ObjId, State, Task};
use super::text::{clean_literal, lower_first};

/// The reason, as a clause after "… is not possible now: ", or None when every extra conjunct
/// holds.
pub fn unmet_condition(task: &Task, spec: &PddlSpec, schema: usize, objects: &[ObjId], state: &State) -> Option<String> {
    let mut leaves = InState { task, state };
    let failed = task.domain.actions[schema].condition.iter().find(|c| {
        let mut binding = objects.to_vec();
        // The leaves never fail (only grounding counts parts), so an error cannot hide a reason.
        lifted_condition(&mut leaves, c, &mut binding, true).is_ok_and(|g| !g.holds(state))
    })?;
    Some(describe(task, spec, failed, objects))
}

fn object<'a>(task: &'a Task, term: &Term, binding: &[ObjId]) -> Option<&'a str> {
    task.term_object(term, binding).map(|o| task.objects[o as usize].as_str())
}

/// The explanation's leaves: each atom decided in the state of the refused step.
struct InState<'a> {
    task: &'a Task,
    state: &'a State,
}

impl AtomLeaves for InState<'_> {
    fn task(&self) -> &Task {
        self.task
    }

    fn atom(&mut self, pred: u16, args: Vec<ObjId>, positive: bool) -> GCond {
        let holds = self.task.atom_id(pred, &args).is_some_and(|a| self.state.contains(a));
        if holds == positive {
            GCond::True
        } else {
            GCond::False
        }
    }

    fn members(&mut self, ty: &str) -> Vec<ObjId> {
        (0..self.task.objects.len() as ObjId).filter(|&o| self.task.fits(o, ty)).collect()
    }

    fn count_part(&mut self) -> Result<(), GroundError> {
        Ok(())
    }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::pddl::ast::{Domain, Problem};

    const DOMAIN: &str = "(define (domain g) (:predicates (at ?x) (busy ?x) (free ?x))
        (:action go :parameters (?x ?y) :precondition (and (at ?x) (not (busy ?y)) (or (free ?y) (busy ?x)))
          :effect (and (at ?y) (not (at ?x)))))";

    fn task(init: &str) -> (Task, PddlSpec) {
        let d = Domain::parse(DOMAIN).unwrap();
        let p = Problem::parse(&format!("(define (problem p) (:domain g) (:objects a b) (:init {init}) (:goal (at b)))"), &d).unwrap();
        let spec = PddlSpec::derive(&d);
        (Task::new(d, p).unwrap(), spec)
    }

    #[test]
    fn a_refused_step_names_the_first_extra_conjunct_that_fails() {
        let (t, spec) = task("(at a) (busy b) (free b)");
        let (a, b) = (t.object_id("a").unwrap(), t.object_id("b").unwrap());
        let reason = unmet_condition(&t, &spec, 0, &[a, b], &t.init).unwrap();
        assert!(reason.starts_with("it requires this to be false, and it is true: "), "{reason}");
        let (t, spec) = task("(at a)");
        let reason = unmet_condition(&t, &spec, 0, &[a, b], &t.init).unwrap();
        assert_eq!(reason, "its condition (or (free b) (busy a)) does not hold");
        let (t, spec) = task("(at a) (free b)");
        assert_eq!(unmet_condition(&t, &spec, 0, &[a, b], &t.init), None);
    }

    #[test]
    fn a_refused_step_with_fewer_objects_than_parameters_is_explained_without_a_panic() {
        // The explanation once resolved atoms by indexing the binding, so a parameter past the
        // objects given panicked; grounding's evaluator reads such an atom as false.
        let (t, spec) = task("(at a)");
        let a = t.object_id("a").unwrap();
        let reason = unmet_condition(&t, &spec, 0, &[a], &t.init).unwrap();
        assert_eq!(reason, "its condition (or (free ?) (busy a)) does not hold");
    }
}
