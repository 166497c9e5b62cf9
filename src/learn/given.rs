//! A library given to a run rather than learned in it (`eval SOURCE --model M`, `bench
//! --library SOURCE`): read from a run directory (its last adopted library), from a file that
//! `learnact export` wrote and a person may have edited (`actions.py`, whose docstrings hold the
//! descriptions and notes, or `actions.json`), or from a folder holding such files (a run's
//! `actions/` folder, an export's folder). The run keeps its own copy, so that `resume` does not
//! depend on the file staying as it was.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::python::source::analyze;
use crate::run::events::{LearnedAction, Library};
use crate::run::store::RunDir;

use super::context::{setup, Context, EngineError};
use super::library::{complete, validate};
use super::settings::RunSettings;
use crate::run::events::Event;
use crate::run::store::write_atomic;

/// The copy of the given library in a run directory.
pub const GIVEN_LIBRARY_FILE: &str = "given-library.json";

/// What `run.toml` records of a given library.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct GivenLibrary {
    /// Where it came from, as results name it: `run ID` or the file's path.
    pub source: String,
    /// Its copy in the run directory, relative to it.
    pub file: String,
}

/// A library read from somewhere, with what it is called and, for a run, that run's settings.
#[derive(Debug, Clone)]
pub struct LoadedLibrary {
    pub library: Library,
    pub source: String,
    pub run: Option<RunSettings>,
}

/// Keeps the run's own copy of a loaded library in its directory; returns what `run.toml`
/// records of it.
pub fn store(dir: &RunDir, loaded: &LoadedLibrary) -> Result<GivenLibrary, String> {
    let json = serde_json::to_vec_pretty(&loaded.library).map_err(|e| e.to_string())?;
    write_atomic(&dir.path.join(GIVEN_LIBRARY_FILE), &json).map_err(|e| e.to_string())?;
    Ok(GivenLibrary { source: loaded.source.clone(), file: GIVEN_LIBRARY_FILE.into() })
}

/// The training stage of a run that was given its library: the code is checked as a
/// reviewer's edit is, missing descriptions (and a missing usage example) are written by the
/// learner, and the library is recorded as the run's one version.
pub async fn adopt(ctx: &Context, given: &GivenLibrary) -> Result<Library, EngineError> {
    let dir = ctx.run_dir.as_ref().ok_or_else(|| EngineError::Setup("a run with a given library needs its run directory".into()))?;
    let path = dir.path.join(&given.file);
    let text = std::fs::read_to_string(&path).map_err(|e| EngineError::Setup(format!("cannot read the run's library {}: {e}", path.display())))?;
    let library: Library = serde_json::from_str(&text).map_err(|e| EngineError::Setup(format!("{} is malformed: {e}", path.display())))?;
    if !library.actions.is_empty() {
        validate(ctx, &Library::default(), &library.module_source())
            .await
            .map_err(|e| EngineError::Setup(format!("the library from {} does not pass the check: {e}", given.source)))?;
    }
    let library = if library.actions.is_empty() { library } else { complete(ctx, library).await? };
    dir.write_library(1, &library).map_err(setup)?;
    ctx.emit(Event::LibraryGiven { source: given.source.clone(), library: library.clone() })?;
    Ok(library)
}

/// Reads a library from a run directory, a library file or a folder of them.
pub fn load(path: &Path) -> Result<LoadedLibrary, String> {
    if path.is_dir() {
        if path.join("events.jsonl").exists() {
            let dir = RunDir::open(path).map_err(|e| e.to_string())?;
            let settings: RunSettings = dir.read_config().map_err(|e| e.to_string())?;
            let library = dir.final_library().map_err(|e| e.to_string())?;
            return Ok(LoadedLibrary { library, source: format!("run {}", settings.run_id), run: Some(settings) });
        }
        let file = library_file_in(path)?;
        return load_file(&file);
    }
    if !path.exists() {
        return Err(format!(
            "{} does not exist (give a run directory, a library file such as actions.py or actions.json, or a folder of them)",
            path.display()
        ));
    }
    load_file(path)
}

