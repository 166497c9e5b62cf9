//! The record/replay cache of model calls: one JSON line per finished call, keyed by what was
//! asked (model, messages, sampling parameters) and by where the call stands in the run (its
//! place: iteration, phase, candidate, episode, step; and its sample index), appended and synced
//! before the answer is used. A run that is killed and resumed finds every finished call here;
//! `--replay` runs from it alone, with no network. Because the place is part of the key, a new
//! iteration or a re-scoring that sends the same prompt asks the model again instead of being
//! answered with the earlier sample.
//!
//! Caches written before places were keyed hold records under the old key (without the place);
//! they are still found, so resuming or replaying such a run gives the answers it got then.

use std::collections::HashMap;
use std::fs::{File, OpenOptions};
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use super::types::{Completion, Message, Sampling, Usage};

/// What identifies a call: two calls with equal keys get the same answer from the cache.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CallKey<'a> {
    pub model: &'a str,
    pub messages: &'a [Message],
    pub sampling: &'a Sampling,
    /// Which of the K samples of the same request this is.
    pub sample: u32,
    /// Where the call stands in the run (the engine's scope of the call, e.g.
    /// `learn/2/1/try/0` or an episode's `ID/step/4`).
    pub place: &'a str,
    /// The grammar the reply was held to, if any (absent from the digest of a call without
    /// one, so keys written before grammars existed are found as before).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub grammar: Option<&'a super::types::Grammar>,
}

/// The key as caches before places were keyed wrote it.
#[derive(Serialize)]
struct UnplacedKey<'a> {
    model: &'a str,
    messages: &'a [Message],
    sampling: &'a Sampling,
    sample: u32,
}

fn digest_of<T: Serialize>(key: &T) -> String {
    // A key is strings and numbers, which always encode; the fallback only keeps this total.
    let json = serde_json::to_vec(key).unwrap_or_else(|e| format!("{e}").into_bytes());
    let hash = Sha256::digest(&json);
    hash.iter().take(16).map(|b| format!("{b:02x}")).collect()
}

impl CallKey<'_> {
    /// A stable hex digest of the key's canonical JSON.
    pub fn digest(&self) -> String {
        digest_of(self)
    }

    /// The digest a cache written before places were keyed filed this call under.
    fn unplaced_digest(&self) -> String {
        digest_of(&UnplacedKey { model: self.model, messages: self.messages, sampling: self.sampling, sample: self.sample })
    }
}

/// One recorded call.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Recorded {
    pub key: String,
    pub model: String,
    pub completion: Completion,
    pub usage: Usage,
    /// The call's place in the run; absent in records keyed without it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub place: Option<String>,
}

/// The cache file of a run.
pub struct ModelCache {
    path: PathBuf,
    entries: HashMap<String, Recorded>,
    file: File,
    /// Lines that could not be read when the file was opened (a call cut off by a kill).
    pub skipped_lines: usize,
    /// Whether the file holds records keyed without their place (written by an older version).
    has_unplaced: bool,
}

