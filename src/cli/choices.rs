//! How the engine's choices are spelled on the command line. The engine's types (methods,
//! presets, review modes, timeout outcomes, dialects) carry no command-line derive: clap's
//! `ValueEnum` is implemented for them here, with the names and help texts of the flags.
//! `DialectChoice` is `--dialect` of `play`, which also names the household grammars.

use clap::builder::PossibleValue;
use clap::ValueEnum;

use crate::env::Dialect;
use crate::learn::review::ReviewMode;
use crate::learn::review_rules::OnTimeout;
use crate::learn::settings::{Ablation, Method, Preset};

fn value(name: &'static str, help: Option<&'static str>) -> Option<PossibleValue> {
    let v = PossibleValue::new(name);
    Some(match help {
        Some(h) => v.help(h),
        None => v,
    })
}

impl ValueEnum for Method {
    fn value_variants<'a>() -> &'a [Self] {
        &Method::ALL
    }

    fn to_possible_value(&self) -> Option<PossibleValue> {
        value(self.name(), None)
    }
}

impl ValueEnum for Preset {
    fn value_variants<'a>() -> &'a [Self] {
        &[Preset::Improved, Preset::LearnactPaper]
    }

    fn to_possible_value(&self) -> Option<PossibleValue> {
        match self {
            Preset::Improved => value("improved", Some("Our defaults, which fix the original code's quirks")),
            Preset::LearnactPaper => value("learnact-paper", Some("The original code's choices, for reproducing the paper")),
        }
    }
}

impl ValueEnum for Ablation {
    fn value_variants<'a>() -> &'a [Self] {
        &Ablation::ALL
    }

    fn to_possible_value(&self) -> Option<PossibleValue> {
        value(self.name(), Some(self.summary()))
    }
}

impl ValueEnum for ReviewMode {
    fn value_variants<'a>() -> &'a [Self] {
        &[ReviewMode::Auto, ReviewMode::Each, ReviewMode::Best]
    }

    fn to_possible_value(&self) -> Option<PossibleValue> {
        match self {
            ReviewMode::Auto => value("auto", Some("Accept everything without asking")),
            ReviewMode::Each => value("each", Some("Ask about every proposal")),
            ReviewMode::Best => value("best", Some("Ask only about the winner of an iteration, before it is adopted")),
        }
    }
}

impl ValueEnum for OnTimeout {
    fn value_variants<'a>() -> &'a [Self] {
        &[OnTimeout::Accept, OnTimeout::Reject, OnTimeout::Pause]
    }

    fn to_possible_value(&self) -> Option<PossibleValue> {
        match self {
            OnTimeout::Accept => value("accept", None),
            OnTimeout::Reject => value("reject", None),
            OnTimeout::Pause => value("pause", Some("Keep waiting, and say so (`learnact runs` shows the run as paused)")),
        }
    }
}

impl ValueEnum for Dialect {
    fn value_variants<'a>() -> &'a [Self] {
        &[Dialect::Clean, Dialect::Learnact]
    }

    fn to_possible_value(&self) -> Option<PossibleValue> {
        match self {
            Dialect::Clean => value("clean", None),
            Dialect::Learnact => value("learnact", None),
        }
    }
}

/// The `--dialect` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum DialectChoice {
    Clean,
    Learnact,
    #[value(name = "alfworld-0.3.5")]
    Alfworld035,
    #[value(name = "alfworld-0.4.2")]
    Alfworld042,
}
