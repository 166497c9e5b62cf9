//! The scripted model's answer to each kind of prompt. Every answer is built from the prompt's
//! text: the goal and observations it quotes, the functions it shows, the error it reports.

use super::repertoire::{split_call, Flaw, MacroAction};
use super::Knowledge;

/// The kinds of prompt, by the heading each template carries (see `prompts/README.md`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum PromptKind {
    Create,
    Describe,
    Usage,
    Learn,
    Reflexion,
    CodeAsPolicy,
    Voyager,
    Agent,
    Unknown,
}

fn classify(prompt: &str) -> PromptKind {
    const HEADINGS: [(&str, PromptKind); 7] = [
        ("## Task: write high-level actions", PromptKind::Create),
        ("## Task: describe a high-level action", PromptKind::Describe),
        ("## Task: write a usage example", PromptKind::Usage),
        ("## Task: improve the high-level actions", PromptKind::Learn),
        ("## Task: write a plan for future attempts", PromptKind::Reflexion),
        ("## Task: write one program", PromptKind::CodeAsPolicy),
        ("## Task: write a reusable skill", PromptKind::Voyager),
    ];
    HEADINGS.iter().find(|(h, _)| prompt.contains(h)).map(|(_, k)| *k).unwrap_or(if prompt.contains("Now do the following task.") {
        PromptKind::Agent
    } else {
        PromptKind::Unknown
    })
}

/// The scripted model's answer wherever it would write code for a domain it has no repertoire for.
pub(super) const UNKNOWN_DOMAIN: &str =
    "The scripted model has no repertoire for this domain, so it writes no functions here; as the agent it acts from the text with the basic actions.";

/// `attempts` is how many answers the conversation already holds (a retry after failed code).
pub(super) fn respond(prompt: &str, attempts: usize, knowledge: Option<&Knowledge>, rng: &mut fastrand::Rng) -> String {
    let Some(k) = knowledge else {
        // A domain without a repertoire: act from the text, write no functions, and say so.
        return match classify(prompt) {
            PromptKind::Agent => match super::generic::next_action(prompt, rng) {
                Some(call) => format!("Action: {call}"),
                None => "Action: look()".into(),
            },
            PromptKind::Create | PromptKind::Voyager | PromptKind::CodeAsPolicy | PromptKind::Learn => UNKNOWN_DOMAIN.into(),
            _ => "I do not know this environment well enough to help.".into(),
        };
    };
    match classify(prompt) {
        PromptKind::Create => create(k, prompt, attempts, rng),
        PromptKind::Describe => describe(k, prompt),
        PromptKind::Usage => usage(k, prompt),
        PromptKind::Learn => learn(k, prompt, rng),
        PromptKind::Reflexion => reflexion(k),
        PromptKind::CodeAsPolicy => code_as_policy(k, prompt, rng),
        PromptKind::Voyager => voyager(k, prompt, attempts, rng),
        PromptKind::Agent => agent(k, prompt, rng),
        PromptKind::Unknown => "Could you say what you would like me to do?".into(),
    }
}

/// The quoted object names in the Action lines of a trajectory, in order of appearance.
fn example_objects(text: &str) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for line in text.lines().filter_map(|l| l.trim().strip_prefix("Action: ")) {
        if let Some((_, args)) = split_call(line) {
            for a in args {
                let a = a.trim_matches(['\'', '"']).to_string();
                if !out.contains(&a) {
                    out.push(a);
                }
            }
        }
    }
    out
}

fn random_flaw(f: &MacroAction, rng: &mut fastrand::Rng) -> Flaw {
    if rng.u8(0..2) == 0 && f.steps.len() >= 2 {
        Flaw::WrongOrder
    } else {
        Flaw::SwappedArgs(rng.usize(0..f.steps.len().max(1)))
    }
}

/// Whether the prompt offers state queries (the `improved` preset's learner prompts say so).
fn offers_queries(prompt: &str) -> bool {
    prompt.contains("State queries read the current state")
}

