//! The sentences of the real engine (`alfred.twl2` as TextWorld's grammar derives them): lists
//! with ", and" and "nothing", the indefinite article "a" for everything, lists in id order,
//! the examine, look, inventory and action feedback texts, and the reset text.

use std::fmt::Write;

use super::game::Game;
use super::grammar::Grammar;
use super::rules::{Act, State, FLAG_CLEAN, FLAG_COOL, FLAG_HOT, FLAG_SLICED, FLAG_TOGGLED};

/// The header `reset()` puts before the room description; harnesses strip it.
pub const WELCOME: &str = "-= Welcome to TextWorld, ALFRED! =-";

/// What the 0.4.2 grammar's `help` prints (its leading newline dropped, as the engine prints it).
pub const HELP_042: &str = include_str!("../../../envs/alfworld/help-0.4.2.txt");

pub const NOTHING_HAPPENS: &str = "Nothing happens.";

/// TextWorld's `display_list`: "nothing", "a X", "a X, and a Y", "a X, a Y, and a Z".
pub fn write_list<'a>(out: &mut String, items: impl ExactSizeIterator<Item = &'a str>, article: bool) {
    let n = items.len();
    if n == 0 {
        out.push_str("nothing");
        return;
    }
    for (i, item) in items.enumerate() {
        if i > 0 {
            out.push_str(if i + 1 == n { ", and " } else { ", " });
        }
        if article {
            out.push_str("a ");
        }
        out.push_str(item);
    }
}

impl Game {
    /// `examineReceptacle.feedback`.
    pub fn write_examine_receptacle(&self, out: &mut String, state: &State, r: usize) {
        let name = self.entities.recep_name(r);
        let openable = self.entities.receptacles[r].openable;
        if openable && !state.opened[r] {
            let _ = write!(out, "The {name} is closed.");
            return;
        }
        if openable {
            let _ = write!(out, "The {name} is open. In it, you see ");
        } else {
            let _ = write!(out, "On the {name}, you see ");
        }
        write_list(out, state.contents[r].iter().map(|&o| self.entities.object_name(o)), true);
        out.push('.');
    }

    /// `look.feedback`. In the reset text (`intro`) the location is not bound, so a start
    /// location without receptacles lists every receptacle; the `look` action lists none.
    pub fn write_look(&self, out: &mut String, state: &State, intro: bool) {
        let here: &[usize] = match state.agent_location {
            Some(l) => &self.entities.receptacles_at[l],
            None => &[],
        };
        if here.is_empty() {
            out.push_str("You are in the middle of a room. Looking quickly around you, you see ");
            if intro {
                let all: Vec<&str> = (0..self.entities.receptacles.len())
                    .filter(|&r| self.entities.receptacles[r].location.is_some())
                    .map(|r| self.entities.recep_name(r))
                    .collect();
                write_list(out, all.into_iter(), true);
            } else {
                out.push_str("nothing");
            }
            out.push('.');
            return;
        }
        out.push_str("You are facing the ");
        write_list(out, here.iter().map(|&r| self.entities.recep_name(r)), false);
        out.push_str(". Next to it, you see ");
        // Objects at this location with a `not_inreceptacle` fact for a receptacle here: one
        // entry per (object, receptacle) pair, objects first, both in id order.
        // Receptacles are here, so the agent is at a location.
        let Some(l) = state.agent_location else { return };
        let mut floor: Vec<&str> = Vec::new();
        if !state.not_in.is_empty() {
            for (o, locs) in state.object_locations.iter().enumerate() {
                if !locs.contains(&l) {
                    continue;
                }
                for &r in here {
                    if state.not_in.contains(&(o, r)) {
                        floor.push(self.entities.object_name(o));
                    }
                }
            }
        }
        write_list(out, floor.into_iter(), true);
        out.push('.');
    }

