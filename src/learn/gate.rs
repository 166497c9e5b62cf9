//! Asking about a proposal and applying the answer. The answer is the first of: a decision
//! the earlier process of a resumed run recorded, a rule of the run's review policy, the
//! reviewer in this process, a decision filed in the run directory by a person attached from
//! another terminal, or the review timeout. Whatever answers is filed in the run directory
//! too, so two answers at once cannot both count, and is recorded as an event with who gave it.
//! An edit is checked like learner code before it counts; a refused edit goes back to the
//! reviewer with the reason. An edit that passes the check is adopted as it is.
//!
//! A proposal that failed its code check (`ReviewRequest::failed_check`) has nothing to accept:
//! a person may edit it into shape or reject it (no rule decides it), and a timeout that would
//! accept it discards it instead.

use std::time::Duration;

use crate::run::edit_seed::plan_edit_target;
use crate::run::events::{Event, Library, PersonEdit, ProposalKind, ReviewDecision, ReviewRequest};
use crate::run::review_files::{file_decision, read_ballot, reviews_dir, Ballot, Filing};

use super::context::{stable_id, Context, EngineError};
use super::library::{describe, merge, pre_check_edit, validate};
use super::review::UNSCORED_ONLY_FOR_A_WINNER;
use super::review_rules::{first_match, OnTimeout};

/// How many times an edit may be refused before the proposal is rejected.
const MAX_EDIT_ROUNDS: u32 = 8;

/// How often the run directory is looked at for a decision from elsewhere.
const BALLOT_POLL: Duration = Duration::from_millis(200);

/// What a review decided about a proposal it did not reject.
#[derive(Debug, Clone)]
pub struct Decided {
    /// The library to use: the proposal's, or the person's edit of it.
    pub library: Library,
    /// Whether a person's edit replaced the proposal (a rescue when it had failed its check).
    pub by_person: Option<PersonEdit>,
    /// The person chose to adopt their edit without scoring it.
    pub unscored: bool,
}

/// Asks about `request`. Returns what to use, or `None` when the proposal is rejected.
pub async fn review(ctx: &Context, scope: &str, mut request: ReviewRequest) -> Result<Option<Decided>, EngineError> {
    request.allowed_imports = ctx.runtime.allowed_imports.clone();
    let failed = request.failed_check.is_some();
    for round in 0..MAX_EDIT_ROUNDS {
        let review = stable_id(&format!("review/{scope}/{round}"));
        ctx.emit(Event::ReviewRequested { review, request: request.clone() })?;
        let (decision, reviewer) = decide(ctx, review, &request).await?;
        ctx.emit(Event::ReviewDecided { review, decision: decision.clone(), reviewer: reviewer.clone() })?;
        match decision {
            ReviewDecision::Accept if failed => {
                if reviewer == "timeout" {
                    return Ok(None);
                }
                let why = request.failed_check.as_ref().map_or("", |f| f.failed.short());
                request.edit_error = Some(format!("there is nothing to accept as it is ({why}): edit it into shape, or reject it"));
            }
            ReviewDecision::Accept => return Ok(Some(Decided { library: request.proposed, by_person: None, unscored: false })),
            ReviewDecision::Reject => return Ok(None),
            // As the TUI refuses its key: a proposal not scored before the question is scored
            // when it enters the pool, so its edit cannot skip that.
            ReviewDecision::Edit { unscored: true, .. } if request.mu.is_none() => request.edit_error = Some(UNSCORED_ONLY_FOR_A_WINNER.into()),
            // The reviewer wrote the edit, so once it passes the check it is their decision:
            // asking them to accept their own text again would only repeat the question.
            ReviewDecision::Edit { text, unscored } => match apply_edit(ctx, &request, &text).await {
                Ok(library) => {
                    let by_person = if failed { PersonEdit::Rescued } else { PersonEdit::Edited };
                    return Ok(Some(Decided { library, by_person: Some(by_person), unscored }));
                }
                Err(error) => request.edit_error = Some(error),
            },
        }
    }
    Ok(None)
}

