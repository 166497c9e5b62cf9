//! Words and figures on screen as the person reads them: footers and notices that keep what
//! they say at 80 columns, a list that says when rows are out of view, a live view that keeps
//! following, a clock that never goes back, and things named by what the person knows rather
//! than by their 64-bit ids.

use super::*;
use crate::run::events::{Event, ModelRole, ProposalKind, Stage};
use crate::tui::app::ReviewAccess;
use crate::tui::keymap::{Command, Context};

/// The last `n` rows of a `TestBackend` dump, trimmed of quotes and padding, joined by spaces.
fn bottom_rows(text: &str, n: usize) -> String {
    let rows: Vec<&str> = text.lines().collect();
    rows[rows.len().saturating_sub(n)..].iter().map(|r| r.trim_matches('"').trim()).collect::<Vec<_>>().join(" ")
}

/// A followed run whose engine died: the viewer knows the run's directory.
fn engine_gone_app() -> App {
    let mut app = app_with(sample::live_events());
    app.review.access = ReviewAccess::Decide;
    app.run_dir = Some("/home/ann/runs/20261222-alfworld-cool".into());
    app.handle(Action::EngineLiveness(true));
    app.handle(Action::EngineLiveness(false));
    app
}

// ---------------------------------------------------------------- footers and notices

#[test]
fn snapshot_engine_gone_banner() {
    let app = engine_gone_app();
    let text = screen_text(&app, 80, 24);
    let footer = bottom_rows(&text, 2);
    assert!(footer.starts_with("engine gone"), "{footer}");
    assert!(footer.contains("`learnact resume /home/ann/runs/20261222-alfworld-cool` continues the run"), "the command is whole: {footer}");
    assert!(!footer.contains("DIR"), "{footer}");
    snap("engine_gone_banner", &app);
}

/// A decision filed while the engine is gone: what becomes of it is said first, and whole,
/// above the next review's keys.
#[test]
fn snapshot_decision_filed_while_the_engine_is_gone() {
    let mut app = engine_gone_app();
    app.handle(Action::Engine(record(900, Event::ReviewRequested { review: 8, request: sample::update_request() })));
    app.handle(Action::Engine(record(901, Event::ReviewRequested { review: 9, request: sample::plan_request() })));
    app.status = None;
    assert_eq!(app.handle(key('a')), vec![Effect::FileDecision { review: 8, decision: ReviewDecision::Accept }]);
    for (w, h) in SIZES {
        let text = screen_text(&app, w, h);
        let rows: Vec<&str> = text.lines().collect();
        let keys = overlay_words(&rows[rows.len() - 5..].join("\n"));
        let whole = "✔ accepted iteration 1 · candidate B: taken when the run resumes (its engine is gone; the decision waits in the run directory)";
        assert!(keys.contains(whole), "{w}×{h}: {keys}");
        assert!(keys.contains("accept") && keys.contains("hide"), "the keys are still shown: {keys}");
    }
    snap("review_filed_while_engine_gone", &app);
}

/// The overlay's rows as one text: borders and padding trimmed, rows joined by spaces, so a
/// sentence wrapped over several rows reads whole.
fn overlay_words(text: &str) -> String {
    text.lines().map(|r| r.trim_matches('"').trim_matches(|c: char| c == '│' || c == ' ')).collect::<Vec<_>>().join(" ")
}

const EDITED: &str = "def put_in(obj, receptacle):\n    open_receptacle(receptacle)\n    return put(obj, receptacle)\n";

/// The line saying the diff is the person's checked edit says all of it at 80 columns: what
/// accept does with the edit, and the key that drops it.
#[test]
fn snapshot_an_edit_checked_says_what_accept_does_whole_at_80_columns() {
    let mut app = app_with(sample::live_events());
    let (t, _rx) = ticket(7, sample::update_request());
    app.handle(Action::Review(t));
    app.handle(Action::EditorDone { review: 7, result: Ok(EDITED.into()) });
    app.status = None;
    let undo = app.keymap.hint(Context::Review, Command::UndoEdit);
    let line = format!("✎ Edited and checked: the diff shows your version; accept sends it to be scored and adopted ({undo} drops the edit).");
    for (w, h) in SIZES {
        let words = overlay_words(&screen_text(&app, w, h));
        assert!(words.contains(&line), "{w}×{h}: {words}");
    }
    snap("review_edit_checked", &app);
}

