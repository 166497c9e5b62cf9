//! Reads a module of learned functions before any of it runs: syntax errors with line and
//! column, the functions with their signatures and docstrings, and the top-level statements
//! that are kept, dropped or refused. This is where untrusted code is first checked.
//!
//! Top-level rules: `def` and `class` statements are kept, and so are assignments (module
//! constants). A bare docstring is ignored. Imports are refused unless the module is on the
//! allow-list. Any other statement, typically a usage example or a test call that the learner
//! wrote after its functions, is dropped and reported, as the original implementation dropped
//! such calls. Attribute names with double underscores (`x.__class__`) are refused outright:
//! they are how Python code climbs out of a sandbox, and learned actions never need them.

use rustpython_ruff_python_ast::visitor::{self, Visitor};
use rustpython_ruff_python_ast::{Expr, Stmt};
use rustpython_ruff_text_size::{Ranged, TextRange};
use serde::{Deserialize, Serialize};

/// A learned function as prompts show it.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct FunctionInfo {
    pub name: String,
    /// `name(a, b=2)`.
    pub signature: String,
    pub docstring: Option<String>,
    /// The function's own source text.
    pub source: String,
    pub line: usize,
}

/// A top-level statement that was not kept.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Dropped {
    pub line: usize,
    pub text: String,
}

/// A checked module, ready to run in the sandbox.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct LearnedModule {
    /// The kept statements, in order, as one source text.
    pub runnable: String,
    pub functions: Vec<FunctionInfo>,
    pub dropped: Vec<Dropped>,
}

impl LearnedModule {
    pub fn function(&self, name: &str) -> Option<&FunctionInfo> {
        self.functions.iter().find(|f| f.name == name)
    }
}

/// Why a module was refused.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error, Serialize, Deserialize)]
#[error("{kind} at line {line}, column {col}: {message}")]
pub struct SourceError {
    pub kind: String,
    pub line: usize,
    pub col: usize,
    pub message: String,
}

/// Longest source accepted; longer modules are refused before parsing.
pub const MAX_SOURCE_BYTES: usize = 256 * 1024;
/// Deepest expression nesting accepted (the parser and the compiler recurse).
const MAX_NESTING: usize = 100;

/// Dunder names that are harmless and common in ordinary code.
const ALLOWED_DUNDERS: &[&str] = &["__name__", "__doc__", "__init__", "__str__", "__repr__", "__len__", "__eq__"];

pub fn line_col(src: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(src.len());
    let before = &src[..offset];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map(|l| l.chars().count()).unwrap_or(0) + 1;
    (line, col)
}

fn error_at(src: &str, range: TextRange, kind: &str, message: impl Into<String>) -> SourceError {
    let (line, col) = line_col(src, range.start().to_usize());
    SourceError { kind: kind.into(), line, col, message: message.into() }
}

fn slice(src: &str, range: TextRange) -> &str {
    &src[range.start().to_usize()..range.end().to_usize()]
}

/// Cheap check of bracket nesting before parsing, so a pathological expression cannot exhaust
/// the parser's stack.
fn check_nesting(src: &str) -> Result<(), SourceError> {
    let mut depth = 0usize;
    for (i, c) in src.char_indices() {
        match c {
            '(' | '[' | '{' => {
                depth += 1;
                if depth > MAX_NESTING {
                    let (line, col) = line_col(src, i);
                    return Err(SourceError {
                        kind: "SyntaxError".into(),
                        line,
                        col,
                        message: format!("brackets are nested more than {MAX_NESTING} deep"),
                    });
                }
            }
            ')' | ']' | '}' => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    Ok(())
}

struct DunderCheck<'a> {
    src: &'a str,
    error: Option<SourceError>,
    depth: usize,
}

impl<'a> Visitor<'a> for DunderCheck<'a> {
    fn visit_expr(&mut self, expr: &'a Expr) {
        if self.error.is_some() {
            return;
        }
        self.depth += 1;
        if self.depth > MAX_NESTING {
            self.error = Some(error_at(self.src, expr.range(), "SyntaxError", "the expression is nested too deeply"));
            return;
        }
        if let Expr::Attribute(attr) = expr {
            let name = attr.attr.as_str();
            if name.starts_with("__") && name.ends_with("__") && !ALLOWED_DUNDERS.contains(&name) {
                self.error = Some(error_at(
                    self.src,
                    attr.range,
                    "SandboxError",
                    format!("the attribute '{name}' is not allowed in learned actions"),
                ));
                return;
            }
        }
        visitor::walk_expr(self, expr);
        self.depth -= 1;
    }
}

