//! Transcripts of a run, from its event log alone: every episode (goal, first observation, each
//! step with the agent's action, its atomic sub-steps and the observation), every exchange
//! with the learner (the prompt's messages and the reply) and every review (what was proposed,
//! as a diff against the action space then, and what the person decided: accepted, rejected,
//! or their own edit, scored or not, and what was adopted), in the order they began. Written
//! as Markdown for people or as JSON lines (one item a line, tagged by `kind`) for tools.

use std::collections::HashMap;

use serde::Serialize;

use crate::run::names::{candidate_name, proposal_name, EpisodeNames};
use crate::shared::{LearnedAction, Library, Message};

use super::events::{CheckFailed, Event, EventRecord, ModelRole, PersonEdit, ProposalKind, ReviewDecision, ReviewRequest, Stage, SubStep};

/// One step of an episode as it was taken.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StepText {
    pub step: u32,
    /// The agent's whole reply.
    pub reply: String,
    pub action: String,
    pub observation: String,
    pub valid: bool,
    pub progress: f64,
    pub substeps: Vec<SubStep>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
}

/// How an episode ended.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Outcome {
    pub success: bool,
    pub steps: u32,
    pub valid_steps: u32,
    pub progress: f64,
}

/// One item of a transcript.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Item {
    Episode {
        episode: u64,
        /// What people call it: `p03 · episode 2`.
        name: String,
        iteration: u32,
        candidate: Option<u32>,
        stage: Stage,
        problem: String,
        goal: String,
        observation: String,
        steps: Vec<StepText>,
        /// None when the run stopped during the episode.
        outcome: Option<Outcome>,
        /// Why the episode is not scored: a process outside learnact (the model server, an
        /// external environment's process) failed it. A resumed run that finished it clears it.
        #[serde(skip_serializing_if = "Option::is_none")]
        not_scored: Option<String>,
    },
    LearnerExchange {
        call: u64,
        purpose: String,
        model: String,
        messages: Vec<Message>,
        /// None when the call failed or the run stopped during it.
        reply: Option<String>,
        #[serde(skip_serializing_if = "Option::is_none")]
        error: Option<String>,
        /// Answered from the run's cache.
        cached: bool,
        prompt_tokens: u64,
        completion_tokens: u64,
    },
    /// Where a forked run's own events begin.
    Fork { parent_run_id: String, iteration: u32 },
    /// A proposal put to a reviewer, and what they decided.
    Review {
        /// What people call it: `iteration 1 · candidate B`.
        name: String,
        iteration: u32,
        candidate: u32,
        proposal: ProposalKind,
        #[serde(skip_serializing_if = "Option::is_none")]
        target: Option<String>,
        /// The learner's stated reason for the failure it answers.
        #[serde(skip_serializing_if = "Option::is_none")]
        reason: Option<String>,
        /// The proposal's score, when it was scored before the question (`best` mode).
        #[serde(skip_serializing_if = "Option::is_none")]
        mu: Option<f64>,
        /// What it would change: a unified diff of the functions (with their notes) against
        /// the action space then; for a proposal that failed its code check, that code.
        proposed: String,
        /// Why its code check failed, for one that did.
        #[serde(skip_serializing_if = "Option::is_none")]
        failed_check: Option<String>,
        /// What failed before the code check, when it was not the code (an answer that could
        /// not be read, a note on no function).
        #[serde(skip_serializing_if = "Option::is_none")]
        failed_before_check: Option<CheckFailed>,
        /// Why the run refused the reviewer's earlier edit, when this asks again after one.
        #[serde(skip_serializing_if = "Option::is_none")]
        edit_refused: Option<String>,
        /// None when the run stopped while the review waited.
        decision: Option<Decision>,
        /// The library version it became, when it was adopted.
        #[serde(skip_serializing_if = "Option::is_none")]
        adopted: Option<Adoption>,
    },
}

/// What a reviewer decided about a proposal.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Decision {
    /// `accept`, `reject` or `edit`.
    pub decision: String,
    /// Who: a person's name, `tui`, `console`, `rule:NAME`, `timeout`.
    pub reviewer: String,
    /// The person's own text (code, or a Plan's note) for an edit.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub edit: Option<String>,
    /// The edit was to be adopted without scoring it.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub unscored: bool,
}

/// The version a reviewed proposal was adopted as.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Adoption {
    pub version: u32,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mu: Option<f64>,
    /// Adopted without scoring (a person's choice).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub unscored: bool,
    /// What was adopted was a person's edit (or a proposal a person's edit rescued).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub by_person: Option<PersonEdit>,
}

