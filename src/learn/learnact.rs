//! The LearnAct loop: ActionCreation (K samples), then rounds of SolveProblem on the training
//! problems, scoring, SelectErrorCase and ActionLearn (K proposals, each checked and reviewed),
//! keeping the best library; then the test stage runs in `learn::mod`.

use futures_util::future::join_all;
use serde::Serialize;

use crate::agent::{keep_basic_actions, render, PromptBudget, Template};
use crate::llm::turns::in_lane;
use crate::llm::Message;
use crate::python::source::FunctionInfo;
use crate::run::events::{Event, Library, ModelRole, Phase, ProposalKind, ReviewRequest, Stage};

use super::context::{setup, stable_id, Context, EngineError, Reply};
use super::episode::{run_episode, EpisodeRecord, EpisodeSpec};
use super::gate::review;
use super::library::{describe, merge, validate_on, ReviseContext};
use super::proposal::{code_blocks, parse_improvement, ImproveKind};
use super::review::ReviewMode;
use super::score::{best, score, select_basic_error_case, select_error_case, ErrorCase, Score};
use super::settings::Ablation;

#[derive(Serialize)]
struct CreateContext<'a> {
    instruction: &'a str,
    example: &'a str,
    action_example: &'a str,
    function_example: &'a str,
    /// Show the environment's own example functions rather than another task's.
    own_example: bool,
    basic_actions: &'a [String],
    keep_basic: String,
}

#[derive(Serialize)]
struct FixContext<'a> {
    error: &'a str,
}

#[derive(Serialize)]
struct LearnContext<'a> {
    instruction: &'a str,
    action_example: &'a str,
    basic_actions: &'a [String],
    keep_basic: &'a str,
    /// The improvements this run may propose: `both`, `update` or `plan`.
    kinds: &'a str,
    /// The basic action of an error case without a learned call, if there is one.
    basic_action: &'a str,
    keep_failed_basic: &'a str,
    goal: &'a str,
    module: &'a str,
    trajectory: &'a str,
    function: &'a str,
    error_info: &'a str,
    substeps: &'a str,
}

/// What the learner is told of a reply the server stopped at the token limit: the code in it is
/// unfinished, not wrong.
fn cut_reply_error(reply: &Reply) -> String {
    format!("your answer was cut after {} tokens, the limit of one reply; write less: only the code asked for, without explanations", reply.completion_tokens)
}

/// The conversation of a learner's retries within its context budget: the first prompt and the
/// latest exchange stay, the oldest failed tries go first.
fn fit_conversation(messages: &mut Vec<Message>, budget: Option<PromptBudget>) {
    let Some(budget) = budget else { return };
    // messages: [system, prompt, (reply, feedback)*]
    while messages.len() > 4 && !budget.fits(messages) {
        messages.drain(2..4);
    }
}

/// Asks for code until it passes the checks (or the tries run out), feeding each failure back.
/// The test case runs on `problem` (the error case's own), else on the first training problem.
#[allow(clippy::too_many_arguments, reason = "the parts of one learner request, each used once")]
async fn code_until_valid(
    ctx: &Context,
    base: &Library,
    mut messages: Vec<Message>,
    purpose: &str,
    scope: &str,
    sample: u32,
    problem: Option<&str>,
    extract: impl Fn(&str) -> Result<String, String>,
) -> Result<Result<Vec<FunctionInfo>, String>, EngineError> {
    let mut last_error = String::new();
    for attempt in 0..ctx.settings.code_tries.max(1) {
        fit_conversation(&mut messages, ctx.prompt_budget(ModelRole::Learner));
        let reply = ctx
            .ask_reply(ModelRole::Learner, purpose, &format!("{scope}/try/{attempt}"), messages.clone(), Some(ctx.settings.sample_temperature), sample)
            .await?;
        // A reply without code is fed back like any other failure: small models often answer
        // in prose first and write the code when told.
        let error = if reply.was_cut() {
            cut_reply_error(&reply)
        } else {
            match extract(&reply.text) {
                Ok(code) => match validate_on(ctx, base, &code, problem).await {
                    Ok(functions) => return Ok(Ok(functions)),
                    Err(e) => e,
                },
                Err(e) => e,
            }
        };
        last_error = error.clone();
        messages.push(Message::assistant(reply.text));
        messages.push(Message::user(render(Template::FixCode, &FixContext { error: &error }).map_err(setup)?));
    }
    Ok(Err(format!("the code still failed after {} tries: {last_error}", ctx.settings.code_tries.max(1))))
}

