//! The shipped environments: problem files are exactly what the seeded generator produces,
//! every problem is solvable (the planner's plan replays validly to the goal in both dialects),
//! the default split is sound and each in-context example replays exactly.

use learnact::agent::{agent_messages, EnvParts};
use learnact::env::catalog::{self, Selection};
use learnact::env::pddl::{generate, planner, PddlEnv};
use learnact::env::{Dialect, Environment};
use learnact::run::events::Library;

#[test]
fn checked_in_problems_match_the_generator() {
    for env in catalog::builtin().iter().filter(|e| e.is_pddl()) {
        let generated = generate::problem_set(&env.config.name).expect("a generator for every shipped domain");
        let shipped: Vec<(&str, &str)> = env.problems.iter().map(|(n, t)| (n.as_str(), *t)).collect();
        let expected: Vec<(&str, &str)> = generated.iter().map(|g| (g.name.as_str(), g.pddl.as_str())).collect();
        assert_eq!(shipped, expected, "envs/{}/problems differs from the generator; regenerate it", env.config.name);
    }
}

#[test]
fn every_shipped_problem_is_solvable_in_both_dialects() {
    for env in catalog::builtin().iter().filter(|e| e.is_pddl()) {
        assert!(env.problems.len() >= 20, "{} has {} problems", env.config.name, env.problems.len());
        for (name, _) in &env.problems {
            let sel = |dialect| Selection { env: Some(env.config.name.clone()), problem: Some(name.clone()), dialect, ..Default::default() };
            let opened = catalog::open(&sel(Dialect::Clean)).unwrap();
            let plan = planner::plan(&opened.pddl().unwrap().task, 200_000).unwrap_or_else(|e| panic!("{}/{name}: {e}", env.config.name));
            let lines: Vec<String> = plan.iter().map(|&a| opened.pddl().unwrap().call_text(a)).collect();
            for dialect in [Dialect::Clean, Dialect::Learnact] {
                let opened = catalog::open(&sel(dialect)).unwrap();
                let mut e = PddlEnv::new(opened.pddl().unwrap().clone());
                e.reset();
                assert!(!e.success(), "{}/{name}: the goal must not hold initially", env.config.name);
                let mut quirk = false;
                for (i, (line, &action)) in lines.iter().zip(&plan).enumerate() {
                    let r = e.step(line);
                    // The original cannot parse an action whose only applicable grounding repeats
                    // an object (barman's empty-shaker from l0 to l0); only that may fail there.
                    if !r.valid && dialect == Dialect::Learnact && opened.pddl().unwrap().task.actions[action as usize].has_repeated_args() {
                        quirk = true;
                        break;
                    }
                    assert!(r.valid, "{}/{name} ({dialect}) step {} {line}: {}", env.config.name, i + 1, r.observation);
                }
                if !quirk {
                    assert!(e.success() && e.progress() == 1.0, "{}/{name} ({dialect}) not solved", env.config.name);
                }
            }
        }
    }
}

#[test]
fn default_split_is_three_distinct_shipped_problems() {
    for env in catalog::builtin().iter().filter(|e| e.is_pddl()) {
        let train = &env.config.train;
        assert_eq!(train.len(), 3, "{}", env.config.name);
        for t in train {
            assert!(env.problem(t).is_some(), "{}: training problem {t} is not shipped", env.config.name);
        }
        let mut sorted = train.clone();
        sorted.dedup();
        assert_eq!(sorted.len(), 3);
        assert_eq!(env.test_problems().len(), env.problems.len() - 3);
    }
}

#[test]
fn basic_actions_have_documentation_and_every_predicate_a_sentence() {
    for env in catalog::builtin().iter().filter(|e| e.is_pddl()) {
        let opened = catalog::open(&Selection { env: Some(env.config.name.clone()), ..Default::default() }).unwrap();
        let e = opened.environment();
        for a in e.basic_actions() {
            assert!(!a.doc.is_empty(), "{}: {} has no doc", env.config.name, a.name);
        }
        for p in &opened.pddl().unwrap().task.domain.predicates {
            assert!(env.config.clean.predicates.contains_key(&p.name), "{}: predicate {} has no clean sentence", env.config.name, p.name);
        }
        assert!(!env.config.instruction.trim().is_empty() && !env.config.system.trim().is_empty());
    }
}

