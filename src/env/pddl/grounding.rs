//! Grounding a problem into a [`Task`]: relaxed reachability finds its ground actions.

use rustc_hash::{FxHashMap, FxHashSet};

use super::ast::{ActionSchema, AtomPattern, Domain, Problem, Term};
use super::disjuncts::{alternatives, Literal};
use super::formulas::GroundCtx;
use super::ground::{GroundAction, GroundError, MAX_GROUND_ACTIONS};
use super::index::ActionIndex;
use super::join::{bindings, CTerm, MatchScope, MatchVariant, Reached};
use super::state::{ActionId, AtomId, ObjId, State};
use super::task::Task;

/// An action schema with names resolved to indices, for the grounding loop.
#[derive(Debug, Clone)]
struct CompiledSchema {
    pre: Vec<(u16, Vec<CTerm>)>,
    add: Vec<(u16, Vec<CTerm>)>,
    del: Vec<(u16, Vec<CTerm>)>,
    /// What matching joins: the top-level atoms with those of one alternative of the
    /// precondition's disjunctions each (one variant when it has none).
    variants: Vec<MatchVariant>,
}

impl Task {
    pub fn new(domain: Domain, problem: Problem) -> Result<Task, GroundError> {
        if problem.objects.len() > ObjId::MAX as usize {
            return Err(GroundError::TooManyObjects(problem.objects.len()));
        }
        let objects: Vec<String> = problem.objects.iter().map(|o| o.name.clone()).collect();
        let object_types = problem.objects.iter().map(|o| o.ty.clone()).collect();
        let object_index = objects.iter().enumerate().map(|(i, o)| (o.clone(), i as ObjId)).collect();
        let predicate_index = domain.predicates.iter().enumerate().map(|(i, p)| (p.name.clone(), i as u16)).collect();
        let mut task = Task {
            actions_of_schema: vec![Vec::new(); domain.actions.len()],
            domain,
            problem,
            objects,
            object_types,
            object_index,
            predicate_index,
            atoms: Vec::new(),
            atom_index: FxHashMap::default(),
            actions: Vec::new(),
            action_index: ActionIndex::default(),
            init: State::empty(0),
            goal: Vec::new(),
            goal_conditions: Vec::new(),
            axioms: Vec::new(),
            derived_atoms: Vec::new(),
            type_members: FxHashMap::default(),
        };
        let mut types: Vec<String> = task.domain.types.iter().map(|t| t.name.clone()).collect();
        types.push("object".into());
        for ty in types {
            let members = (0..task.objects.len()).map(|o| task.domain.is_subtype(&task.object_types[o], &ty)).collect();
            task.type_members.insert(ty, members);
        }
        let init: Vec<AtomId> = task.problem.init.clone().iter().map(|a| task.intern_ground(a)).collect();
        task.goal = task.problem.goal.clone().iter().map(|a| task.intern_ground(a)).collect();
        let statics = task.domain.static_predicates();
        let is_static = task.domain.predicates.iter().map(|p| statics.contains(p.name.as_str())).collect();
        let mut init_state = State::empty(task.atoms.len());
        init.iter().for_each(|&a| init_state.insert(a));
        let mut costs = FxHashMap::default();
        for (f, value) in &task.problem.function_values {
            let args = f.args.iter().filter_map(|a| task.object_id(a)).collect();
            costs.insert((f.predicate.clone(), args), *value);
        }
        let mut ctx = GroundCtx { is_static, init: init_state, parts: 0, members: FxHashMap::default(), costs };
        task.ground(&init, &mut ctx)?;
        let goal_conditions = task.problem.goal_conditions.clone();
        task.goal_conditions = goal_conditions.iter().map(|c| task.ground_condition(&mut ctx, c, &mut Vec::new(), true)).collect::<Result<_, _>>()?;
        task.ground_axioms(&mut ctx)?;
        let mut state = State::empty(task.atoms.len());
        for a in init {
            state.insert(a);
        }
        task.apply_axioms(&mut state);
        task.init = state;
        Ok(task)
    }

