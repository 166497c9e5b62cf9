//! A grounded planning task: objects, ground atoms and ground actions of one problem, found by
//! relaxed reachability from the initial state, plus the bit-set states they act on. Conditions
//! beyond positive atoms (negation, equality, disjunction, quantifiers) and conditional effects
//! are grounded into small formulas over atoms, simplified with what `:init` fixes; derived
//! predicates become ground rules evaluated stratum by stratum after every action.
//!
//! The pieces live in their own files: the states (state.rs), the ground conditions and actions
//! (ground.rs), the action index (index.rs), derived predicates (axioms.rs), the grounding of
//! formulas (formulas.rs) and the reachability that builds a task (grounding.rs, [`Task::new`]).

use rustc_hash::FxHashMap;

use super::ast::{AtomPattern, Domain, GroundAtom, Problem, Term};
use super::index::ActionIndex;

pub use super::axioms::Axiom;
pub use super::ground::{GCond, GroundAction, GroundEffect, GroundError, MAX_CONDITION_PARTS, MAX_GROUND_ACTIONS};
pub use super::state::{ActionId, AtomId, ObjId, State};

/// A problem grounded against its domain (by [`Task::new`], in grounding.rs).
#[derive(Debug, Clone)]
pub struct Task {
    pub domain: Domain,
    pub problem: Problem,
    pub objects: Vec<String>,
    pub object_types: Vec<String>,
    pub(super) object_index: FxHashMap<String, ObjId>,
    pub(super) predicate_index: FxHashMap<String, u16>,
    /// Every atom that can ever hold, as (predicate index into `domain.predicates`, objects).
    pub atoms: Vec<(u16, Vec<ObjId>)>,
    pub(super) atom_index: FxHashMap<(u16, Vec<ObjId>), AtomId>,
    pub actions: Vec<GroundAction>,
    pub(super) action_index: ActionIndex,
    /// Ground actions of each schema, in grounding order.
    pub actions_of_schema: Vec<Vec<ActionId>>,
    pub init: State,
    /// The goal's positive atoms; `goal_conditions` are its other conjuncts.
    pub goal: Vec<AtomId>,
    pub goal_conditions: Vec<GCond>,
    /// Derived predicates' ground rules, in strata: a stratum reads only the ones before it
    /// negatively.
    pub axioms: Vec<Vec<Axiom>>,
    /// Every atom of a derived predicate, cleared before the rules are applied again.
    pub(super) derived_atoms: Vec<AtomId>,
    /// Per type name, which objects are of that type (or a subtype).
    pub(super) type_members: FxHashMap<String, Vec<bool>>,
}

impl Task {
    /// The state after an action: its effects, then the derived predicates again.
    pub fn successor(&self, action: &GroundAction, state: &State) -> State {
        let mut next = action.apply(state);
        self.apply_axioms(&mut next);
        next
    }

    /// Sets the derived atoms of `state` to the least fixpoint of their rules, stratum by
    /// stratum.
    pub fn apply_axioms(&self, state: &mut State) {
        if self.axioms.is_empty() {
            return;
        }
        for &a in &self.derived_atoms {
            state.remove(a);
        }
        for stratum in &self.axioms {
            loop {
                let mut changed = false;
                for axiom in stratum {
                    if !state.contains(axiom.head) && axiom.body.holds(state) {
                        state.insert(axiom.head);
                        changed = true;
                    }
                }
                if !changed {
                    break;
                }
            }
        }
    }

    pub fn object_id(&self, name: &str) -> Option<ObjId> {
        self.object_index.get(name).copied()
    }

    pub fn atom_id(&self, pred: u16, args: &[ObjId]) -> Option<AtomId> {
        self.atom_index.get(&(pred, args.to_vec())).copied()
    }

    pub fn action_id(&self, schema: usize, args: &[ObjId]) -> Option<ActionId> {
        self.action_index.get(schema, args)
    }

    /// Whether an object may fill a parameter of the given type.
    pub fn fits(&self, obj: ObjId, ty: &str) -> bool {
        match self.type_members.get(ty) {
            Some(members) => members[obj as usize],
            None => self.domain.is_subtype(&self.object_types[obj as usize], ty),
        }
    }

    pub fn atom_to_ground(&self, atom: AtomId) -> GroundAtom {
        let (pred, args) = &self.atoms[atom as usize];
        GroundAtom { predicate: self.domain.predicates[*pred as usize].name.clone(), args: args.iter().map(|&o| self.objects[o as usize].clone()).collect() }
    }

    /// Resolves a schema atom under a binding to (predicate, objects).
    pub fn resolve(&self, pattern: &AtomPattern, binding: &[ObjId]) -> (u16, Vec<ObjId>) {
        let pred = self.predicate_index[&pattern.predicate];
        let args = pattern
            .args
            .iter()
            .map(|t| match t {
                Term::Param(i) => binding[*i],
                Term::Const(c) => self.object_index[c],
            })
            .collect();
        (pred, args)
    }

    pub fn is_goal(&self, state: &State) -> bool {
        self.goal.iter().all(|&g| state.contains(g)) && self.goal_conditions.iter().all(|c| c.holds(state))
    }

    /// How many conjuncts the goal has: its atoms and its other conditions.
    pub fn goal_size(&self) -> usize {
        self.goal.len() + self.goal_conditions.len()
    }

    pub fn goal_satisfied_count(&self, state: &State) -> usize {
        self.goal.iter().filter(|&&g| state.contains(g)).count() + self.goal_conditions.iter().filter(|c| c.holds(state)).count()
    }

    pub fn applicable(&self, state: &State) -> impl Iterator<Item = ActionId> + '_ {
        let state = state.clone();
        (0..self.actions.len() as ActionId).filter(move |&a| self.actions[a as usize].applicable(&state))
    }
}
