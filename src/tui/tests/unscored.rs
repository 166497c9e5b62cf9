//! A person's edit of a winner adopted without scoring (`S`): asked first, with what it does,
//! and shown afterwards as the person's edit, not scored, on every screen; and a proposal that
//! failed before its code check (an unreadable answer, a note on no function) put to the person.

use super::*;
use crate::run::events::{CheckFailed, Event, FailedCheck, PersonEdit, ProposalKind};

const EDITED: &str = "def put_in(obj, receptacle):\n    open_receptacle(receptacle)\n    return put(obj, receptacle)\n";

#[test]
fn s_says_what_adopting_unscored_does_and_asks_before_it_does_it() {
    let mut app = app_with(sample::live_events());
    let mut winner = sample::update_request();
    winner.mu = Some(1.5);
    let (t, mut rx) = ticket(7, winner);
    app.handle(Action::Review(t));
    app.handle(Action::EditorDone { review: 7, result: Ok(EDITED.into()) });
    let status = app.status.clone().unwrap_or_default();
    assert!(status.contains("S to adopt it without scoring (which ends learning)"), "{status}");
    app.act(key('S'));
    assert!(rx.try_recv().is_err(), "the first S only asks");
    snap("review_unscored_question", &app);
    let text = screen_text(&app, 80, 24);
    assert!(text.contains("ends learning here") && text.contains("Esc to go back"), "{text}");

    // Esc goes back to the review, the edit kept; nothing is sent.
    app.act(code(KeyCode::Esc));
    assert!(rx.try_recv().is_err());
    assert!(app.review.active().is_some_and(|r| r.edited.as_deref() == Some(EDITED)), "the review and its edit are still there");
    assert!(app.status.as_deref().unwrap_or("").starts_with("nothing was adopted"), "{:?}", app.status);

    // S, then S again: adopted without scoring.
    app.act(key('S'));
    app.act(key('S'));
    assert_eq!(rx.try_recv().unwrap(), ReviewDecision::Edit { text: EDITED.into(), unscored: true });
}

#[test]
fn enter_confirms_and_the_keys_say_it_ends_learning() {
    let mut app = app_with(sample::live_events());
    let mut winner = sample::update_request();
    winner.mu = Some(1.5);
    let (t, mut rx) = ticket(7, winner);
    app.handle(Action::Review(t));
    app.handle(Action::EditorDone { review: 7, result: Ok(EDITED.into()) });
    app.status = None; // the edit's confirmation, shown until the next key, stands where the keys go
    let text = screen_text(&app, 160, 48);
    assert!(text.contains("S adopt unscored, ends learning"), "{text}");
    app.act(key('S'));
    app.act(code(KeyCode::Enter));
    assert_eq!(rx.try_recv().unwrap(), ReviewDecision::Edit { text: EDITED.into(), unscored: true });
}

#[test]
fn s_in_each_mode_says_why_it_cannot_and_s_before_an_edit_says_to_edit() {
    let mut app = app_with(sample::live_events());
    let mut winner = sample::update_request();
    winner.mu = Some(1.5);
    let (t, mut rx) = ticket(7, winner);
    app.handle(Action::Review(t));
    app.act(key('S'));
    assert!(rx.try_recv().is_err() && app.review.unscored_prompt.is_none());
    assert!(app.status.as_deref().unwrap_or("").starts_with("edit the winner first (e)"), "{:?}", app.status);
    app.act(key('r'));
    let (t, mut rx) = ticket(8, sample::update_request());
    app.handle(Action::Review(t));
    app.handle(Action::EditorDone { review: 8, result: Ok(EDITED.into()) });
    app.act(key('S'));
    assert!(rx.try_recv().is_err() && app.review.unscored_prompt.is_none());
    assert!(app.status.as_deref().unwrap_or("").contains("scored when it enters the pool"), "{:?}", app.status);
}

/// The sample run, its last winner (iteration 2, candidate B) edited and adopted unscored.
fn adopted_unscored() -> App {
    let mut events = sample::sample_events();
    let mut edited = sample::library_v2();
    edited.actions[0].source = format!("{}    # a person's edit\n", edited.actions[0].source);
    let at = events.iter().position(|r| matches!(r.event, Event::LibraryAdopted { iteration: 2, .. })).unwrap();
    let (seq, time_ms) = (events[at].seq, events[at].time_ms);
    let mut winner = sample::plan_request();
    winner.mu = Some(2.0);
    let decision = ReviewDecision::Edit { text: "MARK".into(), unscored: true };
    events.splice(
        at..=at,
        [
            record(seq, Event::ReviewRequested { review: 9, request: winner }),
            record(seq, Event::ReviewDecided { review: 9, decision, reviewer: "tui".into() }),
            record(
                seq,
                Event::LibraryAdopted {
                    iteration: 2,
                    candidate: 1,
                    version: 2,
                    mu: None,
                    library: edited,
                    by_person: Some(PersonEdit::Edited),
                    unscored: true,
                },
            ),
        ],
    );
    for (i, r) in events.iter_mut().enumerate() {
        r.seq = i as u64;
        r.time_ms = r.time_ms.max(time_ms);
    }
    app_with(events)
}

