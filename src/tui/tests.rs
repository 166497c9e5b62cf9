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

// ---------------------------------------------------------------- app behaviour

#[test]
fn accept_sends_accept_and_records_history() {
    let mut app = app_with(sample::live_events());
    let (t, mut rx) = ticket(7, sample::update_request());
    app.handle(Action::Review(t));
    assert!(app.active_review().is_some());
    app.act(key('a'));
    assert_eq!(rx.try_recv().unwrap(), ReviewDecision::Accept);
    assert!(app.review.queue.is_empty());
    let last = app.run.history.last().unwrap();
    assert!(last.text.contains("accepted") && last.text.contains("(you)"), "{}", last.text);
}

#[test]
fn the_next_review_comes_up_with_its_keys_not_the_last_decision() {
    let mut app = app_with(sample::live_events());
    app.live = true;
    let (t, _rx) = ticket(7, sample::update_request());
    app.handle(Action::Review(t));
    app.act(key('a'));
    let decided = screen_text(&app, 80, 24);
    assert!(decided.contains("accepted") && !decided.contains("a accept"), "the decision is confirmed until something else happens: {decided}");
    let (t2, _rx2) = ticket(8, sample::plan_request());
    app.handle(Action::Review(t2));
    let next = screen_text(&app, 80, 24);
    let keys = next.lines().find(|l| l.contains("a accept")).unwrap_or_else(|| panic!("the new review shows the keys that decide it: {next}"));
    assert!(next.contains("Review 1 of 1") && keys.contains("✔ accepted"), "the confirmation goes before the keys: {next}");
    // Any other message (a decision that could not be sent) is shown instead of the keys.
    let (t3, _rx3) = ticket(9, sample::update_request());
    app.act(key('a'));
    app.status = Some("the decision could not be sent: test".into());
    app.handle(Action::Review(t3));
    let refused = screen_text(&app, 80, 24);
    assert!(refused.contains("the decision could not be sent: test") && !refused.contains("a accept"), "{refused}");
}

#[test]
fn a_decision_leaves_handle_as_an_effect() {
    let mut app = app_with(sample::live_events());
    let (t, mut rx) = ticket(7, sample::update_request());
    app.handle(Action::Review(t));
    let effects = app.handle(key('a'));
    assert_eq!(effects, vec![Effect::Reply { review: 7, decision: ReviewDecision::Accept }]);
    assert!(rx.try_recv().is_err(), "handle sends nothing itself");
    assert!(app.run.history.last().unwrap().text.contains("(you)"), "the history says so at once");
    app.send_reply(7, ReviewDecision::Accept);
    assert_eq!(rx.try_recv().unwrap(), ReviewDecision::Accept);
}

#[test]
fn a_reply_to_a_run_that_stopped_is_noted_in_the_history() {
    let mut app = app_with(sample::live_events());
    let (t, rx) = ticket(7, sample::update_request());
    app.handle(Action::Review(t));
    drop(rx);
    app.act(key('r'));
    let last = &app.run.history.last().unwrap().text;
    assert!(last.ends_with("(you) — the run had already stopped"), "{last}");
}

#[test]
fn reject_sends_reject() {
    let mut app = app_with(sample::live_events());
    let (t, mut rx) = ticket(7, sample::update_request());
    app.handle(Action::Review(t));
    app.act(key('r'));
    assert_eq!(rx.try_recv().unwrap(), ReviewDecision::Reject);
}

#[test]
fn valid_edit_is_rediffed_and_sent_as_edit() {
    let mut app = app_with(sample::live_events());
    let (t, mut rx) = ticket(7, sample::update_request());
    app.handle(Action::Review(t));
    let effects = app.handle(key('e'));
    let Some(Effect::OpenEditor { review, seed }) = effects.first().cloned() else { panic!("no editor effect: {effects:?}") };
    assert_eq!(review, 7);
    assert!(seed.contains("def put_in") && !seed.contains("def find_and_take"), "{seed}");
    let edited = "def put_in(obj, receptacle):\n    goto(receptacle)\n    open_receptacle(receptacle)\n    return put(obj, receptacle)\n";
    app.handle(Action::EditorDone { review: 7, result: Ok(edited.into()) });
    let r = app.review.queue.front().unwrap();
    assert_eq!(r.edited.as_deref(), Some(edited));
    assert!(r.diff.rows.iter().any(|row| matches!(row, super::diff::DiffRow::Line { text, .. } if text.contains("    open_receptacle(receptacle)"))));
    assert!(rx.try_recv().is_err(), "nothing is sent before accepting");
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("Edited and checked"), "{text}");
    app.act(key('a'));
    assert_eq!(rx.try_recv().unwrap(), ReviewDecision::edit(edited));
    assert!(app.run.history.last().unwrap().text.contains("edited"));
}

#[test]
fn invalid_edit_keeps_the_overlay_with_the_reason() {
    let mut app = app_with(sample::live_events());
    let (t, mut rx) = ticket(7, sample::update_request());
    app.handle(Action::Review(t));
    app.handle(key('e'));
    let bad = "def put_in(obj, receptacle):\n    return (put(obj\n";
    app.handle(Action::EditorDone { review: 7, result: Ok(bad.into()) });
    let r = app.review.queue.front().unwrap();
    assert!(r.edited.is_none());
    assert_eq!(r.rejected_edit.as_ref().map(|(_, why)| why.as_str()), Some("line 2: unclosed parenthesis."));
    assert!(rx.try_recv().is_err());
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("Edit refused"), "{text}");
    insta::assert_snapshot!("review_edit_refused_80x24", render(&app, 80, 24).backend());
    // Editing again starts from the refused text, so the fix is one keystroke away.
    let effects = app.handle(key('e'));
    assert!(matches!(effects.first(), Some(Effect::OpenEditor { seed, .. }) if seed.contains("return (put(obj")));
    // The original proposal can still be accepted.
    app.act(key('a'));
    assert_eq!(rx.try_recv().unwrap(), ReviewDecision::Accept);
}

