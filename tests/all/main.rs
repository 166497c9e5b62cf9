//! The integration tests, as one test binary: the embedded Python interpreter is linked once
//! instead of once per file. Each module is one area; `support` holds what several share.

// Measurement and test code may stop at the first surprise.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod ablations;
mod agent_help;
mod alfworld_env;
mod alfworld_fidelity;
mod alfworld_play_contract;
mod alfworld_scenes;
mod baselines;
mod bench_shards;
mod cli;
mod compare_plot;
mod engine_runs;
mod external_env;
mod fidelity_pddl;
mod fuzz_parsers;
mod git_tools;
mod layers;
mod learner_checks;
mod learner_replies;
mod library_eval;
mod llm_fakellm;
mod llm_http;
mod mcp_server;
mod outlives_terminal;
mod own_benchmark;
mod pddl_features;
mod plan_costs;
mod plan_validator;
mod prompts;
mod python_names;
mod real_replies;
mod remote_review;
mod reply_corpus;
mod request_order;
mod review_gate;
mod review_identity;
mod review_transcripts;
mod run_model_calls;
mod sandbox;
mod shipped_envs;
mod state_queries;
mod steering;
mod support;
mod terminal;
mod unix_manners;