/// A function as a review shows it: its source and its notes as comments.
fn function_text(a: &LearnedAction) -> String {
    let mut out = a.source.trim_end().to_string();
    out.push('\n');
    for note in &a.notes {
        out.push_str(&format!("# Note: {}\n", one_line(note)));
    }
    out
}

fn library_functions(lib: &Library) -> String {
    lib.actions.iter().map(function_text).collect::<Vec<_>>().join("\n")
}

/// What a proposal would change, as a reviewer saw it.
fn proposed_text(r: &ReviewRequest) -> String {
    if let Some(failed) = &r.failed_check {
        return failed.code.clone();
    }
    let (old, new) = (library_functions(&r.current), library_functions(&r.proposed));
    similar::TextDiff::from_lines(&old, &new).unified_diff().context_radius(2).header("action space then", "proposed").to_string()
}

fn review_item(r: &ReviewRequest) -> Item {
    Item::Review {
        name: proposal_name(r.iteration, r.candidate),
        iteration: r.iteration,
        candidate: r.candidate,
        proposal: r.kind,
        target: r.target.clone(),
        reason: r.reason.clone().filter(|s| !s.trim().is_empty()),
        mu: r.mu,
        proposed: proposed_text(r),
        failed_check: r.failed_check.as_ref().map(|f| f.error.clone()),
        failed_before_check: r.failed_check.as_ref().map(|f| f.failed).filter(|f| !f.is_code()),
        edit_refused: r.edit_error.clone(),
        decision: None,
        adopted: None,
    }
}

fn decision_of(d: &ReviewDecision, reviewer: &str) -> Decision {
    let (decision, edit, unscored) = match d {
        ReviewDecision::Accept => ("accept", None, false),
        ReviewDecision::Reject => ("reject", None, false),
        ReviewDecision::Edit { text, unscored } => ("edit", Some(text.clone()), *unscored),
    };
    Decision { decision: decision.into(), reviewer: reviewer.to_string(), edit, unscored }
}

/// A run's transcript.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Transcript {
    pub run_id: String,
    pub env: String,
    pub method: String,
    pub items: Vec<Item>,
}

