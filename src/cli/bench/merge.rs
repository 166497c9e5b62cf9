//! `bench --merge`: the runs folders of a bench's shards combined into one table.

use std::path::{Path, PathBuf};

use anyhow::{bail, Context as _, Result};

use super::record::{BenchRecord, RunOutcome, RECORD};
use super::table::{cells_from, publish};

/// "a, b, c and 2 more": the first few of a list for one sentence.
fn first_few<T: std::fmt::Display>(items: &[T]) -> String {
    let shown: Vec<String> = items.iter().take(3).map(|i| i.to_string()).collect();
    match items.len() {
        n if n > 3 => format!("{} and {} more", shown.join(", "), n - 3),
        _ => shown.join(", "),
    }
}

/// Reads a folder's `bench.json` and refuses one whose runs are not all done.
fn finished_record(dir: &Path) -> Result<BenchRecord> {
    let path = dir.join(RECORD);
    if !dir.is_dir() {
        bail!("{} is not a folder; --merge OUT DIR... takes the --runs-dir folders of a bench or its shards", dir.display());
    }
    let text = match std::fs::read_to_string(&path) {
        Ok(text) => text,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            bail!(
                "{} holds no {RECORD}: no bench has started there (a shard still waiting to run?), or it is not a bench's runs folder (--runs-dir)",
                dir.display()
            )
        }
        Err(e) => return Err(e).with_context(|| format!("cannot read {}", path.display())),
    };
    let record: BenchRecord = serde_json::from_str(&text).with_context(|| format!("malformed {}", path.display()))?;
    let unfinished = record.unfinished();
    if !unfinished.is_empty() {
        let which = match record.shard {
            Some(s) => format!("shard {}/{} ({})", s.index, s.count, dir.display()),
            None => format!("the bench in {}", dir.display()),
        };
        let (n, of) = (unfinished.len(), record.planned.len());
        let are = if n == 1 { "is" } else { "are" };
        let runs = if of == 1 { "run" } else { "runs" };
        bail!(
            "{which} is not finished: {n} of its {of} {runs} {are} missing ({}); run it again with the same command (it picks up its finished runs), then merge",
            first_few(&unfinished)
        );
    }
    Ok(record)
}

