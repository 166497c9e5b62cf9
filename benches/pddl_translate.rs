//! Loading a planning task, beside Fast Downward's translator in the same run: for each domain
//! folder of `benches/data/translate` (a domain file and the first problem of an IPC domain of
//! Fast Downward's benchmark collection), learnact parsing and grounding it into a `Task`, and
//! `python -m fast_downward.translate DOMAIN PROBLEM` (the `up-fast-downward` wheel: parse,
//! normalise, ground, find invariants and write the SAS+ task).
//!
//! The translator's figure is the wall-clock time it reports itself on its last line
//! (`Done! [0.120s CPU, 0.154s wall-clock]`): its timer starts in its `main`, so Python's
//! start-up and the imports (about 0.15 s here) are not counted. The whole process, start-up
//! included, is printed beside it once per domain. learnact's figure is `Domain::parse`,
//! `Problem::parse` and `Task::new` from the file texts (reading the files excluded, as the
//! translator's timer excludes them too), with the two phases also timed alone.
//!
//! The translator runs in `target/bench-venv-fd`, made on first use (`python3 -m venv`, then
//! `pip install up-fast-downward==1.0.0`, which brings translator 26.6), or in the interpreter
//! `LEARNACT_FD_PYTHON` names. Without either, one sentence says what is missing and only
//! learnact is timed.
//!
//! `LEARNACT_TRANSLATE_TABLE=DIR` skips criterion and prints a Markdown table instead (domain,
//! learnact's phases, the translator, the ratio) for every domain folder of DIR, as
//! `scripts/translate-compare.sh` does; DIR may be a whole checkout of the benchmark collection.

// Measurement code may stop at the first surprise.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use criterion::{BenchmarkId, Criterion, SamplingMode};
use learnact::env::pddl::{Domain, Problem, Task};

/// The wheel whose translator is the reference; pinned so that the figures stay comparable.
const FD_WHEEL: &str = "up-fast-downward==1.0.0";
/// A translator run longer than this counts as failed (and is killed).
const TRANSLATE_TIMEOUT: Duration = Duration::from_secs(300);
/// ... and so does one that needs more memory than this (its address space, in KiB: 4 GiB).
const TRANSLATE_MEMORY_KB: u64 = 4 << 20;

/// One domain folder: its domain file and the first of its problems by name.
struct Case {
    name: String,
    domain: PathBuf,
    problem: PathBuf,
}

/// The problem's own domain file, named as the collection names them.
fn domain_file(folder: &Path, problem: &str) -> Option<PathBuf> {
    let stem = problem.trim_end_matches(".pddl");
    [format!("{stem}-domain.pddl"), format!("domain_{stem}.pddl"), format!("domain-{stem}.pddl"), "domain.pddl".to_string()]
        .into_iter()
        .map(|n| folder.join(n))
        .find(|p| p.is_file())
}

/// The first problem of every domain folder under `root` (as `scripts/fd-suite-check.py`
/// picks them), sorted by folder name; folders without a problem and its domain are skipped.
fn cases(root: &Path) -> Vec<Case> {
    // Absolute, since the translator runs in a folder of its own.
    let root = std::fs::canonicalize(root).unwrap();
    let mut folders: Vec<PathBuf> = std::fs::read_dir(&root).unwrap().map(|e| e.unwrap().path()).filter(|p| p.is_dir()).collect();
    folders.sort();
    let mut out = Vec::new();
    for folder in folders {
        let mut problems: Vec<String> = std::fs::read_dir(&folder)
            .unwrap()
            .filter_map(|e| e.ok()?.file_name().into_string().ok())
            .filter(|n| n.ends_with(".pddl") && !n.contains("domain"))
            .collect();
        problems.sort();
        let Some(problem) = problems.first() else { continue };
        let Some(domain) = domain_file(&folder, problem) else { continue };
        out.push(Case { name: folder.file_name().unwrap().to_string_lossy().into_owned(), domain, problem: folder.join(problem) });
    }
    out
}

