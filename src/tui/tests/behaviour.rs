//! How the app answers keys and review tickets: decisions, edits, notes, the queue, hiding.

use super::*;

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
    let rows: Vec<&str> = next.lines().collect();
    let keys = rows.iter().position(|l| l.contains("a accept")).unwrap_or_else(|| panic!("the new review shows the keys that decide it: {next}"));
    // On the keys' line where both fit, else on the line above them.
    let before = format!("{}{}", rows[keys.saturating_sub(1)], rows[keys]);
    assert!(next.contains("Review 1 of 1") && before.contains("✔ accepted"), "the confirmation goes before the keys: {next}");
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
    assert!(r.diff.rows.iter().any(|row| matches!(row, crate::tui::diff::DiffRow::Line { text, .. } if text.contains("    open_receptacle(receptacle)"))));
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
    snap_as("review_edit_refused_80x24", render(&app, 80, 24).backend());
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
    assert_eq!(app.screens.home.as_ref().unwrap().current(), crate::tui::screens::home::Field::Pace);
    app.handle(key('l')); // pace → 100 ms a reply
    app.handle(key('j'));
    assert_eq!(app.screens.home.as_ref().unwrap().current(), crate::tui::screens::home::Field::Start);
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
    let mut app = app_with(crate::tui::sample::long_trajectory(10_000));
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

#[test]
fn a_reviewing_viewer_sends_decisions_through_the_run_directory() {
    use crate::run::events::Event;
    use crate::tui::app::ReviewAccess;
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
    use crate::run::events::Event;
    use crate::tui::app::ReviewAccess;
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
    use crate::run::events::Event;
    use crate::tui::app::ReviewAccess;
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

/// An episode that a process outside learnact cut short says which one in its title: the
/// model server, or the environment's process (it said "the model server failed" for both).
#[test]
fn a_not_scored_episode_names_the_process_that_failed() {
    use crate::learn::context::SERVER_FAILED;
    use crate::run::events::{Event, EventRecord};
    for (reason, title) in [
        (format!("{SERVER_FAILED} (agent p01 step 1): the answer has no choices"), "not scored: the model server failed"),
        ("the external environment exited (exit status: 1): RuntimeError: boom (program: python3)".to_string(), "not scored: the environment's process failed"),
    ] {
        let mut events = sample::live_events();
        let episode = events.iter().rev().find_map(|r| if let Event::EpisodeStarted { episode, .. } = &r.event { Some(*episode) } else { None }).unwrap();
        let last = events.last().map(|r| (r.seq, r.time_ms)).unwrap();
        events.push(EventRecord { seq: last.0 + 1, time_ms: last.1 + 1, event: Event::EpisodeNotScored { episode, reason: reason.clone() } });
        let mut app = app_with(events);
        app.handle(key('f'));
        let e = app.run.episodes.iter().find(|e| e.id == episode).unwrap();
        assert_eq!(e.not_scored.as_deref(), Some(reason.as_str()));
        app.screens.episodes.episode = app.run.episodes.iter().position(|e| e.id == episode).unwrap();
        let text = screen_text(&app, 160, 40);
        assert!(text.contains(title), "{title}:\n{text}");
    }
}
