//! Comparing finished (or stopped) runs: what `learnact compare` shows, as plain data computed
//! from the run directories, so the Markdown report and the UI's Compare screen say the same
//! thing. Runs are named A, B, C… in the order given; every other run is compared with A.
//!
//! Settings come from `run.toml` read as a plain TOML table (not as `RunSettings`), so runs
//! written by older or newer builds, with fields this build does not know, still compare.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use similar::TextDiff;

use super::curve::{learning_curve, IterationPoint};
use super::events::{Event, Library, Phase, PhaseUsage, ProblemResult, Results};
pub use super::review_tally::ReviewTally;
use super::store::{python_module, read_log, RunDir, StoreError};

/// Why runs cannot be compared.
#[derive(Debug, thiserror::Error)]
pub enum CompareError {
    #[error("compare needs at least two runs (got {0})")]
    TooFew(usize),
    #[error(transparent)]
    Store(#[from] StoreError),
    #[error("{path} is not a readable run configuration: {error}")]
    Config { path: String, error: String },
}

/// One run as `compare` sees it.
#[derive(Debug, Clone)]
pub struct RunSummary {
    pub dir: PathBuf,
    /// "A", "B", … in the order the runs were given.
    pub letter: String,
    pub env: String,
    pub method: String,
    pub agent_model: String,
    pub learner_model: String,
    /// Every setting of `run.toml`, nested tables flattened to `agent.temperature`.
    pub settings: BTreeMap<String, String>,
    /// The test problems the run was set up with.
    pub test: Vec<String>,
    /// `None` while the run has not finished its test stage.
    pub results: Option<Results>,
    pub curve: Vec<IterationPoint>,
    /// The last adopted library (empty for methods that learn none).
    pub library: Library,
    /// Whether the log ends with a failure (the run can be resumed).
    pub failed: bool,
    /// What people decided in the run's reviews.
    pub reviews: ReviewTally,
}

impl RunSummary {
    /// Reads a run directory: `run.toml`, `events.jsonl`, `results.json`.
    pub fn load(path: &Path, letter: &str) -> Result<RunSummary, CompareError> {
        let dir = RunDir::open(path)?;
        let text = std::fs::read_to_string(dir.config_path())
            .map_err(|e| CompareError::Config { path: dir.config_path().display().to_string(), error: e.to_string() })?;
        let table: toml::Table =
            toml::from_str(&text).map_err(|e| CompareError::Config { path: dir.config_path().display().to_string(), error: e.message().to_string() })?;
        let mut settings = BTreeMap::new();
        flatten("", &toml::Value::Table(table.clone()), &mut settings);
        let get = |key: &str| settings.get(key).cloned().unwrap_or_default();
        let test = match table.get("test") {
            Some(toml::Value::Array(items)) => items.iter().filter_map(|v| v.as_str().map(str::to_string)).collect(),
            _ => Vec::new(),
        };
        let records = if dir.events_path().exists() { read_log(&dir.events_path())?.records } else { Vec::new() };
        let mut library = Library::default();
        let mut results = None;
        let mut failed = false;
        for r in &records {
            match &r.event {
                Event::LibraryAdopted { library: l, .. } | Event::LibraryGiven { library: l, .. } => library = l.clone(),
                Event::RunFinished { results: res } => results = Some(res.clone()),
                Event::RunFailed { .. } => failed = true,
                Event::RunResumed { .. } => failed = false,
                _ => {}
            }
        }
        // results.json is written before run_finished; prefer it when both exist.
        let results = dir.read_results().or(results);
        Ok(RunSummary {
            dir: path.to_path_buf(),
            letter: letter.to_string(),
            env: get("env"),
            method: get("method"),
            agent_model: get("agent.model"),
            learner_model: get("learner.model"),
            settings,
            test,
            results,
            curve: learning_curve(&records),
            library,
            failed,
            reviews: ReviewTally::from_events(records.iter().map(|r| &r.event)),
        })
    }

    /// "finished", "stopped (resumable)" or "unfinished".
    pub fn status(&self) -> &'static str {
        match (&self.results, self.failed) {
            (Some(r), _) if !r.is_complete() => "stopped (resumable): problems not scored",
            (Some(_), _) => "finished",
            (None, true) => "stopped (resumable)",
            (None, false) => "unfinished",
        }
    }

