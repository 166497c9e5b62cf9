//! Speed of the PDDL environments: a step (with its observation text) and a reset on the
//! largest shipped problems and on the AgentBoard problems of `../shared/data` (when present),
//! and the cost of loading (parse + ground) a problem. The original Python environment's
//! figures for the same AgentBoard problems are in the README.
//!
//! `large_state` is a TPP problem with more than 100,000 ground actions and 1,000 facts that
//! hold: a walk through it step by step, beside two references in the same run: the same
//! steps with the observation written in full after each (how a step worked before it edited
//! the previous text), and pyperplan applying the same operators (with and without writing
//! the sorted state as text), where `python3 -c "import pyperplan"` works (`pip install
//! pyperplan`; `LEARNACT_PYPERPLAN_PYTHON` names another interpreter).

// Measurement and test code may stop at the first surprise.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Arc;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use learnact::env::catalog::{self, Selection};
use learnact::env::pddl::{planner, PddlEnv, PddlWorld};
use learnact::env::{Dialect, Environment};

struct Case {
    label: String,
    selection: Selection,
}

fn largest_shipped(env: &str) -> String {
    let b = catalog::find(env).expect("built-in env");
    b.problems.iter().max_by_key(|(_, text)| text.len()).map(|(n, _)| n.clone()).unwrap()
}

fn cases(dialect: Dialect) -> Vec<Case> {
    let mut out = Vec::new();
    for env in ["blockworld", "gripper", "barman", "tyreworld"] {
        let problem = largest_shipped(env);
        out.push(Case {
            label: format!("{env}/{problem}"),
            selection: Selection { env: Some(env.into()), problem: Some(problem), dialect, ..Default::default() },
        });
    }
    let shared = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/data/agentboard-pddl");
    for (env, problem) in [("blockworld", "problem1"), ("gripper", "prob10"), ("barman", "p10"), ("tyreworld", "p05")] {
        let dir = shared.join(env);
        if !dir.is_dir() {
            eprintln!("skipping agentboard/{env}/{problem}: ../shared/data is absent");
            continue;
        }
        out.push(Case {
            label: format!("agentboard/{env}/{problem}"),
            selection: Selection {
                env: Some(env.into()),
                domain: Some(dir.join("domain.pddl").to_string_lossy().into_owned()),
                problem: Some(dir.join(format!("{problem}.pddl")).to_string_lossy().into_owned()),
                dialect,
                grammar: None,
            },
        });
    }
    out
}

/// The planner's plan written as action lines, to step through.
fn plan_lines(world: &Arc<PddlWorld>) -> Vec<String> {
    planner::plan(&world.task, 500_000).expect("solvable").into_iter().map(|a| world.call_text(a)).collect()
}

fn bench_steps(c: &mut Criterion) {
    for dialect in [Dialect::Learnact, Dialect::Clean] {
        let mut group = c.benchmark_group(format!("step/{dialect}"));
        for case in cases(dialect) {
            let opened = catalog::open(&case.selection).unwrap();
            let lines = plan_lines(opened.pddl().unwrap());
            let mut env = PddlEnv::new(opened.pddl().unwrap().clone());
            group.throughput(Throughput::Elements(lines.len() as u64));
            group.bench_function(BenchmarkId::from_parameter(&case.label), |b| {
                b.iter(|| {
                    env.reset();
                    for line in &lines {
                        std::hint::black_box(env.step(line));
                    }
                })
            });
        }
        group.finish();
    }
}

fn bench_reset(c: &mut Criterion) {
    let mut group = c.benchmark_group("reset+first-step");
    for case in cases(Dialect::Learnact) {
        let opened = catalog::open(&case.selection).unwrap();
        let first = plan_lines(opened.pddl().unwrap()).remove(0);
        let mut env = PddlEnv::new(opened.pddl().unwrap().clone());
        group.bench_function(BenchmarkId::new("warm", &case.label), |b| {
            b.iter(|| {
                env.reset();
                std::hint::black_box(env.step(&first));
            })
        });
        // From the files: parse, ground, reset and the first step, as the original pays on its
        // first step after a reset.
        group.bench_function(BenchmarkId::new("cold", &case.label), |b| {
            b.iter(|| {
                let opened = catalog::open(&case.selection).unwrap();
                let mut env = opened.environment();
                env.reset();
                std::hint::black_box(env.step(&first));
            })
        });
    }
    group.finish();
}

