//! Problems from a folder (`--problems DIR`): PDDL problem files for a shipped environment or
//! for any STRIPS domain (`--domain FILE`), or real ALFWorld games found below the folder. A
//! set records each problem's name, path and content hash; a run keeps the set in `run.toml`,
//! so that `eval` and `resume` find the same files again and refuse one that changed.
//!
//! Names are a file's stem (`p04` for `p04.pddl`) or a game folder's path relative to the
//! folder (`pick_heat_then_place_in_recep-Mug-None-Fridge-2/trial_T1`), ordered naturally
//! (`p2` before `p10`).

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use super::alfworld::{self, TaskType};
use super::catalog::BuiltinEnv;
use super::pddl::sexpr::{parse_one, Sexpr};
use super::pddl::text::natural_cmp;
use super::pddl::{self, Domain, Problem, Source};

/// One problem (or the domain) of a set, as it was when the set was read.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct ProblemFile {
    pub name: String,
    /// A PDDL file, or a game folder for the household game.
    pub path: PathBuf,
    /// SHA-256 of the file's bytes (of a game folder's game files, in a fixed order).
    pub sha256: String,
}

/// The problems of a run that come from a folder.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct ProblemSet {
    pub dir: PathBuf,
    /// `--domain FILE`: the domain every problem is for (its `name` is the PDDL domain name).
    /// Absent when a shipped environment's domain is used.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub domain: Option<ProblemFile>,
    /// Whether the problems are household games.
    #[serde(default)]
    pub household: bool,
    pub problems: Vec<ProblemFile>,
}

/// Why a folder of problems could not be used. Each renders as one sentence.
#[derive(Debug, thiserror::Error)]
pub enum SetError {
    #[error("the problem folder {0} does not exist")]
    Missing(String),
    #[error("{0} is not a folder")]
    NotAFolder(String),
    #[error("cannot read {path}: {error}")]
    Read { path: String, error: String },
    #[error("the folder {0} holds no PDDL problem files (*.pddl)")]
    NoPddl(String),
    #[error("no ALFWorld games (game.tw-pddl, or initial_state.pddl with traj_data.json) were found below {0}")]
    NoGames(String),
    #[error("none of the {found} ALFWorld games below {dir} is of type {ty}")]
    NoGamesOfType { dir: String, ty: String, found: usize },
    #[error("{file} is a problem for domain '{theirs}', not for '{ours}'")]
    ForeignDomain { file: String, theirs: String, ours: String },
    #[error("{0}")]
    Malformed(String),
    #[error("two problems are named '{name}': {first} and {second}")]
    Duplicate { name: String, first: String, second: String },
    #[error("{what} {path} changed since the run started (its content hash differs from the one in run.toml); restore it, or start a new run")]
    Changed { what: String, path: String },
    #[error("{what} {path} is gone since the run started: {error}")]
    Gone { what: String, path: String, error: String },
}

fn read_bytes(path: &Path) -> Result<Vec<u8>, SetError> {
    std::fs::read(path).map_err(|e| SetError::Read { path: path.display().to_string(), error: e.to_string() })
}

