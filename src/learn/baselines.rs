//! The baselines under the same harness, prompts and environments: Act and ReAct (nothing
//! learned), their Reflexion variants (a verbal policy learned on the training problems and
//! carried to the test problems), CodeAsPolicy (one open-loop program per problem) and Voyager
//! (skills written per training problem, kept only when verified by success, retrieved by
//! relevance for each test problem).

use std::collections::BTreeSet;

use futures_util::future::join_all;
use serde::Serialize;

use crate::agent::{render, Template};
use crate::llm::{ChatRequest, Message};
use crate::python::runtime::ActionRuntime;
use crate::python::source::analyze;
use crate::run::events::{Event, LearnedAction, Library, ModelRole, Phase, ProblemResult, Stage, SubStep};

use super::context::{setup, Context, EngineError, ModelCall};
use super::episode::{run_episode, EpisodeSpec};
use super::library::{describe, merge};
use super::proposal::code_blocks;
use super::settings::PROGRAM_MAX_TOKENS;

#[derive(Serialize)]
struct ReflexionContext<'a> {
    instruction: &'a str,
    example: &'a str,
    trajectory: &'a str,
}

#[derive(Serialize)]
struct ProgramContext<'a> {
    instruction: &'a str,
    example: &'a str,
    goal: &'a str,
    observation: &'a str,
}

#[derive(Serialize)]
struct SkillContext<'a> {
    instruction: &'a str,
    example: &'a str,
    skills: &'a str,
    goal: &'a str,
    observation: &'a str,
    feedback: &'a str,
}

/// Reflexion: rounds of training episodes; after each, a plan written from the first failure.
pub async fn reflexion_policy(ctx: &Context, react: bool) -> Result<Library, EngineError> {
    let mut library = Library::default();
    for round in 0..ctx.settings.iterations.max(1) {
        ctx.emit(Event::PhaseStarted { iteration: round, phase: Phase::Solve })?;
        let episodes = join_all(ctx.settings.train.iter().map(|p| {
            let spec = EpisodeSpec {
                iteration: round,
                candidate: Some(0),
                stage: Stage::Train,
                problem: p.clone(),
                max_steps: ctx.settings.learn_max_steps,
                react,
                library: library.clone(),
                tag: "reflexion".into(),
                loaded: None,
            };
            async move { run_episode(ctx, &spec).await }
        }))
        .await
        .into_iter()
        .collect::<Result<Vec<_>, _>>()?;
        let Some(failed) = episodes.iter().find(|e| !e.success) else {
            ctx.emit(Event::LearningConverged { iteration: round })?;
            break;
        };
        ctx.emit(Event::PhaseStarted { iteration: round + 1, phase: Phase::Learn })?;
        let mut trajectory = format!("Goal: {}\nObservation: {}\n", failed.goal, failed.initial);
        for s in &failed.steps {
            trajectory.push_str(&format!("{}\nObservation: {}\n", s.line, s.observation));
        }
        trajectory.push_str("The task was not completed.");
        let prompt = render(
            Template::Reflexion,
            &ReflexionContext { instruction: &ctx.parts.instruction, example: &ctx.parts.reflexion_example, trajectory: &trajectory },
        )
        .map_err(setup)?;
        let scope = format!("reflexion/{round}");
        let asked = ask_learner(ctx, ModelCall::new(ModelRole::Learner, "reflexion plan", &scope), prompt).await?;
        let reply = match asked {
            Ok(reply) => reply,
            Err(why) => {
                ctx.emit(Event::Notice { message: format!("round {round} wrote no plan ({why}); the policy stays as it was") })?;
                continue;
            }
        };
        let plan = reply.trim().trim_start_matches("Plan:").trim().to_string();
        if !plan.is_empty() {
            library.policy.push(plan);
        }
        // The policy is adopted before any episode ran with it: it has no score yet.
        ctx.emit(Event::LibraryAdopted {
            iteration: round + 1,
            candidate: 0,
            version: round + 1,
            mu: None,
            library: library.clone(),
            by_person: None,
            unscored: false,
        })?;
    }
    Ok(library)
}

/// Asks the learner for one reply to `prompt` after the run's system message: the reply, or
/// why a call that failed for good (refused, cut, late every time) gave none, for the caller's
/// notice, so the round goes on without it. Any other error ends the run.
async fn ask_learner(ctx: &Context, call: ModelCall<'_>, prompt: String) -> Result<Result<String, String>, EngineError> {
    match ctx.ask(call, vec![Message::system(ctx.parts.system.clone()), Message::user(prompt)], None).await {
        Ok(reply) => Ok(Ok(reply.text)),
        Err(e) => Ok(Err(e.call_failure().ok_or(e)?)),
    }
}

/// The wrapper that runs a program's top-level statements as one learned call, so every basic
/// action it takes is a recorded sub-step.
fn as_program(defs: &str, body: &str) -> String {
    let indented: Vec<String> = body.lines().map(|l| format!("    {l}")).collect();
    let body = if indented.iter().all(|l| l.trim().is_empty()) { "    pass".to_string() } else { indented.join("\n") };
    format!("{defs}\n\ndef run_program():\n{body}\n")
}

