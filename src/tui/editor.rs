//! The external editor: which command ($VISUAL, then $EDITOR, then `vi`), and running it on a
//! temporary `.py` (or `.txt` for notes) file. The caller suspends the terminal around it.

use std::path::PathBuf;
use std::process::Command;

/// The editor command split into program and arguments (simple shell-like splitting on
/// whitespace with single and double quotes).
pub fn resolve_editor(env: impl Fn(&str) -> Option<String>) -> Vec<String> {
    let raw = env("VISUAL").filter(|s| !s.trim().is_empty()).or_else(|| env("EDITOR").filter(|s| !s.trim().is_empty())).unwrap_or_else(|| "vi".into());
    split_command(&raw)
}

fn split_command(s: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut quote: Option<char> = None;
    let mut any = false;
    for c in s.chars() {
        match (quote, c) {
            (Some(q), c) if c == q => quote = None,
            (Some(_), c) => cur.push(c),
            (None, '\'' | '"') => {
                quote = Some(c);
                any = true;
            }
            (None, c) if c.is_whitespace() => {
                if !cur.is_empty() || any {
                    out.push(std::mem::take(&mut cur));
                    any = false;
                }
            }
            (None, c) => cur.push(c),
        }
    }
    if !cur.is_empty() || any {
        out.push(cur);
    }
    out
}

/// Write `seed` to a temp file, run the editor on it (blocking, with the terminal's stdio) and
/// read the result back. The file is removed afterwards.
pub fn edit_text(seed: &str, suffix: &str) -> Result<String, String> {
    let cmd = resolve_editor(|k| std::env::var(k).ok());
    let Some((program, args)) = cmd.split_first() else { return Err("the editor command is empty".into()) };
    let path: PathBuf = std::env::temp_dir().join(format!("learnact-review-{}-{}{suffix}", std::process::id(), nanos()));
    std::fs::write(&path, seed).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    let status = Command::new(program).args(args).arg(&path).status();
    let result = match status {
        Ok(s) if s.success() => std::fs::read_to_string(&path).map_err(|e| format!("cannot read the edited file: {e}")),
        Ok(s) => Err(format!("`{program}` exited with {s}; the proposal is unchanged")),
        Err(e) => Err(format!("cannot start `{program}`: {e} (set $VISUAL or $EDITOR)")),
    };
    let _ = std::fs::remove_file(&path);
    result
}

fn nanos() -> u128 {
    std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map(|d| d.as_nanos()).unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn visual_wins_over_editor_and_quotes_split() {
        let env = |k: &str| match k {
            "VISUAL" => Some("code --wait".to_string()),
            "EDITOR" => Some("nano".to_string()),
            _ => None,
        };
        assert_eq!(resolve_editor(env), vec!["code", "--wait"]);
        assert_eq!(resolve_editor(|_| None), vec!["vi"]);
        assert_eq!(split_command("'my editor' -x \"a b\""), vec!["my editor", "-x", "a b"]);
    }
}
