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
    /// Every name the kept statements define (functions, classes, constants).
    pub names: Vec<String>,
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

/// Attributes of frames, code objects, tracebacks and generators: they lead to other
/// namespaces (`gen.gi_frame.f_back.f_globals`), so learned code may not touch them.
const FRAME_ATTRIBUTES: &[&str] = &[
    "gi_frame",
    "gi_code",
    "gi_yieldfrom",
    "gi_running",
    "cr_frame",
    "cr_code",
    "cr_await",
    "cr_origin",
    "ag_frame",
    "ag_code",
    "ag_await",
    "f_back",
    "f_globals",
    "f_locals",
    "f_builtins",
    "f_code",
    "f_trace",
    "f_lasti",
    "tb_frame",
    "tb_next",
    "tb_lasti",
    "co_code",
    "co_consts",
    "co_names",
    "co_varnames",
    "func_globals",
    "func_code",
];

/// Whether learned code may read or write this attribute name.
pub fn attribute_allowed(name: &str) -> bool {
    let dunder = name.starts_with("__") && name.ends_with("__") && !ALLOWED_DUNDERS.contains(&name);
    !dunder && !FRAME_ATTRIBUTES.contains(&name)
}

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
                    return Err(SourceError { kind: "SyntaxError".into(), line, col, message: format!("brackets are nested more than {MAX_NESTING} deep") });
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
    /// How many function or class bodies enclose the statement being checked.
    nested: usize,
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
            self.check_attribute(attr.attr.as_str(), attr.range);
            if self.error.is_some() {
                return;
            }
        }
        visitor::walk_expr(self, expr);
        self.depth -= 1;
    }

    fn visit_stmt(&mut self, stmt: &'a Stmt) {
        if self.error.is_some() {
            return;
        }
        // Imports inside functions are refused as well as top-level ones.
        if let Stmt::Import(_) | Stmt::ImportFrom(_) = stmt {
            if self.nested > 0 {
                self.error = Some(error_at(self.src, stmt.range(), "ImportError", "imports are not allowed inside learned functions"));
                return;
            }
        }
        let def = matches!(stmt, Stmt::FunctionDef(_) | Stmt::ClassDef(_));
        self.nested += def as usize;
        visitor::walk_stmt(self, stmt);
        self.nested -= def as usize;
    }

    fn visit_pattern_keyword(&mut self, keyword: &'a rustpython_ruff_python_ast::PatternKeyword) {
        // `case object(__class__=c)` reads an attribute without an attribute expression.
        self.check_attribute(keyword.attr.as_str(), keyword.range);
        if self.error.is_none() {
            visitor::walk_pattern_keyword(self, keyword);
        }
    }
}

impl DunderCheck<'_> {
    fn check_attribute(&mut self, name: &str, range: TextRange) {
        if !attribute_allowed(name) {
            self.error = Some(error_at(self.src, range, "SandboxError", format!("the attribute '{name}' is not allowed in learned actions")));
        }
    }
}

/// Whether an expression is a literal value (what a module constant may be).
fn is_literal(e: &Expr) -> bool {
    match e {
        Expr::StringLiteral(_) | Expr::BytesLiteral(_) | Expr::NumberLiteral(_) | Expr::BooleanLiteral(_) | Expr::NoneLiteral(_) => true,
        Expr::UnaryOp(u) => is_literal(&u.operand),
        Expr::Tuple(t) => t.elts.iter().all(is_literal),
        Expr::List(l) => l.elts.iter().all(is_literal),
        Expr::Set(s) => s.elts.iter().all(is_literal),
        Expr::Dict(d) => d.items.iter().all(|item| item.key.as_ref().is_some_and(is_literal) && is_literal(&item.value)),
        _ => false,
    }
}

