//! Observation and goal text for PDDL states in both dialects. Each atom's sentence is rendered
//! once per task and the atoms are ordered once, so a step only concatenates the sentences of the
//! atoms that hold.

use std::cmp::Ordering;
use std::collections::BTreeMap;
use std::sync::LazyLock;

use serde::Deserialize;

use super::spec::PddlSpec;
use super::task::{AtomId, State, Task};
use crate::env::Dialect;

/// Fixed strings and templates of the original environment (`envs/pddl/learnact-text.toml`).
#[derive(Debug, Deserialize)]
pub struct LearnactText {
    pub goal_prefix: String,
    pub goal_suffix: String,
    pub parse_failure: String,
    pub no_effect: String,
    pub python_error: String,
    /// What the original harness says when a learned call leaves the observation as it was.
    pub unchanged: String,
    pub valid_actions_prefix: String,
    pub templates: BTreeMap<String, String>,
}

#[allow(clippy::expect_used, reason = "an embedded file, read by the unit tests")]
pub static LEARNACT: LazyLock<LearnactText> =
    LazyLock::new(|| toml::from_str(include_str!("../../../envs/pddl/learnact-text.toml")).expect("envs/pddl/learnact-text.toml is valid"));

/// Python's `template.format(*args)` for automatic `{}` fields; surplus arguments are ignored.
pub fn py_format(template: &str, args: &[&str]) -> String {
    let mut out = String::with_capacity(template.len() + 16);
    let mut rest = template;
    let mut next = 0;
    while let Some(i) = rest.find("{}") {
        out.push_str(&rest[..i]);
        out.push_str(args.get(next).copied().unwrap_or(""));
        next += 1;
        rest = &rest[i + 2..];
    }
    out.push_str(rest);
    out
}

/// Fills `{0}`, `{1}`, … with the arguments.
pub fn indexed_format(template: &str, args: &[&str]) -> String {
    let mut out = template.to_string();
    for (i, a) in args.iter().enumerate().rev() {
        out = out.replace(&format!("{{{i}}}"), a);
    }
    out
}

/// Python's `str.capitalize()`: first character upper case, all the others lower case.
pub fn capitalize(s: &str) -> String {
    let mut chars = s.chars();
    match chars.next() {
        None => String::new(),
        Some(first) => first.to_uppercase().chain(chars.flat_map(char::to_lowercase)).collect(),
    }
}

/// Orders strings ignoring case, with embedded numbers compared by value (`ball2` before
/// `ball10`).
/// A run of ASCII digits without its leading zeros, as bytes.
fn trim_zeros(digits: &[u8]) -> &[u8] {
    let zeros = digits.iter().take_while(|&&c| c == b'0').count();
    &digits[zeros..]
}

pub fn natural_cmp(a: &str, b: &str) -> Ordering {
    let (la, lb) = (a.to_ascii_lowercase(), b.to_ascii_lowercase());
    let (mut x, mut y) = (la.as_bytes(), lb.as_bytes());
    loop {
        match (x.first(), y.first()) {
            (None, None) => return a.cmp(b),
            (None, _) => return Ordering::Less,
            (_, None) => return Ordering::Greater,
            (Some(c), Some(d)) if c.is_ascii_digit() && d.is_ascii_digit() => {
                let xn = x.iter().take_while(|c| c.is_ascii_digit()).count();
                let yn = y.iter().take_while(|c| c.is_ascii_digit()).count();
                // ASCII digits, so the bytes compare as the text would.
                let xs = trim_zeros(&x[..xn]);
                let ys = trim_zeros(&y[..yn]);
                let ord = xs.len().cmp(&ys.len()).then_with(|| xs.cmp(ys));
                if ord != Ordering::Equal {
                    return ord;
                }
                x = &x[xn..];
                y = &y[yn..];
            }
            (Some(c), Some(d)) => {
                if c != d {
                    return c.cmp(d);
                }
                x = &x[1..];
                y = &y[1..];
            }
        }
    }
}

fn atom_args(task: &Task, atom: AtomId) -> (String, Vec<&str>) {
    let (pred, args) = &task.atoms[atom as usize];
    let name = task.domain.predicates[*pred as usize].name.clone();
    (name, args.iter().map(|&o| task.objects[o as usize].as_str()).collect())
}