/// `bench --merge OUT DIR...`: the runs folders of a bench's shards (or of benches over other
/// environments with the same methods and seeds) into the table one bench would print.
pub fn merge(out: &Path, dirs: &[PathBuf]) -> Result<()> {
    let mut records: Vec<(PathBuf, BenchRecord)> = Vec::new();
    for dir in dirs {
        let record = finished_record(dir)?;
        if let Some((first_dir, first)) = records.first() {
            if (&first.methods, first.seeds) != (&record.methods, record.seeds) {
                bail!("{} is a bench of other methods or seeds than {}", dir.display(), first_dir.display());
            }
        }
        records.push((dir.clone(), record));
    }
    let Some((_, first)) = records.first() else { bail!("--merge needs OUT and at least one DIR") };
    let methods = first.methods.clone();
    // Shards of one bench share its environments and setup; each bench must be complete.
    let mut envs: Vec<String> = Vec::new();
    let mut runs: Vec<RunOutcome> = Vec::new();
    struct Group<'a> {
        dir: &'a Path,
        record: &'a BenchRecord,
        seen: Vec<(u64, &'a Path)>,
    }
    let mut groups: Vec<Group> = Vec::new();
    for (dir, record) in &records {
        match groups.iter_mut().find(|g| g.record.envs == record.envs) {
            Some(g) if g.record.shard.map(|s| s.count) != record.shard.map(|s| s.count) => {
                bail!("{} was split into another number of shards than {}, a folder of the same bench", dir.display(), g.dir.display())
            }
            Some(g) => {
                let Some(s) = record.shard else { bail!("{} holds a whole bench of the same environments as {}", dir.display(), g.dir.display()) };
                if let Some((_, other)) = g.seen.iter().find(|(i, _)| *i == s.index) {
                    bail!("shard {}/{} is given twice: {} and {}", s.index, s.count, other.display(), dir.display());
                }
                if let Some((key, theirs)) = record.setup.iter().find(|(k, v)| g.record.setup.get(*k).is_some_and(|mine| mine != *v)) {
                    let mine = &g.record.setup[key];
                    bail!("{} is a shard of another bench than {} ({key}: {theirs}, not {mine})", dir.display(), g.dir.display());
                }
                g.seen.push((s.index, dir));
            }
            None => groups.push(Group { dir, record, seen: record.shard.map(|s| vec![(s.index, dir.as_path())]).unwrap_or_default() }),
        }
        for e in &record.envs {
            if !envs.contains(e) {
                envs.push(e.clone());
            }
        }
        for r in &record.runs {
            if runs.iter().any(|x| (&x.env, &x.method, x.seed) == (&r.env, &r.method, r.seed)) {
                bail!("the run {} {} seed {} is in more than one of the folders", r.env, r.method, r.seed);
            }
            runs.push(r.clone());
        }
    }
    for g in &groups {
        if let Some(n) = g.record.shard.map(|s| s.count) {
            let missing: Vec<String> = (0..n).filter(|i| !g.seen.iter().any(|(s, _)| s == i)).map(|i| format!("{i}/{n}")).collect();
            if !missing.is_empty() {
                let (shards, are) = if missing.len() == 1 { ("shard", "is") } else { ("shards", "are") };
                bail!(
                    "{shards} {} of the bench over {} {are} missing (its shard {} is {}); give every shard's folder",
                    first_few(&missing),
                    g.record.envs.join(", "),
                    g.seen[0].0,
                    g.seen[0].1.display()
                );
            }
        }
    }
    let cells = cells_from(&runs, &envs, &methods);
    publish(&cells, &envs, &methods, None, Some(out), None)
}

#[cfg(test)]
mod tests {
    use std::collections::BTreeMap;

    use super::*;
    use crate::cli::bench::record::RunKey;
    use crate::cli::bench::shard::{parse_shard, Shard};

    fn record(dir: &Path, envs: &[&str], shard: Option<(u64, u64)>, runs: &[(&str, u64, f64)]) {
        std::fs::create_dir_all(dir).unwrap();
        let record = BenchRecord {
            envs: envs.iter().map(|e| e.to_string()).collect(),
            methods: vec!["act".into()],
            seeds: 2,
            shard: shard.map(|(index, count)| Shard { index, count }),
            planned: Vec::new(),
            setup: BTreeMap::new(),
            runs: runs
                .iter()
                .map(|&(env, seed, success)| RunOutcome {
                    env: env.into(),
                    method: "act".into(),
                    seed,
                    model: "m".into(),
                    success,
                    progress: 1.0,
                    budget_stopped: false,
                    grammar_plain: env == "barman",
                })
                .collect(),
        };
        std::fs::write(dir.join(RECORD), serde_json::to_vec(&record).unwrap()).unwrap();
    }

