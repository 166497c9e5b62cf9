//! The learning curve of a run, read back from its events: for every learning iteration the
//! best candidate's μ, training success (p_succ) and step accuracy (p_stepacc), the three
//! series of the paper's Figure 3. `compare` tabulates it and `plot` draws it.

use super::events::{Event, EventRecord};

/// The best candidate of one learning iteration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IterationPoint {
    pub iteration: u32,
    /// The candidate with the highest μ (the first of equals, as the engine picks), or the one
    /// whose edit a person adopted not scored.
    pub candidate: u32,
    /// None when the iteration adopted a person's edit not scored, as they chose: the scores
    /// of that iteration are the proposals' before the edit and say nothing of the library it
    /// adopted, so the curve has a gap there and the tables say "not scored".
    pub scores: Option<PointScores>,
}

/// What a scored iteration's best candidate scored.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointScores {
    pub mu: f64,
    pub p_succ: f64,
    pub p_stepacc: f64,
}

/// One point per iteration that scored candidates or adopted a person's edit not scored, in
/// iteration order. Methods that learn without scoring candidates (the baselines) have none.
pub fn learning_curve(records: &[EventRecord]) -> Vec<IterationPoint> {
    let mut points: Vec<IterationPoint> = Vec::new();
    for r in records {
        match &r.event {
            Event::CandidateScored { iteration, candidate, p_succ, p_stepacc, mu } => {
                let point = IterationPoint {
                    iteration: *iteration,
                    candidate: *candidate,
                    scores: Some(PointScores { mu: *mu, p_succ: *p_succ, p_stepacc: *p_stepacc }),
                };
                match points.iter_mut().find(|p| p.iteration == *iteration) {
                    // Strictly greater, or the lower candidate number on a tie: scores arrive
                    // in the order candidates finish, not in pool order.
                    Some(p) => match p.scores {
                        Some(best) if *mu > best.mu || (*mu == best.mu && *candidate < p.candidate) => *p = point,
                        // The iteration already adopted an edit not scored: it stays a gap.
                        _ => {}
                    },
                    None => points.push(point),
                }
            }
            Event::LibraryAdopted { iteration, candidate, unscored: true, .. } => {
                let gap = IterationPoint { iteration: *iteration, candidate: *candidate, scores: None };
                match points.iter_mut().find(|p| p.iteration == *iteration) {
                    Some(p) => *p = gap,
                    None => points.push(gap),
                }
            }
            _ => {}
        }
    }
    points.sort_by_key(|p| p.iteration);
    points
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shared::Library;

    fn record(event: Event) -> EventRecord {
        EventRecord { seq: 0, time_ms: 0, event }
    }

    fn scored(iteration: u32, candidate: u32, p_succ: f64, p_stepacc: f64) -> EventRecord {
        record(Event::CandidateScored { iteration, candidate, p_succ, p_stepacc, mu: p_succ + p_stepacc })
    }

    fn mu(p: &IterationPoint) -> Option<f64> {
        p.scores.map(|s| s.mu)
    }

    #[test]
    fn the_best_candidate_of_each_iteration_is_kept() {
        let records = vec![scored(1, 1, 0.5, 0.9), scored(0, 1, 0.0, 0.5), scored(0, 0, 0.5, 0.5), scored(1, 0, 1.0, 1.0), scored(0, 2, 0.5, 0.5)];
        let curve = learning_curve(&records);
        assert_eq!(curve.len(), 2);
        assert_eq!((curve[0].iteration, curve[0].candidate, mu(&curve[0])), (0, 0, Some(1.0)), "ties keep the first candidate");
        assert_eq!((curve[1].iteration, curve[1].candidate, curve[1].scores.map(|s| s.p_succ)), (1, 0, Some(1.0)));
    }

    #[test]
    fn a_run_without_scores_has_no_curve() {
        assert!(learning_curve(&[record(Event::Notice { message: "x".into() })]).is_empty());
    }

    #[test]
    fn an_iteration_that_adopted_an_edit_not_scored_has_no_score() {
        let adopted = |iteration: u32, unscored: bool| {
            record(Event::LibraryAdopted {
                iteration,
                candidate: 1,
                version: iteration,
                mu: (!unscored).then_some(2.0),
                library: Library::default(),
                by_person: None,
                unscored,
            })
        };
        // Iteration 1's proposal B scored 2.0, and a person adopted their edit of it not
        // scored; iteration 2 (in `each` mode) scored nothing before the edit was adopted.
        let records = vec![scored(0, 0, 0.5, 0.5), adopted(0, false), scored(1, 1, 1.0, 1.0), scored(1, 0, 0.5, 0.5), adopted(1, true), adopted(2, true)];
        let curve = learning_curve(&records);
        let seen: Vec<(u32, u32, Option<f64>)> = curve.iter().map(|p| (p.iteration, p.candidate, mu(p))).collect();
        assert_eq!(seen, vec![(0, 0, Some(1.0)), (1, 1, None), (2, 1, None)], "not the proposal's 2.0");
    }
}
