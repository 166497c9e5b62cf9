//! Building action libraries from learner code: checking the code in the sandbox (it must
//! define functions, load next to the library it joins, and its test calls must run without a
//! Python error on a training problem), merging functions into a library by name, and writing
//! descriptions and the usage example with the learner.

use futures_util::future::join_all;
use serde::Serialize;

use crate::agent::{render, Template};
use crate::llm::Message;
use crate::python::runtime::ActionRuntime;
use crate::python::source::{analyze, FunctionInfo};
use crate::run::events::{LearnedAction, Library, ModelRole};

use super::context::{stable_id, Context, EngineError};
use super::proposal::clean_description;

/// Checks `code` as an addition to `base`. Returns the functions it defines.
pub async fn validate(ctx: &Context, base: &Library, code: &str) -> Result<Vec<FunctionInfo>, String> {
    let module = analyze(code, &ctx.runtime.allowed_imports).map_err(|e| e.to_string())?;
    if module.functions.is_empty() {
        return Err("the code defines no function".into());
    }
    let functions = module.functions.clone();
    let merged = merge(base, &functions).0.module_source();
    let tests: Vec<String> = module.dropped.iter().map(|d| d.text.trim().to_string()).filter(|t| t.ends_with(')')).collect();
    let Some(problem) = ctx.settings.train.first() else { return Ok(functions) };
    let env = ctx.environment(problem).map_err(|e| e.to_string())?;
    let config = ctx.runtime.clone();
    let dialect = ctx.settings.dialect;
    tokio::task::spawn_blocking(move || {
        let mut runtime = ActionRuntime::new(env, dialect, config);
        runtime.load(&merged).map_err(|e| e.to_string())?;
        runtime.reset();
        for test in tests {
            let outcome = runtime.execute(&test);
            if let Some(error) = outcome.error {
                return Err(format!("running {test} raised {error}"));
            }
        }
        Ok(functions)
    })
    .await
    .map_err(|e| format!("the checker crashed: {e}"))?
}

/// `base` with `functions` replacing same-named ones (their descriptions and notes cleared) or
/// added at the end. Returns the library and the names that changed.
pub fn merge(base: &Library, functions: &[FunctionInfo]) -> (Library, Vec<String>) {
    let mut library = base.clone();
    let mut changed = Vec::new();
    for f in functions {
        let source = f.source.trim_end().to_string() + "\n";
        match library.actions.iter_mut().find(|a| a.name == f.name) {
            Some(existing) if existing.source == source => {}
            Some(existing) => {
                existing.source = source;
                existing.description.clear();
                existing.notes.clear();
                changed.push(f.name.clone());
            }
            None => {
                library.actions.push(LearnedAction { name: f.name.clone(), source, description: String::new(), notes: vec![] });
                changed.push(f.name.clone());
            }
        }
    }
    (library, changed)
}

#[derive(Serialize)]
struct DescribeContext<'a> {
    instruction: &'a str,
    name: &'a str,
    source: &'a str,
}

#[derive(Serialize)]
struct UsageContext<'a> {
    instruction: &'a str,
    example: &'a str,
    module: &'a str,
}

fn learner_messages(ctx: &Context, user: String) -> Vec<Message> {
    vec![Message::system(ctx.parts.system.clone()), Message::user(user)]
}

/// Fills in missing descriptions and writes the library's usage example.
pub async fn describe(ctx: &Context, mut library: Library) -> Result<Library, EngineError> {
    let jobs = library.actions.iter().enumerate().filter(|(_, a)| a.description.is_empty()).map(|(i, a)| {
        let prompt = render(Template::DescribeAction, &DescribeContext { instruction: &ctx.parts.instruction, name: &a.name, source: &a.source });
        let scope = format!("describe/{}", stable_id(&a.source));
        let purpose = format!("describe {}", a.name);
        async move {
            let prompt = prompt.map_err(|e| EngineError::Setup(e.to_string()))?;
            let reply = ctx.ask(ModelRole::Learner, &purpose, &scope, learner_messages(ctx, prompt), None, 0).await?;
            Ok::<_, EngineError>((i, clean_description(&reply)))
        }
    });
    for result in join_all(jobs).await {
        let (i, description) = result?;
        library.actions[i].description = description;
    }
    if !library.actions.is_empty() {
        let module = library.module_source();
        let prompt = render(Template::UsageExample, &UsageContext { instruction: &ctx.parts.instruction, example: &ctx.parts.example, module: &module })
            .map_err(|e| EngineError::Setup(e.to_string()))?;
        let reply = ctx.ask(ModelRole::Learner, "usage example", &format!("usage/{}", stable_id(&module)), learner_messages(ctx, prompt), None, 0).await?;
        library.usage = reply.trim().trim_start_matches("Example:").trim().to_string();
    }
    Ok(library)
}
