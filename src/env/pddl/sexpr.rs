//! Tokeniser and s-expression reader for PDDL text, keeping line and column of every token so
//! that malformed input can be reported precisely. It is the crate's one reader: STRIPS domains
//! and problems, problem sets and ALFWorld's game files all go through it.
//!
//! Lists are read with an explicit stack and may nest at most [`MAX_DEPTH`] deep: every later
//! pass over the tree (the formula builders, and `Drop` itself) recurses, so a file of a hundred
//! thousand `(` must be refused here, with one sentence, instead of overflowing the stack later.

use std::fmt;

/// A position in the source text (1-based line and column).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Pos {
    pub line: usize,
    pub col: usize,
}

impl fmt::Display for Pos {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "line {}, column {}", self.line, self.col)
    }
}

/// A syntax or structure error in a PDDL file, or a feature that is well-formed PDDL but beyond
/// the classical subset (then `unsupported` names it).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PddlError {
    pub pos: Pos,
    pub message: String,
    pub unsupported: Option<String>,
}

impl PddlError {
    pub fn new(pos: Pos, message: impl Into<String>) -> Self {
        PddlError { pos, message: message.into(), unsupported: None }
    }

    /// Well-formed PDDL that needs more than a classical planner reads (durations, numbers).
    pub fn unsupported(pos: Pos, feature: impl Into<String>) -> Self {
        let feature = feature.into();
        PddlError { pos, message: format!("unsupported PDDL: {feature}"), unsupported: Some(feature) }
    }
}

impl fmt::Display for PddlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.unsupported {
            Some(feature) => write!(f, "unsupported PDDL: {feature} ({})", self.pos),
            None => write!(f, "{}: {}", self.pos, self.message),
        }
    }
}

impl std::error::Error for PddlError {}

/// One node of the s-expression tree: an atom (symbol, variable, keyword) or a list.
#[derive(Debug, Clone, PartialEq)]
pub enum Sexpr {
    Atom { text: String, pos: Pos },
    List { items: Vec<Sexpr>, pos: Pos, end: Pos },
}

impl Sexpr {
    pub fn pos(&self) -> Pos {
        match self {
            Sexpr::Atom { pos, .. } | Sexpr::List { pos, .. } => *pos,
        }
    }

    pub fn atom(&self) -> Option<&str> {
        match self {
            Sexpr::Atom { text, .. } => Some(text),
            Sexpr::List { .. } => None,
        }
    }

    pub fn list(&self) -> Option<&[Sexpr]> {
        match self {
            Sexpr::List { items, .. } => Some(items),
            Sexpr::Atom { .. } => None,
        }
    }

    /// The end of this expression (the closing parenthesis of a list).
    pub fn end(&self) -> Pos {
        match self {
            Sexpr::Atom { text, pos } => Pos { line: pos.line, col: pos.col + text.chars().count() },
            Sexpr::List { end, .. } => *end,
        }
    }
}

#[derive(Debug)]
enum Token {
    Open(Pos),
    Close(Pos),
    Atom(String, Pos),
}

/// Splits PDDL text into tokens. Names are lower-cased (PDDL is case-insensitive). A `?` always
/// starts a new token, which is what real files like barman's `?l - level?l1 - level` need.
fn tokenize(src: &str) -> Result<Vec<Token>, PddlError> {
    let mut tokens = Vec::new();
    let mut line = 1;
    let mut col = 1;
    let mut current: Option<(String, Pos)> = None;
    let mut chars = src.chars().peekable();
    let flush = |current: &mut Option<(String, Pos)>, tokens: &mut Vec<Token>| {
        if let Some((text, pos)) = current.take() {
            tokens.push(Token::Atom(text, pos));
        }
    };
    while let Some(c) = chars.next() {
        let pos = Pos { line, col };
        match c {
            '(' => {
                flush(&mut current, &mut tokens);
                tokens.push(Token::Open(pos));
            }
            ')' => {
                flush(&mut current, &mut tokens);
                tokens.push(Token::Close(pos));
            }
            ';' => {
                flush(&mut current, &mut tokens);
                while let Some(&n) = chars.peek() {
                    if n == '\n' {
                        break;
                    }
                    chars.next();
                    col += 1;
                }
            }
            c if c.is_whitespace() => flush(&mut current, &mut tokens),
            '?' => {
                flush(&mut current, &mut tokens);
                current = Some(("?".to_string(), pos));
            }
            c if c.is_control() => {
                return Err(PddlError::new(pos, format!("unexpected control character {:?}", c)));
            }
            c => match &mut current {
                Some((text, _)) => text.extend(c.to_lowercase()),
                None => current = Some((c.to_lowercase().collect(), pos)),
            },
        }
        if c == '\n' {
            line += 1;
            col = 1;
        } else {
            col += 1;
        }
    }
    flush(&mut current, &mut tokens);
    Ok(tokens)
}

/// How deep lists may nest. Real domains and problems stay below 20; the limit only has to keep
/// the recursive passes over the tree well inside a thread's stack (2 MiB for test threads).
pub const MAX_DEPTH: usize = 500;