    /// The run directory's name, for column headers and legends.
    pub fn name(&self) -> String {
        self.dir.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_else(|| self.dir.display().to_string())
    }

    pub fn usage(&self, phase: Phase) -> Option<&PhaseUsage> {
        self.results.as_ref()?.usage.iter().find(|u| u.phase == phase)
    }

    /// The library as the text the diffs compare: the importable module, or nothing when the
    /// run learned no actions (a verbal policy is listed as comments).
    pub fn library_source(&self) -> String {
        let lib = &self.library;
        let mut out = if lib.actions.is_empty() { String::new() } else { python_module(lib) };
        if !lib.policy.is_empty() {
            if !out.is_empty() {
                out.push('\n');
            }
            out.push_str("# Policy:\n");
            for p in &lib.policy {
                out.push_str(&format!("#   - {p}\n"));
            }
        }
        out
    }
}

/// Nested tables become dotted keys; arrays and scalars become their TOML text.
fn flatten(prefix: &str, value: &toml::Value, out: &mut BTreeMap<String, String>) {
    match value {
        toml::Value::Table(t) => {
            for (k, v) in t {
                let key = if prefix.is_empty() { k.clone() } else { format!("{prefix}.{k}") };
                flatten(&key, v, out);
            }
        }
        toml::Value::String(s) => {
            out.insert(prefix.to_string(), s.clone());
        }
        toml::Value::Array(items) => {
            let parts: Vec<String> = items.iter().map(|v| v.as_str().map(str::to_string).unwrap_or_else(|| v.to_string())).collect();
            out.insert(prefix.to_string(), parts.join(", "));
        }
        other => {
            out.insert(prefix.to_string(), other.to_string());
        }
    }
}

/// A setting whose value is not the same in every run (`None`: the run has no such setting).
#[derive(Debug, Clone, PartialEq)]
pub struct SettingDiff {
    pub key: String,
    pub values: Vec<Option<String>>,
}

/// One test problem across the runs.
#[derive(Debug, Clone, PartialEq)]
pub struct ProblemRow {
    pub problem: String,
    /// Per run; `None` where the run did not test this problem (or has no results).
    pub results: Vec<Option<ProblemResult>>,
    /// Success or progress is not the same in every run that has the problem, or a run lacks it.
    pub differs: bool,
}

/// One learning iteration across the runs.
#[derive(Debug, Clone, PartialEq)]
pub struct IterationRow {
    pub iteration: u32,
    pub points: Vec<Option<IterationPoint>>,
}

/// Model use of one phase across the runs.
#[derive(Debug, Clone, PartialEq)]
pub struct UsageRow {
    pub phase: Phase,
    pub usage: Vec<Option<PhaseUsage>>,
}

/// Everything `compare` shows.
#[derive(Debug, Clone)]
pub struct Comparison {
    pub runs: Vec<RunSummary>,
    pub settings: Vec<SettingDiff>,
    pub problems: Vec<ProblemRow>,
    /// Set when the runs were not tested on the same problems: one sentence saying how.
    pub problems_note: Option<String>,
    /// Set when the runs are on different environments.
    pub env_note: Option<String>,
    pub iterations: Vec<IterationRow>,
    pub usage: Vec<UsageRow>,
}

/// Settings that always differ between runs and say nothing about them.
const IGNORED_SETTINGS: [&str; 1] = ["run_id"];

/// Letters for runs: A…Z, then A1, B1, ….
pub fn letter(i: usize) -> String {
    let c = (b'A' + (i % 26) as u8) as char;
    if i < 26 {
        c.to_string()
    } else {
        format!("{c}{}", i / 26)
    }
}

impl Comparison {
    /// Loads and compares the runs in `dirs` (at least two).
    pub fn load(dirs: &[PathBuf]) -> Result<Comparison, CompareError> {
        if dirs.len() < 2 {
            return Err(CompareError::TooFew(dirs.len()));
        }
        let runs = dirs.iter().enumerate().map(|(i, d)| RunSummary::load(d, &letter(i))).collect::<Result<Vec<_>, _>>()?;
        Ok(Comparison::of(runs))
    }

