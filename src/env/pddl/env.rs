//! A PDDL problem as an [`Environment`]: parses action lines, checks preconditions, applies
//! effects and words the outcome in the chosen dialect. In the `learnact` dialect this follows
//! the original text environment exactly, free-text commands included.

use std::sync::Arc;

use rustc_hash::FxHashMap;

use super::clean_calls::{clean_line, clean_resolve, clean_unknown, not_possible};
use super::learnact_commands::{applicable_without_repeats, learnact_line, valid_action_list, wrapper_command, ParsedCommand};
use super::live_text::LiveText;
use super::task::{ActionId, ObjId, State};
use super::text::LEARNACT;
pub use super::world::PddlWorld;
use crate::env::{ActionSpec, Call, CostMeasure, Dialect, Environment, QueryError, QuerySpec, Reset, StepResult, Value};

/// One episode on a PDDL problem.
#[derive(Debug, Clone)]
pub struct PddlEnv {
    world: Arc<PddlWorld>,
    state: State,
    /// The observation a valid step shows for `state`, kept up to date as facts change.
    live: LiveText,
    observation: String,
    progress: f64,
    done: bool,
    steps: usize,
    /// The total cost of the actions taken, as planners count it (their number unless the
    /// problem's metric minimises total-cost).
    cost: u64,
    /// `learnact` dialect: what each command text parses to, and which command text each call
    /// line becomes. Parsing depends only on the text; agents repeat commands a lot.
    commands: FxHashMap<String, Arc<ParsedCommand>>,
    call_lines: FxHashMap<String, Option<String>>,
    /// `clean` dialect: what each action line resolves to.
    clean_lines: FxHashMap<String, Result<(usize, Vec<ObjId>), String>>,
}

const CACHE_LIMIT: usize = 4096;
/// Lines longer than this are parsed every time rather than cached.
const CACHE_MAX_LINE: usize = 512;

enum Outcome {
    /// The next state and the cost of the action that led there.
    Changed(State, u64),
    /// An applicable action that changed no fact (a conditional effect that did not fire, an
    /// action whose only effect is a cost): valid in the clean dialect, as planners and VAL take
    /// it. The call as written and the action's cost.
    Unchanged(String, u64),
    Invalid(String),
}

impl PddlEnv {
    pub fn new(world: Arc<PddlWorld>) -> PddlEnv {
        let state = world.task.init.clone();
        let observation = world.initial_observation.clone();
        let live = world.initial_live.clone();
        let mut env = PddlEnv {
            world,
            state,
            live,
            observation,
            progress: 0.0,
            done: false,
            steps: 0,
            cost: 0,
            commands: FxHashMap::default(),
            call_lines: FxHashMap::default(),
            clean_lines: FxHashMap::default(),
        };
        env.progress = env.initial_progress();
        env
    }

    pub fn world(&self) -> &Arc<PddlWorld> {
        &self.world
    }

    pub fn state(&self) -> &State {
        &self.state
    }

    /// Progress before any action: the original environment starts from 0 even when some goal
    /// conditions already hold; our dialect counts them.
    fn initial_progress(&self) -> f64 {
        match self.world.dialect {
            Dialect::Learnact => 0.0,
            Dialect::Clean => self.goal_share(),
        }
    }

    fn goal_share(&self) -> f64 {
        let task = &self.world.task;
        if task.goal_size() == 0 {
            return 1.0;
        }
        task.goal_satisfied_count(&self.state) as f64 / task.goal_size() as f64
    }

    fn finish(&mut self, outcome: Outcome) -> StepResult {
        self.steps += 1;
        let valid = match outcome {
            Outcome::Changed(next, cost) => {
                let changed = self.state.changed_atoms(&next);
                self.state = next;
                self.cost += cost;
                self.live.update(&self.world.layout, &self.world.text, &changed, &self.state);
                self.progress = self.progress.max(self.goal_share());
                self.done = self.world.task.is_goal(&self.state);
                // The previous observation's buffer is reused: on a large state it is tens of KB.
                let obs = &mut self.observation;
                obs.clear();
                obs.push_str(self.live.as_str());
                if self.done {
                    match self.world.dialect {
                        Dialect::Learnact => obs.push_str(&LEARNACT.goal_suffix),
                        Dialect::Clean => {
                            if !obs.is_empty() {
                                obs.push(' ');
                            }
                            obs.push_str("The goal is satisfied.");
                        }
                    }
                }
                true
            }
            Outcome::Unchanged(call, cost) => {
                self.cost += cost;
                let state = self.live.as_str();
                self.observation = if state.is_empty() { format!("{call} changed nothing.") } else { format!("{call} changed nothing. {state}") };
                if self.done {
                    self.observation.push_str(" The goal is satisfied.");
                }
                true
            }
            Outcome::Invalid(message) => {
                self.observation = message;
                false
            }
        };
        StepResult { observation: self.observation.clone(), valid, done: self.done, progress: self.progress }
    }

