//! Scoring candidates and finding the error case to learn from. The default score counts a
//! learned call as a failed step when any of its sub-steps failed; the original's score looks
//! only at the call's final observation, so failures hidden inside a call never count and
//! never become error cases. Both are here, chosen by the preset.

use super::episode::{EpisodeRecord, StepRecord};
use super::settings::Scoring;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Score {
    pub p_succ: f64,
    pub p_stepacc: f64,
    pub mu: f64,
}

fn step_ok(step: &StepRecord, scoring: Scoring) -> bool {
    if !scoring.judges_last_substep() {
        return step.valid && !step.failed_inside();
    }
    // The original reads only a learned call's final observation, which in its environment
    // is the last sub-step's; in the clean dialect the call itself is marked invalid as soon
    // as any sub-step fails, so the last sub-step decides here whatever the dialect.
    match (&step.function, step.substeps.iter().rev().find(|s| !s.lookup)) {
        (Some(_), Some(last)) if step.error.is_none() => last.valid,
        _ => step.valid,
    }
}

pub fn score(episodes: &[EpisodeRecord], scoring: Scoring) -> Score {
    if episodes.is_empty() {
        return Score { p_succ: 0.0, p_stepacc: 0.0, mu: 0.0 };
    }
    let p_succ = episodes.iter().filter(|e| e.success).count() as f64 / episodes.len() as f64;
    let steps: Vec<&StepRecord> = episodes.iter().flat_map(|e| e.acting_steps()).collect();
    match scoring {
        Scoring::SuccessPlusStepAccuracy => {
            let ok = steps.iter().filter(|s| step_ok(s, scoring)).count();
            let p_stepacc = if steps.is_empty() { 0.0 } else { ok as f64 / steps.len() as f64 };
            Score { p_succ, p_stepacc, mu: p_succ + p_stepacc }
        }
        Scoring::OriginalCallRatio | Scoring::OriginalCallRatioSuccess => {
            let calls: Vec<&&StepRecord> = steps.iter().filter(|s| s.function.is_some()).collect();
            let good = calls.iter().filter(|s| step_ok(s, scoring)).count() as f64;
            let correction = if calls.is_empty() { 0.0 } else { good / calls.len() as f64 };
            let call_ratio = if steps.is_empty() { 0.0 } else { good / steps.len() as f64 };
            let p_stepacc = if scoring == Scoring::OriginalCallRatio { correction + call_ratio } else { call_ratio };
            Score { p_succ, p_stepacc, mu: p_succ + p_stepacc }
        }
    }
}

/// Scores closer than this are a tie: sums of the same fractions in another order differ in the
/// last bits.
const TIE: f64 = 1e-12;

/// The position in `among` of the first maximum of μ, ties (within [`TIE`]) keeping the earlier.
fn first_best(scores: &[Score], among: &[usize]) -> Option<usize> {
    let mut best: Option<usize> = None;
    for (at, &i) in among.iter().enumerate() {
        if best.is_none_or(|b| scores[i].mu > scores[among[b]].mu + TIE) {
            best = Some(at);
        }
    }
    best
}

/// The candidates best first, under the one rule for ties used wherever candidates are
/// compared: μ within [`TIE`] is a tie, and a tie keeps pool order (the incumbent comes first
/// in the pool).
pub fn ranking(scores: &[Score]) -> Vec<usize> {
    let mut left: Vec<usize> = (0..scores.len()).collect();
    let mut order = Vec::with_capacity(left.len());
    while let Some(at) = first_best(scores, &left) {
        order.push(left.remove(at));
    }
    order
}

/// The best candidate: the first of [`ranking`].
pub fn best(scores: &[Score]) -> Option<usize> {
    ranking(scores).first().copied()
}

/// The failing step chosen for ActionLearn.
#[derive(Debug, Clone, PartialEq)]
pub struct ErrorCase {
    pub episode: usize,
    pub step: usize,
    /// The first failing sub-step inside the learned call.
    pub substep: Option<usize>,
    pub function: String,
    /// A short statement of the error.
    pub info: String,
}

