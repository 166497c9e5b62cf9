//! `results.md`: the results table in Markdown, like the paper's, with the plan costs' measure,
//! the agent's help, the usage per phase and what retries spent.

use super::events::{AgentHelp, Event, EventRecord, ProblemResult, Results};
use super::names::proposal_name;
use super::review_tally::ReviewTally;
use crate::env::CostMeasure;

/// The line under a results table that says what its plan costs count; empty for results
/// written before that was recorded.
fn cost_measure_line(problems: &[ProblemResult]) -> String {
    let mut measures: Vec<(CostMeasure, Vec<&str>)> = Vec::new();
    for p in problems.iter().filter(|p| p.cost.is_some()) {
        let Some(m) = p.cost_measure else { continue };
        match measures.iter_mut().find(|(x, _)| *x == m) {
            Some((_, names)) => names.push(&p.problem),
            None => measures.push((m, vec![&p.problem])),
        }
    }
    match measures.as_slice() {
        [] => String::new(),
        [(m, _)] => format!("\nPlan cost: {}.\n", m.sentence()),
        _ => {
            let parts: Vec<String> = measures.iter().map(|(m, names)| format!("for {}, {}", names.join(", "), m.sentence())).collect();
            format!("\nPlan cost, as each problem's metric says: {}.\n", parts.join("; "))
        }
    }
}

/// A results table in Markdown, like the paper's.
pub fn results_markdown(r: &Results) -> String {
    let mut out = match &r.library {
        Some(library) => format!("# Results: {} on {} (agent model: {}; library given: {library})\n\n", r.method, r.env, r.model),
        None => format!("# Results: {} on {} (agent model: {})\n\n", r.method, r.env, r.model),
    };
    // Domains with action costs (PDDL's total-cost) add the cost of each episode's actions.
    let costs = r.problems.iter().any(|p| p.cost.is_some());
    // With the repeat guard on, each problem says how often a warned line was refused again.
    let repeats = r.help.as_ref().is_some_and(|h| h.repeat_guard);
    out.push_str("| problem | success | progress | steps | valid steps |");
    out.push_str(if costs { " plan cost |" } else { "" });
    out.push_str(if repeats { " repeats past the warning |" } else { "" });
    out.push_str(&format!("\n|---|---|---|---|---|{}{}\n", if costs { "---|" } else { "" }, if repeats { "---|" } else { "" }));
    for p in &r.problems {
        let cost = if costs { format!(" {} |", p.cost.map(|c| c.to_string()).unwrap_or_else(|| "–".into())) } else { String::new() };
        let repeated = if repeats { format!(" {} |", p.repeats) } else { String::new() };
        out.push_str(&format!(
            "| {} | {} | {:.2} | {} | {} |{cost}{repeated}\n",
            p.problem,
            if p.success { "yes" } else { "no" },
            p.progress,
            p.steps,
            p.valid_steps
        ));
    }
    for n in &r.not_scored {
        let dashes = if costs { " – | – | – | – |" } else { " – | – | – |" };
        out.push_str(&format!("| {} | not scored: {} | –{dashes}\n", n.problem, n.what));
    }
    if costs {
        out.push_str(&cost_measure_line(&r.problems));
    }
    if r.is_complete() {
        out.push_str(&format!(
            "\n**Success rate** {:.1}% · **progress rate** {:.1}% · **step accuracy** {:.1}% over {} problems\n",
            100.0 * r.success_rate,
            100.0 * r.progress_rate,
            100.0 * r.step_accuracy,
            r.problems.len()
        ));
    } else {
        out.push_str(&format!(
            "\n**Not scored: {}** on {} of {} problems, so no rate is computed. The run stopped; `learnact resume` runs these episodes again and completes the results.\n\n",
            r.not_scored[0].what,
            r.not_scored.len(),
            r.not_scored.len() + r.problems.len()
        ));
        for n in &r.not_scored {
            out.push_str(&format!("- {}: {}\n", n.problem, n.reason));
        }
    }
    if let Some(h) = &r.help {
        out.push_str(&format!("\n{}\n", help_line(h)));
    }
    if !r.usage.is_empty() {
        out.push_str("\n| phase | model calls | prompt tokens | completion tokens | cost (USD) |\n|---|---|---|---|---|\n");
        for u in &r.usage {
            let m = if u.counted_calls > 0 { "~" } else { "" };
            out.push_str(
                &format!("| {:?} | {} | {m}{} | {m}{} | {m}{:.4} |\n", u.phase, u.calls, u.prompt_tokens, u.completion_tokens, u.cost_usd).to_lowercase(),
            );
        }
        let mut retries = crate::shared::RetrySpent::default();
        for u in &r.usage {
            retries.add(u.spent_on_retries);
        }
        if !retries.is_zero() {
            out.push_str(&format!(
                "\n**Spent on retries** (failed and cut attempts, besides the calls above; counted here, as servers report nothing for them; budgets leave it out): {} attempts, ~{} prompt and ~{} completion tokens, ~{:.4} USD\n",
                retries.attempts, retries.prompt_tokens, retries.completion_tokens, retries.cost_usd
            ));
        }
        let sum = |f: fn(&super::events::PhaseUsage) -> u64| r.usage.iter().map(f).sum::<u64>();
        let (calls, counted, estimated) = (sum(|u| u.calls), sum(|u| u.counted_calls), sum(|u| u.estimated_calls));
        if counted > 0 {
            let how = if estimated == counted {
                "estimated at four characters a token".to_string()
            } else if estimated > 0 {
                format!("{estimated} of them estimated at four characters a token, the rest with the model's tokenizer")
            } else {
                "with the model's tokenizer".to_string()
            };
            out.push_str(&format!(
                "\n~ counted, not reported: the server gave no token figures for {counted} of {calls} calls; they were counted here, {how}.\n"
            ));
        }
        let cached = sum(|u| u.cached_prompt_tokens);
        if cached > 0 {
            let prompt = sum(|u| u.prompt_tokens).max(cached);
            let share = 100.0 * cached as f64 / prompt.max(1) as f64;
            out.push_str(&format!("\ncache share: {cached} of {prompt} prompt tokens ({share:.0}%) were taken from the servers' prompt caches.\n"));
        }
        let cut = sum(|u| u.truncated_calls);
        if cut > 0 {
            out.push_str(&format!("\n{cut} replies were cut at their token limit.\n"));
        }
    }
    out
}

