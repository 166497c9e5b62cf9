//! The home screen's form: which environment, method, models and settings the next run uses.
//! Pure state; the launcher is called by the runtime when the form says "start".

use super::text_input::TextInput;
use super::{HomeOptions, RunChoice};

/// The form's rows, top to bottom.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Field {
    Env,
    Method,
    AgentModel,
    LearnerModel,
    Samples,
    Iterations,
    Review,
    Seed,
    Start,
}

pub const FIELDS: [Field; 9] =
    [Field::Env, Field::Method, Field::AgentModel, Field::LearnerModel, Field::Samples, Field::Iterations, Field::Review, Field::Seed, Field::Start];

pub const REVIEW_MODES: [&str; 3] = ["auto", "each", "best"];

impl Field {
    pub fn label(self) -> &'static str {
        match self {
            Field::Env => "Environment",
            Field::Method => "Method",
            Field::AgentModel => "Agent model",
            Field::LearnerModel => "Learner model",
            Field::Samples => "Samples (K)",
            Field::Iterations => "Iterations",
            Field::Review => "Review",
            Field::Seed => "Seed",
            Field::Start => "",
        }
    }
    /// Fields typed as text (the others cycle with ←/→).
    pub fn is_text(self) -> bool {
        matches!(self, Field::AgentModel | Field::LearnerModel | Field::Seed)
    }
}

pub struct HomeState {
    pub options: HomeOptions,
    pub choice: RunChoice,
    pub field: usize,
    pub editing: Option<TextInput>,
    /// The launcher's error, shown under the form.
    pub error: Option<String>,
}

fn cycle<T: PartialEq + Clone>(list: &[T], current: &T, delta: i32) -> Option<T> {
    if list.is_empty() {
        return None;
    }
    let i = list.iter().position(|x| x == current).map(|i| i as i32).unwrap_or(-1);
    let n = list.len() as i32;
    Some(list[((i + delta).rem_euclid(n)) as usize].clone())
}

impl HomeState {
    pub fn new(options: HomeOptions) -> HomeState {
        let choice = options.default.clone();
        HomeState { options, choice, field: 0, editing: None, error: None }
    }

    pub fn current(&self) -> Field {
        FIELDS[self.field]
    }

    pub fn move_by(&mut self, delta: i32) {
        self.field = (self.field as i32 + delta).rem_euclid(FIELDS.len() as i32) as usize;
    }

    /// ←/→ on the current field.
    pub fn adjust(&mut self, delta: i32) {
        let field = self.current();
        let c = &mut self.choice;
        match field {
            Field::Env => {
                let names: Vec<String> = self.options.envs.iter().map(|(n, _)| n.clone()).collect();
                if let Some(v) = cycle(&names, &c.env, delta) {
                    c.env = v;
                }
            }
            Field::Method => {
                if let Some(v) = cycle(&self.options.methods, &c.method, delta) {
                    c.method = v;
                }
            }
            Field::AgentModel => {
                if let Some(v) = cycle(&self.options.models, &c.agent_model, delta) {
                    c.agent_model = v;
                }
            }
            Field::LearnerModel => {
                if let Some(v) = cycle(&self.options.models, &c.learner_model, delta) {
                    c.learner_model = v;
                }
            }
            Field::Samples => c.samples = (c.samples as i64 + delta as i64).clamp(1, 64) as u32,
            Field::Iterations => c.iterations = (c.iterations as i64 + delta as i64).clamp(0, 50) as u32,
            Field::Review => {
                let modes: Vec<String> = REVIEW_MODES.iter().map(|s| s.to_string()).collect();
                if let Some(v) = cycle(&modes, &c.review, delta) {
                    c.review = v;
                }
            }
            Field::Seed => c.seed = (c.seed as i64 + delta as i64).max(0) as u64,
            Field::Start => {}
        }
    }

    pub fn value(&self, f: Field) -> String {
        let c = &self.choice;
        match f {
            Field::Env => c.env.clone(),
            Field::Method => c.method.clone(),
            Field::AgentModel => c.agent_model.clone(),
            Field::LearnerModel => c.learner_model.clone(),
            Field::Samples => c.samples.to_string(),
            Field::Iterations => c.iterations.to_string(),
            Field::Review => c.review.clone(),
            Field::Seed => c.seed.to_string(),
            Field::Start => String::new(),
        }
    }

    pub fn begin_edit(&mut self) {
        if self.current().is_text() {
            self.editing = Some(TextInput::new(&self.value(self.current())));
        }
    }

    /// Store a typed value; a bad number is an error line, not a crash.
    pub fn commit_edit(&mut self) {
        let Some(input) = self.editing.take() else { return };
        let text = input.text.trim().to_string();
        match self.current() {
            Field::AgentModel if !text.is_empty() => self.choice.agent_model = text,
            Field::LearnerModel if !text.is_empty() => self.choice.learner_model = text,
            Field::Seed => match text.parse() {
                Ok(s) => self.choice.seed = s,
                Err(_) => self.error = Some(format!("`{text}` is not a seed (a whole number)")),
            },
            _ => {}
        }
    }

    pub fn env_summary(&self) -> Option<&str> {
        self.options.envs.iter().find(|(n, _)| *n == self.choice.env).map(|(_, s)| s.as_str())
    }
}
