//! SolveProblem: one Act (or ReAct) episode of the agent on one problem with a given action
//! library, every step an event. Learned calls run in the sandbox off the async threads; each
//! basic action they take is kept as an atomic sub-step.

use serde::{Deserialize, Serialize};

use crate::agent::grammar::{action_grammar, CallVocabulary, LineShape};
use crate::agent::help::{goal_left_note, learned_only_refusal, valid_actions_line, RepeatGuard};
use crate::agent::{agent_messages_within, parse_reply, HistoryEntry, TurnPrompt};
use crate::llm::turns::in_lane;
use crate::llm::{ChatRequest, Grammar};
use crate::python::runtime::{ActionKind, ActionRuntime};
use crate::run::events::{Event, Library, ModelRole, Stage, SubStep};

use super::context::{stable_id, Context, EngineError, ModelCall};

/// What an episode is asked to do.
#[derive(Debug, Clone)]
pub struct EpisodeSpec {
    pub iteration: u32,
    pub candidate: Option<u32>,
    pub stage: Stage,
    pub problem: String,
    pub max_steps: u32,
    pub react: bool,
    pub library: Library,
    /// Distinguishes episodes that would otherwise share all of the above (e.g. baselines).
    pub tag: String,
    /// The functions loaded into the runtime when they are more than the prompt shows
    /// (Voyager's whole skill library behind its retrieved skills); `None`: `library`.
    pub loaded: Option<Library>,
}

impl EpisodeSpec {
    /// The episode as a person names it: `the episode of iteration 1 · candidate B on p03`,
    /// `the test episode on p03` (its id is for the event log).
    pub fn who(&self) -> String {
        match (self.stage, self.candidate) {
            (Stage::Test, _) => format!("the test episode on {}", self.problem),
            (Stage::Train, Some(c)) => format!("the episode of {} on {}", crate::run::names::proposal_name(self.iteration, c), self.problem),
            (Stage::Train, None) => format!("the episode of iteration {} on {}", self.iteration, self.problem),
        }
    }

    pub fn id(&self) -> u64 {
        stable_id(&format!("episode/{}/{:?}/{:?}/{}/{}", self.iteration, self.candidate, self.stage, self.problem, self.tag))
    }
}

/// One turn of an episode.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StepRecord {
    pub reply: String,
    /// `Action: …` or `Think: …` as the history shows it.
    pub line: String,
    /// The executed action, `None` for a thought or an unreadable reply.
    pub action: Option<String>,
    pub observation: String,
    pub valid: bool,
    /// The learned function the action called, if it called one.
    pub function: Option<String>,
    pub substeps: Vec<SubStep>,
    pub error: Option<String>,
}

impl StepRecord {
    /// A learned call that failed anywhere inside: at a sub-step, or with a Python error.
    pub fn failed_inside(&self) -> bool {
        failed_inside(self.function.is_some(), self.error.as_deref(), &self.substeps)
    }
}

/// Whether a learned call failed anywhere inside (a sub-step refused, or a Python error): such
/// a step does not count as valid. One rule for the engine's episodes and `learnact mcp`'s.
pub fn failed_inside(learned: bool, error: Option<&str>, substeps: &[SubStep]) -> bool {
    learned && (error.is_some() || substeps.iter().any(|s| !s.valid))
}

