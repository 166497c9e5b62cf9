//! Snapshot tests of every screen and overlay at 80×24 and 160×48 (text, via ratatui's
//! TestBackend), plus app-level tests that feed engine events and key presses and check the
//! decisions sent back to the engine on the review tickets' channels.

use std::sync::Arc;

use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use ratatui::backend::TestBackend;
use ratatui::Terminal;
use tokio::sync::oneshot;

use super::app::{Action, App, Effect, Pane, Screen, Validator};
use super::color::ColorLevel;
use super::highlight::Highlighter;
use super::keymap::Keymap;
use super::sample;
use super::theme::Theme;
use super::{HomeOptions, RunChoice};
use crate::learn::review::ReviewTicket;
use crate::run::events::{ReviewDecision, ReviewRequest};

const SIZES: [(u16, u16); 2] = [(80, 24), (160, 48)];

fn validator() -> Validator {
    Box::new(|req: &ReviewRequest, text: &str| {
        if req.kind == crate::run::events::ProposalKind::Plan {
            return if text.trim().is_empty() { Err("the note is empty.".into()) } else { Ok(()) };
        }
        if !text.contains("def ") {
            return Err("the text defines no function.".into());
        }
        if text.contains("):\n    return (") {
            return Err("line 2: unclosed parenthesis.".into());
        }
        Ok(())
    })
}

/// `handle` plus what the runtime does with a decision: answer the ticket.
trait Drive {
    fn act(&mut self, action: Action) -> Vec<Effect>;
}

impl Drive for App {
    fn act(&mut self, action: Action) -> Vec<Effect> {
        let effects = self.handle(action);
        for e in &effects {
            if let Effect::Reply { review, decision } = e {
                self.send_reply(*review, decision.clone());
            }
        }
        effects
    }
}

fn new_app() -> App {
    let level = ColorLevel::TrueColor;
    let theme = Theme::built_in("dark", level);
    let hl = Arc::new(Highlighter::new(&theme.syntax, level, None));
    App::new(Keymap::default(), theme, hl, validator())
}

fn app_with(events: Vec<crate::run::events::EventRecord>) -> App {
    let mut app = new_app();
    for e in events {
        app.handle(Action::Engine(e));
    }
    app.now_ms = app.run.last_event_ms;
    app
}

fn finished_app() -> App {
    app_with(sample::sample_events())
}

fn key(c: char) -> Action {
    Action::Key(KeyEvent::new(KeyCode::Char(c), KeyModifiers::NONE))
}

fn code(k: KeyCode) -> Action {
    Action::Key(KeyEvent::new(k, KeyModifiers::NONE))
}

fn render(app: &App, w: u16, h: u16) -> Terminal<TestBackend> {
    let mut terminal = Terminal::new(TestBackend::new(w, h)).unwrap();
    terminal.draw(|f| super::ui::draw(app, f)).unwrap();
    terminal
}

fn screen_text(app: &App, w: u16, h: u16) -> String {
    render(app, w, h).backend().to_string()
}

fn snap(name: &str, app: &App) {
    for (w, h) in SIZES {
        let t = render(app, w, h);
        insta::assert_snapshot!(format!("{name}_{w}x{h}"), t.backend());
    }
}

fn ticket(review: u64, request: ReviewRequest) -> (ReviewTicket, oneshot::Receiver<ReviewDecision>) {
    let (tx, rx) = oneshot::channel();
    (ReviewTicket { review, request, reply: tx }, rx)
}

// ---------------------------------------------------------------- snapshots

#[test]
fn snapshot_episodes_finished_with_error_case() {
    let mut app = finished_app();
    app.screens.episodes.episode = 0; // the failed cool-1 episode of iteration 0
    app.handle(key('e')); // jump to the failing step
    app.handle(code(KeyCode::Enter)); // expand its sub-steps
    snap("episodes_error_case", &app);
}

#[test]
fn snapshot_episodes_live_streaming() {
    let mut app = app_with(sample::live_events());
    app.live = true;
    app.now_ms = app.run.last_event_ms + 4_000;
    app.handle(key('f'));
    app.handle(key('x'));
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("agent is replying"), "{text}");
    snap("episodes_live", &app);
}

