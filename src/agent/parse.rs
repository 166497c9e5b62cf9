//! Reading the agent's turn out of a model reply. Real models wrap actions in prose, code fences
//! of any spelling (```` ```Python ````, `~~~`, a fence never closed), trailing periods and
//! comments, "Action:" labels with markdown emphasis, and often go on to invent the observation
//! and the next turns. This takes the thought (for ReAct) and the first action, and ignores
//! everything the model wrote after its first action.

/// What the agent did on a turn.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct AgentTurn {
    /// A ReAct thought, if the reply had one before its action (or only a thought).
    pub thought: Option<String>,
    /// The line of Python (or environment text) to execute, if the reply held one.
    pub action: Option<String>,
}

impl AgentTurn {
    /// Neither a thought nor an action: the reply holds nothing usable.
    pub fn is_empty(&self) -> bool {
        self.thought.is_none() && self.action.is_none()
    }
}

/// Parses the agent's reply.
pub fn parse_reply(reply: &str) -> AgentTurn {
    let lines: Vec<&str> = reply.lines().map(str::trim).filter(|l| !l.is_empty() && !is_fence(l)).collect();
    let mut turn = AgentTurn::default();
    for line in &lines {
        if strip_label(line, &["observation", "obs"]).is_some() {
            // The model started inventing the environment's answer; nothing after it is a move.
            break;
        }
        if let Some(thought) = strip_label(line, &["think", "thought"]) {
            if turn.thought.is_none() && !thought.is_empty() {
                turn.thought = Some(thought.to_string());
            }
            continue;
        }
        if let Some(action) = strip_label(line, &["action", "next action"]) {
            let action = clean_action(action);
            if !action.is_empty() {
                turn.action = Some(action);
                return turn;
            }
        }
    }
    // No labelled action: the first line before any invented observation that looks like a call.
    turn.action = lines
        .iter()
        .take_while(|l| strip_label(l, &["observation", "obs"]).is_none())
        .filter(|l| strip_label(l, &["think", "thought"]).is_none())
        .map(|l| clean_action(l))
        .find(|l| looks_like_call(l));
    turn
}

/// A markdown code fence line: three or more backticks or tildes, any info string.
fn is_fence(line: &str) -> bool {
    line.starts_with("```") || line.starts_with("~~~")
}

/// `Action: X` (any case, optional markdown emphasis or list marker) → `X`.
fn strip_label<'a>(line: &'a str, labels: &[&str]) -> Option<&'a str> {
    let line = line.trim_start_matches(['*', '>', '-', '#', ' ']);
    let colon = line.find(':')?;
    let label = line[..colon].trim().trim_matches(['*', '_']).trim().to_ascii_lowercase();
    labels.iter().any(|l| label == *l).then(|| line[colon + 1..].trim_start_matches(['*', '_']).trim())
}

/// The action without decoration: backticks, a trailing period, and anything after the call's
/// closing parenthesis (a comment, "then …").
fn clean_action(text: &str) -> String {
    let mut s = text.trim().trim_matches('`').trim();
    if let Some(end) = call_end(s) {
        s = &s[..end];
    }
    while let Some(rest) = s.strip_suffix('.') {
        s = rest.trim_end();
    }
    s.trim_matches('`').trim().to_string()
}

/// Where a call `name(...)` at the start of `s` ends (after its matching parenthesis, quotes
/// respected), if `s` starts with one.
fn call_end(s: &str) -> Option<usize> {
    let open = s.find('(')?;
    let name = &s[..open];
    if name.is_empty() || !name.chars().all(|c| c.is_alphanumeric() || c == '_' || c == '.') {
        return None;
    }
    let (mut depth, mut quote): (usize, Option<char>) = (0, None);
    let mut escaped = false;
    for (i, c) in s.char_indices().skip_while(|(i, _)| *i < open) {
        match quote {
            Some(q) => {
                if escaped {
                    escaped = false;
                } else if c == '\\' {
                    escaped = true;
                } else if c == q {
                    quote = None;
                }
            }
            None => match c {
                '\'' | '"' => quote = Some(c),
                '(' | '[' | '{' => depth += 1,
                ')' | ']' | '}' => {
                    depth = depth.saturating_sub(1);
                    if depth == 0 {
                        return Some(i + c.len_utf8());
                    }
                }
                _ => {}
            },
        }
    }
    None
}

