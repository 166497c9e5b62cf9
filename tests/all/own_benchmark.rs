//! Bringing one's own benchmark, through the binary: a domain the project does not ship
//! (`tests/data/hanoi`), AgentBoard's blockworld files under a shipped environment's texts, a
//! folder of real ALFWorld trial folders, the paper's split, `eval` refusing a changed file,
//! sharded benches merged into the unsharded table, and one sentence for each kind of bad data.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use super::support::{data, require, train_scripted};

use super::support::run_learnact as run;

fn ok(out: &Output) -> String {
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8_lossy(&out.stdout).to_string()
}

fn temp(name: &str) -> PathBuf {
    super::support::fresh_dir("own", name)
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        if e.path().is_file() {
            std::fs::copy(e.path(), to.join(e.file_name())).unwrap();
        }
    }
}

fn results(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("results.json")).expect("results.json")).unwrap()
}

fn tested(dir: &Path) -> Vec<String> {
    results(dir)["problems"].as_array().unwrap().iter().map(|p| p["problem"].as_str().unwrap().to_string()).collect()
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// A failed command prints one line, `learnact: error: …`, and no panic.
fn one_sentence(out: &Output, needle: &str) {
    assert!(!out.status.success(), "should fail: {}", String::from_utf8_lossy(&out.stdout));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.lines().count(), 1, "one line on stderr, got: {err}");
    assert!(err.starts_with("learnact: error: "), "{err}");
    assert!(err.contains(needle), "{err:?} should mention {needle:?}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn a_domain_the_project_does_not_ship_trains_evaluates_and_benches() {
    let root = temp("hanoi");
    let problems = root.join("hanoi");
    copy_dir(&data("hanoi"), &problems);
    let domain = problems.join("domain.pddl");
    let run_dir = root.join("run");
    let out = train_scripted(&["--domain", s(&domain), "--problems", s(&problems), "--samples", "2", "--iterations", "1", "--run-dir", s(&run_dir)]);
    let stdout = ok(&out);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("the scripted model has no repertoire for 'hanoi'"), "{stderr}");
    // Natural order: p1 p2 p3 train, p4 and p10 are held out.
    assert_eq!(tested(&run_dir), ["p4", "p10"], "{stdout}");
    let library: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(run_dir.join("actions/v1.json")).unwrap()).unwrap();
    assert_eq!(library["actions"].as_array().map(Vec::len), Some(0), "the scripted model writes no functions here");
    let config = std::fs::read_to_string(run_dir.join("run.toml")).unwrap();
    assert!(config.contains("[problem_set.domain]") && config.contains("sha256 = "), "{config}");
    // From another working directory, eval finds the same files.
    let eval = Command::new(env!("CARGO_BIN_EXE_learnact")).args(["eval", s(&run_dir), "--json"]).current_dir("/").output().unwrap();
    let evaluated: serde_json::Value = serde_json::from_str(&ok(&eval)).unwrap();
    assert_eq!(evaluated["problems"].as_array().unwrap().len(), 2);
    // A bench over the same data.
    let bench = run(&[
        "bench",
        "--domain",
        s(&domain),
        "--problems",
        s(&problems),
        "--methods",
        "act,learnact",
        "--samples",
        "1",
        "--iterations",
        "1",
        "--model",
        "scripted",
        "--runs-dir",
        s(&root.join("bench")),
        "--out",
        s(&root.join("table.md")),
    ]);
    let table = ok(&bench);
    assert!(table.contains("| method | hanoi | average |") && table.contains("| learnact |"), "{table}");
    assert!(std::fs::read_to_string(root.join("table.csv")).unwrap().starts_with("method,env,model,runs,"));
    // A changed problem file is refused by eval and by resume.
    let p4 = problems.join("p4.pddl");
    let text = std::fs::read_to_string(&p4).unwrap();
    std::fs::write(&p4, text.replace("(:goal (and", "(:goal (and (clear d1)")).unwrap();
    one_sentence(&run(&["eval", s(&run_dir)]), "problem 'p4'");
    one_sentence(&run(&["eval", s(&run_dir)]), "changed since the run started");
    std::fs::remove_file(&p4).unwrap();
    one_sentence(&run(&["resume", s(&run_dir), "--headless"]), "is gone since the run started");
}

