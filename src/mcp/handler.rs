//! The MCP server handler of one connection: `initialize` opens its run, tools run through its
//! [`Connection`], resources and the prompt come from the [`Catalog`]. A client's mistake (an
//! unknown tool, wrong arguments, a call before `reset`) is an MCP error with a sentence; a
//! learned call that fails or overruns is a tool error (`isError`) with its sentence, and the
//! connection goes on.

use std::borrow::Cow;
use std::sync::Arc;

use rmcp::model::{
    CallToolRequestParams, CallToolResponse, CallToolResult, ContentBlock, GetPromptRequestParams, GetPromptResponse, GetPromptResult, Implementation,
    InitializeRequestParams, InitializeResult, JsonObject, ListPromptsResult, ListResourcesResult, ListToolsResult, PaginatedRequestParams, Prompt,
    PromptArgument, PromptMessage, ProtocolVersion, ReadResourceRequestParams, ReadResourceResponse, ReadResourceResult, ResourceContents, Role,
    ServerCapabilities, ServerConfig,
};
use rmcp::service::RequestContext;
use rmcp::{ErrorData as McpError, RoleServer, ServerHandler};
use serde_json::Value as Json;

use super::catalog::{Catalog, Entry, PROMPT};
use super::names::Target;
use super::session::{Connection, Served, Slot};

/// The newest protocol revision served: the last with the `initialize` handshake, since a
/// connection is what carries an episode and is recorded as a run.
pub const NEWEST_PROTOCOL: ProtocolVersion = ProtocolVersion::V_2025_11_25;

/// One connection's handler (stdio has one; streamable HTTP one per session).
pub struct Handler {
    served: Arc<Served>,
    catalog: Arc<Catalog>,
    connection: Slot,
}

impl Handler {
    pub fn new(served: Arc<Served>, catalog: Arc<Catalog>) -> Handler {
        let connection = served.slot();
        Handler { served, catalog, connection }
    }
}

fn internal(e: impl std::fmt::Display) -> McpError {
    McpError::internal_error(e.to_string(), None)
}

/// A tool's arguments in its parameters' order, each an object name; a sentence for the first
/// thing wrong.
pub fn arguments(entry: &Entry, given: Option<&JsonObject>) -> Result<Vec<String>, String> {
    let tool = &entry.name.tool;
    let empty = JsonObject::new();
    let given = given.unwrap_or(&empty);
    if let Some(extra) = given.keys().find(|k| !entry.params.iter().any(|p| &p.name == *k)) {
        let names: Vec<&str> = entry.params.iter().map(|p| p.name.as_str()).collect();
        let takes = if names.is_empty() { "no arguments".to_string() } else { format!("only {}", names.join(", ")) };
        return Err(format!("{tool} has no parameter '{extra}'; it takes {takes}"));
    }
    let mut out = Vec::new();
    for p in &entry.params {
        match given.get(&p.name) {
            Some(Json::String(s)) => out.push(s.clone()),
            Some(other) => return Err(format!("the argument {} of {tool} must be an object name as a string, not {other}", p.name)),
            None if p.required => return Err(format!("{tool} needs the argument {} (an object of type {})", p.name, p.kind)),
            None => {}
        }
    }
    Ok(out)
}

/// A query's answer as JSON: names as strings, truth values as booleans, lists as arrays.
fn to_json(v: &crate::env::Value) -> Json {
    use crate::env::Value;
    match v {
        Value::Str(s) => Json::String(s.clone()),
        Value::Int(i) => Json::from(*i),
        Value::Float(x) => serde_json::Number::from_f64(*x).map(Json::Number).unwrap_or(Json::Null),
        Value::Bool(b) => Json::Bool(*b),
        Value::None => Json::Null,
        Value::List(items) | Value::Tuple(items) => Json::Array(items.iter().map(to_json).collect()),
        Value::Dict(pairs) => Json::Object(pairs.iter().map(|(k, v)| (k.as_str().map(str::to_string).unwrap_or_else(|| k.to_string()), to_json(v))).collect()),
    }
}