/// The original environment's sentence for an atom or an action literal, before capitalisation.
pub fn learnact_literal(name: &str, args: &[&str]) -> String {
    match LEARNACT.templates.get(name) {
        Some(t) => py_format(t, args),
        None => {
            let mut s = name.to_string();
            s.push(' ');
            s.push_str(&args.join(" "));
            s
        }
    }
}

/// Our sentence for an atom: the domain's template, or `name(arg, …)` for domains without one.
pub fn clean_literal(spec: &PddlSpec, name: &str, args: &[&str]) -> String {
    match spec.clean.get(name) {
        Some(t) => indexed_format(t, args),
        None if args.is_empty() => format!("{name}."),
        None => format!("{name}({}).", args.join(", ")),
    }
}

/// Pre-rendered sentences of every atom in display order.
#[derive(Debug, Clone)]
pub struct StateText {
    texts: Vec<String>,
    order: Vec<AtomId>,
    /// `order` without the atoms stated in the first observation only.
    order_after_reset: Vec<AtomId>,
    pub goal: String,
}

impl StateText {
    pub fn new(task: &Task, spec: &PddlSpec, dialect: Dialect) -> StateText {
        let n = task.atoms.len();
        let mut texts = Vec::with_capacity(n);
        let mut shown = Vec::with_capacity(n);
        for atom in 0..n as AtomId {
            let (name, args) = atom_args(task, atom);
            match dialect {
                Dialect::Learnact => {
                    texts.push(capitalize(&learnact_literal(&name, &args)));
                    shown.push(atom);
                }
                Dialect::Clean => {
                    texts.push(clean_literal(spec, &name, &args));
                    if !spec.hidden.contains(&name) {
                        shown.push(atom);
                    }
                }
            }
        }
        let goal = match dialect {
            Dialect::Learnact => {
                let mut goals: Vec<String> = task
                    .goal
                    .iter()
                    .map(|&g| {
                        let (name, args) = atom_args(task, g);
                        learnact_literal(&name, &args)
                    })
                    .collect();
                goals.sort();
                format!("{}{}", LEARNACT.goal_prefix, goals.join(", "))
            }
            Dialect::Clean => clean_goal_sentence(&clean_goal_conjuncts(task, spec, &texts, |_| true, |_| true)),
        };
        match dialect {
            Dialect::Learnact => shown.sort_by(|&a, &b| texts[a as usize].cmp(&texts[b as usize])),
            Dialect::Clean => shown.sort_by(|&a, &b| natural_cmp(&texts[a as usize], &texts[b as usize])),
        }
        let order_after_reset = match dialect {
            Dialect::Clean if !spec.stated_once.is_empty() => {
                shown.iter().copied().filter(|&a| !spec.stated_once.contains(&task.domain.predicates[task.atoms[a as usize].0 as usize].name)).collect()
            }
            _ => shown.clone(),
        };
        StateText { texts, order: shown, order_after_reset, goal }
    }

    /// The atoms an observation after a step may state, in display order.
    pub fn after_step_order(&self) -> &[AtomId] {
        &self.order_after_reset
    }

    /// The text of every atom that holds after a step: static facts stated at the reset are
    /// not repeated.
    pub fn render_after_step(&self, state: &State, capacity: usize) -> String {
        self.render_order(&self.order_after_reset, state, capacity)
    }

    /// The text of every atom that holds, in display order.
    pub fn render(&self, state: &State) -> String {
        self.render_with_capacity(state, 512)
    }

    pub fn render_with_capacity(&self, state: &State, capacity: usize) -> String {
        self.render_order(&self.order, state, capacity)
    }

    fn render_order(&self, order: &[AtomId], state: &State, capacity: usize) -> String {
        let mut out = String::with_capacity(capacity);
        for &atom in order {
            if state.contains(atom) {
                if !out.is_empty() {
                    out.push(' ');
                }
                out.push_str(&self.texts[atom as usize]);
            }
        }
        out
    }

    /// The text of every atom that holds, in the task's own atom order.
    pub fn render_unsorted(&self, state: &State) -> String {
        state.iter().map(|a| self.texts[a as usize].as_str()).collect::<Vec<_>>().join(" ")
    }