impl Transcript {
    /// Folds a run's events into its transcript.
    pub fn from_events(records: &[EventRecord]) -> Transcript {
        let mut t = Transcript::default();
        let mut episodes: HashMap<u64, usize> = HashMap::new();
        let mut names = EpisodeNames::default();
        let mut calls: HashMap<u64, usize> = HashMap::new();
        let mut reviews: HashMap<u64, usize> = HashMap::new();
        for r in records {
            match &r.event {
                // A resumed run asks a waiting review again under the same id: one item.
                Event::ReviewRequested { review, request } if !reviews.contains_key(review) => {
                    reviews.insert(*review, t.items.len());
                    t.items.push(review_item(request));
                }
                Event::ReviewDecided { review, decision: d, reviewer } => {
                    if let Some(Item::Review { decision, .. }) = reviews.get(review).and_then(|&i| t.items.get_mut(i)) {
                        *decision = Some(decision_of(d, reviewer));
                    }
                }
                Event::LibraryAdopted { iteration: it, candidate: c, version, mu, by_person, unscored, .. } => {
                    // The review that let it through: its last one not rejected.
                    let taken = t.items.iter_mut().rev().find(|i| {
                        matches!(i, Item::Review { iteration, candidate, decision: Some(d), .. } if (iteration, candidate) == (it, c) && d.decision != "reject")
                    });
                    if let Some(Item::Review { adopted, .. }) = taken {
                        *adopted = Some(Adoption { version: *version, mu: *mu, unscored: *unscored, by_person: *by_person });
                    }
                }
                // A fork's log holds its parent's start first: the fork's own names the run.
                Event::RunStarted { run_id, env, method, .. } => {
                    t.run_id = run_id.clone();
                    t.env = env.clone();
                    t.method = method.clone();
                }
                Event::RunForked { parent_run_id, iteration, .. } => {
                    t.items.push(Item::Fork { parent_run_id: parent_run_id.clone(), iteration: *iteration });
                }
                Event::EpisodeStarted { episode, iteration, candidate, stage, problem, goal, observation, .. } => {
                    episodes.insert(*episode, t.items.len());
                    t.items.push(Item::Episode {
                        episode: *episode,
                        name: names.started(*episode, problem),
                        iteration: *iteration,
                        candidate: *candidate,
                        stage: *stage,
                        problem: problem.clone(),
                        goal: goal.clone(),
                        observation: observation.clone(),
                        steps: vec![],
                        outcome: None,
                        not_scored: None,
                    });
                }
                Event::EpisodeStep { episode, step, reply, action, observation, valid, progress, substeps, error } => {
                    if let Some(Item::Episode { steps, .. }) = episodes.get(episode).and_then(|&i| t.items.get_mut(i)) {
                        steps.push(StepText {
                            step: *step,
                            reply: reply.clone(),
                            action: action.clone(),
                            observation: observation.clone(),
                            valid: *valid,
                            progress: *progress,
                            substeps: substeps.clone(),
                            error: error.clone(),
                        });
                    }
                }
                Event::EpisodeFinished { episode, success, steps, valid_steps, progress, .. } => {
                    if let Some(Item::Episode { outcome, not_scored, .. }) = episodes.get(episode).and_then(|&i| t.items.get_mut(i)) {
                        *outcome = Some(Outcome { success: *success, steps: *steps, valid_steps: *valid_steps, progress: *progress });
                        *not_scored = None;
                    }
                }
                Event::EpisodeNotScored { episode, reason } => {
                    if let Some(Item::Episode { not_scored, .. }) = episodes.get(episode).and_then(|&i| t.items.get_mut(i)) {
                        *not_scored = Some(reason.clone());
                    }
                }
                Event::ModelCallStarted { call, role: ModelRole::Learner, purpose, model, messages, .. } => {
                    calls.insert(*call, t.items.len());
                    t.items.push(Item::LearnerExchange {
                        call: *call,
                        purpose: purpose.clone(),
                        model: model.clone(),
                        messages: messages.clone(),
                        reply: None,
                        error: None,
                        cached: false,
                        prompt_tokens: 0,
                        completion_tokens: 0,
                    });
                }
                Event::ModelCallFinished { call, text, prompt_tokens: p, completion_tokens: c, cached: from_cache, .. } => {
                    if let Some(Item::LearnerExchange { reply, cached, prompt_tokens, completion_tokens, .. }) =
                        calls.get(call).and_then(|&i| t.items.get_mut(i))
                    {
                        *reply = Some(text.clone());
                        *cached = *from_cache;
                        *prompt_tokens = *p;
                        *completion_tokens = *c;
                    }
                }
                Event::ModelCallFailed { call, error: e, .. } => {
                    if let Some(Item::LearnerExchange { error, .. }) = calls.get(call).and_then(|&i| t.items.get_mut(i)) {
                        *error = Some(e.clone());
                    }
                }
                _ => {}
            }
        }
        t
    }

    /// One JSON object a line: the run first (`kind: run`), then the items.
    pub fn to_json_lines(&self) -> String {
        let head = serde_json::json!({"kind": "run", "run_id": self.run_id, "env": self.env, "method": self.method});
        let mut out = format!("{head}\n");
        for item in &self.items {
            out.push_str(&serde_json::to_string(item).unwrap_or_else(|e| serde_json::json!({"kind": "error", "error": e.to_string()}).to_string()));
            out.push('\n');
        }
        out
    }