/// A call's sub-steps as the run records them.
pub fn recorded_substeps(substeps: Vec<crate::python::runtime::SubStep>) -> Vec<SubStep> {
    substeps.into_iter().map(|s| SubStep { action: s.action, observation: s.observation, valid: s.valid, lookup: s.lookup }).collect()
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EpisodeRecord {
    pub id: u64,
    pub problem: String,
    pub goal: String,
    pub initial: String,
    pub steps: Vec<StepRecord>,
    pub success: bool,
    pub progress: f64,
    /// The cost of the actions taken, in domains with action costs (PDDL's `total-cost`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cost: Option<u64>,
    /// Refusals past the repeat guard's warning (the third and later refusals of a line).
    #[serde(default)]
    pub repeats: u32,
}

impl EpisodeRecord {
    /// Steps that acted on the environment (thoughts excluded).
    pub fn acting_steps(&self) -> impl Iterator<Item = &StepRecord> {
        self.steps.iter().filter(|s| !s.line.starts_with("Think:"))
    }
}

/// The name a line calls (`put_on` of `put_on('b1', 'b2')`).
fn called_name(line: &str) -> String {
    line.split('(').next().unwrap_or("").trim().to_string()
}

/// The observation the agent sees, with the goal's conditions not yet reached after it when the
/// goal-left help is on (and the goal is not reached).
fn with_goal_left(ctx: &Context, runtime: Option<&ActionRuntime>, observation: String, done: bool) -> Result<String, EngineError> {
    let left = if ctx.settings.goal_left && !done { runtime.and_then(|rt| rt.env().goal_left()) } else { None };
    match left {
        Some(left) => goal_left_note(&observation, &left).map_err(|e| EngineError::Setup(e.to_string())),
        None => Ok(observation),
    }
}

/// How a turn without an action appears in the history and the log.
pub const NO_ACTION: &str = "(no action)";

/// Runs one episode. Its model requests form one lane, so a server that serves one request at
/// a time answers its steps back to back (see `llm::turns`).
pub async fn run_episode(ctx: &Context, spec: &EpisodeSpec) -> Result<EpisodeRecord, EngineError> {
    in_lane(spec.id(), solve(ctx, spec)).await
}

async fn solve(ctx: &Context, spec: &EpisodeSpec) -> Result<EpisodeRecord, EngineError> {
    let id = spec.id();
    let env = ctx.environment(&spec.problem)?;
    let mut runtime = ActionRuntime::new(env, ctx.settings.dialect, ctx.runtime.clone());
    let loaded = spec.loaded.as_ref().unwrap_or(&spec.library);
    let source = loaded.module_source();
    if !source.trim().is_empty() {
        if let Err(e) = runtime.load(&source) {
            ctx.emit(Event::Notice { message: format!("the action library does not load ({e}); {} uses basic actions only", spec.who()) })?;
        }
    }
    let reset = runtime.reset();
    let outside_failed = |runtime: &ActionRuntime| -> Result<(), EngineError> {
        match runtime.env().outside_failure() {
            Some(reason) => {
                ctx.emit(Event::EpisodeNotScored { episode: id, reason: reason.clone() })?;
                Err(EngineError::OutsideFailed(reason))
            }
            None => Ok(()),
        }
    };
    ctx.emit(Event::EpisodeStarted {
        episode: id,
        iteration: spec.iteration,
        candidate: spec.candidate,
        stage: spec.stage,
        problem: spec.problem.clone(),
        goal: reset.goal.clone(),
        observation: reset.observation.clone(),
        max_steps: spec.max_steps,
    })?;
    outside_failed(&runtime)?;
    let learned: Vec<String> = loaded.actions.iter().map(|a| a.name.clone()).collect();
    // The calls the agent may write, when its lines are held to a grammar its server honours:
    // the functions the prompt shows, over the problem's objects.
    let grammar_field = ctx.agent_grammar().await?;
    let vocabulary = match grammar_field {
        Some(_) => Some(match ctx.opened(&spec.problem)?.pddl() {
            Some(world) => CallVocabulary::for_pddl(world, &spec.library),
            None => CallVocabulary::open(runtime.env().basic_actions(), &spec.library),
        }),
        None => None,
    };
    // With learned calls only (and a library), the line is a learned call: the grammar offers
    // no basic one, and a line that calls none is not run.
    let learned_only = ctx.settings.learned_only && !learned.is_empty();
    let vocabulary = vocabulary.map(|mut v| {
        if learned_only {
            v.basic.clear();
        }
        v
    });
    let signatures: Vec<String> = loaded.actions.iter().map(crate::agent::signature).collect();
    let shape = if spec.react { LineShape::React } else { LineShape::Act };
    let mut guard = RepeatGuard::default();
    if ctx.settings.repeat_guard {
        guard.started(runtime.env().whole_state());
    }
    let mut history: Vec<HistoryEntry> = Vec::new();
    let mut steps: Vec<StepRecord> = Vec::new();
    let mut success = false;
    let mut progress = 0.0;
    let mut runtime = Some(runtime);
    let mut failure = None;
    for step in 0..spec.max_steps {
        let budget = ctx.prompt_budget(ModelRole::Agent);
        let valid_now = match (&runtime, ctx.settings.valid_actions) {
            (Some(rt), true) => Some(rt.env().valid_actions()),
            _ => None,
        };
        let offered = match &valid_now {
            Some(actions) => valid_actions_line(actions).map_err(|e| EngineError::Setup(e.to_string()))?,
            None => String::new(),
        };
        let held_to = if learned_only { None } else { valid_now.as_deref() };
        let grammar = grammar_field.zip(vocabulary.as_ref()).map(|(field, v)| Grammar { gbnf: action_grammar(v, held_to, shape), field });
        let turn = TurnPrompt {
            parts: &ctx.parts,
            library: &spec.library,
            goal: &reset.goal,
            observation: &reset.observation,
            history: &history,
            react: spec.react,
            memory: ctx.settings.memory,
        };
        let messages = agent_messages_within(turn, budget, ctx.settings.usage_example, &offered).map_err(|e| EngineError::Setup(e.to_string()))?;
        let purpose = format!("agent {} step {}", spec.problem, step + 1);
        let scope = format!("{id}/step/{step}");
        let request = ChatRequest { grammar, ..ChatRequest::new(messages, ctx.sampling(ModelRole::Agent, None)) };
        let asked = ctx.ask_request(ModelCall::new(ModelRole::Agent, &purpose, &scope).in_episode(id), request).await.map(|r| r.text);
        // A call that failed for good ends this episode as failed, not the run; one the model
        // server failed leaves the episode not scored, and the run stops (after the episodes
        // beside it).
        let reply = match asked {
            Ok(reply) => reply,
            Err(e) => match (e.call_failure(), e.server_failure()) {
                (Some(why), _) => {
                    failure = Some(why);
                    break;
                }
                (None, Some(reason)) => {
                    ctx.emit(Event::EpisodeNotScored { episode: id, reason })?;
                    return Err(e);
                }
                (None, None) => return Err(e),
            },
        };
        let turn = parse_reply(&reply);
        let mut records = Vec::new();
        if let Some(thought) = &turn.thought {
            records.push(StepRecord {
                reply: reply.clone(),
                line: format!("Think: {thought}"),
                action: None,
                observation: crate::agent::thought_answer(ctx.settings.dialect).into(),
                valid: true,
                function: None,
                substeps: vec![],
                error: None,
            });
        }
        match turn.action {
            Some(line) if learned_only && !learned.contains(&called_name(&line)) => {
                let refusal = learned_only_refusal(&line, &signatures).map_err(|e| EngineError::Setup(e.to_string()))?;
                let refusal = if ctx.settings.repeat_guard { guard.refused(&line, &refusal).map_err(|e| EngineError::Setup(e.to_string()))? } else { refusal };
                let observation = with_goal_left(ctx, runtime.as_ref(), refusal, false)?;
                records.push(StepRecord {
                    reply: reply.clone(),
                    line: format!("Action: {line}"),
                    action: Some(line),
                    observation,
                    valid: false,
                    function: None,
                    substeps: vec![],
                    error: None,
                });
            }
            Some(line) => {
                let rt = runtime.take().ok_or_else(|| EngineError::Setup("the action runner was lost".into()))?;
                let to_run = line.clone();
                let (rt, outcome) = tokio::task::spawn_blocking(move || {
                    let mut rt = rt;
                    let outcome = rt.execute(&to_run);
                    (rt, outcome)
                })
                .await
                .map_err(|e| EngineError::Setup(format!("the action runner crashed: {e}")))?;
                // The process that serves the environment failed: the step says nothing of
                // the agent, and the episode is not scored.
                outside_failed(&rt)?;
                runtime = Some(rt);
                let function = (outcome.kind == ActionKind::Learned).then(|| called_name(&line)).filter(|f| learned.contains(f));
                progress = outcome.progress;
                success = outcome.done;
                let observation = match (ctx.settings.repeat_guard, outcome.valid) {
                    (false, _) => outcome.observation,
                    (true, false) => guard.refused(&line, &outcome.observation).map_err(|e| EngineError::Setup(e.to_string()))?,
                    (true, true) => {
                        let state = runtime.as_ref().and_then(|rt| rt.env().whole_state());
                        let step = (steps.len() + records.len() + 1) as u32;
                        guard.moved(state, step, &outcome.observation).map_err(|e| EngineError::Setup(e.to_string()))?
                    }
                };
                let observation = with_goal_left(ctx, runtime.as_ref(), observation, outcome.done)?;
                records.push(StepRecord {
                    reply: reply.clone(),
                    line: format!("Action: {line}"),
                    action: Some(line),
                    observation,
                    valid: outcome.valid,
                    function,
                    substeps: recorded_substeps(outcome.substeps),
                    error: outcome.error,
                });
            }
            // A thought alone is a ReAct turn of its own; a reply with neither is a wasted
            // turn, recorded as no action (the reply itself stays in the record).
            None if turn.thought.is_some() => {}
            None => records.push(StepRecord {
                reply: reply.clone(),
                line: NO_ACTION.into(),
                action: None,
                observation: "That reply holds no action. Write one action per turn as: Action: <python call>".into(),
                valid: false,
                function: None,
                substeps: vec![],
                error: None,
            }),
        }
        for record in records {
            ctx.emit(Event::EpisodeStep {
                episode: id,
                step: steps.len() as u32 + 1,
                reply: record.reply.clone(),
                action: record.action.clone().unwrap_or_else(|| record.line.clone()),
                observation: record.observation.clone(),
                valid: record.valid,
                progress,
                substeps: record.substeps.clone(),
                error: record.error.clone(),
            })?;
            history.push(HistoryEntry { line: record.line.clone(), observation: record.observation.clone() });
            steps.push(record);
        }
        if success {
            break;
        }
    }
    let cost = runtime.as_ref().and_then(|r| r.env().plan_cost());
    let record = EpisodeRecord {
        id,
        problem: spec.problem.clone(),
        goal: reset.goal,
        initial: reset.observation,
        steps,
        success,
        progress,
        cost,
        repeats: guard.repeats_past_warning,
    };
    let acting: Vec<&StepRecord> = record.acting_steps().collect();
    let valid_steps = acting.iter().filter(|s| s.valid && !s.failed_inside()).count() as u32;
    ctx.emit(Event::EpisodeFinished { episode: id, success, steps: acting.len() as u32, valid_steps, progress, failure, cost })?;
    Ok(record)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_learned_call_fails_inside_on_a_refused_sub_step_or_an_error_and_a_basic_action_never_does() {
        let step = |valid| SubStep { action: "Pickup('b1')".into(), observation: String::new(), valid, lookup: false };
        assert!(!failed_inside(true, None, &[step(true)]), "every sub-step taken");
        assert!(failed_inside(true, None, &[step(true), step(false)]), "a sub-step refused");
        assert!(failed_inside(true, Some("NameError"), &[]), "a Python error");
        assert!(!failed_inside(false, Some("NameError"), &[step(false)]), "not a learned call");
        let recorded =
            recorded_substeps(vec![crate::python::runtime::SubStep { action: "clear('b1')".into(), observation: "True".into(), valid: true, lookup: true }]);
        assert_eq!(recorded, [SubStep { action: "clear('b1')".into(), observation: "True".into(), valid: true, lookup: true }]);
    }
}