/// The decision about one review and who took it.
async fn decide(ctx: &Context, review: u64, request: &ReviewRequest) -> Result<(ReviewDecision, String), EngineError> {
    if let Some(earlier) = ctx.emitter.earlier_decision(review) {
        return Ok(earlier);
    }
    let inbox = ctx.run_dir.as_ref().map(|d| d.path.clone());
    // Filed while no engine was running (the run was killed while it waited).
    if let Some(dir) = &inbox {
        if let Ballot::Decided(filed) = read_ballot(dir, review) {
            return Ok((filed.decision, filed.reviewer));
        }
    }
    if let Some(rule) = first_match(&ctx.settings.review_rules, request) {
        return Ok(claim(ctx, review, rule.decision(), rule.reviewer()));
    }
    if !ctx.reviewer.attached() && inbox.is_none() {
        return Err(EngineError::ReviewAbandoned);
    }
    if let Some(dir) = &inbox {
        // Where a decision from elsewhere goes; made now so that people and scripts find it.
        let _ = std::fs::create_dir_all(reviews_dir(dir));
    }
    let mut asked = ctx.reviewer.attached().then(|| ctx.reviewer.ask(review, request));
    let timeout = ctx.settings.review_timeout_secs.map(Duration::from_secs);
    let deadline = timeout.map(|t| tokio::time::Instant::now() + t);
    let mut timed_out = false;
    let mut ballots = inbox.clone().map(|dir| watch_ballots(BALLOT_POLL, move || read_ballot(&dir, review)));
    loop {
        tokio::select! {
            answer = async { match asked.as_mut() { Some(rx) => rx.await, None => std::future::pending().await } } => match answer {
                Ok(decision) => return Ok(claim(ctx, review, decision, ctx.reviewer.name().to_string())),
                Err(_) if inbox.is_some() => {
                    asked = None;
                    let dir = ctx.run_dir.as_ref().map_or_else(|| "DIR".to_string(), |d| d.path.display().to_string());
                    let name = crate::run::names::proposal_name(request.iteration, request.candidate);
                    ctx.emit(Event::Notice { message: format!("the reviewer in this process went away; the review of {name} waits for a decision from `learnact show --follow {dir} --review`") })?;
                }
                Err(_) => return Err(EngineError::ReviewAbandoned),
            },
            ballot = async { match ballots.as_mut() { Some(rx) => rx.recv().await, None => std::future::pending().await } } => match ballot {
                Some(Ballot::Decided(filed)) => return Ok((filed.decision, filed.reviewer)),
                Some(Ballot::Garbled { reason, set_aside }) => ctx.emit(Event::Notice {
                    message: format!(
                        "the decision file for the review of {} could not be read ({reason}); it was moved to {} and the review still waits",
                        crate::run::names::proposal_name(request.iteration, request.candidate),
                        set_aside.display()
                    ),
                })?,
                Some(Ballot::Empty) => {}
                // The watch ended without a decision (its thread panicked): the directory
                // has nothing more to say.
                None => ballots = None,
            },
            _ = async { match deadline { Some(d) => tokio::time::sleep_until(d).await, None => std::future::pending().await } }, if !timed_out => {
                timed_out = true;
                let waited_secs = timeout.map(|t| t.as_secs()).unwrap_or(0);
                let on_timeout = ctx.settings.on_timeout;
                ctx.emit(Event::ReviewTimedOut { review, waited_secs, outcome: on_timeout.outcome().into() })?;
                match on_timeout {
                    OnTimeout::Accept => return Ok(claim(ctx, review, ReviewDecision::Accept, "timeout".into())),
                    OnTimeout::Reject => return Ok(claim(ctx, review, ReviewDecision::Reject, "timeout".into())),
                    OnTimeout::Pause => {}
                }
            }
        }
    }
}

/// What `read` finds in the run directory for one review, read every `poll` for the whole wait
/// by one blocking thread (not one task per look; a run directory on a slow or network disk
/// must not stall the runtime's workers): anything but an empty ballot is sent on. The thread
/// stops after a decision, or within a `poll` of the receiver being dropped (the review was
/// answered another way).
fn watch_ballots(poll: Duration, mut read: impl FnMut() -> Ballot + Send + 'static) -> tokio::sync::mpsc::Receiver<Ballot> {
    let (tx, rx) = tokio::sync::mpsc::channel(1);
    tokio::task::spawn_blocking(move || {
        while !tx.is_closed() {
            let ballot = read();
            let decided = matches!(ballot, Ballot::Decided(_));
            if !matches!(ballot, Ballot::Empty) && (tx.blocking_send(ballot).is_err() || decided) {
                return;
            }
            std::thread::sleep(poll);
        }
    });
    rx
}

