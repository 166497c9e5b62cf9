//! Frame cost: one full draw of the Episodes screen with a 10,000-step trajectory, and of the
//! Library screen with a 500-line diff (unified and side by side), at 160×48. The budget is
//! 4 ms a frame. The first frame (which computes the diff and highlights it) is measured too.

// Measurement and test code may stop at the first surprise.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::sync::Arc;
use std::time::Instant;

use criterion::{criterion_group, criterion_main, Criterion};
use learnact::run::events::{Event, EventRecord};
use learnact::tui::app::{Action, App, Pane, Screen};
use learnact::tui::color::ColorLevel;
use learnact::tui::highlight::Highlighter;
use learnact::tui::keymap::Keymap;
use learnact::tui::sample;
use learnact::tui::theme::Theme;
use ratatui::backend::TestBackend;
use ratatui::Terminal;

fn app() -> App {
    let level = ColorLevel::TrueColor;
    let theme = Theme::built_in("dark", level);
    let hl = Arc::new(Highlighter::new(&theme.syntax, level, None));
    App::new(Keymap::default(), theme, hl, Box::new(|_, _| Ok(())))
}

fn trajectory_app() -> App {
    let mut app = app();
    for r in sample::long_trajectory(10_000) {
        app.handle(Action::Engine(r));
    }
    app.pane = Pane::Right;
    app.screens.episodes.step = Some(5_000);
    app.screens.episodes.expand_all = true;
    app
}

fn diff_app() -> App {
    let mut app = app();
    let (old, new) = sample::big_library_pair();
    for (i, lib) in [old, new].into_iter().enumerate() {
        app.handle(Action::Engine(EventRecord {
            seq: i as u64,
            time_ms: 1000 + i as u64,
            event: Event::LibraryAdopted {
                iteration: i as u32,
                candidate: 0,
                version: i as u32,
                mu: Some(1.0),
                library: lib,
                by_person: None,
                unscored: false,
            },
        }));
    }
    app.screen = Screen::Library;
    app.screens.library.show_diff = true;
    app.screens.library.scroll = 200;
    // Fields set directly, not through `handle`: compute the diff as `handle` would.
    app.prepare();
    app
}

fn bench(c: &mut Criterion) {
    let mut terminal = Terminal::new(TestBackend::new(160, 48)).unwrap();

    let t = Instant::now();
    let app = diff_app();
    terminal.draw(|f| learnact::tui::ui::draw(&app, f)).unwrap();
    eprintln!("first frame with a 500-line diff (diff + syntax set load + highlight): {:?}", t.elapsed());

    let traj = trajectory_app();
    c.bench_function("frame: episodes, 10,000-step trajectory, 160x48", |b| {
        b.iter(|| {
            terminal.draw(|f| learnact::tui::ui::draw(&traj, f)).unwrap();
        })
    });
    c.bench_function("frame: library, 500-line diff unified, 160x48", |b| {
        b.iter(|| {
            terminal.draw(|f| learnact::tui::ui::draw(&app, f)).unwrap();
        })
    });
    let mut split = diff_app();
    split.screens.library.split = true;
    split.prepare();
    terminal.draw(|f| learnact::tui::ui::draw(&split, f)).unwrap();
    c.bench_function("frame: library, 500-line diff side by side, 160x48", |b| {
        b.iter(|| {
            terminal.draw(|f| learnact::tui::ui::draw(&split, f)).unwrap();
        })
    });
    let home = app_home();
    let t = Instant::now();
    let mut small = Terminal::new(TestBackend::new(80, 24)).unwrap();
    small.draw(|f| learnact::tui::ui::draw(&home, f)).unwrap();
    eprintln!("first frame of a fresh app (episodes screen, no run yet): {:?}", t.elapsed());
}

fn app_home() -> App {
    app()
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(3));
    targets = bench
}
criterion_main!(benches);
