//! The bench's table as Markdown, CSV and JSON, printed and written where asked.

use std::path::{Path, PathBuf};

use anyhow::Result;
use serde::Serialize;

use crate::run::plot::mean_sd;
use crate::run::store::write_atomic;

use super::record::RunOutcome;

#[derive(Debug, Clone, Serialize)]
pub struct Cell {
    pub env: String,
    pub method: String,
    pub model: String,
    pub success: Vec<f64>,
    pub progress: Vec<f64>,
    /// Runs of this cell that stopped at their budget (their figures are not in the lists).
    pub budget_stopped: u64,
    /// Runs of this cell that asked for the action grammar and sent plain requests.
    #[serde(skip_serializing_if = "is_zero")]
    pub grammar_plain: u64,
}

fn is_zero(n: &u64) -> bool {
    *n == 0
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
                    let mark = format!("{}{}", if c.budget_stopped > 0 { " †" } else { "" }, if c.grammar_plain > 0 { " ‡" } else { "" });
                    out.push_str(&format!(" {} / {}{mark} |", fmt(&c.success), fmt(&c.progress)));
                    avg_s.push(mean_sd(&c.success).0);
                    avg_p.push(mean_sd(&c.progress).0);
                }
                None => out.push_str(" – |"),
            }
        }
        if avg_s.is_empty() {
            // Not run here (another shard's runs, or only budget-stopped ones): no figure.
            out.push_str(" – |\n");
        } else {
            out.push_str(&format!(" {:.1} / {:.1} |\n", 100.0 * mean_sd(&avg_s).0, 100.0 * mean_sd(&avg_p).0));
        }
    }
    let plain: u64 = cells.iter().map(|c| c.grammar_plain).sum();
    if plain > 0 {
        out.push_str(&format!(
            "\n‡ {plain} run(s) asked for the action grammar, but the agent's server refused or ignored it: they sent plain requests (their results.md says why).\n"
        ));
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
pub(super) fn cells_from(runs: &[RunOutcome], envs: &[String], methods: &[String]) -> Vec<Cell> {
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
                grammar_plain: finished.iter().filter(|r| r.grammar_plain).count() as u64,
            });
        }
    }
    cells
}

/// Where `--out OUT` puts the table's `ext` form: OUT with its extension replaced, as
/// `table.md` gets `table.csv` and `table.json` beside it.
pub fn beside(out: &Path, ext: &str) -> PathBuf {
    out.with_extension(ext)
}

/// Prints the table (and `note` below it) and writes it to `out` (Markdown with CSV and JSON
/// beside it, or only JSON or CSV when `out` ends so) and into the runs folder.
pub(super) fn publish(cells: &[Cell], envs: &[String], methods: &[String], note: Option<&str>, out: Option<&Path>, folder: Option<&Path>) -> Result<()> {
    let mut text = table(cells, envs, methods);
    if let Some(note) = note {
        text.push('\n');
        text.push_str(note);
    }
    // The files are written even when the reader of stdout went away.
    let printed = crate::cli::output::line(&text);
    let csv = csv(cells, envs, methods);
    // The cells as JSON too, for `learnact plot` and other tools.
    let json = serde_json::to_vec_pretty(cells)?;
    if let Some(folder) = folder {
        write_atomic(&folder.join("table.md"), text.as_bytes())?;
        write_atomic(&folder.join("table.csv"), csv.as_bytes())?;
        write_atomic(&folder.join("table.json"), &json)?;
    }
    if let Some(out) = out {
        match out.extension().and_then(|e| e.to_str()) {
            Some("json") => write_atomic(out, &json)?,
            Some("csv") => write_atomic(out, csv.as_bytes())?,
            _ => {
                write_atomic(out, text.as_bytes())?;
                write_atomic(&beside(out, "csv"), csv.as_bytes())?;
                write_atomic(&beside(out, "json"), &json)?;
            }
        }
    }
    Ok(printed?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::bench::shard::{shard_note, Shard};

    #[test]
    fn tables_show_mean_and_spread() {
        let cells = vec![Cell {
            env: "gripper".into(),
            method: "act".into(),
            model: "scripted".into(),
            success: vec![0.5, 1.0],
            progress: vec![1.0, 1.0],
            budget_stopped: 0,
            grammar_plain: 0,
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
            Cell {
                env: "gripper".into(),
                method: "act".into(),
                model: "scripted".into(),
                success: vec![1.0],
                progress: vec![1.0],
                budget_stopped: 1,
                grammar_plain: 0,
            },
            Cell {
                env: "gripper".into(),
                method: "learnact".into(),
                model: "scripted".into(),
                success: vec![],
                progress: vec![],
                budget_stopped: 2,
                grammar_plain: 0,
            },
        ];
        let t = table(&cells, &["gripper".into()], &["act".into(), "learnact".into()]);
        assert!(t.contains("| act | 100.0 / 100.0 † |"), "{t}");
        assert!(t.contains("| learnact | budget † |"), "{t}");
        assert!(t.contains("† 3 run(s) stopped at their budget"), "{t}");
    }

    #[test]
    fn a_method_with_no_runs_shows_no_figure_and_a_shard_says_it_is_one() {
        let cells = vec![Cell {
            env: "gripper".into(),
            method: "act".into(),
            model: "scripted".into(),
            success: vec![1.0],
            progress: vec![1.0],
            budget_stopped: 0,
            grammar_plain: 0,
        }];
        let envs = ["blockworld".to_string(), "gripper".to_string()];
        let t = table(&cells, &envs, &["act".into(), "learnact".into()]);
        assert!(t.contains("| learnact | – | – | – |\n"), "{t}");
        assert!(t.contains("| act | – | 100.0 / 100.0 | 100.0 / 100.0 |\n"), "{t}");
        let note = shard_note(Shard { index: 2, count: 4 }, 1, 4);
        assert!(note.starts_with("Shard 2/4 of the bench: 1 of its 4 runs."), "{note}");
    }

    fn temp(name: &str) -> PathBuf {
        let root = std::env::temp_dir().join(format!("learnact-bench-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        root
    }

    #[test]
    fn out_names_its_csv_and_json_by_replacing_the_extension() {
        let root = temp("out");
        std::fs::create_dir_all(&root).unwrap();
        let cells = vec![Cell {
            env: "gripper".into(),
            method: "act".into(),
            model: "m".into(),
            success: vec![1.0],
            progress: vec![1.0],
            budget_stopped: 0,
            grammar_plain: 0,
        }];
        let (envs, methods) = (["gripper".to_string()], ["act".to_string()]);
        publish(&cells, &envs, &methods, None, Some(&root.join("plain.md")), None).unwrap();
        assert!(std::fs::read_to_string(root.join("plain.md")).unwrap().starts_with("Success rate"));
        assert!(std::fs::read_to_string(root.join("plain.csv")).unwrap().starts_with("method,env,"));
        assert!(std::fs::read_to_string(root.join("plain.json")).unwrap().starts_with('['));
        // A CSV name gets the CSV, not the Markdown table under a .csv name.
        publish(&cells, &envs, &methods, None, Some(&root.join("only.csv")), None).unwrap();
        assert!(std::fs::read_to_string(root.join("only.csv")).unwrap().starts_with("method,env,"));
        assert!(!root.join("only.json").exists() && !root.join("only.md").exists());
    }
}
