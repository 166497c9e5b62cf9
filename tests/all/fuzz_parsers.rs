//! Property tests that feed the PDDL parser, the call parser, the ALFWorld loaders and the
//! environments mangled input: none of them may panic, and every PDDL error must point inside the
//! text. CI runs a few hundred cases; for a long fuzzing session raise the count, e.g.
//! `PROPTEST_CASES=3000000 cargo test --release --test all fuzz_parsers::`.
//!
//! Below the properties, every reader of outside data gets input nested 100000 deep and input
//! far larger than real files: each must answer with an error (or a warning), never a stack
//! overflow, and the `learnact` binary must exit with one sentence.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use learnact::env::alfworld::game::task_from_traj_data;
use learnact::env::alfworld::{build_game, load_game_path, load_game_text, AlfworldEnv, GameSource, Grammar};
use learnact::env::catalog;
use learnact::env::pddl::{Domain, PddlEnv, Problem, Task};
use learnact::env::{parse_call, Environment};
use proptest::prelude::*;

fn builtin_sources() -> Vec<(&'static str, &'static str)> {
    catalog::builtin().iter().filter_map(|e| Some((e.domain_text?, e.problems[0].1))).collect()
}

/// An edit of a text: delete a span, duplicate it, or insert a PDDL-ish token.
#[derive(Debug, Clone)]
enum Edit {
    Delete(usize, usize),
    Insert(usize, &'static str),
    Duplicate(usize, usize),
}

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        (any::<usize>(), 0usize..12).prop_map(|(a, n)| Edit::Delete(a, n)),
        (
            any::<usize>(),
            prop::sample::select(vec![
                "(",
                ")",
                "?",
                "-",
                " ",
                ":action",
                "(and",
                "(not",
                "?x",
                "- object",
                ";",
                "\n",
                "é",
                "\u{0}",
                ":constants",
                "either",
                "()",
                "(:goal ())",
                "(exists (?o - object)",
                "(forall",
                "\"",
                "{",
                "}",
                "[",
                "]",
                ","
            ])
        )
            .prop_map(|(a, t)| Edit::Insert(a, t)),
        (any::<usize>(), 0usize..40).prop_map(|(a, n)| Edit::Duplicate(a, n)),
    ]
}

fn apply(text: &str, edits: &[Edit]) -> String {
    let mut chars: Vec<char> = text.chars().collect();
    for e in edits {
        let len = chars.len().max(1);
        match *e {
            Edit::Delete(a, n) => {
                let a = a % len;
                let b = (a + n).min(chars.len());
                if a < b {
                    chars.drain(a..b);
                }
            }
            Edit::Insert(a, t) => {
                let a = a % (chars.len() + 1);
                chars.splice(a..a, t.chars());
            }
            Edit::Duplicate(a, n) => {
                let a = a % len;
                let b = (a + n).min(chars.len());
                if a < b {
                    let copy: Vec<char> = chars[a..b].to_vec();
                    chars.splice(b..b, copy);
                }
            }
        }
    }
    chars.into_iter().collect()
}

fn check_error_position(text: &str, line: usize, col: usize) {
    let lines = text.split('\n').count();
    assert!(line >= 1 && line <= lines + 1, "line {line} outside 1..={lines}");
    assert!(col >= 1, "column {col}");
}

