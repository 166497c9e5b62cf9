//! The shipped ALFWorld scenes (`envs/alfworld/scenes`): they are exactly what the seeded
//! generator produces, there are at least 20 per task type, the training split names real
//! scenes, and the oracle solver proves every one solvable (its plan is replayed through the
//! environment in both grammars and must end in a win).
//!
//! Regenerate the files with `LEARNACT_REGENERATE_ALFWORLD_SCENES=1 cargo test --test alfworld_scenes`.

use std::path::Path;

use learnact::env::alfworld::game::TaskType;
use learnact::env::alfworld::scenes::{generate_scene, scene_name, SCENES_PER_TYPE};
use learnact::env::alfworld::{builtin_scene, builtin_scenes, solver, AlfworldEnv, Grammar, ENV_TEXT};
use learnact::env::Environment;

#[test]
fn shipped_scenes_are_the_generator_output() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("envs/alfworld/scenes");
    let regenerate = std::env::var_os("LEARNACT_REGENERATE_ALFWORLD_SCENES").is_some();
    let mut stale = Vec::new();
    for task in TaskType::ALL {
        for i in 1..=SCENES_PER_TYPE {
            let name = scene_name(task, i);
            let text = generate_scene(task, i);
            let path = dir.join(format!("{name}.pddl"));
            if regenerate {
                std::fs::create_dir_all(&dir).unwrap();
                std::fs::write(&path, &text).unwrap();
            } else if std::fs::read_to_string(&path).ok().as_deref() != Some(text.as_str()) {
                stale.push(name);
            }
        }
    }
    assert!(stale.is_empty(), "scene files differ from the generator (regenerate them): {stale:?}");
}

#[test]
fn enough_scenes_per_type_and_a_training_split() {
    for task in TaskType::ALL {
        let n = builtin_scenes().iter().filter(|s| s.task_type == task).count();
        assert!(n >= 20, "{} has only {n} scenes", task.id());
        let train: Vec<&String> = ENV_TEXT.train.iter().filter(|t| t.starts_with(&format!("{}-", task.short()))).collect();
        assert_eq!(train.len(), 3, "{}: training split {train:?}", task.id());
    }
    for name in &ENV_TEXT.train {
        assert!(builtin_scene(name).is_some(), "training scene {name} is not shipped");
    }
}

#[test]
fn every_shipped_scene_is_solvable() {
    for scene in builtin_scenes() {
        let game = scene.load().unwrap_or_else(|e| panic!("{}: {e}", scene.name));
        assert_eq!(game.task_type, Some(scene.task_type), "{}", scene.name);
        for grammar in [Grammar::V035, Grammar::V042] {
            let plan = solver::solve(&game, grammar, 300_000).unwrap_or_else(|| panic!("{}: no plan", scene.name));
            let mut env = AlfworldEnv::new(game.clone(), grammar, false);
            assert!(!env.won(), "{}: won at the start", scene.name);
            for (i, cmd) in plan.iter().enumerate() {
                let admissible = env.admissible_commands();
                assert!(admissible.contains(cmd), "{}: plan step {cmd} not admissible", scene.name);
                let r = env.step(cmd);
                assert!(r.valid, "{}: {cmd}", scene.name);
                assert_eq!(r.done, i + 1 == plan.len(), "{}: done too early or too late at {cmd}", scene.name);
            }
        }
    }
}
