//! The action-call syntax shared by every environment: one Python-style call such as
//! `Unstack('b2', 'b3')` whose arguments are Python literals. The Python runtime evaluates richer
//! code; this parser is what environments and `play` use for a single basic action.

use std::fmt;

/// A Python literal value.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(tag = "type", content = "value", rename_all = "lowercase")]
pub enum Value {
    Str(String),
    Int(i64),
    Float(f64),
    Bool(bool),
    None,
    List(Vec<Value>),
    Tuple(Vec<Value>),
    Dict(Vec<(Value, Value)>),
}

impl Value {
    pub fn as_str(&self) -> Option<&str> {
        match self {
            Value::Str(s) => Some(s),
            _ => None,
        }
    }

    /// Python's `type(v).__name__`, for error messages.
    pub fn type_name(&self) -> &'static str {
        match self {
            Value::Str(_) => "str",
            Value::Int(_) => "int",
            Value::Float(_) => "float",
            Value::Bool(_) => "bool",
            Value::None => "NoneType",
            Value::List(_) => "list",
            Value::Tuple(_) => "tuple",
            Value::Dict(_) => "dict",
        }
    }

    /// Python's `str(v)`: what `"{}".format(v)` inserts.
    pub fn to_py_str(&self) -> String {
        match self {
            Value::Str(s) => s.clone(),
            other => other.to_string(),
        }
    }
}

/// Python's `repr(v)`.
impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fn seq(f: &mut fmt::Formatter<'_>, items: &[Value]) -> fmt::Result {
            for (i, v) in items.iter().enumerate() {
                if i > 0 {
                    f.write_str(", ")?;
                }
                write!(f, "{v}")?;
            }
            Ok(())
        }
        match self {
            Value::Str(s) => {
                let quote = if s.contains('\'') && !s.contains('"') { '"' } else { '\'' };
                write!(f, "{quote}")?;
                for c in s.chars() {
                    match c {
                        '\\' => f.write_str("\\\\")?,
                        '\n' => f.write_str("\\n")?,
                        '\t' => f.write_str("\\t")?,
                        '\r' => f.write_str("\\r")?,
                        c if c == quote => write!(f, "\\{c}")?,
                        c => write!(f, "{c}")?,
                    }
                }
                write!(f, "{quote}")
            }
            Value::Int(i) => write!(f, "{i}"),
            Value::Float(x) if x.fract() == 0.0 && x.is_finite() && x.abs() < 1e16 => write!(f, "{x:.1}"),
            Value::Float(x) => write!(f, "{x}"),
            Value::Bool(true) => f.write_str("True"),
            Value::Bool(false) => f.write_str("False"),
            Value::None => f.write_str("None"),
            Value::List(items) => {
                f.write_str("[")?;
                seq(f, items)?;
                f.write_str("]")
            }
            Value::Tuple(items) => {
                f.write_str("(")?;
                seq(f, items)?;
                if items.len() == 1 {
                    f.write_str(",")?;
                }
                f.write_str(")")
            }
            Value::Dict(items) => {
                f.write_str("{")?;
                for (i, (k, v)) in items.iter().enumerate() {
                    if i > 0 {
                        f.write_str(", ")?;
                    }
                    write!(f, "{k}: {v}")?;
                }
                f.write_str("}")
            }
        }
    }
}

/// A parsed call: a function name with positional and keyword arguments.
#[derive(Debug, Clone, PartialEq)]
pub struct Call {
    pub name: String,
    pub args: Vec<Value>,
    pub kwargs: Vec<(String, Value)>,
}

impl fmt::Display for Call {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}(", self.name)?;
        let mut first = true;
        for a in &self.args {
            if !first {
                f.write_str(", ")?;
            }
            first = false;
            write!(f, "{a}")?;
        }
        for (k, v) in &self.kwargs {
            if !first {
                f.write_str(", ")?;
            }
            first = false;
            write!(f, "{k}={v}")?;
        }
        f.write_str(")")
    }
}

/// Why a line is not a single call with literal arguments.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum CallError {
    #[error("the action is empty")]
    Empty,
    #[error("expected an action call such as Name('arg'), found {0}")]
    NotACall(String),
    #[error("unexpected text after the call: {0:?}")]
    Trailing(String),
    #[error("at character {pos}: {message}")]
    Syntax { pos: usize, message: String },
}