fn create(k: &Knowledge, prompt: &str, attempts: usize, rng: &mut fastrand::Rng) -> String {
    let looks = offers_queries(prompt);
    let mut chosen: Vec<&MacroAction> = k.repertoire.functions.iter().filter(|_| rng.f32() < 0.75).collect();
    if chosen.len() < 2 {
        chosen = k.repertoire.functions.iter().take(2).collect();
    }
    let misspell = attempts == 0 && rng.f32() < 0.2;
    let mut sources = Vec::new();
    for (i, f) in chosen.iter().enumerate() {
        let flaw = if misspell && i == 0 {
            Flaw::Misspelt
        } else if rng.f32() < 0.6 {
            random_flaw(f, rng)
        } else {
            Flaw::None
        };
        sources.push(f.source_looking(flaw, looks));
    }
    let objects = example_objects(&k.example);
    let checks: Vec<String> = chosen
        .iter()
        .map(|f| {
            let args: Vec<String> = (0..f.params.len()).map(|i| objects.get(i % objects.len().max(1)).cloned().unwrap_or_default()).collect();
            f.call(&args)
        })
        .collect();
    format!(
        "Here are high-level actions for this task.\n```python\n{}```\nA quick check that they run:\n```python\n{}\n```",
        sources.join("\n"),
        checks.join("\n")
    )
}

fn fenced_code(prompt: &str, after: &str) -> String {
    let Some(start) = prompt.find(after) else { return String::new() };
    let rest = &prompt[start..];
    let Some(open) = rest.find("```python\n") else { return String::new() };
    let body = &rest[open + 10..];
    body.find("```").map(|end| body[..end].to_string()).unwrap_or_default()
}

/// (name, params, called functions) of each `def` in a module.
fn functions_in(source: &str) -> Vec<(String, Vec<String>, Vec<String>)> {
    let mut out: Vec<(String, Vec<String>, Vec<String>)> = Vec::new();
    for line in source.lines() {
        if let Some(def) = line.strip_prefix("def ") {
            if let Some((name, params)) = split_call(def.trim_end_matches(':')) {
                out.push((name, params, Vec::new()));
            }
        } else if let Some(last) = out.last_mut() {
            if let Some((callee, _)) = split_call(line.trim()) {
                if !callee.is_empty() && callee.chars().all(|c| c.is_alphanumeric() || c == '_') {
                    last.2.push(callee);
                }
            }
        }
    }
    out
}

fn describe(k: &Knowledge, prompt: &str) -> String {
    let source = fenced_code(prompt, "Instruction: Use fill_kettle");
    let Some((name, params, calls)) = functions_in(&source).into_iter().next() else {
        return "Use this function as its name says.".into();
    };
    let signature = format!("{name}({})", params.join(", "));
    let steps = match calls.as_slice() {
        [] => "does nothing by itself".to_string(),
        [one] => format!("calls {one}"),
        [init @ .., last] => format!("calls {} and then {last}", init.join(", ")),
    };
    let purpose = k.repertoire.get(&name).map(|f| f.purpose.clone()).unwrap_or_else(|| format!("run {} in one step", calls.join(" and ")));
    // An MCP server's tools take names and messages as strings and paths as lists.
    let kinds = if k.answers.is_empty() {
        "object names given as strings"
    } else {
        "given as the tools take them: names and messages as strings, paths as a list of strings"
    };
    format!("Use {signature} to {purpose}. It {steps}, so the conditions of each of these basic actions must hold when it reaches them. The arguments {} are {kinds}.", params.join(", "))
}

/// Replaces runs of basic actions in a trajectory by calls of the given functions.
fn compress_trajectory(text: &str, functions: &[&MacroAction]) -> (String, bool) {
    let lines: Vec<&str> = text.lines().map(str::trim).filter(|l| !l.is_empty()).collect();
    let mut out: Vec<String> = Vec::new();
    let mut used = false;
    let mut i = 0;
    while i < lines.len() {
        if let Some(action) = lines[i].strip_prefix("Action: ") {
            // The Action lines from here, each followed by its Observation.
            let calls: Vec<(String, Vec<String>)> = lines[i..].iter().step_by(2).map_while(|l| l.strip_prefix("Action: ").and_then(split_call)).collect();
            let best = functions.iter().filter_map(|f| f.bind(&calls).map(|args| (f, args))).max_by_key(|(f, _)| f.steps.len());
            if let Some((f, args)) = best {
                let n = f.steps.len();
                out.push(format!("Action: {}", f.call(&args)));
                let obs_index = i + 2 * n - 1;
                out.push(lines.get(obs_index).copied().unwrap_or("Observation:").to_string());
                i += 2 * n;
                used = true;
                continue;
            }
            out.push(format!("Action: {action}"));
        } else {
            out.push(lines[i].to_string());
        }
        i += 1;
    }
    (out.join("\n"), used)
}

