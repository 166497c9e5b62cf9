//! Derived predicates: their ground rules, and the strata that order the rules' evaluation.

use rustc_hash::{FxHashMap, FxHashSet};

use super::ast::{Condition, Domain};
use super::ground::{GCond, GroundError};
use super::state::AtomId;

/// A ground rule of a derived predicate: `head` holds when `body` does.
#[derive(Debug, Clone)]
pub struct Axiom {
    pub head: AtomId,
    pub body: GCond,
}

/// The stratum of each derived predicate: a rule reads a derived predicate of its own stratum or
/// lower positively, and only of a lower one negatively.
pub(super) fn derived_strata(domain: &Domain) -> Result<FxHashMap<String, usize>, GroundError> {
    let derived: FxHashSet<&str> = domain.derived.iter().map(|r| r.predicate.as_str()).collect();
    let mut strata: FxHashMap<String, usize> = derived.iter().map(|p| (p.to_string(), 0)).collect();
    let mut uses = Vec::new();
    for _ in 0..=derived.len() + 1 {
        let mut changed = false;
        for rule in &domain.derived {
            uses.clear();
            derived_uses(&rule.body, true, &derived, &mut uses);
            for &(pred, positive) in &uses {
                let need = strata.get(pred).copied().unwrap_or(0) + usize::from(!positive);
                let current = strata.get(&rule.predicate).copied().unwrap_or(0);
                if need > current {
                    if need > derived.len() {
                        return Err(GroundError::NotStratified(rule.predicate.clone()));
                    }
                    strata.insert(rule.predicate.clone(), need);
                    changed = true;
                }
            }
        }
        if !changed {
            return Ok(strata);
        }
    }
    Err(GroundError::NotStratified(domain.derived.first().map(|r| r.predicate.clone()).unwrap_or_default()))
}

/// The derived predicates a condition reads, each with whether it reads it positively.
fn derived_uses<'a>(cond: &'a Condition, positive: bool, derived: &FxHashSet<&str>, out: &mut Vec<(&'a str, bool)>) {
    match cond {
        Condition::Atom(a) if derived.contains(a.predicate.as_str()) => out.push((a.predicate.as_str(), positive)),
        Condition::Atom(_) | Condition::Equal(..) => {}
        Condition::Not(inner) => derived_uses(inner, !positive, derived, out),
        Condition::And(parts) | Condition::Or(parts) => parts.iter().for_each(|p| derived_uses(p, positive, derived, out)),
        Condition::Exists(_, body) => derived_uses(body, positive, derived, out),
        // Fast Downward's translator compiles `forall x: φ` into `not exists x: not φ`, a new
        // rule read through a negation: whatever φ reads, the rule reads from a lower stratum.
        // So recursion through a forall is refused, as it refuses it.
        Condition::Forall(_, body) => {
            let from = out.len();
            derived_uses(body, positive, derived, out);
            out[from..].iter_mut().for_each(|(_, p)| *p = false);
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::env::pddl::ast::Domain;

    fn domain(rule: &str) -> Domain {
        Domain::parse(&format!(
            "(define (domain d) (:requirements :derived-predicates :adl) (:predicates (edge ?x ?y) (ok ?x) (fine ?x))
              {rule} (:action a :parameters (?x) :precondition (ok ?x) :effect (not (edge ?x ?x))))"
        ))
        .unwrap()
    }

    #[test]
    fn recursion_through_a_forall_is_refused_as_fast_downward_refuses_it() {
        let through = domain("(:derived (ok ?x) (forall (?y) (or (not (edge ?x ?y)) (ok ?y))))");
        let e = super::derived_strata(&through).unwrap_err().to_string();
        assert_eq!(e, "the derived predicate 'ok' depends on its own negation, which has no meaning (the rules are not stratified)");
        // Recursion through exists is positive, and a forall over another derived predicate
        // only puts it in a lower stratum.
        assert!(super::derived_strata(&domain("(:derived (ok ?x) (exists (?y) (and (edge ?x ?y) (ok ?y))))")).is_ok());
        let layered = super::derived_strata(&domain("(:derived (fine ?x) (edge ?x ?x)) (:derived (ok ?x) (forall (?y) (fine ?y)))")).unwrap();
        assert!(layered["ok"] > layered["fine"], "{layered:?}");
    }
}