/// Parses exactly one call; whitespace around it is allowed, anything else is an error.
pub fn parse_call(line: &str) -> Result<Call, CallError> {
    let text = line.trim();
    if text.is_empty() {
        return Err(CallError::Empty);
    }
    let mut p = Parser { src: text, pos: 0 };
    let name = p.identifier().ok_or_else(|| CallError::NotACall(quote_snippet(text)))?;
    p.skip_ws();
    if !p.eat('(') {
        return Err(CallError::NotACall(quote_snippet(text)));
    }
    let mut call = Call { name, args: vec![], kwargs: vec![] };
    p.skip_ws();
    if !p.eat(')') {
        loop {
            p.skip_ws();
            let save = p.pos;
            let keyword = p.identifier().filter(|_| {
                p.skip_ws();
                p.peek() == Some('=') && p.src[p.pos..].chars().nth(1) != Some('=')
            });
            match keyword {
                Some(k) => {
                    p.eat('=');
                    let v = p.value(0)?;
                    if call.kwargs.iter().any(|(n, _)| *n == k) {
                        return Err(p.error(format!("keyword argument '{k}' repeated")));
                    }
                    call.kwargs.push((k, v));
                }
                None => {
                    p.pos = save;
                    let v = p.value(0)?;
                    if !call.kwargs.is_empty() {
                        return Err(p.error("positional argument follows keyword argument"));
                    }
                    call.args.push(v);
                }
            }
            p.skip_ws();
            if p.eat(')') {
                break;
            }
            if !p.eat(',') {
                return Err(p.error("expected ',' or ')'"));
            }
            p.skip_ws();
            if p.eat(')') {
                break;
            }
        }
    }
    p.skip_ws();
    if p.pos < p.src.len() {
        return Err(CallError::Trailing(p.src[p.pos..].to_string()));
    }
    Ok(call)
}

fn quote_snippet(text: &str) -> String {
    let snippet: String = text.chars().take(40).collect();
    if snippet.len() < text.len() {
        format!("{snippet:?}…")
    } else {
        format!("{snippet:?}")
    }
}

const MAX_DEPTH: usize = 32;

struct Parser<'a> {
    src: &'a str,
    pos: usize,
}

