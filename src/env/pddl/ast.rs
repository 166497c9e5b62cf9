//! PDDL domain and problem definitions for the STRIPS subset (typed or untyped, constants,
//! 0-ary predicates, conjunctive positive preconditions, add and delete effects), read from the
//! s-expression tree with every structural error located by line and column.

use super::sexpr::{parse_one, PddlError, Pos, Sexpr};

/// A name with its declared type (`object` when untyped).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TypedName {
    pub name: String,
    pub ty: String,
}

/// An argument of an atom inside an action schema: a parameter (by index) or a constant.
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

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ActionSchema {
    pub name: String,
    pub params: Vec<TypedName>,
    pub precondition: Vec<AtomPattern>,
    pub add: Vec<AtomPattern>,
    pub delete: Vec<AtomPattern>,
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PredicateDecl {
    pub name: String,
    pub params: Vec<TypedName>,
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Domain {
    pub name: String,
    /// Each declared type with its parent type.
    pub types: Vec<TypedName>,
    pub constants: Vec<TypedName>,
    pub predicates: Vec<PredicateDecl>,
    pub actions: Vec<ActionSchema>,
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
    pub goal: Vec<GroundAtom>,
}

fn err(pos: Pos, msg: impl Into<String>) -> PddlError {
    PddlError::new(pos, msg)
}

fn expect_list<'a>(e: &'a Sexpr, what: &str) -> Result<&'a [Sexpr], PddlError> {
    e.list().ok_or_else(|| err(e.pos(), format!("expected a list for {what}, found '{}'", e.atom().unwrap_or(""))))
}

fn expect_atom<'a>(e: &'a Sexpr, what: &str) -> Result<&'a str, PddlError> {
    e.atom().ok_or_else(|| err(e.pos(), format!("expected {what}, found a list")))
}

fn expect_name(e: &Sexpr, what: &str) -> Result<String, PddlError> {
    let text = expect_atom(e, what)?;
    if text.starts_with('?') || text.starts_with(':') || text == "-" {
        return Err(err(e.pos(), format!("expected {what}, found '{text}'")));
    }
    Ok(text.to_string())
}

/// Reads the header `(define (KIND name) ...)` and returns the name and the remaining sections.
fn header<'a>(root: &'a Sexpr, kind: &str) -> Result<(String, &'a [Sexpr]), PddlError> {
    let items = expect_list(root, "the definition")?;
    match items.first().and_then(Sexpr::atom) {
        Some("define") => {}
        _ => return Err(err(root.pos(), "expected '(define ...'")),
    }
    let head = items.get(1).ok_or_else(|| err(root.end(), format!("expected '({kind} NAME)' after define")))?;
    let head_items = expect_list(head, &format!("'({kind} NAME)'"))?;
    match head_items {
        [k, name] if k.atom() == Some(kind) => Ok((expect_name(name, &format!("a {kind} name"))?, &items[2..])),
        _ => Err(err(head.pos(), format!("expected '({kind} NAME)'"))),
    }
}

/// Parses a typed list such as `a b - t c - u d` (the trailing `d` gets `object`).
fn typed_list(items: &[Sexpr], variables: bool) -> Result<Vec<TypedName>, PddlError> {
    let mut out = Vec::new();
    let mut pending: Vec<(String, Pos)> = Vec::new();
    let mut i = 0;
    while i < items.len() {
        let item = &items[i];
        let text = expect_atom(item, "a name")?;
        if text == "-" {
            let ty_expr = items.get(i + 1).ok_or_else(|| err(item.pos(), "expected a type after '-'"))?;
            if let Some(list) = ty_expr.list() {
                let what = list.first().and_then(Sexpr::atom).unwrap_or("");
                let msg = if what == "either" { "'either' types are not supported" } else { "expected a type name after '-'" };
                return Err(err(ty_expr.pos(), msg));
            }
            let ty = expect_name(ty_expr, "a type name")?;
            if pending.is_empty() {
                return Err(err(item.pos(), "'-' must follow at least one name"));
            }
            out.extend(pending.drain(..).map(|(name, _)| TypedName { name, ty: ty.clone() }));
            i += 2;
            continue;
        }
        if variables {
            if text == "?" || !text.starts_with('?') {
                return Err(err(item.pos(), format!("expected a variable like '?x', found '{text}'")));
            }
        } else if text.starts_with('?') || text.starts_with(':') {
            return Err(err(item.pos(), format!("expected a name, found '{text}'")));
        }
        pending.push((text.to_string(), item.pos()));
        i += 1;
    }
    out.extend(pending.into_iter().map(|(name, _)| TypedName { name, ty: "object".into() }));
    Ok(out)
}

/// Flattens `(and a b ...)` or a single atom into its conjuncts; `(and)` is empty.
fn conjuncts(e: &Sexpr) -> Result<Vec<&Sexpr>, PddlError> {
    let items = expect_list(e, "a formula")?;
    match items.first().and_then(Sexpr::atom) {
        Some("and") => {
            let mut out = Vec::new();
            for c in &items[1..] {
                out.extend(conjuncts(c)?);
            }
            Ok(out)
        }
        _ => Ok(vec![e]),
    }
}