fn usage(k: &Knowledge, prompt: &str) -> String {
    let module = fenced_code(prompt, "High-level actions:");
    let known: Vec<&MacroAction> = functions_in(&module).iter().filter_map(|(n, _, _)| k.repertoire.get(n)).collect();
    let (text, _) = compress_trajectory(&k.example, &known);
    text
}

fn section<'a>(prompt: &'a str, start: &str, end: &str) -> &'a str {
    let Some(s) = prompt.find(start) else { return "" };
    let rest = &prompt[s + start.len()..];
    rest.find(end).map(|e| &rest[..e]).unwrap_or(rest)
}

fn learn(k: &Knowledge, prompt: &str, rng: &mut fastrand::Rng) -> String {
    let function = section(prompt, "The call ", " failed").trim().to_string();
    let function = function.split('(').next().unwrap_or("").to_string();
    // The step the error case names; an older prompt without it: the last step of the call.
    let named = section(prompt, " of the call, ", ", was not valid)");
    let substeps = section(prompt, "Its atomic steps were:\n", "\n\nFailed reason:");
    let failing = if !named.is_empty() && !named.contains('\n') {
        Some(named.to_string())
    } else {
        substeps.lines().rev().find(|l| l.starts_with("Action: ")).map(|l| l.trim_start_matches("Action: ").to_string())
    };
    let reason = match &failing {
        Some(step) => format!("{function} called {step} when its conditions did not hold, so that step did nothing."),
        None => format!("{function} did not do what the task needed at that point."),
    };
    let Some(f) = k.repertoire.get(&function) else {
        return format!(
            "Failed reason: {reason}\nImprove: Plan: [{function}]\nContent: Check the state before calling {function}; when its first step is not possible, use the basic actions instead.\n"
        );
    };
    // A run that takes only one kind of improvement says so in the answer format it asks for.
    let notes_only = prompt.contains("Improve: Plan: [<");
    let updates_only = prompt.contains("Improve: Update: [<");
    let roll = rng.f32();
    if notes_only || (roll < 0.25 && !updates_only) {
        return format!(
            "Failed reason: {reason}\nImprove: Plan: [{function}]\nContent: Call {function} only to {}; make sure every object it works on is free to use first.\n",
            f.purpose
        );
    }
    let flaw = if roll < 0.75 { Flaw::None } else { random_flaw(f, rng) };
    let objects = example_objects(&k.example);
    let args: Vec<String> = (0..f.params.len()).map(|i| objects.get(i % objects.len().max(1)).cloned().unwrap_or_default()).collect();
    format!(
        "Failed reason: {reason}\nImprove: Update: [{function}]\nContent: The function can be improved as\n```python\n{}```\nTest case:\n```python\n{}\n```",
        f.source_looking(flaw, offers_queries(prompt)),
        f.call(&args)
    )
}

fn reflexion(k: &Knowledge) -> String {
    if k.repertoire.policy.is_empty() {
        return "Check the conditions of each action before taking it.".into();
    }
    k.repertoire.policy.join(" ")
}

/// The goal and the current state of a prompt, read as the agent sees them.
struct Situation {
    goal: String,
    observations: Vec<String>,
}

fn situation(prompt: &str, marker: &str) -> Situation {
    let tail = prompt.rfind(marker).map(|i| &prompt[i..]).unwrap_or(prompt);
    let mut goal = String::new();
    let mut observations = Vec::new();
    for line in tail.lines() {
        if let Some(g) = line.strip_prefix("Goal: ") {
            goal = g.trim().to_string();
        } else if let Some(o) = line.strip_prefix("Observation: ") {
            observations.push(o.trim().to_string());
        }
    }
    Situation { goal, observations }
}

/// The plan, as basic calls, from the latest observation that describes the state.
fn plan_from_text(k: &Knowledge, s: &Situation) -> Option<Vec<String>> {
    let pddl = k.pddl.as_ref()?;
    let goal = pddl.read_goal(&s.goal)?;
    let state = s.observations.iter().rev().find_map(|o| {
        let text = o.rsplit_once("Current state: ").map(|(_, st)| st).unwrap_or(o);
        pddl.read_state(text)
    })?;
    pddl.plan(&state, &goal)
}

/// The whole plan from the start: the planner's, or the answer of an environment no planner
/// reads (MCP tools).
fn known_plan(k: &Knowledge, s: &Situation) -> Option<Vec<String>> {
    if k.answers.is_empty() {
        plan_from_text(k, s)
    } else {
        answered_plan(k, "", s)
    }
}

