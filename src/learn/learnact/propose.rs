//! Asking the learner: ActionCreation samples and ActionLearn proposals, each asked again
//! until its code passes the checks, and what a failed sample leaves for review.

use crate::agent::{keep_basic_actions, render, Template};
use crate::llm::Message;
use crate::python::source::FunctionInfo;
use crate::run::edit_seed::{orphan_note_seed, unreadable_note_seed, unreadable_seed};
use crate::run::events::{CheckFailed, Event, FailedCheck, Library, ModelRole, ProposalKind, ReviewRequest};
use crate::run::names::candidate_letter;

use super::prompts::*;
use crate::learn::context::{setup, Context, EngineError, ModelCall};
use crate::learn::episode::EpisodeRecord;
use crate::learn::library::{describe, merge, validate_on, ReviseContext};
use crate::learn::proposal::{code_blocks, parse_improvement, ImproveKind};
use crate::learn::score::ErrorCase;
use crate::learn::settings::{Ablation, ImprovementKinds};

/// Code that still failed its check after the automatic tries: the sentence a discard gives,
/// and what a reviewer needs to put it into shape.
pub(super) struct CheckFailure {
    pub(super) reason: String,
    pub(super) check: FailedCheck,
}

/// Asks for code until it passes the checks (or the tries run out), feeding each failure back;
/// each try is asked at `call`'s scope followed by `/try/N`. The test case runs on `problem`
/// (the error case's own), else on the first training problem.
pub(super) async fn code_until_valid(
    ctx: &Context,
    base: &Library,
    mut messages: Vec<Message>,
    call: ModelCall<'_>,
    problem: Option<&str>,
    extract: impl Fn(&str) -> Result<String, String>,
) -> Result<Result<Vec<FunctionInfo>, CheckFailure>, EngineError> {
    let mut last = FailedCheck { error: String::new(), reply: String::new(), code: String::new(), failed: CheckFailed::Code };
    for attempt in 0..ctx.settings.code_tries.max(1) {
        fit_conversation(&mut messages, ctx.prompt_budget(ModelRole::Learner));
        let reply =
            ctx.ask(ModelCall { scope: &format!("{}/try/{attempt}", call.scope), ..call }, messages.clone(), Some(ctx.settings.sample_temperature)).await?;
        // A reply without code is fed back like any other failure: small models often answer
        // in prose first and write the code when told.
        let (error, code) = if reply.was_cut() {
            (cut_reply_error(&reply), code_blocks(&reply.text).join("\n"))
        } else {
            match extract(&reply.text) {
                Ok(code) => match validate_on(ctx, base, &code, problem).await {
                    Ok(functions) => return Ok(Ok(functions)),
                    Err(e) => (e, code),
                },
                Err(e) => (e, code_blocks(&reply.text).join("\n")),
            }
        };
        last = FailedCheck { error: error.clone(), reply: reply.text.clone(), code, failed: CheckFailed::Code };
        messages.push(Message::assistant(reply.text));
        messages.push(Message::user(render(Template::FixCode, &FixContext { error: &error }).map_err(setup)?));
    }
    let reason = format!("the code still failed after {} tries: {}", ctx.settings.code_tries.max(1), last.error);
    Ok(Err(CheckFailure { reason, check: last }))
}

/// A proposal on its way to the pool: its review request, which carries its number, kind,
/// target and library, and for one that failed its code check the reason a discard gives.
pub(super) struct Proposal {
    pub(super) request: ReviewRequest,
    pub(super) failed: Option<String>,
}

impl Proposal {
    pub(super) fn new(iteration: u32, candidate: u32, kind: ProposalKind, current: &Library, proposed: Library) -> Proposal {
        let request = ReviewRequest {
            iteration,
            candidate,
            kind,
            target: None,
            reason: None,
            failed_case: None,
            test_case: None,
            current: current.clone(),
            proposed,
            edit_error: None,
            mu: None,
            current_mu: None,
            failed_check: None,
            allowed_imports: Vec::new(),
        };
        Proposal { request, failed: None }
    }

    /// The proposal's code failed its check: `proposed` stays the action space as it is.
    pub(super) fn failed(mut self, failure: CheckFailure) -> Proposal {
        self.request.proposed = self.request.current.clone();
        self.request.failed_check = Some(failure.check);
        self.failed = Some(failure.reason);
        self
    }
}

