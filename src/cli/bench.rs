//! `learnact bench`: methods × environments × seeds, each a full headless run in its own run
//! directory, summarised as a table like the paper's (success and progress rate per environment
//! and their average, mean ± spread over seeds).

use std::path::PathBuf;
use std::sync::Arc;

use anyhow::{bail, Result};
use serde::Serialize;

use crate::learn::review::{AutoReviewer, ReviewMode};
use crate::learn::settings::{Method, Preset};
use crate::run::store::{new_run_id, write_atomic, RunDir};

use super::models::{self, ModelArgs};
use super::run_cmd::{budget_reached, execute, settings_from, BudgetArgs, Launch, TrainArgs};

#[derive(Debug, Clone, clap::Args)]
pub struct BenchArgs {
    /// Environments, comma-separated.
    #[arg(long, value_delimiter = ',', required = true)]
    pub env: Vec<String>,
    /// Methods, comma-separated (default: all).
    #[arg(long, value_delimiter = ',')]
    pub methods: Option<Vec<String>>,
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
    /// Write the table here (Markdown, or JSON when the name ends in .json).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Where the runs go (default: runs/bench-<time>).
    #[arg(long)]
    pub runs_dir: Option<PathBuf>,
    /// A budget for each run of the bench (each method, environment and seed).
    #[command(flatten)]
    pub budget: BudgetArgs,
}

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

fn mean_sd(v: &[f64]) -> (f64, f64) {
    if v.is_empty() {
        return (0.0, 0.0);
    }
    let m = v.iter().sum::<f64>() / v.len() as f64;
    let var = if v.len() > 1 { v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() - 1) as f64 } else { 0.0 };
    (m, var.sqrt())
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
pub fn table(cells: &[Cell], envs: &[String], methods: &[Method]) -> String {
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
        out.push_str(&format!("| {} |", m.name()));
        let mut avg_s = Vec::new();
        let mut avg_p = Vec::new();
        for e in envs {
            match cells.iter().find(|c| &c.env == e && c.method == m.name()) {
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
        out.push_str(&format!("\n† {stopped} run(s) stopped at their budget; a cell marked so shows only the runs that finished (resume the others with a larger budget).\n"));
    }
    out
}

pub fn run(args: &BenchArgs) -> Result<()> {
    let methods: Vec<Method> = match &args.methods {
        None => Method::ALL.to_vec(),
        Some(names) => names
            .iter()
            .map(|n| Method::parse(n).ok_or_else(|| anyhow::anyhow!("unknown method '{n}'; methods: {}", Method::ALL.map(|m| m.name()).join(", "))))
            .collect::<Result<_>>()?,
    };
    if args.seeds == 0 {
        bail!("--seeds must be at least 1");
    }
    let file = models::load_config(&args.models)?;
    let root = args.runs_dir.clone().unwrap_or_else(|| PathBuf::from("runs").join(new_run_id("bench", "all")));
    let rt = tokio::runtime::Builder::new_multi_thread().enable_all().build()?;
    let mut cells: Vec<Cell> = Vec::new();
    for env in &args.env {
        for &method in &methods {
            let mut cell = Cell { env: env.clone(), method: method.name().into(), model: String::new(), success: vec![], progress: vec![], budget_stopped: 0 };
            for seed in 0..args.seeds {
                let path = root.join(format!("{env}-{}-s{seed}", method.name().replace('+', "-")));
                let train = TrainArgs {
                    env: env.clone(),
                    method,
                    models: args.models.clone(),
                    review: ReviewMode::Auto,
                    samples: args.samples,
                    iterations: args.iterations,
                    seed,
                    run_dir: Some(path.clone()),
                    preset: args.preset,
                    dialect: None,
                    train: None,
                    test: None,
                    max_steps: None,
                    headless: true,
                    json: false,
                    scripted_latency_ms: 0,
                    budget: args.budget.clone(),
                    ui: Default::default(),
                };
                let settings = settings_from(&train, &file, &path)?;
                let dir = RunDir::create(&path)?;
                let launch = Launch { settings, dir, file: file.clone(), reviewer: Arc::new(AutoReviewer), replay: false, watchers: vec![] };
                let results = match rt.block_on(execute(launch)) {
                    Ok(r) => r,
                    Err(e) if budget_reached(&e) => {
                        eprintln!("{env} {} seed {seed}: stopped: {e}", method.name());
                        cell.budget_stopped += 1;
                        continue;
                    }
                    Err(e) => return Err(e.context(format!("the run in {} stopped", path.display()))),
                };
                eprintln!(
                    "{env} {} seed {seed}: success {:.1}%, progress {:.1}%",
                    method.name(),
                    100.0 * results.success_rate,
                    100.0 * results.progress_rate
                );
                cell.model = results.model.clone();
                cell.success.push(results.success_rate);
                cell.progress.push(results.progress_rate);
            }
            cells.push(cell);
        }
    }
    let text = table(&cells, &args.env, &methods);
    println!("{text}");
    if let Some(out) = &args.out {
        let bytes = if out.extension().is_some_and(|e| e == "json") { serde_json::to_vec_pretty(&cells)? } else { text.into_bytes() };
        write_atomic(out, &bytes)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_show_mean_and_spread() {
        let cells = vec![Cell { env: "gripper".into(), method: "act".into(), model: "scripted".into(), success: vec![0.5, 1.0], progress: vec![1.0, 1.0], budget_stopped: 0 }];
        let t = table(&cells, &["gripper".into()], &[Method::Act, Method::Learnact]);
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
        let t = table(&cells, &["gripper".into()], &[Method::Act, Method::Learnact]);
        assert!(t.contains("| act | 100.0 / 100.0 † |"), "{t}");
        assert!(t.contains("| learnact | budget † |"), "{t}");
        assert!(t.contains("† 3 run(s) stopped at their budget"), "{t}");
    }
}
