//! The learner's prompt contexts and the texts they carry: trajectories fitted to the
//! context window, a learned call's sub-steps, the feedback on a cut reply.

use serde::Serialize;

use crate::agent::PromptBudget;
use crate::llm::Message;

use crate::learn::context::{Context, EngineError, Reply};
use crate::learn::episode::EpisodeRecord;
use crate::learn::score::ErrorCase;
use crate::learn::settings::ImprovementKinds;

#[derive(Serialize)]
pub(super) struct CreateContext<'a> {
    pub(super) instruction: &'a str,
    pub(super) example: &'a str,
    pub(super) action_example: &'a str,
    pub(super) function_example: &'a str,
    /// Show the environment's own example functions rather than another task's.
    pub(super) own_example: bool,
    pub(super) basic_actions: &'a [String],
    pub(super) keep_basic: String,
    pub(super) queries: &'a [String],
}

#[derive(Serialize)]
pub(super) struct FixContext<'a> {
    pub(super) error: &'a str,
}

#[derive(Serialize)]
pub(super) struct LearnContext<'a> {
    pub(super) instruction: &'a str,
    pub(super) action_example: &'a str,
    pub(super) basic_actions: &'a [String],
    pub(super) queries: &'a [String],
    pub(super) keep_basic: &'a str,
    /// The improvements this run may propose.
    pub(super) kinds: ImprovementKinds,
    /// The basic action of an error case without a learned call, if there is one.
    pub(super) basic_action: &'a str,
    pub(super) keep_failed_basic: &'a str,
    pub(super) goal: &'a str,
    pub(super) module: &'a str,
    pub(super) trajectory: &'a str,
    pub(super) function: &'a str,
    pub(super) error_info: &'a str,
    pub(super) substeps: &'a str,
}

/// What the learner is told of a reply the server stopped at the token limit: the code in it is
/// unfinished, not wrong.
pub(super) fn cut_reply_error(reply: &Reply) -> String {
    format!("your answer was cut after {} tokens, the limit of one reply; write less: only the code asked for, without explanations", reply.completion_tokens)
}

/// The conversation of a learner's retries within its context budget: the first prompt and the
/// latest exchange stay, the oldest failed tries go first.
pub(super) fn fit_conversation(messages: &mut Vec<Message>, budget: Option<PromptBudget>) {
    let Some(budget) = budget else { return };
    // messages: [system, prompt, (reply, feedback)*]
    while messages.len() > 4 && !budget.fits(messages) {
        messages.drain(2..4);
    }
}

/// The episode up to step `upto`, with the first `omit` steps left out (and said to be).
pub(super) fn trajectory_text(episode: &EpisodeRecord, upto: usize, omit: usize) -> String {
    let mut out = format!("Goal: {}\nObservation: {}\n", episode.goal, episode.initial);
    if omit > 0 {
        out.push_str(&format!("({omit} earlier steps are not shown.)\n"));
    }
    for s in episode.steps.iter().take(upto + 1).skip(omit) {
        out.push_str(&format!("{}\nObservation: {}\n", s.line, s.observation));
    }
    out.trim_end().to_string()
}

/// The ActionLearn prompt with as much of the trajectory as the learner's context window
/// takes: the oldest steps go first, the failed step always stays.
pub(super) fn fit_trajectory(
    episode: &EpisodeRecord,
    upto: usize,
    budget: Option<PromptBudget>,
    prompt: impl Fn(&str) -> Result<Vec<Message>, EngineError>,
) -> Result<Vec<Message>, EngineError> {
    let shown = episode.steps.len().min(upto + 1);
    let mut omit = 0;
    loop {
        let messages = prompt(&trajectory_text(episode, upto, omit))?;
        match budget {
            Some(b) if omit + 1 < shown && !b.fits(&messages) => omit += 1,
            _ => return Ok(messages),
        }
    }
}

pub(super) fn substeps_text(episode: &EpisodeRecord, case: &ErrorCase) -> String {
    let step = &episode.steps[case.step];
    let mut lines: Vec<String> = step
        .substeps
        .iter()
        .map(|s| {
            if s.lookup {
                format!("Look-up: {} returned {}", s.action, s.observation)
            } else {
                format!("Action: {}\nObservation: {}", s.action, s.observation)
            }
        })
        .collect();
    if let Some(e) = &step.error {
        lines.push(format!("Python error: {e}"));
    }
    if lines.is_empty() {
        "(no basic action ran)".into()
    } else {
        lines.join("\n")
    }
}

/// The basic action an error case without a learned call failed in (empty when there is none).
pub(super) fn failed_basic_action<'a>(ctx: &Context, episode: &'a EpisodeRecord, case: &ErrorCase) -> &'a str {
    if !case.function.is_empty() {
        return "";
    }
    let name = episode.steps.get(case.step).and_then(|s| s.action.as_deref()).and_then(|a| a.split('(').next()).map(str::trim).unwrap_or("");
    if ctx.parts.basic_actions.iter().any(|b| b == name) {
        name
    } else {
        ""
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::learn::episode::StepRecord;
    use crate::llm::tokens::TokenCounter;

    fn episode(steps: usize) -> EpisodeRecord {
        let step = |i: usize| StepRecord {
            reply: String::new(),
            line: format!("Action: step_{i}()"),
            action: Some(format!("step_{i}()")),
            observation: format!("Observation text number {i}, long enough to count."),
            valid: true,
            function: None,
            substeps: vec![],
            error: None,
        };
        EpisodeRecord {
            id: 1,
            problem: "p".into(),
            goal: "The goal.".into(),
            initial: "The start.".into(),
            steps: (0..steps).map(step).collect(),
            success: false,
            progress: 0.0,
            cost: None,
            repeats: 0,
        }
    }

    #[test]
    fn a_small_window_shortens_the_trajectory_but_keeps_the_failed_step() {
        let ep = episode(40);
        let prompt = |t: &str| Ok(vec![Message::user(format!("Fix this.\n{t}\nFailed reason:"))]);
        let counter = TokenCounter::estimate();
        let full = fit_trajectory(&ep, 30, None, prompt).unwrap();
        let whole = counter.count_messages(&full);
        assert!(!full[0].content.contains("not shown") && full[0].content.contains("step_0()") && !full[0].content.contains("step_31()"));
        let budget = PromptBudget { tokens: whole / 2, counter: &counter };
        let cut = fit_trajectory(&ep, 30, Some(budget), prompt).unwrap();
        let text = &cut[0].content;
        assert!(budget.fits(&cut), "{text}");
        assert!(text.contains("Goal: The goal.\nObservation: The start.\n(") && text.contains("earlier steps are not shown.)"), "{text}");
        assert!(!text.contains("step_0()") && text.contains("step_30()"), "{text}");
        let tiny = PromptBudget { tokens: 1, counter: &counter };
        let bare = fit_trajectory(&ep, 30, Some(tiny), prompt).unwrap();
        assert!(bare[0].content.contains("(30 earlier steps are not shown.)\nAction: step_30()"), "{}", bare[0].content);
    }
}
