//! `learnact runs` (the runs under a folder with their state: live, waiting for a review,
//! finished or resumable) and `learnact export` (a run's learned library as an importable
//! Python module, plus JSON).

use std::path::{Path, PathBuf};

use anyhow::Result;

use crate::learn::settings::RunSettings;
use crate::run::events::{Event, EventRecord};
use crate::run::liveness;
use crate::run::store::{list_runs, now_ms, python_module, read_log, write_atomic, RunDir};

use super::output;

/// Reviews of a run that wait for a decision: how many, since when, and whether one of them
/// timed out and was paused.
#[derive(Debug, Default, PartialEq)]
pub(super) struct Waiting {
    pub count: usize,
    since_ms: Option<u64>,
    paused: bool,
}

fn waiting_reviews(records: &[EventRecord]) -> Waiting {
    let mut open: Vec<(u64, u64)> = Vec::new();
    let mut paused = std::collections::HashSet::new();
    for r in records {
        match &r.event {
            Event::ReviewRequested { review, .. } if !open.iter().any(|(id, _)| id == review) => open.push((*review, r.time_ms)),
            Event::ReviewDecided { review, .. } => open.retain(|(id, _)| id != review),
            Event::ReviewTimedOut { review, outcome, .. } if outcome == "paused" => {
                paused.insert(*review);
            }
            _ => {}
        }
    }
    Waiting { count: open.len(), since_ms: open.iter().map(|(_, t)| *t).min(), paused: open.iter().any(|(id, _)| paused.contains(id)) }
}

fn ago(since_ms: u64) -> String {
    let secs = now_ms().saturating_sub(since_ms) / 1000;
    match secs {
        0..=119 => format!("{secs} s"),
        120..=7199 => format!("{} min", secs / 60),
        _ => format!("{} h", secs / 3600),
    }
}

/// One sentence on where a run stands.
pub(super) fn status_of(live: bool, records: &[EventRecord]) -> (String, Waiting) {
    let waiting = waiting_reviews(records);
    let reviews = |w: &Waiting| {
        let n = if w.count == 1 { "1 review".to_string() } else { format!("{} reviews", w.count) };
        let since = w.since_ms.map(|t| format!(" for {}", ago(t))).unwrap_or_default();
        format!("{n}{since}")
    };
    let finished = records.iter().rev().find_map(|r| match &r.event {
        Event::RunFinished { results } => Some(results.success_rate),
        _ => None,
    });
    let status = match (live, finished) {
        (_, Some(rate)) => format!("finished: {:.1}% success", 100.0 * rate),
        (true, None) if waiting.paused => format!("live, paused: waiting for {} (timed out, still asking)", reviews(&waiting)),
        (true, None) if waiting.count > 0 => format!("live, waiting for {}", reviews(&waiting)),
        (true, None) => "live".into(),
        (false, None) if records.is_empty() => "new".into(),
        (false, None) if waiting.count > 0 => format!("stopped while waiting for {} (resumable; resume asks again)", reviews(&waiting)),
        (false, None) if matches!(records.last().map(|r| &r.event), Some(Event::BudgetReached { .. })) => {
            "stopped at its budget (resumable with a larger one)".into()
        }
        (false, None) if matches!(records.last().map(|r| &r.event), Some(Event::RunFailed { .. })) => "stopped (resumable)".into(),
        (false, None) => "incomplete (resumable)".into(),
    };
    (status, waiting)
}

pub fn list(root: &Path, json: bool) -> Result<()> {
    let mut rows = Vec::new();
    for path in list_runs(root) {
        let dir = RunDir { path: path.clone() };
        let settings: Option<RunSettings> = dir.read_config().ok();
        let records = read_log(&dir.events_path()).map(|l| l.records).unwrap_or_default();
        let live = liveness::is_live(&path);
        let (status, waiting) = status_of(live, &records);
        let (env, method, model) = settings.map(|s| (s.env, s.method.to_string(), s.agent.model)).unwrap_or_default();
        rows.push((path, env, method, model, status, live, waiting));
    }
    if json {
        let v: Vec<_> = rows
            .iter()
            .map(|(p, e, m, model, s, live, w)| {
                serde_json::json!({"dir": p.display().to_string(), "env": e, "method": m, "model": model, "status": s,
                    "live": live, "waiting_reviews": w.count, "waiting_since_ms": w.since_ms, "paused": w.paused})
            })
            .collect();
        output::line(serde_json::to_string_pretty(&v)?)?;
        return Ok(());
    }
    if rows.is_empty() {
        output::line(format_args!("No runs under {}. Start one with `learnact train --env blockworld`.", root.display()))?;
        return Ok(());
    }
    output::line(format_args!("{:<48} {:<11} {:<16} {:<14} status", "run", "env", "method", "agent model"))?;
    for (p, e, m, model, s, ..) in rows {
        output::line(format_args!("{:<48} {:<11} {:<16} {:<14} {s}", p.display(), e, m, model))?;
    }
    Ok(())
}

pub fn export(dir: &Path, out: Option<&PathBuf>) -> Result<()> {
    let run = RunDir::open(dir)?;
    let library = run.final_library()?;
    let module = python_module(&library);
    match out {
        None => output::text(&module)?,
        Some(path) => {
            write_atomic(path, module.as_bytes())?;
            let json_path = path.with_extension("json");
            write_atomic(&json_path, serde_json::to_string_pretty(&library)?.as_bytes())?;
            super::output::note(format_args!("wrote {} and {}", path.display(), json_path.display()));
        }
    }
    Ok(())
}
