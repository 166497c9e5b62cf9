//! The PDDL domain and problem model: what parsing produces and grounding reads.

use rustc_hash::FxHashSet;

/// A name with its declared type (`object` when untyped; `(either a b)` for a union).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TypedName {
    pub name: String,
    pub ty: String,
}

/// An argument of an atom inside a schema: a variable (by its index in the scope: the action's
/// parameters, then quantified variables from the outside in) or a constant.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub enum Term {
    Param(usize),
    Const(String),
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AtomPattern {
    pub predicate: String,
    pub args: Vec<Term>,
}

/// A first-order condition (precondition, effect condition, goal, derived-predicate body).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Condition {
    Atom(AtomPattern),
    Not(Box<Condition>),
    And(Vec<Condition>),
    Or(Vec<Condition>),
    Equal(Term, Term),
    /// The variables are pushed onto the scope in order, so the first gets the index just
    /// after the variables already in scope.
    Forall(Vec<TypedName>, Box<Condition>),
    Exists(Vec<TypedName>, Box<Condition>),
}

/// Effects that apply only for some bindings of extra variables (`forall`) or in some states
/// (`when`); the condition is read in the state before the action.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ConditionalEffect {
    /// Variables beyond the action's parameters, outermost first.
    pub vars: Vec<TypedName>,
    /// A conjunction; empty means always.
    pub condition: Vec<Condition>,
    pub add: Vec<AtomPattern>,
    pub delete: Vec<AtomPattern>,
}

/// What one `(increase (total-cost) ...)` adds.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum CostTerm {
    Number(u64),
    /// A function whose values the problem's `:init` gives.
    Function(String, Vec<Term>),
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ActionSchema {
    pub name: String,
    pub params: Vec<TypedName>,
    /// The positive atoms of the precondition's top-level conjunction (over basic predicates):
    /// what grounding matches against reachable atoms.
    pub precondition: Vec<AtomPattern>,
    /// The precondition's other conjuncts: negations, equalities, disjunctions, quantifiers and
    /// derived atoms.
    pub condition: Vec<Condition>,
    /// Unconditional effects.
    pub add: Vec<AtomPattern>,
    pub delete: Vec<AtomPattern>,
    pub conditional: Vec<ConditionalEffect>,
    /// The terms the action adds to `total-cost`; empty costs 0 in a domain with action costs.
    pub cost: Vec<CostTerm>,
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PredicateDecl {
    pub name: String,
    pub params: Vec<TypedName>,
}

/// `(:derived (p ?x) BODY)`: `p(x)` holds in a state exactly when BODY does (least fixpoint).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DerivedRule {
    pub predicate: String,
    pub params: Vec<TypedName>,
    pub body: Condition,
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Domain {
    pub name: String,
    /// Each declared type with its parent type.
    pub types: Vec<TypedName>,
    pub constants: Vec<TypedName>,
    pub predicates: Vec<PredicateDecl>,
    /// Numeric functions (`total-cost` and the static ones action costs read).
    pub functions: Vec<PredicateDecl>,
    pub derived: Vec<DerivedRule>,
    pub actions: Vec<ActionSchema>,
    /// Whether some action increases `total-cost`: plans then have a cost besides a length.
    pub has_costs: bool,
}

/// A ground atom written with object names.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct GroundAtom {
    pub predicate: String,
    pub args: Vec<String>,
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Problem {
    pub name: String,
    pub domain: String,
    pub objects: Vec<TypedName>,
    pub init: Vec<GroundAtom>,
    /// The positive atoms of the goal's top-level conjunction.
    pub goal: Vec<GroundAtom>,
    /// The goal's other conjuncts (constants only).
    pub goal_conditions: Vec<Condition>,
    /// `(= (f a b) 3)` in `:init`: the values action costs read.
    pub function_values: Vec<(GroundAtom, u64)>,
    /// The problem says `(:metric minimize (total-cost))`: a plan costs what its actions add to
    /// `total-cost`. Without it every action costs 1, as Fast Downward counts them.
    pub metric: bool,
}

/// The alternatives of a type: the names inside `(either ...)`, or the name itself.
pub fn type_alternatives(ty: &str) -> impl Iterator<Item = &str> {
    let inner = ty.strip_prefix("(either ").and_then(|t| t.strip_suffix(')'));
    let (whole, parts) = match inner {
        Some(parts) => (None, Some(parts.split(' '))),
        None => (Some(ty), None),
    };
    whole.into_iter().chain(parts.into_iter().flatten())
}

impl Domain {
    /// Whether `ty` is `ancestor` or one of its subtypes (for `either`, any alternative of
    /// `ty` in any alternative of `ancestor`).
    pub fn is_subtype(&self, ty: &str, ancestor: &str) -> bool {
        type_alternatives(ancestor).any(|anc| type_alternatives(ty).any(|t| self.is_simple_subtype(t, anc)))
    }

    fn is_simple_subtype(&self, ty: &str, ancestor: &str) -> bool {
        let mut current = ty;
        for _ in 0..=self.types.len() {
            if current == ancestor || ancestor == "object" {
                return true;
            }
            match self.types.iter().find(|t| t.name == current) {
                Some(t) if t.ty != current && !t.ty.starts_with('(') => current = &t.ty,
                _ => return false,
            }
        }
        false
    }

    /// Predicates that no action changes and no rule derives: their truth is fixed by `:init`.
    pub fn static_predicates(&self) -> FxHashSet<&str> {
        let changed: FxHashSet<&str> = self
            .actions
            .iter()
            .flat_map(|a| a.add.iter().chain(&a.delete).chain(a.conditional.iter().flat_map(|c| c.add.iter().chain(&c.delete))))
            .map(|p| p.predicate.as_str())
            .chain(self.derived.iter().map(|r| r.predicate.as_str()))
            .collect();
        self.predicates.iter().map(|p| p.name.as_str()).filter(|p| !changed.contains(p)).collect()
    }
}
