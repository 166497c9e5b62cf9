//! A reader for the PDDL problems ALFWorld games carry (ALFRED's `initial_state.pddl`, the
//! `pddl_problem` of a `game.tw-pddl`): object declarations, the initial facts and the goal
//! formula. Names are lower-cased on reading, as Fast Downward does, because the real engine's
//! entity names, numbering and list order all derive from the lower-cased ids.
//!
//! The s-expressions come from the crate's one reader, `env::pddl::sexpr` (every top-level
//! expression kept, since ALFRED files may put the goal after `(define ...)`), which refuses
//! lists nested deeper than [`MAX_DEPTH`]: the goal compiler and `Drop` recurse over the tree.

use super::error::AlfworldError;
use crate::env::pddl::sexpr::{self, PddlError};
pub use crate::env::pddl::sexpr::{Sexpr, MAX_DEPTH};

/// Every top-level expression of `text` (lower-cased, `;` comments dropped).
pub fn parse_sexprs(text: &str) -> Result<Vec<Sexpr>, AlfworldError> {
    sexpr::parse_all(text).map_err(|e: PddlError| AlfworldError::Pddl(e.to_string()))
}

/// The keyword heading a list, such as `:init` in `(:init ...)`.
fn head(e: &Sexpr) -> Option<&str> {
    e.list().and_then(|l| l.first()).and_then(Sexpr::atom)
}

/// The parts of a PDDL problem the game needs.
#[derive(Debug, Clone, Default)]
pub struct Problem {
    /// Declared objects with their PDDL type, in declaration order.
    pub objects: Vec<(String, String)>,
    /// Initial atoms: predicate followed by arguments. Numeric fluents are dropped.
    pub init: Vec<Vec<String>>,
    pub goal: Option<Sexpr>,
}

/// Reads a problem. Accepts ALFRED's layout, where the goal follows the `(:init ...)` block inside
/// `(define ...)`, and tolerates a goal written after the closing parenthesis.
pub fn parse_problem(text: &str) -> Result<Problem, AlfworldError> {
    let top = parse_sexprs(text)?;
    let mut problem = Problem::default();
    let mut saw_define = false;
    let mut sections: Vec<&Sexpr> = Vec::new();
    for e in &top {
        match head(e) {
            Some("define") => {
                saw_define = true;
                sections.extend(e.list().unwrap_or(&[]).iter().skip(1));
            }
            Some(h) if h.starts_with(':') => sections.push(e),
            _ => {}
        }
    }
    if !saw_define {
        return Err(AlfworldError::Pddl("no '(define (problem ...) ...)' found".into()));
    }
    let mut saw_init = false;
    for s in sections {
        let items = s.list().unwrap_or(&[]);
        match head(s) {
            Some(":objects") => problem.objects.extend(typed_names(&items[1..])),
            Some(":init") => {
                saw_init = true;
                for fact in &items[1..] {
                    let Some(parts) = fact.list() else { continue };
                    if parts.first().and_then(Sexpr::atom) == Some("=") {
                        continue; // (= (total-cost) 0) and other numeric fluents
                    }
                    let atoms: Option<Vec<String>> = parts.iter().map(|p| p.atom().map(str::to_string)).collect();
                    match atoms {
                        Some(a) if !a.is_empty() => problem.init.push(a),
                        _ => return Err(AlfworldError::Pddl("an initial fact is not a flat atom".into())),
                    }
                }
            }
            Some(":goal") => problem.goal = items.get(1).cloned(),
            _ => {}
        }
    }
    if !saw_init {
        return Err(AlfworldError::Pddl("the problem has no (:init ...) section".into()));
    }
    Ok(problem)
}

/// `a b - type c - other` → [(a, type), (b, type), (c, other)]; untyped names get `object`.
pub fn typed_names(items: &[Sexpr]) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut pending: Vec<String> = Vec::new();
    let mut i = 0;
    while i < items.len() {
        let Some(a) = items[i].atom() else {
            i += 1;
            continue;
        };
        if a == "-" {
            let ty = items.get(i + 1).and_then(Sexpr::atom).unwrap_or("object").to_string();
            out.extend(pending.drain(..).map(|n| (n, ty.clone())));
            i += 2;
        } else {
            pending.push(a.to_string());
            i += 1;
        }
    }
    out.extend(pending.into_iter().map(|n| (n, "object".to_string())));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_alfred_layout() {
        let p = parse_problem(
            "(define (problem p)\n(:domain alfred)\n(:objects agent1 - agent Apple_bar_1 - object)\n\
             (:init (= (total-cost) 0) (atLocation agent1 loc_bar_1))\n(:goal (and (holds agent1 apple_bar_1)))\n)",
        )
        .unwrap();
        assert_eq!(p.objects[1], ("apple_bar_1".into(), "object".into()));
        assert_eq!(p.init, vec![vec!["atlocation".to_string(), "agent1".into(), "loc_bar_1".into()]]);
        assert!(p.goal.is_some());
    }

    #[test]
    fn deep_nesting_is_one_sentence() {
        let deep = format!("(define (problem p) (:init) (:goal {}{}))", "(".repeat(100_000), ")".repeat(100_000));
        let e = parse_problem(&deep).unwrap_err().to_string();
        assert!(e.starts_with("malformed PDDL problem: line 1, column "), "{e}");
        assert!(e.ends_with(&format!("lists are nested deeper than {MAX_DEPTH} levels")), "{e}");
        let at_limit = format!("{}{}", "(".repeat(MAX_DEPTH), ")".repeat(MAX_DEPTH));
        assert_eq!(parse_sexprs(&at_limit).unwrap().len(), 1);
    }

    #[test]
    fn truncated_problem_is_one_sentence() {
        let e = parse_problem("(define (problem p)\n(:init (a b)").unwrap_err();
        assert!(e.to_string().contains("truncated"), "{e}");
    }
}