const UNSUPPORTED: &[(&str, &str)] = &[
    ("or", "disjunctions"),
    ("imply", "implications"),
    ("forall", "universal quantifiers"),
    ("exists", "existential quantifiers"),
    ("when", "conditional effects"),
    ("=", "equality"),
    ("increase", "numeric effects"),
    ("decrease", "numeric effects"),
];

fn check_supported(head: &str, pos: Pos) -> Result<(), PddlError> {
    if let Some((_, what)) = UNSUPPORTED.iter().find(|(k, _)| *k == head) {
        return Err(err(pos, format!("{what} ('{head}') are not supported; only STRIPS is")));
    }
    Ok(())
}

struct SchemaScope<'a> {
    params: &'a [TypedName],
    constants: &'a [TypedName],
    predicates: &'a [PredicateDecl],
}

impl SchemaScope<'_> {
    fn atom(&self, e: &Sexpr) -> Result<AtomPattern, PddlError> {
        let items = expect_list(e, "an atom")?;
        let head = items.first().ok_or_else(|| err(e.pos(), "empty formula '()'"))?;
        let name = expect_atom(head, "a predicate name")?;
        check_supported(name, head.pos())?;
        if name == "not" {
            return Err(err(head.pos(), "negative preconditions ('not') are not supported"));
        }
        let decl = self.predicates.iter().find(|p| p.name == name).ok_or_else(|| err(head.pos(), format!("unknown predicate '{name}'")))?;
        if decl.params.len() != items.len() - 1 {
            return Err(err(head.pos(), format!("predicate '{name}' takes {} arguments, found {}", decl.params.len(), items.len() - 1)));
        }
        let mut args = Vec::new();
        for a in &items[1..] {
            let text = expect_atom(a, "an argument")?;
            if text.starts_with('?') {
                let idx = self.params.iter().position(|p| p.name == text).ok_or_else(|| err(a.pos(), format!("unknown variable '{text}'")))?;
                args.push(Term::Param(idx));
            } else if self.constants.iter().any(|c| c.name == text) {
                args.push(Term::Const(text.to_string()));
            } else {
                return Err(err(a.pos(), format!("unknown constant '{text}'")));
            }
        }
        Ok(AtomPattern { predicate: name.to_string(), args })
    }

    fn effects(&self, e: &Sexpr) -> Result<(Vec<AtomPattern>, Vec<AtomPattern>), PddlError> {
        let (mut add, mut del) = (Vec::new(), Vec::new());
        for c in conjuncts(e)? {
            let items = expect_list(c, "an effect")?;
            if items.first().and_then(Sexpr::atom) == Some("not") {
                match &items[1..] {
                    [inner] => del.push(self.atom(inner)?),
                    _ => return Err(err(c.pos(), "'not' takes exactly one atom")),
                }
            } else {
                add.push(self.atom(c)?);
            }
        }
        Ok((add, del))
    }
}

fn parse_action(items: &[Sexpr], pos: Pos, domain: &Domain) -> Result<ActionSchema, PddlError> {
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
    let scope = SchemaScope { params: &params, constants: &domain.constants, predicates: &domain.predicates };
    let precondition = match pre_expr {
        Some(e) => conjuncts(e)?.into_iter().map(|c| scope.atom(c)).collect::<Result<_, _>>()?,
        None => Vec::new(),
    };
    let (add, delete) = match eff_expr {
        Some(e) => scope.effects(e)?,
        None => return Err(err(pos, format!("action '{name}' has no ':effect'"))),
    };
    Ok(ActionSchema { name, params, precondition, add, delete })
}

fn check_type_known(domain: &Domain, ty: &str, pos: Pos) -> Result<(), PddlError> {
    if ty == "object" || domain.types.iter().any(|t| t.name == ty) {
        Ok(())
    } else {
        Err(err(pos, format!("unknown type '{ty}'")))
    }
}

