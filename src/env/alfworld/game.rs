//! A loaded ALFWorld game: the entities of one PDDL problem with the names the real engine gives
//! them, the static facts the rules consult, the initial state, the goal and the task sentence.
//! Also the loaders for the formats real ALFWorld data comes in (`game.tw-pddl`, or a folder with
//! `initial_state.pddl` + `traj_data.json`) and for our own scene files.

use std::path::Path;
use std::sync::Arc;

use rustc_hash::{FxHashMap, FxHashSet};

use super::entities::{Entities, Entity, Kind, ObjInfo, RecepInfo};
use super::error::AlfworldError;
use super::goal::Goal;
use super::grammar::Grammar;
use super::pddl::{parse_problem, Problem};
use super::rules::{self, Act, State, Universe};

/// The six ALFWorld task types (`alfred_tw_env.py` TASK_TYPES).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum TaskType {
    PickAndPlaceSimple,
    LookAtObjInLight,
    PickCleanThenPlaceInRecep,
    PickHeatThenPlaceInRecep,
    PickCoolThenPlaceInRecep,
    PickTwoObjAndPlace,
}

impl TaskType {
    pub const ALL: [TaskType; 6] = [
        TaskType::PickAndPlaceSimple,
        TaskType::LookAtObjInLight,
        TaskType::PickCleanThenPlaceInRecep,
        TaskType::PickHeatThenPlaceInRecep,
        TaskType::PickCoolThenPlaceInRecep,
        TaskType::PickTwoObjAndPlace,
    ];

    /// The directory prefix / `traj_data.json` name.
    pub fn id(self) -> &'static str {
        match self {
            TaskType::PickAndPlaceSimple => "pick_and_place_simple",
            TaskType::LookAtObjInLight => "look_at_obj_in_light",
            TaskType::PickCleanThenPlaceInRecep => "pick_clean_then_place_in_recep",
            TaskType::PickHeatThenPlaceInRecep => "pick_heat_then_place_in_recep",
            TaskType::PickCoolThenPlaceInRecep => "pick_cool_then_place_in_recep",
            TaskType::PickTwoObjAndPlace => "pick_two_obj_and_place",
        }
    }

    /// The key ReAct and LearnAct use for the type (put, examine, clean, heat, cool, puttwo).
    pub fn short(self) -> &'static str {
        match self {
            TaskType::PickAndPlaceSimple => "put",
            TaskType::LookAtObjInLight => "examine",
            TaskType::PickCleanThenPlaceInRecep => "clean",
            TaskType::PickHeatThenPlaceInRecep => "heat",
            TaskType::PickCoolThenPlaceInRecep => "cool",
            TaskType::PickTwoObjAndPlace => "puttwo",
        }
    }

    pub fn from_id(id: &str) -> Option<TaskType> {
        TaskType::ALL.into_iter().find(|t| t.id() == id || t.short() == id)
    }

    /// `alfworld/gen/goal_library.py` templates, in the library's order; `{obj}`, `{recep}` and
    /// `{toggle}` are filled with lower-cased ALFRED types.
    pub fn templates(self) -> [&'static str; 2] {
        match self {
            TaskType::PickAndPlaceSimple => ["put a {obj} in {recep}", "put some {obj} on {recep}"],
            TaskType::LookAtObjInLight => ["look at {obj} under the {toggle}", "examine the {obj} with the {toggle}"],
            TaskType::PickCleanThenPlaceInRecep => ["put a clean {obj} in {recep}", "clean some {obj} and put it in {recep}"],
            TaskType::PickHeatThenPlaceInRecep => ["put a hot {obj} in {recep}", "heat some {obj} and put it in {recep}"],
            TaskType::PickCoolThenPlaceInRecep => ["put a cool {obj} in {recep}", "cool some {obj} and put it in {recep}"],
            TaskType::PickTwoObjAndPlace => ["put two {obj} in {recep}", "find two {obj} and put them in {recep}"],
        }
    }

    /// Recognises the type from a task sentence written with one of the templates.
    pub fn from_goal_text(text: &str) -> Option<TaskType> {
        let t = text.trim();
        let order = [
            TaskType::PickCleanThenPlaceInRecep,
            TaskType::PickHeatThenPlaceInRecep,
            TaskType::PickCoolThenPlaceInRecep,
            TaskType::PickTwoObjAndPlace,
            TaskType::LookAtObjInLight,
            TaskType::PickAndPlaceSimple,
        ];
        order.into_iter().find(|ty| ty.templates().iter().any(|tpl| template_matches(tpl, t)))
    }
}

