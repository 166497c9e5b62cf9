//! How the scripted model acts on a domain it has no repertoire for: it reads the basic actions'
//! conditions and effects from the instruction a derived domain's prompt carries
//! (`prompts/domain_instruction.j2`: `Name(a, b): requires p(a), q(a, b); afterwards r(b)
//! hold; afterwards p(a) no longer hold.`), reads the facts from the observations
//! (`p(a). q(a, b).`), and searches for a plan over what it read. It writes no functions.

use std::collections::{BTreeSet, HashSet, VecDeque};

use super::repertoire::split_call;

type Fact = (String, Vec<String>);

/// A basic action as the instruction states it.
struct ReadAction {
    name: String,
    params: Vec<String>,
    requires: Vec<Fact>,
    adds: Vec<Fact>,
    deletes: Vec<Fact>,
}

/// Splits on `sep` outside parentheses.
fn split_top(text: &str, sep: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut depth = 0i32;
    let mut start = 0;
    let bytes = text.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'(' => depth += 1,
            b')' => depth -= 1,
            _ => {}
        }
        if depth == 0 && text[i..].starts_with(sep) {
            out.push(text[start..i].trim().to_string());
            i += sep.len();
            start = i;
            continue;
        }
        i += 1;
    }
    out.push(text[start..].trim().to_string());
    out.into_iter().filter(|s| !s.is_empty()).collect()
}

/// `p(a, 'c')` or `p()` or `p`.
fn read_fact(text: &str) -> Option<Fact> {
    let t = text.trim().trim_end_matches('.').trim();
    if t.is_empty() {
        return None;
    }
    match t.split_once('(') {
        Some((name, rest)) => {
            let inner = rest.strip_suffix(')')?;
            let args: Vec<String> = inner.split(',').map(|a| a.trim().trim_matches(['\'', '"']).to_string()).filter(|a| !a.is_empty()).collect();
            (valid_name(name) && args.iter().all(|a| valid_name(a))).then(|| (name.to_string(), args))
        }
        None => valid_name(t).then(|| (t.to_string(), vec![])),
    }
}

fn valid_name(s: &str) -> bool {
    !s.is_empty() && s.chars().all(|c| c.is_alphanumeric() || c == '_' || c == '-')
}

fn read_actions(prompt: &str) -> Vec<ReadAction> {
    let mut out = Vec::new();
    for line in prompt.lines() {
        let Some((sig, rest)) = line.split_once("): ") else { continue };
        let Some((name, params)) = split_call(&format!("{sig})")) else { continue };
        if !valid_name(&name) || !(rest.starts_with("requires ") || rest.starts_with("can always be taken")) {
            continue;
        }
        let mut action = ReadAction { name, params, requires: vec![], adds: vec![], deletes: vec![] };
        for part in split_top(rest.trim_end_matches('.'), "; ") {
            let facts = |body: &str| split_top(body, ", ").iter().filter_map(|f| read_fact(f)).collect::<Vec<_>>();
            if let Some(body) = part.strip_prefix("requires ") {
                action.requires = facts(body);
            } else if let Some(body) = part.strip_prefix("afterwards ").and_then(|b| b.strip_suffix(" no longer hold")) {
                action.deletes = facts(body);
            } else if let Some(body) = part.strip_prefix("afterwards ").and_then(|b| b.strip_suffix(" hold")) {
                action.adds = facts(body);
            }
        }
        out.push(action);
    }
    out
}

/// The facts of a state observation; `None` when the text is not one (an error message).
fn read_state(observation: &str) -> Option<BTreeSet<Fact>> {
    let text = observation.trim().trim_end_matches("The goal is satisfied.").trim();
    let mut facts = BTreeSet::new();
    for sentence in split_top(text, ". ") {
        facts.insert(read_fact(&sentence)?);
    }
    Some(facts)
}

fn read_goal(goal: &str) -> Option<Vec<Fact>> {
    let body = goal.trim().strip_prefix("The goal is that ")?.trim_end_matches('.').replace(", and ", ", ");
    let mut facts = Vec::new();
    for clause in split_top(&body, ", ") {
        for part in split_top(&clause, " and ") {
            facts.push(read_fact(&part)?);
        }
    }
    Some(facts)
}

fn bind(pattern: &Fact, params: &[String], binding: &[Option<String>]) -> Option<Fact> {
    let args = pattern
        .1
        .iter()
        .map(|a| match params.iter().position(|p| p == a) {
            Some(i) => binding[i].clone(),
            None => Some(a.clone()),
        })
        .collect::<Option<Vec<_>>>()?;
    Some((pattern.0.clone(), args))
}

