//! ALFWorld's household text game, reimplemented natively: the same sentences, lists, admissible
//! commands and success test as ALFWorld's TextWorld engine (alfworld 0.3.5 and 0.4.2 grammars),
//! plus the LearnAct harness dialect on top of 0.3.5.
//!
//! * [`entities`] holds what a game is made of (kinds, receptacles, objects, static facts);
//! * [`rules`] holds the state and the ALFRED domain's preconditions and effects, over the entities;
//! * [`game`] loads games (real ALFWorld files or our scenes) and names entities like ALFWorld;
//! * [`text`] writes the engine's sentences; [`goal`] evaluates the PDDL goal;
//! * [`scenes`] generates our own seeded scenes, shipped in `envs/alfworld/scenes`;
//! * [`solver`] is the oracle that proves a scene solvable;
//! * [`grammar`] and [`error`] are the leaves every other file uses; [`pddl`] reads the problem
//!   files with the crate's one s-expression reader.
//!
//! The files import one another one way (entities ← rules ← goal ← game ← text, solver ←
//! scenes ← this file); `tests/all/layers.rs` checks that no circle comes back.
//!
//! The environment's `step` accepts raw ALFWorld commands (`take apple 1 from countertop 1`) and
//! the basic actions as Python calls (`take('apple 1', 'countertop 1')`).

pub mod entities;
pub mod error;
pub mod game;
pub mod goal;
pub mod grammar;
pub mod pddl;
pub mod rules;
pub mod scenes;
pub mod solver;
pub mod text;

use std::sync::{Arc, LazyLock};

pub use entities::{Entities, Kind};
pub use error::AlfworldError;
pub use game::{build_game, load_game_path, load_game_text, Game, GameSource, TaskType};
pub use grammar::Grammar;
pub use rules::{Act, State};
pub use scenes::{builtin_scene, builtin_scenes, BuiltinScene};

use super::catalog::EnvConfig;
use super::{ActionSpec, Call, Environment, ParamSpec, Reset, StepResult, Value};

/// ALFWorld's per-episode step limit (`max_nb_steps_per_episode` in its configs).
pub const STEP_LIMIT: usize = 50;

/// The message LearnAct's ALFWorld wrapper puts in place of "Nothing happens.".
pub const LEARNACT_INVALID: &str = "The action is not valid and therefore takes no effect. Please remember to satisfy the restriction of actions.";
/// The LearnAct wrapper's prefix for `check valid actions`.
pub const LEARNACT_VALID_PREFIX: &str = "Choose an action from these valid actions: ";

/// LearnAct's `_process_ob`: drops the 0.3.5 "You arrive at loc N. " and rewords "Nothing happens.".
pub fn learnact_process(observation: &str) -> String {
    if observation.contains("Nothing happens") {
        return LEARNACT_INVALID.to_string();
    }
    match observation.strip_prefix("You arrive at loc ").and_then(|rest| rest.find(". ").map(|i| &rest[i + 2..])) {
        Some(rest) => rest.to_string(),
        None => observation.to_string(),
    }
}

/// `envs/alfworld/env.toml`: the prompt texts and the basic actions, in the layout of every
/// shipped environment.
#[allow(clippy::expect_used, reason = "an embedded file, read by the catalog tests")]
pub static ENV_TEXT: LazyLock<EnvConfig> =
    LazyLock::new(|| toml::from_str(include_str!("../../../envs/alfworld/env.toml")).expect("envs/alfworld/env.toml is valid"));

static ACTION_SPECS: LazyLock<Vec<ActionSpec>> = LazyLock::new(|| {
    ENV_TEXT
        .actions
        .iter()
        .map(|a| ActionSpec {
            name: a.name.clone(),
            params: a.params.iter().map(|p| ParamSpec { name: p.clone(), kind: param_kind(p).to_string(), default: None }).collect(),
            doc: a.doc.clone(),
        })
        .collect()
});

fn param_kind(param: &str) -> &'static str {
    match param {
        "recep" => "receptacle",
        "obj_or_recep" => "object or receptacle",
        _ => "object",
    }
}

/// Python's `str.strip()` (which also counts U+001C..U+001F as white space).
pub fn python_strip(s: &str) -> &str {
    s.trim_matches(|c: char| c.is_whitespace() || ('\u{1c}'..='\u{1f}').contains(&c))
}

/// `--dialect` names for the household game: `alfworld-0.3.5` (the default), `alfworld-0.4.2`,
/// and `learnact` (the LearnAct harness on top of 0.3.5). Returns the grammar and the harness flag.
pub fn parse_dialect(name: &str) -> Option<(Grammar, bool)> {
    match name {
        "alfworld-0.3.5" | "alfworld" | "0.3.5" => Some((Grammar::V035, false)),
        "alfworld-0.4.2" | "0.4.2" => Some((Grammar::V042, false)),
        "learnact" => Some((Grammar::V035, true)),
        _ => None,
    }
}

