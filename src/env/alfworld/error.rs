//! Why a game could not be loaded. Its own file, at the bottom of the folder, so that the
//! reader, the loaders and the goal compiler report errors without importing the folder's face.

/// Why a game could not be loaded. Each renders as one sentence.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum AlfworldError {
    #[error("cannot read {path}: {error}")]
    Read { path: String, error: String },
    #[error("{0} is not an ALFWorld game: expected game.tw-pddl, or initial_state.pddl with traj_data.json")]
    NotAGame(String),
    #[error("malformed game file: {0}")]
    Json(String),
    #[error("malformed PDDL problem: {0}")]
    Pddl(String),
    #[error("the initial fact ({fact}) names '{name}', which the problem does not declare")]
    UnknownObject { name: String, fact: String },
    #[error("the initial fact ({0}) does not fit the ALFRED domain")]
    BadFact(String),
    #[error("unsupported task type '{0}'; supported: pick_and_place_simple, look_at_obj_in_light, pick_clean_then_place_in_recep, pick_heat_then_place_in_recep, pick_cool_then_place_in_recep, pick_two_obj_and_place")]
    UnsupportedTask(String),
    #[error("{0} does not say what the task is (no 'Your task is to:' sentence or '; task:' line)")]
    NoTask(String),
    #[error("unknown ALFWorld scene '{0}': give a shipped scene name such as heat-07, its number, or a path to a game")]
    UnknownScene(String),
}
