//! Where the engine's events go: first durably into the run's log, then to every live watcher
//! (the TUI, headless progress). On resume the engine runs again from the start with the model
//! cache answering every finished call; events the earlier process already logged are
//! recognised by content and not written twice, and review decisions already taken are reused.

use parking_lot::Mutex;
use std::collections::HashMap;

use serde_json::Value as Json;
use tokio::sync::mpsc::UnboundedSender;

use crate::run::events::{Event, EventRecord, ReviewDecision};
use crate::run::store::{now_ms, EventLog, StoreError};

/// Fields that differ between an original call and its replay from the cache.
const VOLATILE: [&str; 4] = ["duration_ms", "cached", "cost_usd", "spent_on_retries"];

/// Fields a newer event schema added, by event type: a log written before them is resumed by
/// this build without its events being taken for new ones. (`schema` itself is the log's
/// version, not part of what happened; a model call's `episode` and `sample` follow from its
/// id.)
const ADDED_FIELDS: [(&str, &str); 3] = [("run_started", "schema"), ("model_call_started", "episode"), ("model_call_started", "sample")];

/// Fields that name a thing for people, by event type: a newer build may word them otherwise
/// (a learner call once `learn #0`, now `learn i1 B`), and a log an older build wrote is
/// resumed without its events being taken for new ones. A model call is still known by its id
/// (from its scope, sample and occurrence) and its messages.
const WORDING_FIELDS: [(&str, &str); 1] = [("model_call_started", "purpose")];

/// The identity of an event for resume: its JSON without volatile fields, nor those a newer
/// schema added or words otherwise.
pub fn canonical(event: &Event) -> String {
    // Events are plain data and always encode; the fallback only keeps this total.
    let mut v = serde_json::to_value(event).unwrap_or_else(|e| Json::String(e.to_string()));
    if let Json::Object(map) = &mut v {
        for k in VOLATILE {
            map.remove(k);
        }
        let kind = map.get("type").and_then(|t| t.as_str()).unwrap_or("").to_string();
        for (_, k) in ADDED_FIELDS.iter().chain(&WORDING_FIELDS).filter(|(t, _)| *t == kind) {
            map.remove(*k);
        }
    }
    v.to_string()
}

struct State {
    log: Option<EventLog>,
    /// Events of the earlier process not yet met again, by identity.
    pending: HashMap<String, usize>,
    next_live_seq: u64,
    watchers: Vec<UnboundedSender<EventRecord>>,
}

pub struct Emitter {
    state: Mutex<State>,
    decisions: HashMap<u64, (ReviewDecision, String)>,
    /// The earlier process's events, sent to watchers that join later.
    history: Vec<EventRecord>,
}

impl Emitter {
    /// An emitter with no log (tests, `bench` without a run directory).
    pub fn detached() -> Emitter {
        Emitter {
            state: Mutex::new(State { log: None, pending: HashMap::new(), next_live_seq: 0, watchers: Vec::new() }),
            decisions: HashMap::new(),
            history: Vec::new(),
        }
    }

    /// An emitter appending to `log`, which already holds `earlier` (a resumed run).
    pub fn with_log(log: EventLog, earlier: Vec<EventRecord>) -> Emitter {
        let mut pending = HashMap::new();
        let mut decisions = HashMap::new();
        // A fork's log begins with its parent's events, which its engine never emits again:
        // only what follows the fork point is waiting to be met.
        let own = earlier.iter().rposition(|r| matches!(r.event, Event::RunForked { .. })).map_or(0, |i| i + 1);
        for r in &earlier[own..] {
            match &r.event {
                Event::ReviewDecided { review, decision, reviewer } => {
                    decisions.insert(*review, (decision.clone(), reviewer.clone()));
                }
                // Events that depend on when things happened, not on what the run computed.
                Event::RunResumed { .. }
                | Event::RunFailed { .. }
                | Event::BudgetReached { .. }
                | Event::Notice { .. }
                | Event::ReviewTimedOut { .. }
                | Event::EpisodeNotScored { .. } => continue,
                _ => {}
            }
            *pending.entry(canonical(&r.event)).or_insert(0) += 1;
        }
        let next_live_seq = log.next_seq();
        Emitter { state: Mutex::new(State { log: Some(log), pending, next_live_seq, watchers: Vec::new() }), decisions, history: earlier }
    }

    /// Adds a live watcher; it first receives the events logged by an earlier process.
    pub fn watch(&self, tx: UnboundedSender<EventRecord>) {
        for r in &self.history {
            let _ = tx.send(r.clone());
        }
        self.state.lock().watchers.push(tx);
    }

    /// A decision the earlier process already recorded for this review, and who took it.
    pub fn earlier_decision(&self, review: u64) -> Option<(ReviewDecision, String)> {
        self.decisions.get(&review).cloned()
    }