/// A sample whose model call failed for good (refused, filtered, cut or late every time) is
/// discarded with the reason; the other samples go on.
pub(super) fn discard_failed_call<T>(ctx: &Context, iteration: u32, candidate: u32, outcome: Result<T, EngineError>) -> Result<Option<T>, EngineError> {
    match outcome {
        Ok(value) => Ok(Some(value)),
        Err(e) => match e.call_failure() {
            Some(reason) => {
                ctx.emit(Event::ProposalDiscarded { iteration, candidate, reason, reply: String::new() })?;
                Ok(None)
            }
            None => Err(e),
        },
    }
}

/// ActionCreation for sample `k`, proposed as candidate `k` of iteration 0 (`None`: its model
/// call failed for good and it was discarded).
pub(super) async fn create_candidate(ctx: &Context, k: u32) -> Result<Option<Proposal>, EngineError> {
    discard_failed_call(ctx, 0, k, create_from_sample(ctx, k).await)
}

pub(super) async fn create_from_sample(ctx: &Context, k: u32) -> Result<Proposal, EngineError> {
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
            queries: &ctx.parts.queries,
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
    let empty = Library::default();
    // Named as the person sees the proposal (`create actions A`); the scope keeps the sample.
    let (purpose, scope) = (format!("create actions {}", candidate_letter(k)), format!("create/{k}"));
    let checked = code_until_valid(ctx, &empty, messages, ModelCall::new(ModelRole::Learner, &purpose, &scope).sample(k), None, extract).await?;
    Ok(match checked {
        Ok(functions) => Proposal::new(0, k, ProposalKind::Creation, &empty, describe(ctx, merge(&empty, &functions).0).await?),
        Err(failure) => Proposal::new(0, k, ProposalKind::Creation, &empty, empty.clone()).failed(failure),
    })
}

/// Why an improvement of this kind is not taken in this run (an ablation leaves it out).
pub(super) fn kind_refused(kinds: ImprovementKinds, kind: ImproveKind) -> Option<String> {
    match (kinds, kind) {
        (ImprovementKinds::Plan, ImproveKind::Update) => Some("this run learns notes only: answer with a Plan (a note on a function), not an Update".into()),
        (ImprovementKinds::Update, ImproveKind::Plan) => Some("this run learns by rewriting functions only: answer with an Update, not a Plan".into()),
        _ => None,
    }
}

/// One ActionLearn proposal (sample `k`, candidate `k + 1` after the incumbent) for the error
/// case; `None` when its model call failed for good. An answer that could not be read, or a
/// note on no function, is a proposal that failed its check (see [`Proposal::failed`]).
pub(super) async fn propose(
    ctx: &Context,
    iteration: u32,
    k: u32,
    incumbent: &Library,
    episode: &EpisodeRecord,
    case: &ErrorCase,
) -> Result<Option<Proposal>, EngineError> {
    Ok(discard_failed_call(ctx, iteration, k + 1, propose_from_sample(ctx, iteration, k, incumbent, episode, case).await)?.flatten())
}

