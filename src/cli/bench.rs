//! `learnact bench`: methods × environments × seeds, each a full headless run in its own run
//! directory, summarised as a table like the paper's (success and progress rate per environment
//! and their average, mean ± spread over seeds).

use std::path::{Path, PathBuf};
use std::sync::Arc;

use anyhow::{bail, Context as _, Result};
use serde::{Deserialize, Serialize};

use crate::env::Dialect;
use crate::learn::given::{self, LoadedLibrary};
use crate::learn::review::AutoReviewer;
use crate::learn::session::{self, execute, problems_from, Launch, RunRequest};
use crate::learn::settings::{Ablation, Method, Preset};
use crate::run::plot::mean_sd;
use crate::run::store::{new_run_id, write_atomic, RunDir};

use super::models::{self, ModelArgs};
use super::run_cmd::{budget_reached, BudgetArgs, DataArgs};

#[derive(Debug, Clone, clap::Args)]
pub struct BenchArgs {
    /// Environments, comma-separated (not needed with --domain or --merge).
    #[arg(long, value_delimiter = ',', required_unless_present_any = ["domain", "merge"])]
    pub env: Vec<String>,
    /// Methods, comma-separated (default: all). The paper's ablations of LearnAct are methods
    /// too: learnact-no-descriptions, learnact-no-usage, learnact-sampling-only,
    /// learnact-no-updates, learnact-no-notes, learnact-no-sampling.
    #[arg(long, value_delimiter = ',')]
    pub methods: Option<Vec<String>>,
    /// A library to test with the bench's agent, as one more row: a run directory (its learned
    /// library) or a library file or folder (`learnact export`, maybe edited); repeatable. A
    /// run's library is tested on its own environment only.
    #[arg(long, value_name = "SOURCE")]
    pub library: Vec<PathBuf>,
    #[command(flatten)]
    pub models: ModelArgs,
    /// Seeds per cell.
    #[arg(long, default_value_t = 1)]
    pub seeds: u64,
    /// K: samples per creation and learning step (at least 1).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..))]
    pub samples: Option<u32>,
    #[arg(long)]
    pub iterations: Option<u32>,
    #[arg(long, value_enum, default_value_t = Preset::Improved)]
    pub preset: Preset,
    /// Environment text: clean (default) or learnact.
    #[arg(long, value_enum)]
    pub dialect: Option<Dialect>,
    #[command(flatten)]
    pub data: DataArgs,
    /// Run only share I of N (0 ≤ I < N) of the (method × environment × seed) runs, e.g. 3/8;
    /// combine the shards' folders with --merge.
    #[arg(long, value_name = "I/N", value_parser = parse_shard)]
    pub shard: Option<Shard>,
    /// Combine the run folders of a sharded bench into one table: --merge OUT DIR...
    #[arg(long, num_args = 2.., value_names = ["OUT", "DIR"], conflicts_with_all = ["shard", "env"])]
    pub merge: Option<Vec<PathBuf>>,
    /// Write the table here (Markdown with a CSV beside it, or JSON when the name ends in .json).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Where the runs go (default: runs/bench-<time>).
    #[arg(long)]
    pub runs_dir: Option<PathBuf>,
    /// A budget for each run of the bench (each method, environment and seed).
    #[command(flatten)]
    pub budget: BudgetArgs,
}

/// One share of a bench: runs whose position in the fixed order is `index` modulo `count`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    pub index: u64,
    pub count: u64,
}

fn parse_shard(text: &str) -> std::result::Result<Shard, String> {
    let (i, n) = text.split_once('/').ok_or_else(|| format!("'{text}' is not I/N (for example 0/4)"))?;
    let index: u64 = i.trim().parse().map_err(|_| format!("'{i}' in --shard {text} is not a number"))?;
    let count: u64 = n.trim().parse().map_err(|_| format!("'{n}' in --shard {text} is not a number"))?;
    if count == 0 || index >= count {
        return Err(format!("--shard {text}: I must be at least 0 and less than N (0-based, as a Kubernetes Indexed Job numbers its pods)"));
    }
    Ok(Shard { index, count })
}

