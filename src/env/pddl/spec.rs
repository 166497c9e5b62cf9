//! How a PDDL domain is presented to agents: the Python name, parameter names, documentation and
//! original wrapper text of each action, and the clean-dialect sentence of each predicate. Shipped
//! domains read this from `envs/<name>/env.toml`; any other domain gets names derived from its
//! PDDL by [`crate::env::python_names`], the one mapping that the sandbox, the prompts, the
//! agent's calls and the exports all see.

use std::collections::{BTreeMap, HashSet};

use serde::Deserialize;

use super::ast::Domain;
use crate::env::python_names;
use crate::env::{ActionSpec, ParamSpec};

/// An action entry of `env.toml`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ActionConfig {
    pub name: String,
    pub pddl: String,
    pub params: Vec<String>,
    pub doc: String,
    /// The text the original LearnAct wrapper sent to the environment for this call.
    pub learnact: String,
}

#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CleanConfig {
    #[serde(default)]
    pub predicates: BTreeMap<String, String>,
    #[serde(default)]
    pub hidden: Vec<String>,
}

/// Presentation of one action schema.
#[derive(Debug, Clone)]
pub struct ActionText {
    pub python: String,
    pub params: Vec<String>,
    pub doc: String,
    pub learnact: String,
}

/// Presentation of a whole domain, indexed like the domain's actions.
#[derive(Debug, Clone)]
pub struct PddlSpec {
    pub actions: Vec<ActionText>,
    pub clean: BTreeMap<String, String>,
    pub hidden: HashSet<String>,
    /// Predicates stated in the first observation only (clean dialect): static facts that no
    /// action changes, which a derived domain would otherwise repeat after every step.
    pub stated_once: HashSet<String>,
    /// The original environment appends "look around" to its valid-action list in these domains.
    pub lists_look_around: bool,
}

impl PddlSpec {
    /// Names derived from the PDDL alone.
    pub fn derive(domain: &Domain) -> PddlSpec {
        let names: Vec<&str> = domain.actions.iter().map(|a| a.name.as_str()).collect();
        let actions = domain
            .actions
            .iter()
            .zip(python_names::action_names(&names))
            .map(|(a, python)| {
                let pddl_params: Vec<&str> = a.params.iter().map(|p| p.name.as_str()).collect();
                let params = python_names::parameter_names(&pddl_params);
                let doc = if a.precondition.is_empty() {
                    format!("The PDDL action '{}'.", a.name)
                } else {
                    format!("The PDDL action '{}' ({} preconditions).", a.name, a.precondition.len())
                };
                let learnact = std::iter::once(a.name.as_str()).chain(params.iter().map(|_| "{}")).collect::<Vec<_>>().join(" ");
                ActionText { python, params, doc, learnact }
            })
            .collect();
        // Conditional effects and derived predicates change facts too.
        let stated_once = domain.static_predicates().into_iter().map(str::to_string).collect();
        PddlSpec { actions, clean: BTreeMap::new(), hidden: HashSet::new(), stated_once, lists_look_around: false }
    }

    /// Names from an environment's configuration; actions it does not describe keep derived names.
    pub fn from_config(domain: &Domain, env_name: &str, actions: &[ActionConfig], clean: &CleanConfig) -> Result<PddlSpec, String> {
        let mut spec = PddlSpec::derive(domain);
        let mut described = vec![false; domain.actions.len()];
        for cfg in actions {
            let Some(i) = domain.actions.iter().position(|a| a.name == cfg.pddl) else {
                return Err(format!("the domain has no action '{}' described in env '{env_name}'", cfg.pddl));
            };
            if cfg.params.len() != domain.actions[i].params.len() {
                return Err(format!(
                    "env '{env_name}' gives action '{}' {} parameters but the domain has {}",
                    cfg.pddl,
                    cfg.params.len(),
                    domain.actions[i].params.len()
                ));
            }
            if let Some(bad) = std::iter::once(&cfg.name).chain(&cfg.params).find(|n| !python_names::is_identifier(n)) {
                return Err(format!("env '{env_name}' names action '{}' with '{bad}', which is not a Python name", cfg.pddl));
            }
            spec.actions[i] = ActionText { python: cfg.name.clone(), params: cfg.params.clone(), doc: cfg.doc.clone(), learnact: cfg.learnact.clone() };
            described[i] = true;
        }
        // Actions the file does not describe keep derived names, but none that it gives.
        let given: HashSet<String> = spec.actions.iter().zip(&described).filter(|(_, d)| **d).map(|(a, _)| a.python.clone()).collect();
        let open: Vec<usize> = (0..domain.actions.len()).filter(|&i| !described[i]).collect();
        let open_names: Vec<&str> = open.iter().map(|&i| domain.actions[i].name.as_str()).collect();
        let derived = python_names::unique_identifiers(&open_names, |n| python_names::reserved_for_actions(n) || given.contains(n));
        for (i, name) in open.into_iter().zip(derived) {
            spec.actions[i].python = name;
        }
        // A shipped environment words its own state and hides what it does not want repeated.
        spec.stated_once.clear();
        spec.clean = clean.predicates.clone();
        spec.hidden = clean.hidden.iter().cloned().collect();
        spec.lists_look_around = matches!(env_name, "barman" | "tyreworld");
        Ok(spec)
    }

    pub fn action_specs(&self, domain: &Domain) -> Vec<ActionSpec> {
        self.actions
            .iter()
            .zip(&domain.actions)
            .map(|(t, schema)| ActionSpec {
                name: t.python.clone(),
                params: t.params.iter().zip(&schema.params).map(|(n, p)| ParamSpec { name: n.clone(), kind: p.ty.clone(), default: None }).collect(),
                doc: t.doc.clone(),
            })
            .collect()
    }

    pub fn schema_of_python(&self, name: &str) -> Option<usize> {
        self.actions.iter().position(|a| a.python == name)
    }
}
