//! The baselines inside the engine: Voyager shows only the retrieved skills in the prompt, but
//! every verified skill stays callable, so a retrieved skill that calls one that was not
//! retrieved runs instead of failing its name check.

use std::sync::Arc;

use learnact::learn::review::AutoReviewer;
use learnact::learn::settings::{Method, Preset, RunSettings};
use learnact::run::events::{Event, LearnedAction, Library};

use super::support::scripted_context;

fn skill(name: &str, source: &str, description: &str) -> LearnedAction {
    LearnedAction { name: name.into(), source: source.into(), description: description.into(), notes: vec![] }
}

#[tokio::test(flavor = "multi_thread")]
async fn a_retrieved_voyager_skill_may_call_one_that_was_not_retrieved() {
    let all: Vec<String> = (1..=20).map(|i| format!("p{i:02}")).collect();
    let mut s = RunSettings::new("voyager".into(), "blockworld", Method::Voyager, Preset::Improved, vec!["p04".into()], &all);
    s.test = (1..=8).map(|i| format!("p{i:02}")).collect();
    let (ctx, mut rx) = scripted_context(s, Arc::new(AutoReviewer));
    // The helper's name and description share no word with any goal, so it is never retrieved.
    let goal_words = "the goal is that b1 b2 b3 on and";
    let library = Library {
        actions: vec![
            skill("unstack_and_putdown", "def unstack_and_putdown(block, below):\n    lift_clear(block, below)\n    Putdown(block)\n", goal_words),
            skill("pickup_and_stack", "def pickup_and_stack(block, target):\n    Pickup(block)\n    Stack(block, target)\n", goal_words),
            skill("stack_all", "def stack_all(block, target):\n    Stack(block, target)\n    Stack(block, target)\n", goal_words),
            skill("lift_clear", "def lift_clear(block, below):\n    Unstack(block, below)\n", "zzz"),
        ],
        ..Library::default()
    };
    let results = learnact::learn::test(&ctx, &library).await.unwrap();
    assert_eq!(results.problems.len(), 8);
    let (mut shown, mut called) = (false, 0);
    while let Ok(r) = rx.try_recv() {
        match &r.event {
            Event::Notice { message } => assert!(!message.contains("does not load"), "{message}"),
            Event::ModelCallStarted { messages, .. } => {
                let prompt = &messages.last().unwrap().content;
                assert!(!prompt.contains("lift_clear("), "an unretrieved skill is not shown");
                shown |= prompt.contains("unstack_and_putdown(");
            }
            Event::EpisodeStep { action, error, substeps, .. } if action.starts_with("unstack_and_putdown(") => {
                assert!(error.is_none(), "{action}: {error:?}");
                assert!(substeps.first().is_some_and(|s| s.action.starts_with("Unstack(")), "{action}: the helper ran");
                called += 1;
            }
            _ => {}
        }
    }
    assert!(shown, "the retrieved skills are shown");
    assert!(called > 0, "the agent called the skill that calls the unretrieved helper");
}
