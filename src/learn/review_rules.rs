//! Review policy that does not need a person: rules that decide some proposals on their own
//! (for example "accept when μ improves by at least 0.1 and no function is removed"), and what
//! happens when nobody answers in time. Both come from the `[review]` section of the
//! configuration file and are copied into the run's settings, so a resumed run keeps them.

use std::time::Duration;

use serde::{Deserialize, Serialize};

use crate::run::events::{ProposalKind, ReviewDecision, ReviewRequest};

/// What a rule decides.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum RuleDecision {
    Accept,
    Reject,
}

/// One rule: every condition it states must hold for it to decide.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReviewRule {
    /// Recorded as the reviewer `rule:<name>`.
    pub name: String,
    pub decide: RuleDecision,
    /// Kinds of proposal the rule applies to (default: all).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub kinds: Vec<ProposalKind>,
    /// μ(proposal) − μ(action space now) must be at least this. With no action space adopted
    /// yet the gain is the proposal's μ. Proposals asked about before they are scored (review
    /// mode `each`) have no μ and never match a rule that states a gain.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min_mu_gain: Option<f64>,
    /// … and at most this (a rule that rejects a drop: `max_mu_gain = -0.2`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_mu_gain: Option<f64>,
    /// `false`: only proposals that remove no function; `true`: only ones that remove one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub removes_functions: Option<bool>,
}

impl ReviewRule {
    /// Whether the rule decides `request`.
    pub fn matches(&self, request: &ReviewRequest) -> bool {
        if !self.kinds.is_empty() && !self.kinds.contains(&request.kind) {
            return false;
        }
        if self.min_mu_gain.is_some() || self.max_mu_gain.is_some() {
            let Some(mu) = request.mu else { return false };
            let gain = mu - request.current_mu.unwrap_or(0.0);
            if self.min_mu_gain.is_some_and(|min| gain < min - 1e-9) || self.max_mu_gain.is_some_and(|max| gain > max + 1e-9) {
                return false;
            }
        }
        if let Some(removes) = self.removes_functions {
            if removes == request.removed_functions().is_empty() {
                return false;
            }
        }
        true
    }

    pub fn decision(&self) -> ReviewDecision {
        match self.decide {
            RuleDecision::Accept => ReviewDecision::Accept,
            RuleDecision::Reject => ReviewDecision::Reject,
        }
    }

    /// The reviewer name the decision is recorded under.
    pub fn reviewer(&self) -> String {
        format!("rule:{}", self.name)
    }
}

/// The first rule that decides `request`. A proposal coming back after a refused edit, or one
/// that failed its code check, is the person's business, so no rule takes it from them.
pub fn first_match<'r>(rules: &'r [ReviewRule], request: &ReviewRequest) -> Option<&'r ReviewRule> {
    if request.edit_error.is_some() || request.failed_check.is_some() {
        return None;
    }
    rules.iter().find(|r| r.matches(request))
}

/// What happens when a review times out.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum OnTimeout {
    Accept,
    Reject,
    /// Keep waiting, and say so (`learnact runs` shows the run as paused).
    #[default]
    Pause,
}

impl OnTimeout {
    /// The `outcome` of the timeout event.
    pub fn outcome(self) -> &'static str {
        match self {
            OnTimeout::Accept => "accepted",
            OnTimeout::Reject => "rejected",
            OnTimeout::Pause => "paused",
        }
    }
}

/// The `[review]` section of the configuration file.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReviewConfig {
    /// How long to wait for a person, e.g. `"30m"` (humantime syntax).
    #[serde(default)]
    pub timeout: Option<String>,
    #[serde(default)]
    pub on_timeout: Option<OnTimeout>,
    #[serde(default)]
    pub rules: Vec<ReviewRule>,
}

impl ReviewConfig {
    /// Reads the section from the configuration file's raw value.
    pub fn from_value(value: Option<&toml::Value>) -> Result<ReviewConfig, String> {
        match value {
            None => Ok(ReviewConfig::default()),
            Some(v) => {
                let config: ReviewConfig =
                    v.clone().try_into().map_err(|e: toml::de::Error| format!("the [review] section of the configuration: {}", e.message()))?;
                let mut names = std::collections::HashSet::new();
                for rule in &config.rules {
                    if rule.name.trim().is_empty() {
                        return Err("a review rule has an empty name".into());
                    }
                    if !names.insert(rule.name.as_str()) {
                        return Err(format!("two review rules are named '{}'", rule.name));
                    }
                }
                if let Some(t) = &config.timeout {
                    parse_duration(t)?;
                }
                Ok(config)
            }
        }
    }
}