/// The first training episode (in training order) with a failed learned call, and its first
/// such call. The default scoring looks at unsolved episodes first; the original takes the
/// first episode in order, solved or not.
pub fn select_error_case(episodes: &[EpisodeRecord], scoring: Scoring) -> Option<ErrorCase> {
    let mut order: Vec<usize> = (0..episodes.len()).collect();
    if scoring == Scoring::SuccessPlusStepAccuracy {
        order.sort_by_key(|&i| episodes[i].success);
    }
    for ei in order {
        let episode = &episodes[ei];
        for (si, step) in episode.steps.iter().enumerate() {
            let Some(function) = &step.function else { continue };
            if step_ok(step, scoring) {
                continue;
            }
            let substep = step.substeps.iter().position(|s| !s.valid);
            let info = match (&step.error, substep) {
                // Counted as the call's observation counts them: actions only, look-ups left out.
                (_, Some(i)) => {
                    let nth = step.substeps[..=i].iter().filter(|s| !s.lookup).count();
                    format!("step {nth} of the call, {}, was not valid", step.substeps[i].action)
                }
                (Some(e), None) => e.lines().last().unwrap_or(e).to_string(),
                (None, None) => step.observation.split('.').next().unwrap_or("").to_string(),
            };
            return Some(ErrorCase { episode: ei, step: si, substep, function: function.clone(), info });
        }
    }
    None
}