/// What `S` adopted, filed while the engine is gone, is confirmed whole above the next
/// review's keys at 80 columns, on as many lines as it takes.
#[test]
fn snapshot_an_unscored_adoption_filed_while_the_engine_is_gone_is_confirmed_whole() {
    let mut app = engine_gone_app();
    let mut winner = sample::update_request();
    winner.mu = Some(1.5);
    app.handle(Action::Engine(record(900, Event::ReviewRequested { review: 8, request: winner })));
    app.handle(Action::Engine(record(901, Event::ReviewRequested { review: 9, request: sample::plan_request() })));
    app.handle(Action::EditorDone { review: 8, result: Ok(EDITED.into()) });
    app.handle(key('S'));
    let decision = ReviewDecision::Edit { text: EDITED.into(), unscored: true };
    assert_eq!(app.handle(key('S')), vec![Effect::FileDecision { review: 8, decision }]);
    let confirmation = app.status.clone().unwrap_or_default();
    assert!(confirmation.contains("not scored") && confirmation.ends_with("the decision waits in the run directory)"), "{confirmation}");
    for (w, h) in SIZES {
        let text = screen_text(&app, w, h);
        let rows: Vec<&str> = text.lines().collect();
        let keys = rows.iter().rposition(|l| l.contains("hide")).unwrap_or_else(|| panic!("{w}×{h}: the next review's keys: {text}"));
        // Above the keys, or before them on their line where both fit.
        let before = overlay_words(&rows[keys.saturating_sub(4)..=keys].join("\n"));
        assert!(before.contains(&confirmation), "{w}×{h}: the whole confirmation before the keys: {text}");
    }
    snap("review_unscored_filed_while_engine_gone", &app);
}

/// At 80 columns every run screen's footer shows all of the screen's own keys, and help and
/// quit: the generic screen and pane keys give way first.
#[test]
fn at_80_columns_every_footer_keeps_the_screens_own_keys() {
    let mut app = finished_app();
    let check = |app: &App, what: &str| {
        let footer = bottom_rows(&screen_text(app, 80, 24), 1);
        let own = app.active_screen().map(|s| s.commands()).unwrap_or_default();
        for (ctx, cmd, label) in own.into_iter().chain([(Context::Global, Command::Help, "help"), (Context::Global, Command::Quit, "quit")]) {
            let hint = format!("{} {label}", app.keymap.hint(ctx, cmd));
            assert!(footer.contains(&hint), "{what}: `{hint}` is missing from `{footer}`");
        }
    };
    for c in ['1', '2', '3', '4', '5', '6'] {
        app.handle(key(c));
        check(&app, &format!("screen {c}"));
    }
    app.handle(key('3'));
    app.handle(code(KeyCode::Enter));
    check(&app, "an opened candidate");
    app.handle(code(KeyCode::Esc));
    app.handle(key('2'));
    app.handle(key('d'));
    check(&app, "a library diff");
}

#[test]
fn a_long_warning_says_how_many_first_and_takes_two_lines() {
    let mut app = finished_app();
    app.warnings = vec![
        "keys.toml: line 3: `ctrl+alt+shift+q` is not a key this terminal sends; the default key for quit is kept".into(),
        "theme.toml: unknown colour `chartreuse-ish`".into(),
    ];
    let footer = bottom_rows(&screen_text(&app, 80, 24), 2);
    assert!(footer.starts_with("⚠ 1 of 2: keys.toml: line 3:"), "{footer}");
    assert!(footer.contains("the default key for quit is kept"), "{footer}");
}

/// A message too long even for two lines ends in an ellipsis on the second.
#[test]
fn a_message_longer_than_two_lines_is_cut_with_an_ellipsis() {
    use crate::tui::widgets::footer::message_lines;
    let lines = message_lines(&"word ".repeat(60), 40, 2);
    assert_eq!(lines.len(), 2);
    assert!(lines[1].ends_with('…') && crate::tui::text::width(&lines[1]) <= 40, "{lines:?}");
    assert_eq!(message_lines("short", 40, 2), vec!["short".to_string()]);
}

#[test]
fn no_size_panics_with_long_messages_overlays_and_many_rows() {
    let mut app = many_candidates(30);
    app.status = Some("a very long message ".repeat(20));
    app.warnings = vec!["a warning".into(), "another".into()];
    let (t, _rx) = ticket(7, sample::update_request());
    for (w, h) in [(1, 1), (2, 1), (5, 2), (20, 5), (59, 15), (60, 16), (61, 17), (80, 24), (100, 30), (240, 70)] {
        for c in ['1', '2', '3', '4', '5', '6'] {
            app.handle(key(c));
            app.status = Some("a very long message ".repeat(20));
            render(&app, w, h);
        }
    }
    app.handle(Action::Review(t));
    for (w, h) in [(1, 1), (20, 5), (59, 15), (60, 16), (80, 24)] {
        app.status = Some("a very long message ".repeat(20));
        render(&app, w, h);
        app.status = None;
        render(&app, w, h);
    }
}

