//! ActionLearn fed with hand-written learner replies: the real binary trains on gripper with the
//! scripted agent and a learner behind an OpenAI-compatible server of ours that answers each
//! prompt with a reply written here. Sample 0 of ActionLearn rewrites the broken function,
//! sample 1 writes a note that names another function, sample 2 cannot be read. The test checks
//! what each becomes: the adopted library, the note's target and the discard event.

use std::path::PathBuf;
use std::process::Command;
use std::sync::{Arc, Mutex};

use learnact::run::events::{Event, EventRecord, Library, ProposalKind};
use tokio::io::AsyncWriteExt;
use tokio::net::TcpListener;

/// The created library: `carry_two_balls` forgets to walk to the other room, so its drops fail
/// and ActionLearn gets an error case inside it.
pub(crate) const CREATED: &str = r#"Here are two high-level actions.
```python
def carry_two_balls(ball1, ball2, from_room, to_room):
    pick(ball1, from_room, 'left')
    pick(ball2, from_room, 'right')
    drop(ball1, to_room, 'left')
    drop(ball2, to_room, 'right')

def drop_two(ball1, ball2, room):
    drop(ball1, room, 'left')
    drop(ball2, room, 'right')
```"#;

/// The fixed function as the reply writes it, comment included.
pub(crate) const FIXED: &str = "def carry_two_balls(ball1, ball2, from_room, to_room):
    pick(ball1, from_room, 'left')
    pick(ball2, from_room, 'right')
    # the balls go to the other room before they are dropped
    move(from_room, to_room)
    drop(ball1, to_room, 'left')
    drop(ball2, to_room, 'right')";

pub(crate) const NOTE: &str = "Call drop_two only in the room the balls must reach, after walking there with both grippers full.";

pub(crate) const UNREADABLE: &str = "I looked at the trajectory and I am not sure what went wrong there.";

pub(crate) fn update_reply() -> String {
    format!(
        "Failed reason: carry_two_balls dropped the balls without walking to the target room.\nImprove: Update: [carry_two_balls]\nContent: The function can be improved as\n```python\n{FIXED}\n```\nTest case:\n```python\ncarry_two_balls('ball1', 'ball2', 'rooma', 'roomb')\n```"
    )
}

pub(crate) fn plan_reply() -> String {
    format!("Failed reason: the balls were dropped in the wrong room.\nImprove: Plan: [drop_two]\nContent: {NOTE}")
}

/// The hand-written answer to one request, chosen by the prompt's task heading and, for
/// ActionLearn, by the sample (the config's seed 1 becomes 1, 2, 3 for samples 0, 1, 2).
fn answer(body: &serde_json::Value) -> String {
    let prompt = body["messages"].as_array().and_then(|m| m.iter().rev().find(|m| m["role"] == "user")).and_then(|m| m["content"].as_str()).unwrap_or("");
    let seed = body["seed"].as_u64().unwrap_or(0);
    if prompt.contains("## Task: write high-level actions") {
        CREATED.to_string()
    } else if prompt.contains("## Task: describe a high-level action") {
        "Use this function to move balls with both grippers; the robot must be where the balls are.".to_string()
    } else if prompt.contains("## Task: improve the high-level actions") {
        match seed {
            1 => update_reply(),
            2 => plan_reply(),
            _ => UNREADABLE.to_string(),
        }
    } else {
        // The re-asks after an unreadable answer, and anything else: still unreadable.
        UNREADABLE.to_string()
    }
}

/// Serves chat completions as event streams, each answered by `answer`; returns the base URL
/// and the request bodies seen.
pub(crate) async fn serve(answer: fn(&serde_json::Value) -> String) -> (String, Arc<Mutex<Vec<String>>>) {
    let listener = TcpListener::bind("127.0.0.1:0").await.unwrap();
    let url = format!("http://{}/v1", listener.local_addr().unwrap());
    let seen = Arc::new(Mutex::new(Vec::new()));
    let seen2 = seen.clone();
    tokio::spawn(async move {
        loop {
            let Ok((mut sock, _)) = listener.accept().await else { return };
            let seen = seen2.clone();
            tokio::spawn(async move {
                let Some((_, body)) = super::support::read_http_request(&mut sock).await else { return };
                let request: serde_json::Value = serde_json::from_str(&body).unwrap_or_default();
                seen.lock().unwrap().push(body);
                let text = answer(&request);
                super::support::write_streamed_reply(&mut sock, &text).await;
                let _ = sock.shutdown().await;
            });
        }
    });
    (url, seen)
}

