//! Sharded benches as a batch scheduler runs them, through the binary: a shard stopped part-way
//! is refused by its number and then resumed, the shards merge into the unsharded table byte for
//! byte, a shard's own table shows no figure for what it did not run, the names `--out` writes,
//! the order `--help` states, and (opt-in) the README's job array on a real Slurm.

use std::path::{Path, PathBuf};
use std::process::Output;

use super::support::{fresh_dir, has_program, run_learnact as run};

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn ok(out: &Output) -> String {
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8_lossy(&out.stderr).to_string()
}

const BENCH: [&str; 8] = ["--env", "blockworld,gripper", "--methods", "act,codeaspolicy", "--model", "scripted", "--seeds", "1"];

fn bench(extra: &[&str]) -> Output {
    let mut args = vec!["bench"];
    args.extend(BENCH);
    args.extend(extra);
    run(&args)
}

fn read(p: PathBuf) -> Vec<u8> {
    std::fs::read(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

#[test]
fn a_shard_stopped_part_way_is_refused_by_number_then_resumes_and_merges_into_the_unsharded_table() {
    let root = fresh_dir("shards", "resume");
    ok(&bench(&["--runs-dir", s(&root.join("whole")), "--out", s(&root.join("whole.md"))]));
    let (shard0, shard1) = (root.join("shard-0"), root.join("shard-1"));
    ok(&bench(&["--shard", "0/2", "--runs-dir", s(&shard0)]));
    // Shard 1 runs blockworld codeaspolicy, then gripper codeaspolicy (environment × method ×
    // seed, every second one); a file where its second run's folder goes stops it there.
    std::fs::create_dir_all(&shard1).unwrap();
    let blocker = shard1.join("gripper-codeaspolicy-s0");
    std::fs::write(&blocker, "").unwrap();
    assert!(!bench(&["--shard", "1/2", "--runs-dir", s(&shard1)]).status.success());
    let merge = |out: &Path| run(&["bench", "--merge", s(out), s(&shard0), s(&shard1)]);
    let refused = merge(&root.join("early.md"));
    assert!(!refused.status.success());
    let err = String::from_utf8_lossy(&refused.stderr);
    assert_eq!(
        err.trim_end(),
        format!(
            "learnact: error: shard 1/2 ({}) is not finished: 1 of its 2 runs is missing (gripper codeaspolicy seed 0); run it again with the same command (it picks up its finished runs), then merge",
            shard1.display()
        )
    );
    assert!(!root.join("early.md").exists());

    std::fs::remove_file(&blocker).unwrap();
    let again = ok(&bench(&["--shard", "1/2", "--runs-dir", s(&shard1)]));
    assert!(again.contains("blockworld codeaspolicy seed 0: finished earlier in "), "{again}");
    assert!(!again.contains("gripper codeaspolicy seed 0: finished earlier"), "{again}");
    ok(&merge(&root.join("merged.md")));
    for ext in ["md", "csv", "json"] {
        let (merged, whole) = (read(root.join(format!("merged.{ext}"))), read(root.join(format!("whole.{ext}"))));
        assert!(merged == whole, "merged.{ext} differs from whole.{ext}:\n{}\n{}", String::from_utf8_lossy(&merged), String::from_utf8_lossy(&whole));
    }
}

#[test]
fn a_shard_table_shows_no_figure_for_methods_other_shards_run() {
    let root = fresh_dir("shards", "table");
    let dir = root.join("shard-0");
    // Shard 0/2 runs act on both environments and no codeaspolicy.
    let out = bench(&["--shard", "0/2", "--runs-dir", s(&dir), "--out", s(&root.join("plain.md"))]);
    ok(&out);
    let table = String::from_utf8(read(dir.join("table.md"))).unwrap();
    assert!(table.contains("\n| codeaspolicy | – | – | – |\n"), "{table}");
    assert!(table.contains("\nShard 0/2 of the bench: 2 of its 4 runs."), "{table}");
    assert_eq!(String::from_utf8_lossy(&out.stdout).trim_end(), table.trim_end());
    // `--out plain.md` names the CSV and JSON beside it plain.csv and plain.json.
    assert_eq!(read(root.join("plain.md")), table.as_bytes());
    assert!(String::from_utf8(read(root.join("plain.csv"))).unwrap().starts_with("method,env,model,runs,"));
    assert_eq!(read(root.join("plain.json")), read(dir.join("table.json")));
    assert!(!root.join("plain.md.csv").exists());
}

#[test]
fn bench_help_states_the_order_the_runs_are_made_in() {
    let out = run(&["bench", "--help"]);
    let help = String::from_utf8_lossy(&out.stdout).split_whitespace().collect::<Vec<_>>().join(" ");
    assert!(help.contains("(environment × method × seed) order"), "{help}");
    assert!(!help.contains("method × environment"), "{help}");
}

/// The README's Slurm example on a real Slurm (`scripts/slurm-bench-check.sh`): needs `sbatch`
/// and a controller that answers, so it is opt-in.
#[test]
#[ignore = "opt-in: needs a running Slurm; cargo test --test all slurm -- --ignored"]
fn the_readme_job_array_on_a_real_slurm_merges_into_the_unsharded_table() {
    assert!(has_program("sbatch"), "the Slurm check needs sbatch on PATH and a running Slurm (see docs/measurements/slurm.md)");
    let work = fresh_dir("shards", "slurm");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("scripts/slurm-bench-check.sh");
    let out = std::process::Command::new(&script).arg(&work).env("LEARNACT", env!("CARGO_BIN_EXE_learnact")).output().unwrap();
    let said = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "{said}");
    assert!(said.contains("table.md: byte-identical to the unsharded bench's"), "{said}");
    assert!(said.contains("== all checks passed"), "{said}");
}
