//! PDDL domain and problem definitions for the classical subset planners accept: STRIPS with
//! types (`either` included), constants, negative and disjunctive conditions, equality,
//! quantifiers, conditional effects, action costs (`total-cost`) and derived predicates. They
//! are read from the s-expression tree with every error located by line and column; what a
//! classical planner would refuse too (durations, numeric fluents) is "unsupported", not
//! "malformed".
//!
//! The model they are read into lives in model.rs and the readers of their expressions in
//! expr.rs; this file holds the entry points, [`Domain::parse`] and [`Problem::parse`].

use rustc_hash::FxHashSet;

use super::expr::{check_type_known, conjuncts, err, expect_atom, expect_list, expect_name, function_list, header, typed_list, unsupported, Names, Scope};
use super::sexpr::{parse_one, PddlError, Pos, Sexpr};

pub use super::model::{
    type_alternatives, ActionSchema, AtomPattern, Condition, ConditionalEffect, CostTerm, DerivedRule, Domain, GroundAtom, PredicateDecl, Problem, Term,
    TypedName,
};

fn parse_action(items: &[Sexpr], pos: Pos, names: &Names) -> Result<ActionSchema, PddlError> {
    let name = expect_name(items.get(1).ok_or_else(|| err(pos, "expected an action name"))?, "an action name")?;
    let mut params = Vec::new();
    let mut pre_expr = None;
    let mut eff_expr = None;
    let mut i = 2;
    while i < items.len() {
        let key = expect_atom(&items[i], "':parameters', ':precondition' or ':effect'")?;
        let value = items.get(i + 1).ok_or_else(|| err(items[i].pos(), format!("'{key}' has no value")))?;
        match key {
            ":parameters" => params = typed_list(expect_list(value, "the parameters")?, true)?,
            ":precondition" => pre_expr = Some(value),
            ":effect" => eff_expr = Some(value),
            other => return Err(err(items[i].pos(), format!("unknown action section '{other}'"))),
        }
        i += 2;
    }
    for (k, p) in params.iter().enumerate() {
        if params[..k].iter().any(|q| q.name == p.name) {
            return Err(err(pos, format!("action '{name}' declares parameter '{}' twice", p.name)));
        }
    }
    let mut scope = Scope { names, vars: params.clone() };
    let mut precondition = Vec::new();
    let mut condition = Vec::new();
    if let Some(e) = pre_expr {
        for c in conjuncts(e)? {
            match scope.condition(c)? {
                Condition::Atom(a) if !names.derived.contains(&a.predicate) => precondition.push(a),
                Condition::And(parts) if parts.is_empty() => {}
                other => condition.push(other),
            }
        }
    }
    let Some(e) = eff_expr else {
        return Err(err(pos, format!("action '{name}' has no ':effect'")));
    };
    let mut plain = ConditionalEffect { vars: vec![], condition: vec![], add: vec![], delete: vec![] };
    let mut conditional = Vec::new();
    let mut cost = Vec::new();
    scope.effect(e, &mut plain, &mut cost, &mut conditional)?;
    Ok(ActionSchema { name, params, precondition, condition, add: plain.add, delete: plain.delete, conditional, cost })
}

/// The sections that no classical planner reads, with the feature each stands for.
fn unsupported_section(key: &str) -> Option<&'static str> {
    Some(match key {
        ":durative-action" => "durative actions",
        ":constraints" => "constraints",
        ":process" | ":event" => "processes and events",
        _ => return None,
    })
}

