//! JSON schemas of the tools' parameters: object names as strings, each typed as the PDDL
//! domain names its type (a learned function's parameter takes the type of the basic-action
//! parameter it is passed to). The objects themselves are the problem's, so they are listed by
//! `reset` and `observe`, not here: the tool list stays the same for the server's life.

use serde_json::{json, Map, Value as Json};

use crate::env::ParamSpec;

/// One parameter as a tool takes it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Param {
    pub name: String,
    /// The PDDL type (`object` when nothing says more).
    pub kind: String,
    pub required: bool,
}

impl Param {
    pub fn of(spec: &ParamSpec) -> Param {
        Param { name: spec.name.clone(), kind: if spec.kind.is_empty() { "object".into() } else { spec.kind.clone() }, required: true }
    }
}

/// The input schema of a tool with these parameters.
pub fn input_schema(params: &[Param]) -> Map<String, Json> {
    let mut properties = Map::new();
    for p in params {
        properties.insert(
            p.name.clone(),
            json!({
                "type": "string",
                "description": format!("the name of an object of PDDL type `{}` (reset and observe list the problem's objects)", p.kind),
                "x-pddl-type": p.kind,
            }),
        );
    }
    let required: Vec<&str> = params.iter().filter(|p| p.required).map(|p| p.name.as_str()).collect();
    let mut schema = Map::new();
    schema.insert("type".into(), json!("object"));
    schema.insert("properties".into(), Json::Object(properties));
    schema.insert("required".into(), json!(required));
    schema.insert("additionalProperties".into(), json!(false));
    schema
}

/// The schema of `reset`: the problem to start, by name.
pub fn reset_schema(problems: &[String]) -> Map<String, Json> {
    let mut schema = Map::new();
    schema.insert("type".into(), json!("object"));
    schema.insert(
        "properties".into(),
        json!({"problem": {"type": "string", "description": format!("the problem to start, one of: {}", problems.join(", ")), "enum": problems}}),
    );
    schema.insert("required".into(), json!(["problem"]));
    schema.insert("additionalProperties".into(), json!(false));
    schema
}

/// The parameters of a learned function, typed from the basic actions it passes them to:
/// `Unstack(block, below)` makes `block` and `below` the types of `Unstack`'s parameters.
pub fn learned_params(params: &[String], source: &str, basic: &[(String, Vec<ParamSpec>)]) -> Vec<Param> {
    params
        .iter()
        .map(|name| {
            let kind = basic.iter().find_map(|(action, specs)| passed_as(source, action, name).and_then(|i| specs.get(i)).map(|s| s.kind.clone()));
            Param { name: name.clone(), kind: kind.filter(|k| !k.is_empty()).unwrap_or_else(|| "object".into()), required: true }
        })
        .collect()
}

/// The position at which `param` is passed, as a bare name, in a call of `action` in `source`.
fn passed_as(source: &str, action: &str, param: &str) -> Option<usize> {
    let pattern = format!(r"\b{}\s*\(([^()]*)\)", regex::escape(action));
    let re = regex::Regex::new(&pattern).ok()?;
    let found = re.captures_iter(source).find_map(|c| c[1].split(',').map(str::trim).position(|a| a == param));
    found
}

/// The parameter names of a function from its `def` line.
pub fn def_params(name: &str, source: &str) -> Vec<String> {
    let pattern = format!(r"def\s+{}\s*\(([^)]*)\)", regex::escape(name));
    let Some(c) = regex::Regex::new(&pattern).ok().and_then(|re| re.captures(source).map(|c| c[1].to_string())) else { return Vec::new() };
    c.split(',').map(|p| p.split([':', '=']).next().unwrap_or("").trim().to_string()).filter(|p| !p.is_empty() && !p.starts_with('*') && p != "/").collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(name: &str, kind: &str) -> ParamSpec {
        ParamSpec { name: name.into(), kind: kind.into(), default: None }
    }

    #[test]
    fn a_schema_names_each_parameter_with_its_pddl_type_and_allows_nothing_else() {
        let schema = Json::Object(input_schema(&[Param::of(&spec("ball", "ball")), Param::of(&spec("room", ""))]));
        assert_eq!(schema["type"], "object");
        assert_eq!(schema["required"], json!(["ball", "room"]));
        assert_eq!(schema["additionalProperties"], json!(false));
        assert_eq!(schema["properties"]["ball"]["type"], "string");
        assert_eq!(schema["properties"]["ball"]["x-pddl-type"], "ball");
        assert_eq!(schema["properties"]["room"]["x-pddl-type"], "object");
        assert!(schema["properties"]["ball"]["description"].as_str().unwrap().contains("PDDL type `ball`"));
        let none = Json::Object(input_schema(&[]));
        assert_eq!((none["properties"].clone(), none["required"].clone()), (json!({}), json!([])));
        let reset = Json::Object(reset_schema(&["p01".into(), "p02".into()]));
        assert_eq!(reset["properties"]["problem"]["enum"], json!(["p01", "p02"]));
    }

    #[test]
    fn a_learned_parameter_takes_the_type_of_the_basic_parameter_it_is_passed_to() {
        let source = "def carry(b, r, g):\n    Pick(b, r, g)\n    Move(r, 'roomb')\n    return extra\n";
        let basic = vec![
            ("Pick".to_string(), vec![spec("obj", "ball"), spec("room", "room"), spec("gripper", "gripper")]),
            ("Move".to_string(), vec![spec("from", "room"), spec("to", "room")]),
        ];
        let params = def_params("carry", source);
        assert_eq!(params, ["b", "r", "g"]);
        let typed = learned_params(&params, source, &basic);
        let kinds: Vec<&str> = typed.iter().map(|p| p.kind.as_str()).collect();
        assert_eq!(kinds, ["ball", "room", "gripper"]);
        assert_eq!(learned_params(&["x".into()], source, &basic)[0].kind, "object", "a parameter passed to no basic action");
        assert_eq!(def_params("f", "def f(a: str, b='x', *rest):\n    pass\n"), ["a", "b"]);
    }
}