#[test]
fn agentboards_blockworld_files_train_on_three_and_test_on_the_other_seven() {
    let folder = data("agentboard-pddl/blockworld");
    let root = temp("agentboard");
    let dir = root.join("default");
    ok(&train_scripted(&["--env", "blockworld", "--problems", s(&folder), "--method", "act", "--run-dir", s(&dir)]));
    let names = tested(&dir);
    assert_eq!(names.len(), 7, "{names:?}");
    assert_eq!(names.first().map(String::as_str), Some("problem4"));
    assert_eq!(names.last().map(String::as_str), Some("problem10"), "natural order");
    // The paper's split: problems 4, 6 and 8 train, and its preset tests on all ten.
    let paper = root.join("paper");
    ok(&train_scripted(&[
        "--env",
        "blockworld",
        "--problems",
        s(&folder),
        "--split",
        "paper",
        "--preset",
        "learnact-paper",
        "--method",
        "act",
        "--run-dir",
        s(&paper),
    ]));
    let config: toml::Value = toml::from_str(&std::fs::read_to_string(paper.join("run.toml")).unwrap()).unwrap();
    let train: Vec<&str> = config["train"].as_array().unwrap().iter().map(|v| v.as_str().unwrap()).collect();
    assert_eq!(train, ["problem4", "problem6", "problem8"]);
    assert_eq!(tested(&paper).len(), 10);
    assert_eq!(config["test_max_steps"].as_integer(), Some(30));
    assert_eq!(config["scoring"].as_str(), Some("original-call-ratio"));
    // A split file.
    let split = root.join("split.toml");
    std::fs::write(&split, "train = [\"problem2\"]\ntest = [\"problem10\", \"problem9\"]\n").unwrap();
    let filed = root.join("filed");
    ok(&train_scripted(&["--env", "blockworld", "--problems", s(&folder), "--split", s(&split), "--method", "act", "--run-dir", s(&filed)]));
    assert_eq!(tested(&filed), ["problem10", "problem9"]);
    // The paper's split needs the paper's files.
    one_sentence(
        &run(&["train", "--review", "auto", "--env", "blockworld", "--split", "paper", "--model", "scripted", "--headless"]),
        "--split paper needs --problems",
    );
    one_sentence(
        &run(&["train", "--review", "auto", "--env", "gripper", "--problems", s(&data("agentboard-pddl/blockworld")), "--model", "scripted", "--headless"]),
        "is a problem for domain 'blocksworld-4ops', not for 'gripper-strips'",
    );
}

#[test]
fn a_folder_of_real_alfworld_trial_folders_trains_on_three_games_and_tests_on_the_rest() {
    let root = temp("alfworld");
    let games = root.join("valid");
    let mut copied = 0;
    for name in ["kitchen_mug_heat", "kitchen_pan_cool", "two", "light", "bathroom_cloth_clean"] {
        let from = data("fidelity/alfworld-public/games").join(name).join("0.3.5");
        if !require("own_benchmark::alfworld", "the vendored ALFWorld games in tests/data/fidelity", from.join("traj_data.json").is_file()) {
            return;
        }
        let to = games.join(format!("{name}-trial")).join("trial_T1");
        std::fs::create_dir_all(&to).unwrap();
        for f in ["initial_state.pddl", "traj_data.json"] {
            std::fs::copy(from.join(f), to.join(f)).unwrap();
        }
        copied += 1;
    }
    assert_eq!(copied, 5);
    let dir = root.join("run");
    ok(&train_scripted(&["--env", "alfworld", "--problems", s(&games), "--samples", "1", "--iterations", "1", "--run-dir", s(&dir)]));
    let config: toml::Value = toml::from_str(&std::fs::read_to_string(dir.join("run.toml")).unwrap()).unwrap();
    assert_eq!(config["train"].as_array().unwrap().len(), 3);
    let names = tested(&dir);
    assert_eq!(names, ["light-trial/trial_T1", "two-trial/trial_T1"], "names are paths relative to the folder, in natural order");
    // One task type keeps its games only; a type with none is an error.
    let listed = ok(&run(&["envs", "--env", "alfworld-heat", "--problems", s(&games), "--json"]));
    let listed: serde_json::Value = serde_json::from_str(&listed).unwrap();
    assert_eq!(listed["problems"].as_array().unwrap().len(), 1, "{listed}");
    one_sentence(&run(&["envs", "--env", "alfworld-examine", "--problems", s(&games.join("two-trial"))]), "none of the 1 ALFWorld games");
    one_sentence(&run(&["train", "--review", "auto", "--env", "alfworld", "--problems", s(&root.join("run")), "--headless"]), "no ALFWorld games");
}