    /// The transcript as a Markdown document: one `## Episode` or `## Learner exchange`
    /// section per item.
    pub fn to_markdown(&self) -> String {
        let count = |f: fn(&Item) -> bool| self.items.iter().filter(|i| f(i)).count();
        let mut out = format!("# Transcripts of run {}\n\n", self.run_id);
        out.push_str(&format!(
            "{} on {}: {} episodes, {} learner exchanges and {} reviews, in the order they began.\n",
            self.method,
            self.env,
            count(|i| matches!(i, Item::Episode { .. })),
            count(|i| matches!(i, Item::LearnerExchange { .. })),
            count(|i| matches!(i, Item::Review { .. }))
        ));
        let mut exchanges = 0;
        for item in &self.items {
            out.push('\n');
            match item {
                Item::Fork { parent_run_id, iteration } => {
                    out.push_str(&format!("---\n\n**Forked from run {parent_run_id} at iteration {iteration}:** everything above is the parent's; what follows is this run's own.\n"));
                }
                Item::Episode { name, iteration, candidate, stage, goal, observation, steps, outcome, not_scored, .. } => {
                    let stage = match stage {
                        Stage::Train => "training",
                        Stage::Test => "test",
                    };
                    let candidate = candidate.map(|c| format!(", {}", candidate_name(c))).unwrap_or_default();
                    out.push_str(&format!("## Episode: {name} ({stage}, iteration {iteration}{candidate})\n\n"));
                    out.push_str(&format!("**Goal:** {}\n\n", goal.trim()));
                    out.push_str(&quote("Observation", observation));
                    for s in steps {
                        out.push_str(&format!("\n**Step {}** `{}` · {}\n\n", s.step, s.action.replace('`', "'"), if s.valid { "valid" } else { "invalid" }));
                        let plain = format!("Action: {}", s.action);
                        if s.reply.trim() != plain && s.reply.trim() != s.action.trim() {
                            out.push_str(&fenced("Reply", &s.reply));
                        }
                        for sub in &s.substeps {
                            if sub.lookup {
                                out.push_str(&format!("- look-up `{}` returned {}\n", sub.action.replace('`', "'"), one_line(&sub.observation)));
                                continue;
                            }
                            out.push_str(&format!(
                                "- sub-step `{}` {}: {}\n",
                                sub.action.replace('`', "'"),
                                if sub.valid { "✔" } else { "✘" },
                                one_line(&sub.observation)
                            ));
                        }
                        if !s.substeps.is_empty() {
                            out.push('\n');
                        }
                        if let Some(e) = &s.error {
                            out.push_str(&format!("Python error: {}\n\n", one_line(e)));
                        }
                        out.push_str(&quote("Observation", &s.observation));
                    }
                    out.push('\n');
                    out.push_str(&match (outcome, not_scored) {
                        (None, Some(why)) => format!("**Not scored**: {why}. `learnact resume` runs this episode again.\n"),
                        (Some(o), _) => format!(
                            "**{}** in {} steps ({} valid), progress {:.2}.\n",
                            if o.success { "Solved" } else { "Not solved" },
                            o.steps,
                            o.valid_steps,
                            o.progress
                        ),
                        (None, None) => "**Unfinished** (the run stopped during this episode).\n".to_string(),
                    });
                }
                Item::Review { .. } => out.push_str(&review_markdown(item)),
                Item::LearnerExchange { purpose, model, messages, reply, error, cached, prompt_tokens, completion_tokens, .. } => {
                    // Numbered in order: the call's id is internal.
                    exchanges += 1;
                    out.push_str(&format!("## Learner exchange {exchanges}: {purpose}\n\n"));
                    let from = if *cached { ", answered from the cache" } else { "" };
                    out.push_str(&format!("Model {model}, {prompt_tokens} prompt and {completion_tokens} completion tokens{from}.\n\n### Prompt\n\n"));
                    for m in messages {
                        out.push_str(&fenced(&format!("{:?}", m.role).to_lowercase(), &m.content));
                    }
                    out.push_str("### Reply\n\n");
                    match (reply, error) {
                        (Some(r), _) => out.push_str(&fenced("", r)),
                        (None, Some(e)) => out.push_str(&format!("The call failed: {}\n", one_line(e))),
                        (None, None) => out.push_str("No reply (the run stopped during this call).\n"),
                    }
                }
            }
        }
        out
    }
}

