//! Reading PDDL expressions: names, typed lists, and conditions and effects over variables in scope.

use rustc_hash::FxHashSet;

use super::model::{type_alternatives, AtomPattern, Condition, ConditionalEffect, CostTerm, PredicateDecl, Term, TypedName};
use super::sexpr::{PddlError, Pos, Sexpr};

pub(super) fn err(pos: Pos, msg: impl Into<String>) -> PddlError {
    PddlError::new(pos, msg)
}

pub(super) fn unsupported(pos: Pos, feature: impl Into<String>) -> PddlError {
    PddlError::unsupported(pos, feature)
}

pub(super) fn expect_list<'a>(e: &'a Sexpr, what: &str) -> Result<&'a [Sexpr], PddlError> {
    e.list().ok_or_else(|| err(e.pos(), format!("expected a list for {what}, found '{}'", e.atom().unwrap_or(""))))
}

pub(super) fn expect_atom<'a>(e: &'a Sexpr, what: &str) -> Result<&'a str, PddlError> {
    e.atom().ok_or_else(|| err(e.pos(), format!("expected {what}, found a list")))
}

pub(super) fn expect_name(e: &Sexpr, what: &str) -> Result<String, PddlError> {
    let text = expect_atom(e, what)?;
    if text.starts_with('?') || text.starts_with(':') || text == "-" {
        return Err(err(e.pos(), format!("expected {what}, found '{text}'")));
    }
    Ok(text.to_string())
}

