//! The paper's ablations of LearnAct as `bench` methods, each run offline and checked for what it
//! leaves out: descriptions, the usage example, learning iterations (sampling only), function
//! updates, notes, and sampling (K = 1).

use learnact::learn::settings::RunSettings;
use learnact::run::events::{Event, ModelRole, Phase, ProposalKind};

use super::learner_replies::{events, plan_reply, serve, update_reply, CREATED, UNREADABLE};
use super::support::{fresh_dir, run_learnact};

fn settings(dir: &std::path::Path) -> RunSettings {
    toml::from_str(&std::fs::read_to_string(dir.join("run.toml")).unwrap()).unwrap()
}

fn learner_purposes(events: &[Event]) -> Vec<String> {
    events.iter().filter_map(|e| if let Event::ModelCallStarted { role: ModelRole::Learner, purpose, .. } = e { Some(purpose.clone()) } else { None }).collect()
}

fn learned_kinds(events: &[Event]) -> Vec<ProposalKind> {
    events.iter().filter_map(|e| if let Event::CandidateAdded { iteration: 1.., kind, .. } = e { Some(*kind) } else { None }).collect()
}

#[test]
fn every_ablation_is_a_bench_method_that_leaves_out_its_part() {
    let root = fresh_dir("ablations", "bench");
    let split = root.join("split.toml");
    std::fs::write(&split, "train = [\"p07\", \"p08\", \"p16\"]\ntest = [\"p02\"]\n").unwrap();
    let runs = root.join("runs");
    let methods = "learnact,learnact-no-descriptions,learnact-no-usage,learnact-sampling-only,learnact-no-updates,learnact-no-notes,learnact-no-sampling";
    let out = run_learnact(&[
        "bench",
        "--env",
        "barman",
        "--methods",
        methods,
        "--model",
        "scripted",
        "--samples",
        "3",
        "--iterations",
        "1",
        "--split",
        split.to_str().unwrap(),
        "--runs-dir",
        runs.to_str().unwrap(),
    ]);
    let text = format!("{}\n{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "{text}");
    for m in methods.split(',') {
        assert!(text.contains(&format!("| {m} |")), "a row for {m}: {text}");
    }
    let run = |m: &str| runs.join(format!("barman-{m}-s0"));
    let libraries = |events: &[Event]| -> Vec<learnact::run::events::Library> {
        events.iter().filter_map(|e| if let Event::CandidateAdded { library, .. } = e { Some(library.clone()) } else { None }).collect()
    };

    // The full method, for contrast: it describes, writes usage examples, updates and notes.
    let full = events(&run("learnact"));
    let purposes = learner_purposes(&full);
    assert!(purposes.iter().any(|p| p.starts_with("describe")) && purposes.iter().any(|p| p == "usage example"), "{purposes:?}");
    assert!(settings(&run("learnact")).ablation.is_none());

    let no_desc = events(&run("learnact-no-descriptions"));
    assert!(!learner_purposes(&no_desc).iter().any(|p| p.starts_with("describe")), "no descriptions are asked for");
    let libs = libraries(&no_desc);
    assert!(libs.iter().any(|l| !l.actions.is_empty()) && libs.iter().all(|l| l.actions.iter().all(|a| a.description.is_empty())));
    assert!(libs.iter().any(|l| !l.usage.is_empty()), "the usage example stays");
    let agent_prompt = no_desc
        .iter()
        .find_map(|e| match e {
            Event::ModelCallStarted { role: ModelRole::Agent, messages, .. } if messages.iter().any(|m| m.content.contains("Besides the basic actions")) => {
                messages.last().map(|m| m.content.clone())
            }
            _ => None,
        })
        .expect("the agent was shown learned functions");
    let listed: Vec<&str> =
        agent_prompt.lines().skip_while(|l| !l.starts_with("Besides the basic actions")).skip(1).take_while(|l| l.starts_with("    ")).collect();
    assert!(!listed.is_empty() && listed.iter().all(|l| !l.contains(": ")), "signatures without descriptions: {listed:?}");

    let no_usage = events(&run("learnact-no-usage"));
    assert!(!learner_purposes(&no_usage).iter().any(|p| p == "usage example"));
    let libs = libraries(&no_usage);
    assert!(libs.iter().all(|l| l.usage.is_empty()) && libs.iter().any(|l| l.actions.iter().any(|a| !a.description.is_empty())));

    let sampling = events(&run("learnact-sampling-only"));
    assert_eq!(settings(&run("learnact-sampling-only")).iterations, 0);
    assert!(!sampling.iter().any(|e| matches!(e, Event::PhaseStarted { phase: Phase::Learn, .. })), "no ActionLearn");
    assert_eq!(sampling.iter().filter(|e| matches!(e, Event::CandidateAdded { iteration: 0, .. })).count(), 3, "K created candidates");

    // The scripted learner answers with the kinds its prompt allows, so these rows show the
    // prompt; that the engine refuses the other kind is `the_engine_refuses_the_kind_an_ablation_leaves_out`.
    let no_updates = events(&run("learnact-no-updates"));
    let kinds = learned_kinds(&no_updates);
    assert!(kinds.contains(&ProposalKind::Plan) && !kinds.contains(&ProposalKind::Update), "{kinds:?}");
    let no_notes = events(&run("learnact-no-notes"));
    let kinds = learned_kinds(&no_notes);
    assert!(kinds.contains(&ProposalKind::Update) && !kinds.contains(&ProposalKind::Plan), "{kinds:?}");

    // One creation sample: the creation calls all belong to sample 0 (a retry of it asks again
    // as sample 0, a second sample would be sample 1), and one creation candidate came of it.
    let single = events(&run("learnact-no-sampling"));
    assert_eq!(settings(&run("learnact-no-sampling")).samples, 1);
    let creation_samples: std::collections::BTreeSet<Option<u32>> = single
        .iter()
        .filter_map(|e| match e {
            Event::ModelCallStarted { role: ModelRole::Learner, purpose, sample, .. } if purpose.starts_with("create actions") => Some(*sample),
            _ => None,
        })
        .collect();
    assert_eq!(creation_samples.into_iter().collect::<Vec<_>>(), [Some(0)], "one creation sample");
    let created: Vec<u32> = single
        .iter()
        .filter_map(|e| match e {
            Event::CandidateAdded { iteration: 0, candidate, .. } | Event::ProposalDiscarded { iteration: 0, candidate, .. } => Some(*candidate),
            _ => None,
        })
        .collect();
    assert_eq!(created, [0], "one creation candidate, A");
}

/// A learner that ignores what its prompt allows: for ActionLearn, sample 0 answers with an
/// Update and sample 1 with a Plan (the config's seed 1 becomes 1 and 2), on every ask of that
/// conversation, the engine's re-asks included; everything else as `learner_replies`.
fn stubborn_learner(body: &serde_json::Value) -> String {
    let messages = body["messages"].as_array().cloned().unwrap_or_default();
    let user = |m: &&serde_json::Value| m["role"] == "user";
    let last = messages.iter().rev().find(user).and_then(|m| m["content"].as_str()).unwrap_or("");
    let improving = messages.iter().filter(user).any(|m| m["content"].as_str().is_some_and(|c| c.contains("## Task: improve the high-level actions")));
    if last.contains("## Task: write high-level actions") {
        CREATED.to_string()
    } else if last.contains("## Task: describe a high-level action") {
        "Use this function to move balls with both grippers; the robot must be where the balls are.".to_string()
    } else if improving {
        match body["seed"].as_u64() {
            Some(1) => update_reply(),
            Some(2) => plan_reply(),
            _ => UNREADABLE.to_string(),
        }
    } else {
        UNREADABLE.to_string()
    }
}

/// Trains gripper with the ablation against the stubborn learner; returns the run's events.
async fn ablated_run(url: &str, root: &std::path::Path, ablation: &str) -> Vec<Event> {
    let config = root.join("config.toml");
    std::fs::write(&config, format!("[learner]\nbase_url = \"{url}\"\nseed = 1\n")).unwrap();
    let dir = root.join(ablation);
    let args: Vec<String> = [
        "train",
        "--review",
        "auto",
        "--env",
        "gripper",
        "--model",
        "scripted",
        "--learner-model",
        "stubborn",
        "--config",
        config.to_str().unwrap(),
        "--ablation",
        ablation,
        "--samples",
        "2",
        "--iterations",
        "1",
        "--test",
        "p02",
        "--headless",
        "--run-dir",
        dir.to_str().unwrap(),
    ]
    .map(String::from)
    .to_vec();
    let out = tokio::task::spawn_blocking(move || super::support::learnact_command().args(args).env_remove("OPENAI_API_KEY").output().unwrap()).await.unwrap();
    assert!(out.status.success(), "{ablation}: {}\n{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    events(&dir)
}

/// The engine, not the learner, keeps an ablation: an Update proposed when updates are left
/// out (a note, when notes are) is refused with the reason, asked for again, never enters the
/// pool, and is discarded with the reason and the reply; the other kind is taken as usual.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_engine_refuses_the_kind_an_ablation_leaves_out() {
    let (url, _) = serve(stubborn_learner).await;
    let root = fresh_dir("ablations", "refusals");
    for (ablation, refused, kept, candidate, reason, reply) in [
        (
            "no-updates",
            ProposalKind::Update,
            ProposalKind::Plan,
            1,
            "this run learns notes only: answer with a Plan (a note on a function), not an Update",
            update_reply(),
        ),
        (
            "no-notes",
            ProposalKind::Plan,
            ProposalKind::Update,
            2,
            "this run learns by rewriting functions only: answer with an Update, not a Plan",
            plan_reply(),
        ),
    ] {
        let events = ablated_run(&url, &root, ablation).await;
        let kinds = learned_kinds(&events);
        assert!(!kinds.contains(&refused), "{ablation}: the {refused:?} entered the pool: {kinds:?}");
        assert!(kinds.contains(&kept), "{ablation}: the {kept:?} of the other sample is taken: {kinds:?}");
        // The learner is told why, in the re-ask of the refused sample.
        let told = events.iter().any(|e| match e {
            Event::ModelCallStarted { role: ModelRole::Learner, purpose, messages, .. } if purpose.ends_with(" again") => {
                messages.last().is_some_and(|m| m.content.contains(reason))
            }
            _ => false,
        });
        assert!(told, "{ablation}: no re-ask says {reason:?}");
        let discarded = events.iter().find_map(|e| match e {
            Event::ProposalDiscarded { iteration: 1, candidate: c, reason, reply } if *c == candidate => Some((reason.clone(), reply.clone())),
            _ => None,
        });
        let (why, text) = discarded.unwrap_or_else(|| panic!("{ablation}: candidate {candidate} was not discarded"));
        assert!(why.starts_with("unreadable answer after ") && why.ends_with(reason), "{ablation}: {why}");
        assert_eq!(text, reply, "{ablation}: the discard keeps the reply");
        assert!(
            !events.iter().any(|e| matches!(e, Event::CandidateAdded { iteration: 1, candidate: c, .. } if *c == candidate)),
            "{ablation}: candidate {candidate} was discarded and added"
        );
    }
}

#[test]
fn an_ablation_belongs_to_learnact_and_is_a_flag_of_train() {
    let dir = fresh_dir("ablations", "flag");
    let out =
        run_learnact(&["train", "--env", "gripper", "--method", "act", "--ablation", "no-notes", "--headless", "--run-dir", dir.join("r").to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("the ablation no-notes is a variant of LearnAct, not of act"), "{err}");
    let out = run_learnact(&["bench", "--env", "gripper", "--methods", "learnact-no-such-thing"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("LearnAct's ablations: learnact-no-descriptions"), "{err}");
}
