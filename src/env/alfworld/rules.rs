//! The rules of ALFWorld's ALFRED domain (`alfworld/data/alfred.pddl` as Fast Downward grounds
//! it): the dynamic state, which actions are applicable, what they change, and the admissible
//! command list.
//!
//! Every command the game could ever accept is known when the game is loaded (the "universe"),
//! each with its text and its rank in sorted order. A step looks its (stripped) text up in one
//! hash map and checks the action's preconditions; the admissible list is the applicable actions'
//! ranks, sorted. Nothing is parsed or formatted per step except the feedback sentence.

use rustc_hash::FxHashMap;

use super::entities::Entities;
use super::grammar::Grammar;

pub const FLAG_HOT: u8 = 1;
pub const FLAG_COOL: u8 = 2;
pub const FLAG_CLEAN: u8 = 4;
pub const FLAG_ON: u8 = 8;
pub const FLAG_TOGGLED: u8 = 16;
pub const FLAG_SLICED: u8 = 32;

pub fn flag_of(pred: &str) -> Option<u8> {
    Some(match pred {
        "ishot" => FLAG_HOT,
        "iscool" => FLAG_COOL,
        "isclean" => FLAG_CLEAN,
        "ison" => FLAG_ON,
        "istoggled" => FLAG_TOGGLED,
        "issliced" => FLAG_SLICED,
        _ => return None,
    })
}

/// What changes while a game is played. Object, receptacle and location numbers are indices into
/// the game's tables (id order).
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct State {
    pub agent_location: Option<usize>,
    /// Objects the agent holds (`holds`), sorted. `holds_any` is its own fact in the domain.
    pub held: Vec<usize>,
    pub holds_any: bool,
    /// `inReceptacle`: the objects in each receptacle, sorted.
    pub contents: Vec<Vec<usize>>,
    /// `objectAtLocation`: the locations of each object, sorted.
    pub object_locations: Vec<Vec<usize>>,
    /// `not_inreceptacle` facts. Fast Downward reports a pickup's delete effect as a negated atom
    /// and TextWorld stores it as a fact; a later put into another receptacle at the same place
    /// leaves it standing, and `look` then lists the object as lying "next to" the receptacles.
    pub not_in: Vec<(usize, usize)>,
    pub opened: Vec<bool>,
    /// isHot, isCool, isClean, isOn, isToggled, isSliced bits per object.
    pub flags: Vec<u8>,
}

impl State {
    pub fn empty(receptacles: usize, objects: usize) -> State {
        State {
            agent_location: None,
            held: Vec::new(),
            holds_any: false,
            contents: vec![Vec::new(); receptacles],
            object_locations: vec![Vec::new(); objects],
            not_in: Vec::new(),
            opened: vec![false; receptacles],
            flags: vec![0; objects],
        }
    }

    pub fn contains(&self, r: usize, o: usize) -> bool {
        self.contents[r].binary_search(&o).is_ok()
    }

    pub fn put_in(&mut self, o: usize, r: usize) {
        if let Err(i) = self.contents[r].binary_search(&o) {
            self.contents[r].insert(i, o);
        }
    }

    pub fn add_object_location(&mut self, o: usize, l: usize) {
        if let Err(i) = self.object_locations[o].binary_search(&l) {
            self.object_locations[o].insert(i, l);
        }
    }

    pub fn holds(&self, o: usize) -> bool {
        self.held.contains(&o)
    }
}

/// One grounded action of the domain (the parameters that matter for its text and effect).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Act {
    Look,
    Inventory,
    Help,
    Goto(usize),
    Open(usize),
    Close(usize),
    Take(usize, usize),
    Put(usize, usize),
    Heat(usize, usize),
    Cool(usize, usize),
    Clean(usize, usize),
    Use(usize),
    ExamineReceptacle(usize),
    ExamineObject(usize),
    Slice(usize, usize),
}

/// All commands a game can ever accept, per grammar.
#[derive(Debug, Default)]
pub struct Universe {
    /// Command text → action, for each grammar.
    lookup: [FxHashMap<Box<str>, Act>; 2],
    /// Action → rank of its text in sorted order, and the texts by rank, for each grammar.
    rank: [FxHashMap<Act, u32>; 2],
    sorted: [Vec<Box<str>>; 2],
}

fn gi(g: Grammar) -> usize {
    match g {
        Grammar::V035 => 0,
        Grammar::V042 => 1,
    }
}