impl Domain {
    pub fn parse(src: &str) -> Result<Domain, PddlError> {
        let root = parse_one(src)?;
        let (name, sections) = header(&root, "domain")?;
        let mut domain =
            Domain { name, types: vec![], constants: vec![], predicates: vec![], functions: vec![], derived: vec![], actions: vec![], has_costs: false };
        // Actions may refer to constants declared in a later section (tyreworld puts its constants
        // after the predicates), so declarations are read first, rules and actions afterwards.
        let mut actions = Vec::new();
        let mut derived = Vec::new();
        for section in sections {
            let items = expect_list(section, "a domain section")?;
            let key = items.first().map(|k| expect_atom(k, "a section keyword")).transpose()?.unwrap_or("");
            match key {
                ":requirements" => {}
                ":types" => {
                    for t in typed_list(&items[1..], false)? {
                        // A type declared twice (some IPC files do) keeps the parent it was
                        // given, whichever declaration gave one.
                        match domain.types.iter_mut().find(|u| u.name == t.name) {
                            Some(existing) if existing.ty == "object" => existing.ty = t.ty,
                            Some(_) => {}
                            None => domain.types.push(t),
                        }
                    }
                }
                ":constants" => domain.constants.extend(typed_list(&items[1..], false)?),
                ":predicates" => {
                    for p in &items[1..] {
                        let pitems = expect_list(p, "a predicate declaration")?;
                        let pname = expect_name(pitems.first().ok_or_else(|| err(p.pos(), "empty predicate declaration"))?, "a predicate name")?;
                        let params = typed_list(&pitems[1..], true)?;
                        match domain.predicates.iter().find(|q| q.name == pname) {
                            Some(q) if q.params.len() == params.len() => {}
                            Some(_) => return Err(err(p.pos(), format!("predicate '{pname}' is declared twice with different arities"))),
                            None => domain.predicates.push(PredicateDecl { name: pname, params }),
                        }
                    }
                }
                ":functions" => domain.functions.extend(function_list(&items[1..])?),
                ":action" => actions.push((items, section.pos())),
                ":derived" => derived.push((items, section.pos())),
                "" => return Err(err(section.pos(), "empty section '()'")),
                other => match unsupported_section(other) {
                    Some(feature) => return Err(unsupported(section.pos(), feature)),
                    None => return Err(err(section.pos(), format!("unknown domain section '{other}'"))),
                },
            }
        }
        // A parent type that is never declared itself (`robot box - thing`) is a type of
        // objects, as planners read it.
        let parents: Vec<String> = domain.types.iter().flat_map(|t| type_alternatives(&t.ty).map(str::to_string).collect::<Vec<_>>()).collect();
        for parent in parents {
            if parent != "object" && !domain.types.iter().any(|t| t.name == parent) {
                domain.types.push(TypedName { name: parent, ty: "object".into() });
            }
        }
        for c in &domain.constants {
            check_type_known(&domain.types, &c.ty, root.pos())?;
        }
        let constants: FxHashSet<String> = domain.constants.iter().map(|c| c.name.clone()).collect();
        let is_constant = |name: &str| constants.contains(name);
        let mut derived_names = FxHashSet::default();
        for (items, pos) in &derived {
            let head = items.get(1).and_then(Sexpr::list).and_then(|h| h.first()).and_then(Sexpr::atom);
            derived_names.insert(head.ok_or_else(|| err(*pos, "expected '(:derived (PREDICATE ?x ...) FORMULA)'"))?.to_string());
        }
        let names = Names {
            predicates: &domain.predicates,
            functions: &domain.functions,
            types: &domain.types,
            derived: &derived_names,
            is_constant: &is_constant,
            constant_word: "constant",
        };
        let mut rules = Vec::new();
        for (items, pos) in derived {
            rules.push(parse_derived(items, pos, &names)?);
        }
        let mut parsed = Vec::new();
        for (items, pos) in actions {
            let action = parse_action(items, pos, &names)?;
            if parsed.iter().any(|a: &ActionSchema| a.name == action.name) {
                return Err(err(pos, format!("action '{}' is defined twice", action.name)));
            }
            for p in &action.params {
                check_type_known(&domain.types, &p.ty, pos)?;
            }
            parsed.push(action);
        }
        domain.has_costs = parsed.iter().any(|a| !a.cost.is_empty());
        domain.derived = rules;
        domain.actions = parsed;
        Ok(domain)
    }
}