    /// Applies a ground action if its preconditions hold: the next state (which may be the same
    /// state) and the action's cost.
    fn try_apply(&self, action: Option<ActionId>) -> Option<(State, u64)> {
        let a = &self.world.task.actions[action? as usize];
        if !a.applicable(&self.state) {
            return None;
        }
        Some((self.world.task.successor(a, &self.state), a.cost))
    }

    // ---- the `learnact` dialect -------------------------------------------------------------

    /// What the original environment's `step(text)` does with a parsed command: the action is
    /// the first token naming an action with an applicable grounding (without repeated
    /// objects), its arguments the object names in the text.
    fn learnact_outcome(&self, parsed: &ParsedCommand) -> Outcome {
        let task = &self.world.task;
        // When the grounding the command itself names is applicable, that proves its action
        // has one without scanning all groundings.
        let chosen = parsed.candidates.iter().find(|(s, objects)| {
            let named_ok = task.action_id(*s, objects).is_some_and(|id| {
                let a = &task.actions[id as usize];
                !a.has_repeated_args() && a.applicable(&self.state)
            });
            named_ok || applicable_without_repeats(task, &self.state, *s).next().is_some()
        });
        let Some((schema, objects)) = chosen else {
            return Outcome::Invalid(LEARNACT.parse_failure.clone());
        };
        if objects.len() < task.domain.actions[*schema].params.len() {
            return Outcome::Invalid(LEARNACT.parse_failure.clone());
        }
        // The original refuses an applicable action that changes nothing.
        match self.try_apply(task.action_id(*schema, objects)) {
            Some((next, cost)) if next != self.state => Outcome::Changed(next, cost),
            _ => Outcome::Invalid(LEARNACT.no_effect.clone()),
        }
    }

    fn learnact_step_text(&mut self, text: &str) -> StepResult {
        let parsed = match self.commands.get(text) {
            Some(p) => p.clone(),
            None => {
                let p = Arc::new(ParsedCommand::parse(&self.world.task, text));
                if text.len() <= CACHE_MAX_LINE {
                    if self.commands.len() >= CACHE_LIMIT {
                        self.commands.clear();
                    }
                    self.commands.insert(text.to_string(), p.clone());
                }
                p
            }
        };
        if parsed.check {
            let observation = valid_action_list(&self.world, &self.state);
            return self.informational(observation);
        }
        if parsed.look_around {
            let observation = self.world.text.render_unsorted(&self.state);
            return self.informational(observation);
        }
        let outcome = self.learnact_outcome(&parsed);
        self.finish(outcome)
    }

    /// A step that answers without changing the state and counts as valid.
    fn informational(&mut self, observation: String) -> StepResult {
        self.steps += 1;
        self.observation = observation;
        StepResult { observation: self.observation.clone(), valid: true, done: self.done, progress: self.progress }
    }

    /// A basic-action call through the original Python wrapper: its text template, then `step`.
    fn learnact_command(&mut self, command: Option<&str>) -> StepResult {
        match command {
            Some(c) => self.learnact_step_text(c),
            None => self.finish(Outcome::Invalid(LEARNACT.python_error.clone())),
        }
    }

    // ---- the `clean` dialect ----------------------------------------------------------------

    /// Checks a call's arguments against the action's parameters: the objects, or the reason
    /// Takes a resolved action (one that changes nothing is taken too, as planners take it), or
    /// says which precondition fails.
    fn clean_apply(&self, schema: usize, objects: &[ObjId]) -> Outcome {
        let world = &self.world;
        let task = &world.task;
        let call = || {
            let args: Vec<Value> = objects.iter().map(|&o| Value::Str(task.objects[o as usize].clone())).collect();
            Call { name: world.spec.actions[schema].python.clone(), args, kwargs: vec![] }
        };
        if let Some((next, cost)) = self.try_apply(task.action_id(schema, objects)) {
            return if next == self.state { Outcome::Unchanged(call().to_string(), cost) } else { Outcome::Changed(next, cost) };
        }
        Outcome::Invalid(not_possible(world, &self.state, schema, objects, &call()))
    }
}

impl Environment for PddlEnv {
    fn reset(&mut self) -> Reset {
        self.state = self.world.task.init.clone();
        self.live = self.world.initial_live.clone();
        self.observation = self.world.initial_observation.clone();
        self.done = false;
        self.steps = 0;
        self.cost = 0;
        self.progress = self.initial_progress();
        Reset { observation: self.observation.clone(), goal: self.world.text.goal.clone() }
    }

