//! The runs of a bench: its rows, one headless run per environment, row and seed, and the table.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use anyhow::{bail, Context as _, Result};

use crate::cli::models;
use crate::cli::run_cmd::budget_reached;
use crate::learn::given::{self, LoadedLibrary};
use crate::learn::review::AutoReviewer;
use crate::learn::session::{self, execute, problems_from, Launch, RunRequest};
use crate::learn::settings::{Ablation, HelpChoice, Method, ModelChoice};
use crate::run::store::{new_run_id, write_atomic, RunDir};

use super::args::BenchArgs;
use super::merge::merge;
use super::record::{went_plain, BenchRecord, RunKey, RunOutcome, RECORD};
use super::shard::{in_shard, plan, shard_note};
use super::table::{cells_from, publish};

/// One row of a bench: a method, one of LearnAct's ablations, or a given library, with the
/// agent's help switches it names.
struct Row {
    name: String,
    method: Method,
    ablation: Option<Ablation>,
    library: Option<LoadedLibrary>,
    help: HelpChoice,
}

fn parse_row(name: &str) -> Result<Row> {
    let name = name.trim();
    // The longest start that names a method (`act+reflexion` is one), then the switches.
    let parts: Vec<&str> = name.split('+').collect();
    for cut in (1..=parts.len()).rev() {
        let base = parts[..cut].join("+");
        let (method, ablation) = match (Method::parse(&base), base.strip_prefix("learnact-").and_then(Ablation::parse)) {
            (Some(m), _) => (m, None),
            (None, Some(a)) => (Method::Learnact, Some(a)),
            (None, None) => continue,
        };
        let mut help = HelpChoice::default();
        if let Some(bad) = parts[cut..].iter().find(|p| !help.set(p.trim())) {
            bail!("unknown switch '{bad}' in the row '{name}'; a row's switches are repeat-guard, action-grammar and valid-actions, each maybe after no-");
        }
        return Ok(Row { name: name.into(), method, ablation, library: None, help });
    }
    let ablations: Vec<String> = Ablation::ALL.iter().map(|a| format!("learnact-{a}")).collect();
    bail!(
        "unknown method '{name}'; methods: {}; LearnAct's ablations: {}; the agent's help after a +: repeat-guard, action-grammar, valid-actions",
        Method::ALL.map(|m| m.name()).join(", "),
        ablations.join(", ")
    )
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
    Ok(Row { name: format!("library {label}"), method, ablation: None, library: Some(loaded), help: HelpChoice::default() })
}

