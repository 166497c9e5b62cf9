//! `learnact play`: one episode driven by hand at a prompt (with history), or by one action per
//! line on stdin with JSON lines out, which is how scripts and the fidelity tests drive it.

use std::io::{BufRead, IsTerminal, Write};

use serde::Serialize;

use anyhow::Context;

use crate::env::{catalog, Dialect};
use crate::python::runtime::{ActionRuntime, RuntimeConfig, SubStep};

use super::choices::DialectChoice;

/// Options that pick an environment and a problem.
#[derive(Debug, Clone, clap::Args)]
pub struct EnvArgs {
    /// Built-in environment name (see `learnact envs`).
    #[arg(long)]
    pub env: Option<String>,
    /// Problem: a name such as p04, a 1-based number, or a path to a PDDL problem file.
    #[arg(long)]
    pub problem: Option<String>,
    /// A PDDL domain file to use instead of the environment's own.
    #[arg(long)]
    pub domain: Option<String>,
    /// Text dialect: clean (default) or learnact (byte-identical to the original experiments);
    /// for --env alfworld also alfworld-0.3.5 (the default there) or alfworld-0.4.2, and
    /// learnact = the LearnAct harness on top of 0.3.5.
    #[arg(long, value_enum, default_value_t = DialectChoice::Clean)]
    pub dialect: DialectChoice,
}

impl EnvArgs {
    pub fn selection(&self) -> crate::env::catalog::Selection {
        crate::env::catalog::Selection {
            env: self.env.clone(),
            domain: self.domain.clone(),
            problem: self.problem.clone(),
            dialect: if self.dialect == DialectChoice::Learnact { Dialect::Learnact } else { Dialect::Clean },
            grammar: match self.dialect {
                DialectChoice::Alfworld035 => Some(crate::env::alfworld::Grammar::V035),
                DialectChoice::Alfworld042 => Some(crate::env::alfworld::Grammar::V042),
                DialectChoice::Clean | DialectChoice::Learnact => None,
            },
        }
    }
}

#[derive(Debug, clap::Args)]
pub struct PlayArgs {
    #[command(flatten)]
    pub env: EnvArgs,
    /// A Python module of learned functions to add to the basic actions.
    #[arg(long, value_name = "FILE.py")]
    pub actions: Option<String>,
    /// Read actions from stdin and write JSON lines (the default when stdin is not a terminal).
    #[arg(long)]
    pub json: bool,
    /// In JSON lines, add the environment's own list of admissible commands (household game).
    #[arg(long)]
    pub admissible: bool,
    /// Wall-time budget of one learned-action call, in milliseconds.
    #[arg(long, default_value_t = 2000, value_name = "MS", value_parser = clap::value_parser!(u64).range(1..=600_000))]
    pub wall_ms: u64,
    /// Most basic actions one learned-action call may take.
    #[arg(long, default_value_t = 200, value_name = "N", value_parser = clap::value_parser!(u64).range(1..=1_000_000))]
    pub max_substeps: u64,
    /// Memory budget of the sandbox, in MiB.
    #[arg(long, default_value_t = 256, value_name = "MIB", value_parser = clap::value_parser!(u64).range(16..=65_536))]
    pub memory_mb: u64,
    /// Invalid basic actions raise ActionFailed inside learned code instead of returning the error text.
    #[arg(long)]
    pub strict: bool,
    /// Replay a planner's plan instead of reading stdin: an IPC plan file, one `(action arg …)`
    /// a line, `;` comments (Fast Downward's `sas_plan`). Writes JSON lines; fails unless every
    /// step is valid and the goal holds after the last.
    #[arg(long, value_name = "FILE", conflicts_with = "json")]
    pub plan: Option<String>,
}

#[derive(Serialize)]
struct StartLine<'a> {
    step: usize,
    observation: &'a str,
    goal: &'a str,
    #[serde(skip_serializing_if = "Option::is_none")]
    admissible: Option<Vec<String>>,
}