/// When no learned call failed: the first unsolved episode's first invalid step, or its last
/// step when every step was valid (it ran out of steps), so that ActionLearn can add or change
/// functions for what the basic actions alone did not manage. `function` is empty: no learned
/// function was involved.
pub fn select_basic_error_case(episodes: &[EpisodeRecord]) -> Option<ErrorCase> {
    let (ei, episode) = episodes.iter().enumerate().find(|(_, e)| !e.success && e.acting_steps().next().is_some())?;
    let acting = |s: &&StepRecord| !s.line.starts_with("Think:");
    let (si, step) = episode
        .steps
        .iter()
        .enumerate()
        .filter(|(_, s)| acting(s))
        .find(|(_, s)| !s.valid)
        .or_else(|| episode.steps.iter().enumerate().rev().find(|(_, s)| acting(s)))?;
    let info = if step.valid {
        format!("the episode ran out of steps after {} without reaching the goal", episode.acting_steps().count())
    } else {
        step.observation.split(['.', '\n']).next().unwrap_or("").trim().to_string()
    };
    Some(ErrorCase { episode: ei, step: si, substep: None, function: String::new(), info })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::events::SubStep;

    #[test]
    fn ranking_and_best_share_one_rule_for_ties() {
        let mu = |mu: f64| Score { p_succ: 0.0, p_stepacc: 0.0, mu };
        // 0.1 + 0.2 is a hair above 0.3: a tie, kept in pool order, where a plain sort would
        // put candidate 1 first and disagree with best().
        let scores = [mu(0.3), mu(0.1 + 0.2), mu(0.5), mu(0.2)];
        assert_eq!(ranking(&scores), [2, 0, 1, 3]);
        assert_eq!(best(&scores), Some(2));
        let near = [mu(0.3), mu(0.1 + 0.2)];
        assert_eq!((ranking(&near), best(&near)), (vec![0, 1], Some(0)));
        assert_eq!(best(&[]), None);
    }

    fn step(function: Option<&str>, valid: bool, inner: &[bool]) -> StepRecord {
        StepRecord {
            reply: String::new(),
            line: "Action: x".into(),
            action: Some("x".into()),
            observation: if valid { "fine".into() } else { "The action is not valid.".into() },
            valid,
            function: function.map(String::from),
            substeps: inner.iter().map(|&v| SubStep { action: "A()".into(), observation: String::new(), valid: v, lookup: false }).collect(),
            error: None,
        }
    }

    fn episode(success: bool, steps: Vec<StepRecord>) -> EpisodeRecord {
        EpisodeRecord { id: 0, problem: "p".into(), goal: String::new(), initial: String::new(), steps, success, progress: 0.0, cost: None, repeats: 0 }
    }

    #[test]
    fn hidden_sub_step_failures_count_only_in_the_default_score() {
        // A learned call whose first sub-step failed and whose last one succeeded.
        let eps = vec![episode(false, vec![step(Some("f"), true, &[false, true]), step(None, true, &[])])];
        let default = score(&eps, Scoring::SuccessPlusStepAccuracy);
        assert_eq!((default.p_succ, default.p_stepacc), (0.0, 0.5));
        let original = score(&eps, Scoring::OriginalCallRatio);
        assert_eq!(original.p_stepacc, 1.0 + 0.5);
        assert!(select_error_case(&eps, Scoring::OriginalCallRatio).is_none());
        let case = select_error_case(&eps, Scoring::SuccessPlusStepAccuracy).unwrap();
        assert_eq!((case.step, case.substep, case.function.as_str()), (0, Some(0), "f"));
    }

    #[test]
    fn the_paper_scores_judge_a_learned_call_by_its_last_sub_step_whatever_the_dialect() {
        // The clean dialect marks the whole call invalid when its first sub-step failed; the
        // learnact dialect marks it valid. Both score the same under the paper's scores.
        for call_valid in [false, true] {
            let eps = vec![episode(false, vec![step(Some("f"), call_valid, &[false, true]), step(None, true, &[])])];
            let planning = score(&eps, Scoring::OriginalCallRatio);
            assert_eq!(planning.p_stepacc, 1.0 + 0.5, "call marked {call_valid}");
            let household = score(&eps, Scoring::OriginalCallRatioSuccess);
            assert_eq!(household.p_stepacc, 0.5, "call marked {call_valid}");
            for scoring in [Scoring::OriginalCallRatio, Scoring::OriginalCallRatioSuccess] {
                assert_eq!(select_error_case(&eps, scoring), None, "a hidden failure is never an error case");
            }
            let improved = score(&eps, Scoring::SuccessPlusStepAccuracy);
            assert_eq!(improved.p_stepacc, 0.5);
            assert!(select_error_case(&eps, Scoring::SuccessPlusStepAccuracy).is_some());
        }
        // The paper preset picks these scores per family, and the cap and memory with them.
        use crate::learn::settings::{Method, Preset, RunSettings};
        let paper = |env: &str| RunSettings::new("r".into(), env, Method::Learnact, Preset::LearnactPaper, vec!["a".into()], &["a".into(), "b".into()]);
        let (planning, household) = (paper("blockworld"), paper("alfworld-heat"));
        assert_eq!((planning.scoring, planning.test_max_steps, planning.memory), (Scoring::OriginalCallRatio, 30, 10));
        assert_eq!((household.scoring, household.test_max_steps, household.memory), (Scoring::OriginalCallRatioSuccess, 20, 25));
        assert_eq!(planning.test, ["a", "b"], "the paper tests on all problems");
        let eps = vec![episode(false, vec![step(Some("f"), false, &[false, true])])];
        for s in [planning.scoring, household.scoring] {
            assert!(score(&eps, s).p_stepacc > 0.0 && select_error_case(&eps, s).is_none());
        }
        // A failed last sub-step, or an exception, fails the call under every score.
        let eps = vec![episode(false, vec![step(Some("f"), false, &[true, false])])];
        assert_eq!(select_error_case(&eps, Scoring::OriginalCallRatio).map(|c| c.substep), Some(Some(1)));
    }

    #[test]
    fn a_failed_basic_step_is_an_error_case_when_no_learned_call_failed() {
        let ok = step(None, true, &[]);
        let bad = StepRecord { observation: "The action is not valid. b1 is not clear.".into(), ..step(None, false, &[]) };
        let episodes = vec![episode(true, vec![ok.clone()]), episode(false, vec![ok.clone(), bad, ok.clone()])];
        assert_eq!(select_error_case(&episodes, Scoring::SuccessPlusStepAccuracy), None);
        let case = select_basic_error_case(&episodes).unwrap();
        assert_eq!((case.episode, case.step, case.function.as_str(), case.info.as_str()), (1, 1, "", "The action is not valid"));
        // Every step valid but the goal not reached: the last step.
        let ran_out = vec![episode(false, vec![ok.clone(), ok.clone()])];
        let case = select_basic_error_case(&ran_out).unwrap();
        assert_eq!(case.step, 1);
        assert!(case.info.contains("ran out of steps"), "{}", case.info);
        assert_eq!(select_basic_error_case(&[episode(true, vec![ok])]), None);
    }

    #[test]
    fn ties_keep_the_first() {
        let s = |mu| Score { p_succ: 0.0, p_stepacc: mu, mu };
        assert_eq!(best(&[s(1.0), s(1.0), s(0.5)]), Some(0));
        assert_eq!(best(&[s(1.0), s(1.5)]), Some(1));
        assert_eq!(best(&[]), None);
    }
}