/// Opens a game for `play`: a shipped scene by name (`heat-07`) or 1-based position, or a path
/// to real ALFWorld data (`game.tw-pddl`, or a folder with `initial_state.pddl` +
/// `traj_data.json`) or to a scene file. `None` opens the first shipped scene.
pub fn open_game(problem: Option<&str>) -> Result<Arc<Game>, AlfworldError> {
    let scenes = builtin_scenes();
    let Some(p) = problem else {
        return scenes.first().ok_or_else(|| AlfworldError::UnknownScene(String::new()))?.load();
    };
    if let Some(s) = builtin_scene(p) {
        return s.load();
    }
    if let Some(s) = p.parse::<usize>().ok().and_then(|i| scenes.get(i.checked_sub(1)?)) {
        return s.load();
    }
    let path = std::path::Path::new(p);
    if path.exists() || p.contains('/') || p.ends_with(".tw-pddl") || p.ends_with(".pddl") {
        return load_game_path(path);
    }
    Err(AlfworldError::UnknownScene(p.to_string()))
}

/// An episode of one game.
pub struct AlfworldEnv {
    game: Arc<Game>,
    grammar: Grammar,
    harness: bool,
    state: State,
    won: bool,
    /// Whether the goal held at some point of the episode (progress is its running maximum).
    ever_won: bool,
    steps: usize,
    observation: String,
    /// The harness's stored last go-to/open observation, which its `look` returns.
    harness_look: String,
    /// Reused buffer for admissible ranks.
    ranks: Vec<u32>,
    step_limit: Option<usize>,
    /// Whether `step` turns basic-action calls (`goto('fridge 1')`) into commands. The real
    /// engine answers such a line with "Nothing happens."; switch this off for byte-exact replay
    /// of arbitrary input.
    accept_calls: bool,
}

impl AlfworldEnv {
    /// `harness`: the LearnAct harness dialect (on top of `grammar`, which LearnAct ran at 0.3.5).
    pub fn new(game: Arc<Game>, grammar: Grammar, harness: bool) -> AlfworldEnv {
        let state = game.initial.clone();
        let mut env = AlfworldEnv {
            game,
            grammar,
            harness,
            state,
            won: false,
            ever_won: false,
            steps: 0,
            observation: String::new(),
            harness_look: String::new(),
            ranks: Vec::with_capacity(64),
            step_limit: None,
            accept_calls: true,
        };
        env.reset();
        env
    }

    /// Makes `done` also true once `limit` steps are taken (ALFWorld's gym wrapper uses 50); by
    /// default there is no limit and `done` means won, as with TextWorld's bare engine.
    pub fn with_step_limit(mut self, limit: Option<usize>) -> AlfworldEnv {
        self.step_limit = limit;
        self
    }

    /// Whether `step` turns basic-action calls (`goto('fridge 1')`) into commands (default `true`);
    /// `false` treats every line as a raw command, as the real engine does (it answers a call with
    /// "Nothing happens.").
    pub fn with_calls(mut self, accept: bool) -> AlfworldEnv {
        self.accept_calls = accept;
        self
    }

    pub fn game(&self) -> &Arc<Game> {
        &self.game
    }

    pub fn grammar(&self) -> Grammar {
        self.grammar
    }

    pub fn state(&self) -> &State {
        &self.state
    }

    pub fn won(&self) -> bool {
        self.won
    }

    /// The first line of `play --json --admissible`: `observation`, `goal`, `admissible`.
    pub fn json_reset(&mut self) -> serde_json::Value {
        let r = self.reset();
        serde_json::json!({"observation": r.observation, "goal": r.goal, "admissible": self.admissible_commands()})
    }

    /// A later line of `play --json --admissible`: `observation`, `admissible`, `valid`, `done`.
    pub fn json_step(&mut self, line: &str) -> serde_json::Value {
        let r = self.step(line);
        serde_json::json!({"observation": r.observation, "admissible": self.admissible_commands(), "valid": r.valid, "done": r.done})
    }

    /// The reset text exactly as the engine prints it, header included.
    pub fn initial_text(&self) -> String {
        format!("{}\n\n{}", text::WELCOME, self.game.intro_without_header(&self.game.initial))
    }

    /// The admissible commands in the engine's order (sorted, deduplicated).
    pub fn admissible_commands(&self) -> Vec<String> {
        let mut ranks = Vec::new();
        self.game.admissible_ranks(&self.state, self.grammar, &mut ranks);
        ranks.into_iter().map(|r| self.game.command_for_rank(self.grammar, r).to_string()).collect()
    }