/// Reads exactly one top-level s-expression (a `(define ...)`), rejecting trailing content.
pub fn parse_one(src: &str) -> Result<Sexpr, PddlError> {
    let tokens = tokenize(src)?;
    let mut iter = tokens.into_iter().peekable();
    let expr = match iter.next() {
        None => return Err(PddlError::new(Pos { line: 1, col: 1 }, "the file is empty")),
        Some(Token::Open(pos)) => read_list(pos, &mut iter, MAX_DEPTH, "this '(' is never closed")?,
        Some(Token::Close(pos)) => return Err(PddlError::new(pos, "unexpected ')'")),
        Some(Token::Atom(text, pos)) => return Err(PddlError::new(pos, format!("expected '(' but found '{text}'"))),
    };
    if let Some(tok) = iter.next() {
        let (pos, what) = match tok {
            Token::Open(p) => (p, "'('".to_string()),
            Token::Close(p) => (p, "')'".to_string()),
            Token::Atom(t, p) => (p, format!("'{t}'")),
        };
        return Err(PddlError::new(pos, format!("unexpected {what} after the end of the definition")));
    }
    Ok(expr)
}

/// Reads every top-level expression of `src`, lists and atoms alike. ALFWorld's problem files
/// need this: their goal sometimes follows the closing parenthesis of `(define ...)`. Such files
/// are often cut off in transfer, so an unclosed list says so.
pub fn parse_all(src: &str) -> Result<Vec<Sexpr>, PddlError> {
    let mut iter = tokenize(src)?.into_iter().peekable();
    let mut out = Vec::new();
    while let Some(tok) = iter.next() {
        match tok {
            Token::Open(pos) => out.push(read_list(pos, &mut iter, MAX_DEPTH, "the text ends before this '(' is closed (truncated?)")?),
            Token::Close(pos) => return Err(PddlError::new(pos, "unexpected ')' with no '(' open")),
            Token::Atom(text, pos) => out.push(Sexpr::Atom { text, pos }),
        }
    }
    Ok(out)
}

/// Reads the list opened at `open` up to its closing parenthesis, refusing to nest more than
/// `max_depth` lists (the outermost counts as one); `unclosed` is the error at the end of input.
fn read_list(open: Pos, iter: &mut std::iter::Peekable<std::vec::IntoIter<Token>>, max_depth: usize, unclosed: &str) -> Result<Sexpr, PddlError> {
    // The innermost open list (its position and the items read so far) and the lists around
    // it, outermost first.
    let mut current: (Pos, Vec<Sexpr>) = (open, Vec::new());
    let mut outer: Vec<(Pos, Vec<Sexpr>)> = Vec::new();
    loop {
        match iter.next() {
            None => return Err(PddlError::new(current.0, unclosed)),
            Some(Token::Close(end)) => {
                let list = Sexpr::List { items: std::mem::take(&mut current.1), pos: current.0, end };
                match outer.pop() {
                    Some(parent) => {
                        current = parent;
                        current.1.push(list);
                    }
                    None => return Ok(list),
                }
            }
            Some(Token::Open(pos)) => {
                if outer.len() + 1 >= max_depth {
                    return Err(PddlError::new(pos, format!("lists are nested deeper than {max_depth} levels")));
                }
                outer.push(std::mem::replace(&mut current, (pos, Vec::new())));
            }
            Some(Token::Atom(text, pos)) => current.1.push(Sexpr::Atom { text, pos }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splits_before_question_mark() {
        let e = parse_one("(a ?l - level?l1 - level)").unwrap();
        let atoms: Vec<_> = e.list().unwrap().iter().map(|s| s.atom().unwrap().to_string()).collect();
        assert_eq!(atoms, ["a", "?l", "-", "level", "?l1", "-", "level"]);
    }

    #[test]
    fn reports_unclosed_paren_with_position() {
        let err = parse_one("(define\n  (domain x)\n  (:predicates (on ?x)\n").unwrap_err();
        assert_eq!(err.pos, Pos { line: 3, col: 3 }, "the innermost unclosed list");
        let err = parse_one("(define (domain x)) )").unwrap_err();
        assert_eq!(err.pos, Pos { line: 1, col: 21 });
    }

    #[test]
    fn deep_nesting_is_one_error_not_a_stack_overflow() {
        let deep = format!("{}{}", "(".repeat(100_000), ")".repeat(100_000));
        let err = parse_one(&deep).unwrap_err();
        assert_eq!(err.to_string(), format!("line 1, column {}: lists are nested deeper than {MAX_DEPTH} levels", MAX_DEPTH + 1));
        let unclosed = "(".repeat(100_000);
        assert!(parse_one(&unclosed).unwrap_err().message.contains("nested deeper"));
        // The limit itself is accepted, and the tree it gives drops without trouble.
        let at_limit = format!("{}{}", "(".repeat(MAX_DEPTH), ")".repeat(MAX_DEPTH));
        assert!(parse_one(&at_limit).is_ok());
    }

    #[test]
    fn parse_all_keeps_every_top_level_expression() {
        let all = parse_all("(define (problem p)) (:goal (x)) stray").unwrap();
        assert_eq!(all.len(), 3);
        assert_eq!(all[2].atom(), Some("stray"));
        assert!(parse_all("(a (b)").unwrap_err().message.contains("truncated"));
        assert_eq!(parse_all("(a))").unwrap_err().pos, Pos { line: 1, col: 4 });
        let deep = format!("{}{}", "(".repeat(100_000), ")".repeat(100_000));
        assert!(parse_all(&deep).unwrap_err().message.contains("nested deeper"));
    }

    #[test]
    fn comments_and_case() {
        let e = parse_one("; hello\n(Define ; c\n (DOMAIN X))").unwrap();
        assert_eq!(e.list().unwrap()[0].atom(), Some("define"));
        assert_eq!(e.list().unwrap()[1].pos(), Pos { line: 3, col: 2 });
    }
}
