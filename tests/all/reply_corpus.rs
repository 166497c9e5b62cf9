//! The reply readers over a corpus of real and realistic replies: the local model's recorded
//! ones (`tests/data/real-replies/smollm2.jsonl`) and the markdown and prose habits of large chat
//! models (headings, bold labels, "Sure! Here is…", fences with info strings, explanations after
//! the code). Every reader must take what is there and nothing else, and never panic.

use learnact::agent::parse_reply;
use learnact::learn::library::{description_problem, usage_problem};
use learnact::learn::proposal::{code_blocks, parse_improvement, ImproveKind};

#[test]
fn agent_turns_in_the_habits_of_chat_models() {
    let cases: &[(&str, Option<&str>, Option<&str>)] = &[
        ("Sure! The next step is to lift b2.\n\nAction: Unstack('b2', 'b1')", None, Some("Unstack('b2', 'b1')")),
        ("**Thought:** b1 must be clear first.\n**Action:** `Unstack('b2', 'b1')`", Some("b1 must be clear first."), Some("Unstack('b2', 'b1')")),
        ("### Action\n```python\nStack('b1', 'b2')\n```\nThis puts b1 on b2.", None, Some("Stack('b1', 'b2')")),
        ("Action: Pickup('b1')\nObservation: The arm is holding b1.\nAction: Stack('b1', 'b2')", None, Some("Pickup('b1')")),
        ("Think: the goal holds once b1 is on b2", Some("the goal holds once b1 is on b2"), None),
        ("```", None, None),
        ("", None, None),
        ("I'm sorry, I can't determine the next action.", None, None),
        ("> Action: Putdown('b3').", None, Some("Putdown('b3')")),
        ("Action: Stack(\"b1\", \"b2\")  # b2 is clear now", None, Some("Stack(\"b1\", \"b2\")")),
    ];
    for (reply, thought, action) in cases {
        let turn = parse_reply(reply);
        assert_eq!((turn.thought.as_deref(), turn.action.as_deref()), (*thought, *action), "{reply:?}");
    }
}

#[test]
fn learner_code_in_the_habits_of_chat_models() {
    let reply = "Sure! Here are two high-level actions.\n\n### Functions\n\n```Python\ndef clear(block, below):\n    Unstack(block, below)\n    Putdown(block)\n```\n\n**Explanation:** `clear` lifts the block.\n\n```python3\nclear('b2', 'b1')\n```\n\n```text\nnot code\n```";
    assert_eq!(
        code_blocks(reply),
        vec!["def clear(block, below):\n    Unstack(block, below)\n    Putdown(block)\n".to_string(), "clear('b2', 'b1')\n".to_string()]
    );
    let improvement = "### Failed reason:\nThe arm was not empty.\n\n### Improve: **Update**: [`pickup_and_stack`]\n\n**Content:**\n```python\ndef pickup_and_stack(b, t):\n    Pickup(b)\n    Stack(b, t)\n```\n\n**Test case:**\n```python\npickup_and_stack('b1', 'b2')\n```";
    let i = parse_improvement(improvement).unwrap();
    assert_eq!((i.kind, i.target.as_deref()), (ImproveKind::Update, Some("pickup_and_stack")));
    assert!(i.content.contains("def pickup_and_stack") && i.test_case.as_deref().unwrap_or("").contains("pickup_and_stack('b1', 'b2')"));
    let plan = "Failed reason: the block below was not clear\nImprove: Plan: [move_block]\nContent: Call move_block only when the block below is clear.";
    let p = parse_improvement(plan).unwrap();
    assert_eq!((p.kind, p.target.as_deref()), (ImproveKind::Plan, Some("move_block")));
    assert!(parse_improvement("I think the function is fine.").is_err());
}

#[test]
fn descriptions_and_usage_examples_in_the_habits_of_chat_models() {
    assert_eq!(description_problem("Use clear(block, below) to take a block off the one below it and put it on the table. The arm must be empty."), None);
    assert!(description_problem("```python\ndef clear(block, below):\n    ...\n```").is_some());
    assert!(description_problem("   \n").is_some());
    assert!(usage_problem("Goal: b1 on b2.\nObservation: b1 is clear.\nAction: clear('b2', 'b1')\nObservation: b1 is clear.").is_none());
    assert!(usage_problem("```python\nclear('b2', 'b1')\n```").is_some());
}

/// Every recorded reply of the local model goes through the reader of its kind without a panic,
/// and what the readers take from it is what the checks then judge.
#[test]
fn every_recorded_reply_of_the_local_model_is_read_without_a_panic() {
    let path = super::support::data("real-replies/smollm2.jsonl");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    let mut kinds = std::collections::BTreeMap::new();
    for line in text.lines().filter(|l| !l.trim().is_empty()) {
        let v: serde_json::Value = serde_json::from_str(line).expect("a fixture line");
        let (kind, reply) = (v["kind"].as_str().unwrap_or(""), v["reply"].as_str().unwrap_or(""));
        *kinds.entry(kind.to_string()).or_insert(0) += 1;
        match kind.trim_end_matches("-again") {
            "agent" => {
                let turn = parse_reply(reply);
                if let Some(a) = turn.action {
                    assert!(!a.is_empty() && !a.starts_with("```") && !a.contains("\nObservation"), "{reply:?} → {a:?}");
                }
            }
            // What a reader takes is in the reply, line for line.
            "create" => {
                let blocks = code_blocks(reply);
                if !reply.contains("```") && !reply.contains("~~~") {
                    assert!(blocks.is_empty(), "code from a reply without a fence: {reply:?}");
                }
                for line in blocks.iter().flat_map(|b| b.lines()).filter(|l| !l.trim().is_empty()) {
                    assert!(reply.lines().any(|r| r.trim_end() == line.trim_end()), "{line:?} is not a line of {reply:?}");
                }
            }
            "learn" => match parse_improvement(reply) {
                Ok(i) => {
                    assert!(reply.to_ascii_lowercase().contains("improve"), "read without an Improve label: {reply:?}");
                    assert!(!i.content.trim().is_empty(), "{reply:?}");
                    if i.kind == ImproveKind::Update {
                        for line in i.content.lines().chain(i.test_case.iter().flat_map(|t| t.lines())).filter(|l| !l.trim().is_empty()) {
                            assert!(reply.contains(line.trim()), "{line:?} is not in {reply:?}");
                        }
                    }
                }
                Err(reason) => assert!(!reason.is_empty(), "an unreadable reply gets a reason: {reply:?}"),
            },
            "describe" => {
                if description_problem(reply).is_none() {
                    assert!(!reply.trim().is_empty() && !reply.contains("```") && !reply.lines().any(|l| l.trim_start().starts_with("def ")), "{reply:?}");
                }
            }
            "usage" => match usage_problem(reply) {
                None => assert!(reply.lines().any(|l| l.trim().starts_with("Action:")), "an example without an Action line: {reply:?}"),
                Some(reason) => assert!(!reason.is_empty(), "{reply:?}"),
            },
            other => panic!("unknown kind {other}"),
        }
    }
    assert!(kinds.len() >= 4, "{kinds:?}");
}
