//! Help for small agents: the repeat guard and the valid actions offered. A small model
//! repeats a refused line to the step cap although the observation names the failing
//! condition; the guard answers the second refusal of the same line by saying that it was
//! refused before and why (the refusal's own text), and counts the refusals after that. The
//! valid actions now are offered after the latest observation only, so earlier turns keep
//! their plain text. Where the world's text states every fact (PDDL), the guard also says when
//! a valid step changed nothing or brought back a state seen before: a small model walks back
//! and forth between two rooms to the step cap, each step valid and none of them progress.
//! With the goal left shown, each observation ends with the goal's conditions that do not hold
//! yet. With learned calls only, a line that calls no learned function is not run. All are
//! worded in `prompts/` (`repeat_refused.j2`, `state_revisited.j2`, `goal_left.j2`,
//! `learned_only.j2`, `valid_actions.j2`).

use std::collections::HashMap;

use serde::Serialize;

use super::prompts::{render, RenderError, Template};

/// The refused lines of one episode.
#[derive(Debug, Clone, Default)]
pub struct RepeatGuard {
    refusals: HashMap<String, u32>,
    /// Refusals of a line that had already been refused twice (the third and later): the
    /// warning did not stop them.
    pub repeats_past_warning: u32,
    /// Each whole state seen so far, with the step after which it was first seen (0: the
    /// start); empty where the world's text leaves facts out.
    seen: HashMap<String, u32>,
    /// The state before the step being taken.
    last: Option<String>,
}

impl RepeatGuard {
    /// Notes that `line` was refused with `observation`, and gives the observation the agent
    /// sees: the refusal itself the first time, then the warning with the refusal in it.
    pub fn refused(&mut self, line: &str, observation: &str) -> Result<String, RenderError> {
        let times = self.refusals.entry(line.trim().to_string()).or_insert(0);
        *times += 1;
        if *times == 1 {
            return Ok(observation.to_string());
        }
        if *times > 2 {
            self.repeats_past_warning += 1;
        }
        repeat_warning(line.trim(), observation)
    }

    /// Notes the state an episode starts in (`None`: the world's text does not state every fact).
    pub fn started(&mut self, state: Option<String>) {
        if let Some(state) = state {
            self.seen.insert(state.clone(), 0);
            self.last = Some(state);
        }
    }

    /// Notes the state after valid step `step`, and gives the observation the agent sees: the
    /// step's own, with a note when the step changed nothing or brought back an earlier state.
    pub fn moved(&mut self, state: Option<String>, step: u32, observation: &str) -> Result<String, RenderError> {
        let Some(state) = state else { return Ok(observation.to_string()) };
        let unchanged = self.last.as_ref() == Some(&state);
        let earlier = self.seen.get(&state).copied();
        self.last = Some(state.clone());
        match earlier {
            None => {
                self.seen.insert(state, step);
                Ok(observation.to_string())
            }
            Some(earlier) => state_note(observation, unchanged, earlier, step),
        }
    }
}

/// The observation with "This is the state you were in after step N: …" (or "… changed nothing").
fn state_note(observation: &str, unchanged: bool, earlier: u32, step: u32) -> Result<String, RenderError> {
    #[derive(Serialize)]
    struct Note<'a> {
        observation: &'a str,
        unchanged: bool,
        earlier: u32,
        since: u32,
    }
    render(Template::StateRevisited, &Note { observation: observation.trim_end(), unchanged, earlier, since: step.saturating_sub(earlier) })
}

/// "You already tried X and it was refused: <reason> Try a different action."
pub fn repeat_warning(line: &str, reason: &str) -> Result<String, RenderError> {
    #[derive(Serialize)]
    struct Warning<'a> {
        line: &'a str,
        reason: String,
    }
    let mut reason = reason.trim().to_string();
    if !reason.ends_with(['.', '!', '?']) {
        reason.push('.');
    }
    render(Template::RepeatRefused, &Warning { line, reason })
}

/// The observation with the goal's conditions that do not hold yet: a small model that
/// reached one of them writes the same call again, as if the goal were reached.
pub fn goal_left_note(observation: &str, left: &[String]) -> Result<String, RenderError> {
    #[derive(Serialize)]
    struct Left<'a> {
        observation: &'a str,
        left: &'a [String],
    }
    if left.is_empty() {
        return Ok(observation.to_string());
    }
    render(Template::GoalLeft, &Left { observation: observation.trim_end(), left })
}