#[test]
fn messages_name_the_keys_of_the_users_keymap() {
    let mut warnings = Vec::new();
    let keymap = Keymap::load(Some("[review]\naccept = \"Y\"\nreject = \"R\"\nedit = \"E\"\nundo_edit = \"U\"\n[input]\ncancel = \"ctrl-g\"\n"), &mut warnings);
    assert!(warnings.is_empty(), "{warnings:?}");
    let level = ColorLevel::TrueColor;
    let theme = Theme::built_in("dark", level);
    let hl = Arc::new(Highlighter::new(&theme.syntax, level, None));
    let mut app = App::new(keymap, theme, hl, validator());
    for e in sample::live_events() {
        app.handle(Action::Engine(e));
    }
    let (t, _rx) = ticket(7, sample::update_request());
    app.handle(Action::Review(t));
    app.handle(Action::EditorDone { review: 7, result: Ok("def put_in(obj, receptacle):\n    return (put(obj\n".into()) });
    let text = screen_text(&app, 160, 48);
    assert!(text.contains("Press E to edit again, Y to accept the original, R to reject."), "{text}");
    app.handle(Action::EditorDone { review: 7, result: Ok("def put_in(obj, receptacle):\n    return put(obj, receptacle)\n".into()) });
    assert_eq!(app.status.as_deref(), Some("edit checked: press Y to accept it (it is scored before it is adopted), U to go back to the proposal"));
    assert!(screen_text(&app, 160, 48).contains("(U drops the edit)"));
    app.handle(code(KeyCode::Esc)); // hide the overlay
    app.handle(key('?'));
    assert!(screen_text(&app, 160, 48).contains("^g closes"));
}

#[test]
fn editor_failure_changes_nothing() {
    let mut app = app_with(sample::live_events());
    let (t, mut rx) = ticket(7, sample::update_request());
    app.handle(Action::Review(t));
    app.handle(Action::EditorDone { review: 7, result: Err("`vi` exited with 1".into()) });
    assert!(app.review.queue.front().unwrap().edited.is_none());
    assert!(app.status.as_deref().unwrap_or("").contains("exited"));
    assert!(rx.try_recv().is_err());
}

#[test]
fn plan_note_inline_edit() {
    let mut app = app_with(sample::live_events());
    let (t, mut rx) = ticket(8, sample::plan_request());
    app.handle(Action::Review(t));
    app.handle(key('i'));
    assert!(app.review.note_input.is_some());
    app.handle(Action::Key(KeyEvent::new(KeyCode::Char('u'), KeyModifiers::CONTROL)));
    for c in "Try countertops first.".chars() {
        app.handle(key(c));
    }
    app.handle(code(KeyCode::Enter));
    assert!(app.review.note_input.is_none());
    assert_eq!(app.review.queue.front().unwrap().edited.as_deref(), Some("Try countertops first."));
    app.act(key('a'));
    assert_eq!(rx.try_recv().unwrap(), ReviewDecision::edit("Try countertops first."));
}

#[test]
fn queue_answers_each_ticket_on_its_own_channel() {
    let mut app = app_with(sample::live_events());
    let (t1, mut r1) = ticket(1, sample::update_request());
    let (t2, mut r2) = ticket(2, sample::plan_request());
    app.handle(Action::Review(t1));
    app.handle(Action::Review(t2));
    assert_eq!(app.review.queue.len(), 2);
    app.handle(code(KeyCode::Tab)); // look at the second first
    assert_eq!(app.review.queue.front().unwrap().review, 2);
    app.act(key('r'));
    assert_eq!(r2.try_recv().unwrap(), ReviewDecision::Reject);
    app.act(key('y'));
    assert_eq!(r1.try_recv().unwrap(), ReviewDecision::Accept);
    assert!(app.review.queue.is_empty());
}

#[test]
fn hidden_overlay_lets_keys_reach_screens_and_v_brings_it_back() {
    let mut app = app_with(sample::live_events());
    let (t, _rx) = ticket(1, sample::update_request());
    app.handle(Action::Review(t));
    app.handle(code(KeyCode::Esc));
    assert!(app.active_review().is_none());
    app.handle(key('3'));
    assert_eq!(app.screen, Screen::Candidates);
    app.handle(key('v'));
    assert!(app.active_review().is_some());
}

#[test]
fn quit_from_overlay_returns_quit() {
    let mut app = app_with(sample::live_events());
    let (t, rx) = ticket(1, sample::update_request());
    app.handle(Action::Review(t));
    let effects = app.handle(key('q'));
    assert_eq!(effects, vec![Effect::Quit]);
    drop(app);
    // Dropping the app drops the unanswered ticket: the engine sees a closed channel.
    let mut rx = rx;
    assert!(rx.try_recv().is_err());
}

#[test]
fn engine_decision_echo_does_not_duplicate_history() {
    let mut app = app_with(sample::live_events());
    let (t, _rx) = ticket(7, sample::update_request());
    app.handle(Action::Review(t));
    app.handle(key('a'));
    let n = app.run.history.len();
    app.handle(Action::Engine(crate::run::events::EventRecord {
        seq: 999,
        time_ms: app.run.last_event_ms + 1,
        event: crate::run::events::Event::ReviewDecided { review: 7, decision: ReviewDecision::Accept, reviewer: "tui".into() },
    }));
    assert_eq!(app.run.history.len(), n);
}

#[test]
fn streaming_tokens_go_to_the_running_episode() {
    let app = app_with(sample::live_events());
    let e = app.run.episodes.last().unwrap();
    let call = app.run.call(e.live_call.expect("a live call")).unwrap();
    assert!(call.reply.ends_with("Action: cool_with"), "{}", call.reply);
}

#[test]
fn home_enter_launches_with_the_chosen_settings() {
    let mut app = new_app().with_home(home_options());
    app.handle(key('l')); // env → blocksworld
    app.handle(key('j'));
    app.handle(key('l')); // method → act
    for _ in 0..7 {
        app.handle(key('j'));
    }
    assert_eq!(app.screens.home.as_ref().unwrap().current(), super::screens::home::Field::Pace);
    app.handle(key('l')); // pace → 100 ms a reply
    app.handle(key('j'));
    assert_eq!(app.screens.home.as_ref().unwrap().current(), super::screens::home::Field::Start);
    let effects = app.handle(code(KeyCode::Enter));
    let Some(Effect::Launch(choice)) = effects.first() else { panic!("{effects:?}") };
    assert_eq!(choice.env, "blocksworld");
    assert_eq!(choice.method, "act");
    assert_eq!(choice.pace_ms, 100, "the pace chosen on the form goes to the run");
    app.handle(Action::Launched(validator()));
    assert_eq!(app.screen, Screen::Episodes);
    assert!(app.live);
}

