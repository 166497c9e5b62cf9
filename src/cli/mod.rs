//! The command line: parses arguments with clap and hands each subcommand to the layers below.
//! Every failure reaches the user as one sentence on stderr and a non-zero exit status.

mod bench;
mod choices;
mod compare;
mod console_review;
mod detach;
mod envs;
mod fork;
mod help_args;
mod mcp;
mod models;
mod output;
mod play;
mod run_cmd;
mod runs;
mod show_text;
mod skills;
mod status_line;
mod transcripts;
mod ui;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

#[derive(Debug, Parser)]
#[command(name = "learnact", version, about = "LLM agents that learn their own actions (LearnAct)")]
pub struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    #[command(flatten)]
    ui: ui::UiArgs,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// List the built-in environments, their problems and default training split.
    Envs {
        /// Print JSON instead of a table (includes reference plan lengths).
        #[arg(long)]
        json: bool,
        /// With --problems: the environment whose texts the problems use.
        #[arg(long)]
        env: Option<String>,
        #[command(flatten)]
        data: run_cmd::DataArgs,
    },
    /// Play an environment by hand, or drive it with one action per line on stdin.
    Play(play::PlayArgs),
    /// Learn actions on an environment's training problems, then test them.
    Train(run_cmd::TrainArgs),
    /// Continue a stopped or killed run without repeating finished model calls.
    Resume(run_cmd::ResumeArgs),
    /// A new run that starts a run's iteration N again (from its library then, or from a file).
    Fork(fork::ForkArgs),
    /// Run the test stage again with a run's learned actions.
    Eval(run_cmd::EvalArgs),
    /// Methods × environments × seeds, summarised as a results table.
    Bench(bench::BenchArgs),
    /// List the runs under a folder.
    Runs {
        #[arg(long, default_value = "runs")]
        root: std::path::PathBuf,
        #[arg(long)]
        json: bool,
    },
    /// Open a run in the terminal UI; with --follow, watch a run another process is writing;
    /// with --review, also decide its waiting reviews from here.
    Show(ui::ShowArgs),
    /// Come back to a run that goes on without a terminal (`train` left running, or headless):
    /// follow it, decide its reviews, and stop it or leave it running when you quit.
    Attach(ui::ShowArgs),
    /// Write a run's learned actions as a Python module (stdout, or FILE plus FILE.json);
    /// with --transcripts, what happened in it instead.
    Export {
        dir: std::path::PathBuf,
        #[arg(long)]
        out: Option<std::path::PathBuf>,
        /// Every episode (goal, steps, sub-steps, observations) and every learner exchange
        /// (prompt and reply), as Markdown or JSON lines.
        #[arg(long, value_enum, value_name = "FORMAT")]
        transcripts: Option<transcripts::Format>,
        /// An Agent Skills folder of the run's last library under this folder instead
        /// (`OUT/<name>/SKILL.md` and `scripts/`), whose functions a client calls through
        /// `learnact mcp`.
        #[arg(long, value_name = "OUT", conflicts_with_all = ["out", "transcripts"])]
        skills: Option<std::path::PathBuf>,
    },
    /// Serve an environment and a library to outside agents over MCP (stdio, or --http):
    /// reset, the basic actions and learned functions as tools; every connection is a run.
    Mcp(mcp::McpArgs),
    /// Compare runs side by side: settings, results per test problem, libraries, learning, spend.
    Compare(compare::CompareArgs),
    /// Draw a run's learning curve, or a bench's bars, as an SVG picture.
    Plot(compare::PlotArgs),
    /// Internal: write the shipped problem sets from the seeded generators.
    #[command(name = "__generate-problems", hide = true)]
    GenerateProblems {
        /// The `envs/` folder to write into.
        #[arg(long, default_value = "envs")]
        out: String,
    },
    /// Internal: the engine of a run started from a terminal, in a process of its own.
    #[command(name = "__engine", hide = true)]
    Engine(detach::EngineArgs),
    /// Internal: the sandbox process that runs learned Python code.
    #[command(name = "__sandbox-worker", hide = true)]
    SandboxWorker,
}

