//! The ALFWorld environment's API: loading real-format games and rejecting bad ones with one
//! sentence, basic actions as Python calls, the LearnAct harness dialect, the step limit, and
//! robustness against arbitrary input.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use learnact::env::alfworld::{builtin_scene, load_game_path, load_game_text, AlfworldEnv, AlfworldError, Game, Grammar, LEARNACT_INVALID, STEP_LIMIT};
use learnact::env::{parse_call, Environment};
use proptest::prelude::*;

fn data(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/alfworld").join(rel)
}

fn small_game() -> Arc<Game> {
    load_game_path(&data("games/invalid_commands/0.3.5/game.tw-pddl")).unwrap()
}

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("learnact-alfworld-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn loads_the_three_formats() {
    // game.tw-pddl file, and the folder holding it
    let g = load_game_path(&data("games/floor_quirk/0.4.2/game.tw-pddl")).unwrap();
    assert_eq!(g.task, "clean some mug and put it in diningtable");
    assert_eq!(g.grammar_hint, Some(Grammar::V042));
    assert!(load_game_path(&data("games/floor_quirk/0.4.2")).is_ok());
    // ALFRED's initial_state.pddl + traj_data.json, without a game.tw-pddl
    let d = temp_dir("alfred");
    for f in ["initial_state.pddl", "traj_data.json"] {
        std::fs::copy(data("games/floor_quirk/0.4.2").join(f), d.join(f)).unwrap();
    }
    let g = load_game_path(&d).unwrap();
    assert_eq!(g.task, "put a clean mug in diningtable");
    let g = load_game_path(&d.join("initial_state.pddl")).unwrap();
    assert_eq!(g.task, "put a clean mug in diningtable");
    // our scene files
    let s = builtin_scene("heat-01").unwrap();
    assert!(s.load().is_ok());
    assert!(load_game_path(&data("scenes/heat-04.pddl")).is_ok());
}

#[test]
fn bad_games_are_one_sentence() {
    let check = |e: AlfworldError, want: &str| {
        let t = e.to_string();
        assert!(t.contains(want), "{t:?} lacks {want:?}");
        assert!(!t.contains('\n'), "{t:?}");
    };
    check(load_game_text("x", "{\"pddl_domain\": ").unwrap_err(), "malformed game file");
    let tw = std::fs::read_to_string(data("games/floor_quirk/0.3.5/game.tw-pddl")).unwrap();
    check(load_game_text("x", &tw[..tw.len() / 2]).unwrap_err(), "malformed game file");
    let pddl = std::fs::read_to_string(data("games/floor_quirk/0.3.5/initial_state.pddl")).unwrap();
    let with_task = format!("; task: put a mug in diningtable\n{pddl}");
    assert!(load_game_text("x", &with_task).is_ok());
    check(load_game_text("x", &with_task[..with_task.len() * 2 / 3]).unwrap_err(), "truncated");
    check(load_game_text("x", &with_task.replace("(atLocation agent1 ", "(atLocation agent7 ")).unwrap_err(), "'agent7'");
    check(load_game_text("x", &pddl).unwrap_err(), "does not say what the task is");
    check(load_game_text("x", &format!("; task: x\n; task_type: pick_and_place_with_movable_recep\n{pddl}")).unwrap_err(), "unsupported task type");
    let d = temp_dir("sliced");
    std::fs::copy(data("games/floor_quirk/0.4.2/initial_state.pddl"), d.join("initial_state.pddl")).unwrap();
    std::fs::write(
        d.join("traj_data.json"),
        r#"{"task_type": "pick_heat_then_place_in_recep", "pddl_params": {"object_target": "Apple", "parent_target": "Fridge", "toggle_target": "", "mrecep_target": "", "object_sliced": true}}"#,
    )
    .unwrap();
    check(load_game_path(&d).unwrap_err(), "unsupported task type 'pick_heat_then_place_in_recep_slice'");
    check(load_game_path(&temp_dir("empty")).unwrap_err(), "is not an ALFWorld game");
    check(load_game_path(Path::new("/nonexistent/game.tw-pddl")).unwrap_err(), "cannot read");
}