fn parse_derived(items: &[Sexpr], pos: Pos, names: &Names) -> Result<DerivedRule, PddlError> {
    let [_, head, body] = items else {
        return Err(err(pos, "expected '(:derived (PREDICATE ?x ...) FORMULA)'"));
    };
    let head_items = expect_list(head, "the derived predicate")?;
    let predicate = expect_name(head_items.first().ok_or_else(|| err(head.pos(), "empty derived predicate"))?, "a predicate name")?;
    let decl = names.predicates.iter().find(|p| p.name == predicate).ok_or_else(|| err(head.pos(), format!("unknown predicate '{predicate}'")))?;
    let params = typed_list(&head_items[1..], true)?;
    if params.len() != decl.params.len() {
        return Err(err(head.pos(), format!("predicate '{predicate}' takes {} arguments, found {}", decl.params.len(), params.len())));
    }
    // A rule's head may leave out the types its declaration gives.
    let params: Vec<TypedName> =
        params.into_iter().zip(&decl.params).map(|(p, d)| if p.ty == "object" { TypedName { name: p.name, ty: d.ty.clone() } } else { p }).collect();
    for p in &params {
        check_type_known(names.types, &p.ty, pos)?;
    }
    let mut scope = Scope { names, vars: params.clone() };
    let body = scope.condition(body)?;
    Ok(DerivedRule { predicate, params, body })
}

/// Reads one `:init` fact into the problem: an atom or a function value.
fn init_fact(e: &Sexpr, names: &Names, problem: &mut Problem) -> Result<(), PddlError> {
    let items = expect_list(e, "a fact")?;
    let head = items.first().ok_or_else(|| err(e.pos(), "empty formula '()'"))?;
    let keyword = expect_atom(head, "a predicate name")?;
    match (keyword, &items[1..]) {
        ("=", [f, value]) => {
            let fitems = expect_list(f, "a function term")?;
            let fname = expect_name(fitems.first().ok_or_else(|| err(f.pos(), "empty function term"))?, "a function name")?;
            if !names.functions.iter().any(|d| d.name == fname) {
                return Err(err(f.pos(), format!("unknown function '{fname}'")));
            }
            let args = fitems[1..].iter().map(|a| ground_name(a, names)).collect::<Result<_, _>>()?;
            let text = expect_atom(value, "a number")?;
            // As Fast Downward's translator reads numbers: `2.0` is 2, a fraction is refused
            // ("Fractional numbers are not supported"), and so is a negative value here, which
            // could only be a negative action cost.
            let number: f64 = text.parse().map_err(|_| err(value.pos(), format!("the value of '{fname}' must be a number, not '{text}'")))?;
            if !number.is_finite() || number.fract() != 0.0 {
                return Err(unsupported(value.pos(), format!("fractional numbers ('{text}' for '{fname}'), as Fast Downward refuses them")));
            }
            if number < 0.0 {
                return Err(unsupported(value.pos(), format!("negative numbers ('{text}' for '{fname}'): a cost cannot be negative")));
            }
            problem.function_values.push((GroundAtom { predicate: fname, args }, number as u64));
            Ok(())
        }
        ("at", [time, _]) if time.atom().is_some_and(|t| t.parse::<f64>().is_ok()) => Err(unsupported(head.pos(), "timed initial literals")),
        ("not", _) => Ok(()), // closed world: a negative fact states what holds anyway
        _ => {
            let scope = Scope { names, vars: vec![] };
            let atom = scope.atom(e)?;
            let args = atom.args.into_iter().map(|t| match t {
                Term::Const(c) => c,
                Term::Param(_) => String::new(), // unreachable: no variables in scope
            });
            // A derived atom in `:init` (IPC blocks problems state `(clear a)` for a domain that
            // derives it) is recomputed from the rules anyway, as planners do.
            if !names.derived.contains(&atom.predicate) {
                problem.init.push(GroundAtom { predicate: atom.predicate, args: args.collect() });
            }
            Ok(())
        }
    }
}

fn ground_name(a: &Sexpr, names: &Names) -> Result<String, PddlError> {
    let text = expect_name(a, "an object name")?;
    if (names.is_constant)(&text) {
        Ok(text)
    } else {
        Err(err(a.pos(), format!("unknown object '{text}'")))
    }
}