/// A sample whose model call failed for good (refused, filtered, cut or late every time) is
/// discarded with the reason; the other samples go on.
fn discard_failed_call<T>(ctx: &Context, iteration: u32, candidate: u32, outcome: Result<Option<T>, EngineError>) -> Result<Option<T>, EngineError> {
    match outcome {
        Err(e) => match e.call_failure() {
            Some(reason) => {
                ctx.emit(Event::ProposalDiscarded { iteration, candidate, reason, reply: String::new() })?;
                Ok(None)
            }
            None => Err(e),
        },
        ok => ok,
    }
}

/// ActionCreation for sample `k`.
async fn create_candidate(ctx: &Context, k: u32) -> Result<Option<Library>, EngineError> {
    discard_failed_call(ctx, 0, k, create_from_sample(ctx, k).await)
}

async fn create_from_sample(ctx: &Context, k: u32) -> Result<Option<Library>, EngineError> {
    let prompt = render(
        Template::CreateActions,
        &CreateContext {
            instruction: &ctx.parts.instruction,
            example: &ctx.parts.example,
            action_example: &ctx.parts.action_example,
            function_example: &ctx.parts.function_example,
            own_example: ctx.settings.creation_example_from_env,
            basic_actions: &ctx.parts.basic_actions,
            keep_basic: keep_basic_actions("", false).map_err(setup)?,
        },
    )
    .map_err(setup)?;
    let messages = vec![Message::system(ctx.parts.system.clone()), Message::user(prompt)];
    let extract = |reply: &str| {
        let code = code_blocks(reply).join("\n");
        if code.trim().is_empty() {
            Err("the reply has no python code".to_string())
        } else {
            Ok(code)
        }
    };
    match code_until_valid(ctx, &Library::default(), messages, &format!("create actions #{k}"), &format!("create/{k}"), k, None, extract).await? {
        Ok(functions) => Ok(Some(describe(ctx, merge(&Library::default(), &functions).0).await?)),
        Err(reason) => {
            ctx.emit(Event::ProposalDiscarded { iteration: 0, candidate: k, reason, reply: String::new() })?;
            Ok(None)
        }
    }
}

/// The episode up to step `upto`, with the first `omit` steps left out (and said to be).
fn trajectory_text(episode: &EpisodeRecord, upto: usize, omit: usize) -> String {
    let mut out = format!("Goal: {}\nObservation: {}\n", episode.goal, episode.initial);
    if omit > 0 {
        out.push_str(&format!("({omit} earlier steps are not shown.)\n"));
    }
    for s in episode.steps.iter().take(upto + 1).skip(omit) {
        out.push_str(&format!("{}\nObservation: {}\n", s.line, s.observation));
    }
    out.trim_end().to_string()
}

/// The ActionLearn prompt with as much of the trajectory as the learner's context window
/// takes: the oldest steps go first, the failed step always stays.
fn fit_trajectory(
    episode: &EpisodeRecord,
    upto: usize,
    budget: Option<PromptBudget>,
    prompt: impl Fn(&str) -> Result<Vec<Message>, EngineError>,
) -> Result<Vec<Message>, EngineError> {
    let shown = episode.steps.len().min(upto + 1);
    let mut omit = 0;
    loop {
        let messages = prompt(&trajectory_text(episode, upto, omit))?;
        match budget {
            Some(b) if omit + 1 < shown && !b.fits(&messages) => omit += 1,
            _ => return Ok(messages),
        }
    }
}

fn substeps_text(episode: &EpisodeRecord, case: &ErrorCase) -> String {
    let step = &episode.steps[case.step];
    let mut lines: Vec<String> = step.substeps.iter().map(|s| format!("Action: {}\nObservation: {}", s.action, s.observation)).collect();
    if let Some(e) = &step.error {
        lines.push(format!("Python error: {e}"));
    }
    if lines.is_empty() {
        "(no basic action ran)".into()
    } else {
        lines.join("\n")
    }
}

