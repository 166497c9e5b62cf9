//! One identity per proposal on every screen, and what reviewers of such tools ask for:
//! the failed-episodes filter, searches, an opened candidate, accept-all, help's cues.

use super::*;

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
        failed: Default::default(),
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
    assert!(app.status.as_deref().unwrap_or("").contains("nothing to accept as it is (failed its check)"), "{:?}", app.status);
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
    assert!(rx.try_recv().is_err(), "asked first: it ends learning");
    app.act(key('S'));
    assert_eq!(rx.try_recv().unwrap(), ReviewDecision::Edit { text: edited.into(), unscored: true });

    // Before scoring (review mode each) there is no winner's score to skip.
    let (t, mut rx) = ticket(8, sample::update_request());
    app.handle(Action::Review(t));
    app.handle(Action::EditorDone { review: 8, result: Ok(edited.into()) });
    app.act(key('S'));
    assert!(rx.try_recv().is_err());
    assert!(app.status.as_deref().unwrap_or("").contains("review mode best"), "{:?}", app.status);
    assert!(app.review.unscored_prompt.is_none(), "nothing to ask about");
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
