//! `learnact compare RUN_A RUN_B [RUN…]` (the Compare screen in a terminal, or a Markdown
//! report) and `learnact plot RUN|BENCH --out FILE.svg` (a learning curve or a bench's bars).
//! Both only read run directories; the data comes from `run::compare`, `run::curve` and
//! `run::plot`.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context as _, Result};

use crate::run::compare::Comparison;
use crate::run::curve::learning_curve;
use crate::run::plot::{bench_svg, learning_curve_svg, BenchCell};
use crate::run::store::{curve_title, list_runs, read_log, write_atomic, RunDir};

use super::ui::UiArgs;

#[derive(Debug, Clone, clap::Args)]
pub struct CompareArgs {
    /// Two or more run directories; the first (A) is the one the others are compared with.
    #[arg(required = true, value_name = "RUN")]
    pub runs: Vec<PathBuf>,
    /// Print the comparison as Markdown instead of opening the UI (the default when stdout is
    /// not a terminal).
    #[arg(long)]
    pub md: bool,
    /// Write the Markdown report to FILE (and open nothing, unless --md also prints it).
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    #[command(flatten)]
    pub ui: UiArgs,
}

pub fn compare(args: &CompareArgs) -> Result<()> {
    let comparison = Comparison::load(&args.runs)?;
    if let Some(out) = &args.out {
        write_atomic(out, comparison.markdown().as_bytes())?;
        super::output::note(format_args!("wrote {}", out.display()));
    }
    let terminal = std::io::stdout().is_terminal() && std::io::stdin().is_terminal();
    if args.md || (args.out.is_none() && !terminal) {
        super::output::text(comparison.markdown())?;
        return Ok(());
    }
    if args.out.is_some() {
        return Ok(());
    }
    let rt = crate::learn::session::runtime()?;
    rt.block_on(crate::tui::show_comparison(comparison, args.ui.options()))?;
    rt.shutdown_background();
    Ok(())
}

#[derive(Debug, Clone, clap::Args)]
pub struct PlotArgs {
    /// A run directory (its learning curve), or a bench: the JSON `bench --out FILE.json`
    /// writes, a bench table with that JSON beside it, or the bench's runs folder.
    #[arg(value_name = "RUN|BENCH_OUT")]
    pub input: PathBuf,
    /// The picture to write (SVG).
    #[arg(long, value_name = "FILE.svg")]
    pub out: PathBuf,
}

pub fn plot(args: &PlotArgs) -> Result<()> {
    match args.out.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).as_deref() {
        Some("svg") => {}
        Some("png") => {
            bail!("PNG is not supported: plot writes SVG only (no font or image library is built in); use --out FILE.svg and convert it if you need a bitmap")
        }
        _ => bail!("--out must name an .svg file, not {}", args.out.display()),
    }
    let input = &args.input;
    if !input.exists() {
        bail!("{} does not exist", input.display());
    }
    let svg = if input.join("run.toml").is_file() {
        run_curve(input)?
    } else {
        let cells = bench_cells(input)?;
        let model = cells.first().map(|c| c.model.clone()).unwrap_or_default();
        bench_svg(&format!("Success and progress on the test problems (agent model: {model})"), &cells)
    };
    write_atomic(&args.out, svg.as_bytes())?;
    super::output::note(format_args!("wrote {}", args.out.display()));
    Ok(())
}

fn run_curve(dir: &Path) -> Result<String> {
    let run = RunDir::open(dir)?;
    let settings: toml::Table = toml::from_str(&std::fs::read_to_string(run.config_path())?)
        .with_context(|| format!("{} is not a readable run configuration", run.config_path().display()))?;
    let text = |k: &str| settings.get(k).and_then(|v| v.as_str()).unwrap_or("").to_string();
    let model = settings.get("agent").and_then(|a| a.get("model")).and_then(|m| m.as_str()).unwrap_or("").to_string();
    let records = if run.events_path().exists() { read_log(&run.events_path())?.records } else { Vec::new() };
    let curve = learning_curve(&records);
    if curve.is_empty() {
        bail!(
            "{} has no scored learning iterations ({} scores no candidates, or the run has not scored any yet), so it has no learning curve",
            dir.display(),
            text("method")
        );
    }
    Ok(learning_curve_svg(&curve_title(&text("method"), &text("env"), &model), &curve))
}

/// The cells of a bench from what `bench` leaves behind.
fn bench_cells(input: &Path) -> Result<Vec<BenchCell>> {
    if input.is_dir() {
        // `table.json` is the cells `bench` writes beside its table in the runs folder (its
        // `bench.json` lists the runs, for `--merge`).
        if let Some(cells) = read_cells(&input.join("table.json")).ok().flatten() {
            return Ok(cells);
        }
        return cells_from_runs(input);
    }
    let not_a_bench = || {
        anyhow::anyhow!(
            "{} is neither a run directory nor a bench result (plot reads the JSON `bench --out FILE.json` writes, the JSON beside a bench table, or a bench's runs folder)",
            input.display()
        )
    };
    if let Some(cells) = read_cells(input)? {
        return Ok(cells);
    }
    // A Markdown table: its JSON twin is written beside it.
    let twin = super::bench::beside(input, "json");
    if twin != input && twin.is_file() {
        return read_cells(&twin)?.ok_or_else(not_a_bench);
    }
    Err(not_a_bench())
}

/// The cells in a bench JSON file; `None` when the file holds something else.
fn read_cells(path: &Path) -> Result<Option<Vec<BenchCell>>> {
    let bytes = std::fs::read(path).with_context(|| format!("cannot read {}", path.display()))?;
    Ok(serde_json::from_slice::<Vec<BenchCell>>(&bytes).ok().filter(|cells| !cells.is_empty()))
}

/// A bench's runs folder without table.json (a bench from an older build): one cell per
/// environment and method, a value per finished run.
fn cells_from_runs(root: &Path) -> Result<Vec<BenchCell>> {
    let mut runs = list_runs(root);
    runs.sort();
    let mut cells: Vec<BenchCell> = Vec::new();
    for path in runs {
        // A run stopped with problems not scored has no rates to plot.
        let Some(r) = (RunDir { path }).read_results().filter(|r| r.is_complete()) else { continue };
        match cells.iter_mut().find(|c| c.env == r.env && c.method == r.method) {
            Some(c) => {
                c.success.push(r.success_rate);
                c.progress.push(r.progress_rate);
            }
            None => cells.push(BenchCell { env: r.env, method: r.method, model: r.model, success: vec![r.success_rate], progress: vec![r.progress_rate] }),
        }
    }
    if cells.is_empty() {
        bail!("{} is neither a run directory nor a bench's runs folder (it holds no finished runs)", root.display());
    }
    Ok(cells)
}
