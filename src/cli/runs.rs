//! `learnact runs` (the runs under a folder with their state) and `learnact export` (a run's
//! learned library as an importable Python module, plus JSON).

use std::path::{Path, PathBuf};

use anyhow::Result;

use crate::learn::settings::RunSettings;
use crate::run::events::Event;
use crate::run::store::{list_runs, python_module, read_log, write_atomic, RunDir};

use super::run_cmd::final_library;

pub fn list(root: &Path, json: bool) -> Result<()> {
    let mut rows = Vec::new();
    for path in list_runs(root) {
        let dir = RunDir { path: path.clone() };
        let settings: Option<RunSettings> = dir.read_config().ok();
        let log = read_log(&dir.events_path()).ok();
        let status = match log.as_ref().and_then(|l| l.records.last()) {
            None => "new".to_string(),
            Some(r) => match &r.event {
                Event::RunFinished { results } => format!("finished: {:.1}% success", 100.0 * results.success_rate),
                Event::RunFailed { .. } => "stopped (resumable)".into(),
                Event::BudgetReached { .. } => "stopped at its budget (resumable with a larger one)".into(),
                _ => "incomplete (resumable)".into(),
            },
        };
        let (env, method, model) = settings.map(|s| (s.env, s.method.to_string(), s.agent.model)).unwrap_or_default();
        rows.push((path, env, method, model, status));
    }
    if json {
        let v: Vec<_> = rows
            .iter()
            .map(|(p, e, m, model, s)| serde_json::json!({"dir": p.display().to_string(), "env": e, "method": m, "model": model, "status": s}))
            .collect();
        println!("{}", serde_json::to_string_pretty(&v)?);
        return Ok(());
    }
    if rows.is_empty() {
        println!("No runs under {}. Start one with `learnact train --env blockworld`.", root.display());
        return Ok(());
    }
    println!("{:<48} {:<11} {:<16} {:<14} status", "run", "env", "method", "agent model");
    for (p, e, m, model, s) in rows {
        println!("{:<48} {:<11} {:<16} {:<14} {s}", p.display(), e, m, model);
    }
    Ok(())
}

pub fn export(dir: &Path, out: Option<&PathBuf>) -> Result<()> {
    let run = RunDir::open(dir)?;
    let library = final_library(&run)?;
    let module = python_module(&library);
    match out {
        None => print!("{module}"),
        Some(path) => {
            write_atomic(path, module.as_bytes())?;
            let json_path = path.with_extension("json");
            write_atomic(&json_path, serde_json::to_string_pretty(&library)?.as_bytes())?;
            eprintln!("wrote {} and {}", path.display(), json_path.display());
        }
    }
    Ok(())
}
