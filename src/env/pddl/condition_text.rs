//! A lifted condition written back as PDDL text, with an action's parameters replaced by the
//! objects: for the sentence of a refused step and a goal the clean dialect cannot word.

use super::ast::{Condition, Term};
use super::task::{ObjId, Task};

/// A condition as PDDL text with the action's parameters replaced by the objects.
pub fn pddl_text(task: &Task, cond: &Condition, objects: &[ObjId]) -> String {
    let mut names: Vec<String> = objects.iter().map(|&o| task.objects[o as usize].clone()).collect();
    let mut out = String::new();
    write_pddl(cond, &mut names, &mut out);
    out
}

fn write_term(term: &Term, names: &[String], out: &mut String) {
    out.push(' ');
    match term {
        Term::Param(i) => out.push_str(names.get(*i).map(String::as_str).unwrap_or("?")),
        Term::Const(c) => out.push_str(c),
    }
}

fn write_pddl(cond: &Condition, names: &mut Vec<String>, out: &mut String) {
    let list = |keyword: &str, parts: &[Condition], names: &mut Vec<String>, out: &mut String| {
        out.push('(');
        out.push_str(keyword);
        for p in parts {
            out.push(' ');
            write_pddl(p, names, out);
        }
        out.push(')');
    };
    match cond {
        Condition::Atom(pattern) => {
            out.push('(');
            out.push_str(&pattern.predicate);
            pattern.args.iter().for_each(|t| write_term(t, names, out));
            out.push(')');
        }
        Condition::Not(inner) => list("not", std::slice::from_ref(inner.as_ref()), names, out),
        Condition::And(parts) => list("and", parts, names, out),
        Condition::Or(parts) => list("or", parts, names, out),
        Condition::Equal(a, b) => {
            out.push_str("(=");
            write_term(a, names, out);
            write_term(b, names, out);
            out.push(')');
        }
        Condition::Forall(vars, body) | Condition::Exists(vars, body) => {
            out.push_str(if matches!(cond, Condition::Forall(..)) { "(forall (" } else { "(exists (" });
            let vars_text: Vec<String> = vars.iter().map(|v| if v.ty == "object" { v.name.clone() } else { format!("{} - {}", v.name, v.ty) }).collect();
            out.push_str(&vars_text.join(" "));
            out.push_str(") ");
            let depth = names.len();
            names.extend(vars.iter().map(|v| v.name.clone()));
            write_pddl(body, names, out);
            names.truncate(depth);
            out.push(')');
        }
    }
}