/// Whether `text` can be produced by `template` with one-word slots.
fn template_matches(template: &str, text: &str) -> bool {
    let tw: Vec<&str> = template.split(' ').collect();
    let xw: Vec<&str> = text.split(' ').collect();
    tw.len() == xw.len() && tw.iter().zip(&xw).all(|(t, x)| (t.starts_with('{') && !x.is_empty()) || t == x)
}

/// Everything about one game that does not change while it is played. Shared by every episode
/// (an `Arc`), so a reset only copies the small dynamic state.
#[derive(Debug)]
pub struct Game {
    /// A label for messages (file name or scene name).
    pub label: String,
    /// The task sentence without `Your task is to: ` and the final period.
    pub task: String,
    pub task_type: Option<TaskType>,
    /// The grammar the game file carries, when it says (tw-pddl files do).
    pub grammar_hint: Option<Grammar>,
    /// The entities and the facts no action changes.
    pub entities: Entities,
    pub initial: State,
    pub goal: Goal,
    pub(crate) universe: Universe,
}

/// Where a game's text came from, for loading.
pub enum GameSource<'a> {
    /// A `game.tw-pddl` JSON document.
    TwPddl(&'a str),
    /// A PDDL problem plus the task sentence (and, if known, its type).
    Problem { pddl: &'a str, task: &'a str, task_type: Option<TaskType> },
}

/// Loads a game from a path: a `game.tw-pddl` file, a folder holding one, a folder holding
/// `initial_state.pddl` + `traj_data.json` (ALFRED's layout), or one of our scene files.
pub fn load_game_path(path: &Path) -> Result<Arc<Game>, AlfworldError> {
    let label = path.display().to_string();
    let read = |p: &Path| std::fs::read_to_string(p).map_err(|e| AlfworldError::Read { path: p.display().to_string(), error: e.to_string() });
    if path.is_dir() {
        let tw = path.join("game.tw-pddl");
        if tw.is_file() {
            return load_game_text(&label, &read(&tw)?);
        }
        let pddl = path.join("initial_state.pddl");
        let traj = path.join("traj_data.json");
        if !(pddl.is_file() && traj.is_file()) {
            return Err(AlfworldError::NotAGame(label));
        }
        let traj_text = read(&traj)?;
        let (task, task_type) = task_from_traj_data(&traj_text, 0)?;
        return build_game(&label, GameSource::Problem { pddl: &read(&pddl)?, task: &task, task_type: Some(task_type) });
    }
    let text = read(path)?;
    // A bare ALFRED initial_state.pddl: the task comes from the traj_data.json beside it.
    let traj = path.with_file_name("traj_data.json");
    if !text.trim_start().starts_with('{') && scenes_header_task(&text).is_none() && traj.is_file() {
        let (task, task_type) = task_from_traj_data(&read(&traj)?, 0)?;
        return build_game(&label, GameSource::Problem { pddl: &text, task: &task, task_type: Some(task_type) });
    }
    load_game_text(&label, &text)
}

fn scenes_header_task(text: &str) -> Option<&str> {
    text.lines().find_map(|l| l.trim_start_matches(';').trim().strip_prefix("task:"))
}