impl Parser<'_> {
    fn peek(&self) -> Option<char> {
        self.src[self.pos..].chars().next()
    }

    fn eat(&mut self, c: char) -> bool {
        if self.peek() == Some(c) {
            self.pos += c.len_utf8();
            true
        } else {
            false
        }
    }

    fn skip_ws(&mut self) {
        while let Some(c) = self.peek() {
            if c.is_whitespace() {
                self.pos += c.len_utf8();
            } else {
                break;
            }
        }
    }

    fn error(&self, message: impl Into<String>) -> CallError {
        CallError::Syntax { pos: self.src[..self.pos].chars().count() + 1, message: message.into() }
    }

    fn identifier(&mut self) -> Option<String> {
        let start = self.pos;
        let mut chars = self.src[self.pos..].char_indices();
        match chars.next() {
            Some((_, c)) if c.is_alphabetic() || c == '_' => {}
            _ => return None,
        }
        let mut end = self.src.len();
        for (i, c) in chars {
            if !(c.is_alphanumeric() || c == '_') {
                end = self.pos + i;
                break;
            }
        }
        self.pos = end;
        Some(self.src[start..end].to_string())
    }

    fn value(&mut self, depth: usize) -> Result<Value, CallError> {
        if depth > MAX_DEPTH {
            return Err(self.error("arguments are nested too deeply"));
        }
        self.skip_ws();
        match self.peek() {
            None => Err(self.error("expected an argument")),
            Some('\'') | Some('"') => self.string(),
            Some('[') => {
                self.pos += 1;
                Ok(Value::List(self.sequence(']', depth)?.0))
            }
            Some('(') => {
                self.pos += 1;
                let (items, trailing_comma) = self.sequence(')', depth)?;
                match <[Value; 1]>::try_from(items) {
                    Ok([one]) if !trailing_comma => Ok(one),
                    Ok(one) => Ok(Value::Tuple(one.into())),
                    Err(items) => Ok(Value::Tuple(items)),
                }
            }
            Some('{') => {
                self.pos += 1;
                self.dict(depth)
            }
            Some(c) if c.is_ascii_digit() || c == '-' || c == '+' || c == '.' => self.number(),
            Some(c) if c.is_alphabetic() || c == '_' => {
                let start = self.pos;
                let word = self.identifier().unwrap_or_default();
                match word.as_str() {
                    "True" => Ok(Value::Bool(true)),
                    "False" => Ok(Value::Bool(false)),
                    "None" => Ok(Value::None),
                    _ => {
                        self.pos = start;
                        Err(self.error(format!("'{word}' is not a literal; arguments must be quoted strings or other literals")))
                    }
                }
            }
            Some(c) => Err(self.error(format!("unexpected character {c:?}"))),
        }
    }

    fn sequence(&mut self, close: char, depth: usize) -> Result<(Vec<Value>, bool), CallError> {
        let mut items = Vec::new();
        let mut trailing_comma = false;
        loop {
            self.skip_ws();
            if self.eat(close) {
                return Ok((items, trailing_comma));
            }
            items.push(self.value(depth + 1)?);
            self.skip_ws();
            trailing_comma = self.eat(',');
            if !trailing_comma {
                self.skip_ws();
                if self.eat(close) {
                    return Ok((items, false));
                }
                return Err(self.error(format!("expected ',' or '{close}'")));
            }
        }
    }

    fn dict(&mut self, depth: usize) -> Result<Value, CallError> {
        let mut items = Vec::new();
        loop {
            self.skip_ws();
            if self.eat('}') {
                return Ok(Value::Dict(items));
            }
            let k = self.value(depth + 1)?;
            self.skip_ws();
            if !self.eat(':') {
                return Err(self.error("expected ':' in a dict"));
            }
            let v = self.value(depth + 1)?;
            items.push((k, v));
            self.skip_ws();
            if !self.eat(',') {
                self.skip_ws();
                if self.eat('}') {
                    return Ok(Value::Dict(items));
                }
                return Err(self.error("expected ',' or '}'"));
            }
        }
    }

    fn number(&mut self) -> Result<Value, CallError> {
        let start = self.pos;
        while let Some(c) = self.peek() {
            if c.is_ascii_alphanumeric() || matches!(c, '.' | '-' | '+' | '_') {
                // A sign is only part of a number at the start or after an exponent.
                if (c == '-' || c == '+') && self.pos > start {
                    let prev = self.src.as_bytes()[self.pos - 1];
                    if prev != b'e' && prev != b'E' {
                        break;
                    }
                }
                self.pos += 1;
            } else {
                break;
            }
        }
        let text: String = self.src[start..self.pos].chars().filter(|&c| c != '_').collect();
        if let Ok(i) = text.parse::<i64>() {
            return Ok(Value::Int(i));
        }
        match text.parse::<f64>() {
            Ok(x) if !text.chars().any(|c| c.is_ascii_alphabetic() && c != 'e' && c != 'E') => Ok(Value::Float(x)),
            _ => {
                self.pos = start;
                Err(self.error(format!("'{text}' is not a number")))
            }
        }
    }

    fn string(&mut self) -> Result<Value, CallError> {
        let Some(quote) = self.peek() else { return Err(self.error("expected a string".to_string())) };
        let start = self.pos;
        self.pos += 1;
        let mut out = String::new();
        loop {
            let Some(c) = self.peek() else {
                self.pos = start;
                return Err(self.error("this string is never closed"));
            };
            self.pos += c.len_utf8();
            match c {
                c if c == quote => return Ok(Value::Str(out)),
                '\\' => {
                    let Some(e) = self.peek() else { continue };
                    self.pos += e.len_utf8();
                    match e {
                        'n' => out.push('\n'),
                        't' => out.push('\t'),
                        'r' => out.push('\r'),
                        '0' => out.push('\0'),
                        '\\' | '\'' | '"' => out.push(e),
                        other => {
                            out.push('\\');
                            out.push(other);
                        }
                    }
                }
                '\n' => {
                    self.pos = start;
                    return Err(self.error("this string is never closed"));
                }
                c => out.push(c),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn parses_calls() {
        let c = parse_call("  Unstack('b2', \"b3\")  ").unwrap();
        assert_eq!(c.name, "Unstack");
        assert_eq!(c.args, vec![Value::Str("b2".into()), Value::Str("b3".into())]);
        let c = parse_call("f(['b1', 2, (3.5, None)], n=-7, d={'k': True})").unwrap();
        assert_eq!(c.to_string(), "f(['b1', 2, (3.5, None)], n=-7, d={'k': True})");
        assert_eq!(parse_call("f()").unwrap().args, vec![]);
        assert_eq!(parse_call("f((1,))").unwrap().args, vec![Value::Tuple(vec![Value::Int(1)])]);
    }

    #[test]
    fn rejects_bad_lines() {
        assert_eq!(parse_call("   "), Err(CallError::Empty));
        assert!(matches!(parse_call("pickup b1"), Err(CallError::NotACall(_))));
        assert!(matches!(parse_call("Pickup('b1') now"), Err(CallError::Trailing(_))));
        assert!(matches!(parse_call("Pickup(b1)"), Err(CallError::Syntax { .. })));
        assert!(matches!(parse_call("Pickup('b1"), Err(CallError::Syntax { .. })));
        assert!(matches!(parse_call("Pickup(x='a', 'b')"), Err(CallError::Syntax { .. })));
        let deep = format!("f({}{})", "[".repeat(100), "]".repeat(100));
        assert!(matches!(parse_call(&deep), Err(CallError::Syntax { .. })));
    }

    proptest! {
        #[test]
        fn never_panics(s in "\\PC{0,60}") {
            let _ = parse_call(&s);
        }

        #[test]
        fn display_round_trips(name in "[A-Za-z_][A-Za-z0-9_]{0,8}", args in proptest::collection::vec("[ -~]{0,8}", 0..4)) {
            let call = Call { name, args: args.into_iter().map(Value::Str).collect(), kwargs: vec![] };
            prop_assert_eq!(parse_call(&call.to_string()).unwrap(), call);
        }
    }
}