    fn step(&mut self, action: &str) -> StepResult {
        if self.world.dialect == Dialect::Learnact {
            let command = match self.call_lines.get(action) {
                Some(c) => c.clone(),
                None => match learnact_line(&self.world, action) {
                    Some(c) => {
                        if action.len() <= CACHE_MAX_LINE {
                            if self.call_lines.len() >= CACHE_LIMIT {
                                self.call_lines.clear();
                            }
                            self.call_lines.insert(action.to_string(), c.clone());
                        }
                        c
                    }
                    None => return self.learnact_step_text(action),
                },
            };
            return self.learnact_command(command.as_deref());
        }
        if action.len() > CACHE_MAX_LINE {
            let outcome = match clean_line(&self.world, action) {
                Ok((schema, objects)) => self.clean_apply(schema, &objects),
                Err(message) => Outcome::Invalid(message),
            };
            return self.finish(outcome);
        }
        if !self.clean_lines.contains_key(action) {
            let resolved = clean_line(&self.world, action);
            if self.clean_lines.len() >= CACHE_LIMIT {
                self.clean_lines.clear();
            }
            self.clean_lines.insert(action.to_string(), resolved);
        }
        let outcome = match &self.clean_lines[action] {
            Ok((schema, objects)) => self.clean_apply(*schema, objects),
            Err(message) => Outcome::Invalid(message.clone()),
        };
        self.finish(outcome)
    }

    fn step_call(&mut self, call: &Call) -> StepResult {
        let schema = self.world.spec.schema_of_python(&call.name);
        match (self.world.dialect, schema) {
            (Dialect::Learnact, Some(s)) => {
                let command = wrapper_command(&self.world, s, call);
                self.learnact_command(command.as_deref())
            }
            (Dialect::Learnact, None) => self.finish(Outcome::Invalid(LEARNACT.python_error.clone())),
            (Dialect::Clean, Some(s)) => {
                let outcome = match clean_resolve(&self.world, s, call) {
                    Ok(objects) => self.clean_apply(s, &objects),
                    Err(message) => Outcome::Invalid(message),
                };
                self.finish(outcome)
            }
            (Dialect::Clean, None) => {
                let message = clean_unknown(&self.world, &call.name);
                self.finish(Outcome::Invalid(message))
            }
        }
    }

    fn basic_actions(&self) -> &[ActionSpec] {
        &self.world.actions
    }

    fn success(&self) -> bool {
        self.world.task.is_goal(&self.state)
    }

    fn valid_actions(&self) -> Vec<String> {
        let task = &self.world.task;
        let mut out = Vec::new();
        for schema in 0..task.domain.actions.len() {
            // Every grounding, repeated objects included: `buy('truck1', 'goods1', 'market1',
            // 'level0', 'level1', 'level0', 'level1')` is as valid as any other.
            let mut ids: Vec<ActionId> = task.actions_of_schema[schema].iter().copied().filter(|&id| self.try_apply(Some(id)).is_some()).collect();
            ids.sort_by(|&a, &b| task.actions[a as usize].args.cmp(&task.actions[b as usize].args));
            out.extend(ids.into_iter().map(|id| self.world.call_text(id)));
        }
        if self.world.dialect == Dialect::Learnact {
            // The original's parser takes some applicable calls for others (it picks the first
            // action word with a grounding free of repeats); list only what a step accepts.
            let mut scratch = PddlEnv::new(self.world.clone());
            out.retain(|call| {
                scratch.state = self.state.clone();
                scratch.live = self.live.clone();
                scratch.step(call).valid
            });
        }
        out
    }

    fn observation(&self) -> &str {
        &self.observation
    }

    fn goal(&self) -> &str {
        &self.world.text.goal
    }

    fn steps(&self) -> usize {
        self.steps
    }

    fn state_text(&self) -> String {
        self.world.text.render(&self.state)
    }

    fn whole_state(&self) -> Option<String> {
        // Static facts never change, so the text (which may hide them) tells states apart.
        Some(self.state_text())
    }

    fn goal_left(&self) -> Option<Vec<String>> {
        if self.world.dialect != Dialect::Clean {
            return None;
        }
        Some(self.world.text.goal_left(&self.world.task, &self.world.spec, &self.state))
    }

    fn progress(&self) -> f64 {
        self.progress
    }

    fn plan_step_line(&self, step: &str) -> Option<String> {
        // Planners write names in any case; the task holds them lower-cased.
        let inner = step.trim().strip_prefix('(')?.strip_suffix(')')?.to_lowercase();
        let mut words = inner.split_whitespace();
        let name = words.next()?;
        let schema = self.world.task.domain.actions.iter().position(|a| a.name == name);
        // An unknown action keeps its name, so the step says it is unknown.
        let python = schema.map_or_else(|| name.to_string(), |s| self.world.spec.actions[s].python.clone());
        let args = words.map(|w| Value::Str(w.to_string())).collect();
        Some(Call { name: python, args, kwargs: vec![] }.to_string())
    }