#[test]
fn home_model_is_typed() {
    let mut app = new_app().with_home(home_options());
    app.handle(key('j'));
    app.handle(key('j')); // agent model
    app.handle(key('e'));
    app.handle(Action::Key(KeyEvent::new(KeyCode::Char('u'), KeyModifiers::CONTROL)));
    for c in "ollama/qwen2.5-coder".chars() {
        app.handle(key(c));
    }
    app.handle(code(KeyCode::Enter));
    assert_eq!(app.screens.home.as_ref().unwrap().choice.agent_model, "ollama/qwen2.5-coder");
}

#[test]
fn redraw_only_when_something_changed() {
    let mut app = finished_app();
    assert!(app.take_dirty());
    assert!(!app.take_dirty());
    app.handle(Action::Tick(app.run.last_event_ms + 10)); // finished run: the clock does not move
    assert!(!app.take_dirty());
    app.handle(key('j'));
    assert!(app.take_dirty());
}

#[test]
fn trajectory_of_ten_thousand_steps_draws_the_selection() {
    let mut app = app_with(super::sample::long_trajectory(10_000));
    app.pane = Pane::Right;
    app.screens.episodes.step = Some(5_000);
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("5001"), "{text}");
    app.handle(key('G'));
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("10000"), "{text}");
}

#[test]
fn no_color_draws_without_colours() {
    let mut app = finished_app();
    app.theme = Theme::default_for(ColorLevel::None);
    app.highlighter = Arc::new(Highlighter::new(&app.theme.syntax, ColorLevel::None, None));
    app.handle(key('2'));
    let t = render(&app, 80, 24);
    let buf = t.backend().buffer();
    assert!(buf.content().iter().all(|c| c.fg == ratatui::style::Color::Reset && c.bg == ratatui::style::Color::Reset));
}

fn record(seq: u64, event: crate::run::events::Event) -> crate::run::events::EventRecord {
    crate::run::events::EventRecord { seq, time_ms: 1_000 + seq, event }
}

#[test]
fn a_reviewing_viewer_sends_decisions_through_the_run_directory() {
    use super::app::ReviewAccess;
    use crate::run::events::Event;
    let mut app = app_with(sample::live_events());
    app.review.access = ReviewAccess::Decide;
    app.handle(Action::Engine(record(900, Event::ReviewRequested { review: 41, request: sample::update_request() })));
    assert_eq!(app.review.queue.len(), 1, "the followed run's waiting review is shown");
    // The same request seen again (a resumed run) is not queued twice.
    app.handle(Action::Engine(record(901, Event::ReviewRequested { review: 41, request: sample::update_request() })));
    assert_eq!(app.review.queue.len(), 1);
    let effects = app.handle(key('a'));
    assert_eq!(effects, vec![Effect::FileDecision { review: 41, decision: ReviewDecision::Accept }]);
    assert!(app.review.queue.is_empty());
    // Someone else had decided first: the viewer is told, and the review is not shown again.
    app.handle(Action::DecisionFiled { review: 41, outcome: Ok(Some("bob@box (attach)".into())) });
    assert!(app.status.as_deref().unwrap_or("").contains("already been decided by bob"), "{:?}", app.status);
    app.handle(Action::Engine(record(902, Event::ReviewDecided { review: 41, decision: ReviewDecision::Reject, reviewer: "bob@box (attach)".into() })));
    assert!(app.review.queue.is_empty());
    let history: Vec<&str> = app.run.history.iter().map(|h| h.text.as_str()).collect();
    assert!(history.iter().any(|h| h.contains("bob@box")), "{history:?}");
}

#[test]
fn a_refused_remote_edit_comes_back_with_the_text_that_was_sent() {
    use super::app::ReviewAccess;
    use crate::run::events::Event;
    let mut app = app_with(sample::live_events());
    app.review.access = ReviewAccess::Decide;
    app.handle(Action::Engine(record(900, Event::ReviewRequested { review: 5, request: sample::update_request() })));
    let edit = "def mine():\n    pass\n".to_string();
    app.handle(Action::EditorDone { review: 5, result: Ok(edit.clone()) });
    let effects = app.handle(key('a'));
    assert_eq!(effects, vec![Effect::FileDecision { review: 5, decision: ReviewDecision::edit(edit.clone()) }]);
    app.handle(Action::DecisionFiled { review: 5, outcome: Ok(None) });
    app.handle(Action::Engine(record(901, Event::ReviewDecided { review: 5, decision: ReviewDecision::edit(edit.clone()), reviewer: "me".into() })));
    let mut again = sample::update_request();
    again.edit_error = Some("NameError: name 'Fly' is not defined".into());
    app.handle(Action::Engine(record(902, Event::ReviewRequested { review: 6, request: again })));
    let front = app.review.queue.front().expect("the refused edit is asked about again");
    assert_eq!(front.rejected_edit.as_ref().map(|(t, _)| t.as_str()), Some(edit.as_str()));
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("Edit refused"), "{text}");
}

#[test]
fn a_spectator_sees_waiting_reviews_but_cannot_decide() {
    use super::app::ReviewAccess;
    use crate::run::events::Event;
    let mut app = app_with(sample::live_events());
    app.read_only = true;
    app.review.access = ReviewAccess::Watch;
    app.handle(Action::Engine(record(900, Event::ReviewRequested { review: 3, request: sample::update_request() })));
    assert_eq!(app.review.queue.len(), 1);
    for c in ['a', 'r', 'e'] {
        assert!(app.handle(key(c)).is_empty(), "{c} did something");
    }
    assert_eq!(app.review.queue.len(), 1);
    assert!(app.status.as_deref().unwrap_or("").contains("read-only"));
    app.handle(Action::Engine(record(901, Event::ReviewDecided { review: 3, decision: ReviewDecision::Accept, reviewer: "ann".into() })));
    assert!(app.review.queue.is_empty());
    assert!(app.status.as_deref().unwrap_or("").contains("decided by ann"));
}