fn read_text(path: &Path) -> Result<String, SetError> {
    let bytes = read_bytes(path)?;
    String::from_utf8(bytes).map_err(|_| SetError::Malformed(format!("{} is not UTF-8 text", path.display())))
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// SHA-256 of a file.
pub fn hash_file(path: &Path) -> Result<String, SetError> {
    Ok(hex(&Sha256::digest(read_bytes(path)?)))
}

/// The files a game folder is read from, in the order they are hashed.
fn game_files(folder: &Path) -> Vec<PathBuf> {
    let tw = folder.join("game.tw-pddl");
    if tw.is_file() {
        return vec![tw];
    }
    vec![folder.join("initial_state.pddl"), folder.join("traj_data.json")]
}

fn hash_game(folder: &Path) -> Result<String, SetError> {
    let mut h = Sha256::new();
    for f in game_files(folder) {
        let bytes = read_bytes(&f)?;
        h.update((bytes.len() as u64).to_le_bytes());
        h.update(&bytes);
    }
    Ok(hex(&h.finalize()))
}

/// The folder as an absolute path, so that a run finds its files from any working directory.
fn check_folder(dir: &Path) -> Result<PathBuf, SetError> {
    if !dir.exists() {
        return Err(SetError::Missing(dir.display().to_string()));
    }
    if !dir.is_dir() {
        return Err(SetError::NotAFolder(dir.display().to_string()));
    }
    dir.canonicalize().map_err(|e| SetError::Read { path: dir.display().to_string(), error: e.to_string() })
}

/// What a PDDL file defines: `(define (domain X) …)` or `(define (problem X) (:domain Y) …)`.
enum Defines {
    Domain,
    Problem { domain: Option<String> },
}

fn defines(text: &str) -> Option<Defines> {
    let root = parse_one(text).ok()?;
    let items = root.list()?;
    let head = items.get(1)?.list()?;
    match head.first()?.atom()?.to_ascii_lowercase().as_str() {
        "domain" => Some(Defines::Domain),
        "problem" => {
            let domain = items[2..]
                .iter()
                .filter_map(Sexpr::list)
                .find_map(|section| (section.first()?.atom()?.eq_ignore_ascii_case(":domain")).then(|| section.get(1)?.atom().map(str::to_string))?);
            Some(Defines::Problem { domain })
        }
        _ => None,
    }
}

fn sort_and_check(problems: &mut [ProblemFile]) -> Result<(), SetError> {
    problems.sort_by(|a, b| natural_cmp(&a.name, &b.name).then_with(|| a.name.cmp(&b.name)).then_with(|| a.path.cmp(&b.path)));
    for pair in problems.windows(2) {
        if pair[0].name == pair[1].name {
            return Err(SetError::Duplicate {
                name: pair[0].name.clone(),
                first: pair[0].path.display().to_string(),
                second: pair[1].path.display().to_string(),
            });
        }
    }
    Ok(())
}

/// The PDDL problems in `dir` (not below it) for `domain_file`, or for the shipped
/// environment's domain when `domain_file` is `None`. A domain file in the folder is skipped;
/// every problem is parsed and grounded now, so a malformed one is reported before a run
/// starts.
pub fn scan_pddl(dir: &Path, domain_file: Option<&Path>, builtin: Option<&BuiltinEnv>) -> Result<(ProblemSet, Domain), SetError> {
    let dir = &check_folder(dir)?;
    let absolute_domain = match domain_file {
        Some(path) if !path.is_file() => return Err(SetError::Missing(path.display().to_string()).into_domain()),
        Some(path) => Some(path.canonicalize().map_err(|e| SetError::Read { path: path.display().to_string(), error: e.to_string() })?),
        None => None,
    };
    let domain_file = absolute_domain.as_deref();
    let (domain, domain_entry) = match (domain_file, builtin) {
        (Some(path), _) => {
            let text = read_text(path)?;
            let label = path.display().to_string();
            let domain = pddl::parse_domain(&Source { name: &label, text: &text }).map_err(|e| SetError::Malformed(e.to_string()))?;
            let entry = ProblemFile { name: domain.name.clone(), path: path.to_path_buf(), sha256: hash_file(path)? };
            (domain, Some(entry))
        }
        (None, Some(b)) => {
            let text = b.domain_text.ok_or_else(|| SetError::Malformed(format!("environment '{}' has no PDDL domain", b.config.name)))?;
            let domain = pddl::parse_domain(&Source { name: &b.config.name, text }).map_err(|e| SetError::Malformed(e.to_string()))?;
            (domain, None)
        }
        (None, None) => return Err(SetError::Malformed("give --env NAME or --domain FILE with --problems DIR".into())),
    };
    let entries = std::fs::read_dir(dir).map_err(|e| SetError::Read { path: dir.display().to_string(), error: e.to_string() })?;
    let mut files: Vec<PathBuf> = Vec::new();
    for entry in entries {
        let entry = entry.map_err(|e| SetError::Read { path: dir.display().to_string(), error: e.to_string() })?;
        let path = entry.path();
        if path.is_file() && path.extension().is_some_and(|e| e.eq_ignore_ascii_case("pddl")) {
            files.push(path);
        }
    }
    files.sort();
    let mut problems = Vec::new();
    for path in files {
        if domain_file.is_some_and(|d| same_file(d, &path)) {
            continue;
        }
        let text = read_text(&path)?;
        let label = path.display().to_string();
        match defines(&text) {
            Some(Defines::Domain) => continue,
            Some(Defines::Problem { domain: Some(theirs) }) if !theirs.eq_ignore_ascii_case(&domain.name) => {
                return Err(SetError::ForeignDomain { file: label, theirs, ours: domain.name.clone() });
            }
            _ => {}
        }
        let parsed =
            Problem::parse(&text, &domain).map_err(|error| SetError::Malformed(pddl::LoadError::Problem { source_name: label.clone(), error }.to_string()))?;
        pddl::Task::new(domain.clone(), parsed)
            .map_err(|error| SetError::Malformed(pddl::LoadError::Ground { source_name: label.clone(), error }.to_string()))?;
        let name = path.file_stem().map(|s| s.to_string_lossy().to_string()).unwrap_or_default();
        problems.push(ProblemFile { name, sha256: hash_file(&path)?, path });
    }
    if problems.is_empty() {
        return Err(SetError::NoPddl(dir.display().to_string()));
    }
    sort_and_check(&mut problems)?;
    Ok((ProblemSet { dir: dir.to_path_buf(), domain: domain_entry, household: false, problems }, domain))
}

impl SetError {
    fn into_domain(self) -> SetError {
        match self {
            SetError::Missing(p) => SetError::Malformed(format!("the domain file {p} does not exist")),
            other => other,
        }
    }
}

fn same_file(a: &Path, b: &Path) -> bool {
    match (a.canonicalize(), b.canonicalize()) {
        (Ok(x), Ok(y)) => x == y,
        _ => a == b,
    }
}

fn is_game_folder(dir: &Path) -> bool {
    dir.join("game.tw-pddl").is_file() || (dir.join("initial_state.pddl").is_file() && dir.join("traj_data.json").is_file())
}

fn find_games(dir: &Path, out: &mut Vec<PathBuf>, depth: usize) -> Result<(), SetError> {
    if is_game_folder(dir) {
        out.push(dir.to_path_buf());
        return Ok(());
    }
    // Deep enough for `json_2.1.1/valid_unseen/<task>/<trial>`, bounded against link loops.
    if depth > 12 {
        return Ok(());
    }
    let entries = std::fs::read_dir(dir).map_err(|e| SetError::Read { path: dir.display().to_string(), error: e.to_string() })?;
    let mut subdirs: Vec<PathBuf> = entries.filter_map(|e| e.ok()).map(|e| e.path()).filter(|p| p.is_dir()).collect();
    subdirs.sort();
    for sub in subdirs {
        find_games(&sub, out, depth + 1)?;
    }
    Ok(())
}

fn relative_name(dir: &Path, game: &Path) -> String {
    let rel = game.strip_prefix(dir).unwrap_or(game);
    let name = rel.components().map(|c| c.as_os_str().to_string_lossy().to_string()).collect::<Vec<_>>().join("/");
    if name.is_empty() {
        // DIR is itself a game folder.
        game.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_else(|| ".".into())
    } else {
        name
    }
}

/// The real ALFWorld games below `dir`, each loaded once to check it and to infer its task type;
/// with `only`, the games of that type.
pub fn scan_household(dir: &Path, only: Option<TaskType>) -> Result<ProblemSet, SetError> {
    let dir = &check_folder(dir)?;
    let mut folders = Vec::new();
    find_games(dir, &mut folders, 0)?;
    if folders.is_empty() {
        return Err(SetError::NoGames(dir.display().to_string()));
    }
    let found = folders.len();
    let mut problems = Vec::new();
    for folder in folders {
        let game = alfworld::load_game_path(&folder).map_err(|e| SetError::Malformed(format!("{}: {e}", folder.display())))?;
        if let Some(ty) = only {
            if game.task_type != Some(ty) {
                continue;
            }
        }
        problems.push(ProblemFile { name: relative_name(dir, &folder), sha256: hash_game(&folder)?, path: folder });
    }
    if problems.is_empty() {
        let ty = only.map(|t| t.short()).unwrap_or("any");
        return Err(SetError::NoGamesOfType { dir: dir.display().to_string(), ty: ty.to_string(), found });
    }
    sort_and_check(&mut problems)?;
    Ok(ProblemSet { dir: dir.to_path_buf(), domain: None, household: true, problems })
}

/// The task files (`*.toml`) in `dir` (not below it) for an MCP-tools environment, each read
/// over the environment's `server.toml` now, so a malformed one is reported (naming the file
/// and the field) before a run starts.
pub fn scan_tasks(dir: &Path, builtin: &BuiltinEnv) -> Result<ProblemSet, SetError> {
    let dir = &check_folder(dir)?;
    let entries = std::fs::read_dir(dir).map_err(|e| SetError::Read { path: dir.display().to_string(), error: e.to_string() })?;
    let mut files: Vec<PathBuf> =
        entries.filter_map(|e| e.ok()).map(|e| e.path()).filter(|p| p.is_file() && p.extension().is_some_and(|e| e == "toml")).collect();
    files.sort();
    let defaults = builtin.task_defaults.map(|d| (format!("{}/server.toml", builtin.config.name), d));
    let mut problems = Vec::new();
    for path in files {
        let text = read_text(&path)?;
        crate::env::mcp_tools::McpTask::read(&path.display().to_string(), &text, defaults.as_ref().map(|(n, d)| (n.as_str(), *d)))
            .map_err(|e| SetError::Malformed(e.to_string()))?;
        let name = path.file_stem().map(|s| s.to_string_lossy().to_string()).unwrap_or_default();
        problems.push(ProblemFile { name, sha256: hash_file(&path)?, path });
    }
    if problems.is_empty() {
        return Err(SetError::Malformed(format!("the folder {} has no task files (*.toml)", dir.display())));
    }
    sort_and_check(&mut problems)?;
    Ok(ProblemSet { dir: dir.to_path_buf(), domain: None, household: false, problems })
}

impl ProblemSet {
    pub fn names(&self) -> Vec<String> {
        self.problems.iter().map(|p| p.name.clone()).collect()
    }

    pub fn get(&self, name: &str) -> Option<&ProblemFile> {
        self.problems.iter().find(|p| p.name == name)
    }

    /// Checks that every file is still there with the content it had when the set was read.
    pub fn verify(&self) -> Result<(), SetError> {
        let check = |what: String, entry: &ProblemFile, household: bool| -> Result<(), SetError> {
            let hash = if household { hash_game(&entry.path) } else { hash_file(&entry.path) };
            match hash {
                Ok(h) if h == entry.sha256 => Ok(()),
                Ok(_) => Err(SetError::Changed { what, path: entry.path.display().to_string() }),
                Err(e) => Err(SetError::Gone { what, path: entry.path.display().to_string(), error: e.to_string() }),
            }
        };
        if let Some(d) = &self.domain {
            check("the domain file".into(), d, false)?;
        }
        for p in &self.problems {
            check(format!("problem '{}'", p.name), p, self.household)?;
        }
        Ok(())
    }

    /// The problems in the order the original code indexes them: its sorted list of file path
    /// strings (a game's `game.tw-pddl` path for the household game), in byte order.
    pub fn byte_order(&self) -> Vec<&ProblemFile> {
        let key = |p: &ProblemFile| {
            let path = if self.household { p.path.join("game.tw-pddl") } else { p.path.clone() };
            path.to_string_lossy().into_owned()
        };
        let mut v: Vec<&ProblemFile> = self.problems.iter().collect();
        v.sort_by_cached_key(|p| key(p));
        v
    }
}

/// The original code's training problems (`dataset/split/*.csv`): indices into the sorted list
/// of an environment's problems, with the number of problems the indices are for.
pub fn paper_training_indices(env: &str) -> Option<(&'static [usize], usize)> {
    Some(match env {
        "blockworld" => (&[4, 6, 8], 10),
        "gripper" => (&[7, 9, 14], 20),
        "barman" => (&[8, 7, 13], 20),
        "tyreworld" => (&[8, 4, 0], 10),
        "alfworld-put" => (&[14, 4, 2], 24),
        "alfworld-clean" => (&[21, 2, 22], 31),
        "alfworld-heat" => (&[11, 2, 1], 23),
        "alfworld-cool" => (&[11, 7, 10], 21),
        "alfworld-examine" => (&[13, 5, 14], 18),
        "alfworld-puttwo" => (&[7, 9, 14], 17),
        _ => return None,
    })
}

/// `--split paper`: the names of the original code's training problems in this set.
pub fn paper_training(env: &str, set: &ProblemSet) -> Result<Vec<String>, String> {
    let Some((indices, n)) = paper_training_indices(env) else {
        return Err(format!(
            "--split paper is defined for blockworld, gripper, barman, tyreworld and alfworld-TYPE (one task type of valid_unseen), not for '{env}'"
        ));
    };
    let ordered = set.byte_order();
    if ordered.len() != n {
        let source = if set.household { format!("ALFWorld's valid_unseen games of this type ({n})") } else { format!("AgentBoard's {n} {env} problem files") };
        return Err(format!("--split paper indexes {source}, but {} holds {}; point --problems at that folder", set.dir.display(), ordered.len()));
    }
    Ok(indices.iter().map(|&i| ordered[i].name.clone()).collect())
}

/// A split file (`--split FILE`): `train = [...]` and `test = [...]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SplitFile {
    pub train: Vec<String>,
    #[serde(default)]
    pub test: Option<Vec<String>>,
}

