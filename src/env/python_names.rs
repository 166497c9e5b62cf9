//! Python names for names that come from outside Python. A PDDL domain names its actions and
//! parameters freely (`drive-truck`, `?loc-from`, `?from`, `?class`); the sandbox defines one
//! function per basic action with these names, the prompts show them as signatures and the
//! agent writes calls with them, so every one of them must be a Python identifier. This module
//! is the one mapping all of them use: characters Python does not allow become `_`, a keyword
//! gets a `_` suffix (`from_`), and names that would collide are told apart by a number, in an
//! order that depends on the names alone. Object names are never mapped: calls pass them as
//! strings and observations keep them as the domain writes them.

use std::collections::HashSet;

/// Python 3's keywords: names that cannot be a function or a parameter. The soft keywords
/// (`match`, `case`, `type`, `_`) are ordinary names outside their statements.
pub const PYTHON_KEYWORDS: &[&str] = &[
    "False", "None", "True", "and", "as", "assert", "async", "await", "break", "class", "continue", "def", "del", "elif", "else", "except", "finally", "for",
    "from", "global", "if", "import", "in", "is", "lambda", "nonlocal", "not", "or", "pass", "raise", "return", "try", "while", "with", "yield",
];

/// Python's builtins (functions, constants, exception classes). A basic action with one of
/// these names would hide the builtin from learned code, so actions are named around them.
pub const PYTHON_BUILTINS: &[&str] = &[
    "abs",
    "aiter",
    "all",
    "anext",
    "any",
    "ascii",
    "bin",
    "bool",
    "bytearray",
    "bytes",
    "callable",
    "chr",
    "classmethod",
    "complex",
    "delattr",
    "dict",
    "dir",
    "divmod",
    "enumerate",
    "filter",
    "float",
    "format",
    "frozenset",
    "getattr",
    "globals",
    "hasattr",
    "hash",
    "hex",
    "id",
    "int",
    "isinstance",
    "issubclass",
    "iter",
    "len",
    "list",
    "locals",
    "map",
    "max",
    "min",
    "next",
    "object",
    "oct",
    "ord",
    "pow",
    "print",
    "property",
    "range",
    "repr",
    "reversed",
    "round",
    "set",
    "setattr",
    "slice",
    "sorted",
    "staticmethod",
    "str",
    "sum",
    "super",
    "tuple",
    "type",
    "vars",
    "zip",
    "Ellipsis",
    "NotImplemented",
    "__name__",
    "__doc__",
    "__debug__",
    "__build_class__",
    "ArithmeticError",
    "AssertionError",
    "AttributeError",
    "BaseException",
    "BaseExceptionGroup",
    "BlockingIOError",
    "BrokenPipeError",
    "BufferError",
    "BytesWarning",
    "ChildProcessError",
    "ConnectionAbortedError",
    "ConnectionError",
    "ConnectionRefusedError",
    "ConnectionResetError",
    "DeprecationWarning",
    "EOFError",
    "EncodingWarning",
    "EnvironmentError",
    "Exception",
    "ExceptionGroup",
    "FileExistsError",
    "FileNotFoundError",
    "FloatingPointError",
    "FutureWarning",
    "GeneratorExit",
    "IOError",
    "ImportError",
    "ImportWarning",
    "IndentationError",
    "IndexError",
    "InterruptedError",
    "IsADirectoryError",
    "KeyError",
    "KeyboardInterrupt",
    "LookupError",
    "MemoryError",
    "ModuleNotFoundError",
    "NameError",
    "NotADirectoryError",
    "NotImplementedError",
    "OSError",
    "OverflowError",
    "PendingDeprecationWarning",
    "PermissionError",
    "ProcessLookupError",
    "RecursionError",
    "ReferenceError",
    "ResourceWarning",
    "RuntimeError",
    "RuntimeWarning",
    "StopAsyncIteration",
    "StopIteration",
    "SyntaxError",
    "SyntaxWarning",
    "SystemError",
    "SystemExit",
    "TabError",
    "TimeoutError",
    "TypeError",
    "UnboundLocalError",
    "UnicodeDecodeError",
    "UnicodeEncodeError",
    "UnicodeError",
    "UnicodeTranslateError",
    "UnicodeWarning",
    "UserWarning",
    "ValueError",
    "Warning",
    "ZeroDivisionError",
];

/// Names the sandbox itself gives learned code besides the builtins (`src/python/prelude.py`).
const SANDBOX_NAMES: &[&str] = &["ActionFailed", "SandboxStop"];

/// Whether `name` can be written as a Python function or parameter name as it is. Only ASCII
/// names count: they are what every model writes back reliably.
pub fn is_identifier(name: &str) -> bool {
    let mut chars = name.chars();
    let Some(first) = chars.next() else { return false };
    (first.is_ascii_alphabetic() || first == '_') && chars.all(|c| c.is_ascii_alphanumeric() || c == '_') && !PYTHON_KEYWORDS.contains(&name)
}

