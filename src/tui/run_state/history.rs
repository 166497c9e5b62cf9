//! The History screen's words for a review and its decision.

use crate::run::events::{ReviewDecision, ReviewRequest};
use crate::run::names::proposal_name;

use super::names::kind_name;

/// "iteration 1 · candidate B · Update `put_in`"
pub fn review_summary(r: &ReviewRequest) -> String {
    let target = r.target.as_deref().map(|t| format!(" `{t}`")).unwrap_or_default();
    let failed = r.failed_check.as_ref().map(|f| format!(" ({})", f.failed.short())).unwrap_or_default();
    format!("{} · {}{target}{failed}", proposal_name(r.iteration, r.candidate), kind_name(r.kind))
}

/// What a decision did to this proposal, as History says it: an edit of a proposal that
/// failed its check rescued it.
pub fn decision_line(d: &ReviewDecision, r: &ReviewRequest) -> String {
    match d {
        ReviewDecision::Edit { .. } if r.failed_check.is_some() => "✚ rescued by an edit".into(),
        ReviewDecision::Reject if r.failed_check.is_some() => "✘ discarded".into(),
        ReviewDecision::Edit { unscored: true, .. } => "✎ edited and accepted, not scored,".into(),
        _ => decision_text(d).into(),
    }
}

pub fn decision_text(d: &ReviewDecision) -> &'static str {
    match d {
        ReviewDecision::Accept => "✔ accepted",
        ReviewDecision::Reject => "✘ rejected",
        ReviewDecision::Edit { .. } => "✎ edited and accepted",
    }
}
