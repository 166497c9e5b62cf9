//! A classical planner over grounded tasks: greedy best-first search guided by the FF heuristic
//! (relaxed plans built from h_add best supporters). It proves shipped problems solvable and
//! gives reference plan lengths; it is not meant to find optimal plans.

use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap};

use super::task::{ActionId, AtomId, State, Task};

/// Why no plan was returned.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum PlanError {
    #[error("the goal cannot be reached from the initial state")]
    Unsolvable,
    #[error("no plan found within {0} expanded states")]
    Budget(usize),
}

struct Relaxed<'a> {
    task: &'a Task,
    /// For each atom, the actions that need it.
    consumers: Vec<Vec<ActionId>>,
}

impl<'a> Relaxed<'a> {
    fn new(task: &'a Task) -> Self {
        let mut consumers = vec![Vec::new(); task.atoms.len()];
        for (i, a) in task.actions.iter().enumerate() {
            for &p in &a.pre {
                consumers[p as usize].push(i as ActionId);
            }
        }
        Relaxed { task, consumers }
    }

    /// FF heuristic value of `state` and its helpful actions (relaxed-plan actions applicable
    /// in `state`), or None when the goal is relaxed-unreachable.
    fn h_ff(&self, state: &State) -> Option<(usize, Vec<ActionId>)> {
        let task = self.task;
        let n = task.atoms.len();
        let mut cost = vec![usize::MAX; n];
        let mut supporter: Vec<Option<ActionId>> = vec![None; n];
        let mut missing: Vec<usize> = task.actions.iter().map(|a| a.pre.len()).collect();
        let mut pre_cost = vec![0usize; task.actions.len()];
        let mut heap = BinaryHeap::new();
        for a in state.iter() {
            cost[a as usize] = 0;
            heap.push(Reverse((0usize, a)));
        }
        let mut ready: Vec<ActionId> = (0..task.actions.len() as ActionId).filter(|&a| missing[a as usize] == 0).collect();
        let fire = |act: ActionId,
                    pre_cost: &[usize],
                    cost: &mut Vec<usize>,
                    supporter: &mut Vec<Option<ActionId>>,
                    heap: &mut BinaryHeap<Reverse<(usize, AtomId)>>| {
            let c = pre_cost[act as usize] + 1;
            for e in task.actions[act as usize].all_adds() {
                if c < cost[e as usize] {
                    cost[e as usize] = c;
                    supporter[e as usize] = Some(act);
                    heap.push(Reverse((c, e)));
                }
            }
        };
        for act in ready.drain(..) {
            fire(act, &pre_cost, &mut cost, &mut supporter, &mut heap);
        }
        while let Some(Reverse((c, atom))) = heap.pop() {
            if c > cost[atom as usize] {
                continue;
            }
            for &act in &self.consumers[atom as usize] {
                let m = &mut missing[act as usize];
                if *m == 0 {
                    continue;
                }
                *m -= 1;
                pre_cost[act as usize] += c;
                if *m == 0 {
                    fire(act, &pre_cost, &mut cost, &mut supporter, &mut heap);
                }
            }
        }
        let mut in_plan = vec![false; task.actions.len()];
        let mut seen = vec![false; n];
        let mut stack: Vec<AtomId> = task.goal.clone();
        let mut count = 0;
        let mut helpful = Vec::new();
        while let Some(g) = stack.pop() {
            if seen[g as usize] {
                continue;
            }
            seen[g as usize] = true;
            if cost[g as usize] == usize::MAX {
                return None;
            }
            if let Some(act) = supporter[g as usize] {
                if cost[g as usize] > 0 && !in_plan[act as usize] {
                    in_plan[act as usize] = true;
                    count += 1;
                    if pre_cost[act as usize] == 0 {
                        helpful.push(act);
                    }
                    stack.extend(task.actions[act as usize].pre.iter().copied());
                }
            }
        }
        Some((count, helpful))
    }
}

/// Finds a plan by greedy best-first search; `max_expansions` bounds the work.
pub fn plan(task: &Task, max_expansions: usize) -> Result<Vec<ActionId>, PlanError> {
    plan_from(task, &task.init, max_expansions)
}