/// What the run's reviewers decided, as `results.md` and `show` say it: the tally `compare`
/// gives, and each library a person adopted without scoring (the figures of its iteration
/// are the proposals', not the library's). Empty for a run that asked nobody.
pub fn reviews_markdown(events: &[EventRecord]) -> String {
    let tally = ReviewTally::from_events(events.iter().map(|r| &r.event));
    if tally.asked == 0 {
        return String::new();
    }
    let mut out = format!("\n**Reviews:** {}.\n", tally.sentence());
    for r in events {
        if let Event::LibraryAdopted { iteration, candidate, version, unscored: true, .. } = &r.event {
            out.push_str(&format!(
                "\nLibrary v{version} is a person's edit of {} adopted **not scored**, as they chose: it has no μ, and the scores of iteration {iteration} are the proposals' before the edit. Learning ended there.\n",
                proposal_name(*iteration, *candidate)
            ));
        }
    }
    out
}

/// What the agent was helped with, as one line of `results.md`.
pub fn help_line(h: &AgentHelp) -> String {
    let on = |b: bool| if b { "on" } else { "off" };
    let guard = match h.repeat_guard {
        true => format!("repeat guard on ({} refusals past its warning)", h.repeats),
        false => "repeat guard off".to_string(),
    };
    let grammar = match (h.action_grammar, &h.grammar) {
        (true, Some(status)) => format!("action grammar on, {status}"),
        (true, None) => "action grammar on (no agent call was made)".to_string(),
        (false, _) => "action grammar off".to_string(),
    };
    format!(
        "**Agent help:** {guard} · {grammar} · valid actions offered {} · goal left shown {} · learned calls only {}",
        on(h.valid_actions),
        on(h.goal_left),
        on(h.learned_only)
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::events::PhaseUsage;

    #[test]
    fn the_agents_help_is_shown_with_its_counts_and_the_grammars_fate() {
        let problem = |name: &str, repeats| ProblemResult {
            problem: name.into(),
            success: false,
            progress: 0.5,
            steps: 15,
            valid_steps: 3,
            cost: None,
            cost_measure: None,
            repeats,
        };
        let plain = Results { problems: vec![problem("p01", 0)], ..Results::default() };
        let md = results_markdown(&plain);
        assert!(!md.contains("Agent help") && !md.contains("repeats"), "no help, no word of it: {md}");
        let help = AgentHelp {
            repeat_guard: true,
            action_grammar: true,
            valid_actions: false,
            goal_left: false,
            learned_only: false,
            grammar: Some("ignored by the server: plain requests".into()),
            repeats: 7,
        };
        let r = Results { problems: vec![problem("p01", 5), problem("p02", 2)], help: Some(help.clone()), ..Results::default() };
        let md = results_markdown(&r);
        assert!(md.contains("| problem | success | progress | steps | valid steps | repeats past the warning |\n|---|---|---|---|---|---|\n"), "{md}");
        assert!(md.contains("| p01 | no | 0.50 | 15 | 3 | 5 |") && md.contains("| p02 | no | 0.50 | 15 | 3 | 2 |"), "{md}");
        assert!(
            md.contains("**Agent help:** repeat guard on (7 refusals past its warning) · action grammar on, ignored by the server: plain requests · valid actions offered off"),
            "{md}"
        );
        let only_offered = AgentHelp { valid_actions: true, ..AgentHelp::default() };
        let md = results_markdown(&Results { help: Some(only_offered), ..r });
        assert!(md.contains("repeat guard off · action grammar off · valid actions offered on") && !md.contains("repeats past"), "{md}");
    }

    #[test]
    fn counted_figures_are_marked_in_the_results() {
        use super::super::events::Phase;
        let told = PhaseUsage {
            phase: Phase::Create,
            calls: 2,
            prompt_tokens: 100,
            completion_tokens: 20,
            cost_usd: 0.01,
            cached_prompt_tokens: 64,
            ..PhaseUsage::default()
        };
        let counted = PhaseUsage {
            phase: Phase::Solve,
            calls: 3,
            prompt_tokens: 300,
            completion_tokens: 9,
            counted_calls: 3,
            truncated_calls: 1,
            ..PhaseUsage::default()
        };
        let r = Results { usage: vec![told, counted], ..Results::default() };
        let md = results_markdown(&r);
        assert!(md.contains("| create | 2 | 100 | 20 | 0.0100 |") && md.contains("| solve | 3 | ~300 | ~9 | ~0.0000 |"), "{md}");
        assert!(md.contains("no token figures for 3 of 5 calls; they were counted here, with the model's tokenizer."), "{md}");
        assert!(md.contains("cache share: 64 of 400 prompt tokens (16%)") && md.contains("1 replies were cut"), "{md}");
        // results.json written before these fields existed still loads.
        let old: PhaseUsage = serde_json::from_str(r#"{"phase":"solve","calls":1,"prompt_tokens":5,"completion_tokens":1,"cost_usd":0.0}"#).unwrap();
        assert_eq!((old.counted_calls, old.cached_prompt_tokens), (0, 0));
    }

    #[test]
    fn what_retries_spent_is_a_figure_of_its_own() {
        use super::super::events::{Phase, PhaseUsage};
        let spent = crate::shared::RetrySpent { attempts: 2, prompt_tokens: 600, completion_tokens: 7, cost_usd: 0.002 };
        let u = PhaseUsage { phase: Phase::Test, calls: 3, prompt_tokens: 900, completion_tokens: 12, spent_on_retries: spent, ..PhaseUsage::default() };
        let md = results_markdown(&Results { usage: vec![u.clone()], ..Results::default() });
        assert!(md.contains("| test | 3 | 900 | 12 |"), "the calls' own figures leave it out: {md}");
        assert!(md.contains("**Spent on retries**") && md.contains("2 attempts, ~600 prompt and ~7 completion tokens, ~0.0020 USD"), "{md}");
        let json = serde_json::to_value(u).unwrap();
        assert_eq!(json["spent_on_retries"]["attempts"], 2, "{json}");
    }
}