/// 256 cases unless `PROPTEST_CASES` asks for more.
fn cases() -> u32 {
    std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(256)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    #[test]
    fn mangled_domains_and_problems_never_panic(which in 0usize..4, edits in prop::collection::vec(edit(), 1..6), on_problem in any::<bool>()) {
        let sources = builtin_sources();
        let (domain_text, problem_text) = sources[which % sources.len()];
        if on_problem {
            let domain = Domain::parse(domain_text).unwrap();
            let mangled = apply(problem_text, &edits);
            match Problem::parse(&mangled, &domain) {
                Ok(p) => {
                    if let Ok(task) = Task::new(domain, p) {
                        // Every goal atom and every atom's objects are ones the task knows.
                        prop_assert!(task.goal.iter().all(|&g| (g as usize) < task.atoms.len()), "a goal atom outside the task's atoms");
                        prop_assert!(task.atoms.iter().all(|(p, args)| usize::from(*p) < task.domain.predicates.len() && args.iter().all(|&o| usize::from(o) < task.objects.len())));
                    }
                }
                Err(e) => check_error_position(&mangled, e.pos.line, e.pos.col),
            }
        } else {
            let mangled = apply(domain_text, &edits);
            if let Err(e) = Domain::parse(&mangled) {
                check_error_position(&mangled, e.pos.line, e.pos.col);
            }
        }
    }

    #[test]
    fn arbitrary_text_never_panics_the_parsers(s in "\\PC{0,200}") {
        let _ = Domain::parse(&s);
        let _ = parse_call(&s);
    }

    #[test]
    fn arbitrary_action_lines_never_panic_an_environment(lines in prop::collection::vec("[ -~]{0,40}", 1..8), learnact in any::<bool>()) {
        let dialect = if learnact { learnact::env::Dialect::Learnact } else { learnact::env::Dialect::Clean };
        for name in ["blockworld", "barman"] {
            let opened = catalog::open(&catalog::Selection { env: Some(name.into()), dialect, ..Default::default() }).unwrap();
            let mut env = PddlEnv::new(opened.pddl().unwrap().clone());
            for line in &lines {
                let r = env.step(line);
                prop_assert!(!r.observation.is_empty());
                prop_assert!((0.0..=1.0).contains(&r.progress));
            }
        }
    }

    #[test]
    fn mangled_alfworld_games_never_panic(which in 0usize..64, edits in prop::collection::vec(edit(), 1..6), steps in prop::collection::vec(0usize..40, 0..4)) {
        let inputs = alfworld_inputs();
        let input = &inputs[which % inputs.len()];
        let loaded = match input {
            AlfInput::TwPddl(text) => {
                // Mangle either the JSON itself or the PDDL problem inside it (to get past serde).
                if edits.len() % 2 == 0 {
                    load_game_text("mangled", &apply(text, &edits))
                } else {
                    let mut v: serde_json::Value = serde_json::from_str(text).unwrap();
                    let problem = v["pddl_problem"].as_str().unwrap().to_string();
                    v["pddl_problem"] = serde_json::Value::String(apply(&problem, &edits));
                    load_game_text("mangled", &v.to_string())
                }
            }
            AlfInput::Alfred { pddl, traj } => {
                let (pddl, traj) = if edits.len() % 2 == 0 { (apply(pddl, &edits), traj.clone()) } else { (pddl.clone(), apply(traj, &edits)) };
                task_from_traj_data(&traj, 0).and_then(|(task, ty)| build_game("mangled", GameSource::Problem { pddl: &pddl, task: &task, task_type: Some(ty) }))
            }
            AlfInput::Scene(text) => load_game_text("mangled", &apply(text, &edits)),
        };
        match loaded {
            Ok(game) => {
                // A game that loads must also play: reset, a few admissible commands, the goal test.
                let mut env = AlfworldEnv::new(game, Grammar::V035, false);
                for k in steps {
                    let cmds = env.admissible_commands();
                    if cmds.is_empty() {
                        break;
                    }
                    let r = env.step(&cmds[k % cmds.len()]);
                    prop_assert!(!r.observation.is_empty());
                }
            }
            Err(e) => {
                let text = e.to_string();
                prop_assert!(!text.is_empty() && !text.contains('\n'), "not one sentence: {text}");
            }
        }
    }

    #[test]
    fn mangled_alfworld_goals_never_panic(goal in prop::collection::vec(prop::sample::select(vec![
        "(", ")", "and", "or", "not", "imply", "exists", "forall", "=", "?o", "?r", "- object", "- receptacle",
        "holds", "agent1", "objecttype", "soapbartype", "isclean", "inreceptacle", "()", "(?o - object)",
    ]), 0..30)) {
        let goal = goal.join(" ");
        let text = with_goal(&scene_text(), &goal);
        match load_game_text("mangled goal", &text) {
            Ok(game) => {
                let mut env = AlfworldEnv::new(game, Grammar::V035, false);
                env.step("look");
            }
            Err(e) => prop_assert!(!e.to_string().contains('\n')),
        }
    }
}

