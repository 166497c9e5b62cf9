//! Speed of the native ALFWorld engine: one step (valid commands of a seeded random walk, with
//! and without computing the admissible list) and one reset, on a tiny game (3 receptacles,
//! 2 objects) and a large one (35 receptacles, 40 objects, the size of real ALFWorld kitchens).
//! `docs/alfworld-performance.md` sets the numbers beside the real engine's.

// Measurement and test code may stop at the first surprise.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::Path;
use std::sync::Arc;

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use learnact::env::alfworld::{load_game_path, AlfworldEnv, Game, Grammar};
use learnact::env::Environment;

const WALK: usize = 200;

fn game(name: &str) -> Arc<Game> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/alfworld/games").join(name).join("0.3.5/game.tw-pddl");
    load_game_path(&path).expect("benchmark game")
}

/// A seeded random walk over admissible commands, so every benchmarked step is a valid one.
fn walk(game: &Arc<Game>) -> Vec<String> {
    let mut env = AlfworldEnv::new(game.clone(), Grammar::V035, false);
    let mut rng = fastrand::Rng::with_seed(7);
    (0..WALK)
        .map(|_| {
            let adm = env.admissible_commands();
            let cmd = adm[rng.usize(0..adm.len())].clone();
            env.step(&cmd);
            cmd
        })
        .collect()
}

fn bench_game(c: &mut Criterion, label: &str, name: &str) {
    let g = game(name);
    let cmds = walk(&g);
    let mut env = AlfworldEnv::new(g.clone(), Grammar::V035, false);
    let mut i = 0;
    c.bench_function(&format!("{label}/step"), |b| {
        b.iter(|| {
            if i == cmds.len() {
                env.reset();
                i = 0;
            }
            let r = env.step(black_box(&cmds[i]));
            i += 1;
            black_box(r.valid)
        })
    });
    let mut i = 0;
    env.reset();
    c.bench_function(&format!("{label}/step+admissible"), |b| {
        b.iter(|| {
            if i == cmds.len() {
                env.reset();
                i = 0;
            }
            let r = env.step(black_box(&cmds[i]));
            i += 1;
            let mut n = 0;
            env.for_each_admissible(|c| n += c.len());
            black_box((r.valid, n))
        })
    });
    c.bench_function(&format!("{label}/invalid_step"), |b| b.iter(|| black_box(env.step(black_box("jump")).valid)));
    c.bench_function(&format!("{label}/reset"), |b| b.iter(|| black_box(env.reset().observation.len())));
    c.bench_function(&format!("{label}/load"), |b| {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/alfworld/games").join(name).join("0.3.5/game.tw-pddl");
        let text = std::fs::read_to_string(path).unwrap();
        b.iter(|| black_box(learnact::env::alfworld::load_game_text("bench", &text).unwrap().entities.objects.len()))
    });
}

/// The commands of a recorded random walk (three quarters admissible, the rest deliberately
/// invalid), exactly what the real engine was timed on.
fn recorded_walk(case_id: &str) -> Vec<String> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/alfworld/traces.jsonl");
    let text = std::fs::read_to_string(path).expect("traces");
    let case: serde_json::Value =
        text.lines().map(|l| serde_json::from_str::<serde_json::Value>(l).unwrap()).find(|c| c["case_id"] == case_id).expect("recorded case");
    case["steps"].as_array().unwrap().iter().map(|s| s["command"].as_str().unwrap().to_string()).collect()
}

fn bench_recorded(c: &mut Criterion, label: &str, name: &str) {
    let g = game(name);
    let cmds = recorded_walk(&format!("{name}/0.3.5/random_walk"));
    let mut env = AlfworldEnv::new(g, Grammar::V035, false).with_calls(false);
    c.bench_function(&format!("{label}/recorded_walk_{}_steps+admissible", cmds.len()), |b| {
        b.iter(|| {
            env.reset();
            let mut n = 0;
            for cmd in &cmds {
                n += env.step(cmd).observation.len();
                n += env.admissible_commands().len();
            }
            black_box(n)
        })
    });
}

fn benches(c: &mut Criterion) {
    bench_recorded(c, "tiny", "invalid_commands");
    bench_recorded(c, "large", "big_kitchen_cool");
    bench_game(c, "tiny", "invalid_commands");
    bench_game(c, "large", "big_kitchen_cool");
}

criterion_group!(alfworld, benches);
criterion_main!(alfworld);
