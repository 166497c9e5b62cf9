//! A realistic run as events, for snapshot tests, app tests and benchmarks: two iterations of
//! LearnAct on a household task with the offline `scripted` model — action creation,
//! descriptions, solving with learned calls and sub-steps, scoring, an error case, an Update
//! and a Plan proposal reviewed, two adoptions (so diffs exist), the test stage and results.

use crate::llm::types::Message;
use crate::run::events::*;

/// Builds a sequence of records with increasing `seq` and time.
pub struct Script {
    pub records: Vec<EventRecord>,
    time_ms: u64,
    next_call: u64,
    next_episode: u64,
}

pub const START_MS: u64 = 1_765_000_000_000;

impl Default for Script {
    fn default() -> Self {
        Script { records: Vec::new(), time_ms: START_MS, next_call: 1, next_episode: 1 }
    }
}

impl Script {
    pub fn push(&mut self, event: Event) {
        self.time_ms += 1_500;
        let seq = self.records.len() as u64;
        self.records.push(EventRecord { seq, time_ms: self.time_ms, event });
    }

    /// A finished model call with a prompt and reply; returns its id.
    pub fn call(&mut self, role: ModelRole, purpose: &str, prompt: &str, reply: &str) -> u64 {
        let id = self.start_call(role, purpose, prompt);
        self.finish_call(id, reply);
        id
    }

    pub fn start_call(&mut self, role: ModelRole, purpose: &str, prompt: &str) -> u64 {
        self.start_call_in(None, role, purpose, prompt)
    }

    /// A call that names the episode it produces a step of, as the engine writes them.
    pub fn start_agent_call(&mut self, episode: u64, prompt: &str) -> u64 {
        self.start_call_in(Some(episode), ModelRole::Agent, "act", prompt)
    }

    fn start_call_in(&mut self, episode: Option<u64>, role: ModelRole, purpose: &str, prompt: &str) -> u64 {
        let call = self.next_call;
        self.next_call += 1;
        let system = match role {
            ModelRole::Agent => "You are a household agent. Answer with one line: Action: <python call>.",
            ModelRole::Learner => "You write Python functions over the basic actions of an environment.",
        };
        self.push(Event::ModelCallStarted {
            call,
            role,
            purpose: purpose.into(),
            model: "scripted".into(),
            messages: vec![Message::system(system), Message::user(prompt)],
            episode,
            sample: Some(0),
        });
        call
    }

    pub fn finish_call(&mut self, call: u64, reply: &str) {
        self.push(Event::ModelCallFinished {
            call,
            text: reply.into(),
            prompt_tokens: 420 + call * 7,
            completion_tokens: 35 + reply.len() as u64 / 4,
            cost_usd: 0.0,
            cached: false,
            duration_ms: 12,
            usage_source: Default::default(),
            cached_prompt_tokens: 0,
            finish_reason: Some("stop".into()),
            spent_on_retries: None,
        });
    }

    /// One episode with the given (action, observation, valid, substeps, error) steps.
    #[allow(clippy::type_complexity)]
    pub fn episode(
        &mut self,
        iteration: u32,
        candidate: Option<u32>,
        stage: Stage,
        problem: &str,
        steps: &[(&str, &str, bool, Vec<SubStep>, Option<&str>)],
        success: bool,
    ) -> u64 {
        let episode = self.next_episode;
        self.next_episode += 1;
        let observation =
            "You are in the middle of a room. Looking quickly around you, you see a countertop 1, a fridge 1, a cabinet 1, a microwave 1 and a sinkbasin 1.";
        self.push(Event::EpisodeStarted {
            episode,
            iteration,
            candidate,
            stage,
            problem: problem.into(),
            goal: "put a cool apple in the cabinet".into(),
            observation: observation.into(),
            max_steps: 30,
        });
        let mut valid_steps = 0;
        let mut last_obs = observation.to_string();
        for (i, (action, obs, valid, subs, err)) in steps.iter().enumerate() {
            let reply = format!("Think: next I should {action}.\nAction: {action}");
            let call = self.start_agent_call(episode, &format!("Observation: {last_obs}\n>"));
            self.push(Event::ModelToken { call, text: "Action: ".into() });
            self.finish_call(call, &reply);
            if *valid {
                valid_steps += 1;
            }
            self.push(Event::EpisodeStep {
                episode,
                step: i as u32 + 1,
                reply,
                action: action.to_string(),
                observation: obs.to_string(),
                valid: *valid,
                progress: (i + 1) as f64 / (steps.len() + 1) as f64,
                substeps: subs.clone(),
                error: err.map(|s| s.to_string()),
            });
            last_obs = obs.to_string();
        }
        self.push(Event::EpisodeFinished {
            episode,
            success,
            steps: steps.len() as u32,
            valid_steps,
            progress: if success { 1.0 } else { 0.5 },
            failure: None,
            cost: None,
        });
        episode
    }
}

