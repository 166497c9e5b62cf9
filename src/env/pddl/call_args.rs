//! Matching a call's arguments to an action's parameters as Python would, for both dialects.

use crate::env::{Call, Value};

/// Matches positional and keyword arguments to parameters as Python would, reporting a
/// TypeError-like message.
pub(super) fn bind_arguments(params: &[String], call: &Call) -> Result<Vec<Value>, String> {
    let n = params.len();
    if call.args.len() > n {
        return Err(format!("{} takes {n} argument{}, but {} were given.", call.name, plural(n), call.args.len()));
    }
    let mut slots: Vec<Option<Value>> = call.args.iter().cloned().map(Some).collect();
    slots.resize(n, None);
    for (k, v) in &call.kwargs {
        let Some(i) = params.iter().position(|p| p == k) else {
            return Err(format!("{} has no parameter named '{k}'.", call.name));
        };
        if slots[i].is_some() {
            return Err(format!("{} got two values for '{k}'.", call.name));
        }
        slots[i] = Some(v.clone());
    }
    let missing: Vec<&str> = params.iter().zip(&slots).filter(|(_, s)| s.is_none()).map(|(p, _)| p.as_str()).collect();
    if !missing.is_empty() {
        return Err(format!("{} is missing {}: {}.", call.name, if missing.len() == 1 { "an argument" } else { "arguments" }, missing.join(", ")));
    }
    Ok(slots.into_iter().map(Option::unwrap).collect())
}

fn plural(n: usize) -> &'static str {
    if n == 1 {
        ""
    } else {
        "s"
    }
}