    fn compile(&self, schema: &ActionSchema) -> CompiledSchema {
        let allowed: Vec<Vec<bool>> = schema.params.iter().map(|p| (0..self.objects.len() as ObjId).map(|o| self.fits(o, &p.ty)).collect()).collect();
        let term = |t: &Term| match t {
            Term::Param(i) => CTerm::Param(*i),
            Term::Const(c) => CTerm::Obj(self.object_index[c]),
        };
        let atoms = |pats: &[AtomPattern]| -> Vec<(u16, Vec<CTerm>)> {
            pats.iter().map(|pat| (self.predicate_index[&pat.predicate], pat.args.iter().map(term).collect())).collect()
        };
        let pre = atoms(&schema.precondition);
        let derived: FxHashSet<&str> = self.domain.derived.iter().map(|r| r.predicate.as_str()).collect();
        let is_basic = |p: &str| self.predicate_index.contains_key(p) && !derived.contains(p);
        let variants = alternatives(&schema.condition, schema.params.len(), &is_basic).iter().filter_map(|alt| self.variant(&allowed, &pre, alt)).collect();
        CompiledSchema { pre, add: atoms(&schema.add), del: atoms(&schema.delete), variants }
    }

    /// The join of `pre` and one alternative: its atoms appended, its equalities folded into
    /// the parameters (each group of equal parameters bound once, through its first member or
    /// the constant it equals). None when the alternative cannot hold: two constants said equal,
    /// or a parameter equal to an object its type does not admit.
    fn variant(&self, allowed: &[Vec<bool>], pre: &[(u16, Vec<CTerm>)], alt: &[Literal]) -> Option<MatchVariant> {
        let n = allowed.len();
        let obj = |c: &str| self.object_index.get(c).copied();
        // Union-find over parameters; a root may carry the constant its group equals.
        let mut parent: Vec<usize> = (0..n).collect();
        let mut constant: Vec<Option<ObjId>> = vec![None; n];
        fn root(parent: &mut [usize], mut i: usize) -> usize {
            while parent[i] != i {
                parent[i] = parent[parent[i]];
                i = parent[i];
            }
            i
        }
        for lit in alt {
            let Literal::Equal(a, b) = lit else { continue };
            match (a, b) {
                // A constant that names no object leaves its literal out (the full condition,
                // tested afterwards, decides), never the alternative.
                (Term::Const(x), Term::Const(y)) => {
                    if let (Some(x), Some(y)) = (obj(x), obj(y)) {
                        if x != y {
                            return None;
                        }
                    }
                }
                (Term::Param(i), Term::Const(c)) | (Term::Const(c), Term::Param(i)) => {
                    let r = root(&mut parent, *i);
                    let Some(c) = obj(c) else { continue };
                    if constant[r].is_some_and(|k| k != c) {
                        return None;
                    }
                    constant[r] = Some(c);
                }
                (Term::Param(i), Term::Param(j)) => {
                    let (ri, rj) = (root(&mut parent, *i), root(&mut parent, *j));
                    if ri == rj {
                        continue;
                    }
                    let (keep, gone) = if ri < rj { (ri, rj) } else { (rj, ri) };
                    match (constant[keep], constant[gone]) {
                        (Some(x), Some(y)) if x != y => return None,
                        (None, Some(y)) => constant[keep] = Some(y),
                        _ => {}
                    }
                    parent[gone] = keep;
                }
            }
        }
        let mut variant_allowed = allowed.to_vec();
        let mut alias = vec![None; n];
        for i in 0..n {
            let r = root(&mut parent, i);
            if let Some(c) = constant[r] {
                if !allowed[i][c as usize] {
                    return None;
                }
                alias[i] = Some(CTerm::Obj(c));
            } else if r != i {
                for (o, ok) in allowed[i].iter().enumerate() {
                    variant_allowed[r][o] &= *ok;
                }
                alias[i] = Some(CTerm::Param(r));
            }
        }
        let resolve = |t: &CTerm| match *t {
            CTerm::Param(p) => alias[p].unwrap_or(CTerm::Param(p)),
            obj => obj,
        };
        let extra = alt.iter().filter_map(|lit| match lit {
            Literal::Atom(pat) => Some((pat.predicate.as_str(), &pat.args)),
            Literal::Equal(..) => None,
        });
        let mut joined: Vec<(u16, Vec<CTerm>)> = pre.iter().map(|(p, terms)| (*p, terms.iter().map(resolve).collect())).collect();
        for (pred, args) in extra {
            let terms = args
                .iter()
                .map(|t| match t {
                    Term::Param(i) => Some(resolve(&CTerm::Param(*i))),
                    Term::Const(c) => obj(c).map(CTerm::Obj),
                })
                .collect::<Option<Vec<CTerm>>>();
            if let Some(terms) = terms {
                joined.push((self.predicate_index[pred], terms));
            }
        }
        Some(MatchVariant { allowed: variant_allowed, pre: joined, alias })
    }

