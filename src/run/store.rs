//! The run directory on disk: `run.toml` (the whole configuration, no secrets), the append-only
//! `events.jsonl`, the model cache, every version of the action library under `actions/`, and
//! `results.json` / `results.md`. Each event is written and synced before the engine goes on, so
//! a killed run loses nothing it acted upon; a line cut off by the kill is detected and dropped
//! when the run is opened again.

use std::fs::{self, File, OpenOptions};
use std::io::{BufRead, BufReader, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};
use std::time::{SystemTime, UNIX_EPOCH};

use super::events::{Event, EventRecord, Library, Results, EVENT_SCHEMA};
pub use super::results_text::{help_line, results_markdown, reviews_markdown};

#[derive(Debug, thiserror::Error)]
pub enum StoreError {
    #[error("cannot use {path}: {error}")]
    Io { path: String, error: std::io::Error },
    #[error("{path} line {line} is not a valid event: {error}")]
    Corrupt { path: String, line: usize, error: String },
    #[error("{path} was written by a newer learnact (event schema {found}; this build reads up to {EVENT_SCHEMA}); upgrade learnact to open it")]
    NewerSchema { path: String, found: u32 },
    #[error("{0} is not a run directory (it has no run.toml)")]
    NotARun(String),
    #[error("{path}: {error}")]
    Config { path: String, error: String },
}

fn io_err(path: &Path) -> impl Fn(std::io::Error) -> StoreError + '_ {
    move |error| StoreError::Io { path: path.display().to_string(), error }
}

pub fn now_ms() -> u64 {
    SystemTime::now().duration_since(UNIX_EPOCH).map(|d| d.as_millis() as u64).unwrap_or(0)
}

/// What reading a log found.
#[derive(Debug, Default)]
pub struct LogContents {
    pub records: Vec<EventRecord>,
    /// Bytes at the end that did not form a complete event (a write cut off by a kill).
    pub torn_tail: usize,
}

/// Reads an event log. A torn last line is reported, not an error; a bad line in the middle is.
pub fn read_log(path: &Path) -> Result<LogContents, StoreError> {
    let text = fs::read(path).map_err(io_err(path))?;
    parse_log(&text, path)
}

fn parse_log(bytes: &[u8], path: &Path) -> Result<LogContents, StoreError> {
    let mut contents = LogContents::default();
    let mut offset = 0;
    let lines: Vec<&[u8]> = bytes.split_inclusive(|b| *b == b'\n').collect();
    for (i, raw) in lines.iter().enumerate() {
        let last = i + 1 == lines.len();
        let complete = raw.ends_with(b"\n");
        let line = String::from_utf8_lossy(raw);
        let line = line.trim();
        if line.is_empty() {
            offset += raw.len();
            continue;
        }
        match serde_json::from_str::<EventRecord>(line) {
            Ok(record) if complete || !last => {
                if let Event::RunStarted { schema, .. } = &record.event {
                    if *schema > EVENT_SCHEMA {
                        return Err(StoreError::NewerSchema { path: path.display().to_string(), found: *schema });
                    }
                }
                contents.records.push(record);
                offset += raw.len();
            }
            Ok(_) | Err(_) if last => {
                contents.torn_tail = bytes.len() - offset;
            }
            Ok(_) => unreachable!("complete or not last"),
            Err(e) => {
                return Err(StoreError::Corrupt { path: path.display().to_string(), line: i + 1, error: e.to_string() });
            }
        }
    }
    Ok(contents)
}

/// The append side of `events.jsonl`.
pub struct EventLog {
    path: PathBuf,
    file: File,
    next_seq: u64,
}

impl EventLog {
    /// Opens or creates the log, dropping a torn last line, and returns what it held.
    pub fn open(path: &Path) -> Result<(EventLog, LogContents), StoreError> {
        let contents = if path.exists() { read_log(path)? } else { LogContents::default() };
        let mut file = OpenOptions::new().create(true).read(true).append(false).write(true).truncate(false).open(path).map_err(io_err(path))?;
        let len = file.metadata().map_err(io_err(path))?.len();
        let keep = len - contents.torn_tail as u64;
        if contents.torn_tail > 0 {
            file.set_len(keep).map_err(io_err(path))?;
        }
        file.seek(SeekFrom::Start(keep)).map_err(io_err(path))?;
        let next_seq = contents.records.last().map(|r| r.seq + 1).unwrap_or(0);
        Ok((EventLog { path: path.to_path_buf(), file, next_seq }, contents))
    }