impl Problem {
    /// Parses a problem for `domain`. The domain's constants become objects too; a problem that
    /// declares a constant again (tyreworld's tools) is accepted.
    pub fn parse(src: &str, domain: &Domain) -> Result<Problem, PddlError> {
        let root = parse_one(src)?;
        let (name, sections) = header(&root, "problem")?;
        let mut problem = Problem {
            name,
            domain: String::new(),
            objects: domain.constants.clone(),
            init: vec![],
            goal: vec![],
            goal_conditions: vec![],
            function_values: vec![],
            metric: false,
        };
        let mut init_expr = None;
        let mut goal_expr = None;
        for section in sections {
            let items = expect_list(section, "a problem section")?;
            let key = items.first().map(|k| expect_atom(k, "a section keyword")).transpose()?.unwrap_or("");
            match key {
                ":domain" => match &items[1..] {
                    [d] => {
                        let d_name = expect_name(d, "a domain name")?;
                        if d_name != domain.name {
                            return Err(err(d.pos(), format!("this problem is for domain '{d_name}', not '{}'", domain.name)));
                        }
                        problem.domain = d_name;
                    }
                    _ => return Err(err(section.pos(), "expected '(:domain NAME)'")),
                },
                ":requirements" => {}
                ":objects" => {
                    for o in typed_list(&items[1..], false)? {
                        check_type_known(&domain.types, &o.ty, section.pos())?;
                        match problem.objects.iter().find(|x| x.name == o.name) {
                            Some(existing) if existing.ty == o.ty || domain.constants.contains(existing) => {}
                            Some(_) => return Err(err(section.pos(), format!("object '{}' is declared twice", o.name))),
                            None => problem.objects.push(o),
                        }
                    }
                }
                ":init" => init_expr = Some(&items[1..]),
                ":goal" => match &items[1..] {
                    [g] => goal_expr = Some(g),
                    _ => return Err(err(section.pos(), "expected '(:goal FORMULA)'")),
                },
                // The metric decides what a plan costs; the goal test does not depend on it.
                // Fast Downward reads this one metric and refuses any other.
                ":metric" => match &items[1..] {
                    [dir, f] if dir.atom() == Some("minimize") && f.list().is_some_and(|l| matches!(l, [n] if n.atom() == Some("total-cost"))) => {
                        problem.metric = true
                    }
                    _ => {
                        return Err(unsupported(
                            section.pos(),
                            "metrics other than '(:metric minimize (total-cost))' (classical planners such as Fast Downward read only that one)",
                        ))
                    }
                },
                ":constraints" => return Err(unsupported(section.pos(), "constraints")),
                "" => return Err(err(section.pos(), "empty section '()'")),
                other => return Err(err(section.pos(), format!("unknown problem section '{other}'"))),
            }
        }
        if problem.domain.is_empty() {
            return Err(err(root.pos(), "the problem has no '(:domain NAME)'"));
        }
        let objects: FxHashSet<String> = problem.objects.iter().map(|o| o.name.clone()).collect();
        let is_object = |name: &str| objects.contains(name);
        let derived: FxHashSet<String> = domain.derived.iter().map(|r| r.predicate.clone()).collect();
        let names = Names {
            predicates: &domain.predicates,
            functions: &domain.functions,
            types: &domain.types,
            derived: &derived,
            is_constant: &is_object,
            constant_word: "object",
        };
        for a in init_expr.ok_or_else(|| err(root.pos(), "the problem has no ':init'"))? {
            init_fact(a, &names, &mut problem)?;
        }
        let mut seen = FxHashSet::default();
        problem.init.retain(|a| seen.insert(a.clone()));
        let goal = goal_expr.ok_or_else(|| err(root.pos(), "the problem has no ':goal'"))?;
        let mut scope = Scope { names: &names, vars: vec![] };
        for g in conjuncts(goal)? {
            match scope.condition(g)? {
                Condition::Atom(a) if !derived.contains(&a.predicate) => {
                    let args = a.args.into_iter().filter_map(|t| match t {
                        Term::Const(c) => Some(c),
                        Term::Param(_) => None,
                    });
                    problem.goal.push(GroundAtom { predicate: a.predicate, args: args.collect() });
                }
                other => problem.goal_conditions.push(other),
            }
        }
        Ok(problem)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const BLOCKS: &str = "(define (domain b) (:requirements :strips)
      (:predicates (on ?x ?y) (clear ?x) (arm-empty) (holding ?x))
      (:action stack :parameters (?x ?y) :precondition (and (holding ?x) (clear ?y))
        :effect (and (on ?x ?y) (arm-empty) (not (holding ?x)) (not (clear ?y)))))";

