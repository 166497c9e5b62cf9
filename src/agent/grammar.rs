//! GBNF grammars over the agent's line, for servers that constrain decoding with one
//! (llama.cpp's and llama-cpp-python's `grammar` field, vLLM's structured outputs): the line can
//! only be `Action: ` and a call of a basic action or a learned function, with the problem's
//! objects quoted and the right number of arguments (ReAct's agent may write a `Think:` line
//! instead, or before it). With the valid actions offered, a basic action must be one of those
//! valid now. The grammar only shapes the line; the episode still parses and runs it as any
//! other reply, so a server that ignores the grammar changes nothing here.

use std::collections::BTreeSet;

use crate::env::pddl::PddlWorld;
use crate::env::{Call, Value};
use crate::llm::types::gbnf_literal as literal;
use crate::shared::Library;

/// What the agent may call, and with which arguments.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct CallVocabulary {
    pub basic: Vec<BasicCall>,
    pub learned: Vec<LearnedCall>,
    /// The problem's objects, for a learned function's arguments; `None`: any quoted text
    /// (environments whose objects the agent has not all been shown, such as the household
    /// game, where listing them would tell what the agent has not seen).
    pub objects: Option<Vec<String>>,
}

/// A basic action and, per parameter, the objects it may take (`None`: any quoted text).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BasicCall {
    pub name: String,
    pub params: Vec<Option<Vec<String>>>,
}

/// A learned function: how many arguments it needs, and how many more it may take.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LearnedCall {
    pub name: String,
    pub required: usize,
    pub optional: usize,
    /// Takes any number more (`*pairs`).
    pub variadic: bool,
}

/// The form of the agent's turn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LineShape {
    /// `Action: <call>`.
    Act,
    /// `Think: <text>`, or `Action: <call>`, or a thought and then the action on the next line.
    React,
}

impl CallVocabulary {
    /// The calls of a PDDL problem: each parameter of a basic action takes the objects that
    /// some grounding of the action gives it (so its type's objects); a learned function takes
    /// any of the problem's objects.
    pub fn for_pddl(world: &PddlWorld, library: &Library) -> CallVocabulary {
        let task = &world.task;
        let basic = world
            .actions
            .iter()
            .enumerate()
            .map(|(schema, spec)| {
                let mut per_param: Vec<BTreeSet<&str>> = vec![BTreeSet::new(); spec.params.len()];
                for &id in task.actions_of_schema.get(schema).map(Vec::as_slice).unwrap_or_default() {
                    for (slot, &obj) in per_param.iter_mut().zip(&task.actions[id as usize].args) {
                        slot.insert(task.objects[obj as usize].as_str());
                    }
                }
                let params = per_param.into_iter().map(|s| Some(s.into_iter().map(str::to_string).collect())).collect();
                BasicCall { name: spec.name.clone(), params }
            })
            .collect();
        CallVocabulary { basic, learned: learned_calls(library), objects: Some(task.objects.clone()) }
    }

    /// The calls of an environment known only by its basic actions: any quoted text for
    /// every argument.
    pub fn open(actions: &[crate::env::ActionSpec], library: &Library) -> CallVocabulary {
        let basic = actions.iter().map(|a| BasicCall { name: a.name.clone(), params: vec![None; a.params.len()] }).collect();
        CallVocabulary { basic, learned: learned_calls(library), objects: None }
    }
}

/// The library's functions with their arity, read from their `def` lines.
pub fn learned_calls(library: &Library) -> Vec<LearnedCall> {
    library
        .actions
        .iter()
        .map(|a| {
            let signature = super::signature(a);
            let inner = signature.split_once('(').map_or("", |(_, rest)| rest.trim_end_matches(')'));
            // `*args`, `**kwargs` and keyword-only markers take nothing the grammar writes.
            let params: Vec<&str> = inner.split(',').map(str::trim).filter(|p| !p.is_empty() && !p.starts_with('*')).collect();
            let optional = params.iter().filter(|p| p.contains('=')).count();
            // A bare `*` only marks keyword-only parameters; `*name` takes more positions.
            let variadic = inner.split(',').map(str::trim).any(|p| p.len() > 1 && p.starts_with('*') && !p.starts_with("**"));
            LearnedCall { name: a.name.clone(), required: params.len() - optional, optional, variadic }
        })
        .collect()
}