    #[test]
    fn merging_joins_shards_and_benches_of_other_environments() {
        let root = std::env::temp_dir().join(format!("learnact-merge-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        record(&root.join("a0"), &["gripper"], Some((0, 2)), &[("gripper", 0, 1.0)]);
        record(&root.join("a1"), &["gripper"], Some((1, 2)), &[("gripper", 1, 0.0)]);
        record(&root.join("b"), &["barman"], None, &[("barman", 0, 0.5), ("barman", 1, 0.5)]);
        let out = root.join("t.md");
        merge(&out, &[root.join("a0"), root.join("a1"), root.join("b")]).unwrap();
        let t = std::fs::read_to_string(&out).unwrap();
        assert!(t.contains("| method | gripper | barman | average |"), "{t}");
        assert!(t.contains("| act | 50.0 ± 70.7 / 100.0 ± 0.0 | 50.0 ± 0.0 / 100.0 ± 0.0 ‡ | 50.0 / 100.0 |"), "{t}");
        assert!(t.contains("‡ 2 run(s) asked for the action grammar, but the agent's server refused or ignored it"), "{t}");
        let e = merge(&out, &[root.join("a0"), root.join("b")]).unwrap_err().to_string();
        assert!(e.contains("shard 1/2 of the bench over gripper is missing (its shard 0 is "), "{e}");
        let e = merge(&out, &[root.join("a0"), root.join("a1"), root.join("a1")]).unwrap_err().to_string();
        assert!(e.starts_with("shard 1/2 is given twice: "), "{e}");
        let e = merge(&out, &[root.join("b"), root.join("b")]).unwrap_err().to_string();
        assert!(e.contains("whole bench of the same environments"), "{e}");
        assert!(parse_shard("2/2").is_err() && parse_shard("x").is_err());
        assert_eq!(parse_shard("1/4"), Ok(Shard { index: 1, count: 4 }));
    }

    fn temp(name: &str) -> PathBuf {
        let root = std::env::temp_dir().join(format!("learnact-bench-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        root
    }

    fn rewrite(dir: &Path, change: impl FnOnce(&mut BenchRecord)) {
        let mut r: BenchRecord = serde_json::from_str(&std::fs::read_to_string(dir.join(RECORD)).unwrap()).unwrap();
        change(&mut r);
        std::fs::write(dir.join(RECORD), serde_json::to_vec(&r).unwrap()).unwrap();
    }

    #[test]
    fn an_unfinished_shard_is_refused_by_its_number_and_missing_runs() {
        let root = temp("unfinished");
        record(&root.join("a0"), &["gripper"], Some((0, 2)), &[("gripper", 0, 1.0)]);
        record(&root.join("a1"), &["gripper"], Some((1, 2)), &[]);
        let key = |seed| RunKey { env: "gripper".into(), method: "act".into(), seed };
        rewrite(&root.join("a0"), |r| r.planned = vec![key(0)]);
        rewrite(&root.join("a1"), |r| r.planned = vec![key(1)]);
        let e = merge(&root.join("t.md"), &[root.join("a0"), root.join("a1")]).unwrap_err().to_string();
        let a1 = root.join("a1");
        assert_eq!(
            e,
            format!(
                "shard 1/2 ({}) is not finished: 1 of its 1 run is missing (gripper act seed 1); run it again with the same command (it picks up its finished runs), then merge",
                a1.display()
            )
        );
        let e = merge(&root.join("t.md"), &[root.join("a0"), root.join("nowhere")]).unwrap_err().to_string();
        assert!(e.contains("nowhere is not a folder"), "{e}");
        std::fs::create_dir_all(root.join("empty")).unwrap();
        let e = merge(&root.join("t.md"), &[root.join("a0"), root.join("empty")]).unwrap_err().to_string();
        assert!(e.contains("holds no bench.json: no bench has started there"), "{e}");
    }

    #[test]
    fn a_shard_of_another_bench_is_refused_with_what_differs() {
        let root = temp("foreign");
        record(&root.join("a0"), &["gripper"], Some((0, 2)), &[("gripper", 0, 1.0)]);
        record(&root.join("b1"), &["gripper"], Some((1, 2)), &[("gripper", 1, 1.0)]);
        let model = |m: &str| BTreeMap::from([("agent model".to_string(), m.to_string())]);
        rewrite(&root.join("a0"), |r| r.setup = model("scripted"));
        rewrite(&root.join("b1"), |r| r.setup = model("openai/gpt-4o"));
        let e = merge(&root.join("t.md"), &[root.join("a0"), root.join("b1")]).unwrap_err().to_string();
        assert!(e.contains("b1 is a shard of another bench than"), "{e}");
        assert!(e.ends_with("(agent model: openai/gpt-4o, not scripted)"), "{e}");
        rewrite(&root.join("b1"), |r| r.setup = model("scripted"));
        merge(&root.join("t.md"), &[root.join("a0"), root.join("b1")]).unwrap();
    }
}