    /// The goal's conjuncts that do not hold in `state`, worded and ordered as the goal
    /// sentence words them (clean dialect).
    pub fn goal_left(&self, task: &Task, spec: &PddlSpec, state: &State) -> Vec<String> {
        clean_goal_conjuncts(task, spec, &self.texts, |g| !state.contains(g), |i| task.goal_conditions.get(i).is_some_and(|c| !c.holds(state)))
    }

    pub fn atom_text(&self, atom: AtomId) -> &str {
        &self.texts[atom as usize]
    }
}

/// Lower-cases the first letter, for a sentence used inside another one.
pub fn lower_first(s: &str) -> String {
    let mut chars = s.chars();
    match chars.next() {
        Some(c) => c.to_lowercase().chain(chars).collect(),
        None => String::new(),
    }
}

/// The goal's conjuncts in the clean dialect's words, in the goal sentence's order: its atoms
/// (`atom_texts` by atom) in natural order, then its other conditions in the problem's order.
/// `keep_atom` and `keep_other` (by the index of `task.goal_conditions`) choose which: all of
/// them for the sentence, those not holding for the goal left.
pub(super) fn clean_goal_conjuncts(
    task: &Task,
    spec: &PddlSpec,
    atom_texts: &[String],
    keep_atom: impl Fn(AtomId) -> bool,
    keep_other: impl Fn(usize) -> bool,
) -> Vec<String> {
    let mut goals: Vec<String> = task.goal.iter().filter(|&&g| keep_atom(g)).map(|&g| lower_first(atom_texts[g as usize].trim_end_matches('.'))).collect();
    goals.sort_by(|a, b| natural_cmp(a, b));
    goals.dedup();
    // Conjuncts beyond positive atoms (negations, quantifiers, disjunctions) are part of the
    // goal too; they keep the problem's order after the atoms.
    let others = task.problem.goal_conditions.iter().enumerate().filter(|(i, _)| keep_other(*i));
    goals.extend(others.map(|(_, c)| goal_condition_text(task, spec, c)));
    goals
}

/// A goal conjunct that is not a positive atom, in the clean dialect's words: a negated fact as
/// a sentence, anything else as the problem writes it.
fn goal_condition_text(task: &Task, spec: &PddlSpec, cond: &super::ast::Condition) -> String {
    use super::ast::{Condition, Term};
    if let Condition::Not(inner) = cond {
        if let Condition::Atom(p) = inner.as_ref() {
            let args: Vec<&str> = p.args.iter().map(|t| if let Term::Const(c) = t { c.as_str() } else { "?" }).collect();
            return format!("it is not the case that {}", lower_first(clean_literal(spec, &p.predicate, &args).trim_end_matches('.')));
        }
    }
    format!("{} holds", super::condition_text::pddl_text(task, cond, &[]))
}

fn clean_goal_sentence(goals: &[String]) -> String {
    match goals {
        [] => "The goal is already reached: it has no conditions.".to_string(),
        [one] => format!("The goal is that {one}."),
        [a, b] => format!("The goal is that {a} and {b}."),
        [init @ .., last] => format!("The goal is that {}, and {last}.", init.join(", ")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn python_string_helpers() {
        assert_eq!(py_format("{} is on {}.", &["b1", "b2", "extra"]), "b1 is on b2.");
        assert_eq!(py_format("You are holding {}. ", &["right", "shot1"]), "You are holding right. ");
        assert_eq!(capitalize("the-hub1 is free. "), "The-hub1 is free. ");
        assert_eq!(capitalize("b2 is on B3."), "B2 is on b3.");
        assert_eq!(indexed_format("{1} under {0}", &["a", "b"]), "b under a");
    }

    #[test]
    fn natural_order() {
        let mut v = vec!["ball10 x", "ball2 x", "ball1 x", "b"];
        v.sort_by(|a, b| natural_cmp(a, b));
        assert_eq!(v, ["b", "ball1 x", "ball2 x", "ball10 x"]);
    }

    #[test]
    fn learnact_table_has_original_sentences() {
        assert_eq!(LEARNACT.templates["clear"], "The {} is clear.");
        assert_eq!(learnact_literal("handempty", &["left"]), "handempty left");
    }
}