/// The library file of a folder that is not a run: its highest `vN.json` (a run's `actions/`),
/// else its one `.json`, else its one `.py`.
fn library_file_in(dir: &Path) -> Result<PathBuf, String> {
    let entries: Vec<PathBuf> =
        std::fs::read_dir(dir).map_err(|e| format!("cannot read {}: {e}", dir.display()))?.filter_map(|e| e.ok().map(|e| e.path())).collect();
    let version = |p: &PathBuf| -> Option<u32> { p.file_stem()?.to_str()?.strip_prefix('v')?.parse().ok() };
    let with_ext = |ext: &str| entries.iter().filter(|p| p.extension().is_some_and(|e| e == ext)).cloned().collect::<Vec<_>>();
    if let Some(latest) = with_ext("json").into_iter().filter_map(|p| version(&p).map(|v| (v, p))).max_by_key(|(v, _)| *v) {
        return Ok(latest.1);
    }
    for ext in ["json", "py"] {
        match with_ext(ext).as_slice() {
            [one] => return Ok(one.clone()),
            [] => {}
            many => return Err(format!("{} holds {} .{ext} files; name the library file itself", dir.display(), many.len())),
        }
    }
    Err(format!("{} is neither a run directory nor a folder with a library file (.json or .py)", dir.display()))
}

fn load_file(path: &Path) -> Result<LoadedLibrary, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let library = match path.extension().and_then(|e| e.to_str()) {
        Some("json") => serde_json::from_str(&text).map_err(|e| format!("{} is not a library as `learnact export` writes it: {e}", path.display()))?,
        Some("py") => {
            let mut library = from_python(&text).map_err(|e| format!("{}: {e}", path.display()))?;
            // An export writes FILE.json beside FILE.py: its usage example still fits when the
            // functions' signatures are the same.
            if let Ok(json) = std::fs::read_to_string(path.with_extension("json")) {
                if let Ok(beside) = serde_json::from_str::<Library>(&json) {
                    let signatures = |l: &Library| l.actions.iter().map(crate::agent::signature).collect::<Vec<_>>();
                    if signatures(&beside) == signatures(&library) {
                        library.usage = beside.usage;
                    }
                }
            }
            library
        }
        _ => return Err(format!("{} is not a library file: give a .py or .json file as `learnact export` writes them", path.display())),
    };
    Ok(LoadedLibrary { library, source: path.display().to_string(), run: None })
}

/// The functions of a Python module, each function's docstring read back as its description
/// and notes (`Note: ...` paragraphs), as `learnact export` writes them.
pub fn from_python(text: &str) -> Result<Library, String> {
    let module = analyze(text, &[]).map_err(|e| e.to_string())?;
    if module.functions.is_empty() {
        return Err("the file defines no function".into());
    }
    let actions = module
        .functions
        .iter()
        .map(|f| {
            let source = without_docstring(&f.source);
            let doc = f.docstring.as_deref().map(cleandoc).unwrap_or_default();
            let mut parts = doc.split("\n\nNote: ");
            let description = parts.next().unwrap_or("").trim().to_string();
            let notes = parts.map(|n| n.trim().to_string()).filter(|n| !n.is_empty()).collect();
            LearnedAction { name: f.name.clone(), source, description, notes }
        })
        .collect();
    Ok(Library { actions, ..Library::default() })
}

/// A docstring's text as Python's `inspect.cleandoc` gives it: the common indentation of the
/// lines after the first removed.
fn cleandoc(doc: &str) -> String {
    let lines: Vec<&str> = doc.lines().collect();
    let indent = lines.iter().skip(1).filter(|l| !l.trim().is_empty()).map(|l| l.len() - l.trim_start().len()).min().unwrap_or(0);
    let body: Vec<&str> = lines
        .iter()
        .enumerate()
        .map(|(i, l)| {
            if i == 0 {
                l.trim()
            } else if l.len() >= indent {
                &l[indent..]
            } else {
                l.trim()
            }
        })
        .collect();
    body.join("\n").trim().to_string()
}

