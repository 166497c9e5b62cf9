//! The event loop: merges terminal input, engine events, review tickets, the log tailer and
//! timers into `Action`s for the app, performs the effects it asks for, and draws at most 30
//! frames a second, only when something changed, inside synchronized output. When nothing
//! happens it sleeps: no timer runs unless a run is live (1 s clock) or a log is followed.

use std::io::Write;
use std::time::{Duration, Instant};

use crossterm::event::{Event as TermEvent, EventStream};
use crossterm::terminal::{BeginSynchronizedUpdate, EndSynchronizedUpdate};
use futures_util::StreamExt;
use tokio::sync::mpsc::UnboundedReceiver;

use super::app::{Action, App, Effect};
use super::loader::LogReader;
use super::terminal::TerminalGuard;
use super::{editor, ui, Launched, Launcher};
use crate::learn::review::ReviewTicket;
use crate::run::events::EventRecord;
use crate::run::liveness::{is_live, stop};
use crate::run::review_files::{file_decision, Filing};

const FRAME: Duration = Duration::from_millis(33);
const TAIL_POLL: Duration = Duration::from_millis(250);

/// Where the app's non-keyboard input comes from.
#[derive(Default)]
pub struct Sources {
    pub events: Option<UnboundedReceiver<EventRecord>>,
    pub reviews: Option<UnboundedReceiver<ReviewTicket>>,
    pub tail: Option<LogReader>,
    pub launcher: Option<Box<dyn Launcher>>,
    /// The followed run's directory and the name this viewer decides under (`--review`).
    pub inbox: Option<(std::path::PathBuf, String)>,
    /// The followed run's directory, whose engine lock is checked once a second.
    pub followed: Option<std::path::PathBuf>,
}

async fn recv_or_pending<T>(rx: &mut Option<UnboundedReceiver<T>>) -> Option<T> {
    match rx {
        Some(r) => r.recv().await,
        None => std::future::pending().await,
    }
}

fn now_ms() -> u64 {
    std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map(|d| d.as_millis() as u64).unwrap_or(0)
}

/// Run the UI until the user quits. The terminal is restored on every way out.
pub async fn run(mut app: App, mut sources: Sources, mouse: bool) -> anyhow::Result<()> {
    app.mouse = mouse;
    app.now_ms = now_ms();
    // Warm the syntax set in the background so the first library view does not stall and the
    // first frame does not wait for it.
    let hl = app.highlighter.clone();
    tokio::task::spawn_blocking(move || hl.warm_up());
    let mut guard = TerminalGuard::enter(mouse)?;
    let result = event_loop(&mut app, &mut sources, &mut guard).await;
    drop(guard);
    result
}