/// The result of one run of a bench.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunOutcome {
    pub env: String,
    pub method: String,
    pub seed: u64,
    pub model: String,
    pub success: f64,
    pub progress: f64,
    /// The run stopped at its budget; its figures are not counted.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub budget_stopped: bool,
}

/// `bench.json` in a bench's runs folder: what the bench was asked for and what its runs gave,
/// which is all `--merge` needs.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct BenchRecord {
    pub envs: Vec<String>,
    pub methods: Vec<String>,
    pub seeds: u64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shard: Option<Shard>,
    pub runs: Vec<RunOutcome>,
}

const RECORD: &str = "bench.json";

#[derive(Debug, Clone, Serialize)]
pub struct Cell {
    pub env: String,
    pub method: String,
    pub model: String,
    pub success: Vec<f64>,
    pub progress: Vec<f64>,
    /// Runs of this cell that stopped at their budget (their figures are not in the lists).
    pub budget_stopped: u64,
}

fn fmt(v: &[f64]) -> String {
    let (m, sd) = mean_sd(v);
    if v.len() > 1 {
        format!("{:.1} ± {:.1}", 100.0 * m, 100.0 * sd)
    } else {
        format!("{:.1}", 100.0 * m)
    }
}

/// The Markdown table: one row per method, success and progress per environment, and averages.
pub fn table(cells: &[Cell], envs: &[String], methods: &[String]) -> String {
    let model = cells.first().map(|c| c.model.as_str()).unwrap_or("");
    let mut out = format!("Success rate % / progress rate % on the test problems (agent model: {model})\n\n| method |");
    for e in envs {
        out.push_str(&format!(" {e} |"));
    }
    out.push_str(" average |\n|---|");
    for _ in 0..=envs.len() {
        out.push_str("---|");
    }
    out.push('\n');
    for m in methods {
        out.push_str(&format!("| {m} |"));
        let mut avg_s = Vec::new();
        let mut avg_p = Vec::new();
        for e in envs {
            match cells.iter().find(|c| &c.env == e && &c.method == m) {
                Some(c) if c.success.is_empty() && c.budget_stopped > 0 => out.push_str(" budget † |"),
                Some(c) => {
                    let mark = if c.budget_stopped > 0 { " †" } else { "" };
                    out.push_str(&format!(" {} / {}{mark} |", fmt(&c.success), fmt(&c.progress)));
                    avg_s.push(mean_sd(&c.success).0);
                    avg_p.push(mean_sd(&c.progress).0);
                }
                None => out.push_str(" – |"),
            }
        }
        out.push_str(&format!(" {:.1} / {:.1} |\n", 100.0 * mean_sd(&avg_s).0, 100.0 * mean_sd(&avg_p).0));
    }
    let stopped: u64 = cells.iter().map(|c| c.budget_stopped).sum();
    if stopped > 0 {
        out.push_str(&format!(
            "\n† {stopped} run(s) stopped at their budget; a cell marked so shows only the runs that finished (resume the others with a larger budget).\n"
        ));
    }
    out
}

/// The table as CSV: one row per method and environment, means and spreads in percent.
pub fn csv(cells: &[Cell], envs: &[String], methods: &[String]) -> String {
    let mut out = String::from("method,env,model,runs,success_mean,success_sd,progress_mean,progress_sd\n");
    let quote = |s: &str| if s.contains([',', '"', '\n']) { format!("\"{}\"", s.replace('"', "\"\"")) } else { s.to_string() };
    for m in methods {
        for e in envs {
            if let Some(c) = cells.iter().find(|c| &c.env == e && &c.method == m) {
                let (sm, ss) = mean_sd(&c.success);
                let (pm, ps) = mean_sd(&c.progress);
                out.push_str(&format!(
                    "{},{},{},{},{:.1},{:.1},{:.1},{:.1}\n",
                    quote(m),
                    quote(e),
                    quote(&c.model),
                    c.success.len(),
                    100.0 * sm,
                    100.0 * ss,
                    100.0 * pm,
                    100.0 * ps
                ));
            }
        }
    }
    out
}

