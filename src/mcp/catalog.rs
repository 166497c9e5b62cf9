//! What the server offers, fixed for its life: the tools (their names, descriptions, schemas
//! and what each calls), the resources (the library's module and usage example, the domain
//! instruction) and the prompt (the environment's instruction with the library, as the agent
//! prompt has it). Built once from the environment opened on the first problem.

use std::sync::Arc;

use rmcp::model::{JsonObject, Tool, ToolAnnotations};
use serde_json::{Map, Value as Json};

use crate::agent::{agent_messages, EnvParts};
use crate::env::query::OBJECTS;
use crate::learn::emitter::Emitter;
use crate::learn::review::AutoReviewer;
use crate::learn::Context;
use crate::llm::provider::Model;
use crate::python::runtime::RuntimeConfig;
use crate::run::store::python_module;

use super::names::{assign, Target, ToolName};
use super::schema::{def_params, input_schema, learned_params, reset_schema, Param};
use super::session::Served;

/// One tool: its name, what it calls, its parameters in call order, and how it is listed.
pub struct Entry {
    pub name: ToolName,
    pub params: Vec<Param>,
    pub tool: Tool,
}

/// A resource the server offers.
pub struct Resource {
    pub uri: &'static str,
    pub name: &'static str,
    pub description: &'static str,
    pub mime: &'static str,
    pub text: String,
}

pub struct Catalog {
    pub entries: Vec<Entry>,
    pub resources: Vec<Resource>,
    pub problems: Vec<String>,
    parts: EnvParts,
    library: crate::run::events::Library,
    ctx: Context,
}

/// The URIs of the resources.
pub const MODULE_URI: &str = "learnact://library/actions.py";
pub const USAGE_URI: &str = "learnact://library/usage.txt";
pub const INSTRUCTION_URI: &str = "learnact://env/instruction.txt";
/// The name of the prompt.
pub const PROMPT: &str = "agent";

fn object(map: Map<String, Json>) -> Arc<JsonObject> {
    Arc::new(map)
}