/// An argument as a call writes it (`'b1'`), as a GBNF literal.
fn quoted(object: &str) -> String {
    literal(&Value::Str(object.to_string()).to_string())
}

/// Any quoted text without quotes or line breaks inside.
const ANY_TEXT: &str = "any-text ::= \"'\" [^'\\\\\\n]* \"'\"";

/// The grammar of the agent's line. `valid`: the basic actions valid now, when they are
/// offered; then a basic action can only be one of them (a learned call stays open).
pub fn action_grammar(vocab: &CallVocabulary, valid: Option<&[String]>, shape: LineShape) -> String {
    let mut rules: Vec<String> = Vec::new();
    let mut calls: Vec<String> = Vec::new();
    let mut any_text = false;
    match valid {
        Some(valid) => calls.extend(valid.iter().map(|v| literal(v))),
        None => {
            for (i, b) in vocab.basic.iter().enumerate() {
                let mut parts = vec![literal(&format!("{}(", b.name))];
                for (j, p) in b.params.iter().enumerate() {
                    if j > 0 {
                        parts.push(literal(", "));
                    }
                    match p {
                        Some(objects) if !objects.is_empty() => {
                            let name = format!("basic{i}-arg{j}");
                            rules.push(format!("{name} ::= {}", objects.iter().map(|o| quoted(o)).collect::<Vec<_>>().join(" | ")));
                            parts.push(name);
                        }
                        _ => {
                            any_text = true;
                            parts.push("any-text".into());
                        }
                    }
                }
                parts.push(literal(")"));
                let name = format!("basic{i}");
                rules.push(format!("{name} ::= {}", parts.join(" ")));
                calls.push(name);
            }
        }
    }
    let object = match &vocab.objects {
        Some(objects) if !objects.is_empty() => {
            if !vocab.learned.is_empty() {
                rules.push(format!("object ::= {}", objects.iter().map(|o| quoted(o)).collect::<Vec<_>>().join(" | ")));
            }
            "object"
        }
        _ => {
            any_text |= !vocab.learned.is_empty();
            "any-text"
        }
    };
    for (i, l) in vocab.learned.iter().enumerate() {
        let mut parts = vec![literal(&format!("{}(", l.name))];
        for j in 0..l.required {
            if j > 0 {
                parts.push(literal(", "));
            }
            parts.push(object.to_string());
        }
        for j in 0..l.optional {
            let sep = if l.required + j > 0 { format!("{} ", literal(", ")) } else { String::new() };
            parts.push(format!("({sep}{object}"));
        }
        parts.push(")?".repeat(l.optional));
        if l.variadic {
            let sep = literal(", ");
            parts.push(if l.required + l.optional > 0 { format!("({sep} {object})*") } else { format!("({object} ({sep} {object})*)?") });
        }
        parts.retain(|p| !p.is_empty());
        parts.push(literal(")"));
        let name = format!("learned{i}");
        rules.push(format!("{name} ::= {}", parts.join(" ")));
        calls.push(name);
    }
    if any_text {
        rules.push(ANY_TEXT.to_string());
    }
    // A vocabulary with nothing to call still has a line to write: an empty call list would be
    // no grammar at all.
    if calls.is_empty() {
        calls.push(literal("wait()"));
    }
    let root = match shape {
        LineShape::Act => "root ::= \"Action: \" call".to_string(),
        LineShape::React => "root ::= thought (\"\\n\" \"Action: \" call)? | \"Action: \" call\nthought ::= \"Think: \" [^\\n]+".to_string(),
    };
    let mut out = vec![root, format!("call ::= {}", calls.join(" | "))];
    out.extend(rules);
    out.join("\n") + "\n"
}

