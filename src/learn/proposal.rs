//! Reading what the learner wrote: fenced Python blocks, and ActionLearn's
//! `Failed reason / Improve: Update|Plan: [function] / Content / Test case` answers. Models vary
//! case, spacing, brackets and markdown around these labels; all of that is accepted. A reply
//! that cannot be read is an error value with a reason, never a panic.

use regex::Regex;
use std::sync::LazyLock;

/// Every fenced code block that is Python or unlabelled, in order. Fences may be backticks or
/// tildes with an info string in any case (```` ```Python ````); a last fence that is never
/// closed runs to the end of the reply, as models cut off by a token limit leave it.
pub fn code_blocks(text: &str) -> Vec<String> {
    let mut blocks = Vec::new();
    let mut open: Option<(&str, bool, Vec<&str>)> = None;
    for line in text.lines() {
        let trimmed = line.trim_start();
        let fence = ["```", "~~~"].into_iter().find(|f| trimmed.starts_with(f));
        match (&mut open, fence) {
            (Some((marker, keep, body)), Some(f)) if f == *marker && trimmed.trim_start_matches(f).trim().is_empty() => {
                if *keep {
                    blocks.push(std::mem::take(body));
                }
                open = None;
            }
            (Some((_, _, body)), _) => body.push(line),
            (None, Some(f)) => {
                let info = trimmed.trim_start_matches(f).trim().to_ascii_lowercase();
                let python = matches!(info.split_whitespace().next().unwrap_or(""), "" | "python" | "py" | "python3" | "py3");
                open = Some((f, python, Vec::new()));
            }
            (None, None) => {}
        }
    }
    if let Some((_, true, body)) = open {
        blocks.push(body);
    }
    blocks.into_iter().filter(|b| b.iter().any(|l| !l.trim().is_empty())).map(|b| b.join("\n").trim_end().to_string() + "\n").collect()
}

/// The kind of improvement.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ImproveKind {
    Update,
    Plan,
}

/// A parsed ActionLearn answer.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Improvement {
    pub reason: String,
    pub kind: ImproveKind,
    /// The function named after `Update:`/`Plan:`, if any.
    pub target: Option<String>,
    /// For an Update the new code (every block in Content); for a Plan the note.
    pub content: String,
    /// The test-case code of an Update.
    pub test_case: Option<String>,
}

fn label(text: &str, name: &str) -> Option<(usize, usize)> {
    // `name:` at the start of a line, any case, optional markdown emphasis or heading marks.
    let pattern = format!(r"(?im)^[ \t>#*_-]*{}[ \t*_]*:[ \t*_]*", regex::escape(name).replace(r"\ ", r"[ \t]+"));
    let re = Regex::new(&pattern).ok()?;
    re.find(text).map(|m| (m.start(), m.end()))
}

/// Parses an ActionLearn reply. The reply may or may not repeat the "Failed reason:" that the
/// prompt ends with.
pub fn parse_improvement(reply: &str) -> Result<Improvement, String> {
    let text = if label(reply, "failed reason").is_some() { reply.to_string() } else { format!("Failed reason: {reply}") };
    let (_, reason_start) = label(&text, "failed reason").ok_or("no 'Failed reason:'")?;
    let (improve_start, improve_end) = label(&text, "improve").ok_or("the reply has no 'Improve:' line")?;
    if improve_start < reason_start {
        return Err("'Improve:' comes before 'Failed reason:'".into());
    }
    let reason = text[reason_start..improve_start].trim().to_string();
    let improve_line = text[improve_end..].lines().next().unwrap_or("").trim();
    let lower = improve_line.to_ascii_lowercase();
    let kind = match (lower.find("update"), lower.find("plan")) {
        (Some(u), Some(p)) => {
            if u < p {
                ImproveKind::Update
            } else {
                ImproveKind::Plan
            }
        }
        (Some(_), None) => ImproveKind::Update,
        (None, Some(_)) => ImproveKind::Plan,
        (None, None) => return Err(format!("'Improve:' names neither Update nor Plan: '{improve_line}'")),
    };
    #[allow(clippy::unwrap_used, reason = "a constant pattern, compiled by the unit tests")]
    static NAME: LazyLock<Regex> = LazyLock::new(|| Regex::new(r"[A-Za-z_][A-Za-z0-9_]*").unwrap());
    let after_kind = {
        let k = if kind == ImproveKind::Update { "update" } else { "plan" };
        let i = lower.find(k).map(|i| i + k.len()).unwrap_or(0);
        &improve_line[i..]
    };
    let target = NAME.find(after_kind).map(|m| m.as_str().to_string()).filter(|n| !["the", "target", "function"].contains(&n.to_ascii_lowercase().as_str()));
    let content_at = label(&text, "content");
    let test_at = label(&text, "test case");
    let content = match content_at {
        Some((_, start)) => {
            let end = test_at.map(|(s, _)| s).filter(|&s| s > start).unwrap_or(text.len());
            text[start..end].to_string()
        }
        None => text[improve_end..].to_string(),
    };
    let test_case = test_at.and_then(|(_, s)| test_case_code(&text[s..]));
    let content = match kind {
        ImproveKind::Update => {
            let code = code_blocks(&content).join("\n");
            if code.trim().is_empty() {
                return Err("an Update without code in a python fence".into());
            }
            code
        }
        ImproveKind::Plan => {
            let note = content.trim().replace("\n\n", "\n");
            if note.is_empty() {
                return Err("a Plan without a note".into());
            }
            note
        }
    };
    Ok(Improvement { reason, kind, target, content, test_case })
}

