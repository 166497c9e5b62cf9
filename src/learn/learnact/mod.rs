//! The LearnAct loop: ActionCreation (K samples), then rounds of SolveProblem on the training
//! problems, scoring, SelectErrorCase and ActionLearn (K proposals, each checked and reviewed),
//! keeping the best library; then the test stage runs in `learn::mod`.

mod adopt;
mod pool;
mod prompts;
mod propose;

use futures_util::future::join_all;

use crate::llm::turns::in_lane;
use crate::run::events::{Event, Library, Phase, ProposalKind};

use crate::learn::context::{stable_id, Context, EngineError};
use crate::learn::episode::EpisodeRecord;
use crate::learn::score::{select_basic_error_case, select_error_case};
use adopt::*;
use pool::*;
use propose::*;

/// The learning stage of LearnAct. Returns the learned library.
///
/// A fork enters the loop at iteration N-1, after that iteration's library was chosen: with the
/// parent's library its episodes are taken from the parent's events; with a person's library
/// that library alone is scored, as one more candidate of iteration N-1, and adopted.
pub async fn learn(ctx: &Context) -> Result<Library, EngineError> {
    let k = ctx.settings.samples.max(1);
    let mut incumbent: Option<Library> = None;
    let mut version = 0;
    let mut carried: Option<(Vec<EpisodeRecord>, Library)> = None;
    let (mut pool, first_iteration) = match &ctx.fork {
        None => (create_pool(ctx).await?, 0),
        Some(fork) => {
            incumbent = Some(fork.library.clone());
            version = fork.version;
            let previous = fork.iteration.saturating_sub(1);
            match &fork.code {
                None => {
                    carried = Some((fork.episodes.clone(), fork.library.clone()));
                    (vec![], previous)
                }
                Some(code) => {
                    let library = super::fork::edited_library(ctx, fork, code).await?;
                    let mut pool = Vec::new();
                    let entry = Entry { number: fork.candidates, kind: ProposalKind::Forked, library, target: None, by_person: None };
                    add(ctx, previous, &mut pool, entry)?;
                    (pool, previous)
                }
            }
        }
    };
    for iteration in first_iteration..=ctx.settings.iterations {
        let (episodes, library, unscored) = match carried.take() {
            Some((episodes, library)) => (episodes, library, false),
            None => choose(ctx, iteration, &pool, incumbent.as_ref(), &mut version).await?,
        };
        let failed = episodes.iter().filter(|e| !e.success).count();
        let episodes = &episodes;
        incumbent = Some(library.clone());
        if iteration == ctx.settings.iterations {
            break;
        }
        if unscored {
            ctx.emit(Event::Notice {
                message: format!(
                    "learning stopped after iteration {iteration}: the library adopted was a person's edit adopted without scoring, so no training episode shows where it fails"
                ),
            })?;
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
        let next = iteration + 1;
        ctx.emit(Event::PhaseStarted { iteration: next, phase: Phase::Learn })?;
        let proposals =
            join_all((0..k).map(|i| in_lane(stable_id(&format!("lane/propose/{next}/{i}")), propose(ctx, next, i, &library, episode, &case)))).await;
        pool = Vec::new();
        add(ctx, next, &mut pool, Entry { number: 0, kind: ProposalKind::Incumbent, library: library.clone(), target: None, by_person: None })?;
        for (i, p) in proposals.into_iter().enumerate() {
            let Some(proposal) = p? else { continue };
            if let Some(entry) = admit(ctx, &format!("learn/{next}/{i}"), proposal).await? {
                add(ctx, next, &mut pool, entry)?;
            }
        }
    }
    Ok(incumbent.unwrap_or_default())
}