#[test]
fn calls_and_raw_commands_alike() {
    let mut env = AlfworldEnv::new(small_game(), Grammar::V035, false);
    let r = env.reset();
    assert!(r.observation.starts_with("You are in the middle of a room."));
    assert_eq!(r.goal, "put a cool apple in countertop");
    assert!(env.step("goto('countertop 1')").valid);
    let r = env.step("take apple 1 from countertop 1");
    assert_eq!(r.observation, "You pick up the apple 1 from the countertop 1.");
    assert!(env.valid_actions().contains(&"put('apple 1', 'countertop 1')".to_string()), "{:?}", env.valid_actions());
    assert!(env.valid_actions().contains(&"goto('fridge 1')".to_string()));
    let r = env.step_call(&parse_call("put(obj='apple 1', recep='countertop 1')").unwrap());
    assert_eq!(r.observation, "You put the apple 1 in/on the countertop 1.");
    let r = env.step("take('apple 1')");
    assert!(!r.valid);
    assert_eq!(r.observation, "take() takes 2 arguments (obj, recep), 1 given");
    assert_eq!(env.step("toggle('fridge 1')").observation, "Nothing happens.");
    assert_eq!(env.step("look()").observation, "You are facing the countertop 1. Next to it, you see nothing.");
    assert_eq!(env.step("inventory()").observation, "You are not carrying anything.");
    // 0.4.2: put() becomes "move ... to ...", and help exists
    let mut env = AlfworldEnv::new(small_game(), Grammar::V042, false);
    env.step("goto('countertop 1')");
    env.step("take('apple 1', 'countertop 1')");
    assert_eq!(env.step("put('apple 1', 'countertop 1')").observation, "You move the apple 1 to the countertop 1.");
    assert!(env.step("help").observation.starts_with("Available commands:\n  look:"));
    assert_eq!(env.basic_actions().len(), 12);
    let names: Vec<&str> = env.basic_actions().iter().map(|a| a.name.as_str()).collect();
    assert_eq!(names, ["goto", "take", "put", "open", "close", "heat", "cool", "clean", "use", "examine", "inventory", "look"]);
}

#[test]
fn learnact_harness_dialect() {
    let mut env = AlfworldEnv::new(small_game(), Grammar::V035, true);
    let r = env.reset();
    assert_eq!(r.observation, "You are in the middle of a room. Looking quickly around you, you see a cabinet 1, a countertop 1, and a fridge 1.");
    let r = env.step("goto('fridge 1')");
    assert_eq!(r.observation, "The fridge 1 is closed.");
    let r = env.step("take('apple 2', 'fridge 1')");
    assert!(!r.valid);
    assert_eq!(r.observation, LEARNACT_INVALID);
    assert_eq!(env.step("open fridge 1.").observation, "You open the fridge 1. The fridge 1 is open. In it, you see a apple 2.");
    env.step("take apple 2 from fridge 1");
    // look repeats the last go-to/open observation
    assert_eq!(env.step("look").observation, "You open the fridge 1. The fridge 1 is open. In it, you see a apple 2.");
    // Only the exact text `look` is answered from memory (the wrapper does not strip).
    assert_eq!(env.step("look ").observation, "You are facing the fridge 1. Next to it, you see nothing.");
    let r = env.step("check valid actions");
    assert!(r.observation.starts_with("Choose an action from these valid actions: close fridge 1, cool apple 2 with fridge 1, "), "{}", r.observation);
    env.step("goto('countertop 1')");
    assert!(!env.step("put('apple 2', 'countertop 1')").done, "the apple is not cool yet");
    env.step("take('apple 2', 'countertop 1')");
    env.step("goto('fridge 1')");
    assert_eq!(env.step("cool('apple 2', 'fridge 1')").observation, "You cool the apple 2 using the fridge 1.");
    env.step("goto('countertop 1')");
    let r = env.step("put('apple 2', 'countertop 1')");
    assert_eq!(r.observation, "You put the apple 2 in/on the countertop 1.");
    assert!(r.done && env.success());
    assert_eq!(env.progress(), 1.0);
}

#[test]
fn play_json_lines_and_opening() {
    use learnact::env::alfworld::{open_game, parse_dialect};
    assert_eq!(parse_dialect("alfworld-0.4.2"), Some((Grammar::V042, false)));
    assert_eq!(parse_dialect("learnact"), Some((Grammar::V035, true)));
    assert_eq!(parse_dialect("clean"), None);
    assert_eq!(open_game(Some("cool-02")).unwrap().label, "cool-02");
    assert_eq!(open_game(Some("1")).unwrap().label, "clean-01");
    assert!(open_game(Some(data("games/two/0.3.5/game.tw-pddl").to_str().unwrap())).is_err());
    assert!(open_game(Some("heat-99")).unwrap_err().to_string().starts_with("unknown ALFWorld scene 'heat-99'"));
    let mut env = AlfworldEnv::new(small_game(), Grammar::V035, false);
    let first = env.json_reset();
    assert_eq!(first["goal"], "put a cool apple in countertop");
    assert_eq!(first["admissible"][0], "go to cabinet 1");
    let line = env.json_step("go to fridge 1");
    assert_eq!(line["observation"], "You arrive at loc 3. The fridge 1 is closed.");
    assert_eq!(line["valid"], true);
    assert_eq!(line["done"], false);
    assert!(line["admissible"].as_array().unwrap().iter().any(|c| c == "open fridge 1"));
}

