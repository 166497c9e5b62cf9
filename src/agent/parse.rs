//! Reading the agent's move out of a model reply. Models wrap actions in prose, code fences,
//! trailing periods and "Action:" prefixes; this accepts all of those and returns one line of
//! Python (or a thought), the way the original harness did, but without its blind spots.

/// What the agent did on a turn.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum AgentMove {
    /// A line of Python to execute.
    Act(String),
    /// A ReAct thought; the environment is not touched.
    Think(String),
}

/// Parses the agent's reply. `None` when the reply holds nothing usable (empty, only prose).
pub fn parse_reply(reply: &str) -> Option<AgentMove> {
    let lines: Vec<&str> = reply
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with("```"))
        .collect();
    // A line labelled as an action wins over any prose before it.
    for line in &lines {
        if let Some(thought) = strip_label(line, &["think", "thought"]) {
            return Some(AgentMove::Think(thought.to_string()));
        }
        if let Some(action) = strip_label(line, &["action", "next action"]) {
            let action = clean_action(action);
            if !action.is_empty() {
                return Some(AgentMove::Act(action));
            }
        }
    }
    // Otherwise the first line that looks like a call.
    lines.iter().map(|l| clean_action(l)).find(|l| looks_like_call(l)).map(AgentMove::Act)
}

/// `Action: X` (any case, optional markdown emphasis) → `X`.
fn strip_label<'a>(line: &'a str, labels: &[&str]) -> Option<&'a str> {
    let line = line.trim_start_matches(['*', '>', '-', ' ']);
    let colon = line.find(':')?;
    let label = line[..colon].trim().trim_matches('*').trim().to_ascii_lowercase();
    labels.iter().any(|l| label == *l).then(|| line[colon + 1..].trim_start_matches('*').trim())
}

fn clean_action(text: &str) -> String {
    let mut s = text.trim().trim_matches('`').trim();
    while let Some(rest) = s.strip_suffix('.') {
        s = rest.trim_end();
    }
    s.to_string()
}

fn looks_like_call(line: &str) -> bool {
    let Some(open) = line.find('(') else { return false };
    let name = &line[..open];
    !name.is_empty() && name.chars().all(|c| c.is_alphanumeric() || c == '_') && line.ends_with(')')
}

#[cfg(test)]
mod tests {
    use super::*;

    fn act(s: &str) -> Option<AgentMove> {
        Some(AgentMove::Act(s.to_string()))
    }

    #[test]
    fn accepts_the_forms_models_write() {
        assert_eq!(parse_reply("Action: Pickup('b1')"), act("Pickup('b1')"));
        assert_eq!(parse_reply(" Pickup('b1')."), act("Pickup('b1')"));
        assert_eq!(parse_reply("**Action:** `Stack('b1', 'b2')`"), act("Stack('b1', 'b2')"));
        assert_eq!(parse_reply("I will lift it first.\nAction: Unstack('b2','b1')\nThen..."), act("Unstack('b2','b1')"));
        assert_eq!(parse_reply("```python\nPutdown('b2')\n```"), act("Putdown('b2')"));
        assert_eq!(parse_reply("action:  move('rooma', 'roomb')."), act("move('rooma', 'roomb')"));
        assert_eq!(parse_reply("Think: b2 is in the way"), Some(AgentMove::Think("b2 is in the way".into())));
        assert_eq!(parse_reply("I am not sure what to do."), None);
        assert_eq!(parse_reply(""), None);
    }
}