pub(super) async fn propose_from_sample(
    ctx: &Context,
    iteration: u32,
    k: u32,
    incumbent: &Library,
    episode: &EpisodeRecord,
    case: &ErrorCase,
) -> Result<Option<Proposal>, EngineError> {
    let number = k + 1;
    // The calls are named by the proposal they write, as the Episodes list names it (`i1 B`).
    let who = format!("i{iteration} {}", candidate_letter(number));
    let module = incumbent.module_source();
    let trajectory = trajectory_text(episode, case.step, 0);
    let substeps = substeps_text(episode, case);
    let kinds = Ablation::improvement_kinds(ctx.settings.ablation);
    let notes = kinds.has_notes();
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
                queries: &ctx.parts.queries,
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
    let failed_case = if case.function.is_empty() {
        format!("{trajectory}\n\n(a basic action failed: {})", case.info)
    } else {
        format!("{trajectory}\n\nAtomic steps of {}:\n{substeps}", case.function)
    };
    let scope = format!("learn/{iteration}/{k}");
    let reply = ctx
        .ask(
            ModelCall::new(ModelRole::Learner, &format!("learn {who}"), &format!("{scope}/try/0")).sample(k),
            messages.clone(),
            Some(ctx.settings.sample_temperature),
        )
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
                    .ask(
                        ModelCall::new(ModelRole::Learner, &format!("learn {who} again"), &format!("{scope}/read/{tries}")).sample(k),
                        messages.clone(),
                        Some(ctx.settings.sample_temperature),
                    )
                    .await?;
                cut = reply.was_cut().then(|| cut_reply_error(&reply));
                first = reply.text;
                tries += 1;
            }
            Err(reason) => {
                // Discarded in `auto` mode (by `admit`, with this reason); a reviewer gets the
                // text to edit into a proposal.
                let reason = format!("unreadable answer after {tries} tries: {reason}");
                // A run that learns notes only asks the person for a note, as it asks the
                // learner; only a library without functions needs code (there is nothing to
                // put a note on).
                let as_note = kinds == ImprovementKinds::Plan && !incumbent.actions.is_empty();
                let function = Some(case.function.as_str()).filter(|f| incumbent.get(f).is_some());
                let (kind, code) = if as_note {
                    (ProposalKind::Plan, unreadable_note_seed(&reason, &first, incumbent, function))
                } else {
                    (ProposalKind::Update, unreadable_seed(&reason, &first, &code_blocks(&first).join("\n")))
                };
                let check = FailedCheck { error: reason.clone(), reply: first, code, failed: CheckFailed::Unreadable };
                let mut proposal = Proposal::new(iteration, number, kind, incumbent, incumbent.clone());
                proposal.request.failed_case = Some(failed_case);
                if as_note {
                    proposal.request.target = function.map(str::to_string);
                }
                return Ok(Some(proposal.failed(CheckFailure { reason, check })));
            }
        }
    };
    let mut proposal = Proposal::new(iteration, number, ProposalKind::Plan, incumbent, incumbent.clone());
    let request = &mut proposal.request;
    request.target = improvement.target.clone();
    request.reason = Some(improvement.reason.clone());
    request.failed_case = Some(failed_case);
    request.test_case = improvement.test_case.clone();
    match improvement.kind {
        ImproveKind::Plan => {
            let named = improvement.target.as_deref().filter(|t| incumbent.get(t).is_some());
            let target = if ctx.settings.note_to_named_function { named.unwrap_or(&case.function) } else { &case.function };
            let mut library = incumbent.clone();
            let Some(a) = library.actions.iter_mut().find(|a| a.name == target) else {
                // A failed basic step has no function to attach a note to unless the reply
                // names one: discarded in `auto` mode (by `admit`), put to a reviewer to choose
                // the function (or, in a library without functions, to write one) otherwise.
                let named = improvement.target.as_deref();
                let reason = format!("the Plan's note names no function of the library ({})", named.unwrap_or("none"));
                let code = orphan_note_seed(incumbent, named, &improvement.content);
                if incumbent.actions.is_empty() {
                    request.kind = ProposalKind::Update;
                }
                let check = FailedCheck { error: reason.clone(), reply: first, code, failed: CheckFailed::NoteWithoutFunction };
                return Ok(Some(proposal.failed(CheckFailure { reason, check })));
            };
            a.notes.push(improvement.content.clone());
            request.target = Some(target.to_string());
            request.proposed = library;
            Ok(Some(proposal))
        }
        ImproveKind::Update => {
            request.kind = ProposalKind::Update;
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
                    let (fix_purpose, fix_scope) = (format!("learn {who} fix"), format!("{scope}/fix"));
                    let mut tried = code_until_valid(
                        ctx,
                        incumbent,
                        retry,
                        ModelCall::new(ModelRole::Learner, &fix_purpose, &fix_scope).sample(k),
                        Some(&episode.problem),
                        extract,
                    )
                    .await?;
                    if let Err(failure) = &mut tried {
                        failure.reason = format!("{} (first error: {error})", failure.reason);
                        if failure.check.code.trim().is_empty() {
                            // No later reply had readable code: the first answer's is what to fix.
                            failure.check.code = code;
                        }
                    }
                    tried
                }
            };
            match checked {
                Ok(functions) => {
                    let (merged, _) = merge(incumbent, &functions);
                    request.proposed = describe(ctx, merged).await?;
                    Ok(Some(proposal))
                }
                Err(failure) => Ok(Some(proposal.failed(failure))),
            }
        }
    }
}
