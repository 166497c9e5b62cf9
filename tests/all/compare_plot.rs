//! `learnact compare` and `learnact plot` through the binary, on real offline runs: a
//! `learnact` run, an `act` run on the same test problems and one on fewer; the Markdown
//! report, the learning curve beside `results.md`, a bench's bars, and one clear sentence for
//! every kind of bad input. SVG is checked by parsing it.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::sync::OnceLock;

use quick_xml::events::Event;

fn learnact(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_learnact")).args(args).stdin(Stdio::null()).output().expect("binary runs")
}

fn ok(out: Output) -> String {
    assert!(out.status.success(), "failed: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8_lossy(&out.stdout).to_string()
}

/// A failed command prints exactly one line, starting with `learnact: error:`, and no panic.
fn assert_one_line_error(out: &Output, needle: &str) {
    assert!(!out.status.success(), "should fail");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.lines().count(), 1, "one line on stderr, got: {err}");
    assert!(err.starts_with("learnact: error: ") && err.contains(needle), "{err:?} should mention {needle:?}");
    assert!(!err.contains("panicked"), "{err}");
}

struct Runs {
    root: PathBuf,
    learnact: PathBuf,
    act: PathBuf,
    act_fewer: PathBuf,
}

/// The three runs, made once for the whole module.
fn runs() -> &'static Runs {
    static RUNS: OnceLock<Runs> = OnceLock::new();
    RUNS.get_or_init(|| {
        let root = std::env::temp_dir().join(format!("learnact-compare-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        let runs = root.join("runs");
        let train = |method: &str, name: &str, test: &str| -> PathBuf {
            let dir = runs.join(name);
            let d = dir.to_str().unwrap();
            ok(learnact(&[
                "train",
                "--env",
                "gripper",
                "--method",
                method,
                "--model",
                "scripted",
                "--headless",
                "--review",
                "auto",
                "--samples",
                "2",
                "--iterations",
                "1",
                "--test",
                test,
                "--run-dir",
                d,
            ]));
            dir
        };
        Runs {
            learnact: train("learnact", "gripper-learnact", "p04,p05,p13,p14"),
            act: train("act", "gripper-act", "p04,p05,p13,p14"),
            act_fewer: train("act", "gripper-act-fewer", "p04,p05"),
            root,
        }
    })
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Every element of an SVG with its attributes; panics when the document is not well-formed.
fn svg_elements(path: &Path) -> Vec<(String, HashMap<String, String>)> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut reader = quick_xml::Reader::from_str(&text);
    let mut out = Vec::new();
    loop {
        match reader.read_event().unwrap_or_else(|e| panic!("{} is not well-formed XML: {e}", path.display())) {
            Event::Start(e) | Event::Empty(e) => {
                let name = e.name().0.to_string();
                let attrs = e
                    .attributes()
                    .map(|a| {
                        let a = a.unwrap();
                        // The raw value: the data attributes hold plain numbers and names.
                        (a.key.0.to_string(), a.value.to_string())
                    })
                    .collect();
                out.push((name, attrs));
            }
            Event::Eof => break,
            _ => {}
        }
    }
    assert!(!out.is_empty() && out[0].0 == "svg", "the root element is svg");
    out
}

fn with_class<'a>(elements: &'a [(String, HashMap<String, String>)], class: &str) -> Vec<&'a HashMap<String, String>> {
    elements.iter().filter(|(_, a)| a.get("class").map(String::as_str) == Some(class)).map(|(_, a)| a).collect()
}

#[test]
fn compare_prints_markdown_when_stdout_is_not_a_terminal() {
    let r = runs();
    let md = ok(learnact(&["compare", s(&r.learnact), s(&r.act)]));
    assert!(md.starts_with("# Comparison of 2 runs"), "{md}");
    assert!(md.contains("| method | learnact | act |"), "{md}");
    assert!(md.contains("## Test problems") && md.contains("| p13 |") && md.contains("| p04 |"), "{md}");
    assert!(md.contains("## Best μ per iteration") && md.contains("| 0 |"), "{md}");
    assert!(md.contains("## Model use per phase") && md.contains("| test |"), "{md}");
    assert!(
        md.contains("### A → B") && md.contains("B learned no actions (act).") && md.contains("```diff\n--- A/gripper-learnact\n+++ B/gripper-act"),
        "{md}"
    );
    assert!(!md.contains("not tested on the same problems"), "{md}");
    // --md with --out prints the same report it writes.
    let file = r.root.join("report.md");
    let printed = ok(learnact(&["compare", s(&r.learnact), s(&r.act), "--md", "--out", s(&file)]));
    assert_eq!(std::fs::read_to_string(&file).unwrap(), printed);
    assert_eq!(printed, md);
}

