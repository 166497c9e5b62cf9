//! Whether each learned function can be an action. A function the agent calls is one step of
//! its episode, so a function that can take no action (it only returns text, only reads the
//! state, or does nothing) wastes the step and teaches the agent nothing. Small models write
//! such functions often: Qwen2.5-Coder-1.5B answered a creation prompt with
//! `def pickup(block): return f"Pickup({block})\n"`, a lower-case copy of a basic action that
//! writes the call as text instead of making it.
//!
//! The check is static, over the whole module: a function *reaches* an action when its body
//! reads the name of a basic action or of a learned function of the library (calling it, as a
//! rule), or of a function of the module that reaches one, however deep. Dead branches count:
//! the check errs on the side of letting code run. Three kinds of function are refused, each
//! with a sentence the learner and a person can act on:
//! 1. one that reaches no action;
//! 2. one named like a basic action but for case or underscores (`pickup`, `put_down`) that
//!    only forwards to it or reaches nothing (a `pick_up` that checks the state and then calls
//!    `Pickup` is a function of its own and is kept);
//! 3. one (or any module-level name) that takes the name of a state query, which stays as the
//!    environment defines it. Calls of queries are allowed, but reading the state is not an
//!    action: a function that only calls queries reaches nothing.
//!
//! Apart from these, [`restated_stubs`] finds the stubs a small model writes of the API it was
//! shown (`def Pickup(block): pass` above its own functions), which the `improved` preset
//! leaves out of the code before it is checked instead of refusing the whole answer.

use std::collections::{HashMap, HashSet};

use rustpython_ruff_python_ast::visitor::{self, Visitor};
use rustpython_ruff_python_ast::{Expr, Stmt, StmtFunctionDef};
use rustpython_ruff_text_size::{Ranged, TextRange};

use super::names::{Binder, Reader};
use super::source::{defined_names, line_col};

/// The names a learned module acts through.
#[derive(Debug, Clone, Copy, Default)]
pub struct ActionNames<'a> {
    /// The environment's basic actions.
    pub basics: &'a [String],
    /// The functions of the library the module joins, besides the module's own: they were
    /// accepted as actions when they joined it.
    pub learned: &'a [String],
    /// The environment's read-only state queries: callable, but not actions, and reserved.
    pub queries: &'a [String],
}

/// Why a function cannot be an action.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum NonActionKind {
    /// It reaches no basic action and no learned function.
    ReachesNothing,
    /// Its name is `basic`'s but for case or underscores, and it only forwards to `basic`
    /// (`forwards`) or reaches nothing.
    Respelt { basic: String, forwards: bool },
    /// It takes the name of a state query.
    ShadowsQuery,
}

/// A function (or module-level name) of learner code that cannot be an action, with the
/// sentence that says why and what to do instead.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NonAction {
    pub function: String,
    pub line: usize,
    pub kind: NonActionKind,
    pub message: String,
}