/// Why a line that is not a learned call was not run, with learned calls only: the functions
/// it may call instead.
pub fn learned_only_refusal(line: &str, functions: &[String]) -> Result<String, RenderError> {
    #[derive(Serialize)]
    struct Refusal<'a> {
        line: &'a str,
        functions: &'a [String],
    }
    render(Template::LearnedOnly, &Refusal { line: line.trim(), functions })
}

/// The line that lists the basic actions valid now, shown after the latest observation.
pub fn valid_actions_line(actions: &[String]) -> Result<String, RenderError> {
    #[derive(Serialize)]
    struct Offered<'a> {
        actions: &'a [String],
    }
    render(Template::ValidActions, &Offered { actions })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_second_refusal_says_so_and_the_third_is_counted() {
        let mut guard = RepeatGuard::default();
        let why = "Pickup('b1') is not possible now: it requires that b1 is clear, which is not the case.";
        assert_eq!(guard.refused("Pickup('b1')", why).unwrap(), why, "a first refusal is the environment's own");
        assert_eq!(guard.refused("Stack('b1', 'b2')", "no").unwrap(), "no", "another line is another count");
        let second = guard.refused("Pickup('b1') ", why).unwrap();
        assert_eq!(second, format!("You already tried Pickup('b1') and it was refused: {why} Try a different action."));
        assert_eq!(guard.repeats_past_warning, 0);
        let third = guard.refused("Pickup('b1')", why).unwrap();
        assert_eq!(third, second, "the warning again");
        guard.refused("Pickup('b1')", why).unwrap();
        assert_eq!(guard.repeats_past_warning, 2, "the third and the fourth refusal count");
        assert_eq!(
            guard.refused("Stack('b1', 'b2')", "The arm is empty").unwrap(),
            "You already tried Stack('b1', 'b2') and it was refused: The arm is empty. Try a different action."
        );
    }

    #[test]
    fn the_goal_left_is_listed_after_the_observation_and_nothing_when_none_is_left() {
        let left = vec!["b3 is on b2".to_string(), "b4 is on b3".to_string()];
        assert_eq!(goal_left_note("b2 is on b1. ", &left).unwrap(), "b2 is on b1. Still to reach: b3 is on b2, b4 is on b3.");
        assert_eq!(goal_left_note("The goal is satisfied.", &[]).unwrap(), "The goal is satisfied.");
    }

    #[test]
    fn a_basic_line_under_learned_calls_only_is_told_what_to_call() {
        let text = learned_only_refusal("Pickup('b1') ", &["put_all_on(*pairs)".into(), "put_on(block, target)".into()]).unwrap();
        assert_eq!(
            text,
            "Pickup('b1') was not run: with this library each action is a call of a high-level action (put_all_on(*pairs), put_on(block, target)), which takes the basic actions for you."
        );
    }

    #[test]
    fn a_step_back_to_an_earlier_state_is_said_and_a_new_state_is_not() {
        let mut guard = RepeatGuard::default();
        guard.started(Some("Robby is in rooma.".into()));
        assert_eq!(guard.moved(Some("Robby is in roomb.".into()), 1, "Robby is in roomb.").unwrap(), "Robby is in roomb.");
        let back = guard.moved(Some("Robby is in rooma.".into()), 2, "Robby is in rooma.").unwrap();
        assert_eq!(
            back,
            "Robby is in rooma. This is the state you started in: your last 2 actions undid each other and brought the goal no nearer. Choose an action that makes a fact of the goal true."
        );
        let again = guard.moved(Some("Robby is in roomb.".into()), 3, "Robby is in roomb.").unwrap();
        assert!(again.contains("the state you were in after step 1: your last 2 actions"), "{again}");
        let still = guard.moved(Some("Robby is in roomb.".into()), 4, "Robby is in roomb.").unwrap();
        assert_eq!(still, "Robby is in roomb. That action changed nothing. Choose an action that makes a fact of the goal true.");
        let mut blind = RepeatGuard::default();
        blind.started(None);
        assert_eq!(blind.moved(None, 1, "You arrive at loc 1.").unwrap(), "You arrive at loc 1.", "a world whose text leaves facts out gets no note");
    }

    #[test]
    fn the_valid_actions_are_one_line() {
        let line = valid_actions_line(&["Pickup('b1')".into(), "Unstack('b2', 'b3')".into()]).unwrap();
        assert_eq!(line, "Valid actions now: Pickup('b1'), Unstack('b2', 'b3')");
        assert_eq!(valid_actions_line(&[]).unwrap(), "No basic action is valid now.");
    }
}