    /// Relaxed reachability, semi-naive: each round matches every schema's preconditions
    /// against the reachable atoms, keeping only bindings that use at least one atom reached in
    /// the previous round, until no new ground action appears.
    fn ground(&mut self, init: &[AtomId], ctx: &mut GroundCtx) -> Result<(), GroundError> {
        let schemas = self.domain.actions.clone();
        let mut rejected: FxHashSet<(usize, Vec<ObjId>)> = FxHashSet::default();
        let npred = self.domain.predicates.len();
        let mut reached_atoms = Reached::new(npred);
        let mut reached = State::empty(self.atoms.len());
        for &a in init {
            if !reached.contains(a) {
                reached.insert(a);
                let (pred, args) = &self.atoms[a as usize];
                reached_atoms.push(a, *pred, args);
            }
        }
        let compiled: Vec<CompiledSchema> = self.domain.actions.iter().map(|s| self.compile(s)).collect();
        let mut delta_start = vec![0usize; npred];
        let mut first_round = true;
        loop {
            let mut new_actions: Vec<(usize, Vec<ObjId>)> = Vec::new();
            let mut seen = rustc_hash::FxHashSet::default();
            for (si, compiled_schema) in compiled.iter().enumerate() {
                let mut found = Vec::new();
                for schema in &compiled_schema.variants {
                    if schema.pre.is_empty() && !first_round {
                        continue;
                    }
                    let scope = |delta_pos| MatchScope {
                        schema,
                        reached: &reached_atoms,
                        delta_start: &delta_start,
                        delta_pos,
                        atoms: &self.atoms,
                        is_static: &ctx.is_static,
                    };
                    if first_round {
                        found.extend(bindings(&scope(None)));
                    } else {
                        // Each new binding uses a new atom at some first position j: atoms before
                        // j are old, the one at j is new, those after j may be either.
                        for j in 0..schema.pre.len() {
                            found.extend(bindings(&scope(Some(j))));
                        }
                    }
                }
                if found.len() > MAX_GROUND_ACTIONS {
                    return Err(GroundError::TooManyActions);
                }
                for args in found {
                    if self.action_index.get(si, &args).is_none() && !rejected.contains(&(si, args.clone())) && seen.insert((si, args.clone())) {
                        new_actions.push((si, args));
                    }
                }
            }
            if new_actions.is_empty() {
                return Ok(());
            }
            first_round = false;
            delta_start = reached_atoms.by_pred.iter().map(Vec::len).collect();
            for (si, args) in new_actions {
                if self.actions.len() >= MAX_GROUND_ACTIONS {
                    return Err(GroundError::TooManyActions);
                }
                let Some((condition, effects, cost)) = self.ground_extras(ctx, &schemas[si], &args)? else {
                    rejected.insert((si, args));
                    continue;
                };
                let schema = &compiled[si];
                let ground = |pats: &[(u16, Vec<CTerm>)], task: &mut Task| -> Vec<AtomId> {
                    pats.iter()
                        .map(|(pred, terms)| {
                            let a = terms
                                .iter()
                                .map(|t| match *t {
                                    CTerm::Param(i) => args[i],
                                    CTerm::Obj(o) => o,
                                })
                                .collect();
                            task.intern(*pred, a)
                        })
                        .collect()
                };
                let pre = ground(&schema.pre, self);
                let add = ground(&schema.add, self);
                let del = ground(&schema.del, self);
                for a in add.iter().chain(effects.iter().flat_map(|e| &e.add)).copied() {
                    if !reached.contains(a) {
                        reached.insert(a);
                        let (pred, args) = &self.atoms[a as usize];
                        reached_atoms.push(a, *pred, args);
                    }
                }
                let id = self.actions.len() as ActionId;
                self.action_index.insert(si, &args, id);
                self.actions_of_schema[si].push(id);
                self.actions.push(GroundAction { schema: si, args, pre, condition, add, del, effects, cost });
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::pddl::ground::GCond;

    fn blocks() -> Task {
        let d = Domain::parse(
            "(define (domain b)
              (:predicates (on ?x ?y) (ontable ?x) (clear ?x) (arm-empty) (holding ?x))
              (:action pickup :parameters (?x) :precondition (and (clear ?x) (ontable ?x) (arm-empty))
                :effect (and (holding ?x) (not (clear ?x)) (not (ontable ?x)) (not (arm-empty))))
              (:action stack :parameters (?x ?y) :precondition (and (holding ?x) (clear ?y))
                :effect (and (on ?x ?y) (clear ?x) (arm-empty) (not (holding ?x)) (not (clear ?y)))))",
        )
        .unwrap();
        let p = Problem::parse(
            "(define (problem p) (:domain b) (:objects a b)
              (:init (ontable a) (ontable b) (clear a) (clear b) (arm-empty)) (:goal (on a b)))",
            &d,
        )
        .unwrap();
        Task::new(d, p).unwrap()
    }

    #[test]
    fn grounds_reachable_actions_including_repeated_objects() {
        let t = blocks();
        // pickup a, pickup b, stack with any held block on any clear block (a a included).
        assert_eq!(t.actions_of_schema[0].len(), 2);
        assert_eq!(t.actions_of_schema[1].len(), 4);
        let applicable: Vec<_> = t.applicable(&t.init).collect();
        assert_eq!(applicable.len(), 2);
    }

    #[test]
    fn deletes_before_adds() {
        let t = blocks();
        let a = t.object_id("a").unwrap();
        let pick = &t.actions[t.action_id(0, &[a]).unwrap() as usize];
        let s1 = pick.apply(&t.init);
        let stack_aa = &t.actions[t.action_id(1, &[a, a]).unwrap() as usize];
        assert!(!stack_aa.applicable(&s1), "a is not clear while held");
        let b = t.object_id("b").unwrap();
        let stack = &t.actions[t.action_id(1, &[a, b]).unwrap() as usize];
        let s2 = stack.apply(&s1);
        assert!(t.is_goal(&s2));
        assert_eq!(s2.len(), 4);
    }

    fn task(domain: &str, problem: &str) -> Task {
        let d = Domain::parse(domain).unwrap();
        let p = Problem::parse(problem, &d).unwrap();
        Task::new(d, p).unwrap()
    }

    #[test]
    fn static_conditions_decide_grounding_and_fluent_ones_wait_for_the_state() {
        let t = task(
            "(define (domain g) (:predicates (link ?x ?y) (at ?x) (busy ?x))
               (:action go :parameters (?x ?y) :precondition (and (at ?x) (not (= ?x ?y)) (or (link ?x ?y) (link ?y ?x)) (not (busy ?y)))
                 :effect (and (at ?y) (not (at ?x)) (busy ?x))))",
            "(define (problem p) (:domain g) (:objects a b c) (:init (at a) (link a b) (link c b)) (:goal (at c)))",
        );
        // Equality and the static links leave a-b, b-a, b-c and c-b; busy stays a condition.
        let mut pairs: Vec<(String, String)> =
            t.actions.iter().map(|a| (t.objects[a.args[0] as usize].clone(), t.objects[a.args[1] as usize].clone())).collect();
        pairs.sort();
        assert_eq!(pairs, [("a", "b"), ("b", "a"), ("b", "c"), ("c", "b")].map(|(x, y)| (x.to_string(), y.to_string())));
        assert!(t.actions.iter().all(|a| matches!(a.condition, GCond::NotAtom(_))));
        let ab = &t.actions[t.action_id(0, &[0, 1]).unwrap() as usize];
        let s1 = t.successor(ab, &t.init);
        let ba = &t.actions[t.action_id(0, &[1, 0]).unwrap() as usize];
        assert!(!ba.applicable(&s1), "a is busy now");
    }