    /// Compares loaded runs.
    pub fn of(runs: Vec<RunSummary>) -> Comparison {
        let mut keys: Vec<&String> = runs.iter().flat_map(|r| r.settings.keys()).collect();
        keys.sort();
        keys.dedup();
        let settings = keys
            .into_iter()
            .filter(|k| !IGNORED_SETTINGS.contains(&k.as_str()))
            .filter_map(|k| {
                let values: Vec<Option<String>> = runs.iter().map(|r| r.settings.get(k).cloned()).collect();
                let same = values.windows(2).all(|w| w[0] == w[1]);
                (!same).then(|| SettingDiff { key: k.clone(), values })
            })
            .collect();

        // Problems in the order the first run that has them lists them.
        let mut names: Vec<String> = Vec::new();
        for r in &runs {
            let listed: Vec<String> = match &r.results {
                Some(res) => res.problems.iter().map(|p| p.problem.clone()).chain(res.not_scored.iter().map(|n| n.problem.clone())).collect(),
                None => r.test.clone(),
            };
            for n in listed {
                if !names.contains(&n) {
                    names.push(n);
                }
            }
        }
        let problems = names
            .into_iter()
            .map(|problem| {
                let results: Vec<Option<ProblemResult>> =
                    runs.iter().map(|r| r.results.as_ref().and_then(|res| res.problems.iter().find(|p| p.problem == problem).cloned())).collect();
                let first = results.first().cloned().flatten();
                let differs = results.iter().any(|x| match (x, &first) {
                    (Some(a), Some(b)) => a.success != b.success || (a.progress - b.progress).abs() > 1e-9,
                    _ => true,
                });
                ProblemRow { problem, results, differs }
            })
            .collect();

        let test_sets: Vec<Vec<String>> = runs
            .iter()
            .map(|r| {
                let mut t: Vec<String> = match &r.results {
                    Some(res) => res.problems.iter().map(|p| p.problem.clone()).chain(res.not_scored.iter().map(|n| n.problem.clone())).collect(),
                    None => r.test.clone(),
                };
                t.sort();
                t
            })
            .collect();
        let problems_note = (!test_sets.windows(2).all(|w| w[0] == w[1])).then(|| {
            let parts: Vec<String> = runs.iter().zip(&test_sets).map(|(r, t)| format!("{} {}", r.letter, t.len())).collect();
            format!(
                "The runs were not tested on the same problems ({} problems); a problem a run did not test shows – and counts as a difference, and the rates are over different sets.",
                parts.join(", ")
            )
        });
        let env_note = (!runs.windows(2).all(|w| w[0].env == w[1].env)).then(|| {
            let parts: Vec<String> = runs.iter().map(|r| format!("{} {}", r.letter, r.env)).collect();
            format!("The runs are on different environments ({}); their problems are not comparable.", parts.join(", "))
        });

        let mut its: Vec<u32> = runs.iter().flat_map(|r| r.curve.iter().map(|p| p.iteration)).collect();
        its.sort_unstable();
        its.dedup();
        let iterations = its
            .into_iter()
            .map(|iteration| IterationRow { iteration, points: runs.iter().map(|r| r.curve.iter().find(|p| p.iteration == iteration).copied()).collect() })
            .collect();

        let mut phases: Vec<Phase> = runs.iter().flat_map(|r| r.results.iter().flat_map(|res| res.usage.iter().map(|u| u.phase))).collect();
        phases.sort();
        phases.dedup();
        let usage = phases.into_iter().map(|phase| UsageRow { phase, usage: runs.iter().map(|r| r.usage(phase).cloned()).collect() }).collect();

        Comparison { runs, settings, problems, problems_note, env_note, iterations, usage }
    }

    /// Problems whose outcome differs between the runs.
    pub fn differing_problems(&self) -> usize {
        self.problems.iter().filter(|p| p.differs).count()
    }

    /// The library diff of run `i` against run A, as unified-diff text.
    pub fn library_diff(&self, i: usize) -> String {
        let (a, b) = (&self.runs[0], &self.runs[i]);
        let (old, new) = (a.library_source(), b.library_source());
        TextDiff::from_lines(&old, &new).unified_diff().context_radius(3).header(&format!("A/{}", a.name()), &format!("{}/{}", b.letter, b.name())).to_string()
    }