/// The basic action an error case without a learned call failed in (empty when there is none).
fn failed_basic_action<'a>(ctx: &Context, episode: &'a EpisodeRecord, case: &ErrorCase) -> &'a str {
    if !case.function.is_empty() {
        return "";
    }
    let name = episode.steps.get(case.step).and_then(|s| s.action.as_deref()).and_then(|a| a.split('(').next()).map(str::trim).unwrap_or("");
    if ctx.parts.basic_actions.iter().any(|b| b == name) {
        name
    } else {
        ""
    }
}

/// Why an improvement of this kind is not taken in this run (an ablation leaves it out).
fn kind_refused(kinds: &str, kind: ImproveKind) -> Option<String> {
    match (kinds, kind) {
        ("plan", ImproveKind::Update) => Some("this run learns notes only: answer with a Plan (a note on a function), not an Update".into()),
        ("update", ImproveKind::Plan) => Some("this run learns by rewriting functions only: answer with an Update, not a Plan".into()),
        _ => None,
    }
}

/// One ActionLearn proposal (sample `k`) for the error case.
async fn propose(
    ctx: &Context,
    iteration: u32,
    k: u32,
    incumbent: &Library,
    episode: &EpisodeRecord,
    case: &ErrorCase,
) -> Result<Option<(ReviewRequest, Library)>, EngineError> {
    discard_failed_call(ctx, iteration, k, propose_from_sample(ctx, iteration, k, incumbent, episode, case).await)
}

