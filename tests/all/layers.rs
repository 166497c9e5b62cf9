//! The layers of `src/` point one way: `cli → (tui, mcp) → learn → agent → (llm, python, run) → env →
//! shared`. The test reads every source file, resolves each `crate::…`, `super::…`, `self::…`
//! and child-module path to the module it names, and fails on a reference that goes up the
//! list or sideways within a row, printing every offending file and path. It also checks that
//! the files of every folder do not import each other in a circle (types two files need live
//! below both), except for the groups listed in `ALLOWED_CIRCLES` with the reason.
//!
//! The reading is textual (comments and literals blanked out, inline `mod` blocks tracked), which
//! is enough for code written the way this crate is: paths, not macros that build paths.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// From the top down; a file may refer only to rows below its own.
const LAYERS: &[&[&str]] = &[&["cli"], &["tui", "mcp"], &["learn"], &["agent"], &["llm", "python", "run"], &["env"], &["shared"]];

/// The groups of files that still import each other in a circle, each as the check finds it
/// (every file of a group reaches every other), and why. A new group, or a group that gains or
/// loses a file, fails; so does one that is gone and still listed. Most are an item of a
/// `mod.rs` that a file inside uses while the `mod.rs` uses that file: the item belongs in a file
/// below both (issue 29, "no loop between files of a folder"), left for a later step.
const ALLOWED_CIRCLES: &[(&str, &str, &str)] = &[
    ("env", "mod.rs, query.rs", "query.rs uses the Value and ParamSpec types of env/mod.rs, which re-exports the query types"),
    ("env/pddl", "env.rs, mod.rs", "env.rs uses PddlError and the world's constructor of pddl/mod.rs, which re-exports PddlEnv"),
    (
        "learn",
        "context.rs, episode.rs, fork.rs, given.rs, library.rs, score.rs, settings.rs",
        "the Context holds the settings, the fork's start and the given library, whose files read the Context back (Ablation and GivenLibrary belong below both)",
    ),
    (
        "llm",
        "cache.rs, config.rs, limits.rs, mod.rs, model_id.rs, provider.rs, retry.rs, tokens.rs, types.rs",
        "llm/mod.rs re-exports the types its files share, and types.rs names the retry and turn sentences of provider.rs and retry.rs",
    ),
    ("llm/scripted", "answers.rs, mod.rs", "answers.rs reads the prompt key of scripted/mod.rs, which calls the answers"),
    ("tui", "config.rs, mod.rs, runtime.rs", "tui/mod.rs defines UiOptions and the run's sources, which config.rs and runtime.rs take"),
    (
        "tui/screens",
        "candidates.rs, compare.rs, episodes.rs, history.rs, home.rs, library.rs, mod.rs, model_log.rs, results.rs",
        "every screen implements the Component trait and the list block of screens/mod.rs, which lists the screens",
    ),
];

fn rank(top: &str) -> Option<usize> {
    LAYERS.iter().position(|row| row.contains(&top))
}

struct SourceFile {
    /// Relative to `src/`, with `/` separators.
    rel: String,
    /// The module path the file defines: `env/alfworld/game.rs` → `env::alfworld::game`.
    module: Vec<String>,
    code: String,
}

fn source_files() -> Vec<SourceFile> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut paths = Vec::new();
    collect_rs(&src, &mut paths);
    paths.sort();
    paths
        .into_iter()
        .map(|p| {
            let rel = p.strip_prefix(&src).unwrap().to_string_lossy().replace('\\', "/");
            let mut module: Vec<String> = rel.trim_end_matches(".rs").split('/').map(str::to_string).collect();
            if module.last().is_some_and(|m| m == "mod") {
                module.pop();
            }
            let text = std::fs::read_to_string(&p).unwrap();
            SourceFile { rel, module, code: code_only(&text) }
        })
        .collect()
}