    /// The Markdown report of `learnact compare --md`.
    pub fn markdown(&self) -> String {
        let runs = &self.runs;
        let mut out = format!("# Comparison of {} runs\n\n", runs.len());
        // `marks`: one more, unnamed column for the ≠ marks.
        let header_with = |first: &str, marks: bool| -> String {
            let mut h = format!("| {first} |");
            let mut sep = String::from("|---|");
            for r in runs {
                h.push_str(&format!(" {} |", r.letter));
                sep.push_str("---|");
            }
            if marks {
                h.push_str("  |");
                sep.push_str("---|");
            }
            format!("{h}\n{sep}\n")
        };
        let header = |first: &str| header_with(first, false);
        out.push_str(&header("run"));
        let row = |label: &str, f: &dyn Fn(&RunSummary) -> String| -> String {
            let mut line = format!("| {label} |");
            for r in runs {
                line.push_str(&format!(" {} |", md_cell(&f(r))));
            }
            line.push('\n');
            line
        };
        // A rate of results with problems not scored was not computed.
        let pct = |x: f64| if x.is_finite() { format!("{:.1}%", 100.0 * x) } else { "not scored".to_string() };
        out.push_str(&row("directory", &|r| format!("`{}`", r.dir.display())));
        out.push_str(&row("environment", &|r| r.env.clone()));
        out.push_str(&row("method", &|r| r.method.clone()));
        out.push_str(&row("agent model", &|r| r.agent_model.clone()));
        out.push_str(&row("learner model", &|r| r.learner_model.clone()));
        out.push_str(&row("status", &|r| r.status().to_string()));
        out.push_str(&row("success rate", &|r| r.results.as_ref().map(|x| pct(x.success_rate)).unwrap_or_else(|| "–".into())));
        out.push_str(&row("progress rate", &|r| r.results.as_ref().map(|x| pct(x.progress_rate)).unwrap_or_else(|| "–".into())));
        out.push_str(&row("step accuracy", &|r| r.results.as_ref().map(|x| pct(x.step_accuracy)).unwrap_or_else(|| "–".into())));
        if runs.iter().any(|r| r.results.as_ref().is_some_and(|x| x.problems.iter().any(|p| p.cost.is_some()))) {
            out.push_str(&row("plan cost (mean over solved)", &|r| r.results.as_ref().and_then(mean_solved_cost).unwrap_or_else(|| "–".into())));
        }
        for note in [&self.env_note, &self.problems_note].into_iter().flatten() {
            out.push_str(&format!("\n**Note:** {note}\n"));
        }

        out.push_str("\n## Settings that differ\n\n");
        if self.settings.is_empty() {
            out.push_str("None: the runs have the same settings.\n");
        } else {
            out.push_str(&header("setting"));
            for s in &self.settings {
                out.push_str(&format!("| {} |", s.key));
                for v in &s.values {
                    out.push_str(&format!(" {} |", v.as_deref().map(md_cell).unwrap_or_else(|| "–".into())));
                }
                out.push('\n');
            }
        }

        out.push_str("\n## Test problems\n\n");
        if self.problems.is_empty() {
            out.push_str("No run has test results yet.\n");
        } else {
            out.push_str(&format!("Success (✔/✘) and progress per problem; ≠ marks the {} problem(s) where the runs differ.\n\n", self.differing_problems()));
            out.push_str(&header_with("problem", true));
            for p in &self.problems {
                out.push_str(&format!("| {} |", p.problem));
                for (r, run) in p.results.iter().zip(&self.runs) {
                    let not_scored = run.results.as_ref().and_then(|res| res.not_scored.iter().find(|n| n.problem == p.problem));
                    let cell = match (r, not_scored) {
                        (Some(r), _) => problem_cell(r),
                        (None, Some(n)) => format!("not scored: {}", n.what),
                        (None, None) => "–".into(),
                    };
                    out.push_str(&format!(" {cell} |"));
                }
                out.push_str(if p.differs { " ≠ |\n" } else { " |\n" });
            }
        }

        out.push_str("\n## Best μ per iteration\n\n");
        if self.iterations.is_empty() {
            out.push_str("No run scored learning iterations.\n");
        } else {
            out.push_str("μ of each iteration's best candidate (training success + step accuracy in brackets).\n\n");
            out.push_str(&header("iteration"));
            for it in &self.iterations {
                out.push_str(&format!("| {} |", it.iteration));
                for p in &it.points {
                    out.push_str(&format!(
                        " {} |",
                        match p.map(|p| p.scores) {
                            Some(Some(s)) => format!("{:.3} ({:.2} + {:.2})", s.mu, s.p_succ, s.p_stepacc),
                            Some(None) => "not scored (a person's edit)".into(),
                            None => "–".into(),
                        }
                    ));
                }
                out.push('\n');
            }
            let none: Vec<String> = runs.iter().filter(|r| r.curve.is_empty()).map(|r| format!("{} ({})", r.letter, r.method)).collect();
            if !none.is_empty() {
                out.push_str(&format!("\nNo scored iterations: {} (the method scores no candidates).\n", none.join(", ")));
            }
        }

        out.push_str("\n## Model use per phase\n\n");
        if self.usage.is_empty() {
            out.push_str("No run has recorded model use yet.\n");
        } else {
            out.push_str("Model calls · prompt + completion tokens · cost in USD (~ counted here, not reported by the server).\n\n");
            out.push_str(&header("phase"));
            let mut total: Vec<PhaseUsage> = vec![PhaseUsage::default(); runs.len()];
            for u in &self.usage {
                out.push_str(&format!("| {} |", phase_label(u.phase)));
                for (i, x) in u.usage.iter().enumerate() {
                    out.push_str(&format!(" {} |", x.as_ref().map(usage_cell).unwrap_or_else(|| "–".into())));
                    if let Some(x) = x {
                        add_usage(&mut total[i], x);
                    }
                }
                out.push('\n');
            }
            out.push_str("| total |");
            for t in &total {
                out.push_str(&format!(" {} |", usage_cell(t)));
            }
            out.push('\n');
        }

        out.push_str("\n## Reviews\n\n");
        out.push_str("Proposals put to a reviewer and what was decided (edited: replaced by a person's edit; rescued: failed its code check and put into shape by a person).\n\n");
        for r in runs {
            out.push_str(&format!("- {}: {}\n", r.letter, r.reviews.sentence()));
        }

        out.push_str("\n## Final action libraries\n");
        for (i, r) in runs.iter().enumerate().skip(1) {
            out.push_str(&format!("\n### A → {}\n\n", r.letter));
            let (a, b) = (runs[0].library_source(), r.library_source());
            if a == b {
                out.push_str(if a.is_empty() { "Neither run learned actions.\n" } else { "The libraries are the same.\n" });
                continue;
            }
            for (x, lib) in [(&runs[0], &a), (r, &b)] {
                if lib.is_empty() {
                    out.push_str(&format!("{} learned no actions ({}).\n", x.letter, x.method));
                }
            }
            out.push_str(&format!("\n```diff\n{}```\n", self.library_diff(i)));
        }
        out
    }
}