#[test]
fn compare_says_when_the_test_problems_differ() {
    let r = runs();
    let md = ok(learnact(&["compare", s(&r.act), s(&r.act_fewer), s(&r.learnact)]));
    assert!(md.contains("**Note:** The runs were not tested on the same problems (A 4, B 2, C 4 problems)"), "{md}");
    assert!(md.contains("| p13 |") && md.contains(" – |"), "{md}");
    assert!(md.contains("| test |") && md.contains("### A → C"), "{md}");
}

#[test]
fn compare_refuses_bad_input_in_one_sentence() {
    let r = runs();
    assert_one_line_error(&learnact(&["compare", s(&r.act)]), "at least two runs (got 1)");
    let missing = r.root.join("no-such-run");
    assert_one_line_error(&learnact(&["compare", s(&r.act), s(&missing)]), "is not a run directory");
}

#[test]
fn a_finished_run_links_its_learning_curve_and_plot_redraws_it() {
    let r = runs();
    let beside = r.learnact.join("learning-curve.svg");
    let results = std::fs::read_to_string(r.learnact.join("results.md")).unwrap();
    assert!(results.contains("](learning-curve.svg)"), "{results}");
    let out = r.root.join("curve.svg");
    ok(learnact(&["plot", s(&r.learnact), "--out", s(&out)]));
    assert_eq!(std::fs::read(&out).unwrap(), std::fs::read(&beside).unwrap(), "the same picture as the one beside results.md");
    let elements = svg_elements(&out);
    let series: Vec<&str> = with_class(&elements, "series").into_iter().map(|a| a["data-series"].as_str()).collect();
    assert_eq!(series, vec!["best-mu", "train-success", "step-accuracy"]);
    let points = with_class(&elements, "point");
    assert!(!points.is_empty() && points.len().is_multiple_of(3), "{points:?}");
    for p in &points {
        let v: f64 = p["data-value"].parse().unwrap();
        assert!((0.0..=2.0).contains(&v), "{p:?}");
    }
    // An act run learns no actions and has no curve (and no picture beside its results).
    assert!(!r.act.join("learning-curve.svg").exists());
    assert_one_line_error(&learnact(&["plot", s(&r.act), "--out", s(&r.root.join("x.svg"))]), "no scored learning iterations");
}

#[test]
fn plot_draws_a_bench_from_its_runs_folder_and_from_its_json() {
    let r = runs();
    // A folder of runs: one cell per environment and method, a value per run.
    let out = r.root.join("bench-from-runs.svg");
    ok(learnact(&["plot", s(&r.root.join("runs")), "--out", s(&out)]));
    let elements = svg_elements(&out);
    let bars = with_class(&elements, "bar");
    assert_eq!(bars.len(), 4, "success and progress for act and learnact");
    let act: Vec<_> = bars.iter().filter(|b| b["data-method"] == "act" && b["data-metric"] == "success").collect();
    assert_eq!(act.len(), 1);
    assert_eq!(act[0]["data-seeds"], "2");
    assert_eq!(with_class(&elements, "spread").len(), 2, "a whisker for each of act's two bars");

    // What `bench --out FILE.json` writes.
    let json = r.root.join("cells.json");
    std::fs::write(
        &json,
        r#"[{"env":"gripper","method":"learnact","model":"scripted","success":[1.0,0.5,0.75],"progress":[1.0,0.9,0.8]},
            {"env":"blockworld","method":"learnact","model":"scripted","success":[1.0],"progress":[1.0]},
            {"env":"gripper","method":"act","model":"scripted","success":[0.5],"progress":[0.7]}]"#,
    )
    .unwrap();
    let out = r.root.join("bench.svg");
    ok(learnact(&["plot", s(&json), "--out", s(&out)]));
    let elements = svg_elements(&out);
    let bars = with_class(&elements, "bar");
    assert_eq!(bars.len(), 6);
    let g = bars.iter().find(|b| b["data-env"] == "gripper" && b["data-method"] == "learnact" && b["data-metric"] == "success").unwrap();
    assert_eq!((g["data-mean"].as_str(), g["data-sd"].as_str()), ("0.7500", "0.2500"));
    assert_eq!(with_class(&elements, "group-label").len(), 4, "two environments in each of the two panels");
}