// ---------------------------------------------------------------- compare

fn compare_app() -> App {
    new_app().with_compare(super::screens::compare::CompareScreen::new(sample::comparison()))
}

#[test]
fn snapshot_compare_problems_and_library() {
    let app = compare_app();
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("cool-5") && text.contains("≠"), "{text}");
    // Wide enough: the library diff shares the screen with the table.
    let wide = screen_text(&app, 160, 48);
    assert!(wide.contains("Library · A → B") && wide.contains("find_and_take"), "{wide}");
    snap("compare_problems", &app);
}

#[test]
fn snapshot_compare_sections() {
    let mut app = compare_app();
    app.handle(code(KeyCode::Tab));
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("B (act) learned no actions."), "{text}");
    snap("compare_library", &app);
    app.handle(code(KeyCode::Tab));
    assert!(screen_text(&app, 80, 24).contains("samples"));
    snap("compare_settings", &app);
    app.handle(code(KeyCode::Tab));
    assert!(screen_text(&app, 80, 24).contains("2.000"));
    snap("compare_iterations", &app);
    app.handle(code(KeyCode::Tab));
    assert!(screen_text(&app, 80, 24).contains("total"));
    snap("compare_usage", &app);
    app.handle(code(KeyCode::Tab));
    assert_eq!(app.screens.compare.as_ref().map(|c| c.section), Some(super::screens::compare::Section::Problems));
}

#[test]
fn compare_filters_to_differences_and_quits() {
    let mut app = compare_app();
    app.handle(key('d'));
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("only ≠") && text.contains("cool-5") && !text.contains("cool-3"), "{text}");
    app.handle(key('j'));
    app.handle(key('G'));
    assert_eq!(app.handle(key('q')), vec![Effect::Quit]);
}

#[test]
fn compare_cycles_the_library_pair_with_three_runs() {
    let mut c = sample::comparison();
    let mut third = c.runs[1].clone();
    third.letter = "C".into();
    third.library = sample::library_v0();
    c = crate::run::compare::Comparison::of(vec![c.runs[0].clone(), c.runs[1].clone(), third]);
    let mut app = new_app().with_compare(super::screens::compare::CompareScreen::new(c));
    app.handle(code(KeyCode::Tab));
    assert!(screen_text(&app, 80, 24).contains("A → B"));
    app.handle(key(']'));
    assert!(screen_text(&app, 80, 24).contains("A → C"));
    app.handle(key('['));
    assert!(screen_text(&app, 80, 24).contains("A → B"));
}

#[test]
fn compare_never_panics_at_small_sizes() {
    let mut app = compare_app();
    for _ in 0..5 {
        for (w, h) in [(20, 5), (1, 1), (59, 15), (60, 16), (61, 17), (100, 20)] {
            let _ = screen_text(&app, w, h);
        }
        app.handle(code(KeyCode::Tab));
    }
    assert!(screen_text(&app, 20, 5).contains("small"));
}

#[test]
fn a_live_decision_that_lost_to_another_terminal_is_corrected_in_the_history() {
    use crate::run::events::Event;
    let mut app = app_with(sample::live_events());
    app.live = true;
    let (t, _rx) = ticket(12, sample::update_request());
    app.handle(Action::Review(t));
    app.handle(key('a'));
    app.handle(Action::Engine(record(950, Event::ReviewDecided { review: 12, decision: ReviewDecision::Reject, reviewer: "ann@box (attach)".into() })));
    let history: Vec<&str> = app.run.history.iter().map(|h| h.text.as_str()).collect();
    assert!(history.iter().any(|h| h.contains("ann@box (attach) had decided first") && h.contains("not used")), "{history:?}");
}

// ---------------------------------------------------------------- what viewers are told

/// The second header line at 80×24, trimmed.
fn header_line_2(app: &App) -> String {
    screen_text(app, 80, 24).lines().nth(1).unwrap_or("").trim_matches(|c| c == '"' || c == ' ').to_string()
}

#[test]
fn at_80_columns_the_header_shows_waiting_reviews_then_read_only_then_the_iteration_on_every_screen() {
    use super::app::ReviewAccess;
    use crate::run::events::Event;
    let mut app = app_with(sample::live_events());
    app.read_only = true;
    app.review.access = ReviewAccess::Watch;
    app.handle(Action::Engine(record(900, Event::ReviewRequested { review: 3, request: sample::update_request() })));
    app.handle(code(KeyCode::Esc)); // the overlay hidden: the header still says a review waits
    assert!(app.active_review().is_none());
    for c in ['1', '2', '3', '4', '5', '6'] {
        app.handle(key(c));
        let line = header_line_2(&app);
        assert!(line.starts_with("⚑ 1 review(s) waiting (v) · read-only · iteration 1/2 · solve"), "screen {c}: {line}");
    }
}

#[test]
fn snapshot_header_of_a_spectator_with_a_waiting_review() {
    use super::app::ReviewAccess;
    use crate::run::events::Event;
    let mut app = app_with(sample::live_events());
    app.read_only = true;
    app.review.access = ReviewAccess::Watch;
    app.engine_alive = Some(true);
    app.handle(Action::Engine(record(900, Event::ReviewRequested { review: 3, request: sample::update_request() })));
    app.handle(code(KeyCode::Esc));
    snap("spectator_review_waiting", &app);
}