fn code_as_policy(k: &Knowledge, prompt: &str, rng: &mut fastrand::Rng) -> String {
    let s = situation(prompt, "## Task: write one program");
    let mut plan = known_plan(k, &s).unwrap_or_default();
    // An open-loop program has no feedback to catch a slip; some programs contain one.
    if plan.len() > 2 && rng.f32() < 0.35 {
        let i = rng.usize(1..plan.len());
        plan.remove(i);
    }
    format!("```python\n{}\n```", plan.join("\n"))
}

fn voyager(k: &Knowledge, prompt: &str, attempts: usize, rng: &mut fastrand::Rng) -> String {
    let s = situation(prompt, "## Task: write a reusable skill");
    let plan = known_plan(k, &s).unwrap_or_default();
    let retry = attempts > 0 || prompt.contains("Your previous program did not complete the task.");
    let functions: Vec<&MacroAction> = k.repertoire.functions.iter().collect();
    let calls: Vec<(String, Vec<String>)> = plan.iter().filter_map(|c| split_call(c)).collect();
    let mut program = Vec::new();
    let mut used: Vec<&MacroAction> = Vec::new();
    let mut i = 0;
    while i < calls.len() {
        let best = functions.iter().filter_map(|f| f.bind(&calls[i..]).map(|a| (*f, a))).max_by_key(|(f, _)| f.steps.len());
        match best {
            Some((f, args)) => {
                program.push(f.call(&args));
                if !used.iter().any(|u| u.name == f.name) {
                    used.push(f);
                }
                i += f.steps.len();
            }
            None => {
                program.push(plan[i].clone());
                i += 1;
            }
        }
    }
    let defs: Vec<String> =
        used.iter().enumerate().map(|(j, f)| f.source(if j == 0 && !retry && rng.f32() < 0.3 { random_flaw(f, rng) } else { Flaw::None })).collect();
    format!("```python\n{}\n{}\n```", defs.join("\n"), program.join("\n"))
}

/// The learned functions the agent prompt offers: names from the action list.
fn offered_functions(prompt: &str) -> Vec<String> {
    let list = section(prompt, "calls basic actions for you:\n", "\n\n");
    list.lines().filter_map(|l| l.trim().split('(').next().map(str::to_string)).filter(|n| !n.is_empty()).collect()
}

fn agent(k: &Knowledge, prompt: &str, rng: &mut fastrand::Rng) -> String {
    let react = prompt.contains("\"Think: <reasoning>\"");
    let tail = prompt.rfind("Now do the following task.").map(|i| &prompt[i..]).unwrap_or(prompt);
    let s = situation(prompt, "Now do the following task.");
    let turns: Vec<&str> = tail.lines().filter(|l| l.starts_with("Action: ") || l.starts_with("Think: ")).collect();
    let planned = if k.name == "alfworld" {
        household_plan(k, tail, &s)
    } else if !k.answers.is_empty() {
        answered_plan(k, tail, &s)
    } else {
        plan_from_text(k, &s)
    };
    let Some(plan) = planned else {
        return "Action: look()".into();
    };
    if plan.is_empty() {
        return "Action: look()".into();
    }
    let last_was_thought = turns.last().is_some_and(|l| l.starts_with("Think: "));
    let last_failed = s.observations.last().is_some_and(|o| !looks_like_state(k, o));
    if react && !last_was_thought && (turns.is_empty() || last_failed || rng.f32() < 0.2) {
        return format!("Think: {} steps remain by my count; next I should do {}.", plan.len(), plan[0]);
    }
    // Functions that already failed in this episode are not trusted again.
    let mut failed: Vec<String> = Vec::new();
    let lines: Vec<&str> = tail.lines().collect();
    for (i, line) in lines.iter().enumerate() {
        if let Some(action) = line.strip_prefix("Action: ") {
            let observation = lines.get(i + 1).and_then(|l| l.strip_prefix("Observation: ")).unwrap_or("");
            if !looks_like_state(k, observation) {
                failed.push(action.split('(').next().unwrap_or("").to_string());
            }
        }
    }
    let offered = offered_functions(prompt);
    let calls: Vec<(String, Vec<String>)> = plan.iter().filter_map(|c| split_call(c)).collect();
    let best = offered
        .iter()
        .filter(|n| !failed.contains(n))
        .filter_map(|n| k.repertoire.get(n))
        .filter_map(|f| f.bind(&calls).map(|a| (f, a)))
        .max_by_key(|(f, _)| f.steps.len());
    if let Some((f, args)) = best {
        return format!("Action: {}", f.call(&args));
    }
    let mut next = plan[0].clone();
    // Agents slip now and then; a slip costs a step and is visible in step accuracy.
    if rng.f32() < 0.06 {
        if let Some((name, mut args)) = split_call(&next) {
            if args.len() >= 2 {
                args.swap(0, 1);
                next = format!("{name}({})", args.join(", "));
            }
        }
    }
    format!("Action: {next}")
}