/// Wide characters (CJK, emoji) in a goal, an observation and a streaming reply: text is
/// wrapped by display width, so all of it shows inside its pane, and no cell is overdrawn.
#[test]
fn snapshot_wide_text() {
    use crate::run::events::{Event, EventRecord};
    let mut events = sample::live_events();
    for r in events.iter_mut() {
        match &mut r.event {
            Event::EpisodeStarted { episode: 100, goal, .. } => *goal = "把冷却过的苹果放进橱柜 🍎 (put a cool apple in the cabinet)".into(),
            Event::EpisodeStep { episode: 100, observation, .. } => {
                *observation = "你从台面1上拿起了苹果1。冷蔵庫1は閉まっています。🧊 The fridge 1 is closed, end of observation.".into()
            }
            _ => {}
        }
    }
    let call = events.iter().rev().find_map(|r| if let Event::ModelCallStarted { call, .. } = r.event { Some(call) } else { None }).unwrap();
    let time_ms = events.last().unwrap().time_ms;
    events
        .push(EventRecord { seq: 0, time_ms, event: Event::ModelToken { call, text: "(fridge 1) 👍 然后把它放进橱柜里，任务完成。".into() } });
    let mut app = app_with(events);
    app.live = true;
    app.handle(key('f'));
    for (w, h) in SIZES {
        let text = screen_text(&app, w, h);
        assert_rows_fit(&text, w);
        assert!(text.contains("observation.") && text.contains("任务完成"), "{text}");
    }
    snap("wide_text_episodes", &app);
    app.handle(key('4'));
    app.handle(key('G'));
    app.handle(key('l'));
    for (w, h) in SIZES {
        assert_rows_fit(&screen_text(&app, w, h), w);
    }
    snap("wide_text_model_log", &app);
}

/// Every row of a `TestBackend` dump is exactly `w` columns between its quotes, and the cells
/// hidden behind a wide character are blank (nothing was drawn over half of one).
fn assert_rows_fit(text: &str, w: u16) {
    for row in text.lines() {
        let (cells, hidden) = row.split_once(" Hidden by multi-width symbols: ").unwrap_or((row, "[]"));
        assert_eq!(super::text::width(cells), w as usize + 2, "{row}");
        assert!(hidden.replace("\" \")", "").chars().all(|c| "[](), 0123456789".contains(c)), "{row}");
    }
}

#[test]
fn snapshot_library_source() {
    let mut app = finished_app();
    app.handle(key('2'));
    snap("library_source", &app);
}

#[test]
fn snapshot_library_diff_unified_and_split() {
    let mut app = finished_app();
    app.handle(key('2'));
    app.handle(key(',')); // view v1
    app.handle(key('j')); // put_in
    app.handle(key('d'));
    snap("library_diff_unified", &app);
    app.handle(key('s'));
    snap("library_diff_split", &app);
    // An older base: v2 against v0 of find_and_take shows the Plan note.
    app.handle(key('.'));
    app.handle(key('['));
    app.handle(key('k'));
    let text = screen_text(&app, 160, 48);
    assert!(text.contains("v0 → v2"), "{text}");
    assert!(text.contains("Look on countertops"), "{text}");
}

#[test]
fn snapshot_candidates() {
    let mut app = finished_app();
    app.handle(key('3'));
    snap("candidates", &app);
}

#[test]
fn snapshot_model_log_search() {
    let mut app = finished_app();
    app.handle(key('4'));
    app.handle(key('/'));
    for c in "cabinet".chars() {
        app.handle(key(c));
    }
    app.handle(code(KeyCode::Enter));
    assert!(app.screens.model_log.search.query.as_deref() == Some("cabinet"));
    snap("model_log_search", &app);
}

#[test]
fn snapshot_results() {
    let mut app = finished_app();
    app.handle(key('5'));
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("scripted"), "{text}");
    snap("results", &app);
}

#[test]
fn snapshot_history() {
    let mut app = finished_app();
    app.handle(key('6'));
    snap("history", &app);
}

/// A fork's log with a budget, stopped at it: the header shows the fork, the budget's status
/// and spent / budget; the History screen shows where the fork's own events begin.
#[test]
fn snapshot_history_of_a_fork_stopped_at_its_budget() {
    use crate::llm::budget::{Budget, BudgetLimit, Spend};
    use crate::run::events::{Event, EventRecord};
    let mut events = sample::sample_events();
    let at = events.iter().position(|r| matches!(r.event, Event::PhaseStarted { iteration: 1, .. })).expect("an iteration 1");
    let budget = Budget { max_model_calls: Some(40), max_cost_usd: Some(1.5), ..Budget::default() };
    let t = events[at - 1].time_ms;
    let extra = [
        Event::RunForked {
            parent: "runs/parent".into(),
            parent_run_id: "20261212-alfworld-cool".into(),
            iteration: 1,
            parent_events: at as u64,
            library: Some("fork-library.py".into()),
        },
        Event::BudgetSet { budget },
    ];
    for (i, e) in extra.into_iter().enumerate() {
        events.insert(at + i, EventRecord { seq: 0, time_ms: t, event: e });
    }
    events.retain(|r| !matches!(r.event, Event::RunFinished { .. }));
    let last = events.last().map(|r| r.time_ms).unwrap_or(t);
    events.push(EventRecord {
        seq: 0,
        time_ms: last,
        event: Event::BudgetReached { limit: BudgetLimit::ModelCalls, budget, spent: Spend { calls: 40, tokens: 9000, cost_usd: 0.25 } },
    });
    for (i, r) in events.iter_mut().enumerate() {
        r.seq = i as u64;
    }
    let mut app = app_with(events);
    app.handle(key('6'));
    let text = screen_text(&app, 160, 48);
    assert!(text.contains("budget reached") && text.contains("spent/budget") && text.contains("forked from 20261212-alfworld-cool at iteration 1"), "{text}");
    snap("fork_budget_history", &app);
}

