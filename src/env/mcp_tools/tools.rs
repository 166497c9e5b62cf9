//! An MCP server's tools as basic actions: each tool's name mapped to a Python name as PDDL
//! names are, its parameters read from its JSON input schema (strings, integers, numbers,
//! booleans, arrays; an optional one with its default), the parameters the task file fixes
//! left out of what the agent sees, and a Python call turned back into the tool's arguments.

use std::collections::BTreeMap;

use serde_json::{json, Map, Value as Json};

use super::task::WORKDIR;
use crate::env::{python_names, ActionSpec, Call, ParamSpec, Value};

/// A tool as the server lists it (the parts the mapping reads).
#[derive(Debug, Clone, PartialEq)]
pub struct ListedTool {
    pub name: String,
    pub description: String,
    pub input_schema: Map<String, Json>,
    /// The server marks it `readOnlyHint`: it reads and changes nothing.
    pub read_only: bool,
}

/// One parameter the agent passes: its Python name, the schema's name, whether it may be left
/// out.
#[derive(Debug, Clone, PartialEq)]
pub struct ToolParam {
    pub python: String,
    pub schema_name: String,
    pub required: bool,
}

/// One tool as a basic action.
#[derive(Debug, Clone, PartialEq)]
pub struct ToolAction {
    /// The tool's own name, for `tools/call`.
    pub tool: String,
    pub spec: ActionSpec,
    pub params: Vec<ToolParam>,
    /// The fixed parameters this tool takes (by schema name), filled in by the environment.
    pub fixed: Vec<String>,
    pub read_only: bool,
}

/// The type of a schema property as Python names it (`str`, `int`, `list[str]`), and whether
/// it admits `null`.
fn python_type(schema: &Json) -> (String, bool) {
    if let Some(any) = schema.get("anyOf").and_then(Json::as_array) {
        let nullable = any.iter().any(|s| s.get("type").and_then(Json::as_str) == Some("null"));
        let kinds: Vec<String> = any.iter().filter(|s| s.get("type").and_then(Json::as_str) != Some("null")).map(|s| python_type(s).0).collect();
        return (if kinds.is_empty() { "object".into() } else { kinds.join(" | ") }, nullable);
    }
    let kind = match schema.get("type").and_then(Json::as_str) {
        Some("string") => "str".to_string(),
        Some("integer") => "int".into(),
        Some("number") => "float".into(),
        Some("boolean") => "bool".into(),
        Some("array") => match schema.get("items") {
            Some(items) => format!("list[{}]", python_type(items).0),
            None => "list".into(),
        },
        Some("object") => "dict".into(),
        _ => "object".into(),
    };
    (kind, false)
}

/// A JSON default as a Python literal (`10`, `None`, `'local'`).
fn python_literal(v: &Json) -> String {
    Value::from_json(v).to_string()
}

impl Value {
    /// A JSON value as the Python value it reads as (objects become dicts with string keys).
    pub fn from_json(v: &Json) -> Value {
        match v {
            Json::Null => Value::None,
            Json::Bool(b) => Value::Bool(*b),
            Json::Number(n) => n.as_i64().map(Value::Int).unwrap_or_else(|| Value::Float(n.as_f64().unwrap_or(0.0))),
            Json::String(s) => Value::Str(s.clone()),
            Json::Array(items) => Value::List(items.iter().map(Value::from_json).collect()),
            Json::Object(m) => Value::Dict(m.iter().map(|(k, v)| (Value::Str(k.clone()), Value::from_json(v))).collect()),
        }
    }

    /// The value as JSON (tuples become arrays, dict keys their `str`).
    pub fn to_json(&self) -> Json {
        match self {
            Value::Str(s) => Json::String(s.clone()),
            Value::Int(i) => json!(i),
            Value::Float(f) => json!(f),
            Value::Bool(b) => Json::Bool(*b),
            Value::None => Json::Null,
            Value::List(items) | Value::Tuple(items) => Json::Array(items.iter().map(Value::to_json).collect()),
            Value::Dict(pairs) => Json::Object(pairs.iter().map(|(k, v)| (k.to_py_str(), v.to_json())).collect()),
        }
    }
}

/// The basic actions of a tool list, in the server's order, with `fixed` parameters hidden.
pub fn map_tools(tools: &[ListedTool], fixed: &BTreeMap<String, String>) -> Vec<ToolAction> {
    let names: Vec<&str> = tools.iter().map(|t| t.name.as_str()).collect();
    let python = python_names::action_names(&names);
    tools
        .iter()
        .zip(python)
        .map(|(tool, name)| {
            let props = tool.input_schema.get("properties").and_then(Json::as_object).cloned().unwrap_or_default();
            let required: Vec<String> = tool
                .input_schema
                .get("required")
                .and_then(Json::as_array)
                .map(|r| r.iter().filter_map(|x| x.as_str().map(str::to_string)).collect())
                .unwrap_or_default();
            // Required parameters in the schema's order, then the optional ones.
            let mut order: Vec<&String> = required.iter().filter(|r| props.contains_key(*r)).collect();
            order.extend(props.keys().filter(|k| !required.contains(k)));
            let (hidden, shown): (Vec<&String>, Vec<&String>) = order.into_iter().partition(|k| fixed.contains_key(*k));
            let shown_names: Vec<&str> = shown.iter().map(|s| s.as_str()).collect();
            let py_params = python_names::parameter_names(&shown_names);
            let mut specs = Vec::new();
            let mut params = Vec::new();
            for (schema_name, py) in shown.iter().zip(py_params) {
                let schema = &props[*schema_name];
                let (kind, nullable) = python_type(schema);
                let is_required = required.contains(schema_name);
                let default = (!is_required).then(|| schema.get("default").map(python_literal).unwrap_or_else(|| "None".into()));
                let kind = if nullable && !kind.contains("None") { format!("{kind} | None") } else { kind };
                specs.push(ParamSpec { name: py.clone(), kind, default });
                params.push(ToolParam { python: py, schema_name: schema_name.to_string(), required: is_required });
            }
            let doc = one_line(&tool.description);
            ToolAction {
                tool: tool.name.clone(),
                spec: ActionSpec { name, params: specs, doc },
                params,
                fixed: hidden.into_iter().cloned().collect(),
                read_only: tool.read_only,
            }
        })
        .collect()
}

fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

impl ToolAction {
    /// The tool's arguments for a Python call: positional and keyword arguments by parameter,
    /// an optional one given as `None` left out (the server's default applies), and the fixed
    /// parameters filled in with `{workdir}` replaced. An arity or name mistake is a
    /// `TypeError` sentence, as Python would say it.
    pub fn arguments(&self, call: &Call, fixed: &BTreeMap<String, String>, workdir: &str) -> Result<Map<String, Json>, String> {
        let name = &self.spec.name;
        if call.args.len() > self.params.len() {
            let n = self.params.len();
            return Err(format!("TypeError: {name}() takes {n} positional argument{} but {} were given", if n == 1 { "" } else { "s" }, call.args.len()));
        }
        let mut given: Vec<Option<&Value>> = call.args.iter().map(Some).collect();
        given.resize(self.params.len(), None);
        for (key, value) in &call.kwargs {
            let Some(i) = self.params.iter().position(|p| &p.python == key) else {
                return Err(format!("TypeError: {name}() got an unexpected keyword argument '{key}'"));
            };
            if given[i].is_some() {
                return Err(format!("TypeError: {name}() got multiple values for argument '{key}'"));
            }
            given[i] = Some(value);
        }
        let mut out = Map::new();
        for (param, value) in self.params.iter().zip(given) {
            match value {
                Some(Value::None) | None if !param.required => {}
                None => return Err(format!("TypeError: {name}() missing required argument: '{}'", param.python)),
                Some(v) => {
                    out.insert(param.schema_name.clone(), v.to_json());
                }
            }
        }
        for key in &self.fixed {
            if let Some(v) = fixed.get(key) {
                out.insert(key.clone(), Json::String(v.replace(WORKDIR, workdir)));
            }
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::parse_call;

    fn tool(name: &str, schema: Json) -> ListedTool {
        ListedTool { name: name.into(), description: "Does\n  things".into(), input_schema: schema.as_object().cloned().unwrap(), read_only: false }
    }

    #[test]
    fn schemas_become_python_signatures_with_fixed_parameters_hidden() {
        let tools = [
            tool(
                "git_add",
                json!({"properties": {"repo_path": {"type": "string"}, "files": {"type": "array", "items": {"type": "string"}}}, "required": ["repo_path", "files"]}),
            ),
            tool(
                "git_log",
                json!({"properties": {"repo_path": {"type": "string"}, "max_count": {"type": "integer", "default": 10}, "start_timestamp": {"anyOf": [{"type": "string"}, {"type": "null"}], "default": null}}, "required": ["repo_path"]}),
            ),
            tool("list-all", json!({"properties": {"from": {"type": "boolean"}}, "required": ["from"]})),
        ];
        let fixed = BTreeMap::from([("repo_path".to_string(), WORKDIR.to_string())]);
        let actions = map_tools(&tools, &fixed);
        let sigs: Vec<String> = actions.iter().map(|a| a.spec.signature()).collect();
        assert_eq!(sigs, ["git_add(files)", "git_log(max_count=10, start_timestamp=None)", "list_all(from_)"]);
        assert_eq!(actions[0].spec.params[0].kind, "list[str]");
        assert_eq!(actions[1].spec.params[1].kind, "str | None");
        assert_eq!(actions[0].spec.doc, "Does things");
        let args = actions[0].arguments(&parse_call("git_add(['a.txt'])").unwrap(), &fixed, "/tmp/w").unwrap();
        assert_eq!(Json::Object(args), json!({"files": ["a.txt"], "repo_path": "/tmp/w"}));
        let args = actions[1].arguments(&parse_call("git_log(start_timestamp=None)").unwrap(), &fixed, "/w").unwrap();
        assert_eq!(Json::Object(args), json!({"repo_path": "/w"}), "None leaves an optional parameter to the server's default");
        let args = actions[2].arguments(&parse_call("list_all(from_=True)").unwrap(), &fixed, "/w").unwrap();
        assert_eq!(Json::Object(args), json!({"from": true}), "the Python name maps back to the schema's");
        let e = actions[0].arguments(&parse_call("git_add()").unwrap(), &fixed, "/w").unwrap_err();
        assert_eq!(e, "TypeError: git_add() missing required argument: 'files'");
        let e = actions[0].arguments(&parse_call("git_add(['a'], 'b')").unwrap(), &fixed, "/w").unwrap_err();
        assert_eq!(e, "TypeError: git_add() takes 1 positional argument but 2 were given");
        let e = actions[0].arguments(&parse_call("git_add(paths=['a'])").unwrap(), &fixed, "/w").unwrap_err();
        assert_eq!(e, "TypeError: git_add() got an unexpected keyword argument 'paths'");
    }
}