pub fn sub(action: &str, observation: &str, valid: bool) -> SubStep {
    SubStep { action: action.into(), observation: observation.into(), valid, lookup: false }
}

pub const FIND_AND_TAKE: &str = "def find_and_take(obj, locations):
    \"\"\"Visit each location until obj is seen, then take it.\"\"\"
    for loc in locations:
        obs = goto(loc)
        if 'closed' in obs:
            obs = open_receptacle(loc)
        if obj in obs:
            return take(obj, loc)
    return f\"{obj} was not found\"
";

pub const PUT_IN_V0: &str = "def put_in(obj, receptacle):
    goto(receptacle)
    return put(obj, receptacle)
";

pub const PUT_IN_V1: &str = "def put_in(obj, receptacle):
    obs = goto(receptacle)
    if 'closed' in obs:
        open_receptacle(receptacle)
    return put(obj, receptacle)
";

pub const COOL: &str = "def cool_with_fridge(obj):
    goto('fridge 1')
    return cool(obj, 'fridge 1')
";

pub fn action(name: &str, source: &str, description: &str, notes: &[&str]) -> LearnedAction {
    LearnedAction { name: name.into(), source: source.into(), description: description.into(), notes: notes.iter().map(|s| s.to_string()).collect() }
}

pub fn library_v0() -> Library {
    Library {
        actions: vec![
            action("find_and_take", FIND_AND_TAKE, "Find an object by visiting locations in order and pick it up. Precondition: hands empty.", &[]),
            action("put_in", PUT_IN_V0, "Carry the held object to a receptacle and put it there.", &[]),
            action("cool_with_fridge", COOL, "Cool the held object with fridge 1.", &[]),
        ],
        usage: "> find_and_take('apple 1', ['countertop 1', 'fridge 1'])\nYou pick up the apple 1 from the countertop 1.\n> put_in('apple 1', 'cabinet 1')"
            .into(),
        policy: vec![],
    }
}

pub fn library_v1() -> Library {
    let mut lib = library_v0();
    lib.actions[1] = action("put_in", PUT_IN_V1, "Carry the held object to a receptacle, opening it first if it is closed, and put it there.", &[]);
    lib
}

pub fn library_v2() -> Library {
    let mut lib = library_v1();
    lib.actions[0].notes.push("Look on countertops before opening the fridge: apples are usually there.".into());
    lib
}

/// The Update proposal of iteration 1 (also sent as a live ticket in tests).
pub fn update_request() -> ReviewRequest {
    ReviewRequest {
        iteration: 1,
        candidate: 1,
        kind: ProposalKind::Update,
        target: Some("put_in".into()),
        reason: Some("put_in fails when the receptacle is closed: put is invalid until the cabinet is opened.".into()),
        failed_case: Some("> put_in('apple 1', 'cabinet 1')\n  goto('cabinet 1') -> You arrive at cabinet 1. The cabinet 1 is closed.\n  put('apple 1', 'cabinet 1') -> Nothing happens.  <- invalid".into()),
        test_case: Some("put_in('apple 1', 'cabinet 1') with cabinet 1 closed should open it and succeed.".into()),
        current: library_v0(),
        proposed: library_v1(),
        edit_error: None,
        mu: None,
        current_mu: None,
        failed_check: None,
        allowed_imports: Vec::new(),
    }
}