async fn propose_from_sample(
    ctx: &Context,
    iteration: u32,
    k: u32,
    incumbent: &Library,
    episode: &EpisodeRecord,
    case: &ErrorCase,
) -> Result<Option<(ReviewRequest, Library)>, EngineError> {
    let module = incumbent.module_source();
    let trajectory = trajectory_text(episode, case.step, 0);
    let substeps = substeps_text(episode, case);
    let kinds = Ablation::improvement_kinds(ctx.settings.ablation);
    let notes = kinds != "update";
    let keep_basic = keep_basic_actions("", notes).map_err(setup)?;
    let basic_action = failed_basic_action(ctx, episode, case);
    let keep_failed_basic = keep_basic_actions(basic_action, notes).map_err(setup)?;
    let prompt = |trajectory: &str| -> Result<Vec<Message>, EngineError> {
        let user = render(
            Template::LearnAction,
            &LearnContext {
                instruction: &ctx.parts.instruction,
                action_example: &ctx.parts.action_example,
                basic_actions: &ctx.parts.basic_actions,
                keep_basic: &keep_basic,
                kinds,
                basic_action,
                keep_failed_basic: &keep_failed_basic,
                goal: &episode.goal,
                module: &module,
                trajectory,
                function: &case.function,
                error_info: &case.info,
                substeps: &substeps,
            },
        )
        .map_err(setup)?;
        Ok(vec![Message::system(ctx.parts.system.clone()), Message::user(user)])
    };
    let messages = fit_trajectory(episode, case.step, ctx.prompt_budget(ModelRole::Learner), prompt)?;
    let scope = format!("learn/{iteration}/{k}");
    let reply = ctx
        .ask_reply(ModelRole::Learner, &format!("learn #{k}"), &format!("{scope}/try/0"), messages.clone(), Some(ctx.settings.sample_temperature), k)
        .await?;
    // An answer that cannot be read is asked for again with the reason, up to the code tries,
    // as a failed code check is; the conversation that follows is the one that was read.
    let mut cut = reply.was_cut().then(|| cut_reply_error(&reply));
    let mut first = reply.text;
    let mut messages = messages;
    let mut tries = 1;
    let improvement = loop {
        let read = match cut.take() {
            Some(reason) => Err(reason),
            None => parse_improvement(&first).and_then(|i| match kind_refused(kinds, i.kind) {
                Some(reason) => Err(reason),
                None => Ok(i),
            }),
        };
        match read {
            Ok(i) => break i,
            Err(reason) if tries < ctx.settings.code_tries.max(1) => {
                let revise =
                    render(Template::Revise, &ReviseContext { problem: &reason, kind: "improvement", name: "", action_example: &ctx.parts.action_example })
                        .map_err(setup)?;
                messages.push(Message::assistant(first));
                messages.push(Message::user(revise));
                fit_conversation(&mut messages, ctx.prompt_budget(ModelRole::Learner));
                let reply = ctx
                    .ask_reply(
                        ModelRole::Learner,
                        &format!("learn #{k} again"),
                        &format!("{scope}/read/{tries}"),
                        messages.clone(),
                        Some(ctx.settings.sample_temperature),
                        k,
                    )
                    .await?;
                cut = reply.was_cut().then(|| cut_reply_error(&reply));
                first = reply.text;
                tries += 1;
            }
            Err(reason) => {
                ctx.emit(Event::ProposalDiscarded {
                    iteration,
                    candidate: k,
                    reason: format!("unreadable answer after {tries} tries: {reason}"),
                    reply: first,
                })?;
                return Ok(None);
            }
        }
    };
    let failed_case = if case.function.is_empty() {
        format!("{trajectory}\n\n(a basic action failed: {})", case.info)
    } else {
        format!("{trajectory}\n\nAtomic steps of {}:\n{substeps}", case.function)
    };
    let mut request = ReviewRequest {
        iteration,
        candidate: k,
        kind: ProposalKind::Plan,
        target: improvement.target.clone(),
        reason: Some(improvement.reason.clone()),
        failed_case: Some(failed_case),
        test_case: improvement.test_case.clone(),
        current: incumbent.clone(),
        proposed: incumbent.clone(),
        edit_error: None,
        mu: None,
        current_mu: None,
    };
    match improvement.kind {
        ImproveKind::Plan => {
            let named = improvement.target.as_deref().filter(|t| incumbent.get(t).is_some());
            let target = if ctx.settings.note_to_named_function { named.unwrap_or(&case.function) } else { &case.function };
            let mut library = incumbent.clone();
            let Some(a) = library.actions.iter_mut().find(|a| a.name == target) else {
                // A failed basic step has no function to attach a note to unless the reply names one.
                let reason = format!("the Plan's note names no function of the library ({})", improvement.target.as_deref().unwrap_or("none"));
                ctx.emit(Event::ProposalDiscarded { iteration, candidate: k, reason, reply: first })?;
                return Ok(None);
            };
            a.notes.push(improvement.content.clone());
            request.target = Some(target.to_string());
            request.proposed = library.clone();
            Ok(Some((request, library)))
        }
        ImproveKind::Update => {
            // The first answer is checked as is; failures are fed back for more tries.
            let code = format!("{}\n{}", improvement.content, improvement.test_case.clone().unwrap_or_default());
            let checked = match validate_on(ctx, incumbent, &code, Some(&episode.problem)).await {
                Ok(functions) => Ok(functions),
                Err(error) => {
                    let mut retry = messages;
                    retry.push(Message::assistant(first));
                    retry.push(Message::user(render(Template::FixCode, &FixContext { error: &error }).map_err(setup)?));
                    let extract = |reply: &str| {
                        let i = parse_improvement(reply)?;
                        Ok(format!("{}\n{}", i.content, i.test_case.unwrap_or_default()))
                    };
                    let mut ctx_tries =
                        code_until_valid(ctx, incumbent, retry, &format!("learn #{k} fix"), &format!("{scope}/fix"), k, Some(&episode.problem), extract)
                            .await?;
                    if let Err(e) = &mut ctx_tries {
                        *e = format!("{e} (first error: {error})");
                    }
                    ctx_tries
                }
            };
            match checked {
                Ok(functions) => {
                    let (merged, _) = merge(incumbent, &functions);
                    let library = describe(ctx, merged).await?;
                    request.kind = ProposalKind::Update;
                    request.proposed = library.clone();
                    Ok(Some((request, library)))
                }
                Err(reason) => {
                    ctx.emit(Event::ProposalDiscarded { iteration, candidate: k, reason, reply: String::new() })?;
                    Ok(None)
                }
            }
        }
    }
}

