//! Our own ALFWorld scenes: a seeded generator of kitchens, living rooms, bedrooms and bathrooms
//! (room templates in `envs/alfworld/rooms.json`, ALFRED's placement and property tables in
//! `envs/alfworld/alfred-tables.json`, goal formulas in `envs/alfworld/goals.toml`), and the
//! checked-in scene set it produced (`envs/alfworld/scenes/*.pddl`, embedded in the binary).
//!
//! A scene file is an ALFRED-style PDDL problem (THOR-like ids, mangled the way ALFRED mangles
//! them) whose header comments give the task sentence and type, so the real engine can play it
//! too (`play.py scene.pddl --task "..."`).

use std::collections::BTreeMap;
use std::fmt::Write;
use std::sync::{Arc, LazyLock};

use serde::Deserialize;

use super::error::AlfworldError;
use super::game::{load_game_text, Game, TaskType};
use super::grammar::Grammar;
use super::solver;

/// How many scenes of each task type the shipped set holds.
pub const SCENES_PER_TYPE: usize = 20;

/// A shipped scene: its name (`heat-07`), task type and file text.
#[derive(Debug, Clone)]
pub struct BuiltinScene {
    pub name: String,
    pub task_type: TaskType,
    pub text: &'static str,
}

impl BuiltinScene {
    pub fn load(&self) -> Result<Arc<Game>, AlfworldError> {
        load_game_text(&self.name, self.text)
    }
}

static BUILTIN: LazyLock<Vec<BuiltinScene>> = LazyLock::new(|| {
    // The scenes are part of the embedded `envs/` folder the catalog holds.
    let Some(dir) = crate::env::catalog::data_dir().get_dir("alfworld/scenes") else { return Vec::new() };
    let mut scenes: Vec<BuiltinScene> = dir
        .files()
        .filter(|f| f.path().extension().is_some_and(|e| e == "pddl"))
        .filter_map(|f| {
            let name = f.path().file_stem()?.to_str()?.to_string();
            let text = f.contents_utf8()?;
            let task_type = header_value(text, "task_type").and_then(TaskType::from_id)?;
            Some(BuiltinScene { name, task_type, text })
        })
        .collect();
    scenes.sort_by(|a, b| a.name.cmp(&b.name));
    scenes
});

/// The shipped scenes, sorted by name.
pub fn builtin_scenes() -> &'static [BuiltinScene] {
    &BUILTIN
}

/// A shipped scene by name (`heat-07`).
pub fn builtin_scene(name: &str) -> Option<&'static BuiltinScene> {
    BUILTIN.iter().find(|s| s.name == name)
}

/// The value of a `; key: value` header line.
pub fn header_value<'a>(text: &'a str, key: &str) -> Option<&'a str> {
    text.lines()
        .take_while(|l| l.starts_with(';') || l.trim().is_empty())
        .find_map(|l| l.trim_start_matches(';').trim().strip_prefix(key)?.strip_prefix(':').map(str::trim))
}

#[derive(Debug, Deserialize)]
struct Tables {
    can_contain: BTreeMap<String, Vec<String>>,
    heatable: Vec<String>,
    coolable: Vec<String>,
    cleanable: Vec<String>,
    toggleable: Vec<String>,
    sliceable: Vec<String>,
    openable: Vec<String>,
    movable_receptacles: Vec<String>,
}

#[derive(Debug, Deserialize)]
struct Room {
    receptacles: BTreeMap<String, [usize; 2]>,
    objects: BTreeMap<String, [usize; 2]>,
    share: Vec<String>,
}

#[derive(Debug, Deserialize)]
struct TaskRooms {
    rooms: Vec<String>,
}

#[derive(Debug, Deserialize)]
struct Rooms {
    rooms: BTreeMap<String, Room>,
    tasks: BTreeMap<String, TaskRooms>,
    lamp_stands: Vec<String>,
    plain_surface_share: f64,
}

#[derive(Debug, Deserialize)]
struct GoalText {
    pddl: String,
}

#[allow(clippy::expect_used, reason = "embedded files, read by the scene tests")]
static TABLES: LazyLock<Tables> =
    LazyLock::new(|| serde_json::from_str(include_str!("../../../envs/alfworld/alfred-tables.json")).expect("alfred-tables.json"));