/// Loads a game from text: `game.tw-pddl` JSON, or a PDDL problem whose header comments give the
/// task (`; task: put a hot apple in countertop`, as our scene files do).
pub fn load_game_text(label: &str, text: &str) -> Result<Arc<Game>, AlfworldError> {
    if text.trim_start().starts_with('{') {
        return build_game(label, GameSource::TwPddl(text));
    }
    let mut task = None;
    let mut task_type = None;
    for line in text.lines() {
        let l = line.trim_start_matches(';').trim();
        if let Some(t) = l.strip_prefix("task:") {
            task = Some(t.trim().to_string());
        } else if let Some(t) = l.strip_prefix("task_type:") {
            let t = t.trim();
            task_type = Some(TaskType::from_id(t).ok_or_else(|| AlfworldError::UnsupportedTask(t.to_string()))?);
        }
    }
    let task = task.ok_or_else(|| AlfworldError::NoTask(label.to_string()))?;
    build_game(label, GameSource::Problem { pddl: text, task: &task, task_type })
}

/// The task sentence ALFWorld derives from `traj_data.json` (`get_templated_task_desc`). The real
/// engine picks one of the two templates at random; `template` fixes the choice.
pub fn task_from_traj_data(text: &str, template: usize) -> Result<(String, TaskType), AlfworldError> {
    let v: serde_json::Value = serde_json::from_str(text).map_err(|e| AlfworldError::Json(format!("traj_data.json: {e}")))?;
    let ty = v.get("task_type").and_then(|t| t.as_str()).ok_or_else(|| AlfworldError::Json("traj_data.json has no task_type".into()))?;
    let params = v.get("pddl_params").ok_or_else(|| AlfworldError::Json("traj_data.json has no pddl_params".into()))?;
    let p = |k: &str| params.get(k).and_then(|x| x.as_str()).unwrap_or("").to_lowercase();
    let sliced = params.get("object_sliced").and_then(|x| x.as_bool()).unwrap_or(false);
    let task_type = TaskType::ALL
        .into_iter()
        .find(|t| t.id() == ty && !sliced)
        .ok_or_else(|| AlfworldError::UnsupportedTask(if sliced { format!("{ty}_slice") } else { ty.to_string() }))?;
    let tpl = task_type.templates()[template.min(1)];
    let task = tpl.replace("{obj}", &p("object_target")).replace("{recep}", &p("parent_target")).replace("{toggle}", &p("toggle_target"));
    Ok((task, task_type))
}

/// The task sentence inside a tw-pddl grammar (`"rhs": "Your task is to: ... ."`).
fn task_from_grammar(grammar: &str) -> Option<String> {
    let start = grammar.find("Your task is to: ")? + "Your task is to: ".len();
    let rest = &grammar[start..];
    let end = rest.find(".\"")?;
    let task = &rest[..end];
    (task != "UNKNOWN GOAL").then(|| task.to_string())
}

fn grammar_version(grammar: &str) -> Option<Grammar> {
    if grammar.contains("\"move {o} to {r}\"") {
        Some(Grammar::V042)
    } else if grammar.contains("\"put {o} in/on {r}\"") {
        Some(Grammar::V035)
    } else {
        None
    }
}

pub fn build_game(label: &str, source: GameSource<'_>) -> Result<Arc<Game>, AlfworldError> {
    let (problem_text, task, task_type, grammar_hint) = match source {
        GameSource::TwPddl(text) => {
            let v: serde_json::Value = serde_json::from_str(text).map_err(|e| AlfworldError::Json(format!("{label}: {e}")))?;
            let field = |k: &str| v.get(k).and_then(|x| x.as_str()).ok_or_else(|| AlfworldError::Json(format!("{label} has no \"{k}\" text")));
            let domain = field("pddl_domain")?;
            if !domain.to_lowercase().contains("(domain alfred)") {
                return Err(AlfworldError::Pddl(format!("{label} is not written for the ALFRED domain")));
            }
            let grammar = field("grammar")?;
            let task = task_from_grammar(grammar).ok_or_else(|| AlfworldError::NoTask(label.to_string()))?;
            let task_type = TaskType::from_goal_text(&task);
            (field("pddl_problem")?.to_string(), task, task_type, grammar_version(grammar))
        }
        GameSource::Problem { pddl, task, task_type } => (pddl.to_string(), task.to_string(), task_type.or_else(|| TaskType::from_goal_text(task)), None),
    };
    let problem = parse_problem(&problem_text)?;
    from_problem(label, problem, task, task_type, grammar_hint)
}