fn read(path: &Path) -> String {
    // Some IPC files are Latin-1 in their comments.
    String::from_utf8_lossy(&std::fs::read(path).unwrap()).into_owned()
}

/// Parses the domain and the problem.
fn parse(domain: &str, problem: &str) -> Result<(Domain, Problem), String> {
    let d = Domain::parse(domain).map_err(|e| format!("domain: {e}"))?;
    let p = Problem::parse(problem, &d).map_err(|e| format!("problem: {e}"))?;
    Ok((d, p))
}

/// What learnact loads: the parsed files grounded into a task.
fn load(domain: &str, problem: &str) -> Result<Task, String> {
    let (d, p) = parse(domain, problem)?;
    Task::new(d, p).map_err(|e| format!("grounding: {e}"))
}

/// An interpreter that can run the translator, or the sentence that says why there is none.
fn fd_python() -> Result<PathBuf, String> {
    let importable = |python: &Path| {
        Command::new(python).args(["-c", "import fast_downward.translate"]).stdout(Stdio::null()).stderr(Stdio::null()).status().is_ok_and(|s| s.success())
    };
    if let Some(python) = std::env::var_os("LEARNACT_FD_PYTHON") {
        let python = PathBuf::from(python);
        return if importable(&python) {
            Ok(python)
        } else {
            Err(format!("LEARNACT_FD_PYTHON ({}) cannot import fast_downward.translate (pip install {FD_WHEEL} there)", python.display()))
        };
    }
    let target = std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("target"));
    let venv = target.join("bench-venv-fd");
    let python = venv.join("bin/python");
    if importable(&python) {
        return Ok(python);
    }
    eprintln!("making {} for the translator ({FD_WHEEL})", venv.display());
    let made = Command::new("python3").args(["-m", "venv"]).arg(&venv).stdout(Stdio::null()).stderr(Stdio::null()).status();
    if !made.is_ok_and(|s| s.success()) {
        return Err(format!("python3 -m venv {} failed (is python3 with its venv module installed?)", venv.display()));
    }
    let pip = Command::new(venv.join("bin/pip")).args(["install", "-q", FD_WHEEL]).stdout(Stdio::null()).stderr(Stdio::null()).status();
    if !pip.is_ok_and(|s| s.success()) || !importable(&python) {
        return Err(format!("pip install {FD_WHEEL} into {} failed (no network to PyPI?)", venv.display()));
    }
    Ok(python)
}

/// One translator run: the wall-clock time it reports itself, and the whole process's.
struct Translated {
    reported: Duration,
    process: Duration,
}

