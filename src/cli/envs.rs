//! `learnact envs`: the built-in environments with their problem counts, default split and, in
//! JSON, each problem's size and reference plan length.

use std::io::Write;

use serde::Serialize;

use crate::env::alfworld;
use crate::env::catalog::{self, Selection};
use crate::env::pddl::planner;

#[derive(Serialize)]
struct ProblemInfo {
    name: String,
    objects: usize,
    goal_conditions: usize,
    /// Length of the planner's plan (greedy search: an upper bound on the shortest plan).
    plan_length: Option<usize>,
}

#[derive(Serialize)]
struct EnvInfo {
    name: String,
    title: String,
    summary: String,
    kind: &'static str,
    problems: usize,
    train: Vec<String>,
    test: Vec<String>,
    problem_details: Vec<ProblemInfo>,
}

const PLAN_BUDGET: usize = 200_000;

pub fn run(json: bool) -> anyhow::Result<()> {
    let mut out = std::io::stdout().lock();
    if !json {
        writeln!(out, "{:<16} {:>8}  {:<32} summary", "name", "problems", "train")?;
        for e in catalog::builtin() {
            writeln!(
                out,
                "{:<16} {:>8}  {:<32} {}",
                e.config.name,
                e.problems.len(),
                if e.config.train.len() > 4 { format!("{} problems", e.config.train.len()) } else { e.config.train.join(",") },
                e.config.summary
            )?;
        }
        return Ok(());
    }
    let mut infos = Vec::new();
    for e in catalog::builtin() {
        let mut details = Vec::new();
        // An MCP-tools environment's problems are task files: nothing to count without starting
        // its server, so they are listed by name only.
        for (name, _) in e.problems.iter().filter(|_| e.kind != catalog::EnvKind::McpTools) {
            let opened = catalog::open(&Selection { env: Some(e.config.name.clone()), problem: Some(name.clone()), ..Default::default() })?;
            let Some(world) = opened.pddl() else {
                if let catalog::World::Household { game, grammar, .. } = &opened.world {
                    details.push(ProblemInfo {
                        name: name.clone(),
                        objects: game.entities.objects.len() + game.entities.receptacles.len(),
                        goal_conditions: 1,
                        plan_length: alfworld::solver::solve(game, *grammar, 200_000).map(|p| p.len()),
                    });
                }
                continue;
            };
            let task = &world.task;
            details.push(ProblemInfo {
                name: name.clone(),
                objects: task.objects.len(),
                goal_conditions: task.goal.len(),
                plan_length: planner::plan(task, PLAN_BUDGET).ok().map(|p| p.len()),
            });
        }
        infos.push(EnvInfo {
            name: e.config.name.clone(),
            title: e.config.title.clone(),
            summary: e.config.summary.clone(),
            kind: e.kind.name(),
            problems: e.problems.len(),
            train: e.config.train.clone(),
            test: e.test_problems().into_iter().map(String::from).collect(),
            problem_details: details,
        });
    }
    serde_json::to_writer_pretty(&mut out, &infos)?;
    writeln!(out)?;
    Ok(())
}

#[derive(Serialize)]
struct FolderInfo<'a> {
    name: &'a str,
    kind: &'static str,
    folder: String,
    problems: Vec<FolderProblem<'a>>,
    train: &'a [String],
    test: Vec<&'a str>,
}

#[derive(Serialize)]
struct FolderProblem<'a> {
    name: &'a str,
    path: String,
    sha256: &'a str,
}

/// `learnact envs --problems DIR` (with --env or --domain): the problems found, in order, and
/// the split a run would use without --train.
pub fn folder(env: Option<&str>, data: &super::run_cmd::DataArgs, json: bool) -> anyhow::Result<()> {
    if env.is_none() && data.domain.is_none() {
        anyhow::bail!("give --env NAME or --domain FILE with --problems DIR");
    }
    let problems = crate::learn::session::problems_from(env.unwrap_or(""), &data.source())?;
    let set = problems.set.as_ref().ok_or_else(|| anyhow::anyhow!("--domain FILE needs --problems DIR"))?;
    let test: Vec<&str> = problems.all.iter().map(String::as_str).filter(|n| !problems.default_train.iter().any(|t| t == n)).collect();
    let mut out = std::io::stdout().lock();
    if json {
        let info = FolderInfo {
            name: &problems.env,
            kind: if set.household { "household" } else { "pddl" },
            folder: set.dir.display().to_string(),
            problems: set.problems.iter().map(|p| FolderProblem { name: &p.name, path: p.path.display().to_string(), sha256: &p.sha256 }).collect(),
            train: &problems.default_train,
            test,
        };
        serde_json::to_writer_pretty(&mut out, &info)?;
        writeln!(out)?;
        return Ok(());
    }
    writeln!(out, "{}: {} problems in {}", problems.env, set.problems.len(), set.dir.display())?;
    writeln!(out, "train (default): {}", problems.default_train.join(", "))?;
    writeln!(out, "test (default): {}", test.join(", "))?;
    Ok(())
}
