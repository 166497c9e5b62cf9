//! The learning curve of a run, read back from its events: for every learning iteration the
//! best candidate's μ, training success (p_succ) and step accuracy (p_stepacc), the three
//! series of the paper's Figure 3. `compare` tabulates it and `plot` draws it.

use super::events::{Event, EventRecord};

/// The best candidate of one learning iteration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IterationPoint {
    pub iteration: u32,
    /// The candidate with the highest μ (the first of equals, as the engine picks).
    pub candidate: u32,
    pub mu: f64,
    pub p_succ: f64,
    pub p_stepacc: f64,
}

/// One point per iteration that scored candidates, in iteration order. Methods that learn
/// without scoring candidates (the baselines) have none.
pub fn learning_curve(records: &[EventRecord]) -> Vec<IterationPoint> {
    let mut points: Vec<IterationPoint> = Vec::new();
    for r in records {
        let Event::CandidateScored { iteration, candidate, p_succ, p_stepacc, mu } = &r.event else { continue };
        let point = IterationPoint { iteration: *iteration, candidate: *candidate, mu: *mu, p_succ: *p_succ, p_stepacc: *p_stepacc };
        match points.iter_mut().find(|p| p.iteration == *iteration) {
            // Strictly greater, or the lower candidate number on a tie: scores arrive in the
            // order candidates finish, not in pool order.
            Some(p) if *mu > p.mu || (*mu == p.mu && *candidate < p.candidate) => *p = point,
            Some(_) => {}
            None => points.push(point),
        }
    }
    points.sort_by_key(|p| p.iteration);
    points
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scored(iteration: u32, candidate: u32, p_succ: f64, p_stepacc: f64) -> EventRecord {
        EventRecord { seq: 0, time_ms: 0, event: Event::CandidateScored { iteration, candidate, p_succ, p_stepacc, mu: p_succ + p_stepacc } }
    }

    #[test]
    fn the_best_candidate_of_each_iteration_is_kept() {
        let records = vec![scored(1, 1, 0.5, 0.9), scored(0, 1, 0.0, 0.5), scored(0, 0, 0.5, 0.5), scored(1, 0, 1.0, 1.0), scored(0, 2, 0.5, 0.5)];
        let curve = learning_curve(&records);
        assert_eq!(curve.len(), 2);
        assert_eq!((curve[0].iteration, curve[0].candidate, curve[0].mu), (0, 0, 1.0), "ties keep the first candidate");
        assert_eq!((curve[1].iteration, curve[1].candidate, curve[1].p_succ), (1, 0, 1.0));
    }

    #[test]
    fn a_run_without_scores_has_no_curve() {
        assert!(learning_curve(&[EventRecord { seq: 0, time_ms: 0, event: Event::Notice { message: "x".into() } }]).is_empty());
    }
}