/// Parses and checks a module. `allowed_imports` lists module names that may be imported.
pub fn analyze(src: &str, allowed_imports: &[String]) -> Result<LearnedModule, SourceError> {
    if src.len() > MAX_SOURCE_BYTES {
        return Err(SourceError {
            kind: "SandboxError".into(),
            line: 1,
            col: 1,
            message: format!("the source is {} bytes; at most {MAX_SOURCE_BYTES} are accepted", src.len()),
        });
    }
    check_nesting(src)?;
    let parsed = rustpython_ruff_python_parser::parse_module(src)
        .map_err(|e| error_at(src, e.location, "SyntaxError", e.error.to_string()))?;
    let body = &parsed.syntax().body;
    let mut check = DunderCheck { src, error: None, depth: 0 };
    for stmt in body {
        check.visit_stmt(stmt);
    }
    if let Some(e) = check.error {
        return Err(e);
    }
    let mut kept = Vec::new();
    let mut functions = Vec::new();
    let mut dropped = Vec::new();
    for (i, stmt) in body.iter().enumerate() {
        let text = slice(src, stmt.range());
        let (line, _) = line_col(src, stmt.range().start().to_usize());
        match stmt {
            Stmt::FunctionDef(def) => {
                let docstring = def.body.first().and_then(|s| match s {
                    Stmt::Expr(e) => match e.value.as_ref() {
                        Expr::StringLiteral(lit) => Some(lit.value.to_str().trim().to_string()),
                        _ => None,
                    },
                    _ => None,
                });
                let params = slice(src, def.parameters.range);
                let signature = format!("{}{}", def.name.as_str(), params.split_whitespace().collect::<Vec<_>>().join(" "));
                functions.retain(|f: &FunctionInfo| f.name != def.name.as_str());
                functions.push(FunctionInfo { name: def.name.to_string(), signature, docstring, source: text.to_string(), line });
                kept.push(text);
            }
            Stmt::ClassDef(_) | Stmt::Assign(_) | Stmt::AnnAssign(_) | Stmt::Pass(_) => kept.push(text),
            Stmt::Expr(e) if i == 0 && matches!(e.value.as_ref(), Expr::StringLiteral(_)) => {}
            Stmt::Import(imp) => {
                for alias in &imp.names {
                    if !allowed_imports.iter().any(|m| m == alias.name.as_str()) {
                        return Err(error_at(src, imp.range, "ImportError", format!("importing '{}' is not allowed in learned actions", alias.name)));
                    }
                }
                kept.push(text);
            }
            Stmt::ImportFrom(imp) => {
                let module = imp.module.as_ref().map(|m| m.as_str()).unwrap_or("");
                if !allowed_imports.iter().any(|m| m == module) {
                    return Err(error_at(src, imp.range, "ImportError", format!("importing from '{module}' is not allowed in learned actions")));
                }
                kept.push(text);
            }
            _ => dropped.push(Dropped { line, text: text.to_string() }),
        }
    }
    Ok(LearnedModule { runnable: kept.join("\n\n") + "\n", functions, dropped })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extracts_functions_and_drops_top_level_calls() {
        let src = "\"\"\"Learned.\"\"\"\nLIMIT = 3\n\ndef stack_all(blocks, base='b1'):\n    \"\"\"Stacks blocks.\"\"\"\n    for b in blocks:\n        Stack(b, base)\n\n# Usage\nstack_all(['b2'])\n";
        let m = analyze(src, &[]).unwrap();
        assert_eq!(m.functions.len(), 1);
        let f = &m.functions[0];
        assert_eq!(f.signature, "stack_all(blocks, base='b1')");
        assert_eq!(f.docstring.as_deref(), Some("Stacks blocks."));
        assert_eq!(f.line, 4);
        assert_eq!(m.dropped, vec![Dropped { line: 10, text: "stack_all(['b2'])".into() }]);
        assert!(m.runnable.contains("LIMIT = 3") && !m.runnable.contains("stack_all(['b2'])"));
    }

    #[test]
    fn syntax_errors_have_line_and_column() {
        let e = analyze("def f(:\n    pass\n", &[]).unwrap_err();
        assert_eq!((e.kind.as_str(), e.line, e.col), ("SyntaxError", 1, 7));
        let e = analyze("def f():\n    return [1,\n", &[]).unwrap_err();
        assert_eq!(e.kind, "SyntaxError");
    }

    #[test]
    fn refuses_imports_and_dunders() {
        let e = analyze("import os\n", &[]).unwrap_err();
        assert_eq!((e.kind.as_str(), e.line), ("ImportError", 1));
        assert!(analyze("import math\n", &["math".to_string()]).is_ok());
        let e = analyze("def f():\n    return ().__class__.__base__\n", &[]).unwrap_err();
        assert_eq!((e.kind.as_str(), e.line, e.col), ("SandboxError", 2, 12));
        let deep = format!("x = {}1{}\n", "(".repeat(500), ")".repeat(500));
        assert_eq!(analyze(&deep, &[]).unwrap_err().kind, "SyntaxError");
        assert!(analyze(&"x = 1\n".repeat(100_000), &[]).is_err());
    }
}