#[derive(Serialize)]
struct StepLine<'a> {
    step: usize,
    action: &'a str,
    observation: &'a str,
    valid: bool,
    progress: f64,
    done: bool,
    /// The plan's cost so far, in domains with action costs.
    #[serde(skip_serializing_if = "Option::is_none")]
    cost: Option<u64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    substeps: Option<&'a [SubStep]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    error: Option<&'a str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    admissible: Option<Vec<String>>,
}

pub fn run(args: &PlayArgs) -> anyhow::Result<()> {
    let mut sel = args.env.selection();
    if sel.env.is_none() && sel.domain.is_none() {
        sel.env = Some("blockworld".into());
    }
    let opened = catalog::open(&sel)?;
    let mut config = RuntimeConfig { strict: args.strict, memory_mb: args.memory_mb, ..RuntimeConfig::default() };
    config.budget.wall_ms = args.wall_ms;
    config.budget.substeps = args.max_substeps as usize;
    let mut runtime = ActionRuntime::new(opened.environment(), sel.dialect, config);
    if let Some(path) = &args.actions {
        let source = std::fs::read_to_string(path).with_context(|| format!("cannot read {path}"))?;
        runtime.load(&source).with_context(|| format!("{path} was not loaded"))?;
    }
    if let Some(path) = &args.plan {
        let text = std::fs::read_to_string(path).with_context(|| format!("cannot read {path}"))?;
        return replay_plan(&mut runtime, &text, path);
    }
    if args.json || !std::io::stdin().is_terminal() {
        json_lines(&mut runtime, args.admissible)
    } else {
        interactive(&mut runtime, &opened.env_name, &opened.problem_name)
    }
}

/// The steps of an IPC plan file: its non-empty lines that are not `;` comments.
fn plan_steps(text: &str) -> impl Iterator<Item = (usize, &str)> {
    text.lines().enumerate().map(|(i, l)| (i + 1, l.trim())).filter(|(_, l)| !l.is_empty() && !l.starts_with(';'))
}

fn replay_plan(runtime: &mut ActionRuntime, text: &str, path: &str) -> anyhow::Result<()> {
    let mut calls = Vec::new();
    for (line, step) in plan_steps(text) {
        let Some(call) = runtime.env().plan_step_line(step) else {
            anyhow::bail!("{path}, line {line}: {step:?} is not a plan step such as (action arg …), or this environment has no PDDL plans");
        };
        calls.push(call);
    }
    let start = runtime.reset();
    let mut out = std::io::stdout().lock();
    serde_json::to_writer(&mut out, &StartLine { step: 0, observation: &start.observation, goal: &start.goal, admissible: None })?;
    writeln!(out)?;
    let mut first_invalid = None;
    for (n, call) in calls.iter().enumerate() {
        let result = runtime.execute(call);
        if !result.valid && first_invalid.is_none() {
            first_invalid = Some((n + 1, call.clone(), result.observation.clone()));
        }
        let record = StepLine {
            step: n + 1,
            action: call,
            observation: &result.observation,
            valid: result.valid,
            progress: result.progress,
            done: result.done,
            cost: runtime.env().plan_cost(),
            substeps: None,
            error: result.error.as_deref(),
            admissible: None,
        };
        serde_json::to_writer(&mut out, &record)?;
        writeln!(out)?;
    }
    out.flush()?;
    if let Some((n, call, observation)) = first_invalid {
        anyhow::bail!("{path}: step {n}, {call}, was refused: {observation}");
    }
    if !runtime.env().success() {
        anyhow::bail!("{path}: the goal does not hold after the plan's {} steps", calls.len());
    }
    Ok(())
}