/// ALFWorld's `Demangler`: the type part of an id (before the first `_bar_`, plus `basin` for
/// sink and bathtub basins) and an instance number per type, handed out from the top down over
/// the sorted ids, so the first id of a type gets the highest number.
fn demangle(ids_sorted: &[&str]) -> Vec<String> {
    let mut counts: FxHashMap<String, usize> = FxHashMap::default();
    for id in ids_sorted {
        if let Some((name, _)) = id.split_once("_bar_") {
            let mut name = name.to_string();
            if id.contains("basin") {
                name.push_str("basin");
            }
            *counts.entry(name).or_default() += 1;
        }
    }
    ids_sorted
        .iter()
        .map(|id| {
            let text = id.replace("_bar_", "|").replace("_minus_", "-").replace("_plus_", "+").replace("_dot_", ".").replace("_comma_", ",");
            match text.split_once('|') {
                None => format!("{text} "),
                Some((name, _)) => {
                    let mut name = name.to_string();
                    if id.contains("basin") {
                        name.push_str("basin");
                    }
                    match counts.get_mut(&name) {
                        Some(n) if *n > 0 => {
                            let num = *n;
                            *n -= 1;
                            format!("{name} {num}")
                        }
                        _ => format!("{name} "),
                    }
                }
            }
        })
        .collect()
}

