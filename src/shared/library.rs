//! The learned action library: the functions the learner wrote, with their descriptions and
//! notes, as the agent's prompt shows them, the engine scores them and the run log stores them.

use serde::{Deserialize, Serialize};

/// One learned action as the agent sees it.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct LearnedAction {
    pub name: String,
    /// The function's Python source.
    pub source: String,
    /// When to use it, preconditions, effects, inputs and outputs.
    pub description: String,
    /// Notes written by Plan improvements, oldest first.
    #[serde(default)]
    pub notes: Vec<String>,
}

/// A set of learned actions plus what the agent prompt says about them.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Library {
    pub actions: Vec<LearnedAction>,
    /// One usage example (a short trajectory) that calls the functions.
    #[serde(default)]
    pub usage: String,
    /// A verbal policy (Reflexion baselines) shown to the agent before the examples.
    #[serde(default)]
    pub policy: Vec<String>,
}

impl Library {
    pub fn get(&self, name: &str) -> Option<&LearnedAction> {
        self.actions.iter().find(|a| a.name == name)
    }

    /// All function sources, in order, as one Python module.
    pub fn module_source(&self) -> String {
        let mut out = String::new();
        for action in &self.actions {
            if !out.is_empty() {
                out.push_str("\n\n");
            }
            out.push_str(action.source.trim_end());
            out.push('\n');
        }
        out
    }
}