// ---------------------------------------------------------------- rows out of view

/// The finished sample run with `n` more scored candidates, on the Candidates screen.
fn many_candidates(n: u32) -> App {
    let mut app = finished_app();
    let library = app.run.candidates[0].library.clone();
    for k in 0..n {
        let (iteration, candidate) = (3 + k / 4, k % 4);
        let added = Event::CandidateAdded { iteration, candidate, kind: ProposalKind::Update, library: library.clone(), by_person: None };
        app.handle(Action::Engine(record(5_000 + 2 * k as u64, added)));
        let mu = 1.0 + (k % 5) as f64 / 10.0;
        let scored = Event::CandidateScored { iteration, candidate, p_succ: 0.5, p_stepacc: mu - 0.5, mu };
        app.handle(Action::Engine(record(5_001 + 2 * k as u64, scored)));
    }
    app.handle(key('3'));
    app
}

#[test]
fn snapshot_candidates_with_more_rows_than_fit() {
    let mut app = many_candidates(46);
    let total = app.run.candidates.len();
    assert_eq!(total, 50);
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("↓ 42 more"), "8 of 50 rows fit at 80×24: {text}");
    assert!(screen_text(&app, 160, 48).contains("↓ 9 more"));
    snap("candidates_many", &app);
    // The selection scrolls the rows into view, and the cue follows.
    app.handle(key('G'));
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("↑ 42 above") && !text.contains('↓'), "{text}");
    assert!(text.contains("14   B"), "the last candidate (iteration 14, B) is in view: {text}");
    for _ in 0..10 {
        app.handle(key('k'));
    }
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("above · ↓") && text.contains("more"), "rows hidden on both sides: {text}");
    snap("candidates_many_scrolled", &app);
}

#[test]
fn a_list_that_fits_has_no_cue() {
    let app = many_candidates(0);
    for (w, h) in SIZES {
        let text = screen_text(&app, w, h);
        assert!(!text.contains('↓') && !text.contains('↑'), "{text}");
    }
}

// ---------------------------------------------------------------- the live view follows

fn episode_started(episode: u64, problem: &str) -> Event {
    Event::EpisodeStarted {
        episode,
        iteration: 1,
        candidate: Some(1),
        stage: Stage::Train,
        problem: problem.into(),
        goal: "put a cool apple in the cabinet".into(),
        observation: format!("You are in {problem}."),
        max_steps: 30,
    }
}

fn episode_finished(episode: u64) -> Event {
    Event::EpisodeFinished { episode, success: true, steps: 3, valid_steps: 3, progress: 1.0, failure: None, cost: None }
}

/// The trajectory pane's title at 120 columns.
fn trajectory_title(app: &App) -> String {
    screen_text(app, 120, 30).lines().nth(3).unwrap_or("").to_string()
}

#[test]
fn the_live_view_moves_on_to_the_next_running_episode_until_the_person_picks_one() {
    let mut app = new_app();
    app.live = true;
    for r in sample::live_events() {
        app.handle(Action::Engine(r));
    }
    let shown = |app: &App| app.run.episodes[app.screens.episodes.episode].id;
    assert_eq!(shown(&app), 100, "the view followed the run to its running episode");
    assert!(trajectory_title(&app).contains("cool-1 · episode 2 · running") && trajectory_title(&app).contains("following"));

    // It ends: with none running the view stays on it, at its end.
    app.handle(Action::Engine(record(900, episode_finished(100))));
    assert_eq!(shown(&app), 100);
    // The next one starts: the view moves on to it.
    app.handle(Action::Engine(record(901, episode_started(101, "cool-2"))));
    assert_eq!(shown(&app), 101);
    let title = trajectory_title(&app);
    assert!(title.contains("cool-2 · episode 2 · running") && title.contains("following"), "{title}");

    // Picked by the person, an episode stays shown when it ends and others start.
    app.handle(key('k'));
    assert_eq!(shown(&app), 100);
    app.handle(Action::Engine(record(902, episode_finished(101))));
    app.handle(Action::Engine(record(903, episode_started(102, "cool-3"))));
    assert_eq!(shown(&app), 100, "the person's choice is kept");
    // `f` follows again, and on.
    app.handle(key('f'));
    assert_eq!(shown(&app), 102);
    app.handle(Action::Engine(record(904, episode_finished(102))));
    app.handle(Action::Engine(record(905, episode_started(103, "cool-1"))));
    assert_eq!(shown(&app), 103);
}