/// Files a decision taken here. If a decision from elsewhere got there first, that one counts.
fn claim(ctx: &Context, review: u64, decision: ReviewDecision, reviewer: String) -> (ReviewDecision, String) {
    let Some(dir) = &ctx.run_dir else { return (decision, reviewer) };
    match crate::shared::blocking::off_runtime(|| file_decision(&dir.path, review, &decision, &reviewer)) {
        Ok(Filing::Filed) => (decision, reviewer),
        Ok(Filing::AlreadyDecided(first)) => (first.decision, first.reviewer),
        // A run directory we cannot write to must not stop the run: the event still records it.
        Err(_) => (decision, reviewer),
    }
}

async fn apply_edit(ctx: &Context, request: &ReviewRequest, text: &str) -> Result<Library, String> {
    pre_check_edit(request, text)?;
    if request.kind == ProposalKind::Plan {
        let (target, note) = plan_edit_target(request, text)?;
        let mut library = request.current.clone();
        let action = library.actions.iter_mut().find(|a| a.name == target).ok_or_else(|| format!("the library has no function '{target}'"))?;
        action.notes.push(note);
        return Ok(library);
    }
    let functions = validate(ctx, &request.current, text).await?;
    // A creation proposal is judged against the empty library, so merging yields exactly the
    // edited functions; an Update's edit joins the current library.
    let (library, _) = merge(&request.current, &functions);
    describe(ctx, library).await.map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::review_files::FiledDecision;
    use std::collections::HashSet;
    use std::sync::atomic::{AtomicUsize, Ordering};
    use std::sync::{Arc, Mutex};

    type Threads = Arc<Mutex<HashSet<std::thread::ThreadId>>>;

    /// A watch whose `n`th look finds what `found` says, recording the thread of every look.
    fn watch(found: fn(usize) -> Ballot) -> (tokio::sync::mpsc::Receiver<Ballot>, Threads, Arc<AtomicUsize>) {
        let (threads, looks) = (Threads::default(), Arc::new(AtomicUsize::new(0)));
        let (t, l) = (threads.clone(), looks.clone());
        let rx = watch_ballots(Duration::from_millis(1), move || {
            t.lock().unwrap().insert(std::thread::current().id());
            found(l.fetch_add(1, Ordering::SeqCst))
        });
        (rx, threads, looks)
    }

    #[tokio::test(flavor = "multi_thread")]
    async fn one_thread_looks_for_a_review_s_whole_wait_and_stops_at_its_decision() {
        let (mut rx, threads, looks) = watch(|n| match n {
            3 => Ballot::Garbled { reason: "not JSON".into(), set_aside: "1.garbled-0".into() },
            9 => Ballot::Decided(FiledDecision { decision: ReviewDecision::Accept, reviewer: "ann".into(), time_ms: 0 }),
            _ => Ballot::Empty,
        });
        assert!(matches!(rx.recv().await, Some(Ballot::Garbled { .. })), "a garbled file is reported and the watch goes on");
        assert!(matches!(rx.recv().await, Some(Ballot::Decided(d)) if d.reviewer == "ann"));
        assert!(rx.recv().await.is_none(), "the watch ends with the decision");
        assert_eq!(looks.load(Ordering::SeqCst), 10, "nothing is looked at after the decision");
        assert_eq!(threads.lock().unwrap().len(), 1, "every look on one thread");
    }

    #[tokio::test(flavor = "multi_thread")]
    async fn the_watch_stops_once_nobody_waits_for_it() {
        let (rx, threads, looks) = watch(|_| Ballot::Empty);
        while looks.load(Ordering::SeqCst) < 3 {
            tokio::time::sleep(Duration::from_millis(1)).await;
        }
        drop(rx);
        // The thread ends and drops what its reads held; a bound only so a thread that keeps
        // going fails the test instead of hanging it.
        for _ in 0..10_000 {
            if Arc::strong_count(&threads) == 1 {
                return;
            }
            tokio::time::sleep(Duration::from_millis(1)).await;
        }
        panic!("the watch went on after its receiver was dropped ({} looks)", looks.load(Ordering::SeqCst));
    }
}