    /// Appends an event and syncs it to disk.
    pub fn append(&mut self, event: Event) -> Result<EventRecord, StoreError> {
        self.append_at(event, now_ms())
    }

    /// Appends an event with the time it first happened (a fork taking over its parent's
    /// events) and syncs it to disk.
    pub fn append_at(&mut self, event: Event, time_ms: u64) -> Result<EventRecord, StoreError> {
        let record = EventRecord { seq: self.next_seq, time_ms, event };
        let mut line = serde_json::to_string(&record).map_err(|e| io_err(&self.path)(e.into()))?;
        line.push('\n');
        self.file.write_all(line.as_bytes()).map_err(io_err(&self.path))?;
        self.file.sync_data().map_err(io_err(&self.path))?;
        self.next_seq += 1;
        Ok(record)
    }

    pub fn next_seq(&self) -> u64 {
        self.next_seq
    }
}

/// A run's folder.
#[derive(Debug, Clone)]
pub struct RunDir {
    pub path: PathBuf,
}

impl RunDir {
    pub fn create(path: &Path) -> Result<RunDir, StoreError> {
        fs::create_dir_all(path.join("actions")).map_err(io_err(path))?;
        Ok(RunDir { path: path.to_path_buf() })
    }

    pub fn open(path: &Path) -> Result<RunDir, StoreError> {
        if !path.join("run.toml").is_file() {
            return Err(StoreError::NotARun(path.display().to_string()));
        }
        Ok(RunDir { path: path.to_path_buf() })
    }

    pub fn events_path(&self) -> PathBuf {
        self.path.join("events.jsonl")
    }

    pub fn cache_path(&self) -> PathBuf {
        self.path.join("model-cache.jsonl")
    }

    pub fn config_path(&self) -> PathBuf {
        self.path.join("run.toml")
    }

    pub fn write_config<T: serde::Serialize>(&self, config: &T) -> Result<(), StoreError> {
        let text = toml::to_string_pretty(config).map_err(|e| StoreError::Config { path: self.config_path().display().to_string(), error: e.to_string() })?;
        write_atomic(&self.config_path(), text.as_bytes())
    }

    pub fn read_config<T: serde::de::DeserializeOwned>(&self) -> Result<T, StoreError> {
        let path = self.config_path();
        let text = fs::read_to_string(&path).map_err(io_err(&path))?;
        toml::from_str(&text).map_err(|e| StoreError::Config { path: path.display().to_string(), error: e.message().to_string() })
    }

    /// `actions/v<version>.py` (an importable module) and `actions/v<version>.json`.
    pub fn write_library(&self, version: u32, library: &Library) -> Result<(), StoreError> {
        let dir = self.path.join("actions");
        fs::create_dir_all(&dir).map_err(io_err(&dir))?;
        write_atomic(&dir.join(format!("v{version}.py")), python_module(library).as_bytes())?;
        let json = serde_json::to_string_pretty(library).map_err(|e| io_err(&dir)(e.into()))?;
        write_atomic(&dir.join(format!("v{version}.json")), json.as_bytes())
    }

    /// `results.json` and `results.md`; for a run that scored learning iterations also its
    /// learning curve, `learning-curve.svg`, which `results.md` links.
    pub fn write_results(&self, results: &Results) -> Result<(), StoreError> {
        let json = serde_json::to_string_pretty(results).map_err(|e| io_err(&self.path)(e.into()))?;
        write_atomic(&self.path.join("results.json"), json.as_bytes())?;
        let mut md = results_markdown(results);
        // A log that cannot be read gives no reviews line rather than failing the run.
        if let Ok(log) = read_log(&self.events_path()) {
            md.push_str(&reviews_markdown(&log.records));
        }
        if let Some(svg) = self.learning_curve_svg(results) {
            write_atomic(&self.path.join(LEARNING_CURVE), svg.as_bytes())?;
            md.push_str(&format!("\n![Learning curve: best μ, training success and step accuracy per iteration]({LEARNING_CURVE})\n"));
        }
        write_atomic(&self.path.join("results.md"), md.as_bytes())
    }