/// `90s`, `30m`, `1h 30m`: a positive duration, as a sentence when it is not one.
pub fn parse_duration(text: &str) -> Result<Duration, String> {
    let d = humantime::parse_duration(text.trim()).map_err(|e| format!("'{text}' is not a duration such as 90s, 30m or 2h ({e})"))?;
    if d.is_zero() {
        return Err(format!("the duration '{text}' is zero; leave the timeout out to wait forever"));
    }
    Ok(d)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::events::{LearnedAction, Library};

    fn lib(names: &[&str]) -> Library {
        Library {
            actions: names
                .iter()
                .map(|n| LearnedAction { name: n.to_string(), source: format!("def {n}():\n    pass\n"), description: String::new(), notes: vec![] })
                .collect(),
            ..Library::default()
        }
    }

    fn request(kind: ProposalKind, current: &[&str], proposed: &[&str], mu: Option<f64>, current_mu: Option<f64>) -> ReviewRequest {
        ReviewRequest {
            iteration: 1,
            candidate: 0,
            kind,
            target: None,
            reason: None,
            failed_case: None,
            test_case: None,
            current: lib(current),
            proposed: lib(proposed),
            edit_error: None,
            failed_check: None,
            allowed_imports: Vec::new(),
            mu,
            current_mu,
        }
    }

    fn gain_rule() -> ReviewRule {
        ReviewRule {
            name: "gain".into(),
            decide: RuleDecision::Accept,
            kinds: vec![],
            min_mu_gain: Some(0.1),
            max_mu_gain: None,
            removes_functions: Some(false),
        }
    }

    #[test]
    fn a_gain_rule_accepts_a_clear_improvement_that_removes_nothing() {
        let rule = gain_rule();
        assert!(rule.matches(&request(ProposalKind::Update, &["a"], &["a", "b"], Some(1.5), Some(1.2))));
        // Too small a gain.
        assert!(!rule.matches(&request(ProposalKind::Update, &["a"], &["a", "b"], Some(1.25), Some(1.2))));
        // Removes a function.
        assert!(!rule.matches(&request(ProposalKind::Update, &["a", "c"], &["a", "b"], Some(1.9), Some(1.2))));
        // Not scored yet.
        assert!(!rule.matches(&request(ProposalKind::Update, &["a"], &["a", "b"], None, None)));
        // Nothing adopted yet: the gain is the proposal's μ.
        assert!(rule.matches(&request(ProposalKind::Creation, &[], &["a"], Some(0.5), None)));
    }

    #[test]
    fn kinds_and_upper_bounds_narrow_a_rule() {
        let rule = ReviewRule {
            name: "drop".into(),
            decide: RuleDecision::Reject,
            kinds: vec![ProposalKind::Update],
            min_mu_gain: None,
            max_mu_gain: Some(-0.2),
            removes_functions: None,
        };
        assert!(rule.matches(&request(ProposalKind::Update, &["a"], &["a"], Some(0.5), Some(1.0))));
        assert!(!rule.matches(&request(ProposalKind::Plan, &["a"], &["a"], Some(0.5), Some(1.0))));
        assert!(!rule.matches(&request(ProposalKind::Update, &["a"], &["a"], Some(0.9), Some(1.0))));
        assert_eq!(rule.decision(), ReviewDecision::Reject);
        assert_eq!(rule.reviewer(), "rule:drop");
    }

    #[test]
    fn no_rule_decides_a_proposal_whose_edit_was_refused() {
        let rules = [gain_rule()];
        let mut r = request(ProposalKind::Update, &["a"], &["a", "b"], Some(1.5), Some(1.2));
        assert!(first_match(&rules, &r).is_some());
        r.edit_error = Some("NameError".into());
        assert!(first_match(&rules, &r).is_none());
    }

    #[test]
    fn no_rule_decides_a_proposal_that_failed_its_check() {
        let rules =
            [ReviewRule { name: "all".into(), decide: RuleDecision::Accept, kinds: vec![], min_mu_gain: None, max_mu_gain: None, removes_functions: None }];
        let mut r = request(ProposalKind::Update, &["a"], &["a"], None, None);
        assert!(first_match(&rules, &r).is_some());
        r.failed_check = Some(crate::run::events::FailedCheck {
            error: "NameError: is_clear".into(),
            reply: String::new(),
            code: "def f():\n    is_clear()\n".into(),
            failed: Default::default(),
        });
        assert!(first_match(&rules, &r).is_none());
    }

    #[test]
    fn the_configuration_section_parses_and_bad_ones_are_sentences() {
        let v: toml::Value = toml::from_str(
            "timeout = \"30m\"\non_timeout = \"accept\"\n[[rules]]\nname = \"gain\"\ndecide = \"accept\"\nmin_mu_gain = 0.1\nremoves_functions = false\n",
        )
        .unwrap();
        let c = ReviewConfig::from_value(Some(&v)).unwrap();
        assert_eq!(c.rules, vec![gain_rule()]);
        assert_eq!(c.on_timeout, Some(OnTimeout::Accept));
        for bad in [
            "[[rules]]\nname = \"x\"\ndecide = \"maybe\"\n",
            "[[rules]]\nname = \"x\"\ndecide = \"accept\"\nmin_gain = 1\n",
            "[[rules]]\nname = \"x\"\ndecide = \"accept\"\n[[rules]]\nname = \"x\"\ndecide = \"reject\"\n",
            "timeout = \"soon\"\n",
        ] {
            let v: toml::Value = toml::from_str(bad).unwrap();
            let e = ReviewConfig::from_value(Some(&v)).unwrap_err();
            assert!(!e.contains('\n') && !e.is_empty(), "{e}");
        }
    }

    #[test]
    fn durations_are_parsed_or_refused() {
        assert_eq!(parse_duration("90s").unwrap(), Duration::from_secs(90));
        assert_eq!(parse_duration("1h 30m").unwrap(), Duration::from_secs(5400));
        assert!(parse_duration("0s").is_err());
        assert!(parse_duration("later").unwrap_err().contains("not a duration"));
    }
}
