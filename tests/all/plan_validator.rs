//! learnact's plan verdicts beside an independent judge (issue 27): unified-planning's
//! sequential plan validator (PyPI `unified-planning`, installed by `.ci/run` into `.ci/venv`;
//! `tests/data/up_validate.py` asks it). It judges every plan file under `tests/data`, a plan
//! the crate's planner finds for every problem of the shipped PDDL environments and of the
//! vendored IPC tasks, and plans written to be wrong (a refused step, a plan that stops short,
//! the elevators plan read without its metric, where summing its travel costs would be the
//! wrong cost). `learnact play --plan` must give the same verdict and the same cost on each.
//! Files the validator cannot read are listed in `UNREADABLE` with the reason, as the README
//! lists them; a file that becomes readable, or a new one that is not, fails the test.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use learnact::env::pddl::{load_world, parse_domain, planner, PddlSpec, Source};
use learnact::env::Dialect;

use super::support::{data, fresh_dir, learnact_command, require};

/// The validator cannot read these (its PDDL reader or engines refuse them); learnact replays
/// their plans in `pddl_features`.
const UNREADABLE: &[(&str, &str)] = &[
    ("pddl-features/blocks-axioms", "derived predicates (`:derived`): its reader stops at the rule"),
    ("pddl-features/storage", "`either` types in predicate parameters"),
    ("pddl-features/zenotravel", "variables glued to a type name (`(aircraft?a)`), which Fast Downward reads"),
];

struct Case {
    name: String,
    domain: PathBuf,
    problem: PathBuf,
    plan: PathBuf,
    /// What a correct judge says: whether the plan is valid.
    valid: bool,
}

#[derive(Debug, PartialEq)]
enum Verdict {
    Valid { cost: u64 },
    Invalid,
    Unreadable(String),
}

fn venv_python(test: &str) -> Option<PathBuf> {
    let python = Path::new(env!("CARGO_MANIFEST_DIR")).join(".ci/venv/bin/python");
    let present = python.is_file() && Command::new(&python).args(["-c", "import unified_planning"]).stderr(Stdio::null()).status().is_ok_and(|s| s.success());
    require(test, "the Python package unified-planning is not in .ci/venv (.ci/run installs it)", present).then_some(python)
}

/// The validator's verdicts, one Python process for all cases.
fn validator_verdicts(python: &Path, cases: &[Case]) -> Vec<Verdict> {
    let mut child =
        Command::new(python).arg(data("up_validate.py")).stdin(Stdio::piped()).stdout(Stdio::piped()).stderr(Stdio::inherit()).spawn().expect("python runs");
    {
        let mut stdin = child.stdin.take().unwrap();
        for c in cases {
            let line = serde_json::json!({"domain": c.domain, "problem": c.problem, "plan": c.plan});
            writeln!(stdin, "{line}").unwrap();
        }
    }
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success(), "the validator script failed");
    let lines: Vec<serde_json::Value> = String::from_utf8_lossy(&out.stdout).lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    assert_eq!(lines.len(), cases.len(), "one verdict per case: {lines:?}");
    lines
        .into_iter()
        .map(|v| {
            if let Some(why) = v["unreadable"].as_str() {
                return Verdict::Unreadable(why.to_string());
            }
            if v["valid"].as_bool().unwrap() {
                let cost = v["cost"].as_f64().unwrap();
                assert_eq!(cost.fract(), 0.0, "an integer cost: {v}");
                Verdict::Valid { cost: cost as u64 }
            } else {
                Verdict::Invalid
            }
        })
        .collect()
}

/// learnact's verdict: `play --plan` succeeds only on a valid plan that reaches the goal; the
/// cost is the last step's, or its number where the domain has no costs (its first line is the
/// initial observation, step 0).
fn learnact_verdict(c: &Case) -> Verdict {
    let out = learnact_command()
        .args(["play", "--domain"])
        .arg(&c.domain)
        .arg("--problem")
        .arg(&c.problem)
        .arg("--plan")
        .arg(&c.plan)
        .stdin(Stdio::null())
        .output()
        .unwrap();
    if !out.status.success() {
        return Verdict::Invalid;
    }
    let steps: Vec<serde_json::Value> = String::from_utf8_lossy(&out.stdout).lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    let last = steps.last().expect("a step");
    let cost = last["cost"].as_u64().or_else(|| last["step"].as_u64()).expect("a step number");
    Verdict::Valid { cost }
}

