//! Reading a run's `events.jsonl` for `learnact show`: the whole log at once, then (with
//! `--follow`) whatever another process appends. A truncated or corrupt last line is skipped
//! (the writer may be mid-line or have been killed); a log written with a newer event schema is
//! a clear error instead of a confusing parse failure.

use std::fs::File;
use std::io::{Read, Seek, SeekFrom};
use std::path::{Path, PathBuf};

use crate::run::events::{EventRecord, EVENT_SCHEMA};

/// Reads a log from where it last stopped; holds an incomplete trailing line until it ends.
pub struct LogReader {
    path: PathBuf,
    offset: u64,
    partial: String,
    line_no: usize,
}

#[derive(Debug)]
pub struct LoadError(pub String);

impl std::fmt::Display for LoadError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for LoadError {}

impl LogReader {
    pub fn open(path: &Path) -> Result<LogReader, LoadError> {
        if !path.exists() {
            return Err(LoadError(format!("{} does not exist; is this a run directory?", path.display())));
        }
        Ok(LogReader { path: path.to_path_buf(), offset: 0, partial: String::new(), line_no: 0 })
    }

    /// New complete lines since the last call, parsed. With `at_end` (no more writing will
    /// happen) a trailing line without a newline is parsed too, and skipped if it is broken.
    pub fn poll(&mut self, at_end: bool) -> Result<Vec<EventRecord>, LoadError> {
        let mut file = File::open(&self.path).map_err(|e| LoadError(format!("cannot open {}: {e}", self.path.display())))?;
        let len = file.metadata().map(|m| m.len()).unwrap_or(0);
        if len < self.offset {
            return Err(LoadError(format!("{} shrank while being read; was the run restarted elsewhere?", self.path.display())));
        }
        file.seek(SeekFrom::Start(self.offset)).map_err(|e| LoadError(e.to_string()))?;
        let mut bytes = Vec::new();
        file.read_to_end(&mut bytes).map_err(|e| LoadError(e.to_string()))?;
        self.offset += bytes.len() as u64;
        self.partial.push_str(&String::from_utf8_lossy(&bytes));
        let mut lines: Vec<String> = Vec::new();
        while let Some(pos) = self.partial.find('\n') {
            let line: String = self.partial.drain(..=pos).collect();
            lines.push(line);
        }
        let tail = if at_end && !self.partial.is_empty() { Some(std::mem::take(&mut self.partial)) } else { None };
        let mut out = Vec::new();
        let n = lines.len();
        for (i, line) in lines.into_iter().enumerate() {
            self.line_no += 1;
            // The last complete line of a finished log may still be garbage (a crash mid-write
            // followed by a newline); only then is a parse failure forgiven.
            let last = at_end && tail.is_none() && i + 1 == n;
            if let Some(rec) = self.parse(&line, last)? {
                out.push(rec);
            }
        }
        if let Some(t) = tail {
            self.line_no += 1;
            if let Some(rec) = self.parse(&t, true)? {
                out.push(rec);
            }
        }
        Ok(out)
    }

    fn parse(&self, line: &str, forgiving: bool) -> Result<Option<EventRecord>, LoadError> {
        let line = line.trim();
        if line.is_empty() {
            return Ok(None);
        }
        let value: serde_json::Value = match serde_json::from_str(line) {
            Ok(v) => v,
            Err(_) if forgiving => return Ok(None),
            Err(e) => return Err(LoadError(format!("{} line {} is not JSON: {e}", self.path.display(), self.line_no))),
        };
        if value.get("type").and_then(|t| t.as_str()) == Some("run_started") {
            if let Some(schema) = value.get("schema").and_then(|s| s.as_u64()) {
                if schema > EVENT_SCHEMA as u64 {
                    return Err(LoadError(format!(
                        "this run was written with event schema {schema}, newer than this learnact understands ({EVENT_SCHEMA}); update learnact to open it"
                    )));
                }
            }
        }
        match serde_json::from_value::<EventRecord>(value) {
            Ok(r) => Ok(Some(r)),
            Err(_) if forgiving => Ok(None),
            Err(e) => Err(LoadError(format!(
                "{} line {}: not an event this learnact knows ({e}); it may come from a newer version",
                self.path.display(),
                self.line_no
            ))),
        }
    }
}

/// Read a finished (or momentarily complete) log.
pub fn read_log(path: &Path) -> Result<(Vec<EventRecord>, LogReader), LoadError> {
    let mut reader = LogReader::open(path)?;
    let records = reader.poll(false)?;
    Ok((records, reader))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::events::{Event, Phase};

    fn line(seq: u64, ev: Event) -> String {
        serde_json::to_string(&EventRecord { seq, time_ms: 1000 + seq, event: ev }).unwrap() + "\n"
    }

    fn tmp(name: &str, text: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("learnact-tui-test-{}-{name}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("events.jsonl");
        std::fs::write(&p, text).unwrap();
        p
    }

    #[test]
    fn truncated_last_line_is_skipped() {
        let mut text = line(0, Event::PhaseStarted { iteration: 0, phase: Phase::Create });
        text += &line(1, Event::PhaseStarted { iteration: 1, phase: Phase::Solve });
        text += r#"{"seq":2,"time_ms":1002,"type":"phase_sta"#;
        let p = tmp("trunc", &text);
        let mut r = LogReader::open(&p).unwrap();
        let recs = r.poll(true).unwrap();
        assert_eq!(recs.len(), 2);
        assert_eq!(recs[1].seq, 1);
    }

    #[test]
    fn follow_waits_for_the_rest_of_a_line() {
        let first = line(0, Event::PhaseStarted { iteration: 0, phase: Phase::Create });
        let second = line(1, Event::Notice { message: "hi".into() });
        let (a, b) = second.split_at(10);
        let p = tmp("follow", &(first.clone() + a));
        let mut r = LogReader::open(&p).unwrap();
        assert_eq!(r.poll(false).unwrap().len(), 1);
        std::fs::write(&p, first + a + b).unwrap();
        let more = r.poll(false).unwrap();
        assert_eq!(more.len(), 1);
        assert_eq!(more[0].event, Event::Notice { message: "hi".into() });
    }

    #[test]
    fn newer_schema_is_a_clear_error() {
        let text = r#"{"seq":0,"time_ms":1,"type":"run_started","schema":99,"run_id":"x"}"#.to_string() + "\n";
        let p = tmp("schema", &text);
        let err = read_log(&p).err().unwrap().to_string();
        assert!(err.contains("schema 99"), "{err}");
    }

    #[test]
    fn corrupt_middle_line_is_an_error() {
        let text = "garbage\n".to_string() + &line(1, Event::Notice { message: "x".into() });
        let p = tmp("corrupt", &text);
        assert!(read_log(&p).is_err());
    }
}