    /// Records and broadcasts an event. Durable events are synced to disk before this returns.
    pub fn emit(&self, event: Event) -> Result<(), StoreError> {
        let mut s = self.state.lock();
        let record = if !event.is_durable() {
            EventRecord { seq: s.next_live_seq, time_ms: now_ms(), event }
        } else {
            if !s.pending.is_empty() {
                let key = canonical(&event);
                if let Some(n) = s.pending.get_mut(&key) {
                    *n -= 1;
                    if *n == 0 {
                        s.pending.remove(&key);
                    }
                    return Ok(());
                }
            }
            let record = match &mut s.log {
                // A durable event is synced before `emit` returns: off the runtime's worker,
                // so that the other lanes run while the disk catches up.
                Some(log) => crate::shared::blocking::off_runtime(|| log.append(event))?,
                None => EventRecord { seq: s.next_live_seq, time_ms: now_ms(), event },
            };
            s.next_live_seq = record.seq + 1;
            record
        };
        s.watchers.retain(|w| w.send(record.clone()).is_ok());
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::events::Phase;

    #[test]
    fn resumed_runs_skip_events_already_logged() {
        let dir = std::env::temp_dir().join(format!("learnact-emitter-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("events.jsonl");
        {
            let (log, _) = EventLog::open(&path).unwrap();
            let e = Emitter::with_log(log, vec![]);
            e.emit(Event::PhaseStarted { iteration: 0, phase: Phase::Create }).unwrap();
            e.emit(Event::ModelCallFinished {
                call: 1,
                text: "x".into(),
                prompt_tokens: 1,
                completion_tokens: 1,
                cost_usd: 0.5,
                cached: false,
                duration_ms: 900,
                usage_source: Default::default(),
                cached_prompt_tokens: 0,
                finish_reason: None,
                spent_on_retries: None,
            })
            .unwrap();
        }
        let (log, contents) = EventLog::open(&path).unwrap();
        let e = Emitter::with_log(log, contents.records);
        let (tx, mut rx) = tokio::sync::mpsc::unbounded_channel();
        e.watch(tx);
        e.emit(Event::PhaseStarted { iteration: 0, phase: Phase::Create }).unwrap();
        e.emit(Event::ModelCallFinished {
            call: 1,
            text: "x".into(),
            prompt_tokens: 1,
            completion_tokens: 1,
            cost_usd: 0.0,
            cached: true,
            duration_ms: 1,
            usage_source: Default::default(),
            cached_prompt_tokens: 0,
            finish_reason: None,
            spent_on_retries: None,
        })
        .unwrap();
        e.emit(Event::PhaseStarted { iteration: 0, phase: Phase::Solve }).unwrap();
        let logged = crate::run::store::read_log(&path).unwrap().records;
        assert_eq!(logged.len(), 3);
        let mut seen = Vec::new();
        while let Ok(r) = rx.try_recv() {
            seen.push(r.seq);
        }
        assert_eq!(seen, vec![0, 1, 2], "history first, then only the new event");
    }

    #[test]
    fn a_model_call_an_older_build_named_otherwise_is_recognised() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("events.jsonl");
        let started = |purpose: &str, ask: &str| Event::ModelCallStarted {
            call: 7,
            role: crate::run::events::ModelRole::Learner,
            purpose: purpose.into(),
            model: "m".into(),
            messages: vec![crate::shared::Message::user(ask)],
            episode: None,
            sample: Some(0),
        };
        {
            let (mut log, _) = EventLog::open(&path).unwrap();
            log.append(started("learn #0", "Fix put_in.")).unwrap();
        }
        let (log, contents) = EventLog::open(&path).unwrap();
        let e = Emitter::with_log(log, contents.records);
        e.emit(started("learn i1 B", "Fix put_in.")).unwrap();
        assert_eq!(crate::run::store::read_log(&path).unwrap().records.len(), 1, "the call is not logged again");
        // Another call (other messages) under the new name is new.
        e.emit(started("learn i1 B", "Fix drop.")).unwrap();
        assert_eq!(crate::run::store::read_log(&path).unwrap().records.len(), 2);
    }

    #[test]
    fn a_forks_parent_events_are_not_waited_for() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("events.jsonl");
        {
            let (mut log, _) = EventLog::open(&path).unwrap();
            log.append(Event::PhaseStarted { iteration: 0, phase: Phase::Describe }).unwrap();
            log.append(Event::RunForked { parent: "p".into(), parent_run_id: "p".into(), iteration: 1, parent_events: 1, library: None }).unwrap();
        }
        let (log, contents) = EventLog::open(&path).unwrap();
        let e = Emitter::with_log(log, contents.records);
        // The same event as one of the parent's, met after the fork point, is the fork's own.
        e.emit(Event::PhaseStarted { iteration: 0, phase: Phase::Describe }).unwrap();
        assert_eq!(crate::run::store::read_log(&path).unwrap().records.len(), 3);
    }
}