fn json_lines(runtime: &mut ActionRuntime, admissible: bool) -> anyhow::Result<()> {
    let start = runtime.reset();
    let mut out = std::io::stdout().lock();
    let listed = |rt: &ActionRuntime| if admissible { rt.env().admissible_commands() } else { None };
    serde_json::to_writer(&mut out, &StartLine { step: 0, observation: &start.observation, goal: &start.goal, admissible: listed(runtime) })?;
    writeln!(out)?;
    out.flush()?;
    let stdin = std::io::stdin();
    let mut reader = stdin.lock();
    let mut buf = Vec::new();
    let mut n = 0;
    loop {
        buf.clear();
        if reader.read_until(b'\n', &mut buf)? == 0 {
            break;
        }
        let line = String::from_utf8_lossy(&buf);
        let action = line.strip_suffix('\n').unwrap_or(&line);
        let action = action.strip_suffix('\r').unwrap_or(action);
        let result = runtime.execute(action);
        n += 1;
        let learned = result.kind == crate::python::runtime::ActionKind::Learned;
        let record = StepLine {
            step: n,
            action,
            observation: &result.observation,
            valid: result.valid,
            progress: result.progress,
            done: result.done,
            cost: runtime.env().plan_cost(),
            substeps: learned.then_some(result.substeps.as_slice()),
            error: result.error.as_deref(),
            admissible: listed(runtime),
        };
        serde_json::to_writer(&mut out, &record)?;
        writeln!(out)?;
        out.flush()?;
    }
    Ok(())
}

const HELP: &str = "Type an action such as the ones listed below, or a command:
  :valid   list the actions that are applicable now
  :reset   start the problem again
  :goal    show the goal
  :quit    leave (Ctrl-D works too)";

fn interactive(runtime: &mut ActionRuntime, env_name: &str, problem: &str) -> anyhow::Result<()> {
    let start = runtime.reset();
    // Written with the error returned, not `println!`, which panics when stdout's reader has
    // gone away: `cli::main` ends such a command quietly.
    let mut out = std::io::stdout();
    writeln!(out, "{env_name} / {problem}")?;
    writeln!(out, "Goal: {}", start.goal)?;
    writeln!(out, "Actions: {}", runtime.env().basic_actions().iter().map(|a| a.signature()).collect::<Vec<_>>().join(", "))?;
    if let Some(m) = runtime.module() {
        writeln!(out, "Learned: {}", m.functions.iter().map(|f| f.signature.as_str()).collect::<Vec<_>>().join(", "))?;
    }
    writeln!(out, "{HELP}\n")?;
    writeln!(out, "{}", start.observation)?;
    let mut editor = rustyline::DefaultEditor::new()?;
    loop {
        let line = match editor.readline(&format!("[{}] action> ", runtime.env().steps())) {
            Ok(line) => line,
            Err(rustyline::error::ReadlineError::Interrupted | rustyline::error::ReadlineError::Eof) => break,
            Err(e) => return Err(e.into()),
        };
        let trimmed = line.trim();
        if !trimmed.is_empty() {
            let _ = editor.add_history_entry(trimmed);
        }
        match trimmed {
            ":quit" | ":q" => break,
            ":help" | ":h" => writeln!(out, "{HELP}")?,
            ":goal" => writeln!(out, "{}", runtime.env().goal())?,
            ":valid" => {
                let valid = runtime.env().valid_actions();
                if valid.is_empty() {
                    writeln!(out, "No action is applicable now.")?;
                }
                for a in valid {
                    writeln!(out, "  {a}")?;
                }
            }
            ":reset" => {
                let r = runtime.reset();
                writeln!(out, "{}", r.observation)?;
            }
            _ => {
                let r = runtime.execute(&line);
                for (i, s) in r.substeps.iter().enumerate() {
                    let mark = if s.lookup {
                        "  [look-up]"
                    } else if s.valid {
                        ""
                    } else {
                        "  [invalid]"
                    };
                    writeln!(out, "  {}. {} -> {}{mark}", i + 1, s.action, s.observation)?;
                }
                if !r.output.is_empty() {
                    writeln!(out, "  printed: {}", r.output.trim_end())?;
                }
                let mark = if r.valid { "ok" } else { "invalid" };
                // Domains with action costs (PDDL's total-cost) show the plan's cost so far.
                let cost = runtime.env().plan_cost().map(|c| format!("; cost {c}")).unwrap_or_default();
                writeln!(out, "{}\n  ({mark}; progress {:.0}%{cost}{})", r.observation, r.progress * 100.0, if r.done { "; goal reached" } else { "" })?;
            }
        }
    }
    Ok(())
}
