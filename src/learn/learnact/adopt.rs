//! Choosing an iteration's library from its scored pool (asking a person in `best` mode) and
//! adopting it as the action space.

use crate::run::events::{Event, Library, ProposalKind};
use crate::run::names::candidate_name;

use super::pool::*;
use super::propose::*;
use crate::learn::context::{Context, EngineError};
use crate::learn::episode::EpisodeRecord;
use crate::learn::gate::review;
use crate::learn::review::ReviewMode;
use crate::learn::score::{ranking, Score};

/// What a round adopted: the adopted library's training episodes, the library, and whether it
/// was adopted without scoring (a person's choice).
pub(super) type Chosen = (Vec<EpisodeRecord>, Library, bool);

/// Scores the pool and adopts the best candidate (asking the reviewer about it in `best` mode).
/// A winner a person edits is scored as edited, under its own number, and adopted with its own
/// score (or, as they choose, adopted unscored); an edit scoring no higher than the current
/// library is put to the person again with both scores before it can replace it.
pub(super) async fn choose(ctx: &Context, iteration: u32, pool: &[Entry], incumbent: Option<&Library>, version: &mut u32) -> Result<Chosen, EngineError> {
    let results = evaluate(ctx, iteration, pool).await?;
    let scores: Vec<Score> = results.iter().map(|(_, s)| *s).collect();
    // Best first, ties in pool order (the incumbent is first from the second round on).
    let order = ranking(&scores);
    let mut rejected: Vec<u32> = Vec::new();
    for &c in &order {
        let entry = &pool[c];
        let (episodes, s) = &results[c];
        // The first of a pool that has an incumbent is taken without asking: the incumbent, or
        // the library a person gave a fork (alone in its pool).
        let is_incumbent = incumbent.is_some() && c == 0;
        if is_incumbent && pool[0].kind == ProposalKind::Incumbent {
            let proposals = order.iter().filter(|&&o| o != 0).map(|&o| (pool[o].number, scores[o].mu)).collect();
            ctx.emit(Event::LibraryKept { iteration, version: *version, mu: s.mu, proposals })?;
        }
        if ctx.settings.review != ReviewMode::Best || is_incumbent {
            adopt(ctx, iteration, entry, Some(*s), incumbent, version)?;
            return Ok((episodes.clone(), entry.library.clone(), false));
        }
        let reason = match rejected.last() {
            None => format!("the best candidate of iteration {iteration} (μ = {:.3})", s.mu),
            Some(_) => {
                let names: Vec<String> = rejected.iter().map(|&n| candidate_name(n)).collect();
                format!("the next best candidate of iteration {iteration} (μ = {:.3}), after {} was rejected", s.mu, names.join(", "))
            }
        };
        let mut request = Proposal::new(iteration, entry.number, entry.kind, incumbent.unwrap_or(&Library::default()), entry.library.clone()).request;
        request.target = entry.target.clone();
        request.reason = Some(reason);
        request.mu = Some(s.mu);
        // The incumbent is the pool's first library from the second round on.
        request.current_mu = incumbent.is_some().then(|| scores[0].mu);
        let Some(decided) = review(ctx, &format!("best/{iteration}/{}", entry.number), request).await? else {
            rejected.push(entry.number);
            continue;
        };
        if decided.by_person.is_none() {
            adopt(ctx, iteration, entry, Some(*s), incumbent, version)?;
            return Ok((episodes.clone(), entry.library.clone(), false));
        }
        // A person's edit: what is adopted carries its own numbers, never the proposal's. It
        // is scored as edited; an edit that does not score above the library it would replace
        // (which a tie keeps, as in the ranking) is shown to the person again with both
        // figures, until they adopt it anyway, edit again, adopt unscored or reject it.
        let current_mu = incumbent.is_some().then(|| scores[0].mu);
        let mut decided = decided;
        let mut round = 0;
        loop {
            let edited = Entry { library: decided.library, by_person: decided.by_person, ..entry.clone() };
            if decided.unscored {
                adopt(ctx, iteration, &edited, None, incumbent, version)?;
                return Ok((Vec::new(), edited.library, true));
            }
            let mut again = Vec::new();
            add(ctx, iteration, &mut again, edited)?;
            let mut rescored = evaluate(ctx, iteration, &again).await?;
            let (episodes, s) = rescored.pop().ok_or_else(|| EngineError::NoCandidates("the edited candidate was not scored".into()))?;
            let edited = again.remove(0);
            let Some(current) = current_mu.filter(|&m| s.mu <= m) else {
                adopt(ctx, iteration, &edited, Some(s), incumbent, version)?;
                return Ok((episodes, edited.library, false));
            };
            round += 1;
            let mut request = Proposal::new(iteration, entry.number, entry.kind, incumbent.unwrap_or(&Library::default()), edited.library.clone()).request;
            request.target = entry.target.clone();
            request.reason = Some(format!(
                "your edit of {} scored μ = {:.3}, not above the current library's μ = {current:.3}, which it would replace: adopt it anyway, edit it again, or reject it",
                candidate_name(entry.number),
                s.mu
            ));
            request.mu = Some(s.mu);
            request.current_mu = Some(current);
            match review(ctx, &format!("best/{iteration}/{}/edit/{round}", entry.number), request).await? {
                None => {
                    rejected.push(entry.number);
                    break;
                }
                Some(next) if next.by_person.is_none() => {
                    adopt(ctx, iteration, &edited, Some(s), incumbent, version)?;
                    return Ok((episodes, edited.library, false));
                }
                Some(next) => decided = next,
            }
        }
    }
    // Every candidate rejected (only a pool without an incumbent gets here): the same fallback
    // as when no creation sample survives, the basic actions alone, scored and adopted.
    let rejected: Vec<String> = rejected.iter().map(|&n| candidate_name(n)).collect();
    ctx.emit(Event::Notice {
        message: format!(
            "every candidate of iteration {iteration} was rejected ({}); learning goes on with the basic actions only, and ActionLearn may add functions",
            rejected.join(", ")
        ),
    })?;
    let number = pool.iter().map(|e| e.number + 1).max().unwrap_or(0);
    let mut fallback = Vec::new();
    add(ctx, iteration, &mut fallback, Entry { number, kind: ProposalKind::Creation, library: Library::default(), target: None, by_person: None })?;
    let (episodes, s) =
        evaluate(ctx, iteration, &fallback).await?.pop().ok_or_else(|| EngineError::NoCandidates("the basic actions were not scored".into()))?;
    let entry = fallback.remove(0);
    adopt(ctx, iteration, &entry, Some(s), incumbent, version)?;
    Ok((episodes, entry.library, false))
}

/// Makes `entry` the action space: a new version when it changes it (or is the first), with
/// its own score (`None`: adopted unscored).
pub(super) fn adopt(
    ctx: &Context,
    iteration: u32,
    entry: &Entry,
    score: Option<Score>,
    incumbent: Option<&Library>,
    version: &mut u32,
) -> Result<(), EngineError> {
    if incumbent == Some(&entry.library) && *version != 0 {
        return Ok(());
    }
    *version += 1;
    if let Some(dir) = &ctx.run_dir {
        dir.write_library(*version, &entry.library)?;
    }
    ctx.emit(Event::LibraryAdopted {
        iteration,
        candidate: entry.number,
        version: *version,
        mu: score.map(|s| s.mu),
        library: entry.library.clone(),
        by_person: entry.by_person,
        unscored: score.is_none(),
    })?;
    Ok(())
}