fn result(text: String, structured: Json, is_error: bool) -> CallToolResponse {
    let mut r = if is_error { CallToolResult::error(vec![ContentBlock::text(text)]) } else { CallToolResult::success(vec![ContentBlock::text(text)]) };
    r.structured_content = Some(structured);
    r.into()
}

impl Handler {
    /// Runs `f` on the connection off the async threads (learned calls block on the sandbox
    /// worker), opening the run first for a client that never said its name.
    async fn with_connection<T: Send + 'static>(&self, f: impl FnOnce(&mut Connection) -> T + Send + 'static) -> Result<T, McpError> {
        let (served, connection) = (self.served.clone(), self.connection.clone());
        tokio::task::spawn_blocking(move || {
            let mut guard = connection.lock();
            if guard.is_none() {
                *guard = Some(Connection::open(&served, "")?);
            }
            match guard.as_mut() {
                Some(c) => Ok(f(c)),
                None => Err("the connection's run is not open".to_string()),
            }
        })
        .await
        .map_err(internal)?
        .map_err(internal)
    }
}

impl ServerHandler for Handler {
    fn get_info(&self) -> ServerConfig {
        let capabilities = ServerCapabilities::builder().enable_tools().enable_resources().enable_prompts().build();
        let mut info = ServerConfig::new(capabilities).with_instructions(format!(
            "An environment ({}) with a library of learned actions. Call reset with a problem to start an episode, then its basic actions and learned functions as tools; observe and the read-only queries take no step.",
            self.served.settings.env
        ));
        info.server_info = Implementation::new("learnact", env!("CARGO_PKG_VERSION"));
        info.protocol_version = NEWEST_PROTOCOL;
        info
    }