/// Runs the translator in a fresh folder (it writes `output.sas` where it runs).
fn translate(python: &Path, case: &Case) -> Result<Translated, String> {
    let dir = std::env::temp_dir().join(format!("learnact-bench-translate-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let start = Instant::now();
    // Under a bound on its address space: on some suite problems (organic-synthesis-sat18 p01)
    // the translator grows past 9 GB, more than a shared machine can spare.
    let mut child = Command::new("sh")
        .arg("-c")
        .arg(format!("ulimit -v {TRANSLATE_MEMORY_KB} && exec \"$0\" \"$@\""))
        .arg(python)
        .args(["-m", "fast_downward.translate"])
        .arg(&case.domain)
        .arg(&case.problem)
        .arg("--sas-file")
        .arg(dir.join("output.sas"))
        .current_dir(&dir)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot start sh to run {}: {e}", python.display()))?;
    // The output is read on threads so that a chatty translator never blocks on a full pipe.
    let mut stdout = child.stdout.take().unwrap();
    let mut stderr = child.stderr.take().unwrap();
    let out = std::thread::spawn(move || std::io::read_to_string(&mut stdout).unwrap_or_default());
    let err = std::thread::spawn(move || std::io::read_to_string(&mut stderr).unwrap_or_default());
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if start.elapsed() > TRANSLATE_TIMEOUT {
            child.kill().ok();
            child.wait().ok();
            return Err(format!("the translator took more than {} s", TRANSLATE_TIMEOUT.as_secs()));
        }
        std::thread::sleep(Duration::from_millis(2));
    };
    let process = start.elapsed();
    let (out, err) = (out.join().unwrap(), err.join().unwrap());
    std::fs::remove_dir_all(&dir).ok();
    if !status.success() {
        let last_line = |text: &str| text.lines().rfind(|l| !l.trim().is_empty()).map(str::to_string);
        let last = last_line(&err).or_else(|| last_line(&out)).unwrap_or_default();
        return Err(format!("the translator failed ({status}): {last}"));
    }
    let reported = out.lines().rev().find_map(reported_wall_clock).ok_or("the translator printed no 'Done! [... wall-clock]' line")?;
    Ok(Translated { reported, process })
}

/// The wall-clock seconds of `Done! [0.120s CPU, 0.154s wall-clock]`.
fn reported_wall_clock(line: &str) -> Option<Duration> {
    let rest = line.strip_prefix("Done! [")?;
    let wall = rest.split(", ").nth(1)?.strip_suffix("s wall-clock]")?;
    Some(Duration::from_secs_f64(wall.parse().ok()?))
}

fn median(mut xs: Vec<Duration>) -> Duration {
    xs.sort();
    xs[xs.len() / 2]
}

/// The median of `f` over runs, after one unmeasured run: at least 3 and at most 20, stopping
/// early once a second has gone by.
fn median_of(mut f: impl FnMut() -> Duration) -> Duration {
    f();
    let start = Instant::now();
    let mut xs = Vec::new();
    while xs.len() < 3 || (xs.len() < 20 && start.elapsed() < Duration::from_secs(1)) {
        xs.push(f());
    }
    median(xs)
}

fn timed<T>(f: impl FnOnce() -> T) -> (T, Duration) {
    let start = Instant::now();
    let out = f();
    (out, start.elapsed())
}

fn secs(d: Duration) -> String {
    let s = d.as_secs_f64();
    if s < 0.01 {
        format!("{:.2} ms", s * 1e3)
    } else {
        format!("{s:.3} s")
    }
}

fn times(ratio: f64) -> String {
    if ratio < 10.0 {
        format!("{ratio:.2}×")
    } else {
        format!("{ratio:.0}×")
    }
}

fn bench_translate(c: &mut Criterion, python: Option<&Path>) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/data/translate");
    for case in cases(&root) {
        let (domain, problem) = (read(&case.domain), read(&case.problem));
        if let Err(e) = load(&domain, &problem) {
            eprintln!("{}: learnact cannot load it ({e}); skipped", case.name);
            continue;
        }
        let mut group = c.benchmark_group(format!("translate/{}", case.name));
        group.sample_size(10).sampling_mode(SamplingMode::Flat).warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(2));
        group.bench_function(BenchmarkId::new("learnact", "parse"), |b| b.iter(|| parse(&domain, &problem).unwrap()));
        group.bench_function(BenchmarkId::new("learnact", "parse+ground"), |b| b.iter(|| load(&domain, &problem).unwrap()));
        if let Some(python) = python {
            match translate(python, &case) {
                Err(e) => eprintln!("{}: {e}; the translator's reference is skipped", case.name),
                Ok(_) => {
                    let mut processes = Vec::new();
                    group.bench_function(BenchmarkId::new("fast-downward", "translate (its own timer)"), |b| {
                        b.iter_custom(|iters| {
                            (0..iters)
                                .map(|_| {
                                    let run = translate(python, &case).unwrap();
                                    processes.push(run.process);
                                    run.reported
                                })
                                .sum()
                        })
                    });
                    // Empty when a filter on the command line left this case out.
                    if !processes.is_empty() {
                        eprintln!("{}: the translator's whole process (Python start-up included) took a median {}", case.name, secs(median(processes)));
                    }
                }
            }
        }
        group.finish();
    }
}