    /// The learning curve from the run's log, when it has scored iterations (the baselines
    /// score none). A log that cannot be read gives no picture rather than failing the run.
    fn learning_curve_svg(&self, results: &Results) -> Option<String> {
        let log = read_log(&self.events_path()).ok()?;
        let curve = super::curve::learning_curve(&log.records);
        (!curve.is_empty()).then(|| super::plot::learning_curve_svg(&curve_title(&results.method, &results.env, &results.model), &curve))
    }

    /// The last library the run adopted (empty for methods that learn none).
    pub fn final_library(&self) -> Result<Library, StoreError> {
        let log = read_log(&self.events_path())?;
        Ok(log
            .records
            .iter()
            .rev()
            .find_map(|r| match &r.event {
                Event::LibraryAdopted { library, .. } | Event::LibraryGiven { library, .. } => Some(library.clone()),
                _ => None,
            })
            .unwrap_or_default())
    }

    pub fn read_results(&self) -> Option<Results> {
        let text = fs::read_to_string(self.path.join("results.json")).ok()?;
        serde_json::from_str(&text).ok()
    }
}

/// The learning curve's file in a run directory.
pub const LEARNING_CURVE: &str = "learning-curve.svg";

/// "learnact on gripper: learning curve (agent model: scripted)"
pub fn curve_title(method: &str, env: &str, model: &str) -> String {
    format!("{method} on {env}: learning curve (agent model: {model})")
}

/// Writes through a temporary file and a rename, so a kill never leaves half a file.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), StoreError> {
    let tmp = path.with_extension("tmp");
    {
        let mut f = File::create(&tmp).map_err(io_err(&tmp))?;
        f.write_all(bytes).map_err(io_err(&tmp))?;
        f.sync_data().map_err(io_err(&tmp))?;
    }
    fs::rename(&tmp, path).map_err(io_err(path))
}

/// The library as an importable Python module: each function with its description (and notes)
/// as the docstring. Basic actions are expected in the importing namespace.
pub fn python_module(library: &Library) -> String {
    let mut out = String::from("\"\"\"Action functions learned by learnact. They call the environment's basic actions,\nwhich must be defined in the namespace that imports or execs this module.\"\"\"\n");
    for action in &library.actions {
        out.push_str("\n\n");
        let mut doc = action.description.trim().to_string();
        for note in &action.notes {
            doc.push_str(&format!("\n\nNote: {}", note.trim()));
        }
        out.push_str(&with_docstring(&action.source, &doc));
    }
    out
}

fn with_docstring(source: &str, doc: &str) -> String {
    let mut lines: Vec<String> = source.trim_end().lines().map(str::to_string).collect();
    let Some(def_line) = lines.iter().position(|l| l.trim_start().starts_with("def ") && l.trim_end().ends_with(':')) else {
        return format!("{}\n", source.trim_end());
    };
    let indent: String = lines.get(def_line + 1).map(|l| l.chars().take_while(|c| c.is_whitespace()).collect()).unwrap_or_else(|| "    ".into());
    let already = lines.get(def_line + 1).is_some_and(|l| l.trim_start().starts_with("\"\"\"") || l.trim_start().starts_with("'''"));
    if !doc.is_empty() && !already {
        let escaped = doc.replace('\\', "\\\\").replace("\"\"\"", "\\\"\\\"\\\"");
        let body: Vec<String> = escaped.lines().map(|l| if l.is_empty() { String::new() } else { format!("{indent}{l}") }).collect();
        lines.insert(def_line + 1, format!("{indent}\"\"\"{}\n{indent}\"\"\"", body.join("\n").trim_start()));
    }
    format!("{}\n", lines.join("\n"))
}