/// A function's source without the docstring that opens its body.
fn without_docstring(source: &str) -> String {
    let lines: Vec<&str> = source.lines().collect();
    let Some(def) = lines.iter().position(|l| l.trim_start().starts_with("def ") && l.trim_end().ends_with(':')) else { return source.to_string() };
    let Some(first) = lines.get(def + 1).map(|l| l.trim_start()) else { return source.to_string() };
    let Some(quote) = ["\"\"\"", "'''"].into_iter().find(|q| first.starts_with(q)) else { return source.to_string() };
    let end = if first[3..].contains(quote) { Some(def + 1) } else { (def + 2..lines.len()).find(|&j| lines[j].contains(quote)) };
    let Some(end) = end else { return source.to_string() };
    let rest: Vec<&str> = lines[..=def].iter().chain(lines[end + 1..].iter()).copied().collect();
    rest.join("\n").trim_end().to_string() + "\n"
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::store::python_module;

    fn library() -> Library {
        Library {
            actions: vec![
                LearnedAction {
                    name: "clear_off".into(),
                    source: "def clear_off(block, below):\n    Unstack(block, below)\n    Putdown(block)\n".into(),
                    description: "Use clear_off(block, below) to put a clear block that stands on below onto the table.".into(),
                    notes: vec!["The arm must be empty.".into(), "Say \"\"\"quoted\"\"\" things \\ too.".into()],
                },
                LearnedAction {
                    name: "bare".into(),
                    source: "def bare(b):\n    Pickup(b)\n    Putdown(b)\n".into(),
                    description: String::new(),
                    notes: vec![],
                },
            ],
            usage: "Goal: x\nAction: clear_off('b1', 'b2')".into(),
            policy: vec![],
        }
    }

    #[test]
    fn an_exported_module_reads_back_as_the_library_it_was_written_from() {
        let back = from_python(&python_module(&library())).unwrap();
        assert_eq!(back.actions, library().actions);
        assert!(back.usage.is_empty(), "a module alone carries no usage example");
    }

    #[test]
    fn a_file_an_edited_folder_and_a_bad_path_each_load_or_say_why() {
        let dir = tempfile::tempdir().unwrap();
        let py = dir.path().join("actions.py");
        std::fs::write(&py, python_module(&library())).unwrap();
        std::fs::write(dir.path().join("actions.json"), serde_json::to_string(&library()).unwrap()).unwrap();
        let loaded = load(&py).unwrap();
        assert_eq!((loaded.library.usage.as_str(), loaded.source.as_str()), (library().usage.as_str(), py.to_str().unwrap()));
        // A changed signature makes the usage example beside it stale.
        std::fs::write(&py, python_module(&library()).replace("def bare(b):", "def bare(b, c):")).unwrap();
        assert!(load(&py).unwrap().library.usage.is_empty());
        assert_eq!(load(dir.path()).unwrap().library, library(), "a folder's one .json wins over its .py");
        let versions = dir.path().join("actions");
        std::fs::create_dir(&versions).unwrap();
        let mut v2 = library();
        v2.actions.truncate(1);
        std::fs::write(versions.join("v1.json"), serde_json::to_string(&library()).unwrap()).unwrap();
        std::fs::write(versions.join("v2.json"), serde_json::to_string(&v2).unwrap()).unwrap();
        assert_eq!(load(&versions).unwrap().library, v2, "a run's actions folder gives its last version");
        assert!(load(&dir.path().join("nothing")).unwrap_err().contains("does not exist"));
        let txt = dir.path().join("notes.txt");
        std::fs::write(&txt, "hi").unwrap();
        assert!(load(&txt).unwrap_err().contains("not a library file"));
        std::fs::write(&py, "x = 1\n").unwrap();
        assert!(load(&py).unwrap_err().contains("defines no function"));
    }
}