#[test]
fn step_limit_is_opt_in() {
    let mut env = AlfworldEnv::new(small_game(), Grammar::V035, false).with_step_limit(Some(STEP_LIMIT));
    for i in 1..=STEP_LIMIT {
        let r = env.step("look");
        assert_eq!(r.done, i == STEP_LIMIT);
    }
    env.reset();
    assert!(!env.step("look").done);
    assert_eq!(env.steps(), 1);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]
    #[test]
    fn arbitrary_lines_never_panic_and_invalid_ones_change_nothing(line in ".{0,40}", pick in 0usize..64) {
        let mut env = AlfworldEnv::new(small_game(), Grammar::V042, false).with_calls(false);
        let adm = env.admissible_commands();
        env.step(&adm[pick % adm.len()]);
        let before = env.state().clone();
        let admissible = env.admissible_commands();
        let r = env.step(&line);
        if !admissible.iter().any(|c| c == learnact::env::alfworld::python_strip(&line)) {
            prop_assert_eq!(r.observation, "Nothing happens.");
            prop_assert!(!r.valid);
            prop_assert_eq!(env.state(), &before);
        }
    }
}

/// A two-receptacle problem with the given goal, for the goal evaluator.
fn goal_game(goal: &str) -> Arc<Game> {
    let text = format!(
        "; task: put all apples in fridge\n(define (problem g)\n(:domain alfred)\n(:objects agent1 - agent\n\
         apple_bar_1 apple_bar_2 mug_bar_1 - object\nappletype mugtype - otype\nfridgetype countertoptype - rtype\n\
         fridge_bar_1 countertop_bar_1 - receptacle\nloc_bar_1 loc_bar_2 loc_bar_3 - location)\n(:init\n\
         (canContain fridgetype appletype) (canContain countertoptype appletype) (canContain countertoptype mugtype)\n\
         (receptacleType fridge_bar_1 fridgetype) (receptacleType countertop_bar_1 countertoptype)\n\
         (objectType apple_bar_1 appletype) (objectType apple_bar_2 appletype) (objectType mug_bar_1 mugtype)\n\
         (pickupable apple_bar_1) (pickupable apple_bar_2) (pickupable mug_bar_1)\n\
         (atLocation agent1 loc_bar_3)\n(inReceptacle apple_bar_1 countertop_bar_1) (inReceptacle apple_bar_2 countertop_bar_1)\n\
         (inReceptacle mug_bar_1 countertop_bar_1)\n\
         (receptacleAtLocation fridge_bar_1 loc_bar_1) (receptacleAtLocation countertop_bar_1 loc_bar_2)\n\
         (objectAtLocation apple_bar_1 loc_bar_2) (objectAtLocation apple_bar_2 loc_bar_2) (objectAtLocation mug_bar_1 loc_bar_2))\n\
         (:goal {goal}))"
    );
    load_game_text("goal", &text).unwrap()
}

#[test]
fn goal_formulas_beyond_the_six_templates() {
    let all_in_fridge = "(exists (?r - receptacle) (forall (?o - object) (or (and (objectType ?o appletype) \
        (receptacleType ?r fridgetype) (inReceptacle ?o ?r)) (not (objectType ?o appletype)))))";
    let two_apart = "(exists (?a - object ?b - object) (and (objectType ?a appletype) (objectType ?b appletype) \
        (not (= ?a ?b)) (inReceptacle ?a fridge_bar_1) (imply (inReceptacle ?b fridge_bar_1) (holds agent1 ?b))))";
    for (goal, won_after) in [(all_in_fridge, [false, false, true]), (two_apart, [true, true, false])] {
        let mut env = AlfworldEnv::new(goal_game(goal), Grammar::V035, false);
        assert!(!env.won());
        let moves = |k: &str| {
            vec![
                "go to countertop 1".to_string(),
                format!("take apple {k} from countertop 1"),
                "go to fridge 1".into(),
                format!("put apple {k} in/on fridge 1"),
            ]
        };
        let mut results = Vec::new();
        for cmd in moves("1") {
            assert!(env.step(&cmd).valid, "{cmd}");
        }
        results.push(env.won());
        env.step("go to countertop 1");
        env.step("take apple 2 from countertop 1");
        results.push(env.won());
        env.step("go to fridge 1");
        env.step("put apple 2 in/on fridge 1");
        results.push(env.won());
        // all-in-fridge holds only once both apples are in; two-apart fails once both are in and neither is held
        assert_eq!(results[2], won_after[2], "{goal}");
        assert_eq!(results[1], won_after[1], "{goal}");
        assert_eq!(results[0], won_after[0], "{goal}");
    }
}
