//! The observation after a step, kept up to date instead of written again. A large problem
//! states hundreds of facts while a step changes a handful, so the text of the previous state
//! is edited where the changed facts' sentences go: a step costs what it changed (plus moving
//! the text once), not what holds. The result is byte for byte what
//! [`StateText::render_after_step`] writes.

use super::task::{AtomId, State};
use super::text::StateText;

/// Where each atom's sentence goes in an observation after a step: its position in the
/// display order, or none when such observations leave it out.
#[derive(Debug, Clone)]
pub struct LiveLayout {
    rank: Vec<u32>,
}

const HIDDEN: u32 = u32::MAX;

impl LiveLayout {
    pub fn new(text: &StateText, atoms: usize) -> LiveLayout {
        let mut rank = vec![HIDDEN; atoms];
        for (i, &atom) in text.after_step_order().iter().enumerate() {
            if let Some(r) = rank.get_mut(atom as usize) {
                *r = i as u32;
            }
        }
        LiveLayout { rank }
    }

    fn rank(&self, atom: AtomId) -> u32 {
        self.rank.get(atom as usize).copied().unwrap_or(HIDDEN)
    }
}

/// One stated sentence: its place in the display order and where it starts in the text.
#[derive(Debug, Clone, Copy)]
struct Span {
    rank: u32,
    start: u32,
    /// The sentence's length plus the space after it.
    len: u32,
}

/// The sentences of the atoms that hold, in display order, each followed by one space (the
/// observation is the text without its last space).
#[derive(Debug, Clone)]
pub struct LiveText {
    text: String,
    spans: Vec<Span>,
}

impl LiveText {
    /// The observation of `state`, written in full.
    pub fn new(layout: &LiveLayout, text: &StateText, state: &State) -> LiveText {
        let mut live = LiveText { text: String::new(), spans: Vec::new() };
        for &atom in text.after_step_order() {
            if state.contains(atom) {
                let sentence = text.atom_text(atom);
                live.spans.push(Span { rank: layout.rank(atom), start: live.text.len() as u32, len: sentence.len() as u32 + 1 });
                live.text.push_str(sentence);
                live.text.push(' ');
            }
        }
        live
    }

    /// Brings the text to `now`, given the atoms whose truth changed.
    pub fn update(&mut self, layout: &LiveLayout, text: &StateText, changed: &[AtomId], now: &State) {
        for &atom in changed {
            let rank = layout.rank(atom);
            if rank == HIDDEN {
                continue;
            }
            let found = self.spans.binary_search_by_key(&rank, |s| s.rank);
            match (found, now.contains(atom)) {
                (Err(i), true) => {
                    let sentence = text.atom_text(atom);
                    let start = self.spans.get(i).map_or(self.text.len(), |s| s.start as usize);
                    let len = sentence.len() as u32 + 1;
                    self.text.insert(start, ' ');
                    self.text.insert_str(start, sentence);
                    for s in &mut self.spans[i..] {
                        s.start += len;
                    }
                    self.spans.insert(i, Span { rank, start: start as u32, len });
                }
                (Ok(i), false) => {
                    let Span { start, len, .. } = self.spans.remove(i);
                    self.text.replace_range(start as usize..(start + len) as usize, "");
                    for s in &mut self.spans[i..] {
                        s.start -= len;
                    }
                }
                // Already as it should be (a state given without its history).
                _ => {}
            }
        }
    }

    pub fn as_str(&self) -> &str {
        self.text.strip_suffix(' ').unwrap_or(&self.text)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::catalog::{self, Selection};
    use crate::env::Dialect;

    /// Walks a pseudo-random path through a shipped problem in both dialects and compares the
    /// edited text with the text written in full at every step.
    #[test]
    fn the_edited_text_is_the_text_written_in_full() {
        for env in ["blockworld", "gripper", "barman", "tyreworld"] {
            for dialect in [Dialect::Clean, Dialect::Learnact] {
                let opened = catalog::open(&Selection { env: Some(env.into()), dialect, ..Default::default() }).unwrap();
                let world = opened.pddl().unwrap();
                let task = &world.task;
                let layout = LiveLayout::new(&world.text, task.atoms.len());
                let mut state = task.init.clone();
                let mut live = LiveText::new(&layout, &world.text, &state);
                let mut rng = fastrand::Rng::with_seed(7);
                for step in 0..200 {
                    let applicable: Vec<_> = task.applicable(&state).collect();
                    if applicable.is_empty() {
                        break;
                    }
                    let next = task.actions[applicable[rng.usize(0..applicable.len())] as usize].apply(&state);
                    let changed = state.changed_atoms(&next);
                    state = next;
                    live.update(&layout, &world.text, &changed, &state);
                    assert_eq!(live.as_str(), world.text.render_after_step(&state, 0), "{env} {dialect} step {step}");
                }
            }
        }
    }
}