fn plan_lines(domain: &Path, problem: &Path) -> Vec<String> {
    let (d, p) = (std::fs::read_to_string(domain).unwrap(), std::fs::read_to_string(problem).unwrap());
    let parsed = parse_domain(&Source { name: "domain.pddl", text: &d }).unwrap();
    let world = load_world(parsed, &Source { name: "problem.pddl", text: &p }, |d| Ok(PddlSpec::derive(d)), Dialect::Clean)
        .unwrap_or_else(|e| panic!("{}: {e}", problem.display()));
    let task = &world.task;
    let plan = planner::plan(task, 200_000).unwrap_or_else(|e| panic!("{}: {e}", problem.display()));
    plan.iter()
        .map(|&a| {
            let action = &task.actions[a as usize];
            let args: Vec<&str> = action.args.iter().map(|&o| task.objects[o as usize].as_str()).collect();
            format!("({} {})", task.domain.actions[action.schema].name, args.join(" "))
        })
        .collect()
}

fn write_plan(dir: &Path, name: &str, lines: &[String]) -> PathBuf {
    let path = dir.join(format!("{}.plan", name.replace('/', "-")));
    std::fs::write(&path, lines.join("\n") + "\n").unwrap();
    path
}

/// Every `.plan` under `tests/data`, with the domain and the problem of the same stem beside it.
fn plan_files() -> Vec<Case> {
    let mut out = Vec::new();
    let mut stack = vec![data("")];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|e| e == "plan") {
                let folder = path.parent().unwrap();
                let name = folder.strip_prefix(data("")).unwrap().to_string_lossy().to_string();
                out.push(Case { name, domain: folder.join("domain.pddl"), problem: path.with_extension("pddl"), plan: path.clone(), valid: true });
            }
        }
    }
    out.sort_by(|a, b| a.name.cmp(&b.name));
    out
}

/// A planner plan for every problem of the shipped PDDL environments, the vendored IPC tasks
/// and the action-costs network.
fn planned(dir: &Path) -> Vec<Case> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut pairs: Vec<(String, PathBuf, PathBuf)> = Vec::new();
    for env in ["blockworld", "gripper", "tyreworld", "barman"] {
        let folder = root.join("envs").join(env);
        let mut problems: Vec<PathBuf> = std::fs::read_dir(folder.join("problems")).unwrap().map(|e| e.unwrap().path()).collect();
        problems.sort();
        for p in problems {
            pairs.push((format!("{env}/{}", p.file_stem().unwrap().to_string_lossy()), folder.join("domain.pddl"), p));
        }
    }
    for task in ["openstacks", "sokoban"] {
        let folder = data("ipc").join(task);
        pairs.push((format!("ipc/{task}/task01"), folder.join("domain.pddl"), folder.join("task01.pddl")));
    }
    for p in ["p1", "p2", "p3", "p4"] {
        let folder = data("action-costs");
        pairs.push((format!("action-costs/{p}"), folder.join("domain.pddl"), folder.join(format!("{p}.pddl"))));
    }
    pairs
        .into_iter()
        .map(|(name, domain, problem)| {
            let plan = write_plan(dir, &name, &plan_lines(&domain, &problem));
            Case { name, domain, problem, plan, valid: true }
        })
        .collect()
}