/// One review: what was proposed, what the reviewer decided, and what was adopted.
fn review_markdown(item: &Item) -> String {
    let Item::Review { name, proposal, target, reason, mu, proposed, failed_check, failed_before_check, edit_refused, decision, adopted, .. } = item else {
        return String::new();
    };
    let kind = match proposal {
        ProposalKind::Creation => "Creation",
        ProposalKind::Update => "Update",
        ProposalKind::Plan => "Plan",
        ProposalKind::Incumbent => "Incumbent",
        ProposalKind::Forked => "Forked",
    };
    let target = target.as_deref().map(|t| format!(" `{t}`")).unwrap_or_default();
    let mut out = format!("## Review: {name} ({kind}{target})\n\n");
    if let Some(r) = reason {
        out.push_str(&format!("**The learner's reason:** {}\n\n", one_line(r)));
    }
    if let Some(mu) = mu {
        out.push_str(&format!("Scored before the question: μ {mu:.3}.\n\n"));
    }
    if let Some(e) = edit_refused {
        out.push_str(&format!("Asked again: the run refused the reviewer's edit ({}).\n\n", one_line(e)));
    }
    match failed_check {
        Some(e) if failed_before_check.is_none() => {
            out.push_str(&format!("**Failed its code check** after the automatic tries: {}\n\n", one_line(e)));
            out.push_str(&fenced("The code that failed", proposed));
        }
        Some(e) => {
            // Not a proposal as it was: an answer that could not be read, a note on no function.
            let mut chars = e.chars();
            let e: String = chars.next().map(|c| c.to_uppercase().chain(chars).collect()).unwrap_or_default();
            out.push_str(&format!("**Not a proposal as it was:** {}\n\n", one_line(&e)));
            out.push_str(&fenced("What an edit starts from", proposed));
        }
        None if proposed.trim().is_empty() => out.push_str("**Proposed:** no change to the action space.\n\n"),
        None => out.push_str(&fenced_as("Proposed (against the action space then)", proposed, "diff")),
    }
    out.push_str(&match decision {
        None => "**Decision:** none (the run stopped while this review waited).\n".to_string(),
        Some(d) => match (d.decision.as_str(), &d.edit) {
            ("accept", _) => format!("**Decision:** accepted by {}.\n", d.reviewer),
            ("reject", _) if failed_check.is_some() => format!("**Decision:** discarded by {}.\n", d.reviewer),
            ("reject", _) => format!("**Decision:** rejected by {}.\n", d.reviewer),
            (_, edit) => {
                let scoring = if d.unscored { "to be adopted not scored" } else { "scored before it could be adopted" };
                let rescued = if failed_check.is_some() { ", which rescued the proposal" } else { "" };
                let mut s = format!("**Decision:** edited by a person ({}){rescued}, {scoring}:\n\n", d.reviewer);
                s.push_str(&fenced("", edit.as_deref().unwrap_or("")));
                s
            }
        },
    });
    if let Some(a) = adopted {
        let score = match a.mu {
            _ if a.unscored => "not scored".to_string(),
            Some(mu) => format!("μ {mu:.3}"),
            None => "no score".to_string(),
        };
        let whose = match a.by_person {
            Some(PersonEdit::Edited) => ", edited by a person",
            Some(PersonEdit::Rescued) => ", rescued by a person's edit",
            None => "",
        };
        out.push_str(&format!("\n**Adopted** as library v{} ({score}{whose}).\n", a.version));
    }
    out
}