/// Splits code into function definitions and the remaining top-level lines.
fn split_program(code: &str) -> (String, String) {
    let mut defs = String::new();
    let mut body = String::new();
    let mut in_def = false;
    for line in code.lines() {
        let top = !line.starts_with(' ') && !line.starts_with('\t') && !line.trim().is_empty();
        if top {
            in_def = line.starts_with("def ");
        }
        let out = if in_def { &mut defs } else { &mut body };
        out.push_str(line);
        out.push('\n');
    }
    (defs, body)
}

/// What running a program did.
struct ProgramRun {
    success: bool,
    progress: f64,
    substeps: Vec<SubStep>,
    error: Option<String>,
    observation: String,
    cost: Option<u64>,
}

async fn run_program(ctx: &Context, problem: &str, module: String, max_steps: u32) -> Result<ProgramRun, EngineError> {
    let env = ctx.environment(problem)?;
    let mut config = ctx.runtime.clone();
    config.budget.substeps = max_steps as usize;
    let dialect = ctx.settings.dialect;
    tokio::task::spawn_blocking(move || {
        let mut runtime = ActionRuntime::new(env, dialect, config);
        runtime.reset();
        if let Err(e) = runtime.load(&module) {
            return ProgramRun { success: false, progress: 0.0, substeps: vec![], error: Some(e.to_string()), observation: String::new(), cost: None };
        }
        let outcome = runtime.execute("run_program()");
        ProgramRun {
            success: outcome.done,
            progress: outcome.progress,
            substeps: outcome
                .substeps
                .into_iter()
                .map(|s| SubStep { action: s.action, observation: s.observation, valid: s.valid, lookup: s.lookup })
                .collect(),
            error: outcome.error,
            observation: outcome.observation,
            cost: runtime.env().plan_cost(),
        }
    })
    .await
    .map_err(|e| EngineError::Setup(format!("the program runner crashed: {e}")))
}

/// CodeAsPolicy on one test problem: one program, run once.
pub async fn code_as_policy(ctx: &Context, problem: &str) -> Result<ProblemResult, EngineError> {
    let spec = EpisodeSpec {
        iteration: 0,
        candidate: None,
        stage: Stage::Test,
        problem: problem.to_string(),
        max_steps: ctx.settings.test_max_steps,
        react: false,
        library: Library::default(),
        tag: "codeaspolicy".into(),
        loaded: None,
    };
    let id = spec.id();
    let mut env = ctx.environment(problem)?;
    let reset = env.reset();
    ctx.emit(Event::EpisodeStarted {
        episode: id,
        iteration: 0,
        candidate: None,
        stage: Stage::Test,
        problem: problem.to_string(),
        goal: reset.goal.clone(),
        observation: reset.observation.clone(),
        max_steps: spec.max_steps,
    })?;
    let prompt = render(
        Template::CodeAsPolicy,
        &ProgramContext { instruction: &ctx.parts.instruction, example: &ctx.parts.example, goal: &reset.goal, observation: &reset.observation },
    )
    .map_err(setup)?;
    // A whole program, not one line of a turn: no stop at the next observation, and room for
    // code (the agent's own cap is for one action).
    let mut sampling = ctx.sampling(ModelRole::Agent, None);
    sampling.stop.clear();
    sampling.max_tokens = Some(sampling.max_tokens.unwrap_or(0).max(PROGRAM_MAX_TOKENS));
    let (purpose, scope) = (format!("program for {problem}"), format!("{id}/program"));
    let request = ChatRequest::new(vec![Message::system(ctx.parts.system.clone()), Message::user(prompt)], sampling);
    let asked = ctx.ask_request(ModelCall::new(ModelRole::Agent, &purpose, &scope).in_episode(id), request).await;
    let reply = match asked {
        Ok(reply) => reply.text,
        Err(e) => {
            // The program could not be had: this problem fails, the others go on; when the
            // model server failed it, the problem is not scored and the run stops.
            if let Some(reason) = e.server_failure() {
                ctx.emit(Event::EpisodeNotScored { episode: id, reason })?;
            }
            let failure = Some(e.call_failure().ok_or(e)?);
            ctx.emit(Event::EpisodeFinished { episode: id, success: false, steps: 0, valid_steps: 0, progress: 0.0, failure, cost: None })?;
            return Ok(ProblemResult {
                problem: problem.to_string(),
                success: false,
                progress: 0.0,
                steps: 0,
                valid_steps: 0,
                cost: None,
                cost_measure: None,
                repeats: 0,
            });
        }
    };
    let code = code_blocks(&reply).join("\n");
    let (defs, body) = split_program(&code);
    let run = run_program(ctx, problem, as_program(&defs, &body), spec.max_steps).await?;
    let steps = run.substeps.iter().filter(|s| !s.lookup).count() as u32;
    let valid_steps = run.substeps.iter().filter(|s| s.valid && !s.lookup).count() as u32;
    ctx.emit(Event::EpisodeStep {
        episode: id,
        step: 1,
        reply,
        action: "run_program()".into(),
        observation: run.observation.clone(),
        valid: run.error.is_none() && valid_steps == steps,
        progress: run.progress,
        substeps: run.substeps,
        error: run.error,
    })?;
    let cost = run.cost;
    ctx.emit(Event::EpisodeFinished { episode: id, success: run.success, steps, valid_steps, progress: run.progress, failure: None, cost })?;
    let cost_measure = if cost.is_some() { ctx.environment(problem)?.plan_cost_measure() } else { None };
    Ok(ProblemResult { problem: problem.to_string(), success: run.success, progress: run.progress, steps, valid_steps, cost, cost_measure, repeats: 0 })
}