#[test]
fn snapshot_review_update_overlay() {
    let mut app = app_with(sample::live_events());
    app.live = true;
    let (t, _rx) = ticket(7, sample::update_request());
    app.handle(Action::Review(t));
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("Review 1 of 1"), "{text}");
    snap("review_update", &app);
}

#[test]
fn snapshot_review_plan_overlay_with_queue() {
    let mut app = app_with(sample::live_events());
    app.live = true;
    let (t1, _r1) = ticket(8, sample::plan_request());
    let (t2, _r2) = ticket(9, sample::update_request());
    app.handle(Action::Review(t1));
    app.handle(Action::Review(t2));
    snap("review_plan_queue", &app);
}

#[test]
fn snapshot_help() {
    let mut app = finished_app();
    app.handle(key('?'));
    snap("help", &app);
}

fn home_options() -> HomeOptions {
    HomeOptions {
        envs: vec![
            ("alfworld-cool".into(), "Household: cool an object and put it somewhere (ALFWorld style)".into()),
            ("blocksworld".into(), "Robotic planning: stack blocks (PDDL)".into()),
        ],
        methods: vec!["learnact".into(), "act".into(), "react".into(), "voyager".into()],
        models: vec!["scripted".into(), "openai/gpt-4o".into()],
        default: RunChoice {
            env: "alfworld-cool".into(),
            method: "learnact".into(),
            agent_model: "scripted".into(),
            learner_model: "scripted".into(),
            samples: 2,
            iterations: 2,
            review: "each".into(),
            seed: 0,
            pace_ms: 0,
        },
        offline_notice: Some("No API key found: using the offline scripted model.".into()),
    }
}

#[test]
fn snapshot_home() {
    let app = new_app().with_home(home_options());
    snap("home", &app);
}

#[test]
fn snapshot_too_small() {
    let app = finished_app();
    let t = render(&app, 50, 12);
    insta::assert_snapshot!("too_small_50x12", t.backend());
    assert!(t.backend().to_string().contains("need at least 60×16"));
}

#[test]
fn snapshot_library_diff_styles() {
    // Colours carry meaning in a diff: snapshot the buffer with its styles once.
    let mut app = finished_app();
    app.handle(key('2'));
    app.handle(key(','));
    app.handle(key('j'));
    app.handle(key('d'));
    let t = render(&app, 80, 24);
    insta::assert_snapshot!("library_diff_styles_80x24", format!("{:?}", t.backend().buffer()));
}

/// An engine event as the log holds it, `seq` milliseconds after the run's first second.
fn record(seq: u64, event: crate::run::events::Event) -> crate::run::events::EventRecord {
    crate::run::events::EventRecord { seq, time_ms: 1_000 + seq, event }
}

/// A snapshot named here rather than where the test is, so that its file keeps the
/// `tui__tests__` name whichever submodule asks for it.
fn snap_as(name: &str, backend: &TestBackend) {
    insta::assert_snapshot!(name.to_string(), backend);
}

mod behaviour;
mod review_tools;
mod unscored;
mod viewers;
mod words;

/// A learned call's look-ups show in its expanded trajectory with their own mark, beside the
/// sub-steps it took.
#[test]
fn a_look_up_in_a_learned_call_is_shown_as_a_look_up() {
    let mut app = finished_app();
    for e in app.run.episodes.iter_mut() {
        for s in e.steps.iter_mut().filter(|s| !s.substeps.is_empty()) {
            s.substeps.push(crate::run::events::SubStep { action: "visible('apple 1')".into(), observation: "True".into(), valid: true, lookup: true });
        }
    }
    app.screens.episodes.episode = 0;
    app.handle(key('e'));
    app.handle(code(KeyCode::Enter));
    let text = screen_text(&app, 120, 40);
    assert!(text.contains("? visible('apple 1') → True"), "{text}");
    assert!(!text.contains("✓ visible('apple 1')"), "a look-up is not marked as a step taken: {text}");
}