/// The Plan proposal of iteration 2.
pub fn plan_request() -> ReviewRequest {
    ReviewRequest {
        iteration: 2,
        candidate: 1,
        kind: ProposalKind::Plan,
        target: Some("find_and_take".into()),
        reason: Some("The agent searched the fridge first and ran out of steps.".into()),
        failed_case: Some("> find_and_take('apple 1', ['fridge 1', 'cabinet 1'])\n  ... 12 sub-steps without finding the apple".into()),
        test_case: None,
        current: library_v1(),
        proposed: library_v2(),
        edit_error: None,
        mu: None,
        current_mu: None,
        failed_check: None,
        allowed_imports: Vec::new(),
    }
}

/// (action, observation, valid, sub-steps, error) of one sample step.
type SampleStep = (&'static str, &'static str, bool, Vec<SubStep>, Option<&'static str>);

fn good_steps() -> Vec<SampleStep> {
    vec![
        (
            "find_and_take('apple 1', ['countertop 1', 'fridge 1'])",
            "You pick up the apple 1 from the countertop 1.",
            true,
            vec![
                sub("goto('countertop 1')", "You arrive at countertop 1. On the countertop 1, you see a apple 1.", true),
                sub("take('apple 1', 'countertop 1')", "You pick up the apple 1 from the countertop 1.", true),
            ],
            None,
        ),
        (
            "cool_with_fridge('apple 1')",
            "You cool the apple 1 using the fridge 1.",
            true,
            vec![
                sub("goto('fridge 1')", "You arrive at fridge 1.", true),
                sub("cool('apple 1', 'fridge 1')", "You cool the apple 1 using the fridge 1.", true),
            ],
            None,
        ),
        (
            "put_in('apple 1', 'cabinet 1')",
            "You put the apple 1 in/on the cabinet 1.",
            true,
            vec![
                sub("goto('cabinet 1')", "You arrive at cabinet 1. The cabinet 1 is closed.", true),
                sub("open_receptacle('cabinet 1')", "You open the cabinet 1.", true),
                sub("put('apple 1', 'cabinet 1')", "You put the apple 1 in/on the cabinet 1.", true),
            ],
            None,
        ),
    ]
}

fn failing_steps() -> Vec<SampleStep> {
    let mut steps = good_steps();
    steps[2] = (
        "put_in('apple 1', 'cabinet 1')",
        "Nothing happens.",
        false,
        vec![
            sub("goto('cabinet 1')", "You arrive at cabinet 1. The cabinet 1 is closed.", true),
            sub("put('apple 1', 'cabinet 1')", "Nothing happens.", false),
        ],
        None,
    );
    steps.push(("look()", "You are facing the cabinet 1. The cabinet 1 is closed.", true, vec![], None));
    steps
}

/// The complete sample run.
pub fn sample_events() -> Vec<EventRecord> {
    let mut s = Script::default();
    s.push(Event::RunStarted {
        schema: EVENT_SCHEMA,
        run_id: "20261213-alfworld-cool".into(),
        env: "alfworld-cool".into(),
        method: "learnact".into(),
        preset: "paper".into(),
        agent_model: "scripted".into(),
        learner_model: "scripted".into(),
        samples: 2,
        iterations: 2,
        seed: 7,
        review: "each".into(),
        train: vec!["cool-1".into(), "cool-2".into()],
        test: vec!["cool-3".into(), "cool-4".into(), "cool-5".into()],
    });
    // Iteration 0: ActionCreation.
    s.push(Event::PhaseStarted { iteration: 0, phase: Phase::Create });
    s.call(ModelRole::Learner, "create actions", "Write Python functions over goto, take, put, open_receptacle, cool.", &library_v0().module_source());
    s.push(Event::CandidateAdded { iteration: 0, candidate: 0, kind: ProposalKind::Creation, library: library_v0(), by_person: None });
    s.push(Event::PhaseStarted { iteration: 0, phase: Phase::Describe });
    s.call(
        ModelRole::Learner,
        "describe put_in",
        "Describe put_in: when to use it, preconditions, effects.",
        "Carry the held object to a receptacle and put it there.",
    );
    s.push(Event::PhaseStarted { iteration: 0, phase: Phase::Solve });
    let e1 = s.episode(0, Some(0), Stage::Train, "cool-1", &failing_steps(), false);
    s.episode(0, Some(0), Stage::Train, "cool-2", &good_steps(), true);
    s.push(Event::CandidateScored { iteration: 0, candidate: 0, p_succ: 0.5, p_stepacc: 0.857, mu: 1.357 });
    s.push(Event::LibraryAdopted { iteration: 0, candidate: 0, version: 0, mu: Some(1.357), library: library_v0(), by_person: None, unscored: false });
    // Iteration 1: learn from the failed put_in.
    s.push(Event::PhaseStarted { iteration: 1, phase: Phase::Learn });
    s.push(Event::ErrorCaseSelected {
        iteration: 1,
        episode: e1,
        step: 3,
        substep: Some(1),
        function: "put_in".into(),
        info: "put('apple 1', 'cabinet 1'): Nothing happens (the cabinet is closed)".into(),
    });
    s.call(
        ModelRole::Learner,
        "action learn",
        "The function put_in failed at sub-step 2. Failed reason / Improve / Content / Test case.",
        "Failed reason: the cabinet was closed.\nImprove: Update: put_in\nContent:\n```python\n".to_string().as_str(),
    );
    s.push(Event::ReviewRequested { review: 1, request: update_request() });
    s.push(Event::ReviewDecided { review: 1, decision: ReviewDecision::Accept, reviewer: "auto".into() });
    // The incumbent is candidate A of a learning iteration; sample k is candidate k + 1.
    s.push(Event::CandidateAdded { iteration: 1, candidate: 0, kind: ProposalKind::Incumbent, library: library_v0(), by_person: None });
    s.push(Event::CandidateAdded { iteration: 1, candidate: 1, kind: ProposalKind::Update, library: library_v1(), by_person: None });
    s.push(Event::ProposalDiscarded {
        iteration: 1,
        candidate: 2,
        reason: "the reply had no Python code".into(),
        reply: "I think the agent should try harder.".into(),
    });
    s.push(Event::PhaseStarted { iteration: 1, phase: Phase::Solve });
    s.episode(1, Some(1), Stage::Train, "cool-1", &good_steps(), true);
    s.episode(1, Some(1), Stage::Train, "cool-2", &good_steps(), true);
    s.episode(1, Some(0), Stage::Train, "cool-1", &failing_steps(), false);
    s.push(Event::CandidateScored { iteration: 1, candidate: 1, p_succ: 1.0, p_stepacc: 1.0, mu: 2.0 });
    s.push(Event::CandidateScored { iteration: 1, candidate: 0, p_succ: 0.5, p_stepacc: 0.857, mu: 1.357 });
    s.push(Event::LibraryAdopted { iteration: 1, candidate: 1, version: 1, mu: Some(2.0), library: library_v1(), by_person: None, unscored: false });
    // Iteration 2: a Plan note.
    s.push(Event::PhaseStarted { iteration: 2, phase: Phase::Learn });
    s.push(Event::ReviewRequested { review: 2, request: plan_request() });
    s.push(Event::ReviewDecided { review: 2, decision: ReviewDecision::Accept, reviewer: "auto".into() });
    s.push(Event::CandidateAdded { iteration: 2, candidate: 1, kind: ProposalKind::Plan, library: library_v2(), by_person: None });
    s.push(Event::CandidateScored { iteration: 2, candidate: 1, p_succ: 1.0, p_stepacc: 1.0, mu: 2.0 });
    s.push(Event::LibraryAdopted { iteration: 2, candidate: 1, version: 2, mu: Some(2.0), library: library_v2(), by_person: None, unscored: false });
    // Test stage.
    s.push(Event::PhaseStarted { iteration: 2, phase: Phase::Test });
    s.episode(2, None, Stage::Test, "cool-3", &good_steps(), true);
    s.episode(2, None, Stage::Test, "cool-4", &failing_steps(), false);
    s.push(Event::RunFinished {
        results: Results {
            env: "alfworld-cool".into(),
            method: "learnact".into(),
            model: "scripted".into(),
            problems: vec![
                ProblemResult { problem: "cool-3".into(), success: true, progress: 1.0, steps: 3, valid_steps: 3, cost: None, cost_measure: None, repeats: 0 },
                ProblemResult { problem: "cool-4".into(), success: false, progress: 0.5, steps: 4, valid_steps: 3, cost: None, cost_measure: None, repeats: 0 },
                ProblemResult { problem: "cool-5".into(), success: true, progress: 1.0, steps: 5, valid_steps: 4, cost: None, cost_measure: None, repeats: 0 },
            ],
            success_rate: 2.0 / 3.0,
            progress_rate: 2.5 / 3.0,
            step_accuracy: 10.0 / 12.0,
            library: None,
            not_scored: vec![],
            usage: vec![],
            help: None,
        },
    });
    s.records
}

/// The run cut in iteration 1's solve phase with an episode running and the agent's reply
/// streaming in.
pub fn live_events() -> Vec<EventRecord> {
    let all = sample_events();
    let cut = all.iter().position(|r| matches!(&r.event, Event::PhaseStarted { iteration: 1, phase: Phase::Solve })).unwrap_or(all.len()) + 1;
    let mut s = Script { records: all[..cut].to_vec(), time_ms: all[cut - 1].time_ms, next_call: 100, next_episode: 100 };
    s.push(Event::EpisodeStarted {
        episode: 100,
        iteration: 1,
        candidate: Some(0),
        stage: Stage::Train,
        problem: "cool-1".into(),
        goal: "put a cool apple in the cabinet".into(),
        observation: "You are in the middle of a room. You see a countertop 1, a fridge 1 and a cabinet 1.".into(),
        max_steps: 30,
    });
    let steps = good_steps();
    let (a, o, v, subs, _) = &steps[0];
    let call = s.start_agent_call(100, "Observation: You are in the middle of a room.\n>");
    s.finish_call(call, &format!("Action: {a}"));
    s.push(Event::EpisodeStep {
        episode: 100,
        step: 1,
        reply: format!("Action: {a}"),
        action: a.to_string(),
        observation: o.to_string(),
        valid: *v,
        progress: 0.33,
        substeps: subs.clone(),
        error: None,
    });
    let call = s.start_agent_call(100, "Observation: You pick up the apple 1 from the countertop 1.\n>");
    for piece in ["Think: the apple ", "must be cooled ", "before it goes in the cabinet.\nAction: cool_with"] {
        s.push(Event::ModelToken { call, text: piece.into() });
    }
    s.records
}

/// A run with one episode of `n` steps (every 10th a learned call with sub-steps, every 97th
/// invalid), for the long-trajectory test and the frame benchmark.
pub fn long_trajectory(n: u32) -> Vec<EventRecord> {
    let mut s = Script { records: sample_events()[..1].to_vec(), ..Script::default() };
    s.push(Event::EpisodeStarted {
        episode: 1,
        iteration: 0,
        candidate: Some(0),
        stage: Stage::Train,
        problem: "long-1".into(),
        goal: "walk around the house forever".into(),
        observation: "You are in the middle of a room.".into(),
        max_steps: n,
    });
    for i in 1..=n {
        let learned = i % 10 == 0;
        s.push(Event::EpisodeStep {
            episode: 1,
            step: i,
            reply: format!("Action: goto('room {i}')"),
            action: if learned { format!("find_and_take('key {i}', ['drawer 1', 'shelf 2'])") } else { format!("goto('room {i}')") },
            observation: format!("You arrive at room {i}. On the floor you see a rug {i}, a lamp 2 and a very long list of other objects that wraps."),
            valid: i % 97 != 0,
            progress: i as f64 / n as f64,
            substeps: if learned {
                vec![sub("goto('drawer 1')", "You arrive at drawer 1.", true), sub("take('key', 'drawer 1')", "Nothing happens.", false)]
            } else {
                vec![]
            },
            error: None,
        });
    }
    s.records
}

/// Two versions of a 500-line function body, for the diff benchmark.
pub fn big_library_pair() -> (Library, Library) {
    let mut old = String::from("def long_plan(env):\n");
    let mut new = String::from("def long_plan(env):\n");
    for i in 0..500 {
        old.push_str(&format!("    obs = goto('location {i}')  # visit {i}\n"));
        if i % 7 == 0 {
            new.push_str(&format!("    obs = goto('location {}')  # revisit {i}\n", i + 1));
        } else {
            new.push_str(&format!("    obs = goto('location {i}')  # visit {i}\n"));
        }
    }
    let lib = |src: String| Library { actions: vec![action("long_plan", &src, "A long plan.", &[])], usage: String::new(), policy: vec![] };
    (lib(old), lib(new))
}

/// The sample run (A, learnact) beside an Act run on the same problems (B), as `compare` reads
/// them: differing settings, results that differ on two problems, a library against none.
pub fn comparison() -> crate::run::compare::Comparison {
    use crate::run::compare::{Comparison, RunSummary};
    let events = sample_events();
    let results_a = events
        .iter()
        .find_map(|r| match &r.event {
            Event::RunFinished { results } => Some(results.clone()),
            _ => None,
        })
        .unwrap_or_default();
    let usage = |phase: Phase, calls: u64, prompt: u64, completion: u64| PhaseUsage {
        phase,
        calls,
        prompt_tokens: prompt,
        completion_tokens: completion,
        ..PhaseUsage::default()
    };
    let results_a = Results {
        usage: vec![
            usage(Phase::Create, 4, 3_200, 900),
            usage(Phase::Describe, 6, 2_400, 600),
            usage(Phase::Solve, 48, 30_500, 700),
            usage(Phase::Learn, 4, 5_100, 1_300),
            usage(Phase::Test, 12, 9_000, 180),
        ],
        ..results_a
    };
    let results_b = Results {
        method: "act".into(),
        problems: vec![
            ProblemResult { problem: "cool-3".into(), success: true, progress: 1.0, steps: 6, valid_steps: 5, cost: None, cost_measure: None, repeats: 0 },
            ProblemResult { problem: "cool-4".into(), success: false, progress: 0.5, steps: 30, valid_steps: 21, cost: None, cost_measure: None, repeats: 0 },
            ProblemResult { problem: "cool-5".into(), success: false, progress: 0.5, steps: 30, valid_steps: 18, cost: None, cost_measure: None, repeats: 0 },
        ],
        success_rate: 1.0 / 3.0,
        progress_rate: 2.0 / 3.0,
        step_accuracy: 44.0 / 66.0,
        usage: vec![usage(Phase::Test, 66, 41_000, 990)],
        ..results_a.clone()
    };
    let settings = |method: &str, samples: &str| -> std::collections::BTreeMap<String, String> {
        [
            ("env", "alfworld-cool"),
            ("method", method),
            ("samples", samples),
            ("iterations", "2"),
            ("agent.model", "scripted"),
            ("test", "cool-3, cool-4, cool-5"),
        ]
        .into_iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
    };
    let summary = |dir: &str, letter: &str, method: &str, samples: &str, results: Results, library: Library, records: &[EventRecord]| RunSummary {
        dir: std::path::PathBuf::from(format!("runs/{dir}")),
        letter: letter.into(),
        env: "alfworld-cool".into(),
        method: method.into(),
        agent_model: "scripted".into(),
        learner_model: "scripted".into(),
        settings: settings(method, samples),
        test: results.problems.iter().map(|p| p.problem.clone()).collect(),
        results: Some(results),
        curve: crate::run::curve::learning_curve(records),
        library,
        failed: false,
        reviews: Default::default(),
    };
    Comparison::of(vec![
        summary("20261213-101500-alfworld-cool-learnact", "A", "learnact", "4", results_a, library_v2(), &events),
        summary("20261213-103000-alfworld-cool-act", "B", "act", "1", results_b, Library::default(), &[]),
    ])
}
