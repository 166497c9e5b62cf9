//! Speed of the PDDL environments: a step (with its observation text) and a reset on the
//! largest shipped problems and on the AgentBoard problems of `../shared/data` (when present),
//! and the cost of loading (parse + ground) a problem. The original Python environment's
//! figures for the same AgentBoard problems are in the README.

// Measurement and test code may stop at the first surprise.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::Path;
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

criterion_group!(benches, bench_steps, bench_reset, bench_grounding);
criterion_main!(benches);