/// The names a top-level statement defines.
pub fn defined_names(stmt: &Stmt) -> Vec<String> {
    let target_names = |t: &Expr| -> Vec<String> {
        match t {
            Expr::Name(n) => vec![n.id.to_string()],
            Expr::Tuple(tu) => tu.elts.iter().filter_map(|e| if let Expr::Name(n) = e { Some(n.id.to_string()) } else { None }).collect(),
            _ => vec![],
        }
    };
    match stmt {
        Stmt::FunctionDef(d) => vec![d.name.to_string()],
        Stmt::ClassDef(c) => vec![c.name.to_string()],
        Stmt::Assign(a) => a.targets.iter().flat_map(target_names).collect(),
        Stmt::AnnAssign(a) => target_names(&a.target),
        _ => vec![],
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
    let parsed = rustpython_ruff_python_parser::parse_module(src).map_err(|e| error_at(src, e.location, "SyntaxError", e.error.to_string()))?;
    let body = &parsed.syntax().body;
    let mut check = DunderCheck { src, error: None, depth: 0, nested: 0 };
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
                let source = with_comments(src, stmt.range()).to_string();
                functions.push(FunctionInfo { name: def.name.to_string(), signature, docstring, source, line });
                kept.push(text);
            }
            Stmt::ClassDef(_) | Stmt::Pass(_) => kept.push(text),
            // Module constants must be literal values: anything else (a test call assigned to a
            // name, a lambda standing in for a basic action) would run code at load time.
            Stmt::Assign(a) if is_literal(&a.value) => kept.push(text),
            Stmt::AnnAssign(a) if a.value.as_deref().is_some_and(is_literal) => kept.push(text),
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
    let names = body.iter().filter(|s| !matches!(s, Stmt::Expr(_))).flat_map(defined_names).collect();
    Ok(LearnedModule { runnable: kept.join("\n\n") + "\n", functions, dropped, names })
}

/// A function's text with the comments that belong to it: the comment lines right above its
/// `def` (or decorators), a comment at the end of its last line, and comment lines indented
/// into its block after its last statement. The parser's range stops at the last statement, so
/// without this a reviewer's comments would be lost when their edit is adopted.
fn with_comments(src: &str, range: TextRange) -> &str {
    let (start, end) = (range.start().to_usize(), range.end().to_usize());
    let def_line = src[..start].rfind('\n').map_or(0, |i| i + 1);
    let indent = start - def_line;
    let mut first = def_line;
    while first > 0 {
        let above = src[..first - 1].rfind('\n').map_or(0, |i| i + 1);
        if !src[above..first - 1].trim_start().starts_with('#') {
            break;
        }
        first = above;
    }
    let line_end = |from: usize| src[from..].find('\n').map_or(src.len(), |i| from + i);
    let mut last = line_end(end);
    while last < src.len() {
        let next = line_end(last + 1);
        let line = &src[last + 1..next];
        let body = line.trim_start();
        if !(body.starts_with('#') && line.len() - body.len() > indent) {
            break;
        }
        last = next;
    }
    &src[first..last]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_function_keeps_its_comments() {
        let src = "# Moves one block.\n# Two lines of it.\ndef move(b, x):\n    # lift it first\n    Unstack(b, x)  # from x\n    Putdown(b)  # then down\n    # done\n# not mine\nmove('a', 'b')\n";
        let m = analyze(src, &[]).unwrap();
        assert_eq!(
            m.functions[0].source,
            "# Moves one block.\n# Two lines of it.\ndef move(b, x):\n    # lift it first\n    Unstack(b, x)  # from x\n    Putdown(b)  # then down\n    # done"
        );
        let plain = analyze("x = 1\n\ndef f():\n    return 1\n", &[]).unwrap();
        assert_eq!(plain.functions[0].source, "def f():\n    return 1");
    }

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
        let e = analyze("def f():\n    import os\n", &[]).unwrap_err();
        assert_eq!((e.kind.as_str(), e.line), ("ImportError", 2));
        let e = analyze("def f(g):\n    return g.gi_frame.f_back\n", &[]).unwrap_err();
        assert_eq!(e.kind, "SandboxError");
        let e = analyze("def f(x):\n    match x:\n        case object(__class__=c):\n            return c\n", &[]).unwrap_err();
        assert_eq!((e.kind.as_str(), e.line), ("SandboxError", 3));
    }

    #[test]
    fn only_literal_constants_are_kept() {
        let m = analyze("A = 3\nB = (1, -2, 'x', {'k': [None]})\nr = f([1])\nStack = lambda *a: 'ok'\n", &[]).unwrap();
        assert!(m.runnable.contains("A = 3") && m.runnable.contains("B = "));
        assert_eq!(m.dropped.iter().map(|d| d.line).collect::<Vec<_>>(), vec![3, 4]);
    }
}
