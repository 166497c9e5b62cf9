//! learnact: LLM agents that learn their own actions (the LearnAct method), with the
//! environments they learn in, the engine that learns, and the terminal UI that lets a person
//! watch and steer it.
//!
//! Nine layers, each a module, and a leaf of shared data; a layer uses only layers below it:
//!
//! | layer | what it is |
//! |---|---|
//! | [`cli`] | the command line: parses flags, loads configuration, calls the layers below |
//! | [`tui`] | the terminal UI: screens, widgets, review overlay; fed by events and tickets |
//! | [`mcp`] | beside the UI: `learnact mcp`, an environment and a library served to outside agents over MCP, each connection a run |
//! | [`learn`] | the engine: ActionCreation, SolveProblem, scoring, SelectErrorCase, ActionLearn, baselines, the review gate; [`learn::session`] starts a run from a plain request |
//! | [`agent`] | the acting agent's prompts and the parsing of its replies |
//! | [`llm`] | model providers (OpenAI-compatible HTTP, the offline scripted model), limits, the record/replay cache |
//! | [`python`] | the sandboxed runtime of learned actions (rustpython in a worker process) |
//! | [`run`] | the event schema, the run directory and its log, review decisions filed from elsewhere |
//! | [`env`] | environments: PDDL, the household game, external JSON-lines processes |
//! | [`shared`] | the plain data every layer reads (messages, the learned action library, budgets); depends on nothing |
//!
//! `cli → (tui, mcp) → learn → agent → (llm, python, run) → env → shared`, with no arrow upward or
//! sideways (`tests/all/layers.rs` checks every file): the engine never knows the UI; it
//! emits events and asks a [`learn::review::Reviewer`]. `docs/architecture.md` draws the
//! layers and the event flow, and lists the files to touch to add an environment, a method, a
//! provider or a screen.

pub mod agent;
pub mod cli;
pub mod env;
pub mod learn;
pub mod llm;
pub mod mcp;
pub mod python;
pub mod run;
pub mod shared;
pub mod tui;