impl std::fmt::Display for NonAction {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

/// `PickUp`, `pick_up` and `pickup` alike.
fn spelling(name: &str) -> String {
    name.chars().filter(|&c| c != '_').flat_map(char::to_lowercase).collect()
}

/// What one function's body is made of, as far as the check needs it.
struct Body {
    name: String,
    line: usize,
    /// The names it reads that are not its own (parameters and locals aside).
    reads: HashSet<String>,
    /// The names it calls directly (`f(...)`), its own names aside, with repeats.
    calls: Vec<String>,
    /// Only docstring, `pass`, `...` and bare returns.
    empty: bool,
    /// Only simple statements: no branch, loop, `try` or `with`.
    straight: bool,
    /// The text of its string literals and f-strings.
    strings: Vec<String>,
}

#[derive(Default)]
struct CallsAndStrings {
    calls: Vec<String>,
    strings: Vec<TextRange>,
}

impl<'a> Visitor<'a> for CallsAndStrings {
    fn visit_expr(&mut self, expr: &'a Expr) {
        match expr {
            Expr::Call(call) => {
                if let Expr::Name(n) = call.func.as_ref() {
                    self.calls.push(n.id.to_string());
                }
            }
            Expr::StringLiteral(_) | Expr::FString(_) => self.strings.push(expr.range()),
            _ => {}
        }
        visitor::walk_expr(self, expr);
    }
}

fn is_docstring(stmt: &Stmt) -> bool {
    matches!(stmt, Stmt::Expr(e) if matches!(e.value.as_ref(), Expr::StringLiteral(_)))
}

fn does_nothing(stmt: &Stmt) -> bool {
    match stmt {
        Stmt::Pass(_) => true,
        Stmt::Expr(e) => matches!(e.value.as_ref(), Expr::EllipsisLiteral(_) | Expr::StringLiteral(_)),
        Stmt::Return(r) => r.value.as_deref().is_none_or(|v| matches!(v, Expr::NoneLiteral(_))),
        _ => false,
    }
}

fn body_of(src: &str, def: &StmtFunctionDef) -> Body {
    let mut binder = Binder::default();
    binder.visit_parameters(&def.parameters);
    for s in &def.body {
        binder.visit_stmt(s);
    }
    let mut reader = Reader::default();
    let mut found = CallsAndStrings::default();
    for s in &def.body {
        reader.visit_stmt(s);
        found.visit_stmt(s);
    }
    let own = |n: &String| binder.bound.contains(n);
    let reads = reader.loads.into_iter().map(|(n, _)| n).filter(|n| !own(n)).collect();
    let calls = found.calls.into_iter().filter(|n| !own(n)).collect();
    let strings = found.strings.iter().map(|r| src[r.start().to_usize()..r.end().to_usize()].to_string()).collect();
    let statements: Vec<&Stmt> = def.body.iter().skip(usize::from(def.body.first().is_some_and(is_docstring))).collect();
    let empty = statements.iter().all(|s| does_nothing(s));
    let straight =
        statements.iter().all(|s| matches!(s, Stmt::Expr(_) | Stmt::Return(_) | Stmt::Assign(_) | Stmt::AnnAssign(_) | Stmt::AugAssign(_) | Stmt::Pass(_)));
    Body { name: def.name.to_string(), line: line_col(src, def.range.start().to_usize()).0, reads, calls, empty, straight, strings }
}

/// `a()`, `a() and b()`, `a(), b() and c()`.
fn listed(names: &[&str]) -> String {
    let calls: Vec<String> = names.iter().map(|n| format!("{n}()")).collect();
    match calls.as_slice() {
        [] => String::new(),
        [one] => one.clone(),
        [rest @ .., last] => format!("{} and {last}", rest.join(", ")),
    }
}

/// The functions of `src` (already checked by `analyze`) that cannot be actions, in the order
/// they are defined; empty when every one can act. A module that does not parse has none (its
/// syntax error is reported elsewhere).
pub fn non_actions(src: &str, names: &ActionNames) -> Vec<NonAction> {
    let Ok(parsed) = rustpython_ruff_python_parser::parse_module(src) else { return Vec::new() };
    let module = &parsed.syntax().body;
    let queries: HashSet<&str> = names.queries.iter().map(String::as_str).collect();
    let mut out = Vec::new();
    // Rule 3: module-level names that are query names.
    for stmt in module {
        for name in defined_names(stmt) {
            if queries.contains(name.as_str()) && !out.iter().any(|n: &NonAction| n.function == name) {
                let line = line_col(src, stmt.range().start().to_usize()).0;
                let what = if matches!(stmt, Stmt::FunctionDef(_)) { format!("{name}() at line {line} takes") } else { format!("line {line} gives '{name}'") };
                let message = format!(
                    "{what} the name of the state query {name}(), which reads the state and stays as the environment defines it. Call {name}(...) where you need to know it, and give your own function a name of its own."
                );
                out.push(NonAction { function: name, line, kind: NonActionKind::ShadowsQuery, message });
            }
        }
    }
    // The last definition of a name is the one that runs.
    let mut bodies: Vec<Body> = Vec::new();
    for stmt in module {
        if let Stmt::FunctionDef(def) = stmt {
            bodies.retain(|b| b.name != def.name.as_str());
            bodies.push(body_of(src, def));
        }
    }
    let own: HashMap<&str, usize> = bodies.iter().enumerate().map(|(i, b)| (b.name.as_str(), i)).collect();
    let acts: HashSet<&str> = names.basics.iter().chain(names.learned).map(String::as_str).filter(|n| !own.contains_key(n)).collect();
    // Which functions reach an action: those that read one, then those that read a function
    // that does, until nothing changes.
    let mut reaches: Vec<bool> = bodies.iter().map(|b| b.reads.iter().any(|n| acts.contains(n.as_str()))).collect();
    loop {
        let mut changed = false;
        for (i, b) in bodies.iter().enumerate() {
            if !reaches[i] && b.reads.iter().any(|n| own.get(n.as_str()).is_some_and(|&j| reaches[j])) {
                reaches[i] = true;
                changed = true;
            }
        }
        if !changed {
            break;
        }
    }
    let basics: Vec<&str> = names.basics.iter().map(String::as_str).collect();
    let learned: Vec<&str> = names.learned.iter().map(String::as_str).filter(|n| !own.contains_key(n)).collect();
    for (i, b) in bodies.iter().enumerate() {
        if out.iter().any(|n| n.function == b.name) {
            continue;
        }
        // Why it changes nothing, in the words that help most.
        let written = basics.iter().find(|a| b.strings.iter().any(|s| s.contains(&format!("{a}("))));
        let mut looked: Vec<&str> = b.reads.iter().map(String::as_str).filter(|n| queries.contains(n)).collect();
        looked.sort_unstable();
        let detail = match (written, b.empty) {
            (Some(a), _) => format!(": writing {a}(...) in a string does not take the action; call {a}(...) itself"),
            (None, true) => ": its body does nothing".to_string(),
            (None, false) if !looked.is_empty() => format!(": it only reads the state with {}; act on what it reads", listed(&looked)),
            _ => String::new(),
        };
        let respelt = basics.iter().find(|a| **a != b.name && spelling(a) == spelling(&b.name));
        if let Some(&basic) = respelt {
            let action_calls: Vec<&String> =
                b.calls.iter().filter(|c| acts.contains(c.as_str()) || own.contains_key(c.as_str()) || queries.contains(c.as_str())).collect();
            let forwards = reaches[i] && b.straight && action_calls.len() == 1 && action_calls[0] == basic;
            if !reaches[i] || forwards {
                let message = if forwards {
                    format!(
                        "{}() at line {} is the basic action {basic}() under another spelling: it only calls {basic}(), which the agent can call itself. Basic actions stay as they are: call {basic}() directly, or write a function with a name of its own that does more, such as checking the state first or taking several steps.",
                        b.name, b.line
                    )
                } else {
                    format!(
                        "{}() at line {} is spelt like the basic action {basic}() but takes no action{detail}, so calling it would change nothing. Basic actions stay as they are: call {basic}() directly instead of writing a copy of it.",
                        b.name, b.line
                    )
                };
                out.push(NonAction { function: b.name.clone(), line: b.line, kind: NonActionKind::Respelt { basic: basic.to_string(), forwards }, message });
                continue;
            }
        }
        if !reaches[i] {
            let learned = if learned.is_empty() { String::new() } else { format!(", no learned function ({})", listed(&learned)) };
            let message = format!(
                "{}() at line {} takes no action: it calls no basic action ({}){learned} and no function that does, so calling it would change nothing{detail}. An action must call the actions that reach its goal; a helper that only computes a value belongs inside the function that uses it, as a nested def.",
                b.name,
                b.line,
                listed(&basics)
            );
            out.push(NonAction { function: b.name.clone(), line: b.line, kind: NonActionKind::ReachesNothing, message });
        }
    }
    out.sort_by_key(|n| n.line);
    out
}

/// `raise NotImplementedError` (with or without a call): what a stub says instead of `pass`.
fn raises_not_implemented(stmt: &Stmt) -> bool {
    let Stmt::Raise(r) = stmt else { return false };
    let name = match r.exc.as_deref() {
        Some(Expr::Name(n)) => n.id.as_str(),
        Some(Expr::Call(c)) => match c.func.as_ref() {
            Expr::Name(n) => n.id.as_str(),
            _ => return false,
        },
        _ => return false,
    };
    name == "NotImplementedError"
}

/// The top-level functions of `src` that only restate a name the learner was given (a basic
/// action or a state query, in `given`): the name's, with a body of nothing but a docstring,
/// `pass`, `...`, a bare return or `raise NotImplementedError`. Small models copy the API they
/// were shown as such stubs above their own functions; they declare, and redefine nothing.
/// Each with the range of its text (decorators included), in source order.
pub fn restated_stubs(src: &str, given: &[String]) -> Vec<(String, TextRange)> {
    let Ok(parsed) = rustpython_ruff_python_parser::parse_module(src) else { return Vec::new() };
    parsed
        .syntax()
        .body
        .iter()
        .filter_map(|stmt| match stmt {
            Stmt::FunctionDef(def) if given.iter().any(|g| g == def.name.as_str()) => {
                let statements = def.body.iter().skip(usize::from(def.body.first().is_some_and(is_docstring)));
                let stub = statements.into_iter().all(|s| does_nothing(s) || raises_not_implemented(s));
                stub.then(|| (def.name.to_string(), def.range()))
            }
            _ => None,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    #[test]
    fn restated_stubs_are_the_given_names_with_empty_bodies() {
        let src = "# Basic actions\ndef Pickup(block):  # lift a block\n    pass\n\ndef Stack(a, b):\n    \"\"\"Stack a on b.\"\"\"\n    ...\n\ndef clear(b):\n    raise NotImplementedError()\n\ndef Unstack(a, b):\n    return Pickup(a)\n\ndef move_block(a, b):\n    pass\n";
        let given: Vec<String> = ["Pickup", "Stack", "Unstack", "clear"].map(String::from).to_vec();
        let stubs = restated_stubs(src, &given);
        let names: Vec<&str> = stubs.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(names, ["Pickup", "Stack", "clear"], "Unstack does something and move_block is not a given name");
        let (_, range) = &stubs[0];
        assert_eq!(&src[range.start().to_usize()..range.end().to_usize()], "def Pickup(block):  # lift a block\n    pass");
    }

    use super::*;

    fn strings(names: &[&str]) -> Vec<String> {
        names.iter().map(|s| s.to_string()).collect()
    }

    fn check(src: &str, learned: &[&str], queries: &[&str]) -> Vec<NonAction> {
        let basics = strings(&["Pickup", "Putdown", "Stack", "Unstack"]);
        let (learned, queries) = (strings(learned), strings(queries));
        non_actions(src, &ActionNames { basics: &basics, learned: &learned, queries: &queries })
    }

    fn kinds(found: &[NonAction]) -> Vec<(&str, &NonActionKind)> {
        found.iter().map(|n| (n.function.as_str(), &n.kind)).collect()
    }

    #[test]
    fn reaching_goes_through_the_modules_own_functions_and_the_library() {
        let src = "def lift(b):\n    Pickup(b)\n\ndef carry(b, t):\n    lift(b)\n    Stack(b, t)\n\ndef outer(b, t):\n    return carry(b, t)\n\ndef via_library(b):\n    clear_off(b, 'b2')\n";
        assert!(check(src, &["clear_off"], &[]).is_empty());
        // Without the library's function the last one reaches nothing.
        assert_eq!(kinds(&check(src, &[], &[])), [("via_library", &NonActionKind::ReachesNothing)]);
    }

    #[test]
    fn a_function_that_only_computes_or_loops_on_itself_reaches_nothing() {
        let src = "def other(b):\n    return 'b2' if b == 'b1' else 'b1'\n\ndef spin(b):\n    return spin(b)\n\ndef nothing():\n    \"\"\"Does nothing.\"\"\"\n    pass\n";
        let found = check(src, &[], &[]);
        assert_eq!(found.iter().map(|n| n.function.as_str()).collect::<Vec<_>>(), ["other", "spin", "nothing"]);
        assert!(
            found[0].message.starts_with("other() at line 1 takes no action: it calls no basic action (Pickup(), Putdown(), Stack() and Unstack())"),
            "{}",
            found[0]
        );
        assert!(found[0].message.contains("as a nested def"), "{}", found[0]);
        assert!(found[2].message.contains(": its body does nothing."), "{}", found[2]);
    }

    #[test]
    fn a_local_name_that_hides_an_action_is_not_the_action() {
        let found = check("def f(Pickup):\n    Pickup('b1')\n", &[], &[]);
        assert_eq!(kinds(&found), [("f", &NonActionKind::ReachesNothing)]);
        assert!(check("def f(b):\n    def inner():\n        Pickup(b)\n    inner()\n", &[], &[]).is_empty(), "a nested helper is part of its function");
    }

    #[test]
    fn a_copy_of_a_basic_action_is_refused_and_a_function_of_its_own_is_kept() {
        let found = check("def pickup(block):\n    return f\"Pickup({block})\\n\"\n", &[], &[]);
        assert_eq!(kinds(&found), [("pickup", &NonActionKind::Respelt { basic: "Pickup".into(), forwards: false })]);
        assert!(found[0].message.contains("writing Pickup(...) in a string does not take the action; call Pickup(...) itself"), "{}", found[0]);
        let found = check("def put_down(block):\n    \"\"\"Puts it down.\"\"\"\n    return Putdown(block)\n", &[], &[]);
        assert_eq!(kinds(&found), [("put_down", &NonActionKind::Respelt { basic: "Putdown".into(), forwards: true })]);
        assert!(found[0].message.contains("is the basic action Putdown() under another spelling"), "{}", found[0]);
        let checks = "def pick_up(block):\n    if clear(block):\n        Pickup(block)\n";
        assert!(check(checks, &[], &["clear"]).is_empty(), "{:?}", check(checks, &[], &["clear"]));
        assert!(check("def un_stack(b, c):\n    Unstack(b, c)\n    Putdown(b)\n", &[], &[]).is_empty(), "two steps are more than a copy");
    }

    #[test]
    fn queries_are_allowed_but_are_not_actions_and_cannot_be_redefined() {
        let queries = ["clear", "on", "on_table", "holding", "handempty", "objects"];
        let found = check("def is_free(b):\n    return clear(b) and handempty()\n", &[], &queries);
        assert_eq!(kinds(&found), [("is_free", &NonActionKind::ReachesNothing)]);
        assert!(found[0].message.contains("it only reads the state with clear() and handempty(); act on what it reads"), "{}", found[0]);
        let found = check("def clear(b):\n    return False\n\ndef take(b):\n    if clear(b):\n        Pickup(b)\n", &[], &queries);
        assert_eq!(kinds(&found), [("clear", &NonActionKind::ShadowsQuery)]);
        assert!(found[0].message.starts_with("clear() at line 1 takes the name of the state query clear()"), "{}", found[0]);
        let found = check("on = True\n\ndef take(b):\n    Pickup(b)\n", &[], &queries);
        assert_eq!(kinds(&found), [("on", &NonActionKind::ShadowsQuery)]);
    }
}