/// Whether `line` is a call the vocabulary allows (the arguments as the grammar writes
/// them): what a grammar-honouring server can send. For tests and checks of replies.
pub fn allows(vocab: &CallVocabulary, valid: Option<&[String]>, line: &str) -> bool {
    let Ok(call) = crate::env::parse_call(line) else { return false };
    let text_args = || call.args.iter().map(|a| if let Value::Str(s) = a { Some(s.as_str()) } else { None }).collect::<Option<Vec<&str>>>();
    let Some(args) = text_args() else { return false };
    if !call.kwargs.is_empty() || (Call { name: call.name.clone(), args: call.args.clone(), kwargs: vec![] }).to_string() != line {
        return false;
    }
    if let Some(l) = vocab.learned.iter().find(|l| l.name == call.name) {
        let known = |a: &&str| vocab.objects.as_ref().is_none_or(|o| o.iter().any(|x| x == *a));
        let fits = args.len() >= l.required && (l.variadic || args.len() <= l.required + l.optional);
        return fits && args.iter().all(known);
    }
    match valid {
        Some(valid) => valid.iter().any(|v| v == line),
        None => vocab.basic.iter().any(|b| {
            b.name == call.name
                && b.params.len() == args.len()
                && b.params.iter().zip(&args).all(|(p, a)| p.as_ref().is_none_or(|objects| objects.iter().any(|o| o == a)))
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shared::LearnedAction;

    fn blockworld() -> std::sync::Arc<PddlWorld> {
        let opened =
            crate::env::catalog::open(&crate::env::catalog::Selection { env: Some("blockworld".into()), problem: Some("p01".into()), ..Default::default() })
                .unwrap();
        opened.pddl().unwrap().clone()
    }

    fn library() -> Library {
        let f = |name: &str, source: &str| LearnedAction { name: name.into(), source: source.into(), description: String::new(), notes: vec![] };
        Library {
            actions: vec![
                f("move_block", "def move_block(block, source, target):\n    Unstack(block, source)\n"),
                f("clear_all", "def clear_all(limit=3):\n    pass\n"),
            ],
            ..Library::default()
        }
    }

    #[test]
    fn the_grammar_names_every_action_with_its_objects_and_every_learned_function() {
        let world = blockworld();
        let vocab = CallVocabulary::for_pddl(&world, &library());
        let g = action_grammar(&vocab, None, LineShape::Act);
        assert!(g.starts_with("root ::= \"Action: \" call\ncall ::= basic0 | basic1 | basic2 | basic3 | learned0 | learned1\n"), "{g}");
        let objects = &world.task.objects;
        assert!(objects.len() >= 3);
        for o in objects {
            assert!(g.contains(&format!("\"'{o}'\"")), "{o} is quoted in {g}");
        }
        assert!(
            g.contains(&format!("learned0 ::= {} object {} object {} object {}", literal("move_block("), literal(", "), literal(", "), literal(")"))),
            "{g}"
        );
        assert!(g.contains(&format!("learned1 ::= {} (object )? {}", literal("clear_all("), literal(")"))), "{g}");
        assert!(!g.contains("any-text"), "a PDDL problem names its objects: {g}");
        assert_eq!(learned_calls(&library())[1], LearnedCall { name: "clear_all".into(), required: 0, optional: 1, variadic: false });
    }

    #[test]
    fn what_the_grammar_allows_is_a_call_of_the_right_arity_over_the_problems_objects() {
        let world = blockworld();
        let vocab = CallVocabulary::for_pddl(&world, &library());
        let o = &world.task.objects;
        assert!(allows(&vocab, None, &format!("Pickup('{}')", o[0])));
        assert!(allows(&vocab, None, &format!("move_block('{}', '{}', '{}')", o[0], o[1], o[2])));
        assert!(allows(&vocab, None, "clear_all()"));
        assert!(!allows(&vocab, None, &format!("Pickup('{}', '{}')", o[0], o[1])), "wrong arity");
        assert!(!allows(&vocab, None, "Pickup('nowhere')"), "unknown object");
        assert!(!allows(&vocab, None, "is_clear('b1')"), "not an action");
        assert!(!allows(&vocab, None, &format!("Pickup(\"{}\")", o[0])), "quoted otherwise than the grammar writes");
        let valid = vec![format!("Pickup('{}')", o[0])];
        assert!(allows(&vocab, Some(&valid), &valid[0]));
        assert!(!allows(&vocab, Some(&valid), &format!("Pickup('{}')", o[1])), "only what is valid now");
        assert!(allows(&vocab, Some(&valid), "clear_all()"), "a learned call stays open");
    }

    #[test]
    fn valid_actions_become_the_only_basic_calls_and_react_may_think_first() {
        let world = blockworld();
        let vocab = CallVocabulary::for_pddl(&world, &Library::default());
        let valid = vec!["Pickup('b1')".to_string(), "Unstack('b2', 'b3')".to_string()];
        let g = action_grammar(&vocab, Some(&valid), LineShape::React);
        assert_eq!(
            g,
            "root ::= thought (\"\\n\" \"Action: \" call)? | \"Action: \" call\nthought ::= \"Think: \" [^\\n]+\ncall ::= \"Pickup('b1')\" | \"Unstack('b2', 'b3')\"\n"
        );
    }

    #[test]
    fn without_object_names_any_quoted_text_is_an_argument_and_literals_are_escaped() {
        let actions = vec![crate::env::ActionSpec {
            name: "goto".into(),
            params: vec![crate::env::ParamSpec { name: "recep".into(), kind: "object".into(), default: None }],
            doc: String::new(),
        }];
        let vocab = CallVocabulary::open(&actions, &library());
        let g = action_grammar(&vocab, None, LineShape::Act);
        assert!(g.contains("basic0 ::= \"goto(\" any-text \")\""), "{g}");
        assert!(g.contains("learned0 ::= \"move_block(\" any-text"), "{g}");
        assert!(g.ends_with(&format!("{ANY_TEXT}\n")), "{g}");
        assert!(allows(&vocab, None, "goto('cabinet 1')"));
        assert_eq!(crate::llm::Grammar::fixed("say \"hi\"\\", crate::llm::GrammarField::Grammar).gbnf, "root ::= \"say \\\"hi\\\"\\\\\"\n");
        let empty = action_grammar(&CallVocabulary::default(), None, LineShape::Act);
        assert!(empty.contains("call ::= \"wait()\""), "{empty}");
    }

    #[test]
    fn a_function_of_star_pairs_takes_any_number_of_objects_and_a_bare_star_takes_none() {
        let f = |name: &str, source: &str| LearnedAction { name: name.into(), source: source.into(), description: String::new(), notes: vec![] };
        let library = Library {
            actions: vec![
                f("put_all_on", "def put_all_on(*pairs):\n    pass\n"),
                f("carry", "def carry(ball, *rooms):\n    pass\n"),
                f("only_keywords", "def only_keywords(block, *, quick=False):\n    pass\n"),
            ],
            ..Library::default()
        };
        let calls = learned_calls(&library);
        assert_eq!(calls[0], LearnedCall { name: "put_all_on".into(), required: 0, optional: 0, variadic: true });
        assert_eq!(calls[1], LearnedCall { name: "carry".into(), required: 1, optional: 0, variadic: true });
        assert_eq!(calls[2], LearnedCall { name: "only_keywords".into(), required: 1, optional: 1, variadic: false });
        let world = blockworld();
        let vocab = CallVocabulary::for_pddl(&world, &library);
        let g = action_grammar(&vocab, None, LineShape::Act);
        let sep = literal(", ");
        assert!(g.contains(&format!("learned0 ::= {} (object ({sep} object)*)? {}", literal("put_all_on("), literal(")"))), "{g}");
        assert!(g.contains(&format!("learned1 ::= {} object ({sep} object)* {}", literal("carry("), literal(")"))), "{g}");
        assert!(allows(&vocab, None, "put_all_on('b2', 'b1', 'b3', 'b2')"));
        assert!(allows(&vocab, None, "put_all_on()"));
        assert!(!allows(&vocab, None, "carry()"), "carry needs its ball");
        assert!(!allows(&vocab, None, "put_all_on('b2', 'nowhere')"), "unknown object");
    }
}
