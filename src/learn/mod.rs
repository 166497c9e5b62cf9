//! The engine: LearnAct (ActionCreation, SolveProblem, scoring, SelectErrorCase, ActionLearn)
//! and the baselines, run headless. It emits events and asks a reviewer; it never knows who
//! watches (the TUI, headless progress, a test). [`session`] is where a run starts.

pub mod baselines;
pub mod context;
pub mod emitter;
pub mod episode;
pub mod fork;
pub mod gate;
pub mod given;
pub mod learnact;
pub mod library;
pub mod proposal;
pub mod review;
pub mod review_rules;
pub mod score;
pub mod session;
pub mod settings;

use futures_util::future::join_all;

use crate::run::events::{AgentHelp, Event, Library, NotScored, Phase, ProblemResult, Results, Stage, EVENT_SCHEMA};

pub use context::{Context, EngineError};
pub use settings::{Method, Preset, RunSettings};

use episode::{run_episode, EpisodeSpec};

/// The event that opens a run's log.
pub fn run_started(ctx: &Context) -> Event {
    let s = &ctx.settings;
    Event::RunStarted {
        schema: EVENT_SCHEMA,
        run_id: s.run_id.clone(),
        env: s.env.clone(),
        method: s.method.to_string(),
        preset: s.preset.to_string(),
        agent_model: ctx.agent.label.clone(),
        learner_model: ctx.learner.label.clone(),
        samples: s.samples,
        iterations: s.iterations,
        seed: s.seed,
        review: s.review.to_string(),
        train: s.train.clone(),
        test: s.test.clone(),
    }
}

/// The learning stage of the configured method, or the library the run was given.
pub async fn train(ctx: &Context) -> Result<Library, EngineError> {
    if let Some(given) = &ctx.settings.given_library {
        return given::adopt(ctx, given).await;
    }
    match ctx.settings.method {
        Method::Learnact => learnact::learn(ctx).await,
        Method::Act | Method::React | Method::Codeaspolicy => Ok(Library::default()),
        Method::ActReflexion => baselines::reflexion_policy(ctx, false).await,
        Method::ReactReflexion => baselines::reflexion_policy(ctx, true).await,
        Method::Voyager => baselines::voyager_skills(ctx).await,
        Method::Mcp => Err(EngineError::Setup("this run records an MCP client's play through `learnact mcp`; there is nothing to run or resume".into())),
    }
}

/// The test stage with a learned library.
pub async fn test(ctx: &Context, library: &Library) -> Result<Results, EngineError> {
    let s = &ctx.settings;
    ctx.emit(Event::PhaseStarted { iteration: s.iterations, phase: Phase::Test })?;
    let jobs = s.test.iter().map(|problem| async move {
        if s.method == Method::Codeaspolicy {
            return baselines::code_as_policy(ctx, problem).await;
        }
        // Voyager shows the retrieved skills only, but every verified skill stays callable: a
        // retrieved skill may call one that was not retrieved.
        let (library, loaded) = if s.method == Method::Voyager {
            let goal = ctx.environment(problem)?.reset().goal;
            (baselines::retrieve(library, &goal, 3), Some(library.clone()))
        } else {
            (library.clone(), None)
        };
        let spec = EpisodeSpec {
            iteration: s.iterations,
            candidate: None,
            stage: Stage::Test,
            problem: problem.clone(),
            max_steps: s.test_max_steps,
            react: s.method.reacts(),
            library,
            tag: String::new(),
            loaded,
        };
        let e = run_episode(ctx, &spec).await?;
        let acting: Vec<_> = e.acting_steps().collect();
        Ok(ProblemResult {
            problem: problem.clone(),
            success: e.success,
            progress: e.progress,
            steps: acting.len() as u32,
            valid_steps: acting.iter().filter(|st| st.valid && !st.failed_inside()).count() as u32,
            cost: e.cost,
            cost_measure: if e.cost.is_some() { ctx.environment(problem)?.plan_cost_measure() } else { None },
            repeats: e.repeats,
        })
    });
    // Every episode runs to its end; a problem that a process outside learnact failed (the
    // model server, an external environment's process) is not scored, and then the results say
    // so (with no rate) and the run stops, to be resumed.
    let mut problems = Vec::new();
    let mut not_scored = Vec::new();
    let mut stop = None;
    for (problem, outcome) in s.test.iter().zip(join_all(jobs).await) {
        match outcome {
            Ok(p) => problems.push(p),
            Err(e) => match e.outside_failure() {
                Some((what, reason)) => {
                    not_scored.push(NotScored { problem: problem.clone(), what: what.to_string(), reason });
                    stop.get_or_insert(e);
                }
                None => return Err(e),
            },
        }
    }
    let mut results = summarize(ctx, problems);
    if let Some(e) = stop {
        (results.success_rate, results.progress_rate, results.step_accuracy) = (f64::NAN, f64::NAN, f64::NAN);
        results.not_scored = not_scored;
        if let Some(dir) = &ctx.run_dir {
            dir.write_results(&results)?;
        }
        return Err(e);
    }
    Ok(results)
}