fn looks_like_state(k: &Knowledge, observation: &str) -> bool {
    match &k.pddl {
        Some(p) => p.read_state(observation).is_some(),
        None => !(observation.starts_with("Nothing happens") || observation.contains("not valid") || observation.contains(" failed at step ")),
    }
}

/// For MCP tools: the problem's answer less the steps the episode has done. A step counts as
/// done when its observation begins as the repertoire says a step that worked begins; a learned
/// call counts as the basic calls it stands for unless it failed inside.
fn answered_plan(k: &Knowledge, tail: &str, s: &Situation) -> Option<Vec<String>> {
    let (_, answer) = k.answers.iter().find(|(goal, _)| *goal == s.goal)?;
    let lines: Vec<&str> = tail.lines().collect();
    let worked = |o: &str| k.repertoire.succeeded.iter().any(|p| o.starts_with(p.as_str()));
    let mut done: Vec<String> = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        let Some(action) = line.strip_prefix("Action: ") else { continue };
        let observation = lines.get(i + 1).and_then(|l| l.strip_prefix("Observation: ")).unwrap_or("");
        let expanded = split_call(action).and_then(|(name, args)| {
            let f = k.repertoire.get(&name)?;
            let args: Vec<String> = args.iter().map(|a| a.trim_matches(['\'', '"']).to_string()).collect();
            Some(f.expand(&args))
        });
        match expanded {
            Some(calls) if !observation.contains(" failed at step ") && !observation.contains("Error") => done.extend(calls),
            Some(_) => {}
            None if worked(observation) => done.push(action.to_string()),
            None => {}
        }
    }
    let canonical = |c: &str| split_call(c).map(|(n, a)| format!("{n}({})", a.join(", "))).unwrap_or_default();
    let mut next = 0;
    for call in &done {
        if answer.get(next).is_some_and(|step| canonical(step) == canonical(call)) {
            next += 1;
        }
    }
    Some(answer[next.min(answer.len())..].to_vec())
}

/// The household game's next actions from the episode so far; learned calls in the history
/// are read as the basic actions they stand for.
fn household_plan(k: &Knowledge, tail: &str, s: &Situation) -> Option<Vec<String>> {
    let opening = s.observations.first()?;
    let lines: Vec<&str> = tail.lines().collect();
    let mut history: Vec<(String, String)> = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        let Some(action) = line.strip_prefix("Action: ") else { continue };
        let observation = lines.get(i + 1).and_then(|l| l.strip_prefix("Observation: ")).unwrap_or("").to_string();
        let expanded = split_call(action).and_then(|(name, args)| {
            let f = k.repertoire.get(&name)?;
            let args: Vec<String> = args.iter().map(|a| a.trim_matches(['\'', '"']).to_string()).collect();
            Some(f.expand(&args))
        });
        match expanded {
            Some(calls) => history.extend(calls.into_iter().map(|c| (c, observation.clone()))),
            None => history.push((action.to_string(), observation)),
        }
    }
    super::household::next_calls(&s.goal, opening, &history)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn classifies_by_heading() {
        assert_eq!(classify("x\n## Task: improve the high-level actions\n"), PromptKind::Learn);
        assert_eq!(classify("Now do the following task. Write"), PromptKind::Agent);
        assert_eq!(classify("hello"), PromptKind::Unknown);
    }

    #[test]
    fn compresses_a_trajectory_with_known_functions() {
        let k = super::super::knowledge("blockworld").unwrap();
        let f: Vec<&MacroAction> = k.repertoire.functions.iter().collect();
        let (text, used) = compress_trajectory(&k.example, &f);
        assert!(used, "{text}");
        assert!(text.contains("move_block('b2', 'b1', 'b3')") || text.contains("pickup_and_stack('b1', 'b2')"), "{text}");
    }
}