fn collect_rs(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            collect_rs(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The text with comments removed and the insides of string and char literals blanked, so
/// that neither a doc sentence nor a `"{"` in a format string is read as code.
fn code_only(src: &str) -> String {
    let c: Vec<char> = src.chars().collect();
    let ident = |ch: char| ch.is_alphanumeric() || ch == '_';
    let mut out = String::with_capacity(src.len());
    let mut i = 0;
    while i < c.len() {
        let next = c.get(i + 1).copied();
        match c[i] {
            '/' if next == Some('/') => {
                while i < c.len() && c[i] != '\n' {
                    i += 1;
                }
            }
            '/' if next == Some('*') => {
                let mut depth = 0;
                while i < c.len() {
                    if c[i] == '/' && c.get(i + 1) == Some(&'*') {
                        depth += 1;
                        i += 2;
                    } else if c[i] == '*' && c.get(i + 1) == Some(&'/') {
                        depth -= 1;
                        i += 2;
                        if depth == 0 {
                            break;
                        }
                    } else {
                        i += 1;
                    }
                }
            }
            'r' if matches!(next, Some('"') | Some('#')) && (i == 0 || !ident(c[i - 1]) || (c[i - 1] == 'b' && (i < 2 || !ident(c[i - 2])))) => {
                let mut j = i + 1;
                let mut hashes = 0;
                while c.get(j) == Some(&'#') {
                    hashes += 1;
                    j += 1;
                }
                if c.get(j) != Some(&'"') {
                    out.push('r');
                    i += 1;
                    continue;
                }
                j += 1;
                while j < c.len() && !(c[j] == '"' && (0..hashes).all(|h| c.get(j + 1 + h) == Some(&'#'))) {
                    j += 1;
                }
                i = j + 1 + hashes;
                out.push_str("\"\"");
            }
            '"' => {
                i += 1;
                while i < c.len() && c[i] != '"' {
                    i += if c[i] == '\\' { 2 } else { 1 };
                }
                i += 1;
                out.push_str("\"\"");
            }
            '\'' if next == Some('\\') => {
                i += 2;
                while i < c.len() && c[i] != '\'' {
                    i += 1;
                }
                i += 1;
                out.push_str("' '");
            }
            '\'' if c.get(i + 2) == Some(&'\'') => {
                i += 3;
                out.push_str("' '");
            }
            ch => {
                out.push(ch);
                i += 1;
            }
        }
    }
    out
}

#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Ident(String),
    Path,
    Open,
    Close,
    Comma,
    Semi,
    Other,
}

fn tokens(code: &str) -> Vec<Tok> {
    let c: Vec<char> = code.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < c.len() {
        let ch = c[i];
        if ch.is_alphabetic() || ch == '_' {
            let start = i;
            while i < c.len() && (c[i].is_alphanumeric() || c[i] == '_') {
                i += 1;
            }
            out.push(Tok::Ident(c[start..i].iter().collect()));
            continue;
        }
        if ch == ':' && c.get(i + 1) == Some(&':') {
            out.push(Tok::Path);
            i += 2;
            continue;
        }
        match ch {
            '{' => out.push(Tok::Open),
            '}' => out.push(Tok::Close),
            ',' => out.push(Tok::Comma),
            ';' => out.push(Tok::Semi),
            c if c.is_whitespace() => {}
            _ => out.push(Tok::Other),
        }
        i += 1;
    }
    out
}

/// Reads the path that starts at `toks[*i]` (its first segment), expanding `{a, b::c}` groups,
/// and returns every full path it names; `*` and `self` end a path at its prefix.
fn read_paths(toks: &[Tok], i: &mut usize) -> Vec<Vec<String>> {
    let mut prefix: Vec<String> = Vec::new();
    while let Some(t) = toks.get(*i) {
        match t {
            Tok::Ident(name) if name != "self" || prefix.is_empty() => {
                prefix.push(name.clone());
                *i += 1;
            }
            Tok::Ident(_) => {
                *i += 1;
                return vec![prefix];
            }
            Tok::Open => {
                *i += 1;
                let mut out = Vec::new();
                loop {
                    match toks.get(*i) {
                        None => return out,
                        Some(Tok::Close) => {
                            *i += 1;
                            return out;
                        }
                        Some(Tok::Comma) => *i += 1,
                        Some(Tok::Ident(_)) | Some(Tok::Open) => {
                            for rest in read_paths(toks, i) {
                                let mut p = prefix.clone();
                                // `{self, …}` names the prefix itself.
                                p.extend(rest.into_iter().filter(|s| s != "self"));
                                out.push(p);
                            }
                        }
                        Some(_) => {
                            out.push(prefix.clone());
                            *i += 1;
                        }
                    }
                }
            }
            _ => return vec![prefix],
        }
        if toks.get(*i) == Some(&Tok::Path) {
            *i += 1;
        } else {
            return vec![prefix];
        }
    }
    vec![prefix]
}

/// Every module path a file refers to, resolved to an absolute path from the crate root.
fn references(file: &SourceFile) -> BTreeSet<Vec<String>> {
    let toks = tokens(&file.code);
    // Child modules declared in the file (`mod game;`): bare `game::…` paths resolve to them.
    let children: BTreeSet<String> = toks
        .windows(3)
        .filter_map(|w| match w {
            [Tok::Ident(m), Tok::Ident(name), Tok::Semi] if m == "mod" => Some(name.clone()),
            _ => None,
        })
        .collect();
    let mut out = BTreeSet::new();
    // Inline `mod name { … }` blocks: their names and the brace depth they opened at.
    let mut inline: Vec<(String, usize)> = Vec::new();
    let mut depth = 0usize;
    let mut i = 0;
    while i < toks.len() {
        match &toks[i] {
            Tok::Open => depth += 1,
            Tok::Close => {
                depth = depth.saturating_sub(1);
                if inline.last().is_some_and(|(_, d)| *d == depth) {
                    inline.pop();
                }
            }
            Tok::Ident(m) if m == "mod" => {
                if let (Some(Tok::Ident(name)), Some(Tok::Open)) = (toks.get(i + 1), toks.get(i + 2)) {
                    inline.push((name.clone(), depth));
                    depth += 1;
                    i += 3;
                    continue;
                }
            }
            Tok::Ident(start) => {
                let after_path = i > 0 && toks[i - 1] == Tok::Path;
                let is_start = matches!(start.as_str(), "crate" | "super" | "self") || children.contains(start);
                if !after_path && is_start && toks.get(i + 1) == Some(&Tok::Path) {
                    let mut here: Vec<String> = file.module.clone();
                    here.extend(inline.iter().map(|(n, _)| n.clone()));
                    let mut j = i;
                    for path in read_paths(&toks, &mut j) {
                        if let Some(abs) = resolve(&here, &path) {
                            out.insert(abs);
                        }
                    }
                    i = j;
                    continue;
                }
            }
            _ => {}
        }
        i += 1;
    }
    out
}

fn resolve(here: &[String], path: &[String]) -> Option<Vec<String>> {
    let mut at: Vec<String> = here.to_vec();
    let mut rest = path;
    match path.first()?.as_str() {
        "crate" => {
            at.clear();
            rest = &path[1..];
        }
        "self" => rest = &path[1..],
        "super" => {
            while rest.first().is_some_and(|s| s == "super") {
                at.pop()?;
                rest = &rest[1..];
            }
        }
        _ => {}
    }
    at.extend(rest.iter().cloned());
    Some(at)
}

fn is_exempt(file: &SourceFile) -> bool {
    file.rel == "lib.rs" || file.rel == "main.rs"
}

/// Every reference of `files` against the layer order, as a line naming the file and path.
fn layer_offences(files: &[SourceFile]) -> Vec<String> {
    let mut offences = Vec::new();
    for file in files.iter().filter(|f| !is_exempt(f)) {
        let top = &file.module[0];
        let Some(own) = rank(top) else {
            offences.push(format!("src/{}: the folder '{top}' is in no layer of tests/all/layers.rs", file.rel));
            continue;
        };
        for abs in references(file) {
            let Some(target) = abs.first() else { continue };
            if target == top {
                continue;
            }
            match rank(target) {
                Some(r) if r > own => {}
                Some(_) => offences.push(format!("src/{} ({top}) refers to {} ({target} is not below {top})", file.rel, abs.join("::"))),
                None => {}
            }
        }
    }
    offences
}

#[test]
fn every_reference_points_down_the_layers() {
    let offences = layer_offences(&source_files());
    assert!(offences.is_empty(), "references against the layer order cli → tui → learn → agent → (llm, python, run) → env → shared:\n{}", offences.join("\n"));
}

fn synthetic(rel: &str, code: &str) -> SourceFile {
    let mut module: Vec<String> = rel.trim_end_matches(".rs").split('/').map(str::to_string).collect();
    if module.last().is_some_and(|m| m == "mod") {
        module.pop();
    }
    SourceFile { rel: rel.into(), module, code: code_only(code) }
}

#[test]
fn upward_and_sideways_references_are_reported() {
    let files = [
        synthetic("run/events.rs", "use crate::llm::types::Message;\nuse crate::shared::Library;"),
        synthetic("env/mod.rs", "fn f() { crate::learn::run(); }"),
        synthetic("agent/mod.rs", "use crate::{env::Value, tui};"),
        synthetic("lib.rs", "pub use crate::cli::main;"),
    ];
    assert_eq!(
        layer_offences(&files),
        [
            "src/run/events.rs (run) refers to llm::types::Message (llm is not below run)",
            "src/env/mod.rs (env) refers to learn::run (learn is not below env)",
            "src/agent/mod.rs (agent) refers to tui (tui is not below agent)",
        ]
    );
}

#[test]
fn the_reader_resolves_groups_super_and_children() {
    let file = synthetic(
        "env/alfworld/goal.rs",
        "use crate::{run::events::Event, llm};\nuse super::{entities::Kind, error};\n// crate::tui::App\nlet s = \"crate::cli\";\nmod tests { use super::*; }\n",
    );
    let refs: Vec<String> = references(&file).into_iter().map(|p| p.join("::")).collect();
    assert_eq!(refs, ["env::alfworld::entities::Kind", "env::alfworld::error", "env::alfworld::goal", "llm", "run::events::Event"]);
}

/// A circle among the files directly inside `folder`, as `a.rs → b.rs → a.rs`. A path to an
/// item of the folder's `mod.rs` is an edge to `mod.rs`, as is any path into the folder that
/// names no file of it; a path into a folder inside it is an edge to that folder.
/// The files directly inside `folder` (with its folders as nodes) and their imports of each other.
fn folder_graph(files: &[SourceFile], folder: &[&str]) -> (BTreeSet<String>, BTreeMap<String, BTreeSet<String>>) {
    let prefix = format!("{}/", folder.join("/"));
    let inside: Vec<&SourceFile> = files.iter().filter(|f| f.rel.starts_with(&prefix) && f.rel.matches('/').count() == folder.len()).collect();
    let name = |f: &SourceFile| if f.module.len() == folder.len() { "mod".to_string() } else { f.module[folder.len()].clone() };
    let mut names: BTreeSet<String> = inside.iter().map(|f| name(f)).collect();
    // A folder inside is one node with no edges of its own here: its files are checked as a
    // folder of their own, and what they import of this folder points back up.
    names.extend(files.iter().filter_map(|f| f.rel.strip_prefix(&prefix)).filter_map(|rest| rest.split_once('/').map(|(sub, _)| sub.to_string())));
    let mut edges: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for file in &inside {
        let from = name(file);
        for abs in references(file) {
            if abs.len() < folder.len() || abs.iter().zip(folder.iter()).any(|(a, b)| a != b) {
                continue;
            }
            let to = match abs.get(folder.len()) {
                Some(s) if names.contains(s) && s != "mod" => s.clone(),
                _ => "mod".to_string(),
            };
            if to != from {
                edges.entry(from.clone()).or_default().insert(to);
            }
        }
    }
    (names, edges)
}

fn folder_cycle(files: &[SourceFile], folder: &[&str]) -> Option<String> {
    let (names, edges) = folder_graph(files, folder);
    find_cycle(&names, &edges).map(|cycle| cycle.iter().map(|n| format!("{n}.rs")).collect::<Vec<_>>().join(" → "))
}

/// Every group of files of `folder` that import each other in a circle (each file of a group
/// reaches every other), as `a.rs, b.rs, mod.rs`: unlike one circle, these do not hide each other.
fn folder_circles(files: &[SourceFile], folder: &[&str]) -> Vec<String> {
    let (names, edges) = folder_graph(files, folder);
    let reach = |from: &str| {
        let mut seen = BTreeSet::new();
        let mut todo = vec![from.to_string()];
        while let Some(n) = todo.pop() {
            for m in edges.get(&n).into_iter().flatten() {
                if seen.insert(m.clone()) {
                    todo.push(m.clone());
                }
            }
        }
        seen
    };
    let reached: BTreeMap<&String, BTreeSet<String>> = names.iter().map(|n| (n, reach(n))).collect();
    let mut groups: BTreeSet<Vec<String>> = BTreeSet::new();
    for n in &names {
        if !reached[n].contains(n) {
            continue;
        }
        let group: Vec<String> = names.iter().filter(|m| reached[n].contains(*m) && reached[*m].contains(n)).map(|m| format!("{m}.rs")).collect();
        groups.insert(group);
    }
    groups.into_iter().map(|g| g.join(", ")).collect()
}

/// Every folder of `src/` that holds files, as module paths (`["env", "pddl"]`).
fn folders(files: &[SourceFile]) -> BTreeSet<Vec<String>> {
    files.iter().filter_map(|f| f.rel.rsplit_once('/').map(|(dir, _)| dir.split('/').map(str::to_string).collect())).collect()
}

#[test]
fn no_folders_files_import_each_other_in_a_circle() {
    let files = source_files();
    let mut problems = Vec::new();
    for folder in folders(&files) {
        let name = folder.join("/");
        let parts: Vec<&str> = folder.iter().map(String::as_str).collect();
        let allowed: Vec<&str> = ALLOWED_CIRCLES.iter().filter(|(f, _, _)| *f == name).map(|(_, c, _)| *c).collect();
        let found = folder_circles(&files, &parts);
        for circle in found.iter().filter(|c| !allowed.contains(&c.as_str())) {
            problems.push(format!("src/{name}: {circle}"));
        }
        for gone in allowed.iter().filter(|a| !found.iter().any(|c| c == *a)) {
            problems.push(format!("src/{name}: the allowed circle {gone} is not there any more: take it off the list in tests/all/layers.rs"));
        }
    }
    assert!(problems.is_empty(), "files that import each other in a circle (move what two files need below both):\n{}", problems.join("\n"));
}

#[test]
fn a_circle_through_mod_rs_is_found() {
    let files = [
        synthetic("cli/mod.rs", "mod play;\nmod ui;\nfn main() { play::run(); }"),
        synthetic("cli/play.rs", "use super::EnvArgs;"),
        synthetic("cli/ui.rs", "use crate::cli::play::PlayArgs;"),
    ];
    assert_eq!(folder_cycle(&files, &["cli"]).as_deref(), Some("mod.rs → play.rs → mod.rs"));
    let files =
        [synthetic("cli/mod.rs", "mod play;\nfn main() { play::run(); }"), synthetic("cli/play.rs", "use super::args::EnvArgs;"), synthetic("cli/args.rs", "")];
    assert_eq!(folder_cycle(&files, &["cli"]), None);
}

#[test]
fn every_circle_of_a_folder_is_found_not_only_the_first() {
    let files = [
        synthetic("cli/mod.rs", "mod a;\nmod b;\nmod c;\nmod d;\nfn main() { a::run(); c::run(); }"),
        synthetic("cli/a.rs", "use super::b::B;"),
        synthetic("cli/b.rs", "use super::a::A;"),
        synthetic("cli/c.rs", "use super::Args;"),
        synthetic("cli/d.rs", ""),
    ];
    assert_eq!(folder_circles(&files, &["cli"]), ["a.rs, b.rs", "c.rs, mod.rs"]);
}

/// A cycle of the graph as a list of nodes (first repeated at the end), if there is one.
fn find_cycle(nodes: &BTreeSet<String>, edges: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(n: &str, edges: &BTreeMap<String, BTreeSet<String>>, state: &mut BTreeMap<String, u8>, stack: &mut Vec<String>) -> Option<Vec<String>> {
        state.insert(n.to_string(), 1);
        stack.push(n.to_string());
        for m in edges.get(n).into_iter().flatten() {
            match state.get(m.as_str()).copied().unwrap_or(0) {
                1 => {
                    let at = stack.iter().position(|s| s == m).unwrap_or(0);
                    let mut cycle = stack[at..].to_vec();
                    cycle.push(m.clone());
                    return Some(cycle);
                }
                0 => {
                    if let Some(c) = visit(m, edges, state, stack) {
                        return Some(c);
                    }
                }
                _ => {}
            }
        }
        stack.pop();
        state.insert(n.to_string(), 2);
        None
    }
    let mut state = BTreeMap::new();
    for n in nodes {
        if state.get(n.as_str()).copied().unwrap_or(0) == 0 {
            let mut stack = Vec::new();
            if let Some(c) = visit(n, edges, &mut state, &mut stack) {
                return Some(c);
            }
        }
    }
    None
}