/// A run id that sorts by time: `20261213-101500-blockworld-learnact`.
pub fn new_run_id(env: &str, method: &str) -> String {
    let secs = now_ms() / 1000;
    let (y, mo, d, h, mi, s) = civil_from_unix(secs);
    format!("{y:04}{mo:02}{d:02}-{h:02}{mi:02}{s:02}-{env}-{method}")
}

fn civil_from_unix(secs: u64) -> (i64, u32, u32, u32, u32, u32) {
    let days = (secs / 86_400) as i64;
    let rem = secs % 86_400;
    // Howard Hinnant's days-to-civil algorithm.
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let y = yoe + era * 400;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let m = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    (if m <= 2 { y + 1 } else { y }, m, d, (rem / 3600) as u32, ((rem % 3600) / 60) as u32, (rem % 60) as u32)
}

/// The runs under `root`, newest first.
pub fn list_runs(root: &Path) -> Vec<PathBuf> {
    let mut runs: Vec<PathBuf> =
        fs::read_dir(root).map(|rd| rd.filter_map(|e| e.ok()).map(|e| e.path()).filter(|p| p.join("run.toml").is_file()).collect()).unwrap_or_default();
    runs.sort();
    runs.reverse();
    runs
}

/// Reads complete lines appended to a log since `offset` (for `show --follow`).
pub fn read_new_lines(path: &Path, offset: &mut u64) -> Result<Vec<EventRecord>, StoreError> {
    let mut file = File::open(path).map_err(io_err(path))?;
    file.seek(SeekFrom::Start(*offset)).map_err(io_err(path))?;
    let mut reader = BufReader::new(file);
    let mut out = Vec::new();
    let mut line = String::new();
    loop {
        line.clear();
        let n = reader.read_line(&mut line).map_err(io_err(path))?;
        if n == 0 || !line.ends_with('\n') {
            break;
        }
        *offset += n as u64;
        if let Ok(r) = serde_json::from_str::<EventRecord>(line.trim()) {
            out.push(r);
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::events::{LearnedAction, Phase, ProblemResult};

    fn temp(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("learnact-store-{name}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&d);
        fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn a_torn_last_line_is_dropped_on_open_and_appending_continues() {
        let dir = temp("torn");
        let path = dir.join("events.jsonl");
        {
            let (mut log, c) = EventLog::open(&path).unwrap();
            assert!(c.records.is_empty());
            log.append(Event::PhaseStarted { iteration: 0, phase: Phase::Create }).unwrap();
            log.append(Event::Notice { message: "hi".into() }).unwrap();
        }
        let mut f = OpenOptions::new().append(true).open(&path).unwrap();
        f.write_all(b"{\"seq\":2,\"time_ms\":1,\"type\":\"noti").unwrap();
        drop(f);
        assert_eq!(read_log(&path).unwrap().torn_tail, 33);
        let (mut log, c) = EventLog::open(&path).unwrap();
        assert_eq!(c.records.len(), 2);
        assert_eq!(log.next_seq(), 2);
        log.append(Event::Notice { message: "again".into() }).unwrap();
        let c = read_log(&path).unwrap();
        assert_eq!(c.records.iter().map(|r| r.seq).collect::<Vec<_>>(), vec![0, 1, 2]);
        assert_eq!(c.torn_tail, 0);
    }

    #[test]
    fn a_bad_line_in_the_middle_is_an_error() {
        let dir = temp("bad");
        let path = dir.join("events.jsonl");
        fs::write(
            &path,
            "{\"seq\":0,\"time_ms\":1,\"type\":\"notice\",\"message\":\"a\"}\nnot json\n{\"seq\":1,\"time_ms\":1,\"type\":\"notice\",\"message\":\"b\"}\n",
        )
        .unwrap();
        let err = read_log(&path).unwrap_err().to_string();
        assert!(err.contains("line 2"), "{err}");
    }

    #[test]
    fn a_newer_schema_is_refused_clearly() {
        let dir = temp("newer");
        let path = dir.join("events.jsonl");
        let rec = EventRecord {
            seq: 0,
            time_ms: 0,
            event: Event::RunStarted {
                schema: EVENT_SCHEMA + 1,
                run_id: "r".into(),
                env: "e".into(),
                method: "m".into(),
                preset: "p".into(),
                agent_model: "a".into(),
                learner_model: "l".into(),
                samples: 1,
                iterations: 1,
                seed: 0,
                review: "auto".into(),
                train: vec![],
                test: vec![],
            },
        };
        fs::write(&path, format!("{}\n", serde_json::to_string(&rec).unwrap())).unwrap();
        assert!(read_log(&path).unwrap_err().to_string().contains("newer learnact"));
    }

    #[test]
    fn modules_carry_descriptions_as_docstrings() {
        let lib = Library {
            actions: vec![LearnedAction {
                name: "f".into(),
                source: "def f(a):\n    g(a)\n".into(),
                description: "Use f to do g.".into(),
                notes: vec!["Only when a is clear.".into()],
            }],
            ..Library::default()
        };
        let m = python_module(&lib);
        assert!(m.contains("def f(a):\n    \"\"\"Use f to do g.\n\n    Note: Only when a is clear.\n    \"\"\"\n    g(a)\n"), "{m}");
        // That the module passes the sandbox's source check is tested in tests/all/sandbox.rs:
        // `run` sits beside `python` and does not use it.
    }

    #[test]
    fn results_are_written_as_json_and_markdown() {
        let dir = RunDir::create(&temp("results")).unwrap();
        let r = Results {
            env: "blockworld".into(),
            method: "learnact".into(),
            model: "scripted".into(),
            problems: vec![ProblemResult {
                problem: "p01".into(),
                success: true,
                progress: 1.0,
                steps: 4,
                valid_steps: 4,
                cost: None,
                cost_measure: None,
                repeats: 0,
            }],
            success_rate: 1.0,
            progress_rate: 1.0,
            step_accuracy: 1.0,
            library: None,
            not_scored: vec![],
            usage: vec![],
            help: None,
        };
        dir.write_results(&r).unwrap();
        assert_eq!(dir.read_results().unwrap(), r);
        let md = fs::read_to_string(dir.path.join("results.md")).unwrap();
        assert!(md.contains("agent model: scripted") && md.contains("| p01 | yes | 1.00 | 4 | 4 |"), "{md}");
    }

    #[test]
    fn problems_the_server_failed_are_not_scored_and_no_rate_is_shown() {
        use super::super::events::NotScored;
        let dir = tempfile::tempdir().unwrap();
        let dir = RunDir::create(&dir.path().join("run")).unwrap();
        let r = Results {
            problems: vec![ProblemResult {
                problem: "p01".into(),
                success: false,
                progress: 0.5,
                steps: 4,
                valid_steps: 4,
                cost: None,
                cost_measure: None,
                repeats: 0,
            }],
            success_rate: f64::NAN,
            progress_rate: f64::NAN,
            step_accuracy: f64::NAN,
            not_scored: vec![NotScored {
                problem: "p02".into(),
                what: "the model server failed".into(),
                reason: "the model server failed (agent p02 step 1): no choices".into(),
            }],
            ..Results::default()
        };
        dir.write_results(&r).unwrap();
        let json: serde_json::Value = serde_json::from_str(&fs::read_to_string(dir.path.join("results.json")).unwrap()).unwrap();
        assert!(json["success_rate"].is_null() && json["not_scored"][0]["problem"] == "p02", "{json}");
        let back = dir.read_results().unwrap();
        assert!(back.success_rate.is_nan() && !back.is_complete(), "{back:?}");
        let md = fs::read_to_string(dir.path.join("results.md")).unwrap();
        assert!(md.contains("| p02 | not scored: the model server failed |") && md.contains("on 1 of 2 problems, so no rate is computed"), "{md}");
        assert!(!md.contains("Success rate"), "{md}");
    }

    #[test]
    fn run_ids_sort_by_time() {
        assert_eq!(civil_from_unix(0), (1970, 1, 1, 0, 0, 0));
        assert_eq!(civil_from_unix(1_797_157_000).0, 2026);
        assert!(new_run_id("blockworld", "learnact").ends_with("-blockworld-learnact"));
    }
}