#[allow(clippy::expect_used, reason = "embedded files, read by the scene tests")]
static ROOMS: LazyLock<Rooms> = LazyLock::new(|| serde_json::from_str(include_str!("../../../envs/alfworld/rooms.json")).expect("rooms.json"));
#[allow(clippy::expect_used, reason = "embedded files, read by the scene tests")]
static GOALS: LazyLock<BTreeMap<String, GoalText>> = LazyLock::new(|| toml::from_str(include_str!("../../../envs/alfworld/goals.toml")).expect("goals.toml"));

impl Tables {
    fn can_contain(&self, recep: &str, obj: &str) -> bool {
        self.can_contain.get(recep).is_some_and(|v| v.iter().any(|o| o == obj))
    }
}

fn has(list: &[String], t: &str) -> bool {
    list.iter().any(|x| x == t)
}

fn is_lamp(t: &str) -> bool {
    t == "DeskLamp" || t == "FloorLamp"
}

/// ALFRED's `fix_pddl_str_chars`.
fn mangle(id: &str) -> String {
    id.replace('-', "_minus_").replace('#', "-").replace('|', "_bar_").replace('+', "_plus_").replace('.', "_dot_").replace(',', "_comma_")
}

struct Recep {
    ty: String,
    id: String,
    loc: usize,
    openable: bool,
}

struct Obj {
    ty: String,
    id: String,
    recep: usize,
}

struct Draft {
    room: String,
    receps: Vec<Recep>,
    objs: Vec<Obj>,
    locs: Vec<String>,
    start: String,
}

/// A THOR-like coordinate triple, e.g. `+01.25|+00.90|-02.03`.
fn coords(rng: &mut fastrand::Rng) -> String {
    let c = |rng: &mut fastrand::Rng| {
        let v = rng.i32(-399..400);
        format!("{}{:02}.{:02}", if v < 0 { '-' } else { '+' }, v.abs() / 100, v.abs() % 100)
    };
    format!("{}|{}|{}", c(rng), c(rng), c(rng))
}

fn thor_id(ty: &str, rng: &mut fastrand::Rng) -> String {
    match ty {
        "SinkBasin" => format!("Sink|{}|SinkBasin", coords(rng)),
        "BathtubBasin" => format!("Bathtub|{}|BathtubBasin", coords(rng)),
        _ => format!("{ty}|{}", coords(rng)),
    }
}

fn loc_id(rng: &mut fastrand::Rng) -> String {
    format!("loc|{}|{}|{}|{}", rng.i32(-15..16), rng.i32(-15..16), rng.u8(0..4), [0, 15, 30, 45, 60][rng.usize(0..5)])
}

fn draft(task: TaskType, rng: &mut fastrand::Rng) -> Draft {
    let rooms = &*ROOMS;
    let t = &*TABLES;
    let options = &rooms.tasks[task.id()].rooms;
    let room_name = options[rng.usize(0..options.len())].clone();
    let room = &rooms.rooms[&room_name];
    let mut used = std::collections::BTreeSet::new();
    let mut fresh = |rng: &mut fastrand::Rng, make: &dyn Fn(&mut fastrand::Rng) -> String| loop {
        let id = make(rng);
        if used.insert(mangle(&id).to_lowercase()) {
            return id;
        }
    };
    let mut locs: Vec<String> = Vec::new();
    let mut receps: Vec<Recep> = Vec::new();
    for (ty, &[lo, hi]) in &room.receptacles {
        let n = rng.usize(lo..=hi);
        for k in 0..n {
            let shares = k > 0 && has(&room.share, ty) && rng.f64() < 0.35;
            // A shared location is the previous instance's (k > 0, so there is one).
            let loc = match receps.last().filter(|_| shares) {
                Some(previous) => previous.loc,
                None => {
                    locs.push(fresh(rng, &loc_id));
                    locs.len() - 1
                }
            };
            let openable = has(&t.openable, ty) && !((ty == "Cabinet" || ty == "Drawer") && rng.f64() < rooms.plain_surface_share);
            let id = fresh(rng, &|r| thor_id(ty, r));
            receps.push(Recep { ty: ty.clone(), id, loc, openable });
        }
    }
    let mut objs = Vec::new();
    for (ty, &[lo, hi]) in &room.objects {
        let n = rng.usize(lo..=hi);
        for _ in 0..n {
            let homes: Vec<usize> =
                (0..receps.len()).filter(|&r| if is_lamp(ty) { has(&rooms.lamp_stands, &receps[r].ty) } else { t.can_contain(&receps[r].ty, ty) }).collect();
            if homes.is_empty() {
                continue;
            }
            let recep = homes[rng.usize(0..homes.len())];
            let id = fresh(rng, &|r| thor_id(ty, r));
            objs.push(Obj { ty: ty.clone(), id, recep });
        }
    }
    let start = fresh(rng, &loc_id);
    Draft { room: room_name, receps, objs, locs, start }
}