/// The test case after its label: its fenced blocks, or, when the learner wrote it without a
/// fence, the lines up to the first blank one if they are Python (with inline backticks taken
/// off).
fn test_case_code(after_label: &str) -> Option<String> {
    let fenced = code_blocks(after_label).join("\n");
    if !fenced.trim().is_empty() {
        return Some(fenced);
    }
    let lines: Vec<&str> =
        after_label.trim_start_matches([' ', '\t']).lines().skip_while(|l| l.trim().is_empty()).take_while(|l| !l.trim().is_empty()).collect();
    let code = lines.iter().map(|l| l.trim_end().trim_matches('`')).collect::<Vec<_>>().join("\n");
    let code = code.trim();
    (!code.is_empty() && crate::python::source::analyze(code, &[]).is_ok()).then(|| format!("{code}\n"))
}

/// Cleans a description reply: one line, no `Instruction:` label, no leading "Sure".
pub fn clean_description(reply: &str) -> String {
    let mut lines: Vec<&str> = reply.lines().collect();
    if lines.first().is_some_and(|l| l.contains("Sure") || l.contains("Absolutely")) && lines.len() > 1 {
        lines.remove(0);
    }
    let text = lines.join(" ");
    let text = text.trim();
    let text = text.strip_prefix("Instruction:").unwrap_or(text).trim();
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_every_python_block() {
        let t = "a\n```python\ndef f():\n    pass\n```\ntext\n```\nf()\n```\n```json\n{}\n```";
        assert_eq!(code_blocks(t), vec!["def f():\n    pass\n".to_string(), "f()\n".to_string()]);
    }

    #[test]
    fn fences_in_any_case_tildes_and_an_unclosed_last_fence() {
        assert_eq!(code_blocks("```Python\nf()\n```"), vec!["f()\n".to_string()]);
        assert_eq!(code_blocks("~~~py\nf()\n~~~\n"), vec!["f()\n".to_string()]);
        assert_eq!(code_blocks("Here:\n```PYTHON\ndef f():\n    return 1\n"), vec!["def f():\n    return 1\n".to_string()]);
        assert_eq!(code_blocks("```\n```"), Vec::<String>::new(), "an empty block is no code");
        assert_eq!(code_blocks("```bash\nls\n```\n```python\nx = '```'\n```"), vec!["x = '```'\n".to_string()]);
    }

    #[test]
    fn parses_updates_and_plans_tolerantly() {
        let update = "The arm was full.\n**Improve:** update : ['pickup_and_stack']\nContent: fixed\n```python\ndef pickup_and_stack(b, t):\n    Pickup(b)\n    Stack(b, t)\n```\nTest Case:\n```python\npickup_and_stack('b1','b2')\n```";
        let i = parse_improvement(update).unwrap();
        assert_eq!(i.kind, ImproveKind::Update);
        assert_eq!(i.target.as_deref(), Some("pickup_and_stack"));
        assert_eq!(i.reason, "The arm was full.");
        assert!(i.content.starts_with("def pickup_and_stack"));
        assert_eq!(i.test_case.as_deref(), Some("pickup_and_stack('b1','b2')\n"));

        let plan = "Failed reason: wrong order\nimprove: Plan: [move_block]\ncontent: Check that the target is clear.\n\nThen call it.";
        let p = parse_improvement(plan).unwrap();
        assert_eq!((p.kind, p.target.as_deref()), (ImproveKind::Plan, Some("move_block")));
        assert_eq!(p.content, "Check that the target is clear.\nThen call it.");
    }

    #[test]
    fn a_test_case_without_a_fence_is_still_read() {
        let reply = |test: &str| format!("Failed reason: x\nImprove: Update: [f]\nContent:\n```python\ndef f(b):\n    Pickup(b)\n```\nTest case:{test}");
        assert_eq!(parse_improvement(&reply(" f('b1')")).unwrap().test_case.as_deref(), Some("f('b1')\n"));
        assert_eq!(parse_improvement(&reply("\nf('b1')\nf('b2')\n\nThis checks both blocks.")).unwrap().test_case.as_deref(), Some("f('b1')\nf('b2')\n"));
        assert_eq!(parse_improvement(&reply(" `f('b1')`")).unwrap().test_case.as_deref(), Some("f('b1')\n"));
        assert_eq!(parse_improvement(&reply(" none is needed here.")).unwrap().test_case, None, "prose is no test case");
    }

    #[test]
    fn unreadable_replies_are_errors() {
        assert!(parse_improvement("I am not sure.").is_err());
        assert!(parse_improvement("Failed reason: x\nImprove: Rewrite everything").is_err());
        assert!(parse_improvement("Failed reason: x\nImprove: Update: [f]\nContent: no code here").is_err());
        assert!(parse_improvement("").is_err());
    }

    #[test]
    fn descriptions_are_one_line() {
        assert_eq!(clean_description("Sure, here it is:\nInstruction: Use f\nto do g."), "Use f to do g.");
    }
}