/// Plans written to be wrong, and one read without its metric, on elevators and blockworld.
fn written(dir: &Path) -> Vec<Case> {
    let elevators = data("pddl-features/elevators");
    let steps: Vec<String> = std::fs::read_to_string(elevators.join("p01.plan")).unwrap().lines().filter(|l| l.starts_with('(')).map(str::to_string).collect();
    let mut refused = steps.clone();
    let last = refused.pop().unwrap();
    refused.insert(0, last); // a passenger leaves a lift before boarding it
    let short = steps[..steps.len() - 1].to_vec();
    let no_metric = dir.join("elevators-p01-no-metric.pddl");
    let problem = std::fs::read_to_string(elevators.join("p01.pddl")).unwrap();
    let without = problem.replace("(:metric minimize (total-cost))", "");
    assert_ne!(without, problem, "the problem had the metric");
    std::fs::write(&no_metric, without).unwrap();
    let blocks = Path::new(env!("CARGO_MANIFEST_DIR")).join("envs/blockworld");
    let mut blocks_plan = plan_lines(&blocks.join("domain.pddl"), &blocks.join("problems/p04.pddl"));
    blocks_plan.swap(0, 1);
    let case = |name: &str, domain: PathBuf, problem: PathBuf, plan: PathBuf, valid| Case { name: name.to_string(), domain, problem, plan, valid };
    vec![
        case(
            "written/elevators-refused-step",
            elevators.join("domain.pddl"),
            elevators.join("p01.pddl"),
            write_plan(dir, "elevators-refused", &refused),
            false,
        ),
        case("written/elevators-stops-short", elevators.join("domain.pddl"), elevators.join("p01.pddl"), write_plan(dir, "elevators-short", &short), false),
        case("written/elevators-without-metric", elevators.join("domain.pddl"), no_metric, elevators.join("p01.plan"), true),
        case(
            "written/blockworld-p04-swapped",
            blocks.join("domain.pddl"),
            blocks.join("problems/p04.pddl"),
            write_plan(dir, "blockworld-swapped", &blocks_plan),
            false,
        ),
    ]
}

#[test]
fn learnact_judges_plans_as_unified_planning_does() {
    let Some(python) = venv_python("plan_validator::learnact_judges_plans_as_unified_planning_does") else {
        return;
    };
    let dir = fresh_dir("plan-validator", "plans");
    let mut cases = plan_files();
    cases.extend(planned(&dir));
    cases.extend(written(&dir));
    let judged = validator_verdicts(&python, &cases);
    let mut unreadable = Vec::new();
    let mut disagreements = Vec::new();
    let mut compared = 0;
    for (case, theirs) in cases.iter().zip(judged) {
        if let Verdict::Unreadable(why) = &theirs {
            unreadable.push(case.name.clone());
            assert!(
                UNREADABLE.iter().any(|(n, _)| *n == case.name),
                "{}: the validator cannot read it ({why}); list it in UNREADABLE and the README, or mend the case",
                case.name
            );
            continue;
        }
        compared += 1;
        let ours = learnact_verdict(case);
        assert_eq!(
            matches!(theirs, Verdict::Valid { .. }),
            case.valid,
            "{}: the validator says {theirs:?}, the case was written {}",
            case.name,
            if case.valid { "valid" } else { "invalid" }
        );
        if ours != theirs {
            disagreements.push(format!("{}: learnact {ours:?}, unified-planning {theirs:?}", case.name));
        }
    }
    assert!(disagreements.is_empty(), "learnact and the validator disagree:\n{}", disagreements.join("\n"));
    let listed: Vec<String> = UNREADABLE.iter().map(|(n, _)| n.to_string()).collect();
    assert_eq!(unreadable, listed, "the files the validator cannot read are the ones listed");
    // 5 plan files less 3 unreadable, 80 shipped problems, 2 IPC tasks, 4 road networks, 4 written.
    assert_eq!(compared, cases.len() - UNREADABLE.len());
    assert!(compared >= 90, "{compared} plans compared");
}

/// The elevators plan costs its travel (44) under the metric and its 14 actions without it,
/// by both judges: the case that a sum of `increase (total-cost)` without a metric would get
/// wrong.
#[test]
fn the_cost_without_a_metric_is_the_number_of_actions_for_both_judges() {
    let Some(python) = venv_python("plan_validator::the_cost_without_a_metric_is_the_number_of_actions_for_both_judges") else {
        return;
    };
    let dir = fresh_dir("plan-validator", "metric");
    let elevators = data("pddl-features/elevators");
    let mut cases = written(&dir);
    cases.retain(|c| c.name == "written/elevators-without-metric");
    cases.push(Case {
        name: "elevators".into(),
        domain: elevators.join("domain.pddl"),
        problem: elevators.join("p01.pddl"),
        plan: elevators.join("p01.plan"),
        valid: true,
    });
    let judged = validator_verdicts(&python, &cases);
    assert_eq!(judged, vec![Verdict::Valid { cost: 14 }, Verdict::Valid { cost: 44 }]);
    assert_eq!(cases.iter().map(learnact_verdict).collect::<Vec<_>>(), judged);
}