fn looks_like_call(line: &str) -> bool {
    let Some(open) = line.find('(') else { return false };
    let name = &line[..open];
    !name.is_empty() && name.chars().all(|c| c.is_alphanumeric() || c == '_') && line.ends_with(')')
}

#[cfg(test)]
mod tests {
    use super::*;

    fn act(s: &str) -> AgentTurn {
        AgentTurn { thought: None, action: Some(s.to_string()) }
    }

    #[test]
    fn accepts_the_forms_models_write() {
        assert_eq!(parse_reply("Action: Pickup('b1')"), act("Pickup('b1')"));
        assert_eq!(parse_reply(" Pickup('b1')."), act("Pickup('b1')"));
        assert_eq!(parse_reply("**Action:** `Stack('b1', 'b2')`"), act("Stack('b1', 'b2')"));
        assert_eq!(parse_reply("I will lift it first.\nAction: Unstack('b2','b1')\nThen..."), act("Unstack('b2','b1')"));
        assert_eq!(parse_reply("```python\nPutdown('b2')\n```"), act("Putdown('b2')"));
        assert_eq!(parse_reply("action:  move('rooma', 'roomb')."), act("move('rooma', 'roomb')"));
        assert_eq!(parse_reply("Think: b2 is in the way"), AgentTurn { thought: Some("b2 is in the way".into()), action: None });
        assert!(parse_reply("I am not sure what to do.").is_empty());
        assert!(parse_reply("").is_empty());
    }

    #[test]
    fn fences_of_any_spelling_and_unclosed_ones() {
        assert_eq!(parse_reply("```Python\nPickup('b1')\n```"), act("Pickup('b1')"));
        assert_eq!(parse_reply("~~~\nPickup('b1')\n~~~"), act("Pickup('b1')"));
        assert_eq!(parse_reply("```PYTHON\nAction: Pickup('b1')"), act("Pickup('b1')"));
        assert!(parse_reply("```").is_empty(), "a bare fence is no action");
        assert!(parse_reply("```\n```").is_empty());
    }

    #[test]
    fn a_thought_and_an_action_in_one_reply_are_both_kept() {
        let t = parse_reply("Thought: b2 blocks b1, so lift it first.\nAction: Unstack('b2', 'b1')");
        assert_eq!(t.thought.as_deref(), Some("b2 blocks b1, so lift it first."));
        assert_eq!(t.action.as_deref(), Some("Unstack('b2', 'b1')"));
        let t = parse_reply("**Think:** clear b1\n\n```python\nUnstack('b2', 'b1')\n```");
        assert_eq!((t.thought.as_deref(), t.action.as_deref()), (Some("clear b1"), Some("Unstack('b2', 'b1')")));
    }

    #[test]
    fn an_invented_trajectory_is_cut_at_the_first_action() {
        let reply = "Action: Pickup('b4')\nObservation: You pick up b4.\nAction: Stack('b4', 'b1')\nObservation: done";
        assert_eq!(parse_reply(reply), act("Pickup('b4')"));
        let reply = "Observation: The arm is empty.\nPickup('b4')";
        assert!(parse_reply(reply).is_empty(), "nothing the model wrote after inventing an observation is a move");
    }

    #[test]
    fn text_after_the_call_is_dropped() {
        assert_eq!(parse_reply("Action: Pickup('b1')  # lift it"), act("Pickup('b1')"));
        assert_eq!(parse_reply("Action: Stack('b1', 'b2'). Then I am done."), act("Stack('b1', 'b2')"));
        assert_eq!(parse_reply("Action: say('a (b')"), act("say('a (b')"));
        assert_eq!(parse_reply("Action: go to cabinet 1"), act("go to cabinet 1"), "raw commands pass through");
    }
}
