//! The flags of the agent's help for small models, shared by `train`, `eval` and `bench`:
//! `--repeat-guard`, `--action-grammar`, `--valid-actions`, `--goal-left` and `--learned-only`, each `on` or `off` (left out:
//! the preset's choice, off for now in both presets).

use crate::learn::settings::{HelpChoice, RunSettings};

/// `on` or `off`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Switch {
    On,
    Off,
}

impl Switch {
    fn on(self) -> bool {
        self == Switch::On
    }
}

#[derive(Debug, Clone, Default, clap::Args)]
pub struct HelpArgs {
    /// The second refusal of the same action line in an episode is answered with "you already
    /// tried it and it was refused: <why>"; later ones are counted in the results. In PDDL
    /// worlds a valid step that changed nothing or came back to an earlier state is said to.
    #[arg(long, value_enum, value_name = "on|off")]
    pub repeat_guard: Option<Switch>,
    /// Hold the agent's line to a grammar of the calls it may write (GBNF), where the server
    /// honours one (llama.cpp, llama-cpp-python, vLLM); a probe finds out, and a server that
    /// refuses or ignores it gets plain requests, with a notice.
    #[arg(long, value_enum, value_name = "on|off")]
    pub action_grammar: Option<Switch>,
    /// List the basic actions valid now after the latest observation (with the grammar, the
    /// line's basic action must be one of them).
    #[arg(long, value_enum, value_name = "on|off")]
    pub valid_actions: Option<Switch>,
    /// End each observation with the goal's conditions that do not hold yet ("Still to reach:
    /// b3 is on b2."), where the world can tell them (PDDL worlds).
    #[arg(long, value_enum, value_name = "on|off")]
    pub goal_left: Option<Switch>,
    /// With a library, the agent's line must call a learned function: any other line is not
    /// run (and, with the grammar, only learned calls are offered). No change without a library.
    #[arg(long, value_enum, value_name = "on|off")]
    pub learned_only: Option<Switch>,
}

impl HelpArgs {
    pub fn choice(&self) -> HelpChoice {
        HelpChoice {
            repeat_guard: self.repeat_guard.map(Switch::on),
            action_grammar: self.action_grammar.map(Switch::on),
            valid_actions: self.valid_actions.map(Switch::on),
            goal_left: self.goal_left.map(Switch::on),
            learned_only: self.learned_only.map(Switch::on),
        }
    }

    /// The flags given, applied to a run's settings (`eval` of another run's library).
    pub fn apply(&self, settings: &mut RunSettings) {
        self.choice().apply(settings);
    }
}