/// The cells of a table from run outcomes, seeds in order.
fn cells_from(runs: &[RunOutcome], envs: &[String], methods: &[String]) -> Vec<Cell> {
    let mut cells = Vec::new();
    for e in envs {
        for m in methods {
            let mut mine: Vec<&RunOutcome> = runs.iter().filter(|r| &r.env == e && &r.method == m).collect();
            if mine.is_empty() {
                continue;
            }
            mine.sort_by_key(|r| r.seed);
            let finished: Vec<&&RunOutcome> = mine.iter().filter(|r| !r.budget_stopped).collect();
            cells.push(Cell {
                env: e.clone(),
                method: m.clone(),
                model: finished.first().map(|r| r.model.clone()).unwrap_or_default(),
                success: finished.iter().map(|r| r.success).collect(),
                progress: finished.iter().map(|r| r.progress).collect(),
                budget_stopped: mine.iter().filter(|r| r.budget_stopped).count() as u64,
            });
        }
    }
    cells
}

/// One row of a bench: a method, one of LearnAct's ablations, or a given library.
struct Row {
    name: String,
    method: Method,
    ablation: Option<Ablation>,
    library: Option<LoadedLibrary>,
}

fn parse_row(name: &str) -> Result<Row> {
    let name = name.trim();
    if let Some(method) = Method::parse(name) {
        return Ok(Row { name: name.into(), method, ablation: None, library: None });
    }
    if let Some(ablation) = name.strip_prefix("learnact-").and_then(Ablation::parse) {
        return Ok(Row { name: name.into(), method: Method::Learnact, ablation: Some(ablation), library: None });
    }
    let ablations: Vec<String> = Ablation::ALL.iter().map(|a| format!("learnact-{a}")).collect();
    bail!("unknown method '{name}'; methods: {}; LearnAct's ablations: {}", Method::ALL.map(|m| m.name()).join(", "), ablations.join(", "))
}

/// The row of a given library: named after the run it comes from or its file, and tested
/// with the method that learned it (Voyager's retrieval, for one).
fn library_row(path: &Path) -> Result<Row> {
    let loaded = given::load(path).map_err(anyhow::Error::msg)?;
    let label = match &loaded.run {
        Some(run) => run.run_id.clone(),
        None => path.file_stem().map(|s| s.to_string_lossy().to_string()).unwrap_or_else(|| path.display().to_string()),
    };
    let method = loaded.run.as_ref().map(|r| r.method).unwrap_or(Method::Learnact);
    Ok(Row { name: format!("library {label}"), method, ablation: None, library: Some(loaded) })
}

/// Prints the table and writes it to `out` (Markdown with CSV beside it, or JSON) and into the
/// runs folder.
fn publish(cells: &[Cell], envs: &[String], methods: &[String], out: Option<&Path>, folder: Option<&Path>) -> Result<()> {
    let text = table(cells, envs, methods);
    // The files are written even when the reader of stdout went away.
    let printed = super::output::line(&text);
    let csv = csv(cells, envs, methods);
    // The cells as JSON too, for `learnact plot` and other tools.
    let json = serde_json::to_vec_pretty(cells)?;
    if let Some(folder) = folder {
        write_atomic(&folder.join("table.md"), text.as_bytes())?;
        write_atomic(&folder.join("table.csv"), csv.as_bytes())?;
        write_atomic(&folder.join("table.json"), &json)?;
    }
    if let Some(out) = out {
        if out.extension().is_some_and(|e| e == "json") {
            write_atomic(out, &json)?;
        } else {
            write_atomic(out, text.as_bytes())?;
            write_atomic(&out.with_extension("csv"), csv.as_bytes())?;
            write_atomic(&out.with_extension("json"), &json)?;
        }
    }
    Ok(printed?)
}