// ---------------------------------------------------------------------------------------------
// ALFWorld inputs, real ones from tests/data and envs/alfworld.

enum AlfInput {
    TwPddl(String),
    Alfred { pddl: String, traj: String },
    Scene(String),
}

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

fn alfworld_inputs() -> &'static [AlfInput] {
    static INPUTS: std::sync::OnceLock<Vec<AlfInput>> = std::sync::OnceLock::new();
    INPUTS.get_or_init(|| {
        let mut out = Vec::new();
        let mut games: Vec<PathBuf> = std::fs::read_dir(repo("tests/data/alfworld/games")).unwrap().map(|e| e.unwrap().path().join("0.3.5")).collect();
        games.sort();
        for g in games.iter().take(4) {
            let read = |f: &str| std::fs::read_to_string(g.join(f)).unwrap();
            out.push(AlfInput::TwPddl(read("game.tw-pddl")));
            out.push(AlfInput::Alfred { pddl: read("initial_state.pddl"), traj: read("traj_data.json") });
        }
        for name in ["clean-01.pddl", "heat-01.pddl", "puttwo-01.pddl"] {
            if let Ok(t) = std::fs::read_to_string(repo("envs/alfworld/scenes").join(name)) {
                out.push(AlfInput::Scene(t));
            }
        }
        out.push(AlfInput::Scene(scene_text()));
        out
    })
}

fn scene_text() -> String {
    std::fs::read_to_string(repo("envs/alfworld/scenes/clean-01.pddl")).unwrap()
}

/// The scene with its `(:goal ...)` replaced by `(:goal GOAL)`.
fn with_goal(scene: &str, goal: &str) -> String {
    let start = scene.find("(:goal").expect("a goal");
    let end = scene.rfind(')').expect("the closing parenthesis of define");
    format!("{}(:goal {goal})\n{}", &scene[..start], &scene[end..])
}

const DEEP: usize = 100_000;

fn deep_parens() -> String {
    format!("{}{}", "(".repeat(DEEP), ")".repeat(DEEP))
}

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("learnact-fuzz-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn an_empty_alfworld_goal_is_an_error() {
    for goal in ["()", "(and ())", "(or (holdsany agent1) ())", "(not ())"] {
        let e = load_game_text("scene", &with_goal(&scene_text(), goal)).unwrap_err().to_string();
        assert_eq!(e, "malformed PDDL problem: in the goal: an empty formula '()'", "{goal}");
    }
    // An empty conjunction is a goal, and it holds at once.
    let game = load_game_text("scene", &with_goal(&scene_text(), "(and)")).unwrap();
    assert!(AlfworldEnv::new(game, Grammar::V035, false).won());
}

