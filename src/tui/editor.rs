//! The external editor, for the TUI and the console reviewer alike: which command ($VISUAL, then
//! $EDITOR, then `vi`, split as a shell would split it), and running it on a private temporary
//! file. The file is created exclusively (never through an existing name or symlink) with mode
//! 0600, because a proposal may hold code the reviewer does not want others to read or swap.

use std::io::Write;
use std::process::Command;

/// The editor command split into program and arguments, or an error for a command a shell
/// could not split (an unclosed quote).
pub fn resolve_editor(env: impl Fn(&str) -> Option<String>) -> Result<Vec<String>, String> {
    let raw = env("VISUAL").filter(|s| !s.trim().is_empty()).or_else(|| env("EDITOR").filter(|s| !s.trim().is_empty())).unwrap_or_else(|| "vi".into());
    match shlex::split(&raw) {
        Some(words) if !words.is_empty() => Ok(words),
        Some(_) => Err("the editor command is empty".into()),
        None => Err(format!("the editor command `{raw}` has an unclosed quote (check $VISUAL or $EDITOR)")),
    }
}

/// Writes `seed` to a new private temporary file ending in `suffix`, runs the editor on it
/// (blocking, with the terminal's stdio) and reads the result back. The file is removed
/// afterwards, whatever happened.
pub fn edit_text(seed: &str, suffix: &str) -> Result<String, String> {
    edit_with(&resolve_editor(|k| std::env::var(k).ok())?, seed, suffix)
}

fn edit_with(command: &[String], seed: &str, suffix: &str) -> Result<String, String> {
    let Some((program, args)) = command.split_first() else { return Err("the editor command is empty".into()) };
    // tempfile opens with O_CREAT|O_EXCL and mode 0600 under a random name.
    let mut file = tempfile::Builder::new().prefix("learnact-review-").suffix(suffix).tempfile().map_err(|e| format!("cannot create a temporary file: {e}"))?;
    file.write_all(seed.as_bytes()).and_then(|_| file.flush()).map_err(|e| format!("cannot write {}: {e}", file.path().display()))?;
    let status = Command::new(program).args(args).arg(file.path()).status();
    // Editors that save by renaming leave a new file at the same path, so read it by name.
    match status {
        Ok(s) if s.success() => std::fs::read_to_string(file.path()).map_err(|e| format!("cannot read the edited file: {e}")),
        Ok(s) => Err(format!("`{program}` exited with {s}; the proposal is unchanged")),
        Err(e) => Err(format!("cannot start `{program}`: {e} (set $VISUAL or $EDITOR)")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn visual_wins_over_editor_and_words_split_like_a_shell() {
        let env = |k: &str| match k {
            "VISUAL" => Some("code --wait".to_string()),
            "EDITOR" => Some("nano".to_string()),
            _ => None,
        };
        assert_eq!(resolve_editor(env).unwrap(), vec!["code", "--wait"]);
        assert_eq!(resolve_editor(|_| None).unwrap(), vec!["vi"]);
        let quoted = |_: &str| Some(r#"'my editor' -x "a b" c\ d"#.to_string());
        assert_eq!(resolve_editor(quoted).unwrap(), vec!["my editor", "-x", "a b", "c d"]);
        assert!(resolve_editor(|_| Some("vim 'oops".to_string())).unwrap_err().contains("unclosed quote"));
    }

    #[test]
    fn the_temporary_file_is_private_new_and_removed() {
        use std::os::unix::fs::PermissionsExt;
        let seen = tempfile::NamedTempFile::new().unwrap();
        // A stand-in editor that records the file's mode, then appends a line to it.
        let script = format!("stat -c %a \"$1\" > {0}; ls -l \"$1\" >> {0}; echo '# edited' >> \"$1\"", seen.path().display());
        let command = vec!["sh".to_string(), "-c".to_string(), script, "editor".to_string()];
        let out = edit_with(&command, "def f():\n    pass\n", ".py").unwrap();
        assert_eq!(out, "def f():\n    pass\n# edited\n");
        let record = std::fs::read_to_string(seen.path()).unwrap();
        assert!(record.starts_with("600\n"), "mode: {record}");
        let path = record.split_whitespace().last().unwrap().to_string();
        assert!(path.contains("learnact-review-") && path.ends_with(".py"), "{path}");
        assert!(!std::path::Path::new(&path).exists(), "the file is removed afterwards");
        assert_eq!(std::fs::metadata(seen.path()).unwrap().permissions().mode() & 0o777, 0o600);
    }

    #[test]
    fn a_failing_editor_leaves_the_proposal_unchanged() {
        let e = edit_with(&["false".to_string()], "x", ".py").unwrap_err();
        assert!(e.contains("exited with"), "{e}");
        let e = edit_with(&["/nonexistent/editor".to_string()], "x", ".py").unwrap_err();
        assert!(e.contains("cannot start"), "{e}");
    }
}
