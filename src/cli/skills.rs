//! `learnact export DIR --skills OUT`: a run's last adopted library as an Agent Skills folder,
//! `OUT/<name>/SKILL.md` (front matter as the format requires, the functions' descriptions,
//! notes and usage example, and how to call them through `learnact mcp`) and the module under
//! `scripts/`. The text is `prompts/skill.md.j2`.

use std::path::{Path, PathBuf};

use anyhow::{bail, Result};
use serde::Serialize;

use crate::agent::{render, signature, Template};
use crate::learn::settings::RunSettings;
use crate::mcp::catalog::Catalog;
use crate::mcp::names::Target;
use crate::mcp::Served;
use crate::run::store::{python_module, write_atomic, RunDir};

/// The format's limits.
pub const MAX_NAME: usize = 64;
pub const MAX_DESCRIPTION: usize = 1024;

/// A skill name from any text: lower-case letters and digits, runs of anything else one
/// hyphen, none at either end, at most 64 characters.
pub fn skill_name(text: &str) -> String {
    let mut out = String::new();
    for c in text.chars().flat_map(char::to_lowercase) {
        if c.is_ascii_lowercase() || c.is_ascii_digit() {
            out.push(c);
        } else if !out.is_empty() && !out.ends_with('-') {
            out.push('-');
        }
    }
    let mut name: String = out.chars().take(MAX_NAME).collect();
    while name.ends_with('-') {
        name.pop();
    }
    if name.is_empty() {
        "learnact-actions".into()
    } else {
        name
    }
}

/// Whether `name` keeps the format's rules for a skill's name.
pub fn valid_skill_name(name: &str) -> bool {
    !name.is_empty()
        && name.len() <= MAX_NAME
        && name.chars().all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-')
        && !name.starts_with('-')
        && !name.ends_with('-')
        && !name.contains("--")
}

#[derive(Serialize)]
struct Function {
    name: String,
    tool: String,
    signature: String,
    description: String,
    notes: Vec<String>,
}

#[derive(Serialize)]
struct Skill<'a> {
    name: &'a str,
    description_yaml: String,
    compatibility_yaml: String,
    env_yaml: String,
    source_yaml: String,
    env: &'a str,
    source: &'a str,
    command: String,
    client_config: String,
    functions: Vec<Function>,
    usage: &'a str,
    module: &'a str,
    module_json: &'a str,
}

/// What the skill does and when to use it, within the format's 1,024 characters.
fn description(env: &str, names: &[String]) -> String {
    let mut listed = names.join(", ");
    let frame = |listed: &str| {
        format!(
            "Learned actions for the {env} planning environment ({} function{}: {listed}), each taking several basic actions in one call. Use when solving {env} problems through the learnact MCP server (learnact mcp): call these functions as its tools instead of many single basic actions.",
            names.len(),
            if names.len() == 1 { "" } else { "s" }
        )
    };
    let mut shown = names.len();
    while frame(&listed).chars().count() > MAX_DESCRIPTION && shown > 1 {
        shown -= 1;
        listed = format!("{}, …", names[..shown].join(", "));
    }
    frame(&listed).chars().take(MAX_DESCRIPTION).collect()
}

fn yaml(s: &str) -> String {
    // A JSON string is a YAML double-quoted scalar.
    serde_json::to_string(s).unwrap_or_else(|_| "\"\"".into())
}

/// The tool each function is served as: its own name unless the server maps it (`reset`).
fn tool_names(served: Served) -> Vec<(String, String)> {
    match Catalog::build(&served) {
        Ok(c) => c
            .entries
            .iter()
            .filter_map(|e| match &e.name.target {
                Target::Learned(n) => Some((n.clone(), e.name.tool.clone())),
                _ => None,
            })
            .collect(),
        Err(_) => Vec::new(),
    }
}