    /// `examineObject.feedback`: the first rule whose condition holds.
    pub fn write_examine_object(&self, out: &mut String, state: &State, o: usize) {
        let name = self.entities.object_name(o);
        let info = &self.entities.objects[o];
        if info.receptacle_object {
            let _ = write!(out, "This is a normal {name}. In it, you see ");
            let inner: Vec<&str> =
                self.entities.in_receptacle_object.iter().filter(|&&(_, outer)| outer == o).map(|&(i, _)| self.entities.object_name(i)).collect();
            write_list(out, inner.into_iter(), true);
            out.push('.');
            return;
        }
        let f = state.flags[o];
        let (hot, cool, clean, sliced) = (f & FLAG_HOT != 0, f & FLAG_COOL != 0, f & FLAG_CLEAN != 0, f & FLAG_SLICED != 0);
        let text = if clean && hot && sliced {
            "This is a hot and clean sliced {}."
        } else if clean && cool && sliced {
            "This is a cool and clean sliced {}."
        } else if clean && sliced {
            "This is a clean sliced {}."
        } else if hot && sliced {
            "This is a hot sliced {}."
        } else if cool && sliced {
            "This is a cool sliced {}."
        } else if clean && hot {
            "This is a hot and clean {}."
        } else if clean && cool {
            "This is a cool and clean {}."
        } else if hot {
            "This is a hot {}."
        } else if clean {
            "This is a clean {}."
        } else if cool {
            "This is a cold {}."
        } else if info.toggleable && f & FLAG_TOGGLED != 0 {
            "This {} is on."
        } else if info.sliceable && sliced {
            // (`toggleable & not_istoggled` never holds: nothing ever removes isToggled.)
            "This is a sliced {}."
        } else {
            "There's nothing special about {}."
        };
        let (a, b) = text.split_once("{}").unwrap_or((text, ""));
        out.push_str(a);
        out.push_str(name);
        out.push_str(b);
    }

    pub fn write_inventory(&self, out: &mut String, state: &State) {
        if state.holds_any {
            out.push_str("You are carrying: ");
            write_list(out, state.held.iter().map(|&o| self.entities.object_name(o)), true);
            out.push('.');
        } else {
            out.push_str("You are not carrying anything.");
        }
    }

    /// The feedback of an action, derived from the state after its effects, as the engine does.
    pub fn write_feedback(&self, out: &mut String, state: &State, act: Act, grammar: Grammar) {
        let r = |r: usize| self.entities.recep_name(r);
        let o = |o: usize| self.entities.object_name(o);
        match act {
            Act::Look => self.write_look(out, state, false),
            Act::Inventory => self.write_inventory(out, state),
            Act::Help => out.push_str(HELP_042),
            Act::Goto(x) => {
                match grammar {
                    Grammar::V035 => {
                        // Every receptacle one can go to has a location.
                        if let Some(l) = self.entities.receptacles[x].location {
                            let _ = write!(out, "You arrive at {}. ", self.entities.location_name(l));
                        }
                    }
                    Grammar::V042 => {
                        let _ = write!(out, "You arrive at {}. ", r(x));
                    }
                }
                self.write_examine_receptacle(out, state, x);
            }
            Act::Open(x) => {
                let _ = write!(out, "You open the {}. ", r(x));
                self.write_examine_receptacle(out, state, x);
            }
            Act::Close(x) => {
                let _ = write!(out, "You close the {}.", r(x));
            }
            Act::Take(a, b) => {
                let _ = write!(out, "You pick up the {} from the {}.", o(a), r(b));
            }
            Act::Put(a, b) => {
                let _ = match grammar {
                    Grammar::V035 => write!(out, "You put the {} in/on the {}.", o(a), r(b)),
                    Grammar::V042 => write!(out, "You move the {} to the {}.", o(a), r(b)),
                };
            }
            Act::Heat(a, b) => {
                let _ = write!(out, "You heat the {} using the {}.", o(a), r(b));
            }
            Act::Cool(a, b) => {
                let _ = write!(out, "You cool the {} using the {}.", o(a), r(b));
            }
            Act::Clean(a, b) => {
                let _ = write!(out, "You clean the {} using the {}.", o(a), r(b));
            }
            // The rule is keyed on isToggled, which the action always sets: never "turn off".
            Act::Use(a) => {
                let _ = write!(out, "You turn on the {}.", o(a));
            }
            Act::ExamineReceptacle(x) => self.write_examine_receptacle(out, state, x),
            Act::ExamineObject(x) => self.write_examine_object(out, state, x),
            Act::Slice(a, b) => {
                let _ = write!(out, "You sliced the {} with the {}.", o(a), o(b));
            }
        }
    }

    /// The reset text without the welcome header: room description, blank line, task.
    pub fn intro_without_header(&self, state: &State) -> String {
        let mut out = String::with_capacity(512);
        self.write_look(&mut out, state, true);
        out.push_str("\n\nYour task is to: ");
        out.push_str(&self.task);
        out.push('.');
        out
    }
}