impl Catalog {
    pub fn build(served: &Served) -> Result<Catalog, String> {
        let settings = served.settings.clone();
        let ctx = Context::new(
            settings,
            Arc::new(Model::scripted(0, std::time::Duration::ZERO)),
            Arc::new(Model::scripted(0, std::time::Duration::ZERO)),
            Arc::new(Emitter::detached()),
            Arc::new(AutoReviewer),
            RuntimeConfig::default(),
        )
        .map_err(|e| e.to_string())?;
        let problems = ctx.settings.test.clone();
        let first = problems.first().ok_or("the server has no problem to offer")?;
        let env = ctx.environment(first).map_err(|e| e.to_string())?;
        let basic = env.basic_actions().to_vec();
        // The queries learned code may call are the ones a client may call too.
        let queries: Vec<(String, Vec<Param>, String)> = if ctx.settings.state_queries {
            let mut q: Vec<(String, Vec<Param>, String)> = env
                .queries()
                .iter()
                .map(|q| (q.name.clone(), q.params.iter().map(Param::of).collect(), format!("Whether \"{}\" holds now.", q.sentence.trim_end_matches('.'))))
                .collect();
            if !q.is_empty() {
                let kind = Param { name: "kind".into(), kind: "object".into(), required: false };
                q.push((
                    OBJECTS.into(),
                    vec![kind],
                    "The names of every object of the problem; with kind, those of one kind (a type, or a fact about one object that never changes).".into(),
                ));
            }
            q
        } else {
            Vec::new()
        };
        let library = served.library.clone();
        let names = assign(
            &basic.iter().map(|a| a.name.clone()).collect::<Vec<_>>(),
            &library.actions.iter().map(|a| a.name.clone()).collect::<Vec<_>>(),
            &queries.iter().map(|q| q.0.clone()).collect::<Vec<_>>(),
        );
        let typed: Vec<(String, Vec<crate::env::ParamSpec>)> = basic.iter().map(|a| (a.name.clone(), a.params.clone())).collect();
        let step =
            "Takes one step of the episode; the result gives the observation, whether the step was valid, whether the goal is reached, and the progress.";
        let mut entries = Vec::new();
        for name in names {
            let (params, description, read_only) = match &name.target {
                Target::Reset => (
                    vec![Param { name: "problem".into(), kind: "problem name".into(), required: true }],
                    "Starts a problem from its initial state (ending the episode under way): gives its goal, the observation and the names of its objects."
                        .to_string(),
                    false,
                ),
                Target::Observe => (Vec::new(), "The state now, the goal, the progress and the problem's objects, without taking a step.".to_string(), true),
                Target::Basic(n) => {
                    let spec = basic.iter().find(|a| &a.name == n).ok_or("a basic action went missing")?;
                    (spec.params.iter().map(Param::of).collect(), format!("Basic action {}: {} {step}", spec.signature(), spec.doc.trim()), false)
                }
                Target::Learned(n) => {
                    let action = library.get(n).ok_or("a learned function went missing")?;
                    let params = learned_params(&def_params(n, &action.source), &action.source, &typed);
                    let mut text = format!("Learned function {}: {}", crate::agent::signature(action), action.description.trim());
                    for note in &action.notes {
                        text.push_str(&format!(" Note: {}", note.trim()));
                    }
                    text.push_str(&format!(" It runs in learnact's sandbox and calls basic actions for you. {step}"));
                    (params, text, false)
                }
                Target::Query(n) => {
                    let (_, params, sentence) = queries.iter().find(|q| &q.0 == n).ok_or("a query went missing")?;
                    (params.clone(), format!("State query: {sentence} Takes no step."), true)
                }
            };
            let description = format!("{}{description}", name.mapping_sentence());
            let schema = match name.target {
                Target::Reset => reset_schema(&problems),
                _ => input_schema(&params),
            };
            let mut tool = Tool::new(name.tool.clone(), description, object(schema));
            if read_only {
                tool = tool.annotate(ToolAnnotations::new().read_only(true).destructive(false).idempotent(true).open_world(false));
            } else {
                tool = tool.annotate(ToolAnnotations::new().read_only(false).open_world(false));
            }
            entries.push(Entry { name, params, tool });
        }
        let resources = vec![
            Resource {
                uri: MODULE_URI,
                name: "actions.py",
                description: "The library's functions as a Python module, descriptions and notes as docstrings (they call basic actions that exist only inside learnact: call them through this server's tools).",
                mime: "text/x-python",
                text: python_module(&library),
            },
            Resource { uri: USAGE_URI, name: "usage example", description: "An episode that uses the library's functions.", mime: "text/plain", text: library.usage.clone() },
            Resource {
                uri: INSTRUCTION_URI,
                name: "domain instruction",
                description: "What the environment is and what its basic actions do, as the agent is told.",
                mime: "text/plain",
                text: ctx.parts.instruction.clone(),
            },
        ];
        Ok(Catalog { entries, resources, problems, parts: ctx.parts.clone(), library, ctx })
    }

    pub fn find(&self, tool: &str) -> Option<&Entry> {
        self.entries.iter().find(|e| e.name.tool == tool)
    }

    /// The tools' names, for sentences about an unknown one.
    pub fn tool_names(&self) -> String {
        self.entries.iter().map(|e| e.name.tool.as_str()).collect::<Vec<_>>().join(", ")
    }

    /// The agent prompt on `problem` (its goal and first observation), with the library, as
    /// one text: the system message, then the user message.
    pub fn prompt(&self, problem: &str) -> Result<String, String> {
        if !self.problems.iter().any(|p| p == problem) {
            return Err(format!("there is no problem '{problem}' here; the problems are: {}", self.problems.join(", ")));
        }
        let reset = self.ctx.environment(problem).map_err(|e| e.to_string())?.reset();
        let messages =
            agent_messages(&self.parts, &self.library, &reset.goal, &reset.observation, &[], false, self.ctx.settings.memory).map_err(|e| e.to_string())?;
        let text: Vec<String> = messages.iter().map(|m| m.content.clone()).collect();
        Ok(text.join("\n\n"))
    }
}