/// Greedy best-first search with two open lists, one of all successors and one of successors
/// reached by helpful actions, taken in turn with a bias towards the helpful one (as in Fast
/// Downward's "preferred operators"); this copes with the long plateaus of barman.
pub fn plan_from(task: &Task, start: &State, max_expansions: usize) -> Result<Vec<ActionId>, PlanError> {
    let relaxed = Relaxed::new(task);
    let Some((h0, helpful0)) = relaxed.h_ff(start) else {
        return Err(PlanError::Unsolvable);
    };
    let mut states: Vec<State> = vec![start.clone()];
    let mut helpful: Vec<Vec<ActionId>> = vec![helpful0];
    let mut parent: Vec<Option<(usize, ActionId)>> = vec![None];
    let mut closed: Vec<bool> = vec![false];
    let mut index: HashMap<State, usize> = HashMap::from([(start.clone(), 0)]);
    let mut open_all = BinaryHeap::new();
    let mut open_pref = BinaryHeap::new();
    let mut tie = 0usize;
    open_all.push(Reverse((h0, tie, 0usize)));
    let mut expanded = 0;
    let mut turn = 0usize;
    loop {
        // Two helpful-list pops for every plain one.
        let from_pref = turn % 3 != 2 && !open_pref.is_empty();
        turn += 1;
        let next = if from_pref { open_pref.pop() } else { open_all.pop().or_else(|| open_pref.pop()) };
        let Some(Reverse((_, _, node))) = next else { break };
        if closed[node] {
            continue;
        }
        closed[node] = true;
        if task.is_goal(&states[node]) {
            let mut plan = Vec::new();
            let mut cur = node;
            while let Some((p, a)) = parent[cur] {
                plan.push(a);
                cur = p;
            }
            plan.reverse();
            return Ok(plan);
        }
        expanded += 1;
        if expanded > max_expansions {
            return Err(PlanError::Budget(max_expansions));
        }
        let state = states[node].clone();
        let preferred = std::mem::take(&mut helpful[node]);
        for (i, act) in task.actions.iter().enumerate() {
            if !act.applicable(&state) {
                continue;
            }
            let next = task.successor(act, &state);
            if index.contains_key(&next) {
                continue;
            }
            let Some((h, help)) = relaxed.h_ff(&next) else { continue };
            let id = states.len();
            index.insert(next.clone(), id);
            states.push(next);
            helpful.push(help);
            parent.push(Some((node, i as ActionId)));
            closed.push(false);
            tie += 1;
            open_all.push(Reverse((h, tie, id)));
            if preferred.contains(&(i as ActionId)) {
                open_pref.push(Reverse((h, tie, id)));
            }
        }
    }
    Err(PlanError::Unsolvable)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::pddl::{Domain, Problem};

    #[test]
    fn plans_are_valid_and_reach_the_goal() {
        let d = Domain::parse(
            "(define (domain g) (:predicates (at ?x) (road ?x ?y) (visited ?x))
              (:action go :parameters (?a ?b) :precondition (and (at ?a) (road ?a ?b))
                :effect (and (at ?b) (visited ?b) (not (at ?a)))))",
        )
        .unwrap();
        let p = Problem::parse(
            "(define (problem p) (:domain g) (:objects a b c d)
              (:init (at a) (road a b) (road b c) (road c d) (road b a)) (:goal (and (visited d) (visited a))))",
            &d,
        )
        .unwrap();
        let task = Task::new(d, p).unwrap();
        let plan = plan(&task, 1000).unwrap();
        let mut s = task.init.clone();
        for a in &plan {
            assert!(task.actions[*a as usize].applicable(&s));
            s = task.actions[*a as usize].apply(&s);
        }
        assert!(task.is_goal(&s));
        assert_eq!(plan.len(), 5, "a b a b c d");
    }

    #[test]
    fn reports_unsolvable() {
        let d = Domain::parse("(define (domain u) (:predicates (p) (q)) (:action a :precondition (q) :effect (p)))").unwrap();
        let p = Problem::parse("(define (problem x) (:domain u) (:init) (:goal (p)))", &d).unwrap();
        assert_eq!(plan(&Task::new(d, p).unwrap(), 100), Err(PlanError::Unsolvable));
    }
}