fn from_problem(label: &str, problem: Problem, task: String, task_type: Option<TaskType>, grammar_hint: Option<Grammar>) -> Result<Arc<Game>, AlfworldError> {
    // Declared objects, deduplicated, in id order.
    let mut declared: Vec<(String, String)> = problem.objects.clone();
    declared.sort();
    declared.dedup();
    if let Some(w) = declared.windows(2).find(|w| w[0].0 == w[1].0) {
        // Fast Downward refuses such a problem too ("duplicate object").
        return Err(AlfworldError::Pddl(format!("'{}' is declared twice, as {} and as {}", w[0].0, w[0].1, w[1].1)));
    }
    let declared_type: FxHashMap<&str, &str> = declared.iter().map(|(n, t)| (n.as_str(), t.as_str())).collect();
    for fact in &problem.init {
        for arg in &fact[1..] {
            if !declared_type.contains_key(arg.as_str()) {
                return Err(AlfworldError::UnknownObject { name: arg.clone(), fact: fact.join(" ") });
            }
        }
    }
    // The engine names only entities that occur in some initial fact.
    let mut in_facts: FxHashSet<&str> = FxHashSet::default();
    for fact in &problem.init {
        for arg in &fact[1..] {
            in_facts.insert(arg.as_str());
        }
    }
    let named: Vec<&str> = declared.iter().map(|(n, _)| n.as_str()).filter(|n| in_facts.contains(n)).collect();
    let names: FxHashMap<&str, String> = named.iter().copied().zip(demangle(&named)).collect();

    let mut entities = Vec::with_capacity(declared.len());
    let mut by_id = FxHashMap::default();
    let mut counters: FxHashMap<Kind, usize> = FxHashMap::default();
    let mut receptacles = Vec::new();
    let mut objects = Vec::new();
    let mut locations = Vec::new();
    let mut agent = None;
    for (id, ty) in &declared {
        let kind = Kind::from_pddl_type(ty);
        let c = counters.entry(kind).or_default();
        let index = *c;
        *c += 1;
        let e = entities.len();
        match kind {
            Kind::Receptacle => receptacles.push(RecepInfo { entity: e, ..Default::default() }),
            Kind::Object => objects.push(ObjInfo { entity: e, ..Default::default() }),
            Kind::Location => locations.push(e),
            Kind::Agent => agent = agent.or(Some(e)),
            _ => {}
        }
        let name = names.get(id.as_str()).cloned().unwrap_or_else(|| id.clone());
        by_id.insert(id.clone(), e);
        entities.push(Entity { id: id.clone(), name, kind, index });
    }

    let mut state = State::empty(receptacles.len(), objects.len());
    let mut can_contain = FxHashSet::default();
    let mut in_receptacle_object = Vec::new();
    let mut other_facts = FxHashSet::default();
    let mut other_fact_preds: FxHashMap<String, usize> = FxHashMap::default();

    for fact in &problem.init {
        let pred = fact[0].as_str();
        let args: Vec<usize> = fact[1..].iter().map(|a| by_id[a.as_str()]).collect();
        let kinds: Vec<Kind> = args.iter().map(|&a| entities[a].kind).collect();
        let idx = |i: usize| entities[args[i]].index;
        let bad = || AlfworldError::BadFact(fact.join(" "));
        let mut other = |other_facts: &mut FxHashSet<Vec<usize>>| {
            let n = other_fact_preds.len();
            let p = *other_fact_preds.entry(pred.to_string()).or_insert(n);
            let mut key = vec![p];
            key.extend(args.iter().copied());
            other_facts.insert(key);
        };
        if let Some(ks) = expected_kinds(pred) {
            if ks.len() != args.len() {
                return Err(bad());
            }
            if kinds.as_slice() != ks {
                // Fast Downward does not type-check initial facts, but no action can use this
                // one (e.g. an object "in" a bowl that is an object, not a receptacle).
                other(&mut other_facts);
                continue;
            }
        }
        match pred {
            "atlocation" => {
                state.agent_location = Some(idx(1));
            }
            "receptacleatlocation" => {
                let r = &mut receptacles[idx(0)];
                if r.location.is_some_and(|l| l != idx(1)) {
                    return Err(AlfworldError::BadFact(format!("{} (a receptacle at two locations)", fact.join(" "))));
                }
                r.location = Some(idx(1));
            }
            "objectatlocation" => {
                state.add_object_location(idx(0), idx(1));
            }
            "openable" => {
                receptacles[idx(0)].openable = true;
            }
            "opened" => {
                state.opened[idx(0)] = true;
            }
            "inreceptacle" => {
                state.put_in(idx(0), idx(1));
            }
            "isreceptacleobject" => {
                objects[idx(0)].receptacle_object = true;
            }
            "inreceptacleobject" => {
                in_receptacle_object.push((idx(0), idx(1)));
            }
            "receptacletype" => {
                receptacles[idx(0)].types.push(args[1]);
            }
            "objecttype" => {
                objects[idx(0)].types.push(args[1]);
            }
            "cancontain" => {
                can_contain.insert((args[0], args[1]));
            }
            "holds" => {
                state.held.push(idx(1));
            }
            "holdsany" => {
                state.holds_any = true;
            }
            "cleanable" | "heatable" | "coolable" | "pickupable" | "moveable" | "toggleable" | "sliceable" => {
                let o = &mut objects[idx(0)];
                match pred {
                    "cleanable" => o.cleanable = true,
                    "heatable" => o.heatable = true,
                    "coolable" => o.coolable = true,
                    "pickupable" => o.pickupable = true,
                    "moveable" => o.moveable = true,
                    "toggleable" => o.toggleable = true,
                    _ => o.sliceable = true,
                }
            }
            "isclean" | "ishot" | "iscool" | "ison" | "istoggled" | "issliced" => {
                if let Some(flag) = rules::flag_of(pred) {
                    state.flags[idx(0)] |= flag;
                }
            }
            _ => other(&mut other_facts),
        }
    }
    state.held.sort_unstable();
    state.held.dedup();

    let type_named = |e: usize, n: &str| entities[e].id == n;
    for r in &mut receptacles {
        r.microwave = r.types.iter().any(|&t| type_named(t, "microwavetype"));
        r.fridge = r.types.iter().any(|&t| type_named(t, "fridgetype"));
        r.sinkbasin = r.types.iter().any(|&t| type_named(t, "sinkbasintype"));
    }
    for o in &mut objects {
        o.sharp = o.types.iter().any(|&t| type_named(t, "knifetype") || type_named(t, "butterknifetype"));
    }
    let mut receptacles_at = vec![Vec::new(); locations.len()];
    for (i, r) in receptacles.iter().enumerate() {
        if let Some(l) = r.location {
            receptacles_at[l].push(i);
        }
    }

    let goal_sexpr = problem.goal.as_ref().ok_or_else(|| AlfworldError::Pddl(format!("{label} has no (:goal ...)")))?;
    let goal = Goal::compile(goal_sexpr, &by_id, &other_fact_preds)?;

    let entities = Entities {
        all: entities,
        receptacles,
        objects,
        locations,
        agent,
        receptacles_at,
        can_contain,
        in_receptacle_object,
        other_facts,
        other_fact_preds,
        by_id,
    };
    let universe = Universe::build(&entities, &state);
    let game = Game { label: label.to_string(), task, task_type, grammar_hint, entities, initial: state, goal, universe };
    Ok(Arc::new(game))
}