/// (object type, parent or toggle type) pairs the draft can pose as a task of `task`.
fn task_candidates(task: TaskType, d: &Draft) -> Vec<(String, String)> {
    let t = &*TABLES;
    let obj_types: std::collections::BTreeSet<&str> = d.objs.iter().map(|o| o.ty.as_str()).collect();
    let rec_types: std::collections::BTreeSet<&str> = d.receps.iter().map(|r| r.ty.as_str()).collect();
    let count = |ty: &str| d.objs.iter().filter(|o| o.ty == ty).count();
    let already_in = |ot: &str, rt: &str| d.objs.iter().any(|o| o.ty == ot && d.receps[o.recep].ty == rt);
    let mut out = Vec::new();
    for &ot in &obj_types {
        if is_lamp(ot) {
            continue;
        }
        if task == TaskType::LookAtObjInLight {
            for &lamp in &obj_types {
                if is_lamp(lamp) {
                    out.push((ot.to_string(), lamp.to_string()));
                }
            }
            continue;
        }
        let fits = match task {
            TaskType::PickCleanThenPlaceInRecep => has(&t.cleanable, ot),
            TaskType::PickHeatThenPlaceInRecep => has(&t.heatable, ot),
            TaskType::PickCoolThenPlaceInRecep => has(&t.coolable, ot),
            TaskType::PickTwoObjAndPlace => count(ot) >= 2,
            _ => true,
        };
        if !fits {
            continue;
        }
        for &rt in &rec_types {
            let appliance = matches!(
                (task, rt),
                (TaskType::PickCleanThenPlaceInRecep, "SinkBasin" | "BathtubBasin")
                    | (TaskType::PickHeatThenPlaceInRecep, "Microwave")
                    | (TaskType::PickCoolThenPlaceInRecep, "Fridge")
            );
            if !appliance && t.can_contain(rt, ot) && !already_in(ot, rt) {
                out.push((ot.to_string(), rt.to_string()));
            }
        }
    }
    out
}

