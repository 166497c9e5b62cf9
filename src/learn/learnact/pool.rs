//! An iteration's pool of candidate libraries: which proposals enter it (the review mode
//! decides), the first pool from ActionCreation, and scoring every candidate on the training problems.

use futures_util::future::join_all;

use crate::llm::turns::in_lane;
use crate::run::events::{Event, Library, PersonEdit, Phase, ProposalKind, Stage};

use super::propose::*;
use crate::learn::context::{stable_id, Context, EngineError};
use crate::learn::episode::{run_episode, EpisodeRecord, EpisodeSpec};
use crate::learn::gate::review;
use crate::learn::review::ReviewMode;
use crate::learn::score::{score, Score};

/// A library in an iteration's pool with the identity it keeps from its review to its
/// adoption.
#[derive(Debug, Clone)]
pub(super) struct Entry {
    pub(super) number: u32,
    pub(super) kind: ProposalKind,
    pub(super) library: Library,
    /// The function an Update or Plan is aimed at (an edit of a Plan's note needs it).
    pub(super) target: Option<String>,
    pub(super) by_person: Option<PersonEdit>,
}

/// Whether a proposal enters the pool, as the review mode has it: `each` asks about every
/// proposal; a proposal that failed its code check goes to the person in `each` and `best`
/// mode (to be edited into shape or rejected) and is discarded in `auto` mode.
pub(super) async fn admit(ctx: &Context, scope: &str, proposal: Proposal) -> Result<Option<Entry>, EngineError> {
    let r = &proposal.request;
    let entry = Entry { number: r.candidate, kind: r.kind, library: r.proposed.clone(), target: r.target.clone(), by_person: None };
    let ask = match (&proposal.failed, ctx.settings.review) {
        (Some(reason), ReviewMode::Auto) => {
            let reply = r.failed_check.as_ref().map(|c| c.reply.clone()).unwrap_or_default();
            ctx.emit(Event::ProposalDiscarded { iteration: r.iteration, candidate: r.candidate, reason: reason.clone(), reply })?;
            return Ok(None);
        }
        (Some(_), _) | (None, ReviewMode::Each) => true,
        (None, _) => false,
    };
    if !ask {
        return Ok(Some(entry));
    }
    // An edit chosen to go unscored is scored with the pool anyway: nothing is adopted here.
    Ok(review(ctx, scope, proposal.request).await?.map(|d| Entry { library: d.library, by_person: d.by_person, ..entry }))
}

/// Adds an entry to the pool, as an event and in the pool.
pub(super) fn add(ctx: &Context, iteration: u32, pool: &mut Vec<Entry>, entry: Entry) -> Result<(), EngineError> {
    ctx.emit(Event::CandidateAdded { iteration, candidate: entry.number, kind: entry.kind, library: entry.library.clone(), by_person: entry.by_person })?;
    pool.push(entry);
    Ok(())
}

/// Runs every candidate on every training problem and scores it, under its own number.
pub(super) async fn evaluate(ctx: &Context, iteration: u32, pool: &[Entry]) -> Result<Vec<(Vec<EpisodeRecord>, Score)>, EngineError> {
    ctx.emit(Event::PhaseStarted { iteration, phase: Phase::Solve })?;
    let jobs = pool.iter().map(|entry| async move {
        let c = entry.number;
        let episodes = join_all(ctx.settings.train.iter().map(|problem| {
            let spec = EpisodeSpec {
                iteration,
                candidate: Some(c),
                stage: Stage::Train,
                problem: problem.clone(),
                max_steps: ctx.settings.learn_max_steps,
                react: false,
                library: entry.library.clone(),
                tag: scoring_tag(entry),
                loaded: None,
            };
            async move { run_episode(ctx, &spec).await }
        }))
        .await
        .into_iter()
        .collect::<Result<Vec<_>, _>>()?;
        let s = score(&episodes, ctx.settings.scoring);
        ctx.emit(Event::CandidateScored { iteration, candidate: c, p_succ: s.p_succ, p_stepacc: s.p_stepacc, mu: s.mu })?;
        Ok::<_, EngineError>((episodes, s))
    });
    join_all(jobs).await.into_iter().collect()
}

/// Keeps the episodes of a candidate scored again after a person's edit apart from the ones
/// of the proposal as it was (the same candidate number runs the same problems twice).
pub(super) fn scoring_tag(entry: &Entry) -> String {
    match entry.by_person {
        Some(PersonEdit::Edited) if entry.kind != ProposalKind::Incumbent => "edited".into(),
        _ => String::new(),
    }
}

/// ActionCreation: the first pool of candidates, each under its sample's number.
pub(super) async fn create_pool(ctx: &Context) -> Result<Vec<Entry>, EngineError> {
    let k = ctx.settings.samples.max(1);
    ctx.emit(Event::PhaseStarted { iteration: 0, phase: Phase::Create })?;
    let created = join_all((0..k).map(|i| in_lane(stable_id(&format!("lane/create/{i}")), create_candidate(ctx, i)))).await;
    let mut pool: Vec<Entry> = Vec::new();
    for (i, proposal) in created.into_iter().enumerate() {
        let Some(proposal) = proposal? else { continue };
        if let Some(entry) = admit(ctx, &format!("create/{i}"), proposal).await? {
            add(ctx, 0, &mut pool, entry)?;
        }
    }
    if pool.is_empty() {
        // One bad sample must not cost a whole run: go on as Act would, with the basic actions
        // alone, and let ActionLearn add functions from the failures it sees.
        ctx.emit(Event::Notice {
            message: format!("no candidate action library survived creation (all {k} samples were discarded or rejected); learning goes on with the basic actions only, and ActionLearn may add functions")
        })?;
        // Numbered after the samples, so it is not taken for one of them.
        let entry = Entry { number: k, kind: ProposalKind::Creation, library: Library::default(), target: None, by_person: None };
        add(ctx, 0, &mut pool, entry)?;
    }
    Ok(pool)
}
