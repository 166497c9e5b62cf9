//! Asking the reviewer about a proposal and applying the answer. An edit is checked like
//! learner code before it counts; a refused edit goes back to the reviewer with the reason.
//! An edit that passes the check is adopted as it is. Decisions taken by an earlier process of a
//! resumed run are reused, not asked again.

use crate::run::events::{Event, Library, ProposalKind, ReviewDecision, ReviewRequest};

use super::context::{stable_id, Context, EngineError};
use super::library::{describe, merge, validate};

/// How many times an edit may be refused before the proposal is rejected.
const MAX_EDIT_ROUNDS: u32 = 8;

/// Asks about `request`. Returns the library to use, or `None` when the proposal is rejected.
pub async fn review(ctx: &Context, scope: &str, mut request: ReviewRequest) -> Result<Option<Library>, EngineError> {
    for round in 0..MAX_EDIT_ROUNDS {
        let review = stable_id(&format!("review/{scope}/{round}"));
        ctx.emit(Event::ReviewRequested { review, request: request.clone() })?;
        let decision = match ctx.emitter.earlier_decision(review) {
            Some(d) => d,
            None => ctx.reviewer.ask(review, &request).await.map_err(|_| EngineError::ReviewAbandoned)?,
        };
        ctx.emit(Event::ReviewDecided { review, decision: decision.clone(), reviewer: ctx.reviewer.name().to_string() })?;
        match decision {
            ReviewDecision::Accept => return Ok(Some(request.proposed)),
            ReviewDecision::Reject => return Ok(None),
            // The reviewer wrote the edit, so once it passes the check it is their decision:
            // asking them to accept their own text again would only repeat the question.
            ReviewDecision::Edit { text } => match apply_edit(ctx, &request, &text).await {
                Ok(library) => return Ok(Some(library)),
                Err(error) => request.edit_error = Some(error),
            },
        }
    }
    Ok(None)
}

async fn apply_edit(ctx: &Context, request: &ReviewRequest, text: &str) -> Result<Library, String> {
    if request.kind == ProposalKind::Plan {
        let note = text.trim();
        if note.is_empty() {
            return Err("the note is empty".into());
        }
        let mut library = request.current.clone();
        let target = request.target.clone().unwrap_or_default();
        let action = library.actions.iter_mut().find(|a| a.name == target).ok_or_else(|| format!("the library has no function '{target}'"))?;
        action.notes.push(note.to_string());
        return Ok(library);
    }
    let functions = validate(ctx, &request.current, text).await?;
    // A creation proposal is judged against the empty library, so merging yields exactly the
    // edited functions; an Update's edit joins the current library.
    let (library, _) = merge(&request.current, &functions);
    describe(ctx, library).await.map_err(|e| e.to_string())
}