    #[test]
    fn conditional_effects_read_the_state_before_the_action() {
        let t = task(
            "(define (domain c) (:predicates (on ?x) (lit ?x) (switch))
               (:action flip :parameters () :precondition (and)
                 :effect (and (switch) (forall (?x) (when (on ?x) (and (lit ?x) (not (on ?x))))) (when (switch) (not (switch))))))",
            "(define (problem p) (:domain c) (:objects a b) (:init (on a)) (:goal (lit a)))",
        );
        let flip = &t.actions[0];
        // (when (on b) ...) is kept: on is fluent (flip deletes it); nothing is known statically.
        assert_eq!(flip.effects.len(), 3);
        let s1 = t.successor(flip, &t.init);
        assert!(t.is_goal(&s1));
        let names = |s: &State| {
            let mut v: Vec<String> = s.iter().map(|a| format!("{:?}", t.atom_to_ground(a))).collect();
            v.sort();
            v
        };
        // (switch) was false before, so the delete did not fire: the add wins.
        assert!(names(&s1).iter().any(|n| n.contains("switch")), "{:?}", names(&s1));
        let s2 = t.successor(flip, &s1);
        assert!(names(&s2).iter().any(|n| n.contains("switch")), "deletes before adds: the add wins again");
    }

    #[test]
    fn derived_predicates_follow_their_strata() {
        let t = task(
            "(define (domain r) (:predicates (edge ?x ?y) (at ?x) (reach ?x) (unreached ?x))
               (:derived (reach ?x) (or (at ?x) (exists (?y) (and (reach ?y) (edge ?y ?x)))))
               (:derived (unreached ?x) (not (reach ?x)))
               (:action cut :parameters (?x ?y) :precondition (edge ?x ?y) :effect (not (edge ?x ?y))))",
            "(define (problem p) (:domain r) (:objects a b c d) (:init (at a) (edge a b) (edge b c)) (:goal (unreached c)))",
        );
        assert_eq!(t.axioms.len(), 2, "unreached reads reach negatively, so it comes later");
        assert!(!t.is_goal(&t.init), "c is reachable through b");
        let cut = &t.actions[t.action_id(0, &[1, 2]).unwrap() as usize];
        assert!(t.is_goal(&t.successor(cut, &t.init)));
        let e = Task::new(
            Domain::parse("(define (domain n) (:predicates (p) (q)) (:derived (p) (not (p))) (:action a :effect (q)))").unwrap(),
            Problem::parse(
                "(define (problem x) (:domain n) (:init) (:goal (q)))",
                &Domain::parse("(define (domain n) (:predicates (p) (q)) (:derived (p) (not (p))) (:action a :effect (q)))").unwrap(),
            )
            .unwrap(),
        )
        .unwrap_err();
        assert!(e.to_string().contains("not stratified"), "{e}");
    }

    #[test]
    fn a_disjunctions_equalities_and_facts_bound_the_bindings_grounding_tries() {
        // Four parameters over 40 objects: 2,560,000 bindings if the disjunction were tested
        // after the (empty) top-level atoms; through its disjuncts, only the `link` facts'.
        let objects: Vec<String> = (0..40).map(|i| format!("o{i}")).collect();
        let t = task(
            "(define (domain d) (:constants k) (:predicates (link ?x ?y) (mark ?x) (done ?x ?y))
               (:action go :parameters (?a ?b ?c ?d)
                 :precondition (or (and (= ?a ?b) (= ?c ?d) (link ?a ?c)) (and (= ?a k) (= ?b ?c) (= ?d ?c) (mark ?b)))
                 :effect (done ?a ?d)))",
            &format!("(define (problem p) (:domain d) (:objects {}) (:init (link o1 o2) (link o3 o3) (mark o5)) (:goal (done o1 o2)))", objects.join(" ")),
        );
        let mut calls: Vec<String> = t.actions.iter().map(|a| a.args.iter().map(|&o| t.objects[o as usize].as_str()).collect::<Vec<_>>().join(" ")).collect();
        calls.sort();
        assert_eq!(calls, ["k o5 o5 o5", "o1 o1 o2 o2", "o3 o3 o3 o3"]);
        assert!(t.actions.iter().all(|a| a.condition == GCond::True), "static facts and equalities decide each");
    }

    #[test]
    fn actions_keep_the_order_of_the_written_order_walk_whatever_order_the_join_binds_in() {
        // The join binds `link` first (three atoms against four), which meets the links in
        // the order `:init` lists them; the actions keep the order of the walk over the atoms
        // as written (`at ?a`, then `at ?b`, then `link`), so their ids do not change.
        let t = task(
            "(define (domain o) (:predicates (at ?x) (link ?x ?y ?z) (done ?x))
               (:action go :parameters (?a ?b ?c) :precondition (and (at ?a) (at ?b) (link ?a ?b ?c)) :effect (done ?a)))",
            "(define (problem p) (:domain o) (:objects o0 o1 o2 o3)
               (:init (at o0) (at o1) (at o2) (at o3) (link o2 o1 o0) (link o0 o3 o1) (link o1 o0 o2)) (:goal (done o0)))",
        );
        let calls: Vec<String> = t.actions.iter().map(|a| a.args.iter().map(|&o| t.objects[o as usize].as_str()).collect::<Vec<_>>().join(" ")).collect();
        assert_eq!(calls, ["o0 o3 o1", "o1 o0 o2", "o2 o1 o0"]);
    }

    const COST_DOMAIN: &str = "(define (domain c) (:predicates (at ?x) (road ?x ?y)) (:functions (total-cost) (len ?x ?y))
               (:action go :parameters (?x ?y) :precondition (and (at ?x) (road ?x ?y)) :effect (and (at ?y) (increase (total-cost) (len ?x ?y))))
               (:action wait :parameters (?x) :precondition (at ?x) :effect (and (at ?x))))";

    #[test]
    fn action_costs_are_ground_per_action_when_the_metric_asks_for_them() {
        let problem =
            "(define (problem p) (:domain c) (:objects a b c) (:init (at a) (road a b) (road b c) (= (len a b) 3) (= (len b c) 4)) (:goal (at c)) METRIC)";
        let t = task(COST_DOMAIN, &problem.replace("METRIC", "(:metric minimize (total-cost))"));
        let costs = |t: &Task, schema: &str| {
            let mut c: Vec<u64> = t.actions.iter().filter(|a| t.domain.actions[a.schema].name == schema).map(|a| a.cost).collect();
            c.sort();
            c
        };
        assert_eq!(costs(&t, "go"), [3, 4]);
        assert_eq!(costs(&t, "wait"), [0, 0, 0], "an action that adds nothing to total-cost costs 0");
        // Without the metric Fast Downward charges 1 per action and reads no function value.
        let t = task(COST_DOMAIN, &problem.replace("METRIC", ""));
        assert!(t.actions.iter().all(|a| a.cost == 1), "{:?}", t.actions.iter().map(|a| a.cost).collect::<Vec<_>>());
        let t = task(COST_DOMAIN, "(define (problem p) (:domain c) (:objects a b c) (:init (at a) (road a b)) (:goal (at b)))");
        assert!(t.actions.iter().all(|a| a.cost == 1));
        let d = Domain::parse(COST_DOMAIN).unwrap();
        let missing =
            Problem::parse("(define (problem p) (:domain c) (:objects a b) (:init (at a) (road a b)) (:goal (at b)) (:metric minimize (total-cost)))", &d)
                .unwrap();
        assert!(Task::new(d, missing).unwrap_err().to_string().contains("':init' gives no value"));
        let unit = blocks();
        assert!(unit.actions.iter().all(|a| a.cost == 1), "a domain without costs counts steps");
    }

    #[test]
    fn a_metric_other_than_total_cost_is_refused_as_planners_refuse_it() {
        let d = Domain::parse(COST_DOMAIN).unwrap();
        for metric in ["(:metric maximize (total-cost))", "(:metric minimize (total-time))", "(:metric minimize (+ (total-cost) 1))"] {
            let e = Problem::parse(&format!("(define (problem p) (:domain c) (:objects a) (:init (at a)) (:goal (at a)) {metric})"), &d).unwrap_err();
            assert!(e.to_string().contains("metrics other than '(:metric minimize (total-cost))'"), "{metric}: {e}");
        }
    }
}
