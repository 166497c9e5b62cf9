//! learnact: LLM agents that learn their own actions (the LearnAct method), with the
//! environments they learn in. Layers, from the bottom: `env` (environments) and `llm` (model
//! providers), `python` (the sandboxed runtime of learned actions), then the command line in
//! `cli`.

pub mod agent;
pub mod cli;
pub mod env;
pub mod learn;
pub mod llm;
pub mod python;
pub mod run;
pub mod tui;
