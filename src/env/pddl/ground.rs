//! Ground conditions and actions over a task's atoms, and why grounding a problem can fail.

use super::state::{AtomId, ObjId, State};

/// A ground condition over the task's atoms, in negation normal form.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum GCond {
    True,
    False,
    Atom(AtomId),
    NotAtom(AtomId),
    And(Vec<GCond>),
    Or(Vec<GCond>),
}

impl GCond {
    pub fn holds(&self, state: &State) -> bool {
        match self {
            GCond::True => true,
            GCond::False => false,
            GCond::Atom(a) => state.contains(*a),
            GCond::NotAtom(a) => !state.contains(*a),
            GCond::And(parts) => parts.iter().all(|p| p.holds(state)),
            GCond::Or(parts) => parts.iter().any(|p| p.holds(state)),
        }
    }

    /// A conjunction without `True` parts; `False` if any part is.
    pub(super) fn all(parts: Vec<GCond>) -> GCond {
        let mut kept = Vec::with_capacity(parts.len());
        for p in parts {
            match p {
                GCond::True => {}
                GCond::False => return GCond::False,
                GCond::And(inner) => kept.extend(inner),
                other => kept.push(other),
            }
        }
        match kept.len() {
            0 => GCond::True,
            1 => kept.pop().unwrap_or(GCond::True),
            _ => GCond::And(kept),
        }
    }

    /// A disjunction without `False` parts; `True` if any part is.
    pub(super) fn any(parts: Vec<GCond>) -> GCond {
        let mut kept = Vec::with_capacity(parts.len());
        for p in parts {
            match p {
                GCond::False => {}
                GCond::True => return GCond::True,
                GCond::Or(inner) => kept.extend(inner),
                other => kept.push(other),
            }
        }
        match kept.len() {
            0 => GCond::False,
            1 => kept.pop().unwrap_or(GCond::False),
            _ => GCond::Or(kept),
        }
    }

    /// Every atom the condition reads.
    pub fn atoms(&self, out: &mut Vec<AtomId>) {
        match self {
            GCond::True | GCond::False => {}
            GCond::Atom(a) | GCond::NotAtom(a) => out.push(*a),
            GCond::And(parts) | GCond::Or(parts) => parts.iter().for_each(|p| p.atoms(out)),
        }
    }
}

/// A conditional effect of a ground action: its condition is read in the state before.
#[derive(Debug, Clone)]
pub struct GroundEffect {
    pub condition: GCond,
    pub add: Vec<AtomId>,
    pub del: Vec<AtomId>,
}

#[derive(Debug, Clone)]
pub struct GroundAction {
    pub schema: usize,
    pub args: Vec<ObjId>,
    /// Atoms that must hold; `condition` is the rest of the precondition.
    pub pre: Vec<AtomId>,
    pub condition: GCond,
    pub add: Vec<AtomId>,
    pub del: Vec<AtomId>,
    pub effects: Vec<GroundEffect>,
    /// What the action costs: what it adds to `total-cost` when the problem says
    /// `(:metric minimize (total-cost))`, else 1 (as Fast Downward counts).
    pub cost: u64,
}

impl GroundAction {
    pub fn applicable(&self, state: &State) -> bool {
        self.pre.iter().all(|&a| state.contains(a)) && self.condition.holds(state)
    }

    /// Applies the action's effects (not the derived predicates: [`Task::successor`](super::task::Task::successor) does both):
    /// all deletes first, then all adds (so an atom both deleted and added stays true); effect
    /// conditions are read in `state`.
    pub fn apply(&self, state: &State) -> State {
        let mut next = state.clone();
        let fired: Vec<&GroundEffect> = self.effects.iter().filter(|e| e.condition.holds(state)).collect();
        for &d in self.del.iter().chain(fired.iter().flat_map(|e| &e.del)) {
            next.remove(d);
        }
        for &a in self.add.iter().chain(fired.iter().flat_map(|e| &e.add)) {
            next.insert(a);
        }
        next
    }

    /// Every atom the action may add, conditional effects included.
    pub fn all_adds(&self) -> impl Iterator<Item = AtomId> + '_ {
        self.add.iter().chain(self.effects.iter().flat_map(|e| &e.add)).copied()
    }

    pub fn has_repeated_args(&self) -> bool {
        self.args.iter().enumerate().any(|(i, a)| self.args[..i].contains(a))
    }
}

/// Refuses tasks whose grounding would not fit in memory or time.
pub const MAX_GROUND_ACTIONS: usize = 500_000;
/// The same for the ground formulas of conditions, effects and derived predicates, counted in
/// parts (atoms and connectives).
pub const MAX_CONDITION_PARTS: usize = 5_000_000;

#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum GroundError {
    #[error("the problem has too many objects ({0}; at most 65535)")]
    TooManyObjects(usize),
    #[error("grounding produced more than {MAX_GROUND_ACTIONS} actions; the problem is too large")]
    TooManyActions,
    #[error("grounding produced more than {MAX_GROUND_ACTIONS} rules of derived predicates; the problem is too large")]
    TooManyAxioms,
    #[error("the ground conditions and effects have more than {MAX_CONDITION_PARTS} parts; the problem is too large")]
    TooLargeConditions,
    #[error("action {action} costs ({function}), which ':init' gives no value")]
    MissingCost { action: String, function: String },
    #[error("the derived predicate '{0}' depends on its own negation, which has no meaning (the rules are not stratified)")]
    NotStratified(String),
}