/// Runs every candidate on every training problem and scores it.
/// Candidates are numbered from `first` (0 but for a fork's own library, which joins the
/// parent's candidates of its iteration).
async fn evaluate(ctx: &Context, iteration: u32, pool: &[Library], first: u32) -> Result<Vec<(Vec<EpisodeRecord>, Score)>, EngineError> {
    ctx.emit(Event::PhaseStarted { iteration, phase: Phase::Solve })?;
    let jobs = pool.iter().enumerate().map(|(c, library)| async move {
        let c = first as usize + c;
        let episodes = join_all(ctx.settings.train.iter().map(|problem| {
            let spec = EpisodeSpec {
                iteration,
                candidate: Some(c as u32),
                stage: Stage::Train,
                problem: problem.clone(),
                max_steps: ctx.settings.learn_max_steps,
                react: false,
                library: library.clone(),
                tag: String::new(),
                loaded: None,
            };
            async move { run_episode(ctx, &spec).await }
        }))
        .await
        .into_iter()
        .collect::<Result<Vec<_>, _>>()?;
        let s = score(&episodes, ctx.settings.scoring);
        ctx.emit(Event::CandidateScored { iteration, candidate: c as u32, p_succ: s.p_succ, p_stepacc: s.p_stepacc, mu: s.mu })?;
        Ok::<_, EngineError>((episodes, s))
    });
    join_all(jobs).await.into_iter().collect()
}

/// ActionCreation: the first pool of candidates, with their kinds.
async fn create_pool(ctx: &Context) -> Result<(Vec<Library>, Vec<ProposalKind>), EngineError> {
    let k = ctx.settings.samples.max(1);
    let ask_each = ctx.settings.review == ReviewMode::Each;
    ctx.emit(Event::PhaseStarted { iteration: 0, phase: Phase::Create })?;
    let created = join_all((0..k).map(|i| in_lane(stable_id(&format!("lane/create/{i}")), create_candidate(ctx, i)))).await;
    let mut pool: Vec<Library> = Vec::new();
    let mut kinds: Vec<ProposalKind> = Vec::new();
    for (i, c) in created.into_iter().enumerate() {
        let Some(library) = c? else { continue };
        let library = if ask_each {
            let request = ReviewRequest {
                iteration: 0,
                candidate: i as u32,
                kind: ProposalKind::Creation,
                target: None,
                reason: None,
                failed_case: None,
                test_case: None,
                current: Library::default(),
                proposed: library,
                edit_error: None,
                mu: None,
                current_mu: None,
            };
            match review(ctx, &format!("create/{i}"), request).await? {
                Some(l) => l,
                None => continue,
            }
        } else {
            library
        };
        ctx.emit(Event::CandidateAdded { iteration: 0, candidate: pool.len() as u32, kind: ProposalKind::Creation, library: library.clone() })?;
        pool.push(library);
        kinds.push(ProposalKind::Creation);
    }
    if pool.is_empty() {
        // One bad sample must not cost a whole run: go on as Act would, with the basic actions
        // alone, and let ActionLearn add functions from the failures it sees.
        ctx.emit(Event::Notice {
            message: format!("no candidate action library survived creation (all {k} samples were discarded or rejected); learning goes on with the basic actions only, and ActionLearn may add functions")
        })?;
        ctx.emit(Event::CandidateAdded { iteration: 0, candidate: 0, kind: ProposalKind::Creation, library: Library::default() })?;
        pool.push(Library::default());
        kinds.push(ProposalKind::Creation);
    }
    Ok((pool, kinds))
}