/// The settings that make two shards parts of one bench, by the names a person knows them by.
fn setup(args: &BenchArgs, agent: &ModelChoice, learner: &ModelChoice) -> BTreeMap<String, String> {
    let model = |c: &ModelChoice| match &c.base_url {
        Some(url) => format!("{} at {url}", c.model),
        None => c.model.clone(),
    };
    let shown = |v: Option<String>| v.unwrap_or_else(|| "the default".into());
    let path = |p: &Option<PathBuf>| shown(p.as_ref().map(|p| p.display().to_string()));
    let libraries: Vec<String> = args.library.iter().map(|p| p.display().to_string()).collect();
    let mut map = BTreeMap::from([
        ("agent model".to_string(), model(agent)),
        ("learner model".to_string(), model(learner)),
        ("preset".to_string(), format!("{:?}", args.preset)),
        ("dialect".to_string(), shown(args.dialect.map(|d| format!("{d:?}")))),
        ("samples per step".to_string(), shown(args.samples.map(|n| n.to_string()))),
        ("iterations".to_string(), shown(args.iterations.map(|n| n.to_string()))),
        ("problems folder".to_string(), path(&args.data.problems)),
        ("domain file".to_string(), path(&args.data.domain)),
        ("split".to_string(), shown(args.data.split.clone())),
        ("budget".to_string(), format!("{:?}", args.budget.budget())),
        ("libraries".to_string(), libraries.join(", ")),
        ("usage example".to_string(), shown(args.models.usage_example.map(|u| format!("{u:?}")))),
    ]);
    // Only when given, so that a bench's record stays as older builds wrote it otherwise.
    if args.help.choice() != HelpChoice::default() {
        map.insert("agent help".to_string(), format!("{:?}", args.help.choice()));
    }
    map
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
    let (agent, learner) = models::choices(&args.models, &file)?;
    let root = args.runs_dir.clone().unwrap_or_else(|| PathBuf::from("runs").join(new_run_id("bench", "all")));
    std::fs::create_dir_all(&root).with_context(|| format!("cannot create {}", root.display()))?;
    let rt = session::runtime()?;
    // A run's library belongs to its environment.
    let only: Vec<Option<&str>> = rows.iter().map(|r| r.library.as_ref().and_then(|l| l.run.as_ref()).map(|r| r.env.as_str())).collect();
    let order = plan(&envs, &only, args.seeds);
    let mine: Vec<(usize, usize, u64)> = order.iter().enumerate().filter(|(p, _)| in_shard(*p, args.shard)).map(|(_, x)| *x).collect();
    let mut record = BenchRecord {
        envs: envs.clone(),
        methods: methods.clone(),
        seeds: args.seeds,
        shard: args.shard,
        planned: mine.iter().map(|&(e, r, seed)| RunKey { env: envs[e].clone(), method: rows[r].name.clone(), seed }).collect(),
        setup: setup(args, &agent, &learner),
        runs: Vec::new(),
    };
    let save = |record: &BenchRecord| -> Result<()> { Ok(write_atomic(&root.join(RECORD), &serde_json::to_vec_pretty(record)?)?) };
    save(&record)?;
    for &(e, r, seed) in &mine {
        let (env, row) = (&envs[e], &rows[r]);
        let method = row.method;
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
            help: row.help.over(args.help.choice()),
            ..RunRequest::new(env.clone(), method, agent, learner)
        };
        let mut settings = session::settings(&request, &file, &path)?;
        // A shard that is run again (a retried pod, a re-submitted array task) picks up its
        // finished runs and resumes the one it was stopped in.
        let dir = if path.join("events.jsonl").exists() {
            if (RunDir { path: path.clone() }).read_results().is_some_and(|r| r.is_complete()) {
                crate::cli::output::note(format_args!("{env} {} seed {seed}: finished earlier in {}; picked up", row.name, path.display()));
            } else {
                crate::cli::output::note(format_args!("{env} {} seed {seed}: resuming the unfinished run in {}", row.name, path.display()));
            }
            RunDir::open(&path)?
        } else {
            RunDir::create(&path)?
        };
        if let Some(loaded) = &row.library {
            settings.given_library = Some(given::store(&dir, loaded).map_err(anyhow::Error::msg)?);
        }
        let launch = Launch { settings, dir, file: file.clone(), reviewer: Arc::new(AutoReviewer), replay: false, watchers: vec![] };
        let outcome = match rt.block_on(execute(launch)) {
            Ok(results) => {
                crate::cli::output::note(format_args!(
                    "{env} {} seed {seed}: success {:.1}%, progress {:.1}%",
                    row.name,
                    100.0 * results.success_rate,
                    100.0 * results.progress_rate
                ));
                RunOutcome {
                    env: env.clone(),
                    method: row.name.clone(),
                    seed,
                    model: results.model.clone(),
                    success: results.success_rate,
                    progress: results.progress_rate,
                    budget_stopped: false,
                    grammar_plain: went_plain(&results),
                }
            }
            Err(e) if budget_reached(&e) => {
                crate::cli::output::note(format_args!("{env} {} seed {seed}: stopped: {e}", row.name));
                RunOutcome {
                    env: env.clone(),
                    method: row.name.clone(),
                    seed,
                    model: String::new(),
                    success: 0.0,
                    progress: 0.0,
                    budget_stopped: true,
                    grammar_plain: false,
                }
            }
            Err(e) => return Err(e.context(format!("the run in {} stopped", path.display()))),
        };
        record.runs.push(outcome);
        save(&record)?;
    }
    let note = args.shard.map(|s| {
        crate::cli::output::note(format_args!(
            "shard {}/{}: {} of {} runs; combine the shards with `learnact bench --merge OUT {} ...`",
            s.index,
            s.count,
            record.runs.len(),
            order.len(),
            root.display()
        ));
        shard_note(s, record.runs.len(), order.len())
    });
    let cells = cells_from(&record.runs, &envs, &methods);
    publish(&cells, &envs, &methods, note.as_deref(), args.out.as_deref(), Some(&root))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_row_switches_the_agents_help_after_its_method() {
        let row = parse_row("act+repeat-guard").unwrap();
        assert_eq!((row.method, row.help.repeat_guard, row.help.action_grammar), (Method::Act, Some(true), None));
        let row = parse_row("act+reflexion+action-grammar+valid-actions").unwrap();
        assert_eq!(row.method, Method::ActReflexion, "a method with a + in its name is still that method");
        assert_eq!((row.help.action_grammar, row.help.valid_actions), (Some(true), Some(true)));
        let row = parse_row("learnact-no-notes+no-repeat-guard").unwrap();
        assert_eq!((row.method, row.ablation, row.help.repeat_guard), (Method::Learnact, Some(Ablation::NoNotes), Some(false)));
        assert_eq!(parse_row("react+reflexion").unwrap().help, HelpChoice::default());
        let e = parse_row("act+grammar").err().unwrap().to_string();
        assert!(e.contains("unknown switch 'grammar' in the row 'act+grammar'"), "{e}");
        assert!(parse_row("acts+repeat-guard").is_err());
        let flags = HelpChoice { repeat_guard: Some(true), valid_actions: Some(true), ..HelpChoice::default() };
        let both = parse_row("act+no-repeat-guard").unwrap().help.over(flags);
        assert_eq!((both.repeat_guard, both.valid_actions), (Some(false), Some(true)), "the row's own switch wins over the bench's flag");
    }
}