fn render(task: TaskType, d: &Draft, target: &(String, String), template: usize, seed: u64) -> String {
    let t = &*TABLES;
    let (obj, other) = target;
    let (recep, toggle) = if task == TaskType::LookAtObjInLight { ("", other.as_str()) } else { (other.as_str(), "") };
    let sentence =
        task.templates()[template].replace("{obj}", &obj.to_lowercase()).replace("{recep}", &recep.to_lowercase()).replace("{toggle}", &toggle.to_lowercase());
    let otypes: std::collections::BTreeSet<&str> = d.objs.iter().map(|o| o.ty.as_str()).collect();
    let rtypes: std::collections::BTreeSet<&str> = d.receps.iter().map(|r| r.ty.as_str()).collect();
    let mut s = String::new();
    let _ = writeln!(s, "; ALFWorld scene generated by learnact's scene generator (seed {seed}).");
    let _ = writeln!(s, "; task: {sentence}");
    let _ = writeln!(s, "; task_type: {}", task.id());
    let _ = writeln!(s, "; room: {}", d.room);
    let _ = writeln!(s, "(define (problem scene_{seed})\n(:domain alfred)\n(:objects\nagent1 - agent");
    for ot in &otypes {
        let _ = writeln!(s, "{ot} - object");
    }
    for ot in &otypes {
        let _ = writeln!(s, "{ot}Type - otype");
    }
    for rt in &rtypes {
        let _ = writeln!(s, "{rt}Type - rtype");
    }
    for o in &d.objs {
        let _ = writeln!(s, "{} - object", mangle(&o.id));
    }
    for r in &d.receps {
        let _ = writeln!(s, "{} - receptacle", mangle(&r.id));
    }
    let mut locs: Vec<String> = d.locs.iter().chain(std::iter::once(&d.start)).map(|l| mangle(l)).collect();
    locs.sort();
    for l in &locs {
        let _ = writeln!(s, "{l} - location");
    }
    s.push_str(")\n(:init\n(= (total-cost) 0)\n");
    for rt in &rtypes {
        for ot in &otypes {
            if t.can_contain(rt, ot) {
                let _ = writeln!(s, "(canContain {rt}Type {ot}Type)");
            }
        }
    }
    for r in &d.receps {
        let _ = writeln!(s, "(receptacleType {} {}Type)", mangle(&r.id), r.ty);
    }
    for o in &d.objs {
        let _ = writeln!(s, "(objectType {} {}Type)", mangle(&o.id), o.ty);
    }
    for o in &d.objs {
        if has(&t.movable_receptacles, &o.ty) {
            let _ = writeln!(s, "(isReceptacleObject {})", mangle(&o.id));
        }
    }
    for r in &d.receps {
        if r.openable {
            let _ = writeln!(s, "(openable {})", mangle(&r.id));
        }
    }
    let _ = writeln!(s, "(atLocation agent1 {})", mangle(&d.start));
    for o in &d.objs {
        let id = mangle(&o.id);
        for (pred, list) in
            [("cleanable", &t.cleanable), ("heatable", &t.heatable), ("coolable", &t.coolable), ("toggleable", &t.toggleable), ("sliceable", &t.sliceable)]
        {
            if has(list, &o.ty) {
                let _ = writeln!(s, "({pred} {id})");
            }
        }
        if !is_lamp(&o.ty) {
            let _ = writeln!(s, "(pickupable {id})");
        }
        // ALFRED marks what starts in a fridge as already cool.
        if d.receps[o.recep].ty == "Fridge" && has(&t.coolable, &o.ty) {
            let _ = writeln!(s, "(isCool {id})");
        }
    }
    for o in &d.objs {
        let _ = writeln!(s, "(inReceptacle {} {})", mangle(&o.id), mangle(&d.receps[o.recep].id));
    }
    for r in &d.receps {
        let _ = writeln!(s, "(receptacleAtLocation {} {})", mangle(&r.id), mangle(&d.locs[r.loc]));
    }
    for o in &d.objs {
        let _ = writeln!(s, "(objectAtLocation {} {})", mangle(&o.id), mangle(&d.locs[d.receps[o.recep].loc]));
    }
    s.push_str(")\n");
    let goal = GOALS[task.id()].pddl.replace("{obj}", obj).replace("{recep}", recep).replace("{toggle}", toggle);
    s.push_str(goal.trim_start());
    s.push_str("\n)\n");
    s
}

/// The seed of scene `index` (1-based) of a task type.
pub fn scene_seed(task: TaskType, index: usize) -> u64 {
    let base = TaskType::ALL.iter().position(|&t| t == task).unwrap_or(0) as u64;
    1_000 * (base + 1) + index as u64
}

/// Generates scene `index` of `task`: a solvable scene whose goal does not hold at the start.
pub fn generate_scene(task: TaskType, index: usize) -> String {
    let seed = scene_seed(task, index);
    let mut rng = fastrand::Rng::with_seed(seed);
    loop {
        let d = draft(task, &mut rng);
        let cands = task_candidates(task, &d);
        if cands.is_empty() {
            continue;
        }
        let target = &cands[rng.usize(0..cands.len())];
        let template = rng.usize(0..2);
        let text = render(task, &d, target, template, seed);
        let Ok(game) = load_game_text("generated", &text) else { continue };
        if game.goal.holds(&game.entities, &game.initial) {
            continue;
        }
        if solver::solve(&game, Grammar::V035, 300_000).is_some() {
            return text;
        }
    }
}

/// The file name (without `.pddl`) of scene `index` of `task`: `heat-07`.
pub fn scene_name(task: TaskType, index: usize) -> String {
    format!("{}-{index:02}", task.short())
}