#[test]
fn what_was_adopted_unscored_is_the_persons_edit_not_scored_on_every_screen() {
    let mut app = adopted_unscored();
    let c = app.run.candidates.iter().find(|c| (c.iteration, c.candidate) == (2, 1)).unwrap();
    assert!(c.unscored && c.adopted && c.by_person == Some(PersonEdit::Edited) && c.score.is_none(), "{c:?}");
    assert_eq!(c.score_before_edit.map(|s| s.mu), Some(2.0), "the proposal's μ is kept as its score before the edit");
    app.handle(key('3'));
    snap("candidates_unscored", &app);
    let text = screen_text(&app, 80, 24);
    let row = text.lines().find(|l| l.contains("B ✎")).unwrap_or_else(|| panic!("the edit is marked: {text}"));
    assert!(row.contains('★') && row.contains("not scored") && !row.contains("2.000"), "{row}");
    // The chart has no point for iteration 2 (its other candidates' μ is not what was
    // adopted), and its title says so.
    assert!(app.run.best_mu_per_iteration().iter().all(|(i, _)| *i != 2), "{:?}", app.run.best_mu_per_iteration());
    assert!(text.contains("iteration 2 not scored"), "{text}");
    assert_eq!(app.run.review_tally().edited, 1, "counted as edited");
    app.handle(key('5'));
    let text = screen_text(&app, 160, 48);
    assert!(text.contains("1 edited"), "{text}");
    let history: Vec<&str> = app.run.history.iter().map(|h| h.text.as_str()).collect();
    assert!(history.iter().any(|h| h.starts_with("iteration 2: candidate B (a person's edit) adopted as library v2 (not scored")), "{history:#?}");
}

/// A Plan whose note names no function of the library, as the engine puts it to the person.
fn orphan_note_request() -> ReviewRequest {
    let mut r = sample::plan_request();
    r.target = Some("open_fridge".into());
    r.proposed = r.current.clone();
    let note = "Open the fridge before cooling.";
    r.failed_check = Some(FailedCheck {
        error: "the Plan's note names no function of the library (open_fridge)".into(),
        reply: format!("Failed reason: closed.\nImprove: Plan: [open_fridge]\nContent: {note}"),
        code: crate::run::edit_seed::orphan_note_seed(&r.current, Some("open_fridge"), note),
        failed: CheckFailed::NoteWithoutFunction,
    });
    r
}

#[test]
fn a_note_on_no_function_goes_to_the_person_who_chooses_its_function() {
    let mut app = app_with(sample::live_events());
    let request = orphan_note_request();
    let (t, mut rx) = ticket(7, request.clone());
    app.handle(Action::Review(t));
    snap("review_note_on_no_function", &app);
    let text = screen_text(&app, 160, 48);
    assert!(text.contains("⚠ The Plan's note names no function of the library (open_fridge). Press e to choose the function it belongs to"), "{text}");
    app.act(key('a'));
    assert!(rx.try_recv().is_err(), "nothing to accept as it is");
    let effects = app.handle(key('e'));
    let Some(Effect::OpenEditor { seed, .. }) = effects.first().cloned() else { panic!("{effects:?}") };
    assert!(seed.contains("function: \nOpen the fridge before cooling."), "{seed}");
    let names = request.current.actions.iter().map(|a| a.name.clone()).collect::<Vec<_>>();
    assert!(seed.contains(&names.join(", ")), "the seed names the functions to choose from: {seed}");
    // The engine's check of the note: a function of the library must be named.
    assert!(crate::run::edit_seed::plan_edit_target(&request, &seed).unwrap_err().contains("the note names no function"));
    let chosen = seed.replace("function: \n", &format!("function: {}\n", names[0]));
    assert_eq!(crate::run::edit_seed::plan_edit_target(&request, &chosen), Ok((names[0].clone(), "Open the fridge before cooling.".into())));
    app.handle(Action::EditorDone { review: 7, result: Ok(chosen.clone()) });
    app.act(key('a'));
    assert_eq!(rx.try_recv().unwrap(), ReviewDecision::edit(chosen.trim_end()));
    let last = &app.run.history.last().unwrap().text;
    assert!(last.starts_with("✚ rescued by an edit iteration 2 · candidate B · Plan `open_fridge` (note on no function)"), "{last}");
    assert_eq!(request.kind, ProposalKind::Plan);
}