/// The results of a run's test episodes, one row per episode, with the run's usage.
pub fn summarize(ctx: &Context, problems: Vec<ProblemResult>) -> Results {
    let n = problems.len().max(1) as f64;
    let steps: u32 = problems.iter().map(|p| p.steps).sum();
    let valid: u32 = problems.iter().map(|p| p.valid_steps).sum();
    Results {
        env: ctx.settings.env.clone(),
        method: ctx.settings.method.to_string(),
        model: ctx.agent.label.clone(),
        success_rate: problems.iter().filter(|p| p.success).count() as f64 / n,
        progress_rate: problems.iter().map(|p| p.progress).sum::<f64>() / n,
        step_accuracy: if steps == 0 { 0.0 } else { f64::from(valid) / f64::from(steps) },
        library: ctx.settings.given_library.as_ref().map(|g| g.source.clone()),
        help: help(ctx, &problems),
        problems,
        not_scored: Vec::new(),
        usage: ctx.usage(),
    }
}

/// The agent's help switches for the results, when any was on.
fn help(ctx: &Context, problems: &[ProblemResult]) -> Option<AgentHelp> {
    let s = &ctx.settings;
    (s.repeat_guard || s.action_grammar || s.valid_actions || s.goal_left || s.learned_only).then(|| AgentHelp {
        repeat_guard: s.repeat_guard,
        action_grammar: s.action_grammar,
        valid_actions: s.valid_actions,
        goal_left: s.goal_left,
        learned_only: s.learned_only,
        grammar: ctx.grammar_status(),
        repeats: problems.iter().map(|p| p.repeats).sum(),
    })
}

/// A whole run: the opening event, learning, testing, results on disk, the closing event. A
/// failure is logged as `run_failed` (the run stays resumable) and returned.
pub async fn run(ctx: &Context) -> Result<Results, EngineError> {
    ctx.emit(run_started(ctx))?;
    for message in &ctx.notices {
        ctx.emit(Event::Notice { message: message.clone() })?;
    }
    let scripted = [&ctx.agent, &ctx.learner].iter().any(|m| m.is_scripted());
    if scripted && !crate::llm::scripted::knows_environment(&ctx.parts.instruction) {
        ctx.emit(Event::Notice {
            message: format!(
                "the scripted model has no repertoire for '{}': it acts from the text with the basic actions and writes no functions",
                ctx.settings.env
            ),
        })?;
    }
    if !ctx.settings.budget.is_unlimited() {
        ctx.emit(Event::BudgetSet { budget: ctx.settings.budget })?;
    }
    let outcome = async {
        let library = train(ctx).await?;
        let results = test(ctx, &library).await?;
        if let Some(dir) = &ctx.run_dir {
            dir.write_results(&results)?;
        }
        ctx.emit(Event::RunFinished { results: results.clone() })?;
        Ok::<_, EngineError>(results)
    }
    .await;
    match &outcome {
        // Calls that were under way when the limit was reached have finished by now: the
        // event says what was spent in the end.
        Err(EngineError::BudgetReached { limit, budget, .. }) => {
            let _ = ctx.emit(Event::BudgetReached { limit: *limit, budget: *budget, spent: ctx.ledger.spent() });
        }
        Err(e) => {
            let _ = ctx.emit(Event::RunFailed { error: e.to_string() });
        }
        Ok(_) => {}
    }
    outcome
}