#[test]
fn a_viewer_whose_engine_is_gone_says_so_and_decisions_wait_for_resume() {
    use super::app::ReviewAccess;
    use crate::run::events::Event;
    let mut app = app_with(sample::live_events());
    app.review.access = ReviewAccess::Decide;
    app.handle(Action::EngineLiveness(true));
    app.handle(Action::Engine(record(900, Event::ReviewRequested { review: 8, request: sample::update_request() })));
    let line1 = screen_text(&app, 80, 24).lines().next().unwrap_or("").to_string();
    assert!(line1.contains("● following") && !line1.contains("engine gone"), "{line1}");
    app.now_ms = app.run.last_event_ms + 5_000;
    let ticking = app.elapsed_secs();
    assert_eq!(ticking, (app.now_ms - app.run.started_ms.unwrap()) / 1000, "the clock runs while the engine is alive");

    app.handle(Action::EngineLiveness(false));
    let text = screen_text(&app, 80, 24);
    let line1 = text.lines().next().unwrap_or("");
    assert!(line1.contains("✘ engine gone") && !line1.contains("following"), "{line1}");
    assert!(app.elapsed_secs() < ticking, "the clock stops at the last event");
    app.status = None;
    let effects = app.handle(key('a'));
    assert_eq!(effects, vec![Effect::FileDecision { review: 8, decision: ReviewDecision::Accept }]);
    let status = app.status.clone().unwrap_or_default();
    assert!(status.contains("taken when the run resumes") && !status.contains("sent to the run"), "{status}");
    let last = app.run.history.last().map(|h| h.text.clone()).unwrap_or_default();
    assert!(last.contains("taken when the run resumes"), "{last}");

    // A resumed engine takes the lock again.
    app.handle(Action::EngineLiveness(true));
    assert!(screen_text(&app, 80, 24).lines().next().unwrap_or("").contains("● following"));
}

#[test]
fn keys_other_than_quit_and_help_do_nothing_while_the_terminal_is_too_small() {
    let mut app = app_with(sample::live_events());
    app.live = true;
    let (t, mut rx) = ticket(7, sample::update_request());
    app.act(Action::Review(t));
    render(&app, 50, 12);
    for c in ['a', 'r', 'e', '2', 'v'] {
        assert!(app.act(key(c)).is_empty(), "{c} did something behind the too-small screen");
    }
    assert_eq!(app.screen, Screen::Episodes);
    assert_eq!(app.review.queue.len(), 1);
    assert!(rx.try_recv().is_err(), "no decision was sent");
    app.handle(key('?'));
    assert!(app.help.visible);
    assert_eq!(app.handle(key('q')), vec![Effect::Quit]);
    // Enlarged again, the keys work.
    app.handle(key('?'));
    render(&app, 80, 24);
    app.act(key('a'));
    assert_eq!(rx.try_recv().ok(), Some(ReviewDecision::Accept));
}

// ---------------------------------------------------------------- calls name their episode

fn episode_started(episode: u64, problem: &str) -> crate::run::events::Event {
    crate::run::events::Event::EpisodeStarted {
        episode,
        iteration: 1,
        candidate: Some(episode as u32),
        stage: crate::run::events::Stage::Train,
        problem: problem.into(),
        goal: "put a cool apple in the cabinet".into(),
        observation: format!("You are in {problem}."),
        max_steps: 30,
    }
}

#[test]
fn streamed_text_goes_to_the_episode_its_call_names_while_episodes_run_side_by_side() {
    use crate::llm::types::Message;
    use crate::run::events::{Event, ModelRole};
    let mut app = app_with(sample::live_events());
    let base = app.run.last_event_ms;
    app.handle(Action::Engine(record(900, episode_started(501, "cool-2"))));
    app.handle(Action::Engine(record(901, episode_started(502, "cool-3"))));
    // The prompt quotes neither observation, and 502 started last: a guess would pick 502.
    let started = Event::ModelCallStarted {
        call: 77,
        role: ModelRole::Agent,
        purpose: "act".into(),
        model: "scripted".into(),
        messages: vec![Message::user("Observation: elsewhere\n>")],
        episode: Some(501),
        sample: Some(0),
    };
    app.handle(Action::Engine(record(902, started)));
    app.handle(Action::Engine(record(903, Event::ModelToken { call: 77, text: "Action: open(fridge)".into() })));
    let ep = |id| app.run.episode(id).unwrap();
    assert_eq!(ep(501).live_call, Some(77));
    assert_eq!(ep(502).live_call, None);
    assert_eq!(app.run.call(77).unwrap().episode, Some(501));
    assert_eq!(app.run.call(77).unwrap().reply, "Action: open(fridge)");
    assert!(app.run.last_event_ms >= base);
}

#[test]
fn a_log_whose_calls_do_not_name_their_episode_still_reads() {
    use crate::run::events::EventRecord;
    let mut app = app_with(sample::live_events());
    app.handle(Action::Engine(record(900, episode_started(501, "cool-2"))));
    // A schema-2 line: no `episode` and no `sample`.
    let line = r#"{"seq":901,"time_ms":2000,"type":"model_call_started","call":78,"role":"agent","purpose":"act","model":"scripted","messages":[{"role":"user","content":"You are in cool-2.\n>"}]}"#;
    let old: EventRecord = serde_json::from_str(line).expect("an older log's call still parses");
    app.handle(Action::Engine(old));
    let call = app.run.call(78).unwrap();
    assert_eq!((call.episode, call.sample), (Some(501), None), "the call is tied to the one open episode");
}

#[test]
fn side_by_side_in_a_narrow_library_says_why_instead_of_flipping_unseen() {
    let mut app = finished_app();
    app.handle(key('2'));
    app.handle(key('d'));
    render(&app, 80, 24);
    app.handle(key('s'));
    assert!(!app.screens.library.split, "a split nobody can see was switched on");
    let status = app.status.clone().unwrap_or_default();
    assert!(status.contains("needs 100 columns"), "{status}");
    render(&app, 160, 48);
    app.handle(key('s'));
    assert!(app.screens.library.split);
}

#[test]
fn the_tab_bar_carries_a_review_badge() {
    let mut app = app_with(sample::live_events());
    app.live = true;
    let (t, _rx) = ticket(7, sample::update_request());
    app.act(Action::Review(t));
    app.handle(code(KeyCode::Esc));
    let tabs = screen_text(&app, 80, 24).lines().nth(2).unwrap_or("").to_string();
    assert!(tabs.trim_end_matches('"').trim_end().ends_with("⚑ 1"), "{tabs}");
}