/// Grounding alone (relaxed reachability over the parsed domain and problem).
fn bench_grounding(c: &mut Criterion) {
    use learnact::env::pddl::{Domain, Problem, Task};
    let mut group = c.benchmark_group("ground");
    for case in cases(Dialect::Learnact) {
        let (domain_text, problem_text) = match (&case.selection.domain, &case.selection.problem) {
            (Some(d), Some(p)) => (std::fs::read_to_string(d).unwrap(), std::fs::read_to_string(p).unwrap()),
            _ => {
                let b = catalog::find(case.selection.env.as_deref().unwrap()).unwrap();
                let p = b.problem(case.selection.problem.as_deref().unwrap()).unwrap();
                (b.domain_text.unwrap().to_string(), p.1.to_string())
            }
        };
        let domain = Domain::parse(&domain_text).unwrap();
        let problem = Problem::parse(&problem_text, &domain).unwrap();
        group.bench_function(BenchmarkId::from_parameter(&case.label), |b| b.iter(|| Task::new(domain.clone(), problem.clone()).unwrap()));
    }
    group.finish();
}

/// A TPP problem in the shape of the IPC-5 generator's: every market sells every good, in
/// amounts from 1 to `levels - 1` that a small linear congruential sequence picks, and every
/// place is connected with every other.
fn tpp_problem(markets: usize, trucks: usize, goods: usize, levels: usize) -> String {
    let mut seed: u64 = 12345;
    let mut next = move |n: usize| {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((seed >> 33) as usize) % n
    };
    let places: Vec<String> = std::iter::once("depot1".to_string()).chain((1..=markets).map(|m| format!("market{m}"))).collect();
    let mut objects = String::from("depot1 - depot ");
    objects += &(1..=markets).map(|m| format!("market{m}")).collect::<Vec<_>>().join(" ");
    objects += " - market ";
    objects += &(1..=trucks).map(|t| format!("truck{t}")).collect::<Vec<_>>().join(" ");
    objects += " - truck ";
    objects += &(1..=goods).map(|g| format!("goods{g}")).collect::<Vec<_>>().join(" ");
    objects += " - goods ";
    objects += &(0..levels).map(|l| format!("level{l}")).collect::<Vec<_>>().join(" ");
    objects += " - level";
    let mut init = Vec::new();
    for l in 1..levels {
        init.push(format!("(next level{l} level{})", l - 1));
    }
    for a in &places {
        for b in &places {
            if a != b {
                init.push(format!("(connected {a} {b})"));
            }
        }
    }
    let mut goal = Vec::new();
    for g in 1..=goods {
        for m in 1..=markets {
            init.push(format!("(on-sale goods{g} market{m} level{})", 1 + next(levels - 1)));
            init.push(format!("(ready-to-load goods{g} market{m} level0)"));
        }
        for t in 1..=trucks {
            init.push(format!("(loaded goods{g} truck{t} level0)"));
        }
        init.push(format!("(stored goods{g} level0)"));
        goal.push(format!("(stored goods{g} level1)"));
    }
    for t in 1..=trucks {
        init.push(format!("(at truck{t} depot1)"));
    }
    format!("(define (problem tpp-large) (:domain TPP-Propositional) (:objects {objects}) (:init {}) (:goal (and {})))", init.join(" "), goal.join(" "))
}

/// A walk of `steps` actions from the initial state, each picked among the applicable ones
/// whose objects do not repeat (the `learnact` dialect reads those as the original does).
fn walk(world: &PddlWorld, steps: usize) -> Vec<learnact::env::pddl::task::ActionId> {
    let task = &world.task;
    let mut state = task.init.clone();
    let mut seed: u64 = 99;
    let mut out = Vec::new();
    for _ in 0..steps {
        let choices: Vec<_> = task.applicable(&state).filter(|&a| !task.actions[a as usize].has_repeated_args()).collect();
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        let a = choices[((seed >> 33) as usize) % choices.len()];
        state = task.actions[a as usize].apply(&state);
        out.push(a);
    }
    out
}

/// pyperplan's operator name for a ground action: `(drive truck1 depot1 market1)`.
fn pyperplan_name(world: &PddlWorld, action: learnact::env::pddl::task::ActionId) -> String {
    let task = &world.task;
    let a = &task.actions[action as usize];
    let mut parts = vec![task.domain.actions[a.schema].name.to_lowercase()];
    parts.extend(a.args.iter().map(|&o| task.objects[o as usize].to_lowercase()));
    format!("({})", parts.join(" "))
}