impl Domain {
    pub fn parse(src: &str) -> Result<Domain, PddlError> {
        let root = parse_one(src)?;
        let (name, sections) = header(&root, "domain")?;
        let mut domain = Domain { name, types: vec![], constants: vec![], predicates: vec![], actions: vec![] };
        // Actions may refer to constants declared in a later section (tyreworld puts its constants
        // after the predicates), so declarations are read first and actions afterwards.
        let mut actions = Vec::new();
        for section in sections {
            let items = expect_list(section, "a domain section")?;
            let key = items.first().map(|k| expect_atom(k, "a section keyword")).transpose()?.unwrap_or("");
            match key {
                ":requirements" => {}
                ":types" => domain.types.extend(typed_list(&items[1..], false)?),
                ":constants" => domain.constants.extend(typed_list(&items[1..], false)?),
                ":predicates" => {
                    for p in &items[1..] {
                        let pitems = expect_list(p, "a predicate declaration")?;
                        let pname = expect_name(pitems.first().ok_or_else(|| err(p.pos(), "empty predicate declaration"))?, "a predicate name")?;
                        if domain.predicates.iter().any(|q| q.name == pname) {
                            return Err(err(p.pos(), format!("predicate '{pname}' is declared twice")));
                        }
                        let params = typed_list(&pitems[1..], true)?;
                        domain.predicates.push(PredicateDecl { name: pname, params });
                    }
                }
                ":action" => actions.push((items, section.pos())),
                ":functions" | ":derived" | ":durative-action" => return Err(err(section.pos(), format!("'{key}' is not supported; only STRIPS is"))),
                "" => return Err(err(section.pos(), "empty section '()'")),
                other => return Err(err(section.pos(), format!("unknown domain section '{other}'"))),
            }
        }
        for t in domain.types.clone() {
            check_type_known(&domain, &t.ty, root.pos())?;
        }
        for (items, pos) in actions {
            let action = parse_action(items, pos, &domain)?;
            if domain.actions.iter().any(|a| a.name == action.name) {
                return Err(err(pos, format!("action '{}' is defined twice", action.name)));
            }
            for p in &action.params {
                check_type_known(&domain, &p.ty, pos)?;
            }
            domain.actions.push(action);
        }
        Ok(domain)
    }

    /// Whether `ty` is `ancestor` or one of its subtypes.
    pub fn is_subtype(&self, ty: &str, ancestor: &str) -> bool {
        let mut current = ty;
        for _ in 0..=self.types.len() {
            if current == ancestor || ancestor == "object" {
                return true;
            }
            match self.types.iter().find(|t| t.name == current) {
                Some(t) if t.ty != current => current = &t.ty,
                _ => return false,
            }
        }
        false
    }
}

fn ground_atom(e: &Sexpr, domain: &Domain, objects: &[TypedName]) -> Result<GroundAtom, PddlError> {
    let items = expect_list(e, "a ground atom")?;
    let head = items.first().ok_or_else(|| err(e.pos(), "empty formula '()'"))?;
    let name = expect_atom(head, "a predicate name")?;
    check_supported(name, head.pos())?;
    if name == "not" {
        return Err(err(head.pos(), "negative literals ('not') are not supported here"));
    }
    let decl = domain.predicates.iter().find(|p| p.name == name).ok_or_else(|| err(head.pos(), format!("unknown predicate '{name}'")))?;
    if decl.params.len() != items.len() - 1 {
        return Err(err(head.pos(), format!("predicate '{name}' takes {} arguments, found {}", decl.params.len(), items.len() - 1)));
    }
    let mut args = Vec::new();
    for a in &items[1..] {
        let text = expect_name(a, "an object name")?;
        if !objects.iter().any(|o| o.name == text) {
            return Err(err(a.pos(), format!("unknown object '{text}'")));
        }
        args.push(text);
    }
    Ok(GroundAtom { predicate: name.to_string(), args })
}

impl Problem {
    /// Parses a problem for `domain`. The domain's constants become objects too; a problem that
    /// declares a constant again (tyreworld's tools) is accepted.
    pub fn parse(src: &str, domain: &Domain) -> Result<Problem, PddlError> {
        let root = parse_one(src)?;
        let (name, sections) = header(&root, "problem")?;
        let mut problem = Problem { name, domain: String::new(), objects: domain.constants.clone(), init: vec![], goal: vec![] };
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
                        check_type_known(domain, &o.ty, section.pos())?;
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
                ":metric" => {}
                "" => return Err(err(section.pos(), "empty section '()'")),
                other => return Err(err(section.pos(), format!("unknown problem section '{other}'"))),
            }
        }
        if problem.domain.is_empty() {
            return Err(err(root.pos(), "the problem has no '(:domain NAME)'"));
        }
        for a in init_expr.ok_or_else(|| err(root.pos(), "the problem has no ':init'"))? {
            let atom = ground_atom(a, domain, &problem.objects)?;
            if !problem.init.contains(&atom) {
                problem.init.push(atom);
            }
        }
        let goal = goal_expr.ok_or_else(|| err(root.pos(), "the problem has no ':goal'"))?;
        for g in conjuncts(goal)? {
            problem.goal.push(ground_atom(g, domain, &problem.objects)?);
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
        let e = Domain::parse("(define (domain b) (:predicates (p)) (:action a :precondition (not (p)) :effect (p)))").unwrap_err();
        assert!(e.message.contains("negative"), "{e}");
        let d = Domain::parse(BLOCKS).unwrap();
        let e = Problem::parse("(define (problem p) (:domain b) (:objects b1) (:init (clear b9)) (:goal (clear b1)))", &d).unwrap_err();
        assert_eq!(e.to_string(), "line 1, column 61: unknown object 'b9'");
    }
}
