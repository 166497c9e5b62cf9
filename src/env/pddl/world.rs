//! The part of a PDDL environment that does not change during an episode: the task, its wording and queries.

use super::live_text::{LiveLayout, LiveText};
use super::queries::Queries;
use super::spec::PddlSpec;
use super::task::{ActionId, Task};
use super::text::StateText;
use crate::env::{ActionSpec, Call, Dialect, Value};

/// Everything about a problem that does not change during an episode; shared between episodes.
#[derive(Debug)]
pub struct PddlWorld {
    pub task: Task,
    pub spec: PddlSpec,
    pub dialect: Dialect,
    pub text: StateText,
    pub actions: Vec<ActionSpec>,
    pub initial_observation: String,
    /// Where each fact's sentence goes in an observation after a step, and that observation
    /// for the initial state: a step edits it rather than writing it again.
    pub layout: LiveLayout,
    pub initial_live: LiveText,
    /// The read-only state queries learned code may call.
    pub queries: Queries,
}

impl PddlWorld {
    pub fn new(task: Task, spec: PddlSpec, dialect: Dialect) -> PddlWorld {
        let text = StateText::new(&task, &spec, dialect);
        let actions = spec.action_specs(&task.domain);
        let initial_observation = text.render(&task.init);
        let layout = LiveLayout::new(&text, task.atoms.len());
        let initial_live = LiveText::new(&layout, &text, &task.init);
        let queries = Queries::new(&task, &spec);
        PddlWorld { task, spec, dialect, text, actions, initial_observation, layout, initial_live, queries }
    }

    /// `Stack('b1', 'b2')` for a ground action.
    pub fn call_text(&self, action: ActionId) -> String {
        let a = &self.task.actions[action as usize];
        let args: Vec<Value> = a.args.iter().map(|&o| Value::Str(self.task.objects[o as usize].clone())).collect();
        Call { name: self.spec.actions[a.schema].python.clone(), args, kwargs: vec![] }.to_string()
    }
}