#[test]
fn model_log_search_counts_matching_calls_and_scrolls_to_the_match() {
    use crate::run::events::ModelRole;
    let mut script = sample::Script::default();
    let long: String = (0..120).map(|i| if i == 90 { "the zebra line\n".to_string() } else { format!("filler line {i}\n") }).collect();
    script.call(ModelRole::Learner, "first", "no match here", "nothing");
    script.call(ModelRole::Learner, "second", &long, "def f(x):\n    if x:\n        return x\n");
    script.call(ModelRole::Learner, "third", "zebra again", "ok");
    let mut app = app_with(script.records);
    app.handle(key('4'));
    app.handle(key('/'));
    for c in "zebra".chars() {
        app.handle(key(c));
    }
    app.handle(code(KeyCode::Enter));
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("/zebra: 2 of 3 calls"), "{text}");
    assert!(text.contains("the zebra line"), "the selected call is scrolled to its match:\n{text}");
    // The reply's code keeps its indentation.
    app.handle(key('l'));
    app.handle(key('G'));
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("│      if x:") && text.contains("│          return x"), "{text}");
}

#[test]
fn a_refusal_without_a_full_stop_does_not_run_into_the_next_sentence() {
    let mut app = app_with(sample::live_events());
    let mut request = sample::update_request();
    request.edit_error = Some("line 3: expected ')', found newline\n".into());
    let (t, _rx) = ticket(9, request);
    app.act(Action::Review(t));
    let text = screen_text(&app, 160, 48);
    assert!(text.contains("found newline. Press e"), "{text}");
}

#[test]
fn help_starts_with_the_keys_of_the_screen_on_show_and_says_when_there_is_more() {
    let mut app = finished_app();
    app.handle(key('2'));
    app.handle(key('?'));
    let text = screen_text(&app, 80, 24);
    let first_section = text.lines().find(|l| l.contains(" screen") || l.contains("Everywhere")).unwrap_or("");
    assert!(first_section.contains("Library screen"), "{text}");
    assert!(text.contains("↓ more"), "{text}");
}

// ---------------------------------------------------------------- one identity per proposal

/// The Update of iteration 1 as it would come after failing its code check.
fn failed_update_request() -> ReviewRequest {
    let mut r = sample::update_request();
    r.proposed = r.current.clone();
    r.failed_check = Some(crate::run::events::FailedCheck {
        error: "line 3: `is_open` is not defined.".into(),
        reply: "Improve: Update: [put_in]\n```python\ndef put_in(obj, receptacle):\n    if not is_open(receptacle):\n        open_receptacle(receptacle)\n```"
            .into(),
        code: "def put_in(obj, receptacle):\n    if not is_open(receptacle):\n        open_receptacle(receptacle)\n".into(),
    });
    r
}

#[test]
fn a_failed_proposal_is_edited_into_shape_or_discarded_never_accepted_as_it_is() {
    let mut app = app_with(sample::live_events());
    let (t, mut rx) = ticket(7, failed_update_request());
    app.handle(Action::Review(t));
    snap("review_failed_check", &app);
    app.act(key('a'));
    assert!(rx.try_recv().is_err(), "nothing to accept as it is");
    assert!(app.status.as_deref().unwrap_or("").contains("failed its code check"), "{:?}", app.status);
    let effects = app.handle(key('e'));
    let Some(Effect::OpenEditor { seed, .. }) = effects.first().cloned() else { panic!("{effects:?}") };
    assert!(seed.contains("is_open(receptacle)"), "the edit starts from the code that failed: {seed}");
    let fixed = "def put_in(obj, receptacle):\n    open_receptacle(receptacle)\n    return put(obj, receptacle)\n";
    app.handle(Action::EditorDone { review: 7, result: Ok(fixed.into()) });
    app.act(key('a'));
    assert_eq!(rx.try_recv().unwrap(), ReviewDecision::edit(fixed));
    let last = &app.run.history.last().unwrap().text;
    assert!(last.starts_with("✚ rescued by an edit iteration 1 · candidate B · Update `put_in` (failed its check)"), "{last}");
}

#[test]
fn a_checked_edit_of_a_winner_can_be_adopted_unscored() {
    let mut app = app_with(sample::live_events());
    let mut winner = sample::update_request();
    winner.mu = Some(1.5);
    let (t, mut rx) = ticket(7, winner);
    app.handle(Action::Review(t));
    let edited = "def put_in(obj, receptacle):\n    open_receptacle(receptacle)\n    return put(obj, receptacle)\n";
    app.handle(Action::EditorDone { review: 7, result: Ok(edited.into()) });
    assert!(app.status.as_deref().unwrap_or("").contains("S to adopt it without scoring"), "{:?}", app.status);
    app.act(key('S'));
    assert_eq!(rx.try_recv().unwrap(), ReviewDecision::Edit { text: edited.into(), unscored: true });

    // Before scoring (review mode each) there is no winner's score to skip.
    let (t, mut rx) = ticket(8, sample::update_request());
    app.handle(Action::Review(t));
    app.handle(Action::EditorDone { review: 8, result: Ok(edited.into()) });
    app.act(key('S'));
    assert!(rx.try_recv().is_err());
    assert!(app.status.as_deref().unwrap_or("").contains("review mode best"), "{:?}", app.status);
}

#[test]
fn a_rejected_proposal_stays_listed_under_its_letter() {
    use crate::run::events::Event;
    let mut events = sample::sample_events();
    let seq = events.len() as u64;
    let mut rejected = sample::plan_request();
    rejected.candidate = 3;
    events.push(record(seq, Event::ReviewRequested { review: 77, request: rejected }));
    events.push(record(seq + 1, Event::ReviewDecided { review: 77, decision: ReviewDecision::Reject, reviewer: "me".into() }));
    let mut app = app_with(events);
    let c = app.run.candidates.iter().find(|c| (c.iteration, c.candidate) == (2, 3)).expect("the rejected proposal is listed");
    assert!(c.rejected && !c.adopted && c.label() == "D");
    app.handle(key('3'));
    let text = screen_text(&app, 80, 24);
    let row = text.lines().find(|l| l.contains(" D ")).unwrap_or_else(|| panic!("{text}"));
    assert!(row.contains('✘') && row.contains("Plan"), "{row}");
    let history = app.run.history.iter().map(|h| h.text.as_str()).collect::<Vec<_>>();
    assert!(history.contains(&"✘ rejected iteration 2 · candidate D · Plan `find_and_take` (me)"), "{history:#?}");
}

