//! The prompt templates in `prompts/`, embedded in the binary and rendered with minijinja in
//! strict mode, so that a template naming a variable the program does not pass fails loudly
//! instead of sending the model an empty slot.

use std::sync::LazyLock;

use include_dir::{include_dir, Dir};
use minijinja::{Environment, UndefinedBehavior};
use serde::Serialize;

static PROMPTS: Dir<'static> = include_dir!("$CARGO_MANIFEST_DIR/prompts");

/// The prompt files, by name without the `.j2` extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Template {
    Agent,
    CreateActions,
    DescribeAction,
    UsageExample,
    LearnAction,
    FixCode,
    Reflexion,
    CodeAsPolicy,
    VoyagerSkill,
    Revise,
    DomainInstruction,
    KeepBasicActions,
    RepeatRefused,
    StateRevisited,
    GoalLeft,
    LearnedOnly,
    ValidActions,
    /// Not a prompt: the `SKILL.md` of an exported Agent Skills folder.
    Skill,
}

impl Template {
    pub const ALL: [Template; 18] = [
        Template::Agent,
        Template::CreateActions,
        Template::DescribeAction,
        Template::UsageExample,
        Template::LearnAction,
        Template::FixCode,
        Template::Reflexion,
        Template::CodeAsPolicy,
        Template::VoyagerSkill,
        Template::Revise,
        Template::DomainInstruction,
        Template::KeepBasicActions,
        Template::RepeatRefused,
        Template::StateRevisited,
        Template::GoalLeft,
        Template::LearnedOnly,
        Template::ValidActions,
        Template::Skill,
    ];

    pub fn file_name(self) -> &'static str {
        match self {
            Template::Agent => "agent.j2",
            Template::CreateActions => "create_actions.j2",
            Template::DescribeAction => "describe_action.j2",
            Template::UsageExample => "usage_example.j2",
            Template::LearnAction => "learn_action.j2",
            Template::FixCode => "fix_code.j2",
            Template::Reflexion => "reflexion.j2",
            Template::CodeAsPolicy => "code_as_policy.j2",
            Template::VoyagerSkill => "voyager_skill.j2",
            Template::Revise => "revise.j2",
            Template::DomainInstruction => "domain_instruction.j2",
            Template::KeepBasicActions => "keep_basic_actions.j2",
            Template::RepeatRefused => "repeat_refused.j2",
            Template::StateRevisited => "state_revisited.j2",
            Template::GoalLeft => "goal_left.j2",
            Template::LearnedOnly => "learned_only.j2",
            Template::ValidActions => "valid_actions.j2",
            Template::Skill => "skill.md.j2",
        }
    }
}

static ENV: LazyLock<Environment<'static>> = LazyLock::new(|| {
    let mut env = Environment::new();
    env.set_undefined_behavior(UndefinedBehavior::Strict);
    env.set_trim_blocks(false);
    env.set_keep_trailing_newline(false);
    for t in Template::ALL {
        let file = PROMPTS.get_file(t.file_name()).unwrap_or_else(|| panic!("prompts/{} is missing from the build", t.file_name()));
        let text = file.contents_utf8().unwrap_or_else(|| panic!("prompts/{} is not UTF-8", t.file_name()));
        env.add_template(t.file_name(), text).unwrap_or_else(|e| panic!("prompts/{} does not parse: {e}", t.file_name()));
    }
    env
});

/// Why a prompt could not be rendered (always a bug in a template or its caller).
#[derive(Debug, thiserror::Error)]
#[error("cannot render prompts/{template}: {message}")]
pub struct RenderError {
    pub template: &'static str,
    pub message: String,
}

/// The rule that basic actions are never redefined, in the words of
/// `prompts/keep_basic_actions.j2`: about `name` when one is given (a refusal, or the basic
/// action of an error case), else in general; `notes` when a Plan note is a way out.
pub fn keep_basic_actions(name: &str, notes: bool) -> Result<String, RenderError> {
    #[derive(Serialize)]
    struct Keep<'a> {
        name: &'a str,
        notes: bool,
    }
    render(Template::KeepBasicActions, &Keep { name, notes })
}

/// Renders a template with the given context.
pub fn render(template: Template, context: &impl Serialize) -> Result<String, RenderError> {
    let name = template.file_name();
    let tmpl = ENV.get_template(name).map_err(|e| RenderError { template: name, message: e.to_string() })?;
    let ctx = minijinja::Value::from_serialize(context);
    tmpl.render(ctx).map(|s| s.trim_end().to_string()).map_err(|e| RenderError { template: name, message: format!("{e:#}") })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_missing_variable_is_an_error() {
        #[derive(Serialize)]
        struct Partial {
            error: u8,
        }
        assert!(render(Template::FixCode, &Partial { error: 1 }).is_ok());
        #[derive(Serialize)]
        struct Empty {}
        let err = render(Template::FixCode, &Empty {}).unwrap_err();
        assert!(err.to_string().contains("fix_code.j2"), "{err}");
    }

    #[test]
    fn every_template_parses() {
        for t in Template::ALL {
            assert!(ENV.get_template(t.file_name()).is_ok());
        }
    }
}