#[test]
fn bench_writes_json_beside_its_table_for_plot() {
    let r = runs();
    let dir = r.root.join("bench");
    let table = r.root.join("table.md");
    ok(learnact(&["bench", "--env", "gripper", "--methods", "act", "--model", "scripted", "--seeds", "1", "--out", s(&table), "--runs-dir", s(&dir)]));
    assert!(dir.join("bench.json").is_file() && r.root.join("table.json").is_file());
    let out = r.root.join("table.svg");
    ok(learnact(&["plot", s(&table), "--out", s(&out)]));
    assert_eq!(with_class(&svg_elements(&out), "bar").len(), 2);
}

#[test]
fn plot_refuses_bad_input_in_one_sentence() {
    let r = runs();
    let out = r.root.join("bad.svg");
    assert_one_line_error(&learnact(&["plot", s(&r.learnact), "--out", s(&r.root.join("c.png"))]), "PNG is not supported");
    assert_one_line_error(&learnact(&["plot", s(&r.learnact), "--out", s(&r.root.join("c.pdf"))]), "must name an .svg file");
    assert_one_line_error(&learnact(&["plot", s(&r.root.join("nothing-here")), "--out", s(&out)]), "does not exist");
    assert_one_line_error(&learnact(&["plot", s(&r.learnact.join("results.md")), "--out", s(&out)]), "neither a run directory nor a bench result");
    assert_one_line_error(&learnact(&["plot", s(&r.learnact.join("actions")), "--out", s(&out)]), "holds no finished runs");
    assert!(!out.exists());
}

#[test]
fn compare_opens_the_compare_screen_in_a_terminal() {
    if !super::support::require("compare_plot::compare_opens_the_compare_screen_in_a_terminal", "tmux is not installed", super::support::has_program("tmux")) {
        return;
    }
    let r = runs();
    let tmux = |args: &[&str]| String::from_utf8_lossy(&Command::new("tmux").args(args).output().expect("tmux runs").stdout).into_owned();
    let session = format!("learnact-compare-{}", std::process::id());
    let wait_for = |needle: &str| -> String {
        let start = std::time::Instant::now();
        loop {
            let screen = tmux(&["capture-pane", "-p", "-t", &session]);
            if screen.contains(needle) {
                return screen;
            }
            assert!(start.elapsed() < std::time::Duration::from_secs(60), "timed out waiting for {needle:?}; screen:\n{screen}");
            std::thread::sleep(std::time::Duration::from_millis(100));
        }
    };
    let cmd = format!("{} compare {} {}; echo EXITED-$?; sleep 30", env!("CARGO_BIN_EXE_learnact"), s(&r.learnact), s(&r.act));
    assert!(Command::new("tmux").args(["new-session", "-d", "-s", &session, "-x", "100", "-y", "30", &cmd]).status().unwrap().success());
    let screen = wait_for("Test problems");
    assert!(screen.contains("p13") && screen.contains("learnact · compare · 2 runs · gripper"), "{screen}");
    tmux(&["send-keys", "-t", &session, "Tab", ""]);
    let screen = wait_for("Library · A → B");
    assert!(screen.contains("B (act) learned no actions."), "{screen}");
    tmux(&["send-keys", "-t", &session, "q", ""]);
    wait_for("EXITED-0");
    tmux(&["kill-session", "-t", &session]);
}

#[test]
fn show_names_each_iterations_best_candidate_by_its_letter_as_the_screens_do() {
    let r = runs();
    let md = ok(learnact(&["show", s(&r.learnact)]));
    let section = md.split("## Best μ per iteration").nth(1).unwrap_or_else(|| panic!("no curve in {md}"));
    let rows: Vec<&str> = section.lines().skip_while(|l| !l.starts_with("|---")).skip(1).take_while(|l| l.starts_with('|')).collect();
    assert!(!rows.is_empty(), "{md}");
    for row in rows {
        let candidate = row.split('|').nth(2).unwrap().trim();
        assert!(!candidate.is_empty() && candidate.chars().all(|c| c.is_ascii_uppercase()), "a letter, not a sample number: {row}");
    }
}