// ---------------------------------------------------------------- what reviewers of such tools ask for

/// The rows of the Episodes list as drawn (between the list's borders, after its header).
fn episode_rows(text: &str) -> Vec<String> {
    text.lines().skip(5).map(|l| l.chars().skip(2).take(28).collect::<String>()).filter(|l| l.contains("cool-")).collect()
}

#[test]
fn f_lists_only_the_failed_episodes_and_says_how_many_of_how_many() {
    let mut app = finished_app();
    // The sample run's episodes: iteration 0 cool-1 failed and cool-2 solved; iteration 1 two
    // solved and one failed; the test stage cool-3 solved and cool-4 failed.
    app.handle(key('F'));
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("Episodes · failed 3 of 7"), "{text}");
    let rows = episode_rows(&text);
    assert_eq!(rows.len(), 3, "{text}");
    assert!(rows.iter().all(|r| r.contains("✘ fail")), "{rows:#?}");
    assert!(!text.contains("✔ ok"), "{text}");
    // The selection moves only among the listed ones, and the trajectory is theirs.
    app.handle(key('G'));
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("cool-4 · episode 1 · failed"), "{text}");
    snap("episodes_failed_only", &app);
    app.handle(key('F'));
    assert!(screen_text(&app, 80, 24).contains("Episodes (7)"));
}

#[test]
fn with_nothing_failed_the_filter_says_so_and_a_failure_joins_the_list() {
    let mut app = app_with(sample::live_events()[..12].to_vec());
    assert!(app.run.episodes.is_empty() || app.run.episodes.iter().all(|e| e.status != crate::tui::run_state::EpisodeStatus::Failed));
    app.handle(key('F'));
    assert_eq!(app.status.as_deref(), Some("no episode has failed yet"));
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("Episodes · failed 0 of") && text.contains("No episode has failed yet.") && text.contains("F shows all."), "{text}");
    for r in sample::live_events()[12..].iter().cloned() {
        app.handle(Action::Engine(r));
    }
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("Episodes · failed 1 of"), "{text}");
    assert!(text.contains("cool-1 · episode 1 · failed"), "the failed episode is selected and shown:\n{text}");
}

fn type_search(app: &mut App, query: &str) {
    app.handle(key('/'));
    // The field starts from the query in force: clear it.
    app.handle(Action::Key(KeyEvent::new(KeyCode::Char('u'), KeyModifiers::CONTROL)));
    for c in query.chars() {
        app.handle(key(c));
    }
    app.handle(code(KeyCode::Enter));
}

/// The History row that is selected (drawn in the selection style), by its text.
fn selected_history(app: &App) -> String {
    app.run.history[app.screens.history.selected].text.clone()
}

#[test]
fn history_search_counts_highlights_and_moves_between_matches() {
    let mut app = finished_app();
    app.handle(key('6'));
    type_search(&mut app, "ADOPTED");
    let adopted: Vec<usize> = (0..app.run.history.len()).filter(|&i| app.run.history[i].text.contains("adopted")).collect();
    assert_eq!(adopted.len(), 3, "three versions were adopted in the sample run");
    let text = screen_text(&app, 80, 24);
    assert!(text.contains(&format!("Run history · /ADOPTED: 3 of {} entries", app.run.history.len())), "{text}");
    assert_eq!(app.screens.history.selected, adopted[0]);
    assert!(selected_history(&app).contains("v0"), "{}", selected_history(&app));
    app.handle(key('n'));
    assert!(selected_history(&app).contains("v1"));
    app.handle(key('N'));
    app.handle(key('N'));
    assert!(selected_history(&app).contains("v2"), "N wraps back to the last match");
    snap("history_search", &app);
    type_search(&mut app, "zebra");
    assert_eq!(app.status.as_deref(), Some("no history entry contains “zebra”"));
    app.handle(code(KeyCode::Esc));
    assert!(!screen_text(&app, 80, 24).contains("/zebra"), "Esc clears the search");
}

#[test]
fn a_long_history_scrolls_to_the_match() {
    use crate::run::events::Event;
    let mut events = sample::sample_events();
    let first = events.len() as u64;
    for i in 0..60u64 {
        let message = if i == 50 { "the zebra notice".to_string() } else { format!("notice {i}") };
        events.push(record(first + i, Event::Notice { message }));
    }
    let mut app = app_with(events);
    app.handle(key('6'));
    type_search(&mut app, "zebra");
    assert!(screen_text(&app, 80, 24).contains("the zebra notice"), "the list scrolled to the match");
}

#[test]
fn library_search_selects_the_matching_function_and_scrolls_its_text_to_the_match() {
    let mut app = finished_app();
    app.handle(key('2'));
    // Only put_in's description speaks of opening the receptacle first.
    type_search(&mut app, "opening it first");
    let text = screen_text(&app, 80, 24);
    assert!(text.contains(" put_in · v2 · /opening it first: 1 of 4 entries "), "the matching function is selected and the matches counted:\n{text}");
    assert!(text.contains("opening it first"), "its text is scrolled to the match:\n{text}");
    snap("library_search", &app);
    // The usage example is an entry too, and n goes on to the next match.
    type_search(&mut app, "countertop");
    let first = app.screens.library.function;
    app.handle(key('n'));
    assert_ne!(app.screens.library.function, first, "{}", screen_text(&app, 80, 24));
}