impl ModelCache {
    /// Opens (or creates) the cache at `path`, reading every complete line.
    pub fn open(path: &Path) -> std::io::Result<ModelCache> {
        let mut entries = HashMap::new();
        let mut skipped_lines = 0;
        let mut has_unplaced = false;
        if path.exists() {
            for line in BufReader::new(File::open(path)?).lines() {
                let line = line?;
                if line.trim().is_empty() {
                    continue;
                }
                match serde_json::from_str::<Recorded>(&line) {
                    Ok(r) => {
                        has_unplaced |= r.place.is_none();
                        entries.insert(r.key.clone(), r);
                    }
                    Err(_) => skipped_lines += 1,
                }
            }
        }
        let mut file = OpenOptions::new().create(true).append(true).open(path)?;
        // A line cut off by a kill must not run into the next record.
        if skipped_lines > 0 {
            file.write_all(b"\n")?;
        }
        Ok(ModelCache { path: path.to_path_buf(), entries, file, skipped_lines, has_unplaced })
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    pub fn len(&self) -> usize {
        self.entries.len()
    }

    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    pub fn get(&self, key: &CallKey) -> Option<&Recorded> {
        // Calls held to a grammar are newer than unplaced keys.
        let old = self.has_unplaced && key.grammar.is_none();
        self.entries.get(&key.digest()).or_else(|| if old { self.entries.get(&key.unplaced_digest()) } else { None })
    }

    /// Records a finished call durably (written and synced) before returning.
    pub fn put(&mut self, key: &CallKey, completion: Completion, usage: Usage) -> std::io::Result<&Recorded> {
        let digest = key.digest();
        let record = Recorded { key: digest.clone(), model: key.model.to_string(), completion, usage, place: Some(key.place.to_string()) };
        let mut line = serde_json::to_string(&record)?;
        line.push('\n');
        // Written and synced off the runtime's worker: a slow disk must not stall the other
        // lanes' streams.
        let file = &mut self.file;
        crate::shared::blocking::off_runtime(|| {
            file.write_all(line.as_bytes())?;
            file.sync_data()
        })?;
        Ok(self.entries.entry(digest).or_insert(record))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn key<'a>(messages: &'a [Message], sampling: &'a Sampling, sample: u32) -> CallKey<'a> {
        CallKey { model: "openai/gpt-4o", messages, sampling, sample, place: "learn/1/0/try/0", grammar: None }
    }

    #[test]
    fn keys_are_stable_and_tell_calls_apart() {
        let m = vec![Message::system("s"), Message::user("u")];
        let s = Sampling::default();
        let a = key(&m, &s, 0).digest();
        assert_eq!(a, key(&m, &s, 0).digest());
        assert_ne!(a, key(&m, &s, 1).digest(), "each sample has its own entry");
        let hot = Sampling { temperature: 0.7, ..Sampling::default() };
        assert_ne!(a, key(&m, &hot, 0).digest());
        let other = vec![Message::system("s"), Message::user("v")];
        assert_ne!(a, key(&other, &s, 0).digest());
        assert_ne!(a, CallKey { place: "learn/2/0/try/0", ..key(&m, &s, 0) }.digest(), "the same prompt in another iteration is another call");
        let g = crate::llm::Grammar { gbnf: "root ::= \"x\"".into(), field: crate::llm::GrammarField::Grammar };
        assert_ne!(a, CallKey { grammar: Some(&g), ..key(&m, &s, 0) }.digest(), "a reply held to a grammar is another call");
        assert_eq!(a.len(), 32);
    }

    #[test]
    fn a_cache_written_before_places_were_keyed_still_answers_its_calls() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("llm-cache.jsonl");
        let m = vec![Message::user("hello")];
        let s = Sampling::default();
        let old_key = key(&m, &s, 0).unplaced_digest();
        let old = format!("{{\"key\":\"{old_key}\",\"model\":\"openai/gpt-4o\",\"completion\":{{\"text\":\"hi\",\"finish_reason\":\"stop\"}},\"usage\":{{\"prompt_tokens\":3,\"completion_tokens\":1}}}}\n");
        std::fs::write(&path, old).unwrap();
        let c = ModelCache::open(&path).unwrap();
        assert_eq!(c.get(&key(&m, &s, 0)).unwrap().completion.text, "hi");
        assert_eq!(c.get(&CallKey { place: "anywhere", ..key(&m, &s, 0) }).unwrap().completion.text, "hi", "the old key has no place");
        assert!(c.get(&key(&m, &s, 1)).is_none());
        // A cache of this version answers a call at its own place only.
        let new_path = dir.path().join("new.jsonl");
        let mut fresh = ModelCache::open(&new_path).unwrap();
        fresh.put(&key(&m, &s, 0), Completion { text: "hey".into(), finish_reason: None }, Usage::default()).unwrap();
        let fresh = ModelCache::open(&new_path).unwrap();
        assert_eq!(fresh.get(&key(&m, &s, 0)).unwrap().place.as_deref(), Some("learn/1/0/try/0"));
        assert!(fresh.get(&CallKey { place: "learn/2/0/try/0", ..key(&m, &s, 0) }).is_none());
    }

    #[test]
    fn records_written_before_usage_had_a_source_still_load() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("llm-cache.jsonl");
        let m = vec![Message::user("hello")];
        let s = Sampling::default();
        let digest = key(&m, &s, 0).unplaced_digest();
        let old = format!("{{\"key\":\"{digest}\",\"model\":\"openai/gpt-4o\",\"completion\":{{\"text\":\"hi\",\"finish_reason\":\"stop\"}},\"usage\":{{\"prompt_tokens\":3,\"completion_tokens\":1}}}}\n");
        std::fs::write(&path, old).unwrap();
        let c = ModelCache::open(&path).unwrap();
        assert_eq!(c.skipped_lines, 0);
        let hit = c.get(&key(&m, &s, 0)).unwrap();
        assert_eq!(hit.usage, Usage { prompt_tokens: 3, completion_tokens: 1, ..Usage::default() });
        assert!(hit.usage.source.is_reported());
    }

    #[test]
    fn survives_reopening_and_a_line_cut_off_by_a_kill() {
        let dir = std::env::temp_dir().join(format!("learnact-cache-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("llm-cache.jsonl");
        let _ = std::fs::remove_file(&path);
        let m = vec![Message::user("hello")];
        let s = Sampling::default();
        {
            let mut c = ModelCache::open(&path).unwrap();
            assert!(c.get(&key(&m, &s, 0)).is_none());
            c.put(
                &key(&m, &s, 0),
                Completion { text: "hi".into(), finish_reason: Some("stop".into()) },
                Usage { prompt_tokens: 3, completion_tokens: 1, ..Usage::default() },
            )
            .unwrap();
        }
        // A kill in the middle of writing the next record.
        std::fs::OpenOptions::new().append(true).open(&path).unwrap().write_all(b"{\"key\":\"abc\",\"mod").unwrap();
        let mut c = ModelCache::open(&path).unwrap();
        assert_eq!(c.skipped_lines, 1);
        assert_eq!(c.get(&key(&m, &s, 0)).unwrap().completion.text, "hi");
        c.put(&key(&m, &s, 1), Completion { text: "hey".into(), finish_reason: None }, Usage::default()).unwrap();
        let c = ModelCache::open(&path).unwrap();
        assert_eq!(c.len(), 2);
        assert_eq!(c.get(&key(&m, &s, 1)).unwrap().completion.text, "hey");
        std::fs::remove_dir_all(&dir).ok();
    }
}
