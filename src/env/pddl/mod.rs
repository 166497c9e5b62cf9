//! PDDL robotic-planning environments: parsing, grounding, text, the environment itself, a
//! planner, and the generators of our shipped problem sets.

pub mod ast;
mod axioms;
mod call_args;
mod clean_calls;
mod condition_text;
mod disjuncts;
pub mod env;
pub mod explain;
mod expr;
mod formulas;
pub mod generate;
mod ground;
mod grounding;
mod index;
mod join;
mod learnact_commands;
pub mod live_text;
mod model;
pub mod planner;
pub mod queries;
pub mod sexpr;
pub mod spec;
mod state;
pub mod task;
pub mod text;
pub mod tokenize;
pub mod world;

use std::sync::Arc;

pub use ast::{Domain, Problem};
pub use env::PddlEnv;
pub use sexpr::{PddlError, Pos};
pub use spec::PddlSpec;
pub use task::Task;
pub use world::PddlWorld;

use crate::env::Dialect;

/// Why a domain and problem could not be made into an environment.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    #[error("{}", file_error("domain", source_name, error))]
    Domain { source_name: String, error: PddlError },
    #[error("{}", file_error("problem", source_name, error))]
    Problem { source_name: String, error: PddlError },
    #[error("cannot ground problem {source_name}: {error}")]
    Ground { source_name: String, error: task::GroundError },
    #[error("{0}")]
    Spec(String),
}

/// "malformed domain X: line 3, column 4: …", or "domain X: unsupported PDDL: durative actions
/// (line 5, column 3)" for well-formed PDDL beyond the classical subset.
fn file_error(kind: &str, source_name: &str, error: &PddlError) -> String {
    match error.unsupported {
        Some(_) => format!("{kind} {source_name}: {error}"),
        None => format!("malformed {kind} {source_name}: {error}"),
    }
}

/// The source text of a domain or problem with a name for messages (a path or a built-in id).
pub struct Source<'a> {
    pub name: &'a str,
    pub text: &'a str,
}

pub fn parse_domain(src: &Source) -> Result<Domain, LoadError> {
    Domain::parse(src.text).map_err(|error| LoadError::Domain { source_name: src.name.to_string(), error })
}

/// Parses, grounds and words one problem.
pub fn load_world(
    domain: Domain,
    problem: &Source,
    spec: impl FnOnce(&Domain) -> Result<PddlSpec, String>,
    dialect: Dialect,
) -> Result<Arc<PddlWorld>, LoadError> {
    let parsed = Problem::parse(problem.text, &domain).map_err(|error| LoadError::Problem { source_name: problem.name.to_string(), error })?;
    let spec = spec(&domain).map_err(LoadError::Spec)?;
    let task = Task::new(domain, parsed).map_err(|error| LoadError::Ground { source_name: problem.name.to_string(), error })?;
    Ok(Arc::new(PddlWorld::new(task, spec, dialect)))
}
