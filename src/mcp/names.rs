//! The server's tool names: its own fixed tools (`reset`, `observe`), then one per basic action,
//! learned function and state query, each under its own name unless that name is taken, when it
//! gets a mapped one that its description states.

/// The server's own tools, whose names no action, function or query may take.
pub const RESET: &str = "reset";
pub const OBSERVE: &str = "observe";
pub const FIXED: [&str; 2] = [RESET, OBSERVE];

/// What a tool does.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Target {
    Reset,
    Observe,
    /// A basic action of the environment, by its Python name.
    Basic(String),
    /// A function of the library, by its Python name.
    Learned(String),
    /// A read-only state query, by its Python name.
    Query(String),
}

impl Target {
    /// The name the environment (or the library) knows it by.
    pub fn python_name(&self) -> &str {
        match self {
            Target::Reset => RESET,
            Target::Observe => OBSERVE,
            Target::Basic(n) | Target::Learned(n) | Target::Query(n) => n,
        }
    }

    fn suffix(&self) -> &'static str {
        match self {
            Target::Reset | Target::Observe => "tool",
            Target::Basic(_) => "action",
            Target::Learned(_) => "function",
            Target::Query(_) => "query",
        }
    }
}

/// One tool's name and what it calls.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ToolName {
    pub tool: String,
    pub target: Target,
}

impl ToolName {
    /// Whether the tool is called otherwise than the action, function or query it runs.
    pub fn is_mapped(&self) -> bool {
        !matches!(self.target, Target::Reset | Target::Observe) && self.tool != self.target.python_name()
    }

    /// The sentence a mapped tool's description starts with; empty when it is not mapped.
    pub fn mapping_sentence(&self) -> String {
        if !self.is_mapped() {
            return String::new();
        }
        let what = match self.target {
            Target::Basic(_) => "basic action",
            Target::Learned(_) => "learned function",
            _ => "state query",
        };
        let name = self.target.python_name();
        let why = if FIXED.contains(&name) { format!("`{name}` is this server's own tool") } else { format!("another tool is called `{name}`") };
        format!("This tool is the {what} `{name}`, renamed because {why}. ")
    }
}

/// MCP allows letters, digits, `_`, `-` and `.` in tool names, up to 128 characters; Python
/// names are within that already, so only a clash maps a name.
fn valid_tool_name(name: &str) -> bool {
    !name.is_empty() && name.len() <= 128 && name.chars().all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.'))
}

/// The tools in the order they are listed: the fixed ones, the basic actions, the learned
/// functions, the queries. A name already taken gets `_action`, `_function` or `_query`
/// (then a number) appended; a name MCP does not allow keeps only the characters it does.
pub fn assign(basic: &[String], learned: &[String], queries: &[String]) -> Vec<ToolName> {
    let mut out: Vec<ToolName> = vec![ToolName { tool: RESET.into(), target: Target::Reset }, ToolName { tool: OBSERVE.into(), target: Target::Observe }];
    let targets = basic
        .iter()
        .map(|n| Target::Basic(n.clone()))
        .chain(learned.iter().map(|n| Target::Learned(n.clone())))
        .chain(queries.iter().map(|n| Target::Query(n.clone())));
    for target in targets {
        let own: String = target.python_name().chars().filter(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.')).take(100).collect();
        let own = if own.is_empty() { "tool".to_string() } else { own };
        let taken = |name: &str, out: &[ToolName]| out.iter().any(|t| t.tool.eq_ignore_ascii_case(name));
        let mut tool = own.clone();
        if taken(&tool, &out) || !valid_tool_name(&tool) {
            tool = format!("{own}_{}", target.suffix());
            let mut n = 2;
            while taken(&tool, &out) {
                tool = format!("{own}_{}_{n}", target.suffix());
                n += 1;
            }
        }
        out.push(ToolName { tool, target });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(v: &[&str]) -> Vec<String> {
        v.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn names_keep_their_own_spelling_unless_a_fixed_tool_or_an_earlier_one_has_it() {
        let tools = assign(&names(&["Pickup", "reset"]), &names(&["observe", "clear_off", "pickup"]), &names(&["clear", "objects"]));
        let pairs: Vec<(&str, &str)> = tools.iter().map(|t| (t.tool.as_str(), t.target.python_name())).collect();
        assert_eq!(
            pairs,
            [
                ("reset", "reset"),
                ("observe", "observe"),
                ("Pickup", "Pickup"),
                ("reset_action", "reset"),
                ("observe_function", "observe"),
                ("clear_off", "clear_off"),
                ("pickup_function", "pickup"),
                ("clear", "clear"),
                ("objects", "objects"),
            ]
        );
        let mapped = &tools[3];
        assert!(mapped.is_mapped() && !tools[2].is_mapped() && !tools[0].is_mapped());
        assert_eq!(mapped.mapping_sentence(), "This tool is the basic action `reset`, renamed because `reset` is this server's own tool. ");
        assert!(tools[6].mapping_sentence().contains("another tool is called `pickup`"), "{}", tools[6].mapping_sentence());
        assert_eq!(tools[2].mapping_sentence(), "");
    }

    #[test]
    fn a_second_clash_gets_a_number_and_every_name_is_one_mcp_allows() {
        let tools = assign(&names(&["reset", "reset_action"]), &names(&[]), &names(&["reset"]));
        let got: Vec<&str> = tools.iter().map(|t| t.tool.as_str()).collect();
        assert_eq!(got, ["reset", "observe", "reset_action", "reset_action_action", "reset_query"]);
        let odd = assign(&names(&["pick up?"]), &[], &[]);
        assert_eq!(odd[2].tool, "pickup");
        assert!(got.iter().all(|n| valid_tool_name(n)));
    }
}