    fn queries(&self) -> &[QuerySpec] {
        &self.world.queries.specs
    }

    fn query(&self, name: &str, args: &[Value]) -> Result<Value, QueryError> {
        self.world.queries.answer(&self.world.task, &self.state, name, args)
    }

    fn plan_cost(&self) -> Option<u64> {
        self.plan_cost_measure().map(|_| self.cost)
    }

    fn plan_cost_measure(&self) -> Option<CostMeasure> {
        let task = &self.world.task;
        if task.problem.metric {
            Some(CostMeasure::TotalCost)
        } else {
            task.domain.has_costs.then_some(CostMeasure::Actions)
        }
    }
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::*;
    use crate::env::pddl::{load_world, parse_domain, PddlSpec, Source};

    /// Actions whose arguments may repeat an object, one whose repeated grounding changes
    /// nothing, and one without parameters.
    const DOMAIN: &str = "(define (domain repeats) (:requirements :strips :typing) (:types a b)
      (:predicates (p ?x - a) (q ?x ?y - a) (r ?x - a ?y - b) (s))
      (:action swap :parameters (?x ?y - a) :precondition (and (q ?x ?y)) :effect (and (not (q ?x ?y)) (q ?y ?x)))
      (:action mark :parameters (?x - a ?y - b) :precondition (and (p ?x) (r ?x ?y)) :effect (and (not (p ?x)) (s)))
      (:action link :parameters (?x ?y ?z - a) :precondition (and (p ?x) (p ?y)) :effect (and (q ?x ?z)))
      (:action rest :parameters () :precondition (and (s)) :effect (and (not (s)))))";

    const A: [&str; 3] = ["a1", "a2", "a3"];
    const B: [&str; 2] = ["b1", "b2"];

    /// Every atom of the domain over the objects above, as PDDL.
    fn all_atoms() -> Vec<String> {
        let mut out: Vec<String> = A.iter().map(|x| format!("(p {x})")).collect();
        out.extend(A.iter().flat_map(|x| A.iter().map(move |y| format!("(q {x} {y})"))));
        out.extend(A.iter().flat_map(|x| B.iter().map(move |y| format!("(r {x} {y})"))));
        out.push("(s)".into());
        out
    }

    fn world(init: &[String], dialect: Dialect) -> Arc<PddlWorld> {
        let problem = format!("(define (problem r) (:domain repeats) (:objects a1 a2 a3 - a b1 b2 - b) (:init {}) (:goal (and (s))))", init.join(" "));
        let domain = parse_domain(&Source { name: "repeats", text: DOMAIN }).unwrap();
        load_world(domain, &Source { name: "r", text: &problem }, |d| Ok(PddlSpec::derive(d)), dialect).unwrap()
    }

    /// Every call a person could type, each tried from the initial state.
    fn brute_force(world: &Arc<PddlWorld>) -> Vec<String> {
        let quoted = |xs: &[&str]| xs.iter().map(|x| format!("'{x}'")).collect::<Vec<_>>().join(", ");
        let mut calls = Vec::new();
        for x in A {
            for y in A {
                calls.push(format!("swap({})", quoted(&[x, y])));
                for z in A {
                    calls.push(format!("link({})", quoted(&[x, y, z])));
                }
            }
            for y in B {
                calls.push(format!("mark({})", quoted(&[x, y])));
            }
        }
        calls.push("rest()".into());
        let mut env = PddlEnv::new(world.clone());
        calls.retain(|call| {
            env.reset();
            env.step(call).valid
        });
        calls.sort();
        calls
    }

    #[test]
    fn valid_actions_include_calls_that_repeat_an_object() {
        let world = world(&["(p a1)".into()], Dialect::Clean);
        let env = PddlEnv::new(world);
        assert_eq!(env.valid_actions(), ["link('a1', 'a1', 'a1')", "link('a1', 'a1', 'a2')", "link('a1', 'a1', 'a3')"]);
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]

        #[test]
        fn valid_actions_are_exactly_the_calls_a_step_accepts(chosen in proptest::collection::vec(any::<bool>(), 19), learnact in any::<bool>()) {
            let init: Vec<String> = all_atoms().into_iter().zip(chosen).filter(|(_, keep)| *keep).map(|(a, _)| a).collect();
            let world = world(&init, if learnact { Dialect::Learnact } else { Dialect::Clean });
            let mut listed = PddlEnv::new(world.clone()).valid_actions();
            listed.sort();
            prop_assert_eq!(listed, brute_force(&world));
        }

    }
}