    /// Calls `f` with each admissible command, without allocating.
    pub fn for_each_admissible(&mut self, mut f: impl FnMut(&str)) {
        let mut ranks = std::mem::take(&mut self.ranks);
        self.game.admissible_ranks(&self.state, self.grammar, &mut ranks);
        for &r in &ranks {
            f(self.game.command_for_rank(self.grammar, r));
        }
        self.ranks = ranks;
    }

    /// Runs one raw ALFWorld command through the engine (no harness rewriting) and returns
    /// whether it was admissible; the feedback is in [`Environment::observation`].
    pub fn step_command(&mut self, command: &str) -> bool {
        let command = python_strip(command);
        self.steps += 1;
        self.observation.clear();
        let act = self.game.lookup_command(self.grammar, command).filter(|&a| self.game.entities.applicable(&self.state, a, self.grammar));
        match act {
            Some(a) => {
                let changes = !matches!(a, Act::Look | Act::Inventory | Act::Help | Act::ExamineObject(_) | Act::ExamineReceptacle(_));
                self.game.entities.apply(&mut self.state, a);
                self.game.write_feedback(&mut self.observation, &self.state, a, self.grammar);
                if changes {
                    self.won = self.game.goal.holds(&self.game.entities, &self.state);
                    self.ever_won |= self.won;
                }
                true
            }
            None => {
                self.observation.push_str(text::NOTHING_HAPPENS);
                false
            }
        }
    }

    fn done(&self) -> bool {
        self.won || self.step_limit.is_some_and(|l| self.steps >= l)
    }

    fn result(&self, valid: bool) -> StepResult {
        StepResult { observation: self.observation.clone(), valid, done: self.done(), progress: self.progress() }
    }

    /// The command a basic-action call stands for, or why the call is wrong.
    pub fn command_for_call(&self, call: &Call) -> Result<String, String> {
        // LearnAct's wrapper also defines toggle(), which sends a command ALFWorld does not have.
        if call.name == "toggle" && call.args.len() == 1 && call.kwargs.is_empty() {
            return Ok(format!("toggle {}", call.args[0].to_py_str()));
        }
        let Some(spec) = ENV_TEXT.actions.iter().find(|a| a.name == call.name) else {
            let names: Vec<&str> = ENV_TEXT.actions.iter().map(|a| a.name.as_str()).collect();
            return Err(format!("unknown action '{}'; the actions are {}", call.name, names.join(", ")));
        };
        if !call.kwargs.is_empty() {
            let mut args: Vec<Option<&Value>> = call.args.iter().map(Some).collect();
            args.resize(spec.params.len().max(args.len()), None);
            for (k, v) in &call.kwargs {
                let i = spec.params.iter().position(|p| p == k).ok_or_else(|| format!("{}() has no parameter '{k}'", spec.name))?;
                args[i] = Some(v);
            }
            let args: Option<Vec<Value>> = args.into_iter().map(|a| a.cloned()).collect();
            let args = args.ok_or_else(|| format!("{}() needs {} arguments", spec.name, spec.params.len()))?;
            return self.command_for_call(&Call { name: call.name.clone(), args, kwargs: vec![] });
        }
        if call.args.len() != spec.params.len() {
            return Err(format!(
                "{}() takes {} argument{} ({}), {} given",
                spec.name,
                spec.params.len(),
                if spec.params.len() == 1 { "" } else { "s" },
                spec.params.join(", "),
                call.args.len()
            ));
        }
        let template = if spec.name == "put" && self.grammar == Grammar::V042 { "move {} to {}" } else { spec.learnact.as_str() };
        let mut out = String::new();
        let mut parts = template.split("{}");
        out.push_str(parts.next().unwrap_or(""));
        for (arg, rest) in call.args.iter().zip(parts) {
            out.push_str(&arg.to_py_str());
            out.push_str(rest);
        }
        Ok(out)
    }

    /// The call form of an admissible command (`go to cabinet 1` → `goto('cabinet 1')`).
    pub fn call_for_command(&self, command: &str) -> Option<String> {
        let q = |s: &str| Value::Str(s.to_string()).to_string();
        let two = |rest: &str, sep: &str| rest.split_once(sep).map(|(a, b)| format!("{}, {}", q(a), q(b)));
        let (verb, rest) = command.split_once(' ').unwrap_or((command, ""));
        Some(match verb {
            "look" | "inventory" => format!("{command}()"),
            "go" => format!("goto({})", q(rest.strip_prefix("to ")?)),
            "open" | "close" | "use" | "examine" => format!("{verb}({})", q(rest)),
            "take" => format!("take({})", two(rest, " from ")?),
            "put" => format!("put({})", two(rest, " in/on ")?),
            "move" => format!("put({})", two(rest, " to ")?),
            "heat" | "cool" | "clean" => format!("{verb}({})", two(rest, " with ")?),
            _ => return None,
        })
    }