#[test]
fn deep_alfworld_input_is_an_error() {
    let scene = scene_text();
    for goal in [deep_parens(), format!("{}(holdsany agent1){}", "(not ".repeat(DEEP), ")".repeat(DEEP)), "(".repeat(DEEP)] {
        let e = load_game_text("scene", &with_goal(&scene, &goal)).unwrap_err().to_string();
        assert!(e.contains("nested deeper than"), "{}", &e[..e.len().min(200)]);
    }
    // Just under the limit the goal compiles and the recursive goal test runs on this test
    // thread's small stack.
    let n = learnact::env::alfworld::pddl::MAX_DEPTH - 10;
    let goal = format!("{}(holdsany agent1){}", "(not (not ".repeat(n / 2), "))".repeat(n / 2));
    let game = load_game_text("scene", &with_goal(&scene, &goal)).unwrap();
    let mut env = AlfworldEnv::new(game, Grammar::V035, false);
    assert!(!env.won());
    env.step("look");
    let goal = format!("{}(holdsany agent1){}", "(and (or ".repeat(n / 2), "))".repeat(n / 2));
    let game = load_game_text("scene", &with_goal(&scene, &goal)).unwrap();
    assert!(!AlfworldEnv::new(game, Grammar::V035, false).won());
    // The JSON files are nested too deep for serde_json's limit, which must stay switched on.
    let deep_json = format!("{}{}", "[".repeat(DEEP), "]".repeat(DEEP));
    let deep_game = format!("{{\"pddl_domain\": {deep_json}}}");
    assert!(load_game_text("game.tw-pddl", &deep_game).unwrap_err().to_string().contains("recursion limit"));
    assert!(task_from_traj_data(&deep_json, 0).unwrap_err().to_string().contains("recursion limit"));
    let deep_obj = format!("{{\"task_type\": {}{}}}", "{\"a\":".repeat(DEEP), "}".repeat(DEEP));
    assert!(task_from_traj_data(&deep_obj, 0).is_err());
    // And the same through the folder loader.
    let dir = temp_dir("deep-alfred");
    std::fs::write(dir.join("initial_state.pddl"), with_goal(&scene, &deep_parens())).unwrap();
    std::fs::write(dir.join("traj_data.json"), std::fs::read_to_string(repo("tests/data/alfworld/games/bathroom_many/0.3.5/traj_data.json")).unwrap()).unwrap();
    assert!(load_game_path(&dir).unwrap_err().to_string().contains("nested deeper than"));
    std::fs::write(dir.join("initial_state.pddl"), &scene).unwrap();
    std::fs::write(dir.join("traj_data.json"), &deep_json).unwrap();
    assert!(load_game_path(&dir).unwrap_err().to_string().contains("recursion limit"));
}

#[test]
fn huge_alfworld_input_is_an_error_or_a_game() {
    // A million flat lists and a goal of a hundred thousand conjuncts: slow is fine, a crash is not.
    let scene = scene_text();
    let junk = format!("(define (problem p) (:init {}))", "() ".repeat(1_000_000));
    assert!(load_game_text("scene", &format!("; task: put a clean soapbar in shelf\n{junk}")).is_err());
    let wide = format!("(and {})", "(holdsany agent1) ".repeat(100_000));
    let game = load_game_text("scene", &with_goal(&scene, &wide)).unwrap();
    assert!(!AlfworldEnv::new(game, Grammar::V035, false).won());
}

#[test]
fn deep_and_huge_pddl_is_an_error() {
    let (domain_text, problem_text) = builtin_sources()[0];
    let domain = Domain::parse(domain_text).unwrap();
    for text in [deep_parens(), "(".repeat(DEEP), format!("(define {})", deep_parens())] {
        let e = Domain::parse(&text).unwrap_err();
        assert!(e.message.contains("nested deeper than"), "{e}");
        let e = Problem::parse(&text, &domain).unwrap_err();
        assert!(e.message.contains("nested deeper than"), "{e}");
    }
    // A goal of nested (and ...) just under the limit is read and flattened.
    let n = learnact::env::pddl::sexpr::MAX_DEPTH - 10;
    let start = problem_text.find("(:goal").unwrap();
    let goal_body = &problem_text[start + "(:goal".len()..problem_text.rfind(')').unwrap()];
    let goal_body = &goal_body[..goal_body.rfind(')').unwrap()];
    let nested = format!("{}(:goal {}{}{})\n)", &problem_text[..start], "(and ".repeat(n), goal_body, ")".repeat(n));
    let p = Problem::parse(&nested, &domain).unwrap();
    assert!(!p.goal.is_empty());
    // Huge but flat: a million atoms in the init.
    let huge = problem_text.replacen("(:init", &format!("(:init {}", "(nonsense) ".repeat(1_000_000)), 1);
    assert!(Problem::parse(&huge, &domain).unwrap_err().message.contains("unknown predicate"));
}