    fn supported_protocol_versions(&self) -> Cow<'static, [ProtocolVersion]> {
        Cow::Borrowed(ProtocolVersion::known_up_to(&NEWEST_PROTOCOL))
    }

    async fn initialize(&self, request: InitializeRequestParams, context: RequestContext<RoleServer>) -> Result<InitializeResult, McpError> {
        context.peer.set_peer_info(request.clone());
        let client = format!("{} {}", request.client_info.name, request.client_info.version).trim().to_string();
        let (served, connection) = (self.served.clone(), self.connection.clone());
        tokio::task::spawn_blocking(move || {
            let mut guard = connection.lock();
            if guard.is_none() {
                *guard = Some(Connection::open(&served, &client)?);
            }
            Ok::<_, String>(())
        })
        .await
        .map_err(internal)?
        .map_err(internal)?;
        self.negotiate_initialize(&request)
    }

    async fn list_tools(&self, _request: Option<PaginatedRequestParams>, _context: RequestContext<RoleServer>) -> Result<ListToolsResult, McpError> {
        Ok(ListToolsResult::with_all_items(self.catalog.entries.iter().map(|e| e.tool.clone()).collect()))
    }

    async fn call_tool(&self, request: CallToolRequestParams, _context: RequestContext<RoleServer>) -> Result<CallToolResponse, McpError> {
        let Some(entry) = self.catalog.find(&request.name) else {
            return Err(McpError::invalid_params(format!("there is no tool '{}'; the tools are: {}", request.name, self.catalog.tool_names()), None));
        };
        let args = arguments(entry, request.arguments.as_ref()).map_err(|e| McpError::invalid_params(e, None))?;
        let target = entry.name.target.clone();
        let call = format!("tools/call {} {}", entry.name.tool, Json::Object(request.arguments.clone().unwrap_or_default()));
        match target {
            Target::Reset => {
                let problem = args.first().cloned().unwrap_or_default();
                let out = self.with_connection(move |c| c.reset(&problem)).await?.map_err(|e| McpError::invalid_params(e, None))?;
                let objects = out["objects"].as_array().map(|a| a.iter().filter_map(|o| o.as_str()).collect::<Vec<_>>().join(", ")).unwrap_or_default();
                let text = format!(
                    "Problem: {}\nGoal: {}\nObservation: {}\nObjects: {objects}",
                    out["problem"].as_str().unwrap_or(""),
                    out["goal"].as_str().unwrap_or(""),
                    out["observation"].as_str().unwrap_or("")
                );
                Ok(result(text, out, false))
            }
            Target::Observe => {
                let out = self.with_connection(|c| c.observe()).await?.map_err(|e| McpError::invalid_request(e, None))?;
                let text = format!(
                    "Goal: {}\nObservation: {}\nDone: {}\nProgress: {:.2}",
                    out["goal"].as_str().unwrap_or(""),
                    out["observation"].as_str().unwrap_or(""),
                    if out["done"].as_bool().unwrap_or(false) { "yes" } else { "no" },
                    out["progress"].as_f64().unwrap_or(0.0)
                );
                Ok(result(text, out, false))
            }
            Target::Query(name) => {
                let answer = self.with_connection(move |c| c.query(&name, args)).await?.map_err(|e| McpError::invalid_request(e, None))?;
                Ok(match answer {
                    Ok(value) => result(value.to_string(), serde_json::json!({ "answer": to_json(&value) }), false),
                    Err(error) => result(error.clone(), serde_json::json!({ "error": error }), true),
                })
            }
            Target::Basic(name) | Target::Learned(name) => {
                let reply = self.with_connection(move |c| c.act(&name, args, &call)).await?.map_err(|e| McpError::invalid_request(e, None))?;
                let structured = serde_json::to_value(&reply).map_err(internal)?;
                Ok(result(reply.text(), structured, reply.error.is_some()))
            }
        }
    }

    async fn list_resources(&self, _request: Option<PaginatedRequestParams>, _context: RequestContext<RoleServer>) -> Result<ListResourcesResult, McpError> {
        let resources =
            self.catalog.resources.iter().map(|r| rmcp::model::Resource::new(r.uri, r.name).with_description(r.description).with_mime_type(r.mime)).collect();
        Ok(ListResourcesResult::with_all_items(resources))
    }

    async fn read_resource(&self, request: ReadResourceRequestParams, _context: RequestContext<RoleServer>) -> Result<ReadResourceResponse, McpError> {
        let Some(r) = self.catalog.resources.iter().find(|r| r.uri == request.uri) else {
            let uris: Vec<&str> = self.catalog.resources.iter().map(|r| r.uri).collect();
            return Err(McpError::resource_not_found(format!("there is no resource {}; the resources are: {}", request.uri, uris.join(", ")), None));
        };
        Ok(ReadResourceResult::new(vec![ResourceContents::text(r.text.clone(), r.uri).with_mime_type(r.mime)]).into())
    }

    async fn list_prompts(&self, _request: Option<PaginatedRequestParams>, _context: RequestContext<RoleServer>) -> Result<ListPromptsResult, McpError> {
        let problem = PromptArgument::new("problem")
            .with_description(format!(
                "the problem whose goal and first observation end the prompt (default {})",
                self.catalog.problems.first().map(String::as_str).unwrap_or("")
            ))
            .with_required(false);
        let prompt =
            Prompt::new(PROMPT, Some("The environment's instruction with the library's functions, as learnact's agent prompt has it."), Some(vec![problem]));
        Ok(ListPromptsResult::with_all_items(vec![prompt]))
    }

    async fn get_prompt(&self, request: GetPromptRequestParams, _context: RequestContext<RoleServer>) -> Result<GetPromptResponse, McpError> {
        if request.name != PROMPT {
            return Err(McpError::invalid_params(format!("there is no prompt '{}'; the one prompt is {PROMPT}", request.name), None));
        }
        let problem = match request.arguments.as_ref().and_then(|a| a.get("problem")) {
            Some(Json::String(p)) => p.clone(),
            Some(other) => return Err(McpError::invalid_params(format!("the argument problem must be a problem's name, not {other}"), None)),
            None => self.catalog.problems.first().cloned().unwrap_or_default(),
        };
        let catalog = self.catalog.clone();
        let text = tokio::task::spawn_blocking(move || catalog.prompt(&problem)).await.map_err(internal)?.map_err(|e| McpError::invalid_params(e, None))?;
        Ok(GetPromptResult::new(vec![PromptMessage::new_text(Role::User, text)]).with_description("learnact's agent prompt").into())
    }
}