#[test]
fn a_step_picked_in_the_trajectory_keeps_its_episode_and_the_end_follows_again() {
    let mut app = app_with(sample::live_events());
    app.live = true;
    app.handle(key('f'));
    app.handle(code(KeyCode::Right));
    app.handle(key('k')); // a step of the running episode
    app.handle(Action::Engine(record(900, episode_finished(100))));
    app.handle(Action::Engine(record(901, episode_started(101, "cool-2"))));
    assert_eq!(app.run.episodes[app.screens.episodes.episode].id, 100, "the step looked at stays");
    // At a running episode's newest step the view follows again.
    app.handle(key('f'));
    app.handle(key('k'));
    app.handle(key('G'));
    app.handle(Action::Engine(record(902, episode_finished(101))));
    app.handle(Action::Engine(record(903, episode_started(102, "cool-3"))));
    assert_eq!(app.run.episodes[app.screens.episodes.episode].id, 102);
}

// ---------------------------------------------------------------- the clock

#[test]
fn the_clock_stands_still_when_the_engine_dies_and_never_goes_back() {
    let mut app = app_with(sample::live_events());
    let start = app.run.started_ms.unwrap();
    let last = app.run.last_event_ms;
    app.handle(Action::EngineLiveness(true));
    app.handle(Action::Tick(last + 7_400));
    let alive = (last + 7_400 - start) / 1000;
    assert_eq!(app.elapsed_secs(), alive, "the clock runs while the engine is alive");
    app.handle(Action::EngineLiveness(false));
    assert_eq!(app.elapsed_secs(), alive, "the clock stays where it was when the engine died");
    app.handle(Action::Tick(last + 90_000));
    assert_eq!(app.elapsed_secs(), alive, "and stands still while it is gone");
    let line1 = screen_text(&app, 80, 24).lines().next().unwrap_or("").to_string();
    assert!(line1.contains(&crate::tui::ui::hms(alive)), "{line1}");
    // A resumed engine takes the lock again: the clock goes on from the wall clock.
    app.handle(Action::EngineLiveness(true));
    app.handle(Action::Tick(last + 95_000));
    assert_eq!(app.elapsed_secs(), (last + 95_000 - start) / 1000);
}

#[test]
fn the_clock_of_this_process_s_engine_stands_still_when_the_engine_closes() {
    let mut app = app_with(sample::live_events());
    app.live = true;
    let last = app.run.last_event_ms;
    app.handle(Action::Tick(last + 12_300));
    let shown = app.elapsed_secs();
    assert_eq!(shown, (last + 12_300 - app.run.started_ms.unwrap()) / 1000);
    app.handle(Action::EngineClosed);
    app.handle(Action::Tick(last + 50_000));
    assert_eq!(app.elapsed_secs(), shown);
}

// ---------------------------------------------------------------- names, not ids

/// A real run's ids are 64-bit numbers.
const BIG: u64 = 3_288_444_666_175_750;

#[test]
fn the_model_log_numbers_calls_in_the_order_they_were_made_not_by_id() {
    let mut app = finished_app();
    let n = app.run.calls.len() + 1;
    let started = Event::ModelCallStarted {
        call: BIG,
        role: ModelRole::Learner,
        purpose: "learn i2 B".into(),
        model: "scripted".into(),
        messages: vec![crate::llm::types::Message::user("Improve the library.")],
        episode: None,
        sample: Some(0),
    };
    app.handle(Action::Engine(record(9_000, started)));
    app.handle(Action::Engine(record(9_001, Event::ModelCallRetried { call: BIG, attempt: 1, reason: "connection reset".into(), delay_ms: 500 })));
    app.handle(key('4'));
    app.handle(key('G'));
    for (w, h) in SIZES {
        let text = screen_text(&app, w, h);
        assert!(!text.contains(&BIG.to_string()) && !text.contains("#"), "{text}");
        assert!(text.contains(&format!("┌ {n} learn i2 B · scripted")), "the call's title names its place and purpose: {text}");
        assert!(text.contains(&format!("  {n} … learn learn i2 B")), "{text}");
    }
    let history = app.run.history.last().map(|h| h.text.clone()).unwrap_or_default();
    assert_eq!(history, "the learner's call 'learn i2 B' asked again (attempt 1 failed: connection reset)");
}

#[test]
fn a_resumed_run_s_history_does_not_count_events() {
    let mut app = finished_app();
    app.handle(Action::Engine(record(9_000, Event::RunResumed { from_seq: 4_242 })));
    let text = app.run.history.last().map(|h| h.text.clone()).unwrap_or_default();
    assert!(!text.contains("4242") && !text.contains('#') && text.starts_with("run resumed"), "{text}");
}