pub fn run(args: &BenchArgs) -> Result<()> {
    if let Some(paths) = &args.merge {
        return merge(&paths[0], &paths[1..]);
    }
    let mut rows: Vec<Row> = match &args.methods {
        // Only libraries: no method rows unless asked for.
        None if !args.library.is_empty() => Vec::new(),
        None => Method::ALL.iter().map(|m| parse_row(m.name())).collect::<Result<_>>()?,
        Some(names) => names.iter().map(|n| parse_row(n)).collect::<Result<_>>()?,
    };
    for path in &args.library {
        rows.push(library_row(path)?);
    }
    let methods: Vec<String> = rows.iter().map(|r| r.name.clone()).collect();
    if args.seeds == 0 {
        bail!("--seeds must be at least 1");
    }
    // With --domain the one column is the domain, named as the PDDL names it.
    let envs: Vec<String> = match &args.data.domain {
        Some(_) => vec![problems_from("", &args.data.source())?.env],
        None => args.env.clone(),
    };
    if args.data.problems.is_some() && envs.len() != 1 {
        bail!("--problems DIR goes with one environment; run one bench per folder and merge them, or list one --env");
    }
    let file = models::load_config(&args.models)?;
    let root = args.runs_dir.clone().unwrap_or_else(|| PathBuf::from("runs").join(new_run_id("bench", "all")));
    std::fs::create_dir_all(&root).with_context(|| format!("cannot create {}", root.display()))?;
    let rt = session::runtime()?;
    let mut outcomes: Vec<RunOutcome> = Vec::new();
    let mut position = 0u64;
    for env in &envs {
        for row in &rows {
            // A run's library belongs to its environment.
            if row.library.as_ref().and_then(|l| l.run.as_ref()).is_some_and(|r| &r.env != env) {
                continue;
            }
            let method = row.method;
            for seed in 0..args.seeds {
                let mine = args.shard.is_none_or(|s| position % s.count == s.index);
                position += 1;
                if !mine {
                    continue;
                }
                let slug: String = row.name.chars().map(|c| if c.is_alphanumeric() || c == '-' { c } else { '-' }).collect();
                let path = root.join(format!("{}-{slug}-s{seed}", env.replace('/', "-")));
                let (agent, learner) = models::choices(&args.models, &file)?;
                let request = RunRequest {
                    samples: args.samples,
                    iterations: args.iterations,
                    seed,
                    preset: args.preset,
                    dialect: args.dialect,
                    source: args.data.source(),
                    budget: args.budget.budget(),
                    ablation: row.ablation,
                    usage_example: args.models.usage_example,
                    ..RunRequest::new(env.clone(), method, agent, learner)
                };
                let mut settings = session::settings(&request, &file, &path)?;
                // A shard that is run again (a retried pod) picks up its finished runs.
                let dir = if path.join("events.jsonl").exists() { RunDir::open(&path)? } else { RunDir::create(&path)? };
                if let Some(loaded) = &row.library {
                    settings.given_library = Some(given::store(&dir, loaded).map_err(anyhow::Error::msg)?);
                }
                let launch = Launch { settings, dir, file: file.clone(), reviewer: Arc::new(AutoReviewer), replay: false, watchers: vec![] };
                let results = match rt.block_on(execute(launch)) {
                    Ok(r) => r,
                    Err(e) if budget_reached(&e) => {
                        eprintln!("{env} {} seed {seed}: stopped: {e}", row.name);
                        outcomes.push(RunOutcome {
                            env: env.clone(),
                            method: row.name.clone(),
                            seed,
                            model: String::new(),
                            success: 0.0,
                            progress: 0.0,
                            budget_stopped: true,
                        });
                        continue;
                    }
                    Err(e) => return Err(e.context(format!("the run in {} stopped", path.display()))),
                };
                eprintln!("{env} {} seed {seed}: success {:.1}%, progress {:.1}%", row.name, 100.0 * results.success_rate, 100.0 * results.progress_rate);
                outcomes.push(RunOutcome {
                    env: env.clone(),
                    method: row.name.clone(),
                    seed,
                    model: results.model.clone(),
                    success: results.success_rate,
                    progress: results.progress_rate,
                    budget_stopped: false,
                });
            }
        }
    }
    let record = BenchRecord { envs: envs.clone(), methods: methods.clone(), seeds: args.seeds, shard: args.shard, runs: outcomes };
    write_atomic(&root.join(RECORD), &serde_json::to_vec_pretty(&record)?)?;
    if let Some(s) = args.shard {
        eprintln!(
            "shard {}/{}: {} of {position} runs; combine the shards with `learnact bench --merge OUT {} ...`",
            s.index,
            s.count,
            record.runs.len(),
            root.display()
        );
    }
    let cells = cells_from(&record.runs, &envs, &methods);
    publish(&cells, &envs, &methods, args.out.as_deref(), Some(&root))
}

