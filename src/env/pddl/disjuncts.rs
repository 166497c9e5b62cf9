//! What a precondition's disjunctions tell grounding before any state is read: the alternatives
//! of its disjunctive normal form (as Fast Downward's translator splits an action per disjunct),
//! each a set of positive atoms and equalities that every binding meeting that disjunct meets.
//! Grounding joins each alternative's atoms instead of enumerating every binding of the
//! top-level atoms and testing the disjunction afterwards, which on folding (IPC 2023) meant
//! millions of bindings that the disjunction then refused.

use super::ast::{AtomPattern, Condition, Term};

/// A literal every binding of one alternative meets.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(super) enum Literal {
    /// A positive atom over a basic predicate (relaxed reachability must reach it).
    Atom(AtomPattern),
    Equal(Term, Term),
}

/// A conjunction of literals; empty means "no constraint known".
pub(super) type Alternative = Vec<Literal>;

/// More alternatives than this are not worth their joins: the part that would multiply past it
/// is read as unconstrained, which is sound (it only lets more bindings through to the full
/// condition, which decides).
const MAX_ALTERNATIVES: usize = 16;

/// The alternatives of the conjunction `conds` over an action's `params` parameters: for every
/// binding and state in which the conjunction holds, the binding meets every literal of at
/// least one alternative in that state. Over-approximate by design: negations, quantified
/// variables and derived atoms give no literal. One empty alternative means no constraint.
pub(super) fn alternatives(conds: &[Condition], params: usize, is_basic: &dyn Fn(&str) -> bool) -> Vec<Alternative> {
    let scope = Scope { params, is_basic };
    conds.iter().fold(vec![Vec::new()], |acc, c| product(acc, scope.of(c, true)))
}

struct Scope<'a> {
    params: usize,
    is_basic: &'a dyn Fn(&str) -> bool,
}

impl Scope<'_> {
    fn in_scope(&self, term: &Term) -> bool {
        !matches!(term, Term::Param(i) if *i >= self.params)
    }

    /// The alternatives of `cond` read with sign `positive`.
    fn of(&self, cond: &Condition, positive: bool) -> Vec<Alternative> {
        let unconstrained = || vec![Vec::new()];
        match cond {
            Condition::Atom(p) if positive && (self.is_basic)(&p.predicate) && p.args.iter().all(|t| self.in_scope(t)) => {
                vec![vec![Literal::Atom(p.clone())]]
            }
            Condition::Equal(a, b) if positive && self.in_scope(a) && self.in_scope(b) => vec![vec![Literal::Equal(a.clone(), b.clone())]],
            Condition::Atom(_) | Condition::Equal(..) | Condition::Forall(..) | Condition::Exists(..) => unconstrained(),
            Condition::Not(inner) => self.of(inner, !positive),
            Condition::And(parts) | Condition::Or(parts) => {
                let conjunction = matches!(cond, Condition::And(_)) == positive;
                let each = parts.iter().map(|p| self.of(p, positive));
                if conjunction {
                    each.fold(vec![Vec::new()], product)
                } else {
                    let mut all = Vec::new();
                    for alts in each {
                        if alts.iter().any(Vec::is_empty) {
                            return unconstrained();
                        }
                        all.extend(alts);
                        if all.len() > MAX_ALTERNATIVES {
                            return unconstrained();
                        }
                    }
                    if all.is_empty() {
                        // An empty disjunction is false: no binding meets it.
                        return Vec::new();
                    }
                    all
                }
            }
        }
    }
}

/// Both conjuncts' alternatives, pairwise joined; past the bound, the side with fewer
/// alternatives alone (dropping the other's constraints keeps every binding).
fn product(a: Vec<Alternative>, b: Vec<Alternative>) -> Vec<Alternative> {
    if a.len() * b.len() > MAX_ALTERNATIVES {
        return if a.len() <= b.len() { a } else { b };
    }
    let mut out = Vec::with_capacity(a.len() * b.len());
    for x in &a {
        for y in &b {
            out.push(x.iter().chain(y).cloned().collect());
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn atom(p: &str, args: &[usize]) -> Condition {
        Condition::Atom(AtomPattern { predicate: p.into(), args: args.iter().map(|&i| Term::Param(i)).collect() })
    }

    fn basic(p: &str) -> bool {
        p != "derived"
    }

    #[test]
    fn a_disjunction_of_conjunctions_gives_one_alternative_per_disjunct() {
        let up = Condition::And(vec![Condition::Equal(Term::Param(0), Term::Const("up".into())), atom("inc", &[1, 2])]);
        let down = Condition::And(vec![Condition::Equal(Term::Param(0), Term::Const("down".into())), atom("inc", &[2, 1])]);
        let alts = alternatives(&[Condition::Or(vec![up, down]), Condition::Not(Box::new(atom("busy", &[1])))], 3, &basic);
        assert_eq!(alts.len(), 2, "{alts:?}");
        assert_eq!(alts[0][0], Literal::Equal(Term::Param(0), Term::Const("up".into())));
        assert_eq!(alts[1][1], Literal::Atom(AtomPattern { predicate: "inc".into(), args: vec![Term::Param(2), Term::Param(1)] }));
        assert!(alts.iter().all(|a| a.len() == 2), "the negation adds nothing: {alts:?}");
    }

    #[test]
    fn what_says_nothing_before_a_state_leaves_a_disjunction_unconstrained() {
        // One disjunct is a negation: a binding may meet the disjunction through it alone.
        let alts = alternatives(&[Condition::Or(vec![atom("p", &[0]), Condition::Not(Box::new(atom("q", &[0])))])], 1, &basic);
        assert_eq!(alts, vec![Vec::new()]);
        // A derived atom, and an atom over a quantified variable, give no literal either.
        assert_eq!(alternatives(&[Condition::Or(vec![atom("p", &[0]), atom("derived", &[0])])], 1, &basic), vec![Vec::new()]);
        let exists = Condition::Exists(vec![], Box::new(atom("p", &[1])));
        assert_eq!(alternatives(&[exists], 1, &basic), vec![Vec::new()]);
        assert_eq!(alternatives(&[atom("p", &[1])], 1, &basic), vec![Vec::new()]);
    }

    #[test]
    fn a_negated_conjunction_is_a_disjunction_of_negations_and_an_empty_one_is_false() {
        let not_both = Condition::Not(Box::new(Condition::And(vec![Condition::Not(Box::new(atom("p", &[0]))), Condition::Not(Box::new(atom("q", &[0])))])));
        let alts = alternatives(&[not_both], 1, &basic);
        assert_eq!(alts.len(), 2, "not (not p and not q) is p or q: {alts:?}");
        assert!(alternatives(&[Condition::Or(vec![])], 1, &basic).is_empty(), "(or) holds for no binding");
    }

    #[test]
    fn too_many_alternatives_keep_the_smaller_side() {
        let wide = |p: &str| Condition::Or((0..5).map(|i| atom(p, &[i])).collect());
        let alts = alternatives(&[wide("p"), wide("q")], 5, &basic);
        assert_eq!(alts.len(), 5, "25 joins would pass the bound; one side's five stay");
    }
}
