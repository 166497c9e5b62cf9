//! How the scripted model plays the household game from its text: it reads the task sentence,
//! the receptacles the opening lists, and what every earlier observation said (what lies where,
//! what is closed, what it holds), and picks the next one or two basic actions the way a
//! methodical person would: find the object, take it, clean, heat or cool it, and put it where
//! the task says, or switch on the lamp.

use std::collections::{BTreeMap, BTreeSet};

use super::repertoire::split_call;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Put,
    Clean,
    Heat,
    Cool,
    Look,
    PutTwo,
}

#[derive(Debug, Clone, PartialEq, Eq)]
struct Task {
    kind: Kind,
    object: String,
    /// The receptacle type, or the lamp type for a look task.
    target: String,
}

fn parse_task(goal: &str) -> Option<Task> {
    let g = goal.trim().trim_end_matches('.').trim_start_matches("Your task is to: ");
    let words: Vec<&str> = g.split_whitespace().collect();
    let last = |w: &[&str]| w.last().map(|s| s.to_string());
    let task = |kind, object: &str, target: Option<String>| Some(Task { kind, object: object.to_string(), target: target? });
    match words.as_slice() {
        ["put", "a", "clean", o, _, ..] => task(Kind::Clean, o, last(&words)),
        ["put", "a", "hot", o, _, ..] => task(Kind::Heat, o, last(&words)),
        ["put", "a", "cool", o, _, ..] => task(Kind::Cool, o, last(&words)),
        ["clean", "some", o, ..] => task(Kind::Clean, o, last(&words)),
        ["heat", "some", o, ..] => task(Kind::Heat, o, last(&words)),
        ["cool", "some", o, ..] => task(Kind::Cool, o, last(&words)),
        ["put", "two", o, ..] | ["find", "two", o, ..] => task(Kind::PutTwo, o, last(&words)),
        ["look", "at", o, "under", "the", l] | ["examine", "the", o, "with", "the", l] => task(Kind::Look, o, Some(l.to_string())),
        ["put", "a" | "some", o, _, ..] => task(Kind::Put, o, last(&words)),
        _ => None,
    }
}

/// `apple 1` → `apple`.
fn kind_of(name: &str) -> &str {
    name.rsplit_once(' ').map(|(t, n)| if n.chars().all(|c| c.is_ascii_digit()) { t } else { name }).unwrap_or(name)
}

/// `a apple 1, a mug 2, and a knife 1` → names.
fn items(list: &str) -> Vec<String> {
    let list = list.trim().trim_end_matches('.');
    if list == "nothing" {
        return vec![];
    }
    list.replace(", and ", ", ")
        .replace(" and a ", ", a ")
        .split(", ")
        .map(|s| s.trim().trim_start_matches("a ").trim_start_matches("an ").to_string())
        .filter(|s| !s.is_empty())
        .collect()
}

#[derive(Debug, Default)]
struct Memory {
    receptacles: Vec<String>,
    contents: BTreeMap<String, Vec<String>>,
    visited: BTreeSet<String>,
    closed: BTreeSet<String>,
    at: Option<String>,
    holding: Option<String>,
    treated: bool,
    placed: BTreeSet<String>,
}

impl Memory {
    fn read_contents(&mut self, observation: &str) {
        for prep in ["On the ", "In the ", "In it, you see "] {
            let mut rest = observation;
            while let Some(i) = rest.find(prep) {
                rest = &rest[i + prep.len()..];
                if prep == "In it, you see " {
                    if let Some(at) = self.at.clone() {
                        let end = rest.find('.').unwrap_or(rest.len());
                        self.contents.insert(at, items(&rest[..end]));
                    }
                    continue;
                }
                if let Some((recep, after)) = rest.split_once(", you see ") {
                    let end = after.find('.').unwrap_or(after.len());
                    self.contents.insert(recep.to_string(), items(&after[..end]));
                }
            }
        }
    }

    fn apply(&mut self, call: &str, observation: &str, task: &Task) {
        let Some((name, args)) = split_call(call) else { return };
        let args: Vec<String> = args.iter().map(|a| a.trim_matches(['\'', '"']).to_string()).collect();
        let arg = |i: usize| args.get(i).cloned().unwrap_or_default();
        // A failed learned call still says where it left us.
        if let Some((_, state)) = observation.split_once("Current state: ") {
            if let Some(rest) = state.split_once("You are facing the ").map(|(_, r)| r) {
                let at = rest.split(['.', ',']).next().unwrap_or("").trim().to_string();
                if state.contains(&format!("The {at} is closed")) {
                    self.closed.insert(at.clone());
                }
                self.visited.insert(at.clone());
                self.at = Some(at);
            }
            return;
        }
        if observation.starts_with("Nothing happens") {
            // The game refuses to go where you already are.
            if name == "goto" {
                self.at = Some(arg(0));
            }
            return;
        }
        if observation.contains("not valid") {
            return;
        }
        match name.as_str() {
            "goto" => {
                let r = arg(0);
                self.visited.insert(r.clone());
                self.at = Some(r.clone());
                if observation.contains(&format!("The {r} is closed")) {
                    self.closed.insert(r);
                } else {
                    self.read_contents(observation);
                }
            }
            "open" => {
                self.closed.remove(&arg(0));
                self.read_contents(observation);
            }
            "take" => {
                self.holding = Some(arg(0));
                self.treated = false;
                if let Some(c) = self.contents.get_mut(&arg(1)) {
                    c.retain(|o| *o != arg(0));
                }
            }
            "put" => {
                let (o, r) = (arg(0), arg(1));
                self.holding = None;
                if kind_of(&r) == task.target {
                    self.placed.insert(o.clone());
                }
                self.contents.entry(r).or_default().push(o);
            }
            "clean" | "heat" | "cool" => self.treated = true,
            _ => {}
        }
    }
}