/// Writes the skill folder of the run in `dir` under `out`; returns its path.
pub fn export(dir: &Path, out: &Path) -> Result<PathBuf> {
    let run = RunDir::open(dir)?;
    let settings: RunSettings = run.read_config()?;
    let library = run.final_library()?;
    if library.actions.is_empty() {
        bail!("the run in {} adopted no library of functions: there is no skill to export", dir.display());
    }
    let name = skill_name(&format!("learnact-{}", settings.run_id));
    if !valid_skill_name(&name) {
        bail!("'{name}' is not a skill name the format allows");
    }
    let folder = out.join(&name);
    let scripts = folder.join("scripts");
    std::fs::create_dir_all(&scripts)?;
    let (module, module_json) = ("actions.py", "actions.json");
    write_atomic(&scripts.join(module), python_module(&library).as_bytes())?;
    write_atomic(&scripts.join(module_json), serde_json::to_string_pretty(&library)?.as_bytes())?;
    let library_path = std::path::absolute(scripts.join(module)).unwrap_or_else(|_| scripts.join(module));
    let env = settings.env.clone();
    let args = ["mcp", "--env", env.as_str(), "--library", &library_path.display().to_string()].map(str::to_string);
    let command = std::iter::once("learnact".to_string())
        .chain(args.iter().map(|a| shlex::try_quote(a).map(|q| q.to_string()).unwrap_or_else(|_| a.clone())))
        .collect::<Vec<_>>()
        .join(" ");
    let client_config = serde_json::to_string_pretty(&serde_json::json!({"mcpServers": {name.clone(): {"command": "learnact", "args": args}}}))?;
    let mut served_settings = settings.clone();
    served_settings.test = settings.train.iter().chain(&settings.test).cloned().collect();
    let tools = tool_names(Served::new(served_settings, library.clone(), String::new(), PathBuf::new()));
    let functions: Vec<Function> = library
        .actions
        .iter()
        .map(|a| Function {
            name: a.name.clone(),
            tool: tools.iter().find(|(n, _)| n == &a.name).map(|(_, t)| t.clone()).unwrap_or_else(|| a.name.clone()),
            signature: signature(a),
            description: a.description.trim().to_string(),
            notes: a.notes.iter().map(|n| n.trim().to_string()).collect(),
        })
        .collect();
    let names: Vec<String> = library.actions.iter().map(|a| a.name.clone()).collect();
    let source = format!("run {}", settings.run_id);
    let text = render(
        Template::Skill,
        &Skill {
            name: &name,
            description_yaml: yaml(&description(&env, &names)),
            compatibility_yaml: yaml(
                "Needs the learnact binary on PATH: the functions run inside `learnact mcp` (an MCP server over stdio or streamable HTTP).",
            ),
            env_yaml: yaml(&env),
            source_yaml: yaml(&source),
            env: &env,
            source: &source,
            command,
            client_config,
            functions,
            usage: library.usage.trim(),
            module,
            module_json,
        },
    )?;
    write_atomic(&folder.join("SKILL.md"), format!("{text}\n").as_bytes())?;
    Ok(folder)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn skill_names_keep_the_format_rules() {
        assert_eq!(skill_name("learnact-20261222-101500-blockworld-learnact"), "learnact-20261222-101500-blockworld-learnact");
        assert_eq!(skill_name("--My Run__v2!!"), "my-run-v2");
        assert_eq!(skill_name("???"), "learnact-actions");
        let long = skill_name(&"ab-".repeat(40));
        assert!(long.len() <= MAX_NAME && valid_skill_name(&long), "{long}");
        for bad in ["", "-a", "a-", "a--b", "A", "a_b", &"a".repeat(65)] {
            assert!(!valid_skill_name(bad), "{bad}");
        }
    }

    #[test]
    fn a_description_fits_the_limit_and_says_what_and_when() {
        let names: Vec<String> = (0..200).map(|i| format!("function_number_{i}")).collect();
        let d = description("blockworld", &names);
        assert!(d.chars().count() <= MAX_DESCRIPTION, "{}", d.len());
        assert!(d.contains("Use when") && d.contains("learnact mcp"), "{d}");
        assert!(description("gripper", &["carry".into()]).contains("(1 function: carry)"));
    }
}