pub(crate) fn events(dir: &std::path::Path) -> Vec<Event> {
    std::fs::read_to_string(dir.join("events.jsonl")).unwrap().lines().filter_map(|l| serde_json::from_str::<EventRecord>(l).ok()).map(|r| r.event).collect()
}

fn function<'a>(library: &'a Library, name: &str) -> &'a learnact::run::events::LearnedAction {
    library.actions.iter().find(|a| a.name == name).unwrap_or_else(|| panic!("{name} is in the library: {library:?}"))
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn hand_written_learner_replies_become_an_update_a_note_on_the_named_function_and_a_discard() {
    let (url, seen) = serve(answer).await;
    let root = std::env::temp_dir().join(format!("learnact-learner-replies-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    std::fs::create_dir_all(&root).unwrap();
    let config = root.join("config.toml");
    std::fs::write(&config, format!("[learner]\nbase_url = \"{url}\"\nseed = 1\n")).unwrap();
    let dir: PathBuf = root.join("run");
    let bin = env!("CARGO_BIN_EXE_learnact");
    let args = [
        "train",
        "--review",
        "auto",
        "--env",
        "gripper",
        "--model",
        "scripted",
        "--learner-model",
        "hand-written",
        "--config",
        config.to_str().unwrap(),
        "--samples",
        "3",
        "--iterations",
        "1",
        "--test",
        "p02",
        "--headless",
        "--run-dir",
        dir.to_str().unwrap(),
    ]
    .map(String::from);
    let out =
        tokio::task::spawn_blocking(move || Command::new(bin).args(args).env_remove("OPENAI_API_KEY").env("NO_COLOR", "1").output().unwrap()).await.unwrap();
    assert!(out.status.success(), "train failed: {}\n{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(seen.lock().unwrap().iter().any(|b| b.contains("## Task: improve the high-level actions")), "the learner was asked to improve the functions");

    let events = events(&dir);
    let added = |kind: ProposalKind| {
        events.iter().find_map(|e| match e {
            Event::CandidateAdded { iteration: 1, kind: k, library, .. } if *k == kind => Some(library.clone()),
            _ => None,
        })
    };
    // The Update: the function as the reply wrote it, its comment kept.
    let updated = added(ProposalKind::Update).expect("the Update entered the pool");
    assert_eq!(function(&updated, "carry_two_balls").source.trim(), FIXED);
    // The Plan names drop_two: the note goes there, not to the function that failed.
    let noted = added(ProposalKind::Plan).expect("the Plan entered the pool");
    assert_eq!(function(&noted, "drop_two").notes, vec![NOTE.to_string()]);
    assert!(function(&noted, "carry_two_balls").notes.is_empty(), "the failing function gets no note");
    // The unreadable reply is discarded with its text and the reason.
    let discarded = events.iter().find_map(|e| match e {
        Event::ProposalDiscarded { iteration: 1, candidate: 3, reason, reply } => Some((reason.clone(), reply.clone())),
        _ => None,
    });
    let (reason, reply) = discarded.expect("sample 2 (candidate D, after the incumbent A) was discarded");
    assert!(reason.starts_with("unreadable answer after"), "{reason}");
    assert_eq!(reply, UNREADABLE);
    // The Update fixes the training episodes, so it is the library adopted at the end.
    let adopted = events
        .iter()
        .rev()
        .find_map(|e| match e {
            Event::LibraryAdopted { library, .. } => Some(library.clone()),
            _ => None,
        })
        .expect("a library was adopted");
    assert_eq!(function(&adopted, "carry_two_balls").source.trim(), FIXED);
    let _ = std::fs::remove_dir_all(&root);
}