async fn event_loop(app: &mut App, sources: &mut Sources, guard: &mut TerminalGuard) -> anyhow::Result<()> {
    let mut input = Some(EventStream::new());
    let mut last_frame = Instant::now() - FRAME;
    let mut clock = tokio::time::interval(Duration::from_secs(1));
    clock.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
    let mut tail_timer = tokio::time::interval(TAIL_POLL);
    tail_timer.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
    // Something changed since the last frame (kept across iterations: a frame can be due
    // later than the change because of the 30 fps cap).
    let mut dirty = false;
    if let Some(dir) = &sources.followed {
        app.handle(Action::EngineLiveness(is_live(dir)));
    }
    loop {
        dirty |= app.take_dirty();
        if dirty && last_frame.elapsed() >= FRAME {
            draw(app, guard)?;
            last_frame = Instant::now();
            dirty = false;
        }
        let next_frame = tokio::time::Instant::from_std(last_frame + FRAME);
        let ticking = app.live || sources.tail.is_some();
        let mut effects = Vec::new();
        tokio::select! {
            ev = async { match input.as_mut() { Some(s) => s.next().await, None => std::future::pending().await } } => {
                match ev {
                    Some(Ok(TermEvent::Key(k))) => effects = app.handle(Action::Key(k)),
                    Some(Ok(TermEvent::Mouse(m))) => effects = app.handle(Action::Mouse(m)),
                    Some(Ok(TermEvent::Resize(_, _))) => { app.handle(Action::Resize); }
                    Some(Ok(_)) => {}
                    Some(Err(e)) => return Err(anyhow::anyhow!("reading the terminal failed: {e}")),
                    None => return Ok(()),
                }
            }
            rec = recv_or_pending(&mut sources.events) => match rec {
                // An event may decide too (a review that arrives while every proposal of its
                // iteration is being accepted), so its effects are performed like a key's.
                Some(rec) => {
                    effects = app.handle(Action::Engine(rec));
                    // Take everything already queued so a burst of tokens costs one frame.
                    if let Some(rx) = sources.events.as_mut() {
                        for _ in 0..4096 {
                            match rx.try_recv() { Ok(r) => effects.extend(app.handle(Action::Engine(r))), Err(_) => break }
                        }
                    }
                }
                None => { sources.events = None; app.handle(Action::EngineClosed); }
            },
            ticket = recv_or_pending(&mut sources.reviews) => match ticket {
                Some(t) => effects = app.handle(Action::Review(t)),
                None => sources.reviews = None,
            },
            _ = clock.tick(), if ticking => {
                if let Some(dir) = sources.followed.clone() {
                    let alive = is_live(&dir);
                    // An engine writes its last events before it lets go of the lock: read
                    // them first, so a run that just finished does not look dead for a moment.
                    if !alive {
                        effects = poll_tail(app, sources);
                    }
                    app.handle(Action::EngineLiveness(alive));
                }
                app.handle(Action::Tick(now_ms()));
            }
            _ = tail_timer.tick(), if sources.tail.is_some() => effects = poll_tail(app, sources),
            _ = tokio::time::sleep_until(next_frame), if dirty => {}
        }
        for effect in effects {
            match effect {
                Effect::Quit => return Ok(()),
                Effect::StopRun => {
                    if let Some(dir) = sources.followed.clone() {
                        draw_message(app, guard, "stopping the run…")?;
                        let _was_running = tokio::task::spawn_blocking(move || stop(&dir, Duration::from_secs(5))).await;
                    }
                }
                Effect::OpenEditor { review, seed } => {
                    // The EventStream must be dropped, not just left unpolled, or it keeps
                    // reading stdin and steals the editor's keys.
                    drop(input.take());
                    guard.suspend();
                    let suffix = if app.review.queue.iter().any(|r| r.review == review && r.request.kind == crate::run::events::ProposalKind::Plan) {
                        ".txt"
                    } else {
                        ".py"
                    };
                    let result = tokio::task::spawn_blocking(move || editor::edit_text(&seed, suffix))
                        .await
                        .unwrap_or_else(|e| Err(format!("the editor task failed: {e}")));
                    guard.resume()?;
                    input = Some(EventStream::new());
                    app.handle(Action::EditorDone { review, result });
                }
                Effect::Reply { review, decision } => app.send_reply(review, decision),
                Effect::FileDecision { review, decision } => {
                    let outcome = match sources.inbox.as_ref() {
                        None => Err("this viewer cannot decide (attach with --review)".to_string()),
                        Some((dir, name)) => match file_decision(dir, review, &decision, name) {
                            Ok(Filing::Filed) => Ok(None),
                            Ok(Filing::AlreadyDecided(first)) => Ok(Some(first.reviewer)),
                            Err(e) => Err(e.to_string()),
                        },
                    };
                    app.handle(Action::DecisionFiled { review, outcome });
                }
                Effect::Launch(choice) => {
                    let Some(mut launcher) = sources.launcher.take() else { continue };
                    draw_message(app, guard, "starting the run…")?;
                    // Starting an engine waits for its process to take the run (with a bound):
                    // on a blocking thread, not on the runtime's worker.
                    let launched = tokio::task::spawn_blocking(move || {
                        let launched = launcher.launch(&choice);
                        (launcher, launched)
                    })
                    .await;
                    let launched = match launched {
                        Ok((launcher, launched)) => {
                            sources.launcher = Some(launcher);
                            launched
                        }
                        Err(e) => Err(anyhow::anyhow!("starting the run failed ({e}); quit and start it with `learnact train`")),
                    };
                    app.status = None;
                    match launched {
                        Ok(Launched::InProcess(live)) => {
                            sources.events = Some(live.events);
                            sources.reviews = Some(live.reviews);
                            app.handle(Action::Launched(live.validate_edit));
                            app.handle(Action::Tick(now_ms()));
                        }
                        Ok(Launched::Detached { dir, reviewer, validate }) => match LogReader::open(&dir.join("events.jsonl")) {
                            Ok(reader) => {
                                sources.tail = Some(reader);
                                sources.inbox = Some((dir.clone(), reviewer));
                                app.run_dir = Some(dir.clone());
                                app.handle(Action::Followed(validate));
                                app.handle(Action::EngineLiveness(is_live(&dir)));
                                sources.followed = Some(dir);
                                poll_tail(app, sources);
                                app.handle(Action::Tick(now_ms()));
                            }
                            Err(e) => {
                                app.handle(Action::LaunchFailed(format!("{e:#}")));
                            }
                        },
                        Err(e) => {
                            app.handle(Action::LaunchFailed(format!("{e:#}")));
                        }
                    }
                }
            }
        }
    }
}

/// Shows `message` in the footer at once (before something slow).
fn draw_message(app: &mut App, guard: &mut TerminalGuard, message: &str) -> anyhow::Result<()> {
    app.quit_prompt = false;
    app.status = Some(message.to_string());
    draw(app, guard)
}

/// What the followed log gained since the last look; returns what its events ask for.
fn poll_tail(app: &mut App, sources: &mut Sources) -> Vec<Effect> {
    let Some(tail) = sources.tail.as_mut() else { return Vec::new() };
    match tail.poll(false) {
        Ok(recs) => recs.into_iter().flat_map(|r| app.handle(Action::Engine(r))).collect(),
        Err(e) => {
            app.handle(Action::Status(format!("stopped following: {e}")));
            sources.tail = None;
            Vec::new()
        }
    }
}

fn draw(app: &App, guard: &mut TerminalGuard) -> anyhow::Result<()> {
    let mut out = std::io::stdout();
    crossterm::queue!(out, BeginSynchronizedUpdate)?;
    let r = guard.terminal.draw(|f| ui::draw(app, f));
    crossterm::queue!(out, EndSynchronizedUpdate)?;
    out.flush()?;
    r?;
    Ok(())
}
