//! The names people read for a run's phases and proposal kinds.

use crate::run::events::{Phase, ProposalKind};

pub fn phase_name(p: Phase) -> &'static str {
    match p {
        Phase::Create => "create actions",
        Phase::Describe => "describe",
        Phase::Solve => "solve",
        Phase::Learn => "learn",
        Phase::Test => "test",
    }
}

pub fn kind_name(k: ProposalKind) -> &'static str {
    match k {
        ProposalKind::Creation => "Creation",
        ProposalKind::Update => "Update",
        ProposalKind::Plan => "Plan",
        ProposalKind::Incumbent => "Incumbent",
        ProposalKind::Forked => "Forked",
    }
}