    #[test]
    fn parses_untyped_domain_and_problem() {
        let d = Domain::parse(BLOCKS).unwrap();
        assert_eq!(d.actions[0].params.len(), 2);
        assert_eq!(d.actions[0].delete.len(), 2);
        let p = Problem::parse("(define (problem p) (:domain b) (:objects b1 b2) (:init (holding b1) (clear b2)) (:goal (on b1 b2)))", &d).unwrap();
        assert_eq!(p.goal, vec![GroundAtom { predicate: "on".into(), args: vec!["b1".into(), "b2".into()] }]);
    }

    #[test]
    fn constants_after_predicates_and_grouped_types() {
        let d = Domain::parse(
            "(define (domain t) (:types tool nut - obj obj hub - object)
               (:predicates (have ?x - obj) (at ?a ?b - hub))
               (:constants wrench - tool)
               (:action take :parameters (?a ?b - hub) :precondition (at ?a ?b) :effect (have wrench)))",
        )
        .unwrap();
        assert_eq!(d.actions[0].params[0].ty, "hub");
        assert_eq!(d.actions[0].add[0].args, vec![Term::Const("wrench".into())]);
        assert!(d.is_subtype("tool", "obj"));
        assert!(!d.is_subtype("hub", "obj"));
    }

    #[test]
    fn errors_have_positions() {
        let e =
            Domain::parse("(define (domain b)\n (:predicates (on ?x))\n (:action a :parameters (?x)\n :precondition (onn ?x) :effect (on ?x)))").unwrap_err();
        assert_eq!(e.to_string(), "line 4, column 17: unknown predicate 'onn'");
        let e = Domain::parse("(define (domain b) (:predicates (p)) (:action a :effect (not (p) (p))))").unwrap_err();
        assert!(e.message.contains("exactly one"), "{e}");
        let e = Domain::parse("(define (domain b) (:predicates (p)) (:action a :precondition (not (p) (p)) :effect (p)))").unwrap_err();
        assert!(e.message.contains("exactly one formula"), "{e}");
        let d = Domain::parse(BLOCKS).unwrap();
        let e = Problem::parse("(define (problem p) (:domain b) (:objects b1) (:init (clear b9)) (:goal (clear b1)))", &d).unwrap_err();
        assert_eq!(e.to_string(), "line 1, column 61: unknown object 'b9'");
    }

    fn parse(src: &str) -> Result<Domain, String> {
        Domain::parse(src).map_err(|e| e.to_string())
    }

    #[test]
    fn either_types_and_subtypes() {
        let d = parse(
            "(define (domain z) (:types person aircraft city - object pilot - person)
               (:predicates (at ?x - (either person aircraft) ?c - city))
               (:action fly :parameters (?a - aircraft ?p - (either pilot aircraft) ?c - city) :precondition (at ?a ?c) :effect (at ?p ?c)))",
        )
        .unwrap();
        assert_eq!(d.predicates[0].params[0].ty, "(either person aircraft)");
        assert_eq!(d.actions[0].params[1].ty, "(either pilot aircraft)");
        assert!(d.is_subtype("pilot", "(either pilot aircraft)"));
        assert!(d.is_subtype("aircraft", "(either pilot aircraft)"));
        assert!(!d.is_subtype("person", "(either pilot aircraft)"));
        assert!(!d.is_subtype("city", "(either person aircraft)"));
        let e = parse("(define (domain z) (:types a) (:predicates (p ?x - (either a b))) (:action x :parameters (?x - (either a b)) :effect (p ?x)))");
        assert!(e.unwrap_err().contains("unknown type 'b'"));
    }

    #[test]
    fn preconditions_split_into_atoms_and_other_conditions() {
        let d = parse(
            "(define (domain q) (:types t) (:constants c - t)
               (:predicates (p ?x) (q ?x ?y) (r))
               (:action a :parameters (?x ?y - t)
                 :precondition (and (p ?x) (not (q ?x ?y)) (not (= ?x ?y)) (or (r) (p ?y)) (imply (r) (p c))
                                    (forall (?z - t) (q ?z ?x)) (exists (?z) (and (p ?z) (= ?z c))))
                 :effect (and (r) (not (p ?x)) (when (p ?y) (q ?y ?y)) (forall (?z - t) (when (q ?z ?x) (and (p ?z) (not (q ?z ?x))))))))",
        )
        .unwrap();
        let a = &d.actions[0];
        assert_eq!(a.precondition, vec![AtomPattern { predicate: "p".into(), args: vec![Term::Param(0)] }]);
        assert_eq!(a.condition.len(), 6);
        assert!(matches!(&a.condition[0], Condition::Not(inner) if matches!(inner.as_ref(), Condition::Atom(_))));
        assert!(matches!(&a.condition[1], Condition::Not(inner) if matches!(inner.as_ref(), Condition::Equal(Term::Param(0), Term::Param(1)))));
        // imply is read as (or (not A) B); a quantified variable comes after the parameters.
        assert!(matches!(&a.condition[3], Condition::Or(parts) if matches!(parts[0], Condition::Not(_))));
        match &a.condition[4] {
            Condition::Forall(vars, body) => {
                assert_eq!(vars[0].ty, "t");
                assert_eq!(**body, Condition::Atom(AtomPattern { predicate: "q".into(), args: vec![Term::Param(2), Term::Param(0)] }));
            }
            other => panic!("{other:?}"),
        }
        assert_eq!((a.add.len(), a.delete.len()), (1, 1));
        assert_eq!(a.conditional.len(), 2);
        assert!(a.conditional[0].vars.is_empty() && a.conditional[0].add.len() == 1);
        let nested = &a.conditional[1];
        assert_eq!((nested.vars.len(), nested.condition.len(), nested.add.len(), nested.delete.len()), (1, 1, 1, 1));
        assert!(!d.has_costs);
    }

    #[test]
    fn action_costs_read_from_functions_and_init() {
        let d = parse(
            "(define (domain c) (:requirements :action-costs) (:predicates (at ?x) (road ?x ?y))
               (:functions (total-cost) - number (len ?x ?y) - number)
               (:action go :parameters (?x ?y) :precondition (and (at ?x) (road ?x ?y))
                 :effect (and (at ?y) (not (at ?x)) (increase (total-cost) (len ?x ?y))))
               (:action wait :parameters () :effect (and (increase (total-cost) 2))))",
        )
        .unwrap();
        assert!(d.has_costs);
        assert_eq!(d.actions[0].cost, vec![CostTerm::Function("len".into(), vec![Term::Param(0), Term::Param(1)])]);
        assert_eq!(d.actions[1].cost, vec![CostTerm::Number(2)]);
        let p = Problem::parse(
            "(define (problem p) (:domain c) (:objects a b) (:init (at a) (road a b) (= (total-cost) 0) (= (len a b) 7))
               (:goal (at b)) (:metric minimize (total-cost)))",
            &d,
        )
        .unwrap();
        assert_eq!(p.function_values.len(), 2);
        assert_eq!(p.function_values[1], (GroundAtom { predicate: "len".into(), args: vec!["a".into(), "b".into()] }, 7));
    }

    #[test]
    fn function_values_are_read_as_fast_downward_reads_them() {
        let domain = "(define (domain d) (:requirements :action-costs) (:predicates (p)) (:functions (c) - number (total-cost) - number) (:action a :parameters () :precondition (p) :effect (and (not (p)) (increase (total-cost) (c)))))";
        let d = Domain::parse(domain).unwrap();
        let problem =
            |v: &str| format!("(define (problem q) (:domain d) (:init (p) (= (c) {v}) (= (total-cost) 0)) (:goal (not (p))) (:metric minimize (total-cost)))");
        assert_eq!(Problem::parse(&problem("2.0"), &d).unwrap().function_values[0].1, 2, "2.0 is a whole number");
        let e = Problem::parse(&problem("2.5"), &d).unwrap_err().to_string();
        assert!(e.starts_with("unsupported PDDL: fractional numbers ('2.5' for 'c'), as Fast Downward refuses them (line 1"), "{e}");
        let e = Problem::parse(&problem("-3"), &d).unwrap_err().to_string();
        assert!(e.starts_with("unsupported PDDL: negative numbers ('-3' for 'c')"), "{e}");
        let e = Problem::parse(&problem("many"), &d).unwrap_err().to_string();
        assert!(e.contains("the value of 'c' must be a number, not 'many'"), "{e}");
    }

    #[test]
    fn unsupported_pddl_is_named_with_its_position() {
        let e = parse("(define (domain d) (:predicates (p))\n  (:durative-action a :parameters () :duration (= ?duration 1) :condition () :effect ()))");
        assert_eq!(e.unwrap_err(), "unsupported PDDL: durative actions (line 2, column 3)");
        let fuel = "(define (domain d) (:predicates (p)) (:functions (fuel) - number)
           (:action a :precondition (> (fuel) 0) :effect (and (p) (decrease (fuel) 1))))";
        assert_eq!(parse(fuel).unwrap_err(), "unsupported PDDL: numeric fluents (the comparison '>') (line 2, column 38)");
        let fuel_effect = "(define (domain d) (:predicates (p)) (:functions (fuel) - number) (:action a :effect (and (p) (decrease (fuel) 1))))";
        assert!(parse(fuel_effect).unwrap_err().starts_with("unsupported PDDL: numeric fluents (the effect 'decrease'"));
        let e = Domain::parse(fuel).unwrap_err();
        assert_eq!(e.unsupported.as_deref(), Some("numeric fluents (the comparison '>')"));
        let ok = Domain::parse("(define (domain d) (:predicates (p)) (:action a :effect (p)))").unwrap();
        let e = Problem::parse("(define (problem q) (:domain d) (:init (at 5 (p))) (:goal (p)))", &ok).unwrap_err();
        assert_eq!(e.to_string(), "unsupported PDDL: timed initial literals (line 1, column 41)");
    }

    #[test]
    fn quirks_of_real_files_are_tolerated() {
        // Upper case names, no space before '?', a parameter name repeated in a predicate, a type
        // declared twice, an action named like a predicate, and features missing from
        // :requirements.
        let d = parse(
            "(define (domain Q) (:requirements :strips)
               (:types plane city plane - object)
               (:predicates (AT ?x ?x) (board ?p - plane) (in ?p - plane?c - city))
               (:action board :parameters (?a - plane?c - city)
                 :precondition (and (not (board?a)) (AT ?a ?a)) :effect (board ?a)))",
        )
        .unwrap();
        assert_eq!(d.types.len(), 2);
        assert_eq!(d.actions[0].params[1], TypedName { name: "?c".into(), ty: "city".into() });
        let p = Problem::parse("(define (PROBLEM P1) (:domain q) (:objects P1 - PLANE C - City) (:INIT (At p1 P1)) (:goal (BOARD P1)))", &d).unwrap();
        assert_eq!(p.objects[0].name, "p1");
        assert_eq!(p.goal[0].predicate, "board");
    }

    #[test]
    fn derived_predicates_are_rules_not_action_atoms() {
        let d = parse(
            "(define (domain r) (:predicates (edge ?x ?y) (at ?x) (reach ?x))
               (:derived (reach ?x) (or (at ?x) (exists (?y) (and (reach ?y) (edge ?y ?x)))))
               (:action go :parameters (?x) :precondition (reach ?x) :effect (at ?x)))",
        )
        .unwrap();
        assert_eq!(d.derived.len(), 1);
        assert!(d.actions[0].precondition.is_empty(), "a derived atom is not matched at grounding");
        assert_eq!(d.actions[0].condition.len(), 1);
        let e = parse("(define (domain r) (:predicates (a) (b)) (:derived (a) (b)) (:action x :effect (a)))");
        assert!(e.unwrap_err().contains("changes the derived predicate 'a'"));
    }
}