    /// LearnAct's `alfworld_env_mine.py` `step`: one trailing period dropped; `check valid
    /// actions` answered from the admissible list; `look` still sent to the engine but answered
    /// with the last go-to/open observation; then `_process_ob`.
    fn harness_step(&mut self, command: &str) -> StepResult {
        let command = command.strip_suffix('.').unwrap_or(command);
        if command == "check valid actions" {
            self.steps += 1;
            let mut text = String::from(LEARNACT_VALID_PREFIX);
            let mut first = true;
            self.for_each_admissible(|c| {
                if !first {
                    text.push_str(", ");
                }
                first = false;
                text.push_str(c);
            });
            self.observation = text;
            return self.result(true);
        }
        let valid = self.step_command(command);
        if command == "look" {
            self.observation.clone_from(&self.harness_look);
        } else if (command.contains("go to") || command.contains("open")) && !self.observation.contains("Nothing happens") {
            self.harness_look.clone_from(&self.observation);
        }
        self.observation = learnact_process(&self.observation);
        self.result(valid)
    }

    fn line_to_command(&self, line: &str) -> Result<String, String> {
        let t = python_strip(line);
        let looks_like_call = self.accept_calls
            && t.ends_with(')')
            && t.split('(').next().is_some_and(|h| {
                let h = h.trim_end();
                !h.is_empty() && h.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
            });
        if looks_like_call {
            if let Ok(call) = super::parse_call(t) {
                if call.name == "toggle" || ENV_TEXT.actions.iter().any(|a| a.name == call.name) {
                    return self.command_for_call(&call);
                }
            }
        }
        Ok(line.to_string())
    }
}

impl AlfworldEnv {
    /// Runs a command (or reports why a line or call is not one) in the episode's dialect.
    fn run_command(&mut self, command: Result<String, String>) -> StepResult {
        match command {
            Ok(command) if self.harness => self.harness_step(&command),
            Ok(command) => {
                let valid = self.step_command(&command);
                self.result(valid)
            }
            Err(message) => {
                self.steps += 1;
                self.observation = if self.harness { LEARNACT_INVALID.to_string() } else { message };
                self.result(false)
            }
        }
    }
}

impl Environment for AlfworldEnv {
    fn reset(&mut self) -> Reset {
        self.state.clone_from(&self.game.initial);
        self.won = self.game.goal.holds(&self.game.entities, &self.state);
        self.ever_won = self.won;
        self.steps = 0;
        let intro = self.game.intro_without_header(&self.state);
        let room = intro.split("\n\n").next().unwrap_or("").to_string();
        self.harness_look = room.clone();
        self.observation = if self.harness { room } else { intro };
        Reset { observation: self.observation.clone(), goal: self.game.task.clone() }
    }

    fn step(&mut self, action: &str) -> StepResult {
        let command = self.line_to_command(action);
        self.run_command(command)
    }

    fn step_call(&mut self, call: &Call) -> StepResult {
        let command = self.command_for_call(call);
        self.run_command(command)
    }

    fn basic_actions(&self) -> &[ActionSpec] {
        &ACTION_SPECS
    }

    fn success(&self) -> bool {
        self.won
    }

    fn valid_actions(&self) -> Vec<String> {
        self.admissible_commands().iter().filter_map(|c| self.call_for_command(c)).collect()
    }

    fn observation(&self) -> &str {
        &self.observation
    }

    fn goal(&self) -> &str {
        &self.game.task
    }

    fn state_text(&self) -> String {
        let g = &self.game;
        let mut out = String::new();
        g.write_look(&mut out, &self.state, false);
        if let Some(l) = self.state.agent_location {
            for &r in &g.entities.receptacles_at[l] {
                out.push(' ');
                g.write_examine_receptacle(&mut out, &self.state, r);
            }
        }
        out.push(' ');
        g.write_inventory(&mut out, &self.state);
        out
    }

    /// 1 once the goal has held in this episode, else 0: ALFWorld scores 0 or 1 and gives no
    /// partial credit (progress is a running maximum, so undoing a win keeps it).
    fn progress(&self) -> f64 {
        if self.ever_won {
            1.0
        } else {
            0.0
        }
    }

    fn steps(&self) -> usize {
        self.steps
    }

    fn admissible_commands(&self) -> Option<Vec<String>> {
        Some(AlfworldEnv::admissible_commands(self))
    }
}
