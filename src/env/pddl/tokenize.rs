//! Word tokeniser for the `learnact` dialect's free-text commands: the rules of NLTK's Penn
//! Treebank tokenizer (which the original environment applies through `nltk.word_tokenize`),
//! after a simple sentence split. Token boundaries decide which words name actions and objects,
//! so punctuation must be split off exactly where NLTK splits it.

use std::sync::LazyLock;

use regex::Regex;

struct Rule {
    re: Regex,
    rep: &'static str,
}

#[allow(clippy::expect_used, reason = "constant patterns, compiled by the unit tests")]
fn rules(list: &[(&str, &'static str)]) -> Vec<Rule> {
    list.iter().map(|(p, r)| Rule { re: Regex::new(p).expect("valid tokenizer regex"), rep: r }).collect()
}

static STARTING_QUOTES: LazyLock<Vec<Rule>> = LazyLock::new(|| rules(&[(r#"^""#, "``"), (r"(``)", " $1 "), (r#"([ (\[{<])("|'{2})"#, "$1 `` ")]));

static PUNCTUATION: LazyLock<Vec<Rule>> = LazyLock::new(|| {
    rules(&[
        (r"([:,])([^\d])", " $1 $2"),
        (r"([:,])$", " $1 "),
        (r"\.\.\.", " ... "),
        (r"[;@#$%&]", " $0 "),
        (r#"([^.])(\.)([\])}>"']*)\s*$"#, "$1 $2$3 "),
        (r"[?!]", " $0 "),
        (r"([^'])' ", "$1 ' "),
        (r"[\]\[(){}<>]", " $0 "),
        (r"--", " -- "),
    ])
});

static ENDING_QUOTES: LazyLock<Vec<Rule>> = LazyLock::new(|| {
    rules(&[(r#"""#, " '' "), (r"(\S)('')", "$1 $2 "), (r"([^' ])('[sS]|'[mM]|'[dD]|') ", "$1 $2 "), (r"([^' ])('ll|'LL|'re|'RE|'ve|'VE|n't|N'T) ", "$1 $2 ")])
});

static CONTRACTIONS: LazyLock<Vec<Rule>> = LazyLock::new(|| {
    rules(&[
        (r"(?i)\b(can)(not)\b", " $1 $2 "),
        (r"(?i)\b(d)('ye)\b", " $1 $2 "),
        (r"(?i)\b(gim)(me)\b", " $1 $2 "),
        (r"(?i)\b(gon)(na)\b", " $1 $2 "),
        (r"(?i)\b(got)(ta)\b", " $1 $2 "),
        (r"(?i)\b(lem)(me)\b", " $1 $2 "),
        (r"(?i)\b(more)('n)\b", " $1 $2 "),
        (r"(?i)\b(wan)(na)(\s)", " $1 $2 $3"),
        (r"(?i) ('t)(is)\b", " $1 $2 "),
        (r"(?i) ('t)(was)\b", " $1 $2 "),
    ])
});

#[allow(clippy::unwrap_used, reason = "a constant pattern, compiled by the unit tests")]
static SENTENCE_END: LazyLock<Regex> = LazyLock::new(|| Regex::new(r"[.?!]['\x22)\]]*\s+").unwrap());

fn apply(rules: &[Rule], mut text: String) -> String {
    for rule in rules {
        if rule.re.is_match(&text) {
            text = rule.re.replace_all(&text, rule.rep).into_owned();
        }
    }
    text
}

/// Tokenises one sentence with the Treebank rules.
pub fn treebank_tokenize(sentence: &str) -> Vec<String> {
    let text = apply(&STARTING_QUOTES, sentence.to_string());
    let text = apply(&PUNCTUATION, text);
    let text = apply(&ENDING_QUOTES, format!(" {text} "));
    let text = apply(&CONTRACTIONS, text);
    text.split_whitespace().map(str::to_string).collect()
}

/// Words that the Treebank rules split although they contain no punctuation.
const SPLIT_WORDS: &[&str] = &["cannot", "gimme", "gonna", "gotta", "lemme", "wanna"];

/// Whether no Treebank rule can change `text` apart from a final period, so that splitting on
/// white space gives the same tokens. Commands are usually like this, and it keeps steps fast.
fn is_plain(text: &str) -> bool {
    let body = text.trim_end().strip_suffix('.').unwrap_or(text);
    body.bytes().all(|b| b.is_ascii_alphanumeric() || b == b' ' || b == b'_' || b == b'.' || (b == b'-'))
        && !body.contains("--")
        && !body.ends_with('.')
        && !body.split(['.', ' ']).any(|w| w.starts_with('.'))
        && !text.split_ascii_whitespace().any(|t| t.len() >= 5 && SPLIT_WORDS.iter().any(|w| contains_ignore_ascii_case(t, w)))
}

fn contains_ignore_ascii_case(haystack: &str, needle: &str) -> bool {
    haystack.as_bytes().windows(needle.len()).any(|w| w.eq_ignore_ascii_case(needle.as_bytes()))
}

/// Splits text into sentences at `.`, `?` or `!` followed by white space, then tokenises each.
pub fn word_tokenize(text: &str) -> Vec<String> {
    if is_plain(text) && !text.contains(". ") {
        let mut tokens: Vec<String> = text.split_whitespace().map(str::to_string).collect();
        if let Some(last) = tokens.last_mut() {
            if last.len() > 1 && last.ends_with('.') {
                last.pop();
                tokens.push(".".to_string());
            }
        }
        return tokens;
    }
    let mut tokens = Vec::new();
    let mut start = 0;
    for m in SENTENCE_END.find_iter(text) {
        tokens.extend(treebank_tokenize(&text[start..m.end()]));
        start = m.end();
    }
    tokens.extend(treebank_tokenize(&text[start..]));
    tokens
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splits_like_treebank() {
        assert_eq!(word_tokenize("unstack b3 b7."), ["unstack", "b3", "b7", "."]);
        assert_eq!(word_tokenize("remove-wheel w1 the-hub1."), ["remove-wheel", "w1", "the-hub1", "."]);
        assert_eq!(word_tokenize("pick up ball1, then go"), ["pick", "up", "ball1", ",", "then", "go"]);
        assert_eq!(word_tokenize("stack('b1', 'b2')"), ["stack", "(", "'b1", "'", ",", "'b2", "'", ")"]);
        assert_eq!(word_tokenize("???"), ["?", "?", "?"]);
        assert_eq!(word_tokenize("don't move b1. now"), ["do", "n't", "move", "b1", ".", "now"]);
        assert!(word_tokenize("").is_empty());
        assert_eq!(word_tokenize("i cannot stack"), ["i", "can", "not", "stack"]);
    }

    #[test]
    fn fast_path_agrees_with_the_rules() {
        for text in ["unstack b3 b7.", "pick up ball1 at rooma with arm right", "a.b c", "x ..", "b1. b2.", "go -- now", "1.5 x.", "ends with.."] {
            assert_eq!(word_tokenize(text), sentence_tokens(text), "{text}");
        }
    }

    fn sentence_tokens(text: &str) -> Vec<String> {
        let mut tokens = Vec::new();
        let mut start = 0;
        for m in SENTENCE_END.find_iter(text) {
            tokens.extend(treebank_tokenize(&text[start..m.end()]));
            start = m.end();
        }
        tokens.extend(treebank_tokenize(&text[start..]));
        tokens
    }
}