fn call(name: &str, args: &[&str]) -> String {
    let quoted: Vec<String> = args.iter().map(|a| format!("'{a}'")).collect();
    format!("{name}({})", quoted.join(", "))
}

fn go_and(mem: &Memory, recep: &str, then: Option<String>) -> Vec<String> {
    let mut plan = Vec::new();
    if mem.at.as_deref() != Some(recep) {
        plan.push(call("goto", &[recep]));
    }
    if mem.closed.contains(recep) && mem.at.as_deref() == Some(recep) {
        return vec![call("open", &[recep])];
    }
    plan.extend(then);
    plan
}

fn explore(mem: &Memory, skip_type: Option<&str>) -> Vec<String> {
    if let Some(at) = &mem.at {
        if mem.closed.contains(at) {
            return vec![call("open", &[at])];
        }
    }
    match mem.receptacles.iter().find(|r| !mem.visited.contains(*r) && Some(kind_of(r)) != skip_type) {
        Some(r) => vec![call("goto", &[r])],
        None => vec![call("look", &[])],
    }
}

/// The next basic actions, as calls, from the goal, the opening observation and the history of
/// (call, observation) pairs.
pub fn next_calls(goal: &str, opening: &str, history: &[(String, String)]) -> Option<Vec<String>> {
    let task = parse_task(goal)?;
    let mut mem = Memory::default();
    if let Some((_, list)) = opening.split_once("you see ") {
        let end = list.find(".\n").or_else(|| list.rfind('.')).unwrap_or(list.len());
        mem.receptacles = items(&list[..end]);
    }
    for (c, o) in history {
        mem.apply(c, o, &task);
    }
    let first_of = |t: &str| mem.receptacles.iter().find(|r| kind_of(r) == t).cloned();
    if let Some(held) = mem.holding.clone().filter(|h| kind_of(h) == task.object) {
        let appliance = match task.kind {
            Kind::Clean => Some(("sinkbasin", "clean")),
            Kind::Heat => Some(("microwave", "heat")),
            Kind::Cool => Some(("fridge", "cool")),
            _ => None,
        };
        if let (Some((ty, verb)), false) = (appliance, mem.treated) {
            let r = first_of(ty)?;
            return Some(go_and(&mem, &r, Some(call(verb, &[&held, &r]))));
        }
        if task.kind == Kind::Look {
            let lamp = mem.contents.iter().find_map(|(r, objs)| objs.iter().find(|o| kind_of(o) == task.target).map(|l| (r.clone(), l.clone())));
            return Some(match lamp {
                Some((r, l)) => go_and(&mem, &r, Some(call("use", &[&l]))),
                None => explore(&mem, None),
            });
        }
        let r = first_of(&task.target)?;
        return Some(go_and(&mem, &r, Some(call("put", &[&held, &r]))));
    }
    if let Some(other) = mem.holding.clone() {
        // Holding something else: put it down here first.
        if let Some(at) = mem.at.clone() {
            return Some(vec![call("put", &[&other, &at])]);
        }
    }
    let target_type = (task.kind != Kind::Look).then_some(task.target.as_str());
    let found = mem.contents.iter().find_map(|(r, objs)| {
        if task.kind == Kind::PutTwo && Some(kind_of(r)) == target_type {
            return None;
        }
        objs.iter().find(|o| kind_of(o) == task.object && !mem.placed.contains(*o)).map(|o| (r.clone(), o.clone()))
    });
    Some(match found {
        Some((r, o)) => go_and(&mem, &r, Some(call("take", &[&o, &r]))),
        None => explore(&mem, if task.kind == Kind::PutTwo { target_type } else { None }),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_the_six_task_sentences() {
        assert_eq!(parse_task("put some box on sidetable").unwrap().kind, Kind::Put);
        assert_eq!(parse_task("put a clean cloth in shelf").unwrap(), Task { kind: Kind::Clean, object: "cloth".into(), target: "shelf".into() });
        assert_eq!(parse_task("heat some bread and put it in garbagecan").unwrap().target, "garbagecan");
        assert_eq!(parse_task("look at statue under the desklamp").unwrap().target, "desklamp");
        assert_eq!(parse_task("find two book and put them in bed").unwrap().kind, Kind::PutTwo);
        assert!(parse_task("dance").is_none());
    }

    #[test]
    fn lists_and_names() {
        assert_eq!(items("a apple 1, a mug 2, and a knife 1"), vec!["apple 1", "mug 2", "knife 1"]);
        assert_eq!(items("a apple 1 and a mug 2"), vec!["apple 1", "mug 2"]);
        assert!(items("nothing").is_empty());
        assert_eq!(kind_of("sinkbasin 1"), "sinkbasin");
    }
}