/// A pyperplan process that runs the walk once per request.
struct Pyperplan {
    child: std::process::Child,
    out: BufReader<std::process::ChildStdout>,
}

impl Pyperplan {
    fn start(domain: &Path, problem: &Path, walk: &Path) -> Option<Pyperplan> {
        let python = std::env::var("LEARNACT_PYPERPLAN_PYTHON").unwrap_or_else(|_| "python3".into());
        let probe = Command::new(&python).args(["-c", "import pyperplan"]).stderr(Stdio::null()).status().ok()?;
        if !probe.success() {
            return None;
        }
        let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/data/pyperplan_steps.py");
        let mut child = Command::new(&python).arg(script).args([domain, problem, walk]).stdin(Stdio::piped()).stdout(Stdio::piped()).spawn().ok()?;
        let mut out = BufReader::new(child.stdout.take()?);
        let mut ready = String::new();
        out.read_line(&mut ready).ok()?;
        eprintln!("pyperplan: {}", ready.trim());
        ready.starts_with("ready").then_some(Pyperplan { child, out })
    }

    fn run(&mut self, command: &str) -> String {
        self.child.stdin.as_mut().unwrap().write_all(format!("{command}\n").as_bytes()).unwrap();
        let mut line = String::new();
        self.out.read_line(&mut line).unwrap();
        line
    }
}

fn bench_large_state(c: &mut Criterion) {
    let dir: PathBuf = std::env::temp_dir().join(format!("learnact-bench-tpp-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let domain = Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/data/tpp/domain.pddl");
    let problem = dir.join("tpp-large.pddl");
    std::fs::write(&problem, tpp_problem(10, 5, 40, 7)).unwrap();
    let steps = 400;
    let mut group = c.benchmark_group("large_state");
    group.sample_size(20);
    group.throughput(Throughput::Elements(steps as u64));
    for dialect in [Dialect::Clean, Dialect::Learnact] {
        let selection = Selection {
            domain: Some(domain.to_string_lossy().into_owned()),
            problem: Some(problem.to_string_lossy().into_owned()),
            dialect,
            ..Default::default()
        };
        let opened = catalog::open(&selection).unwrap();
        let world = opened.pddl().unwrap().clone();
        let actions = walk(&world, steps);
        let lines: Vec<String> = actions.iter().map(|&a| world.call_text(a)).collect();
        let mut env = PddlEnv::new(world.clone());
        env.reset();
        for line in &lines {
            assert!(env.step(line).valid, "{line}");
        }
        if dialect == Dialect::Clean {
            eprintln!(
                "large_state: {} ground actions, {} atoms, {} facts hold at the start, an observation of {} bytes",
                world.task.actions.len(),
                world.task.atoms.len(),
                world.task.init.len(),
                env.observation().len()
            );
        }
        group.bench_function(BenchmarkId::new("step", dialect), |b| {
            b.iter(|| {
                env.reset();
                for line in &lines {
                    std::hint::black_box(env.step(line));
                }
            })
        });
        if dialect == Dialect::Clean {
            // The reference written the plain way: apply, then write every fact that holds.
            group.bench_function(BenchmarkId::new("apply+full_text", dialect), |b| {
                b.iter(|| {
                    let mut state = world.task.init.clone();
                    for &a in &actions {
                        state = world.task.actions[a as usize].apply(&state);
                        std::hint::black_box(world.text.render_after_step(&state, 0));
                    }
                })
            });
            let walk_file = dir.join("walk.txt");
            std::fs::write(&walk_file, actions.iter().map(|&a| pyperplan_name(&world, a) + "\n").collect::<String>()).unwrap();
            match Pyperplan::start(&domain, &problem, &walk_file) {
                Some(mut py) => {
                    assert_eq!(py.run("apply").split_whitespace().next(), Some(steps.to_string().as_str()));
                    group.bench_function("pyperplan/apply", |b| b.iter(|| py.run("apply")));
                    group.bench_function("pyperplan/apply+sorted_text", |b| b.iter(|| py.run("text")));
                }
                None => eprintln!("pyperplan is not importable (pip install pyperplan, or set LEARNACT_PYPERPLAN_PYTHON); skipping its reference"),
            }
        }
    }
    group.finish();
    std::fs::remove_dir_all(&dir).ok();
}

criterion_group!(benches, bench_steps, bench_reset, bench_grounding, bench_large_state);
criterion_main!(benches);
