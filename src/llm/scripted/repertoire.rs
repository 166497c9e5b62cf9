//! The high-level actions the scripted model knows for an environment (`envs/<env>/scripted.toml`):
//! each is a fixed sequence of basic actions over its parameters. From one definition it writes
//! the correct Python function or one of several flawed ones (swapped arguments, steps in the
//! wrong order, a misspelt call), and the agent side recognises when a plan's next steps are one
//! of these actions.

use serde::Deserialize;

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Repertoire {
    #[serde(default)]
    pub policy: Vec<String>,
    #[serde(rename = "function", default)]
    pub functions: Vec<MacroAction>,
    /// For environments no planner reads (MCP tools): the basic calls that solve each problem.
    #[serde(rename = "answer", default)]
    pub answers: Vec<Answer>,
    /// How a basic action's observation begins when the step did what it says (MCP tools,
    /// whose refusals are free text): the agent counts only those steps as done.
    #[serde(default)]
    pub succeeded: Vec<String>,
}

/// The basic calls that solve one problem.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Answer {
    pub problem: String,
    pub steps: Vec<String>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MacroAction {
    pub name: String,
    pub params: Vec<String>,
    pub steps: Vec<String>,
    pub purpose: String,
    /// A state query over the parameters that says the function's sub-goal already holds
    /// (`on(block, target)`): where the prompt offers queries, the function looks first and
    /// does nothing then.
    #[serde(default)]
    pub done_when: Option<String>,
}

/// An argument of a step: one of the function's parameters, or a fixed name.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum StepArg {
    Param(usize),
    Literal(String),
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Step {
    pub action: String,
    pub args: Vec<StepArg>,
}

/// How a written function deviates from the correct one.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Flaw {
    None,
    /// The first two arguments of one step are swapped (an unmet precondition at that step).
    SwappedArgs(usize),
    /// The first two steps are in the wrong order.
    WrongOrder,
    /// The first step calls a basic action under a wrong name (a Python NameError when run).
    Misspelt,
}

impl Repertoire {
    pub fn parse(text: &str) -> Result<Repertoire, String> {
        toml::from_str(text).map_err(|e| e.to_string())
    }

    pub fn get(&self, name: &str) -> Option<&MacroAction> {
        self.functions.iter().find(|f| f.name == name)
    }
}

/// Splits `name(a, 'b', ['c', 'd'])` into the name and raw argument texts (commas inside
/// quotes and brackets stay in their argument).
pub fn split_call(text: &str) -> Option<(String, Vec<String>)> {
    let open = text.find('(')?;
    let close = text.rfind(')')?;
    let name = text[..open].trim().to_string();
    let inner = text.get(open + 1..close)?.trim();
    if inner.is_empty() {
        return Some((name, vec![]));
    }
    let (mut args, mut current, mut depth, mut quote) = (Vec::new(), String::new(), 0i32, None::<char>);
    for c in inner.chars() {
        match (quote, c) {
            (Some(q), c) if c == q => quote = None,
            (Some(_), _) => {}
            (None, '\'' | '"') => quote = Some(c),
            (None, '[' | '(' | '{') => depth += 1,
            (None, ']' | ')' | '}') => depth -= 1,
            (None, ',') if depth == 0 => {
                args.push(current.trim().to_string());
                current.clear();
                continue;
            }
            _ => {}
        }
        current.push(c);
    }
    args.push(current.trim().to_string());
    Some((name, args))
}

/// An argument as a call writes it: a name in quotes, a list literal as it is.
fn written(arg: &str) -> String {
    if arg.starts_with('[') {
        arg.to_string()
    } else {
        format!("'{arg}'")
    }
}

fn unquote(s: &str) -> Option<&str> {
    let s = s.trim();
    s.strip_prefix('\'').and_then(|r| r.strip_suffix('\'')).or_else(|| s.strip_prefix('"').and_then(|r| r.strip_suffix('"')))
}

impl MacroAction {
    pub fn parsed_steps(&self) -> Vec<Step> {
        self.steps
            .iter()
            .filter_map(|s| {
                let (action, args) = split_call(s)?;
                let args = args
                    .iter()
                    .map(|a| match unquote(a) {
                        Some(lit) => StepArg::Literal(lit.to_string()),
                        None => StepArg::Param(self.params.iter().position(|p| p == a).unwrap_or(0)),
                    })
                    .collect();
                Some(Step { action, args })
            })
            .collect()
    }

    /// The source with a look at the state first, when `looks` and the function knows what
    /// its sub-goal is ([`MacroAction::done_when`]).
    pub fn source_looking(&self, flaw: Flaw, looks: bool) -> String {
        let plain = self.source(flaw);
        match (&self.done_when, looks) {
            (Some(done), true) => match plain.split_once('\n') {
                Some((head, body)) => format!("{head}\n    if {done}:\n        return\n{body}"),
                None => plain,
            },
            _ => plain,
        }
    }