fn one_line(text: &str) -> String {
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// `label:` and the text as a block quote, line by line.
fn quote(label: &str, text: &str) -> String {
    let mut out = format!("{label}:\n\n");
    for line in text.trim_end().lines() {
        out.push_str(&format!("> {line}\n"));
    }
    out
}

/// The text in a fence longer than any run of backticks inside it, under an optional label.
fn fenced(label: &str, text: &str) -> String {
    fenced_as(label, text, "text")
}

fn fenced_as(label: &str, text: &str, language: &str) -> String {
    let longest = text.split(|c| c != '`').map(str::len).max().unwrap_or(0);
    let fence = "`".repeat(longest.max(2) + 1);
    let head = if label.is_empty() { String::new() } else { format!("**{label}**\n\n") };
    format!("{head}{fence}{language}\n{}\n{fence}\n\n", text.trim_end())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rec(seq: u64, event: Event) -> EventRecord {
        EventRecord { seq, time_ms: 0, event }
    }

    fn sample() -> Vec<EventRecord> {
        vec![
            rec(
                0,
                Event::ModelCallStarted {
                    call: 7,
                    role: ModelRole::Learner,
                    purpose: "create actions #0".into(),
                    model: "scripted".into(),
                    messages: vec![Message::system("sys"), Message::user("Write ```code```")],
                    episode: None,
                    sample: Some(0),
                },
            ),
            rec(
                1,
                Event::ModelCallFinished {
                    call: 7,
                    text: "```python\ndef f(x):\n    Pickup(x)\n```".into(),
                    prompt_tokens: 5,
                    completion_tokens: 9,
                    cost_usd: 0.0,
                    cached: false,
                    duration_ms: 1,
                    usage_source: Default::default(),
                    cached_prompt_tokens: 0,
                    finish_reason: None,
                    spent_on_retries: None,
                },
            ),
            rec(
                2,
                Event::EpisodeStarted {
                    episode: 3,
                    iteration: 0,
                    candidate: Some(0),
                    stage: Stage::Train,
                    problem: "p01".into(),
                    goal: "b1 on b2".into(),
                    observation: "b1 is clear.\nb2 is clear.".into(),
                    max_steps: 5,
                },
            ),
            rec(
                3,
                Event::ModelCallStarted {
                    call: 8,
                    role: ModelRole::Agent,
                    purpose: "agent".into(),
                    model: "scripted".into(),
                    messages: vec![],
                    episode: None,
                    sample: None,
                },
            ),
            rec(
                4,
                Event::EpisodeStep {
                    episode: 3,
                    step: 1,
                    reply: "Action: f('b1')".into(),
                    action: "f('b1')".into(),
                    observation: "Nothing happens.".into(),
                    valid: false,
                    progress: 0.0,
                    substeps: vec![
                        SubStep { action: "clear('b1')".into(), observation: "True".into(), valid: true, lookup: true },
                        SubStep { action: "Pickup('b1')".into(), observation: "You cannot.".into(), valid: false, lookup: false },
                    ],
                    error: None,
                },
            ),
            rec(5, Event::EpisodeFinished { episode: 3, success: false, steps: 1, valid_steps: 0, progress: 0.0, failure: None, cost: None }),
            rec(
                6,
                Event::ModelCallStarted {
                    call: 9,
                    role: ModelRole::Learner,
                    purpose: "learn #0".into(),
                    model: "scripted".into(),
                    messages: vec![Message::user("why?")],
                    episode: None,
                    sample: Some(0),
                },
            ),
        ]
    }

    #[test]
    fn episodes_and_learner_exchanges_are_kept_in_order() {
        let t = Transcript::from_events(&sample());
        let kinds: Vec<&str> = t
            .items
            .iter()
            .map(|i| match i {
                Item::Episode { .. } => "episode",
                Item::LearnerExchange { .. } => "learner",
                Item::Fork { .. } => "fork",
                Item::Review { .. } => "review",
            })
            .collect();
        assert_eq!(kinds, ["learner", "episode", "learner"], "agent calls are the episodes' steps, not exchanges");
        let md = t.to_markdown();
        assert_eq!(md.matches("\n## Episode: ").count(), 1);
        assert!(md.contains("\n## Episode: p01 · episode 1 (training, iteration 0, candidate A)\n"), "named as people see it, no id: {md}");
        assert_eq!(md.matches("\n## Learner exchange ").count(), 2);
        assert!(md.contains("**Goal:** b1 on b2") && md.contains("> b1 is clear.\n> b2 is clear.\n"), "{md}");
        assert!(md.contains("**Step 1** `f('b1')` · invalid") && md.contains("- sub-step `Pickup('b1')` ✘: You cannot."), "{md}");
        // A look-up is said as one, not as a sub-step the call took.
        assert!(md.contains("- look-up `clear('b1')` returned True\n") && !md.contains("sub-step `clear('b1')`"), "{md}");
        assert!(md.contains("````text\nWrite ```code```\n````"), "a fence longer than the backticks inside: {md}");
        assert!(md.contains("No reply (the run stopped during this call)."), "{md}");
        let lines: Vec<serde_json::Value> = t.to_json_lines().lines().map(|l| serde_json::from_str(l).unwrap()).collect();
        assert_eq!(lines.len(), 4);
        assert_eq!(lines[1]["kind"], "learner_exchange");
        assert_eq!(lines[1]["reply"].as_str().unwrap().lines().count(), 4);
        assert_eq!(lines[2]["kind"], "episode");
        assert_eq!(lines[2]["steps"][0]["substeps"][1]["valid"], false);
        assert_eq!(lines[2]["steps"][0]["substeps"][0]["lookup"], true, "a look-up is marked in JSON");
        assert_eq!(lines[2]["outcome"]["success"], false);
    }

    #[test]
    fn an_episode_a_failed_server_cut_short_is_not_scored_until_a_resumed_run_finishes_it() {
        let mut events: Vec<EventRecord> = sample().into_iter().filter(|r| !matches!(r.event, Event::EpisodeFinished { .. })).collect();
        events.push(rec(7, Event::EpisodeNotScored { episode: 3, reason: "the model server failed (agent p01 step 2): no choices".into() }));
        let md = Transcript::from_events(&events).to_markdown();
        assert!(md.contains("**Not scored**: the model server failed (agent p01 step 2): no choices."), "{md}");
        events.push(rec(8, Event::EpisodeFinished { episode: 3, success: true, steps: 2, valid_steps: 2, progress: 1.0, failure: None, cost: None }));
        let md = Transcript::from_events(&events).to_markdown();
        assert!(!md.contains("Not scored") && md.contains("**Solved** in 2 steps"), "the resumed run's outcome replaces it: {md}");
    }
}
