//! Folding one engine event into the run state: `RunState::apply` and what it needs.

use crate::llm::budget::{budget_sentence, Spend};
use crate::llm::types::UsageSource;
use crate::run::events::{Event, EventRecord, ModelRole, PersonEdit, Phase, ReviewDecision, ReviewRequest, Stage};
use crate::run::names::{candidate_name, kept_sentence, proposal_name};

use super::history::{decision_line, decision_text, review_summary};
use super::names::phase_name;
use super::{CallStatus, Candidate, Episode, EpisodeStatus, HistoryKind, LibraryVersion, ModelCall, ReviewRecord, RunInfo, RunState, RunStatus, Score, Step};

impl RunState {
    /// Fold one event into the state.
    pub fn apply(&mut self, record: &EventRecord) {
        self.revision += 1;
        let t = record.time_ms;
        if t > self.last_event_ms {
            self.last_event_ms = t;
        }
        match &record.event {
            Event::RunStarted { schema, run_id, env, method, preset, agent_model, learner_model, samples, iterations, seed, review, train, test } => {
                self.schema = Some(*schema);
                self.started_ms.get_or_insert(t);
                self.status = RunStatus::Running;
                self.info = Some(RunInfo {
                    run_id: run_id.clone(),
                    env: env.clone(),
                    method: method.clone(),
                    preset: preset.clone(),
                    agent_model: agent_model.clone(),
                    learner_model: learner_model.clone(),
                    samples: *samples,
                    iterations: *iterations,
                    seed: *seed,
                    review: review.clone(),
                    train: train.clone(),
                    test: test.clone(),
                });
            }
            Event::RunResumed { .. } => {
                self.resumed = true;
                self.status = RunStatus::Running;
                // Calls and episodes the earlier process left open will never finish.
                for c in &mut self.calls {
                    if c.status == CallStatus::Streaming {
                        c.status = CallStatus::Failed;
                        c.error = Some("interrupted (the run was restarted)".into());
                    }
                }
                for e in &mut self.episodes {
                    e.live_call = None;
                }
                self.push_history(t, HistoryKind::Notice, "run resumed (what came before is from the earlier process)".to_string());
            }
            Event::PhaseStarted { iteration, phase } => {
                self.phase = Some(*phase);
                // The test stage follows learning, whichever iteration learning stopped at.
                if *phase == Phase::Test {
                    self.push_history(t, HistoryKind::Phase, "test stage".to_string());
                } else {
                    self.iteration = *iteration;
                    self.push_history(t, HistoryKind::Phase, format!("iteration {iteration}: {}", phase_name(*phase)));
                }
            }
            Event::ModelCallStarted { call, role, purpose, model, messages, episode, sample } => {
                let mut entry = ModelCall {
                    id: *call,
                    role: *role,
                    purpose: purpose.clone(),
                    model: model.clone(),
                    messages: messages.clone(),
                    reply: String::new(),
                    status: CallStatus::Streaming,
                    error: None,
                    prompt_tokens: 0,
                    completion_tokens: 0,
                    cost_usd: 0.0,
                    cached: false,
                    duration_ms: 0,
                    usage_source: UsageSource::Reported,
                    cached_prompt_tokens: 0,
                    finish_reason: None,
                    episode: *episode,
                    sample: *sample,
                };
                if *role == ModelRole::Agent {
                    if entry.episode.is_none() {
                        entry.episode = self.guess_agent_call(messages);
                    }
                    if let Some(ep) = entry.episode.and_then(|id| self.episode_index.get(&id).copied()) {
                        self.episodes[ep].live_call = Some(*call);
                    }
                }
                self.call_index.insert(*call, self.calls.len());
                self.calls.push(entry);
            }
            Event::ModelToken { call, text } => {
                if let Some(&i) = self.call_index.get(call) {
                    if self.calls[i].status == CallStatus::Streaming {
                        self.calls[i].reply.push_str(text);
                    }
                }
            }
            Event::ModelCallFinished {
                call,
                text,
                prompt_tokens,
                completion_tokens,
                cost_usd,
                cached,
                duration_ms,
                usage_source,
                cached_prompt_tokens,
                finish_reason,
                ..
            } => {
                self.prompt_tokens += prompt_tokens;
                self.completion_tokens += completion_tokens;
                self.cost_usd += cost_usd;
                self.counted_calls += u64::from(!usage_source.is_reported());
                if !cached {
                    self.budget_spent.add(prompt_tokens + completion_tokens, *cost_usd);
                }
                if let Some(&i) = self.call_index.get(call) {
                    let c = &mut self.calls[i];
                    c.reply = text.clone();
                    c.status = CallStatus::Done;
                    c.prompt_tokens = *prompt_tokens;
                    c.completion_tokens = *completion_tokens;
                    c.cost_usd = *cost_usd;
                    c.cached = *cached;
                    c.duration_ms = *duration_ms;
                    c.usage_source = *usage_source;
                    c.cached_prompt_tokens = *cached_prompt_tokens;
                    c.finish_reason = finish_reason.clone();
                }
            }
            Event::ModelCallFailed { call, error, .. } => {
                if let Some(&i) = self.call_index.get(call) {
                    let c = &mut self.calls[i];
                    c.status = CallStatus::Failed;
                    c.error = Some(error.clone());
                    if let Some(ep) = c.episode.and_then(|id| self.episode_index.get(&id).copied()) {
                        if self.episodes[ep].live_call == Some(*call) {
                            self.episodes[ep].live_call = None;
                        }
                    }
                }
                let which = self.call(*call).map(|c| format!(" ({})", c.purpose)).unwrap_or_default();
                self.push_history(t, HistoryKind::Problem, format!("a model call failed{which}: {error}"));
            }
            // The text streamed by the failed attempt is void; the next attempt streams anew.
            Event::ModelCallRetried { call, attempt, reason, .. } => {
                if let Some(&i) = self.call_index.get(call) {
                    self.calls[i].reply.clear();
                }
                let which = self.call(*call).map(|c| format!("the {} call '{}'", role_name(c.role), c.purpose)).unwrap_or_else(|| "a model call".into());
                self.push_history(t, HistoryKind::Notice, format!("{which} asked again (attempt {attempt} failed: {reason})"));
            }
            Event::CandidateAdded { iteration, candidate, kind, library, by_person } => {
                match self.candidates.iter_mut().find(|c| c.iteration == *iteration && c.candidate == *candidate) {
                    // The same number again: a person's edit of that candidate, scored anew.
                    Some(c) => {
                        c.score_before_edit = c.score.take().or(c.score_before_edit);
                        c.library = library.clone();
                        c.by_person = *by_person;
                        c.rejected = false;
                    }
                    None => self.candidates.push(Candidate {
                        iteration: *iteration,
                        candidate: *candidate,
                        kind: *kind,
                        library: library.clone(),
                        score: None,
                        adopted: false,
                        rejected: false,
                        by_person: *by_person,
                        score_before_edit: None,
                        unscored: false,
                    }),
                }
            }
            Event::ProposalDiscarded { iteration, candidate, reason, .. } => {
                self.discarded.insert((*iteration, *candidate));
                self.push_history(t, HistoryKind::Discarded, format!("{} discarded: {reason}", proposal_name(*iteration, *candidate)));
            }
            Event::ReviewRequested { review, request } => {
                self.reviews.push(ReviewRecord { review: *review, request: request.clone(), decision: None });
            }
            Event::ReviewTimedOut { review, waited_secs, outcome } => {
                let name = self.review_name(*review);
                self.push_history(t, HistoryKind::Notice, format!("review of {name}: nobody answered in {waited_secs} s; {outcome}"));
            }
            Event::ReviewDecided { review, decision, reviewer } => {
                let request = match self.reviews.iter_mut().find(|r| r.review == *review) {
                    Some(r) => {
                        r.decision = Some((decision.clone(), reviewer.clone()));
                        Some(r.request.clone())
                    }
                    None => None,
                };
                let summary = request.as_ref().map(review_summary).unwrap_or_else(|| "a review not in the log".to_string());
                if let (Some(r), ReviewDecision::Reject) = (&request, decision) {
                    self.mark_rejected(r);
                }
                if !self.decided_here.contains(review) {
                    let what = request.as_ref().map(|r| decision_line(decision, r)).unwrap_or_else(|| decision_text(decision).to_string());
                    self.push_history(t, HistoryKind::Decision, format!("{what} {summary} ({reviewer})"));
                }
            }
            Event::EpisodeStarted { episode, iteration, candidate, stage, problem, goal, observation, max_steps } => {
                let name = self.episode_names.started(*episode, problem);
                let edited = *stage == Stage::Train
                    && self.candidates.iter().any(|c| c.iteration == *iteration && Some(c.candidate) == *candidate && c.by_person.is_some());
                self.episode_index.insert(*episode, self.episodes.len());
                self.episodes.push(Episode {
                    id: *episode,
                    name,
                    edited,
                    iteration: *iteration,
                    candidate: *candidate,
                    stage: *stage,
                    problem: problem.clone(),
                    goal: goal.clone(),
                    observation: observation.clone(),
                    max_steps: *max_steps,
                    steps: Vec::new(),
                    status: EpisodeStatus::Running,
                    valid_steps: 0,
                    progress: 0.0,
                    live_call: None,
                    not_scored: None,
                    error_case: None,
                });
            }
            Event::EpisodeStep { episode, step, reply, action, observation, valid, progress, substeps, error } => {
                if let Some(&i) = self.episode_index.get(episode) {
                    let e = &mut self.episodes[i];
                    e.steps.push(Step {
                        step: *step,
                        reply: reply.clone(),
                        action: action.clone(),
                        observation: observation.clone(),
                        valid: *valid,
                        progress: *progress,
                        substeps: substeps.clone(),
                        error: error.clone(),
                    });
                    e.progress = *progress;
                    // The step is what the streaming call was producing.
                    e.live_call = None;
                }
            }
            Event::EpisodeFinished { episode, success, valid_steps, progress, .. } => {
                if let Some(&i) = self.episode_index.get(episode) {
                    let e = &mut self.episodes[i];
                    e.status = if *success { EpisodeStatus::Solved } else { EpisodeStatus::Failed };
                    e.valid_steps = *valid_steps;
                    e.progress = *progress;
                    e.live_call = None;
                }
            }
            Event::EpisodeNotScored { episode, reason } => {
                if let Some(&i) = self.episode_index.get(episode) {
                    let e = &mut self.episodes[i];
                    e.status = EpisodeStatus::NotScored;
                    e.not_scored = Some(reason.clone());
                    e.live_call = None;
                }
            }
            Event::CandidateScored { iteration, candidate, p_succ, p_stepacc, mu } => {
                let score = Score { p_succ: *p_succ, p_stepacc: *p_stepacc, mu: *mu };
                if let Some(c) = self.candidates.iter_mut().rev().find(|c| c.iteration == *iteration && c.candidate == *candidate) {
                    c.score = Some(score);
                }
            }
            Event::LibraryAdopted { iteration, candidate, version, mu, library, by_person, unscored } => {
                for c in self.candidates.iter_mut().filter(|c| c.iteration == *iteration) {
                    c.adopted = c.candidate == *candidate;
                }
                // What was adopted unscored is a person's edit no pool scored: the row shows
                // it, not the proposal it replaced (whose μ is kept as the score before it).
                if *unscored {
                    if let Some(c) = self.candidates.iter_mut().rev().find(|c| c.iteration == *iteration && c.candidate == *candidate) {
                        c.score_before_edit = c.score.take().or(c.score_before_edit);
                        c.library = library.clone();
                        c.by_person = *by_person;
                        c.unscored = true;
                    }
                }
                self.versions.push(LibraryVersion {
                    version: *version,
                    iteration: *iteration,
                    candidate: *candidate,
                    mu: *mu,
                    given: false,
                    library: library.clone(),
                    by_person: *by_person,
                    unscored: *unscored,
                });
                let whose = match by_person {
                    Some(PersonEdit::Edited) => " (a person's edit)",
                    Some(PersonEdit::Rescued) => " (rescued by a person)",
                    None => "",
                };
                let score = match mu {
                    Some(mu) if !*unscored => format!("μ {mu:.3}"),
                    _ if *unscored => "not scored".to_string(),
                    _ => "no score".to_string(),
                };
                self.push_history(
                    t,
                    HistoryKind::Adopted,
                    format!(
                        "iteration {iteration}: {}{whose} adopted as library v{version} ({score}, {} functions)",
                        candidate_name(*candidate),
                        library.actions.len()
                    ),
                );
            }
            Event::LibraryKept { iteration, version, mu, proposals } => {
                self.push_history(t, HistoryKind::Adopted, format!("iteration {iteration}: {}", kept_sentence(*version, *mu, proposals)));
            }
            Event::LibraryGiven { source, library } => {
                // Given, not chosen by a score: the version has no μ.
                self.versions.push(LibraryVersion {
                    version: 1,
                    iteration: 0,
                    candidate: 0,
                    mu: None,
                    given: true,
                    library: library.clone(),
                    by_person: None,
                    unscored: false,
                });
                self.push_history(t, HistoryKind::Adopted, format!("library given from {source} ({} functions); the run tests it", library.actions.len()));
            }
            Event::ErrorCaseSelected { iteration, episode, step, substep, function, info } => {
                if let Some(&i) = self.episode_index.get(episode) {
                    let e = &mut self.episodes[i];
                    let idx = e.steps.iter().position(|s| s.step == *step).unwrap_or(*step as usize);
                    e.error_case = Some((idx.min(e.steps.len().saturating_sub(1)), *substep));
                }
                let whose = self.episode(*episode).and_then(|e| e.candidate).map(|c| format!(" of {}", candidate_name(c))).unwrap_or_default();
                let inside = if function.is_empty() { String::new() } else { format!(" ({function})") };
                self.push_history(
                    t,
                    HistoryKind::ErrorCase,
                    format!("iteration {iteration}: error case in {}{whose}, step {step}{inside}: {info}", self.episode_name(*episode)),
                );
            }
            Event::LearningConverged { iteration } => {
                self.converged = true;
                self.push_history(t, HistoryKind::Notice, format!("iteration {iteration}: no error case left to learn from; learning stops"));
            }
            Event::Notice { message } => self.push_history(t, HistoryKind::Notice, message.clone()),
            Event::RunFinished { results } => {
                self.status = RunStatus::Finished;
                self.results = Some(results.clone());
                self.push_history(
                    t,
                    HistoryKind::Notice,
                    format!(
                        "run finished: success {:.1}%, progress {:.1}%, step accuracy {:.1}%",
                        results.success_rate * 100.0,
                        results.progress_rate * 100.0,
                        results.step_accuracy * 100.0
                    ),
                );
            }
            Event::RunFailed { error } => {
                self.status = RunStatus::Failed(error.clone());
                self.push_history(t, HistoryKind::Problem, format!("run failed: {error}"));
            }
            Event::BudgetSet { budget } => {
                self.budget = Some(*budget);
                self.push_history(t, HistoryKind::Notice, format!("budget: {}", budget.summary()));
            }
            Event::BudgetReached { limit, budget, spent } => {
                // The engine's own account, which includes what earlier processes spent.
                self.budget_spent = *spent;
                let sentence = budget_sentence(*limit, budget, spent);
                self.status = RunStatus::OverBudget(sentence.clone());
                self.push_history(t, HistoryKind::Problem, format!("stopped: {sentence}"));
            }
            Event::RunForked { parent_run_id, iteration, parent_events, .. } => {
                self.forked = Some((parent_run_id.clone(), *iteration));
                // The parent's spending and its end of learning are not the fork's.
                self.budget_spent = Spend::default();
                self.converged = false;
                self.push_history(
                    t,
                    HistoryKind::Fork,
                    format!(
                        "⑂ forked from {parent_run_id} at iteration {iteration}: the {parent_events} events above are the parent's, what follows is this run's"
                    ),
                );
            }
        }
    }

    /// A rejected proposal stays listed, marked: in `best` mode it was in the pool already;
    /// in `each` mode it never entered it.
    fn mark_rejected(&mut self, r: &ReviewRequest) {
        match self.candidates.iter_mut().find(|c| c.iteration == r.iteration && c.candidate == r.candidate) {
            Some(c) => c.rejected = true,
            None => self.candidates.push(Candidate {
                iteration: r.iteration,
                candidate: r.candidate,
                kind: r.kind,
                library: r.proposed.clone(),
                score: None,
                adopted: false,
                rejected: true,
                by_person: None,
                score_before_edit: None,
                unscored: false,
            }),
        }
        self.candidates.sort_by_key(|c| (c.iteration, c.candidate));
    }
}

/// Whose call a model call is, in a sentence: `the agent's call`, `the learner's call`.
fn role_name(role: ModelRole) -> &'static str {
    match role {
        ModelRole::Agent => "agent's",
        ModelRole::Learner => "learner's",
    }
}