/// The mean plan cost over a run's solved problems, with their number (action-cost domains).
fn mean_solved_cost(r: &Results) -> Option<String> {
    let costs: Vec<u64> = r.problems.iter().filter(|p| p.success).filter_map(|p| p.cost).collect();
    if costs.is_empty() {
        return None;
    }
    Some(format!("{:.1} ({} solved)", costs.iter().sum::<u64>() as f64 / costs.len() as f64, costs.len()))
}

fn md_cell(s: &str) -> String {
    s.replace('|', "\\|").replace('\n', " ")
}

fn problem_cell(p: &ProblemResult) -> String {
    format!("{} {:.2}", if p.success { "✔" } else { "✘" }, p.progress)
}

/// "create", "describe", …
pub fn phase_label(p: Phase) -> &'static str {
    match p {
        Phase::Create => "create",
        Phase::Describe => "describe",
        Phase::Solve => "solve",
        Phase::Learn => "learn",
        Phase::Test => "test",
    }
}

/// "12 · 3400 + 120 · $0.0123", with ~ when the figures were counted here.
pub fn usage_cell(u: &PhaseUsage) -> String {
    let m = if u.counted_calls > 0 { "~" } else { "" };
    format!("{} · {m}{} + {m}{} · {m}${:.4}", u.calls, u.prompt_tokens, u.completion_tokens, u.cost_usd)
}

