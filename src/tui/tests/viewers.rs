//! The Compare screen, what a viewer of another process's run is told, and streamed text
//! landing on the episode its call names.

use super::*;

// ---------------------------------------------------------------- compare

fn compare_app() -> App {
    new_app().with_compare(crate::tui::screens::compare::CompareScreen::new(sample::comparison()))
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
    assert_eq!(app.screens.compare.as_ref().map(|c| c.section), Some(crate::tui::screens::compare::Section::Problems));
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
    let mut app = new_app().with_compare(crate::tui::screens::compare::CompareScreen::new(c));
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
    use crate::run::events::Event;
    use crate::tui::app::ReviewAccess;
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
    use crate::run::events::Event;
    use crate::tui::app::ReviewAccess;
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
    use crate::run::events::Event;
    use crate::tui::app::ReviewAccess;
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
    assert_eq!(app.elapsed_secs(), ticking, "the clock stands where it was when the engine died");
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