/// Every binding of `action` whose conditions hold in `state`, as (call text, next state).
fn successors(action: &ReadAction, state: &BTreeSet<Fact>, objects: &[String], out: &mut Vec<(String, BTreeSet<Fact>)>) {
    fn extend(
        a: &ReadAction,
        state: &BTreeSet<Fact>,
        objects: &[String],
        i: usize,
        binding: &mut Vec<Option<String>>,
        out: &mut Vec<(String, BTreeSet<Fact>)>,
    ) {
        if out.len() > 5_000 {
            return;
        }
        if i == a.requires.len() {
            // Parameters no condition mentions range over every object.
            if let Some(free) = binding.iter().position(Option::is_none) {
                for o in objects {
                    binding[free] = Some(o.clone());
                    extend(a, state, objects, i, binding, out);
                }
                binding[free] = None;
                return;
            }
            let mut next = state.clone();
            for d in &a.deletes {
                if let Some(f) = bind(d, &a.params, binding) {
                    next.remove(&f);
                }
            }
            for add in &a.adds {
                if let Some(f) = bind(add, &a.params, binding) {
                    next.insert(f);
                }
            }
            if &next != state {
                let args: Vec<String> = binding.iter().map(|b| format!("'{}'", b.clone().unwrap_or_default())).collect();
                out.push((format!("{}({})", a.name, args.join(", ")), next));
            }
            return;
        }
        let (pred, pattern) = &a.requires[i];
        for (fp, fargs) in state.iter() {
            if fp != pred || fargs.len() != pattern.len() {
                continue;
            }
            let saved = binding.clone();
            let fits = pattern.iter().zip(fargs).all(|(p, v)| match a.params.iter().position(|x| x == p) {
                Some(k) => match &binding[k] {
                    Some(b) => b == v,
                    None => {
                        binding[k] = Some(v.clone());
                        true
                    }
                },
                None => p == v,
            });
            if fits {
                extend(a, state, objects, i + 1, binding, out);
            }
            *binding = saved;
        }
    }
    let mut binding = vec![None; action.params.len()];
    extend(action, state, objects, 0, &mut binding, out);
}

const SEARCH_NODES: usize = 20_000;

/// A plan from `state` to `goal` by breadth-first search, as Python calls.
fn plan(actions: &[ReadAction], state: BTreeSet<Fact>, goal: &[Fact], objects: &[String]) -> Option<Vec<String>> {
    let reached = |s: &BTreeSet<Fact>| goal.iter().all(|g| s.contains(g));
    if reached(&state) {
        return Some(vec![]);
    }
    let mut seen: HashSet<BTreeSet<Fact>> = HashSet::from([state.clone()]);
    let mut queue: VecDeque<(BTreeSet<Fact>, Vec<String>)> = VecDeque::from([(state, vec![])]);
    while let Some((s, path)) = queue.pop_front() {
        if seen.len() > SEARCH_NODES {
            break;
        }
        let mut next = Vec::new();
        for a in actions {
            successors(a, &s, objects, &mut next);
        }
        for (call, n) in next {
            if seen.contains(&n) {
                continue;
            }
            let mut p = path.clone();
            p.push(call);
            if reached(&n) {
                return Some(p);
            }
            seen.insert(n.clone());
            queue.push_back((n, p));
        }
    }
    None
}

/// The agent's next line on a domain the model has no repertoire for: the first step of a plan
/// over what the prompt states, else a basic action that is possible now, else `None`.
pub fn next_action(prompt: &str, rng: &mut fastrand::Rng) -> Option<String> {
    let actions = read_actions(prompt);
    if actions.is_empty() {
        return None;
    }
    let tail = prompt.rfind("Now do the following task.").map(|i| &prompt[i..]).unwrap_or(prompt);
    let goal = tail.lines().find_map(|l| l.strip_prefix("Goal: ")).and_then(read_goal)?;
    let observations: Vec<&str> = tail.lines().filter_map(|l| l.strip_prefix("Observation: ")).collect();
    let first = read_state(observations.first()?)?;
    let latest = observations.iter().rev().find_map(|o| read_state(o)).unwrap_or_else(|| first.clone());
    // Facts no action changes are stated once, in the first observation.
    let changing: HashSet<&str> = actions.iter().flat_map(|a| a.adds.iter().chain(&a.deletes)).map(|f| f.0.as_str()).collect();
    let mut state = latest;
    state.extend(first.iter().filter(|f| !changing.contains(f.0.as_str())).cloned());
    let mut objects: Vec<String> = state.iter().chain(&goal).flat_map(|f| f.1.iter().cloned()).collect();
    objects.sort();
    objects.dedup();
    if let Some(p) = plan(&actions, state.clone(), &goal, &objects) {
        if let Some(step) = p.into_iter().next() {
            return Some(step);
        }
    }
    let mut possible = Vec::new();
    for a in &actions {
        successors(a, &state, &objects, &mut possible);
    }
    (!possible.is_empty()).then(|| possible.swap_remove(rng.usize(0..possible.len())).0)
}

#[cfg(test)]
mod tests {
    use super::*;

    const PROMPT: &str = "You act in a world described by the planning domain \"switches\".

flip(x): requires off(x); afterwards on(x) hold; afterwards off(x) no longer hold.
join(x, y): requires on(x), on(y), wire(x, y); afterwards joined(x, y) hold.

Now do the following task. Write exactly one line per turn in the form \"Action: <python call>\".
Goal: The goal is that joined(a, b).
Observation: off(a). off(b). wire(a, b).
Action: flip('a')
Observation: off(b). on(a).
Action:";

    #[test]
    fn plans_from_the_instruction_and_the_observations() {
        let mut rng = fastrand::Rng::with_seed(1);
        assert_eq!(next_action(PROMPT, &mut rng).as_deref(), Some("flip('b')"));
        assert_eq!(read_goal("The goal is that p(a), q(b, c), and r.").unwrap().len(), 3);
        assert!(read_state("flip('a') is not possible now: it requires that off(a).").is_none());
    }
}
