//! Manual / tmux check of the real event loop: replays the sample run into `run_live` with
//! small delays, streams tokens, and sends one review ticket whose decision is printed after
//! the UI exits. `cargo run --example tui_demo` (add `--color 16` etc. as the first argument).

// A demo: it may stop at the first surprise.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use learnact::learn::review::ReviewTicket;
use learnact::run::events::Event;
use learnact::tui::{run_live, sample, ColorChoice, LiveRun, UiOptions};

#[tokio::main(flavor = "multi_thread", worker_threads = 2)]
async fn main() -> anyhow::Result<()> {
    let color: ColorChoice = std::env::args().nth(1).map(|s| s.parse().map_err(anyhow::Error::msg)).transpose()?.unwrap_or_default();
    let (etx, erx) = tokio::sync::mpsc::unbounded_channel();
    let (rtx, rrx) = tokio::sync::mpsc::unbounded_channel();
    let (dtx, drx) = tokio::sync::oneshot::channel();
    tokio::spawn(async move {
        let mut dtx = Some(dtx);
        for rec in sample::sample_events() {
            let pause = matches!(rec.event, Event::ReviewRequested { .. });
            if let Event::ReviewRequested { review, request } = &rec.event {
                if let Some(tx) = dtx.take() {
                    let _ = rtx.send(ReviewTicket { review: *review, request: request.clone(), reply: tx });
                }
            }
            if etx.send(rec).is_err() {
                return;
            }
            tokio::time::sleep(std::time::Duration::from_millis(if pause { 1500 } else { 60 })).await;
        }
    });
    let live =
        LiveRun { events: erx, reviews: rrx, validate_edit: Box::new(|_, t| if t.contains("def ") || !t.is_empty() { Ok(()) } else { Err("empty".into()) }) };
    run_live(live, UiOptions { color, ..Default::default() }).await?;
    match drx.await {
        Ok(d) => println!("decision sent: {d:?}"),
        Err(_) => println!("no decision (ticket dropped)"),
    }
    Ok(())
}