/// Voyager's skill library: for each training problem up to `code_tries` rounds of writing
/// skills and a program; the skills of a program that solves its problem are kept.
pub async fn voyager_skills(ctx: &Context) -> Result<Library, EngineError> {
    let mut library = Library::default();
    let mut version = 0;
    ctx.emit(Event::PhaseStarted { iteration: 0, phase: Phase::Create })?;
    for problem in &ctx.settings.train {
        let mut env = ctx.environment(problem)?;
        let reset = env.reset();
        let mut feedback = String::new();
        for round in 0..ctx.settings.code_tries.max(1) {
            let skills = library.module_source();
            let prompt = render(
                Template::VoyagerSkill,
                &SkillContext {
                    instruction: &ctx.parts.instruction,
                    example: &ctx.parts.example,
                    skills: &skills,
                    goal: &reset.goal,
                    observation: &reset.observation,
                    feedback: &feedback,
                },
            )
            .map_err(setup)?;
            let (purpose, scope) = (format!("skill for {problem}"), format!("voyager/{problem}/{round}"));
            let asked = ask_learner(ctx, ModelCall::new(ModelRole::Learner, &purpose, &scope), prompt).await?;
            let reply = match asked {
                Ok(reply) => reply,
                Err(why) => {
                    ctx.emit(Event::Notice { message: format!("no skill for {problem} in round {round}: {why}") })?;
                    continue;
                }
            };
            let code = code_blocks(&reply).join("\n");
            let (defs, body) = split_program(&code);
            let module = as_program(&format!("{skills}\n{defs}"), &body);
            let run = run_program(ctx, problem, module, ctx.settings.learn_max_steps.max(ctx.settings.test_max_steps)).await?;
            if run.success {
                if let Ok(m) = analyze(&defs, &ctx.runtime.allowed_imports) {
                    let (merged, _) = merge(&library, &m.functions);
                    library = describe(ctx, merged).await?;
                    version += 1;
                    // Verified by one program's success on its problem, not scored as a library.
                    ctx.emit(Event::LibraryAdopted {
                        iteration: 0,
                        candidate: 0,
                        version,
                        mu: None,
                        library: library.clone(),
                        by_person: None,
                        unscored: false,
                    })?;
                }
                break;
            }
            let failed = run.substeps.iter().find(|s| !s.valid).map(|s| format!("{} failed: {}", s.action, s.observation));
            feedback = [run.error.clone(), failed, Some(format!("Final state: {}", run.observation))].into_iter().flatten().collect::<Vec<_>>().join("\n");
        }
    }
    Ok(library)
}

/// Content words, crudely stemmed so that `ball1`, `balls` and `ball` meet.
fn words(text: &str) -> BTreeSet<String> {
    text.split(|c: char| !c.is_alphanumeric())
        .map(|w| w.to_ascii_lowercase().trim_end_matches(|c: char| c.is_ascii_digit()).trim_end_matches('s').to_string())
        .filter(|w| w.len() > 2)
        .collect()
}

/// The `top` skills whose names and descriptions share the most words with the goal.
pub fn retrieve(library: &Library, goal: &str, top: usize) -> Library {
    let goal_words = words(goal);
    let mut ranked: Vec<(usize, &LearnedAction)> =
        library.actions.iter().map(|a| (words(&format!("{} {}", a.name.replace('_', " "), a.description)).intersection(&goal_words).count(), a)).collect();
    ranked.sort_by_key(|r| std::cmp::Reverse(r.0));
    Library { actions: ranked.into_iter().take(top).map(|(_, a)| a.clone()).collect(), usage: library.usage.clone(), policy: vec![] }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn programs_are_split_into_definitions_and_calls() {
        let (defs, body) = split_program("def f(a):\n    g(a)\n\nf('x')\ng('y')\n");
        assert_eq!(defs, "def f(a):\n    g(a)\n\n");
        assert_eq!(body, "f('x')\ng('y')\n");
        let m = as_program(&defs, &body);
        assert!(m.contains("def run_program():\n    f('x')\n    g('y')"), "{m}");
        assert!(analyze(&m, &[]).is_ok());
    }

    #[test]
    fn retrieval_prefers_overlapping_words() {
        let a = |n: &str, d: &str| LearnedAction { name: n.into(), source: String::new(), description: d.into(), notes: vec![] };
        let lib = Library { actions: vec![a("stack_tower", "build a tower of blocks"), a("carry", "move balls between rooms")], ..Library::default() };
        let got = retrieve(&lib, "The goal is that ball1 is in roomb", 1);
        assert_eq!(got.actions[0].name, "carry");
    }
}