/// The learning stage of LearnAct. Returns the learned library.
///
/// A fork enters the loop at iteration N-1, after that iteration's library was chosen: with the
/// parent's library its episodes are taken from the parent's events; with a person's library
/// that library alone is scored, as one more candidate of iteration N-1, and adopted.
pub async fn learn(ctx: &Context) -> Result<Library, EngineError> {
    let k = ctx.settings.samples.max(1);
    let ask_each = ctx.settings.review == ReviewMode::Each;
    let mut incumbent: Option<Library> = None;
    let mut version = 0;
    let mut first_number = 0;
    let mut carried: Option<(Vec<EpisodeRecord>, Library)> = None;
    let (mut pool, mut kinds, first_iteration) = match &ctx.fork {
        None => {
            let (pool, kinds) = create_pool(ctx).await?;
            (pool, kinds, 0)
        }
        Some(fork) => {
            incumbent = Some(fork.library.clone());
            version = fork.version;
            let previous = fork.iteration.saturating_sub(1);
            match &fork.code {
                None => {
                    carried = Some((fork.episodes.clone(), fork.library.clone()));
                    (vec![], vec![], previous)
                }
                Some(code) => {
                    let library = super::fork::edited_library(ctx, fork, code).await?;
                    first_number = fork.candidates;
                    ctx.emit(Event::CandidateAdded { iteration: previous, candidate: first_number, kind: ProposalKind::Forked, library: library.clone() })?;
                    (vec![library], vec![ProposalKind::Forked], previous)
                }
            }
        }
    };
    for iteration in first_iteration..=ctx.settings.iterations {
        let (episodes, library) = match carried.take() {
            Some(state) => state,
            None => choose(ctx, iteration, &pool, &kinds, first_number, incumbent.as_ref(), &mut version).await?,
        };
        first_number = 0;
        let failed = episodes.iter().filter(|e| !e.success).count();
        let episodes = &episodes;
        incumbent = Some(library.clone());
        if iteration == ctx.settings.iterations {
            break;
        }
        let case = select_error_case(episodes, ctx.settings.scoring)
            .or_else(|| ctx.settings.learn_from_basic_failures.then(|| select_basic_error_case(episodes)).flatten());
        let Some(case) = case else {
            if failed > 0 {
                ctx.emit(Event::Notice {
                    message: format!(
                        "learning stopped after iteration {iteration} with {failed} of {} training episodes unsolved: none of them failed in a learned call, and this preset learns only from failed learned calls",
                        episodes.len()
                    ),
                })?;
            }
            ctx.emit(Event::LearningConverged { iteration })?;
            break;
        };
        let episode = &episodes[case.episode];
        ctx.emit(Event::ErrorCaseSelected {
            iteration,
            episode: episode.id,
            step: case.step as u32 + 1,
            substep: case.substep.map(|s| s as u32),
            function: case.function.clone(),
            info: case.info.clone(),
        })?;
        ctx.emit(Event::PhaseStarted { iteration: iteration + 1, phase: Phase::Learn })?;
        let proposals =
            join_all((0..k).map(|i| in_lane(stable_id(&format!("lane/propose/{iteration}/{i}")), propose(ctx, iteration + 1, i, &library, episode, &case))))
                .await;
        pool = vec![library.clone()];
        kinds = vec![ProposalKind::Incumbent];
        ctx.emit(Event::CandidateAdded { iteration: iteration + 1, candidate: 0, kind: ProposalKind::Incumbent, library: library.clone() })?;
        for (i, p) in proposals.into_iter().enumerate() {
            let Some((request, proposed)) = p? else { continue };
            let kind = request.kind;
            let proposed = if ask_each {
                match review(ctx, &format!("learn/{}/{i}", iteration + 1), request).await? {
                    Some(l) => l,
                    None => continue,
                }
            } else {
                proposed
            };
            ctx.emit(Event::CandidateAdded { iteration: iteration + 1, candidate: pool.len() as u32, kind, library: proposed.clone() })?;
            pool.push(proposed);
            kinds.push(kind);
        }
    }
    Ok(incumbent.unwrap_or_default())
}