/// Reads the header `(define (KIND name) ...)` and returns the name and the remaining sections.
pub(super) fn header<'a>(root: &'a Sexpr, kind: &str) -> Result<(String, &'a [Sexpr]), PddlError> {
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

/// The type after `-`: a name, or `(either a b ...)` kept as that text.
fn type_expr(e: &Sexpr) -> Result<String, PddlError> {
    match e.list() {
        None => expect_name(e, "a type name"),
        Some(items) => match items.split_first() {
            Some((head, alternatives)) if head.atom() == Some("either") && !alternatives.is_empty() => {
                let names: Vec<String> = alternatives.iter().map(|a| expect_name(a, "a type name")).collect::<Result<_, _>>()?;
                Ok(format!("(either {})", names.join(" ")))
            }
            _ => Err(err(e.pos(), "expected a type name or '(either TYPE ...)' after '-'")),
        },
    }
}

/// Parses a typed list such as `a b - t c - u d` (the trailing `d` gets `object`).
pub(super) fn typed_list(items: &[Sexpr], variables: bool) -> Result<Vec<TypedName>, PddlError> {
    let mut out = Vec::new();
    let mut pending: Vec<(String, Pos)> = Vec::new();
    let mut i = 0;
    while i < items.len() {
        let item = &items[i];
        let text = expect_atom(item, "a name")?;
        if text == "-" {
            let ty_expr = items.get(i + 1).ok_or_else(|| err(item.pos(), "expected a type after '-'"))?;
            let ty = type_expr(ty_expr)?;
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

/// Function declarations: `(total-cost) - number (f ?x - t) - number`.
pub(super) fn function_list(items: &[Sexpr]) -> Result<Vec<PredicateDecl>, PddlError> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < items.len() {
        let item = &items[i];
        match item.list() {
            Some(decl) => {
                let name = expect_name(decl.first().ok_or_else(|| err(item.pos(), "empty function declaration"))?, "a function name")?;
                out.push(PredicateDecl { name, params: typed_list(&decl[1..], true)? });
                i += 1;
            }
            None if item.atom() == Some("-") => {
                let ty = items.get(i + 1).ok_or_else(|| err(item.pos(), "expected a type after '-'"))?;
                if ty.atom() != Some("number") {
                    return Err(unsupported(ty.pos(), "object-valued functions"));
                }
                i += 2;
            }
            None => return Err(err(item.pos(), "expected a function declaration like '(total-cost)'")),
        }
    }
    Ok(out)
}

/// Flattens `(and a b ...)` or a single formula into its conjuncts; `(and)` and `()` are empty.
pub(super) fn conjuncts(e: &Sexpr) -> Result<Vec<&Sexpr>, PddlError> {
    let items = expect_list(e, "a formula")?;
    match items.first().and_then(Sexpr::atom) {
        None if items.is_empty() => Ok(Vec::new()),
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

/// Keywords of numeric PDDL: classical planners refuse them beyond `total-cost`.
const NUMERIC_COMPARISONS: &[&str] = &["<", ">", "<=", ">="];
const NUMERIC_EFFECTS: &[&str] = &["increase", "decrease", "assign", "scale-up", "scale-down"];

/// What a condition or effect may name, shared by domains and problems.
pub(super) struct Names<'a> {
    pub(super) predicates: &'a [PredicateDecl],
    pub(super) functions: &'a [PredicateDecl],
    pub(super) types: &'a [TypedName],
    /// Derived predicates may not be changed by effects.
    pub(super) derived: &'a FxHashSet<String>,
    pub(super) is_constant: &'a dyn Fn(&str) -> bool,
    /// What a non-variable argument is called in messages: a domain's "constant", a problem's
    /// "object".
    pub(super) constant_word: &'a str,
}

/// The variables in scope while a formula is read: the action's parameters, then quantified
/// variables.
pub(super) struct Scope<'a> {
    pub(super) names: &'a Names<'a>,
    pub(super) vars: Vec<TypedName>,
}

impl Scope<'_> {
    fn term(&self, a: &Sexpr) -> Result<Term, PddlError> {
        let text = expect_atom(a, "an argument")?;
        if text.starts_with('?') {
            // Inner variables shadow outer ones.
            let idx = self.vars.iter().rposition(|p| p.name == text).ok_or_else(|| err(a.pos(), format!("unknown variable '{text}'")))?;
            Ok(Term::Param(idx))
        } else if (self.names.is_constant)(text) {
            Ok(Term::Const(text.to_string()))
        } else {
            Err(err(a.pos(), format!("unknown {} '{text}'", self.names.constant_word)))
        }
    }

    pub(super) fn atom(&self, e: &Sexpr) -> Result<AtomPattern, PddlError> {
        let items = expect_list(e, "an atom")?;
        let head = items.first().ok_or_else(|| err(e.pos(), "empty formula '()'"))?;
        let name = expect_atom(head, "a predicate name")?;
        let Some(decl) = self.names.predicates.iter().find(|p| p.name == name) else {
            if self.names.functions.iter().any(|f| f.name == name) {
                return Err(unsupported(head.pos(), format!("numeric fluents (the function '{name}' used as a fact)")));
            }
            return Err(err(head.pos(), format!("unknown predicate '{name}'")));
        };
        if decl.params.len() != items.len() - 1 {
            return Err(err(head.pos(), format!("predicate '{name}' takes {} arguments, found {}", decl.params.len(), items.len() - 1)));
        }
        let args = items[1..].iter().map(|a| self.term(a)).collect::<Result<_, _>>()?;
        Ok(AtomPattern { predicate: name.to_string(), args })
    }

    fn quantified(&mut self, items: &[Sexpr], pos: Pos, keyword: &str) -> Result<(Vec<TypedName>, Condition), PddlError> {
        let [vars, body] = items else {
            return Err(err(pos, format!("expected '({keyword} (VARIABLES) FORMULA)'")));
        };
        let vars = typed_list(expect_list(vars, "the quantified variables")?, true)?;
        self.check_types(&vars, pos)?;
        let depth = self.vars.len();
        self.vars.extend(vars.iter().cloned());
        let body = self.condition(body);
        self.vars.truncate(depth);
        Ok((vars, body?))
    }

    fn check_types(&self, vars: &[TypedName], pos: Pos) -> Result<(), PddlError> {
        vars.iter().try_for_each(|v| check_type_known(self.names.types, &v.ty, pos))
    }

    pub(super) fn condition(&mut self, e: &Sexpr) -> Result<Condition, PddlError> {
        let items = expect_list(e, "a formula")?;
        let Some(head) = items.first() else {
            return Ok(Condition::And(Vec::new()));
        };
        let keyword = expect_atom(head, "a predicate name or a connective")?;
        let args = &items[1..];
        Ok(match keyword {
            "and" => Condition::And(args.iter().map(|c| self.condition(c)).collect::<Result<_, _>>()?),
            "or" => Condition::Or(args.iter().map(|c| self.condition(c)).collect::<Result<_, _>>()?),
            "not" => match args {
                [inner] => Condition::Not(Box::new(self.condition(inner)?)),
                _ => return Err(err(e.pos(), "'not' takes exactly one formula")),
            },
            "imply" => match args {
                [a, b] => Condition::Or(vec![Condition::Not(Box::new(self.condition(a)?)), self.condition(b)?]),
                _ => return Err(err(e.pos(), "'imply' takes exactly two formulas")),
            },
            "forall" => {
                let (vars, body) = self.quantified(args, e.pos(), "forall")?;
                Condition::Forall(vars, Box::new(body))
            }
            "exists" => {
                let (vars, body) = self.quantified(args, e.pos(), "exists")?;
                Condition::Exists(vars, Box::new(body))
            }
            "=" => match args {
                [a, b] if a.list().is_none() && b.list().is_none() => Condition::Equal(self.term(a)?, self.term(b)?),
                [_, _] => return Err(unsupported(head.pos(), "numeric fluents (a comparison '=' of numbers)")),
                _ => return Err(err(e.pos(), "'=' takes exactly two arguments")),
            },
            k if NUMERIC_COMPARISONS.contains(&k) => return Err(unsupported(head.pos(), format!("numeric fluents (the comparison '{k}')"))),
            "preference" => return Err(unsupported(head.pos(), "preferences")),
            _ => Condition::Atom(self.atom(e)?),
        })
    }

    /// Reads an effect into the effect that is being collected (`current`), opening a new one
    /// at each `forall` or `when`.
    pub(super) fn effect(
        &mut self,
        e: &Sexpr,
        current: &mut ConditionalEffect,
        cost: &mut Vec<CostTerm>,
        out: &mut Vec<ConditionalEffect>,
    ) -> Result<(), PddlError> {
        let items = expect_list(e, "an effect")?;
        let Some(head) = items.first() else {
            return Ok(());
        };
        let keyword = expect_atom(head, "a predicate name or an effect keyword")?;
        let args = &items[1..];
        match keyword {
            "and" => args.iter().try_for_each(|c| self.effect(c, current, cost, out))?,
            "not" => match args {
                [inner] => current.delete.push(self.effect_atom(inner)?),
                _ => return Err(err(e.pos(), "'not' takes exactly one atom")),
            },
            "forall" => {
                let [vars, body] = args else {
                    return Err(err(e.pos(), "expected '(forall (VARIABLES) EFFECT)'"));
                };
                let vars = typed_list(expect_list(vars, "the quantified variables")?, true)?;
                self.check_types(&vars, e.pos())?;
                let depth = self.vars.len();
                self.vars.extend(vars.iter().cloned());
                let mut inner = ConditionalEffect {
                    vars: current.vars.iter().chain(&vars).cloned().collect(),
                    condition: current.condition.clone(),
                    add: vec![],
                    delete: vec![],
                };
                let read = self.effect(body, &mut inner, cost, out);
                self.vars.truncate(depth);
                read?;
                push_effect(inner, out);
            }
            "when" => {
                let [condition, body] = args else {
                    return Err(err(e.pos(), "expected '(when CONDITION EFFECT)'"));
                };
                let mut inner = current.clone();
                inner.add.clear();
                inner.delete.clear();
                inner.condition.push(self.condition(condition)?);
                self.effect(body, &mut inner, cost, out)?;
                push_effect(inner, out);
            }
            k if NUMERIC_EFFECTS.contains(&k) => {
                let target = args.first().and_then(Sexpr::list).and_then(|l| l.first()).and_then(Sexpr::atom);
                if k != "increase" || target != Some("total-cost") {
                    return Err(unsupported(head.pos(), format!("numeric fluents (the effect '{k}' on something other than total-cost)")));
                }
                if !current.vars.is_empty() || !current.condition.is_empty() {
                    return Err(unsupported(head.pos(), "action costs inside 'forall' or 'when'"));
                }
                match args {
                    [_, amount] => cost.push(self.cost_term(amount)?),
                    _ => return Err(err(e.pos(), "expected '(increase (total-cost) AMOUNT)'")),
                }
            }
            _ => current.add.push(self.effect_atom(e)?),
        }
        Ok(())
    }

    fn effect_atom(&self, e: &Sexpr) -> Result<AtomPattern, PddlError> {
        let atom = self.atom(e)?;
        if self.names.derived.contains(&atom.predicate) {
            return Err(err(e.pos(), format!("an effect changes the derived predicate '{}'", atom.predicate)));
        }
        Ok(atom)
    }

    fn cost_term(&self, e: &Sexpr) -> Result<CostTerm, PddlError> {
        if let Some(text) = e.atom() {
            return text.parse().map(CostTerm::Number).map_err(|_| unsupported(e.pos(), format!("action costs that are not whole numbers ('{text}')")));
        }
        let items = expect_list(e, "a cost")?;
        let head = items.first().ok_or_else(|| err(e.pos(), "empty cost '()'"))?;
        let name = expect_atom(head, "a function name")?;
        let Some(decl) = self.names.functions.iter().find(|f| f.name == name) else {
            return Err(unsupported(head.pos(), format!("numeric fluents (the cost expression '{name}')")));
        };
        if decl.params.len() != items.len() - 1 {
            return Err(err(head.pos(), format!("function '{name}' takes {} arguments, found {}", decl.params.len(), items.len() - 1)));
        }
        Ok(CostTerm::Function(name.to_string(), items[1..].iter().map(|a| self.term(a)).collect::<Result<_, _>>()?))
    }
}

fn push_effect(effect: ConditionalEffect, out: &mut Vec<ConditionalEffect>) {
    if !effect.add.is_empty() || !effect.delete.is_empty() {
        out.push(effect);
    }
}

pub(super) fn check_type_known(types: &[TypedName], ty: &str, pos: Pos) -> Result<(), PddlError> {
    for alt in type_alternatives(ty) {
        if alt != "object" && !types.iter().any(|t| t.name == alt) {
            return Err(err(pos, format!("unknown type '{alt}'")));
        }
    }
    Ok(())
}