/// Parses the process arguments and runs the command.
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Some(Command::Envs { json, env, data }) if data.problems.is_some() || data.domain.is_some() => envs::folder(env.as_deref(), &data, json),
        Some(Command::Envs { json, .. }) => envs::run(json),
        Some(Command::Play(args)) => play::run(&args),
        Some(Command::Train(args)) => run_cmd::train(&args),
        Some(Command::Resume(args)) => run_cmd::resume(&args),
        Some(Command::Fork(args)) => fork::run(&args),
        Some(Command::Eval(args)) => run_cmd::eval(&args),
        Some(Command::Bench(args)) => bench::run(&args),
        Some(Command::Runs { root, json }) => runs::list(&root, json),
        Some(Command::Export { dir, skills: Some(out), .. }) => {
            skills::export(&dir, &out).and_then(|folder| Ok(output::line(format_args!("wrote the skill {}", folder.display()))?))
        }
        Some(Command::Export { dir, out, transcripts: Some(format), .. }) => transcripts::export(&dir, format, out.as_ref()),
        Some(Command::Export { dir, out, transcripts: None, .. }) => runs::export(&dir, out.as_ref()),
        Some(Command::Mcp(args)) => mcp::run(&args),
        Some(Command::Show(args)) => ui::show(&args),
        Some(Command::Attach(args)) => ui::attach(&args),
        Some(Command::Compare(args)) => compare::compare(&args),
        Some(Command::Plot(args)) => compare::plot(&args),
        Some(Command::GenerateProblems { out }) => generate_problems(&out),
        Some(Command::Engine(args)) => run_cmd::engine(&args),
        Some(Command::SandboxWorker) => return ExitCode::from(crate::python::worker::worker_main() as u8),
        None if std::io::IsTerminal::is_terminal(&std::io::stdout()) && std::io::IsTerminal::is_terminal(&std::io::stdin()) => ui::home(&cli.ui),
        None => output::text(
            "learnact: LLM agents that learn their own actions.\n\n\
                 Run `learnact` in a terminal for the interactive UI, `learnact train --env blockworld --headless`\n\
                 for a run without it, or `learnact --help` for every command.\n",
        )
        .map_err(Into::into),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if is_broken_pipe(&e) => ExitCode::SUCCESS,
        Err(e) if e.downcast_ref::<run_cmd::BudgetStop>().is_some() => {
            output::note(format_args!("learnact: {e}"));
            ExitCode::from(2)
        }
        Err(e) => {
            output::note(format_args!("learnact: error: {}", one_sentence(&e)));
            ExitCode::FAILURE
        }
    }
}

fn generate_problems(out: &str) -> anyhow::Result<()> {
    use crate::env::pddl::generate;
    for domain in generate::DOMAINS {
        let dir = std::path::Path::new(out).join(domain).join("problems");
        std::fs::create_dir_all(&dir)?;
        let problems = generate::problem_set(domain).ok_or_else(|| anyhow::anyhow!("no problem generator for {domain}"))?;
        for p in &problems {
            std::fs::write(dir.join(format!("{}.pddl", p.name)), &p.pddl)?;
        }
        output::line(format_args!("{domain}: {} problems in {}", problems.len(), dir.display()))?;
    }
    Ok(())
}

fn is_broken_pipe(e: &anyhow::Error) -> bool {
    e.chain().any(|c| c.downcast_ref::<std::io::Error>().is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe))
}

/// Joins an error and its causes into one line.
fn one_sentence(e: &anyhow::Error) -> String {
    let mut parts: Vec<String> = Vec::new();
    for cause in e.chain() {
        let text = cause.to_string();
        if !parts.iter().any(|p| p.contains(&text)) {
            parts.push(text);
        }
    }
    parts.join(": ").replace('\n', " ")
}
