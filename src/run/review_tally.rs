//! What people decided in a run's reviews, counted from its events: read by `compare` and by
//! the results text (`results.md`, `show`), so it lives below both.

use crate::run::events::Event;

/// What people decided in a run's reviews. An edit that was refused and tried again counts
/// once, as the decision that settled it.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ReviewTally {
    /// Proposals a reviewer was asked about.
    pub asked: usize,
    pub accepted: usize,
    pub rejected: usize,
    /// Proposals replaced by a person's edit.
    pub edited: usize,
    /// Proposals that failed their code check and a person's edit put into shape.
    pub rescued: usize,
}

impl ReviewTally {
    pub fn from_events<'a>(events: impl IntoIterator<Item = &'a Event>) -> ReviewTally {
        use std::collections::{HashMap, HashSet};
        let mut requests: HashMap<u64, (u32, u32)> = HashMap::new();
        let mut settled: HashMap<(u32, u32), crate::run::events::ReviewDecision> = HashMap::new();
        let mut by_person: HashMap<(u32, u32), crate::run::events::PersonEdit> = HashMap::new();
        let mut asked: HashSet<(u32, u32)> = HashSet::new();
        for e in events {
            match e {
                Event::ReviewRequested { review, request } => {
                    requests.insert(*review, (request.iteration, request.candidate));
                    asked.insert((request.iteration, request.candidate));
                }
                Event::ReviewDecided { review, decision, .. } => {
                    if let Some(key) = requests.get(review) {
                        settled.insert(*key, decision.clone());
                    }
                }
                Event::CandidateAdded { iteration, candidate, by_person: Some(p), .. }
                | Event::LibraryAdopted { iteration, candidate, by_person: Some(p), .. } => {
                    by_person.insert((*iteration, *candidate), *p);
                }
                _ => {}
            }
        }
        let count = |f: &dyn Fn(&crate::run::events::ReviewDecision) -> bool| settled.values().filter(|d| f(d)).count();
        let person = |p| by_person.values().filter(|x| **x == p).count();
        ReviewTally {
            asked: asked.len(),
            accepted: count(&|d| matches!(d, crate::run::events::ReviewDecision::Accept)),
            rejected: count(&|d| matches!(d, crate::run::events::ReviewDecision::Reject)),
            edited: person(crate::run::events::PersonEdit::Edited),
            rescued: person(crate::run::events::PersonEdit::Rescued),
        }
    }

    /// `4 asked: 2 accepted, 1 rejected, 1 edited, 0 rescued`.
    pub fn sentence(&self) -> String {
        format!("{} asked: {} accepted, {} rejected, {} edited, {} rescued", self.asked, self.accepted, self.rejected, self.edited, self.rescued)
    }
}