impl SplitFile {
    pub fn read(path: &Path) -> Result<SplitFile, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read the split file {}: {e}", path.display()))?;
        toml::from_str(&text).map_err(|e| format!("malformed split file {}: {}", path.display(), e.message()))
    }
}

/// Checks a list of problem names against the known ones: each must exist and appear once.
pub fn check_names(what: &str, names: &[String], known: &[String], label: &str) -> Result<(), String> {
    for (i, n) in names.iter().enumerate() {
        if !known.contains(n) {
            let shown: Vec<&str> = known.iter().take(6).map(String::as_str).collect();
            let more = if known.len() > 6 { ", …" } else { "" };
            return Err(format!("{label} has no problem '{n}' (in {what}); its problems are {}{more}", shown.join(", ")));
        }
        if names[..i].contains(n) {
            return Err(format!("problem '{n}' is named twice in {what}"));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn folder(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("learnact-problem-set-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    const DOMAIN: &str = "(define (domain switches) (:predicates (on ?x) (off ?x))
        (:action flip :parameters (?x) :precondition (off ?x) :effect (and (on ?x) (not (off ?x)))))";

    fn problem(n: usize) -> String {
        format!("(define (problem s{n}) (:domain switches) (:objects a b) (:init (off a) (off b)) (:goal (and (on a))))")
    }

    #[test]
    fn names_are_stems_in_natural_order_and_the_domain_file_is_skipped() {
        let d = folder("order");
        std::fs::write(d.join("domain.pddl"), DOMAIN).unwrap();
        for n in [10, 2, 1] {
            std::fs::write(d.join(format!("p{n}.pddl")), problem(n)).unwrap();
        }
        std::fs::write(d.join("notes.txt"), "not a problem").unwrap();
        let (set, domain) = scan_pddl(&d, Some(&d.join("domain.pddl")), None).unwrap();
        assert_eq!(domain.name, "switches");
        assert_eq!(set.names(), ["p1", "p2", "p10"]);
        assert!(set.verify().is_ok());
        std::fs::write(d.join("p2.pddl"), problem(2).replace("(on a)", "(on b)")).unwrap();
        let e = set.verify().unwrap_err().to_string();
        assert!(e.contains("problem 'p2'") && e.contains("changed"), "{e}");
    }

    #[test]
    fn bad_folders_are_one_sentence_each() {
        let d = folder("bad");
        std::fs::write(d.join("domain.pddl"), DOMAIN).unwrap();
        let domain = d.join("domain.pddl");
        let e = scan_pddl(&d.join("nowhere"), Some(&domain), None).unwrap_err().to_string();
        assert!(e.contains("does not exist"), "{e}");
        let e = scan_pddl(&d, Some(&domain), None).unwrap_err().to_string();
        assert!(e.contains("no PDDL problem files"), "{e}");
        std::fs::write(d.join("p1.pddl"), problem(1).replace("(:domain switches)", "(:domain lights)")).unwrap();
        let e = scan_pddl(&d, Some(&domain), None).unwrap_err().to_string();
        assert!(e.contains("p1.pddl is a problem for domain 'lights', not for 'switches'"), "{e}");
        std::fs::write(d.join("p1.pddl"), "(define (problem s1) (:domain switches) (:init (off a)").unwrap();
        let e = scan_pddl(&d, Some(&domain), None).unwrap_err().to_string();
        assert!(e.contains("malformed problem") && e.contains("p1.pddl"), "{e}");
        std::fs::write(d.join("p1.pddl"), problem(1)).unwrap();
        std::fs::write(d.join("p1.PDDL"), problem(1)).unwrap();
        let e = scan_pddl(&d, Some(&domain), None).unwrap_err().to_string();
        assert!(e.contains("two problems are named 'p1'"), "{e}");
    }

    #[test]
    fn names_are_checked_once_each() {
        let known: Vec<String> = ["p1", "p2"].map(String::from).to_vec();
        assert!(check_names("--train", &["p1".into()], &known, "x").is_ok());
        assert!(check_names("--train", &["p3".into()], &known, "x").unwrap_err().contains("no problem 'p3'"));
        assert!(check_names("--train", &["p1".into(), "p1".into()], &known, "x").unwrap_err().contains("named twice"));
    }
}
