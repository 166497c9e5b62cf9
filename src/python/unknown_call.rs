//! What the agent is told when its line calls a name that is neither a basic action nor a
//! learned function, with a library loaded: the environment's own refusal lists only the
//! basic actions, which is not the whole truth then, and a small model that wrote
//! `Put_all_on` for `put_all_on` needs to be told which name it meant.

use super::source::LearnedModule;
use crate::env::ActionSpec;

/// The environment's refusal of an unknown `name`, completed with the learned functions and
/// the one name it differs from only in case or underscores, if there is one.
pub fn complete_refusal(refusal: &str, name: &str, basics: &[ActionSpec], module: &LearnedModule) -> String {
    if module.functions.is_empty() || basics.iter().any(|b| b.name == name) {
        return refusal.to_string();
    }
    let learned: Vec<&str> = module.functions.iter().map(|f| f.signature.as_str()).collect();
    let mut text = format!("{} The learned functions are: {}.", refusal.trim_end(), learned.join(", "));
    let wanted = loose(name);
    let near = module.functions.iter().map(|f| f.name.as_str()).chain(basics.iter().map(|b| b.name.as_str())).find(|n| loose(n) == wanted);
    if let Some(near) = near {
        text.push_str(&format!(" Names are exact: did you mean {near}?"));
    }
    text
}

/// A name without case or underscores, for finding the one the agent meant.
fn loose(name: &str) -> String {
    name.chars().filter(|c| *c != '_').flat_map(char::to_lowercase).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::python::source::FunctionInfo;

    fn module(names: &[&str]) -> LearnedModule {
        LearnedModule {
            runnable: String::new(),
            functions: names
                .iter()
                .map(|n| FunctionInfo { name: n.to_string(), signature: format!("{n}(*pairs)"), docstring: None, source: String::new(), line: 1 })
                .collect(),
            dropped: vec![],
            names: names.iter().map(|n| n.to_string()).collect(),
        }
    }

    fn pickup() -> Vec<ActionSpec> {
        vec![ActionSpec { name: "Pickup".into(), params: vec![], doc: String::new() }]
    }

    #[test]
    fn a_capitalised_learned_name_is_told_the_learned_functions_and_the_name_it_meant() {
        let text = complete_refusal("Unknown action 'Put_all_on'. The actions are: Pickup(block).", "Put_all_on", &pickup(), &module(&["put_all_on"]));
        assert_eq!(
            text,
            "Unknown action 'Put_all_on'. The actions are: Pickup(block). The learned functions are: put_all_on(*pairs). Names are exact: did you mean put_all_on?"
        );
    }

    #[test]
    fn a_name_like_no_other_gets_the_list_without_a_guess() {
        let text = complete_refusal("Unknown action 'Fly'.", "Fly", &pickup(), &module(&["put_all_on"]));
        assert_eq!(text, "Unknown action 'Fly'. The learned functions are: put_all_on(*pairs).");
    }

    #[test]
    fn without_learned_functions_the_refusal_stays_as_the_environment_wrote_it() {
        assert_eq!(complete_refusal("Unknown action 'Fly'.", "Fly", &pickup(), &module(&[])), "Unknown action 'Fly'.");
    }
}