#[test]
fn bad_problem_folders_get_one_sentence_each() {
    let root = temp("bad");
    let domain = data("hanoi/domain.pddl");
    let train = |dir: &Path| {
        run(&["train", "--review", "auto", "--domain", s(&domain), "--problems", s(dir), "--model", "scripted", "--headless", "--run-dir", s(&root.join("r"))])
    };
    one_sentence(&train(&root.join("missing")), "does not exist");
    let empty = root.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    one_sentence(&train(&empty), "holds no PDDL problem files");
    let foreign = root.join("foreign");
    copy_dir(&data("hanoi"), &foreign);
    std::fs::copy(data("agentboard-pddl/blockworld/problem1.pddl"), foreign.join("bw.pddl")).unwrap();
    one_sentence(&train(&foreign), "bw.pddl is a problem for domain 'blocksworld-4ops', not for 'hanoi'");
    let malformed = root.join("malformed");
    copy_dir(&data("hanoi"), &malformed);
    std::fs::write(malformed.join("p5.pddl"), "(define (problem p5) (:domain hanoi) (:objects d1) (:init (on d1 peg9)) (:goal (clear d1)))").unwrap();
    one_sentence(&train(&malformed), "p5.pddl");
    let duplicate = root.join("duplicate");
    copy_dir(&data("hanoi"), &duplicate);
    std::fs::copy(duplicate.join("p2.pddl"), duplicate.join("p2.PDDL")).unwrap();
    one_sentence(&train(&duplicate), "two problems are named 'p2'");
    let named = run(&["train", "--review", "auto", "--domain", s(&domain), "--problems", s(&data("hanoi")), "--train", "p1,p1", "--headless"]);
    one_sentence(&named, "named twice");
    one_sentence(
        &run(&["train", "--review", "auto", "--domain", s(&domain), "--problems", s(&data("hanoi")), "--train", "p7", "--headless"]),
        "no problem 'p7'",
    );
    one_sentence(&run(&["train", "--review", "auto", "--domain", s(&root.join("nowhere.pddl")), "--problems", s(&data("hanoi")), "--headless"]), "domain file");
    one_sentence(&run(&["train", "--review", "auto", "--domain", s(&domain), "--headless"]), "--domain FILE needs --problems DIR");
    let split = root.join("split.toml");
    std::fs::write(&split, "train = [\"p1\"\n").unwrap();
    one_sentence(
        &run(&["train", "--review", "auto", "--domain", s(&domain), "--problems", s(&data("hanoi")), "--split", s(&split), "--headless"]),
        "malformed split file",
    );
}

#[test]
fn a_bench_split_into_shards_and_merged_equals_the_unsharded_table() {
    let root = temp("shards");
    let common = ["--env", "blockworld,gripper", "--methods", "act,codeaspolicy", "--model", "scripted", "--seeds", "2"];
    let whole = root.join("whole.md");
    let mut args: Vec<&str> = vec!["bench"];
    args.extend(common);
    let whole_runs = root.join("whole");
    args.extend(["--runs-dir", s(&whole_runs), "--out", s(&whole)]);
    ok(&run(&args));
    let mut shard_dirs = Vec::new();
    for i in 0..3 {
        let dir = root.join(format!("shard{i}"));
        let shard = format!("{i}/3");
        let mut args: Vec<&str> = vec!["bench"];
        args.extend(common);
        args.extend(["--shard", &shard, "--runs-dir", s(&dir)]);
        ok(&run(&args));
        let record: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(dir.join("bench.json")).unwrap()).unwrap();
        // 8 runs round-robin over 3 shards: 3, 3 and 2.
        assert_eq!(record["runs"].as_array().unwrap().len(), if i < 2 { 3 } else { 2 });
        shard_dirs.push(dir);
    }
    let merged = root.join("merged.md");
    let mut args: Vec<&str> = vec!["bench", "--merge", s(&merged)];
    args.extend(shard_dirs.iter().map(|d| s(d)));
    ok(&run(&args));
    let whole_text = std::fs::read_to_string(&whole).unwrap();
    assert!(whole_text.contains(" ± "), "{whole_text}");
    assert_eq!(std::fs::read_to_string(&merged).unwrap(), whole_text);
    assert_eq!(std::fs::read_to_string(root.join("merged.csv")).unwrap(), std::fs::read_to_string(root.join("whole.csv")).unwrap());
    one_sentence(
        &run(&["bench", "--merge", s(&root.join("m.md")), s(&shard_dirs[0]), s(&shard_dirs[2])]),
        "shard 1/3 of the bench over blockworld, gripper is missing",
    );
    one_sentence(&run(&["bench", "--merge", s(&root.join("m.md")), s(&shard_dirs[0]), s(&shard_dirs[0])]), "given twice");
}