/// Scores the pool and adopts the best candidate (asking the reviewer about it in `best` mode).
/// Returns the adopted library's training episodes and the library.
async fn choose(
    ctx: &Context,
    iteration: u32,
    pool: &[Library],
    kinds: &[ProposalKind],
    first_number: u32,
    incumbent: Option<&Library>,
    version: &mut u32,
) -> Result<(Vec<EpisodeRecord>, Library), EngineError> {
    let results = evaluate(ctx, iteration, pool, first_number).await?;
    let scores: Vec<Score> = results.iter().map(|(_, s)| *s).collect();
    let mut order: Vec<usize> = (0..pool.len()).collect();
    // Best first, ties in pool order (the incumbent is first from the second round on).
    order.sort_by(|&a, &b| scores[b].mu.partial_cmp(&scores[a].mu).unwrap_or(std::cmp::Ordering::Equal).then(a.cmp(&b)));
    debug_assert_eq!(Some(order[0]), best(&scores));
    let mut chosen = None;
    for &c in &order {
        // The first of a pool that has an incumbent is taken without asking: the incumbent, or
        // the library a person gave a fork (alone in its pool).
        let is_incumbent = incumbent.is_some() && c == 0;
        if ctx.settings.review != ReviewMode::Best || is_incumbent {
            chosen = Some((c, pool[c].clone()));
            break;
        }
        let request = ReviewRequest {
            iteration,
            candidate: first_number + c as u32,
            kind: kinds[c],
            target: None,
            reason: Some(format!("the best candidate of round {iteration} (μ = {:.3})", scores[c].mu)),
            failed_case: None,
            test_case: None,
            current: incumbent.cloned().unwrap_or_default(),
            proposed: pool[c].clone(),
            edit_error: None,
            mu: Some(scores[c].mu),
            // The incumbent is the pool's first library from the second round on.
            current_mu: incumbent.is_some().then(|| scores[0].mu),
        };
        if let Some(l) = review(ctx, &format!("best/{iteration}/{c}"), request).await? {
            chosen = Some((c, l));
            break;
        }
    }
    let Some((c, library)) = chosen else {
        return Err(EngineError::NoCandidates("every candidate was rejected".into()));
    };
    let (episodes, s) = &results[c];
    let changed = incumbent != Some(&library);
    if changed || *version == 0 {
        *version += 1;
        if let Some(dir) = &ctx.run_dir {
            dir.write_library(*version, &library)?;
        }
        ctx.emit(Event::LibraryAdopted { iteration, candidate: first_number + c as u32, version: *version, mu: Some(s.mu), library: library.clone() })?;
    }
    Ok((episodes.clone(), library))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::learn::episode::StepRecord;
    use crate::llm::tokens::TokenCounter;

    fn episode(steps: usize) -> EpisodeRecord {
        let step = |i: usize| StepRecord {
            reply: String::new(),
            line: format!("Action: step_{i}()"),
            action: Some(format!("step_{i}()")),
            observation: format!("Observation text number {i}, long enough to count."),
            valid: true,
            function: None,
            substeps: vec![],
            error: None,
        };
        EpisodeRecord {
            id: 1,
            problem: "p".into(),
            goal: "The goal.".into(),
            initial: "The start.".into(),
            steps: (0..steps).map(step).collect(),
            success: false,
            progress: 0.0,
        }
    }

    #[test]
    fn a_small_window_shortens_the_trajectory_but_keeps_the_failed_step() {
        let ep = episode(40);
        let prompt = |t: &str| Ok(vec![Message::user(format!("Fix this.\n{t}\nFailed reason:"))]);
        let counter = TokenCounter::estimate();
        let full = fit_trajectory(&ep, 30, None, prompt).unwrap();
        let whole = counter.count_messages(&full);
        assert!(!full[0].content.contains("not shown") && full[0].content.contains("step_0()") && !full[0].content.contains("step_31()"));
        let budget = PromptBudget { tokens: whole / 2, counter: &counter };
        let cut = fit_trajectory(&ep, 30, Some(budget), prompt).unwrap();
        let text = &cut[0].content;
        assert!(budget.fits(&cut), "{text}");
        assert!(text.contains("Goal: The goal.\nObservation: The start.\n(") && text.contains("earlier steps are not shown.)"), "{text}");
        assert!(!text.contains("step_0()") && text.contains("step_30()"), "{text}");
        let tiny = PromptBudget { tokens: 1, counter: &counter };
        let bare = fit_trajectory(&ep, 30, Some(tiny), prompt).unwrap();
        assert!(bare[0].content.contains("(30 earlier steps are not shown.)\nAction: step_30()"), "{}", bare[0].content);
    }
}