pub fn add_usage(total: &mut PhaseUsage, u: &PhaseUsage) {
    total.calls += u.calls;
    total.prompt_tokens += u.prompt_tokens;
    total.completion_tokens += u.completion_tokens;
    total.cost_usd += u.cost_usd;
    total.counted_calls += u.counted_calls;
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::events::LearnedAction;

    fn summary(letter: &str, method: &str, problems: &[(&str, bool, f64)], actions: &[&str]) -> RunSummary {
        let mut settings = BTreeMap::new();
        settings.insert("env".to_string(), "gripper".to_string());
        settings.insert("method".to_string(), method.to_string());
        settings.insert("run_id".to_string(), format!("run-{letter}"));
        settings.insert("samples".to_string(), "4".to_string());
        let problems: Vec<ProblemResult> = problems
            .iter()
            .map(|(n, s, p)| ProblemResult {
                problem: n.to_string(),
                success: *s,
                progress: *p,
                steps: 5,
                valid_steps: 4,
                cost: None,
                cost_measure: None,
                repeats: 0,
            })
            .collect();
        RunSummary {
            dir: PathBuf::from(format!("runs/{method}")),
            letter: letter.into(),
            env: "gripper".into(),
            method: method.into(),
            agent_model: "scripted".into(),
            learner_model: "scripted".into(),
            settings,
            test: problems.iter().map(|p| p.problem.clone()).collect(),
            results: Some(Results {
                env: "gripper".into(),
                method: method.into(),
                model: "scripted".into(),
                success_rate: 0.5,
                progress_rate: 0.7,
                step_accuracy: 0.8,
                library: None,
                not_scored: vec![],
                usage: vec![PhaseUsage { phase: Phase::Test, calls: 10, prompt_tokens: 1000, completion_tokens: 50, ..PhaseUsage::default() }],
                problems,
                help: None,
            }),
            curve: vec![],
            library: Library {
                actions: actions
                    .iter()
                    .map(|n| LearnedAction { name: n.to_string(), source: format!("def {n}(a):\n    move(a)\n"), description: String::new(), notes: vec![] })
                    .collect(),
                ..Library::default()
            },
            failed: false,
            reviews: ReviewTally::default(),
        }
    }

    #[test]
    fn differences_are_marked_and_the_run_id_is_not_one() {
        let a = summary("A", "learnact", &[("p01", true, 1.0), ("p02", false, 0.5)], &["carry"]);
        let b = summary("B", "act", &[("p01", true, 1.0), ("p02", true, 1.0)], &[]);
        let c = Comparison::of(vec![a, b]);
        assert_eq!(c.settings.iter().map(|s| s.key.as_str()).collect::<Vec<_>>(), vec!["method"]);
        assert_eq!(c.problems.iter().map(|p| p.differs).collect::<Vec<_>>(), vec![false, true]);
        assert!(c.problems_note.is_none() && c.env_note.is_none());
        let md = c.markdown();
        assert!(md.contains("| p02 | ✘ 0.50 | ✔ 1.00 | ≠ |"), "{md}");
        assert!(md.contains("| p01 | ✔ 1.00 | ✔ 1.00 | |"), "{md}");
        assert!(md.contains("| method | learnact | act |"), "{md}");
        assert!(md.contains("-def carry(a):") && md.contains("B learned no actions (act)."), "{md}");
        assert!(md.contains("| test | 10 · 1000 + 50 · $0.0000 | 10 · 1000 + 50 · $0.0000 |"), "{md}");
    }

    #[test]
    fn different_test_sets_are_said_plainly() {
        let a = summary("A", "learnact", &[("p01", true, 1.0), ("p02", false, 0.5)], &[]);
        let b = summary("B", "act", &[("p01", true, 1.0)], &[]);
        let c = Comparison::of(vec![a, b]);
        let note = c.problems_note.clone().unwrap();
        assert!(note.contains("not tested on the same problems (A 2, B 1"), "{note}");
        assert!(c.problems[1].differs);
        assert!(c.markdown().contains("| p02 | ✘ 0.50 | – | ≠ |"));
    }

    #[test]
    fn settings_flatten_to_dotted_keys() {
        let table: toml::Table = toml::from_str("env = \"gripper\"\ntest = [\"p1\", \"p2\"]\n[agent]\nmodel = \"scripted\"\ntemperature = 0.0\n").unwrap();
        let mut out = BTreeMap::new();
        flatten("", &toml::Value::Table(table), &mut out);
        assert_eq!(out.get("agent.model").map(String::as_str), Some("scripted"));
        assert_eq!(out.get("agent.temperature").map(String::as_str), Some("0.0"));
        assert_eq!(out.get("test").map(String::as_str), Some("p1, p2"));
    }

    #[test]
    fn letters_go_past_z() {
        assert_eq!((letter(0), letter(25), letter(26)), ("A".to_string(), "Z".to_string(), "A1".to_string()));
    }
}