/// The Python spelling of one name, before collisions are considered: `loc-from` →
/// `loc_from`, `from` → `from_`, `2nd` → `_2nd`.
pub fn identifier(name: &str) -> String {
    let mut out: String = name.chars().map(|c| if c.is_ascii_alphanumeric() || c == '_' { c } else { '_' }).collect();
    if !out.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_') {
        out.insert(0, '_');
    }
    if PYTHON_KEYWORDS.contains(&out.as_str()) {
        out.push('_');
    }
    out
}

/// Python names for a list of names, all different and none `reserved`. A name that already
/// is a Python name (and is not reserved) keeps it; the others are spelled by [`identifier`]
/// (a reserved spelling gets a `_` suffix) and, in list order, take that spelling or the first
/// free `spelling_2`, `spelling_3`, …. So `pick_up` stays `pick_up` and `pick-up` beside it
/// becomes `pick_up_2`, whichever the domain declares first.
pub fn unique_identifiers(names: &[&str], reserved: impl Fn(&str) -> bool) -> Vec<String> {
    let mut taken: HashSet<String> = HashSet::new();
    let mut out: Vec<Option<String>> = vec![None; names.len()];
    for (slot, name) in out.iter_mut().zip(names) {
        if is_identifier(name) && !reserved(name) && taken.insert(name.to_string()) {
            *slot = Some(name.to_string());
        }
    }
    for (slot, name) in out.iter_mut().zip(names) {
        if slot.is_some() {
            continue;
        }
        let mut base = identifier(name);
        if reserved(&base) {
            base.push('_');
        }
        let mut candidate = base.clone();
        let mut k = 2;
        while taken.contains(&candidate) || reserved(&candidate) {
            candidate = format!("{base}_{k}");
            k += 1;
        }
        taken.insert(candidate.clone());
        *slot = Some(candidate);
    }
    out.into_iter().map(Option::unwrap_or_default).collect()
}

/// Whether a basic action may not be called `name`: it would hide a builtin or a name the
/// sandbox gives learned code.
pub fn reserved_for_actions(name: &str) -> bool {
    PYTHON_BUILTINS.contains(&name) || SANDBOX_NAMES.contains(&name) || name.starts_with("_learnact")
}

/// Python names for a domain's actions, in the domain's order.
pub fn action_names(names: &[&str]) -> Vec<String> {
    unique_identifiers(names, reserved_for_actions)
}

/// Python names for one action's parameters (PDDL variables, with or without their `?`).
pub fn parameter_names(names: &[&str]) -> Vec<String> {
    let bare: Vec<&str> = names.iter().map(|n| n.trim_start_matches('?')).collect();
    unique_identifiers(&bare, |_| false)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keywords_hyphens_and_other_characters_become_python_names() {
        assert_eq!(
            parameter_names(&["?from", "?to", "?in", "?class", "?loc-from", "?obj.2", "?3rd"]),
            ["from_", "to", "in_", "class_", "loc_from", "obj_2", "_3rd"]
        );
        assert_eq!(action_names(&["drive-truck", "pick", "IS-GOAL", "lambda"]), ["drive_truck", "pick", "IS_GOAL", "lambda_"]);
        for name in action_names(&["from", "set", "for-all", "9lives", "a.b-c"]) {
            assert!(is_identifier(&name), "{name}");
        }
    }

    #[test]
    fn names_that_collide_get_numbers_and_valid_names_keep_theirs() {
        assert_eq!(action_names(&["pick-up", "pick_up", "pick.up"]), ["pick_up_2", "pick_up", "pick_up_3"]);
        assert_eq!(action_names(&["pick_up", "pick-up"]), ["pick_up", "pick_up_2"]);
        // The suffix itself may be taken by another action.
        assert_eq!(action_names(&["a-b", "a_b", "a_b_2"]), ["a_b_3", "a_b", "a_b_2"]);
        assert_eq!(parameter_names(&["?loc-from", "?loc_from", "?from", "?from_"]), ["loc_from_2", "loc_from", "from__2", "from_"]);
    }

    #[test]
    fn actions_do_not_hide_builtins_or_the_sandbox_names() {
        assert_eq!(action_names(&["set", "set_", "print", "ActionFailed"]), ["set__2", "set_", "print_", "ActionFailed_"]);
        // Parameters are local to their action and may reuse builtin names.
        assert_eq!(parameter_names(&["?type", "?set"]), ["type", "set"]);
    }

    #[test]
    fn every_name_of_a_crowded_list_is_a_distinct_python_name() {
        let names = ["b-c", "b_c", "b.c", "b_c_2", "from", "from_", "from-", "set", "set_", "9", "", "-"];
        let mapped = action_names(&names);
        let mut seen = HashSet::new();
        for name in &mapped {
            assert!(is_identifier(name) && !reserved_for_actions(name), "{name} in {mapped:?}");
            assert!(seen.insert(name.clone()), "{name} twice in {mapped:?}");
        }
    }
}