/// The example trajectory in `env.toml` is real: replaying its actions on its problem gives
/// exactly its observations.
#[test]
fn in_context_examples_replay_exactly() {
    for env in catalog::builtin().iter().filter(|e| e.is_pddl()) {
        let example = &env.config.example;
        assert!(!example.trim().is_empty(), "{} has no example", env.config.name);
        let problem = env.config.example_problem.clone();
        let opened = catalog::open(&Selection { env: Some(env.config.name.clone()), problem: Some(problem.clone()), ..Default::default() }).unwrap();
        let mut e = opened.environment();
        let start = e.reset();
        let mut lines = example.lines().filter(|l| !l.trim().is_empty());
        assert_eq!(lines.next(), Some(format!("Goal: {}", start.goal).as_str()), "{}", env.config.name);
        assert_eq!(lines.next(), Some(format!("Observation: {}", start.observation).as_str()), "{}", env.config.name);
        let mut steps = 0;
        while let Some(action) = lines.next() {
            let action = action.strip_prefix("Action: ").unwrap_or_else(|| panic!("{}: expected an Action line, got {action}", env.config.name));
            let r = e.step(action);
            let obs = lines.next().expect("an observation after each action");
            assert_eq!(obs, format!("Observation: {}", r.observation), "{} after {action}", env.config.name);
            steps += 1;
        }
        assert!(steps >= 2 && e.success(), "{}: the example should reach the goal", env.config.name);
    }
}

/// The ReAct example of every shipped environment is its Act example with thoughts: every
/// thought lands before an action and is answered "OK.", and taking the thoughts out gives the
/// Act example back, so the replay check above covers its actions too.
#[test]
fn react_examples_are_the_act_examples_with_thoughts() {
    for env in catalog::builtin().iter() {
        let name = &env.config.name;
        let parts = EnvParts::from_config(&env.config);
        assert!(!env.config.react_thoughts.is_empty(), "{name} has no ReAct thoughts");
        let lines: Vec<&str> = parts.react_example.lines().collect();
        let mut rest = Vec::new();
        let mut thoughts = 0;
        let mut i = 0;
        while i < lines.len() {
            if lines[i].starts_with("Think: ") {
                assert_eq!(lines.get(i + 1), Some(&"Observation: OK."), "{name}: a thought is answered OK.");
                assert!(lines.get(i + 2).is_some_and(|l| l.starts_with("Action: ") || l.starts_with("Think: ")), "{name}: a thought comes before an action");
                thoughts += 1;
                i += 2;
            } else {
                rest.push(lines[i]);
                i += 1;
            }
        }
        assert_eq!(thoughts, env.config.react_thoughts.len(), "{name}: every thought is placed (none past the last action)");
        assert_eq!(rest.join("\n"), parts.example, "{name}");
        let user = |react| agent_messages(&parts, &Library::default(), "a goal", "a state", &[], react, 10).unwrap()[1].content.clone();
        assert!(user(true).contains(env.config.react_thoughts[0].text.trim()), "{name}: the ReAct prompt shows the thoughts");
        assert!(!user(false).contains("Think: "), "{name}: the Act prompt has no thoughts");
    }
}

/// The Reflexion learner's worked example is a real failed attempt: replaying its actions on
/// the example problem gives exactly its observations and does not reach the goal, and a plan
/// follows it.
#[test]
fn reflexion_examples_replay_and_fail() {
    // An MCP-tools environment's examples replay against its real server (`git_tools.rs`).
    for env in catalog::builtin().iter().filter(|e| e.kind != catalog::EnvKind::McpTools) {
        let name = &env.config.name;
        let example = env.config.reflexion_example.trim();
        let (attempt, plan) = example.split_once("\nThe task was not completed.\nPlan: ").unwrap_or_else(|| panic!("{name}: an attempt, then the plan"));
        assert!(plan.split_whitespace().count() >= 10, "{name}: a plan of some sentences");
        let problem = env.config.example_problem.clone();
        let opened = catalog::open(&Selection { env: Some(name.clone()), problem: Some(problem), ..Default::default() }).unwrap();
        let mut e = opened.environment();
        let start = e.reset();
        let mut lines = attempt.lines();
        assert_eq!(lines.next(), Some(format!("Goal: {}", start.goal).as_str()), "{name}");
        // The household game states the task after the room; the trajectories show it as the goal.
        let room = start.observation.split("\n\nYour task is to:").next().unwrap_or_default();
        assert_eq!(lines.next(), Some(format!("Observation: {room}").as_str()), "{name}");
        let mut steps = 0;
        while let Some(action) = lines.next() {
            let action = action.strip_prefix("Action: ").unwrap_or_else(|| panic!("{name}: expected an Action line, got {action}"));
            let r = e.step(action);
            assert_eq!(lines.next(), Some(format!("Observation: {}", r.observation).as_str()), "{name} after {action}");
            steps += 1;
        }
        assert!(steps >= 3 && !e.success(), "{name}: the attempt takes some steps and fails");
    }
}