/// `bench --merge OUT DIR...`: the runs folders of a bench's shards (or of benches over other
/// environments with the same methods and seeds) into the table one bench would print.
pub fn merge(out: &Path, dirs: &[PathBuf]) -> Result<()> {
    let mut records: Vec<(PathBuf, BenchRecord)> = Vec::new();
    for dir in dirs {
        let path = dir.join(RECORD);
        let text = std::fs::read_to_string(&path).with_context(|| format!("{} holds no {RECORD}; is it a bench's runs folder (--runs-dir)?", dir.display()))?;
        let record: BenchRecord = serde_json::from_str(&text).with_context(|| format!("malformed {}", path.display()))?;
        if let Some((first_dir, first)) = records.first() {
            if (&first.methods, first.seeds) != (&record.methods, record.seeds) {
                bail!("{} is a bench of other methods or seeds than {}", dir.display(), first_dir.display());
            }
        }
        records.push((dir.clone(), record));
    }
    let Some((_, first)) = records.first() else { bail!("--merge needs OUT and at least one DIR") };
    let methods = first.methods.clone();
    // Shards of one bench share its environments; each bench must be complete.
    let mut envs: Vec<String> = Vec::new();
    let mut runs: Vec<RunOutcome> = Vec::new();
    let mut groups: Vec<(&Vec<String>, Option<u64>, Vec<u64>)> = Vec::new();
    for (dir, record) in &records {
        let count = record.shard.map(|s| s.count);
        match groups.iter_mut().find(|g| g.0 == &record.envs) {
            Some(g) if g.1 != count => bail!("{} was split into another number of shards than the other folders of its bench", dir.display()),
            Some(g) => {
                if let Some(s) = record.shard {
                    if g.2.contains(&s.index) {
                        bail!("shard {}/{} is given twice ({})", s.index, s.count, dir.display());
                    }
                    g.2.push(s.index);
                } else {
                    bail!("{} holds a whole bench of the same environments as another folder", dir.display());
                }
            }
            None => groups.push((&record.envs, count, record.shard.map(|s| vec![s.index]).unwrap_or_default())),
        }
        for e in &record.envs {
            if !envs.contains(e) {
                envs.push(e.clone());
            }
        }
        for r in &record.runs {
            if runs.iter().any(|x| (&x.env, &x.method, x.seed) == (&r.env, &r.method, r.seed)) {
                bail!("the run {} {} seed {} is in more than one of the folders", r.env, r.method, r.seed);
            }
            runs.push(r.clone());
        }
    }
    for (_, count, seen) in &groups {
        if let Some(n) = count {
            let missing: Vec<String> = (0..*n).filter(|i| !seen.contains(i)).map(|i| format!("{i}/{n}")).collect();
            if !missing.is_empty() {
                bail!("shards {} are missing; give every shard's folder", missing.join(", "));
            }
        }
    }
    let cells = cells_from(&runs, &envs, &methods);
    publish(&cells, &envs, &methods, Some(out), None)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn record(dir: &Path, envs: &[&str], shard: Option<(u64, u64)>, runs: &[(&str, u64, f64)]) {
        std::fs::create_dir_all(dir).unwrap();
        let record = BenchRecord {
            envs: envs.iter().map(|e| e.to_string()).collect(),
            methods: vec!["act".into()],
            seeds: 2,
            shard: shard.map(|(index, count)| Shard { index, count }),
            runs: runs
                .iter()
                .map(|&(env, seed, success)| RunOutcome {
                    env: env.into(),
                    method: "act".into(),
                    seed,
                    model: "m".into(),
                    success,
                    progress: 1.0,
                    budget_stopped: false,
                })
                .collect(),
        };
        std::fs::write(dir.join(RECORD), serde_json::to_vec(&record).unwrap()).unwrap();
    }

    #[test]
    fn merging_joins_shards_and_benches_of_other_environments() {
        let root = std::env::temp_dir().join(format!("learnact-merge-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        record(&root.join("a0"), &["gripper"], Some((0, 2)), &[("gripper", 0, 1.0)]);
        record(&root.join("a1"), &["gripper"], Some((1, 2)), &[("gripper", 1, 0.0)]);
        record(&root.join("b"), &["barman"], None, &[("barman", 0, 0.5), ("barman", 1, 0.5)]);
        let out = root.join("t.md");
        merge(&out, &[root.join("a0"), root.join("a1"), root.join("b")]).unwrap();
        let t = std::fs::read_to_string(&out).unwrap();
        assert!(t.contains("| method | gripper | barman | average |"), "{t}");
        assert!(t.contains("| act | 50.0 ± 70.7 / 100.0 ± 0.0 | 50.0 ± 0.0 / 100.0 ± 0.0 | 50.0 / 100.0 |"), "{t}");
        let e = merge(&out, &[root.join("a0"), root.join("b")]).unwrap_err().to_string();
        assert!(e.contains("shards 1/2 are missing"), "{e}");
        let e = merge(&out, &[root.join("b"), root.join("b")]).unwrap_err().to_string();
        assert!(e.contains("whole bench of the same environments"), "{e}");
        assert!(parse_shard("2/2").is_err() && parse_shard("x").is_err());
        assert_eq!(parse_shard("1/4"), Ok(Shard { index: 1, count: 4 }));
    }

    #[test]
    fn tables_show_mean_and_spread() {
        let cells = vec![Cell {
            env: "gripper".into(),
            method: "act".into(),
            model: "scripted".into(),
            success: vec![0.5, 1.0],
            progress: vec![1.0, 1.0],
            budget_stopped: 0,
        }];
        let t = table(&cells, &["gripper".into()], &["act".into(), "learnact".into()]);
        assert!(t.contains("| act | 75.0 ± 35.4 / 100.0 ± 0.0 | 75.0 / 100.0 |"), "{t}");
        assert!(t.contains("| learnact | – |"), "{t}");
        assert!(t.contains("agent model: scripted"));
        assert!(!t.contains('†'));
    }

    #[test]
    fn cells_that_hit_their_budget_are_marked() {
        let cells = vec![
            Cell { env: "gripper".into(), method: "act".into(), model: "scripted".into(), success: vec![1.0], progress: vec![1.0], budget_stopped: 1 },
            Cell { env: "gripper".into(), method: "learnact".into(), model: "scripted".into(), success: vec![], progress: vec![], budget_stopped: 2 },
        ];
        let t = table(&cells, &["gripper".into()], &["act".into(), "learnact".into()]);
        assert!(t.contains("| act | 100.0 / 100.0 † |"), "{t}");
        assert!(t.contains("| learnact | budget † |"), "{t}");
        assert!(t.contains("† 3 run(s) stopped at their budget"), "{t}");
    }
}