/// The command text of an action (`alfred.twl2` templates).
pub fn command_text(entities: &Entities, act: Act, grammar: Grammar) -> String {
    let r = |r: usize| entities.recep_name(r);
    let o = |o: usize| entities.object_name(o);
    match act {
        Act::Look => "look".into(),
        Act::Inventory => "inventory".into(),
        Act::Help => "help".into(),
        Act::Goto(x) => format!("go to {}", r(x)),
        Act::Open(x) => format!("open {}", r(x)),
        Act::Close(x) => format!("close {}", r(x)),
        Act::Take(a, b) => format!("take {} from {}", o(a), r(b)),
        Act::Put(a, b) => match grammar {
            Grammar::V035 => format!("put {} in/on {}", o(a), r(b)),
            Grammar::V042 => format!("move {} to {}", o(a), r(b)),
        },
        Act::Heat(a, b) => format!("heat {} with {}", o(a), r(b)),
        Act::Cool(a, b) => format!("cool {} with {}", o(a), r(b)),
        Act::Clean(a, b) => format!("clean {} with {}", o(a), r(b)),
        Act::Use(a) => format!("use {}", o(a)),
        Act::ExamineReceptacle(x) => format!("examine {}", r(x)),
        Act::ExamineObject(x) => format!("examine {}", o(x)),
        Act::Slice(a, b) => format!("slice {} with {}", o(a), o(b)),
    }
}

impl Universe {
    /// Every action whose static preconditions can hold in this game.
    pub fn build(entities: &Entities, initial: &State) -> Universe {
        let mut acts = vec![Act::Look, Act::Inventory, Act::Help];
        let held0 = &initial.held;
        let can_hold = |o: usize| entities.objects[o].pickupable || held0.contains(&o);
        for (r, info) in entities.receptacles.iter().enumerate() {
            if info.location.is_none() {
                continue;
            }
            acts.push(Act::Goto(r));
            acts.push(Act::ExamineReceptacle(r));
            if info.openable {
                acts.push(Act::Open(r));
                acts.push(Act::Close(r));
            }
            for (o, oi) in entities.objects.iter().enumerate() {
                if oi.pickupable {
                    acts.push(Act::Take(o, r));
                }
                if can_hold(o) {
                    if entities.can_contain(r, o) {
                        acts.push(Act::Put(o, r));
                    }
                    if oi.heatable && info.microwave {
                        acts.push(Act::Heat(o, r));
                    }
                    if oi.coolable && info.fridge {
                        acts.push(Act::Cool(o, r));
                    }
                    if oi.cleanable && info.sinkbasin {
                        acts.push(Act::Clean(o, r));
                    }
                }
            }
        }
        for (o, oi) in entities.objects.iter().enumerate() {
            if oi.toggleable {
                acts.push(Act::Use(o));
            }
            if can_hold(o) {
                acts.push(Act::ExamineObject(o));
            }
            if oi.sliceable {
                for (k, ki) in entities.objects.iter().enumerate() {
                    if ki.sharp && can_hold(k) {
                        acts.push(Act::Slice(o, k));
                    }
                }
            }
        }
        let mut u = Universe::default();
        for grammar in [Grammar::V035, Grammar::V042] {
            let g = gi(grammar);
            let mut texts: Vec<(Box<str>, Act)> = acts.iter().map(|&a| (command_text(entities, a, grammar).into_boxed_str(), a)).collect();
            for (t, a) in &texts {
                // Two actions with one text: the engine runs the first it grounded.
                u.lookup[g].entry(t.clone()).or_insert(*a);
            }
            texts.sort_by(|a, b| a.0.cmp(&b.0));
            let mut sorted: Vec<Box<str>> = Vec::with_capacity(texts.len());
            for (t, a) in texts {
                if sorted.last() != Some(&t) {
                    sorted.push(t);
                }
                u.rank[g].insert(a, (sorted.len() - 1) as u32);
            }
            u.sorted[g] = sorted;
        }
        u
    }

    pub fn lookup(&self, grammar: Grammar, text: &str) -> Option<Act> {
        self.lookup[gi(grammar)].get(text).copied()
    }

    pub fn rank(&self, grammar: Grammar, act: Act) -> Option<u32> {
        self.rank[gi(grammar)].get(&act).copied()
    }

    pub fn text(&self, grammar: Grammar, rank: u32) -> &str {
        &self.sorted[gi(grammar)][rank as usize]
    }
}

impl Entities {
    fn here(&self, state: &State, r: usize) -> bool {
        state.agent_location.is_some() && self.receptacles[r].location == state.agent_location
    }

    fn reachable_inside(&self, state: &State, r: usize) -> bool {
        !self.receptacles[r].openable || state.opened[r]
    }