/// The argument kinds the ALFRED domain gives each predicate the rules model.
fn expected_kinds(pred: &str) -> Option<&'static [Kind]> {
    Some(match pred {
        "atlocation" => &[Kind::Agent, Kind::Location],
        "receptacleatlocation" => &[Kind::Receptacle, Kind::Location],
        "objectatlocation" => &[Kind::Object, Kind::Location],
        "openable" => &[Kind::Receptacle],
        "opened" => &[Kind::Receptacle],
        "inreceptacle" => &[Kind::Object, Kind::Receptacle],
        "isreceptacleobject" => &[Kind::Object],
        "inreceptacleobject" => &[Kind::Object, Kind::Object],
        "receptacletype" => &[Kind::Receptacle, Kind::RType],
        "objecttype" => &[Kind::Object, Kind::OType],
        "cancontain" => &[Kind::RType, Kind::OType],
        "holds" => &[Kind::Agent, Kind::Object],
        "holdsany" => &[Kind::Agent],
        "cleanable" | "heatable" | "coolable" | "pickupable" | "moveable" | "toggleable" | "sliceable" => &[Kind::Object],
        "isclean" | "ishot" | "iscool" | "ison" | "istoggled" | "issliced" => &[Kind::Object],
        _ => return None,
    })
}

impl Game {
    /// The admissible commands' ranks in sorted order (deduplicated), into `out`.
    pub fn admissible_ranks(&self, state: &State, grammar: Grammar, out: &mut Vec<u32>) {
        out.clear();
        let u = &self.universe;
        // Every applicable action is in the universe by construction; skipping a missing one only keeps a
        // slip there from becoming a panic.
        self.entities.for_each_applicable(state, grammar, |a| out.extend(u.rank(grammar, a)));
        out.sort_unstable();
        out.dedup();
    }

    pub fn command_for_rank(&self, grammar: Grammar, rank: u32) -> &str {
        self.universe.text(grammar, rank)
    }

    /// The action a command names, if the game has one by that text.
    pub fn lookup_command(&self, grammar: Grammar, text: &str) -> Option<Act> {
        self.universe.lookup(grammar, text)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn demangler_numbers_descend_over_sorted_ids() {
        let ids = ["cabinet_bar__minus_01", "cabinet_bar__plus_02", "loc_bar_1", "sink_bar_1_bar_sinkbasin"];
        assert_eq!(demangle(&ids), ["cabinet 2", "cabinet 1", "loc 1", "sinkbasin 1"]);
    }

    #[test]
    fn goal_text_types() {
        assert_eq!(TaskType::from_goal_text("put a hot apple in countertop"), Some(TaskType::PickHeatThenPlaceInRecep));
        assert_eq!(TaskType::from_goal_text("put some spraybottle on toilet"), Some(TaskType::PickAndPlaceSimple));
        assert_eq!(TaskType::from_goal_text("find two cd and put them in safe"), Some(TaskType::PickTwoObjAndPlace));
        assert_eq!(TaskType::from_goal_text("look at book under the desklamp"), Some(TaskType::LookAtObjInLight));
    }
}
