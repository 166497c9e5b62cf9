//! An oracle solver for our scenes: breadth-first search over the game's own state, restricted
//! to the objects and receptacles the goal can involve. It proves a scene solvable; the plan it
//! returns is replayed through the environment in the tests, so a wrong pruning can only make it
//! fail to find a plan, never report a false one.

use std::collections::VecDeque;

use rustc_hash::FxHashMap;

use super::game::Game;
use super::grammar::Grammar;
use super::rules::{command_text, Act, State};

/// Finds a shortest plan (in the pruned action set) as commands of `grammar`, exploring at most
/// `max_states` states.
pub fn solve(game: &Game, grammar: Grammar, max_states: usize) -> Option<Vec<String>> {
    let plan = solve_acts(game, max_states)?;
    Some(plan.into_iter().map(|a| command_text(&game.entities, a, grammar)).collect())
}

/// The search itself. Arriving at a receptacle also opens every closed openable receptacle
/// there, and nothing is ever closed, so whether something is open never matters again and the
/// search key leaves it out.
pub fn solve_acts(game: &Game, max_states: usize) -> Option<Vec<Act>> {
    let named = game.goal.constants();
    let relevant_obj: Vec<bool> = game.entities.objects.iter().map(|o| o.types.iter().any(|t| named.contains(t))).collect();
    let mut relevant_rec: Vec<bool> = game
        .entities
        .receptacles
        .iter()
        .map(|r| r.location.is_some() && (r.microwave || r.fridge || r.sinkbasin || r.types.iter().any(|t| named.contains(t))))
        .collect();
    for (r, os) in game.initial.contents.iter().enumerate() {
        if os.iter().any(|&o| relevant_obj[o]) && game.entities.receptacles[r].location.is_some() {
            relevant_rec[r] = true;
        }
    }

    let key = |s: &State| {
        let mut k = s.clone();
        k.opened.iter_mut().for_each(|o| *o = false);
        k.not_in.clear();
        k
    };
    let start = game.initial.clone();
    if game.goal.holds(&game.entities, &start) {
        return Some(Vec::new());
    }
    // parent index and the actions that led here
    let mut nodes: Vec<(usize, Vec<Act>)> = vec![(usize::MAX, Vec::new())];
    let mut states: Vec<State> = vec![start.clone()];
    let mut seen: FxHashMap<State, usize> = FxHashMap::default();
    seen.insert(key(&start), 0);
    let mut queue = VecDeque::from([0usize]);
    while let Some(i) = queue.pop_front() {
        let state = states[i].clone();
        let mut moves: Vec<Vec<Act>> = Vec::new();
        game.entities.for_each_applicable(&state, Grammar::V035, |a| {
            let ok = match a {
                Act::Goto(r) => relevant_rec[r],
                Act::Take(o, _) | Act::Heat(o, _) | Act::Cool(o, _) | Act::Clean(o, _) | Act::Use(o) => relevant_obj[o],
                Act::Put(o, r) => relevant_obj[o] && relevant_rec[r],
                _ => false,
            };
            if ok {
                moves.push(vec![a]);
            }
        });
        for m in &mut moves {
            if let Act::Goto(r) = m[0] {
                if let Some(l) = game.entities.receptacles[r].location {
                    for &x in &game.entities.receptacles_at[l] {
                        if game.entities.receptacles[x].openable && !state.opened[x] {
                            m.push(Act::Open(x));
                        }
                    }
                }
            }
        }
        for m in moves {
            let mut next = state.clone();
            for &a in &m {
                game.entities.apply(&mut next, a);
            }
            let k = key(&next);
            if seen.contains_key(&k) {
                continue;
            }
            let id = states.len();
            seen.insert(k, id);
            let won = game.goal.holds(&game.entities, &next);
            states.push(next);
            nodes.push((i, m));
            if won {
                let mut plan = Vec::new();
                let mut at = id;
                while at != 0 {
                    let (parent, acts) = &nodes[at];
                    plan.splice(0..0, acts.iter().copied());
                    at = *parent;
                }
                return Some(plan);
            }
            if states.len() >= max_states {
                return None;
            }
            queue.push_back(id);
        }
    }
    None
}
