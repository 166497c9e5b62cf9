//! Property tests that feed the PDDL parser, the call parser and the environments mangled input:
//! none of them may panic, and every PDDL error must point inside the text. CI runs a few hundred
//! cases; for a long fuzzing session raise the count, e.g.
//! `PROPTEST_CASES=3000000 cargo test --release --test fuzz_parsers`.

use learnact::env::catalog;
use learnact::env::pddl::{Domain, PddlEnv, Problem, Task};
use learnact::env::{parse_call, Environment};
use proptest::prelude::*;

fn builtin_sources() -> Vec<(&'static str, &'static str)> {
    catalog::builtin().iter().filter_map(|e| Some((e.domain_text?, e.problems[0].1))).collect()
}

/// An edit of a text: delete a span, duplicate it, or insert a PDDL-ish token.
#[derive(Debug, Clone)]
enum Edit {
    Delete(usize, usize),
    Insert(usize, &'static str),
    Duplicate(usize, usize),
}

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        (any::<usize>(), 0usize..12).prop_map(|(a, n)| Edit::Delete(a, n)),
        (any::<usize>(), prop::sample::select(vec!["(", ")", "?", "-", " ", ":action", "(and", "(not", "?x", "- object", ";", "\n", "é", "\u{0}", ":constants", "either"]))
            .prop_map(|(a, t)| Edit::Insert(a, t)),
        (any::<usize>(), 0usize..40).prop_map(|(a, n)| Edit::Duplicate(a, n)),
    ]
}

fn apply(text: &str, edits: &[Edit]) -> String {
    let mut chars: Vec<char> = text.chars().collect();
    for e in edits {
        let len = chars.len().max(1);
        match *e {
            Edit::Delete(a, n) => {
                let a = a % len;
                let b = (a + n).min(chars.len());
                if a < b {
                    chars.drain(a..b);
                }
            }
            Edit::Insert(a, t) => {
                let a = a % (chars.len() + 1);
                chars.splice(a..a, t.chars());
            }
            Edit::Duplicate(a, n) => {
                let a = a % len;
                let b = (a + n).min(chars.len());
                if a < b {
                    let copy: Vec<char> = chars[a..b].to_vec();
                    chars.splice(b..b, copy);
                }
            }
        }
    }
    chars.into_iter().collect()
}

fn check_error_position(text: &str, line: usize, col: usize) {
    let lines = text.split('\n').count();
    assert!(line >= 1 && line <= lines + 1, "line {line} outside 1..={lines}");
    assert!(col >= 1, "column {col}");
}

/// 256 cases unless `PROPTEST_CASES` asks for more.
fn cases() -> u32 {
    std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(256)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    #[test]
    fn mangled_domains_and_problems_never_panic(which in 0usize..4, edits in prop::collection::vec(edit(), 1..6), on_problem in any::<bool>()) {
        let sources = builtin_sources();
        let (domain_text, problem_text) = sources[which % sources.len()];
        if on_problem {
            let domain = Domain::parse(domain_text).unwrap();
            let mangled = apply(problem_text, &edits);
            match Problem::parse(&mangled, &domain) {
                Ok(p) => {
                    if let Ok(task) = Task::new(domain, p) {
                        prop_assert!(task.atoms.len() >= task.goal.len().min(1));
                    }
                }
                Err(e) => check_error_position(&mangled, e.pos.line, e.pos.col),
            }
        } else {
            let mangled = apply(domain_text, &edits);
            if let Err(e) = Domain::parse(&mangled) {
                check_error_position(&mangled, e.pos.line, e.pos.col);
            }
        }
    }

    #[test]
    fn arbitrary_text_never_panics_the_parsers(s in "\\PC{0,200}") {
        let _ = Domain::parse(&s);
        let _ = parse_call(&s);
    }

    #[test]
    fn arbitrary_action_lines_never_panic_an_environment(lines in prop::collection::vec("[ -~]{0,40}", 1..8), learnact in any::<bool>()) {
        let dialect = if learnact { learnact::env::Dialect::Learnact } else { learnact::env::Dialect::Clean };
        for name in ["blockworld", "barman"] {
            let opened = catalog::open(&catalog::Selection { env: Some(name.into()), dialect, ..Default::default() }).unwrap();
            let mut env = PddlEnv::new(opened.pddl().unwrap().clone());
            for line in &lines {
                let r = env.step(line);
                prop_assert!(!r.observation.is_empty());
                prop_assert!((0.0..=1.0).contains(&r.progress));
            }
        }
    }
}