/// One row a domain, measured without criterion, for a whole suite.
fn print_table(root: &Path, python: Option<&Path>) {
    let python_start = python.map(|p| median_of(|| timed(|| Command::new(p).args(["-c", "pass"]).status().unwrap()).1));
    println!(
        "| domain | problem | learnact parse | learnact ground | learnact total | translator (its own timer) | translator process | translator / learnact |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    let mut ratios = Vec::new();
    for case in cases(root) {
        let (domain, problem) = (read(&case.domain), read(&case.problem));
        let problem_name = case.problem.file_name().unwrap().to_string_lossy().into_owned();
        let learnact = match load(&domain, &problem) {
            Ok(_) => {
                let parse_time = median_of(|| timed(|| parse(&domain, &problem).unwrap()).1);
                let total = median_of(|| timed(|| load(&domain, &problem).unwrap()).1);
                Ok((parse_time, total))
            }
            Err(e) => Err(e),
        };
        let fd = python.map(|p| {
            translate(p, &case).and_then(|_| {
                let runs: Vec<Translated> = (0..3).map(|_| translate(p, &case)).collect::<Result<_, _>>()?;
                Ok((median(runs.iter().map(|r| r.reported).collect()), median(runs.iter().map(|r| r.process).collect())))
            })
        });
        let cells = match (&learnact, &fd) {
            (Ok((parse_time, total)), fd) => {
                let ground = total.saturating_sub(*parse_time);
                let (reported, process, ratio) = match fd {
                    Some(Ok((reported, process))) => {
                        let ratio = reported.as_secs_f64() / total.as_secs_f64();
                        ratios.push((ratio, case.name.clone()));
                        (secs(*reported), secs(*process), times(ratio))
                    }
                    Some(Err(e)) => (e.clone(), String::new(), String::new()),
                    None => ("not run".into(), String::new(), String::new()),
                };
                [secs(*parse_time), secs(ground), secs(*total), reported, process, ratio]
            }
            (Err(e), fd) => {
                let reported = match fd {
                    Some(Ok((reported, _))) => secs(*reported),
                    Some(Err(e)) => e.clone(),
                    None => "not run".into(),
                };
                [format!("refused: {e}"), String::new(), String::new(), reported, String::new(), String::new()]
            }
        };
        println!("| {} | {problem_name} | {} |", case.name, cells.join(" | "));
    }
    if let Some(start) = python_start {
        println!("\n`python -c pass` takes {} here; the process column includes it and the translator's imports.", secs(start));
    }
    if !ratios.is_empty() {
        ratios.sort_by(|a, b| a.0.total_cmp(&b.0));
        let slower: Vec<&str> = ratios.iter().filter(|r| r.0 < 1.0).map(|r| r.1.as_str()).collect();
        println!(
            "\n{} domains with both figures; the translator's time over learnact's: median {}, lowest {} ({}), highest {} ({}); learnact slower on: {}.",
            ratios.len(),
            times(ratios[ratios.len() / 2].0),
            times(ratios[0].0),
            ratios[0].1,
            times(ratios[ratios.len() - 1].0),
            ratios[ratios.len() - 1].1,
            if slower.is_empty() { "none".to_string() } else { slower.join(", ") }
        );
    }
}

fn main() {
    let python = match fd_python() {
        Ok(p) => Some(p),
        Err(why) => {
            eprintln!("Fast Downward's translator is not available: {why}; timing learnact only (LEARNACT_FD_PYTHON may name an interpreter that has it).");
            None
        }
    };
    if let Some(dir) = std::env::var_os("LEARNACT_TRANSLATE_TABLE") {
        print_table(Path::new(&dir), python.as_deref());
        return;
    }
    let mut c = Criterion::default().configure_from_args();
    bench_translate(&mut c, python.as_deref());
    c.final_summary();
}