#[test]
fn enter_on_a_candidate_opens_its_code_and_diff_and_esc_returns() {
    let mut app = finished_app();
    app.handle(key('3'));
    // Iteration 1's incumbent is the library of v0: against the current v2 it lacks the
    // opened cabinet of put_in and the note of find_and_take.
    let row = app.run.candidates.iter().position(|c| (c.iteration, c.candidate) == (1, 0)).unwrap();
    for _ in 0..row {
        app.handle(key('j'));
    }
    app.handle(code(KeyCode::Enter));
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("iteration 1 · candidate A") && text.contains("diff against the current library (v2)"), "{text}");
    assert!(text.contains("~ put_in") && text.contains("~ find_and_take"), "{text}");
    assert!(text.contains("−#   - Look on countertops"), "v2's note is not in v0: {text}");
    snap("candidate_open_diff", &app);
    app.handle(key('d'));
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("code of A") && text.contains("def find_and_take"), "{text}");
    app.handle(code(KeyCode::Esc));
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("Candidates (★ adopted"), "Esc returns to the table:\n{text}");
    // The adopted candidate of the last iteration is the current library itself.
    app.handle(key('G'));
    app.handle(code(KeyCode::Enter));
    assert!(screen_text(&app, 80, 24).contains("The same as the current library (v2)."));
}

/// Iteration 2's second sample, an Update, as it would be asked after the first.
fn second_of_iteration_2() -> ReviewRequest {
    let mut r = sample::update_request();
    r.iteration = 2;
    r.candidate = 2;
    r.current = sample::library_v1();
    r
}

#[test]
fn a_accepts_every_remaining_proposal_of_the_iteration_after_one_question() {
    // The live sample runs with review mode each and 2 samples; iteration 2 has not begun.
    let mut app = app_with(sample::live_events());
    app.live = true;
    let (t1, mut rx1) = ticket(21, sample::plan_request());
    app.act(Action::Review(t1));
    app.act(key('A'));
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("accept all 2 remaining proposals of iteration 2? y/n"), "{text}");
    snap("review_accept_all_question", &app);
    // Keys other than the answer leave the question on screen and decide nothing.
    assert!(app.act(key('r')).is_empty());
    assert!(rx1.try_recv().is_err());
    app.act(key('y'));
    assert_eq!(rx1.try_recv().ok(), Some(ReviewDecision::Accept));
    // The next proposal of the iteration is accepted as it arrives, as a decision of its own.
    let (t2, mut rx2) = ticket(22, second_of_iteration_2());
    let effects = app.act(Action::Review(t2));
    assert_eq!(effects, vec![Effect::Reply { review: 22, decision: ReviewDecision::Accept }]);
    assert_eq!(rx2.try_recv().ok(), Some(ReviewDecision::Accept));
    assert!(app.review.queue.is_empty());
    let lines: Vec<&str> = app.run.history.iter().map(|h| h.text.as_str()).filter(|t| t.contains("accepting all of iteration 2")).collect();
    assert_eq!(lines.len(), 2, "{lines:#?}");
    assert!(lines[0].contains("iteration 2 · candidate B") && lines[1].contains("iteration 2 · candidate C"), "{lines:#?}");
    // One that failed its code check cannot be accepted: it waits for the person.
    let mut failed = failed_update_request();
    failed.iteration = 2;
    failed.candidate = 3;
    let (t3, mut rx3) = ticket(23, failed);
    assert!(app.act(Action::Review(t3)).is_empty());
    assert!(rx3.try_recv().is_err());
    assert!(app.status.as_deref().unwrap_or("").contains("candidate D failed its code check, so it waits for you"), "{:?}", app.status);
    app.act(key('r'));
    // The next iteration's proposals are asked again.
    let mut next = sample::plan_request();
    next.iteration = 3;
    let (t4, mut rx4) = ticket(24, next);
    assert!(app.act(Action::Review(t4)).is_empty());
    assert!(rx4.try_recv().is_err() && app.active_review().is_some());
}

#[test]
fn no_to_the_question_of_a_accepts_nothing_and_a_spectator_cannot_ask_it() {
    let mut app = app_with(sample::live_events());
    let (t, mut rx) = ticket(21, sample::plan_request());
    app.act(Action::Review(t));
    app.act(key('A'));
    app.act(key('n'));
    assert!(rx.try_recv().is_err());
    assert_eq!(app.status.as_deref(), Some("nothing was accepted"));
    let (t2, mut rx2) = ticket(22, second_of_iteration_2());
    app.act(Action::Review(t2));
    assert!(rx2.try_recv().is_err(), "no accepting all was switched on");
    assert_eq!(app.review.queue.len(), 2);

    let mut spectator = app_with(sample::live_events());
    spectator.read_only = true;
    spectator.review.access = crate::tui::app::ReviewAccess::Watch;
    let seq = spectator.run.last_event_ms;
    spectator.handle(Action::Engine(record(seq, crate::run::events::Event::ReviewRequested { review: 5, request: sample::plan_request() })));
    spectator.handle(key('A'));
    assert!(spectator.review.accept_all_prompt.is_none());
    assert!(spectator.status.as_deref().unwrap_or("").starts_with("read-only"), "{:?}", spectator.status);
}

#[test]
fn the_new_keys_do_nothing_while_the_terminal_is_too_small() {
    let mut app = app_with(sample::live_events());
    app.live = true;
    let (t, mut rx) = ticket(7, sample::plan_request());
    app.act(Action::Review(t));
    render(&app, 50, 12);
    for c in ['A', 'y', 'F', '/', 'x'] {
        assert!(app.act(key(c)).is_empty(), "{c} did something behind the too-small screen");
    }
    assert!(app.review.accept_all_prompt.is_none() && app.review.accepting_all.is_none());
    assert!(rx.try_recv().is_err());
    app.handle(code(KeyCode::Esc));
    assert!(!app.screens.episodes.failed_only);
}

#[test]
fn help_longer_than_the_screen_shows_where_it_is_and_which_way_there_is_more() {
    let mut app = finished_app();
    app.handle(key('?'));
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("↓ more below · lines 1–20 of") && !text.contains("↑ more"), "{text}");
    for _ in 0..3 {
        app.handle(key('j'));
    }
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("↑ more above · lines 4–23 of") && text.contains("↓ more below"), "{text}");
    snap("help_scrolled", &app);
    render(&app, 80, 24);
    // At the end only the way back up is left, and it starts at once.
    app.handle(key('G'));
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("↑ more") && !text.contains("↓ more"), "{text}");
    app.handle(key('k'));
    assert!(screen_text(&app, 80, 24).contains("↓ more"), "one step up shows the line below again");
}