#[test]
fn deep_and_huge_run_files_are_errors() {
    use learnact::llm::cache::ModelCache;
    use learnact::run::store::{read_log, RunDir};
    let dir = temp_dir("run");
    let deep_json = format!("{}{}", "[".repeat(DEEP), "]".repeat(DEEP));
    // A typed event stops at the first wrong type; the UI's loader reads a serde_json::Value
    // first, which stops at serde_json's recursion limit.
    let deep_obj = format!(r#"{{"seq":1,"time_ms":1,"type":"notice","message":{}1{}}}"#, "{\"a\":".repeat(DEEP), "}".repeat(DEEP));
    let good = r#"{"seq":0,"time_ms":1,"type":"notice","message":"a"}"#;
    for deep in [&deep_json, &deep_obj] {
        // In the middle of events.jsonl: an error naming the line.
        let events = dir.join("events.jsonl");
        std::fs::write(&events, format!("{good}\n{deep}\n{good}\n")).unwrap();
        let e = read_log(&events).unwrap_err().to_string();
        assert!(e.contains("line 2"), "{}", &e[..e.len().min(300)]);
        let e = learnact::tui::loader::read_log(&events).err().expect("an error").to_string();
        assert!(e.contains("line 2"), "{}", &e[..e.len().min(300)]);
        // At the end: a torn tail, dropped.
        std::fs::write(&events, format!("{good}\n{deep}")).unwrap();
        assert_eq!(read_log(&events).unwrap().records.len(), 1);
        // The model cache skips the line.
        let cache = dir.join("model-cache.jsonl");
        std::fs::write(&cache, format!("{deep}\n")).unwrap();
        assert_eq!(ModelCache::open(&cache).unwrap().skipped_lines, 1);
    }
    // Huge: a ten-megabyte string field is read, not refused.
    let events = dir.join("events.jsonl");
    let big = format!(r#"{{"seq":0,"time_ms":1,"type":"notice","message":"{}"}}"#, "x".repeat(10 << 20));
    std::fs::write(&events, format!("{big}\n")).unwrap();
    assert_eq!(read_log(&events).unwrap().records.len(), 1);
    // run.toml nested deep.
    std::fs::write(dir.join("run.toml"), format!("a = {}{}", "[".repeat(DEEP), "]".repeat(DEEP))).unwrap();
    let run = RunDir::open(&dir).unwrap();
    assert!(run.read_config::<toml::Table>().is_err());
}

/// TOML nested 100000 deep in a value, in an inline table, or in a table header.
fn deep_tomls() -> Vec<String> {
    vec![
        format!("a = {}{}", "[".repeat(DEEP), "]".repeat(DEEP)),
        format!("a = {}1{}", "{ b = ".repeat(DEEP), " }".repeat(DEEP)),
        format!("a = {}", "[".repeat(DEEP)),
        format!("[{}]\nx = 1", vec!["a"; DEEP].join(".")),
    ]
}

#[test]
fn deep_toml_is_an_error_or_a_warning() {
    use learnact::llm::config::FileConfig;
    use learnact::tui::color::ColorLevel;
    use learnact::tui::keymap::Keymap;
    use learnact::tui::theme::Theme;
    for (i, text) in deep_tomls().iter().enumerate() {
        assert!(FileConfig::parse(text, "config.toml").is_err(), "config {i}");
        let mut warnings = Vec::new();
        Keymap::load(Some(text), &mut warnings);
        assert!(!warnings.is_empty(), "keymap {i}");
        let mut warnings = Vec::new();
        Theme::from_layers("dark", Some(text), ColorLevel::TrueColor, &mut warnings);
        assert!(!warnings.is_empty(), "theme {i}");
        assert!(toml::from_str::<toml::Table>(text).is_err(), "toml {i}");
    }
}

// ---------------------------------------------------------------------------------------------
// Through the binary: one sentence on stderr and a failure exit, never a signal.

fn play(args: &[&str]) -> (std::process::ExitStatus, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_learnact")).arg("play").args(args).arg("--json").stdin(Stdio::null()).output().unwrap();
    (out.status, String::from_utf8_lossy(&out.stderr).into_owned())
}

fn assert_one_sentence(status: std::process::ExitStatus, err: &str, expect: &str) {
    #[cfg(unix)]
    {
        use std::os::unix::process::ExitStatusExt;
        assert_eq!(status.signal(), None, "killed by a signal: {err}");
    }
    assert!(!status.success(), "{err}");
    assert_eq!(status.code(), Some(1), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.starts_with("learnact: error: "), "{err}");
    assert!(!err.contains("panicked") && !err.contains("overflow"), "{err}");
    assert!(err.contains(expect), "expected {expect:?} in {err}");
}

#[test]
fn the_binary_answers_deep_and_empty_input_with_one_sentence() {
    let dir = temp_dir("binary");
    let (domain_text, problem_text) = builtin_sources()[0];
    let domain = dir.join("domain.pddl");
    let problem = dir.join("problem.pddl");
    let deep = dir.join("deep.pddl");
    std::fs::write(&domain, domain_text).unwrap();
    std::fs::write(&problem, problem_text).unwrap();
    std::fs::write(&deep, format!("(define (problem p) {})", deep_parens())).unwrap();
    let s = |p: &Path| p.to_str().unwrap().to_string();
    let (status, err) = play(&["--domain", &s(&deep), "--problem", &s(&problem)]);
    assert_one_sentence(status, &err, "nested deeper than");
    let (status, err) = play(&["--domain", &s(&domain), "--problem", &s(&deep)]);
    assert_one_sentence(status, &err, "nested deeper than");
    // The household game: a scene file, and an ALFRED folder.
    let scene = scene_text();
    let empty_goal = dir.join("empty-goal.pddl");
    std::fs::write(&empty_goal, with_goal(&scene, "()")).unwrap();
    let (status, err) = play(&["--env", "alfworld", "--problem", &s(&empty_goal)]);
    assert_one_sentence(status, &err, "empty formula");
    let deep_goal = dir.join("deep-goal.pddl");
    std::fs::write(&deep_goal, with_goal(&scene, &deep_parens())).unwrap();
    let (status, err) = play(&["--env", "alfworld", "--problem", &s(&deep_goal)]);
    assert_one_sentence(status, &err, "nested deeper than");
    let alfred = dir.join("alfred");
    std::fs::create_dir_all(&alfred).unwrap();
    std::fs::write(alfred.join("initial_state.pddl"), with_goal(&scene, "()")).unwrap();
    std::fs::write(alfred.join("traj_data.json"), std::fs::read_to_string(repo("tests/data/alfworld/games/bathroom_many/0.3.5/traj_data.json")).unwrap())
        .unwrap();
    let (status, err) = play(&["--env", "alfworld", "--problem", &s(&alfred)]);
    assert_one_sentence(status, &err, "empty formula");
    std::fs::write(alfred.join("traj_data.json"), format!("{}{}", "[".repeat(DEEP), "]".repeat(DEEP))).unwrap();
    let (status, err) = play(&["--env", "alfworld", "--problem", &s(&alfred)]);
    assert_one_sentence(status, &err, "recursion limit");
    let tw = dir.join("game.tw-pddl");
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(repo("tests/data/alfworld/games/bathroom_many/0.3.5/game.tw-pddl")).unwrap()).unwrap();
    v["pddl_problem"] = serde_json::Value::String(with_goal(v["pddl_problem"].as_str().unwrap(), "()"));
    std::fs::write(&tw, v.to_string()).unwrap();
    let (status, err) = play(&["--env", "alfworld", "--problem", &s(&tw)]);
    assert_one_sentence(status, &err, "empty formula");
}