    /// Whether `act` is applicable in `state` (its PDDL preconditions).
    pub fn applicable(&self, state: &State, act: Act, grammar: Grammar) -> bool {
        match act {
            Act::Look => state.agent_location.is_some(),
            Act::Inventory => true,
            Act::Help => grammar == Grammar::V042,
            // Fast Downward drops the self-move, so a receptacle at the current location cannot
            // be gone to.
            Act::Goto(r) => state.agent_location.is_some() && self.receptacles[r].location.is_some() && self.receptacles[r].location != state.agent_location,
            Act::Open(r) => self.receptacles[r].openable && self.here(state, r) && !state.opened[r],
            Act::Close(r) => self.receptacles[r].openable && self.here(state, r) && state.opened[r],
            Act::Take(o, r) => self.objects[o].pickupable && self.here(state, r) && state.contains(r, o) && !state.holds_any && self.reachable_inside(state, r),
            Act::Put(o, r) => state.holds(o) && self.here(state, r) && self.reachable_inside(state, r) && self.can_contain(r, o),
            Act::Heat(o, r) => self.objects[o].heatable && self.receptacles[r].microwave && self.here(state, r) && state.holds(o),
            Act::Cool(o, r) => self.objects[o].coolable && self.receptacles[r].fridge && self.here(state, r) && state.holds(o),
            Act::Clean(o, r) => self.objects[o].cleanable && self.receptacles[r].sinkbasin && self.here(state, r) && state.holds(o),
            Act::Use(o) => self.objects[o].toggleable && state.agent_location.is_some_and(|l| self.receptacles_at[l].iter().any(|&r| state.contains(r, o))),
            Act::ExamineReceptacle(r) => self.here(state, r),
            // The domain also allows objects inside a visible receptacle, but its
            // `(exists (?l - location, ?r - receptacle) ...)` has a stray comma that makes Fast
            // Downward read the type `location,`, which nothing has: only the held object counts.
            Act::ExamineObject(o) => state.holds(o),
            Act::Slice(co, ko) => {
                self.objects[co].sliceable
                    && self.objects[ko].sharp
                    && state.holds(ko)
                    && state.agent_location.is_some_and(|l| state.object_locations[co].contains(&l))
            }
        }
    }

    /// Applies an applicable action's effects.
    pub fn apply(&self, state: &mut State, act: Act) {
        match act {
            Act::Goto(r) => state.agent_location = self.receptacles[r].location,
            Act::Open(r) => state.opened[r] = true,
            Act::Close(r) => state.opened[r] = false,
            Act::Take(o, r) => {
                if let Ok(i) = state.contents[r].binary_search(&o) {
                    state.contents[r].remove(i);
                }
                if !state.not_in.contains(&(o, r)) {
                    state.not_in.push((o, r));
                }
                if let Err(i) = state.held.binary_search(&o) {
                    state.held.insert(i, o);
                }
                state.holds_any = true;
                if let Some(l) = state.agent_location {
                    state.object_locations[o].retain(|&x| x != l);
                }
            }
            Act::Put(o, r) => {
                state.put_in(o, r);
                state.not_in.retain(|&x| x != (o, r));
                if let Some(l) = state.agent_location {
                    state.add_object_location(o, l);
                }
                state.held.retain(|&x| x != o);
                state.holds_any = false;
            }
            Act::Heat(o, _) => state.flags[o] = (state.flags[o] | FLAG_HOT) & !FLAG_COOL,
            Act::Cool(o, _) => state.flags[o] = (state.flags[o] | FLAG_COOL) & !FLAG_HOT,
            Act::Clean(o, _) => state.flags[o] |= FLAG_CLEAN,
            Act::Use(o) => state.flags[o] = (state.flags[o] ^ FLAG_ON) | FLAG_TOGGLED,
            Act::Slice(co, _) => state.flags[co] |= FLAG_SLICED,
            Act::Look | Act::Inventory | Act::Help | Act::ExamineReceptacle(_) | Act::ExamineObject(_) => {}
        }
    }

    /// Calls `f` with every applicable action (in no particular order, possibly with repeats).
    pub fn for_each_applicable(&self, state: &State, grammar: Grammar, mut f: impl FnMut(Act)) {
        f(Act::Inventory);
        if grammar == Grammar::V042 {
            f(Act::Help);
        }
        let Some(here) = state.agent_location else { return };
        f(Act::Look);
        for (r, info) in self.receptacles.iter().enumerate() {
            if info.location.is_some() && info.location != Some(here) {
                f(Act::Goto(r));
            }
        }
        for &r in &self.receptacles_at[here] {
            let info = &self.receptacles[r];
            f(Act::ExamineReceptacle(r));
            if info.openable {
                f(if state.opened[r] { Act::Close(r) } else { Act::Open(r) });
            }
            let inside = self.reachable_inside(state, r);
            for &o in &state.contents[r] {
                if self.objects[o].toggleable {
                    f(Act::Use(o));
                }
                if inside && !state.holds_any && self.objects[o].pickupable {
                    f(Act::Take(o, r));
                }
            }
            for &o in &state.held {
                if inside && self.can_contain(r, o) {
                    f(Act::Put(o, r));
                }
                let oi = &self.objects[o];
                if oi.heatable && info.microwave {
                    f(Act::Heat(o, r));
                }
                if oi.coolable && info.fridge {
                    f(Act::Cool(o, r));
                }
                if oi.cleanable && info.sinkbasin {
                    f(Act::Clean(o, r));
                }
            }
        }
        for &o in &state.held {
            f(Act::ExamineObject(o));
            if self.objects[o].sharp {
                for (co, ci) in self.objects.iter().enumerate() {
                    if ci.sliceable && state.object_locations[co].contains(&here) {
                        f(Act::Slice(co, o));
                    }
                }
            }
        }
    }
}