    /// The Python source of the function, correct or with the given flaw.
    pub fn source(&self, flaw: Flaw) -> String {
        let mut steps = self.parsed_steps();
        match flaw {
            Flaw::None => {}
            Flaw::SwappedArgs(i) => {
                let i = i % steps.len().max(1);
                if let Some(step) = steps.get_mut(i) {
                    if step.args.len() >= 2 {
                        step.args.swap(0, 1);
                    }
                }
            }
            Flaw::WrongOrder => {
                if steps.len() >= 2 {
                    steps.swap(0, 1);
                }
            }
            Flaw::Misspelt => {
                if let Some(step) = steps.first_mut() {
                    step.action = format!("{}_action", step.action);
                }
            }
        }
        let mut out = format!("def {}({}):\n", self.name, self.params.join(", "));
        for step in &steps {
            let args: Vec<String> = step
                .args
                .iter()
                .map(|a| match a {
                    StepArg::Param(i) => self.params[*i].clone(),
                    StepArg::Literal(l) => format!("'{l}'"),
                })
                .collect();
            out.push_str(&format!("    {}({})\n", step.action, args.join(", ")));
        }
        out
    }

    /// When the basic calls `calls` (already split) begin with this action, the arguments of
    /// the call that does the same.
    pub fn bind(&self, calls: &[(String, Vec<String>)]) -> Option<Vec<String>> {
        let steps = self.parsed_steps();
        if calls.len() < steps.len() {
            return None;
        }
        let mut binding: Vec<Option<String>> = vec![None; self.params.len()];
        for (step, (name, args)) in steps.iter().zip(calls) {
            if &step.action != name || step.args.len() != args.len() {
                return None;
            }
            for (sa, arg) in step.args.iter().zip(args) {
                let value = unquote(arg).unwrap_or(arg);
                match sa {
                    StepArg::Literal(l) if l != value => return None,
                    StepArg::Literal(_) => {}
                    StepArg::Param(i) => match &binding[*i] {
                        Some(b) if b != value => return None,
                        Some(_) => {}
                        None => binding[*i] = Some(value.to_string()),
                    },
                }
            }
        }
        binding.into_iter().collect()
    }

    /// The call text for bound arguments: `carry_ball('ball1', 'rooma', 'roomb', 'left')`.
    pub fn call(&self, args: &[String]) -> String {
        let quoted: Vec<String> = args.iter().map(|a| written(a)).collect();
        format!("{}({})", self.name, quoted.join(", "))
    }

    /// The basic calls this action stands for, with bound arguments.
    pub fn expand(&self, args: &[String]) -> Vec<String> {
        self.parsed_steps()
            .iter()
            .map(|s| {
                let a: Vec<String> = s
                    .args
                    .iter()
                    .map(|x| match x {
                        StepArg::Param(i) => written(args.get(*i).map(String::as_str).unwrap_or("")),
                        StepArg::Literal(l) => format!("'{l}'"),
                    })
                    .collect();
                format!("{}({})", s.action, a.join(", "))
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::catalog;

    #[test]
    fn every_shipped_repertoire_parses_and_names_basic_actions() {
        for env in catalog::builtin() {
            let Some(text) = env.scripted else { continue };
            let rep = Repertoire::parse(text).unwrap_or_else(|e| panic!("{}: {e}", env.config.name));
            assert!(!rep.functions.is_empty());
            for f in &rep.functions {
                for step in f.parsed_steps() {
                    // An MCP server lists its own tools; the instruction names each one.
                    let known = match env.kind {
                        catalog::EnvKind::McpTools => env.config.instruction.contains(&format!("{}(", step.action)),
                        _ => env.config.actions.iter().any(|a| a.name == step.action),
                    };
                    assert!(known, "{}: {}", f.name, step.action);
                }
                for s in &f.steps {
                    let (_, args) = split_call(s).unwrap();
                    for a in args {
                        assert!(unquote(&a).is_some() || f.params.contains(&a), "{}: unknown parameter {a}", f.name);
                    }
                }
            }
        }
    }

    #[test]
    fn writes_flawed_versions_and_binds_plans() {
        let f = MacroAction {
            name: "move_block".into(),
            params: vec!["block".into(), "below".into(), "target".into()],
            steps: vec!["Unstack(block, below)".into(), "Stack(block, target)".into()],
            purpose: String::new(),
            done_when: Some("on(block, target)".into()),
        };
        assert_eq!(f.source(Flaw::None), "def move_block(block, below, target):\n    Unstack(block, below)\n    Stack(block, target)\n");
        assert!(f.source(Flaw::SwappedArgs(0)).contains("Unstack(below, block)"));
        assert!(f.source(Flaw::WrongOrder).starts_with("def move_block(block, below, target):\n    Stack("));
        assert!(f.source(Flaw::Misspelt).contains("Unstack_action("));
        assert_eq!(
            f.source_looking(Flaw::None, true),
            "def move_block(block, below, target):\n    if on(block, target):\n        return\n    Unstack(block, below)\n    Stack(block, target)\n"
        );
        assert_eq!(f.source_looking(Flaw::None, false), f.source(Flaw::None));
        assert_eq!(split_call("git_add(['a, b.txt', 'c'], 'm, n')"), Some(("git_add".into(), vec!["['a, b.txt', 'c']".into(), "'m, n'".into()])));
        let calls: Vec<_> = ["Unstack('b1', 'b2')", "Stack('b1', 'b3')"].iter().map(|c| split_call(c).unwrap()).collect();
        assert_eq!(f.bind(&calls), Some(vec!["b1".into(), "b2".into(), "b3".into()]));
        let wrong: Vec<_> = ["Unstack('b1', 'b2')", "Stack('b4', 'b3')"].iter().map(|c| split_call(c).unwrap()).collect();
        assert_eq!(f.bind(&wrong), None);
        assert_eq!(f.expand(&["b1".into(), "b2".into(), "b3".into()]), vec!["Unstack('b1', 'b2')", "Stack('b1', 'b3')"]);
    }
}
